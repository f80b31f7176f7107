/* The entrance policy over sea states (thesis Ch. 5.4.1, 5.5.3, Table 5.2, Fig. 5.14-5.16).
 * docs/policy.md defines every quantity and the searches. */
#include "fairway/policy.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fairway/numeric.h"
#include "fairway/spectrum.h"

#define DEFAULT_TOL_M 1e-3
#define DEFAULT_MAX_DEPTH_RATIO 3.0
/* Half-width of the first bracket around the margin-guided guess [m]. */
#define GUESS_HALF_WIDTH_M 0.03
#define BRENT_MAXITER 100
#define CACHE_N 4

/* ------------------------------------------------------------ grid */

const char *fw_policy_flag_name(unsigned flag)
{
    switch (flag) {
    case FW_POLICY_NO_CLEARANCE: return "no_clearance";
    case FW_POLICY_DEPTH_NOT_FOUND: return "depth_not_found";
    case FW_POLICY_DEPTH_OUT_OF_RANGE: return "depth_out_of_range";
    case FW_POLICY_DRAFT_ALL_ALLOWED: return "draft_all_allowed";
    case FW_POLICY_DRAFT_NONE_ALLOWED: return "draft_none_allowed";
    case FW_POLICY_DRAFT_SKIPPED: return "draft_skipped";
    case FW_POLICY_DRAFT_OUT_OF_RANGE: return "draft_out_of_range";
    case FW_POLICY_DEPTH_SKIPPED: return "depth_skipped";
    default: return NULL;
    }
}

size_t fw_policy_cell_count(const fw_policy_grid *g)
{
    if (!g) return 0;
    size_t nh = (g->heading_rad && g->n_heading) ? g->n_heading : 1;
    return g->n_hs * g->n_tz * nh;
}

size_t fw_policy_cell_index(const fw_policy_grid *g, size_t i_hs, size_t i_tz, size_t i_heading)
{
    return (i_heading * g->n_hs + i_hs) * g->n_tz + i_tz;
}

/* ------------------------------------------------------------ one trial */

typedef struct policy {
    const fw_transit_case *c;
    fw_rao_factory make;
    void *make_ctx;
    const double *omega;
    size_t n;
    double alpha;
    size_t m;                 /* segments */
    fw_segment_result *segs;  /* m, scratch */
    double min_depth_m;       /* shallowest water depth at the case's level */
} policy;

/* The error of fw_transit_new that means "draft plus squat reach the bed" in
 * a segment (its field is prefixed "segments[i]"). */
static int is_no_clearance(const fw_error *e)
{
    return e->code == FW_EDOMAIN && strncmp(e->field, "segments[", 9) == 0;
}

/* Margin of a case with no clearance: negative, growing with the depth and
 * shrinking with the draft like the real margin, for the bracketing only. */
static double no_clearance_proxy(const policy *p, double level_offset, double draft)
{
    double v = p->min_depth_m + level_offset - draft - 1.0;
    return v < -1e-3 ? v : -1e-3;
}

typedef struct trial {
    double phi;          /* least margin kc_i - beta_i [m], or the proxy */
    int allowed;
    double crit_depth_m; /* water depth of the critical segment (NaN with no clearance) */
} trial;

/* Assess case tc with source src (built for tc's draft) in sea. FW_OK with
 * the trial filled, also for no clearance; any other error is returned. */
static int run_trial(const policy *p, const fw_transit_case *tc, const fw_rao_source *src, const fw_spectrum *sea,
                     double level_offset, trial *o, fw_error *err)
{
    fw_error e = {0};
    fw_transit *t = fw_transit_new(tc, src, p->omega, p->n, &e);
    if (!t) {
        if (is_no_clearance(&e)) {
            o->phi = no_clearance_proxy(p, level_offset, tc->ship.draft_m);
            o->allowed = 0;
            o->crit_depth_m = NAN;
            return FW_OK;
        }
        if (err) *err = e;
        return e.code ? e.code : FW_EINVAL;
    }
    fw_transit_result r;
    int rc = fw_transit_assess_ex(t, sea, p->alpha, FW_TRANSIT_NO_EXTREME, &r, p->segs, &e);
    fw_transit_free(t);
    if (rc) {
        if (err) *err = e;
        return rc;
    }
    o->phi = r.min_margin_m;
    o->allowed = r.allowed;
    o->crit_depth_m = p->segs[r.critical_segment].water_depth_m;
    return FW_OK;
}

