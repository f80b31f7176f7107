/* 2-D section hydrodynamics (core/ship/section2d.c, docs/strip_section.md).
 * Every expected value comes from an independent source, named per test:
 * closed forms, physical limits (energy flux, lubrication flow, long-wave
 * theory), Ursell's (1949) multipole method for the semicircle written
 * naively below, the Green function's other representation, and finite
 * differences. */
#include <check.h>
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fairway/section2d.h"
#include "fairway/waves.h"
#include "ship/section2d_internal.h"

static const double RHO = 1025.0, G = 9.81;

static fw_section2d *rect(double B, double T, size_t np, int no_lid)
{
    double y[3] = {0.0, 0.5 * B, 0.5 * B}, z[3] = {-T, -T, 0.0};
    fw_section2d_opts o = {np, no_lid};
    fw_error e = {0};
    fw_section2d *s = fw_section2d_new(y, z, 3, &o, &e);
    ck_assert_msg(s != NULL, "rect: %s", e.message);
    return s;
}

static fw_section2d *semicircle(double R, size_t np, int no_lid)
{
    enum { NPT = 301 };
    double y[NPT], z[NPT];
    for (int i = 0; i < NPT; i++) {
        double t = -0.5 * FW_PI + 0.5 * FW_PI * i / (NPT - 1.0);
        y[i] = R * cos(t);
        z[i] = R * sin(t);
    }
    y[0] = 0.0;
    z[NPT - 1] = 0.0;
    fw_section2d_opts o = {np, no_lid};
    fw_error e = {0};
    fw_section2d *s = fw_section2d_new(y, z, NPT, &o, &e);
    ck_assert_msg(s != NULL, "semicircle: %s", e.message);
    return s;
}

static fw_section2d_hydro solve(const fw_section2d *s, double w, double h,
                                const fw_section2d_wave *wv)
{
    fw_section2d_hydro hd;
    fw_error e = {0};
    int st = fw_section2d_solve(s, w, h, RHO, G, wv, &hd, &e);
    ck_assert_msg(st == 0, "solve: %s", e.message);
    return hd;
}

static double kwave(double w, double h)
{
    double k;
    ck_assert_int_eq(fw_wave_number(w, h, G, &k, NULL), 0);
    return k;
}

/* 1. Energy: the mean power b33 |v|^2 / 2 equals the wave energy flux
 * 2 x (rho g A^2 / 2) c_g radiated to both sides, so
 * b33 = 2 rho g c_g A^2 / omega^2 with A the far-field amplitude per unit heave
 * amplitude (c_g from fw_group_velocity, independent of this solver). */
START_TEST(energy_balance)
{
    fw_section2d *s = rect(20.0, 10.0, 48, 0);
    const double hs[3] = {INFINITY, 20.0, 13.0};
    for (int ih = 0; ih < 3; ih++)
        for (double w = 0.3; w < 1.5; w += 0.4) {
            double h = hs[ih], k = kwave(w, h);
            fw_section2d_hydro hd = solve(s, w, h, NULL);
            double cg = fw_group_velocity(w, k, h, G);
            double be = 2.0 * RHO * G * cg * hd.wave_amp * hd.wave_amp / (w * w);
            ck_assert(hd.a33 > 0.0 && hd.b33 > 0.0);
            /* discretisation only: 24..48 panels give 0.1..0.4 % */
            ck_assert_msg(fabs(be / hd.b33 - 1.0) < 0.005, "h %g w %g: energy/b33 = %.5f", h, w,
                          be / hd.b33);
        }
    fw_section2d_free(s);
    /* semicircle, deep water */
    s = semicircle(1.0, 48, 0);
    for (double KR = 0.2; KR < 2.1; KR += 0.6) {
        double w = sqrt(KR * G);
        fw_section2d_hydro hd = solve(s, w, INFINITY, NULL);
        double be = RHO * G * G * hd.wave_amp * hd.wave_amp / (w * w * w); /* c_g = g/(2w) */
        ck_assert_msg(fabs(be / hd.b33 - 1.0) < 0.005, "KR %g: %.5f", KR, be / hd.b33);
    }
    fw_section2d_free(s);
}
END_TEST

/* 2. Haskind relation against the diffraction problem solved directly with
 * the same matrix (a second right-hand side -dphi0/dn), zero speed. Tolerance
 * 1 % of |f_d| at 48 panels (observed 0.01..0.2 %; 0.9 % at h/T = 1.1 where
 * the keel gap equals the bottom panel length). Also the heading: any beta at
 * zero speed. */
START_TEST(haskind_vs_direct)
{
    fw_section2d *s = rect(20.0, 10.0, 48, 0);
    const double hs[3] = {INFINITY, 20.0, 13.0};
    const double betas[2] = {0.5 * FW_PI, 0.75 * FW_PI};
    for (int ih = 0; ih < 3; ih++)
        for (int ib = 0; ib < 2; ib++)
            for (double w = 0.3; w < 1.5; w += 0.4) {
                double h = hs[ih];
                fw_section2d_wave wv = {w, kwave(w, h), betas[ib]};
                fw_section2d_hydro hd = solve(s, w, h, &wv);
                fw_complex fd;
                fw_error e = {0};
                ck_assert_int_eq(fw_section2d_diffraction_direct_(s, h, RHO, G, &wv, &fd, &e), 0);
                double d = hypot(fd.re - hd.f_d.re, fd.im - hd.f_d.im) / hypot(fd.re, fd.im);
                ck_assert_msg(d < 0.01, "h %g beta %g w %g: Haskind %g%+gi direct %g%+gi (%.4f)",
                              h, betas[ib], w, hd.f_d.re, hd.f_d.im, fd.re, fd.im, d);
            }
    fw_section2d_free(s);
}
END_TEST

