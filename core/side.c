/*
 * side.c - parameterization and thickness of one surface, shared by the
 * CFACS surface step and the baselines (see side_int.h).
 */
#include "side_int.h"

#include "bspline_int.h"

#include <math.h>

enum cf_status
cf__side_check_settings(enum cf_surface surface, double x_start, double x_end,
                        int n_stations, const double *stations,
                        double alpha_bar, struct cf_error *err)
{
    if (surface != CF_UPPER && surface != CF_LOWER)
        return CF_ERROR(err, CF_EINVAL, "surface must be upper or lower");
    if (!isfinite(x_start) || !isfinite(x_end) || !(x_start < x_end))
        return CF_ERROR(err, CF_EINVAL,
                        "segment [%g, %g] must have finite ends, start < end",
                        x_start, x_end);
    if (n_stations < 0 || n_stations > CF_MAX_STATIONS)
        return CF_ERROR(err, CF_ELIMIT, "%d thickness stations (at most %d)",
                        n_stations, CF_MAX_STATIONS);
    for (int k = 0; k < n_stations; k++)
        if (!isfinite(stations[k]) || !(stations[k] > 0.0) ||
            !(stations[k] < 1.0))
            return CF_ERROR(err, CF_EINVAL,
                            "thickness station %d (%g) must lie in (0, 1)",
                            k + 1, stations[k]);
    if (!isfinite(alpha_bar) || alpha_bar < 0.0)
        return CF_ERROR(err, CF_EINVAL, "alpha_bar must be > 0 (or 0: auto)");
    return CF_OK;
}

double
cf__side_t(const struct cf__side *sd, double x)
{
    double r = x - sd->x[0];
    return r > 0.0 ? pow(r, sd->abar) : 0.0;
}

int
cf__side_nearest_index(const double *xr, int n, double xs)
{
    int best = 0;
    double bd = fabs(xr[0] - xs);
    for (int i = 1; i < n; i++) {
        double d = fabs(xr[i] - xs);
        if (d < bd) {
            bd = d;
            best = i;
        }
    }
    return best;
}

/* Thickness at x: treated surface spline with coefficients a, minus or
 * plus the other surface's spline. */
double
cf__side_thickness_at(const cf_smoother *sm, const struct cf__side *me,
                      const double *a, const struct cf__side *o,
                      enum cf_surface surf, double x)
{
    double fm, fo;
    cf__spline_eval(&sm->sp, a, cf__side_t(me, x), &fm, NULL, NULL);
    cf__spline_eval(&sm->aux, sm->aux_a, cf__side_t(o, x), &fo, NULL, NULL);
    return surf == CF_UPPER ? fm - fo : fo - fm;
}

/* Station of maximum thickness of the incoming geometry: best data x of
 * either surface, refined by golden-section search on its neighbours. */
double
cf__side_max_thickness_station(const cf_smoother *sm, const struct cf__side *me,
                               const struct cf__side *o, enum cf_surface surf)
{
    double x_end = fmin(me->x[me->n - 1], o->x[o->n - 1]);
    double best_x = 0.5, best_t = -HUGE_VAL, lo = 0.0, hi = x_end;
    const struct cf__side *sides[2] = {me, o};
    for (int k = 0; k < 2; k++) {
        const struct cf__side *sd = sides[k];
        for (int i = 1; i + 1 < sd->n; i++) {
            if (sd->x[i] >= x_end)
                break;
            double th =
                cf__side_thickness_at(sm, me, sm->ay, o, surf, sd->x[i]);
            if (th > best_t) {
                best_t = th;
                best_x = sd->x[i];
                lo = sd->x[i - 1];
                hi = fmin(sd->x[i + 1], x_end);
            }
        }
    }
    const double g = 0.6180339887498949;
    double a = lo, b = hi;
    double c = b - g * (b - a), d = a + g * (b - a);
    double fc = cf__side_thickness_at(sm, me, sm->ay, o, surf, c);
    double fd = cf__side_thickness_at(sm, me, sm->ay, o, surf, d);
    for (int it = 0; it < 80 && b - a > 1e-15; it++) {
        if (fc > fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = cf__side_thickness_at(sm, me, sm->ay, o, surf, c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = cf__side_thickness_at(sm, me, sm->ay, o, surf, d);
        }
    }
    double xm = 0.5 * (a + b);
    if (cf__side_thickness_at(sm, me, sm->ay, o, surf, xm) >= best_t)
        best_x = xm;
    return best_x - me->x[0];
}
