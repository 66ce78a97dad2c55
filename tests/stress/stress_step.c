/*
 * stress_step.c - the checker's view of one surface step and one LE
 * section step: it rebuilds the smoothing problem from the geometry the
 * step received, by method.md 2 and 3 and not from the core's
 * diagnostics (n1, n2, stations, k1, k2 and abar are recomputed and only
 * compared with what the step reported), then hands it to
 * stress_check_problem. Also checks the reported n0 history.
 */
#include "stress_check_int.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "stress_ref.h"

/* 0-based index of the point of xr nearest xs (first on a tie). */
static int
nearest(const double *xr, int n, double xs)
{
    int best = 0;
    for (int i = 1; i < n; i++)
        if (fabs(xr[i] - xs) < fabs(xr[best] - xs))
            best = i;
    return best;
}

/* Counts the points of a surface whose x or y differ bitwise. */
static int
differ(const double *a, const double *b, int n)
{
    int c = 0;
    for (int i = 0; i < n; i++)
        c += memcmp(&a[i], &b[i], sizeof(double)) != 0;
    return c;
}

/* abar by Eq. 4-5 from points 2 and 3 relative to the LE; 0.5 when
 * undefined. */
static double
own_abar(const double *x, const double *y)
{
    double x2 = x[1] - x[0], x3 = x[2] - x[0];
    double y2 = fabs(y[1] - y[0]), y3 = fabs(y[2] - y[0]);
    if (!(y2 > 0.0) || !(y3 > 0.0) || !(x2 > 0.0) || !(x3 > 0.0) || x2 == x3)
        return 0.5;
    double alpha = (log(y3) - log(y2)) / (log(x3) - log(x2));
    double ab = (1.0 + alpha) / 3.0;
    return isfinite(ab) && ab > 0.0 ? ab : 0.5;
}

/* The reported n0 history against the reported n0 (nested sets: every
 * n' < n0 inadmissible, every n' >= n0 admissible). An entry flagged
 * n0_bound holds a lower bound of the minimum E: it can show n'
 * inadmissible, never admissible. Returns true when the history shows
 * n0 - 1 inadmissible. */
static bool
check_history(const struct cf_step_info *info, double thr, int n, int k,
              struct stress_report *rep)
{
    bool shown = false, seen_n0 = info->n0 == 0;
    for (int h = 0; h < info->n0_tries && h < CF_N0_HISTORY; h++) {
        int m = info->n0_history[h];
        double e = info->n0_error[h];
        bool exact = !info->n0_bound[h]; /* else a lower bound of E */
        if (info->n0 > 0 && m < info->n0 && exact && e <= thr)
            stress_violate(rep, STRESS_P_N0, k,
                           "history: n0 = %d gave E = %.4g <= 0.05 eps but "
                           "n0 = %d was reported",
                           m, e, info->n0);
        if (info->n0 > 0 && m >= info->n0 && e > thr * (1.0 + 1e-6))
            stress_violate(rep, STRESS_P_N0, k,
                           "history: n0 = %d gave E %s %.4g > 0.05 eps = "
                           "%.4g although n0 = %d was admissible",
                           m, exact ? "=" : ">=", e, thr, info->n0);
        if (info->n0 == 0 && m <= n - 4 && exact && e <= thr)
            stress_violate(rep, STRESS_P_N0, k,
                           "history: n0 = %d gave E = %.4g <= 0.05 eps but "
                           "no n0 was reported",
                           m, e);
        shown = shown || (m == info->n0 - 1 && e > thr);
        seen_n0 = seen_n0 || m == info->n0;
    }
    if (!seen_n0)
        stress_violate(rep, STRESS_P_N0, k, "n0 = %d is not in the history",
                       info->n0);
    return shown;
}

