/* Transfer-function tables: VERES .re1 and PDStrip import, fairway CSV
 * round trip, interpolation, range errors, malformed files.
 * Fixtures are read from $FW_FIXTURES (default "fixtures") + "/rao/...";
 * a test whose fixture is missing says so and passes. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fixture.h"
#include "fairway/rao.h"
#include "fairway/rao_table.h"

#define KN FW_KNOT_M_S
#define DEG (FW_PI / 180.0)

Suite *rao_table_suite(void);

/* ------------------------------------------------------------------ */
/* helpers                                                             */

static char *read_fixture(const char *rel, size_t *len) { return fw_test_read_fixture(rel, len, 0); }

typedef int (*parse_fn)(const char *, size_t, fw_rao_table **, fw_error *);

static fw_rao_table *load(const char *rel, parse_fn parse)
{
    size_t len = 0;
    char *text = read_fixture(rel, &len);
    if (!text) return NULL;
    fw_rao_table *t = NULL;
    fw_error err = {0};
    int rc = parse(text, len, &t, &err);
    free(text);
    ck_assert_msg(rc == FW_OK, "%s: %s", rel, err.message);
    ck_assert_ptr_nonnull(t);
    return t;
}

static double cabs_(fw_complex c) { return hypot(c.re, c.im); }
static double carg_deg(fw_complex c) { return atan2(c.im, c.re) / DEG; }

static void assert_complex_eq(fw_complex a, fw_complex b, double tol, const char *what)
{
    ck_assert_msg(fabs(a.re - b.re) <= tol && fabs(a.im - b.im) <= tol, "%s: (%.17g, %.17g) vs (%.17g, %.17g)", what,
                  a.re, a.im, b.re, b.im);
}

static fw_rao_query query(double kn, double deg, double depth)
{
    fw_rao_query q = {kn * KN, deg * DEG, depth};
    return q;
}

/* Evaluate one frequency. */
static int eval1(const fw_rao_source *s, fw_rao_query q, double omega, fw_complex *h, fw_complex *p,
                 fw_error *err)
{
    size_t out = 99;
    int rc = s->eval(s->ctx, &q, &omega, 1, h, p, &out, err);
    if (rc == FW_OK) ck_assert_uint_eq(out, 0);
    return rc;
}

/* The 1-D interpolation rule, written out independently for the tests. */
static fw_complex rule(fw_complex a, fw_complex b, double w)
{
    double amp = (1 - w) * cabs_(a) + w * cabs_(b);
    fw_complex c = {(1 - w) * a.re + w * b.re, (1 - w) * a.im + w * b.im};
    double m = cabs_(c);
    return (fw_complex){c.re * amp / m, c.im * amp / m};
}

/* ------------------------------------------------------------------ */
/* VERES                                                               */

/* fw_rao_depth_view: the view at depth d equals the inner source at max(scale d, depth_min) (reference:
 * the inner source evaluated directly at that depth), deep water stays deep, bad arguments are named. */
START_TEST(depth_view_maps_depth)
{
    fw_error err = {0};
    fw_rao_table *t = fw_rao_table_new(1, 1, 2, 2, &err);
    ck_assert_ptr_nonnull(t);
    t->speed_m_s[0] = 0.0;
    t->heading_rad[0] = FW_PI;
    t->omega_rad_s[0] = 0.5;
    t->omega_rad_s[1] = 1.0;
    t->depth_m[0] = 10.0;
    t->depth_m[1] = 20.0;
    for (size_t id = 0; id < 2; id++)
        for (size_t iw = 0; iw < 2; iw++) {
            size_t k = fw_rao_table_index(t, id, 0, 0, iw);
            t->heave[k].re = 1.0 + id + 0.1 * iw; /* different at each node */
            t->pitch[k].im = 0.01 * (1.0 + id);
        }
    fw_rao_source *in = fw_rao_source_from_table(t, &err);
    ck_assert_ptr_nonnull(in);
    fw_rao_source *v = fw_rao_depth_view(in, 0.5, 12.0, &err);
    ck_assert_ptr_nonnull(v);
    double w[2] = {0.5, 1.0};
    fw_complex a[2], b[2], pa[2], pb[2];
    /* 36 m -> 18 m */
    fw_rao_query q = {0.0, FW_PI, 36.0}, r = q;
    r.depth_m = 18.0;
    ck_assert_int_eq(v->eval(v->ctx, &q, w, 2, a, pa, NULL, &err), FW_OK);
    ck_assert_int_eq(in->eval(in->ctx, &r, w, 2, b, pb, NULL, &err), FW_OK);
    for (int i = 0; i < 2; i++) ck_assert(a[i].re == b[i].re && a[i].im == b[i].im && pa[i].im == pb[i].im);
    /* 16 m -> 8 m, below depth_min: read at 12 m */
    q.depth_m = 16.0;
    r.depth_m = 12.0;
    ck_assert_int_eq(v->eval(v->ctx, &q, w, 2, a, NULL, NULL, &err), FW_OK);
    ck_assert_int_eq(in->eval(in->ctx, &r, w, 2, b, NULL, NULL, &err), FW_OK);
    for (int i = 0; i < 2; i++) ck_assert(a[i].re == b[i].re && a[i].im == b[i].im);
    /* deep water stays deep: outside this table's depth range, so refused by the inner source */
    q.depth_m = INFINITY;
    ck_assert_int_eq(v->eval(v->ctx, &q, w, 2, a, NULL, NULL, &err), FW_EDOMAIN);
    ck_assert_str_eq(err.field, "depth_m");
    ck_assert_ptr_null(fw_rao_depth_view(in, 0.0, 0.0, &err));
    ck_assert_str_eq(err.field, "scale");
    ck_assert_ptr_null(fw_rao_depth_view(in, 1.0, -1.0, &err));
    ck_assert_str_eq(err.field, "depth_min_m");
    fw_rao_source_free(v);
    fw_rao_source_free(in);
    fw_rao_table_free(t);
}
END_TEST

