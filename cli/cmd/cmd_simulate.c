/* fairway simulate CASE.json / fairway optimize CASE.json — lifetime channel simulation (thesis Ch. 6). */
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>
#include <unistd.h>

#include "case/csv.h"
#include "case/env_json.h"
#include "fairway/simulate.h"
#include "cli.h"
#include "case/transit_case.h"

#define PI 3.14159265358979323846
#define SIM_MAX_SEG 1000
#define SIM_MAX_GRID 32

static const char simulate_help[] =
    "usage: fairway simulate CASE.json [--replications N] [--seed S] [--threads T] [--quiet] [-o FILE]\n"
    "       fairway optimize CASE.json [--replications N] [--seed S] [--threads T] [--quiet] [-o FILE]\n"
    "                                  [--csv FILE]\n"
    "\n"
    "Lifetime simulation of a channel (thesis Ch. 6, Fig. 6.6, Table 6.4): loaded ships depart at\n"
    "exponential intervals (Eq. 6.1-6.3); each is checked against the entrance rule kc_i >= beta_i\n"
    "(Eq. 6.6) under the generated tide and sea state, waits in steps for water (and, with persistence,\n"
    "weather) up to the planning horizon, or is loaded to the draft of the best window and topped up.\n"
    "simulate runs the case's scenario; optimize the grid bed levels x speeds x ships per year, with the\n"
    "bed level of least total cost for each speed and traffic. docs/simulation.md defines every output.\n"
    "\n"
    "options:\n"
    "  --replications N  replications per scenario (default: the case's, else 50)\n"
    "  --seed S          seed of the random streams (default: the case's, else 1)\n"
    "  --threads T       worker threads (default 1); results do not depend on T\n"
    "  --quiet           no progress bar on stderr\n"
    "  --csv FILE        (optimize) the scenario table as CSV\n"
    "  -o FILE           write the JSON to FILE (atomically) instead of stdout\n"
    "  -h, --help        this help\n";

typedef struct sim_case {
    const char *file;
    fw_ship ship;
    case_channel channel;      /* the existing condition (case_parse_channel) */
    fw_channel_segment *segs;  /* = channel.segs */
    size_t nseg;               /* = channel.n */
    double speed_kn, alpha, heading_deg;
    double omega[200];
    size_t n_omega;
    fw_tide tide;
    fw_level_series levels;    /* a water-level record instead of the harmonic tide (have_levels) */
    int have_levels;
    csv_table lv;              /* owns the record's columns */
    char tide_file[512];       /* the record's file name as given */
    int have_targets;          /* the tide file's calibration.targets (Table 6.1) */
    fw_tide_targets targets;
    transit_case rao;          /* only its RAO source (transit_case_parse_rao) */
    fw_rao_source *rao_src;    /* a table source, made once and shared (fw_rao_factory_shared) */
    fw_rao_source *strip_src;  /* strip: the table behind rao_src (a depth view of it) */
    fw_climate *climate;
    fw_climate_info cinfo;
    fw_climate_mode mode;
    double days, ships_per_year, bed_level_m, wait_step_h, horizon_h, persistence_h, others_heading_deg;
    double level_bin_m, draft_min_m, tpc;
    size_t replications;
    double seed;
    double c_wait, c_topup, c_dredge, rate, life, maint;
    double g_bed[SIM_MAX_GRID], g_speed[SIM_MAX_GRID], g_ships[SIM_MAX_GRID];
    size_t n_bed, n_speed, n_ships;
} sim_case;

static void sim_case_free(sim_case *c)
{
    if (!c) return;
    fw_climate_free(c->climate);
    fw_rao_source_free(c->rao_src);
    fw_rao_source_free(c->strip_src);
    transit_case_free(&c->rao);
    case_channel_free(&c->channel);
    csv_free(&c->lv);
    free(c);
}

/* The tide as a water-level record: a CSV file with columns time_h and level_m (docs/formats.md). */
static int load_level_series(const char *file, const char *name, sim_case *c)
{
    char *path = env_path_join(file, name);
    if (!path) { cli_error("out of memory"); return EXIT_COMPUTE; }
    snprintf(c->tide_file, sizeof c->tide_file, "%s", name);
    int rc = csv_read(path, &c->lv);
    const double *t = NULL, *z = NULL;
    for (size_t j = 0; !rc && j < c->lv.ncols; j++) {
        if (!strcmp(c->lv.names[j], "time_h")) t = c->lv.cols[j];
        else if (!strcmp(c->lv.names[j], "level_m")) z = c->lv.cols[j];
    }
    if (!rc && (!t || !z)) {
        cli_error("%s: expected the columns time_h and level_m, '%s' is missing", path, t ? "level_m" : "time_h");
        rc = EXIT_USAGE;
    }
    if (!rc && c->lv.nrows < 2) {
        cli_error("%s: a water-level record needs at least 2 rows, got %zu", path, c->lv.nrows);
        rc = EXIT_USAGE;
    }
    for (size_t i = 1; !rc && i < c->lv.nrows; i++)
        if (!(t[i] > t[i - 1])) { /* line i + 2 of the file (after the header) */
            cli_error("%s:%zu: time_h: times must increase, %g h after %g h", path, i + 2, t[i], t[i - 1]);
            rc = EXIT_USAGE;
        }
    if (!rc) {
        fw_level_series ls = {t, z, c->lv.nrows, 0.0, 0.0};
        fw_error err = {0};
        if (fw_level_series_validate(&ls, &err) != FW_OK) {
            cli_error("%s: %s: %s", path, !strcmp(err.field, "times") ? "time_h" : "level_m", err.message);
            rc = EXIT_USAGE;
        } else {
            c->levels = ls;
            c->have_levels = 1;
        }
    }
    free(path);
    return rc;
}

/* calibration.targets of a tide file or object (Table 6.1), if given: shown beside the generated statistics. */
static void load_tide_targets(const char *file, const cJSON *tn, sim_case *c)
{
    cJSON *owned = NULL;
    const cJSON *o = tn;
    if (cJSON_IsString(tn)) {
        char *path = env_path_join(file, tn->valuestring);
        owned = path ? cli_load_json(path) : NULL;
        free(path);
        o = owned;
    }
    const cJSON *cal = o ? cJSON_GetObjectItemCaseSensitive(o, "calibration") : NULL;
    const cJSON *tg = cal ? cJSON_GetObjectItemCaseSensitive(cal, "targets") : NULL;
    const cJSON *m = tg ? cJSON_GetObjectItemCaseSensitive(tg, "mean_m") : NULL;
    const cJSON *p1 = tg ? cJSON_GetObjectItemCaseSensitive(tg, "p1_m") : NULL;
    const cJSON *p99 = tg ? cJSON_GetObjectItemCaseSensitive(tg, "p99_m") : NULL;
    if (cJSON_IsNumber(m) && cJSON_IsNumber(p1) && cJSON_IsNumber(p99)) {
        c->targets.mean_m = m->valuedouble;
        c->targets.p1_m = p1->valuedouble;
        c->targets.p99_m = p99->valuedouble;
        c->have_targets = 1;
    }
    cJSON_Delete(owned);
}

/* A source for any other kind of transit_case (e.g. a draft-dependent one): asked again for each draft. */
static fw_rao_source *case_rao_factory(const fw_ship *ship, void *ctx, fw_error *err)
{
    return transit_case_source_for((const transit_case *)ctx, ship, err);
}

