/* Build: cc -std=c11 -O2 -Icore/include tools/compare_rao.c build/builtin/libfairway.a -lm  (run from the repo root; tools/compare_rao.sh does both) */
/*
 * compare_rao — the closed-form heave/pitch model (Jensen, Mansour & Olsen
 * 2004) beside the S175 reference tables: VERES (deep water, 0 and 15 kn)
 * and PDStrip (deep, h/T = 2.0, h/T = 1.3; 0, 10, 15 kn), head seas.
 * Prints Markdown: transfer functions (heave, pitch/k, stern |H_z(AP)|) at
 * selected frequencies, and the stern vertical-motion m0 in the modified
 * Pierson-Moskowitz spectrum (thesis Eq. 5.38, Hs = 1 m) for Tz = 6..14 s.
 * docs/motion_validation.md embeds this output.
 *
 * Usage: compare_rao [FIXTURE_DIR]   (default fixtures/rao)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tool_util.h"
#include "fairway/rao.h"
#include "fairway/rao_closed.h"
#include "fairway/rao_table.h"
#include "fairway/response.h"
#include "fairway/spectrum.h"
#include "fairway/waves.h"


/* S175 */
#define LPP 175.0
#define BEAM 25.4
#define DRAFT 9.5
#define CB 0.570
#define X_AP (-0.5 * LPP) /* aft perpendicular from midships, + forward */

#define DEPTH_HT20 (2.0 * DRAFT) /* 19.0 m */
#define DEPTH_HT13 (1.3 * DRAFT) /* 12.35 m */

/* frequency step of the fine integration grid [rad/s] */
#define DW 0.0025

static const double OMEGA_TF[] = {0.20, 0.30, 0.40, 0.45, 0.50, 0.55, 0.60, 0.65, 0.70, 0.80, 1.00, 1.20};
#define N_TF (sizeof OMEGA_TF / sizeof OMEGA_TF[0])





static void die(const char *what, const fw_error *e) { tool_die("compare_rao", what, e); }

static fw_rao_table *load(const char *dir, const char *name, tool_parse_fn parse)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    return tool_load_table("compare_rao", path, parse);
}

static double wave_number(double omega, double depth)
{
    double k;
    fw_error e = {0};
    if (fw_wave_number(omega, depth, FW_GRAVITY, &k, &e)) die("wave number", &e);
    return k;
}

static double cabs2(fw_complex z) { return sqrt(z.re * z.re + z.im * z.im); }

/* heave, pitch and stern motion amplitudes of one source at the TF frequencies */
typedef struct tf_row {
    double heave, pitch_k, stern;
} tf_row;

static void eval_tf(const fw_rao_source *src, const fw_rao_query *q, tf_row *out)
{
    fw_complex hv[N_TF], pt[N_TF], hz[N_TF];
    size_t nout = 0;
    fw_error e = {0};
    if (src->eval(src->ctx, q, OMEGA_TF, N_TF, hv, pt, &nout, &e)) die(src->name, &e);
    if (fw_rao_vertical(src, q, X_AP, OMEGA_TF, N_TF, hz, NULL, &e)) die(src->name, &e);
    for (size_t i = 0; i < N_TF; i++) {
        double k = wave_number(OMEGA_TF[i], q->depth_m);
        out[i].heave = cabs2(hv[i]);
        out[i].pitch_k = cabs2(pt[i]) / k;
        out[i].stern = cabs2(hz[i]);
    }
}

static double lambda_l(double omega, double depth) { return 2.0 * FW_PI / wave_number(omega, depth) / LPP; }

static fw_rao_query head(double kn, double depth)
{
    fw_rao_query q = {kn * FW_KNOT_M_S, FW_PI, depth};
    return q;
}

static const char *depth_label(double d)
{
    static char buf[64];
    if (isinf(d)) return "deep water";
    snprintf(buf, sizeof buf, "h = %.2f m (h/T = %.2f)", d, d / DRAFT);
    return buf;
}

/* ---- transfer-function tables ---- */

static void tf_table_deep(const fw_rao_source *cf, const fw_rao_source *ve, const fw_rao_source *pd, double kn)
{
    fw_rao_query q = head(kn, INFINITY);
    tf_row c[N_TF], v[N_TF], p[N_TF];
    eval_tf(cf, &q, c);
    eval_tf(ve, &q, v);
    eval_tf(pd, &q, p);
    printf("\n**Deep water, %g kn, head seas** (CF closed form, V VERES, P PDStrip)\n\n", kn);
    printf("| ω [rad/s] | λ/L | heave CF | heave V | heave P | pitch/k CF | pitch/k V | pitch/k P "
           "| stern CF | stern V | stern P | stern CF/V |\n");
    printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (size_t i = 0; i < N_TF; i++)
        printf("| %.2f | %.2f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.2f |\n",
               OMEGA_TF[i], lambda_l(OMEGA_TF[i], INFINITY), c[i].heave, v[i].heave, p[i].heave, c[i].pitch_k,
               v[i].pitch_k, p[i].pitch_k, c[i].stern, v[i].stern, p[i].stern,
               v[i].stern > 0 ? c[i].stern / v[i].stern : NAN);
}

