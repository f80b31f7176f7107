/*
 * fairway/channel.h — the ship's main particulars and the channel geometry:
 * one description from which the blockage for squat
 * (fairway/squat.h) and the sub-passages of Eq. 6.4-6.6 both come.
 * See docs/squat.md.
 *
 * Units: metres, m^2; coefficients are dimensionless. Positions along the
 * hull are measured from midships, positive forward.
 *
 * A channel is a list of segments, each a symmetric trapezoidal cut:
 *
 *        water level ~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~ (+ water_level_m above datum)
 *        chart datum - - - - - - - - - - - - - - - - - - - - - - -
 *                  overbank \                           / (only for a trench, trench_height_m > 0)
 *                            \  side slope n : 1       /  h_T = trench_height_m
 *                             \_______________________/
 *                                  bottom_width_m W           depth_below_datum_m below datum
 *
 * At water depth h = depth_below_datum_m + water level the cut has the wetted
 * area A = h (W + n h) and the surface width W + 2 n h (if its banks reach the
 * surface). A trench (0 < h_T < h) has submerged banks: beyond them the bed is
 * at depth h - h_T and extends without limit.
 */
#ifndef FAIRWAY_CHANNEL_H
#define FAIRWAY_CHANNEL_H

#include <stddef.h>

#include "fairway/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Midship section coefficient used when a ship gives none (C_M = 0): 0.98, the
 * value PIANC-based squat tools use for A_s = 0.98 B T (full-bodied merchant
 * ships have C_M 0.98-0.995). */
#define FW_SHIP_DEFAULT_MIDSHIP_COEFFICIENT 0.98

/* Main particulars of a ship. Initialise with fw_ship_init (it marks the
 * optional fields as not given), then fill the required ones. */
typedef struct fw_ship {
    double lpp_m;                  /* L, length between perpendiculars, > 0 */
    double beam_m;                 /* B, moulded breadth, > 0, < L */
    double draft_m;                /* T, draft at rest, > 0, < L */
    double block_coefficient;      /* C_B in (0.3, 1.0] */
    double waterplane_coefficient; /* C_WP in [C_B, 1], or 0 = not given */
    double midship_coefficient;    /* C_M in [C_B, 1], or 0 = not given (FW_SHIP_DEFAULT_MIDSHIP_COEFFICIENT) */
    double critical_point_x_m;     /* point of the keel checked for touching, from midships positive
                                      forward, |x| <= L/2; NaN = not given: the stern (AP), x = -L/2,
                                      as the thesis (Ch. 5.5) */
} fw_ship;

/* All zero, with critical_point_x_m = NaN (not given). NULL is a no-op. */
void fw_ship_init(fw_ship *ship);

/* Check the particulars. FW_EINVAL, err->field one of "lpp_m", "beam_m",
 * "draft_m", "block_coefficient", "waterplane_coefficient",
 * "midship_coefficient", "critical_point_x_m": a dimension not finite or
 * <= 0, beam or draft >= lpp, C_B outside (0.3, 1], C_WP or C_M outside
 * [C_B, 1] (C_B = C_M C_P with C_P <= 1), a critical point off the hull. */
int fw_ship_validate(const fw_ship *ship, fw_error *err);

/* C_M as given, or FW_SHIP_DEFAULT_MIDSHIP_COEFFICIENT when 0. */
double fw_ship_midship_coefficient(const fw_ship *ship);

/* Midship section area below the waterline, A_s = C_M B T [m^2]. */
double fw_ship_midship_area(const fw_ship *ship);

/* Displaced volume C_B L B T [m^3]. */
double fw_ship_displacement_volume(const fw_ship *ship);

/* The critical point x [m from midships, + forward]: as given, or -L/2. */
double fw_ship_critical_x(const fw_ship *ship);

/* Barrass's (2004) width of influence of a ship in open water,
 * F_B = 7.04 C_B^-0.85 B [m]: beyond it the banks no longer change the squat. */
double fw_ship_influence_width(const fw_ship *ship);

/* Channel kinds of the squat literature (PIANC 2014, Briggs et al. 2009):
 * unrestricted (open water, or banks beyond the width of influence), restricted
 * (a dredged trench whose banks are under water) and canal (banks above water). */
typedef enum fw_channel_kind {
    FW_CHANNEL_AUTO = 0,         /* input only: classify by fw_channel_classify's rule */
    FW_CHANNEL_UNRESTRICTED = 1,
    FW_CHANNEL_RESTRICTED = 2,
    FW_CHANNEL_CANAL = 3
} fw_channel_kind;