/* Spline values at the exact-mode stations before and after. */
static void
check_exact(const struct stress_problem *pb, const double *xr,
            const struct cf_surface_settings *s, int n1, int n2, double abar,
            int k, struct stress_report *rep)
{
    struct stress_ref *ref = stress_ref_create(pb->t, pb->n);
    double *m = malloc(sizeof(double) * 2 * (size_t)pb->n);
    if (!ref || !m)
        goto done;
    stress_ref_second(ref, pb->y, m);
    stress_ref_second(ref, pb->v, m + pb->n);
    double ymax = 0.0;
    for (int i = 0; i < pb->n; i++)
        ymax = fmax(ymax, fabs(pb->y[i]));
    int ns = pb->info->n_stations;
    for (int q = 0; q < ns; q++) {
        double xs = q < s->n_stations ? s->stations[q] : pb->info->station[q];
        if (!(xs > xr[n1 - 1] && xs < xr[n2 - 1]))
            continue;
        double ts = pow(xs, abar);
        double fy = stress_ref_eval(ref, pb->y, m, ts);
        double fv = stress_ref_eval(ref, pb->v, m + pb->n, ts);
        if (fabs(fy - fv) > 1e3 * 2.220446049250313e-16 * ymax)
            stress_violate(rep, STRESS_P_SETUP, k,
                           "exact station x = %.6g not held: %.17g -> %.17g",
                           xs, fy, fv);
    }
done:
    free(m);
    stress_ref_destroy(ref);
}

/* n1, n2 and the fixed set of a surface step; compares with info. */
static void
surface_setup(const struct cf_surface_settings *s, const double *xr, int n,
              const struct cf_step_info *info, int k, int *n1, int *n2,
              unsigned char *fixed, struct stress_report *rep)
{
    *n1 = s->x_start <= 0.0 ? 1 : nearest(xr, n, s->x_start) + 1;
    *n2 = s->x_end >= 1.0 ? n : nearest(xr, n, s->x_end) + 1;
    if (*n1 != info->n1 || *n2 != info->n2 || info->n != n)
        stress_violate(rep, STRESS_P_SETUP, k,
                       "n %d, n1 %d, n2 %d reported; %d, %d, %d expected",
                       info->n, info->n1, info->n2, n, *n1, *n2);
    for (int i = 0; i < n; i++)
        fixed[i] = i + 1 <= *n1 || i + 1 >= *n2;
    int ns = s->n_stations + (s->thickness_max ? 1 : 0);
    if (info->n_stations != ns) {
        stress_violate(rep, STRESS_P_SETUP, k, "%d stations reported, %d set",
                       info->n_stations, ns);
        return;
    }
    for (int q = 0; q < ns; q++) {
        double xs = q < s->n_stations ? s->stations[q] : info->station[q];
        int idx = nearest(xr, n, xs);
        if (q < s->n_stations && info->station[q] != xs)
            stress_violate(rep, STRESS_P_SETUP, k,
                           "station %d at %.17g reported, %.17g set", q + 1,
                           info->station[q], xs);
        if (info->station_index[q] != idx + 1)
            stress_violate(rep, STRESS_P_SETUP, k,
                           "station x = %.6g: point %d reported, %d nearest",
                           xs, info->station_index[q], idx + 1);
        if (s->thickness_mode == CF_THICKNESS_NEAREST)
            fixed[idx] = 1;
    }
}