/* ------------------------------------------------------------ boundary search
 *
 * phi(x) increasing in x; allowed <=> phi >= 0 (fw_transit_assess's rule).
 * Find the allowed end of a bracket [x_bad, x_ok] of width <= tol inside
 * [xlo, xhi]. */

typedef int (*trial_fn)(void *ctx, double x, trial *o, fw_error *err);

typedef struct search {
    trial_fn fn;
    void *ctx;
    fw_error *err;
    int rc;                   /* first error met */
    double cx[CACHE_N];
    trial ct[CACHE_N];
    int nc, next;
    int have_ok;
    double ok_x;              /* smallest allowed x evaluated */
    trial ok;
} search;

enum { FOUND = 0, ALL_ALLOWED = 1, NONE_ALLOWED = 2 };

static void search_init(search *s, trial_fn fn, void *ctx, fw_error *err)
{
    memset(s, 0, sizeof *s);
    s->fn = fn;
    s->ctx = ctx;
    s->err = err;
}

static int search_eval(search *s, double x, trial *o)
{
    for (int i = 0; i < s->nc; i++)
        if (s->cx[i] == x) {
            *o = s->ct[i];
            return FW_OK;
        }
    int rc = s->fn(s->ctx, x, o, s->err);
    if (rc) {
        if (!s->rc) s->rc = rc;
        return rc;
    }
    s->cx[s->next] = x;
    s->ct[s->next] = *o;
    s->next = (s->next + 1) % CACHE_N;
    if (s->nc < CACHE_N) s->nc++;
    if (o->allowed && (!s->have_ok || x < s->ok_x)) {
        s->have_ok = 1;
        s->ok_x = x;
        s->ok = *o;
    }
    return FW_OK;
}

static double search_brent_fn(double x, void *v)
{
    search *s = v;
    trial o;
    if (search_eval(s, x, &o)) return NAN;
    /* allowed exactly when phi >= 0: keep that at the root */
    return o.allowed ? (o.phi > 0.0 ? o.phi : 0.0) : (o.phi < 0.0 ? o.phi : -1e-12);
}

static double clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

/* *outcome FOUND (s->ok_x, s->ok), ALL_ALLOWED (allowed at xlo) or
 * NONE_ALLOWED (not allowed at xhi). Returns an error code of a trial. */
static int boundary_search(search *s, double xlo, double xhi, double guess, double tol, int *outcome)
{
    double w = GUESS_HALF_WIDTH_M > 4.0 * tol ? GUESS_HALF_WIDTH_M : 4.0 * tol;
    double a = clamp(guess - w, xlo, xhi), b = clamp(guess + w, xlo, xhi);
    trial ta = {0.0, 0, 0.0}, tb = {0.0, 0, 0.0};
    int rc;
    if ((rc = search_eval(s, b, &tb))) return rc;
    double step = 2.0 * w;
    if (!tb.allowed) {
        do {
            if (b >= xhi) { *outcome = NONE_ALLOWED; return FW_OK; }
            a = b;
            ta = tb;
            b = b + step < xhi ? b + step : xhi;
            step *= 2.0;
            if ((rc = search_eval(s, b, &tb))) return rc;
        } while (!tb.allowed);
    } else {
        if ((rc = search_eval(s, a, &ta))) return rc;
        while (ta.allowed) {
            if (a <= xlo) { *outcome = ALL_ALLOWED; return FW_OK; }
            b = a;
            tb = ta;
            a = a - step > xlo ? a - step : xlo;
            step *= 2.0;
            if ((rc = search_eval(s, a, &ta))) return rc;
        }
    }
    (void)ta;
    (void)tb;
    /* not allowed at a, allowed at b */
    double root;
    fw_error e2 = {0};
    rc = fw_root_brent(search_brent_fn, s, a, b, tol, 0.0, BRENT_MAXITER, &root, &e2);
    if (s->rc) return s->rc;
    if (rc && rc != FW_ENOCONV) return fw_error_set(s->err, rc, NULL, "policy search: %s", e2.message);
    *outcome = FOUND;
    return FW_OK;
}

/* ------------------------------------------------------------ the two searches */

typedef struct depth_ctx {
    const policy *p;
    fw_transit_case tc;       /* the case at its heading; water level varied */
    const fw_rao_source *src; /* at the case's draft */
    const fw_spectrum *sea;
} depth_ctx;