/* 3. Shallow-water long-wave limit: the heaving body pumps B v/2 per side into
 * long waves of speed c = sqrt(g h); energy flux rho g (B v / 2)^2 / c =
 * b33 v^2 / 2 gives b33 -> (rho B^2 / 2) sqrt(g/h) (finite), whereas in deep
 * water b33 -> 0. 48 panels: within 0.5 % at omega = 0.025 rad/s. */
START_TEST(shallow_long_wave_damping)
{
    fw_section2d *s = rect(20.0, 5.0, 48, 0);
    const double h = 6.5, B = 20.0;
    double lim = 0.5 * RHO * B * B * sqrt(G / h);
    double prev = 1.0;
    for (double w = 0.2; w > 0.02; w *= 0.5) {
        fw_section2d_hydro hd = solve(s, w, h, NULL);
        double r = hd.b33 / lim;
        ck_assert_msg(fabs(r - 1.0) <= prev + 1e-4, "w %g: b33/limit %.5f not converging", w, r);
        prev = fabs(r - 1.0);
    }
    ck_assert_msg(prev < 0.005, "b33/limit - 1 = %g at omega 0.025", prev);
    /* a33 stays finite in finite depth: the two lowest frequencies agree */
    fw_section2d_hydro h1 = solve(s, 0.02, h, NULL), h2 = solve(s, 0.01, h, NULL);
    ck_assert_msg(fabs(h1.a33 / h2.a33 - 1.0) < 1e-3, "a33 %g vs %g", h1.a33, h2.a33);
    /* deep water instead: the far-field amplitude ~ K B so b33 = rho g^2 A^2 / w^3 ~ w -> 0
     * (halving omega halves b33) */
    fw_section2d_hydro d1 = solve(s, 0.05, INFINITY, NULL), d2 = solve(s, 0.025, INFINITY, NULL);
    ck_assert_msg(fabs(d2.b33 / d1.b33 - 0.5) < 0.02, "deep b33 ratio %g", d2.b33 / d1.b33);
    ck_assert(d1.b33 < 0.5 * lim);
    fw_section2d_free(s);
}
END_TEST

/* 4. Keel gap: the squeeze flow under a flat bottom of breadth B in a gap c
 * (lubrication: u(y) = v y / c, kinetic energy rho v^2 B^3 / (24 c)) gives
 * a33 -> rho B^3 / (12 c). Panels on the bottom no longer than c. The ratio
 * decreases towards 1 as c -> 0 (observed 1.136, 1.081, 1.046 for c/T = 0.02,
 * 0.01, 0.005). */
START_TEST(keel_gap_added_mass)
{
    const double B = 20.0, T = 10.0;
    double prev = INFINITY;
    const double cs[3] = {0.2, 0.1, 0.05};
    for (int i = 0; i < 3; i++) {
        double c = cs[i];
        size_t np = (size_t)(1.0 * (B / 2 + T) / c);
        fw_section2d *s = rect(B, T, np, 0);
        fw_section2d_hydro hd = solve(s, 0.3, T + c, NULL);
        double r = hd.a33 * 12.0 * c / (RHO * B * B * B);
        ck_assert_msg(r > 1.0 && r < prev, "c %g: ratio %.4f (prev %.4f)", c, r, prev);
        prev = r;
        fw_section2d_free(s);
    }
    ck_assert_msg(prev < 1.06, "c = 0.05: a33 / (rho B^3 / 12 c) = %.4f", prev);
}
END_TEST

/* 5. Semicircle in deep water against Ursell's (1949) multipole method,
 * written here naively: phi = alpha S + sum_m p_m Phi_m with the wave source
 * S = Phi_s + i Phi_c,
 *   Phi_c = pi e^{-Kd} cos Ky,  Phi_s = -Re I(y - i d) + pi e^{-Kd} sin Ky,
 *   I(zeta) = int_0^inf e^{-k zeta} / (k - i K) dk   (d = -z depth),
 * evaluated on a rotated ray by brute-force quadrature (no E1), and
 *   Phi_m = (R/r)^{2m} [cos 2m theta + K r/(2m-1) cos (2m-1) theta]
 * (theta from the downward vertical), the body condition dphi/dr = -cos theta
 * fitted by least squares. */
typedef struct ursell {
    double K, R;
    int M;
    double complex alpha, p[12];
} ursell;