void
stress_check_surface(const struct recipe_step *step, int k,
                     const struct cf_airfoil *before,
                     const struct cf_airfoil *after,
                     const struct cf_step_info *info,
                     struct stress_step_stat *st, struct stress_report *rep)
{
    bool up = step->surface == RECIPE_UPPER;
    int n = up ? before->n_upper : before->n_lower;
    const double *x = up ? before->xu : before->xl;
    const double *y = up ? before->yu : before->yl;
    const double *v = up ? after->yu : after->yl;
    int moved = differ(up ? before->xl : before->xu, up ? after->xl : after->xu,
                       up ? before->n_lower : before->n_upper) +
                differ(up ? before->yl : before->yu, up ? after->yl : after->yu,
                       up ? before->n_lower : before->n_upper) +
                differ(x, up ? after->xu : after->xl, n);
    if (moved)
        stress_violate(rep, STRESS_P_UNTOUCHED, k,
                       "%d coordinate(s) moved that a %s step may not touch",
                       moved, up ? "upper" : "lower");
    if (step->method != RECIPE_CFACS || n < 5)
        return;
    const struct cf_surface_settings *s = &step->surf;
    double *xr = malloc(sizeof(double) * 2 * (size_t)n);
    unsigned char *fixed = malloc((size_t)n);
    if (!xr || !fixed) {
        stress_violate(rep, STRESS_P_ERROR, k, "checker out of memory");
        goto done;
    }
    double *t = xr + n, abar = info->alpha_bar;
    for (int i = 0; i < n; i++)
        xr[i] = x[i] - x[0];
    double want = s->alpha_bar > 0.0 ? s->alpha_bar : own_abar(x, y);
    if (!(fabs(abar - want) <= 1e-12 * want))
        stress_violate(rep, STRESS_P_SETUP, k, "abar %.17g reported, %.17g",
                       abar, want);
    for (int i = 0; i < n; i++)
        t[i] = i == 0 ? 0.0 : pow(xr[i], abar);
    int n1, n2;
    surface_setup(s, xr, n, info, k, &n1, &n2, fixed, rep);
    bool reduce = n2 == n && s->knot_reduction != CF_KNOTS_OFF;
    int want_n0 = s->knot_reduction == CF_KNOTS_FIXED ? s->n0 : info->n0;
    if ((!reduce && info->n0 != 0) || (reduce && info->n0 != want_n0))
        stress_violate(rep, STRESS_P_SETUP, k, "n0 = %d reported (%s)",
                       info->n0, reduce ? "fixed n0 set" : "no reduction");
    bool exact =
        s->thickness_mode == CF_THICKNESS_EXACT && info->n_stations > 0;
    /* a step that fell back to its input (CF_WARN_BEST_FEASIBLE, n0 0)
     * undid the knot reduction its history describes: no n0 to check */
    bool undone = info->n0 == 0 && (info->warnings & CF_WARN_BEST_FEASIBLE);
    bool autok = reduce && s->knot_reduction == CF_KNOTS_AUTO && !undone;
    struct stress_problem pb = {
        n, t, y, v, fixed, info->n0, s->epsilon, autok && !exact, info};
    if (!stress_check_problem(&pb, k, st, rep))
        goto done;
    if (exact)
        check_exact(&pb, xr, s, n1, n2, abar, k, rep);
    if (autok) {
        int seen = rep->n_violations + rep->more;
        bool shown = check_history(info, 0.05 * s->epsilon, n, k, rep);
        if (rep->n_violations + rep->more > seen)
            st->n0_check = STRESS_N0_VIOLATED;
        if (info->n0 > 1 && st->n0_check == STRESS_N0_INCONCLUSIVE && shown)
            st->n0_check = STRESS_N0_HISTORY;
        else if (info->n0 > 1 && st->n0_check == STRESS_N0_NA)
            st->n0_check = shown ? STRESS_N0_HISTORY : STRESS_N0_INCONCLUSIVE;
    }
done:
    free(xr);
    free(fixed);
}

/* k1 and k2 (1-based) of method.md 3 for one surface, s = sign * y. */
static void
section_ends(const double *x, const double *y, int n, double sign, double beta,
             double delta, int *k1, int *k2)
{
    int a = 1; /* largest k with the slope condition for all i < k */
    while (a < n && x[a] - x[a - 1] > 0.0 &&
           x[a] - x[a - 1] < beta * sign * (y[a] - y[a - 1]))
        a++;
    int b = a;
    while (b < n && sign * (y[b] - y[b - 1]) >= delta)
        b++;
    *k1 = a;
    *k2 = b;
}

