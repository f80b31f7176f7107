/* Entrance policy (thesis Ch. 5.4.1, 5.5.3, Table 5.2, Fig. 5.14-5.16).
 * Expected values come from fw_transit_new / fw_transit_assess called here
 * directly with a closed-form source built here (not through the policy's
 * factory), from the definitions of docs/policy.md (consistency at the
 * reported required depth and maximum draft, 1 cm either side), from linear
 * theory (beta proportional to Hs), from the guideline numbers of
 * docs/guidelines.md, and from the orderings of thesis Table 5.2. */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fairway.h"
#include "fairway/policy.h"

#define NW 96
#define ALPHA 3e-5

/* Thesis Table 5.1 and a Cam Pha-like outer channel (docs/policy.md). */
static const fw_channel_segment outer = {12000.0, 14.5, 200.0, 5.0, 4.5, FW_CHANNEL_AUTO, "outer"};
static const fw_channel_segment two[2] = {
    {6000.0, 14.5, 200.0, 5.0, 4.5, FW_CHANNEL_AUTO, "shallow"},
    {6000.0, 15.5, 250.0, 5.0, 5.5, FW_CHANNEL_AUTO, "deep"},
};

static double omega[NW];

static void setup_grid(void) { fw_grid_uniform(0.05, 2.5, NW, omega, NULL); }

static fw_transit_case bulk_case(double level)
{
    fw_transit_case c;
    memset(&c, 0, sizeof c);
    fw_ship_init(&c.ship);
    c.ship.lpp_m = 274.0;
    c.ship.beam_m = 32.0;
    c.ship.draft_m = 13.0;
    c.ship.block_coefficient = 0.8142;
    c.channel.segments = &outer;
    c.channel.count = 1;
    c.water_level_m = level;
    c.speed_m_s = 10.0 * FW_KNOT_M_S;
    c.heading_rad = FW_PI;
    return c;
}

/* Allowed, by hand: -1 no clearance, 0 not allowed, 1 allowed. */
static int allowed_by_hand(const fw_transit_case *c, double hs, double tz, fw_transit_result *out)
{
    fw_closed_form_ship cs = {c->ship.lpp_m, c->ship.beam_m, c->ship.draft_m, c->ship.block_coefficient, 0.0};
    fw_rao_source *src = fw_rao_closed_form_new(&cs, NULL);
    ck_assert_ptr_nonnull(src);
    fw_error e = {0};
    fw_transit *t = fw_transit_new(c, src, omega, NW, &e);
    int r;
    if (!t) {
        ck_assert_int_eq(e.code, FW_EDOMAIN);
        r = -1;
    } else {
        fw_sea_params p = {FW_SPECTRUM_PM_MODIFIED, hs, tz, 0.0, 0.0};
        fw_spectrum s;
        ck_assert_int_eq(fw_spectrum_init(&s, &p, NULL), FW_OK);
        fw_transit_result res;
        ck_assert_int_eq(fw_transit_assess(t, &s, ALPHA, &res, NULL, NULL), FW_OK);
        if (out) *out = res;
        r = res.allowed;
    }
    fw_transit_free(t);
    fw_rao_source_free(src);
    return r;
}

/* At the reported required level allowed, 1 cm lower not; the ratio is the
 * critical segment's depth over the draft. */
static void check_required_depth(const fw_transit_case *c, const fw_policy_cell *cl)
{
    ck_assert(isfinite(cl->required_water_level_m));
    fw_transit_case t = *c;
    t.heading_rad = cl->heading_rad;
    t.water_level_m = cl->required_water_level_m;
    ck_assert_int_eq(allowed_by_hand(&t, cl->hs_m, cl->tz_s, NULL), 1);
    t.water_level_m = cl->required_water_level_m - 0.01;
    ck_assert_int_le(allowed_by_hand(&t, cl->hs_m, cl->tz_s, NULL), 0);
    double h = -1.0;
    for (size_t i = 0; i < c->channel.count; i++)
        if (fabs(c->channel.segments[i].depth_below_datum_m + cl->required_water_level_m - cl->required_depth_m) < 1e-9)
            h = cl->required_depth_m;
    ck_assert_double_eq_tol(h, cl->required_depth_m, 1e-12);
    ck_assert_double_eq_tol(cl->required_depth_ratio, cl->required_depth_m / c->ship.draft_m, 1e-14);
}