START_TEST(veres_import)
{
    fw_rao_table *t = load("rao/s175_veres.re1", fw_rao_table_parse_re1);
    if (!t) return;
    ck_assert_uint_eq(t->n_speed, 5);
    ck_assert_uint_eq(t->n_heading, 19);
    ck_assert_uint_eq(t->n_omega, 36);
    ck_assert_uint_eq(t->n_depth, 0);
    ck_assert_str_eq(t->source, "veres");
    ck_assert_str_eq(t->ship, "S175");
    ck_assert_double_eq_tol(t->lpp_m, 175.0, 1e-9);
    ck_assert_double_eq_tol(t->beam_m, 25.4, 1e-5);
    ck_assert_double_eq_tol(t->draft_m, 9.5, 1e-9);
    ck_assert_double_eq_tol(t->g, 9.81, 1e-6);
    /* speeds snapped to whole knots: 20 kn is exactly 20 kn */
    for (size_t i = 0; i < 5; i++) ck_assert_double_eq(t->speed_m_s[i], 5.0 * (double)i * KN);
    ck_assert_double_eq(t->heading_rad[0], 0.0);
    ck_assert_double_eq(t->heading_rad[18], FW_PI);
    ck_assert_double_eq_tol(t->heading_rad[9], FW_PI / 2, 1e-15);
    ck_assert_double_eq_tol(t->omega_rad_s[0], 2 * FW_PI / 60, 1e-7);
    ck_assert_double_eq_tol(t->omega_rad_s[35], 2 * FW_PI / 2, 1e-6);
    /* LCG 84.95 m from AP (input.hyd) = 2.548 m aft of midships */
    ck_assert_double_eq_tol(t->x_ref_m, -(87.5 - 84.95), 5e-3);
    ck_assert_double_eq_tol(t->x_ref_m, -2.54748, 1e-6);
    ck_assert_int_eq(fw_rao_table_validate(t, NULL), FW_OK);
    /* fairway pitch is minus VERES pitch, heading 180 - VERES heading: the
     * first data line after "0.00" / "0.1047198" of speed 0 holds VERES
     * heading 0 = fairway head seas, dof 5 = 0.46859923E-05 0.11446720E-02 */
    fw_complex p = t->pitch[fw_rao_table_index(t, 0, 0, 18, 0)];
    ck_assert_double_eq_tol(p.re, -0.46859923e-05, 1e-15);
    ck_assert_double_eq_tol(p.im, -0.11446720e-02, 1e-12);
    fw_complex h = t->heave[fw_rao_table_index(t, 0, 0, 18, 0)];
    ck_assert_double_eq_tol(h.re, 0.99920726, 1e-12);
    fw_rao_table_free(t);
}
END_TEST

START_TEST(veres_long_waves)
{
    fw_rao_table *t = load("rao/s175_veres.re1", fw_rao_table_parse_re1);
    if (!t) return;
    fw_error err = {0};
    fw_rao_source *s = fw_rao_source_from_table(t, &err);
    ck_assert_msg(s != NULL, "%s", err.message);
    ck_assert_str_eq(s->name, "veres");
    double w = t->omega_rad_s[0], k = w * w / t->g;
    fw_complex h, p;
    /* head seas: the ship follows the surface eta = cos(wt + kx): heave -> 1,
     * pitch (bow down) -> -i k */
    ck_assert_int_eq(eval1(s, query(0, 180, INFINITY), w, &h, &p, &err), FW_OK);
    ck_assert_double_eq_tol(cabs_(h), 1.0, 0.002);
    ck_assert_double_eq_tol(carg_deg(h), 0.0, 0.5);
    ck_assert_double_eq_tol(cabs_(p) / k, 1.0, 0.03);
    ck_assert_double_eq_tol(carg_deg(p), -90.0, 1.0);
    /* following seas eta = cos(wt - kx): pitch -> +i k */
    ck_assert_int_eq(eval1(s, query(0, 0, INFINITY), w, &h, &p, &err), FW_OK);
    ck_assert_double_eq_tol(cabs_(h), 1.0, 0.002);
    ck_assert_double_eq_tol(cabs_(p) / k, 1.0, 0.03);
    ck_assert_double_eq_tol(carg_deg(p), 90.0, 1.0);
    /* the trend towards long waves: |pitch|/k - 1 and |heave| - 1 small over
     * the three longest periods (60, 30, 25 s) in head seas */
    for (size_t i = 0; i < 3; i++) {
        double wi = t->omega_rad_s[i], ki = wi * wi / t->g;
        ck_assert_int_eq(eval1(s, query(0, 180, INFINITY), wi, &h, &p, &err), FW_OK);
        ck_assert_double_eq_tol(cabs_(h), 1.0, 0.03);
        ck_assert_double_eq_tol(cabs_(p) / ki, 1.0, 0.03);
        ck_assert(p.im < 0);
    }
    /* beam seas: no wave slope along the ship, pitch -> 0 (all speeds) */
    for (int kn = 0; kn <= 20; kn += 5) {
        ck_assert_int_eq(eval1(s, query(kn, 90, INFINITY), w, &h, &p, &err), FW_OK);
        ck_assert_msg(cabs_(p) < 0.01 * k, "beam-sea pitch %g at %d kn", cabs_(p), kn);
        ck_assert_double_eq_tol(cabs_(h), 1.0, 0.002);
    }
    fw_rao_source_free(s);
    fw_rao_table_free(t);
}
END_TEST

/* The heading convention from the encounter resonance: at 20 kn the heave
 * resonance (omega_e near the natural frequency ~0.8 rad/s) is met at a
 * lower wave frequency in head seas (omega_e = omega + k U) than in
 * following seas (omega_e = omega - k U, which never reaches 0.8 before the
 * waves are too short to excite heave). */