void
stress_check_le(const struct recipe_step *step, int k,
                const struct cf_airfoil *before, const struct cf_airfoil *after,
                const struct cf_step_info *info, struct stress_step_stat *st,
                struct stress_report *rep)
{
    const struct cf_le_settings *s = &step->le;
    int nu = before->n_upper, nl = before->n_lower, k1u, k2u, k1l, k2l;
    int ymoved =
        differ(before->yu, after->yu, nu) + differ(before->yl, after->yl, nl);
    if (ymoved)
        stress_violate(rep, STRESS_P_UNTOUCHED, k, "LE step moved %d y",
                       ymoved);
    section_ends(before->xu, before->yu, nu, 1.0, s->beta, s->delta, &k1u,
                 &k2u);
    section_ends(before->xl, before->yl, nl, -1.0, s->beta, s->delta, &k1l,
                 &k2l);
    if (k1u != info->k1_upper || k2u != info->k2_upper ||
        k1l != info->k1_lower || k2l != info->k2_lower)
        stress_violate(rep, STRESS_P_SETUP, k,
                       "k1/k2 upper %d/%d lower %d/%d reported; %d/%d %d/%d",
                       info->k1_upper, info->k2_upper, info->k1_lower,
                       info->k2_lower, k1u, k2u, k1l, k2l);
    int outside = differ(before->xu + k2u, after->xu + k2u, nu - k2u) +
                  differ(before->xl + k2l, after->xl + k2l, nl - k2l);
    if (outside)
        stress_violate(rep, STRESS_P_UNTOUCHED, k,
                       "%d x outside the LE section moved", outside);
    int n = k2u + k2l - 1, n1 = k2l - k1l + 1, n2 = n - k2u + k1u;
    st->n = n;
    if (info->n != n || info->n1 != n1 || info->n2 != n2)
        stress_violate(rep, STRESS_P_SETUP, k,
                       "LE n %d, n1 %d, n2 %d reported; %d, %d, %d expected",
                       info->n, info->n1, info->n2, n, n1, n2);
    if (n < 5 || !(n1 < n2 - 1)) {
        if (info->outcome != CF_NO_FREE_POINT)
            stress_violate(rep, STRESS_P_EPSILON, k,
                           "no free point (n %d, n1 %d, n2 %d) but %s", n, n1,
                           n2, stress_outcome_name(info->outcome));
        if (differ(before->xu, after->xu, nu) ||
            differ(before->xl, after->xl, nl))
            stress_violate(rep, STRESS_P_UNTOUCHED, k,
                           "x moved in a section with no free point");
        return;
    }
    double *buf = malloc(sizeof(double) * 3 * (size_t)n);
    unsigned char *fixed = malloc((size_t)n);
    if (!buf || !fixed) {
        stress_violate(rep, STRESS_P_ERROR, k, "checker out of memory");
        goto done;
    }
    double *t = buf, *xb = buf + n, *xa = buf + 2 * n;
    int m = 0; /* lower k2L..2, the LE point, upper 2..k2U */
    for (int i = k2l - 1; i >= 1; i--, m++) {
        t[m] = before->yl[i] - before->yl[0];
        xb[m] = before->xl[i];
        xa[m] = after->xl[i];
    }
    t[m] = 0.0;
    xb[m] = before->xu[0];
    xa[m++] = after->xu[0];
    for (int i = 1; i < k2u; i++, m++) {
        t[m] = before->yu[i] - before->yu[0];
        xb[m] = before->xu[i];
        xa[m] = after->xu[i];
    }
    if (memcmp(&after->xu[0], &after->xl[0], sizeof(double)))
        stress_violate(rep, STRESS_P_LE_ORDER, k,
                       "the surfaces no longer share the LE point");
    for (int i = 0; i < n; i++)
        fixed[i] = i + 1 <= n1 || i + 1 >= n2;
    if (s->fix_le_point)
        fixed[k2l - 1] = 1;
    struct stress_problem pb = {n, t,          xb,    xa,  fixed,
                                0, s->epsilon, false, info};
    (void)stress_check_problem(&pb, k, st, rep);
done:
    free(buf);
    free(fixed);
}
