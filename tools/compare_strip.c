/* Build: make BUILD=build/x build/x/compare_strip (Makefile rule), or
 *   cc -std=c11 -O2 -Icore/include tools/compare_strip.c build/x/cli/{chart,chart_png,raster,font}.o \
 *      build/x/libfairway.a -lpng16 -lfftw3 -lm
 * (run from the repo root).
 *
 * compare_strip — fairway's strip theory (fairway/strip.h) for the S175
 * (offsets fixtures/hull/s175_offsets.csv, VERES mass properties) beside the
 * reference tables of fixtures/rao:
 *  1. VERES, deep water, head seas at 0, 10, 15 kn and beam seas at 0 kn:
 *     heave and pitch amplitudes at VERES's frequencies with
 *     lambda/L in [0.6, 3]; the fraction of points within 15%;
 *  2. PDStrip, deep water, h/T = 2.0 and 1.3, 10 and 15 kn, head seas: the
 *     stern (AP, keel) vertical-motion m0 in the modified Pierson-Moskowitz
 *     spectrum (Hs = 1 m) for Tz = 6..14 s; the fraction within 15%.
 * Prints Markdown (docs/strip_theory.md embeds it). With --charts DIR it also
 * writes PNG charts (cli/chart/chart.h, 720 x 450 at scale 2) into DIR:
 *   strip_veres_heave.png, strip_veres_pitch.png  heave and pitch/k against
 *       lambda/L, strip theory lines (fine grid) and VERES points, 0/10/15 kn;
 *   strip_pdstrip_m0_10kn.png, strip_pdstrip_m0_15kn.png  stern m0 against Tz,
 *       strip lines and PDStrip points per depth (VERES points in deep water);
 *   strip_pdstrip_ratio.png  strip/PDStrip against Tz, all six cases, with
 *       the 15% band.
 *
 * Usage: compare_strip [--charts DIR] [N_STATIONS [N_PANELS]]   (defaults 41, 0 = section2d's)
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "tool_util.h"
#include "chart/chart.h"

#include "fairway/hull.h"
#include "fairway/rao.h"
#include "fairway/rao_table.h"
#include "fairway/response.h"
#include "fairway/spectrum.h"
#include "fairway/strip.h"
#include "fairway/waves.h"

#define LPP 175.0
#define DRAFT 9.5
#define G 9.81
#define RHO 1025.0
#define X_AP (-0.5 * LPP)
#define LCG (84.95 - 87.5)
#define BAND 0.15





static void die(const char *what, const fw_error *e) { tool_die("compare_strip", what, e); }

static fw_rao_table *load(const char *path, tool_parse_fn parse) { return tool_load_table("compare_strip", path, parse); }

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double cabs2(fw_complex z) { return hypot(z.re, z.im); }

static fw_strip_ship ship_of(const fw_hull *h, size_t n_panels)
{
    fw_strip_ship s;
    fw_strip_ship_init(&s, h, DRAFT);
    s.rho_kg_m3 = RHO;
    s.g = G;
    s.lcg_m = LCG;
    s.vcg_m = 9.55;
    s.kyy_m = 42.0;
    s.n_panels = n_panels;
    return s;
}

static size_t total_in = 0, total_n = 0;

/* ---- charts (--charts DIR) ---- */
static const char *chart_dir = NULL;
#define CHART_W 720
#define CHART_H 450
#define CHART_SCALE 2.0

static void ck(int rc)
{
    if (rc < 0) {
        fprintf(stderr, "compare_strip: cannot build a chart (out of memory)\n");
        exit(1);
    }
}

static chart *chart_begin(const char *title, const char *xq, const char *xu, const char *yq, const char *yu)
{
    chart *c = chart_new(title);
    if (!c) ck(-1);
    ck(chart_axis(c, CHART_X, xq, xu, CHART_LINEAR));
    ck(chart_axis(c, CHART_Y, yq, yu, CHART_LINEAR));
    return c;
}