static double complex ursell_I(double K, double y, double d, double complex *dI)
{
    double complex zeta = y - I * d;
    double a = -carg(zeta); /* in [0, pi/2] */
    double complex eb = cexp(I * 0.5 * a); /* ray k = t e^{i a/2} */
    double rate = cabs(zeta) * cos(0.5 * a);
    double tmax = 45.0 / rate;
    enum { NSUB = 60 };
    static const double gx[6] = {-0.9324695142031521, -0.6612093864662645, -0.2386191860831969,
                                 0.2386191860831969, 0.6612093864662645, 0.9324695142031521};
    static const double gw[6] = {0.1713244923791704, 0.3607615730481386, 0.4679139345726910,
                                 0.4679139345726910, 0.3607615730481386, 0.1713244923791704};
    double complex sum = 0.0;
    for (int j = 0; j < NSUB; j++) {
        /* graded: t = tmax u^2 */
        double u0 = (double)j / NSUB, u1 = (double)(j + 1) / NSUB;
        for (int q = 0; q < 6; q++) {
            double u = 0.5 * (u0 + u1) + 0.5 * (u1 - u0) * gx[q];
            double t = tmax * u * u, dt = tmax * 2.0 * u * 0.5 * (u1 - u0) * gw[q];
            double complex k = t * eb;
            sum += cexp(-k * zeta) / (k - I * K) * eb * dt;
        }
    }
    *dI = -1.0 / zeta - I * K * sum;
    return sum;
}

/* S and dS/dr at (r, theta) */
static double complex ursell_S(double K, double r, double th, double complex *dSdr)
{
    double y = r * sin(th), d = r * cos(th);
    double complex dI;
    double complex Iv = ursell_I(K, y, d, &dI);
    double e = exp(-K * d);
    double complex S = (-creal(Iv) + FW_PI * e * sin(K * y)) + I * (FW_PI * e * cos(K * y));
    double complex Sy = (-creal(dI) + FW_PI * K * e * cos(K * y)) + I * (-FW_PI * K * e * sin(K * y));
    double complex Sd = (-creal(-I * dI) - FW_PI * K * e * sin(K * y)) + I * (-FW_PI * K * e * cos(K * y));
    *dSdr = sin(th) * Sy + cos(th) * Sd;
    return S;
}

static void ursell_solve(ursell *u)
{
    enum { NC = 30 };
    int n = u->M + 1;
    double complex A[NC][13], b[NC];
    for (int i = 0; i < NC; i++) {
        double th = 0.5 * FW_PI * (i + 0.5) / NC;
        double complex dS;
        ursell_S(u->K, u->R, th, &dS);
        A[i][0] = dS;
        for (int m = 1; m <= u->M; m++)
            A[i][m] = -(2.0 * m / u->R) * cos(2.0 * m * th) - u->K * cos((2.0 * m - 1.0) * th);
        b[i] = -cos(th);
    }
    /* normal equations A^H A x = A^H b, Gauss-Jordan */
    double complex N[13][14];
    for (int r = 0; r < n; r++) {
        for (int c = 0; c < n; c++) {
            N[r][c] = 0.0;
            for (int i = 0; i < NC; i++) N[r][c] += conj(A[i][r]) * A[i][c];
        }
        N[r][n] = 0.0;
        for (int i = 0; i < NC; i++) N[r][n] += conj(A[i][r]) * b[i];
    }
    for (int c = 0; c < n; c++) {
        int piv = c;
        for (int r = c + 1; r < n; r++)
            if (cabs(N[r][c]) > cabs(N[piv][c])) piv = r;
        for (int k = 0; k <= n; k++) {
            double complex t = N[c][k]; N[c][k] = N[piv][k]; N[piv][k] = t;
        }
        for (int r = 0; r < n; r++) {
            if (r == c) continue;
            double complex f = N[r][c] / N[c][c];
            for (int k = c; k <= n; k++) N[r][k] -= f * N[c][k];
        }
    }
    u->alpha = N[0][n] / N[0][0];
    for (int m = 1; m <= u->M; m++) u->p[m] = N[m][n] / N[m][m];
}

/* a33, b33 and the far-field amplitude per unit heave amplitude */
static void ursell_coeffs(const ursell *u, double w, double *a33, double *b33, double *amp)
{
    enum { NQ = 48 };
    double complex sum = 0.0;
    for (int j = 0; j < NQ; j++) {
        /* Gauss-Legendre by midpoint-refined composite rule in theta */
        double th0 = 0.5 * FW_PI * j / NQ, th1 = 0.5 * FW_PI * (j + 1) / NQ;
        const double gx[2] = {-0.5773502691896258, 0.5773502691896258};
        for (int q = 0; q < 2; q++) {
            double th = 0.5 * (th0 + th1) + 0.5 * (th1 - th0) * gx[q];
            double complex dS;
            double complex phi = u->alpha * ursell_S(u->K, u->R, th, &dS);
            for (int m = 1; m <= u->M; m++)
                phi += u->p[m] * (cos(2.0 * m * th) + u->K * u->R / (2.0 * m - 1.0) *
                                                          cos((2.0 * m - 1.0) * th));
            sum += phi * (-cos(th)) * u->R * 0.5 * (th1 - th0);
        }
    }
    sum *= 2.0;
    *a33 = -RHO * creal(sum);
    *b33 = w * RHO * cimag(sum);
    *amp = u->K * FW_PI * cabs(u->alpha);
}

