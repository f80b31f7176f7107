/* Chart kinds of a case (docs/charts.md): the wave spectrum, P(touch) against the clearance, the wave and
 * response spectra (thesis Eq. 5.4-5.7), beta/Hs and depth/draft against Tz (Fig. 5.15, 5.16) and the
 * entrance policy over Hs x Tz (Ch. 5.4.1). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "chart/chart_case.h"
#include "case/transit_case.h"

/* Hand the chart c over, or free it: rc an exit status already reported, bad an allocation failure. */
static int finish(chart *c, int rc, int bad, chart **out)
{
    if (rc || bad) {
        chart_free(c);
        if (!rc) { cli_error("out of memory"); rc = EXIT_COMPUTE; }
        return rc;
    }
    *out = c;
    return 0;
}

static int chart_spectrum(const char *in, double kc_max, chart **out)
{
    (void)kc_max;
    fw_spectrum spec;
    case_grid grid;
    double *s;
    fw_moments m;
    int rc = case_load_spectrum(in, &spec, &grid, &s, &m);
    if (rc) return rc;
    size_t n = grid.n, ipk = 0;
    for (size_t i = 0; i < n; i++) if (s[i] > s[ipk]) ipk = i;
    const double *om = grid.omega;
    double *fine = NULL, *sf = NULL;
    if (!grid.given) { /* the default grid reaches 20 wp: plot a fine grid up to a negligible tail */
        size_t last = n - 1;
        while (last > ipk + 1 && !(s[last] > 1e-3 * s[ipk])) last--;
        enum { NF = 600 };
        fine = malloc(NF * sizeof *fine);
        sf = malloc(NF * sizeof *sf);
        if (!fine || !sf) { free(fine); free(sf); free(s); case_grid_free(&grid); cli_error("out of memory"); return EXIT_COMPUTE; }
        for (size_t i = 0; i < NF; i++) fine[i] = grid.omega[0] + (grid.omega[last] - grid.omega[0]) * (double)i / (NF - 1);
        fw_spectrum_eval_n(&spec, fine, sf, NF);
        free(s);
        s = sf;
        om = fine;
        n = NF;
        ipk = 0;
        for (size_t i = 0; i < n; i++) if (s[i] > s[ipk]) ipk = i;
    }
    /* Hs and Tz of the spectrum itself (exact moments), as the case gives them */
    double m0x = fw_spectrum_moment_exact(&spec, 0), m2x = fw_spectrum_moment_exact(&spec, 2);
    (void)m;
    char title[160], note[256];
    snprintf(title, sizeof title, "Wave spectrum (%s)", case_spectrum_name(spec.kind));
    double tp = 2.0 * FW_PI / spec.wp_rad_s;
    snprintf(note, sizeof note, "Hs = %.2f m\nTz = %.2f s\nTp = %.2f s", 4.0 * sqrt(m0x), 2.0 * FW_PI * sqrt(m0x / m2x), tp);
    chart *c = chart_new(title);
    int bad = !c;
    bad = bad || chart_axis(c, CHART_X, "\xCF\x89", "rad/s", CHART_LINEAR);
    bad = bad || chart_axis(c, CHART_Y, "S(\xCF\x89)", "m\xC2\xB2\xC2\xB7s/rad", CHART_LINEAR);
    bad = bad || chart_add_line(c, "S(\xCF\x89)", om, s, n) < 0;
    bad = bad || chart_annotate(c, om[ipk] + 0.25 * (om[n - 1] - om[ipk]), 0.92 * s[ipk], note,
                                CHART_ANCHOR_START);
    free(s);
    free(fine);
    case_grid_free(&grid);
    if (bad) { chart_free(c); cli_error("out of memory"); return EXIT_COMPUTE; }
    *out = c;
    return 0;
}