/* "auto", "unrestricted", "restricted", "canal"; "?" for other values. */
const char *fw_channel_kind_name(fw_channel_kind kind);

/* Parse a name of fw_channel_kind_name (also "open" for unrestricted).
 * FW_EINVAL with field "kind" for an unknown name. */
int fw_channel_kind_parse(const char *name, fw_channel_kind *kind, fw_error *err);

/* One segment of a channel, of constant section. */
typedef struct fw_channel_segment {
    double length_m;             /* along the axis, > 0 */
    double depth_below_datum_m;  /* bed of the cut below chart datum, > 0 */
    double bottom_width_m;       /* W > 0 */
    double side_slope;           /* n >= 0, horizontal per vertical (0 = vertical banks) */
    double trench_height_m;      /* h_T >= 0: height of the cut's banks above its bed when they are
                                    submerged (a dredged trench); 0 = banks rise above any water
                                    level (a canal-type section) */
    fw_channel_kind kind;        /* FW_CHANNEL_AUTO = classify; or force a kind */
    const char *name;            /* optional label (may be NULL); not owned */
} fw_channel_segment;

/* A channel: `count` segments in sailing order. Not owned: the caller keeps
 * the array alive while the channel is used. */
typedef struct fw_channel {
    const fw_channel_segment *segments;
    size_t count;
} fw_channel;

/* Check one segment. FW_EINVAL, err->field "length_m", "depth_below_datum_m",
 * "bottom_width_m", "side_slope", "trench_height_m" or "kind". */
int fw_channel_segment_validate(const fw_channel_segment *seg, fw_error *err);

/* Check a channel: at least one segment, each valid. FW_EINVAL; err->field
 * "segments" (none), or "segments[i].FIELD", e.g. "segments[2].bottom_width_m"
 * with the message "must be > 0 (got -5)". */
int fw_channel_validate(const fw_channel *ch, fw_error *err);

/* Total length of the channel [m] (sum of the segment lengths). */
double fw_channel_length(const fw_channel *ch);

/* Wetted area h (W + n h) [m^2] and surface width W + 2 n h [m] of a
 * trapezoid of bottom width W and side slope n at water depth h. */
double fw_trapezoid_area(double h, double bottom_width, double side_slope);
double fw_trapezoid_surface_width(double h, double bottom_width, double side_slope);

/* The section of a segment at a water level, as the squat formulae see it. */
typedef struct fw_channel_section {
    double water_depth_m;       /* h = depth_below_datum_m + water level */
    double trapezoid_area_m2;   /* h (W + n h): the cut with its slopes carried up to the surface
                                   (the whole wetted section of a canal; Huuska's S_h section) */
    double surface_width_m;     /* W + 2 n h, the width of that trapezoid at the surface */
    double bank_top_width_m;    /* W + 2 n min(h_T, h) (a canal: the surface width) */
    double trench_ratio;        /* h_T / h, clamped to 1 (1 = canal: banks above water) */
    double influence_width_m;   /* Barrass's F_B of the ship */
    double effective_area_m2;   /* A_c for Barrass's blockage: kind AUTO, the wetted area of the real
                                   section (cut and overbanks) within the width of influence centred
                                   on the axis; forced CANAL, the whole trapezoid (Eq. 5.39
                                   literally); forced UNRESTRICTED, F_B h; forced RESTRICTED, as AUTO */
    fw_channel_kind kind;       /* as given, or classified */
} fw_channel_section;

/* Classification rule (docs/squat.md), with F_B the width of influence:
 *   the banks are above water (h_T = 0 or h_T >= h): canal if the surface width
 *   W + 2 n h < F_B, else unrestricted;
 *   a trench (0 < h_T < h): restricted if its bank-top width W + 2 n h_T < F_B,
 *   else unrestricted. */
fw_channel_kind fw_channel_classify(const fw_channel_segment *seg, const fw_ship *ship, double water_level_m);

/* The section of `seg` for `ship` at water_level_m above chart datum. Errors:
 * an invalid ship or segment (their fields); FW_EDOMAIN "water_level_m" when
 * h <= 0 (no water). A draft deeper than h is not an error here (fw_squat
 * reports it). */
int fw_channel_section_at(const fw_channel_segment *seg, const fw_ship *ship, double water_level_m,
                          fw_channel_section *out, fw_error *err);

/* Blockage S = A_s / A_c (NaN unless A_c > 0). */
double fw_blockage(double midship_area, double channel_area);

#ifdef __cplusplus
}
#endif
#endif
