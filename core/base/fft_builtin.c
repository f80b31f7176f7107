/*
 * fft_builtin.c — fairway's own FFT (always compiled; the only back end of the
 * wasm build).
 *
 * Complex transforms of length n use a mixed-radix Stockham autosort
 * decimation-in-frequency algorithm: n = r_1 r_2 ... r_S, one pass per radix,
 * ping-ponging between the output array and a scratch array, results in natural
 * order. Radices 2, 3, 4 and 5 have specialised butterflies, odd primes up to
 * FW_FFT_BUILTIN_GENERIC_MAX a generic O(r^2) butterfly, and any larger prime
 * factor p is a pass whose p-point DFTs are done by Bluestein's chirp-z
 * algorithm (a circular convolution of length M >= 2p-1, M = 2^a 3^b 5^c).
 *
 * Stage with radix r, "span" L = r m and stride s (s = product of the earlier
 * radices, n = L s), reading x and writing y:
 *   y[q + s (r p + u)] = w_L^{p u} * sum_t x[q + s (p + t m)] w_r^{t u}
 * for p < m, q < s, u < r, with w_N = exp(-2 pi i / N). The next stage works on
 * the m-point sequences (q + s u) + (s r) p, so the output ends up in natural
 * order. Inverse transforms use the conjugate twiddles and roots.
 *
 * Twiddles w_N^k are computed per index from cos/sin of an argument reduced to
 * [0, pi/4] in integer arithmetic (no recurrences). The Bluestein chirp
 * exp(-i pi k^2 / p) takes k^2 mod 2p in integer arithmetic.
 *
 * Real transforms of even n use the half-length complex transform of
 * z_j = x_{2j} + i x_{2j+1} and one O(n) post-/pre-processing pass; odd n use
 * the full-length complex transform.
 *
 * All tables live in the plan; execution only reads the plan, so one plan can
 * be executed from several threads at once.
 */
#include "fft_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

_Static_assert(sizeof(fw_complex) == 2 * sizeof(double),
               "fw_complex must be two packed doubles");

#if defined(__GNUC__) || defined(__clang__)
#define FWB_INLINE static inline __attribute__((always_inline))
#else
#define FWB_INLINE static inline
#endif

#define FWB_MAX_STAGES 64
#define FWB_GENERIC_MAX FW_FFT_BUILTIN_GENERIC_MAX
#define FWB_QUARTER_PI (FW_PI / 4.0)

/* Largest n accepted: keeps 8 k and table sizes far from overflow. */
#define FWB_N_MAX ((size_t)1 << (sizeof(size_t) >= 8 ? 56 : 26))

typedef unsigned long long fwb_u64;

enum fwb_kind { FWB_R2, FWB_R3, FWB_R4, FWB_R5, FWB_GEN, FWB_BLUE };

typedef struct fwb_cplan fwb_cplan;

/* Bluestein p-point DFT through a length-M circular convolution. */
typedef struct fwb_blue {
    size_t p, M;
    double *chirp;  /* p complex: exp(-i pi k^2 / p) */
    double *filt;   /* M complex: DFT_M(b) / M, b_t = conj(chirp_|t|) circularly */
    fwb_cplan *sub; /* length M (2^a 3^b 5^c, no Bluestein stage) */
} fwb_blue;

typedef struct fwb_stage {
    int kind;
    size_t r, m, s;
    double *tw;     /* m (r-1) complex: tw[p (r-1) + u - 1] = w_{rm}^{p u} */
    double *roots;  /* FWB_GEN: r complex w_r^k */
    fwb_blue *blue; /* FWB_BLUE */
} fwb_stage;

struct fwb_cplan {
    size_t n;
    size_t nstages;
    size_t extra; /* complex scratch needed beyond the n-element ping-pong buffer */
    fwb_stage st[FWB_MAX_STAGES];
};

struct fw_fft_builtin {
    size_t n;
    fwb_cplan *c;    /* length n */
    fwb_cplan *half; /* length n/2, even n only */
    double *rtw;     /* n/2 complex w_n^k, even n only */
    size_t scratch;  /* fw_complex elements */
};

/* ------------------------------------------------------------------------ */
/* Twiddles                                                                  */

/* exp(-2 pi i k / N) = (*re) + i (*im), accurate to about an ulp.
 * Requires N >= 1 and N < 2^61. */
static void fwb_expi(fwb_u64 k, fwb_u64 N, double *re, double *im)
{
    fwb_u64 k8, oct, rem;
    unsigned q;
    double phi, c, s, ct, st;

    k %= N;
    k8 = 8 * k; /* angle = (pi/4) (oct + rem/N) */
    oct = k8 / N;
    rem = k8 % N;
    if (oct & 1) { /* theta = q pi/2 - phi */
        phi = FWB_QUARTER_PI * ((double)(N - rem) / (double)N);
        q = (unsigned)((oct + 1) / 2);
        c = cos(phi);
        s = -sin(phi);
    } else { /* theta = q pi/2 + phi */
        phi = FWB_QUARTER_PI * ((double)rem / (double)N);
        q = (unsigned)(oct / 2);
        c = cos(phi);
        s = sin(phi);
    }
    switch (q & 3u) {
    case 0: ct = c; st = s; break;
    case 1: ct = -s; st = c; break;
    case 2: ct = -c; st = -s; break;
    default: ct = s; st = -c; break;
    }
    *re = ct;
    *im = -st;
}

