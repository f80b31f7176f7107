/*
 * section2d.c — 2-D heave hydrodynamics of a symmetric ship section by
 * Frank's close-fit source method, in finite and infinite depth, with an
 * interior-waterline lid against irregular frequencies.
 *
 * The method, the Green functions and every formula used here are written
 * out in docs/strip_section.md.
 *
 *   phi(p) = sum_j sigma_j int_{panel j + mirror} G(p, q) dl_q
 *   body rows:  pi sigma_i + sum_j sigma_j int dG/dn_p dl = n3_i   (n into the fluid)
 *   lid rows:   K phi(p_i) - 2 pi sigma_i = 0    (dphi/dz = 0 just below the lid,
 *               which covers |y| <= 0.9 b/2; docs/strip_section.md section 2 for why)
 *
 * Green function (nabla^2 G = 2 pi delta, time e^{i omega t}, outgoing):
 *   deep:   G = ln r + ln r1 + { -2 Re[e^w E1(w) + ln w] + 2 ln K }
 *               + 2 pi e^{Kv} sin K|Y| + 2 pi i e^{Kv} cos KY
 *   finite: G = ln r + ln r1 + ln r2 - ln h + { same braces } + 2 pi e^{Kv} sin K|Y|
 *               + J + i 2 pi E0(z) E0(zeta)/D0 cos k0 Y        (|Y| < 0.5 h)
 *           G = i 2 pi E0 E0/D0 e^{-i k0 |Y|} - sum_m c_m cos.. cos.. e^{-k_m |Y|}  (|Y| >= 0.5 h)
 * with Y = y - eta, v = z + zeta, w = K v + i K |Y|.
 */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fairway/common.h"
#include "fairway/section2d.h"
#include "fairway/waves.h"
#include "section2d_internal.h"

#define S2D_EULER 0.57721566490153286061

#define NG 2            /* Gauss points per panel for the regular part of G */
#define NGX 4           /* Gauss points per panel for excitation / far field */
#define NJ_MAX 96       /* nodes of the k-integral J */
#ifndef JNPI
#define JNPI 6          /* Gauss points per sub-interval of the k-integral J (even) */
#endif
#define NM_MAX 40       /* evanescent modes of the series */
#define SERIES_Y 0.5    /* series for |Y| >= SERIES_Y * h */
#define DEFAULT_PANELS 24
#define LID_FRAC 0.9    /* the lid covers |y| <= LID_FRAC b/2 (clear of the waterline corner) */
#define MAX_PANELS 2000

typedef double complex cplx;

typedef struct panel {
    double y1, z1, y2, z2; /* end points (starboard) */
    double ym, zm;         /* midpoint = collocation point */
    double len;            /* length */
    double ny, nz;         /* unit normal into the fluid (body panels) */
    double gy[NG], gz[NG], gw[NG]; /* Gauss points and weights (weights include len) */
} panel;

struct fw_section2d {
    size_t np, nl, n; /* body panels, lid panels, total (starboard) */
    panel *p;         /* n panels: body (keel -> waterline) then lid */
    double *lv;       /* n x 2n: int (ln r + ln r1) dl over source j (j >= n: mirror of j-n) */
    double *ld;       /* n x 2n: the same, normal derivative at the collocation point */
    double beam, draft, area;
    double kirr1;
    int no_lid;
};

/* ------------------------------------------------------------------ utils */

static fw_complex from_c(cplx z)
{
    fw_complex r;
    r.re = creal(z);
    r.im = cimag(z);
    return r;
}

