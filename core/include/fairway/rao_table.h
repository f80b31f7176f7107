/*
 * fairway/rao_table.h — tabulated heave and pitch transfer functions.
 *
 * A table holds complex heave [m/m] and pitch [rad/m] on a full grid of
 * speed U [m/s] x heading mu [rad] x absolute wave frequency omega [rad/s],
 * optionally x water depth h [m], in fairway's conventions (fairway/rao.h):
 * mu = 0 following, pi/2 beam, pi head seas; x forward from midships; heave
 * up; pitch bow down; z(x) = heave - (x - x_ref) pitch; phases relative to the
 * wave elevation at x_ref with time factor e^{+i omega_e t}. Importers convert
 * other programs' conventions on the way in (docs/rao_tables.md derives them).
 *
 * Sources of tables (all parse a text buffer; the core reads no files):
 *   fw_rao_table_parse_re1      VERES/ShipX motion transfer functions (.re1)
 *   fw_rao_table_parse_pdstrip  the S175 PDStrip result CSVs (one depth each)
 *   fw_rao_table_merge_depths   several single-depth tables -> one with a depth axis
 *   fw_rao_table_parse_csv      fairway's own CSV table (docs/rao_tables.md)
 *   fw_rao_table_write_csv      ... and its writer (round-trips)
 * and fw_rao_source_from_table() puts a table behind the fw_rao_source
 * interface, interpolating in frequency, heading, speed and depth.
 *
 * Errors of the parsers are FW_EINVAL with a message that starts with
 * "line N: " (1-based line of the text); the caller prefixes the file name
 * ("input.re1: line 1234: expected 3 numbers ..."). The field is "file" for
 * errors of form and the table field ("omega_rad_s", "heading_deg", ...)
 * for invalid values. Parsers accept LF and CRLF line ends and rely on
 * strtod in the "C" numeric locale (the default unless the program calls
 * setlocale).
 */
#ifndef FAIRWAY_RAO_TABLE_H
#define FAIRWAY_RAO_TABLE_H

#include <stddef.h>

#include "fairway/common.h"
#include "fairway/fft.h" /* fw_complex */
#include "fairway/rao.h"

