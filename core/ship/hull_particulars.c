/* A plausible hull from main particulars: sectional-area curve, waterline
 * a^beta, rectangle+bilge / superellipse / V sections (docs/strip_hull.md;
 * /work/shared/notes/strip-theory.md section 3). */
#include "hull_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>


/* ------------------------------------------------------------------ */
/* sectional-area curve                                                */

double fw_area_curve_alpha(double a0, double p) { return a0 + (1.0 - a0) * p / (p + 1.0); }

double fw_area_curve_mu(double a0, double p)
{
    return 0.5 * a0 + (1.0 - a0) * (0.5 - 1.0 / ((p + 1.0) * (p + 2.0)));
}

double fw_area_curve_eval(const fw_area_curve *c, double s)
{
    if (s < 0.0) s = 0.0;
    if (s > c->lpp) s = c->lpp;
    if (c->l_run > 0.0 && s < c->l_run)
        return c->a_aft + (1.0 - c->a_aft) * (1.0 - pow(1.0 - s / c->l_run, c->p_run));
    double e = c->lpp - s;
    if (c->l_entrance > 0.0 && e < c->l_entrance)
        return c->a_fwd + (1.0 - c->a_fwd) * (1.0 - pow(1.0 - e / c->l_entrance, c->p_entrance));
    return 1.0;
}

/* Area equation  L_R u + L_E w = D  (u = 1 - alpha_R, w = 1 - alpha_E, D = L (1 - C_P)) and
 * first-moment equation about the AP
 *   L^2/2 - c_R L_R^2 - L w L_E + c_E L_E^2 = C_P L lcb_AP   (c = 1/2 - mu)
 * (derivation in docs/strip_hull.md): L_R from the first, a quadratic in L_E from the second. */
int fw_area_curve_solve(fw_area_curve *c, double cp, double lcb_ap_m, fw_error *err)
{
    double L = c->lpp;
    double u = 1.0 - fw_area_curve_alpha(c->a_aft, c->p_run);
    double w = 1.0 - fw_area_curve_alpha(c->a_fwd, c->p_entrance);
    double cr = 0.5 - fw_area_curve_mu(c->a_aft, c->p_run);
    double ce = 0.5 - fw_area_curve_mu(c->a_fwd, c->p_entrance);
    double d = L * (1.0 - cp);
    if (!(u > 0.0 && w > 0.0) || !(cp > 0.0 && cp < 1.0))
        return fw_error_set(err, FW_EDOMAIN, "cp", "prismatic coefficient %g outside (0, 1) or degenerate ends", cp);
    double a2 = ce - cr * w * w / (u * u);
    double a1 = 2.0 * cr * d * w / (u * u) - L * w;
    double a0 = 0.5 * L * L - cr * d * d / (u * u) - cp * L * lcb_ap_m;
    double roots[2];
    int nr = 0;
    if (fabs(a2) < 1e-14 * (fabs(a1) + 1.0)) {
        if (a1 != 0.0) roots[nr++] = -a0 / a1;
    } else {
        double disc = a1 * a1 - 4.0 * a2 * a0;
        if (disc >= 0.0) {
            double q = -0.5 * (a1 + copysign(sqrt(disc), a1));
            roots[nr++] = q / a2;
            if (q != 0.0) roots[nr++] = a0 / q;
        }
    }
    double tol = 1e-9 * L;
    int found = 0;
    double best_le = NAN, best_lr = NAN;
    for (int k = 0; k < nr; k++) {
        double le = roots[k], lr = (d - w * le) / u;
        if (le < -tol || lr < -tol || lr + le > L + tol) continue;
        if (le < 0.0) le = 0.0;
        if (lr < 0.0) lr = 0.0;
        /* of two valid roots take the one with the longer parallel middle body */
        if (!found || lr + le < best_lr + best_le) {
            best_le = le;
            best_lr = lr;
            found = 1;
        }
    }
    if (!found)
        return fw_error_set(err, FW_EDOMAIN, "lcb_m",
                            "no sectional-area curve with C_P %.4f and LCB %.3f m from the AP: run and entrance would not fit in L = %g m (p_R %g, p_E %g)",
                            cp, lcb_ap_m, L, c->p_run, c->p_entrance);
    c->l_run = best_lr;
    c->l_entrance = best_le;
    return FW_OK;
}