START_TEST(semicircle_vs_ursell)
{
    const double R = 1.0;
    fw_section2d *s48 = semicircle(R, 48, 0), *s96 = semicircle(R, 96, 0);
    const double KRs[5] = {0.2, 0.5, 1.0, 1.5, 2.0};
    for (int i = 0; i < 5; i++) {
        double K = KRs[i] / R, w = sqrt(K * G);
        ursell u = {K, R, 10, 0.0, {0}};
        ursell_solve(&u);
        double ua, ub, uamp;
        ursell_coeffs(&u, w, &ua, &ub, &uamp);
        /* the reference itself: its energy balance (independent of this solver) */
        double be = RHO * G * G * uamp * uamp / (w * w * w);
        ck_assert_msg(fabs(be / ub - 1.0) < 2e-3, "Ursell KR %g: energy %.5f", KRs[i], be / ub);
        fw_section2d_hydro h48 = solve(s48, w, INFINITY, NULL), h96 = solve(s96, w, INFINITY, NULL);
        /* first-order convergence in 1/N: Richardson 2 x(96) - x(48) */
        double ar = 2.0 * h96.a33 - h48.a33, br = 2.0 * h96.b33 - h48.b33;
        double m = RHO * FW_PI * R * R / 2.0;
        ck_assert_msg(fabs(h96.a33 / ua - 1.0) < 0.01 && fabs(ar / ua - 1.0) < 0.003,
                      "KR %g: a33/(rho pi R^2/2) %.4f (96 panels), %.4f (extrapolated), Ursell %.4f",
                      KRs[i], h96.a33 / m, ar / m, ua / m);
        ck_assert_msg(fabs(h96.b33 / ub - 1.0) < 0.01 && fabs(br / ub - 1.0) < 0.003,
                      "KR %g: b33/(rho pi R^2 w/2) %.4f (96), %.4f (extrap.), Ursell %.4f", KRs[i],
                      h96.b33 / (m * w), br / (m * w), ub / (m * w));
        ck_assert_msg(fabs(h96.wave_amp / uamp - 1.0) < 0.01, "KR %g: amplitude %.4f vs %.4f",
                      KRs[i], h96.wave_amp, uamp);
    }
    fw_section2d_free(s48);
    fw_section2d_free(s96);
}
END_TEST

/* 6. Irregular frequency of a rectangle B/T = 2: the interior Dirichlet
 * eigenvalue K1 B/2 = (pi/2) coth(pi T/B) (closed form, separation of
 * variables). Without the lid the damping spikes there (here it even turns
 * negative); with the lid the coefficients at K1 equal the cubic interpolation
 * from K/K1 = 0.92, 0.96, 1.04, 1.08 (0.1 % for a33, 0.2 % for b33). */
START_TEST(irregular_frequency_lid)
{
    const double B = 20.0, T = 10.0;
    double K1 = (FW_PI / B) / tanh(FW_PI * T / B);
    fw_section2d *lid = rect(B, T, 24, 0), *nolid = rect(B, T, 24, 1);
    ck_assert_double_eq_tol(fw_section2d_k_irregular_(nolid), K1, 1e-12 * K1);
    /* cubic Lagrange interpolation to K1 from K/K1 = 0.92, 0.96, 1.04, 1.08 */
    const double xs[4] = {0.92, 0.96, 1.04, 1.08};
    double la = 0.0, lb = 0.0, nb = 0.0;
    for (int i = 0; i < 4; i++) {
        double wgt = 1.0;
        for (int j = 0; j < 4; j++)
            if (j != i) wgt *= (1.0 - xs[j]) / (xs[i] - xs[j]);
        double w = sqrt(xs[i] * K1 * G);
        fw_section2d_hydro l = solve(lid, w, INFINITY, NULL), n = solve(nolid, w, INFINITY, NULL);
        la += wgt * l.a33;
        lb += wgt * l.b33;
        nb += wgt * n.b33;
    }
    fw_section2d_hydro l0 = solve(lid, sqrt(K1 * G), INFINITY, NULL);
    fw_section2d_hydro n0 = solve(nolid, sqrt(K1 * G), INFINITY, NULL);
    ck_assert_msg(fabs(l0.a33 / la - 1.0) < 1e-3, "lid a33 %g vs interpolated %g", l0.a33, la);
    ck_assert_msg(fabs(l0.b33 / lb - 1.0) < 2e-3, "lid b33 %g vs interpolated %g", l0.b33, lb);
    ck_assert_msg(fabs(n0.b33 / nb - 1.0) > 0.5, "no lid: b33 %g vs interpolated %g (no spike?)",
                  n0.b33, nb);
    ck_assert_int_eq(l0.flags & FW_SECTION2D_NEAR_IRREGULAR, 0);
    ck_assert_int_eq(n0.flags & FW_SECTION2D_NEAR_IRREGULAR, FW_SECTION2D_NEAR_IRREGULAR);
    /* away from K1 lid and no lid agree (both solve the same exterior problem) */
    fw_section2d_hydro la5 = solve(lid, sqrt(0.5 * K1 * G), INFINITY, NULL);
    fw_section2d_hydro na5 = solve(nolid, sqrt(0.5 * K1 * G), INFINITY, NULL);
    ck_assert_msg(fabs(la5.a33 / na5.a33 - 1.0) < 0.005 && fabs(la5.b33 / na5.b33 - 1.0) < 0.005,
                  "lid %g %g vs no lid %g %g", la5.a33, la5.b33, na5.a33, na5.b33);
    fw_section2d_free(lid);
    fw_section2d_free(nolid);
}
END_TEST

