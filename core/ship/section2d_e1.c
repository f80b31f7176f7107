/*
 * section2d_e1.c — the exponential integral of the 2-D section solver: f = e^w E1(w) and
 * g = f + ln w for Im w >= 0 (reference series / asymptotic evaluation, the solver's fast path
 * by a power series and a lattice of Taylor expansions). Formulas: docs/strip_section.md.
 */
#include <complex.h>
#include <math.h>
#include <stdlib.h>

#include "section2d_internal.h"

#define S2D_EULER 0.57721566490153286061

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

void s2d_e1_fast(e1tab *t, cplx w, cplx *f, cplx *g)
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
        s2d_e1_fast(&t, w, &f, &g);
        free(t.done); free(t.c); free(t.g0);
    } else {
        expint_e1(w, &f, &g);
    }
    out[0] = s2d_from_c(f);
    out[1] = s2d_from_c(g);
    return FW_OK;
}
