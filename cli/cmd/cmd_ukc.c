/* fairway ukc CASE.json — grounding risk of one transit; fairway motion CASE.json — the response. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "case/transit_case.h"

#define PI 3.14159265358979323846

static const char ukc_help[] =
    "usage: fairway ukc CASE.json [--simulate N] [--seed S] [-o FILE]\n"
    "\n"
    "Probability of touching the bottom during one transit, and the minimum safe\n"
    "underkeel clearance (thesis Eq. 5.1, 5.24-5.28, 5.29-5.37, 5.39, 6.4-6.6).\n"
    "For each channel segment (sub-passage) at the case's water level: squat, the\n"
    "available clearance kc after squat, the response of the ship's critical point\n"
    "to the sea state, the touch probability and beta, the clearance that an equal\n"
    "share of the acceptable risk alpha requires. The transit is allowed when kc >=\n"
    "beta in every segment. Prints JSON: m0, m2, m4 (of the critical segment, SI),\n"
    "squat_m, ukc_available_m, ukc_required_m (beta), p_touch_transit, extreme_m\n"
    "(the motion exceeded with probability alpha, Ochi), penetration_m (Eq. 5.29:\n"
    "extreme - beta), penetration_at_available_m (extreme - kc, if positive),\n"
    "allowed, warnings and a segments array.\n"
    "\n"
    "The case joins ship, channel, sea (with heading_deg relative to the ship, 180 =\n"
    "head seas, or direction_deg the waves come from with transit.heading_deg the\n"
    "course), transit {speed_kn, heading_deg, duration_s}, water_level_m (above\n"
    "chart datum), criterion {alpha}, rao {source: closed-form | veres | table |\n"
    "pdstrip, file(s)} or rao {source: strip, hull: particulars | {offsets_csv, lpp_m},\n"
    "kyy_m, lcg_m, vcg_m, n_panels, n_stations, omega_rad_s} (own strip theory,\n"
    "docs/strip_theory.md), optional squat {method} and omega_rad_s. See docs/formats.md.\n"
    "\n"
    "options:\n"
    "  --simulate N  also synthesise N Gaussian records of the critical segment's\n"
    "                motion over its duration and compare the fraction that touch\n"
    "                and the crossing rate with Eq. 5.24-5.25 (N <= 100000)\n"
    "  --seed S      random seed of the simulation (default 1)\n"
    "  -o FILE       write the JSON to FILE (atomically) instead of stdout\n"
    "  -h, --help    this help\n";

static const char motion_help[] =
    "usage: fairway motion CASE.json [--segment I] [-o FILE]\n"
    "\n"
    "Transfer function and response spectrum of the vertical motion of the ship's\n"
    "critical point (thesis Eq. 5.4-5.7) in the case's sea state, at the water depth\n"
    "of channel segment I (default 0) and the case's water level. Prints JSON with\n"
    "omega_rad_s (absolute wave frequency), omega_e_rad_s (signed encounter\n"
    "frequency, Eq. 5.6), heave_m_per_m, pitch_rad_per_m, rao_m_per_m (|H_z| at the\n"
    "critical point), s_wave_m2_s_per_rad, sr (|H_z|^2 S, the response density per\n"
    "unit absolute frequency, m^2 s/rad), and the moments m0, m2, m4 in encounter\n"
    "frequency. The case is that of fairway ukc.\n"
    "\n"
    "options:\n"
    "  --segment I  channel segment whose depth is used (0-based)\n"
    "  -o FILE      write the JSON to FILE (atomically) instead of stdout\n"
    "  -h, --help   this help\n";

/* Where the closed form is known to fail (docs/motion_validation.md). */
static void closed_form_warnings(transit_case *c, double h_over_t, double resonance_share)
{
    if (h_over_t < 3.0)
        transit_case_warn(c, "the closed-form transfer functions are not valid in shallow water (h/T = %.2f < 3): against PDStrip the stern motion is 1-22%% in short seas and up to 2x in long seas (docs/motion_validation.md); use a table source",
                          h_over_t);
    if (resonance_share > 0.3)
        transit_case_warn(c, "%.0f%% of the motion comes from waves of length 0.9-1.3 L, where the closed-form model misses the encounter resonance (by 2x or more at speed) and underestimates zero-speed heave: use a strip-theory or table source",
                          100.0 * resonance_share);
}

