/* Build: make BUILD=build/x build/x/compare_strip (Makefile rule), or
 *   cc -std=c11 -O2 -Icore/include tools/compare_strip.c build/x/libfairway.a -lfftw3 -lm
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
 * Prints Markdown (docs/strip_theory.md embeds it).
 *
 * Usage: compare_strip [N_STATIONS [N_PANELS]]   (defaults 41, 0 = section2d's)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fairway/hull.h"
#include "fairway/rao.h"
#include "fairway/rao_table.h"
#include "fairway/response.h"
#include "fairway/spectrum.h"
#include "fairway/strip.h"
#include "fairway/waves.h"

#define PI 3.14159265358979323846
#define LPP 175.0
#define DRAFT 9.5
#define G 9.81
#define RHO 1025.0
#define X_AP (-0.5 * LPP)
#define LCG (84.95 - 87.5)
#define BAND 0.15

static void die(const char *what, const fw_error *e)
{
    fprintf(stderr, "compare_strip: %s: %s%s%s\n", what, e->field[0] ? e->field : "", e->field[0] ? ": " : "", e->message);
    exit(1);
}

static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) { fprintf(stderr, "compare_strip: cannot open %s\n", path); exit(1); }
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    for (;;) {
        if (!buf) exit(1);
        n += fread(buf + n, 1, cap - n, f);
        if (n < cap) break;
        cap *= 2;
        buf = realloc(buf, cap);
    }
    fclose(f);
    *len = n;
    return buf;
}

typedef int (*parse_fn)(const char *, size_t, fw_rao_table **, fw_error *);

static fw_rao_table *load(const char *path, parse_fn parse)
{
    size_t len;
    char *text = slurp(path, &len);
    fw_rao_table *t = NULL;
    fw_error e = {0};
    if (parse(text, len, &t, &e)) die(path, &e);
    free(text);
    return t;
}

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

/* 1. VERES: one speed and heading, heave and pitch at VERES's frequencies in lambda/L 0.6..3. */
static void veres_table(const fw_strip_ship *s, const fw_rao_source *ve, const fw_rao_table *vt, double kn, double head_deg)
{
    double w[64];
    size_t n = 0;
    for (size_t i = 0; i < vt->n_omega && n < 64; i++) {
        double om = vt->omega_rad_s[i], lam = 2.0 * PI * G / (om * om) / LPP;
        if (lam >= 0.6 - 1e-9 && lam <= 3.0 + 1e-9) w[n++] = om;
    }
    double sp = kn * FW_KNOT_M_S, hd = head_deg * PI / 180.0, dp = INFINITY;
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
        printf("| %.3f | %.2f | %.3f | %.3f | %.2f%s | %.3f | %.3f | %.2f%s |\n", w[i], 2.0 * PI / k / LPP, hs, hv, rh, ih ? "" : " ✗", ps,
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

static double m0_of(const fw_transit_tf *tf, double tz)
{
    fw_sea_params p = {FW_SPECTRUM_PM_MODIFIED, 1.0, tz, 0.0, 0.0};
    fw_spectrum s;
    fw_response r;
    fw_error e = {0};
    if (fw_spectrum_init(&s, &p, &e)) die("spectrum", &e);
    if (fw_response_compute(tf, &s, &r, NULL, &e)) die("response", &e);
    return r.m0;
}

static void pdstrip_tables(const fw_strip_ship *s, const fw_rao_source *pd, const fw_rao_source *ve)
{
    /* strip table on PDStrip's range 0.2..1.6 rad/s, step 0.025, all three depths and both speeds */
    enum { NW = 57 };
    double w[NW];
    for (int i = 0; i < NW; i++) w[i] = 0.2 + 0.025 * i;
    double sp[2] = {10.0 * FW_KNOT_M_S, 15.0 * FW_KNOT_M_S}, hd = PI, dp[3] = {1.3 * DRAFT, 2.0 * DRAFT, INFINITY};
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
            fw_rao_query q = {sp[is], PI, dp[id]};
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
                if (tv) {
                    double c = m0_of(tv, tz);
                    printf("| %g | %.4f | %.4f | %.2f%s | %.4f | %.2f | %.2f |\n", tz, a, b, a / b, ok ? "" : " ✗", c, a / c, b / c);
                } else
                    printf("| %g | %.4f | %.4f | %.2f%s |\n", tz, a, b, a / b, ok ? "" : " ✗");
            }
            fw_transit_tf_free(tv);
            printf("\nWithin 15%%: %zu of %d.\n", in, N_TZ);
            pd_in += in;
            pd_n += N_TZ;
            fw_transit_tf_free(ts);
            fw_transit_tf_free(tp);
        }
    fw_rao_source_free(src);
    fw_rao_table_free(t);
    /* beyond the brief: bow-quartering seas 150 and 120 deg, 10 kn, h/T = 2.0 and 1.3 */
    double hq[2] = {120.0 * PI / 180.0, 150.0 * PI / 180.0};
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
                   dp[id] / DRAFT, sp[0] / FW_KNOT_M_S, hq[ih] * 180.0 / PI);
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
    size_t nst = argc > 1 ? (size_t)atol(argv[1]) : 41, npan = argc > 2 ? (size_t)atol(argv[2]) : 0;
    size_t len;
    char *text = slurp("fixtures/hull/s175_offsets.csv", &len);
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
           fw_hull_n_stations(h), fw_hull_n_stations(h0), npan ? argv[2] : "24 (default)", hs.displacement_kg / 1000.0, hs.lcb_m,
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