/* A line (label, colour, dashed) and, if px, points px/py (n_p, label plabel, same colour). */
static void line_and_points(chart *c, const char *label, const double *x, const double *y, size_t n, size_t colour, int dashed,
                            const char *plabel, const double *px, const double *py, size_t n_p)
{
    int li = chart_add_line(c, label, x, y, n);
    ck(li);
    ck(chart_series_style(c, li, colour, dashed, 2.0));
    if (px) {
        int pi = chart_add_points(c, plabel, px, py, n_p);
        ck(pi);
        ck(chart_series_style(c, pi, colour, 0, 1.25));
    }
}

static void chart_write(chart *c, const char *name)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", chart_dir, name);
    if (chart_render_png(c, CHART_W, CHART_H, CHART_SCALE, path)) {
        fprintf(stderr, "compare_strip: cannot write %s: %s\n", path, strerror(errno));
        exit(1);
    }
    fprintf(stderr, "compare_strip: wrote %s\n", path);
    chart_free(c);
}

/* Heave and pitch/k against lambda/L in head seas, deep water, 0/10/15 kn: strip theory on a fine
 * lambda/L grid (lines) and VERES at its own frequencies (points). */
static void veres_charts(const fw_strip_ship *s, const fw_rao_source *ve, const fw_rao_table *vt)
{
    enum { NF = 76, NS = 3 };
    const double kn[NS] = {0.0, 10.0, 15.0}, lo = 0.5, hi = 3.0;
    double sp[NS], hd = FW_PI, dp = INFINITY, w[NF], lam[NF];
    for (int i = 0; i < NS; i++) sp[i] = kn[i] * FW_KNOT_M_S;
    for (int i = 0; i < NF; i++) { /* omega increasing = lambda/L decreasing */
        lam[NF - 1 - i] = lo + (hi - lo) * i / (NF - 1.0);
    }
    for (int i = 0; i < NF; i++) w[i] = sqrt(2.0 * FW_PI * G / (lam[i] * LPP));
    fw_strip_grid g = {sp, NS, &hd, 1, w, NF, &dp, 1};
    fw_rao_table *t = NULL;
    fw_strip_info info;
    fw_error e = {0};
    if (fw_strip_compute(s, &g, &t, NULL, &info, &e)) die("strip", &e);
    double vw[64], vl[64];
    size_t nv = 0;
    for (size_t i = 0; i < vt->n_omega && nv < 64; i++) {
        double om = vt->omega_rad_s[i], l = 2.0 * FW_PI * G / (om * om) / LPP;
        if (l >= lo - 1e-9 && l <= hi + 1e-9) { vw[nv] = om; vl[nv++] = l; }
    }
    chart *ch = chart_begin("S175 heave, head seas, deep water: strip theory vs VERES", "wave length / ship length lambda/L", "",
                            "heave amplitude / wave amplitude", "m/m");
    chart *cp = chart_begin("S175 pitch, head seas, deep water: strip theory vs VERES", "wave length / ship length lambda/L", "",
                            "pitch amplitude / wave slope amplitude k·a", "rad/rad");
    for (int is = 0; is < NS; is++) {
        double sh[NF], spk[NF], vh[64], vp[64];
        for (int i = 0; i < NF; i++) {
            size_t k = (size_t)is * NF + (size_t)i; /* one depth, one heading */
            double wn = w[i] * w[i] / G;
            sh[i] = cabs2(t->heave[k]);
            spk[i] = cabs2(t->pitch[k]) / wn;
        }
        fw_complex ch_[64], cp_[64];
        fw_rao_query q = {sp[is], hd, INFINITY};
        if (ve->eval(ve->ctx, &q, vw, nv, ch_, cp_, NULL, &e)) die("veres", &e);
        for (size_t i = 0; i < nv; i++) {
            vh[i] = cabs2(ch_[i]);
            vp[i] = cabs2(cp_[i]) / (vw[i] * vw[i] / G);
        }
        char ls[48], lv[48];
        snprintf(ls, sizeof ls, "strip theory, %g kn", kn[is]);
        snprintf(lv, sizeof lv, "VERES, %g kn", kn[is]);
        line_and_points(ch, ls, lam, sh, NF, (size_t)is, 0, lv, vl, vh, nv);
        line_and_points(cp, ls, lam, spk, NF, (size_t)is, 0, lv, vl, vp, nv);
    }
    ck(chart_axis_range(ch, CHART_X, lo, hi));
    ck(chart_axis_range(cp, CHART_X, lo, hi));
    chart_legend(ch, CHART_LEGEND_BOTTOM_RIGHT); /* long waves: heave near 1; the lower right is free */
    chart_legend(cp, CHART_LEGEND_BOTTOM_RIGHT); /* pitch/k near 1 in long waves */
    chart_write(ch, "strip_veres_heave.png");
    chart_write(cp, "strip_veres_pitch.png");
    fw_rao_table_free(t);
}

