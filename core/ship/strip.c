/* Strip-theory heave and pitch (Salvesen, Tuck & Faltinsen 1970 with transom
 * terms), in deep and finite depth: fairway/strip.h, docs/strip_theory.md. */
#include "fairway/strip.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fairway/numeric.h"
#include "fairway/section2d.h"
#include "fairway/waves.h"

#define DEFAULT_RHO 1025.0
#define DEFAULT_CACHE 64

static double complex cx(fw_complex z) { return z.re + I * z.im; }
static fw_complex fc(double complex z) { fw_complex r = {creal(z), cimag(z)}; return r; }

/* ------------------------------------------------------------ assembly */

/* Trapezoid of complex values on uneven x. */
static double complex trapz_c(const double *x, const double complex *y, size_t n)
{
    double complex s = 0.0;
    for (size_t i = 0; i + 1 < n; i++) s += 0.5 * (x[i + 1] - x[i]) * (y[i] + y[i + 1]);
    return s;
}

static double trapz_r(const double *x, const double *y, size_t n, int power)
{
    double s = 0.0;
    for (size_t i = 0; i + 1 < n; i++) {
        double y0 = y[i], y1 = y[i + 1];
        for (int p = 0; p < power; p++) { y0 *= x[i]; y1 *= x[i + 1]; }
        s += 0.5 * (x[i + 1] - x[i]) * (y0 + y1);
    }
    return s;
}