/* At the reported maximum draft allowed, 1 cm deeper not. */
static void check_max_draft(const fw_transit_case *c, const fw_policy_cell *cl)
{
    ck_assert(isfinite(cl->max_draft_m));
    fw_transit_case t = *c;
    t.heading_rad = cl->heading_rad;
    t.ship.draft_m = cl->max_draft_m;
    ck_assert_int_eq(allowed_by_hand(&t, cl->hs_m, cl->tz_s, NULL), 1);
    t.ship.draft_m = cl->max_draft_m + 0.01;
    ck_assert_int_le(allowed_by_hand(&t, cl->hs_m, cl->tz_s, NULL), 0);
}

static fw_policy_grid make_grid(const double *hs, size_t nhs, const double *tz, size_t ntz)
{
    fw_policy_grid g;
    memset(&g, 0, sizeof g);
    g.hs_m = hs;
    g.n_hs = nhs;
    g.tz_s = tz;
    g.n_tz = ntz;
    g.draft_min_m = 8.0;
    g.draft_max_m = 18.0;
    return g;
}

START_TEST(policy_cell_by_hand)
{
    setup_grid();
    fw_transit_case c = bulk_case(0.0);
    const double hs[] = {1.5, 3.0}, tz[] = {9.0, 13.0};
    fw_policy_grid g = make_grid(hs, 2, tz, 2);
    g.what = FW_POLICY_REQUIRED_DEPTH; /* no draft search needed here */
    fw_policy_cell cells[4];
    ck_assert_int_eq(fw_policy_compute(&c, fw_rao_factory_closed_form, NULL, &g, ALPHA, omega, NW, cells, NULL), FW_OK);
    ck_assert_uint_eq(fw_policy_cell_count(&g), 4);
    for (size_t i = 0; i < 2; i++)
        for (size_t j = 0; j < 2; j++) {
            const fw_policy_cell *cl = &cells[fw_policy_cell_index(&g, i, j, 0)];
            ck_assert_ptr_eq(cl, &cells[i * 2 + j]);
            ck_assert_double_eq(cl->hs_m, hs[i]);
            ck_assert_double_eq(cl->tz_s, tz[j]);
            ck_assert_double_eq(cl->heading_rad, FW_PI);
            fw_transit_result r;
            fw_segment_result seg;
            fw_closed_form_ship cs = {274.0, 32.0, 13.0, 0.8142, 0.0};
            fw_rao_source *src = fw_rao_closed_form_new(&cs, NULL);
            fw_transit *t = fw_transit_new(&c, src, omega, NW, NULL);
            ck_assert_ptr_nonnull(t);
            fw_sea_params p = {FW_SPECTRUM_PM_MODIFIED, hs[i], tz[j], 0.0, 0.0};
            fw_spectrum s;
            fw_spectrum_init(&s, &p, NULL);
            ck_assert_int_eq(fw_transit_assess(t, &s, ALPHA, &r, &seg, NULL), FW_OK);
            ck_assert_int_eq(cl->allowed, r.allowed);
            ck_assert_double_eq_tol(cl->p_touch, r.p_touch, 1e-15 + 1e-12 * r.p_touch);
            ck_assert_double_eq_tol(cl->beta_m, seg.beta_m, 1e-12);
            ck_assert_double_eq_tol(cl->beta_over_hs, seg.beta_m / hs[i], 1e-12);
            ck_assert_double_eq_tol(cl->clearance_m, seg.clearance_m, 1e-12);
            ck_assert_double_eq_tol(cl->margin_m, seg.clearance_m - seg.beta_m, 1e-12);
            ck_assert_double_eq_tol(cl->squat_m, seg.squat_m, 1e-12);
            ck_assert_double_eq_tol(cl->water_depth_m, 14.5, 1e-12);
            ck_assert_double_eq_tol(cl->significant_motion_m, seg.response.significant_m, 1e-12);
            ck_assert_uint_eq(cl->critical_segment, 0);
            ck_assert_uint_eq(cl->flags & FW_POLICY_DRAFT_SKIPPED, FW_POLICY_DRAFT_SKIPPED);
            ck_assert(isnan(cl->max_draft_m));
            check_required_depth(&c, cl);
            fw_transit_free(t);
            fw_rao_source_free(src);
        }
    /* the grid holds both answers at this level */
    ck_assert_int_eq(cells[0].allowed, 1);
    ck_assert_int_eq(cells[3].allowed, 0);
}
END_TEST

