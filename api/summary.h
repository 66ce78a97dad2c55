/*
 * summary.h - geometry summary of an airfoil: maximum thickness and camber
 * with their locations, LE radius, TE thickness and angle, area.
 *
 * Input is the core's borrowed two-surface view (core/airfoil.h), each
 * surface LE to TE with strictly increasing x, in the normalized frame.
 * Pure function of its input: reentrant, no allocation, no global state.
 */
#ifndef CFACS_API_SUMMARY_H
#define CFACS_API_SUMMARY_H

#include "core/airfoil.h"
#include "core/status.h"

/* Fewest points summary_compute accepts per surface. */
#define SUMMARY_MIN_POINTS 2

/* The summary. Lengths are in the units of the input (chords when
 * normalized). All NaN after a failed summary_compute. */
struct summary {
    double max_thickness;   /* max of t(x) = y_upper(x) - y_lower(x) */
    double max_thickness_x; /* x where it occurs */
    double max_camber;      /* c(x) = (y_upper(x) + y_lower(x)) / 2 of the
                               largest magnitude, signed (negative for a
                               negatively cambered airfoil) */
    double max_camber_x;    /* x where it occurs */
    double le_radius;       /* 1 / cf_curvature_le: circle through lower
                               point 1, upper point 0 (the LE) and upper
                               point 1 (0-based); negative for a concave
                               nose, INFINITY when they are collinear */
    double te_thickness;    /* distance between the two last points */
    double te_angle_deg;    /* angle from the upper surface's last segment
                               (direction LE->TE) to the lower one's, in
                               degrees in (-180, 180]: positive when the
                               surfaces converge, the usual wedge */
    double area;            /* shoelace area of the closed contour upper
                               TE->LE, lower LE->TE, straight TE closure;
                               positive when upper lies above lower */
};

/* Computes the geometry summary of af.
 *
 * t(x) and c(x) are evaluated on the x range both surfaces cover, with each
 * surface interpolated in x by a piecewise cubic Hermite curve whose node
 * slopes are those of the parabola through the node and its neighbours
 * (Bessel slopes; local, exact for quadratics, O(h^3) error, no
 * workspace). The maxima are located among the union of both surfaces'
 * x values in that range, then refined by golden-section search between
 * the neighbouring union points. The three-point LE radius is the coarse
 * estimate it is: on a 200-point cosine grid of a NACA 0012 it is 0.5%
 * below the analytic 1.1019 t^2.
 *
 * @param af  the airfoil (borrowed for the call)
 * @param[out] out  the summary; all NaN on failure
 * @param[out] err  optional; the message names the offending surface and
 *             index
 * @return CF_OK; CF_EINVAL for a NULL argument, fewer than
 *         SUMMARY_MIN_POINTS points on a surface, a non-finite coordinate,
 *         x not strictly increasing, or surfaces sharing no x range.
 * Complexity O((n_upper + n_lower) log(n_upper + n_lower)).
 */
enum cf_status summary_compute(const struct cf_airfoil *af, struct summary *out,
                               struct cf_error *err) CF_WARN_UNUSED;

#endif /* CFACS_API_SUMMARY_H */