/* 7. Convergence with the number of panels: 24 vs 48 within 1.1 % (a33, b33)
 * for the semicircle, a rectangle and a bilge-radius midship section, deep and
 * h/T = 1.5 (observed at most 1.05 %, the semicircle in shallow water). The
 * method converges like 1/N (constant sources, midpoint collocation): the
 * 48-96 difference is half the 24-48 one, so the 24-panel error is about twice
 * the 24-48 difference. */
START_TEST(panel_convergence)
{
    double y[12], z[12];
    int n = 0;
    y[n] = 0.0; z[n] = -9.5; n++;
    for (int i = 0; i <= 8; i++) {
        double a = -0.5 * FW_PI + 0.5 * FW_PI * i / 8.0;
        y[n] = 10.2 + 2.5 * cos(a);
        z[n] = -7.0 + 2.5 * sin(a);
        n++;
    }
    y[n] = 12.7; z[n] = 0.0; n++;
    fw_section2d_opts o24 = {24, 0}, o48 = {48, 0};
    fw_section2d *m24 = fw_section2d_new(y, z, (size_t)n, &o24, NULL);
    fw_section2d *m48 = fw_section2d_new(y, z, (size_t)n, &o48, NULL);
    fw_section2d *c24 = semicircle(5.0, 24, 0), *c48 = semicircle(5.0, 48, 0);
    fw_section2d *r24 = rect(20.0, 8.0, 24, 0), *r48 = rect(20.0, 8.0, 48, 0);
    ck_assert(m24 && m48);
    const fw_section2d *a[3] = {m24, c24, r24}, *b[3] = {m48, c48, r48};
    const double T[3] = {9.5, 5.0, 8.0};
    for (int k = 0; k < 3; k++)
        for (int deep = 0; deep < 2; deep++)
            for (double w = 0.3; w < 1.6; w += 0.4) {
                double h = deep ? INFINITY : 1.5 * T[k];
                fw_section2d_hydro x = solve(a[k], w, h, NULL), X = solve(b[k], w, h, NULL);
                ck_assert_msg(fabs(x.a33 / X.a33 - 1.0) < 0.011,
                              "section %d h %g w %g: a33 %g (24) vs %g (48)", k, h, w, x.a33, X.a33);
                /* b33 relative to the larger of b33 and omega a33 (b33 -> 0 at high frequency) */
                double sc = fmax(X.b33, w * X.a33);
                ck_assert_msg(fabs(x.b33 - X.b33) < 0.011 * sc,
                              "section %d h %g w %g: b33 %g (24) vs %g (48)", k, h, w, x.b33, X.b33);
            }
    /* first order: semicircle, deep, omega = 1.1: (a24 - a48) / (a48 - a96) = 2 */
    {
        fw_section2d *c96 = semicircle(5.0, 96, 0);
        double x24 = solve(c24, 1.1, INFINITY, NULL).a33, x48 = solve(c48, 1.1, INFINITY, NULL).a33;
        double x96 = solve(c96, 1.1, INFINITY, NULL).a33;
        double q = (x24 - x48) / (x48 - x96);
        ck_assert_msg(q > 1.7 && q < 2.3, "convergence ratio %g", q);
        fw_section2d_free(c96);
    }
    fw_section2d_free(m24); fw_section2d_free(m48);
    fw_section2d_free(c24); fw_section2d_free(c48);
    fw_section2d_free(r24); fw_section2d_free(r48);
}
END_TEST

/* Froude-Krylov: closed form for a rectangle (n3 = -1 on the bottom only):
 * f_FK = rho g e^{-kT} int e^{-i k y sin b} dy = rho g e^{-kT} 2 sin(k B sin b/2)/(k sin b)
 * in deep water, with cosh k(h-T)/cosh kh in finite depth; long waves -> rho g B
 * (the hydrostatic force of a crest, elevation Re e^{i w t}: hand derivation). */
START_TEST(froude_krylov_closed_form)
{
    const double B = 20.0, T = 8.0;
    fw_section2d *s = rect(B, T, 24, 0);
    const double hs[2] = {INFINITY, 12.0};
    for (int ih = 0; ih < 2; ih++)
        for (double beta = 0.0; beta < 3.2; beta += 0.5)
            for (double w = 0.2; w < 1.6; w += 0.35) {
                double h = hs[ih], k = kwave(w, h), sb = sin(beta);
                fw_section2d_wave wv = {w, k, beta};
                fw_section2d_hydro hd = solve(s, w, h, &wv);
                double depthf = isfinite(h) ? cosh(k * (h - T)) / cosh(k * h) : exp(-k * T);
                double yint = fabs(sb) > 1e-12 ? 2.0 * sin(0.5 * k * B * sb) / (k * sb) : B;
                double ref = RHO * G * depthf * yint;
                ck_assert_msg(fabs(hd.f_fk.re - ref) < 1e-9 * RHO * G * B && fabs(hd.f_fk.im) < 1e-9 * RHO * G * B,
                              "h %g beta %g w %g: f_fk %g%+gi vs %g", h, beta, w, hd.f_fk.re,
                              hd.f_fk.im, ref);
            }
    /* long waves */
    fw_section2d_wave wl = {1e-3, kwave(1e-3, 12.0), FW_PI};
    fw_section2d_hydro hl = solve(s, 1e-3, 12.0, &wl);
    ck_assert_double_eq_tol(hl.f_fk.re, RHO * G * B, 1e-4 * RHO * G * B);
    fw_section2d_free(s);
}
END_TEST

