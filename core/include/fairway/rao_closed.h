/*
 * fairway/rao_closed.h — closed-form heave and pitch transfer functions
 * (Jensen, Mansour & Olsen 2004, Ocean Engineering 31, 61-85), for any speed
 * and heading, with finite-depth wave numbers. See docs/method.md.
 *
 * The model treats the hull as a homogeneous box of breadth C_B B and length L
 * with the Smith correction exp(-kT); heave and pitch are 90 degrees apart, so
 * the vertical motion at x from midships has |H_z| = eta sqrt(F^2 + x^2 G^2).
 * It misses the encounter resonance at lambda/L ~ 0.9-1.3 at speed by a factor
 * of 2 or more: fw_response reports the share of response energy from that band.
 */
#ifndef FAIRWAY_RAO_CLOSED_H
#define FAIRWAY_RAO_CLOSED_H

#include "fairway/rao.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fw_closed_form_ship {
    double lpp_m;              /* L */
    double beam_m;             /* B0 */
    double draft_m;            /* T */
    double block_coefficient;  /* C_B */
    double g;                  /* gravity [m/s^2]; 0 = FW_GRAVITY */
} fw_closed_form_ship;

/* Amplitudes at one frequency: heave |Phi_w| = eta F [m/m], pitch |Phi_theta|
 * = eta G [rad/m] (F, G signed as in the model), with k the wave number used. */
typedef struct fw_closed_form_point {
    double k, alpha, eta, f_heave, g_pitch;
} fw_closed_form_point;

/* The model at one absolute frequency omega >= 0, speed U, heading mu and
 * depth d (INFINITY = deep). Never divides by zero: the limits k_e -> 0
 * (beam seas), alpha -> 0 (zero encounter frequency) and omega -> 0 are taken
 * analytically. Errors name "lpp_m", "beam_m", "draft_m", "block_coefficient",
 * "speed_kn", "heading_deg", "depth_m". */
int fw_closed_form_eval(const fw_closed_form_ship *ship, double omega, double speed, double heading,
                        double depth, fw_closed_form_point *out, fw_error *err);

/* A transfer-function source of this model (x_ref = 0, midships).
 * Pitch phase: -i (head-going component, cos mu < 0) or +i (cos mu >= 0)
 * times eta G, which gives pitch -> -ik in long head waves and +ik in long
 * following waves (bow-down positive, e^{+i omega t}), as a real ship. */
fw_rao_source *fw_rao_closed_form_new(const fw_closed_form_ship *ship, fw_error *err);

/* Closed form (fairway/rao_closed.h) from the ship's L, B, T and C_B.
 * ctx: NULL, or a `double *` gravity [m/s^2] (0 = FW_GRAVITY); pass the
 * case's &g when it sets one, so the source and the transit agree. */
fw_rao_source *fw_rao_factory_closed_form(const fw_ship *ship, void *ctx, fw_error *err);

#ifdef __cplusplus
}
#endif
#endif