static int depth_trial(void *v, double offset, trial *o, fw_error *err)
{
    depth_ctx *d = v;
    fw_transit_case tc = d->tc;
    tc.water_level_m = d->tc.water_level_m + offset;
    return run_trial(d->p, &tc, d->src, d->sea, offset, o, err);
}

/* A factory returned NULL: its error, or a generic one if it set none. */
static int factory_failed(fw_error *err)
{
    if (err && err->code) return err->code;
    return fw_error_set(err, FW_EINVAL, NULL, "the transfer-function factory returned no source");
}

typedef struct draft_ctx {
    const policy *p;
    fw_transit_case tc;       /* the case at its heading; draft varied */
    const fw_spectrum *sea;
} draft_ctx;

static int draft_trial(void *v, double x, trial *o, fw_error *err)
{
    draft_ctx *d = v;
    fw_transit_case tc = d->tc;
    tc.ship.draft_m = -x;
    fw_rao_source *src = d->p->make(&tc.ship, d->p->make_ctx, err);
    if (!src) return factory_failed(err);
    int rc = run_trial(d->p, &tc, src, d->sea, 0.0, o, err);
    fw_rao_source_free(src);
    return rc;
}

/* ------------------------------------------------------------ guidelines */

/* PIANC lumped ratio and USACE wave factor for one Hs (fw_gl_depth_figures, which takes a speed that
 * is not > 0 as 1 kn). */
static int guideline_figures(const fw_transit_case *c, const fw_policy_grid *g, double hs, double *pianc,
                             double *usace_f, fw_error *err)
{
    return fw_gl_depth_figures(g->tables, c->ship.lpp_m, c->ship.beam_m, c->ship.draft_m,
                               c->speed_m_s / FW_KNOT_M_S, g->channel_type, hs, pianc, usace_f, err);
}

/* ------------------------------------------------------------ the table */

static int check_grid(const fw_policy_grid *g, fw_error *err)
{
    if (!g->hs_m || !g->tz_s || g->n_hs == 0 || g->n_tz == 0)
        return fw_error_set(err, FW_EINVAL, g->n_hs && g->hs_m ? "tz_s" : "hs_m", "the grid needs at least one value");
    if (g->heading_rad)
        for (size_t i = 0; i < g->n_heading; i++)
            if (!isfinite(g->heading_rad[i]))
                return fw_error_set(err, FW_EINVAL, "heading_deg", "heading %zu is not finite", i);
    if (!(g->depth_tol_m >= 0.0) || isinf(g->depth_tol_m))
        return fw_error_set(err, FW_EINVAL, "depth_tol_m", "must be >= 0 (0 = 1 mm), got %g", g->depth_tol_m);
    if (!(g->draft_tol_m >= 0.0) || isinf(g->draft_tol_m))
        return fw_error_set(err, FW_EINVAL, "draft_tol_m", "must be >= 0 (0 = 1 mm), got %g", g->draft_tol_m);
    if (!(g->max_depth_ratio == 0.0 || (g->max_depth_ratio > 1.0 && isfinite(g->max_depth_ratio))))
        return fw_error_set(err, FW_EINVAL, "max_depth_ratio", "must be > 1 (0 = 3), got %g", g->max_depth_ratio);
    if (g->channel_type != FW_GL_OUTER && g->channel_type != FW_GL_INNER)
        return fw_error_set(err, FW_EINVAL, "channel_type", "must be outer or inner, got %d", g->channel_type);
    if (g->draft_min_m != 0.0 || g->draft_max_m != 0.0) {
        if (!(g->draft_min_m > 0.0) || !isfinite(g->draft_min_m))
            return fw_error_set(err, FW_EINVAL, "draft_min_m", "must be > 0 m, got %g", g->draft_min_m);
        if (!(g->draft_max_m > g->draft_min_m) || !isfinite(g->draft_max_m))
            return fw_error_set(err, FW_EINVAL, "draft_max_m", "must be > draft_min_m = %g m, got %g", g->draft_min_m,
                                g->draft_max_m);
    }
    return FW_OK;
}

/* Sea-independent figures of the case at its own draft and level, for cells
 * with no clearance and for the guideline decisions. */
typedef struct base_segment {
    double depth_m, squat_m, clearance_m;
} base_segment;