/* Common warnings from a transit result. */
static void result_warnings(transit_case *c, const fw_transit_result *r, const fw_segment_result *s)
{
    if (r->wave_energy_outside > 0.01)
        transit_case_warn(c, "%.1f%% of the sea's energy lies outside the frequencies with transfer-function data (%.3g..%.3g rad/s)",
                          100.0 * r->wave_energy_outside, c->grid.min, c->grid.max);
    if (c->rao_kind == TC_RAO_CLOSED) {
        double ht = INFINITY;
        for (size_t i = 0; i < c->nseg; i++) ht = fmin(ht, s[i].water_depth_m / c->tc.ship.draft_m);
        closed_form_warnings(c, ht, r->resonance_share);
    }
    for (size_t i = 0; i < c->nseg; i++)
        if (!s[i].squat.valid && s[i].squat.warning[0]) {
            transit_case_warn(c, "segments[%zu] squat: %s", i, s[i].squat.warning);
            break;
        }
}

static cJSON *segment_json(const transit_case *c, size_t i, const fw_segment_result *s, int *bad)
{
    cJSON *o = cJSON_CreateObject();
    if (c->segs[i].name) cJSON_AddStringToObject(o, "name", c->segs[i].name);
    *bad |= cli_add_number(o, "length_m", c->segs[i].length_m);
    *bad |= cli_add_number(o, "water_depth_m", s->water_depth_m);
    *bad |= cli_add_number(o, "depth_draft_ratio", s->water_depth_m / c->tc.ship.draft_m);
    *bad |= cli_add_number(o, "squat_m", s->squat_m);
    cJSON_AddStringToObject(o, "squat_method", fw_squat_method_name(s->squat.method));
    cJSON_AddBoolToObject(o, "squat_valid", s->squat.valid);
    *bad |= cli_add_number(o, "blockage", s->squat.blockage);
    *bad |= cli_add_number(o, "ukc_available_m", s->clearance_m);
    *bad |= cli_add_number(o, "duration_s", s->duration_s);
    *bad |= cli_add_number(o, "m0", s->response.m0);
    *bad |= cli_add_number(o, "m2", s->response.m2);
    *bad |= cli_add_number(o, "m4", s->response.m4);
    *bad |= cli_add_number(o, "significant_motion_m", s->response.significant_m);
    *bad |= cli_add_number(o, "p_touch", s->p_touch);
    *bad |= cli_add_number(o, "ukc_required_m", s->beta_m);
    *bad |= cli_add_number(o, "margin_m", s->margin_m);
    cJSON_AddBoolToObject(o, "allowed", s->allowed);
    return o;
}

/* Gaussian records of the motion as sums of harmonics at the encounter
 * frequencies of the grid, Rayleigh amplitudes, random phases (stream r). */