/* P_n(t) by the three-term recurrence, and P_n'(t). */
static double legendre(int n, double t, double *dp)
{
    double p0 = 1.0, p1 = t;
    for (int k = 2; k <= n; k++) {
        double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    *dp = n * (t * p1 - p0) / (t * t - 1.0);
    return p1;
}

/* Gauss-Legendre nodes/weights on [-1, 1] by Newton on P_n. */
static void gauss_legendre(int n, double *x, double *w)
{
    for (int i = 0; i < (n + 1) / 2; i++) {
        double t = cos(FW_PI * (i + 0.75) / (n + 0.5));
        double dp = 1.0;
        for (int it = 0; it < 100; it++) {
            double dt = legendre(n, t, &dp) / dp;
            t -= dt;
            if (fabs(dt) < 1e-16) break;
        }
        legendre(n, t, &dp); /* the derivative at the converged node, for the weight */
        x[i] = -t;
        x[n - 1 - i] = t;
        w[i] = w[n - 1 - i] = 2.0 / ((1.0 - t * t) * dp * dp);
    }
}

/* int ln|p - q| dl_q over the straight segment (y1,z1)-(y2,z2) and its
 * gradient in p (grad = int (p - q)/|p - q|^2 dl). For p on the segment the
 * normal component is the one-sided value of atan2 (the caller overrides it). */
static void log_panel(double py, double pz, double y1, double z1, double y2, double z2,
                      double *val, double *gy, double *gz)
{
    double dy = y2 - y1, dz = z2 - z1;
    double L = hypot(dy, dz);
    double ty = dy / L, tz = dz / L;
    double ny = -tz, nz = ty;
    double qy = py - y1, qz = pz - z1;
    double xi = qy * ty + qz * tz, et = qy * ny + qz * nz;
    double t1 = -xi, t2 = L - xi;
    double r1s = t1 * t1 + et * et, r2s = t2 * t2 + et * et;
    double l1 = r1s > 0.0 ? log(r1s) : 0.0;
    double l2 = r2s > 0.0 ? log(r2s) : 0.0;
    double th = atan2(et * (t2 - t1), et * et + t1 * t2);
    *val = 0.5 * (t2 * l2 - t1 * l1) - (t2 - t1) + et * th;
    double dxi = 0.5 * (l1 - l2);
    *gy = dxi * ty + th * ny;
    *gz = dxi * tz + th * nz;
}

/* f = e^w E1(w) and g = e^w E1(w) + ln w, for Im w >= 0 (principal branch,
 * w on the negative real axis taken from above), w != 0: the power series of
 * E1 + ln w for |w| <= 20 (no cancellation in the second quadrant, ~1e-9
 * relative at worst on the imaginary axis), else the asymptotic series
 * truncated at its smallest term (error ~ e^{-|w|}, below 1e-8). */
static double cabs2(cplx z) { return creal(z) * creal(z) + cimag(z) * cimag(z); }

static void expint_e1(cplx w, cplx *f, cplx *g)
{
    double aw2 = cabs2(w);
    cplx lw = 0.5 * log(aw2) + I * carg(w);
    if (aw2 <= 20.0 * 20.0) {
        /* E1(w) + ln w = -gamma - sum_{n>=1} (-w)^n / (n n!) */
        double aw = sqrt(aw2);
        cplx t = 1.0, s = 0.0;
        for (int n = 1; n < 200; n++) {
            t *= -w / (double)n;
            cplx d = t / (double)n;
            s += d;
            if (n > aw && cabs2(d) <= 1e-34 * (cabs2(s) + 1e-300)) break;
        }
        cplx e = -S2D_EULER - s; /* E1 + ln w (entire) */
        cplx ew = cexp(w);
        cplx em1 = aw2 < 1e-10 ? w * (1.0 + 0.5 * w) : ew - 1.0;
        *f = ew * (e - lw);
        *g = ew * e - em1 * lw;
    } else {
        /* asymptotic e^w E1(w) ~ sum (-1)^n n! / w^{n+1}, |arg w| <= pi */
        cplx iw = 1.0 / w;
        cplx t = iw, s = t;
        double last = cabs2(t);
        for (int n = 1; n < 60; n++) {
            cplx tn = t * (-(double)n) * iw;
            double a = cabs2(tn);
            if (a > last) break;
            t = tn;
            s += t;
            last = a;
            if (a < 1e-34 * cabs2(s)) break;
        }
        *f = s;
        *g = s + lw;
    }
}

/* Power-series coefficients 1/(n n!), n = 1..24, of E1(w) + ln w + gamma. */
static const double E1_SER[24] = {
    1, 0.25, 0.055555555555555552, 0.010416666666666666, 0.0016666666666666668,
    0.00023148148148148149, 2.834467120181406e-05, 3.1001984126984127e-06,
    3.0619243582206544e-07, 2.7557319223985891e-08, 2.27746439867652e-09,
    1.7397297489890083e-10, 1.2353110643708935e-11, 8.1933897126640886e-13,
    5.0981091545465446e-14, 2.9871733327421158e-15, 1.6537983849091297e-16,
    8.6773372047701253e-18, 4.326650129802279e-19, 2.0551588116560825e-20,
    9.3204481254244102e-22, 4.0439960874775335e-23, 1.6818131176655147e-24,
    6.7155732129004933e-26};

/* Per-solve lattice of Taylor expansions of f = e^w E1(w) for 2.5 < |w| <= 16
 * (nodes w0 = -ix H + i iy H, filled on first use): f' = f - 1/w gives the
 * coefficients c_n = c_{n-1}/n - (-1)^{n-1}/(n w0^n), and g = f + ln w has
 * g' = f, so g(w) = g(w0) + sum c_n d^{n+1}/(n+1), d = w - w0 (|d| <= 0.36,
 * |d/w0| <= 0.17: 19 terms for 1e-15). */
#define E1_H 0.5
#define E1_NT 18
#define E1_DIM 34

typedef struct e1tab {
    unsigned char *done; /* E1_DIM^2: 0 = not yet, else the number of Taylor terms used */
    cplx *c;             /* E1_DIM^2 x (E1_NT + 1) */
    cplx *g0;            /* E1_DIM^2 */
} e1tab;

static void e1_small(cplx w, double aw2, cplx *f, cplx *g)
{
    int N = aw2 <= 0.0625 ? 10 : aw2 <= 0.25 ? 12 : aw2 <= 1.0 ? 15 : aw2 <= 2.25 ? 19 : 24;
    /* Horner in x = -w with real arithmetic (no complex-multiply NaN checks) */
    double xr = -creal(w), xi = -cimag(w), pr = E1_SER[N - 1], pim = 0.0;
    for (int n = N - 1; n >= 1; n--) {
        double tr = pr * xr - pim * xi;
        pim = pr * xi + pim * xr;
        pr = tr + E1_SER[n - 1];
    }
    cplx e = (-S2D_EULER - (pr * xr - pim * xi)) - I * (pr * xi + pim * xr); /* E1 + ln w */
    cplx lw = 0.5 * log(aw2) + I * carg(w);
    double er = exp(creal(w)), si = sin(cimag(w)), co = cos(cimag(w));
    cplx ew = er * co + I * (er * si);
    cplx em1 = aw2 < 1e-6 ? w * (1.0 + w * (0.5 + w / 6.0)) : ew - 1.0;
    *f = ew * (e - lw);
    *g = ew * e - em1 * lw;
}

static void e1_fast(e1tab *t, cplx w, cplx *f, cplx *g)
{
    double aw2 = cabs2(w);
    if (aw2 <= 6.25) {
        e1_small(w, aw2, f, g);
        return;
    }
    if (t && t->c && aw2 <= 256.0 && creal(w) <= 0.0 && cimag(w) >= 0.0) {
        int ix = (int)lround(-creal(w) / E1_H), iy = (int)lround(cimag(w) / E1_H);
        if (ix < E1_DIM && iy < E1_DIM) {
            size_t id = (size_t)ix * E1_DIM + (size_t)iy;
            cplx w0 = -ix * E1_H + I * (iy * E1_H);
            cplx *c = t->c + id * (E1_NT + 1);
            if (!t->done[id]) {
                cplx f0, g0;
                expint_e1(w0, &f0, &g0);
                c[0] = f0;
                cplx iw = 1.0 / w0, pw = iw;
                double sg = 1.0;
                for (int n = 1; n <= E1_NT; n++) {
                    c[n] = (c[n - 1] - sg * pw) / (double)n;
                    pw *= iw;
                    sg = -sg;
                }
                t->g0[id] = g0;
                /* terms for (|d|max / |w0|)^(N+1) < 1e-16, |d|max = H / sqrt 2 */
                double rho = 0.5 * sqrt(2.0) * E1_H / cabs(w0);
                int nt = (int)ceil(-36.84 / log(rho)) - 1;
                t->done[id] = (unsigned char)(nt < 6 ? 6 : nt > E1_NT ? E1_NT : nt);
            }
            int nt = t->done[id];
            double dr = creal(w) - creal(w0), di = cimag(w) - cimag(w0);
            double fr = creal(c[nt]), fi = cimag(c[nt]);
            double gr = fr / (nt + 1), gi = fi / (nt + 1);
            for (int n = nt - 1; n >= 0; n--) {
                double cr = creal(c[n]), ci = cimag(c[n]), inv = 1.0 / (n + 1);
                double tf = fr * dr - fi * di + cr;
                fi = fr * di + fi * dr + ci;
                fr = tf;
                double tg = gr * dr - gi * di + cr * inv;
                gi = gr * di + gi * dr + ci * inv;
                gr = tg;
            }
            *f = fr + I * fi;
            *g = t->g0[id] + ((gr * dr - gi * di) + I * (gr * di + gi * dr));
            return;
        }
    }
    expint_e1(w, f, g);
}

/* --------------------------------------------------------- solve context */

typedef struct gctx {
    double K, h, k0;
    int deep;
    double lnK, lnh;
    double D0;       /* 1 - e^{-4 k0 h} + 4 k0 h e^{-2 k0 h} (deep: 1) */
    double E2k0;     /* e^{-2 k0 h} */
    /* J = PV int_0^L [ -dF e^{kv} cos kY - F (S - e^{kv}) cos kY - e^{-kh}/k ] dk */
    int nj;
    double jk[NJ_MAX], jw[NJ_MAX], jF[NJ_MAX], jdF[NJ_MAX], jeh[NJ_MAX];
    double jiK[NJ_MAX], ji0[NJ_MAX];
    int pole;
    double R0, lnLK, lnL0;
    /* series */
    int nm;
    double km[NM_MAX], cm[NM_MAX], dk[NM_MAX];
    double pih; /* pi / h */
} gctx;

/* Per-point data. The k-node arrays (A = e^{kz}, B = e^{-k(z+2h)}, cos ky,
 * sin ky) are set for panel midpoints only, the mode arrays (cos, sin of
 * k_m (z + h)) wherever the series may be used. */
typedef struct gpt {
    double y, z;
    double aK, cK, sK; /* e^{Kz}, cos Ky, sin Ky */
    double A0, B0, c0, s0; /* e^{k0 z}, e^{-k0 (z+2h)}, cos k0 y, sin k0 y */
    const double *A, *B, *cy, *sy;
    const double *cm, *sm;
} gpt;

/* Roots k_m h in ((m - 1/2) pi, m pi) of x tan x = -Kh (x sin x + Kh cos x = 0). */
static double evanescent_root(int m, double Kh)
{
    double lo = (m - 0.5) * FW_PI, hi = m * FW_PI;
    double x = hi - Kh / (m * FW_PI);
    if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    for (int it = 0; it < 100; it++) {
        double f = x * sin(x) + Kh * cos(x);
        /* f(lo) has the sign of sin(lo) ((-1)^{m-1}), f(hi) of Kh cos(hi) ((-1)^m) */
        double flo_sign = (m % 2 == 1) ? 1.0 : -1.0;
        if (f * flo_sign > 0.0) lo = x; else hi = x;
        double df = sin(x) + x * cos(x) - Kh * sin(x);
        double xn = x - f / df;
        if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
        if (fabs(xn - x) < 1e-15 * x) { x = xn; break; }
        x = xn;
    }
    return x;
}

static void ctx_init(gctx *c, double K, double h)
{
    memset(c, 0, sizeof *c);
    c->K = K;
    c->h = h;
    c->lnK = log(K);
    c->deep = !isfinite(h);
    if (c->deep) {
        c->k0 = K;
        c->D0 = 1.0;
        return;
    }
    c->lnh = log(h);
    double k0 = fw_dispersion_kd(K * h) / h;
    c->k0 = k0;
    double e2 = exp(-2.0 * k0 * h);
    c->E2k0 = e2;
    c->D0 = -expm1(-4.0 * k0 * h) + 4.0 * k0 * h * e2;

    /* nodes of J on [0, L]: [0, s] with s = min(2 k0, 1/h) (the k0 pole in its
     * middle when k0 h < 1/2), then intervals doubling up to 2/h (the k0-scale
     * structure of the shallow-water integrand), then [2/h, 5/h, 9/h, 16/h];
     * JNPI (even) Gauss points in each */
    double s = fmin(2.0 * k0, 1.0 / h);
    double brk[24];
    int nb = 0;
    brk[nb++] = 0.0;
    brk[nb++] = s;
    while (brk[nb - 1] < 1.0 / h && nb < 16) {
        double nx = fmin(2.0 * brk[nb - 1], 2.0 / h);
        brk[nb++] = nx;
    }
    if (brk[nb - 1] < 2.0 / h) brk[nb++] = 2.0 / h;
    brk[nb++] = 5.0 / h;
    brk[nb++] = 9.0 / h;
    brk[nb++] = 16.0 / h;
    int nj = 0;
    double gxj[JNPI], gwj[JNPI];
    gauss_legendre(JNPI, gxj, gwj);
    for (int iv = 0; iv + 1 < nb && nj + JNPI <= NJ_MAX; iv++) {
        double hm = 0.5 * (brk[iv + 1] - brk[iv]), cm = 0.5 * (brk[iv + 1] + brk[iv]);
        for (int i = 0; i < JNPI; i++) {
            c->jk[nj] = cm + hm * gxj[i];
            c->jw[nj] = hm * gwj[i];
            nj++;
        }
    }
    double L = brk[nb - 1];
    c->nj = nj;
    c->pole = (k0 * h <= 12.0);
    for (int i = 0; i < nj; i++) {
        double k = c->jk[i];
        double E2 = exp(-2.0 * k * h);
        double Dt = (k - K) - (k + K) * E2;
        c->jF[i] = (k + K) / (k * Dt);
        c->jdF[i] = (k + K) * (k + K) * E2 / (k * (k - K) * Dt);
        c->jeh[i] = exp(-k * h) / k;
        c->jiK[i] = c->pole ? 1.0 / (k - K) : 0.0;
        c->ji0[i] = c->pole ? 1.0 / (k - k0) : 0.0;
    }
    if (c->pole) {
        double Dp = -expm1(-2.0 * k0 * h) + 2.0 * h * (k0 + K) * e2;
        c->R0 = (k0 + K) / (k0 * Dp);
        c->lnLK = log((L - K) / K);
        c->lnL0 = log((L - k0) / k0);
    }

    /* evanescent modes: enough for e^{-k_m 0.5 h} < 1e-12 */
    int nm = 0;
    c->pih = FW_PI / h;
    for (int m = 1; m <= NM_MAX; m++) {
        double x = evanescent_root(m, K * h);
        double km = x / h;
        double Nm = 0.5 * h * (1.0 + sin(2.0 * x) / (2.0 * x));
        c->km[nm] = km;
        c->cm[nm] = FW_PI / (km * Nm);
        c->dk[nm] = nm ? km - c->km[nm - 1] - c->pih : 0.0;
        nm++;
        if ((m - 0.5) * FW_PI * SERIES_Y > 28.0) break;
    }
    c->nm = nm;
}

/* jb: 4 nj doubles for the k-node arrays (or NULL); sb: 2 nm doubles for the
 * mode arrays (or NULL). */
static void pt_init(const gctx *c, gpt *p, double y, double z, double *jb, double *sb)
{
    memset(p, 0, sizeof *p);
    p->y = y;
    p->z = z;
    double K = c->K, k0 = c->k0;
    p->aK = exp(K * z);
    p->cK = cos(K * y);
    p->sK = sin(K * y);
    if (c->deep) return;
    double h = c->h;
    p->A0 = exp(k0 * z);
    p->B0 = exp(-k0 * (z + 2.0 * h));
    p->c0 = cos(k0 * y);
    p->s0 = sin(k0 * y);
    if (jb) {
        int nj = c->nj;
        double *A = jb, *B = jb + nj, *cy = jb + 2 * nj, *sy = jb + 3 * nj;
        for (int i = 0; i < nj; i++) {
            double k = c->jk[i];
            A[i] = exp(k * z);
            B[i] = exp(-k * (z + 2.0 * h));
            cy[i] = cos(k * y);
            sy[i] = sin(k * y);
        }
        p->A = A;
        p->B = B;
        p->cy = cy;
        p->sy = sy;
    }
    if (sb) {
        double *cm = sb, *sm = sb + c->nm;
        for (int m = 0; m < c->nm; m++) {
            double a = c->km[m] * (z + h);
            cm[m] = cos(a);
            sm[m] = sin(a);
        }
        p->cm = cm;
        p->sm = sm;
    }
}

/* The regular part of G except J: deep water everything but ln r + ln r1;
 * finite depth everything but ln r + ln r1 + ln r2 and J. Field p, source q
 * mirrored by sg (eta -> sg eta); out = G, dG/dy, dG/dz at p. */
static void green_e1part(const gctx *c, e1tab *tab, const gpt *p, const gpt *q, double sg,
                         cplx out[3])
{
    double K = c->K;
    double Y = p->y - sg * q->y, aY = fabs(Y), sY = Y >= 0.0 ? 1.0 : -1.0;
    double v = p->z + q->z;
    cplx w = K * v + I * (K * aY);
    cplx f, g;
    e1_fast(tab, w, &f, &g);
    double ev = p->aK * q->aK; /* e^{Kv} */
    double cKY = p->cK * q->cK + sg * p->sK * q->sK;
    double sKY = p->sK * q->cK - sg * p->cK * q->sK;
    double sKaY = sY * sKY; /* sin K|Y| */
    double G = -2.0 * creal(g) + 2.0 * c->lnK + 2.0 * FW_PI * ev * sKaY;
    double Gy = 2.0 * K * sY * cimag(f) + 2.0 * FW_PI * K * ev * cKY * sY;
    double Gz = -2.0 * K * creal(f) + 2.0 * FW_PI * K * ev * sKaY;
    if (c->deep) {
        out[0] = G + I * (2.0 * FW_PI * ev * cKY);
        out[1] = Gy + I * (-2.0 * FW_PI * K * ev * sKY);
        out[2] = Gz + I * (2.0 * FW_PI * K * ev * cKY);
        return;
    }
    double k0 = c->k0;
    /* imaginary part: 2 pi E0(z) E0(zeta) / D0 cos k0 Y */
    double Cp = p->A0 + p->B0, Cq = q->A0 + q->B0;
    double c0Y = p->c0 * q->c0 + sg * p->s0 * q->s0;
    double s0Y = p->s0 * q->c0 - sg * p->c0 * q->s0;
    double im = 2.0 * FW_PI / c->D0;
    out[0] = (G - c->lnh) + I * (im * Cp * Cq * c0Y);
    out[1] = Gy + I * (-im * Cp * Cq * k0 * s0Y);
    out[2] = Gz + I * (im * k0 * (p->A0 - p->B0) * Cq * c0Y);
}

/* J (finite depth; real), its gradient at p and its zeta-derivative (at q);
 * p and q need the k-node arrays. out = J, dJ/dy, dJ/dz, dJ/dzeta. J is
 * symmetric in p and q (reciprocity), and dJ/deta = -sg dJ/dy. */
static void green_j(const gctx *c, const gpt *p, const gpt *q, double sg, double out[4])
{
    double K = c->K, k0 = c->k0;
    double J = 0.0, Jy = 0.0, Jz = 0.0, Jq = 0.0;
    double cK = 0, cKz = 0, cKy = 0, c0 = 0, c0z = 0, c0y = 0, c0q = 0;
    if (c->pole) {
        double ev = p->aK * q->aK;
        double cKY = p->cK * q->cK + sg * p->sK * q->sK;
        double sKY = p->sK * q->cK - sg * p->cK * q->sK;
        double Cp = p->A0 + p->B0, Cq = q->A0 + q->B0;
        double c0Y = p->c0 * q->c0 + sg * p->s0 * q->s0;
        double s0Y = p->s0 * q->c0 - sg * p->c0 * q->s0;
        cK = 2.0 * ev * cKY;
        cKz = K * cK;
        cKy = -2.0 * K * ev * sKY;
        c0 = -c->R0 * Cp * Cq * c0Y;
        c0z = -c->R0 * k0 * (p->A0 - p->B0) * Cq * c0Y;
        c0q = -c->R0 * k0 * Cp * (q->A0 - q->B0) * c0Y;
        c0y = c->R0 * k0 * Cp * Cq * s0Y;
    }
    const double *pA = p->A, *pB = p->B, *pc = p->cy, *ps = p->sy;
    const double *qA = q->A, *qB = q->B, *qc = q->cy, *qs = q->sy;
    for (int i = 0; i < c->nj; i++) {
        double k = c->jk[i];
        double Ap = pA[i], Bp = pB[i], Aq = qA[i], Bq = qB[i];
        double Cq2 = Aq + Bq;
        double X = Ap * Aq, Z = Ap * Bq + Bp * Cq2;
        double Zz = k * (Ap * Bq - Bp * Cq2);       /* dZ/dz */
        double Zq = k * (Bp * (Aq - Bq) - Ap * Bq); /* dZ/dzeta */
        double ck = pc[i] * qc[i] + sg * ps[i] * qs[i];
        double sk = ps[i] * qc[i] - sg * pc[i] * qs[i];
        double dF = c->jdF[i], F = c->jF[i];
        double a = dF * X + F * Z;
        double iK = c->jiK[i], i0 = c->ji0[i], w = c->jw[i];
        J += w * (-a * ck - c->jeh[i] - cK * iK - c0 * i0);
        Jz += w * (-(dF * k * X + F * Zz) * ck - cKz * iK - c0z * i0);
        Jq += w * (-(dF * k * X + F * Zq) * ck - cKz * iK - c0q * i0);
        Jy += w * (a * k * sk - cKy * iK - c0y * i0);
    }
    if (c->pole) {
        J += cK * c->lnLK + c0 * c->lnL0;
        Jz += cKz * c->lnLK + c0z * c->lnL0;
        Jq += cKz * c->lnLK + c0q * c->lnL0;
        Jy += cKy * c->lnLK + c0y * c->lnL0;
    }
    out[0] = J;
    out[1] = Jy;
    out[2] = Jz;
    out[3] = Jq;
}

/* Full G by John's eigenfunction series (finite depth, |Y| > 0); p needs the
 * mode arrays cm, sm, q the array cm. e^{-k_m |Y|} by recurrence:
 * k_m = k_{m-1} + pi/h + dk_m with dk_m small for m >= 4 (Taylor). */
static void green_series(const gctx *c, const gpt *p, const gpt *q, double sg, cplx out[3])
{
    double Y = p->y - sg * q->y, aY = fabs(Y), sY = Y >= 0.0 ? 1.0 : -1.0;
    double k0 = c->k0;
    double Cp = p->A0 + p->B0, Cq = q->A0 + q->B0;
    double amp = 2.0 * FW_PI / c->D0;
    double ek = k0 * aY;
    cplx e = cos(ek) - I * sin(ek);
    cplx G = I * amp * Cp * Cq * e;
    cplx Gy = (-I * k0 * sY) * G;
    cplx Gz = I * amp * k0 * (p->A0 - p->B0) * Cq * e;
    double sr = 0.0, sry = 0.0, srz = 0.0;
    double qh = exp(-c->pih * aY), ex = 0.0;
    for (int m = 0; m < c->nm; m++) {
        if (m < 3) {
            ex = exp(-c->km[m] * aY);
        } else {
            double x = c->dk[m] * aY;
            double t = fabs(x) < 0.5
                           ? 1.0 - x * (1.0 - x * (0.5 - x * (1.0 / 6.0 - x * (1.0 / 24.0 - x / 120.0))))
                           : exp(-x);
            ex *= qh * t;
        }
        double t = c->cm[m] * q->cm[m] * ex;
        sr += t * p->cm[m];
        sry += t * p->cm[m] * c->km[m];
        srz += t * p->sm[m] * c->km[m];
        if (ex < 1e-9) break;
    }
    out[0] = G - sr;
    out[1] = Gy + sY * sry;
    out[2] = Gz + srz;
}

/* ------------------------------------------------------------ section new */

static int seg_cross(double ay, double az, double by, double bz, double cy, double cz, double dy,
                     double dz)
{
    double d1 = (by - ay) * (cz - az) - (bz - az) * (cy - ay);
    double d2 = (by - ay) * (dz - az) - (bz - az) * (dy - ay);
    double d3 = (dy - cy) * (az - cz) - (dz - cz) * (ay - cy);
    double d4 = (dy - cy) * (bz - cz) - (dz - cz) * (by - cy);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
        return 1;
    return 0;
}

static void panel_finish(panel *pp, double y1, double z1, double y2, double z2)
{
    double gx[NG], gwt[NG];
    gauss_legendre(NG, gx, gwt);
    pp->y1 = y1;
    pp->z1 = z1;
    pp->y2 = y2;
    pp->z2 = z2;
    pp->ym = 0.5 * (y1 + y2);
    pp->zm = 0.5 * (z1 + z2);
    pp->len = hypot(y2 - y1, z2 - z1);
    double ty = (y2 - y1) / pp->len, tz = (z2 - z1) / pp->len;
    pp->ny = tz;
    pp->nz = -ty;
    for (int g = 0; g < NG; g++) {
        double t = 0.5 * (1.0 + gx[g]);
        pp->gy[g] = y1 + t * (y2 - y1);
        pp->gz[g] = z1 + t * (z2 - z1);
        pp->gw[g] = 0.5 * gwt[g] * pp->len;
    }
}

fw_section2d *fw_section2d_new(const double *y, const double *z, size_t n,
                               const fw_section2d_opts *opts, fw_error *err)
{
    if (!y || !z) {
        fw_error_set(err, FW_EINVAL, "section", "section: NULL offsets");
        return NULL;
    }
    if (n < 2) {
        fw_error_set(err, FW_EINVAL, "section", "section needs >= 2 contour points, got %zu", n);
        return NULL;
    }
    size_t np_req = opts && opts->n_panels ? opts->n_panels : DEFAULT_PANELS;
    int no_lid = opts ? (opts->no_lid != 0) : 0;
    if (np_req < 2 || np_req > MAX_PANELS) {
        fw_error_set(err, FW_EINVAL, "n_panels", "n_panels must be in [2, %d], got %zu",
                     MAX_PANELS, np_req);
        return NULL;
    }
    double scale = 0.0;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(y[i]) || !isfinite(z[i])) {
            fw_error_set(err, FW_EINVAL, "section", "section point %zu is not finite", i);
            return NULL;
        }
        scale = fmax(scale, fmax(fabs(y[i]), fabs(z[i])));
    }
    double tol = 1e-9 * scale;
    for (size_t i = 0; i < n; i++) {
        if (y[i] < -tol) {
            fw_error_set(err, FW_EINVAL, "section",
                         "section point %zu has y = %g < 0 (give the starboard half)", i, y[i]);
            return NULL;
        }
        if (z[i] > tol) {
            fw_error_set(err, FW_EINVAL, "section",
                         "section point %zu has z = %g above the waterline z = 0", i, z[i]);
            return NULL;
        }
    }
    if (fabs(y[0]) > tol) {
        fw_error_set(err, FW_EINVAL, "section",
                     "section must start on the centre plane (y = 0), got y = %g", y[0]);
        return NULL;
    }
    if (fabs(z[n - 1]) > tol) {
        fw_error_set(err, FW_EINVAL, "section",
                     "section must end on the waterline (z = 0), got z = %g", z[n - 1]);
        return NULL;
    }
    /* cleaned copy without repeated points */
    double *cy = malloc(2 * n * sizeof *cy);
    if (!cy) {
        fw_error_set(err, FW_ENOMEM, NULL, "section: out of memory");
        return NULL;
    }
    double *cz = cy + n;
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        double yi = fmax(y[i], 0.0), zi = fmin(z[i], 0.0);
        if (i == 0) yi = 0.0;
        if (i == n - 1) zi = 0.0;
        if (m > 0 && hypot(yi - cy[m - 1], zi - cz[m - 1]) <= tol) {
            if (i == n - 1) { cy[m - 1] = yi; cz[m - 1] = zi; }
            continue;
        }
        cy[m] = yi;
        cz[m] = zi;
        m++;
    }
    /* A run of points on the centre plane at the start is a fin of zero thickness (a skeg below a
     * transom, say): it moves no water in heave, and its panels would lie on their own mirror
     * images (a singular system). Start the contour at the last of them. */
    size_t skip = 0;
    while (skip + 2 < m && cy[skip + 1] <= tol) skip++;
    if (skip) {
        memmove(cy, cy + skip, (m - skip) * sizeof *cy);
        memmove(cz, cz + skip, (m - skip) * sizeof *cz);
        m -= skip;
    }
    double draft = 0.0, ahalf = 0.0, ltot = 0.0;
    for (size_t i = 0; i < m; i++) draft = fmax(draft, -cz[i]);
    for (size_t i = 0; i + 1 < m; i++) {
        ahalf += 0.5 * (cy[i] + cy[i + 1]) * (cz[i + 1] - cz[i]);
        ltot += hypot(cy[i + 1] - cy[i], cz[i + 1] - cz[i]);
    }
    double hb_last = m ? cy[m - 1] : 0.0;
    if (m < 2 || !(draft > tol) || !(hb_last > tol) || !(ahalf > 1e-12 * scale * scale)) {
        free(cy);
        fw_error_set(err, FW_EINVAL, "section",
                     "section has zero area (draft %g m, half breadth %g m)", draft, hb_last);
        return NULL;
    }
    for (size_t i = 0; i + 1 < m; i++)
        for (size_t j = i + 2; j + 1 < m; j++)
            if (seg_cross(cy[i], cz[i], cy[i + 1], cz[i + 1], cy[j], cz[j], cy[j + 1], cz[j + 1])) {
                free(cy);
                fw_error_set(err, FW_EINVAL, "section",
                             "section contour crosses itself (segments %zu and %zu)", i, j);
                return NULL;
            }

    /* break points: ends and corners (turn > 15 deg) */
    size_t *bp = malloc(m * sizeof *bp);
    size_t *cnt = malloc(m * sizeof *cnt);
    double *plen = malloc(m * sizeof *plen);
    fw_section2d *s = calloc(1, sizeof *s);
    if (!bp || !cnt || !plen || !s) {
        free(bp); free(cnt); free(plen); free(s); free(cy);
        fw_error_set(err, FW_ENOMEM, NULL, "section: out of memory");
        return NULL;
    }
    size_t nb = 0;
    bp[nb++] = 0;
    for (size_t i = 1; i + 1 < m; i++) {
        double ay = cy[i] - cy[i - 1], az = cz[i] - cz[i - 1];
        double by = cy[i + 1] - cy[i], bz = cz[i + 1] - cz[i];
        double cs = (ay * by + az * bz) / (hypot(ay, az) * hypot(by, bz));
        if (cs < cos(15.0 * FW_PI / 180.0)) bp[nb++] = i;
    }
    bp[nb++] = m - 1;
    size_t npiece = nb - 1, total = 0;
    for (size_t k = 0; k < npiece; k++) {
        double L = 0.0;
        for (size_t i = bp[k]; i < bp[k + 1]; i++) L += hypot(cy[i + 1] - cy[i], cz[i + 1] - cz[i]);
        plen[k] = L;
        double want = (double)np_req * L / ltot;
        cnt[k] = want < 1.0 ? 1 : (size_t)floor(want);
        total += cnt[k];
    }
    while (total < np_req) { /* give the next panel to the piece with the longest panels */
        size_t best = 0;
        for (size_t k = 1; k < npiece; k++)
            if (plen[k] / cnt[k] > plen[best] / cnt[best]) best = k;
        cnt[best]++;
        total++;
    }
    size_t np = total;
    double hb = cy[m - 1];
    size_t nl = 0;
    if (!no_lid) {
        nl = (size_t)ceil(0.5 * (double)np * LID_FRAC * hb / ltot);
        if (nl < 3) nl = 3;
    }
    s->np = np;
    s->nl = nl;
    s->n = np + nl;
    s->no_lid = no_lid;
    s->p = calloc(s->n, sizeof *s->p);
    s->lv = malloc(2 * s->n * s->n * sizeof *s->lv);
    s->ld = malloc(2 * s->n * s->n * sizeof *s->ld);
    if (!s->p || !s->lv || !s->ld) {
        free(bp); free(cnt); free(plen); free(cy);
        fw_section2d_free(s);
        fw_error_set(err, FW_ENOMEM, NULL, "section: out of memory");
        return NULL;
    }
    size_t ip = 0;
    for (size_t k = 0; k < npiece; k++) {
        /* uniform arc length along the piece bp[k]..bp[k+1] */
        double L = plen[k];
        size_t seg = bp[k];
        double segs = 0.0; /* arc length at start of seg */
        double py = cy[bp[k]], pz = cz[bp[k]];
        for (size_t q = 1; q <= cnt[k]; q++) {
            double target = L * (double)q / (double)cnt[k];
            double ny, nz;
            if (q == cnt[k]) {
                ny = cy[bp[k + 1]];
                nz = cz[bp[k + 1]];
            } else {
                for (;;) {
                    double sl = hypot(cy[seg + 1] - cy[seg], cz[seg + 1] - cz[seg]);
                    if (segs + sl >= target || seg + 1 >= bp[k + 1]) {
                        double t = sl > 0.0 ? (target - segs) / sl : 0.0;
                        if (t > 1.0) t = 1.0;
                        ny = cy[seg] + t * (cy[seg + 1] - cy[seg]);
                        nz = cz[seg] + t * (cz[seg + 1] - cz[seg]);
                        break;
                    }
                    segs += sl;
                    seg++;
                }
            }
            panel_finish(&s->p[ip++], py, pz, ny, nz);
            py = ny;
            pz = nz;
        }
    }
    for (size_t k = 0; k < nl; k++) {
        double ya = LID_FRAC * hb * (double)k / (double)nl;
        double yb = LID_FRAC * hb * (double)(k + 1) / (double)nl;
        panel_finish(&s->p[ip++], ya, 0.0, yb, 0.0);
    }
    free(bp); free(cnt); free(plen); free(cy);

    s->beam = 2.0 * hb;
    s->draft = draft;
    s->area = 2.0 * ahalf;
    {
        double teq = s->area / s->beam;
        s->kirr1 = (FW_PI / s->beam) / tanh(FW_PI * teq / s->beam);
    }
    /* analytic ln r + ln r1 influences */
    size_t N = s->n;
    for (size_t i = 0; i < N; i++) {
        const panel *pi = &s->p[i];
        for (size_t jj = 0; jj < 2 * N; jj++) {
            const panel *pj = &s->p[jj % N];
            double sg = jj < N ? 1.0 : -1.0;
            double v1, gy1, gz1, v2, gy2, gz2;
            log_panel(pi->ym, pi->zm, sg * pj->y1, pj->z1, sg * pj->y2, pj->z2, &v1, &gy1, &gz1);
            log_panel(pi->ym, pi->zm, sg * pj->y1, -pj->z1, sg * pj->y2, -pj->z2, &v2, &gy2, &gz2);
            double dn = pi->ny * (gy1 + gy2) + pi->nz * (gz1 + gz2);
            if (jj == i) dn = FW_PI + pi->ny * gy2 + pi->nz * gz2;
            s->lv[i * 2 * N + jj] = v1 + v2;
            s->ld[i * 2 * N + jj] = i < s->np ? dn : 0.0;
        }
    }
    return s;
}