static int base_segments(const fw_transit_case *c, base_segment *b, fw_error *err)
{
    for (size_t i = 0; i < c->channel.count; i++) {
        const fw_channel_segment *sg = &c->channel.segments[i];
        fw_squat_result sr;
        fw_error e = {0};
        b[i].depth_m = sg->depth_below_datum_m + c->water_level_m;
        int rc = fw_squat(&c->ship, sg, c->water_level_m, c->speed_m_s, &c->squat, &sr, &e);
        if (rc == FW_OK) {
            b[i].squat_m = sr.squat_m;
            b[i].clearance_m = b[i].depth_m - c->ship.draft_m - sr.squat_m;
        } else if (rc == FW_EDOMAIN) {
            b[i].squat_m = NAN;
            b[i].clearance_m = b[i].depth_m - c->ship.draft_m;
            if (b[i].clearance_m > 0.0) b[i].clearance_m = 0.0; /* the squat formula refused: none left */
        } else {
            if (err) *err = e;
            return rc;
        }
    }
    return FW_OK;
}

/* The figures of the whole transit and its critical segment. */
static void cell_from_transit(fw_policy_cell *cl, const fw_transit_result *r, const fw_segment_result *cr)
{
    cl->allowed = r->allowed;
    cl->p_touch = r->p_touch;
    cl->critical_segment = r->critical_segment;
    cl->water_depth_m = cr->water_depth_m;
    cl->squat_m = cr->squat_m;
    cl->clearance_m = cr->clearance_m;
    cl->beta_m = cr->beta_m;
    cl->margin_m = cr->margin_m;
    cl->significant_motion_m = cr->response.significant_m;
    cl->resonance_share = r->resonance_share;
    cl->wave_energy_outside = r->wave_energy_outside;
}

/* A case whose draft plus squat reach the bed: not allowed, touching for certain, the segment with
 * the least clearance critical, no wave figures. */
static void cell_no_clearance(fw_policy_cell *cl, const base_segment *bs, size_t m)
{
    size_t k = 0;
    for (size_t q = 1; q < m; q++)
        if (bs[q].clearance_m < bs[k].clearance_m) k = q;
    cl->flags |= FW_POLICY_NO_CLEARANCE;
    cl->allowed = 0;
    cl->p_touch = 1.0;
    cl->critical_segment = k;
    cl->water_depth_m = bs[k].depth_m;
    cl->squat_m = bs[k].squat_m;
    cl->clearance_m = bs[k].clearance_m;
    cl->beta_m = NAN;
    cl->margin_m = NAN;
    cl->significant_motion_m = NAN;
    cl->resonance_share = NAN;
    cl->wave_energy_outside = NAN;
}

/* The guideline decisions of a cell (docs/policy.md): PIANC depth/draft ratio of the shallowest
 * segment, USACE wave allowance in every segment. */
static void cell_guidelines(fw_policy_cell *cl, double pianc_ratio, double usace_factor, double hs, const policy *p,
                            const base_segment *bs, size_t m, double T)
{
    cl->pianc_depth_ratio = pianc_ratio;
    cl->usace_factor = usace_factor;
    cl->usace_allowance_m = cl->usace_factor * hs;
    cl->pianc_allowed = p->min_depth_m / T >= cl->pianc_depth_ratio;
    cl->usace_allowed = 1;
    for (size_t q = 0; q < m; q++)
        if (!(bs[q].clearance_m >= cl->usace_allowance_m)) cl->usace_allowed = 0;
    cl->usace_depth_ratio = (T + cl->squat_m + cl->usace_allowance_m) / T;
}

/* Required depth of a cell: the offset of the water level at which the case becomes allowed,
 * searched between no clearance and cap x T (docs/policy.md). */
static int cell_required_depth(fw_policy_cell *cl, const policy *p, const fw_transit_case *tc, const fw_rao_source *src,
                               const fw_spectrum *s, double T, double cap, double dtol, double phi0, fw_error *err)
{
    depth_ctx dc = {p, *tc, src, s};
    fw_error e2 = {0};
    search sr;
    search_init(&sr, depth_trial, &dc, &e2);
    int outcome = NONE_ALLOWED;
    double xlo = T - p->min_depth_m, xhi = cap * T - p->min_depth_m;
    if (xhi < xlo) xhi = xlo;
    int rc = boundary_search(&sr, xlo, xhi, -phi0, dtol, &outcome);
    if (rc == FW_EDOMAIN) {
        cl->flags |= FW_POLICY_DEPTH_OUT_OF_RANGE;
    } else if (rc) {
        if (err) *err = e2;
        return rc;
    } else if (outcome == FOUND || outcome == ALL_ALLOWED) {
        /* ALL_ALLOWED cannot happen: at xlo the shallowest segment has no clearance */
        cl->required_depth_m = sr.ok.crit_depth_m;
        cl->required_depth_ratio = sr.ok.crit_depth_m / T;
        cl->required_water_level_m = p->c->water_level_m + sr.ok_x;
    } else {
        cl->flags |= FW_POLICY_DEPTH_NOT_FOUND;
    }
    return FW_OK;
}