/* Head seas, 65,000 DWT: the allowed region shrinks with Hs and with Tz, the
 * required depth grows and the largest draft falls; beta / Hs does not
 * depend on Hs (linear theory: m0 ~ Hs^2, m2/m0 fixed). */
START_TEST(policy_monotone_head_seas)
{
    setup_grid();
    fw_transit_case c = bulk_case(0.0);
    const double hs[] = {1.0, 2.0, 3.0}, tz[] = {7.0, 10.0, 13.0};
    fw_policy_grid g = make_grid(hs, 3, tz, 3);
    fw_policy_cell cl[9];
    ck_assert_int_eq(fw_policy_compute(&c, fw_rao_factory_closed_form, NULL, &g, ALPHA, omega, NW, cl, NULL), FW_OK);
    int n_allowed = 0;
    for (size_t i = 0; i < 3; i++)
        for (size_t j = 0; j < 3; j++) {
            const fw_policy_cell *x = &cl[i * 3 + j];
            n_allowed += x->allowed;
            ck_assert_uint_eq(x->flags, 0);
            if (x->allowed && i > 0) ck_assert_int_eq(cl[(i - 1) * 3 + j].allowed, 1);
            if (x->allowed && j > 0) ck_assert_int_eq(cl[i * 3 + j - 1].allowed, 1);
            if (i > 0) {
                const fw_policy_cell *y = &cl[(i - 1) * 3 + j];
                ck_assert_double_gt(x->required_depth_ratio, y->required_depth_ratio);
                ck_assert_double_lt(x->max_draft_m, y->max_draft_m);
                ck_assert_double_ge(x->p_touch, y->p_touch);
                ck_assert_double_eq_tol(x->beta_over_hs, y->beta_over_hs, 1e-9 * y->beta_over_hs);
            }
            if (j > 0) {
                const fw_policy_cell *y = &cl[i * 3 + j - 1];
                ck_assert_double_gt(x->required_depth_ratio, y->required_depth_ratio);
                ck_assert_double_lt(x->max_draft_m, y->max_draft_m);
                ck_assert_double_gt(x->beta_over_hs, y->beta_over_hs);
            }
            /* allowed at the case's level <=> the required level is at or below it */
            ck_assert_int_eq(x->allowed, x->required_water_level_m <= c.water_level_m);
            /* and <=> the case's draft is at most the largest admissible one */
            ck_assert_int_eq(x->allowed, x->max_draft_m >= c.ship.draft_m);
        }
    ck_assert_int_gt(n_allowed, 0);
    ck_assert_int_lt(n_allowed, 9);
    /* consistency, 1 cm either side, in the corners */
    check_required_depth(&c, &cl[0]);
    check_required_depth(&c, &cl[8]);
    check_max_draft(&c, &cl[0]);
    check_max_draft(&c, &cl[8]);
    check_max_draft(&c, &cl[5]);
}
END_TEST

/* Thesis Table 5.2 (10 kn, alpha = 3e-5, head seas): the required depth/draft
 * ratio grows with Hs (< 1, 1-2, > 2 m) and with Tz (< 8, 8-12, > 12 s).
 * Only the orderings are asserted: the closed-form RAO is not the thesis's
 * SEAWAY and its channel is not fully given (docs/policy.md compares the
 * numbers). */
START_TEST(policy_table_5_2_orderings)
{
    setup_grid();
    fw_transit_case c = bulk_case(2.3);
    const double hs[] = {1.0, 2.0, 3.0}, tz[] = {7.5, 10.0, 14.0};
    fw_policy_grid g = make_grid(hs, 3, tz, 3);
    g.what = FW_POLICY_REQUIRED_DEPTH;
    fw_policy_cell cl[9];
    ck_assert_int_eq(fw_policy_compute(&c, fw_rao_factory_closed_form, NULL, &g, ALPHA, omega, NW, cl, NULL), FW_OK);
    for (size_t i = 0; i < 3; i++)
        for (size_t j = 0; j < 3; j++) {
            const fw_policy_cell *x = &cl[i * 3 + j];
            /* at least the squat and some wave allowance above the draft */
            ck_assert_double_gt(x->required_depth_ratio, 1.0 + x->squat_m / 13.0 * 0.9);
            ck_assert_double_lt(x->required_depth_ratio, 1.6);
            if (i > 0) ck_assert_double_gt(x->required_depth_ratio, cl[(i - 1) * 3 + j].required_depth_ratio);
            if (j > 0) ck_assert_double_gt(x->required_depth_ratio, cl[i * 3 + j - 1].required_depth_ratio);
        }
    /* the spread grows with the period, as the table's rows do */
    ck_assert_double_gt(cl[8].required_depth_ratio - cl[2].required_depth_ratio,
                        cl[6].required_depth_ratio - cl[0].required_depth_ratio);
}
END_TEST

