/*
 * fairway/policy.h — the entrance policy of a ship in a channel (thesis
 * Ch. 5.4.1, 5.5.3, Table 5.2, Figures 5.14-5.16): over a grid of sea states
 * (Hs x Tz of the modified Pierson-Moskowitz spectrum, Eq. 5.38, x wave
 * heading relative to the ship), whether the transit is allowed, the largest
 * admissible draft, the required depth/draft ratio and beta/Hs, with the
 * PIANC lumped depth/draft ratio and the USACE 1.2 Hs wave allowance beside
 * each cell. docs/policy.md defines every quantity.
 *
 * The rule is the one of fw_transit_assess (thesis Eq. 6.4-6.6): allowed
 * when the available clearance kc_i >= beta_i in every sub-passage for a
 * whole-transit probability alpha. A draft or water level at which draft plus
 * squat reach the bed (FW_EDOMAIN of fw_transit_new for a segment) is "not
 * allowed", not an error.
 *
 * Searches (docs/policy.md): a bracket guided by the margin kc - beta at the
 * case's draft and level, widened by doubling until it holds a change from
 * not allowed to allowed, then Brent's method (bisection-safeguarded) on the
 * margin to a bracket of at most the tolerance (default 1 mm); the value
 * reported is the allowed end of the final bracket. The margin is assumed
 * monotonic in the water level and in the draft.
 */
#ifndef FAIRWAY_POLICY_H
#define FAIRWAY_POLICY_H

#include <stddef.h>

#include "fairway/channel.h"
#include "fairway/common.h"
#include "fairway/guidelines.h"
#include "fairway/rao.h"
#include "fairway/rao_closed.h" /* fw_rao_factory_closed_form, the usual factory */
#include "fairway/transit.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What fw_policy_compute computes besides allowed, p_touch and beta. */
enum fw_policy_what {
    FW_POLICY_REQUIRED_DEPTH = 1u << 0, /* required_depth_ratio and friends */
    FW_POLICY_MAX_DRAFT = 1u << 1,      /* max_draft_m (needs a draft range) */
    FW_POLICY_NO_SEARCH = 1u << 2       /* alone: neither search (allowed, p_touch, beta, guidelines) */
};

/* The sea states and the search settings. Zero means the default where one
 * is stated. */
typedef struct fw_policy_grid {
    const double *hs_m;        /* n_hs significant wave heights [m], > 0 */
    size_t n_hs;
    const double *tz_s;        /* n_tz mean zero-crossing periods [s] of Eq. 5.38 */
    size_t n_tz;
    const double *heading_rad; /* n_heading wave headings relative to the ship (0 following,
                                  pi head); NULL or n_heading = 0: the case's heading_rad */
    size_t n_heading;
    unsigned what;             /* fw_policy_what bits; 0 = both searches */
    double draft_min_m;        /* max-draft search range [draft_min_m, draft_max_m], 0 < min < max;
                                  both 0: no max-draft search (max_draft_m NaN, FW_POLICY_DRAFT_SKIPPED) */
    double draft_max_m;
    double depth_tol_m;        /* bracket of the water-level search; 0 = 1e-3 m */
    double draft_tol_m;        /* bracket of the draft search; 0 = 1e-3 m */
    double max_depth_ratio;    /* the level search stops at shallowest depth / draft = this; 0 = 3 */
    int channel_type;          /* FW_GL_OUTER (0, default) or FW_GL_INNER: the PIANC lumped row */
    const fw_gl_tables *tables;/* guideline tables; NULL = the defaults */
} fw_policy_grid;

/* Flags of a cell. */
enum fw_policy_flag {
    FW_POLICY_NO_CLEARANCE = 1u << 0,     /* at the case's draft and level, draft + squat reach the bed
                                             in some segment: not allowed, p_touch 1, beta NaN */
    FW_POLICY_DEPTH_NOT_FOUND = 1u << 1,  /* not allowed even at max_depth_ratio: required_* NaN */
    FW_POLICY_DEPTH_OUT_OF_RANGE = 1u << 2, /* the RAO source has no data at a depth the search needed
                                             (FW_EDOMAIN "depth_m"): required_* NaN */
    FW_POLICY_DRAFT_ALL_ALLOWED = 1u << 3, /* allowed at draft_max_m: max_draft_m = draft_max_m (a lower bound) */
    FW_POLICY_DRAFT_NONE_ALLOWED = 1u << 4,/* not allowed at draft_min_m: max_draft_m NaN */
    FW_POLICY_DRAFT_SKIPPED = 1u << 5,    /* no draft range / not asked: max_draft_m NaN */
    FW_POLICY_DRAFT_OUT_OF_RANGE = 1u << 6,/* the RAO source refused a draft or depth of the search:
                                             max_draft_m NaN */
    FW_POLICY_DEPTH_SKIPPED = 1u << 7     /* not asked: required_* NaN */
};