/* Largest admissible draft of a cell, searched in x = -draft over [draft_min_m, draft_max_m]. */
static int cell_max_draft(fw_policy_cell *cl, const policy *p, const fw_transit_case *tc, const fw_spectrum *s,
                          const fw_policy_grid *grid, double T, double ttol, double phi0, fw_error *err)
{
    draft_ctx dc = {p, *tc, s};
    fw_error e2 = {0};
    search sr;
    search_init(&sr, draft_trial, &dc, &e2);
    int outcome = NONE_ALLOWED;
    int rc = boundary_search(&sr, -grid->draft_max_m, -grid->draft_min_m, -(T + phi0), ttol, &outcome);
    if (rc == FW_EDOMAIN) {
        cl->flags |= FW_POLICY_DRAFT_OUT_OF_RANGE;
    } else if (rc) {
        if (err) *err = e2;
        return rc;
    } else if (outcome == FOUND) {
        cl->max_draft_m = -sr.ok_x;
    } else if (outcome == ALL_ALLOWED) {
        cl->max_draft_m = grid->draft_max_m;
        cl->flags |= FW_POLICY_DRAFT_ALL_ALLOWED;
    } else {
        cl->flags |= FW_POLICY_DRAFT_NONE_ALLOWED;
    }
    return FW_OK;
}

/* The arguments of fw_policy_compute: probability, grid, ship, channel, water level, and the ship
 * at draft_max_m when the largest draft is wanted. */
static int check_inputs(const fw_transit_case *c, const fw_policy_grid *grid, double alpha, int want_draft,
                        fw_error *err)
{
    if (!(alpha > 0.0 && alpha < 1.0)) return fw_error_set(err, FW_EINVAL, "alpha", "must be in (0, 1), got %g", alpha);
    int rc;
    if ((rc = check_grid(grid, err))) return rc;
    if ((rc = fw_ship_validate(&c->ship, err))) return rc;
    if ((rc = fw_channel_validate(&c->channel, err))) return rc;
    if (!isfinite(c->water_level_m)) return fw_error_set(err, FW_EINVAL, "water_level_m", "must be finite");
    if (want_draft) {
        fw_ship s = c->ship;
        s.draft_m = grid->draft_max_m;
        fw_error e = {0};
        if (fw_ship_validate(&s, &e))
            return fw_error_set(err, FW_EINVAL, "draft_max_m", "the ship with this draft is invalid: %s", e.message);
    }
    return FW_OK;
}