START_TEST(policy_two_segments_and_headings)
{
    setup_grid();
    fw_transit_case c = bulk_case(1.0);
    c.channel.segments = two;
    c.channel.count = 2;
    const double hs[] = {2.0}, tz[] = {9.0, 12.0};
    const double hd[] = {FW_PI, 0.75 * FW_PI};
    fw_policy_grid g = make_grid(hs, 1, tz, 2);
    g.heading_rad = hd;
    g.n_heading = 2;
    fw_policy_cell cl[4];
    ck_assert_uint_eq(fw_policy_cell_count(&g), 4);
    ck_assert_int_eq(fw_policy_compute(&c, fw_rao_factory_closed_form, NULL, &g, ALPHA, omega, NW, cl, NULL), FW_OK);
    for (size_t k = 0; k < 2; k++)
        for (size_t j = 0; j < 2; j++) {
            const fw_policy_cell *x = &cl[fw_policy_cell_index(&g, 0, j, k)];
            ck_assert_double_eq(x->heading_rad, hd[k]);
            ck_assert_double_eq(x->tz_s, tz[j]);
            ck_assert_uint_eq(x->critical_segment, 0); /* the shallow one */
            check_required_depth(&c, x);
            check_max_draft(&c, x);
            /* the same as a case at that heading with no heading list */
            fw_transit_case c1 = c;
            c1.heading_rad = hd[k];
            fw_policy_grid g1 = make_grid(hs, 1, &tz[j], 1);
            g1.what = FW_POLICY_REQUIRED_DEPTH;
            fw_policy_cell y;
            ck_assert_int_eq(fw_policy_compute(&c1, fw_rao_factory_closed_form, NULL, &g1, ALPHA, omega, NW, &y, NULL),
                             FW_OK);
            ck_assert_int_eq(y.allowed, x->allowed);
            ck_assert_double_eq(y.p_touch, x->p_touch);
            ck_assert_double_eq(y.beta_m, x->beta_m);
            ck_assert_double_eq(y.required_depth_ratio, x->required_depth_ratio);
            fw_transit_result r;
            ck_assert_int_eq(allowed_by_hand(&c1, hs[0], tz[j], &r), x->allowed);
            ck_assert_double_eq_tol(r.p_touch, x->p_touch, 1e-15 + 1e-12 * r.p_touch);
        }
    /* at 135 deg the waves look longer to the hull (k |cos mu| < k): less
     * cancellation along it, more stern motion than in head seas at Tz 12 s */
    ck_assert_double_gt(cl[fw_policy_cell_index(&g, 0, 1, 1)].beta_m, cl[fw_policy_cell_index(&g, 0, 1, 0)].beta_m);
}
END_TEST

