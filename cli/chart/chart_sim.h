/* Chart kinds of the lifetime simulation (from the JSON written by fairway simulate / optimize) and of the
 * guidelines (from a guideline case, or the JSON fairway guideline writes). docs/charts.md. */
#ifndef FAIRWAY_CLI_CHART_SIM_H
#define FAIRWAY_CLI_CHART_SIM_H

#include <cJSON.h>

#include "chart/chart.h"

/* Options of these kinds; NAN = not given. */
typedef struct chart_sim_opts {
    double speed_kn;       /* sim-waiting, sim-opcost, sim-cost: the speed of the chart */
    double ships_per_year; /* sim-cost: lines per speed at this traffic instead of lines per traffic */
    int npv;               /* sim-cost: the present value of the costs over the life (-npv_usd) instead of the
                              one-period total */
} chart_sim_opts;

/* 1 if KIND is one of these kinds. */
int chart_sim_has(const char *kind);
/* Build the chart of KIND from the file `in` (a guideline case is computed as fairway guideline does); 0 or an
 * exit status (message printed). */
int chart_sim_make(const char *kind, const char *in, const chart_sim_opts *o, chart **out);
/* The same from results already in memory: root is the JSON of fairway optimize / simulate / guideline (the
 * caller's), `in` names it in messages. */
int chart_sim_make_json(const char *kind, const char *in, const cJSON *root, const chart_sim_opts *o, chart **out);

#endif