static void tf_table_depth(const fw_rao_source *cf, const fw_rao_source *pd, double kn, double depth)
{
    fw_rao_query q = head(kn, depth);
    tf_row c[N_TF], p[N_TF];
    eval_tf(cf, &q, c);
    eval_tf(pd, &q, p);
    printf("\n**%s, %g kn, head seas** (CF closed form with the finite-depth k, P PDStrip)\n\n", depth_label(depth),
           kn);
    printf("| ω [rad/s] | λ/L | heave CF | heave P | pitch/k CF | pitch/k P | stern CF | stern P | stern CF/P |\n");
    printf("|---|---|---|---|---|---|---|---|---|\n");
    for (size_t i = 0; i < N_TF; i++)
        printf("| %.2f | %.2f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.2f |\n", OMEGA_TF[i],
               lambda_l(OMEGA_TF[i], depth), c[i].heave, p[i].heave, c[i].pitch_k, p[i].pitch_k, c[i].stern,
               p[i].stern, p[i].stern > 0 ? c[i].stern / p[i].stern : NAN);
}

/* ---- stern m0 ---- */

typedef struct grid {
    double *w;
    size_t n;
} grid;

static grid make_grid(double lo, double hi)
{
    grid g;
    g.n = (size_t)floor((hi - lo) / DW + 1e-9) + 1;
    g.w = malloc(g.n * sizeof *g.w);
    if (!g.w) exit(1);
    for (size_t i = 0; i < g.n; i++) g.w[i] = lo + (double)i * DW;
    g.w[g.n - 1] = fmin(g.w[g.n - 1], hi);
    return g;
}

static fw_transit_tf *stern_tf(const fw_rao_source *src, const fw_rao_query *q, const grid *g)
{
    fw_error e = {0};
    fw_transit_tf *tf = fw_transit_tf_new(src, q, X_AP, LPP, g->w, g->n, 0.0, &e);
    if (!tf) die(src->name, &e);
    if (tf->n_outside) {
        fprintf(stderr, "compare_rao: %s: %zu grid frequencies outside the table\n", src->name, tf->n_outside);
        exit(1);
    }
    return tf;
}

static fw_response response(const fw_transit_tf *tf, double tz) { return tool_response_pm("compare_rao", tf, tz); }

#define N_TZ 9 /* Tz = 6..14 s */

/* One m0 table: the closed form against up to two references on one grid. */
static void m0_table(const char *title, const fw_rao_source *cf, const fw_rao_source *r1, const char *n1,
                     const fw_rao_source *r2, const char *n2, double kn, double depth, const grid *g)
{
    fw_rao_query q = head(kn, depth);
    fw_transit_tf *tc = stern_tf(cf, &q, g), *t1 = stern_tf(r1, &q, g), *t2 = r2 ? stern_tf(r2, &q, g) : NULL;
    printf("\n**%s** — grid %.3f–%.3f rad/s, %zu points\n\n", title, g->w[0], g->w[g->n - 1], g->n);
    if (t2)
        printf("| Tz [s] | m0 CF [m²] | m0 %s | m0 %s | CF/%s | CF/%s | %s/%s | band share CF | band share %s | wave energy outside grid |\n"
               "|---|---|---|---|---|---|---|---|---|---|\n",
               n1, n2, n1, n2, n2, n1, n1);
    else
        printf("| Tz [s] | m0 CF [m²] | m0 %s | CF/%s | band share CF | band share %s | wave energy outside grid |\n"
               "|---|---|---|---|---|---|---|\n",
               n1, n1, n1);
    for (int it = 0; it < N_TZ; it++) {
        double tz = 6.0 + it;
        fw_response rc = response(tc, tz), a = response(t1, tz);
        if (t2) {
            fw_response b = response(t2, tz);
            printf("| %g | %.4f | %.4f | %.4f | %.2f | %.2f | %.2f | %.0f%% | %.0f%% | %.2g%% |\n", tz, rc.m0, a.m0, b.m0,
                   rc.m0 / a.m0, rc.m0 / b.m0, b.m0 / a.m0, 100 * rc.resonance_share, 100 * a.resonance_share,
                   100 * rc.wave_energy_outside);
        } else {
            printf("| %g | %.4f | %.4f | %.2f | %.0f%% | %.0f%% | %.2g%% |\n", tz, rc.m0, a.m0, rc.m0 / a.m0,
                   100 * rc.resonance_share, 100 * a.resonance_share, 100 * rc.wave_energy_outside);
        }
    }
    fw_transit_tf_free(tc);
    fw_transit_tf_free(t1);
    fw_transit_tf_free(t2);
}