int fw_strip_assemble(const fw_strip_sections *s, const fw_strip_body *b, const fw_strip_wave *w,
                      fw_complex *heave, fw_complex *pitch, fw_strip_coefficients *coef, fw_error *err)
{
    if (!s || !b || !w) return fw_error_set(err, FW_EINVAL, NULL, "strip: NULL argument");
    const size_t n = s->n;
    if (n < 2) return fw_error_set(err, FW_EINVAL, "stations", "need >= 2 stations, got %zu", n);
    if (!s->x_m || !s->a33 || !s->b33 || !s->f_fk || !s->f_d || !s->b_w)
        return fw_error_set(err, FW_EINVAL, "stations", "strip: NULL station array");
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(s->x_m[i]) || (i > 0 && !(s->x_m[i] > s->x_m[i - 1])))
            return fw_error_set(err, FW_EINVAL, "x_m", "stations not strictly increasing at index %zu", i);
        if (!isfinite(s->a33[i]) || !isfinite(s->b33[i]) || !isfinite(s->b_w[i]) || !isfinite(s->f_fk[i].re) ||
            !isfinite(s->f_fk[i].im) || !isfinite(s->f_d[i].re) || !isfinite(s->f_d[i].im))
            return fw_error_set(err, FW_EINVAL, "section", "station %zu: non-finite coefficient", i);
    }
    if (!(b->mass_kg > 0.0) || !isfinite(b->mass_kg)) return fw_error_set(err, FW_EINVAL, "mass_kg", "must be > 0, got %g", b->mass_kg);
    if (!(b->kyy_m > 0.0) || !isfinite(b->kyy_m)) return fw_error_set(err, FW_EINVAL, "kyy_m", "must be > 0, got %g", b->kyy_m);
    if (!(b->rho > 0.0) || !(b->g > 0.0)) return fw_error_set(err, FW_EINVAL, "rho_kg_m3", "rho and g must be > 0");
    if (!(b->volume_m3 >= 0.0) || !isfinite(b->kb_m) || !isfinite(b->kg_m))
        return fw_error_set(err, FW_EINVAL, "volume_m3", "volume, kb_m and kg_m must be finite");
    const double we = w->omega_e_rad_s, U = w->speed_m_s, k = w->k_rad_m;
    if (!(we != 0.0) || !isfinite(we)) return fw_error_set(err, FW_EINVAL, "omega_e_rad_s", "must be finite and != 0, got %g", we);
    if (!(U >= 0.0) || !isfinite(U)) return fw_error_set(err, FW_EINVAL, "speed_kn", "must be >= 0");
    if (!(k >= 0.0) || !isfinite(k) || !isfinite(w->heading_rad))
        return fw_error_set(err, FW_EINVAL, "k_rad_m", "wave number and heading must be finite");

    double complex *c = malloc(4 * n * sizeof *c);
    if (!c) return fw_error_set(err, FW_ENOMEM, NULL, "strip: out of memory");
    double complex *t1 = c + n, *t2 = c + 2 * n, *fd = c + 3 * n;
    const double *x = s->x_m;
    const double cb = cos(w->heading_rad);

    /* complex sectional added mass c = a - i b / omega_e (signed omega_e: the
       coefficients at -|omega_e| are the conjugates, docs/strip_theory.md) */
    for (size_t i = 0; i < n; i++) {
        c[i] = s->a33[i] - I * s->b33[i] / we;
        t1[i] = x[i] * c[i];
        t2[i] = x[i] * x[i] * c[i];
    }
    const double complex I0 = trapz_c(x, c, n), I1 = trapz_c(x, t1, n), I2 = trapz_c(x, t2, n);
    const double complex cA = c[0];
    const double xA = x[0];
    const double w2 = we * we;
    /* radiation impedances Z_jk = -(force j per unit motion k) = -omega_e^2 A_jk + i omega_e B_jk */
    double complex Z33 = -w2 * I0 + I * we * U * cA;
    double complex Z35 = w2 * I1 + I * we * U * I0 + U * (U - I * we * xA) * cA;
    double complex Z53 = w2 * I1 - I * we * U * I0 - I * we * U * xA * cA;
    double complex Z55 = -w2 * I2 - U * U * I0 - U * xA * (U - I * we * xA) * cA;

    /* hydrostatics from the station breadths (consistent with the Froude-Krylov integral) */
    const double rg = b->rho * b->g;
    const double C33 = rg * trapz_r(x, s->b_w, n, 0);
    const double C35 = -rg * trapz_r(x, s->b_w, n, 1);
    const double C55 = rg * trapz_r(x, s->b_w, n, 2) + rg * b->volume_m3 * (b->kb_m - b->kg_m);

    /* excitation per unit wave amplitude at the origin */
    for (size_t i = 0; i < n; i++) {
        double complex e = cexp(-I * k * x[i] * cb);
        double complex d = cx(s->f_d[i]);
        if (we < 0.0) d = -conj(d); /* f_D at -|omega_e| from the solve at +|omega_e| */
        fd[i] = d * e;
        c[i] = cx(s->f_fk[i]) * e + fd[i]; /* reuse c: total sectional force */
        t1[i] = x[i] * c[i];
    }
    const double complex Ftot = trapz_c(x, c, n), Mtot = trapz_c(x, t1, n), Fd = trapz_c(x, fd, n);
    const double complex ui = U / (I * we);
    double complex F3 = Ftot + ui * fd[0];
    double complex F5 = -Mtot - ui * Fd - ui * xA * fd[0];
    free(c);

    const double m = b->mass_kg, I55 = m * b->kyy_m * b->kyy_m;
    double complex K33 = -w2 * m + Z33 + C33, K35 = Z35 + C35, K53 = Z53 + C35, K55 = -w2 * I55 + Z55 + C55;
    double complex det = K33 * K55 - K35 * K53;
    if (!(cabs(det) > 0.0) || !isfinite(creal(det)) || !isfinite(cimag(det)))
        return fw_error_set(err, FW_ERANGE, "omega_rad_s", "singular heave-pitch system at omega %g rad/s", w->omega_rad_s);
    double complex h3 = (F3 * K55 - K35 * F5) / det;
    double complex h5 = (K33 * F5 - K53 * F3) / det;
    if (heave) *heave = fc(h3);
    if (pitch) *pitch = fc(h5);
    if (coef) {
        double complex Z[2][2] = {{Z33, Z35}, {Z53, Z55}};
        for (int j = 0; j < 2; j++)
            for (int l = 0; l < 2; l++) {
                coef->A[j][l] = -creal(Z[j][l]) / w2;
                coef->B[j][l] = cimag(Z[j][l]) / we;
            }
        coef->C[0][0] = C33;
        coef->C[0][1] = coef->C[1][0] = C35;
        coef->C[1][1] = C55;
        coef->F[0] = fc(F3);
        coef->F[1] = fc(F5);
    }
    return FW_OK;
}

int fw_strip_quasi_static(const fw_strip_sections *s, const fw_strip_body *b, const fw_strip_wave *w,
                          fw_complex *heave, fw_complex *pitch, fw_error *err)
{
    if (!s || !b || !w || s->n < 2 || !s->x_m || !s->f_fk || !s->b_w)
        return fw_error_set(err, FW_EINVAL, NULL, "strip: NULL argument");
    const size_t n = s->n;
    const double *x = s->x_m;
    const double cb = cos(w->heading_rad), k = w->k_rad_m;
    double complex F3 = 0.0, F5 = 0.0;
    for (size_t i = 0; i + 1 < n; i++) {
        double complex f0 = cx(s->f_fk[i]) * cexp(-I * k * x[i] * cb), f1 = cx(s->f_fk[i + 1]) * cexp(-I * k * x[i + 1] * cb);
        double h = 0.5 * (x[i + 1] - x[i]);
        F3 += h * (f0 + f1);
        F5 -= h * (x[i] * f0 + x[i + 1] * f1);
    }
    const double rg = b->rho * b->g;
    const double C33 = rg * trapz_r(x, s->b_w, n, 0), C35 = -rg * trapz_r(x, s->b_w, n, 1);
    const double C55 = rg * trapz_r(x, s->b_w, n, 2) + rg * b->volume_m3 * (b->kb_m - b->kg_m);
    const double det = C33 * C55 - C35 * C35;
    if (!(fabs(det) > 0.0) || !isfinite(det)) return fw_error_set(err, FW_ERANGE, "section", "singular hydrostatic restoring");
    if (heave) *heave = fc((F3 * C55 - C35 * F5) / det);
    if (pitch) *pitch = fc((C33 * F5 - C35 * F3) / det);
    return FW_OK;
}