/* ------------------------------------------------------------------------ */
/* Butterfly passes. x and y are distinct arrays of n complex (2n doubles).  */

#define FWB_LD(ptr, i, vr, vi) do { (vr) = (ptr)[2 * (i)]; (vi) = (ptr)[2 * (i) + 1]; } while (0)
#define FWB_ST(ptr, i, vr, vi) do { (ptr)[2 * (i)] = (vr); (ptr)[2 * (i) + 1] = (vi); } while (0)
/* store (vr + i vi) * (wr + i wi) */
#define FWB_STW(ptr, i, vr, vi, wr, wi) \
    FWB_ST(ptr, i, (vr) * (wr) - (vi) * (wi), (vr) * (wi) + (vi) * (wr))

/* Twiddle u (1-based) of row p for radix r, conjugated for inverse. */
#define FWB_TWR(tw, r, p, u) ((tw)[2 * ((p) * ((r) - 1) + (u) - 1)])
#define FWB_TWI(tw, r, p, u, inv) ((inv) ? -(tw)[2 * ((p) * ((r) - 1) + (u) - 1) + 1] \
                                     : (tw)[2 * ((p) * ((r) - 1) + (u) - 1) + 1])

FWB_INLINE void fwb_r2_block(const double *restrict x, double *restrict y,
                             const double *restrict tw, size_t p0, size_t p1,
                             size_t m, size_t s, const int inv, const int notw)
{
    size_t p, q;
    for (p = p0; p < p1; p++) {
        const double *x0 = x + 2 * s * p, *x1 = x + 2 * s * (p + m);
        double *y0 = y + 4 * s * p, *y1 = y0 + 2 * s;
        double w1r = 1.0, w1i = 0.0;
        if (!notw) {
            w1r = FWB_TWR(tw, 2, p, 1);
            w1i = FWB_TWI(tw, 2, p, 1, inv);
        }
        for (q = 0; q < s; q++) {
            double ar, ai, br, bi;
            FWB_LD(x0, q, ar, ai);
            FWB_LD(x1, q, br, bi);
            FWB_ST(y0, q, ar + br, ai + bi);
            if (notw) FWB_ST(y1, q, ar - br, ai - bi);
            else FWB_STW(y1, q, ar - br, ai - bi, w1r, w1i);
        }
    }
}

static void fwb_r2_pass(const fwb_stage *st, const double *restrict x,
                        double *restrict y, int inv)
{
    size_t m = st->m, s = st->s;
    if (inv) {
        fwb_r2_block(x, y, st->tw, 0, 1, m, s, 1, 1);
        fwb_r2_block(x, y, st->tw, 1, m, m, s, 1, 0);
    } else {
        fwb_r2_block(x, y, st->tw, 0, 1, m, s, 0, 1);
        fwb_r2_block(x, y, st->tw, 1, m, m, s, 0, 0);
    }
}

FWB_INLINE void fwb_r4_bfly(const double *restrict x0, const double *restrict x1,
                            const double *restrict x2, const double *restrict x3,
                            double *restrict y0, double *restrict y1,
                            double *restrict y2, double *restrict y3, size_t q,
                            double w1r, double w1i, double w2r, double w2i,
                            double w3r, double w3i, const int inv, const int notw)
{
    double a0r, a0i, a1r, a1i, a2r, a2i, a3r, a3i;
    double t0r, t0i, t1r, t1i, t2r, t2i, t3r, t3i;
    double b1r, b1i, b3r, b3i;
    FWB_LD(x0, q, a0r, a0i);
    FWB_LD(x1, q, a1r, a1i);
    FWB_LD(x2, q, a2r, a2i);
    FWB_LD(x3, q, a3r, a3i);
    t0r = a0r + a2r; t0i = a0i + a2i;
    t1r = a0r - a2r; t1i = a0i - a2i;
    t2r = a1r + a3r; t2i = a1i + a3i;
    t3r = a1r - a3r; t3i = a1i - a3i;
    if (!inv) { /* b1 = t1 - i t3, b3 = t1 + i t3 */
        b1r = t1r + t3i; b1i = t1i - t3r;
        b3r = t1r - t3i; b3i = t1i + t3r;
    } else {
        b1r = t1r - t3i; b1i = t1i + t3r;
        b3r = t1r + t3i; b3i = t1i - t3r;
    }
    FWB_ST(y0, q, t0r + t2r, t0i + t2i);
    if (notw) {
        FWB_ST(y1, q, b1r, b1i);
        FWB_ST(y2, q, t0r - t2r, t0i - t2i);
        FWB_ST(y3, q, b3r, b3i);
    } else {
        FWB_STW(y1, q, b1r, b1i, w1r, w1i);
        FWB_STW(y2, q, t0r - t2r, t0i - t2i, w2r, w2i);
        FWB_STW(y3, q, b3r, b3i, w3r, w3i);
    }
}

