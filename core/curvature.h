/*
 * curvature.h - discrete curvature of airfoil surfaces and the counts used
 * as smoothness diagnostics (method.md 4).
 *
 * Sign convention of the paper: a convex airfoil has positive curvature
 * on both surfaces, each ordered LE to TE (upper: minus the signed Menger
 * curvature, lower: plus). Pure functions on borrowed arrays; reentrant.
 */
#ifndef CF_CURVATURE_H
#define CF_CURVATURE_H

#include "airfoil.h"

/* Signed curvature of the circle through (x0,y0), (x1,y1), (x2,y2):
 * positive for a counter-clockwise turn; 0 for collinear points. */
double cf_curvature_menger(double x0, double y0, double x1, double y1,
                           double x2, double y2);

/* Three-point curvature at the interior points 1..n-2 of a surface (LE to
 * TE) into kappa[1..n-2]; kappa[0] and kappa[n-1] are left unchanged. */
void cf_curvature_three_point(const double *x, const double *y, int n,
                              enum cf_surface surface, double *kappa);

/* Curvature at the LE point from the lower point 2, the LE point and the
 * upper point 2 (positive for a convex nose). */
double cf_curvature_le(const struct cf_airfoil *af);

/* Local extrema (strict turns of the sequence, plateaus skipped) and sign
 * changes of kappa[from..to] (0-based, inclusive). */
void cf_curvature_counts(const double *kappa, int from, int to, int *extrema,
                         int *sign_changes);

/* Total variation sum |kappa[i+1] - kappa[i]| over [from, to]. */
double cf_curvature_total_variation(const double *kappa, int from, int to);

#endif /* CF_CURVATURE_H */