/* ------------------------------------------------------------ the ship */

void fw_strip_ship_init(fw_strip_ship *s, const fw_hull *hull, double draft_m)
{
    if (!s) return;
    memset(s, 0, sizeof *s);
    s->hull = hull;
    s->draft_m = draft_m;
    s->mass_kg = NAN;
    s->lcg_m = NAN;
    s->vcg_m = NAN;
    s->kyy_m = NAN;
}

static int check_axis(const double *v, size_t n, const char *field, double lo, double hi, int allow_inf_last,
                      double scale, fw_error *err)
{
    if (!v || n < 1) return fw_error_set(err, FW_EINVAL, field, "empty grid");
    for (size_t i = 0; i < n; i++) {
        double x = v[i];
        int inf_ok = allow_inf_last && i == n - 1 && x == INFINITY;
        if (!inf_ok && (!isfinite(x) || x < lo || x > hi))
            return fw_error_set(err, FW_EINVAL, field, "value %zu (%g) outside %g..%g", i, x * scale, lo * scale, hi * scale);
        if (i > 0 && !(x > v[i - 1]))
            return fw_error_set(err, FW_EINVAL, field, "not increasing at index %zu (%g after %g)", i, x * scale, v[i - 1] * scale);
    }
    return FW_OK;
}

typedef struct station {
    fw_section2d *sec; /* NULL: dry */
    double x, bw;
} station;

static void free_stations(station *st, size_t n)
{
    if (!st) return;
    for (size_t i = 0; i < n; i++) fw_section2d_free(st[i].sec);
    free(st);
}

/* Sections of the hull at the draft. */
static int make_stations(const fw_strip_ship *ship, station **out, size_t *nout, size_t *nwet, fw_error *err)
{
    const fw_hull *h = ship->hull;
    size_t ns = fw_hull_n_stations(h);
    station *st = calloc(ns ? ns : 1, sizeof *st);
    size_t cap = 64;
    double *y = malloc(cap * sizeof *y), *z = malloc(cap * sizeof *z);
    int rc = FW_OK;
    if (!st || !y || !z) { rc = fw_error_set(err, FW_ENOMEM, NULL, "strip: out of memory"); goto fail; }
    *nwet = 0;
    fw_section2d_opts o = {ship->n_panels, 0};
    for (size_t i = 0; i < ns; i++) {
        size_t np = 0;
        st[i].x = fw_hull_station_x(h, i);
        rc = fw_hull_section_contour(h, i, ship->draft_m, y, z, cap, &np, err);
        if (rc == FW_ERANGE) {
            cap = np + 8;
            double *y2 = realloc(y, cap * sizeof *y), *z2 = y2 ? realloc(z, cap * sizeof *z) : NULL;
            if (y2) y = y2;
            if (!y2 || !z2) { rc = fw_error_set(err, FW_ENOMEM, NULL, "strip: out of memory"); goto fail; }
            z = z2;
            rc = fw_hull_section_contour(h, i, ship->draft_m, y, z, cap, &np, err);
        }
        if (rc) goto fail;
        if (np < 2) continue;
        double ymax = 0.0, zmin = 0.0;
        for (size_t j = 0; j < np; j++) { ymax = fmax(ymax, y[j]); zmin = fmin(zmin, z[j]); }
        if (!(ymax > 1e-6) || !(zmin < -1e-6)) continue; /* a line, no area: dry */
        st[i].bw = 2.0 * y[np - 1];
        fw_error e = {0};
        st[i].sec = fw_section2d_new(y, z, np, &o, &e);
        if (!st[i].sec) {
            rc = fw_error_set(err, e.code ? e.code : FW_EINVAL, "section", "station %zu (x = %.3f m): %s", i, st[i].x, e.message);
            goto fail;
        }
        (*nwet)++;
    }
    free(y);
    free(z);
    *out = st;
    *nout = ns;
    return FW_OK;
fail:
    free(y);
    free(z);
    free_stations(st, ns);
    return rc ? rc : FW_EINVAL;
}

/* The ship's figures a computation uses, its defaults applied (draft T, length L, density, gravity,
 * pitch radius of gyration, height of the centre of gravity above base). */
typedef struct strip_setup {
    double T, L, rho, g, kyy, kg;
} strip_setup;