void fw_section2d_free(fw_section2d *s)
{
    if (!s) return;
    free(s->p);
    free(s->lv);
    free(s->ld);
    free(s);
}

double fw_section2d_beam(const fw_section2d *s) { return s ? s->beam : NAN; }
double fw_section2d_draft(const fw_section2d *s) { return s ? s->draft : NAN; }
double fw_section2d_area(const fw_section2d *s) { return s ? s->area : NAN; }
size_t fw_section2d_n_body_(const fw_section2d *s) { return s ? s->np : 0; }
size_t fw_section2d_n_lid_(const fw_section2d *s) { return s ? s->nl : 0; }
double fw_section2d_k_irregular_(const fw_section2d *s) { return s ? s->kirr1 : NAN; }

/* ----------------------------------------------------------------- solver */

/* In-place LU with partial pivoting and solve of A x = b (n x n, row major),
 * nrhs right-hand sides stored as columns b[i * nrhs + r]. Returns 0, or 1
 * when singular. */
static int lu_solve(cplx *A, size_t n, cplx *b, size_t nrhs)
{
    for (size_t k = 0; k < n; k++) {
        size_t piv = k;
        double best = cabs(A[k * n + k]);
        for (size_t i = k + 1; i < n; i++) {
            double a = cabs(A[i * n + k]);
            if (a > best) { best = a; piv = i; }
        }
        if (!(best > 0.0)) return 1;
        if (piv != k) {
            for (size_t j = 0; j < n; j++) {
                cplx t = A[k * n + j]; A[k * n + j] = A[piv * n + j]; A[piv * n + j] = t;
            }
            for (size_t r = 0; r < nrhs; r++) {
                cplx t = b[k * nrhs + r]; b[k * nrhs + r] = b[piv * nrhs + r]; b[piv * nrhs + r] = t;
            }
        }
        cplx inv = 1.0 / A[k * n + k];
        for (size_t i = k + 1; i < n; i++) {
            cplx f = A[i * n + k] * inv;
            if (f == 0.0) continue;
            A[i * n + k] = f;
            for (size_t j = k + 1; j < n; j++) A[i * n + j] -= f * A[k * n + j];
            for (size_t r = 0; r < nrhs; r++) b[i * nrhs + r] -= f * b[k * nrhs + r];
        }
    }
    for (size_t ii = n; ii-- > 0;) {
        for (size_t r = 0; r < nrhs; r++) {
            cplx acc = b[ii * nrhs + r];
            for (size_t j = ii + 1; j < n; j++) acc -= A[ii * n + j] * b[j * nrhs + r];
            b[ii * nrhs + r] = acc / A[ii * n + ii];
        }
    }
    return 0;
}