static int chart_ptouch(const char *in, double kc_max, chart **out)
{
    transit_case tc;
    int rc = transit_case_load(in, &tc);
    if (rc) return rc;
    fw_error err = {0};
    fw_transit *t = fw_transit_new(&tc.tc, tc.src, tc.grid.omega, tc.grid.n, &err);
    if (!t) {
        rc = transit_case_core_error(&tc, &err);
        transit_case_free(&tc);
        return rc;
    }
    fw_segment_result *sr = calloc(tc.nseg, sizeof *sr);
    fw_transit_result r;
    if (!sr) { cli_error("out of memory"); fw_transit_free(t); transit_case_free(&tc); return EXIT_COMPUTE; }
    if (fw_transit_assess(t, &tc.sea, tc.alpha, &r, sr, &err) != FW_OK) {
        rc = transit_case_core_error(&tc, &err);
        free(sr);
        fw_transit_free(t);
        transit_case_free(&tc);
        return rc;
    }
    const fw_segment_result *k = &sr[r.critical_segment];
    double m0 = k->response.m0, m2 = k->response.m2, dt = k->duration_s, kc = k->clearance_m, beta = k->beta_m;
    double share = -expm1(log1p(-tc.alpha) / (double)tc.nseg);
    enum { NP = 801 };
    double *x = malloc(NP * sizeof *x), *y = malloc(NP * sizeof *y);
    chart *c = NULL;
    int bad = !x || !y;
    if (!bad) {
        for (int i = 0; i < NP; i++) {
            x[i] = (kc_max > 0 ? kc_max : 2.0 * kc) * i / (NP - 1);
            y[i] = fw_p_touch(m0, m2, x[i], dt);
        }
        char title[200], lab[4][160], seg[80] = "";
        if (tc.segs[r.critical_segment].name) snprintf(seg, sizeof seg, " (%s)", tc.segs[r.critical_segment].name);
        snprintf(title, sizeof title, "P(touch) against clearance, critical segment %zu%s", r.critical_segment, seg);
        snprintf(lab[0], sizeof lab[0], "P(touch) over %.0f s", dt);
        snprintf(lab[1], sizeof lab[1], "available kc = %.3f m", kc);
        snprintf(lab[2], sizeof lab[2], "required \xCE\xB2 = %.3f m", beta);
        snprintf(lab[3], sizeof lab[3], "\xCE\xB1 per segment = %.2e (\xCE\xB1 = %.2e, %zu segments)", share, tc.alpha,
                 tc.nseg);
        double ymin = pow(10.0, floor(log10(share)) - 5.0);
        c = chart_new(title);
        bad = !c;
        bad = bad || chart_axis(c, CHART_X, "clearance kc", "m", CHART_LINEAR);
        bad = bad || chart_axis(c, CHART_Y, "P(touch)", "", CHART_LOG10);
        bad = bad || chart_axis_range(c, CHART_Y, ymin, 1.0);
        if (kc_max > 0) {
            bad = bad || chart_axis_range(c, CHART_X, 0.0, kc_max);
            if (kc > kc_max) snprintf(lab[1] + strlen(lab[1]), sizeof lab[1] - strlen(lab[1]), " (off scale)");
        }
        bad = bad || chart_add_line(c, lab[0], x, y, NP) < 0;
        bad = bad || chart_add_vline(c, lab[1], kc) < 0;
        bad = bad || chart_add_vline(c, lab[2], beta) < 0;
        bad = bad || chart_add_hline(c, lab[3], share) < 0;
    }
    free(x);
    free(y);
    free(sr);
    fw_transit_free(t);
    transit_case_free(&tc);
    if (bad) { chart_free(c); cli_error("out of memory"); return EXIT_COMPUTE; }
    *out = c;
    return 0;
}

/* Policy grid of a transit case at speed_kn (< 0: the case's) over hs x tz; cells[i_hs * nt + i_tz]. */
static int policy_cells(transit_case *tc, double speed_kn, const double *hs, size_t nh, const double *tz, size_t nt,
                        unsigned what, fw_policy_cell *cells)
{
    fw_transit_case c = tc->tc;
    if (speed_kn >= 0.0) c.speed_m_s = speed_kn * FW_KNOT_M_S;
    fw_policy_grid g;
    memset(&g, 0, sizeof g);
    g.hs_m = hs;
    g.n_hs = nh;
    g.tz_s = tz;
    g.n_tz = nt;
    g.what = what;
    fw_error err = {0};
    int rc = transit_case_policy(tc, &c, &g, tc->alpha, cells, &err);
    return rc == FW_OK ? 0 : transit_case_core_error(tc, &err);
}

#define NTZ 23
static void tz_grid(double *tz)
{
    for (int i = 0; i < NTZ; i++) tz[i] = 4.0 + 0.5 * i; /* 4 .. 15 s */
}