/* The finite-depth Green function: John's eigenfunction series against the
 * integral form (two independent representations), its field-point gradient
 * against central differences, and the deep-water limit approached like 1/h^2. */
START_TEST(green_function_forms)
{
    const double K = 0.3, h = 2.0;
    const double pts[5][4] = {{0.6, -0.2, 0.0, -0.5}, {1.0, -0.1, 0.0, -0.1}, {1.5, -1.9, 0.2, -1.5},
                              {2.5, 0.0, 0.0, 0.0}, {1.2, -1.0, 0.1, -0.3}};
    for (int i = 0; i < 5; i++) {
        fw_complex a[3], b[3];
        ck_assert_int_eq(fw_section2d_green_(K, h, pts[i][0], pts[i][1], pts[i][2], pts[i][3],
                                             FW_S2D_GREEN_INTEGRAL, a), 0);
        ck_assert_int_eq(fw_section2d_green_(K, h, pts[i][0], pts[i][1], pts[i][2], pts[i][3],
                                             FW_S2D_GREEN_SERIES, b), 0);
        for (int t = 0; t < 3; t++) {
            ck_assert_msg(fabs(a[t].re - b[t].re) < 1e-7 && fabs(a[t].im - b[t].im) < 1e-7,
                          "point %d comp %d: integral %.9f%+.9fi series %.9f%+.9fi", i, t, a[t].re,
                          a[t].im, b[t].re, b[t].im);
        }
    }
    /* shallow water, small K: the graded k-quadrature */
    for (double w = 0.4; w > 0.005; w *= 0.5) {
        double Ks = w * w / G;
        fw_complex a[3], b[3];
        fw_section2d_green_(Ks, 6.5, 3.3, -2.0, 0.1, -4.5, FW_S2D_GREEN_INTEGRAL, a);
        fw_section2d_green_(Ks, 6.5, 3.3, -2.0, 0.1, -4.5, FW_S2D_GREEN_SERIES, b);
        ck_assert_msg(fabs(a[0].re - b[0].re) < 1e-6 * (1.0 + fabs(b[0].im)), "w %g: %.9f vs %.9f",
                      w, a[0].re, b[0].re);
    }
    /* gradient vs central differences (deep and finite) */
    const double hh[2] = {INFINITY, 2.0};
    for (int ih = 0; ih < 2; ih++) {
        double y = 0.7, z = -0.4, eta = 0.2, zeta = -0.9, d = 1e-5;
        fw_complex g0[3], gp[3], gm[3];
        fw_section2d_green_(K, hh[ih], y, z, eta, zeta, FW_S2D_GREEN_AUTO, g0);
        fw_section2d_green_(K, hh[ih], y + d, z, eta, zeta, FW_S2D_GREEN_AUTO, gp);
        fw_section2d_green_(K, hh[ih], y - d, z, eta, zeta, FW_S2D_GREEN_AUTO, gm);
        ck_assert_double_eq_tol(g0[1].re, (gp[0].re - gm[0].re) / (2 * d), 1e-6);
        ck_assert_double_eq_tol(g0[1].im, (gp[0].im - gm[0].im) / (2 * d), 1e-6);
        fw_section2d_green_(K, hh[ih], y, z + d, eta, zeta, FW_S2D_GREEN_AUTO, gp);
        fw_section2d_green_(K, hh[ih], y, z - d, eta, zeta, FW_S2D_GREEN_AUTO, gm);
        ck_assert_double_eq_tol(g0[2].re, (gp[0].re - gm[0].re) / (2 * d), 1e-6);
        ck_assert_double_eq_tol(g0[2].im, (gp[0].im - gm[0].im) / (2 * d), 1e-6);
    }
    /* free-surface condition dG/dz = K G on z = 0 (the defining property) */
    for (int ih = 0; ih < 2; ih++) {
        fw_complex g0[3];
        fw_section2d_green_(K, hh[ih], 0.9, 0.0, 0.1, -0.7, FW_S2D_GREEN_AUTO, g0);
        ck_assert_double_eq_tol(g0[2].re, K * g0[0].re, 1e-8);
        ck_assert_double_eq_tol(g0[2].im, K * g0[0].im, 1e-8);
    }
    /* bottom condition dG/dz = 0 on z = -h */
    {
        fw_complex g0[3];
        fw_section2d_green_(K, 2.0, 0.4, -2.0, 0.1, -0.7, FW_S2D_GREEN_AUTO, g0);
        ck_assert(fabs(g0[2].re) < 1e-8 && fabs(g0[2].im) < 1e-8);
    }
    /* deep-water limit like 1/h^2: h^2 (G_h - G_inf) settles */
    fw_complex gd[3];
    fw_section2d_green_(K, INFINITY, 0.7, -0.3, 0.1, -0.6, FW_S2D_GREEN_AUTO, gd);
    double c[3];
    const double hl[3] = {81.0, 243.0, 729.0};
    for (int i = 0; i < 3; i++) {
        fw_complex g[3];
        fw_section2d_green_(K, hl[i], 0.7, -0.3, 0.1, -0.6, FW_S2D_GREEN_AUTO, g);
        c[i] = (g[0].re - gd[0].re) * hl[i] * hl[i];
    }
    ck_assert_msg(fabs(c[2] / c[1] - 1.0) < 0.05 && fabs(c[1] / c[0] - 1.0) < 0.1,
                  "h^2 (G_h - G_deep) = %g %g %g", c[0], c[1], c[2]);
}
END_TEST