START_TEST(veres_heading_convention)
{
    fw_rao_table *t = load("rao/s175_veres.re1", fw_rao_table_parse_re1);
    if (!t) return;
    double best_head = 0, w_head = 0, best_follow = 0;
    for (size_t iw = 0; iw < t->n_omega; iw++) {
        double ah = cabs_(t->heave[fw_rao_table_index(t, 0, 4, 18, iw)]);
        double af = cabs_(t->heave[fw_rao_table_index(t, 0, 4, 0, iw)]);
        if (ah > best_head) best_head = ah, w_head = t->omega_rad_s[iw];
        if (af > best_follow) best_follow = af;
    }
    double U = 20 * KN, we = w_head + w_head * w_head / t->g * U;
    ck_assert_msg(best_head > 1.3, "head-sea heave peak %g", best_head);
    ck_assert_msg(w_head > 0.45 && w_head < 0.65, "head-sea heave peak at %g rad/s", w_head);
    ck_assert_msg(we > 0.75 && we < 0.95, "encounter frequency of the peak %g rad/s", we);
    ck_assert_msg(best_follow < 1.02, "following-sea heave max %g", best_follow);
    fw_rao_table_free(t);
}
END_TEST

START_TEST(veres_mini_sorted)
{
    /* 2 speeds x 3 headings x 3 frequencies listed in decreasing order */
    fw_rao_table *m = load("rao/s175_veres_mini.re1", fw_rao_table_parse_re1);
    if (!m) return;
    fw_rao_table *t = load("rao/s175_veres.re1", fw_rao_table_parse_re1);
    ck_assert_uint_eq(m->n_speed, 2);
    ck_assert_uint_eq(m->n_heading, 3);
    ck_assert_uint_eq(m->n_omega, 3);
    size_t fw_idx[3] = {0, 2, 5}; /* the frequencies of the full table it holds */
    size_t hd_idx[3] = {0, 9, 18};
    for (size_t is = 0; is < 2; is++)
        for (size_t ih = 0; ih < 3; ih++)
            for (size_t iw = 0; iw < 3; iw++) {
                ck_assert_double_eq(m->omega_rad_s[iw], t->omega_rad_s[fw_idx[iw]]);
                size_t a = fw_rao_table_index(m, 0, is, ih, iw), b = fw_rao_table_index(t, 0, is, hd_idx[ih], fw_idx[iw]);
                assert_complex_eq(m->heave[a], t->heave[b], 0, "heave");
                assert_complex_eq(m->pitch[a], t->pitch[b], 0, "pitch");
            }
    fw_rao_table_free(m);
    fw_rao_table_free(t);
}
END_TEST

/* ------------------------------------------------------------------ */
/* interpolation                                                       */

START_TEST(interp_exact_at_nodes)
{
    fw_rao_table *t = load("rao/s175_veres.re1", fw_rao_table_parse_re1);
    if (!t) return;
    fw_error err = {0};
    fw_rao_source *s = fw_rao_source_from_table(t, &err);
    ck_assert_ptr_nonnull(s);
    fw_complex h[36], p[36];
    for (size_t is = 0; is < t->n_speed; is++)
        for (size_t ih = 0; ih < t->n_heading; ih++) {
            fw_rao_query q = {t->speed_m_s[is], t->heading_rad[ih], 20.0};
            size_t out = 99;
            ck_assert_int_eq(s->eval(s->ctx, &q, t->omega_rad_s, t->n_omega, h, p, &out, &err), FW_OK);
            ck_assert_uint_eq(out, 0);
            for (size_t iw = 0; iw < t->n_omega; iw++) {
                size_t k = fw_rao_table_index(t, 0, is, ih, iw);
                assert_complex_eq(h[iw], t->heave[k], 0, "heave at node");
                assert_complex_eq(p[iw], t->pitch[k], 0, "pitch at node");
            }
        }
    fw_rao_source_free(s);
    fw_rao_table_free(t);
}
END_TEST

/* A small table with hand-set values: 2 speeds x 2 headings x 2 frequencies. */
static fw_rao_table *toy_table(void)
{
    fw_error err = {0};
    fw_rao_table *t = fw_rao_table_new(2, 2, 2, 0, &err);
    ck_assert_ptr_nonnull(t);
    t->speed_m_s[0] = 0;
    t->speed_m_s[1] = 10 * KN;
    t->heading_rad[0] = 120 * DEG;
    t->heading_rad[1] = FW_PI;
    t->omega_rad_s[0] = 0.4;
    t->omega_rad_s[1] = 0.6;
    t->x_ref_m = -2.5;
    /* heave: real positive amplitudes a(s, h, w) = 1 + s + 2h + 4w (phase 0);
     * pitch: unit amplitude turning 60 deg between the frequencies */
    for (size_t is = 0; is < 2; is++)
        for (size_t ih = 0; ih < 2; ih++)
            for (size_t iw = 0; iw < 2; iw++) {
                size_t k = fw_rao_table_index(t, 0, is, ih, iw);
                t->heave[k] = (fw_complex){1.0 + (double)is + 2.0 * (double)ih + 4.0 * (double)iw, 0.0};
                double ph = iw ? -60 * DEG : 0.0;
                t->pitch[k] = (fw_complex){cos(ph), sin(ph)};
            }
    return t;
}