static void simulate(const transit_case *c, const fw_transit_tf *tf, double kc, double dur, size_t nrec,
                     unsigned long long seed, double *p_sim, double *rate_sim, double *ci_lo, double *ci_hi)
{
    size_t n = tf->n;
    double *a = malloc(n * sizeof *a), *we = malloc(n * sizeof *we);
    double *cr = malloc(n * sizeof *cr), *ci = malloc(n * sizeof *ci), *rr = malloc(n * sizeof *rr), *ri = malloc(n * sizeof *ri);
    /* time step: 1/20 of the shortest encounter period with energy */
    double wmax = 0.0;
    for (size_t k = 0; k < n; k++) if (fabs(tf->omega_e[k]) > wmax && tf->h2[k] > 0) wmax = fabs(tf->omega_e[k]);
    double dt = wmax > 0 ? 2.0 * PI / wmax / 20.0 : 1.0;
    size_t steps = (size_t)ceil(dur / dt);
    size_t touched = 0;
    double crossings = 0.0;
    for (size_t r = 0; r < nrec; r++) {
        fw_rng g;
        fw_rng_init(&g, seed, r);
        for (size_t k = 0; k < n; k++) {
            double dw = k == 0 ? tf->omega[1] - tf->omega[0] : k == n - 1 ? tf->omega[n - 1] - tf->omega[n - 2]
                                                                        : 0.5 * (tf->omega[k + 1] - tf->omega[k - 1]);
            double s = tf->h2[k] * fw_spectrum_eval(&c->sea, tf->omega[k]);
            a[k] = sqrt(2.0 * s * dw) * sqrt(-log(fw_rng_uniform(&g)));
            double ph = 2.0 * PI * fw_rng_uniform(&g);
            we[k] = tf->omega_e[k];
            cr[k] = a[k] * cos(ph);
            ci[k] = a[k] * sin(ph);
            rr[k] = cos(we[k] * dt);
            ri[k] = sin(we[k] * dt);
        }
        double prev = 0.0;
        int hit = 0;
        for (size_t j = 0; j <= steps; j++) {
            double z = 0.0;
            for (size_t k = 0; k < n; k++) {
                z += cr[k];
                double t0 = cr[k] * rr[k] - ci[k] * ri[k];
                ci[k] = cr[k] * ri[k] + ci[k] * rr[k];
                cr[k] = t0;
            }
            if (j > 0 && prev > -kc && z <= -kc) { crossings += 1.0; hit = 1; }
            prev = z;
        }
        touched += hit;
    }
    double N = (double)nrec, p = touched / N;
    *p_sim = p;
    *rate_sim = crossings / (N * steps * dt);
    /* Wilson 95% interval */
    double z = 1.959963984540054, den = 1 + z * z / N;
    double mid = (p + z * z / (2 * N)) / den, half = z * sqrt(p * (1 - p) / N + z * z / (4 * N * N)) / den;
    *ci_lo = mid - half;
    *ci_hi = mid + half;
    free(a); free(we); free(cr); free(ci); free(rr); free(ri);
}