/* beta/Hs against Tz for several speeds (thesis Fig. 5.16), with USACE's 1.2. */
static int chart_beta_hs(const char *in, double kc_max, chart **out)
{
    (void)kc_max;
    transit_case tc;
    int rc = transit_case_load(in, &tc);
    if (rc) return rc;
    static const double speeds[] = {5.0, 7.5, 10.0, 12.5};
    double tz[NTZ], y[NTZ], hs = tc.sea.hs_m, ymax = 0.0;
    tz_grid(tz);
    fw_policy_cell cells[NTZ];
    char title[200];
    snprintf(title, sizeof title, "Minimum safe clearance beta / Hs (alpha = %.1e, %s)", tc.alpha, tc.rao_name);
    chart *c = chart_new(title);
    int bad = !c;
    bad = bad || chart_axis(c, CHART_X, "Tz", "s", CHART_LINEAR);
    bad = bad || chart_axis(c, CHART_Y, "\xCE\xB2 / Hs", "", CHART_LINEAR);
    for (size_t k = 0; k < 4 && !bad && !rc; k++) {
        rc = policy_cells(&tc, speeds[k], &hs, 1, tz, NTZ, FW_POLICY_NO_SEARCH, cells);
        if (rc) break;
        for (int i = 0; i < NTZ; i++) {
            y[i] = cells[i].beta_over_hs;
            if (isfinite(y[i])) ymax = fmax(ymax, y[i]);
        }
        char lab[40];
        snprintf(lab, sizeof lab, "%.1f kn", speeds[k]);
        bad = chart_add_line(c, lab, tz, y, NTZ) < 0;
    }
    bad = bad || chart_add_hline(c, "USACE 1.2 Hs", 1.2) < 0;
    /* keep the USACE line inside the frame, not on its top edge */
    bad = bad || chart_axis_range(c, CHART_Y, 0.0, ceil(11.0 * fmax(ymax, 1.2)) / 10.0) < 0;
    chart_legend(c, CHART_LEGEND_TOP_LEFT);
    transit_case_free(&tc);
    return finish(c, rc, bad, out);
}

/* Required depth/draft against Tz for several Hs (thesis Fig. 5.15), with the PIANC ratios. */
static int chart_depth_ratio(const char *in, double kc_max, chart **out)
{
    (void)kc_max;
    transit_case tc;
    int rc = transit_case_load(in, &tc);
    if (rc) return rc;
    static const double hs[] = {0.5, 1.0, 1.5, 2.0, 2.5, 3.0};
    double tz[NTZ], y[NTZ];
    tz_grid(tz);
    fw_policy_cell *cells = calloc(6 * NTZ, sizeof *cells);
    if (!cells) { transit_case_free(&tc); cli_error("out of memory"); return EXIT_COMPUTE; }
    rc = policy_cells(&tc, -1.0, hs, 6, tz, NTZ, FW_POLICY_REQUIRED_DEPTH, cells);
    char title[200];
    snprintf(title, sizeof title, "Required water depth / draft at %.1f kn (alpha = %.1e, %s)", tc.tc.speed_m_s / FW_KNOT_M_S,
             tc.alpha, tc.rao_name);
    chart *c = rc ? NULL : chart_new(title);
    int bad = !rc && !c;
    if (c) {
        bad = bad || chart_axis(c, CHART_X, "Tz", "s", CHART_LINEAR);
        bad = bad || chart_axis(c, CHART_Y, "depth / draft", "", CHART_LINEAR);
        for (size_t k = 0; k < 6 && !bad; k++) {
            for (int i = 0; i < NTZ; i++) y[i] = cells[k * NTZ + i].required_depth_ratio;
            char lab[40];
            snprintf(lab, sizeof lab, "Hs = %.1f m", hs[k]);
            bad = chart_add_line(c, lab, tz, y, NTZ) < 0;
        }
        /* the PIANC ratios in black (the six Hs lines use the palette's colours), thin and thick dashes,
         * both inside the frame */
        int h13 = bad ? -1 : chart_add_hline(c, "PIANC 1.3 (waves < 1 m)", 1.3);
        int h15 = h13 < 0 ? -1 : chart_add_hline(c, "PIANC 1.5 (higher waves)", 1.5);
        bad = bad || h15 < 0 || chart_series_style(c, h13, 6, 1, 1.2) < 0 || chart_series_style(c, h15, 6, 1, 2.4) < 0;
        double ymax = 1.5;
        for (size_t k = 0; k < 6 * NTZ; k++)
            if (isfinite(cells[k].required_depth_ratio)) ymax = fmax(ymax, cells[k].required_depth_ratio);
        /* headroom above the data and the 1.5 line for the legend (top left) */
        bad = bad || chart_axis_range(c, CHART_Y, 1.0, ceil(20.0 * (ymax + 0.45)) / 20.0) < 0;
        chart_legend(c, CHART_LEGEND_TOP_LEFT);
        int missing = 0;
        for (size_t k = 0; k < 6 * NTZ; k++) missing |= !isfinite(cells[k].required_depth_ratio);
        if (missing && !bad)
            bad = chart_annotate(c, tz[NTZ / 2], 1.31, "gaps: the required depth lies outside the transfer-function data", CHART_ANCHOR_START) < 0;
    }
    free(cells);
    transit_case_free(&tc);
    return finish(c, rc, bad, out);
}

