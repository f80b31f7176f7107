/* The simulation case of fairway simulate and optimize (docs/simulation.md, docs/formats.md): ship and
 * channel (case/ship_channel.h), transit, criterion, RAO source, tide (harmonic or a water-level record),
 * waves, simulation, costs and the optimize grid. */
#ifndef FAIRWAY_CLI_SIM_CASE_H
#define FAIRWAY_CLI_SIM_CASE_H

#include <stdint.h>

#include "case/csv.h"
#include "case/ship_channel.h"
#include "case/transit_case.h"

#define SIM_MAX_GRID 32

/* A simulation case, read and checked (defaults filled in). */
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
    uint64_t seed;             /* simulation.seed: an integer in [0, 2^53) */
    double c_wait, c_topup, c_dredge, rate, life, maint;
    double g_bed[SIM_MAX_GRID], g_speed[SIM_MAX_GRID], g_ships[SIM_MAX_GRID];
    size_t n_bed, n_speed, n_ships;
} sim_case;

/* Read and check `file` into a new case (*out, free with sim_case_free); 0, or an exit status with the
 * message printed (then *out is NULL). */
int sim_case_load(const char *file, sim_case **out);
void sim_case_free(sim_case *c);

/* Source strip: compute the one transfer-function table of the simulation (speeds of the case and its
 * grid, headings 90..180 deg, depths bracketing every bed level and tide) on `threads` threads, and make
 * c->rao_src from it. 0, or an exit status with the message printed. */
int sim_case_strip_table(sim_case *c, size_t threads);

#endif
