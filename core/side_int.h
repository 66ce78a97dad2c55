/*
 * side_int.h - one airfoil surface as the surface steps see it (CFACS and
 * the baselines): its points, its parameterization t = (x - x_LE)^abar,
 * and the thickness measured between the treated surface's spline and
 * the other's. Internal to core/; shared so that every method reports
 * thickness and stations by exactly the same rule.
 */
#ifndef CF_SIDE_INT_H
#define CF_SIDE_INT_H

#include "smoother_int.h"

/* Surface geometry of one side and its parameterization. */
struct cf__side {
    const double *x, *y; /* borrowed coordinates, LE to TE */
    int n;               /* points */
    double abar;         /* t = (x - x_LE)^abar */
};

/* Checks the settings every surface method shares: the surface, the
 * segment (finite, start < end), the thickness stations (at most
 * CF_MAX_STATIONS, each in (0, 1)) and alpha_bar (>= 0, 0 = from data).
 * CF_EINVAL / CF_ELIMIT naming the field. */
enum cf_status cf__side_check_settings(enum cf_surface surface, double x_start,
                                       double x_end, int n_stations,
                                       const double *stations, double alpha_bar,
                                       struct cf_error *err) CF_WARN_UNUSED;

/* t of x on side sd (0 at and before the LE). */
double cf__side_t(const struct cf__side *sd, double x);

/* Index (0-based) of the point of xr[0..n) nearest xs; the first one on a
 * tie. */
int cf__side_nearest_index(const double *xr, int n, double xs);

/* Thickness at x: the treated surface me's spline (sm->sp, coefficients
 * a) minus or plus the other surface's (sm->aux, sm->aux_a). */
double cf__side_thickness_at(const cf_smoother *sm, const struct cf__side *me,
                             const double *a, const struct cf__side *o,
                             enum cf_surface surf, double x);

/* Station (x - x_LE) of maximum thickness of the incoming geometry (me's
 * coefficients sm->ay): the best data x of either surface, refined by
 * golden-section search between its neighbours. */
double cf__side_max_thickness_station(const cf_smoother *sm,
                                      const struct cf__side *me,
                                      const struct cf__side *o,
                                      enum cf_surface surf);

#endif /* CF_SIDE_INT_H */