int cmd_ukc(int argc, char **argv)
{
    const char *in = NULL, *out = NULL;
    size_t nsim = 0, seed = 1;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) { fputs(ukc_help, stdout); return EXIT_OK; }
        else if (!strcmp(a, "-o")) { if (!v) { cli_error("-o: missing file name"); return EXIT_USAGE; } out = v; i++; }
        else if (!strcmp(a, "--simulate")) {
            if (cli_parse_size("--simulate", v, &nsim)) return EXIT_USAGE;
            if (nsim < 1 || nsim > 100000) { cli_error("--simulate: must be in 1..100000, got %zu", nsim); return EXIT_USAGE; }
            i++;
        } else if (!strcmp(a, "--seed")) { if (cli_parse_size("--seed", v, &seed)) return EXIT_USAGE; i++; }
        else if (a[0] == '-' && a[1]) { cli_error("ukc: unknown option '%s' (see fairway ukc --help)", a); return EXIT_USAGE; }
        else if (!in) in = a;
        else { cli_error("ukc: more than one case file given ('%s')", a); return EXIT_USAGE; }
    }
    if (!in) { cli_error("ukc: missing CASE.json (see fairway ukc --help)"); return EXIT_USAGE; }
    transit_case c;
    int rc = transit_case_load(in, &c);
    if (rc) return rc;
    fw_error err = {0};
    fw_transit *t = fw_transit_new(&c.tc, c.src, c.grid.omega, c.grid.n, &err);
    if (!t) {
        rc = transit_case_core_error(&c, &err);
        transit_case_free(&c);
        return rc;
    }
    fw_segment_result *s = calloc(c.nseg, sizeof *s);
    fw_transit_result r;
    if (!s) { cli_error("out of memory"); fw_transit_free(t); transit_case_free(&c); return EXIT_COMPUTE; }
    if (fw_transit_assess(t, &c.sea, c.alpha, &r, s, &err) != FW_OK) {
        rc = transit_case_core_error(&c, &err);
        goto done;
    }
    result_warnings(&c, &r, s);
    {
        const fw_segment_result *k = &s[r.critical_segment];
        cJSON *o = cJSON_CreateObject();
        int bad = 0;
        cJSON_AddStringToObject(o, "rao_source", c.rao_name);
        bad |= cli_add_number(o, "heading_deg", c.heading_deg);
        bad |= cli_add_number(o, "speed_kn", c.tc.speed_m_s / FW_KNOT_M_S);
        bad |= cli_add_number(o, "alpha", c.alpha);
        bad |= cli_add_number(o, "duration_s", r.duration_s);
        bad |= cli_add_number(o, "critical_point_x_m", fw_ship_critical_x(&c.tc.ship));
        bad |= cli_add_number(o, "critical_segment", (double)r.critical_segment);
        bad |= cli_add_number(o, "m0", k->response.m0);
        bad |= cli_add_number(o, "m2", k->response.m2);
        bad |= cli_add_number(o, "m4", k->response.m4);
        bad |= cli_add_number(o, "significant_motion_m", k->response.significant_m);
        bad |= cli_add_number(o, "squat_m", k->squat_m);
        bad |= cli_add_number(o, "ukc_available_m", k->clearance_m);
        bad |= cli_add_number(o, "ukc_required_m", k->beta_m);
        bad |= cli_add_number(o, "margin_m", r.min_margin_m);
        bad |= cli_add_number(o, "p_touch_transit", r.p_touch);
        if (r.have_extreme) {
            bad |= cli_add_number(o, "bandwidth_eps", r.extreme.eps);
            bad |= cli_add_number(o, "extreme_m", r.extreme.eta_bar_m);
            bad |= cli_add_number(o, "extreme_asymptotic_m", r.extreme.eta_asymptotic_m);
            bad |= cli_add_number(o, "penetration_m", r.penetration_m);
            bad |= cli_add_number(o, "penetration_at_available_m", fmax(0.0, r.extreme.eta_bar_m - k->clearance_m));
        }
        cJSON_AddBoolToObject(o, "allowed", r.allowed);
        if (nsim) {
            double p, rate, lo, hi;
            simulate(&c, fw_transit_segment_tf(t, r.critical_segment), k->clearance_m, k->duration_s, nsim,
                     (unsigned long long)seed, &p, &rate, &lo, &hi);
            cJSON *sim = cJSON_AddObjectToObject(o, "simulation");
            bad |= cli_add_number(sim, "records", (double)nsim);
            bad |= cli_add_number(sim, "seed", (double)seed);
            bad |= cli_add_number(sim, "p_touch_simulated", p);
            bad |= cli_add_number(sim, "p_touch_ci95_low", lo);
            bad |= cli_add_number(sim, "p_touch_ci95_high", hi);
            bad |= cli_add_number(sim, "p_touch_rice_poisson", k->p_touch);
            bad |= cli_add_number(sim, "crossing_rate_simulated_per_s", rate);
            bad |= cli_add_number(sim, "crossing_rate_rice_per_s", fw_crossing_rate(k->response.m0, k->response.m2, k->clearance_m));
            cJSON_AddBoolToObject(sim, "agrees", k->p_touch >= lo && k->p_touch <= hi);
        }
        cJSON *segs = cJSON_AddArrayToObject(o, "segments");
        for (size_t i = 0; i < c.nseg; i++) cJSON_AddItemToArray(segs, segment_json(&c, i, &s[i], &bad));
        transit_case_warnings_json(&c, cJSON_AddArrayToObject(o, "warnings"));
        rc = bad ? EXIT_COMPUTE : cli_write_json(out, o);
        cJSON_Delete(o);
    }
done:
    free(s);
    fw_transit_free(t);
    transit_case_free(&c);
    return rc;
}