START_TEST(policy_no_clearance_and_draft_flags)
{
    setup_grid();
    const double hs[] = {1.0}, tz[] = {10.0};
    /* water depth 11.5 m < draft 13 m: aground before waves */
    fw_transit_case c = bulk_case(-3.0);
    fw_policy_grid g = make_grid(hs, 1, tz, 1);
    fw_policy_cell x;
    ck_assert_int_eq(fw_policy_compute(&c, fw_rao_factory_closed_form, NULL, &g, ALPHA, omega, NW, &x, NULL), FW_OK);
    ck_assert_uint_eq(x.flags & FW_POLICY_NO_CLEARANCE, FW_POLICY_NO_CLEARANCE);
    ck_assert_int_eq(x.allowed, 0);
    ck_assert_double_eq(x.p_touch, 1.0);
    ck_assert(isnan(x.beta_m) && isnan(x.beta_over_hs));
    ck_assert_double_le(x.clearance_m, 0.0);
    ck_assert_int_eq(x.pianc_allowed, 0);
    ck_assert_int_eq(x.usace_allowed, 0);
    check_required_depth(&c, &x);
    ck_assert_double_lt(x.max_draft_m, 11.5);
    check_max_draft(&c, &x);
    /* just short of the bed with squat: draft + squat > depth > draft */
    c = bulk_case(-1.9); /* h = 12.6 m... */
    c.ship.draft_m = 12.3;
    g.what = FW_POLICY_REQUIRED_DEPTH;
    ck_assert_int_eq(fw_policy_compute(&c, fw_rao_factory_closed_form, NULL, &g, ALPHA, omega, NW, &x, NULL), FW_OK);
    ck_assert_uint_eq(x.flags, FW_POLICY_NO_CLEARANCE | FW_POLICY_DRAFT_SKIPPED);
    ck_assert(x.squat_m > 0.0 && x.clearance_m <= 0.0);
    check_required_depth(&c, &x);

    /* the whole range allowed / none of it */
    c = bulk_case(2.3);
    g = make_grid(hs, 1, tz, 1);
    g.draft_min_m = 8.0;
    g.draft_max_m = 9.0;
    g.what = FW_POLICY_MAX_DRAFT;
    ck_assert_int_eq(fw_policy_compute(&c, fw_rao_factory_closed_form, NULL, &g, ALPHA, omega, NW, &x, NULL), FW_OK);
    ck_assert_uint_eq(x.flags, FW_POLICY_DRAFT_ALL_ALLOWED | FW_POLICY_DEPTH_SKIPPED);
    ck_assert_double_eq(x.max_draft_m, 9.0);
    ck_assert(isnan(x.required_depth_ratio));
    g.draft_min_m = 16.5;
    g.draft_max_m = 18.0;
    ck_assert_int_eq(fw_policy_compute(&c, fw_rao_factory_closed_form, NULL, &g, ALPHA, omega, NW, &x, NULL), FW_OK);
    ck_assert_uint_eq(x.flags, FW_POLICY_DRAFT_NONE_ALLOWED | FW_POLICY_DEPTH_SKIPPED);
    ck_assert(isnan(x.max_draft_m));
    ck_assert_str_eq(fw_policy_flag_name(FW_POLICY_NO_CLEARANCE), "no_clearance");
    ck_assert_str_eq(fw_policy_flag_name(FW_POLICY_DRAFT_NONE_ALLOWED), "draft_none_allowed");
    ck_assert_ptr_null(fw_policy_flag_name(FW_POLICY_NO_CLEARANCE | FW_POLICY_DEPTH_SKIPPED));
    ck_assert_ptr_null(fw_policy_flag_name(0));
}
END_TEST

/* PIANC lumped ratio by Hs and channel type, USACE 1.2 Hs (deep draft),
 * and where they disagree with the risk-based answer. */