typedef struct work {
    size_t n;
    cplx *V;    /* n x n: potential at collocation i of unit source on j (+ mirror) */
    cplx *M;    /* n x n: system matrix */
    cplx *rhs;  /* n x 2 */
    gpt *pc;    /* panel midpoints = collocation points (with k-node and mode arrays) */
    gpt *pg;    /* source Gauss points, n * NG (mode arrays only) */
    double *buf;
    double *jm; /* finite depth: 2 (mirror) x 3 (J, dJ/dy, dJ/dz at the collocation point) x n x n */
    e1tab tab;
} work;

static void work_free(work *wk)
{
    free(wk->V);
    free(wk->M);
    free(wk->rhs);
    free(wk->pc);
    free(wk->pg);
    free(wk->buf);
    free(wk->jm);
    free(wk->tab.done);
    free(wk->tab.c);
    free(wk->tab.g0);
}

static int check_common(const fw_section2d *s, double omega_e, double depth_m, double rho,
                        double g, fw_error *err)
{
    if (!s) return fw_error_set(err, FW_EINVAL, "section", "section is NULL");
    if (!(omega_e > 0.0) || !isfinite(omega_e))
        return fw_error_set(err, FW_EINVAL, "omega_e", "omega_e must be finite and > 0, got %g",
                            omega_e);
    if (!(rho > 0.0) || !isfinite(rho))
        return fw_error_set(err, FW_EINVAL, "rho", "rho must be finite and > 0, got %g", rho);
    if (!(g > 0.0) || !isfinite(g))
        return fw_error_set(err, FW_EINVAL, "g", "g must be finite and > 0, got %g", g);
    if (isnan(depth_m) || !(depth_m > s->draft))
        return fw_error_set(err, FW_EDOMAIN, "depth_m",
                            "depth_m must exceed the section draft %g m, got %g", s->draft,
                            depth_m);
    return FW_OK;
}