/* ------------------------------------------------------------------ */
/* sections                                                            */

#define SE_PTS 24   /* points on a superellipse quarter */
#define ARC_PTS 12  /* points on a bilge arc */
#define SEC_MAX (SE_PTS + ARC_PTS + 8)

/* full (both sides) area of the polygon y(z) from z[0] to z[m-1] */
static double poly_area(const double *y, const double *z, size_t m)
{
    double a = 0.0;
    for (size_t j = 0; j + 1 < m; j++) a += (z[j + 1] - z[j]) * (y[j] + y[j + 1]);
    return a;
}

/* superellipse |y/(b/2)|^n + |(z - T)/T|^n = 1, keel (0, 0) to waterline (b/2, T) */
static size_t superellipse(double b, double t, double n, double *y, double *z)
{
    for (size_t j = 0; j < SE_PTS; j++) {
        double th = 0.5 * FW_PI * (double)j / (double)(SE_PTS - 1);
        double s = sin(th), c = cos(th);
        y[j] = 0.5 * b * (j == SE_PTS - 1 ? 1.0 : pow(s, 2.0 / n));
        z[j] = t - t * (j == SE_PTS - 1 ? 0.0 : pow(c, 2.0 / n));
    }
    y[0] = 0.0;
    z[0] = 0.0;
    return SE_PTS;
}

/* rectangle b x T with bilge radius r: keel (0,0), flat bottom, arc, side to (b/2, T) */
static size_t bilge(double b, double t, double r, double *y, double *z)
{
    size_t m = 0;
    double hb = 0.5 * b;
    y[m] = 0.0, z[m] = 0.0, m++;
    if (r <= 0.0) {
        y[m] = hb, z[m] = 0.0, m++;
    } else {
        if (hb - r > 0.0) y[m] = hb - r, z[m] = 0.0, m++;
        for (size_t j = 1; j < ARC_PTS; j++) {
            double th = 0.5 * FW_PI * (double)j / (double)(ARC_PTS - 1); /* from the bottom to the side */
            y[m] = hb - r + r * sin(th);
            z[m] = r - r * cos(th);
            m++;
        }
    }
    if (z[m - 1] < t) y[m] = hb, z[m] = t, m++;
    return m;
}

/* One section of full area `area` with waterline breadth b at draft t; offsets to 1.5 t.
 * Returns the number of points. */
static size_t make_section(double area, double b, double t, double *y, double *z)
{
    size_t m;
    if (!(b > 0.0) || !(area > 0.0)) { /* a line on the centre plane */
        y[0] = 0.0, z[0] = 0.0;
        y[1] = 0.0, z[1] = 1.5 * t;
        return 2;
    }
    double sigma = area / (b * t);
    if (sigma >= 1.0) {
        m = bilge(b, t, 0.0, y, z);
    } else if (sigma < 0.5) {
        /* V section with the keel raised (cut-up): area b t_s / 2 */
        double ts = 2.0 * area / b;
        y[0] = 0.0, z[0] = t - ts;
        y[1] = 0.5 * b, z[1] = t;
        m = 2;
    } else {
        double r2 = b * t * (1.0 - sigma) / (2.0 - FW_PI / 2.0);
        double r = sqrt(r2);
        if (sigma >= 0.9 && r <= 0.5 * b && r <= t) {
            /* bisection on r for the polygon's area (the arc is polygonal) */
            /* the polygonal arc lies inside the circle: area(r) of the polygon <= exact, decreasing in r */
            double lo = 0.0, hi = r;
            for (int it = 0; it < 200 && hi - lo > 1e-13 * (hi + 1.0); it++) {
                double mid = 0.5 * (lo + hi);
                if (poly_area(y, z, bilge(b, t, mid, y, z)) > area) lo = mid;
                else hi = mid;
            }
            m = bilge(b, t, 0.5 * (lo + hi), y, z);
        } else {
            /* bisection on the exponent n for the polygon's area (increasing in n) */
            double lo = 1.0, hi = 400.0;
            if (poly_area(y, z, superellipse(b, t, hi, y, z)) < area) {
                m = bilge(b, t, 0.0, y, z); /* practically rectangular */
            } else {
                for (int it = 0; it < 200 && hi - lo > 1e-12 * hi; it++) {
                    double mid = 0.5 * (lo + hi);
                    if (poly_area(y, z, superellipse(b, t, mid, y, z)) < area) lo = mid;
                    else hi = mid;
                }
                m = superellipse(b, t, 0.5 * (lo + hi), y, z);
            }
        }
    }
    y[m] = 0.5 * b, z[m] = 1.5 * t, m++; /* wall-sided above the waterline */
    return m;
}