START_TEST(interp_between_nodes)
{
    fw_rao_table *t = toy_table();
    fw_error err = {0};
    fw_rao_source *s = fw_rao_source_from_table(t, &err);
    ck_assert_ptr_nonnull(s);
    fw_complex h, p;
    /* in phase: plain multilinear on the amplitudes.
     * speed 2.5 kn (ws = 0.25), heading 165 deg (wh = 0.75), omega 0.55 (ww = 0.75):
     * 1 + 0.25 + 2*0.75 + 4*0.75 = 5.75 */
    ck_assert_int_eq(eval1(s, query(2.5, 165, INFINITY), 0.55, &h, &p, &err), FW_OK);
    assert_complex_eq(h, (fw_complex){5.75, 0.0}, 1e-14, "trilinear heave");
    /* a phase turning 60 deg between nodes: amplitude kept (1, where Re/Im
     * interpolation would give cos 30 = 0.866), phase half-way (-30 deg) */
    ck_assert_int_eq(eval1(s, query(0, 180, INFINITY), 0.5, &h, &p, &err), FW_OK);
    assert_complex_eq(p, (fw_complex){cos(-30 * DEG), sin(-30 * DEG)}, 1e-15, "pitch mid-way");
    /* a quarter of the way: direction of 0.75 + 0.25 e^{-i 60}, amplitude 1 */
    ck_assert_int_eq(eval1(s, query(0, 180, INFINITY), 0.45, &h, &p, &err), FW_OK);
    fw_complex c = {0.75 + 0.25 * cos(-60 * DEG), 0.25 * sin(-60 * DEG)};
    double m = cabs_(c);
    assert_complex_eq(p, (fw_complex){c.re / m, c.im / m}, 1e-14, "pitch a quarter");
    fw_rao_source_free(s);

    /* unequal amplitudes: 2 (phase 0) to 1 (phase 90), w = 0.25:
     * amplitude 0.75*2 + 0.25*1 = 1.75 in the direction of (1.5, 0.25) */
    t->pitch[fw_rao_table_index(t, 0, 0, 1, 0)] = (fw_complex){2.0, 0.0};
    t->pitch[fw_rao_table_index(t, 0, 0, 1, 1)] = (fw_complex){0.0, 1.0};
    /* opposite nodes: 1 and -1 at heading 120, speed 0 */
    t->heave[fw_rao_table_index(t, 0, 0, 0, 0)] = (fw_complex){1.0, 0.0};
    t->heave[fw_rao_table_index(t, 0, 0, 0, 1)] = (fw_complex){-1.0, 0.0};
    s = fw_rao_source_from_table(t, &err);
    ck_assert_ptr_nonnull(s);
    ck_assert_int_eq(eval1(s, query(0, 180, INFINITY), 0.45, &h, &p, &err), FW_OK);
    double r = 1.75 / hypot(1.5, 0.25);
    assert_complex_eq(p, (fw_complex){1.5 * r, 0.25 * r}, 1e-14, "unequal amplitudes");
    ck_assert_int_eq(eval1(s, query(0, 120, INFINITY), 0.5, &h, &p, &err), FW_OK);
    ck_assert_double_eq_tol(cabs_(h), 1.0, 1e-14); /* amplitude linear, phase turned the short way */
    ck_assert_double_eq_tol(fabs(carg_deg(h)), 90.0, 1e-9);
    /* heading symmetry: 195 deg (waves from the other side) is 165 deg */
    fw_complex h2, p2;
    ck_assert_int_eq(eval1(s, query(2.5, 165, INFINITY), 0.55, &h, &p, &err), FW_OK);
    ck_assert_int_eq(eval1(s, query(2.5, 195, INFINITY), 0.55, &h2, &p2, &err), FW_OK);
    assert_complex_eq(h, h2, 1e-15, "symmetric heading heave");
    assert_complex_eq(p, p2, 1e-15, "symmetric heading pitch");
    ck_assert_int_eq(eval1(s, query(2.5, -165, INFINITY), 0.55, &h2, &p2, &err), FW_OK);
    assert_complex_eq(h, h2, 1e-15, "negative heading");
    /* vertical motion at the reference point is the heave, 10 m forward of it
     * heave - 10 pitch */
    double om = 0.55;
    fw_complex z;
    fw_rao_query q = query(2.5, 165, INFINITY);
    ck_assert_int_eq(fw_rao_vertical(s, &q, -2.5 + 10.0, &om, 1, &z, NULL, &err), FW_OK);
    assert_complex_eq(z, (fw_complex){h.re - 10 * p.re, h.im - 10 * p.im}, 1e-13, "vertical");
    fw_rao_source_free(s);
    fw_rao_table_free(t);
}
END_TEST

START_TEST(interp_veres_between_nodes)
{
    /* a real table between nodes, against the rule written out: speed 7.5 kn
     * (half-way 5..10), heading 175 deg (half-way 170..180), omega half-way
     * between nodes 20 and 21 */
    fw_rao_table *t = load("rao/s175_veres.re1", fw_rao_table_parse_re1);
    if (!t) return;
    fw_error err = {0};
    fw_rao_source *s = fw_rao_source_from_table(t, &err);
    double w0 = t->omega_rad_s[20], w1 = t->omega_rad_s[21], w = 0.5 * (w0 + w1);
    fw_complex node[2];
    for (int j = 0; j < 2; j++) {
        fw_complex by_s[2];
        for (int a = 0; a < 2; a++)
            by_s[a] = rule(t->heave[fw_rao_table_index(t, 0, 1 + (size_t)a, 17, 20 + (size_t)j)],
                           t->heave[fw_rao_table_index(t, 0, 1 + (size_t)a, 18, 20 + (size_t)j)], 0.5);
        node[j] = rule(by_s[0], by_s[1], 0.5);
    }
    double ww = (w - w0) / (w1 - w0);
    fw_complex expect = rule(node[0], node[1], ww), h;
    ck_assert_int_eq(eval1(s, query(7.5, 175, INFINITY), w, &h, NULL, &err), FW_OK);
    assert_complex_eq(h, expect, 1e-12, "veres heave between nodes");
    fw_rao_source_free(s);
    fw_rao_table_free(t);
}
END_TEST