/* A flag's name for reports: "no_clearance", "depth_not_found",
 * "depth_out_of_range", "draft_all_allowed", "draft_none_allowed",
 * "draft_skipped", "draft_out_of_range", "depth_skipped"; NULL unless `flag`
 * is exactly one known bit. */
const char *fw_policy_flag_name(unsigned flag);

typedef struct fw_policy_cell {
    double hs_m, tz_s, heading_rad;
    unsigned flags;               /* fw_policy_flag bits */

    /* At the case's own draft and water level (one prepared fw_transit per heading). */
    int allowed;                  /* kc_i >= beta_i in every sub-passage */
    double p_touch;               /* whole transit, Eq. 6.4 (1 with FW_POLICY_NO_CLEARANCE) */
    size_t critical_segment;      /* least margin kc_i - beta_i (no clearance: least kc_i) */
    double water_depth_m;         /* h of the critical segment */
    double squat_m;               /* of the critical segment (NaN if the squat formula refused) */
    double clearance_m;           /* kc = h - T - squat of the critical segment (<= 0: no clearance) */
    double beta_m;                /* minimum safe clearance of the critical segment (Eq. 6.6) */
    double beta_over_hs;          /* beta_m / Hs (Fig. 5.16, against USACE's 1.2) */
    double margin_m;              /* kc - beta of the critical segment */
    double significant_motion_m;  /* 4 sqrt(m0) of the critical point's motion there */
    double resonance_share;       /* fw_transit_result's: > 0.5 means the closed form is unreliable */
    double wave_energy_outside;   /* share of the sea's energy outside the transfer function's data */

    /* Required depth (FW_POLICY_REQUIRED_DEPTH): the smallest uniform water-level offset that
     * makes the transit allowed at the case's draft; at it: */
    double required_depth_ratio;  /* h / T of the critical sub-passage (Fig. 5.15, Table 5.2) */
    double required_depth_m;      /* that h */
    double required_water_level_m;/* the water level above datum (the case's level + offset) */

    /* Largest admissible draft (FW_POLICY_MAX_DRAFT) in [draft_min_m, draft_max_m] at the case's
     * water level (the RAO source rebuilt by the factory for each trial draft). */
    double max_draft_m;

    /* Guidelines beside the cell (docs/guidelines.md). */
    double pianc_depth_ratio;     /* PIANC lumped d/T for this Hs and channel type */
    int pianc_allowed;            /* shallowest depth / T >= pianc_depth_ratio */
    double usace_factor;          /* USACE wave allowance per metre of Hs (1.2 deep draft) */
    double usace_allowance_m;     /* usace_factor * Hs */
    double usace_depth_ratio;     /* (T + squat + usace_allowance_m) / T at the critical segment
                                     (USACE's other allowances taken as 0) */
    int usace_allowed;            /* kc_i >= usace_allowance_m in every segment */
} fw_policy_cell;

/* Number of cells n_hs * n_tz * max(n_heading, 1), and the index of a cell:
 * (i_heading * n_hs + i_hs) * n_tz + i_tz. */
size_t fw_policy_cell_count(const fw_policy_grid *grid);
size_t fw_policy_cell_index(const fw_policy_grid *grid, size_t i_hs, size_t i_tz, size_t i_heading);

/* Compute the policy table of case `c` (its ship, channel, speed, duration,
 * squat options and water level; its heading unless the grid gives
 * headings) for a whole-transit probability alpha in (0, 1), with the
 * transfer functions from make(ship, make_ctx) on the frequencies omega[0..n)
 * (as fw_transit_new). cells receives fw_policy_cell_count(grid) cells.
 * Errors: FW_EINVAL naming "alpha", "hs_m", "tz_s", "heading_deg",
 * "draft_min_m", "draft_max_m", "depth_tol_m", "draft_tol_m",
 * "max_depth_ratio", "channel_type", or the case's fields (fw_transit_new);
 * the factory's and the RAO source's errors at the case's own draft;
 * FW_ENOMEM. On error the cells are unspecified. */
int fw_policy_compute(const fw_transit_case *c, fw_rao_factory make, void *make_ctx, const fw_policy_grid *grid,
                      double alpha, const double *omega, size_t n, fw_policy_cell *cells, fw_error *err);

#ifdef __cplusplus
}
#endif
#endif