FWB_INLINE void fwb_r4_block(const double *restrict x, double *restrict y,
                             const double *restrict tw, size_t p0, size_t p1,
                             size_t m, size_t s, const int inv, const int notw)
{
    size_t p, q;
    const size_t d = 2 * s * m;
    if (s == 1) {
        /* first pass: rows are single butterflies */
        for (p = p0; p < p1; p++) {
            double w1r = 1.0, w1i = 0.0, w2r = 1.0, w2i = 0.0, w3r = 1.0, w3i = 0.0;
            const double *x0 = x + 2 * p;
            double *y0 = y + 8 * p;
            if (!notw) {
                w1r = FWB_TWR(tw, 4, p, 1); w1i = FWB_TWI(tw, 4, p, 1, inv);
                w2r = FWB_TWR(tw, 4, p, 2); w2i = FWB_TWI(tw, 4, p, 2, inv);
                w3r = FWB_TWR(tw, 4, p, 3); w3i = FWB_TWI(tw, 4, p, 3, inv);
            }
            fwb_r4_bfly(x0, x0 + d, x0 + 2 * d, x0 + 3 * d, y0, y0 + 2, y0 + 4, y0 + 6,
                        0, w1r, w1i, w2r, w2i, w3r, w3i, inv, notw);
        }
        return;
    }
    for (p = p0; p < p1; p++) {
        double w1r = 1.0, w1i = 0.0, w2r = 1.0, w2i = 0.0, w3r = 1.0, w3i = 0.0;
        const double *x0 = x + 2 * s * p;
        double *y0 = y + 8 * s * p;
        if (!notw) {
            w1r = FWB_TWR(tw, 4, p, 1); w1i = FWB_TWI(tw, 4, p, 1, inv);
            w2r = FWB_TWR(tw, 4, p, 2); w2i = FWB_TWI(tw, 4, p, 2, inv);
            w3r = FWB_TWR(tw, 4, p, 3); w3i = FWB_TWI(tw, 4, p, 3, inv);
        }
        for (q = 0; q < s; q++)
            fwb_r4_bfly(x0, x0 + d, x0 + 2 * d, x0 + 3 * d, y0, y0 + 2 * s,
                        y0 + 4 * s, y0 + 6 * s, q, w1r, w1i, w2r, w2i, w3r, w3i,
                        inv, notw);
    }
}

static void fwb_r4_pass(const fwb_stage *st, const double *restrict x,
                        double *restrict y, int inv)
{
    size_t m = st->m, s = st->s;
    if (inv) {
        fwb_r4_block(x, y, st->tw, 0, 1, m, s, 1, 1);
        fwb_r4_block(x, y, st->tw, 1, m, m, s, 1, 0);
    } else {
        fwb_r4_block(x, y, st->tw, 0, 1, m, s, 0, 1);
        fwb_r4_block(x, y, st->tw, 1, m, m, s, 0, 0);
    }
}

#define FWB_SIN60 0.866025403784438646763723170752936183 /* sin(2 pi/3) */

FWB_INLINE void fwb_r3_body(const fwb_stage *st, const double *restrict x,
                            double *restrict y, const int inv)
{
    const size_t m = st->m, s = st->s, d = 2 * s * m;
    const double *tw = st->tw;
    const double sn = inv ? FWB_SIN60 : -FWB_SIN60; /* Im w_3 */
    size_t p, q;
    for (p = 0; p < m; p++) {
        const double *x0 = x + 2 * s * p, *x1 = x0 + d, *x2 = x1 + d;
        double *y0 = y + 6 * s * p, *y1 = y0 + 2 * s, *y2 = y1 + 2 * s;
        double w1r = FWB_TWR(tw, 3, p, 1), w1i = FWB_TWI(tw, 3, p, 1, inv);
        double w2r = FWB_TWR(tw, 3, p, 2), w2i = FWB_TWI(tw, 3, p, 2, inv);
        for (q = 0; q < s; q++) {
            double a0r, a0i, a1r, a1i, a2r, a2i, tr, ti, dr, di, mr, mi;
            FWB_LD(x0, q, a0r, a0i);
            FWB_LD(x1, q, a1r, a1i);
            FWB_LD(x2, q, a2r, a2i);
            tr = a1r + a2r; ti = a1i + a2i;
            dr = sn * (a1r - a2r); di = sn * (a1i - a2i);
            mr = a0r - 0.5 * tr; mi = a0i - 0.5 * ti;
            FWB_ST(y0, q, a0r + tr, a0i + ti);
            /* b1 = m + i sn d, b2 = m - i sn d */
            FWB_STW(y1, q, mr - di, mi + dr, w1r, w1i);
            FWB_STW(y2, q, mr + di, mi - dr, w2r, w2i);
        }
    }
}