/* Entrance policy heat map: largest admissible draft over Hs x Tz. */
static int chart_policy(const char *in, double kc_max, chart **out)
{
    (void)kc_max;
    transit_case tc;
    int rc = transit_case_load(in, &tc);
    if (rc) return rc;
    enum { NH = 12, NT = 12 };
    double hs[NH], tz[NT], he[NH + 1], te[NT + 1], z[NH * NT];
    for (int i = 0; i < NH; i++) hs[i] = 0.25 + 0.25 * i;
    for (int i = 0; i < NT; i++) tz[i] = 4.5 + 1.0 * i;
    for (int i = 0; i <= NH; i++) he[i] = 0.125 + 0.25 * i;
    for (int i = 0; i <= NT; i++) te[i] = 4.0 + 1.0 * i;
    fw_policy_cell *cells = calloc(NH * NT, sizeof *cells);
    if (!cells) { transit_case_free(&tc); cli_error("out of memory"); return EXIT_COMPUTE; }
    fw_transit_case c0 = tc.tc;
    fw_policy_grid g;
    memset(&g, 0, sizeof g);
    g.hs_m = hs;
    g.n_hs = NH;
    g.tz_s = tz;
    g.n_tz = NT;
    g.what = FW_POLICY_MAX_DRAFT;
    g.draft_min_m = 0.6 * c0.ship.draft_m;
    g.draft_max_m = c0.ship.draft_m;
    fw_error err = {0};
    rc = transit_case_policy(&tc, &c0, &g, tc.alpha, cells, &err);
    if (rc != FW_OK) rc = transit_case_core_error(&tc, &err);
    chart *c = NULL;
    int bad = 0;
    if (!rc) {
        /* z[j * nx + i]: x = Tz (i), y = Hs (j) */
        for (int j = 0; j < NH; j++)
            for (int i = 0; i < NT; i++) z[j * NT + i] = cells[fw_policy_cell_index(&g, (size_t)j, (size_t)i, 0)].max_draft_m;
        char title[200];
        snprintf(title, sizeof title, "Largest admissible draft, %.1f kn, water level %.2f m (alpha = %.1e)",
                 c0.speed_m_s / FW_KNOT_M_S, c0.water_level_m, tc.alpha);
        c = chart_new(title);
        bad = !c;
        bad = bad || chart_axis(c, CHART_X, "Tz", "s", CHART_LINEAR);
        bad = bad || chart_axis(c, CHART_Y, "Hs", "m", CHART_LINEAR);
        bad = bad || chart_add_heatmap(c, "draft", "m", te, NT, he, NH, z) < 0;
        if (c) chart_legend(c, CHART_LEGEND_NONE);
    }
    free(cells);
    transit_case_free(&tc);
    return finish(c, rc, bad, out);
}

