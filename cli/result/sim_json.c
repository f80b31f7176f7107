/* The JSON and CSV of the simulation results (docs/formats.md, "fairway simulate / fairway optimize
 * output"): the inputs, a scenario, the optimum of the grid, the generation checks. */
#include "result/sim_engine.h"

#include <stdlib.h>
#include <string.h>

/* The mean of output q as `key` and its 95% interval half-width as `key_ci` */
static void add_stat(cJSON *o, const char *key, const char *key_ci, const scen_result *r, enum sim_output q)
{
    cJSON_AddNumberToObject(o, key, r->st[q].mean);
    cJSON_AddNumberToObject(o, key_ci, r->st[q].ci95);
}

void sim_scen_json(cJSON *o, const scen_result *r)
{
    cJSON_AddNumberToObject(o, "bed_level_m", r->bed);
    cJSON_AddNumberToObject(o, "speed_kn", r->speed);
    cJSON_AddNumberToObject(o, "ships_per_year", r->ships);
    add_stat(o, "waiting_h_mean", "waiting_h_ci95", r, SIM_OUT_WAITING_H);
    add_stat(o, "waiting_h_per_ship_mean", "waiting_h_per_ship_ci95", r, SIM_OUT_WAITING_H_PER_SHIP);
    add_stat(o, "departures_mean", "departures_ci95", r, SIM_OUT_DEPARTURES);
    add_stat(o, "topups_per_year", "topups_per_year_ci95", r, SIM_OUT_TOPUPS_PER_YEAR);
    add_stat(o, "topup_tonnes", "topup_tonnes_ci95", r, SIM_OUT_TOPUP_TONNES);
    add_stat(o, "cost_waiting_usd", "cost_waiting_usd_ci95", r, SIM_OUT_COST_WAITING);
    add_stat(o, "cost_topup_usd", "cost_topup_usd_ci95", r, SIM_OUT_COST_TOPUP);
    cJSON_AddNumberToObject(o, "dredged_volume_m3", r->dredged_m3);
    cJSON_AddNumberToObject(o, "cost_dredging_usd", r->cost_dredging);
    cJSON_AddNumberToObject(o, "cost_total_usd", r->cost_total);
    cJSON_AddNumberToObject(o, "cost_total_usd_ci95", r->cost_total_ci95);
    cJSON_AddNumberToObject(o, "npv_usd", r->npv);
    add_stat(o, "expected_touches", "expected_touches_ci95", r, SIM_OUT_EXPECTED_TOUCHES);
    add_stat(o, "utilisation", "utilisation_ci95", r, SIM_OUT_UTILISATION);
    cJSON_AddNumberToObject(o, "transit_h", r->transit_h);
}