START_TEST(policy_guidelines_beside)
{
    setup_grid();
    fw_transit_case c = bulk_case(2.3); /* h = 16.8 m, h/T = 1.292 */
    const double hs[] = {0.5, 1.0, 2.0, 3.0}, tz[] = {8.0};
    fw_policy_grid g = make_grid(hs, 4, tz, 1);
    g.what = FW_POLICY_REQUIRED_DEPTH;
    fw_policy_cell cl[4];
    ck_assert_int_eq(fw_policy_compute(&c, fw_rao_factory_closed_form, NULL, &g, ALPHA, omega, NW, cl, NULL), FW_OK);
    const double pianc[] = {1.3, 1.3, 1.5, 1.5};
    for (size_t i = 0; i < 4; i++) {
        ck_assert_double_eq_tol(cl[i].pianc_depth_ratio, pianc[i], 1e-12);
        ck_assert_int_eq(cl[i].pianc_allowed, 0); /* 1.292 < 1.3 */
        ck_assert_double_eq_tol(cl[i].usace_factor, 1.2, 1e-12);
        ck_assert_double_eq_tol(cl[i].usace_allowance_m, 1.2 * hs[i], 1e-12);
        ck_assert_double_eq_tol(cl[i].usace_depth_ratio, (13.0 + cl[i].squat_m + 1.2 * hs[i]) / 13.0, 1e-12);
        ck_assert_int_eq(cl[i].usace_allowed, cl[i].clearance_m >= 1.2 * hs[i]);
        ck_assert_int_eq(cl[i].allowed, 1); /* the risk-based rule allows all four at Tz 8 s */
    }
    ck_assert_int_eq(cl[0].usace_allowed, 1);
    ck_assert_int_eq(cl[3].usace_allowed, 0);
    /* no search: the same cells at the case's draft, searches flagged as skipped */
    fw_policy_cell ns[4];
    g.what = FW_POLICY_NO_SEARCH;
    ck_assert_int_eq(fw_policy_compute(&c, fw_rao_factory_closed_form, NULL, &g, ALPHA, omega, NW, ns, NULL), FW_OK);
    for (size_t i = 0; i < 4; i++) {
        ck_assert_uint_eq(ns[i].flags, FW_POLICY_DEPTH_SKIPPED | FW_POLICY_DRAFT_SKIPPED);
        ck_assert_double_eq(ns[i].beta_m, cl[i].beta_m);
        ck_assert_double_eq(ns[i].p_touch, cl[i].p_touch);
        ck_assert(isnan(ns[i].required_depth_ratio) && isnan(ns[i].max_draft_m));
    }
    g.what = FW_POLICY_REQUIRED_DEPTH;
    /* inner channel: 1.1 whatever Hs; a higher level satisfies it */
    g.channel_type = FW_GL_INNER;
    ck_assert_int_eq(fw_policy_compute(&c, fw_rao_factory_closed_form, NULL, &g, ALPHA, omega, NW, cl, NULL), FW_OK);
    for (size_t i = 0; i < 4; i++) {
        ck_assert_double_eq_tol(cl[i].pianc_depth_ratio, 1.1, 1e-12);
        ck_assert_int_eq(cl[i].pianc_allowed, 1);
    }
    /* an edited guideline table is used */
    fw_gl_tables *t = fw_gl_tables_new();
    ck_assert_int_eq(fw_gl_tables_set(t, "usace.depth", "waves_deep_draft", "value", 1.5, NULL), FW_OK);
    g.tables = t;
    ck_assert_int_eq(fw_policy_compute(&c, fw_rao_factory_closed_form, NULL, &g, ALPHA, omega, NW, cl, NULL), FW_OK);
    ck_assert_double_eq_tol(cl[2].usace_allowance_m, 3.0, 1e-12);
    fw_gl_tables_free(t);
}
END_TEST

/* A draft-independent source through fw_rao_factory_shared: the same answers
 * at the case's own draft; the view never frees the caller's source. */
START_TEST(policy_shared_factory)
{
    setup_grid();
    fw_transit_case c = bulk_case(0.5);
    const double hs[] = {2.0}, tz[] = {11.0};
    fw_policy_grid g = make_grid(hs, 1, tz, 1);
    fw_policy_cell a, b;
    fw_closed_form_ship cs = {274.0, 32.0, 13.0, 0.8142, 0.0};
    fw_rao_source *base = fw_rao_closed_form_new(&cs, NULL);
    ck_assert_int_eq(fw_policy_compute(&c, fw_rao_factory_shared, base, &g, ALPHA, omega, NW, &a, NULL), FW_OK);
    ck_assert_int_eq(fw_policy_compute(&c, fw_rao_factory_closed_form, NULL, &g, ALPHA, omega, NW, &b, NULL), FW_OK);
    ck_assert_int_eq(a.allowed, b.allowed);
    ck_assert_double_eq(a.p_touch, b.p_touch);
    ck_assert_double_eq(a.beta_m, b.beta_m);
    ck_assert_double_eq(a.required_depth_ratio, b.required_depth_ratio);
    ck_assert(isfinite(a.max_draft_m));
    /* the answer lies above 13 m; there the RAO fixed at 13 m keeps the larger
     * motion of the shallower hull (the Smith factor e^(-kT) shrinks it with T) */
    ck_assert_double_gt(b.max_draft_m, 13.0);
    ck_assert_double_lt(a.max_draft_m, b.max_draft_m);
    fw_rao_source *v = fw_rao_factory_shared(&c.ship, base, NULL);
    ck_assert_ptr_nonnull(v);
    ck_assert_ptr_eq(v->ctx, base->ctx);
    fw_rao_source_free(v);
    fw_rao_source_free(base);
    fw_error e = {0};
    ck_assert_ptr_null(fw_rao_factory_shared(&c.ship, NULL, &e));
    ck_assert_int_eq(e.code, FW_EINVAL);
    /* gravity through the closed-form factory's context */
    double g_moon = 1.62;
    fw_rao_source *m = fw_rao_factory_closed_form(&c.ship, &g_moon, NULL);
    ck_assert_ptr_nonnull(m);
    fw_rao_source_free(m);
}
END_TEST