#ifdef __cplusplus
extern "C" {
#endif


#define FW_RAO_TABLE_NAME_MAX 64

/*
 * The table. Allocated by fw_rao_table_new() (or a parser) and released by
 * fw_rao_table_free(); its arrays belong to it. The fields may be read and
 * written directly; fw_rao_table_validate() checks them.
 *
 * Grids are strictly increasing: speed_m_s >= 0; heading_rad within [0, pi];
 * omega_rad_s > 0; depth_m > 0, INFINITY (deep water) allowed as the last.
 * n_depth == 0 means the table has no depth axis (e.g. VERES, whose .re1
 * does not state the depth): a query's depth is then not checked, and the
 * caller is responsible for using the table only where it applies.
 *
 * heave[] and pitch[] hold max(n_depth, 1) * n_speed * n_heading * n_omega
 * values, frequency fastest:
 *     index = ((id * n_speed + is) * n_heading + ih) * n_omega + iw
 * (fw_rao_table_index()).
 */
typedef struct fw_rao_table {
    size_t n_speed, n_heading, n_omega, n_depth;
    double *speed_m_s;   /* [n_speed] */
    double *heading_rad; /* [n_heading] */
    double *omega_rad_s; /* [n_omega] */
    double *depth_m;     /* [n_depth], NULL if n_depth == 0 */
    fw_complex *heave;   /* m per m of wave amplitude */
    fw_complex *pitch;   /* rad per m of wave amplitude, bow down positive */
    double x_ref_m;      /* motion and phase reference point from midships, + forward */
    /* What is known of the ship and the origin (empty / NaN if unknown). */
    char source[16];                  /* "veres", "pdstrip", "table", ... (fw_rao_source.name) */
    char ship[FW_RAO_TABLE_NAME_MAX]; /* ship name */
    double lpp_m, beam_m, draft_m;
    double g;                         /* gravity [m/s^2] the program used, if it says */
} fw_rao_table;

/* Allocate a table with the given grid sizes (n_speed, n_heading, n_omega
 * >= 1; n_depth >= 0). Grids are set to NaN (so an unfilled grid fails
 * validation), values to 0, x_ref_m to 0, metadata to unknown, source to
 * "table". Returns NULL on FW_EINVAL (a zero size, or a size overflow) or
 * FW_ENOMEM, with err filled. */
fw_rao_table *fw_rao_table_new(size_t n_speed, size_t n_heading, size_t n_omega, size_t n_depth,
                               fw_error *err);

/* Release a table. NULL is a no-op. */
void fw_rao_table_free(fw_rao_table *t);

/* Deep copy; NULL with err filled on failure. */
fw_rao_table *fw_rao_table_copy(const fw_rao_table *t, fw_error *err);

/* Index of node (id, is, ih, iw) in heave[] / pitch[] (id = 0 if n_depth == 0). */
size_t fw_rao_table_index(const fw_rao_table *t, size_t id, size_t is, size_t ih, size_t iw);

/* Check a table: sizes, strictly increasing finite grids within their
 * domains, finite values and x_ref_m. FW_EINVAL naming the field
 * ("omega_rad_s", "heading_deg", "speed_kn", "depth_m", "heave", "pitch",
 * "x_ref_m"), e.g. "omega_rad_s not increasing at index 12 (0.5 after 0.6)". */
int fw_rao_table_validate(const fw_rao_table *t, fw_error *err);

/*
 * Put a table behind the transfer-function interface. The table is validated
 * and COPIED: the caller keeps t and may free it at once. Returns NULL with
 * err filled on failure. The source's name is t->source, x_ref_m is
 * t->x_ref_m, [omega_min, omega_max] the table's frequency range.
 *
 * Evaluation (fw_rao_source.eval):
 *  - heading: any finite mu is reduced modulo 2 pi; mu in (pi, 2 pi) (waves
 *    from the other side) is mapped to 2 pi - mu, exact for heave and pitch
 *    of a ship symmetric about its centre plane;
 *  - speed, heading and depth outside the table's range (by more than 1e-9
 *    of the range's scale at the ends) are FW_EDOMAIN naming "speed_kn",
 *    "heading_deg" or "depth_m"; never extrapolated. A single-node axis
 *    admits its node only. NaN anywhere, or depth <= 0, is FW_EINVAL;
 *  - depth is interpolated linearly in T/h (deep water: T/h = 0); with a
 *    constant draft T this is linear in 1/h, so T is not needed;
 *  - frequencies outside [omega_min, omega_max] (1e-9 relative tolerance)
 *    give zero heave and pitch and are counted in *n_outside (assigned, may
 *    be NULL); a negative or NaN frequency is FW_EINVAL ("omega_rad_s").
 *    The frequencies need not be sorted;
 *  - interpolation is a tensor product of 1-D steps, in the order heading,
 *    speed, depth, frequency. Each step between nodes H0, H1 with weight w
 *    takes the amplitude linearly, |H| = (1-w)|H0| + w|H1|, and the phase of
 *    the linear combination (1-w)H0 + wH1: no loss of amplitude where the
 *    phase turns between nodes (interpolating Re/Im would shrink it by
 *    cos(dphi/2)), and the phase of the larger node wins where the other's is
 *    noise. Exact at nodes. docs/rao_tables.md gives the reasons.
 * Evaluation does not modify the source and allocates nothing.
 */
fw_rao_source *fw_rao_source_from_table(const fw_rao_table *t, fw_error *err);

/*
 * VERES/ShipX motion transfer functions (.re1), version 4 layout: 6 text
 * lines; rho g; Lpp B T; LCG VCG; nvel nhead nfreq ndof; then for each
 * speed a line "U sinkage trim x_m z_m" (U in m/s; x_m, z_m the motion
 * reference point in VERES axes), for each heading a line with the heading
 * [deg], for each frequency a line with omega [rad/s] followed by ndof
 * lines "dof Re Im". VERES axes are x aft from midships, y starboard, z up,
 * heading 0 = head seas; so on the way in:
 *     mu = pi - heading,  heave = heave_V,  pitch = -pitch_V,
 *     x_ref_m = -x_m (the reference point, where VERES also refers the phase).
 * Speeds, headings and frequencies may come in increasing or decreasing
 * order (they are sorted); a non-monotonic or repeated list, a heading
 * outside 0..180 deg, a list that differs between blocks, or a truncated
 * or malformed file is FW_EINVAL with "line N: ..." in the message. Speeds
 * within 1e-6 relative of a multiple of 0.001 kn are snapped to it (the
 * file prints 7 digits: 10.28889 m/s is 20 kn). The table has no depth axis.
 * *out is set on success only; free it with fw_rao_table_free().
 */
int fw_rao_table_parse_re1(const char *text, size_t len, fw_rao_table **out, fw_error *err);

/*
 * The PDStrip result CSVs of fixtures/rao (one water depth per file; docs).
 * Columns are found by header name: depth_m, speed_kn, heading_deg,
 * omega_rad_s, heave_amp, heave_phase_deg, pitch_amp_rad_per_m,
 * pitch_phase_deg; others are ignored. Conventions are fairway's (heading
 * 180 head seas, pitch bow down, phase lead relative to the wave at LCG);
 * depth_m >= 1000000 means deep water (stored as INFINITY). x_ref_m comes
 * from a "# x_ref_m = ..." comment if present, else from the header comments
 * "Lpp=... m" and "LCG ... <number> m fwd of AP": x_ref = LCG - Lpp/2.
 * The table has a depth axis of one node (merge files with
 * fw_rao_table_merge_depths). Any row order; the rows must form a full grid.
 */
int fw_rao_table_parse_pdstrip(const char *text, size_t len, fw_rao_table **out, fw_error *err);

/*
 * Merge n >= 1 tables, each with n_depth >= 1, into one whose depth axis is
 * the union of theirs (sorted; deep water last). The speed, heading and
 * frequency grids and x_ref_m must agree (1e-9 relative); a depth given
 * twice is an error. FW_EINVAL naming "depth_m" (or the disagreeing grid).
 * Metadata come from tables[0]. *out is set on success only.
 */
int fw_rao_table_merge_depths(const fw_rao_table *const *tables, size_t n, fw_rao_table **out,
                              fw_error *err);

/*
 * fairway's CSV table (docs/rao_tables.md): '#' comment lines, of which
 * "# x_ref_m = <m>" is required and "# ship = ", "# source = ",
 * "# lpp_m = ", "# beam_m = ", "# draft_m = ", "# gravity_m_s2 = " are
 * read if present; one header row naming the columns speed_kn, heading_deg,
 * omega_rad_s, [depth_m,] heave_amp_m_per_m, heave_phase_deg,
 * pitch_amp_rad_per_m, pitch_phase_deg in any order (an unknown or repeated
 * column is an error); rows in any order forming a full grid (a missing node
 * is an error naming it, a repeated node an error naming both lines).
 * heading_deg in [0, 180]; depth_m "inf" or "deep" for deep water.
 */
int fw_rao_table_parse_csv(const char *text, size_t len, fw_rao_table **out, fw_error *err);

/* Write t (validated first) as a fairway CSV table into a malloc'ed,
 * NUL-terminated string (*text_out, length *len without the NUL; the caller
 * frees it). Numbers are written with 17 significant digits, so parsing the
 * text back gives the table to rounding (~1e-15 relative). */
int fw_rao_table_write_csv(const fw_rao_table *t, char **text_out, size_t *len, fw_error *err);

#ifdef __cplusplus
}
#endif
#endif