/* How much of the stern m0 the common grid 0.2-1.6 rad/s misses, using VERES's wider range. */
static void truncation_note(const fw_rao_source *cf, const fw_rao_source *ve, double kn, const grid *narrow,
                            const grid *wide)
{
    fw_rao_query q = head(kn, INFINITY);
    fw_transit_tf *cn = stern_tf(cf, &q, narrow), *cw = stern_tf(cf, &q, wide);
    fw_transit_tf *vn = stern_tf(ve, &q, narrow), *vw = stern_tf(ve, &q, wide);
    double worst_c = 0, worst_v = 0, worst_ratio = 0;
    for (int it = 0; it < N_TZ; it++) {
        double tz = 6.0 + it;
        double c_n = response(cn, tz).m0, c_w = response(cw, tz).m0;
        double v_n = response(vn, tz).m0, v_w = response(vw, tz).m0;
        worst_c = fmax(worst_c, 1.0 - c_n / c_w);
        worst_v = fmax(worst_v, 1.0 - v_n / v_w);
        worst_ratio = fmax(worst_ratio, fabs((c_n / v_n) / (c_w / v_w) - 1.0));
    }
    printf("\nAt %g kn, integrating over VERES's whole range %.3f–%.3f rad/s instead of the common grid adds at most "
           "%.2f%% (closed form) and %.2f%% (VERES) to the stern m0 over Tz = 6–14 s; the ratio CF/VERES changes by at "
           "most %.2f%%.\n",
           kn, wide->w[0], wide->w[wide->n - 1], 100 * worst_c, 100 * worst_v, 100 * worst_ratio);
    fw_transit_tf_free(cn);
    fw_transit_tf_free(cw);
    fw_transit_tf_free(vn);
    fw_transit_tf_free(vw);
}

