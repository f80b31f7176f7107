/* Internals of the hull (core/ship/hull.c, core/ship/hull_particulars.c) shared with
 * the unit tests. Not part of the public interface. */
#ifndef FAIRWAY_HULL_INTERNAL_H
#define FAIRWAY_HULL_INTERNAL_H

#include <stddef.h>

#include "fairway/hull.h"

/* Sectional-area curve a(x) = A(x)/A_M of the particulars method
 * (/work/shared/notes/strip-theory.md section 3; docs/strip_hull.md):
 * a run of length l_run from the AP, a parallel middle body, an entrance of
 * length l_entrance ending at the FP. */
typedef struct fw_area_curve {
    double lpp;          /* L */
    double l_run;        /* L_R */
    double l_entrance;   /* L_E */
    double p_run, p_entrance; /* exponents p_R, p_E (>= 1) */
    double a_aft, a_fwd; /* a_A, a_F: area fractions at the AP and the FP */
} fw_area_curve;

/* a at s = distance from the AP (0..L). */
double fw_area_curve_eval(const fw_area_curve *c, double s);

/* Solve L_R and L_E for a prismatic coefficient cp and an LCB (from the AP,
 * lcb_ap_m) with the exponents and end fractions in *c (both p equal or not);
 * closed form (the linear area equation in the quadratic moment equation).
 * FW_EDOMAIN when no solution with L_R, L_E >= 0 and L_R + L_E <= L exists. */
int fw_area_curve_solve(fw_area_curve *c, double cp, double lcb_ap_m, fw_error *err);

/* Area fraction alpha and first-moment factor mu of one end (note section 3). */
double fw_area_curve_alpha(double a0, double p);
double fw_area_curve_mu(double a0, double p);

/* Number of points of station i and its stored contour (keel -> deck, heights above base). */
size_t fw_hull_station_points(const fw_hull *h, size_t i, const double **y, const double **z);

#endif
