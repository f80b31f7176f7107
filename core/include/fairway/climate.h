/*
 * fairway/climate.h — sea states for the lifetime simulation (thesis Ch. 6.3.1,
 * Tables 6.2 and 6.3): sampling from joint scatter tables, the thesis's
 * Gamma alternative for Hs, and persistence in time. Rules and the Cam Pha
 * transcription are in docs/environment.md.
 *
 * Tables. p_hs_tz[i][j] is the frequency of Hs class i (edges hs_edges_m[i],
 * hs_edges_m[i+1]) and Tz class j; p_hs_dir[i][k] that of Hs class i and
 * direction class k, whose incident angle relative to the outgoing ship is
 * dir_angle_deg[k] (the thesis: delta = 153 deg + gamma; 0 following, 180
 * head seas; NaN for a class without angle, Table 6.3's "Others"). Cells are
 * in any unit whose grand total should be `total` (100 for percent). The two
 * tables share the Hs marginal (their row sums must agree).
 *
 * Sampling rule (FW_CLIMATE_TABLE): draw the (Hs, Tz) cell with probability
 * p_hs_tz / sum, then Hs and Tz independently and uniformly within the cell's
 * class edges (the top classes "≥ 3.5 m", "≥ 11 s" are closed by the edges
 * the caller gives), then the direction class with probability
 * p_hs_dir[i][k] / sum_k p_hs_dir[i][k] given the Hs class i (direction and
 * Tz conditionally independent given the Hs class).
 *
 * Gamma alternative (FW_CLIMATE_GAMMA, the thesis's): Hs ~ Gamma(shape,
 * scale) fitted to the Hs marginal, Tz drawn independently from the Tz
 * marginal (class, then uniform within it), direction independently from the
 * direction marginal.
 *
 * Validation (fw_climate_new): every cell finite and >= 0; a table with no
 * cells, or all zero, is FW_EINVAL ("empty"); the grand total must be within
 * tol (relative, default 0.005) of `total`, else FW_EINVAL with a message
 * that says what the cells sum to; inside the tolerance the table is
 * normalised and fw_climate_info reports the raw sums so the caller can warn
 * (Table 6.3 and 6.2 print 100.37%).
 *
 * Ownership: fw_climate_new copies everything; release with fw_climate_free
 * (NULL is a no-op). A climate is immutable after creation and can be shared
 * between threads; each thread passes its own fw_rng.
 */
#ifndef FAIRWAY_CLIMATE_H
#define FAIRWAY_CLIMATE_H

#include <stddef.h>

#include "fairway/common.h"
#include "fairway/rng.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum fw_gamma_fit {
    FW_GAMMA_FIT_MOMENTS = 0, /* method of moments on class midpoints, Sheppard's correction */
    FW_GAMMA_FIT_GROUPED_ML = 1 /* maximum likelihood of the grouped (class) frequencies */
} fw_gamma_fit;

typedef struct fw_climate_spec {
    size_t n_hs, n_tz, n_dir;    /* n_dir = 0: no direction table */
    const double *hs_edges_m;    /* n_hs + 1 increasing edges, first >= 0 */
    const double *tz_edges_s;    /* n_tz + 1 increasing edges, first >= 0 */
    const double *p_hs_tz;       /* n_hs * n_tz cells, row-major (row = Hs class) */
    const double *p_hs_dir;      /* n_hs * n_dir cells, row-major, or NULL when n_dir = 0 */
    const double *dir_angle_deg; /* n_dir incident angles, NaN = none ("Others") */
    double total;                /* what each table should sum to: 100 (percent) or 1; 0 means 100 */
    double tol;                  /* accepted relative deviation of the sum; 0 means 0.005 */
    fw_gamma_fit gamma_fit;      /* how to fit the Hs Gamma distribution */
    double gamma_shape, gamma_scale; /* both > 0: use these instead of fitting */
} fw_climate_spec;