/* ------------------------------------------------------------------ */
/* the hull                                                            */

/* trapezoidal volume / (A_M L) and LCB (from midships) of the area curve sampled at xs */
static void discrete_curve(const fw_area_curve *c, const double *xs, size_t n, double *cp, double *lcb)
{
    double v = 0.0, vx = 0.0, pa = 0.0;
    for (size_t k = 0; k < n; k++) {
        double a = fw_area_curve_eval(c, xs[k] + 0.5 * c->lpp);
        if (k > 0) {
            double w = 0.5 * (xs[k] - xs[k - 1]);
            v += w * (pa + a);
            vx += w * (xs[k - 1] * pa + xs[k] * a);
        }
        pa = a;
    }
    *cp = v / c->lpp;
    *lcb = vx / v;
}

/* Newton on (L_R, L_E) so that the trapezoidal C_P and LCB over the stations are exact. */
static int refine_curve(fw_area_curve *c, const double *xs, size_t n, double cp, double lcb)
{
    fw_area_curve t = *c;
    double L = c->lpp;
    for (int it = 0; it < 30; it++) {
        double p0, l0;
        discrete_curve(&t, xs, n, &p0, &l0);
        double r1 = p0 - cp, r2 = (l0 - lcb) / L;
        if ((fabs(r1) < 1e-12 && fabs(r2) < 1e-12) || (it == 29 && fabs(r1) < 1e-9 && fabs(r2) < 1e-9)) {
            *c = t;
            return 1;
        }
        double hstep = 1e-6 * L, j[2][2];
        for (int q = 0; q < 2; q++) {
            fw_area_curve u = t;
            if (q == 0) u.l_run += hstep;
            else u.l_entrance += hstep;
            double p1, l1;
            discrete_curve(&u, xs, n, &p1, &l1);
            j[0][q] = (p1 - p0) / hstep;
            j[1][q] = ((l1 - lcb) / L - r2) / hstep;
        }
        double det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        if (!(fabs(det) > 0.0)) return 0;
        double dr = (-r1 * j[1][1] + r2 * j[0][1]) / det;
        double de = (-r2 * j[0][0] + r1 * j[1][0]) / det;
        t.l_run += dr;
        t.l_entrance += de;
        if (!(t.l_run > 0.0 && t.l_entrance > 0.0 && t.l_run + t.l_entrance <= L)) return 0;
    }
    return 0;
}

/* Solve the area curve with p_R = p_E = p as close to 2 as possible: p = 2 when it
 * works, else the feasible p in 1..8 nearest to 2 (lower p for fine ships whose run
 * and entrance would not fit, higher p for full ships with an LCB far from midships),
 * located on a grid of 0.05 and refined by bisection towards 2. */
static int feasible(fw_area_curve *c, double pp, double cp, double lcb_ap)
{
    c->p_run = c->p_entrance = pp;
    return fw_area_curve_solve(c, cp, lcb_ap, NULL) == FW_OK;
}