/* Build the system at K = omega^2/g, depth h; fills wk->V and wk->M. */
static int assemble(const fw_section2d *s, const gctx *c, work *wk, fw_error *err)
{
    size_t N = s->n, NP = s->np;
    wk->n = N;
    size_t nj = c->deep ? 0 : (size_t)c->nj, nm = c->deep ? 0 : (size_t)c->nm;
    wk->V = malloc(N * N * sizeof *wk->V);
    wk->M = malloc(N * N * sizeof *wk->M);
    wk->rhs = malloc(2 * N * sizeof *wk->rhs);
    wk->pc = malloc(N * sizeof *wk->pc);
    wk->pg = malloc(N * NG * sizeof *wk->pg);
    wk->buf = malloc((N * (4 * nj + 2 * nm) + N * NG * 2 * nm + 1) * sizeof *wk->buf);
    if (!wk->V || !wk->M || !wk->rhs || !wk->pc || !wk->pg || !wk->buf)
        return fw_error_set(err, FW_ENOMEM, NULL, "section2d: out of memory");
    /* the E1 lattice is needed only where |w| = K |(v, Y)| can exceed 2.5 */
    if (c->K * hypot(2.0 * s->draft, s->beam) > 2.5) {
        size_t nn = (size_t)E1_DIM * E1_DIM;
        wk->tab.done = calloc(nn, 1);
        wk->tab.c = malloc(nn * (E1_NT + 1) * sizeof *wk->tab.c);
        wk->tab.g0 = malloc(nn * sizeof *wk->tab.g0);
        if (!wk->tab.done || !wk->tab.c || !wk->tab.g0) {
            free(wk->tab.done); free(wk->tab.c); free(wk->tab.g0);
            memset(&wk->tab, 0, sizeof wk->tab); /* fall back to direct evaluation */
        }
    }
    double *bp = wk->buf;
    for (size_t i = 0; i < N; i++) {
        pt_init(c, &wk->pc[i], s->p[i].ym, s->p[i].zm, nj ? bp : NULL, nm ? bp + 4 * nj : NULL);
        bp += 4 * nj + 2 * nm;
    }
    for (size_t i = 0; i < N * NG; i++) {
        pt_init(c, &wk->pg[i], s->p[i / NG].gy[i % NG], s->p[i / NG].gz[i % NG], NULL,
                nm ? bp : NULL);
        bp += 2 * nm;
    }
    double h = c->h;
    e1tab *tab = wk->tab.c ? &wk->tab : NULL;
    if (!c->deep) {
        /* J between panel midpoints, for the pairs that may be "near"; by
         * reciprocity one evaluation serves (i, j) and (j, i) */
        wk->jm = malloc(6 * N * N * sizeof *wk->jm);
        if (!wk->jm) return fw_error_set(err, FW_ENOMEM, NULL, "section2d: out of memory");
        double lmax = 0.0;
        for (size_t j = 0; j < N; j++) lmax = fmax(lmax, s->p[j].len);
        for (int im = 0; im < 2; im++) {
            double sg = im ? -1.0 : 1.0;
            double *Jv = wk->jm + (size_t)(3 * im) * N * N, *Jy = Jv + N * N, *Jz = Jy + N * N;
            for (size_t i = 0; i < N; i++)
                for (size_t j = i; j < N; j++) {
                    if (fabs(s->p[i].ym - sg * s->p[j].ym) >= SERIES_Y * h + lmax) continue;
                    double o[4];
                    green_j(c, &wk->pc[i], &wk->pc[j], sg, o);
                    Jv[i * N + j] = Jv[j * N + i] = o[0];
                    Jy[i * N + j] = o[1];
                    Jz[i * N + j] = o[2];
                    Jy[j * N + i] = -sg * o[1];
                    Jz[j * N + i] = o[3];
                }
        }
    }
    for (size_t i = 0; i < N; i++) {
        const panel *pi = &s->p[i];
        const gpt *pp = &wk->pc[i];
        for (size_t j = 0; j < N; j++) {
            const panel *pj = &s->p[j];
            cplx val = 0.0, dn = 0.0;
            for (int im = 0; im < 2; im++) {
                double sg = im ? -1.0 : 1.0;
                double e1 = pi->ym - sg * pj->y1, e2 = pi->ym - sg * pj->y2;
                double ymin = (e1 * e2 <= 0.0) ? 0.0 : fmin(fabs(e1), fabs(e2));
                cplx gsum[3] = {0.0, 0.0, 0.0};
                /* a source panel far from the collocation point (6 panel lengths) and
                 * short against the wave length (K L <= 0.15) and the depth (L <= 0.1 h)
                 * takes the midpoint rule for its smooth part (relative error
                 * (L/d)^2/24 <= 1.2e-3 of that panel's contribution), else 2 Gauss points */
                double dmy = pi->ym - sg * pj->ym, dmz = pi->zm - pj->zm;
                int one = dmy * dmy + dmz * dmz >= 36.0 * pj->len * pj->len &&
                          c->K * pj->len <= 0.15 && (c->deep || pj->len <= 0.1 * h);
                const gpt *qs = one ? &wk->pc[j] : &wk->pg[j * NG];
                int nq = one ? 1 : NG;
                if (!c->deep && ymin >= SERIES_Y * h) {
                    for (int g = 0; g < nq; g++) {
                        cplx o[3];
                        green_series(c, pp, &qs[g], sg, o);
                        double wq = one ? pj->len : pj->gw[g];
                        for (int t = 0; t < 3; t++) gsum[t] += wq * o[t];
                    }
                } else {
                    for (int g = 0; g < nq; g++) {
                        cplx o[3];
                        green_e1part(c, tab, pp, &qs[g], sg, o);
                        double wq = one ? pj->len : pj->gw[g];
                        for (int t = 0; t < 3; t++) gsum[t] += wq * o[t];
                    }
                    size_t jj = j + (im ? N : 0);
                    gsum[0] += s->lv[i * 2 * N + jj];
                    double ldn = s->ld[i * 2 * N + jj];
                    if (!c->deep) {
                        /* J is smooth on the scale h: midpoint rule */
                        const double *Jm = wk->jm + (size_t)(3 * im) * N * N + i * N + j;
                        for (int t = 0; t < 3; t++) gsum[t] += pj->len * Jm[(size_t)t * N * N];
                        double v3, gy3, gz3;
                        log_panel(pi->ym, pi->zm, sg * pj->y1, -2.0 * h - pj->z1, sg * pj->y2,
                                  -2.0 * h - pj->z2, &v3, &gy3, &gz3);
                        gsum[0] += v3;
                        ldn += pi->ny * gy3 + pi->nz * gz3;
                    }
                    /* normal derivative: the analytic part enters directly */
                    dn += ldn;
                }
                val += gsum[0];
                dn += pi->ny * gsum[1] + pi->nz * gsum[2];
            }
            wk->V[i * N + j] = val;
            /* lid rows: dphi/dz = 0 just below the lid, i.e. K phi - 2 pi sigma = 0 */
            wk->M[i * N + j] = i < NP ? dn : c->K * val - (i == j ? 2.0 * FW_PI : 0.0);
        }
    }
    return FW_OK;
}