START_TEST(range_errors)
{
    fw_rao_table *t = load("rao/s175_veres.re1", fw_rao_table_parse_re1);
    if (!t) return;
    fw_error err = {0};
    fw_rao_source *s = fw_rao_source_from_table(t, &err);
    fw_complex h, p;
    ck_assert_int_eq(eval1(s, query(25, 180, INFINITY), 0.5, &h, &p, &err), FW_EDOMAIN);
    ck_assert_str_eq(err.field, "speed_kn");
    ck_assert_ptr_nonnull(strstr(err.message, "25 kn"));
    ck_assert_int_eq(eval1(s, query(-1, 180, INFINITY), 0.5, &h, &p, &err), FW_EDOMAIN);
    ck_assert_str_eq(err.field, "speed_kn");
    /* within the 1e-9 tolerance at the ends */
    ck_assert_int_eq(eval1(s, query(20 * (1 + 5e-10), 180, INFINITY), 0.5, &h, &p, &err), FW_OK);
    ck_assert_int_eq(eval1(s, query(20 * (1 + 1e-7), 180, INFINITY), 0.5, &h, &p, &err), FW_EDOMAIN);
    ck_assert_int_eq(eval1(s, query(NAN, 180, INFINITY), 0.5, &h, &p, &err), FW_EINVAL);
    ck_assert_int_eq(eval1(s, query(10, NAN, INFINITY), 0.5, &h, &p, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "heading_deg");
    ck_assert_int_eq(eval1(s, query(10, 180, 0.0), 0.5, &h, &p, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "depth_m");
    /* no depth axis: any positive depth is accepted */
    ck_assert_int_eq(eval1(s, query(10, 180, 12.0), 0.5, &h, &p, &err), FW_OK);
    /* frequencies outside the table: zero, counted */
    double om[6] = {0.05, t->omega_rad_s[0], 1.0, t->omega_rad_s[35], 3.2, 4.0};
    fw_complex hh[6], pp[6];
    fw_rao_query q = query(10, 180, INFINITY);
    size_t out = 0;
    ck_assert_int_eq(s->eval(s->ctx, &q, om, 6, hh, pp, &out, &err), FW_OK);
    ck_assert_uint_eq(out, 3);
    ck_assert(hh[0].re == 0 && hh[0].im == 0 && pp[4].re == 0 && pp[5].im == 0);
    ck_assert(cabs_(hh[1]) > 0.9 && cabs_(hh[2]) > 0);
    /* outputs may be NULL, n_outside too */
    ck_assert_int_eq(s->eval(s->ctx, &q, om, 6, NULL, pp, NULL, &err), FW_OK);
    om[2] = -1.0;
    ck_assert_int_eq(s->eval(s->ctx, &q, om, 6, hh, pp, &out, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "omega_rad_s");
    fw_rao_source_free(s);
    fw_rao_table_free(t);

    /* heading outside a table that covers 120..180 only */
    t = load("rao/s175_pdstrip_deep.csv", fw_rao_table_parse_pdstrip);
    s = fw_rao_source_from_table(t, &err);
    ck_assert_ptr_nonnull(s);
    ck_assert_int_eq(eval1(s, query(10, 90, INFINITY), 0.5, &h, &p, &err), FW_EDOMAIN);
    ck_assert_str_eq(err.field, "heading_deg");
    ck_assert_int_eq(eval1(s, query(10, 240, INFINITY), 0.5, &h, &p, &err), FW_OK); /* = 120 */
    ck_assert_int_eq(eval1(s, query(10, 250, INFINITY), 0.5, &h, &p, &err), FW_EDOMAIN);
    /* a deep-water-only table refuses a finite depth */
    ck_assert_int_eq(eval1(s, query(10, 180, 30.0), 0.5, &h, &p, &err), FW_EDOMAIN);
    ck_assert_str_eq(err.field, "depth_m");
    ck_assert_int_eq(eval1(s, query(10, 180, 1e15), 0.5, &h, &p, &err), FW_OK);
    fw_rao_source_free(s);
    fw_rao_table_free(t);
}
END_TEST

START_TEST(validation)
{
    fw_rao_table *t = toy_table();
    fw_error err = {0};
    t->omega_rad_s[1] = 0.3;
    ck_assert_int_eq(fw_rao_table_validate(t, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "omega_rad_s");
    ck_assert_ptr_nonnull(strstr(err.message, "not increasing at index 1"));
    ck_assert_ptr_null(fw_rao_source_from_table(t, &err));
    t->omega_rad_s[1] = 0.6;
    t->heading_rad[0] = -0.1;
    ck_assert_int_eq(fw_rao_table_validate(t, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "heading_deg");
    t->heading_rad[0] = 2.0;
    t->pitch[3].im = NAN;
    ck_assert_int_eq(fw_rao_table_validate(t, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "pitch");
    fw_rao_table_free(t);
    ck_assert_ptr_null(fw_rao_table_new(0, 1, 1, 0, &err));
    ck_assert_int_eq(err.code, FW_EINVAL);
    fw_rao_table_free(NULL);
    fw_rao_source_free(NULL);
}
END_TEST

/* ------------------------------------------------------------------ */
/* CSV round trip                                                      */

static void assert_tables_equal(const fw_rao_table *a, const fw_rao_table *b)
{
    ck_assert_uint_eq(a->n_speed, b->n_speed);
    ck_assert_uint_eq(a->n_heading, b->n_heading);
    ck_assert_uint_eq(a->n_omega, b->n_omega);
    ck_assert_uint_eq(a->n_depth, b->n_depth);
    for (size_t i = 0; i < a->n_speed; i++) ck_assert_double_eq_tol(a->speed_m_s[i], b->speed_m_s[i], 1e-14);
    for (size_t i = 0; i < a->n_heading; i++) ck_assert_double_eq_tol(a->heading_rad[i], b->heading_rad[i], 4e-15);
    for (size_t i = 0; i < a->n_omega; i++) ck_assert_double_eq(a->omega_rad_s[i], b->omega_rad_s[i]);
    for (size_t i = 0; i < a->n_depth; i++) ck_assert_double_eq(a->depth_m[i], b->depth_m[i]);
    ck_assert_double_eq(a->x_ref_m, b->x_ref_m);
    ck_assert_str_eq(a->source, b->source);
    ck_assert_str_eq(a->ship, b->ship);
    size_t nodes = (a->n_depth ? a->n_depth : 1) * a->n_speed * a->n_heading * a->n_omega;
    for (size_t i = 0; i < nodes; i++) {
        double sh = 1e-15 * (1 + cabs_(a->heave[i])), sp = 1e-15 * (1e-2 + cabs_(a->pitch[i]));
        assert_complex_eq(a->heave[i], b->heave[i], 4 * sh, "round-trip heave");
        assert_complex_eq(a->pitch[i], b->pitch[i], 4 * sp, "round-trip pitch");
    }
}

START_TEST(csv_round_trip)
{
    fw_rao_table *t = load("rao/s175_veres.re1", fw_rao_table_parse_re1);
    if (!t) return;
    fw_error err = {0};
    char *text = NULL;
    size_t len = 0;
    ck_assert_int_eq(fw_rao_table_write_csv(t, &text, &len, &err), FW_OK);
    ck_assert_uint_eq(strlen(text), len);
    ck_assert_ptr_nonnull(strstr(text, "# x_ref_m = "));
    fw_rao_table *b = NULL;
    ck_assert_msg(fw_rao_table_parse_csv(text, len, &b, &err) == FW_OK, "%s", err.message);
    assert_tables_equal(t, b);
    ck_assert_double_eq(b->lpp_m, t->lpp_m);
    free(text);
    fw_rao_table_free(b);
    fw_rao_table_free(t);

    /* with a depth axis (deep water written as "inf") */
    fw_rao_table *d[2] = {load("rao/s175_pdstrip_deep.csv", fw_rao_table_parse_pdstrip),
                          load("rao/s175_pdstrip_hT2.0.csv", fw_rao_table_parse_pdstrip)};
    fw_rao_table *m = NULL;
    ck_assert_int_eq(fw_rao_table_merge_depths((const fw_rao_table *const *)d, 2, &m, &err), FW_OK);
    ck_assert_int_eq(fw_rao_table_write_csv(m, &text, &len, &err), FW_OK);
    ck_assert_ptr_nonnull(strstr(text, ",inf,"));
    ck_assert_msg(fw_rao_table_parse_csv(text, len, &b, &err) == FW_OK, "%s", err.message);
    assert_tables_equal(m, b);
    free(text);
    fw_rao_table_free(b);
    fw_rao_table_free(m);
    fw_rao_table_free(d[0]);
    fw_rao_table_free(d[1]);
}
END_TEST

START_TEST(csv_any_order)
{
    /* rows shuffled, columns permuted, depth column, comments between rows */
    const char *text = "# x_ref_m = 1.5\n# ship = toy\n"
                       "pitch_phase_deg,omega_rad_s,speed_kn,heading_deg,depth_m,heave_amp_m_per_m,heave_phase_deg,"
                       "pitch_amp_rad_per_m\r\n"
                       "-90,0.6,0,180,deep,0.5,0,0.02\r\n"
                       "# a comment\r\n"
                       "-90,0.4,0,180,inf,0.9,-10,0.01\r\n"
                       "\r\n"
                       "-90,0.4,0,180,20,0.8,-10,0.01\r\n"
                       "-90,0.6,0,180,20,0.4,0,0.02\r\n";
    fw_rao_table *t = NULL;
    fw_error err = {0};
    ck_assert_msg(fw_rao_table_parse_csv(text, strlen(text), &t, &err) == FW_OK, "%s", err.message);
    ck_assert_uint_eq(t->n_depth, 2);
    ck_assert_double_eq(t->depth_m[0], 20.0);
    ck_assert(isinf(t->depth_m[1]));
    ck_assert_double_eq(t->x_ref_m, 1.5);
    ck_assert_str_eq(t->ship, "toy");
    ck_assert_double_eq(t->heading_rad[0], FW_PI);
    fw_complex h = t->heave[fw_rao_table_index(t, 1, 0, 0, 0)];
    ck_assert_double_eq_tol(h.re, 0.9 * cos(-10 * DEG), 1e-15);
    ck_assert_double_eq_tol(h.im, 0.9 * sin(-10 * DEG), 1e-15);
    fw_rao_table_free(t);
    /* no x_ref_m */
    const char *nox = "speed_kn,heading_deg,omega_rad_s,heave_amp_m_per_m,heave_phase_deg,pitch_amp_rad_per_m,"
                      "pitch_phase_deg\n0,180,0.5,1,0,0.01,-90\n";
    ck_assert_int_eq(fw_rao_table_parse_csv(nox, strlen(nox), &t, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "x_ref_m");
    /* unknown column */
    const char *unk = "# x_ref_m = 0\nspeed_kn,heading_deg,omega_rad_s,heave_amp,heave_phase_deg,pitch_amp_rad_per_m,"
                      "pitch_phase_deg\n0,180,0.5,1,0,0.01,-90\n";
    ck_assert_int_eq(fw_rao_table_parse_csv(unk, strlen(unk), &t, &err), FW_EINVAL);
    ck_assert_ptr_nonnull(strstr(err.message, "line 2: unknown column 'heave_amp'"));
    /* a UTF-8 byte order mark is skipped; metadata given twice is an error */
    const char *bom = "\xEF\xBB\xBF# x_ref_m = 0\nspeed_kn,heading_deg,omega_rad_s,heave_amp_m_per_m,heave_phase_deg,"
                      "pitch_amp_rad_per_m,pitch_phase_deg\n0,180,0.5,1,0,0.01,-90\n";
    ck_assert_msg(fw_rao_table_parse_csv(bom, strlen(bom), &t, &err) == FW_OK, "%s", err.message);
    fw_rao_table_free(t);
    const char *twice = "# x_ref_m = 0\n# x_ref_m = 1\nspeed_kn,heading_deg,omega_rad_s,heave_amp_m_per_m,"
                        "heave_phase_deg,pitch_amp_rad_per_m,pitch_phase_deg\n0,180,0.5,1,0,0.01,-90\n";
    ck_assert_int_eq(fw_rao_table_parse_csv(twice, strlen(twice), &t, &err), FW_EINVAL);
    ck_assert_ptr_nonnull(strstr(err.message, "line 2: 'x_ref_m' given twice"));
    /* heading beyond 180 */
    const char *h200 = "# x_ref_m = 0\nspeed_kn,heading_deg,omega_rad_s,heave_amp_m_per_m,heave_phase_deg,"
                       "pitch_amp_rad_per_m,pitch_phase_deg\n0,200,0.5,1,0,0.01,-90\n";
    ck_assert_int_eq(fw_rao_table_parse_csv(h200, strlen(h200), &t, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "heading_deg");
    ck_assert_ptr_nonnull(strstr(err.message, "line 3"));
}
END_TEST

/* ------------------------------------------------------------------ */
/* PDStrip                                                             */

START_TEST(pdstrip_depths)
{
    fw_rao_table *d[3] = {load("rao/s175_pdstrip_hT1.3.csv", fw_rao_table_parse_pdstrip), NULL, NULL};
    if (!d[0]) return;
    d[1] = load("rao/s175_pdstrip_deep.csv", fw_rao_table_parse_pdstrip);
    d[2] = load("rao/s175_pdstrip_hT2.0.csv", fw_rao_table_parse_pdstrip);
    ck_assert_str_eq(d[1]->source, "pdstrip");
    ck_assert_uint_eq(d[1]->n_speed, 3);
    ck_assert_uint_eq(d[1]->n_heading, 3);
    ck_assert_uint_eq(d[1]->n_omega, 29);
    ck_assert_uint_eq(d[1]->n_depth, 1);
    ck_assert(isinf(d[1]->depth_m[0]));
    ck_assert_double_eq_tol(d[2]->depth_m[0], 19.0, 1e-12);
    ck_assert_double_eq_tol(d[1]->x_ref_m, 84.9525 - 87.5, 1e-12);
    ck_assert_double_eq(d[1]->lpp_m, 175.0);
    ck_assert_double_eq(d[1]->draft_m, 9.5);
    /* long head waves in deep water: heave -> 1, pitch -> -i k */
    fw_complex p = d[1]->pitch[fw_rao_table_index(d[1], 0, 0, 2, 0)];
    ck_assert_double_eq_tol(cabs_(p) / (0.04 / 9.81), 1.0, 0.01);
    ck_assert_double_eq_tol(carg_deg(p), -90.0, 1.0);

    fw_rao_table *m = NULL;
    fw_error err = {0};
    ck_assert_int_eq(fw_rao_table_merge_depths((const fw_rao_table *const *)d, 3, &m, &err), FW_OK);
    ck_assert_uint_eq(m->n_depth, 3);
    ck_assert_double_eq_tol(m->depth_m[0], 12.35, 1e-12);
    ck_assert_double_eq_tol(m->depth_m[1], 19.0, 1e-12);
    ck_assert(isinf(m->depth_m[2]));
    fw_rao_source *s = fw_rao_source_from_table(m, &err);
    fw_rao_source *s19 = fw_rao_source_from_table(d[2], &err);
    ck_assert_ptr_nonnull(s);
    ck_assert_ptr_nonnull(s19);
    /* at a depth node: that file */
    fw_rao_query q = query(10, 150, 19.0), q19 = q;
    fw_complex h[29], pp[29], h19[29], p19[29];
    size_t out = 9;
    ck_assert_int_eq(s->eval(s->ctx, &q, m->omega_rad_s, 29, h, pp, &out, &err), FW_OK);
    ck_assert_int_eq(s19->eval(s19->ctx, &q19, m->omega_rad_s, 29, h19, p19, &out, &err), FW_OK);
    for (int i = 0; i < 29; i++) {
        assert_complex_eq(h[i], h19[i], 0, "heave at 19 m");
        assert_complex_eq(pp[i], p19[i], 0, "pitch at 19 m");
    }
    /* between depths, linear in T/h: h = 15 m between 19 and 12.35 m */
    double wd = (1 / 15.0 - 1 / 19.0) / (1 / 12.35 - 1 / 19.0);
    q = query(10, 150, 15.0);
    ck_assert_int_eq(s->eval(s->ctx, &q, m->omega_rad_s, 29, h, pp, &out, &err), FW_OK);
    for (size_t i = 0; i < 29; i++) {
        fw_complex a = m->heave[fw_rao_table_index(m, 1, 1, 1, i)], b = m->heave[fw_rao_table_index(m, 0, 1, 1, i)];
        assert_complex_eq(h[i], rule(a, b, wd), 1e-14, "heave at 15 m");
    }
    /* deeper than 19 m: between 19 m and deep water (T/h = 0) */
    q = query(0, 180, 38.0);
    double om = 0.5;
    fw_complex hq;
    ck_assert_int_eq(eval1(s, q, om, &hq, NULL, &err), FW_OK);
    size_t iw = 6; /* omega 0.5 */
    ck_assert_double_eq_tol(m->omega_rad_s[iw], 0.5, 1e-12);
    fw_complex deep = m->heave[fw_rao_table_index(m, 2, 0, 2, iw)], h19n = m->heave[fw_rao_table_index(m, 1, 0, 2, iw)];
    assert_complex_eq(hq, rule(h19n, deep, 0.5), 1e-14, "heave at 38 m");
    /* shallower than the table */
    ck_assert_int_eq(eval1(s, query(10, 180, 12.0), 0.5, &hq, NULL, &err), FW_EDOMAIN);
    ck_assert_str_eq(err.field, "depth_m");
    /* the same depth twice cannot be merged; a table without depth axis neither */
    fw_rao_table *twice[2] = {d[1], d[1]}, *bad = NULL;
    ck_assert_int_eq(fw_rao_table_merge_depths((const fw_rao_table *const *)twice, 2, &bad, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "depth_m");
    fw_rao_source_free(s);
    fw_rao_source_free(s19);
    fw_rao_table_free(m);
    for (int i = 0; i < 3; i++) fw_rao_table_free(d[i]);
}
END_TEST

/* VERES and PDStrip, deep water, 0 kn, head seas: README says 1-2 %. */
START_TEST(veres_vs_pdstrip)
{
    fw_rao_table *v = load("rao/s175_veres.re1", fw_rao_table_parse_re1);
    if (!v) return;
    fw_rao_table *p = load("rao/s175_pdstrip_deep.csv", fw_rao_table_parse_pdstrip);
    fw_error err = {0};
    fw_rao_source *sv = fw_rao_source_from_table(v, &err), *sp = fw_rao_source_from_table(p, &err);
    ck_assert_ptr_nonnull(sv);
    ck_assert_ptr_nonnull(sp);
    ck_assert_double_eq_tol(sv->x_ref_m, sp->x_ref_m, 1e-4);
    const double om[] = {0.3, 0.4, 0.5, 0.55, 0.6};
    for (size_t i = 0; i < sizeof om / sizeof om[0]; i++) {
        fw_complex hv, pv, hp, pp;
        ck_assert_int_eq(eval1(sv, query(0, 180, INFINITY), om[i], &hv, &pv, &err), FW_OK);
        ck_assert_int_eq(eval1(sp, query(0, 180, INFINITY), om[i], &hp, &pp, &err), FW_OK);
        ck_assert_msg(fabs(cabs_(hv) / cabs_(hp) - 1) < 0.02, "heave at %g: %g vs %g", om[i], cabs_(hv), cabs_(hp));
        ck_assert_msg(fabs(carg_deg(hv) - carg_deg(hp)) < 2.0, "heave phase at %g", om[i]);
        ck_assert_msg(fabs(cabs_(pv) / cabs_(pp) - 1) < 0.04, "pitch at %g: %g vs %g", om[i], cabs_(pv), cabs_(pp));
        ck_assert_msg(fabs(carg_deg(pv) - carg_deg(pp)) < 2.0, "pitch phase at %g", om[i]);
    }
    fw_rao_source_free(sv);
    fw_rao_source_free(sp);
    fw_rao_table_free(v);
    fw_rao_table_free(p);
}
END_TEST

/* ------------------------------------------------------------------ */
/* malformed input                                                     */

static void expect_bad(const char *rel, parse_fn parse, const char *needle)
{
    size_t len = 0;
    char *text = read_fixture(rel, &len);
    if (!text) return;
    fw_rao_table *t = NULL;
    fw_error err = {0};
    ck_assert_int_eq(parse(text, len, &t, &err), FW_EINVAL);
    ck_assert_ptr_null(t);
    ck_assert_msg(strstr(err.message, needle) != NULL, "%s: '%s' lacks '%s'", rel, err.message, needle);
    free(text);
}

START_TEST(malformed_fixtures)
{
    expect_bad("rao/bad/re1_truncated.re1", fw_rao_table_parse_re1, "line 135: unexpected end of file");
    expect_bad("rao/bad/re1_nonnumeric.re1", fw_rao_table_parse_re1, "line 23: expected dof Re Im");
    expect_bad("rao/bad/re1_nonmonotonic.re1", fw_rao_table_parse_re1, "line 27: frequencies not monotonic");
    expect_bad("rao/bad/csv_nonnumeric.csv", fw_rao_table_parse_csv, "line 8: heave_amp_m_per_m: '0.5x'");
    expect_bad("rao/bad/csv_duplicate.csv", fw_rao_table_parse_csv, "line 13: repeats the node of line 6");
    expect_bad("rao/bad/csv_incomplete.csv", fw_rao_table_parse_csv,
               "no row for speed 10 kn, heading 150 deg, omega 0.5 rad/s");
    /* a PDStrip file is not a fairway table (other column names) */
    expect_bad("rao/s175_pdstrip_deep.csv", fw_rao_table_parse_csv, "unknown column");
}
END_TEST

START_TEST(truncated_anywhere)
{
    /* cut the mini file after every line, and the full file at a few places:
     * always FW_EINVAL naming a line, never a crash or a table */
    size_t len = 0;
    char *text = read_fixture("rao/s175_veres_mini.re1", &len);
    if (!text) return;
    /* a cut inside the last line may leave numbers that still parse: stop before it */
    size_t last = len;
    while (last > 0 && (text[last - 1] == '\n' || text[last - 1] == '\r')) last--;
    while (last > 0 && text[last - 1] != '\n') last--;
    size_t cuts = 0;
    for (size_t i = 0; i < last; i++) {
        if (text[i] != '\n' && i % 7) continue;
        fw_rao_table *t = NULL;
        fw_error err = {0};
        int rc = fw_rao_table_parse_re1(text, i, &t, &err);
        ck_assert_msg(rc == FW_EINVAL, "cut at %zu: rc %d", i, rc);
        ck_assert_ptr_null(t);
        ck_assert_msg(strstr(err.message, "line ") != NULL, "cut at %zu: %s", i, err.message);
        cuts++;
    }
    ck_assert_uint_gt(cuts, 100);
    free(text);
    text = read_fixture("rao/s175_veres.re1", &len);
    for (int k = 1; k < 8; k++) {
        fw_rao_table *t = NULL;
        fw_error err = {0};
        ck_assert_int_eq(fw_rao_table_parse_re1(text, len * (size_t)k / 8, &t, &err), FW_EINVAL);
        ck_assert_ptr_nonnull(strstr(err.message, "line "));
    }
    fw_rao_table *t = NULL;
    fw_error err = {0};
    ck_assert_int_eq(fw_rao_table_parse_re1("", 0, &t, &err), FW_EINVAL);
    ck_assert_int_eq(fw_rao_table_parse_csv("", 0, &t, &err), FW_EINVAL);
    ck_assert_int_eq(fw_rao_table_parse_pdstrip("# nothing\n", 10, &t, &err), FW_EINVAL);
    free(text);
}
END_TEST

Suite *rao_table_suite(void)
{
    Suite *s = suite_create("rao_table");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 30);
    tcase_add_test(tc, veres_import);
    tcase_add_test(tc, veres_long_waves);
    tcase_add_test(tc, veres_heading_convention);
    tcase_add_test(tc, veres_mini_sorted);
    tcase_add_test(tc, interp_exact_at_nodes);
    tcase_add_test(tc, interp_between_nodes);
    tcase_add_test(tc, interp_veres_between_nodes);
    tcase_add_test(tc, range_errors);
    tcase_add_test(tc, validation);
    tcase_add_test(tc, csv_round_trip);
    tcase_add_test(tc, csv_any_order);
    tcase_add_test(tc, pdstrip_depths);
    tcase_add_test(tc, veres_vs_pdstrip);
    tcase_add_test(tc, malformed_fixtures);
    tcase_add_test(tc, truncated_anywhere);
    tcase_add_test(tc, depth_view_maps_depth);
    suite_add_tcase(s, tc);
    return s;
}