static int solve_with_p(fw_area_curve *c, double cp, double lcb_ap, fw_error *err)
{
    fw_area_curve t = *c;
    if (feasible(&t, 2.0, cp, lcb_ap)) {
        *c = t;
        return FW_OK;
    }
    double best = NAN;
    for (int k = 0; k <= 140; k++) {
        double pp = 1.0 + 0.05 * k;
        if (feasible(&t, pp, cp, lcb_ap) && (isnan(best) || fabs(pp - 2.0) < fabs(best - 2.0))) best = pp;
    }
    if (isnan(best)) {
        t.p_run = t.p_entrance = 2.0;
        return fw_area_curve_solve(&t, cp, lcb_ap, err);
    }
    /* bisection between best (feasible) and the infeasible neighbour towards 2 */
    double good = best, bad = best < 2.0 ? fmin(best + 0.05, 2.0) : fmax(best - 0.05, 2.0);
    for (int it = 0; it < 50; it++) {
        double mid = 0.5 * (good + bad);
        if (feasible(&t, mid, cp, lcb_ap)) good = mid;
        else bad = mid;
    }
    if (!feasible(&t, good, cp, lcb_ap)) return fw_error_set(err, FW_EDOMAIN, "lcb_m", "sectional-area curve: no solution");
    *c = t;
    return FW_OK;
}