typedef struct fw_climate_info {
    double sum_hs_tz;   /* raw sum of p_hs_tz (in the spec's unit) */
    double sum_hs_dir;  /* raw sum of p_hs_dir (0 without a direction table) */
    int normalised;     /* 1 when a sum differed from `total` (warn the user) */
    double max_row_mismatch; /* largest |row sum Hs x Tz - row sum Hs x dir| in the spec's unit */
    double gamma_shape, gamma_scale; /* the Hs Gamma distribution in use */
} fw_climate_info;

typedef struct fw_climate fw_climate;

typedef enum fw_climate_mode {
    FW_CLIMATE_TABLE = 0, /* joint table sampling */
    FW_CLIMATE_GAMMA = 1  /* the thesis's alternative: Gamma Hs, independent Tz and direction */
} fw_climate_mode;

/* Validate and copy a spec: a new climate, and *info (may be NULL) filled;
 * NULL on failure with err filled. Errors: FW_EINVAL naming the table and cell
 * ("p_hs_tz[2][3] is negative (-0.1)", "p_hs_tz sums to 96.1, expected 100
 * within 0.5%", "p_hs_dir row 4 sums to 3.2 but p_hs_tz row 4 to 4.19"),
 * FW_ENOMEM. */
fw_climate *fw_climate_new(const fw_climate_spec *spec, fw_climate_info *info, fw_error *err);
void fw_climate_free(fw_climate *c);

size_t fw_climate_n_hs(const fw_climate *c);
size_t fw_climate_n_tz(const fw_climate *c);
size_t fw_climate_n_dir(const fw_climate *c);

/* Normalised probabilities (sum 1): the joint Hs x Tz cells (n_hs * n_tz),
 * the Hs, Tz and direction marginals; NULL for a NULL climate or a missing
 * direction table. The pointers live as long as the climate. */
const double *fw_climate_p_hs_tz(const fw_climate *c);
const double *fw_climate_p_hs(const fw_climate *c);
const double *fw_climate_p_tz(const fw_climate *c);
const double *fw_climate_p_dir(const fw_climate *c);

/* Probabilities of the Hs classes under the fitted Gamma distribution (the
 * top class takes the whole upper tail), n_hs values into out. */
int fw_climate_gamma_class_probs(const fw_climate *c, double *out, fw_error *err);

typedef struct fw_seastate {
    double hs_m, tz_s;
    double angle_deg;  /* incident angle relative to the ship; NaN when the class has none */
    int hs_class;      /* index of the class holding hs_m (top class for Gamma values above it) */
    int tz_class;
    int dir_class;     /* -1 without a direction table */
} fw_seastate;

/* One independent sea state. FW_EINVAL for NULL arguments or a bad mode. */
int fw_climate_sample(const fw_climate *c, fw_climate_mode mode, fw_rng *rng, fw_seastate *out,
                      fw_error *err);

/*
 * Persistence: advance a sea state by dt_h. The state is kept with
 * probability q = exp(-dt_h/tau_h) and otherwise redrawn by
 * fw_climate_sample (which may land in the same class). Redraws are then
 * the events of a Poisson process of rate 1/tau_h sampled every dt_h, so:
 *  - the stationary distribution is exactly that of fw_climate_sample;
 *  - the autocorrelation of any function of the state at lag s = m dt_h is
 *    exp(-s/tau_h) (tau_h is the correlation time, whatever dt_h);
 *  - the mean time between redraws is dt_h/(1 - q) (-> tau_h + dt_h/2 for
 *    small dt_h); a run of one Hs x Tz cell of probability pi lasts on
 *    average dt_h/((1 - q)(1 - pi)).
 * tau_h = 0 redraws every step; tau_h = +infinity never does. *changed (may
 * be NULL) is 1 when a redraw happened. `state` must come from
 * fw_climate_sample with the same mode.
 */
int fw_climate_persist(const fw_climate *c, fw_climate_mode mode, double tau_h, double dt_h, fw_rng *rng,
                       fw_seastate *state, int *changed, fw_error *err);

/* A sequence of n sea states at spacing dt_h: the first from
 * fw_climate_sample, then fw_climate_persist. */
int fw_climate_series(const fw_climate *c, fw_climate_mode mode, double tau_h, double dt_h, fw_rng *rng,
                      size_t n, fw_seastate *out, fw_error *err);

#ifdef __cplusplus
}
#endif
#endif