int fw_policy_compute(const fw_transit_case *c, fw_rao_factory make, void *make_ctx, const fw_policy_grid *grid,
                      double alpha, const double *omega, size_t n, fw_policy_cell *cells, fw_error *err)
{
    if (!c || !make || !grid || !omega || !cells) return fw_error_set(err, FW_EINVAL, NULL, "policy: NULL argument");
    int rc;
    const int want_draft = (grid->what == 0 || (grid->what & FW_POLICY_MAX_DRAFT)) && grid->draft_max_m > 0.0;
    const int want_depth = grid->what == 0 || (grid->what & FW_POLICY_REQUIRED_DEPTH);
    if ((rc = check_inputs(c, grid, alpha, want_draft, err))) return rc;
    const double T = c->ship.draft_m;
    const double dtol = grid->depth_tol_m > 0.0 ? grid->depth_tol_m : DEFAULT_TOL_M;
    const double ttol = grid->draft_tol_m > 0.0 ? grid->draft_tol_m : DEFAULT_TOL_M;
    const double cap = grid->max_depth_ratio > 0.0 ? grid->max_depth_ratio : DEFAULT_MAX_DEPTH_RATIO;
    const size_t nhs = grid->n_hs, ntz = grid->n_tz;
    const size_t nhd = (grid->heading_rad && grid->n_heading) ? grid->n_heading : 1;
    const size_t m = c->channel.count;

    fw_spectrum *sea = malloc(nhs * ntz * sizeof *sea);
    double *gl = malloc(2 * nhs * sizeof *gl);
    policy p = {c, make, make_ctx, omega, n, alpha, m, malloc(m * sizeof(fw_segment_result)), INFINITY};
    base_segment *bs = malloc(m * sizeof *bs);
    fw_rao_source *src = NULL;
    fw_transit *tb = NULL;
    if (!sea || !gl || !p.segs || !bs) {
        rc = fw_error_set(err, FW_ENOMEM, NULL, "policy: out of memory");
        goto done;
    }
    for (size_t i = 0; i < nhs; i++) {
        if (!(grid->hs_m[i] > 0.0) || !isfinite(grid->hs_m[i])) {
            rc = fw_error_set(err, FW_EINVAL, "hs_m", "value %zu must be > 0 m, got %g", i, grid->hs_m[i]);
            goto done;
        }
        for (size_t j = 0; j < ntz; j++) {
            fw_sea_params sp = {FW_SPECTRUM_PM_MODIFIED, grid->hs_m[i], grid->tz_s[j], 0.0, 0.0};
            if ((rc = fw_spectrum_init(&sea[i * ntz + j], &sp, err))) goto done;
        }
        if ((rc = guideline_figures(c, grid, grid->hs_m[i], &gl[2 * i], &gl[2 * i + 1], err))) goto done;
    }
    if ((rc = base_segments(c, bs, err))) goto done;
    for (size_t i = 0; i < m; i++)
        if (bs[i].depth_m < p.min_depth_m) p.min_depth_m = bs[i].depth_m;
    src = make(&c->ship, make_ctx, err);
    if (!src) {
        rc = factory_failed(err);
        goto done;
    }

    for (size_t ih = 0; ih < nhd; ih++) {
        fw_transit_case tc = *c;
        if (grid->heading_rad && grid->n_heading) tc.heading_rad = grid->heading_rad[ih];
        fw_error e = {0};
        tb = fw_transit_new(&tc, src, omega, n, &e);
        if (!tb && !is_no_clearance(&e)) {
            if (err) *err = e;
            rc = e.code ? e.code : FW_EINVAL;
            goto done;
        }
        for (size_t i = 0; i < nhs; i++) {
            const double hs = grid->hs_m[i];
            for (size_t j = 0; j < ntz; j++) {
                const fw_spectrum *s = &sea[i * ntz + j];
                fw_policy_cell *cl = &cells[fw_policy_cell_index(grid, i, j, ih)];
                memset(cl, 0, sizeof *cl);
                cl->hs_m = hs;
                cl->tz_s = grid->tz_s[j];
                cl->heading_rad = tc.heading_rad;
                double phi0;
                if (tb) {
                    fw_transit_result r;
                    if ((rc = fw_transit_assess_ex(tb, s, alpha, FW_TRANSIT_NO_EXTREME, &r, p.segs, err))) goto done;
                    cell_from_transit(cl, &r, &p.segs[r.critical_segment]);
                    phi0 = r.min_margin_m;
                } else {
                    cell_no_clearance(cl, bs, m);
                    phi0 = no_clearance_proxy(&p, 0.0, T);
                }
                cl->beta_over_hs = cl->beta_m / hs;
                cell_guidelines(cl, gl[2 * i], gl[2 * i + 1], hs, &p, bs, m, T);

                /* required depth: offset of the water level */
                cl->required_depth_ratio = cl->required_depth_m = cl->required_water_level_m = NAN;
                if (want_depth) {
                    if ((rc = cell_required_depth(cl, &p, &tc, src, s, T, cap, dtol, phi0, err))) goto done;
                } else {
                    cl->flags |= FW_POLICY_DEPTH_SKIPPED;
                }

                /* largest admissible draft: x = -draft */
                cl->max_draft_m = NAN;
                if (want_draft) {
                    if ((rc = cell_max_draft(cl, &p, &tc, s, grid, T, ttol, phi0, err))) goto done;
                } else {
                    cl->flags |= FW_POLICY_DRAFT_SKIPPED;
                }
            }
        }
        fw_transit_free(tb);
        tb = NULL;
    }
    rc = FW_OK;
done:
    fw_transit_free(tb);
    fw_rao_source_free(src);
    free(sea);
    free(gl);
    free(p.segs);
    free(bs);
    return rc;
}
