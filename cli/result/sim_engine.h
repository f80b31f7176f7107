/* The simulation engine of fairway simulate and optimize, private to cli/result/ (thesis Ch. 6,
 * docs/simulation.md): scenarios of a simulation case run over their replications on the thread pool,
 * the grid of optimize, the progress bar, and the JSON and CSV of the results (sim_json.c). */
#ifndef FAIRWAY_CLI_RESULT_SIM_ENGINE_H
#define FAIRWAY_CLI_RESULT_SIM_ENGINE_H

#include <stdint.h>
#include <time.h>

#include "case/sim_case.h"
#include "fairway/simulate.h"

/* The outputs of a replication, averaged over the replications of a scenario (docs/simulation.md). */
enum sim_output {
    SIM_OUT_DEPARTURES,
    SIM_OUT_WAITING_H,
    SIM_OUT_WAITING_H_PER_SHIP,
    SIM_OUT_TOPUPS_PER_YEAR,
    SIM_OUT_TOPUP_TONNES,
    SIM_OUT_EXPECTED_TOUCHES,
    SIM_OUT_UTILISATION,
    SIM_OUT_COST_WAITING,
    SIM_OUT_COST_TOPUP,
    SIM_OUT_COST_OPERATION, /* waiting + top-up */
    SIM_N_OUT
};

/* The progress bar on stderr (a terminal, not --quiet): one line for the whole command, redrawn in place. */
typedef struct progress {
    int on;
    const char *what;    /* "simulate", "optimize" */
    const char *unit;    /* "replications", "scenarios"; NULL: show the scenario scen of nscen */
    size_t base, total;  /* work done before this scenario, and in all */
    size_t scen, nscen;
    struct timespec t0;
} progress;

void progress_start(progress *p, int on, const char *what, const char *unit, size_t total);
void progress_show(const progress *p, size_t done);
void progress_end(const progress *p);

/* One scenario (bed level, speed, traffic) over its replications. */
typedef struct scen_result {
    double bed, speed, ships;
    fw_sim_stat st[SIM_N_OUT];
    double dredged_m3, cost_dredging, cost_total, cost_total_ci95, npv, transit_h, tpc;
    double *running_wait; /* running mean of waiting_h over replications (Fig. 6.9), owned */
} scen_result;

/* Scenario (bed, speed, ships) over nrep replications of the seed's streams (or the given draws), on
 * `threads` threads; nrep 0 only checks the scenario. 0, or an exit status with the message printed. */
int sim_run_scenario(const sim_case *c, double bed, double speed, double ships, size_t nrep, uint64_t seed,
                     fw_sim_draw *const *draws, size_t threads, const progress *pg, scen_result *out);
/* Check every scenario of the case (its grid, or its own scenario when the grid is empty) and warn. */
int sim_validate_and_warn(const sim_case *c);
/* The c->n_bed x n_speed x n_ships scenarios of the grid into r[] (speed outer, then ships, then bed
 * level), the replications' draws shared by all; progress unless quiet. */
int sim_run_grid(const sim_case *c, size_t nrep, uint64_t seed, size_t threads, int quiet, scen_result *r);

/* JSON of the results (sim_json.c) */
void sim_scen_json(cJSON *o, const scen_result *r);
void sim_inputs_json(cJSON *root, const sim_case *c, size_t nrep, uint64_t seed);
/* 0, or EXIT_COMPUTE with "out of memory" printed */
int sim_gencheck_json(cJSON *root, const sim_case *c, uint64_t seed, double ships_per_year);
/* optimize: the bed level of least total cost for each speed and traffic */
void sim_optimum_json(cJSON *root, const sim_case *c, const scen_result *r);
/* optimize --csv: the scenario table (malloc'ed text), NULL if out of memory */
char *sim_csv(const scen_result *r, size_t ns);

#endif