/* Horizontal/vertical wave functions of the incident wave at depth h:
 * ch = cosh k(z+h)/cosh kh, sh = sinh k(z+h)/cosh kh (deep: e^{kz}). */
static void wave_ratio(double k, double h, double z, double *ch, double *sh)
{
    if (!isfinite(h)) {
        *ch = *sh = exp(k * z);
        return;
    }
    double a = exp(k * z), b = exp(-k * (z + 2.0 * h)), d = 1.0 + exp(-2.0 * k * h);
    *ch = (a + b) / d;
    *sh = (a - b) / d;
}

static int check_wave(const fw_section2d_wave *wave, fw_error *err)
{
    if (!(wave->omega_rad_s > 0.0) || !isfinite(wave->omega_rad_s))
        return fw_error_set(err, FW_EINVAL, "omega_rad_s", "wave omega_rad_s must be > 0, got %g",
                            wave->omega_rad_s);
    if (!(wave->k_rad_m > 0.0) || !isfinite(wave->k_rad_m))
        return fw_error_set(err, FW_EINVAL, "k_rad_m", "wave k_rad_m must be > 0, got %g",
                            wave->k_rad_m);
    if (!isfinite(wave->heading_rad))
        return fw_error_set(err, FW_EINVAL, "heading_rad", "wave heading_rad must be finite, got %g",
                            wave->heading_rad);
    return FW_OK;
}