/* e^w E1(w): the solver's fast path (series / Taylor lattice) against the
 * reference evaluation over the second quadrant, and the reference against
 * closed values: E1(x) for real x > 0 (Abramowitz & Stegun Table 5.1:
 * E1(1) = 0.219383934395520, e^5 E1(5) = 0.170422176], and the branch:
 * Im E1(-x + i0) = -pi. */
START_TEST(exponential_integral)
{
    double worst = 0.0;
    for (double re = -17.0; re <= 0.0; re += 0.173)
        for (double im = 0.0; im <= 17.0; im += 0.161) {
            if (hypot(re, im) < 1e-3) continue;
            fw_complex a[2], b[2];
            ck_assert_int_eq(fw_section2d_e1_(re, im, 0, a), 0);
            ck_assert_int_eq(fw_section2d_e1_(re, im, 1, b), 0);
            double e = hypot(a[0].re - b[0].re, a[0].im - b[0].im) / hypot(a[0].re, a[0].im);
            if (e > worst) worst = e;
        }
    ck_assert_msg(worst < 1e-8, "fast vs reference e^w E1(w): %g", worst);
    fw_complex o[2];
    fw_section2d_e1_(1.0, 0.0, 0, o);
    ck_assert_double_eq_tol(o[0].re * exp(-1.0), 0.219383934395520, 1e-13);
    fw_section2d_e1_(5.0, 0.0, 0, o);
    ck_assert_double_eq_tol(o[0].re, 0.170422176, 1e-9);
    fw_section2d_e1_(-2.0, 0.0, 0, o);
    ck_assert_double_eq_tol(o[0].im * exp(2.0), -FW_PI, 1e-12);
}
END_TEST

/* 8. Bad input names the field; the section approaches deep water with depth. */
/* A zero-thickness fin on the centre plane below a section (the S175's transom station has one)
 * moves no water in heave: the section with the fin must give the coefficients of the section
 * without it (reference: the same solver on the contour without the fin), and they must vary
 * smoothly with frequency (before the fix its panels lay on their mirror images and a33 jumped
 * between -1.7e5 and 3e4 kg/m from one frequency to the next). */
START_TEST(centre_plane_fin_ignored)
{
    const double yf[] = {0.0, 0.0, 0.0, 0.0, 0.412, 0.43, 0.85}, zf[] = {-0.78, -0.64, -0.5, -0.48, -0.25, -0.24, 0.0};
    const double y0[] = {0.0, 0.412, 0.43, 0.85}, z0[] = {-0.48, -0.25, -0.24, 0.0};
    fw_error e = {0};
    fw_section2d *a = fw_section2d_new(yf, zf, 7, NULL, &e), *b = fw_section2d_new(y0, z0, 4, NULL, &e);
    ck_assert_ptr_nonnull(a);
    ck_assert_ptr_nonnull(b);
    double prev = NAN;
    for (double w = 0.30; w < 0.76; w += 0.01) {
        fw_section2d_hydro ha, hb;
        ck_assert_int_eq(fw_section2d_solve(a, w, INFINITY, 1025.0, 9.81, NULL, &ha, &e), FW_OK);
        ck_assert_int_eq(fw_section2d_solve(b, w, INFINITY, 1025.0, 9.81, NULL, &hb, &e), FW_OK);
        ck_assert_double_eq_tol(ha.a33, hb.a33, 1e-9 * fabs(hb.a33));
        ck_assert_double_eq_tol(ha.b33, hb.b33, 1e-9 * fabs(hb.b33));
        ck_assert(ha.a33 > 0.0 && ha.b33 > 0.0);
        if (!isnan(prev)) ck_assert_msg(fabs(ha.a33 - prev) < 0.02 * prev, "a33 jumps at %g: %g -> %g", w, prev, ha.a33);
        prev = ha.a33;
    }
    fw_section2d_free(a);
    fw_section2d_free(b);
}
END_TEST