static int bed_ok(const char *f, const char *path, double b)
{
    if (!(b < 0.0)) {
        cli_error("%s: %s: the bed level must be below chart datum (negative), got %g m", f, path, b);
        return EXIT_USAGE;
    }
    if (b < -100.0) { cli_error("%s: %s: %g m is below -100 m", f, path, b); return EXIT_USAGE; }
    return 0;
}

static int list(const char *f, const cJSON *o, const char *key, double lo, double hi, double *v, size_t *n)
{
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(o, key);
    if (!a) return 0;
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) < 1 || cJSON_GetArraySize(a) > SIM_MAX_GRID) {
        cli_error("%s: grid.%s: expected an array of 1..%d numbers", f, key, SIM_MAX_GRID);
        return EXIT_USAGE;
    }
    size_t i = 0;
    for (const cJSON *e = a->child; e; e = e->next, i++) {
        char p[64];
        snprintf(p, sizeof p, "grid.%s[%zu]", key, i);
        if (!cJSON_IsNumber(e)) { cli_error("%s: %s: expected a number", f, p); return EXIT_USAGE; }
        v[i] = e->valuedouble;
        if (!strcmp(key, "bed_level_m")) {
            int rc = bed_ok(f, p, v[i]);
            if (rc) return rc;
        } else if (!(v[i] > lo && v[i] <= hi)) {
            cli_error("%s: %s: must be in (%g, %g], got %g", f, p, lo, hi, v[i]);
            return EXIT_USAGE;
        }
    }
    *n = i;
    return 0;
}

static int parse_case(const char *file, sim_case *c)
{
    memset(c, 0, sizeof *c);
    c->file = file;
    cJSON *root = cli_load_json(file);
    if (!root) return EXIT_USAGE;
    int rc = 0;
    const cJSON *o = NULL, *s = NULL;
    static const char *const top[] = {"title", "note", "ship", "channel", "transit", "criterion", "rao", "tide",
                                      "waves", "simulation", "costs", "grid", NULL};
    if ((rc = cli_check_keys(file, root, "", top))) goto done;
    if ((rc = case_parse_ship(file, root, &c->ship, &c->tpc))) goto done;
    /* channel: the existing condition */
    if ((rc = case_parse_channel(file, root, &c->channel))) goto done;
    c->segs = c->channel.segs;
    c->nseg = c->channel.n;
    /* transit, criterion, rao */
    if ((rc = cli_get_object(file, root, "", "transit", 1, &o))) goto done;
    static const char *const tk[] = {"speed_kn", NULL};
    if ((rc = cli_check_keys(file, o, "transit", tk))) goto done;
    if ((rc = cli_get_number(file, o, "transit", "speed_kn", 1, &c->speed_kn, NULL))) goto done;
    if (!(c->speed_kn > 0.0 && c->speed_kn <= 30.0)) {
        cli_error("%s: transit.speed_kn: must be in (0, 30] kn, got %g", file, c->speed_kn);
        rc = EXIT_USAGE;
        goto done;
    }
    if ((rc = cli_get_object(file, root, "", "criterion", 1, &o))) goto done;
    if ((rc = cli_get_number(file, o, "criterion", "alpha", 1, &c->alpha, NULL))) goto done;
    if (!(c->alpha > 0.0 && c->alpha < 1.0)) {
        cli_error("%s: criterion.alpha: must be a probability in (0, 1), got %g", file, c->alpha);
        rc = EXIT_USAGE;
        goto done;
    }
    /* the RAO source, as fairway ukc reads it (closed-form, veres, table, pdstrip, strip) */
    c->rao.tc.ship = c->ship; /* a strip hull "particulars" is made from the ship */
    if ((rc = transit_case_parse_rao(file, root, &c->rao))) goto done;
    if (c->rao.rao_kind == TC_RAO_TABLE && !c->rao.is_strip) {
        fw_error err = {0};
        c->rao_src = fw_rao_source_from_table(c->rao.table, &err);
        if (!c->rao_src) { rc = cli_core_error(file, "rao", &err); goto done; }
    }
    /* tide (harmonic, or a water-level record) and waves */
    const cJSON *tn = cJSON_GetObjectItemCaseSensitive(root, "tide");
    if (!tn) { cli_error("%s: tide: missing (a file name or an object)", file); rc = EXIT_USAGE; goto done; }
    const char *series = NULL;
    if (cJSON_IsString(tn)) {
        size_t l = strlen(tn->valuestring);
        if (l >= 4 && !strcasecmp(tn->valuestring + l - 4, ".csv")) series = tn->valuestring;
    } else if (cJSON_IsObject(tn) && cJSON_GetObjectItemCaseSensitive(tn, "series_file")) {
        static const char *const lk[] = {"series_file", "source", "note", NULL};
        if ((rc = cli_check_keys(file, tn, "tide", lk))) goto done;
        if ((rc = cli_get_string(file, tn, "tide", "series_file", 1, &series))) goto done;
    }
    if (series) {
        if ((rc = load_level_series(file, series, c))) goto done;
    } else {
        if ((rc = env_load_tide(file, tn, "tide", &c->tide))) goto done;
        load_tide_targets(file, tn, c);
    }
    const cJSON *wn = cJSON_GetObjectItemCaseSensitive(root, "waves");
    if (wn && !cJSON_IsNull(wn)) {
        if ((rc = env_load_climate(file, wn, "waves", &c->climate, &c->cinfo))) goto done;
    }
    /* simulation */
    c->days = 360.0;
    c->wait_step_h = 0.25;
    c->horizon_h = 72.0;
    c->others_heading_deg = 180.0;
    c->replications = 50;
    c->seed = 1.0;
    c->bed_level_m = NAN;
    c->ships_per_year = NAN;
    if ((rc = cli_get_object(file, root, "", "simulation", 1, &s))) goto done;
    static const char *const mk[] = {"days", "ships_per_year", "bed_level_m", "existing_bed_level_m", "replications",
                                     "seed", "wait_step_h", "horizon_h", "persistence_h", "sampling",
                                     "others_heading_deg", "level_bin_m", "draft_min_m", NULL};
    if ((rc = cli_check_keys(file, s, "simulation", mk))) goto done;
    if ((rc = cli_get_positive(file, s, "simulation", "days", 0, &c->days, NULL))) goto done;
    if ((rc = cli_get_positive(file, s, "simulation", "ships_per_year", 1, &c->ships_per_year, NULL))) goto done;
    if ((rc = cli_get_number(file, s, "simulation", "bed_level_m", 1, &c->bed_level_m, NULL))) goto done;
    if ((rc = bed_ok(file, "simulation.bed_level_m", c->bed_level_m))) goto done;
    size_t nrep = 0;
    int got = 0;
    if ((rc = cli_get_count(file, s, "simulation", "replications", 0, 1, 100000, &nrep, &got))) goto done;
    if (got) c->replications = nrep;
    if ((rc = cli_get_number(file, s, "simulation", "seed", 0, &c->seed, NULL))) goto done;
    if ((rc = cli_get_positive(file, s, "simulation", "wait_step_h", 0, &c->wait_step_h, NULL))) goto done;
    if ((rc = cli_get_positive(file, s, "simulation", "horizon_h", 0, &c->horizon_h, NULL))) goto done;
    if ((rc = cli_get_number(file, s, "simulation", "persistence_h", 0, &c->persistence_h, NULL))) goto done;
    if ((rc = cli_get_number(file, s, "simulation", "others_heading_deg", 0, &c->others_heading_deg, NULL))) goto done;
    if ((rc = cli_get_positive(file, s, "simulation", "level_bin_m", 0, &c->level_bin_m, NULL))) goto done;
    if ((rc = cli_get_positive(file, s, "simulation", "draft_min_m", 0, &c->draft_min_m, NULL))) goto done;
    const char *smp = NULL;
    if ((rc = cli_get_string(file, s, "simulation", "sampling", 0, &smp))) goto done;
    if (smp && strcmp(smp, "table") && strcmp(smp, "gamma")) {
        cli_error("%s: simulation.sampling: expected table or gamma, got '%s'", file, smp);
        rc = EXIT_USAGE;
        goto done;
    }
    c->mode = smp && !strcmp(smp, "gamma") ? FW_CLIMATE_GAMMA : FW_CLIMATE_TABLE;
    /* costs (Table 6.4) */
    c->c_wait = 35.0;
    c->c_topup = 20.0;
    c->c_dredge = 4.0;
    c->rate = 0.05;
    c->life = 30.0;
    o = NULL;
    if ((rc = cli_get_object(file, root, "", "costs", 0, &o))) goto done;
    if (o) {
        static const char *const ok[] = {"waiting_usd_per_h", "topup_usd_per_t", "dredging_usd_per_m3",
                                         "discount_rate", "life_years", "maintenance_fraction_per_year", NULL};
        if ((rc = cli_check_keys(file, o, "costs", ok))) goto done;
        if ((rc = cli_get_number(file, o, "costs", "waiting_usd_per_h", 0, &c->c_wait, NULL))) goto done;
        if ((rc = cli_get_number(file, o, "costs", "topup_usd_per_t", 0, &c->c_topup, NULL))) goto done;
        if ((rc = cli_get_number(file, o, "costs", "dredging_usd_per_m3", 0, &c->c_dredge, NULL))) goto done;
        if ((rc = cli_get_number(file, o, "costs", "discount_rate", 0, &c->rate, NULL))) goto done;
        if ((rc = cli_get_number(file, o, "costs", "life_years", 0, &c->life, NULL))) goto done;
        if ((rc = cli_get_number(file, o, "costs", "maintenance_fraction_per_year", 0, &c->maint, NULL))) goto done;
        if (c->c_wait < 0 || c->c_topup < 0 || c->c_dredge < 0 || !(c->rate > -1.0) || c->life < 0 || c->life > 200 ||
            c->maint < 0) {
            cli_error("%s: costs: prices must be >= 0, discount_rate > -1, life_years in 0..200", file);
            rc = EXIT_USAGE;
            goto done;
        }
    }
    /* grid (optimize) */
    o = NULL;
    if ((rc = cli_get_object(file, root, "", "grid", 0, &o))) goto done;
    if (o) {
        static const char *const ok[] = {"bed_level_m", "speed_kn", "ships_per_year", NULL};
        if ((rc = cli_check_keys(file, o, "grid", ok))) goto done;
        if ((rc = list(file, o, "bed_level_m", 0, 0, c->g_bed, &c->n_bed))) goto done;
        if ((rc = list(file, o, "speed_kn", 0.0, 30.0, c->g_speed, &c->n_speed))) goto done;
        if ((rc = list(file, o, "ships_per_year", 0.0, 1e5, c->g_ships, &c->n_ships))) goto done;
    }
    c->n_omega = 120;
    fw_grid_uniform(0.05, 3.0, c->n_omega, c->omega, NULL);
done:
    cJSON_Delete(root);
    return rc;
}