/* Validate the ship and the grid (docs/strip_theory.md: the inputs and their defaults). */
static int check_inputs(const fw_strip_ship *ship, const fw_strip_grid *grid, strip_setup *su, fw_error *err)
{
    if (!ship->hull) return fw_error_set(err, FW_EINVAL, "hull", "no hull");
    const fw_hull *h = ship->hull;
    const double T = ship->draft_m, L = fw_hull_lpp(h);
    if (!(T > 0.0) || !isfinite(T)) return fw_error_set(err, FW_EINVAL, "draft_m", "must be > 0, got %g", T);
    double tmax = fw_hull_max_draft(h);
    if (T > tmax * (1.0 + 1e-12))
        return fw_error_set(err, FW_EINVAL, "draft_m", "%g m is above the highest offset of the hull (%g m)", T, tmax);
    const double rho = ship->rho_kg_m3 > 0.0 ? ship->rho_kg_m3 : DEFAULT_RHO;
    const double g = ship->g > 0.0 ? ship->g : FW_GRAVITY;
    if (ship->rho_kg_m3 < 0.0 || isnan(ship->rho_kg_m3)) return fw_error_set(err, FW_EINVAL, "rho_kg_m3", "must be > 0, got %g", ship->rho_kg_m3);
    const double kyy = isnan(ship->kyy_m) ? 0.25 * L : ship->kyy_m;
    if (!(kyy > 0.0) || !isfinite(kyy)) return fw_error_set(err, FW_EINVAL, "kyy_m", "pitch radius of gyration must be > 0, got %g", kyy);
    if (!isnan(ship->mass_kg) && !(ship->mass_kg > 0.0 && isfinite(ship->mass_kg)))
        return fw_error_set(err, FW_EINVAL, "mass_kg", "must be > 0, got %g", ship->mass_kg);
    if (!isnan(ship->lcg_m) && !(fabs(ship->lcg_m) <= 0.5 * L))
        return fw_error_set(err, FW_EINVAL, "lcg_m", "must be within +-Lpp/2 of midships, got %g", ship->lcg_m);
    const double kg = isnan(ship->vcg_m) ? T : ship->vcg_m;
    if (!isfinite(kg) || kg < 0.0) return fw_error_set(err, FW_EINVAL, "vcg_m", "must be >= 0 above base, got %g", kg);
    int rc;
    if ((rc = check_axis(grid->speed_m_s, grid->n_speed, "speed_kn", 0.0, 30.0, 0, 1.0 / FW_KNOT_M_S, err))) return rc;
    if ((rc = check_axis(grid->heading_rad, grid->n_heading, "heading_deg", 0.0, FW_PI * (1 + 1e-12), 0, 180.0 / FW_PI, err))) return rc;
    if ((rc = check_axis(grid->omega_rad_s, grid->n_omega, "omega_rad_s", 1e-6, 100.0, 0, 1.0, err))) return rc;
    if ((rc = check_axis(grid->depth_m, grid->n_depth, "depth_m", 0.0, 1e7, 1, 1.0, err))) return rc;
    for (size_t i = 0; i < grid->n_depth; i++)
        if (!(grid->depth_m[i] > T))
            return fw_error_set(err, FW_EDOMAIN, "depth_m", "water depth %g m is at or below the draft %g m", grid->depth_m[i], T);
    *su = (strip_setup){T, L, rho, g, kyy, kg};
    return FW_OK;
}

/* The sectional added mass, damping, Froude-Krylov and diffraction forces of the m stations from
 * st[i0] at encounter frequency we_solve, depth d (dry stations: zero); counts near-irregular ones. */
static int section_coefficients(const station *st, size_t i0, size_t m, double we_solve, double d, double rho,
                                double g, const fw_section2d_wave *wv, double *a, double *bb, fw_complex *ffk,
                                fw_complex *fdd, size_t *nirr, fw_error *err)
{
    int rc;
    for (size_t j = 0; j < m; j++) {
        const station *sj = &st[i0 + j];
        if (!sj->sec) {
            a[j] = bb[j] = 0.0;
            ffk[j].re = ffk[j].im = fdd[j].re = fdd[j].im = 0.0;
            continue;
        }
        fw_section2d_hydro hy;
        fw_error e = {0};
        if ((rc = fw_section2d_solve(sj->sec, we_solve, d, rho, g, wv, &hy, &e))) {
            if (e.code == FW_EDOMAIN && !strcmp(e.field, "depth_m"))
                fw_error_set(err, rc, "depth_m", "%s", e.message);
            else
                fw_error_set(err, rc, "section", "station %zu (x = %.3f m), omega_e %.4g rad/s: %s", i0 + j, sj->x,
                             we_solve, e.message);
            return rc;
        }
        if (hy.flags & FW_SECTION2D_NEAR_IRREGULAR) (*nirr)++;
        a[j] = hy.a33;
        bb[j] = hy.b33;
        ffk[j] = hy.f_fk;
        fdd[j] = hy.f_d;
    }
    return FW_OK;
}

