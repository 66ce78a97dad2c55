/*
 * curvature.c - three-point (Menger) curvature and its counts.
 *
 * kappa = 2 ((x1-x0)(y2-y0) - (y1-y0)(x2-x0)) / (|p1-p0| |p2-p1| |p2-p0|),
 * the reciprocal radius of the circle through three points, signed by the
 * turning direction. Extrema are counted on the sequence of differences,
 * skipping exact zeros so that a plateau counts once.
 */
#include "curvature.h"

#include <math.h>

double
cf_curvature_menger(double x0, double y0, double x1, double y1, double x2,
                    double y2)
{
    double cross = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
    double a = hypot(x1 - x0, y1 - y0);
    double b = hypot(x2 - x1, y2 - y1);
    double c = hypot(x2 - x0, y2 - y0);
    double den = a * b * c;
    if (!(den > 0.0))
        return 0.0;
    return 2.0 * cross / den;
}

void
cf_curvature_three_point(const double *x, const double *y, int n,
                         enum cf_surface surface, double *kappa)
{
    double sign = surface == CF_UPPER ? -1.0 : 1.0;
    for (int i = 1; i + 1 < n; i++)
        kappa[i] = sign * cf_curvature_menger(x[i - 1], y[i - 1], x[i], y[i],
                                              x[i + 1], y[i + 1]);
}

double
cf_curvature_le(const struct cf_airfoil *af)
{
    /* lower point 2 -> LE -> upper point 2 turns clockwise on a convex
     * nose traversed from the lower to the upper surface */
    return -cf_curvature_menger(af->xl[1], af->yl[1], af->xu[0], af->yu[0],
                                af->xu[1], af->yu[1]);
}

void
cf_curvature_counts(const double *kappa, int from, int to, int *extrema,
                    int *sign_changes)
{
    int ext = 0, sc = 0, last_dir = 0, last_sign = 0;
    for (int i = from; i <= to; i++) {
        int s = kappa[i] > 0.0 ? 1 : (kappa[i] < 0.0 ? -1 : 0);
        if (s != 0) {
            if (last_sign != 0 && s != last_sign)
                sc++;
            last_sign = s;
        }
        if (i == from)
            continue;
        double d = kappa[i] - kappa[i - 1];
        int dir = d > 0.0 ? 1 : (d < 0.0 ? -1 : 0);
        if (dir != 0) {
            if (last_dir != 0 && dir != last_dir)
                ext++;
            last_dir = dir;
        }
    }
    if (extrema)
        *extrema = ext;
    if (sign_changes)
        *sign_changes = sc;
}

double
cf_curvature_total_variation(const double *kappa, int from, int to)
{
    double tv = 0.0;
    for (int i = from + 1; i <= to; i++)
        tv += fabs(kappa[i] - kappa[i - 1]);
    return tv;
}