/* The strip source (docs/strip_theory.md) in a simulation: one table, computed before the runs, for
 * every speed of the case and its grid, headings from beam to head seas (the climate's directions fold
 * into 90..180 deg for the Cam Pha approach; others are interpolated or refused by the table), and
 * water depths on h/T nodes that bracket every depth the bed levels and the tide can give, at the
 * design draft. Lighter drafts (partial loading) use the design draft's transfer functions
 * (interpolated at their own h/T): an approximation stated in docs/simulation.md. */
static int sim_strip_table(sim_case *c, size_t threads)
{
    double sp[SIM_MAX_GRID + 1];
    size_t ns = 0;
    sp[ns++] = c->speed_kn * FW_KNOT_M_S;
    for (size_t i = 0; i < c->n_speed; i++) sp[ns++] = c->g_speed[i] * FW_KNOT_M_S;
    ns = cli_sort_uniq(sp, ns);
    static const double head_deg[] = {90.0, 120.0, 150.0, 180.0};
    double hd[sizeof head_deg / sizeof head_deg[0]];
    for (size_t i = 0; i < sizeof hd / sizeof hd[0]; i++) hd[i] = head_deg[i] * PI / 180.0;
    /* depth range: deepest and shallowest bed of any option, extreme levels of the tide */
    double dmin = INFINITY, dmax = 0.0;
    for (size_t i = 0; i < c->nseg; i++) {
        double d = c->segs[i].depth_below_datum_m;
        dmin = fmin(dmin, d);
        dmax = fmax(dmax, d);
        for (size_t b = 0; b < c->n_bed; b++) dmax = fmax(dmax, fmax(d, -c->g_bed[b]));
        if (!isnan(c->bed_level_m)) dmax = fmax(dmax, fmax(d, -c->bed_level_m));
    }
    double lo = 0.0, hi = 0.0;
    if (c->have_levels) {
        lo = INFINITY;
        hi = -INFINITY;
        for (size_t i = 0; i < c->levels.n; i++) { lo = fmin(lo, c->levels.z_m[i]); hi = fmax(hi, c->levels.z_m[i]); }
    } else {
        double a = 0.0;
        for (size_t i = 0; i < c->tide.n; i++) a += c->tide.c[i].amplitude_m;
        double r = fabs(c->tide.residual.mean_m) + 8.0 * c->tide.residual.sd_m;
        lo = c->tide.z0_m - a - r;
        hi = c->tide.z0_m + a + r;
    }
    double T = c->ship.draft_m, rmin = (dmin + lo) / T, rmax = (dmax + hi) / T;
    static const double ratio[] = {1.01, 1.05, 1.1, 1.2, 1.35, 1.55, 2.0, 3.0, 4.0};
    const size_t nr = sizeof ratio / sizeof ratio[0];
    double dep[sizeof ratio / sizeof ratio[0] + 1];
    size_t nd = 0;
    for (size_t i = 0; i < nr; i++) {
        int below = i + 1 < nr && ratio[i + 1] <= rmin, above = i > 0 && ratio[i - 1] >= rmax;
        if (!below && !above) dep[nd++] = ratio[i] * T;
    }
    if (rmax > ratio[nr - 1]) dep[nd++] = INFINITY; /* beyond h/T 4: up to deep water */
    fw_strip_grid g = {sp, ns, hd, sizeof hd / sizeof hd[0], c->rao.strip_omega, c->rao.strip_n_omega, dep, nd};
    fw_strip_ship ship = c->rao.strip_ship;
    ship.draft_m = T;
    fw_strip_info info;
    fw_error err = {0};
    fw_rao_table *t = NULL;
    if (transit_case_strip_compute(&ship, &g, threads, &t, &info, &err) != FW_OK) return cli_core_error(c->file, "rao", &err);
    /* the table's depths start at 1.01 T: a shallower depth (the tide below the bed options' reach) leaves
     * no clearance after squat, so the transit fails on clearance; such depths read the 1.01 T node */
    c->strip_src = fw_rao_source_from_table(t, &err);
    fw_rao_table_free(t);
    c->rao_src = c->strip_src ? fw_rao_depth_view(c->strip_src, 1.0, dep[0], &err) : NULL;
    if (!c->rao_src) return cli_core_error(c->file, "rao", &err);
    c->rao.rao_kind = TC_RAO_TABLE;
    if (info.n_regularised)
        fprintf(stderr, "fairway: warning: %s: strip: %zu of %zu transfer-function points have |omega_e| < 2U/L and were blended to the quasi-static response (docs/strip_theory.md)\n",
                c->file, info.n_regularised, info.n_points);
    return 0;
}