/* Heave and pitch at one point: STF (weight blend) blended with the quasi-static response below
 * 2U/L (docs/strip_theory.md). */
static int blended_transfer(const fw_strip_sections *S, const fw_strip_body *B, const fw_strip_wave *W, double blend,
                            fw_complex *h3, fw_complex *h5, fw_error *err)
{
    int rc;
    fw_complex q3, q5;
    if (blend > 0.0 && (rc = fw_strip_assemble(S, B, W, h3, h5, NULL, err))) return rc;
    if (blend < 1.0) {
        if ((rc = fw_strip_quasi_static(S, B, W, &q3, &q5, err))) return rc;
        h3->re = blend * h3->re + (1.0 - blend) * q3.re;
        h3->im = blend * h3->im + (1.0 - blend) * q3.im;
        h5->re = blend * h5->re + (1.0 - blend) * q5.re;
        h5->im = blend * h5->im + (1.0 - blend) * q5.im;
    }
    return FW_OK;
}

int fw_strip_compute(const fw_strip_ship *ship, const fw_strip_grid *grid, fw_rao_table **out, int *flags,
                     fw_strip_info *info, fw_error *err)
{
    if (!ship || !grid || !out) return fw_error_set(err, FW_EINVAL, NULL, "strip: NULL argument");
    strip_setup su = {0};
    int rc;
    if ((rc = check_inputs(ship, grid, &su, err))) return rc;
    const fw_hull *h = ship->hull;
    const double T = su.T, L = su.L, rho = su.rho, g = su.g, kyy = su.kyy, kg = su.kg;

    fw_hydrostatics hs;
    if ((rc = fw_hull_hydrostatics(h, T, rho, kg, &hs, err))) return rc;
    if (!(hs.volume_m3 > 0.0)) return fw_error_set(err, FW_EINVAL, "draft_m", "no displaced volume at draft %g m", T);
    const double mass = isnan(ship->mass_kg) ? hs.displacement_kg : ship->mass_kg;
    const double lcg = isnan(ship->lcg_m) ? hs.lcb_m : ship->lcg_m;

    station *st = NULL;
    size_t ns = 0, nwet = 0;
    if ((rc = make_stations(ship, &st, &ns, &nwet, err))) return rc;
    /* the stations used: from the aft-most wetted to the forward-most wetted one, dry ones inside kept as zeros */
    size_t i0 = 0, i1 = ns;
    while (i0 < ns && !st[i0].sec) i0++;
    while (i1 > i0 && !st[i1 - 1].sec) i1--;
    /* keep one dry neighbour at each end, so the sectional curves close to zero */
    if (i0 > 0) i0--;
    if (i1 < ns) i1++;
    const size_t m = i1 - i0;
    if (nwet < 2 || m < 2) {
        free_stations(st, ns);
        return fw_error_set(err, FW_EINVAL, "draft_m", "fewer than 2 wetted stations at draft %g m", T);
    }

    fw_rao_table *t = fw_rao_table_new(grid->n_speed, grid->n_heading, grid->n_omega, grid->n_depth, err);
    double *buf = malloc(m * 4 * sizeof *buf);
    fw_complex *cbuf = malloc(m * 2 * sizeof *cbuf);
    if (!t || !buf || !cbuf) {
        if (t) rc = fw_error_set(err, FW_ENOMEM, NULL, "strip: out of memory");
        else rc = err && err->code ? err->code : FW_ENOMEM;
        goto done;
    }
    memcpy(t->speed_m_s, grid->speed_m_s, grid->n_speed * sizeof(double));
    memcpy(t->heading_rad, grid->heading_rad, grid->n_heading * sizeof(double));
    memcpy(t->omega_rad_s, grid->omega_rad_s, grid->n_omega * sizeof(double));
    memcpy(t->depth_m, grid->depth_m, grid->n_depth * sizeof(double));
    t->x_ref_m = lcg;
    snprintf(t->source, sizeof t->source, "strip");
    t->lpp_m = L;
    t->beam_m = hs.bwl_m;
    t->draft_m = T;
    t->g = g;

    double *xs = buf, *a = buf + m, *bb = buf + 2 * m, *bw = buf + 3 * m;
    fw_complex *ffk = cbuf, *fdd = cbuf + m;
    for (size_t j = 0; j < m; j++) {
        xs[j] = st[i0 + j].x - lcg;
        bw[j] = st[i0 + j].bw;
    }
    fw_strip_sections S = {m, xs, a, bb, ffk, fdd, bw};
    fw_strip_body B = {mass, kyy, hs.volume_m3, hs.kb_m, kg, rho, g};
    size_t nreg = 0, nirr = 0;
    double wreg_max = 0.0;
    for (size_t id = 0; id < grid->n_depth; id++) {
        const double d = grid->depth_m[id];
        for (size_t is = 0; is < grid->n_speed; is++) {
            const double U = grid->speed_m_s[is];
            const double wreg = 2.0 * U / L;
            if (wreg > wreg_max) wreg_max = wreg;
            for (size_t ih = 0; ih < grid->n_heading; ih++) {
                const double mu = grid->heading_rad[ih];
                for (size_t iw = 0; iw < grid->n_omega; iw++) {
                    const double om = grid->omega_rad_s[iw];
                    double k = 0.0;
                    if ((rc = fw_wave_number(om, d, g, &k, err))) goto done;
                    double we = om - k * U * cos(mu);
                    /* below 2U/L: blend to the quasi-static response (docs/strip_theory.md) */
                    int reg = U > 0.0 && fabs(we) < wreg;
                    double blend = reg ? (fabs(we) - 0.5 * wreg) / (0.5 * wreg) : 1.0; /* weight of STF */
                    if (blend < 0.0) blend = 0.0;
                    double we_solve = fabs(we);
                    if (blend == 0.0 || !(we_solve > 0.0)) we_solve = 0.5 * wreg; /* only f_fk is used */
                    fw_section2d_wave wv = {om, k, mu};
                    if ((rc = section_coefficients(st, i0, m, we_solve, d, rho, g, &wv, a, bb, ffk, fdd, &nirr, err)))
                        goto done;
                    fw_strip_wave W = {om, k, mu, U, we};
                    size_t idx = fw_rao_table_index(t, id, is, ih, iw);
                    fw_complex h3 = {0.0, 0.0}, h5 = {0.0, 0.0};
                    if ((rc = blended_transfer(&S, &B, &W, blend, &h3, &h5, err))) goto done;
                    t->heave[idx] = h3;
                    t->pitch[idx] = h5;
                    if (flags) flags[idx] = reg ? FW_STRIP_REGULARISED : 0;
                    nreg += (size_t)reg;
                }
            }
        }
    }
    if (info) {
        info->mass_kg = mass;
        info->lcg_m = lcg;
        info->vcg_m = kg;
        info->kyy_m = kyy;
        info->volume_m3 = hs.volume_m3;
        info->lcb_m = hs.lcb_m;
        info->kb_m = hs.kb_m;
        info->awp_m2 = hs.awp_m2;
        info->gml_m = hs.gml_m;
        info->n_station = nwet;
        info->n_points = grid->n_depth * grid->n_speed * grid->n_heading * grid->n_omega;
        info->n_regularised = nreg;
        info->n_near_irregular = nirr;
        info->omega_reg_rad_s = wreg_max;
    }
    *out = t;
    t = NULL;
    rc = FW_OK;
done:
    fw_rao_table_free(t);
    free(buf);
    free(cbuf);
    free_stations(st, ns);
    return rc;
}