static void fwb_r3_pass(const fwb_stage *st, const double *restrict x,
                        double *restrict y, int inv)
{
    if (inv) fwb_r3_body(st, x, y, 1);
    else fwb_r3_body(st, x, y, 0);
}

#define FWB_C1_5 0.309016994374947424102293417182819059  /* cos(2 pi/5) */
#define FWB_C2_5 -0.809016994374947424102293417182819059 /* cos(4 pi/5) */
#define FWB_S1_5 0.951056516295153572116439333379382143  /* sin(2 pi/5) */
#define FWB_S2_5 0.587785252292473129168705954639072769  /* sin(4 pi/5) */

FWB_INLINE void fwb_r5_body(const fwb_stage *st, const double *restrict x,
                            double *restrict y, const int inv)
{
    const size_t m = st->m, s = st->s, d = 2 * s * m;
    const double *tw = st->tw;
    const double s1 = inv ? -FWB_S1_5 : FWB_S1_5, s2 = inv ? -FWB_S2_5 : FWB_S2_5;
    size_t p, q;
    for (p = 0; p < m; p++) {
        const double *x0 = x + 2 * s * p, *x1 = x0 + d, *x2 = x1 + d, *x3 = x2 + d,
                     *x4 = x3 + d;
        double *y0 = y + 10 * s * p, *y1 = y0 + 2 * s, *y2 = y1 + 2 * s,
               *y3 = y2 + 2 * s, *y4 = y3 + 2 * s;
        double w1r = FWB_TWR(tw, 5, p, 1), w1i = FWB_TWI(tw, 5, p, 1, inv);
        double w2r = FWB_TWR(tw, 5, p, 2), w2i = FWB_TWI(tw, 5, p, 2, inv);
        double w3r = FWB_TWR(tw, 5, p, 3), w3i = FWB_TWI(tw, 5, p, 3, inv);
        double w4r = FWB_TWR(tw, 5, p, 4), w4i = FWB_TWI(tw, 5, p, 4, inv);
        for (q = 0; q < s; q++) {
            double a0r, a0i, a1r, a1i, a2r, a2i, a3r, a3i, a4r, a4i;
            double t1r, t1i, t2r, t2i, d1r, d1i, d2r, d2i;
            double m1r, m1i, m2r, m2i, n1r, n1i, n2r, n2i;
            FWB_LD(x0, q, a0r, a0i);
            FWB_LD(x1, q, a1r, a1i);
            FWB_LD(x2, q, a2r, a2i);
            FWB_LD(x3, q, a3r, a3i);
            FWB_LD(x4, q, a4r, a4i);
            t1r = a1r + a4r; t1i = a1i + a4i;
            t2r = a2r + a3r; t2i = a2i + a3i;
            d1r = a1r - a4r; d1i = a1i - a4i;
            d2r = a2r - a3r; d2i = a2i - a3i;
            m1r = a0r + FWB_C1_5 * t1r + FWB_C2_5 * t2r;
            m1i = a0i + FWB_C1_5 * t1i + FWB_C2_5 * t2i;
            m2r = a0r + FWB_C2_5 * t1r + FWB_C1_5 * t2r;
            m2i = a0i + FWB_C2_5 * t1i + FWB_C1_5 * t2i;
            n1r = s1 * d1r + s2 * d2r; n1i = s1 * d1i + s2 * d2i;
            n2r = s2 * d1r - s1 * d2r; n2i = s2 * d1i - s1 * d2i;
            FWB_ST(y0, q, a0r + t1r + t2r, a0i + t1i + t2i);
            /* b_u = m - i n, b_{5-u} = m + i n */
            FWB_STW(y1, q, m1r + n1i, m1i - n1r, w1r, w1i);
            FWB_STW(y4, q, m1r - n1i, m1i + n1r, w4r, w4i);
            FWB_STW(y2, q, m2r + n2i, m2i - n2r, w2r, w2i);
            FWB_STW(y3, q, m2r - n2i, m2i + n2r, w3r, w3i);
        }
    }
}

static void fwb_r5_pass(const fwb_stage *st, const double *restrict x,
                        double *restrict y, int inv)
{
    if (inv) fwb_r5_body(st, x, y, 1);
    else fwb_r5_body(st, x, y, 0);
}