/* ---- one scenario over replications, on T threads ---- */

typedef struct sim_outputs {
    double departures, waiting_h, waiting_h_per_ship, topups, topup_tonnes, expected_touches, utilisation;
    double cost_waiting, cost_topup, cost_operation;
} sim_outputs;

#define N_OUT 10
static const char *const out_names[N_OUT] = {"departures", "waiting_h", "waiting_h_per_ship", "topups_per_year",
                                             "topup_tonnes", "expected_touches", "utilisation",
                                             "cost_waiting_usd", "cost_topup_usd", "cost_operation_usd"};

/* The progress bar on stderr (a terminal, not --quiet): one line for the whole command, redrawn in place. */
typedef struct progress {
    int on;
    const char *what;    /* "simulate", "optimize" */
    const char *unit;    /* "replications", "scenarios"; NULL: show the scenario scen of nscen */
    size_t base, total;  /* work done before this scenario, and in all */
    size_t scen, nscen;
    struct timespec t0;
} progress;

static void progress_show(const progress *p, size_t done)
{
    if (!p || !p->on) return;
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    double el = (double)(now.tv_sec - p->t0.tv_sec) + 1e-9 * (double)(now.tv_nsec - p->t0.tv_nsec);
    double f = p->total ? (double)done / (double)p->total : 1.0;
    int w = 30, k = (int)(w * f);
    char what[64];
    if (p->unit) snprintf(what, sizeof what, "%zu/%zu %s", done, p->total, p->unit);
    else snprintf(what, sizeof what, "scenario %zu/%zu", p->scen, p->nscen);
    char eta[32] = "";
    if (done > 0 && done < p->total) snprintf(eta, sizeof eta, ", ~%.0f s left", el / f - el);
    fprintf(stderr, "\r%s [%.*s%*s] %3d%%  %s  %.0f s%s   ", p->what, k, "##############################", w - k, "",
            (int)(100.0 * f), what, el, eta);
    fflush(stderr);
}

static void progress_start(progress *p, int on, const char *what, const char *unit, size_t total)
{
    memset(p, 0, sizeof *p);
    p->on = on;
    p->what = what;
    p->unit = unit;
    p->total = total;
    clock_gettime(CLOCK_MONOTONIC, &p->t0);
    progress_show(p, 0);
}

static void progress_end(const progress *p)
{
    if (p->on) fputs("\n", stderr);
}

typedef struct sim_job {
    const fw_sim_scenario *sc;
    fw_sim_draw *const *draws; /* per replication, or NULL */
    uint64_t seed;
    size_t nrep, next, done;
    fw_sim_result *res;
    int rc;
    fw_error err;
    pthread_mutex_t mu;
    const progress *pg;
} sim_job;

static void *worker(void *arg)
{
    sim_job *j = arg;
    fw_sim_cache *cache = NULL;
    fw_error err = {0};
    int rc = fw_sim_cache_new(j->sc, &cache, &err);
    for (;;) {
        pthread_mutex_lock(&j->mu);
        if (rc && !j->rc) { j->rc = rc; j->err = err; }
        size_t k = j->next < j->nrep && !j->rc ? j->next++ : j->nrep;
        pthread_mutex_unlock(&j->mu);
        if (k >= j->nrep) break;
        rc = j->draws ? fw_sim_run_draw(j->sc, cache, j->draws[k], &j->res[k], &err)
                      : fw_sim_run(j->sc, cache, j->seed, (uint64_t)k, &j->res[k], &err);
        pthread_mutex_lock(&j->mu);
        if (rc && !j->rc) { j->rc = rc; j->err = err; }
        j->done++;
        if (j->pg) progress_show(j->pg, j->pg->base + j->done);
        pthread_mutex_unlock(&j->mu);
    }
    fw_sim_cache_free(cache);
    return NULL;
}

typedef struct scen_result {
    double bed, speed, ships;
    fw_sim_stat st[N_OUT];
    double dredged_m3, cost_dredging, cost_total, cost_total_ci95, npv, transit_h, tpc;
    size_t prepared;
    double *running_wait; /* running mean of waiting_h over replications (Fig. 6.9) */
} scen_result;

/* The scenario of grid point (bed, speed, ships); opt[] receives the channel of the bed option. */
static void make_scenario(const sim_case *c, double bed, double speed, double ships, fw_channel_segment *opt,
                          fw_sim_scenario *sc_)
{
    memcpy(opt, c->segs, c->nseg * sizeof *opt);
    for (size_t i = 0; i < c->nseg; i++)
        if (-bed > opt[i].depth_below_datum_m) opt[i].depth_below_datum_m = -bed;
    memset(sc_, 0, sizeof *sc_);
    sc_->transit.ship = c->ship;
    sc_->transit.channel.segments = opt;
    sc_->transit.channel.count = c->nseg;
    sc_->transit.speed_m_s = speed * FW_KNOT_M_S;
    sc_->transit.heading_rad = PI;
    if (c->rao.rao_kind == TC_RAO_CLOSED) sc_->make = fw_rao_factory_closed_form;
    else if (c->rao.rao_kind == TC_RAO_TABLE) { sc_->make = fw_rao_factory_shared; sc_->make_ctx = c->rao_src; }
    else { sc_->make = case_rao_factory; sc_->make_ctx = (void *)&c->rao; }
    sc_->omega = c->omega;
    sc_->n_omega = c->n_omega;
    sc_->alpha = c->alpha;
    sc_->tide = c->have_levels ? NULL : &c->tide;
    sc_->levels = c->have_levels ? &c->levels : NULL;
    sc_->climate = c->climate;
    sc_->climate_mode = c->mode;
    sc_->persistence_h = c->persistence_h;
    sc_->others_heading_deg = c->others_heading_deg;
    sc_->period_h = c->days * 24.0;
    sc_->ships = ships * c->days / 360.0;
    sc_->wait_step_h = c->wait_step_h;
    sc_->horizon_h = c->horizon_h;
    sc_->level_bin_m = c->level_bin_m;
    sc_->draft_min_m = c->draft_min_m;
    sc_->tonnes_per_cm = c->tpc;
}