/* 1. VERES: one speed and heading, heave and pitch at VERES's frequencies in lambda/L 0.6..3. */
static void veres_table(const fw_strip_ship *s, const fw_rao_source *ve, const fw_rao_table *vt, double kn, double head_deg)
{
    double w[64];
    size_t n = 0;
    for (size_t i = 0; i < vt->n_omega && n < 64; i++) {
        double om = vt->omega_rad_s[i], lam = 2.0 * FW_PI * G / (om * om) / LPP;
        if (lam >= 0.6 - 1e-9 && lam <= 3.0 + 1e-9) w[n++] = om;
    }
    double sp = kn * FW_KNOT_M_S, hd = head_deg * FW_PI / 180.0, dp = INFINITY;
    fw_strip_grid g = {&sp, 1, &hd, 1, w, n, &dp, 1};
    fw_rao_table *t = NULL;
    fw_strip_info info;
    fw_error e = {0};
    if (fw_strip_compute(s, &g, &t, NULL, &info, &e)) die("strip", &e);
    fw_complex vh[64], vp[64];
    fw_rao_query q = {sp, hd, INFINITY};
    if (ve->eval(ve->ctx, &q, w, n, vh, vp, NULL, &e)) die("veres", &e);
    int beam = fabs(head_deg - 90.0) < 1e-9;
    char what[48];
    if (beam) snprintf(what, sizeof what, "beam seas");
    else if (head_deg == 180.0) snprintf(what, sizeof what, "head seas");
    else snprintf(what, sizeof what, "heading %g deg", head_deg);
    printf("\n**Deep water, %g kn, %s** (S strip theory, V VERES)\n\n", kn, what);
    printf("| ω [rad/s] | λ/L | heave S | heave V | S/V | pitch/k S | pitch/k V | S/V |\n|---|---|---|---|---|---|---|---|\n");
    size_t in_h = 0, in_p = 0;
    for (size_t i = 0; i < n; i++) {
        double k = w[i] * w[i] / G;
        double hs = cabs2(t->heave[i]), hv = cabs2(vh[i]), ps = cabs2(t->pitch[i]) / k, pv = cabs2(vp[i]) / k;
        double rh = hs / hv, rp = ps / pv;
        int ih = fabs(rh - 1.0) <= BAND, ip = fabs(rp - 1.0) <= BAND;
        in_h += (size_t)ih;
        in_p += (size_t)ip;
        printf("| %.3f | %.2f | %.3f | %.3f | %.2f%s | %.3f | %.3f | %.2f%s |\n", w[i], 2.0 * FW_PI / k / LPP, hs, hv, rh, ih ? "" : " ✗", ps,
               pv, rp, ip ? "" : " ✗");
    }
    if (beam) {
        printf("\nWithin 15%%: heave %zu of %zu (pitch in beam seas is a by-product of the asymmetric hull, not counted).\n", in_h, n);
        total_in += in_h;
        total_n += n;
    } else {
        printf("\nWithin 15%%: heave %zu of %zu, pitch %zu of %zu.\n", in_h, n, in_p, n);
        total_in += in_h + in_p;
        total_n += 2 * n;
    }
    fw_rao_table_free(t);
}