START_TEST(bad_input_and_deep_limit)
{
    fw_error e = {0};
    double y[3] = {0.0, 5.0, 5.0}, z[3] = {-4.0, -4.0, 0.0};
    ck_assert_ptr_null(fw_section2d_new(y, z, 1, NULL, &e));
    ck_assert_int_eq(e.code, FW_EINVAL);
    ck_assert_str_eq(e.field, "section");
    double yb[3] = {0.0, -5.0, 5.0};
    ck_assert_ptr_null(fw_section2d_new(yb, z, 3, NULL, &e));
    ck_assert_str_eq(e.field, "section");
    double zb[3] = {-4.0, 1.0, 0.0};
    ck_assert_ptr_null(fw_section2d_new(y, zb, 3, NULL, &e));
    double y0[3] = {1.0, 5.0, 5.0};
    ck_assert_ptr_null(fw_section2d_new(y0, z, 3, NULL, &e));
    ck_assert_msg(strstr(e.message, "centre plane") != NULL, "%s", e.message);
    double zl[3] = {-4.0, -4.0, -1.0};
    ck_assert_ptr_null(fw_section2d_new(y, zl, 3, NULL, &e));
    ck_assert_msg(strstr(e.message, "waterline") != NULL, "%s", e.message);
    double zz[3] = {0.0, 0.0, 0.0};
    ck_assert_ptr_null(fw_section2d_new(y, zz, 3, NULL, &e));
    ck_assert_msg(strstr(e.message, "area") != NULL, "%s", e.message);
    /* self-crossing: keel -> (6,-1) -> (2,-4) -> (4, 0) */
    double yc[5] = {0.0, 6.0, 6.0, 2.0, 4.0}, zc[5] = {-3.0, -3.0, -1.0, -4.0, 0.0};
    ck_assert_ptr_null(fw_section2d_new(yc, zc, 5, NULL, &e));
    ck_assert_msg(strstr(e.message, "crosses") != NULL, "%s", e.message);
    fw_section2d_opts bad = {1, 0};
    ck_assert_ptr_null(fw_section2d_new(y, z, 3, &bad, &e));
    ck_assert_str_eq(e.field, "n_panels");
    ck_assert_ptr_null(fw_section2d_new(NULL, z, 3, NULL, &e));
    fw_section2d_free(NULL);

    fw_section2d *s = fw_section2d_new(y, z, 3, NULL, &e);
    ck_assert_ptr_nonnull(s);
    ck_assert_double_eq_tol(fw_section2d_beam(s), 10.0, 1e-12);
    ck_assert_double_eq_tol(fw_section2d_draft(s), 4.0, 1e-12);
    ck_assert_double_eq_tol(fw_section2d_area(s), 40.0, 1e-12);
    fw_section2d_hydro hd;
    ck_assert_int_eq(fw_section2d_solve(s, 0.5, 4.0, RHO, G, NULL, &hd, &e), FW_EDOMAIN);
    ck_assert_str_eq(e.field, "depth_m");
    ck_assert_int_eq(fw_section2d_solve(s, 0.5, 3.0, RHO, G, NULL, &hd, &e), FW_EDOMAIN);
    ck_assert_int_eq(fw_section2d_solve(s, 0.5, NAN, RHO, G, NULL, &hd, &e), FW_EDOMAIN);
    ck_assert_int_eq(fw_section2d_solve(s, 0.0, INFINITY, RHO, G, NULL, &hd, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "omega_e");
    ck_assert_int_eq(fw_section2d_solve(s, 0.5, INFINITY, -1.0, G, NULL, &hd, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "rho");
    ck_assert_int_eq(fw_section2d_solve(s, 0.5, INFINITY, RHO, 0.0, NULL, &hd, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "g");
    fw_section2d_wave wb = {0.5, -1.0, 0.0};
    ck_assert_int_eq(fw_section2d_solve(s, 0.5, INFINITY, RHO, G, &wb, &hd, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "k_rad_m");
    ck_assert_int_eq(fw_section2d_solve(s, 0.5, INFINITY, RHO, G, NULL, NULL, &e), FW_EINVAL);

    /* the coarse-keel-gap flag: 24 panels on 9 m of contour are 0.375 m long */
    ck_assert_int_eq(solve(s, 0.5, 4.5, NULL).flags & FW_SECTION2D_COARSE_GAP, 0);
    ck_assert_int_eq(solve(s, 0.5, 4.2, NULL).flags & FW_SECTION2D_COARSE_GAP,
                     FW_SECTION2D_COARSE_GAP);
    ck_assert_int_eq(solve(s, 0.5, INFINITY, NULL).flags, 0);
    /* deep limit: |x(h) - x(inf)| falls like 1/h^2 (doubling h: ratio ~4) */
    fw_section2d_hydro dp = solve(s, 0.8, INFINITY, NULL);
    double da[3], db[3];
    const double hs[3] = {40.0, 80.0, 160.0};
    for (int i = 0; i < 3; i++) {
        fw_section2d_hydro x = solve(s, 0.8, hs[i], NULL);
        da[i] = fabs(x.a33 - dp.a33);
        db[i] = fabs(x.b33 - dp.b33);
    }
    ck_assert_msg(da[2] < 1e-3 * dp.a33, "a33 at h = 160: %g off", da[2]);
    ck_assert_msg(da[0] / da[1] > 3.0 && da[0] / da[1] < 5.5 && da[1] / da[2] > 3.0 &&
                      da[1] / da[2] < 5.5,
                  "a33 differences %g %g %g", da[0], da[1], da[2]);
    ck_assert_msg(db[2] < 1e-3 * dp.b33, "b33 at h = 160: %g off", db[2]);
    fw_section2d_free(s);
}
END_TEST

Suite *section2d_suite(void);
Suite *section2d_suite(void)
{
    Suite *s = suite_create("section2d");
    TCase *tc = tcase_create("section2d");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, energy_balance);
    tcase_add_test(tc, haskind_vs_direct);
    tcase_add_test(tc, shallow_long_wave_damping);
    tcase_add_test(tc, keel_gap_added_mass);
    tcase_add_test(tc, semicircle_vs_ursell);
    tcase_add_test(tc, irregular_frequency_lid);
    tcase_add_test(tc, panel_convergence);
    tcase_add_test(tc, froude_krylov_closed_form);
    tcase_add_test(tc, green_function_forms);
    tcase_add_test(tc, exponential_integral);
    tcase_add_test(tc, bad_input_and_deep_limit);
    tcase_add_test(tc, centre_plane_fin_ignored);
    suite_add_tcase(s, tc);
    return s;
}
