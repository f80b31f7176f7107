/*
 * test_fft.c — unit tests of fairway/fft.h and of the built-in FFT.
 *
 * Every check runs against two back ends: the public API (FFTW or built-in,
 * whichever this build uses) and the built-in FFT called directly through
 * fft_internal.h, so an FFTW build tests both. Expected values come from an
 * independent naive O(n^2) DFT in long double with twiddles cos/sin of
 * 2 pi (j k mod n) / n.
 */
#include <check.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "fairway/fft.h"
#include "base/fft_internal.h"

#define TOL_DFT 1e-12   /* max |X - X_naive| / max |X_naive| */
#define TOL_ROUND 1e-13 /* max |inv(fwd(x)) - n x| / (n max |x|) */

/* ---- tiny seeded generator (xorshift64*) ---- */
typedef struct { unsigned long long s; } t_rng;

static unsigned long long t_next(t_rng *r)
{
    r->s ^= r->s >> 12;
    r->s ^= r->s << 25;
    r->s ^= r->s >> 27;
    return r->s * 2685821657736338717ULL;
}

static double t_uniform(t_rng *r) /* [-1, 1) */
{
    return (double)(t_next(r) >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

static t_rng t_seed(unsigned long long seed)
{
    t_rng r;
    r.s = seed * 0x9E3779B97F4A7C15ULL + 1;
    return r;
}

static fw_complex *t_random_complex(size_t n, unsigned long long seed)
{
    t_rng r = t_seed(seed);
    fw_complex *x = malloc(n * sizeof *x);
    size_t j;
    ck_assert_ptr_nonnull(x);
    for (j = 0; j < n; j++) {
        x[j].re = t_uniform(&r);
        x[j].im = t_uniform(&r);
    }
    return x;
}

static double *t_random_real(size_t n, unsigned long long seed)
{
    t_rng r = t_seed(seed);
    double *x = malloc(n * sizeof *x);
    size_t j;
    ck_assert_ptr_nonnull(x);
    for (j = 0; j < n; j++) x[j] = t_uniform(&r);
    return x;
}

/* ---- naive DFT in long double ---- */
typedef struct {
    size_t n;
    long double *c, *s; /* cos, sin of 2 pi k / n */
} t_naive;

static t_naive t_naive_new(size_t n)
{
    const long double two_pi = 6.283185307179586476925286766559005768L;
    t_naive t;
    size_t k;
    t.n = n;
    t.c = malloc(n * sizeof *t.c);
    t.s = malloc(n * sizeof *t.s);
    ck_assert(t.c && t.s);
    for (k = 0; k < n; k++) {
        long double a = two_pi * (long double)k / (long double)n;
        t.c[k] = cosl(a);
        t.s[k] = sinl(a);
    }
    return t;
}

static void t_naive_free(t_naive *t)
{
    free(t->c);
    free(t->s);
}

/* Bin k of sum_j x_j exp(sign 2 pi i j k / n). */
static void t_naive_bin(const t_naive *t, const fw_complex *x, int sign, size_t k,
                        long double *re, long double *im)
{
    long double sr = 0.0L, si = 0.0L;
    size_t j, idx = 0, n = t->n;
    for (j = 0; j < n; j++) {
        long double c = t->c[idx], s = sign < 0 ? -t->s[idx] : t->s[idx];
        sr += x[j].re * c - x[j].im * s;
        si += x[j].re * s + x[j].im * c;
        idx += k;
        if (idx >= n) idx -= n;
    }
    *re = sr;
    *im = si;
}

/* max |X_k - naive_k| / max |naive_k| over the given bins (all if bins NULL). */
static double t_dft_error(const t_naive *t, const fw_complex *x, const fw_complex *X,
                          int sign, const size_t *bins, size_t nbins)
{
    long double emax = 0.0L, rmax = 0.0L;
    size_t i, n = t->n, cnt = bins ? nbins : n;
    for (i = 0; i < cnt; i++) {
        size_t k = bins ? bins[i] : i;
        long double re, im, e, r;
        t_naive_bin(t, x, sign, k, &re, &im);
        e = hypotl(X[k].re - re, X[k].im - im);
        r = hypotl(re, im);
        if (e > emax) emax = e;
        if (r > rmax) rmax = r;
    }
    if (rmax == 0.0L) return (double)emax;
    return (double)(emax / rmax);
}

/* Naive transforms of a whole array, for comparing several back ends. */
static void t_naive_all(const t_naive *t, const fw_complex *x, int sign, fw_complex *X)
{
    size_t k;
    for (k = 0; k < t->n; k++) {
        long double re, im;
        t_naive_bin(t, x, sign, k, &re, &im);
        X[k].re = (double)re;
        X[k].im = (double)im;
    }
}

static double t_rel_diff(const fw_complex *a, const fw_complex *ref, size_t n)
{
    double emax = 0.0, rmax = 0.0;
    size_t k;
    for (k = 0; k < n; k++) {
        double e = hypot(a[k].re - ref[k].re, a[k].im - ref[k].im), r = hypot(ref[k].re, ref[k].im);
        if (e > emax) emax = e;
        if (r > rmax) rmax = r;
    }
    return rmax > 0.0 ? emax / rmax : emax;
}

static double t_rel_diff_real(const double *a, const double *ref, size_t n)
{
    double emax = 0.0, rmax = 0.0;
    size_t k;
    for (k = 0; k < n; k++) {
        double e = fabs(a[k] - ref[k]), r = fabs(ref[k]);
        if (e > emax) emax = e;
        if (r > rmax) rmax = r;
    }
    return rmax > 0.0 ? emax / rmax : emax;
}

/* ---- the two back ends under test ---- */
typedef struct {
    const char *name;
    void *(*make)(size_t n);
    void (*destroy)(void *p);
    size_t (*scratch)(const void *p);
    int (*c2c)(const void *p, const fw_complex *in, fw_complex *out, int dir, fw_complex *sc);
    int (*r2c)(const void *p, const double *in, fw_complex *out, fw_complex *sc);
    int (*c2r)(const void *p, const fw_complex *in, double *out, fw_complex *sc);
} t_backend;

static void *pub_make(size_t n) { return fw_fft_plan_new(n, NULL); }
static void pub_destroy(void *p) { fw_fft_plan_free(p); }
static size_t pub_scratch(const void *p) { return fw_fft_scratch_size(p); }
static int pub_c2c(const void *p, const fw_complex *in, fw_complex *out, int dir, fw_complex *sc)
{
    return sc ? fw_fft_c2c_ex(p, in, out, dir, sc) : fw_fft_c2c(p, in, out, dir);
}
static int pub_r2c(const void *p, const double *in, fw_complex *out, fw_complex *sc)
{
    return sc ? fw_fft_r2c_ex(p, in, out, sc) : fw_fft_r2c(p, in, out);
}
static int pub_c2r(const void *p, const fw_complex *in, double *out, fw_complex *sc)
{
    return sc ? fw_fft_c2r_ex(p, in, out, sc) : fw_fft_c2r(p, in, out);
}

static void *bi_make(size_t n) { return fw_fft_builtin_plan_new(n, NULL); }
static void bi_destroy(void *p) { fw_fft_builtin_plan_free(p); }
static size_t bi_scratch(const void *p) { return fw_fft_builtin_scratch_size(p); }
static int bi_c2c(const void *p, const fw_complex *in, fw_complex *out, int dir, fw_complex *sc)
{
    return fw_fft_builtin_c2c(p, in, out, dir, sc);
}
static int bi_r2c(const void *p, const double *in, fw_complex *out, fw_complex *sc)
{
    return fw_fft_builtin_r2c(p, in, out, sc);
}
static int bi_c2r(const void *p, const fw_complex *in, double *out, fw_complex *sc)
{
    return fw_fft_builtin_c2r(p, in, out, sc);
}

static const t_backend t_backends[] = {
    {"public", pub_make, pub_destroy, pub_scratch, pub_c2c, pub_r2c, pub_c2r},
    {"builtin", bi_make, bi_destroy, bi_scratch, bi_c2c, bi_r2c, bi_c2r},
};
#define N_BACKENDS (sizeof t_backends / sizeof t_backends[0])

/* Complex checks at length n for one back end against precomputed naive
 * forward/inverse transforms (or a subset of bins when bins != NULL). */
static void t_check_c2c(const t_backend *b, const t_naive *t, const fw_complex *x,
                        const fw_complex *Xf, const fw_complex *Xi, const size_t *bins,
                        size_t nbins)
{
    const size_t n = t->n;
    void *p = b->make(n);
    fw_complex *X = malloc(n * sizeof *X), *y = malloc(n * sizeof *y);
    double err, xmax = 0.0, emax = 0.0;
    size_t j;
    ck_assert_msg(p != NULL, "%s: plan for n=%zu", b->name, n);
    ck_assert(X && y);

    ck_assert_int_eq(b->c2c(p, x, X, FW_FFT_FORWARD, NULL), FW_OK);
    if (bins) err = t_dft_error(t, x, X, -1, bins, nbins);
    else err = t_rel_diff(X, Xf, n);
    ck_assert_msg(err <= TOL_DFT, "%s: forward n=%zu error %g", b->name, n, err);

    ck_assert_int_eq(b->c2c(p, x, y, FW_FFT_INVERSE, NULL), FW_OK);
    if (bins) err = t_dft_error(t, x, y, +1, bins, nbins);
    else err = t_rel_diff(y, Xi, n);
    ck_assert_msg(err <= TOL_DFT, "%s: inverse n=%zu error %g", b->name, n, err);

    /* round trip, in place: inverse(forward(x)) = n x */
    ck_assert_int_eq(b->c2c(p, X, X, FW_FFT_INVERSE, NULL), FW_OK);
    for (j = 0; j < n; j++) {
        double e = hypot(X[j].re - (double)n * x[j].re, X[j].im - (double)n * x[j].im);
        double a = hypot(x[j].re, x[j].im);
        if (e > emax) emax = e;
        if (a > xmax) xmax = a;
    }
    err = emax / ((double)n * xmax);
    ck_assert_msg(err <= TOL_ROUND, "%s: round trip n=%zu error %g", b->name, n, err);

    /* in-place forward agrees with the naive DFT too */
    memcpy(y, x, n * sizeof *y);
    ck_assert_int_eq(b->c2c(p, y, y, FW_FFT_FORWARD, NULL), FW_OK);
    if (bins) err = t_dft_error(t, x, y, -1, bins, nbins);
    else err = t_rel_diff(y, Xf, n);
    ck_assert_msg(err <= TOL_DFT, "%s: in-place forward n=%zu error %g", b->name, n, err);

    free(X);
    free(y);
    b->destroy(p);
}

static void t_c2c_size(size_t n, unsigned long long seed)
{
    t_naive t = t_naive_new(n);
    fw_complex *x = t_random_complex(n, seed);
    fw_complex *Xf = malloc(n * sizeof *Xf), *Xi = malloc(n * sizeof *Xi);
    size_t i;
    ck_assert(Xf && Xi);
    t_naive_all(&t, x, -1, Xf);
    t_naive_all(&t, x, +1, Xi);
    for (i = 0; i < N_BACKENDS; i++) t_check_c2c(&t_backends[i], &t, x, Xf, Xi, NULL, 0);
    free(Xf);
    free(Xi);
    free(x);
    t_naive_free(&t);
}

START_TEST(test_c2c_small)
{
    size_t n;
    for (n = 1; n <= 128; n++) t_c2c_size(n, 1000 + n);
}
END_TEST

static const size_t t_large[] = {1018, 1024, 8198, 1517 /* 37 x 41: two Bluestein passes */};

START_TEST(test_c2c_large)
{
    t_c2c_size(t_large[_i], 7 + (unsigned long long)_i);
}
END_TEST

START_TEST(test_c2c_65536)
{
    const size_t n = 65536, nb = 64;
    t_naive t = t_naive_new(n);
    fw_complex *x = t_random_complex(n, 65536);
    size_t bins[64], i;
    t_rng r = t_seed(99);
    bins[0] = 0;
    bins[1] = 1;
    bins[2] = n / 2;
    bins[3] = n - 1;
    for (i = 4; i < nb; i++) bins[i] = (size_t)(t_next(&r) % n);
    for (i = 0; i < N_BACKENDS; i++) t_check_c2c(&t_backends[i], &t, x, NULL, NULL, bins, nb);
    free(x);
    t_naive_free(&t);
}
END_TEST

/* ---- real transforms ---- */

static void t_check_real(const t_backend *b, size_t n, unsigned long long seed)
{
    const size_t nc = n / 2 + 1;
    t_naive t = t_naive_new(n);
    void *p = b->make(n);
    double *x = t_random_real(n, seed), *y = malloc(n * sizeof *y);
    fw_complex *xc = malloc(n * sizeof *xc), *X = malloc(n * sizeof *X);
    fw_complex *Xr = malloc(nc * sizeof *Xr), *H = malloc(nc * sizeof *H);
    fw_complex *full = malloc(n * sizeof *full), *buf = malloc(nc * sizeof *buf);
    t_rng r = t_seed(seed ^ 0xABCDEFULL);
    double err;
    size_t j, k;
    ck_assert_msg(p != NULL, "%s: plan n=%zu", b->name, n);
    ck_assert(y && xc && X && Xr && H && full && buf);

    /* r2c against the naive DFT */
    for (j = 0; j < n; j++) {
        xc[j].re = x[j];
        xc[j].im = 0.0;
    }
    t_naive_all(&t, xc, -1, X);
    ck_assert_int_eq(b->r2c(p, x, Xr, NULL), FW_OK);
    err = t_rel_diff(Xr, X, nc);
    ck_assert_msg(err <= TOL_DFT, "%s: r2c n=%zu error %g", b->name, n, err);

    /* r2c in place: n reals at the start of an array of nc complex */
    memcpy(buf, x, n * sizeof *x);
    ck_assert_int_eq(b->r2c(p, (const double *)buf, buf, NULL), FW_OK);
    err = t_rel_diff(buf, X, nc);
    ck_assert_msg(err <= TOL_DFT, "%s: in-place r2c n=%zu error %g", b->name, n, err);

    /* round trip c2r(r2c(x)) = n x */
    ck_assert_int_eq(b->c2r(p, Xr, y, NULL), FW_OK);
    for (j = 0; j < n; j++) xc[j].re = x[j] * (double)n;
    {
        double emax = 0.0, xmax = 0.0;
        for (j = 0; j < n; j++) {
            if (fabs(y[j] - xc[j].re) > emax) emax = fabs(y[j] - xc[j].re);
            if (fabs(x[j]) > xmax) xmax = fabs(x[j]);
        }
        err = emax / ((double)n * xmax);
    }
    ck_assert_msg(err <= TOL_ROUND, "%s: real round trip n=%zu error %g", b->name, n, err);

    /* c2r of a random half spectrum, with junk in the ignored imaginary parts */
    for (k = 0; k < nc; k++) {
        H[k].re = t_uniform(&r);
        H[k].im = t_uniform(&r);
    }
    for (k = 0; k < n; k++) {
        if (k == 0 || 2 * k == n) {
            full[k].re = H[k].re;
            full[k].im = 0.0;
        } else if (k < nc) {
            full[k] = H[k];
        } else {
            full[k].re = H[n - k].re;
            full[k].im = -H[n - k].im;
        }
    }
    t_naive_all(&t, full, +1, X);
    {
        double *ref = malloc(n * sizeof *ref);
        ck_assert_ptr_nonnull(ref);
        for (j = 0; j < n; j++) ref[j] = X[j].re;
        memcpy(buf, H, nc * sizeof *H);
        ck_assert_int_eq(b->c2r(p, H, y, NULL), FW_OK);
        err = t_rel_diff_real(y, ref, n);
        ck_assert_msg(err <= TOL_DFT, "%s: c2r n=%zu error %g", b->name, n, err);
        ck_assert_msg(memcmp(buf, H, nc * sizeof *H) == 0, "%s: c2r modified its input", b->name);
        /* c2r in place */
        ck_assert_int_eq(b->c2r(p, buf, (double *)buf, NULL), FW_OK);
        err = t_rel_diff_real((const double *)buf, ref, n);
        ck_assert_msg(err <= TOL_DFT, "%s: in-place c2r n=%zu error %g", b->name, n, err);
        free(ref);
    }

    free(x);
    free(y);
    free(xc);
    free(X);
    free(Xr);
    free(H);
    free(full);
    free(buf);
    b->destroy(p);
    t_naive_free(&t);
}

START_TEST(test_real_small)
{
    size_t n, i;
    for (n = 1; n <= 128; n++)
        for (i = 0; i < N_BACKENDS; i++) t_check_real(&t_backends[i], n, 5000 + n);
}
END_TEST

/* Large real transforms: r2c against the (already verified) c2c of the same
 * data, and the round trip. */
static const size_t t_real_large[] = {1018, 1024, 1517, 7919, 8198, 65536};

START_TEST(test_real_large)
{
    const size_t n = t_real_large[_i], nc = n / 2 + 1;
    double *x = t_random_real(n, 77 + n), *y = malloc(n * sizeof *y);
    fw_complex *xc = malloc(n * sizeof *xc), *X = malloc(n * sizeof *X);
    fw_complex *Xr = malloc(nc * sizeof *Xr);
    size_t i, j;
    ck_assert(y && xc && X && Xr);
    for (j = 0; j < n; j++) {
        xc[j].re = x[j];
        xc[j].im = 0.0;
    }
    for (i = 0; i < N_BACKENDS; i++) {
        const t_backend *b = &t_backends[i];
        void *p = b->make(n);
        double err, emax = 0.0, xmax = 0.0;
        ck_assert_ptr_nonnull(p);
        ck_assert_int_eq(b->c2c(p, xc, X, FW_FFT_FORWARD, NULL), FW_OK);
        ck_assert_int_eq(b->r2c(p, x, Xr, NULL), FW_OK);
        err = t_rel_diff(Xr, X, nc);
        ck_assert_msg(err <= TOL_DFT, "%s: r2c vs c2c n=%zu: %g", b->name, n, err);
        ck_assert_int_eq(b->c2r(p, Xr, y, NULL), FW_OK);
        for (j = 0; j < n; j++) {
            double e = fabs(y[j] - (double)n * x[j]);
            if (e > emax) emax = e;
            if (fabs(x[j]) > xmax) xmax = fabs(x[j]);
        }
        err = emax / ((double)n * xmax);
        ck_assert_msg(err <= TOL_ROUND, "%s: real round trip n=%zu: %g", b->name, n, err);
        b->destroy(p);
    }
    free(x);
    free(y);
    free(xc);
    free(X);
    free(Xr);
}
END_TEST

/* ---- closed forms ---- */
static const size_t t_closed[] = {1, 2, 3, 4, 7, 8, 16, 17, 31, 37, 60, 97, 128, 1000, 1018, 4099};

START_TEST(test_closed_forms)
{
    const size_t n = t_closed[_i];
    const long double two_pi = 6.283185307179586476925286766559005768L;
    const double tol = 1e-12 * (double)n;
    fw_complex *x = malloc(n * sizeof *x), *X = malloc(n * sizeof *X);
    size_t i, j, k0 = (3 * n) / 7;
    ck_assert(x && X);
    for (i = 0; i < N_BACKENDS; i++) {
        const t_backend *b = &t_backends[i];
        void *p = b->make(n);
        ck_assert_ptr_nonnull(p);

        /* delta at 0 -> all ones */
        memset(x, 0, n * sizeof *x);
        x[0].re = 1.0;
        ck_assert_int_eq(b->c2c(p, x, X, FW_FFT_FORWARD, NULL), FW_OK);
        for (j = 0; j < n; j++)
            ck_assert_msg(fabs(X[j].re - 1.0) <= 1e-14 && fabs(X[j].im) <= 1e-14,
                          "%s: delta n=%zu bin %zu = %g%+gi", b->name, n, j, X[j].re, X[j].im);

        /* constant -> n at bin 0, zero elsewhere (both directions) */
        for (j = 0; j < n; j++) {
            x[j].re = 1.0;
            x[j].im = 0.0;
        }
        ck_assert_int_eq(b->c2c(p, x, X, FW_FFT_INVERSE, NULL), FW_OK);
        ck_assert_msg(fabs(X[0].re - (double)n) <= tol && fabs(X[0].im) <= tol, "%s: constant", b->name);
        for (j = 1; j < n; j++)
            ck_assert_msg(hypot(X[j].re, X[j].im) <= tol, "%s: constant n=%zu bin %zu = %g", b->name,
                          n, j, hypot(X[j].re, X[j].im));

        /* exp(+2 pi i j k0 / n) -> n at bin k0 */
        for (j = 0; j < n; j++) {
            long double a = two_pi * (long double)((j * k0) % n) / (long double)n;
            x[j].re = (double)cosl(a);
            x[j].im = (double)sinl(a);
        }
        ck_assert_int_eq(b->c2c(p, x, X, FW_FFT_FORWARD, NULL), FW_OK);
        for (j = 0; j < n; j++) {
            double er = j == k0 ? (double)n : 0.0;
            ck_assert_msg(hypot(X[j].re - er, X[j].im) <= tol, "%s: exponential n=%zu k0=%zu bin %zu",
                          b->name, n, k0, j);
        }
        b->destroy(p);
    }
    free(x);
    free(X);
}
END_TEST

/* ---- argument checks ---- */
START_TEST(test_errors)
{
    fw_error e = {0};
    fw_fft_plan *p;
    fw_complex c[4] = {{0, 0}, {0, 0}, {0, 0}, {0, 0}};
    double d[4] = {0, 0, 0, 0};

    ck_assert_ptr_null(fw_fft_plan_new(0, &e));
    ck_assert_int_eq(e.code, FW_EINVAL);
    ck_assert_str_eq(e.field, "n");
    ck_assert_ptr_nonnull(strstr(e.message, "n"));
    ck_assert_ptr_null(fw_fft_plan_new(0, NULL));
    fw_error_clear(&e);
    ck_assert_ptr_null(fw_fft_plan_new((size_t)-1, &e)); /* absurd n: refused, no crash */
    ck_assert_int_eq(e.code, FW_EINVAL);
    ck_assert_str_eq(e.field, "n");
    fw_error_clear(&e);
    ck_assert_ptr_null(fw_fft_builtin_plan_new(0, &e));
    ck_assert_int_eq(e.code, FW_EINVAL);
    ck_assert_str_eq(e.field, "n");

    fw_fft_plan_free(NULL);
    fw_fft_builtin_plan_free(NULL);
    ck_assert_uint_eq(fw_fft_plan_size(NULL), 0);
    ck_assert_uint_eq(fw_fft_scratch_size(NULL), 0);

    ck_assert_int_eq(fw_fft_c2c(NULL, c, c, FW_FFT_FORWARD), FW_EINVAL);
    ck_assert_int_eq(fw_fft_r2c(NULL, d, c), FW_EINVAL);
    ck_assert_int_eq(fw_fft_c2r(NULL, c, d), FW_EINVAL);

    fw_error_clear(&e);
    p = fw_fft_plan_new(4, &e);
    ck_assert_ptr_nonnull(p);
    ck_assert_int_eq(e.code, FW_OK);
    ck_assert_uint_eq(fw_fft_plan_size(p), 4);
    ck_assert_uint_ge(fw_fft_scratch_size(p), 1);
    ck_assert_int_eq(fw_fft_c2c(p, c, c, 0), FW_EINVAL);
    ck_assert_int_eq(fw_fft_c2c(p, c, c, 2), FW_EINVAL);
    ck_assert_int_eq(fw_fft_c2c(p, NULL, c, FW_FFT_FORWARD), FW_EINVAL);
    ck_assert_int_eq(fw_fft_c2c(p, c, NULL, FW_FFT_FORWARD), FW_EINVAL);
    ck_assert_int_eq(fw_fft_r2c(p, NULL, c), FW_EINVAL);
    ck_assert_int_eq(fw_fft_r2c(p, d, NULL), FW_EINVAL);
    ck_assert_int_eq(fw_fft_c2r(p, NULL, d), FW_EINVAL);
    ck_assert_int_eq(fw_fft_c2r(p, c, NULL), FW_EINVAL);
    ck_assert_int_eq(fw_fft_c2c(p, c, c, FW_FFT_FORWARD), FW_OK);
    fw_fft_plan_free(p);

    ck_assert(strcmp(fw_fft_backend(), "fftw") == 0 || strcmp(fw_fft_backend(), "builtin") == 0);
#ifdef FW_FFT_FFTW
    ck_assert_str_eq(fw_fft_backend(), "fftw");
#else
    ck_assert_str_eq(fw_fft_backend(), "builtin");
#endif
}
END_TEST

/* The built-in factorisation: specialised radices first, Bluestein last. */
START_TEST(test_builtin_factors)
{
    static const struct { size_t n, k, r[8]; } cases[] = {
        {1, 0, {0}},          {2, 1, {2}},       {8, 2, {4, 2}},
        {1024, 5, {4, 4, 4, 4, 4}}, {1000, 5, {4, 2, 5, 5, 5}}, {1018, 2, {2, 509}},
        {8198, 2, {2, 4099}}, {7919, 1, {7919}}, {60, 3, {4, 3, 5}},
    };
    size_t i, j;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        size_t r[64];
        fw_fft_builtin *p = fw_fft_builtin_plan_new(cases[i].n, NULL);
        size_t k;
        ck_assert_ptr_nonnull(p);
        ck_assert_uint_eq(fw_fft_builtin_plan_size(p), cases[i].n);
        k = fw_fft_builtin_factors(p, r, 64);
        ck_assert_uint_eq(k, cases[i].k);
        for (j = 0; j < k; j++) ck_assert_uint_eq(r[j], cases[i].r[j]);
        fw_fft_builtin_plan_free(p);
    }
}
END_TEST

/* ---- caller-provided scratch of exactly the advertised size ---- */
static const size_t t_scratch_n[] = {1, 2, 5, 64, 97, 210, 1018, 1024, 4097, 7919, 8198};

START_TEST(test_scratch_ex)
{
    const size_t n = t_scratch_n[_i], nc = n / 2 + 1;
    fw_complex *x = t_random_complex(n, 31 + n);
    fw_complex *a = malloc(n * sizeof *a), *b = malloc(n * sizeof *b);
    double *xr = t_random_real(n, 41 + n), *ya = malloc(n * sizeof *ya), *yb = malloc(n * sizeof *yb);
    size_t i;
    ck_assert(a && b && ya && yb);
    for (i = 0; i < N_BACKENDS; i++) {
        const t_backend *be = &t_backends[i];
        void *p = be->make(n);
        size_t ns = be->scratch(p);
        fw_complex *sc = malloc((ns ? ns : 1) * sizeof *sc); /* exact size: ASan checks bounds */
        ck_assert(p && sc);
        ck_assert_int_eq(be->c2c(p, x, a, FW_FFT_FORWARD, NULL), FW_OK);
        ck_assert_int_eq(be->c2c(p, x, b, FW_FFT_FORWARD, sc), FW_OK);
        ck_assert(memcmp(a, b, n * sizeof *a) == 0);
        memcpy(b, x, n * sizeof *b);
        ck_assert_int_eq(be->c2c(p, b, b, FW_FFT_INVERSE, sc), FW_OK);
        ck_assert_int_eq(be->c2c(p, x, a, FW_FFT_INVERSE, NULL), FW_OK);
        ck_assert(memcmp(a, b, n * sizeof *a) == 0);
        ck_assert_int_eq(be->r2c(p, xr, a, NULL), FW_OK);
        ck_assert_int_eq(be->r2c(p, xr, b, sc), FW_OK);
        ck_assert(memcmp(a, b, nc * sizeof *a) == 0);
        ck_assert_int_eq(be->c2r(p, a, ya, NULL), FW_OK);
        ck_assert_int_eq(be->c2r(p, a, yb, sc), FW_OK);
        ck_assert(memcmp(ya, yb, n * sizeof *ya) == 0);
        free(sc);
        be->destroy(p);
    }
    free(x);
    free(a);
    free(b);
    free(xr);
    free(ya);
    free(yb);
}
END_TEST

/* ---- one plan executed from several threads at once ---- */
#define T_THREADS 4
#define T_REPS 20

typedef struct {
    const t_backend *b;
    const void *plan;
    size_t n;
    const fw_complex *x;
    const double *xr;
    const fw_complex *ref_c; /* forward c2c */
    const fw_complex *ref_r; /* r2c */
    int ok;
} t_job;

static void *t_worker(void *arg)
{
    t_job *job = arg;
    const size_t n = job->n, nc = n / 2 + 1;
    fw_complex *out = malloc(n * sizeof *out);
    int rep, ok = out != NULL;
    for (rep = 0; ok && rep < T_REPS; rep++) {
        ok = job->b->c2c(job->plan, job->x, out, FW_FFT_FORWARD, NULL) == FW_OK &&
             memcmp(out, job->ref_c, n * sizeof *out) == 0;
        ok = ok && job->b->r2c(job->plan, job->xr, out, NULL) == FW_OK &&
             memcmp(out, job->ref_r, nc * sizeof *out) == 0;
    }
    free(out);
    job->ok = ok;
    return NULL;
}

START_TEST(test_threads)
{
    static const size_t ns[] = {1024, 8198};
    size_t in, i, k;
    for (in = 0; in < sizeof ns / sizeof ns[0]; in++) {
        const size_t n = ns[in];
        fw_complex *x = t_random_complex(n, n), *rc = malloc(n * sizeof *rc), *rr = malloc(n * sizeof *rr);
        double *xr = t_random_real(n, n + 1);
        ck_assert(rc && rr);
        for (i = 0; i < N_BACKENDS; i++) {
            const t_backend *b = &t_backends[i];
            void *p = b->make(n);
            pthread_t th[T_THREADS];
            t_job jobs[T_THREADS];
            ck_assert_ptr_nonnull(p);
            ck_assert_int_eq(b->c2c(p, x, rc, FW_FFT_FORWARD, NULL), FW_OK);
            ck_assert_int_eq(b->r2c(p, xr, rr, NULL), FW_OK);
            for (k = 0; k < T_THREADS; k++) {
                jobs[k].b = b;
                jobs[k].plan = p;
                jobs[k].n = n;
                jobs[k].x = x;
                jobs[k].xr = xr;
                jobs[k].ref_c = rc;
                jobs[k].ref_r = rr;
                jobs[k].ok = 0;
                ck_assert_int_eq(pthread_create(&th[k], NULL, t_worker, &jobs[k]), 0);
            }
            for (k = 0; k < T_THREADS; k++) {
                ck_assert_int_eq(pthread_join(th[k], NULL), 0);
                ck_assert_msg(jobs[k].ok, "%s: thread %zu n=%zu", b->name, k, n);
            }
            b->destroy(p);
        }
        free(x);
        free(xr);
        free(rc);
        free(rr);
    }
}
END_TEST

Suite *fft_suite(void); /* called by the runner (tests/unit/main.c) */
Suite *fft_suite(void)
{
    Suite *s = suite_create("fft");
    TCase *tc = tcase_create("fft");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_errors);
    tcase_add_test(tc, test_builtin_factors);
    tcase_add_test(tc, test_c2c_small);
    tcase_add_loop_test(tc, test_c2c_large, 0, (int)(sizeof t_large / sizeof t_large[0]));
    tcase_add_test(tc, test_c2c_65536);
    tcase_add_test(tc, test_real_small);
    tcase_add_loop_test(tc, test_real_large, 0, (int)(sizeof t_real_large / sizeof t_real_large[0]));
    tcase_add_loop_test(tc, test_closed_forms, 0, (int)(sizeof t_closed / sizeof t_closed[0]));
    tcase_add_loop_test(tc, test_scratch_ex, 0, (int)(sizeof t_scratch_n / sizeof t_scratch_n[0]));
    tcase_add_test(tc, test_threads);
    suite_add_tcase(s, tc);
    return s;
}