/* 2. PDStrip stern m0. */
#define DW 0.0025
#define N_TZ 9
static size_t pd_in = 0, pd_n = 0;

static fw_transit_tf *stern_tf(const fw_rao_source *src, const fw_rao_query *q, const double *w, size_t n)
{
    fw_error e = {0};
    fw_transit_tf *tf = fw_transit_tf_new(src, q, X_AP, LPP, w, n, G, &e);
    if (!tf) die(src->name, &e);
    return tf;
}

static double m0_of(const fw_transit_tf *tf, double tz) { return tool_response_pm("compare_strip", tf, tz).m0; }

/* m0 kept for the charts: depth index 0 = h/T 1.3, 1 = h/T 2.0, 2 = deep; speed index 0 = 10 kn, 1 = 15 kn. */
#define N_TZF 33 /* Tz 6..14 s in steps of 0.25 s for the strip lines */
static double m0_strip[3][2][N_TZF], m0_pd[3][2][N_TZ], m0_ve[2][N_TZ];

static double tz_fine(int i) { return 6.0 + 0.25 * i; }

static void pdstrip_charts(void)
{
    static const char *dname[3] = {"h/T 1.3", "h/T 2.0", "deep"};
    static const size_t dcol[3] = {2, 1, 0};
    static const double kn[2] = {10.0, 15.0};
    double tzf[N_TZF], tz[N_TZ];
    for (int i = 0; i < N_TZF; i++) tzf[i] = tz_fine(i);
    for (int i = 0; i < N_TZ; i++) tz[i] = 6.0 + i;
    char name[64], title[160], ls[64], lp[64];
    for (int is = 0; is < 2; is++) {
        snprintf(title, sizeof title, "S175 stern (AP, keel) vertical motion, head seas, %g kn, Hs 1 m: strip theory vs PDStrip", kn[is]);
        chart *c = chart_begin(title, "zero-crossing period Tz", "s", "m0 of the stern vertical motion (modified PM, Hs 1 m)", "m\xC2\xB2");
        for (int id = 2; id >= 0; id--) {
            snprintf(ls, sizeof ls, "strip theory, %s", dname[id]);
            snprintf(lp, sizeof lp, "PDStrip, %s", dname[id]);
            line_and_points(c, ls, tzf, m0_strip[id][is], N_TZF, dcol[id], 0, lp, tz, m0_pd[id][is], N_TZ);
        }
        int vi = chart_add_points(c, "VERES, deep", tz, m0_ve[is], N_TZ);
        ck(vi);
        ck(chart_series_style(c, vi, 6, 0, 1.25));
        ck(chart_axis_range(c, CHART_X, 5.5, 14.5));
        chart_legend(c, CHART_LEGEND_BOTTOM_RIGHT); /* every m0 exceeds 0.1 m² beyond Tz 11 s */
        snprintf(name, sizeof name, "strip_pdstrip_m0_%gkn.png", kn[is]);
        chart_write(c, name);
    }
    chart *c = chart_begin("S175 stern m0, head seas: ratio strip theory / PDStrip", "zero-crossing period Tz", "s",
                           "m0 strip theory / m0 PDStrip", "");
    for (int id = 2; id >= 0; id--)
        for (int is = 0; is < 2; is++) {
            double r[N_TZ];
            for (int i = 0; i < N_TZ; i++) r[i] = m0_strip[id][is][4 * i] / m0_pd[id][is][i]; /* tz_fine(4 i) = 6 + i */
            snprintf(ls, sizeof ls, "%s, %g kn", dname[id], kn[is]);
            line_and_points(c, ls, tz, r, N_TZ, dcol[id], is, "", tz, r, N_TZ);
        }
    int b0 = chart_add_hline(c, "15% band (0.85, 1.15)", 1.0 - BAND), b1 = chart_add_hline(c, "", 1.0 + BAND), b2 = chart_add_hline(c, "", 1.0);
    ck(b0);
    ck(b1);
    ck(b2);
    ck(chart_series_style(c, b0, 6, 1, 1.25));
    ck(chart_series_style(c, b1, 6, 1, 1.25));
    ck(chart_series_style(c, b2, 6, 0, 0.75));
    ck(chart_axis_range(c, CHART_X, 5.5, 14.5));
    ck(chart_axis_range(c, CHART_Y, 0.7, 1.3));
    chart_legend(c, CHART_LEGEND_BOTTOM_RIGHT); /* ratios 0.9..1.06 at Tz 12..14 s: above the box */
    chart_write(c, "strip_pdstrip_ratio.png");
}