int cmd_motion(int argc, char **argv)
{
    const char *in = NULL, *out = NULL;
    size_t seg = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) { fputs(motion_help, stdout); return EXIT_OK; }
        else if (!strcmp(a, "-o")) { if (!v) { cli_error("-o: missing file name"); return EXIT_USAGE; } out = v; i++; }
        else if (!strcmp(a, "--segment")) { if (cli_parse_size("--segment", v, &seg)) return EXIT_USAGE; i++; }
        else if (a[0] == '-' && a[1]) { cli_error("motion: unknown option '%s' (see fairway motion --help)", a); return EXIT_USAGE; }
        else if (!in) in = a;
        else { cli_error("motion: more than one case file given ('%s')", a); return EXIT_USAGE; }
    }
    if (!in) { cli_error("motion: missing CASE.json (see fairway motion --help)"); return EXIT_USAGE; }
    transit_case c;
    int rc = transit_case_load(in, &c);
    if (rc) return rc;
    if (seg >= c.nseg) {
        cli_error("--segment: %zu is not a segment of the channel (0..%zu)", seg, c.nseg - 1);
        transit_case_free(&c);
        return EXIT_USAGE;
    }
    fw_error err = {0};
    double depth = c.segs[seg].depth_below_datum_m + c.tc.water_level_m;
    if (!(depth > c.tc.ship.draft_m)) {
        cli_error("%s: segments[%zu]: no clearance left before waves: depth %.3f m, draft %.3f m", in, seg, depth, c.tc.ship.draft_m);
        transit_case_free(&c);
        return EXIT_USAGE;
    }
    fw_rao_query q = {c.tc.speed_m_s, c.tc.heading_rad, depth};
    double x = fw_ship_critical_x(&c.tc.ship);
    size_t n = c.grid.n;
    fw_complex *hv = malloc(n * sizeof *hv), *pt = malloc(n * sizeof *pt);
    double *ha = malloc(n * sizeof *ha), *pa = malloc(n * sizeof *pa), *sw = malloc(n * sizeof *sw), *sr = malloc(n * sizeof *sr);
    fw_transit_tf *tf = NULL;
    if (!hv || !pt || !ha || !pa || !sw || !sr) { cli_error("out of memory"); rc = EXIT_COMPUTE; goto done; }
    if (c.src->eval(c.src->ctx, &q, c.grid.omega, n, hv, pt, NULL, &err) != FW_OK) { rc = transit_case_core_error(&c, &err); goto done; }
    tf = fw_transit_tf_new(c.src, &q, x, c.tc.ship.lpp_m, c.grid.omega, n, c.tc.g, &err);
    if (!tf) { rc = transit_case_core_error(&c, &err); goto done; }
    fw_response resp;
    if (fw_response_compute(tf, &c.sea, &resp, sr, &err) != FW_OK) { rc = transit_case_core_error(&c, &err); goto done; }
    for (size_t i = 0; i < n; i++) {
        ha[i] = hypot(hv[i].re, hv[i].im);
        pa[i] = hypot(pt[i].re, pt[i].im);
        sw[i] = fw_spectrum_eval(&c.sea, c.grid.omega[i]);
    }
    if (resp.wave_energy_outside > 0.01)
        transit_case_warn(&c, "%.1f%% of the sea's energy lies outside the frequencies with transfer-function data", 100.0 * resp.wave_energy_outside);
    if (c.rao_kind == TC_RAO_CLOSED) closed_form_warnings(&c, depth / c.tc.ship.draft_m, resp.resonance_share);
    {
        cJSON *o = cJSON_CreateObject();
        int bad = 0;
        cJSON_AddStringToObject(o, "rao_source", c.rao_name);
        bad |= cli_add_number(o, "segment", (double)seg);
        bad |= cli_add_number(o, "water_depth_m", depth);
        bad |= cli_add_number(o, "speed_kn", c.tc.speed_m_s / FW_KNOT_M_S);
        bad |= cli_add_number(o, "heading_deg", c.heading_deg);
        bad |= cli_add_number(o, "critical_point_x_m", x);
        bad |= !cli_add_array(o, "omega_rad_s", c.grid.omega, n);
        bad |= !cli_add_array(o, "omega_e_rad_s", tf->omega_e, n);
        bad |= !cli_add_array(o, "heave_m_per_m", ha, n);
        bad |= !cli_add_array(o, "pitch_rad_per_m", pa, n);
        bad |= !cli_add_array(o, "rao_m_per_m", tf->hz_abs, n);
        bad |= !cli_add_array(o, "s_wave_m2_s_per_rad", sw, n);
        bad |= !cli_add_array(o, "sr", sr, n);
        bad |= cli_add_number(o, "m0", resp.m0);
        bad |= cli_add_number(o, "m2", resp.m2);
        bad |= cli_add_number(o, "m4", resp.m4);
        bad |= cli_add_number(o, "significant_motion_m", resp.significant_m);
        bad |= cli_add_number(o, "tz_encounter_s", resp.tz_e_s);
        bad |= cli_add_number(o, "wave_energy_outside", resp.wave_energy_outside);
        bad |= cli_add_number(o, "resonance_share", resp.resonance_share);
        transit_case_warnings_json(&c, cJSON_AddArrayToObject(o, "warnings"));
        rc = bad ? EXIT_COMPUTE : cli_write_json(out, o);
        cJSON_Delete(o);
    }
done:
    fw_transit_tf_free(tf);
    free(hv); free(pt); free(ha); free(pa); free(sw); free(sr);
    transit_case_free(&c);
    return rc;
}