/* Stern m0 check (docs/motion_validation.md): CF/PDStrip stern m0 at 10 kn, Tz = 6, 7, 8 s, at several depths. */
static void stern_m0_check(const fw_rao_source *cf, const fw_rao_source *pd, const grid *g)
{
    const double ht[] = {2.0, 1.5, 1.3};
    printf("\n**Stern m0 ratio closed form / PDStrip, 10 kn, head seas, Tz = 6–8 s** (grid as above; "
           "h/T = 1.5 lies between PDStrip's depths: PDStrip interpolated linearly in T/h)\n\n");
    printf("| h/T | h [m] | Tz = 6 s | Tz = 7 s | Tz = 8 s |\n|---|---|---|---|---|\n");
    for (size_t i = 0; i < sizeof ht / sizeof ht[0]; i++) {
        fw_rao_query q = head(10.0, ht[i] * DRAFT);
        fw_transit_tf *tc = stern_tf(cf, &q, g), *tp = stern_tf(pd, &q, g);
        printf("| %.1f%s | %.2f |", ht[i], ht[i] == 1.5 ? " (interp.)" : "", ht[i] * DRAFT);
        for (int it = 0; it < 3; it++) {
            double tz = 6.0 + it;
            printf(" %.3f |", response(tc, tz).m0 / response(tp, tz).m0);
        }
        printf("\n");
        fw_transit_tf_free(tc);
        fw_transit_tf_free(tp);
    }
    /* h/T = 1.2 is shallower than PDStrip's shallowest depth: the table refuses it. */
    fw_rao_query q = head(10.0, 1.2 * DRAFT);
    fw_complex hv;
    fw_error e = {0};
    double w = 0.5;
    if (pd->eval(pd->ctx, &q, &w, 1, &hv, NULL, NULL, &e))
        printf("\nh/T = 1.2 (h = %.2f m): no PDStrip data (`%s`), so no ratio.\n", 1.2 * DRAFT, e.message);
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "fixtures/rao";
    fw_error e = {0};

    fw_closed_form_ship ship = {LPP, BEAM, DRAFT, CB, 0.0};
    fw_rao_source *cf = fw_rao_closed_form_new(&ship, &e);
    if (!cf) die("closed form", &e);

    fw_rao_table *tv = load(dir, "s175_veres.re1", fw_rao_table_parse_re1);
    fw_rao_source *ve = fw_rao_source_from_table(tv, &e);
    if (!ve) die("veres", &e);

    fw_rao_table *tp[3] = {load(dir, "s175_pdstrip_deep.csv", fw_rao_table_parse_pdstrip),
                           load(dir, "s175_pdstrip_hT2.0.csv", fw_rao_table_parse_pdstrip),
                           load(dir, "s175_pdstrip_hT1.3.csv", fw_rao_table_parse_pdstrip)};
    fw_rao_table *tpm = NULL;
    if (fw_rao_table_merge_depths((const fw_rao_table *const *)tp, 3, &tpm, &e)) die("pdstrip merge", &e);
    fw_rao_source *pd = fw_rao_source_from_table(tpm, &e);
    if (!pd) die("pdstrip", &e);

    /* frequency grids: common to VERES and PDStrip, and VERES's whole range */
    double lo = fmax(ve->omega_min, pd->omega_min), hi = fmin(ve->omega_max, pd->omega_max);
    grid common = make_grid(lo, hi);
    grid vwide = make_grid(ve->omega_min, ve->omega_max);

    printf("<!-- generated by tools/compare_rao.c (tools/compare_rao.sh); do not edit by hand -->\n");
    printf("\nS175: Lpp %.0f m, B %.1f m, T %.1f m, C_B %.3f; stern = AP, x = %.1f m from midships. Head seas. "
           "Closed form (CF): fairway's `fw_rao_closed_form_new`; VERES: `s175_veres.re1` (deep water); PDStrip: "
           "`s175_pdstrip_*.csv`, merged in depth. Tables are interpolated linearly in ω where a frequency is not a "
           "node (VERES's nodes are equally spaced in period). k from ω² = gk tanh kh, g = %.5f m/s²; λ/L = 2π/(kL) "
           "at the depth of the table; pitch/k is |pitch| [rad/m] divided by that k (→ 1 in long waves); "
           "stern = |z(AP)| = |heave − (x_AP − x_ref)·pitch| [m/m], with each source's own phases.\n",
           LPP, BEAM, DRAFT, CB, X_AP, FW_GRAVITY);

    printf("\n### 1. Transfer functions, deep water, 0 and 15 kn\n");
    tf_table_deep(cf, ve, pd, 0.0);
    tf_table_deep(cf, ve, pd, 15.0);

    printf("\n### 2. Transfer functions, 10 kn, PDStrip at its three depths\n");
    tf_table_depth(cf, pd, 10.0, INFINITY);
    tf_table_depth(cf, pd, 10.0, DEPTH_HT20);
    tf_table_depth(cf, pd, 10.0, DEPTH_HT13);

    printf("\n### 3. Stern m0 in the modified Pierson–Moskowitz spectrum, Hs = 1 m\n");
    printf("\nm0 [m²] of the vertical motion of the AP per Hs = 1 m (it scales with Hs²), trapezoid rule on a "
           "uniform grid with step %.4f rad/s inside the frequency range common to both tables (%.3f–%.3f rad/s). "
           "*Band share*: fw_response's share of m0 from λ/L = 0.9–1.3 (the encounter-resonance band the closed "
           "form is known to miss at speed). *Wave energy outside grid*: fw_response's wave_energy_outside, the "
           "share of the sea's m0 outside the grid (the same for every source on that grid).\n",
           DW, lo, hi);
    m0_table("Deep water, 0 kn", cf, ve, "V", pd, "P", 0.0, INFINITY, &common);
    truncation_note(cf, ve, 0.0, &common, &vwide);
    m0_table("Deep water, 15 kn", cf, ve, "V", pd, "P", 15.0, INFINITY, &common);
    truncation_note(cf, ve, 15.0, &common, &vwide);
    m0_table("Deep water, 10 kn", cf, ve, "V", pd, "P", 10.0, INFINITY, &common);
    m0_table("h = 19.00 m (h/T = 2.0), 10 kn", cf, pd, "P", NULL, NULL, 10.0, DEPTH_HT20, &common);
    m0_table("h = 12.35 m (h/T = 1.3), 10 kn", cf, pd, "P", NULL, NULL, 10.0, DEPTH_HT13, &common);

    printf("\n### 4. Stern m0, closed form / PDStrip\n");
    stern_m0_check(cf, pd, &common);

    free(common.w);
    free(vwide.w);
    fw_rao_source_free(cf);
    fw_rao_source_free(ve);
    fw_rao_source_free(pd);
    fw_rao_table_free(tv);
    for (int i = 0; i < 3; i++) fw_rao_table_free(tp[i]);
    fw_rao_table_free(tpm);
    return 0;
}