START_TEST(policy_tolerance)
{
    setup_grid();
    fw_transit_case c = bulk_case(1.0);
    const double hs[] = {2.5}, tz[] = {12.0};
    fw_policy_grid g = make_grid(hs, 1, tz, 1);
    fw_policy_cell a, b, d;
    ck_assert_int_eq(fw_policy_compute(&c, fw_rao_factory_closed_form, NULL, &g, ALPHA, omega, NW, &a, NULL), FW_OK);
    g.depth_tol_m = g.draft_tol_m = 1e-5;
    ck_assert_int_eq(fw_policy_compute(&c, fw_rao_factory_closed_form, NULL, &g, ALPHA, omega, NW, &b, NULL), FW_OK);
    ck_assert_double_le(fabs(a.required_water_level_m - b.required_water_level_m), 1.01e-3);
    ck_assert_double_le(fabs(a.max_draft_m - b.max_draft_m), 1.01e-3);
    /* the reported values are on the allowed side */
    ck_assert_double_ge(a.required_water_level_m, b.required_water_level_m - 1e-5);
    ck_assert_double_le(a.max_draft_m, b.max_draft_m + 1e-5);
    g.depth_tol_m = g.draft_tol_m = 0.05;
    ck_assert_int_eq(fw_policy_compute(&c, fw_rao_factory_closed_form, NULL, &g, ALPHA, omega, NW, &d, NULL), FW_OK);
    ck_assert_double_le(fabs(d.required_water_level_m - b.required_water_level_m), 0.0501);
    ck_assert_double_ge(d.required_water_level_m, b.required_water_level_m - 1e-5);
    ck_assert_double_le(d.max_draft_m, b.max_draft_m + 1e-5);
}
END_TEST

/* A closed form that, like a table, knows no depth beyond 15.2 m. */
typedef struct limited {
    fw_rao_source *inner;
} limited;

static int limited_eval(const void *ctx, const fw_rao_query *q, const double *w, size_t n, fw_complex *heave,
                        fw_complex *pitch, size_t *n_outside, fw_error *err)
{
    const limited *l = ctx;
    if (q->depth_m > 15.2) return fw_error_set(err, FW_EDOMAIN, "depth_m", "outside the table");
    return l->inner->eval(l->inner->ctx, q, w, n, heave, pitch, n_outside, err);
}

static void limited_free(void *ctx)
{
    limited *l = ctx;
    fw_rao_source_free(l->inner);
    free(l);
}

static fw_rao_source *limited_factory(const fw_ship *ship, void *ctx, fw_error *err)
{
    ck_assert_ptr_eq(ctx, (void *)&outer);
    limited *l = malloc(sizeof *l);
    fw_rao_source *s = malloc(sizeof *s);
    l->inner = fw_rao_factory_closed_form(ship, NULL, err);
    ck_assert_ptr_nonnull(l->inner);
    *s = *l->inner;
    s->name = "limited";
    s->ctx = l;
    s->eval = limited_eval;
    s->ctx_free = limited_free;
    return s;
}

START_TEST(policy_source_out_of_range)
{
    setup_grid();
    fw_transit_case c = bulk_case(0.0); /* h = 14.5 m */
    const double hs[] = {1.0, 3.0}, tz[] = {13.0};
    fw_policy_grid g = make_grid(hs, 2, tz, 1);
    fw_policy_cell cl[2];
    ck_assert_int_eq(fw_policy_compute(&c, limited_factory, (void *)&outer, &g, ALPHA, omega, NW, cl, NULL), FW_OK);
    /* Hs 1 m: the answer lies inside the table */
    ck_assert_uint_eq(cl[0].flags, 0);
    check_required_depth(&c, &cl[0]);
    /* Hs 3 m needs more than 15.2 m of water: flagged, not an error */
    ck_assert_uint_eq(cl[1].flags & FW_POLICY_DEPTH_OUT_OF_RANGE, FW_POLICY_DEPTH_OUT_OF_RANGE);
    ck_assert(isnan(cl[1].required_depth_ratio));
    ck_assert(isfinite(cl[1].max_draft_m));
    /* at the case's own level outside the table: an error naming the field */
    c = bulk_case(1.0);
    fw_error e = {0};
    ck_assert_int_eq(fw_policy_compute(&c, limited_factory, (void *)&outer, &g, ALPHA, omega, NW, cl, &e), FW_EDOMAIN);
    ck_assert_str_eq(e.field, "depth_m");
}
END_TEST