/* ------------------------------------------------------------ factory */

typedef struct cache_entry {
    double draft_m;
    fw_rao_table *table;
    fw_rao_source *src;
    fw_strip_info info;
} cache_entry;

struct fw_strip_factory {
    fw_strip_ship base;
    double *axes; /* speed | heading | omega | depth */
    fw_strip_grid grid;
    cache_entry *cache;
    size_t n_cache, max_cache, computed;
    double draft_step_m;
    const fw_strip_info *last;
};

fw_strip_factory *fw_strip_factory_new(const fw_strip_ship *base, const fw_strip_grid *grid, size_t max_cache,
                                       fw_error *err)
{
    if (!base || !grid || !base->hull) {
        fw_error_set(err, FW_EINVAL, NULL, "strip factory: NULL argument");
        return NULL;
    }
    size_t n = grid->n_speed + grid->n_heading + grid->n_omega + grid->n_depth;
    if (!grid->n_speed || !grid->n_heading || !grid->n_omega || !grid->n_depth || !grid->speed_m_s || !grid->heading_rad ||
        !grid->omega_rad_s || !grid->depth_m) {
        fw_error_set(err, FW_EINVAL, "grid", "strip factory: every grid needs >= 1 node");
        return NULL;
    }
    fw_strip_factory *f = calloc(1, sizeof *f);
    if (f) f->axes = malloc(n * sizeof *f->axes);
    if (f) f->max_cache = max_cache ? max_cache : DEFAULT_CACHE;
    if (f && f->axes) f->cache = calloc(f->max_cache, sizeof *f->cache);
    if (!f || !f->axes || !f->cache) {
        fw_strip_factory_free(f);
        fw_error_set(err, FW_ENOMEM, NULL, "strip factory: out of memory");
        return NULL;
    }
    f->base = *base;
    if (isnan(f->base.lcg_m)) {
        /* one LCG for every draft (the LCB at the base draft), so tables at different drafts share x_ref */
        fw_hydrostatics hs;
        double rho = base->rho_kg_m3 > 0.0 ? base->rho_kg_m3 : DEFAULT_RHO;
        if (fw_hull_hydrostatics(base->hull, base->draft_m, rho, NAN, &hs, err) != FW_OK) {
            fw_strip_factory_free(f);
            return NULL;
        }
        f->base.lcg_m = hs.lcb_m;
    }
    double *p = f->axes;
    memcpy(p, grid->speed_m_s, grid->n_speed * sizeof *p);
    f->grid.speed_m_s = p; f->grid.n_speed = grid->n_speed; p += grid->n_speed;
    memcpy(p, grid->heading_rad, grid->n_heading * sizeof *p);
    f->grid.heading_rad = p; f->grid.n_heading = grid->n_heading; p += grid->n_heading;
    memcpy(p, grid->omega_rad_s, grid->n_omega * sizeof *p);
    f->grid.omega_rad_s = p; f->grid.n_omega = grid->n_omega; p += grid->n_omega;
    memcpy(p, grid->depth_m, grid->n_depth * sizeof *p);
    f->grid.depth_m = p; f->grid.n_depth = grid->n_depth;
    return f;
}