static int run_scenario(const sim_case *c, double bed, double speed, double ships, size_t nrep, uint64_t seed,
                        fw_sim_draw *const *draws, int threads, const progress *pg, scen_result *out)
{
    memset(out, 0, sizeof *out);
    out->bed = bed;
    out->speed = speed;
    out->ships = ships;
    fw_channel_segment opt[SIM_MAX_SEG];
    fw_sim_scenario sc;
    make_scenario(c, bed, speed, ships, opt, &sc);
    fw_error err = {0};
    fw_sim_cache *probe = NULL;
    if (fw_sim_cache_new(&sc, &probe, &err) != FW_OK) {
        if (!strcmp(err.field, "levels")) {
            cli_error("%s: tide: %s: %s", c->file, c->tide_file, err.message);
            return EXIT_USAGE;
        }
        const char *w = !strcmp(err.field, "horizon_h") || !strcmp(err.field, "ships") ? "simulation" : "";
        return cli_core_error(c->file, w, &err);
    }
    fw_sim_cache_free(probe);
    if (nrep == 0) return 0; /* validation only */
    out->transit_h = fw_sim_transit_hours(&sc);
    out->tpc = c->tpc > 0 ? c->tpc : fw_sim_tonnes_per_cm(&c->ship);
    fw_channel ex = {c->segs, c->nseg}, op = {opt, c->nseg};
    fw_sim_dredged_volume(&ex, &op, &out->dredged_m3, NULL);
    out->cost_dredging = out->dredged_m3 * c->c_dredge;

    sim_job j;
    memset(&j, 0, sizeof j);
    j.sc = &sc;
    j.seed = seed;
    j.draws = draws;
    j.nrep = nrep;
    j.res = calloc(nrep, sizeof *j.res);
    j.pg = pg;
    out->running_wait = calloc(nrep, sizeof *out->running_wait);
    double *x = calloc(nrep * N_OUT, sizeof *x);
    if (!j.res || !x || !out->running_wait) {
        free(j.res);
        free(x);
        cli_error("out of memory");
        return EXIT_COMPUTE;
    }
    pthread_mutex_init(&j.mu, NULL);
    if (threads < 1) threads = 1;
    pthread_t th[64];
    int nth = 0;
    for (int i = 1; i < threads && i < 64; i++)
        if (pthread_create(&th[nth], NULL, worker, &j) == 0) nth++;
    worker(&j);
    for (int i = 0; i < nth; i++) pthread_join(th[i], NULL);
    pthread_mutex_destroy(&j.mu);
    int rc = 0;
    if (j.rc) {
        cli_error("%s: simulation failed: %s%s%s", c->file, j.err.field, j.err.field[0] ? ": " : "", j.err.message);
        rc = EXIT_COMPUTE;
    } else {
        double per_year = 360.0 / c->days, run = 0.0;
        for (size_t k = 0; k < nrep; k++) {
            const fw_sim_result *r = &j.res[k];
            double *v = x + k;
            double cw = r->waiting_h * c->c_wait, ct = r->topup_tonnes * c->c_topup;
            double vals[N_OUT] = {(double)r->departures, r->waiting_h, r->waiting_h_per_ship, (double)r->topups * per_year,
                                  r->topup_tonnes, r->expected_touches, r->utilisation, cw, ct, cw + ct};
            for (int q = 0; q < N_OUT; q++) v[(size_t)q * nrep] = vals[q];
            run += (r->waiting_h - run) / (double)(k + 1);
            out->running_wait[k] = run;
        }
        for (int q = 0; q < N_OUT; q++) fw_sim_stat_compute(x + (size_t)q * nrep, nrep, &out->st[q]);
        out->cost_total = out->cost_dredging + out->st[9].mean;
        out->cost_total_ci95 = out->st[9].ci95;
        /* NPV (Eq. 2.7, no benefits): dredging now; operation (per 360-day year) and maintenance yearly */
        double annual = out->st[9].mean * per_year + c->maint * out->cost_dredging, pv = 0.0;
        if (c->life >= 1.0) fw_present_value_constant(annual, c->rate, 1, (unsigned)c->life, &pv, NULL);
        out->npv = -(out->cost_dredging + pv);
    }
    free(j.res);
    free(x);
    return rc;
}

/* ---- the grid: draws shared by the scenarios, scenarios in parallel ---- */

/* Scenario k of the grid (speed outer, then ships, then bed level). */
static int run_grid_point(const sim_case *c, size_t k, size_t nrep, uint64_t seed, fw_sim_draw *const *draws,
                          int threads, const progress *pg, scen_result *out)
{
    size_t ib = k % c->n_bed, in = (k / c->n_bed) % c->n_ships, iv = k / (c->n_bed * c->n_ships);
    return run_scenario(c, c->g_bed[ib], c->g_speed[iv], c->g_ships[in], nrep, seed, draws, threads, pg, out);
}

typedef struct draw_job {
    const fw_sim_scenario *sc;
    uint64_t seed;
    size_t nrep, next;
    fw_sim_draw **d;
    int rc;
    fw_error err;
    pthread_mutex_t mu;
} draw_job;

static void *draw_worker(void *arg)
{
    draw_job *j = arg;
    for (;;) {
        pthread_mutex_lock(&j->mu);
        size_t k = j->next < j->nrep && !j->rc ? j->next++ : j->nrep;
        pthread_mutex_unlock(&j->mu);
        if (k >= j->nrep) break;
        fw_error err = {0};
        int rc = fw_sim_draw_new(j->sc, j->seed, (uint64_t)k, &j->d[k], &err);
        if (rc) {
            pthread_mutex_lock(&j->mu);
            if (!j->rc) { j->rc = rc; j->err = err; }
            pthread_mutex_unlock(&j->mu);
        }
    }
    return NULL;
}

/* Draws of replications 0..nrep-1 (scenario-independent; made from the first grid point). */
static int make_draws(const sim_case *c, size_t nrep, uint64_t seed, int threads, fw_sim_draw **d)
{
    fw_channel_segment opt[SIM_MAX_SEG];
    fw_sim_scenario sc;
    make_scenario(c, c->g_bed[0], c->g_speed[0], c->g_ships[0], opt, &sc);
    draw_job j;
    memset(&j, 0, sizeof j);
    j.sc = &sc;
    j.seed = seed;
    j.nrep = nrep;
    j.d = d;
    pthread_mutex_init(&j.mu, NULL);
    pthread_t th[64];
    int nth = 0;
    for (int i = 1; i < threads && i < 64 && (size_t)i < nrep; i++)
        if (pthread_create(&th[nth], NULL, draw_worker, &j) == 0) nth++;
    draw_worker(&j);
    for (int i = 0; i < nth; i++) pthread_join(th[i], NULL);
    pthread_mutex_destroy(&j.mu);
    if (j.rc) {
        cli_error("%s: simulation failed: %s%s%s", c->file, j.err.field, j.err.field[0] ? ": " : "", j.err.message);
        return EXIT_COMPUTE;
    }
    return 0;
}

typedef struct grid_job {
    const sim_case *c;
    size_t nrep, ns, next, done;
    uint64_t seed;
    fw_sim_draw *const *draws;
    scen_result *r;
    const progress *pg;
    int rc;
    pthread_mutex_t mu;
} grid_job;