/* Wave spectrum and response spectrum of the critical point (same units, per unit absolute frequency). */
static int chart_response(const char *in, double kc_max, chart **out)
{
    (void)kc_max;
    transit_case tc;
    int rc = transit_case_load(in, &tc);
    if (rc) return rc;
    double depth = tc.segs[0].depth_below_datum_m + tc.tc.water_level_m;
    fw_rao_query q = {tc.tc.speed_m_s, tc.tc.heading_rad, depth};
    fw_error err = {0};
    size_t n = tc.grid.n;
    double *sw = malloc(n * sizeof *sw), *sr = malloc(n * sizeof *sr);
    fw_transit_tf *tf = (sw && sr) ? fw_transit_tf_new(tc.src, &q, fw_ship_critical_x(&tc.tc.ship), tc.tc.ship.lpp_m,
                                                         tc.grid.omega, n, tc.tc.g, &err)
                                   : NULL;
    fw_response resp;
    chart *c = NULL;
    int bad = 0;
    if (!tf) rc = (sw && sr) ? transit_case_core_error(&tc, &err) : (cli_error("out of memory"), EXIT_COMPUTE);
    else if (fw_response_compute(tf, &tc.sea, &resp, sr, &err) != FW_OK) rc = transit_case_core_error(&tc, &err);
    if (!rc) {
        for (size_t i = 0; i < n; i++) sw[i] = fw_spectrum_eval(&tc.sea, tc.grid.omega[i]);
        char title[200], note[200];
        snprintf(title, sizeof title, "Wave and response spectra at the critical point, segment 0 (%s)", tc.rao_name);
        /* The response is often orders of magnitude below the wave spectrum: the y axis is the
         * response's, and the wave spectrum is drawn scaled to the response's peak (dashed). */
        double swmax = 0.0, srmax = 0.0;
        for (size_t i = 0; i < n; i++) { swmax = fmax(swmax, sw[i]); srmax = fmax(srmax, sr[i]); }
        double f = (swmax > 0.0 && srmax > 0.0) ? srmax / swmax : 1.0;
        for (size_t i = 0; i < n; i++) sw[i] *= f;
        char wlabel[96];
        snprintf(wlabel, sizeof wlabel, "wave S\xCE\xB7(\xCF\x89) \xC3\x97 %.3g (scaled)", f);
        c = chart_new(title);
        bad = !c;
        bad = bad || chart_axis(c, CHART_X, "\xCF\x89", "rad/s", CHART_LINEAR);
        bad = bad || chart_axis(c, CHART_Y, "S_r", "m\xC2\xB2\xC2\xB7s/rad", CHART_LINEAR);
        int ir = bad ? -1 : chart_add_line(c, "response S_r = |Hz|\xC2\xB2 S\xCE\xB7", tc.grid.omega, sr, n);
        int iw = ir < 0 ? -1 : chart_add_line(c, wlabel, tc.grid.omega, sw, n);
        bad = bad || ir < 0 || iw < 0 || chart_series_style(c, iw, 6, 1, 1.2) < 0;
        snprintf(note, sizeof note, "Hs = %.2f m, %.1f kn, h = %.2f m\nsignificant motion 4 sqrt(m0) = %.3f m", tc.sea.hs_m,
                 tc.tc.speed_m_s / FW_KNOT_M_S, depth, resp.significant_m);
        double ymax = srmax > 0.0 ? srmax : 1.0;
        bad = bad || chart_annotate(c, tc.grid.omega[n / 2], 0.8 * ymax, note, CHART_ANCHOR_START) < 0;
    }
    fw_transit_tf_free(tf);
    free(sw);
    free(sr);
    transit_case_free(&tc);
    return finish(c, rc, bad, out);
}


typedef int (*case_maker)(const char *in, double kc_max, chart **out);

static const struct {
    const char *kind;
    case_maker make;
} case_kinds[] = {
    {"spectrum", chart_spectrum},   {"ptouch", chart_ptouch}, {"response", chart_response},
    {"beta-hs", chart_beta_hs},     {"depth-ratio", chart_depth_ratio}, {"policy", chart_policy},
};

static case_maker find_kind(const char *kind)
{
    for (size_t i = 0; i < sizeof case_kinds / sizeof case_kinds[0]; i++)
        if (!strcmp(kind, case_kinds[i].kind)) return case_kinds[i].make;
    return NULL;
}

int chart_case_has(const char *kind) { return find_kind(kind) != NULL; }

int chart_case_make(const char *kind, const char *in, const chart_case_opts *o, chart **out)
{
    *out = NULL;
    case_maker make = find_kind(kind);
    if (!make) { cli_error("chart: unknown KIND '%s'", kind); return EXIT_USAGE; }
    return make(in, o ? o->kc_max : 0.0, out);
}