static int fails(const fw_transit_case *c, fw_rao_factory f, const fw_policy_grid *g, double alpha, const char *field)
{
    fw_policy_cell cl[8];
    fw_error e = {0};
    int rc = fw_policy_compute(c, f, NULL, g, alpha, omega, NW, cl, &e);
    return rc == FW_EINVAL && (!field || strcmp(e.field, field) == 0);
}

START_TEST(policy_errors)
{
    setup_grid();
    fw_transit_case c = bulk_case(2.3);
    const double hs[] = {1.0}, tz[] = {8.0}, bad_hs[] = {0.0}, bad_tz[] = {100.0}, bad_hd[] = {NAN};
    fw_policy_grid g = make_grid(hs, 1, tz, 1);
    ck_assert(fails(&c, fw_rao_factory_closed_form, &g, 0.0, "alpha"));
    ck_assert(fails(&c, fw_rao_factory_closed_form, &g, 1.0, "alpha"));
    ck_assert(fails(&c, NULL, &g, ALPHA, NULL));
    fw_policy_grid b = g;
    b.hs_m = bad_hs;
    ck_assert(fails(&c, fw_rao_factory_closed_form, &b, ALPHA, "hs_m"));
    b = g;
    b.tz_s = bad_tz;
    ck_assert(fails(&c, fw_rao_factory_closed_form, &b, ALPHA, "tz_s"));
    b = g;
    b.n_tz = 0;
    ck_assert(fails(&c, fw_rao_factory_closed_form, &b, ALPHA, "tz_s"));
    b = g;
    b.heading_rad = bad_hd;
    b.n_heading = 1;
    ck_assert(fails(&c, fw_rao_factory_closed_form, &b, ALPHA, "heading_deg"));
    b = g;
    b.draft_min_m = -1.0;
    ck_assert(fails(&c, fw_rao_factory_closed_form, &b, ALPHA, "draft_min_m"));
    b = g;
    b.draft_max_m = 7.0;
    ck_assert(fails(&c, fw_rao_factory_closed_form, &b, ALPHA, "draft_max_m"));
    b = g;
    b.draft_max_m = 300.0; /* deeper than the ship is long */
    ck_assert(fails(&c, fw_rao_factory_closed_form, &b, ALPHA, "draft_max_m"));
    b = g;
    b.depth_tol_m = -1.0;
    ck_assert(fails(&c, fw_rao_factory_closed_form, &b, ALPHA, "depth_tol_m"));
    b = g;
    b.max_depth_ratio = 0.5;
    ck_assert(fails(&c, fw_rao_factory_closed_form, &b, ALPHA, "max_depth_ratio"));
    b = g;
    b.channel_type = 7;
    ck_assert(fails(&c, fw_rao_factory_closed_form, &b, ALPHA, "channel_type"));
    fw_transit_case d = c;
    d.ship.beam_m = -1.0;
    ck_assert(fails(&d, fw_rao_factory_closed_form, &g, ALPHA, "beam_m"));
    d = c;
    d.speed_m_s = -1.0;
    ck_assert(fails(&d, fw_rao_factory_closed_form, &g, ALPHA, "speed_kn"));
}
END_TEST

Suite *policy_suite(void);
Suite *policy_suite(void)
{
    Suite *s = suite_create("policy");
    TCase *tc = tcase_create("policy");
    tcase_add_test(tc, policy_cell_by_hand);
    tcase_add_test(tc, policy_monotone_head_seas);
    tcase_add_test(tc, policy_table_5_2_orderings);
    tcase_add_test(tc, policy_two_segments_and_headings);
    tcase_add_test(tc, policy_no_clearance_and_draft_flags);
    tcase_add_test(tc, policy_guidelines_beside);
    tcase_add_test(tc, policy_shared_factory);
    tcase_add_test(tc, policy_tolerance);
    tcase_add_test(tc, policy_source_out_of_range);
    tcase_add_test(tc, policy_errors);
    tcase_set_timeout(tc, 60);
    suite_add_tcase(s, tc);
    return s;
}