static void *grid_worker(void *arg)
{
    grid_job *g = arg;
    for (;;) {
        pthread_mutex_lock(&g->mu);
        size_t k = g->next < g->ns && !g->rc ? g->next++ : g->ns;
        pthread_mutex_unlock(&g->mu);
        if (k >= g->ns) break;
        int rc = run_grid_point(g->c, k, g->nrep, g->seed, g->draws, 1, NULL, &g->r[k]);
        pthread_mutex_lock(&g->mu);
        if (rc && !g->rc) g->rc = rc;
        g->done++;
        progress_show(g->pg, g->done);
        pthread_mutex_unlock(&g->mu);
    }
    return NULL;
}

static int validate_and_warn(const sim_case *c)
{
    scen_result r;
    int rc = 0;
    for (size_t ib = 0; ib < (c->n_bed ? c->n_bed : 1) && !rc; ib++)
        for (size_t iv = 0; iv < (c->n_speed ? c->n_speed : 1) && !rc; iv++)
            for (size_t in = 0; in < (c->n_ships ? c->n_ships : 1) && !rc; in++)
                rc = run_scenario(c, c->n_bed ? c->g_bed[ib] : c->bed_level_m, c->n_speed ? c->g_speed[iv] : c->speed_kn,
                                  c->n_ships ? c->g_ships[in] : c->ships_per_year, 0, 0, NULL, 1, NULL, &r);
    if (!rc && c->climate && c->cinfo.normalised)
        cli_warn("%s: waves: the tables sum to %g and %g; normalised", c->file, c->cinfo.sum_hs_tz, c->cinfo.sum_hs_dir);
    return rc;
}

static void scen_json(cJSON *o, const scen_result *r)
{
    cJSON_AddNumberToObject(o, "bed_level_m", r->bed);
    cJSON_AddNumberToObject(o, "speed_kn", r->speed);
    cJSON_AddNumberToObject(o, "ships_per_year", r->ships);
    cJSON_AddNumberToObject(o, "waiting_h_mean", r->st[1].mean);
    cJSON_AddNumberToObject(o, "waiting_h_ci95", r->st[1].ci95);
    cJSON_AddNumberToObject(o, "waiting_h_per_ship_mean", r->st[2].mean);
    cJSON_AddNumberToObject(o, "waiting_h_per_ship_ci95", r->st[2].ci95);
    cJSON_AddNumberToObject(o, "departures_mean", r->st[0].mean);
    cJSON_AddNumberToObject(o, "departures_ci95", r->st[0].ci95);
    cJSON_AddNumberToObject(o, "topups_per_year", r->st[3].mean);
    cJSON_AddNumberToObject(o, "topups_per_year_ci95", r->st[3].ci95);
    cJSON_AddNumberToObject(o, "topup_tonnes", r->st[4].mean);
    cJSON_AddNumberToObject(o, "topup_tonnes_ci95", r->st[4].ci95);
    cJSON_AddNumberToObject(o, "cost_waiting_usd", r->st[7].mean);
    cJSON_AddNumberToObject(o, "cost_waiting_usd_ci95", r->st[7].ci95);
    cJSON_AddNumberToObject(o, "cost_topup_usd", r->st[8].mean);
    cJSON_AddNumberToObject(o, "cost_topup_usd_ci95", r->st[8].ci95);
    cJSON_AddNumberToObject(o, "dredged_volume_m3", r->dredged_m3);
    cJSON_AddNumberToObject(o, "cost_dredging_usd", r->cost_dredging);
    cJSON_AddNumberToObject(o, "cost_total_usd", r->cost_total);
    cJSON_AddNumberToObject(o, "cost_total_usd_ci95", r->cost_total_ci95);
    cJSON_AddNumberToObject(o, "npv_usd", r->npv);
    cJSON_AddNumberToObject(o, "expected_touches", r->st[5].mean);
    cJSON_AddNumberToObject(o, "expected_touches_ci95", r->st[5].ci95);
    cJSON_AddNumberToObject(o, "utilisation", r->st[6].mean);
    cJSON_AddNumberToObject(o, "utilisation_ci95", r->st[6].ci95);
    cJSON_AddNumberToObject(o, "transit_h", r->transit_h);
}

static void inputs_json(cJSON *root, const sim_case *c, size_t nrep, double seed)
{
    cJSON *in = cJSON_AddObjectToObject(root, "inputs");
    cJSON_AddNumberToObject(in, "replications", (double)nrep);
    cJSON_AddNumberToObject(in, "seed", seed);
    cJSON_AddNumberToObject(in, "days", c->days);
    cJSON_AddNumberToObject(in, "alpha", c->alpha);
    cJSON_AddNumberToObject(in, "draft_m", c->ship.draft_m);
    cJSON_AddNumberToObject(in, "tonnes_per_cm", c->tpc > 0 ? c->tpc : fw_sim_tonnes_per_cm(&c->ship));
    cJSON_AddNumberToObject(in, "waterplane_coefficient", fw_sim_waterplane_coefficient(&c->ship));
    cJSON_AddNumberToObject(in, "wait_step_h", c->wait_step_h);
    cJSON_AddNumberToObject(in, "horizon_h", c->horizon_h);
    cJSON_AddNumberToObject(in, "persistence_h", c->persistence_h);
    cJSON_AddStringToObject(in, "sampling", c->mode == FW_CLIMATE_GAMMA ? "gamma" : "table");
    cJSON_AddStringToObject(in, "waves", c->climate ? "climate table" : "none (calm water)");
    cJSON_AddStringToObject(in, "rao_source", c->rao.rao_name);
    if (c->rao.rao_file[0]) cJSON_AddStringToObject(in, "rao_file", c->rao.rao_file);
    if (c->have_levels) cJSON_AddStringToObject(in, "tide_series_file", c->tide_file);
    cJSON *w = cJSON_AddArrayToObject(root, "warnings");
    if (c->rao.rao_kind == TC_RAO_CLOSED)
        cJSON_AddItemToArray(w, cJSON_CreateString("the closed-form transfer functions are not valid in shallow water "
                                                   "(see docs/motion_validation.md); results are indicative"));
    if (c->rao.table && c->rao.table->n_depth == 0)
        cJSON_AddItemToArray(w, cJSON_CreateString("the RAO table has no water-depth axis; it is used at every depth"));
}

typedef struct opts {
    const char *in, *out, *csv;
    size_t nrep;
    double seed;
    int have_nrep, have_seed, threads, quiet;
} opts;