static void pdstrip_tables(const fw_strip_ship *s, const fw_rao_source *pd, const fw_rao_source *ve)
{
    /* strip table on PDStrip's range 0.2..1.6 rad/s, step 0.025, all three depths and both speeds */
    enum { NW = 57 };
    double w[NW];
    for (int i = 0; i < NW; i++) w[i] = 0.2 + 0.025 * i;
    double sp[2] = {10.0 * FW_KNOT_M_S, 15.0 * FW_KNOT_M_S}, hd = FW_PI, dp[3] = {1.3 * DRAFT, 2.0 * DRAFT, INFINITY};
    fw_strip_grid g = {sp, 2, &hd, 1, w, NW, dp, 3};
    fw_rao_table *t = NULL;
    fw_strip_info info;
    fw_error e = {0};
    double t0 = now();
    if (fw_strip_compute(s, &g, &t, NULL, &info, &e)) die("strip", &e);
    double dt = now() - t0;
    fw_rao_source *src = fw_rao_source_from_table(t, &e);
    if (!src) die("strip source", &e);
    size_t nf = (size_t)floor((1.6 - 0.2) / DW + 1e-9) + 1;
    double *fine = malloc(nf * sizeof *fine);
    for (size_t i = 0; i < nf; i++) fine[i] = fmin(0.2 + DW * (double)i, 1.6);
    printf("\n(strip table: %zu stations, 3 depths x 2 speeds x %d frequencies in %.1f s; %zu points regularised)\n", info.n_station,
           NW, dt, info.n_regularised);
    for (int id = 2; id >= 0; id--)
        for (int is = 0; is < 2; is++) {
            fw_rao_query q = {sp[is], FW_PI, dp[id]};
            fw_transit_tf *ts = stern_tf(src, &q, fine, nf), *tp = stern_tf(pd, &q, fine, nf);
            fw_transit_tf *tv = isinf(dp[id]) ? stern_tf(ve, &q, fine, nf) : NULL;
            if (isinf(dp[id])) printf("\n**Stern m0, deep water, %g kn, head seas** (VERES beside, not counted)\n\n", sp[is] / FW_KNOT_M_S);
            else printf("\n**Stern m0, h = %.2f m (h/T = %.1f), %g kn, head seas**\n\n", dp[id], dp[id] / DRAFT, sp[is] / FW_KNOT_M_S);
            if (tv) printf("| Tz [s] | m0 strip [m²] | m0 PDStrip [m²] | strip/PDStrip | m0 VERES [m²] | strip/VERES | PDStrip/VERES |\n|---|---|---|---|---|---|---|\n");
            else printf("| Tz [s] | m0 strip [m²] | m0 PDStrip [m²] | strip/PDStrip |\n|---|---|---|---|\n");
            size_t in = 0;
            for (int it = 0; it < N_TZ; it++) {
                double tz = 6.0 + it, a = m0_of(ts, tz), b = m0_of(tp, tz);
                int ok = fabs(a / b - 1.0) <= BAND;
                in += (size_t)ok;
                m0_pd[id][is][it] = b;
                if (tv) {
                    double c = m0_of(tv, tz);
                    printf("| %g | %.4f | %.4f | %.2f%s | %.4f | %.2f | %.2f |\n", tz, a, b, a / b, ok ? "" : " ✗", c, a / c, b / c);
                    m0_ve[is][it] = c;
                } else
                    printf("| %g | %.4f | %.4f | %.2f%s |\n", tz, a, b, a / b, ok ? "" : " ✗");
            }
            if (chart_dir)
                for (int i = 0; i < N_TZF; i++) m0_strip[id][is][i] = m0_of(ts, tz_fine(i));
            fw_transit_tf_free(tv);
            printf("\nWithin 15%%: %zu of %d.\n", in, N_TZ);
            pd_in += in;
            pd_n += N_TZ;
            fw_transit_tf_free(ts);
            fw_transit_tf_free(tp);
        }
    fw_rao_source_free(src);
    fw_rao_table_free(t);
    if (chart_dir) pdstrip_charts();
    /* beyond the brief: bow-quartering seas 150 and 120 deg, 10 kn, h/T = 2.0 and 1.3 */
    double hq[2] = {120.0 * FW_PI / 180.0, 150.0 * FW_PI / 180.0};
    fw_strip_grid g2 = {sp, 1, hq, 2, w, NW, dp, 2};
    t = NULL;
    if (fw_strip_compute(s, &g2, &t, NULL, &info, &e)) die("strip", &e);
    src = fw_rao_source_from_table(t, &e);
    if (!src) die("strip source", &e);
    size_t oin = 0, on = 0;
    for (int id = 1; id >= 0; id--)
        for (int ih = 1; ih >= 0; ih--) {
            fw_rao_query q = {sp[0], hq[ih], dp[id]};
            fw_transit_tf *ts = stern_tf(src, &q, fine, nf), *tp = stern_tf(pd, &q, fine, nf);
            printf("\n**Stern m0, h = %.2f m (h/T = %.1f), %g kn, heading %.0f deg** (not part of the brief's count)\n\n", dp[id],
                   dp[id] / DRAFT, sp[0] / FW_KNOT_M_S, hq[ih] * 180.0 / FW_PI);
            printf("| Tz [s] | m0 strip [m²] | m0 PDStrip [m²] | strip/PDStrip |\n|---|---|---|---|\n");
            for (int it = 0; it < N_TZ; it++) {
                double tz = 6.0 + it, a = m0_of(ts, tz), b = m0_of(tp, tz);
                int ok = fabs(a / b - 1.0) <= BAND;
                oin += (size_t)ok;
                on++;
                printf("| %g | %.4f | %.4f | %.2f%s |\n", tz, a, b, a / b, ok ? "" : " ✗");
            }
            fw_transit_tf_free(ts);
            fw_transit_tf_free(tp);
        }
    printf("\n**PDStrip, bow-quartering seas (not part of the brief's count): %zu of %zu stern m0 values within 15%% (%.0f%%).**\n", oin,
           on, 100.0 * (double)oin / (double)on);
    free(fine);
    fw_rao_source_free(src);
    fw_rao_table_free(t);
}

