/* Closed-form heave and pitch of Jensen, Mansour & Olsen (2004). */
#include "fairway/rao_closed.h"

#include <math.h>
#include <stdlib.h>

#include "fairway/waves.h"
#include "motion_k.h"

/* sin(x)/x and (sin s - s cos s)/s^2 without cancellation near 0. */
static double sinc(double x)
{
    if (fabs(x) < 1e-4) return 1.0 - x * x / 6.0;
    return sin(x) / x;
}

static double pitch_shape(double s)
{
    if (fabs(s) < 1e-3) return s / 3.0 - s * s * s / 30.0;
    return (sin(s) - s * cos(s)) / (s * s);
}

static int check_ship(const fw_closed_form_ship *p, fw_error *err)
{
    if (!p) return fw_error_set(err, FW_EINVAL, NULL, "closed form: NULL ship");
    if (!(p->lpp_m > 0.0) || !isfinite(p->lpp_m)) return fw_error_set(err, FW_EINVAL, "lpp_m", "must be a positive length, got %g", p->lpp_m);
    if (!(p->beam_m > 0.0) || !isfinite(p->beam_m)) return fw_error_set(err, FW_EINVAL, "beam_m", "must be a positive length, got %g", p->beam_m);
    if (!(p->draft_m > 0.0) || !isfinite(p->draft_m)) return fw_error_set(err, FW_EINVAL, "draft_m", "must be a positive length, got %g", p->draft_m);
    if (!(p->block_coefficient > 0.3 && p->block_coefficient <= 1.0))
        return fw_error_set(err, FW_EINVAL, "block_coefficient", "must be in (0.3, 1], got %g", p->block_coefficient);
    if (!(p->g >= 0.0) || isinf(p->g)) return fw_error_set(err, FW_EINVAL, "g", "gravity must be positive, got %g", p->g);
    return FW_OK;
}

static void closed_point(const fw_closed_form_ship *ship, double omega, double k, double speed, double heading,
                         double depth, double g, fw_closed_form_point *out);

int fw_closed_form_eval(const fw_closed_form_ship *ship, double omega, double speed, double heading,
                        double depth, fw_closed_form_point *out, fw_error *err)
{
    int rc = check_ship(ship, err);
    if (rc) return rc;
    if (!(speed >= 0.0) || isinf(speed)) return fw_error_set(err, FW_EINVAL, "speed_kn", "speed must be >= 0, got %g m/s", speed);
    if (!isfinite(heading)) return fw_error_set(err, FW_EINVAL, "heading_deg", "heading must be finite");
    double g = ship->g > 0.0 ? ship->g : FW_GRAVITY;
    double k;
    if ((rc = fw_wave_number(omega, depth, g, &k, err))) return rc;
    closed_point(ship, omega, k, speed, heading, depth, g, out);
    return FW_OK;
}

/* The closed form at a known wave number k (inputs validated). */
static void closed_point(const fw_closed_form_ship *ship, double omega, double k, double speed, double heading,
                         double depth, double g, fw_closed_form_point *out)
{
    const double L = ship->lpp_m, T = ship->draft_m, B = ship->block_coefficient * ship->beam_m;
    double cmu = cos(heading);
    /* alpha = omega_e / omega = 1 - (k U / omega) cos mu; at omega = 0, k/omega -> 1/c0 */
    double alpha;
    if (omega > 0.0) alpha = 1.0 - k * speed / omega * cmu;
    else alpha = 1.0 - (isinf(depth) ? 0.0 : speed / sqrt(g * depth)) * cmu;
    double a2 = alpha * alpha, aa = fabs(alpha);
    double kT = k * T, kB = k * B;
    double q = 0.5 * kB * a2;
    double sq = sinc(q), damp = exp(-kT * a2);
    /* A = 2 sin(q) exp(-kT a^2) = kB a^2 sinc(q) exp(-kT a^2), so
     * A^2/(kB a^3) = kB |a| (sinc e)^2 and A^2/(kB a^2) = kB a^2 (sinc e)^2 */
    double se2 = (sq * damp) * (sq * damp);
    double r3 = kB * aa * se2, r2 = kB * a2 * se2;
    double f = sqrt((1.0 - kT) * (1.0 - kT) + r3 * r3);
    double kappa = exp(-kT);
    double ke = fabs(k * cmu);
    double s = 0.5 * ke * L;
    double F = kappa * f * sinc(s);
    /* G = kappa f 24/((ke L)^2 L) [sin s - s cos s] = kappa f (6/L) (sin s - s cos s)/s^2 */
    double G = kappa * f * (6.0 / L) * pitch_shape(s);
    double den = (1.0 - 2.0 * kT * a2) * (1.0 - 2.0 * kT * a2) + r2 * r2;
    double eta = 1.0 / sqrt(den);
    if (out) {
        out->k = k;
        out->alpha = alpha;
        out->eta = eta;
        out->f_heave = F;
        out->g_pitch = G;
    }
}