/* Generic odd radix r <= FWB_GENERIC_MAX, pairing t with r - t. */
static void fwb_gen_pass(const fwb_stage *st, const double *restrict x,
                         double *restrict y, int inv)
{
    const size_t r = st->r, m = st->m, s = st->s, h = (r - 1) / 2, d = 2 * s * m;
    const double *tw = st->tw, *ro = st->roots;
    const double sg = inv ? -1.0 : 1.0;
    double sr[FWB_GENERIC_MAX / 2 + 1], si[FWB_GENERIC_MAX / 2 + 1];
    double dr[FWB_GENERIC_MAX / 2 + 1], di[FWB_GENERIC_MAX / 2 + 1];
    size_t p, q, t, u;
    for (p = 0; p < m; p++) {
        const double *xp = x + 2 * s * p;
        double *yp = y + 2 * s * r * p;
        for (q = 0; q < s; q++) {
            double a0r = xp[2 * q], a0i = xp[2 * q + 1], b0r = a0r, b0i = a0i;
            for (t = 1; t <= h; t++) {
                const double *xa = xp + t * d + 2 * q, *xb = xp + (r - t) * d + 2 * q;
                sr[t] = xa[0] + xb[0]; si[t] = xa[1] + xb[1];
                dr[t] = xa[0] - xb[0]; di[t] = xa[1] - xb[1];
                b0r += sr[t]; b0i += si[t];
            }
            FWB_ST(yp, q, b0r, b0i);
            for (u = 1; u <= h; u++) {
                /* b_u = a0 + sum_t cos(2 pi t u/r) s_t - i sg sum_t sin(2 pi t u/r) d_t */
                double mr = a0r, mi = a0i, nr = 0.0, ni = 0.0, vr, vi, wr, wi;
                size_t idx = 0;
                for (t = 1; t <= h; t++) {
                    double c, sn;
                    idx += u;
                    if (idx >= r) idx -= r;
                    c = ro[2 * idx];
                    sn = -ro[2 * idx + 1]; /* roots hold w_r^k: Im = -sin */
                    mr += c * sr[t]; mi += c * si[t];
                    nr += sn * dr[t]; ni += sn * di[t];
                }
                nr *= sg; ni *= sg;
                vr = mr + ni; vi = mi - nr; /* m - i n */
                wr = FWB_TWR(tw, r, p, u); wi = FWB_TWI(tw, r, p, u, inv);
                FWB_STW(yp, q + s * u, vr, vi, wr, wi);
                vr = mr - ni; vi = mi + nr; /* m + i n */
                wr = FWB_TWR(tw, r, p, r - u); wi = FWB_TWI(tw, r, p, r - u, inv);
                FWB_STW(yp, q + s * (r - u), vr, vi, wr, wi);
            }
        }
    }
}

static void fwb_exec(const fwb_cplan *P, const double *in, double *out, double *work,
                     int inv);

/* Bluestein pass: each of the m s p-point DFTs of the pass by a convolution.
 * work: 2M complex. */
static void fwb_blue_pass(const fwb_stage *st, const double *restrict x,
                          double *restrict y, double *restrict work, int inv)
{
    const fwb_blue *B = st->blue;
    const size_t P = B->p, M = B->M, m = st->m, s = st->s;
    const double *ch = B->chirp, *f = B->filt, *tw = st->tw;
    double *a = work, *w = work + 2 * M;
    size_t p, q, t, k;
    for (p = 0; p < m; p++) {
        for (q = 0; q < s; q++) {
            const double *xq = x + 2 * (q + s * p);
            double *yq = y + 2 * (q + s * P * p);
            /* a_t = x_t chirp_t (forward) or conj(x_t) chirp_t (inverse) */
            for (t = 0; t < P; t++) {
                double xr = xq[2 * s * m * t], xi = xq[2 * s * m * t + 1];
                double cr = ch[2 * t], ci = ch[2 * t + 1];
                if (inv) xi = -xi;
                a[2 * t] = xr * cr - xi * ci;
                a[2 * t + 1] = xr * ci + xi * cr;
            }
            memset(a + 2 * P, 0, 2 * (M - P) * sizeof *a);
            fwb_exec(B->sub, a, a, w, 0);
            for (k = 0; k < M; k++) {
                double ar = a[2 * k], ai = a[2 * k + 1], fr = f[2 * k], fi = f[2 * k + 1];
                a[2 * k] = ar * fr - ai * fi;
                a[2 * k + 1] = ar * fi + ai * fr;
            }
            fwb_exec(B->sub, a, a, w, 1);
            /* X_u = chirp_u a_u, times the pass twiddle; conjugated for inverse */
            for (k = 0; k < P; k++) {
                double ar = a[2 * k], ai = a[2 * k + 1], cr = ch[2 * k], ci = ch[2 * k + 1];
                double vr = ar * cr - ai * ci, vi = ar * ci + ai * cr;
                if (k > 0 && p > 0) {
                    double wr = FWB_TWR(tw, P, p, k), wi = FWB_TWI(tw, P, p, k, 0);
                    double ur = vr * wr - vi * wi;
                    vi = vr * wi + vi * wr;
                    vr = ur;
                }
                yq[2 * s * k] = vr;
                yq[2 * s * k + 1] = inv ? -vi : vi;
            }
        }
    }
}

