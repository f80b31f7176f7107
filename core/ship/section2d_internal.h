/*
 * section2d_internal.h — private entry points of core/section2d.c, for the
 * unit tests (tests/unit/test_section2d.c). Not part of the public API.
 */
#ifndef FAIRWAY_SECTION2D_INTERNAL_H
#define FAIRWAY_SECTION2D_INTERNAL_H

#include <stddef.h>

#include "fairway/section2d.h"

/* Which representation fw_section2d_green_ uses for a finite depth. */
enum {
    FW_S2D_GREEN_AUTO = 0,     /* as the solver: series for |Y| >= 0.5 h, else integral form */
    FW_S2D_GREEN_INTEGRAL = 1, /* logs + E1 part + numerical remainder J (any |Y|) */
    FW_S2D_GREEN_SERIES = 2    /* John's eigenfunction series (|Y| > 0 only) */
};

/* The Green function G(y, z; eta, zeta) of the solver (nabla^2 G = 2 pi delta,
 * G ~ ln r, outgoing waves e^{-i k0 |Y|} for time e^{i omega t}) with its
 * gradient in the FIELD point (y, z): K = omega^2/g, h = depth (INFINITY =
 * deep water). out[0] = G, out[1] = dG/dy, out[2] = dG/dz. Returns 0, or
 * FW_EINVAL for a bad argument. */
int fw_section2d_green_(double K, double h, double y, double z, double eta, double zeta,
                        int form, fw_complex out[3]);

/* Solve the (symmetric part of the) diffraction problem DIRECTLY with the
 * solver's matrix, at zero speed (omega_e = wave->omega_rad_s), and return the
 * heave diffraction force per unit wave amplitude in the same convention as
 * fw_section2d_hydro.f_d, i.e. f_d = i omega rho oint phi_D n3 dl with
 * dphi_D/dn = -dphi0/dn on the contour. */
int fw_section2d_diffraction_direct_(const fw_section2d *s, double depth_m, double rho, double g,
                                     const fw_section2d_wave *wave, fw_complex *f_d,
                                     fw_error *err);

/* f = e^w E1(w) and g = f + ln w at w = wr + i wi (wi >= 0): fast = 0 the
 * reference evaluation (series / asymptotic), fast = 1 the solver's path
 * (series for |w| <= 2.5, Taylor lattice for 2.5 < |w| <= 16). */
int fw_section2d_e1_(double wr, double wi, int fast, fw_complex out[2]);

/* Number of body and lid panels actually used (after re-panelling). */
size_t fw_section2d_n_body_(const fw_section2d *s);
size_t fw_section2d_n_lid_(const fw_section2d *s);

/* First irregular wave number K_1 [1/m] of the equivalent rectangle (beam b,
 * draft area/b): K_1 b/2 = (pi/2) coth(pi T_eq / b). */
double fw_section2d_k_irregular_(const fw_section2d *s);

#endif
