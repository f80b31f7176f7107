/* fairway simulate CASE.json / fairway optimize CASE.json — lifetime channel simulation (thesis Ch. 6). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>
#include <unistd.h>

#include "case/csv.h"
#include "case/env_json.h"
#include "fairway/simulate.h"
#include "cli.h"
#include "pool.h"
#include "case/sim_case.h"

#define PI 3.14159265358979323846
#define SIM_MAX_SEG 1000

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


/* A source for any other kind of transit_case (e.g. a draft-dependent one): asked again for each draft. */
static fw_rao_source *case_rao_factory(const fw_ship *ship, void *ctx, fw_error *err)
{
    return transit_case_source_for((const transit_case *)ctx, ship, err);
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

/* The state of one thread of a pool run (cli/pool.h): its scenario cache, and the error of its job that
 * failed (failed_job; the pool names the first failure, whose thread then takes no more jobs). */
typedef struct sim_worker {
    fw_sim_cache *cache;
    fw_error err;
    size_t failed_job;
} sim_worker;

/* The error of the failed job `failed` among the n workers. */
static const fw_error *worker_error(const sim_worker *w, size_t n, size_t failed)
{
    for (size_t i = 0; i < n; i++)
        if (w[i].err.code && w[i].failed_job == failed) return &w[i].err;
    return &w[0].err;
}

/* The replications of one scenario (cli/pool.h jobs): replication k writes res[k]. */
typedef struct sim_job {
    const fw_sim_scenario *sc;
    fw_sim_draw *const *draws; /* per replication, or NULL */
    uint64_t seed;
    fw_sim_result *res;
    sim_worker *w;             /* one per thread */
    const progress *pg;
} sim_job;

static int replication_job(size_t k, size_t worker, void *ctx)
{
    sim_job *j = ctx;
    sim_worker *t = &j->w[worker];
    int rc = t->cache ? FW_OK : fw_sim_cache_new(j->sc, &t->cache, &t->err);
    if (rc == FW_OK)
        rc = j->draws ? fw_sim_run_draw(j->sc, t->cache, j->draws[k], &j->res[k], &t->err)
                      : fw_sim_run(j->sc, t->cache, j->seed, (uint64_t)k, &j->res[k], &t->err);
    if (rc != FW_OK) t->failed_job = k;
    return rc;
}

static void replication_tick(size_t done, void *ctx)
{
    const sim_job *j = ctx;
    if (j->pg) progress_show(j->pg, j->pg->base + done);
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
                        fw_sim_draw *const *draws, size_t threads, const progress *pg, scen_result *out)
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

    size_t nt = cli_pool_threads(nrep, threads);
    sim_job j = {&sc, draws, seed, calloc(nrep, sizeof *j.res), calloc(nt, sizeof *j.w), pg};
    out->running_wait = calloc(nrep, sizeof *out->running_wait);
    double *x = calloc(nrep * N_OUT, sizeof *x);
    if (!j.res || !j.w || !x || !out->running_wait) {
        free(j.res);
        free(j.w);
        free(x);
        cli_error("out of memory");
        return EXIT_COMPUTE;
    }
    size_t failed = 0;
    int prc = cli_pool_run(nrep, nt, replication_job, replication_tick, &j, &failed);
    int rc = 0;
    if (prc) {
        const fw_error *e = worker_error(j.w, nt, failed);
        cli_error("%s: simulation failed: %s%s%s", c->file, e->field, e->field[0] ? ": " : "", e->message);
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
    for (size_t i = 0; i < nt; i++) fw_sim_cache_free(j.w[i].cache);
    free(j.w);
    free(j.res);
    free(x);
    return rc;
}

/* ---- the grid: draws shared by the scenarios, scenarios in parallel ---- */

/* Scenario k of the grid (speed outer, then ships, then bed level). */
static int run_grid_point(const sim_case *c, size_t k, size_t nrep, uint64_t seed, fw_sim_draw *const *draws,
                          size_t threads, const progress *pg, scen_result *out)
{
    size_t ib = k % c->n_bed, in = (k / c->n_bed) % c->n_ships, iv = k / (c->n_bed * c->n_ships);
    return run_scenario(c, c->g_bed[ib], c->g_speed[iv], c->g_ships[in], nrep, seed, draws, threads, pg, out);
}

/* The draws of the replications (cli/pool.h jobs): replication k writes d[k]. */
typedef struct draw_job {
    const fw_sim_scenario *sc;
    uint64_t seed;
    fw_sim_draw **d;
    sim_worker *w;
} draw_job;

static int draw_job_run(size_t k, size_t worker, void *ctx)
{
    draw_job *j = ctx;
    sim_worker *t = &j->w[worker];
    int rc = fw_sim_draw_new(j->sc, j->seed, (uint64_t)k, &j->d[k], &t->err);
    if (rc != FW_OK) t->failed_job = k;
    return rc;
}

/* Draws of replications 0..nrep-1 (scenario-independent; made from the first grid point). */
static int make_draws(const sim_case *c, size_t nrep, uint64_t seed, size_t threads, fw_sim_draw **d)
{
    fw_channel_segment opt[SIM_MAX_SEG];
    fw_sim_scenario sc;
    make_scenario(c, c->g_bed[0], c->g_speed[0], c->g_ships[0], opt, &sc);
    size_t nt = cli_pool_threads(nrep, threads), failed = 0;
    draw_job j = {&sc, seed, d, calloc(nt, sizeof *j.w)};
    if (!j.w) { cli_error("out of memory"); return EXIT_COMPUTE; }
    int rc = 0;
    if (cli_pool_run(nrep, nt, draw_job_run, NULL, &j, &failed)) {
        const fw_error *e = worker_error(j.w, nt, failed);
        cli_error("%s: simulation failed: %s%s%s", c->file, e->field, e->field[0] ? ": " : "", e->message);
        rc = EXIT_COMPUTE;
    }
    free(j.w);
    return rc;
}

/* The scenarios of the grid in parallel (cli/pool.h jobs): scenario k writes r[k]; each runs its
 * replications on one thread. */
typedef struct grid_job {
    const sim_case *c;
    size_t nrep;
    uint64_t seed;
    fw_sim_draw *const *draws;
    scen_result *r;
    const progress *pg;
} grid_job;

static int grid_job_run(size_t k, size_t worker, void *ctx)
{
    const grid_job *g = ctx;
    (void)worker;
    return run_grid_point(g->c, k, g->nrep, g->seed, g->draws, 1, NULL, &g->r[k]);
}

static void grid_tick(size_t done, void *ctx)
{
    progress_show(((const grid_job *)ctx)->pg, done);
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
    int have_nrep, have_seed, quiet;
    size_t threads;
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
                    o->threads = n;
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
    sim_case *c = NULL;
    if ((rc = sim_case_load(op.in, &c))) return rc;
    if (c->rao.is_strip && (rc = sim_case_strip_table(c, op.threads))) { sim_case_free(c); return rc; }
    size_t nrep = op.have_nrep ? op.nrep : c->replications;
    double seed = op.have_seed ? op.seed : (double)c->seed;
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
    sim_case *c = NULL;
    if ((rc = sim_case_load(op.in, &c))) return rc;
    if (c->rao.is_strip && (rc = sim_case_strip_table(c, op.threads))) { sim_case_free(c); return rc; }
    if (!c->n_bed) { c->g_bed[0] = c->bed_level_m; c->n_bed = 1; }
    if (!c->n_speed) { c->g_speed[0] = c->speed_kn; c->n_speed = 1; }
    if (!c->n_ships) { c->g_ships[0] = c->ships_per_year; c->n_ships = 1; }
    size_t nrep = op.have_nrep ? op.nrep : c->replications;
    double seed = op.have_seed ? op.seed : (double)c->seed;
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
            progress_start(&pg, progress_on, "optimize", "scenarios", ns);
            grid_job g = {c, nrep, (uint64_t)seed, draws, r, &pg};
            rc = cli_pool_run(ns, op.threads, grid_job_run, grid_tick, &g, NULL);
            progress_end(&pg);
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