static int parse_opts(const char *cmd, int argc, char **argv, opts *o, int allow_csv)
{
    memset(o, 0, sizeof *o);
    o->threads = 1;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) { fputs(simulate_help, stdout); return -1; }
        else if (!strcmp(a, "--quiet")) o->quiet = 1;
        else if (!strcmp(a, "-o") || !strcmp(a, "--replications") || !strcmp(a, "--seed") || !strcmp(a, "--threads") ||
                 (allow_csv && !strcmp(a, "--csv"))) {
            if (!v) { cli_error("%s: missing value", a); return EXIT_USAGE; }
            i++;
            if (!strcmp(a, "-o")) o->out = v;
            else if (!strcmp(a, "--csv")) o->csv = v;
            else if (!strcmp(a, "--seed")) {
                if (cli_parse_double(a, v, &o->seed)) return EXIT_USAGE;
                if (!(o->seed >= 0 && o->seed == floor(o->seed) && o->seed < 9.007199254740992e15)) {
                    cli_error("--seed: expected a non-negative integer");
                    return EXIT_USAGE;
                }
                o->have_seed = 1;
            } else {
                size_t n;
                if (cli_parse_size(a, v, &n)) return EXIT_USAGE;
                if (!strcmp(a, "--threads")) {
                    if (n < 1 || n > 64) { cli_error("--threads: expected 1..64"); return EXIT_USAGE; }
                    o->threads = (int)n;
                } else {
                    if (n < 1 || n > 100000) { cli_error("--replications: expected 1..100000"); return EXIT_USAGE; }
                    o->nrep = n;
                    o->have_nrep = 1;
                }
            }
        } else if (a[0] == '-' && a[1]) {
            cli_error("%s: unknown option '%s' (see fairway %s --help)", cmd, a, cmd);
            return EXIT_USAGE;
        } else if (!o->in) o->in = a;
        else { cli_error("%s: more than one case file given ('%s')", cmd, a); return EXIT_USAGE; }
    }
    if (!o->in) { cli_error("%s: missing CASE.json (see fairway %s --help)", cmd, cmd); return EXIT_USAGE; }
    return 0;
}

/* Generation checks (thesis Ch. 6.3.3, Fig. 6.7): the case's generators, on a
 * stream of their own (stream 2^62 + k of the seed, never used by a
 * replication), against what they should reproduce: the sea-state table by
 * chi-square (Hs x Tz and direction), the exponential law of the
 * inter-departure times by Kolmogorov-Smirnov, and the statistics of a
 * generated water-level record of the simulated period. */
static void gencheck_json(cJSON *root, const sim_case *c, double seed, double ships_per_year)
{
    cJSON *g = cJSON_AddObjectToObject(root, "generation_checks");
    const uint64_t base = (uint64_t)1 << 62;
    fw_rng rng;
    fw_error err = {0};
    if (c->climate) {
        enum { NS = 20000 };
        fw_seastate *ss = malloc(NS * sizeof *ss);
        int ok = ss != NULL;
        fw_rng_init(&rng, (uint64_t)seed, base);
        for (size_t i = 0; ok && i < NS; i++) ok = fw_climate_sample(c->climate, c->mode, &rng, &ss[i], &err) == FW_OK;
        static const struct { fw_climate_check_kind k; const char *name; } kinds[] = {
            {FW_CHECK_HS_TZ, "sea_states_hs_tz"}, {FW_CHECK_DIR, "sea_states_direction"}};
        for (size_t j = 0; ok && j < 2; j++) {
            fw_gof gof;
            if (fw_climate_check(c->climate, kinds[j].k, ss, NS, &gof, &err) != FW_OK) continue;
            cJSON *o = cJSON_AddObjectToObject(g, kinds[j].name);
            cJSON_AddStringToObject(o, "test", "chi-square");
            cJSON_AddNumberToObject(o, "samples", (double)gof.n);
            cJSON_AddNumberToObject(o, "statistic", gof.stat);
            cJSON_AddNumberToObject(o, "dof", gof.dof);
            cJSON_AddNumberToObject(o, "p_value", gof.p_value);
        }
        free(ss);
    }
    {
        enum { ND = 10000 };
        double *x = malloc(ND * sizeof *x);
        double rate = ships_per_year / 360.0 / 24.0; /* per hour */
        fw_gof gof;
        if (x && rate > 0.0) {
            fw_rng_init(&rng, (uint64_t)seed, base + 1);
            for (size_t i = 0; i < ND; i++) x[i] = fw_rng_exponential(&rng, rate);
            if (fw_gof_ks_exponential(x, ND, rate, &gof, &err) == FW_OK) {
                cJSON *o = cJSON_AddObjectToObject(g, "inter_departure_times");
                cJSON_AddStringToObject(o, "test", "Kolmogorov-Smirnov against the exponential law");
                cJSON_AddNumberToObject(o, "samples", (double)gof.n);
                cJSON_AddNumberToObject(o, "rate_per_h", rate);
                cJSON_AddNumberToObject(o, "statistic", gof.stat);
                cJSON_AddNumberToObject(o, "p_value", gof.p_value);
            }
        }
        free(x);
    }
    {
        size_t n = (size_t)(c->days * 24.0 * 4.0); /* 15 min */
        double *z = n >= 2 ? malloc(n * sizeof *z) : NULL;
        fw_level_stats st;
        fw_rng_init(&rng, (uint64_t)seed, base + 2);
        int ok = z != NULL;
        if (ok && c->have_levels) { /* the record itself over the simulated period */
            double t0 = c->levels.t_h[0];
            for (size_t i = 0; ok && i < n; i++) ok = fw_level_series_at(&c->levels, t0 + 0.25 * (double)i, &z[i], &err) == FW_OK;
        } else if (ok) {
            ok = fw_tide_series(&c->tide, &rng, 0.0, 0.25, n, z, &err) == FW_OK;
        }
        if (ok && fw_level_stats_compute(z, n, &st, &err) == FW_OK) {
            cJSON *o = cJSON_AddObjectToObject(g, "water_level");
            cJSON_AddStringToObject(o, "record", c->have_levels ? "the water-level record over the simulated period at 15 min"
                                                                : "generated over the simulated period at 15 min");
            cJSON_AddNumberToObject(o, "mean_m", st.mean_m);
            cJSON_AddNumberToObject(o, "p1_m", st.p1_m);
            cJSON_AddNumberToObject(o, "p99_m", st.p99_m);
            cJSON_AddNumberToObject(o, "min_m", st.min_m);
            cJSON_AddNumberToObject(o, "max_m", st.max_m);
            fw_tide_check chk;
            if (c->have_targets && fw_tide_check_stats(&st, &c->targets, 0.05, &chk, &err) == FW_OK) {
                cJSON *t = cJSON_AddObjectToObject(o, "targets");
                cJSON_AddStringToObject(t, "source", "the tide file's calibration.targets (Table 6.1 for Cam Pha)");
                cJSON_AddNumberToObject(t, "mean_m", c->targets.mean_m);
                cJSON_AddNumberToObject(t, "p1_m", c->targets.p1_m);
                cJSON_AddNumberToObject(t, "p99_m", c->targets.p99_m);
                cJSON_AddNumberToObject(o, "max_abs_difference_m", chk.max_abs_m);
                cJSON_AddNumberToObject(o, "tolerance_m", 0.05);
                cJSON_AddBoolToObject(o, "pass", chk.pass);
            }
        }
        free(z);
    }
}