int main(int argc, char **argv)
{
    const char *pos[2] = {NULL, NULL};
    int npos = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--charts")) {
            if (i + 1 >= argc) {
                fprintf(stderr, "usage: compare_strip [--charts DIR] [N_STATIONS [N_PANELS]]\n");
                return 2;
            }
            chart_dir = argv[++i];
        } else if (npos < 2) {
            pos[npos++] = argv[i];
        } else {
            fprintf(stderr, "usage: compare_strip [--charts DIR] [N_STATIONS [N_PANELS]]\n");
            return 2;
        }
    }
    if (chart_dir && mkdir(chart_dir, 0777) && errno != EEXIST) {
        fprintf(stderr, "compare_strip: cannot create %s: %s\n", chart_dir, strerror(errno));
        return 1;
    }
    size_t nst = pos[0] ? (size_t)atol(pos[0]) : 41, npan = pos[1] ? (size_t)atol(pos[1]) : 0;
    size_t len;
    char *text = tool_slurp("compare_strip", "fixtures/hull/s175_offsets.csv", &len);
    fw_error e = {0};
    fw_hull *h0 = fw_hull_from_csv(text, len, LPP, &e);
    free(text);
    if (!h0) die("s175_offsets.csv", &e);
    fw_hull *h = nst ? fw_hull_resample(h0, nst, &e) : h0;
    if (!h) die("resample", &e);
    fw_strip_ship s = ship_of(h, npan);
    fw_hydrostatics hs;
    if (fw_hull_hydrostatics(h, DRAFT, RHO, 9.55, &hs, &e)) die("hydrostatics", &e);
    printf("S175: %zu stations (offsets resampled from %zu), %s panels per half section; displacement %.0f t, LCB %.3f m, "
           "KB %.3f m, GM_L %.1f m; LCG %.3f m, VCG 9.55 m, k_yy 42 m; rho %g, g %g.\n",
           fw_hull_n_stations(h), fw_hull_n_stations(h0), npan ? pos[1] : "24 (default)", hs.displacement_kg / 1000.0, hs.lcb_m,
           hs.kb_m, hs.gml_m, LCG, RHO, G);

    fw_rao_table *vt = load("fixtures/rao/s175_veres.re1", fw_rao_table_parse_re1);
    fw_rao_source *ve = fw_rao_source_from_table(vt, &e);
    if (!ve) die("veres", &e);
    double t0 = now();
    veres_table(&s, ve, vt, 0.0, 180.0);
    veres_table(&s, ve, vt, 10.0, 180.0);
    veres_table(&s, ve, vt, 15.0, 180.0);
    veres_table(&s, ve, vt, 0.0, 90.0);
    printf("\n**VERES, all four cases: %zu of %zu amplitudes within 15%% (%.0f%%).** (%.1f s)\n", total_in, total_n,
           100.0 * (double)total_in / (double)total_n, now() - t0);
    /* beyond the brief: oblique and following-quartering seas at 10 kn */
    total_in = total_n = 0;
    veres_table(&s, ve, vt, 10.0, 150.0);
    veres_table(&s, ve, vt, 10.0, 120.0);
    veres_table(&s, ve, vt, 10.0, 30.0);
    if (chart_dir) veres_charts(&s, ve, vt);
    printf("\n**VERES, oblique seas at 10 kn (150, 120 and 30 deg; not part of the brief's count): %zu of %zu amplitudes within 15%% (%.0f%%).**\n",
           total_in, total_n, 100.0 * (double)total_in / (double)total_n);

    const char *pf[3] = {"fixtures/rao/s175_pdstrip_deep.csv", "fixtures/rao/s175_pdstrip_hT2.0.csv", "fixtures/rao/s175_pdstrip_hT1.3.csv"};
    fw_rao_table *pt[3];
    for (int i = 0; i < 3; i++) pt[i] = load(pf[i], fw_rao_table_parse_pdstrip);
    fw_rao_table *pm = NULL;
    if (fw_rao_table_merge_depths((const fw_rao_table *const *)pt, 3, &pm, &e)) die("pdstrip merge", &e);
    fw_rao_source *pd = fw_rao_source_from_table(pm, &e);
    if (!pd) die("pdstrip", &e);
    pdstrip_tables(&s, pd, ve);
    printf("\n**PDStrip, all six cases: %zu of %zu stern m0 values within 15%% (%.0f%%).**\n", pd_in, pd_n,
           100.0 * (double)pd_in / (double)pd_n);
    for (int i = 0; i < 3; i++) fw_rao_table_free(pt[i]);
    fw_rao_table_free(pm);
    fw_rao_source_free(pd);
    fw_rao_source_free(ve);
    fw_rao_table_free(vt);
    if (h != h0) fw_hull_free(h);
    fw_hull_free(h0);
    return 0;
}