int fw_strip_factory_set_draft_step(fw_strip_factory *f, double step_m, fw_error *err)
{
    if (!f) return fw_error_set(err, FW_EINVAL, NULL, "strip factory: NULL");
    if (!(step_m >= 0.0) || !isfinite(step_m)) return fw_error_set(err, FW_EINVAL, "draft_step_m", "must be >= 0, got %g", step_m);
    f->draft_step_m = step_m;
    return FW_OK;
}

void fw_strip_factory_free(fw_strip_factory *f)
{
    if (!f) return;
    if (f->cache)
        for (size_t i = 0; i < f->n_cache; i++) {
            fw_rao_source_free(f->cache[i].src);
            fw_rao_table_free(f->cache[i].table);
        }
    free(f->cache);
    free(f->axes);
    free(f);
}

size_t fw_strip_factory_computed(const fw_strip_factory *f) { return f ? f->computed : 0; }

const fw_strip_info *fw_strip_factory_info(const fw_strip_factory *f) { return f ? f->last : NULL; }

/* The factory's table at draft s->draft_m on the factory's grid. Depth nodes at or below
 * FACTORY_MIN_RATIO x draft (a deeper draft of a search) cannot be solved; they take the values of
 * the depth FACTORY_MIN_RATIO x draft, so that every draft's table has the same grid (the draft
 * interpolation needs it). Such depths leave less than 0.5% of the draft as clearance, which the
 * transit refuses after squat anyway. */
#define FACTORY_MIN_RATIO 1.005
static int factory_compute(const fw_strip_factory *f, const fw_strip_ship *s, fw_rao_table **out, fw_strip_info *info,
                           fw_error *err)
{
    const double dmin = FACTORY_MIN_RATIO * s->draft_m;
    size_t nlow = 0;
    for (size_t i = 0; i < f->grid.n_depth; i++) nlow += f->grid.depth_m[i] <= dmin;
    if (nlow == 0) return fw_strip_compute(s, &f->grid, out, NULL, info, err);
    size_t nd = f->grid.n_depth - nlow + 1;
    double *d = malloc(nd * sizeof *d);
    if (!d) return fw_error_set(err, FW_ENOMEM, NULL, "strip factory: out of memory");
    d[0] = dmin;
    for (size_t i = 0, k = 1; i < f->grid.n_depth; i++)
        if (f->grid.depth_m[i] > dmin) d[k++] = f->grid.depth_m[i];
    fw_strip_grid g = f->grid;
    g.depth_m = d;
    g.n_depth = nd;
    fw_rao_table *t = NULL;
    int rc = fw_strip_compute(s, &g, &t, NULL, info, err);
    if (rc == FW_OK) {
        fw_rao_table *r = fw_rao_table_new(t->n_speed, t->n_heading, t->n_omega, f->grid.n_depth, err);
        if (!r) rc = err && err->code ? err->code : FW_ENOMEM;
        else {
            /* the small table's metadata and grids, the factory's depth grid */
            double *keep[5] = {r->speed_m_s, r->heading_rad, r->omega_rad_s, r->depth_m, NULL};
            fw_complex *kh = r->heave, *kp = r->pitch;
            *r = *t;
            r->speed_m_s = keep[0]; r->heading_rad = keep[1]; r->omega_rad_s = keep[2]; r->depth_m = keep[3];
            r->heave = kh; r->pitch = kp;
            r->n_depth = f->grid.n_depth;
            memcpy(r->speed_m_s, t->speed_m_s, t->n_speed * sizeof *r->speed_m_s);
            memcpy(r->heading_rad, t->heading_rad, t->n_heading * sizeof *r->heading_rad);
            memcpy(r->omega_rad_s, t->omega_rad_s, t->n_omega * sizeof *r->omega_rad_s);
            memcpy(r->depth_m, f->grid.depth_m, f->grid.n_depth * sizeof *r->depth_m);
            for (size_t id = 0; id < f->grid.n_depth; id++) {
                size_t src = f->grid.depth_m[id] <= dmin ? 0 : id - nlow + 1;
                for (size_t is = 0; is < t->n_speed; is++)
                    for (size_t ih = 0; ih < t->n_heading; ih++) {
                        size_t a = fw_rao_table_index(t, src, is, ih, 0), b = fw_rao_table_index(r, id, is, ih, 0);
                        memcpy(&r->heave[b], &t->heave[a], t->n_omega * sizeof *r->heave);
                        memcpy(&r->pitch[b], &t->pitch[a], t->n_omega * sizeof *r->pitch);
                    }
            }
            *out = r;
        }
    }
    fw_rao_table_free(t);
    free(d);
    return rc;
}

