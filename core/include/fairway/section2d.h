/*
 * fairway/section2d.h — 2-D hydrodynamics of a ship section in heave, in
 * finite and infinite water depth (Frank's close-fit source method).
 *
 * The section is symmetric about its centre plane. The caller gives the
 * starboard half of the WETTED contour as points (y_i, z_i), y >= 0 the
 * half-breadth, z <= 0 below the still waterline (z = 0), ordered from the
 * keel on the centre plane (y_0 = 0, z_0 = -T_section) to the waterline
 * (z_{n-1} = 0, y_{n-1} = b/2). The solver re-panels the contour itself.
 *
 * Time dependence Re[. e^{i omega_e t}], z up, bottom at z = -h.
 * Per unit length of section and unit heave velocity amplitude, the heave
 * radiation potential psi3 gives the added mass a33 [kg/m] and damping
 * b33 [N s/m^2]: a33 = -rho Re oint psi3 n3 dl, b33 = omega_e rho Im oint psi3 n3 dl
 * with n the unit normal out of the body into the fluid and dpsi3/dn = n3 (both
 * come out positive); method, formulas and checks in docs/strip_section.md.
 *
 * With an incident wave (absolute frequency omega, wave number k at depth h,
 * heading beta: 180 deg head seas), the sectional Froude-Krylov force f_FK
 * and the diffraction force f_D (Haskind relation with psi3), per unit wave
 * amplitude and unit length [N/m per m], WITHOUT the longitudinal factor
 * e^{-i k x cos beta} (the strip assembly applies it), in the phase
 * convention of the incident potential
 *     phi0 = (i g / omega) cosh k(z+h)/cosh kh e^{-i k (x cos beta + y sin beta)}
 * (deep water: e^{kz}), wave elevation at the origin = Re[e^{i omega_e t}].
 * Long waves (k -> 0): f_FK -> +rho g b (the hydrostatic force of a crest).
 * See /work/shared/notes/strip-theory.md section 2 for f_FK and f_D.
 *
 * Thread-safe: a prepared section is read-only in fw_section2d_solve (which
 * allocates its own workspace), so several threads may share one.
 */
#ifndef FAIRWAY_SECTION2D_H
#define FAIRWAY_SECTION2D_H

#include <stddef.h>

#include "fairway/common.h"
#include "fairway/fft.h" /* fw_complex */

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fw_section2d_opts {
    size_t n_panels; /* panels on the half contour; 0 = default (24) */
    int no_lid;      /* 1 = do NOT remove irregular frequencies (for tests); 0 = default (lid on) */
} fw_section2d_opts;

typedef struct fw_section2d fw_section2d;

/* Prepare a section from its half contour (n >= 2 points, see above).
 * FW_EINVAL naming "section" for: fewer than 2 points, a point with y < 0 or
 * z > 0, a first point off the centre plane, a last point off the waterline,
 * a contour that crosses itself, a zero-area section. NULL on failure. */
fw_section2d *fw_section2d_new(const double *y, const double *z, size_t n,
                               const fw_section2d_opts *opts, fw_error *err);
void fw_section2d_free(fw_section2d *s);

double fw_section2d_beam(const fw_section2d *s);  /* full waterline breadth b [m] */
double fw_section2d_draft(const fw_section2d *s); /* section draft T [m] (deepest point) */
double fw_section2d_area(const fw_section2d *s);  /* full immersed area [m^2] */

typedef struct fw_section2d_wave {
    double omega_rad_s; /* absolute wave frequency omega > 0 */
    double k_rad_m;     /* wave number for omega at this depth (dispersion) */
    double heading_rad; /* beta, 0 following .. pi head seas (any real) */
} fw_section2d_wave;

enum {
    FW_SECTION2D_NEAR_IRREGULAR = 1, /* omega_e close to an irregular frequency with no_lid */
    FW_SECTION2D_COARSE_GAP = 2      /* finite depth: a panel near the keel is longer than the
                                        keel gap h - T (results degrade: ask for more n_panels,
                                        about contour length / (h - T)) */
};

typedef struct fw_section2d_hydro {
    double a33;       /* added mass per unit length [kg/m] */
    double b33;       /* damping per unit length [N s / m^2] */
    double wave_amp;  /* far-field radiated wave amplitude per unit heave amplitude [-] */
    fw_complex f_fk;  /* Froude-Krylov force per unit length and wave amplitude [N/m/m] */
    fw_complex f_d;   /* diffraction force (Haskind) per unit length and wave amplitude [N/m/m] */
    int flags;        /* FW_SECTION2D_* bits */
} fw_section2d_hydro;

/* Solve the heave radiation problem at encounter frequency omega_e > 0 in
 * depth h (INFINITY = deep water; finite h must exceed the section draft:
 * FW_EDOMAIN "depth_m" otherwise), density rho > 0, gravity g > 0. If wave
 * is not NULL also evaluate f_fk and f_d for it (else they are set to 0).
 * *out is filled on success. */
int fw_section2d_solve(const fw_section2d *s, double omega_e, double depth_m, double rho,
                       double g, const fw_section2d_wave *wave, fw_section2d_hydro *out,
                       fw_error *err);

#ifdef __cplusplus
}
#endif
#endif