int cmd_simulate(int argc, char **argv)
{
    opts op;
    int rc = parse_opts("simulate", argc, argv, &op, 0);
    if (rc) return rc < 0 ? EXIT_OK : rc;
    sim_case *c = malloc(sizeof *c);
    if (!c) { cli_error("out of memory"); return EXIT_COMPUTE; }
    if ((rc = parse_case(op.in, c)) || (c->rao.is_strip && (rc = sim_strip_table(c, (size_t)op.threads)))) { sim_case_free(c); return rc; }
    size_t nrep = op.have_nrep ? op.nrep : c->replications;
    double seed = op.have_seed ? op.seed : c->seed;
    scen_result r;
    memset(&r, 0, sizeof r);
    int progress_on = !op.quiet && isatty(2);
    c->n_bed = c->n_speed = c->n_ships = 0; /* simulate: the case's own scenario */
    if ((rc = validate_and_warn(c))) { sim_case_free(c); return rc; }
    progress pg;
    progress_start(&pg, progress_on, "simulate", "replications", nrep);
    rc = run_scenario(c, c->bed_level_m, c->speed_kn, c->ships_per_year, nrep, (uint64_t)seed, NULL, op.threads, &pg, &r);
    progress_end(&pg);
    if (!rc) {
        cJSON *root = cJSON_CreateObject();
        inputs_json(root, c, nrep, seed);
        cJSON *arr = cJSON_AddArrayToObject(root, "scenarios");
        cJSON *o = cJSON_CreateObject();
        scen_json(o, &r);
        cJSON_AddItemToArray(arr, o);
        cli_add_array(root, "running_mean_waiting_h", r.running_wait, nrep);
        gencheck_json(root, c, seed, c->ships_per_year);
        rc = cli_write_json(op.out, root);
        cJSON_Delete(root);
    }
    free(r.running_wait);
    sim_case_free(c);
    return rc;
}

int cmd_optimize(int argc, char **argv)
{
    opts op;
    int rc = parse_opts("optimize", argc, argv, &op, 1);
    if (rc) return rc < 0 ? EXIT_OK : rc;
    sim_case *c = malloc(sizeof *c);
    if (!c) { cli_error("out of memory"); return EXIT_COMPUTE; }
    if ((rc = parse_case(op.in, c)) || (c->rao.is_strip && (rc = sim_strip_table(c, (size_t)op.threads)))) { sim_case_free(c); return rc; }
    if (!c->n_bed) { c->g_bed[0] = c->bed_level_m; c->n_bed = 1; }
    if (!c->n_speed) { c->g_speed[0] = c->speed_kn; c->n_speed = 1; }
    if (!c->n_ships) { c->g_ships[0] = c->ships_per_year; c->n_ships = 1; }
    size_t nrep = op.have_nrep ? op.nrep : c->replications;
    double seed = op.have_seed ? op.seed : c->seed;
    size_t ns = c->n_bed * c->n_speed * c->n_ships;
    if ((rc = validate_and_warn(c))) { sim_case_free(c); return rc; }
    scen_result *r = calloc(ns, sizeof *r);
    if (!r) { cli_error("out of memory"); sim_case_free(c); return EXIT_COMPUTE; }
    int progress_on = !op.quiet && isatty(2);
    progress pg;
    /* the tide (and sea-state sequence) draws of a replication are the same in every scenario: make them once */
    fw_sim_draw **draws = calloc(nrep, sizeof *draws);
    if (!draws) { cli_error("out of memory"); rc = EXIT_COMPUTE; }
    else rc = make_draws(c, nrep, (uint64_t)seed, op.threads, draws);
    if (!rc) {
        if (op.threads > 1 && ns > 1) {
            /* parallel over scenarios: each has one cache, built once */
            grid_job g;
            memset(&g, 0, sizeof g);
            g.c = c;
            g.nrep = nrep;
            g.seed = (uint64_t)seed;
            g.draws = draws;
            g.ns = ns;
            g.r = r;
            progress_start(&pg, progress_on, "optimize", "scenarios", ns);
            g.pg = &pg;
            pthread_mutex_init(&g.mu, NULL);
            pthread_t th[64];
            int nth = 0;
            for (int i = 1; i < op.threads && i < 64 && (size_t)i < ns; i++)
                if (pthread_create(&th[nth], NULL, grid_worker, &g) == 0) nth++;
            grid_worker(&g);
            for (int i = 0; i < nth; i++) pthread_join(th[i], NULL);
            pthread_mutex_destroy(&g.mu);
            progress_end(&pg);
            rc = g.rc;
        } else {
            progress_start(&pg, progress_on, "optimize", NULL, ns * nrep);
            pg.nscen = ns;
            for (size_t k = 0; k < ns && !rc; k++) {
                pg.base = k * nrep;
                pg.scen = k + 1;
                rc = run_grid_point(c, k, nrep, (uint64_t)seed, draws, op.threads, &pg, &r[k]);
            }
            progress_show(&pg, ns * nrep);
            progress_end(&pg);
        }
    }
    if (draws)
        for (size_t k = 0; k < nrep; k++) fw_sim_draw_free(draws[k]);
    free(draws);
    if (!rc) {
        cJSON *root = cJSON_CreateObject();
        inputs_json(root, c, nrep, seed);
        cJSON *arr = cJSON_AddArrayToObject(root, "scenarios");
        for (size_t i = 0; i < ns; i++) {
            cJSON *o = cJSON_CreateObject();
            scen_json(o, &r[i]);
            cJSON_AddItemToArray(arr, o);
        }
        cJSON *opt = cJSON_AddArrayToObject(root, "optimum");
        for (size_t iv = 0; iv < c->n_speed; iv++)
            for (size_t in = 0; in < c->n_ships; in++) {
                size_t base = (iv * c->n_ships + in) * c->n_bed, best = base;
                for (size_t ib = 0; ib < c->n_bed; ib++)
                    if (r[base + ib].cost_total < r[best].cost_total) best = base + ib;
                cJSON *o = cJSON_CreateObject();
                cJSON_AddNumberToObject(o, "speed_kn", c->g_speed[iv]);
                cJSON_AddNumberToObject(o, "ships_per_year", c->g_ships[in]);
                cJSON_AddNumberToObject(o, "bed_level_m", r[best].bed);
                cJSON_AddNumberToObject(o, "cost_total_usd", r[best].cost_total);
                cJSON_AddItemToArray(opt, o);
            }
        /* the generation checks as fairway simulate prints them (inter-departure times at the case's ships_per_year) */
        gencheck_json(root, c, seed, c->ships_per_year);
        rc = cli_write_json(op.out, root);
        cJSON_Delete(root);
        if (!rc && op.csv) {
            size_t cap = 256 + ns * 400;
            char *t = malloc(cap), *p = t;
            if (!t) { cli_error("out of memory"); rc = EXIT_COMPUTE; }
            else {
                p += sprintf(p, "bed_level_m,speed_kn,ships_per_year,waiting_h_mean,waiting_h_ci95,topups_per_year,"
                                "topup_tonnes,cost_waiting_usd,cost_topup_usd,cost_dredging_usd,cost_total_usd,npv_usd,"
                                "expected_touches,utilisation\n");
                for (size_t i = 0; i < ns; i++)
                    p += sprintf(p, "%g,%g,%g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", r[i].bed,
                                 r[i].speed, r[i].ships, r[i].st[1].mean, r[i].st[1].ci95, r[i].st[3].mean,
                                 r[i].st[4].mean, r[i].st[7].mean, r[i].st[8].mean, r[i].cost_dredging, r[i].cost_total,
                                 r[i].npv, r[i].st[5].mean, r[i].st[6].mean);
                rc = cli_write_output(op.csv, t);
                free(t);
            }
        }
    }
    for (size_t i = 0; i < ns; i++) free(r[i].running_wait);
    free(r);
    sim_case_free(c);
    (void)out_names;
    return rc;
}