/* The cached entry of draft T, computed on a miss. */
static cache_entry *factory_entry(fw_strip_factory *f, double T, fw_error *err)
{
    for (size_t i = 0; i < f->n_cache; i++)
        if (fabs(f->cache[i].draft_m - T) <= 1e-9) return &f->cache[i];
    if (f->n_cache >= f->max_cache) {
        fw_error_set(err, FW_ERANGE, "max_cache", "strip factory: more than %zu drafts requested", f->max_cache);
        return NULL;
    }
    fw_strip_ship s = f->base;
    s.draft_m = T;
    cache_entry *e = &f->cache[f->n_cache];
    memset(e, 0, sizeof *e);
    if (factory_compute(f, &s, &e->table, &e->info, err) != FW_OK) return NULL;
    e->src = fw_rao_source_from_table(e->table, err);
    if (!e->src) {
        fw_rao_table_free(e->table);
        e->table = NULL;
        return NULL;
    }
    e->draft_m = T;
    f->n_cache++;
    f->computed++;
    return e;
}

fw_rao_source *fw_rao_factory_strip(const fw_ship *ship, void *ctx, fw_error *err)
{
    fw_strip_factory *f = ctx;
    if (!f || !ship) {
        fw_error_set(err, FW_EINVAL, NULL, "strip factory: NULL argument");
        return NULL;
    }
    const double T = ship->draft_m;
    if (!(T > 0.0) || !isfinite(T)) {
        fw_error_set(err, FW_EINVAL, "draft_m", "must be > 0, got %g", T);
        return NULL;
    }
    const double step = f->draft_step_m;
    double t0 = T, t1 = T, w = 0.0;
    if (step > 0.0) {
        double u = T / step, k0 = floor(u + 1e-9);
        w = u - k0;
        if (w < 1e-9) w = 0.0;
        t0 = k0 * step;
        t1 = (k0 + 1.0) * step;
        if (w > 0.0 && (t1 > fw_hull_max_draft(f->base.hull) || !(t0 > 0.0))) { t0 = t1 = T; w = 0.0; } /* no bracket: exact */
        if (w == 0.0) t1 = t0;
    }
    cache_entry *a = factory_entry(f, t0, err);
    if (!a) return NULL;
    if (w == 0.0) {
        f->last = &a->info;
        fw_rao_source *v = malloc(sizeof *v);
        if (!v) {
            fw_error_set(err, FW_ENOMEM, NULL, "strip factory: out of memory");
            return NULL;
        }
        *v = *a->src;
        v->ctx_free = NULL; /* a view: the data stay in the factory's cache */
        return v;
    }
    size_t ia = (size_t)(a - f->cache);
    cache_entry *b = factory_entry(f, t1, err);
    if (!b) return NULL;
    a = &f->cache[ia];
    /* linear interpolation in the draft between the two node tables (same grids and x_ref) */
    fw_rao_table *t = fw_rao_table_copy(a->table, err);
    if (!t) return NULL;
    size_t n = (t->n_depth ? t->n_depth : 1) * t->n_speed * t->n_heading * t->n_omega;
    for (size_t i = 0; i < n; i++) {
        t->heave[i].re = (1.0 - w) * a->table->heave[i].re + w * b->table->heave[i].re;
        t->heave[i].im = (1.0 - w) * a->table->heave[i].im + w * b->table->heave[i].im;
        t->pitch[i].re = (1.0 - w) * a->table->pitch[i].re + w * b->table->pitch[i].re;
        t->pitch[i].im = (1.0 - w) * a->table->pitch[i].im + w * b->table->pitch[i].im;
    }
    t->draft_m = T;
    f->last = &b->info;
    fw_rao_source *src = fw_rao_source_from_table(t, err);
    fw_rao_table_free(t);
    return src;
}