/* Run the complex plan: in -> out (in == out allowed). work: n + extra complex. */
static void fwb_exec(const fwb_cplan *P, const double *in, double *out, double *work,
                     int inv)
{
    const size_t n = P->n, S = P->nstages;
    const double *src = in;
    size_t i;
    if (S == 0) {
        if (in != out) memcpy(out, in, 2 * n * sizeof *out);
        return;
    }
    if (in == out && (S & 1)) {
        memcpy(work, in, 2 * n * sizeof *work);
        src = work;
    }
    for (i = 0; i < S; i++) {
        const fwb_stage *st = &P->st[i];
        double *dst = ((S - 1 - i) & 1) ? work : out;
        switch (st->kind) {
        case FWB_R2: fwb_r2_pass(st, src, dst, inv); break;
        case FWB_R3: fwb_r3_pass(st, src, dst, inv); break;
        case FWB_R4: fwb_r4_pass(st, src, dst, inv); break;
        case FWB_R5: fwb_r5_pass(st, src, dst, inv); break;
        case FWB_GEN: fwb_gen_pass(st, src, dst, inv); break;
        default: fwb_blue_pass(st, src, dst, work + 2 * n, inv); break;
        }
        src = dst;
    }
}

/* ------------------------------------------------------------------------ */
/* Planning                                                                  */

static void fwb_cplan_free(fwb_cplan *P);

static void fwb_blue_free(fwb_blue *B)
{
    if (!B) return;
    free(B->chirp);
    free(B->filt);
    fwb_cplan_free(B->sub);
    free(B);
}

static void fwb_cplan_free(fwb_cplan *P)
{
    size_t i;
    if (!P) return;
    for (i = 0; i < P->nstages; i++) {
        free(P->st[i].tw);
        free(P->st[i].roots);
        fwb_blue_free(P->st[i].blue);
    }
    free(P);
}

static fwb_cplan *fwb_cplan_new(size_t n);

/* Smallest 2^a 3^b 5^c >= n: the convolution length for Bluestein. Its
 * transform has only specialised radices (no Bluestein of its own). */
static size_t fwb_good_size(size_t n)
{
    size_t best = 1, f5, f35, v;
    while (best < n) best *= 2;
    for (f5 = 1; f5 < best; f5 *= 5)
        for (f35 = f5; f35 < best; f35 *= 3) {
            for (v = f35; v < n; v *= 2) {}
            if (v < best) best = v;
        }
    return best;
}

static fwb_blue *fwb_blue_new(size_t p)
{
    fwb_blue *B = calloc(1, sizeof *B);
    double *tmp = NULL;
    size_t M, k, sq;
    if (!B) return NULL;
    M = fwb_good_size(2 * p - 1);
    B->p = p;
    B->M = M;
    B->chirp = malloc(2 * p * sizeof *B->chirp);
    B->filt = calloc(2 * M, sizeof *B->filt);
    tmp = malloc(2 * M * sizeof *tmp);
    B->sub = fwb_cplan_new(M);
    if (!B->chirp || !B->filt || !tmp || !B->sub) goto fail;
    /* chirp_k = exp(-i pi k^2 / p) = w_{2p}^{k^2 mod 2p} */
    for (k = 0, sq = 0; k < p; k++) {
        fwb_expi(sq, 2 * (fwb_u64)p, &B->chirp[2 * k], &B->chirp[2 * k + 1]);
        sq += 2 * k + 1; /* (k+1)^2 = k^2 + 2k + 1 */
        while (sq >= 2 * p) sq -= 2 * p;
    }
    /* b_t = conj(chirp_|t|), t = -(p-1)..p-1, stored circularly */
    for (k = 0; k < p; k++) {
        B->filt[2 * k] = B->chirp[2 * k];
        B->filt[2 * k + 1] = -B->chirp[2 * k + 1];
        if (k > 0) {
            B->filt[2 * (M - k)] = B->chirp[2 * k];
            B->filt[2 * (M - k) + 1] = -B->chirp[2 * k + 1];
        }
    }
    fwb_exec(B->sub, B->filt, B->filt, tmp, 0); /* sub has no extra scratch */
    for (k = 0; k < 2 * M; k++) B->filt[k] /= (double)M;
    free(tmp);
    return B;
fail:
    free(tmp);
    fwb_blue_free(B);
    return NULL;
}