typedef struct closed_ctx {
    fw_closed_form_ship ship;
} closed_ctx;

static int closed_eval(const void *vctx, const fw_rao_query *q, const double *omega, size_t n,
                       fw_complex *heave, fw_complex *pitch, size_t *n_outside, fw_error *err)
{
    const closed_ctx *c = vctx;
    if (n_outside) *n_outside = 0;
    if (!(q->depth_m > c->ship.draft_m))
        return fw_error_set(err, FW_EINVAL, "depth_m", "water depth %g m leaves no clearance under the draft %g m", q->depth_m, c->ship.draft_m);
    double sign = cos(q->heading_rad) < 0.0 ? -1.0 : 1.0;
    for (size_t i = 0; i < n; i++) {
        fw_closed_form_point p;
        int rc = fw_closed_form_eval(&c->ship, omega[i], q->speed_m_s, q->heading_rad, q->depth_m, &p, err);
        if (rc) return rc;
        if (heave) {
            heave[i].re = p.eta * p.f_heave;
            heave[i].im = 0.0;
        }
        if (pitch) {
            pitch[i].re = 0.0;
            pitch[i].im = sign * p.eta * p.g_pitch;
        }
    }
    return FW_OK;
}

fw_rao_source *fw_rao_closed_form_new(const fw_closed_form_ship *ship, fw_error *err)
{
    if (check_ship(ship, err)) return NULL;
    fw_rao_source *src = calloc(1, sizeof *src);
    closed_ctx *c = malloc(sizeof *c);
    if (!src || !c) {
        free(src);
        free(c);
        fw_error_set(err, FW_ENOMEM, NULL, "closed form: out of memory");
        return NULL;
    }
    c->ship = *ship;
    src->name = "closed-form";
    src->ctx = c;
    src->eval = closed_eval;
    src->ctx_free = free;
    src->x_ref_m = 0.0;
    src->omega_min = 0.0;
    src->omega_max = INFINITY;
    return src;
}

int fw_closed_form_vertical_k_(const fw_rao_source *src, const fw_rao_query *q, double x_m, const double *omega,
                               size_t n, double g, const double *k_in, fw_complex *hz, double *k, int *handled,
                               fw_error *err)
{
    *handled = 0;
    if (!src || src->eval != closed_eval || !q || !omega || !hz || !k) return FW_OK;
    const closed_ctx *c = src->ctx;
    double gs = c->ship.g > 0.0 ? c->ship.g : FW_GRAVITY;
    if (gs != g) return FW_OK;
    *handled = 1;
    if (!(q->depth_m > c->ship.draft_m))
        return fw_error_set(err, FW_EINVAL, "depth_m", "water depth %g m leaves no clearance under the draft %g m", q->depth_m, c->ship.draft_m);
    double sign = cos(q->heading_rad) < 0.0 ? -1.0 : 1.0;
    double arm = x_m - src->x_ref_m;
    for (size_t i = 0; i < n; i++) {
        /* the checks of fw_closed_form_eval, in its order */
        int rc = check_ship(&c->ship, err);
        if (rc) return rc;
        if (!(q->speed_m_s >= 0.0) || isinf(q->speed_m_s))
            return fw_error_set(err, FW_EINVAL, "speed_kn", "speed must be >= 0, got %g m/s", q->speed_m_s);
        if (!isfinite(q->heading_rad)) return fw_error_set(err, FW_EINVAL, "heading_deg", "heading must be finite");
        if (k_in) k[i] = k_in[i];
        else if ((rc = fw_wave_number(omega[i], q->depth_m, gs, &k[i], err))) return rc;
        fw_closed_form_point p;
        closed_point(&c->ship, omega[i], k[i], q->speed_m_s, q->heading_rad, q->depth_m, gs, &p);
        fw_complex h = {p.eta * p.f_heave, 0.0}, pt = {0.0, sign * p.eta * p.g_pitch};
        h.re -= arm * pt.re;
        h.im -= arm * pt.im;
        hz[i] = h;
    }
    return FW_OK;
}

/* ------------------------------------------------------------ factory */

fw_rao_source *fw_rao_factory_closed_form(const fw_ship *ship, void *ctx, fw_error *err)
{
    if (!ship) {
        fw_error_set(err, FW_EINVAL, NULL, "rao factory: NULL ship");
        return NULL;
    }
    fw_closed_form_ship cs = {ship->lpp_m, ship->beam_m, ship->draft_m, ship->block_coefficient,
                              ctx ? *(const double *)ctx : 0.0};
    return fw_rao_closed_form_new(&cs, err);
}