int fw_section2d_solve(const fw_section2d *s, double omega_e, double depth_m, double rho,
                       double g, const fw_section2d_wave *wave, fw_section2d_hydro *out,
                       fw_error *err)
{
    int st = check_common(s, omega_e, depth_m, rho, g, err);
    if (st) return st;
    if (!out) return fw_error_set(err, FW_EINVAL, "out", "out is NULL");
    if (wave && (st = check_wave(wave, err))) return st;
    double K = omega_e * omega_e / g;
    gctx c;
    ctx_init(&c, K, depth_m);
    work wk = {0};
    st = assemble(s, &c, &wk, err);
    if (st) { work_free(&wk); return st; }
    size_t N = s->n, NP = s->np;
    for (size_t i = 0; i < N; i++) wk.rhs[i] = i < NP ? s->p[i].nz : 0.0;
    if (lu_solve(wk.M, N, wk.rhs, 1)) {
        work_free(&wk);
        return fw_error_set(err, FW_ERANGE, "omega_e", "section2d: singular system at omega_e = %g",
                            omega_e);
    }
    const cplx *sig = wk.rhs;
    /* psi3 at body collocation points, a33, b33 */
    cplx *psi = wk.M; /* reuse */
    cplx sum = 0.0;
    for (size_t i = 0; i < NP; i++) {
        cplx acc = 0.0;
        for (size_t j = 0; j < N; j++) acc += wk.V[i * N + j] * sig[j];
        psi[i] = acc;
        sum += acc * s->p[i].nz * s->p[i].len;
    }
    sum *= 2.0; /* both halves */
    memset(out, 0, sizeof *out);
    out->a33 = -rho * creal(sum);
    out->b33 = omega_e * rho * cimag(sum);
    /* far-field amplitude: psi -> i 2 pi E0(z)/D0 e^{-i k0 |y|} H, H = sum sigma int E0 2 cos k0 eta */
    {
        static const double gx4[4] = {-0.86113631159405257522, -0.33998104358485626480,
                                      0.33998104358485626480, 0.86113631159405257522};
        static const double gw4[4] = {0.34785484513745385737, 0.65214515486254614263,
                                      0.65214515486254614263, 0.34785484513745385737};
        double k0 = c.k0;
        cplx H = 0.0;
        for (size_t j = 0; j < N; j++) {
            const panel *pj = &s->p[j];
            double acc = 0.0;
            for (int q = 0; q < NGX; q++) {
                double t = 0.5 * (1.0 + gx4[q]);
                double yy = pj->y1 + t * (pj->y2 - pj->y1), zz = pj->z1 + t * (pj->z2 - pj->z1);
                double E0 = c.deep ? exp(k0 * zz) : exp(k0 * zz) + exp(-k0 * (zz + 2.0 * depth_m));
                acc += 0.5 * gw4[q] * pj->len * E0 * 2.0 * cos(k0 * yy);
            }
            H += sig[j] * acc;
        }
        double E00 = c.deep ? 1.0 : 1.0 + c.E2k0;
        out->wave_amp = K * 2.0 * FW_PI / c.D0 * E00 * cabs(H);

        if (wave) {
            double om = wave->omega_rad_s, k = wave->k_rad_m, sb = sin(wave->heading_rad);
            double h = depth_m;
            double e2 = isfinite(h) ? exp(-2.0 * k * h) : 0.0;
            double dsh = isfinite(h) ? -expm1(-2.0 * k * h) : 1.0; /* 1 - e^{-2kh} */
            cplx fk = 0.0, fd = 0.0;
            for (size_t j = 0; j < NP; j++) {
                const panel *pj = &s->p[j];
                cplx afk = 0.0, afd = 0.0;
                for (int q = 0; q < NGX; q++) {
                    double t = 0.5 * (1.0 + gx4[q]);
                    double yy = pj->y1 + t * (pj->y2 - pj->y1), zz = pj->z1 + t * (pj->z2 - pj->z1);
                    double wq = 0.5 * gw4[q] * pj->len;
                    double a = exp(k * zz), b = isfinite(h) ? exp(-k * (zz + 2.0 * h)) : 0.0;
                    double chc = (a + b) / (1.0 + e2); /* cosh k(z+h)/cosh kh */
                    double chs = (a + b) / dsh;        /* cosh k(z+h)/sinh kh */
                    double shs = (a - b) / dsh;        /* sinh k(z+h)/sinh kh */
                    cplx es = cexp(-I * k * yy * sb), ep = cexp(I * k * yy * sb);
                    /* starboard (n2, y) and port (-n2, -y) */
                    afk += wq * pj->nz * chc * (es + ep);
                    afd += wq * ((pj->ny * sb * chs + I * pj->nz * shs) * es +
                                 (-pj->ny * sb * chs + I * pj->nz * shs) * ep);
                }
                fk += afk;
                fd += psi[j] * afd;
            }
            fk *= -rho * g;
            fd *= -I * omega_e * rho * om;
            out->f_fk = from_c(fk);
            out->f_d = from_c(fd);
        }
    }
    if (isfinite(depth_m)) {
        double gap = depth_m - s->draft;
        for (size_t i = 0; i < NP; i++) {
            const panel *pi = &s->p[i];
            if (fmin(pi->z1, pi->z2) <= -s->draft + pi->len && pi->len > gap) {
                out->flags |= FW_SECTION2D_COARSE_GAP;
                break;
            }
        }
    }
    if (s->no_lid) {
        /* irregular frequencies of the equivalent rectangle, n = 1..3 */
        double teq = s->area / s->beam;
        for (int nn = 1; nn <= 3; nn++) {
            double Kn = (nn * FW_PI / s->beam) / tanh(nn * FW_PI * teq / s->beam);
            if (fabs(K / Kn - 1.0) < 0.05) out->flags |= FW_SECTION2D_NEAR_IRREGULAR;
        }
    }
    work_free(&wk);
    return FW_OK;
}