static fwb_cplan *fwb_cplan_new(size_t n)
{
    size_t radix[FWB_MAX_STAGES], S = 0, rem = n, f, i, L, s;
    fwb_cplan *P;

    /* Powers of two as radix-4 passes and at most one radix-2 (a radix-8
     * pass was tried: no faster with gcc or clang at -O2). */
    while (rem % 4 == 0) { radix[S++] = 4; rem /= 4; }
    if (rem % 2 == 0) { radix[S++] = 2; rem /= 2; }
    while (rem % 3 == 0) { radix[S++] = 3; rem /= 3; }
    while (rem % 5 == 0) { radix[S++] = 5; rem /= 5; }
    for (f = 7; f <= rem / f; f += 2)
        while (rem % f == 0) { radix[S++] = f; rem /= f; }
    if (rem > 1) radix[S++] = rem;

    P = calloc(1, sizeof *P);
    if (!P) return NULL;
    P->n = n;
    P->nstages = S;
    L = n;
    s = 1;
    for (i = 0; i < S; i++) {
        fwb_stage *st = &P->st[i];
        const size_t r = radix[i], m = L / r;
        size_t p, u;
        st->r = r;
        st->m = m;
        st->s = s;
        switch (r) {
        case 2: st->kind = FWB_R2; break;
        case 3: st->kind = FWB_R3; break;
        case 4: st->kind = FWB_R4; break;
        case 5: st->kind = FWB_R5; break;
        default: st->kind = r <= FWB_GENERIC_MAX ? FWB_GEN : FWB_BLUE; break;
        }
        st->tw = malloc(2 * m * (r - 1) * sizeof *st->tw);
        if (!st->tw) goto fail;
        for (p = 0; p < m; p++)
            for (u = 1; u < r; u++)
                fwb_expi((fwb_u64)p * u, L, &st->tw[2 * (p * (r - 1) + u - 1)],
                         &st->tw[2 * (p * (r - 1) + u - 1) + 1]);
        if (st->kind == FWB_GEN) {
            st->roots = malloc(2 * r * sizeof *st->roots);
            if (!st->roots) goto fail;
            for (u = 0; u < r; u++)
                fwb_expi(u, r, &st->roots[2 * u], &st->roots[2 * u + 1]);
        } else if (st->kind == FWB_BLUE) {
            st->blue = fwb_blue_new(r);
            if (!st->blue) goto fail;
            if (2 * st->blue->M > P->extra) P->extra = 2 * st->blue->M;
        }
        s *= r;
        L = m;
    }
    return P;
fail:
    fwb_cplan_free(P);
    return NULL;
}

/* ------------------------------------------------------------------------ */
/* Public (internal) API                                                     */

static size_t fwb_cscratch(const fwb_cplan *P) { return P->n + P->extra; }

fw_fft_builtin *fw_fft_builtin_plan_new(size_t n, fw_error *err)
{
    fw_fft_builtin *B;
    size_t sc, k;
    if (n == 0)
        return fw_error_set(err, FW_EINVAL, "n", "FFT length n must be at least 1"), NULL;
    if (n > FWB_N_MAX)
        return fw_error_set(err, FW_EINVAL, "n", "FFT length n = %zu is too large", n), NULL;
    B = calloc(1, sizeof *B);
    if (!B) goto nomem;
    B->n = n;
    B->c = fwb_cplan_new(n);
    if (!B->c) goto nomem;
    sc = fwb_cscratch(B->c); /* c2c */
    if (n % 2 == 0) {
        const size_t h = n / 2;
        B->half = fwb_cplan_new(h);
        B->rtw = malloc(2 * h * sizeof *B->rtw);
        if (!B->half || !B->rtw) goto nomem;
        for (k = 0; k < h; k++) fwb_expi(k, n, &B->rtw[2 * k], &B->rtw[2 * k + 1]);
        if (h + fwb_cscratch(B->half) > sc) sc = h + fwb_cscratch(B->half);
    } else {
        if (n + fwb_cscratch(B->c) > sc) sc = n + fwb_cscratch(B->c);
    }
    B->scratch = sc;
    return B;
nomem:
    fw_fft_builtin_plan_free(B);
    fw_error_set(err, FW_ENOMEM, "n", "out of memory making an FFT plan of length %zu", n);
    return NULL;
}

void fw_fft_builtin_plan_free(fw_fft_builtin *B)
{
    if (!B) return;
    fwb_cplan_free(B->c);
    fwb_cplan_free(B->half);
    free(B->rtw);
    free(B);
}

size_t fw_fft_builtin_plan_size(const fw_fft_builtin *B) { return B ? B->n : 0; }

size_t fw_fft_builtin_scratch_size(const fw_fft_builtin *B) { return B ? B->scratch : 0; }

size_t fw_fft_builtin_factors(const fw_fft_builtin *B, size_t *radix, size_t max)
{
    size_t i;
    if (!B) return 0;
    for (i = 0; i < B->c->nstages && i < max; i++) radix[i] = B->c->st[i].r;
    return B->c->nstages;
}

/* Scratch to use: the caller's, or a fresh allocation stored in *owned. */
static double *fwb_scratch(const fw_fft_builtin *B, fw_complex *scratch, double **owned)
{
    *owned = NULL;
    if (scratch) return (double *)scratch;
    *owned = malloc(B->scratch * sizeof(fw_complex));
    return *owned;
}