fw_hull *fw_hull_from_particulars(const fw_hull_particulars *p, fw_error *err)
{
    if (!p) {
        fw_error_set(err, FW_EINVAL, "particulars", "NULL particulars");
        return NULL;
    }
    double L = p->lpp_m, B = p->beam_m, T = p->draft_m, cb = p->cb;
    if (!(isfinite(L) && L > 0.0)) {
        fw_error_set(err, FW_EINVAL, "lpp_m", "lpp_m must be > 0, got %g", L);
        return NULL;
    }
    if (!(isfinite(B) && B > 0.0 && B < L)) {
        fw_error_set(err, FW_EINVAL, "beam_m", "beam_m must be > 0 and < lpp_m = %g, got %g", L, B);
        return NULL;
    }
    if (!(isfinite(T) && T > 0.0 && T < L)) {
        fw_error_set(err, FW_EINVAL, "draft_m", "draft_m must be > 0 and < lpp_m = %g, got %g", L, T);
        return NULL;
    }
    if (!(cb >= 0.35 && cb <= 0.92)) {
        fw_error_set(err, FW_EINVAL, "cb", "cb must be in 0.35..0.92, got %g", cb);
        return NULL;
    }
    /* defaults (docs/strip_hull.md): Kerlen's C_M; C_WP = (1 + 2 C_B)/3; LCB = (-13.5 + 19.4 C_P) % L within -5..3 % L */
    double cm = isnan(p->cm) ? 1.006 - 0.0056 * pow(cb, -3.56) : p->cm;
    if (!(cm > cb && cm <= 1.0) || !(cm >= 0.6)) {
        fw_error_set(err, FW_EINVAL, "cm", "cm must be in 0.6..1 and > cb = %g, got %g", cb, cm);
        return NULL;
    }
    double cp = cb / cm;
    if (!(cp >= 0.5 && cp <= 0.97)) {
        fw_error_set(err, FW_EINVAL, isnan(p->cm) ? "cb" : "cm",
                     "the prismatic coefficient cb/cm = %g/%.4f%s = %.4f must be in 0.5..0.97", cb, cm,
                     isnan(p->cm) ? " (the default cm)" : "", cp);
        return NULL;
    }
    double cwp = isnan(p->cwp) ? (1.0 + 2.0 * cb) / 3.0 : p->cwp;
    if (!(cwp > cp && cwp < 1.0)) {
        fw_error_set(err, FW_EINVAL, "cwp", "cwp must be > cb/cm = %.4f and < 1, got %g", cp, cwp);
        return NULL;
    }
    double lcb = p->lcb_m;
    if (isnan(lcb)) lcb = fmin(fmax(-13.5 + 19.4 * cp, -5.0), 3.0) / 100.0 * L;
    if (!(isfinite(lcb) && fabs(lcb) <= 0.1 * L)) {
        fw_error_set(err, FW_EINVAL, "lcb_m", "lcb_m must be within +-10%% of lpp_m (+-%g m) of midships, got %g", 0.1 * L, lcb);
        return NULL;
    }
    size_t n = p->n_station ? p->n_station : 41;
    if (n < 5 || n > 10000) {
        fw_error_set(err, FW_EINVAL, "n_station", "n_station must be 0 (default 41) or in 5..10000, got %zu", n);
        return NULL;
    }
    fw_area_curve c = {L, 0.0, 0.0, 2.0, 2.0, 0.0, 0.0};
    int rc = solve_with_p(&c, cp, lcb + 0.5 * L, err);
    if (rc) return NULL;

    double *xs = malloc(n * sizeof *xs), *a = malloc(n * sizeof *a), *b = malloc(n * sizeof *b);
    size_t *np = malloc(n * sizeof *np);
    double *ys = malloc(n * SEC_MAX * sizeof *ys), *zs = malloc(n * SEC_MAX * sizeof *zs);
    fw_hull *h = NULL;
    if (!xs || !a || !b || !np || !ys || !zs) {
        fw_error_set(err, FW_ENOMEM, NULL, "out of memory");
        goto done;
    }
    for (size_t k = 0; k < n; k++) xs[k] = -0.5 * L * cos(FW_PI * (double)k / (double)(n - 1));
    xs[0] = -0.5 * L;
    xs[n - 1] = 0.5 * L;
    for (int pass = 0; pass < 3; pass++) {
        /* a station inside the parallel middle body (or at its point when it has none) carries A_M */
        double pm0 = c.l_run - 0.5 * L, pm1 = 0.5 * L - c.l_entrance;
        size_t inside = 0, near = 1;
        for (size_t k = 1; k + 1 < n; k++) {
            if (xs[k] >= pm0 - 1e-9 && xs[k] <= pm1 + 1e-9) inside = 1;
            if (fabs(xs[k] - 0.5 * (pm0 + pm1)) < fabs(xs[near] - 0.5 * (pm0 + pm1))) near = k;
        }
        if (!inside) xs[near] = 0.5 * (pm0 + pm1);
        fw_area_curve t = c;
        if (refine_curve(&t, xs, n, cp, lcb)) {
            c = t;
            double q0 = c.l_run - 0.5 * L, q1 = 0.5 * L - c.l_entrance;
            int ok = 0;
            for (size_t k = 1; k + 1 < n; k++)
                if (xs[k] >= q0 - 1e-9 && xs[k] <= q1 + 1e-9) ok = 1;
            if (ok) break;
        } else {
            break; /* keep the closed-form curve (docs: error of the trapezoidal rule then remains) */
        }
    }
    for (size_t k = 0; k < n; k++) a[k] = fw_area_curve_eval(&c, xs[k] + 0.5 * L);
    /* waterline b/B = a^beta: bisection on beta for the trapezoidal C_WP over the stations */
    {
        double target = cwp * L, lo = 0.0, hi = 1.0;
        for (int it = 0; it < 200; it++) {
            double beta = 0.5 * (lo + hi), s = 0.0;
            for (size_t k = 1; k < n; k++) {
                double b0 = a[k - 1] > 0.0 ? pow(a[k - 1], beta) : 0.0;
                double b1 = a[k] > 0.0 ? pow(a[k], beta) : 0.0;
                s += 0.5 * (xs[k] - xs[k - 1]) * (b0 + b1);
            }
            if (s > target) lo = beta; /* C_WP decreases with beta */
            else hi = beta;
        }
        double beta = 0.5 * (lo + hi);
        if (!(beta > 1e-9)) {
            fw_error_set(err, FW_EDOMAIN, "cwp", "cwp = %g is too close to 1 for the station spacing", cwp);
            goto done;
        }
        for (size_t k = 0; k < n; k++) b[k] = a[k] > 0.0 ? B * pow(a[k], beta) : 0.0;
    }
    size_t tot = 0;
    double am = cm * B * T;
    for (size_t k = 0; k < n; k++) {
        np[k] = make_section(a[k] * am, b[k], T, ys + tot, zs + tot);
        tot += np[k];
    }
    h = fw_hull_from_offsets(n, xs, np, ys, zs, L, err);
done:
    free(xs);
    free(a);
    free(b);
    free(np);
    free(ys);
    free(zs);
    return h;
}