void sim_inputs_json(cJSON *root, const sim_case *c, size_t nrep, uint64_t seed)
{
    cJSON *in = cJSON_AddObjectToObject(root, "inputs");
    cJSON_AddNumberToObject(in, "replications", (double)nrep);
    cJSON_AddNumberToObject(in, "seed", (double)seed);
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

/* Generation checks (thesis Ch. 6.3.3, Fig. 6.7): the case's generators, on a
 * stream of their own (stream 2^62 + k of the seed, never used by a
 * replication), against what they should reproduce: the sea-state table by
 * chi-square (Hs x Tz and direction), the exponential law of the
 * inter-departure times by Kolmogorov-Smirnov, and the statistics of a
 * generated water-level record of the simulated period. */
#define GENCHECK_STREAM ((uint64_t)1 << 62)

static int out_of_memory(void)
{
    cli_error("out of memory");
    return EXIT_COMPUTE;
}

/* the sea-state table by chi-square, Hs x Tz and direction (stream 2^62) */
static int gencheck_seastates(cJSON *g, const sim_case *c, uint64_t seed)
{
    enum { NS = 20000 };
    fw_seastate *ss = malloc(NS * sizeof *ss);
    if (!ss) return out_of_memory();
    fw_rng rng;
    fw_error err = {0};
    int ok = 1;
    fw_rng_init(&rng, seed, GENCHECK_STREAM);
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
    return 0;
}

/* the inter-departure times against the exponential law by Kolmogorov-Smirnov (stream 2^62 + 1) */
static int gencheck_departures(cJSON *g, uint64_t seed, double ships_per_year)
{
    enum { ND = 10000 };
    double rate = ships_per_year / FW_SIM_YEAR_DAYS / 24.0; /* per hour */
    if (!(rate > 0.0)) return 0;
    double *x = malloc(ND * sizeof *x);
    if (!x) return out_of_memory();
    fw_rng rng;
    fw_error err = {0};
    fw_gof gof;
    fw_rng_init(&rng, seed, GENCHECK_STREAM + 1);
    for (size_t i = 0; i < ND; i++) x[i] = fw_rng_exponential(&rng, rate);
    if (fw_gof_ks_exponential(x, ND, rate, &gof, &err) == FW_OK) {
        cJSON *o = cJSON_AddObjectToObject(g, "inter_departure_times");
        cJSON_AddStringToObject(o, "test", "Kolmogorov-Smirnov against the exponential law");
        cJSON_AddNumberToObject(o, "samples", (double)gof.n);
        cJSON_AddNumberToObject(o, "rate_per_h", rate);
        cJSON_AddNumberToObject(o, "statistic", gof.stat);
        cJSON_AddNumberToObject(o, "p_value", gof.p_value);
    }
    free(x);
    return 0;
}

/* the statistics of the water levels of the simulated period at 15 min (stream 2^62 + 2), beside the
 * tide file's calibration targets when it has them */
static int gencheck_levels(cJSON *g, const sim_case *c, uint64_t seed)
{
    size_t n = (size_t)(c->days * 24.0 * 4.0); /* 15 min */
    if (n < 2) return 0;
    double *z = malloc(n * sizeof *z);
    if (!z) return out_of_memory();
    fw_rng rng;
    fw_error err = {0};
    fw_level_stats st;
    fw_rng_init(&rng, seed, GENCHECK_STREAM + 2);
    int ok = 1;
    if (c->have_levels) { /* the record itself over the simulated period */
        double t0 = c->levels.t_h[0];
        for (size_t i = 0; ok && i < n; i++) ok = fw_level_series_at(&c->levels, t0 + 0.25 * (double)i, &z[i], &err) == FW_OK;
    } else {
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
    return 0;
}

int sim_gencheck_json(cJSON *root, const sim_case *c, uint64_t seed, double ships_per_year)
{
    cJSON *g = cJSON_AddObjectToObject(root, "generation_checks");
    int rc = c->climate ? gencheck_seastates(g, c, seed) : 0;
    if (!rc) rc = gencheck_departures(g, seed, ships_per_year);
    if (!rc) rc = gencheck_levels(g, c, seed);
    return rc;
}

void sim_optimum_json(cJSON *root, const sim_case *c, const scen_result *r)
{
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
}

char *sim_csv(const scen_result *r, size_t ns)
{
    cli_text t = {0};
    cli_text_str(&t, "bed_level_m,speed_kn,ships_per_year,waiting_h_mean,waiting_h_ci95,topups_per_year,"
                     "topup_tonnes,cost_waiting_usd,cost_topup_usd,cost_dredging_usd,cost_total_usd,npv_usd,"
                     "expected_touches,utilisation\n");
    for (size_t i = 0; i < ns; i++) {
        const fw_sim_stat *st = r[i].st;
        cli_text_printf(&t, "%g,%g,%g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", r[i].bed, r[i].speed,
                        r[i].ships, st[SIM_OUT_WAITING_H].mean, st[SIM_OUT_WAITING_H].ci95,
                        st[SIM_OUT_TOPUPS_PER_YEAR].mean, st[SIM_OUT_TOPUP_TONNES].mean, st[SIM_OUT_COST_WAITING].mean,
                        st[SIM_OUT_COST_TOPUP].mean, r[i].cost_dredging, r[i].cost_total, r[i].npv,
                        st[SIM_OUT_EXPECTED_TOUCHES].mean, st[SIM_OUT_UTILISATION].mean);
    }
    if (t.oom) { cli_text_free(&t); return NULL; }
    return t.s;
}