int fw_section2d_diffraction_direct_(const fw_section2d *s, double depth_m, double rho, double g,
                                     const fw_section2d_wave *wave, fw_complex *f_d,
                                     fw_error *err)
{
    if (!wave || !f_d) return fw_error_set(err, FW_EINVAL, "wave", "wave/f_d is NULL");
    int st = check_wave(wave, err);
    if (st) return st;
    double om = wave->omega_rad_s;
    st = check_common(s, om, depth_m, rho, g, err);
    if (st) return st;
    gctx c;
    ctx_init(&c, om * om / g, depth_m);
    work wk = {0};
    st = assemble(s, &c, &wk, err);
    if (st) { work_free(&wk); return st; }
    size_t N = s->n, NP = s->np;
    double k = wave->k_rad_m, sb = sin(wave->heading_rad);
    /* symmetric part of phi0: (i g/om) ch(z) cos(k y sin b); rhs = -dphi0/dn */
    for (size_t i = 0; i < N; i++) {
        if (i >= NP) { wk.rhs[i] = 0.0; continue; }
        const panel *pi = &s->p[i];
        double ch, sh;
        wave_ratio(k, depth_m, pi->zm, &ch, &sh);
        double cyy = cos(k * pi->ym * sb), syy = sin(k * pi->ym * sb);
        cplx dphidy = (I * g / om) * ch * (-k * sb * syy);
        cplx dphidz = (I * g / om) * k * sh * cyy;
        wk.rhs[i] = -(pi->ny * dphidy + pi->nz * dphidz);
    }
    if (lu_solve(wk.M, N, wk.rhs, 1)) {
        work_free(&wk);
        return fw_error_set(err, FW_ERANGE, "omega_rad_s", "section2d: singular system");
    }
    cplx sum = 0.0;
    for (size_t i = 0; i < NP; i++) {
        cplx acc = 0.0;
        for (size_t j = 0; j < N; j++) acc += wk.V[i * N + j] * wk.rhs[j];
        sum += acc * s->p[i].nz * s->p[i].len;
    }
    *f_d = from_c(2.0 * I * om * rho * sum);
    work_free(&wk);
    return FW_OK;
}

int fw_section2d_green_(double K, double h, double y, double z, double eta, double zeta,
                        int form, fw_complex out[3])
{
    if (!(K > 0.0) || !(h > 0.0) || z > 0.0 || zeta > 0.0 || (isfinite(h) && (z < -h || zeta < -h)))
        return FW_EINVAL;
    gctx *c = malloc(sizeof *c);
    double *buf = malloc(2 * (4 * NJ_MAX + 2 * NM_MAX) * sizeof *buf);
    if (!c || !buf) {
        free(c);
        free(buf);
        return FW_ENOMEM;
    }
    ctx_init(c, K, h);
    gpt pp[2];
    size_t stride = 4 * (size_t)c->nj + 2 * (size_t)c->nm;
    pt_init(c, &pp[0], y, z, buf, buf + 4 * c->nj);
    pt_init(c, &pp[1], eta, zeta, buf + stride, buf + stride + 4 * c->nj);
    cplx o[3];
    int series = !c->deep && (form == FW_S2D_GREEN_SERIES ||
                              (form == FW_S2D_GREEN_AUTO && fabs(y - eta) >= SERIES_Y * h));
    if (series) {
        green_series(c, &pp[0], &pp[1], 1.0, o);
    } else {
        green_e1part(c, NULL, &pp[0], &pp[1], 1.0, o);
        if (!c->deep) {
            double oj[4];
            green_j(c, &pp[0], &pp[1], 1.0, oj);
            for (int t = 0; t < 3; t++) o[t] += oj[t];
        }
        double ry = y - eta;
        double r = hypot(ry, z - zeta), r1 = hypot(ry, z + zeta);
        o[0] += log(r) + log(r1);
        o[1] += ry / (r * r) + ry / (r1 * r1);
        o[2] += (z - zeta) / (r * r) + (z + zeta) / (r1 * r1);
        if (!c->deep) {
            double r2 = hypot(ry, z + 2.0 * h + zeta);
            o[0] += log(r2);
            o[1] += ry / (r2 * r2);
            o[2] += (z + 2.0 * h + zeta) / (r2 * r2);
        }
    }
    free(c);
    free(buf);
    for (int t = 0; t < 3; t++) out[t] = from_c(o[t]);
    return FW_OK;
}

int fw_section2d_e1_(double wr, double wi, int fast, fw_complex out[2])
{
    if (!(wi >= 0.0) || !isfinite(wr) || !isfinite(wi) || (wr == 0.0 && wi == 0.0)) return FW_EINVAL;
    cplx w = wr + I * wi, f, g;
    if (fast) {
        e1tab t;
        size_t nn = (size_t)E1_DIM * E1_DIM;
        t.done = calloc(nn, 1);
        t.c = malloc(nn * (E1_NT + 1) * sizeof *t.c);
        t.g0 = malloc(nn * sizeof *t.g0);
        if (!t.done || !t.c || !t.g0) {
            free(t.done); free(t.c); free(t.g0);
            return FW_ENOMEM;
        }
        e1_fast(&t, w, &f, &g);
        free(t.done); free(t.c); free(t.g0);
    } else {
        expint_e1(w, &f, &g);
    }
    out[0] = from_c(f);
    out[1] = from_c(g);
    return FW_OK;
}