int fw_fft_builtin_c2c(const fw_fft_builtin *B, const fw_complex *in, fw_complex *out,
                       int direction, fw_complex *scratch)
{
    double *w, *owned;
    if (!B || !in || !out) return FW_EINVAL;
    if (direction != FW_FFT_FORWARD && direction != FW_FFT_INVERSE) return FW_EINVAL;
    w = fwb_scratch(B, scratch, &owned);
    if (!w) return FW_ENOMEM;
    fwb_exec(B->c, (const double *)in, (double *)out, w, direction == FW_FFT_INVERSE);
    free(owned);
    return FW_OK;
}

int fw_fft_builtin_r2c(const fw_fft_builtin *B, const double *in, fw_complex *out,
                       fw_complex *scratch)
{
    const size_t n = B ? B->n : 0;
    double *w, *owned, *o = (double *)out;
    size_t k;
    if (!B || !in || !out) return FW_EINVAL;
    w = fwb_scratch(B, scratch, &owned);
    if (!w) return FW_ENOMEM;
    if (n % 2 == 0) {
        const size_t h = n / 2;
        const double *rt = B->rtw;
        double z0r, z0i;
        /* Z = DFT_h(z), z_j = x_{2j} + i x_{2j+1}, then for each k
         * X_k = Fe_k + w^k Fo_k, Fe_k = (Z_k + conj Z_{h-k})/2,
         * Fo_k = -i (Z_k - conj Z_{h-k})/2 and X_{h-k} = conj(Fe_k - w^k Fo_k). */
        fwb_exec(B->half, in, o, w, 0);
        z0r = o[0];
        z0i = o[1];
        o[0] = z0r + z0i; o[1] = 0.0;
        o[2 * h] = z0r - z0i; o[2 * h + 1] = 0.0;
        for (k = 1; k <= h - k; k++) {
            const size_t j = h - k;
            double ar = o[2 * k], ai = o[2 * k + 1], br = o[2 * j], bi = -o[2 * j + 1];
            double fer = 0.5 * (ar + br), fei = 0.5 * (ai + bi);
            double for_ = 0.5 * (ai - bi), foi = -0.5 * (ar - br);
            double wr = rt[2 * k], wi = rt[2 * k + 1];
            double tr = wr * for_ - wi * foi, ti = wr * foi + wi * for_;
            o[2 * k] = fer + tr;
            o[2 * k + 1] = fei + ti;
            if (j != k) {
                o[2 * j] = fer - tr;
                o[2 * j + 1] = -(fei - ti);
            }
        }
    } else {
        double *a = w;
        for (k = 0; k < n; k++) {
            a[2 * k] = in[k];
            a[2 * k + 1] = 0.0;
        }
        fwb_exec(B->c, a, a, w + 2 * n, 0);
        memcpy(o, a, 2 * (n / 2 + 1) * sizeof *o);
    }
    free(owned);
    return FW_OK;
}

int fw_fft_builtin_c2r(const fw_fft_builtin *B, const fw_complex *in, double *out,
                       fw_complex *scratch)
{
    const size_t n = B ? B->n : 0;
    const double *x = (const double *)in;
    double *w, *owned;
    size_t k;
    if (!B || !in || !out) return FW_EINVAL;
    w = fwb_scratch(B, scratch, &owned);
    if (!w) return FW_ENOMEM;
    if (n % 2 == 0) {
        const size_t h = n / 2;
        const double *rt = B->rtw;
        double *z = w;
        /* Z_k = (X_k + conj X_{h-k}) + i conj(w^k) (X_k - conj X_{h-k});
         * the inverse DFT_h of Z is n z, z_j = x_{2j} + i x_{2j+1}. */
        z[0] = x[0] + x[2 * h];
        z[1] = x[0] - x[2 * h];
        for (k = 1; k < h; k++) {
            const size_t j = h - k;
            double ar = x[2 * k], ai = x[2 * k + 1], br = x[2 * j], bi = -x[2 * j + 1];
            double sr = ar + br, si = ai + bi, dr = ar - br, di = ai - bi;
            double wr = rt[2 * k], wi = -rt[2 * k + 1];
            double tr = wr * dr - wi * di, ti = wr * di + wi * dr;
            z[2 * k] = sr - ti;
            z[2 * k + 1] = si + tr;
        }
        fwb_exec(B->half, z, out, w + 2 * h, 1);
    } else {
        double *a = w;
        a[0] = x[0];
        a[1] = 0.0;
        for (k = 1; k <= n / 2; k++) {
            a[2 * k] = x[2 * k];
            a[2 * k + 1] = x[2 * k + 1];
            a[2 * (n - k)] = x[2 * k];
            a[2 * (n - k) + 1] = -x[2 * k + 1];
        }
        fwb_exec(B->c, a, a, w + 2 * n, 1);
        for (k = 0; k < n; k++) out[k] = a[2 * k];
    }
    free(owned);
    return FW_OK;
}
