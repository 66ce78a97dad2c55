/*
 * cdisc.c - Campbell's CDISC local smoothing as a baseline (method.md 6;
 * the paper's Introduction and Fig. 11).
 *
 * One sweep: for every free point i (n1 < i < n2), y_i* is the value at
 * s_i of the Akima interpolant through the four points nearest to i by
 * index (i-2, i-1, i+1, i+2, the window shifted inward at the ends of the
 * surface), and y_i <- lambda y_i + (1 - lambda) y_i*, every value taken
 * from the previous sweep (Jacobi). s is x or t = (x - x_LE)^abar.
 *
 * Akima (1970), "A new method of interpolation and smooth curve fitting
 * based on local procedures", J. ACM 17, 589-602. With segment slopes
 * m_j = (y_{j+1} - y_j)/(s_{j+1} - s_j), the slope at a point whose four
 * surrounding segments have slopes m1, m2 | m3, m4 is
 *     (|m4 - m3| m2 + |m2 - m1| m3) / (|m4 - m3| + |m2 - m1|),
 * or (m2 + m3)/2 when both weights vanish (Eq. 1 and its remark); at the
 * ends of the data two segments are added on each side with equal second
 * differences of slope, m_{k+1} - m_k = m_k - m_{k-1} (his estimate of the
 * two extra points from a quadratic). Between two points the interpolant
 * is the cubic with those end values and slopes (his Eq. 4-6).
 *
 * Thickness rescaling is described in baseline.h (cf_smoother_cdisc).
 */
#include "baseline_int.h"

#include <math.h>
#include <string.h>
#include <time.h>

static enum cf_status
check_settings(const struct cf_cdisc_settings *s, struct cf_error *err)
{
    struct cf__bl_common c = {s->surface,    s->x_start,  s->x_end,
                              s->n_stations, s->stations, s->thickness_max,
                              false,         s->alpha_bar};
    enum cf_status rc = cf__bl_check_common(&c, err);
    if (rc != CF_OK)
        return rc;
    if (!isfinite(s->lambda) || !(s->lambda > 0.0) || !(s->lambda <= 1.0))
        return CF_ERROR(err, CF_EINVAL,
                        "lambda must lie in (0, 1] (got %g); 1 changes "
                        "nothing",
                        s->lambda);
    if (s->sweeps < 1)
        return CF_ERROR(err, CF_EINVAL, "sweeps must be >= 1 (got %d)",
                        s->sweeps);
    if (s->sweeps > CF_CDISC_MAX_SWEEPS)
        return CF_ERROR(err, CF_ELIMIT, "%d sweeps (at most %d)", s->sweeps,
                        CF_CDISC_MAX_SWEEPS);
    if (!isfinite(s->epsilon) || s->epsilon < 0.0)
        return CF_ERROR(err, CF_EINVAL,
                        "epsilon must be > 0 (or 0: no target; got %g)",
                        s->epsilon);
    if (!isfinite(s->time_limit_ms) || s->time_limit_ms < 0.0)
        return CF_ERROR(err, CF_EINVAL, "time_limit_ms must be >= 0");
    if (s->param != CF_CDISC_PARAM_X && s->param != CF_CDISC_PARAM_T)
        return CF_ERROR(err, CF_EINVAL, "unknown CDISC parameterization");
    if (s->rescale_thickness && s->n_stations == 0 && !s->thickness_max)
        return CF_ERROR(err, CF_EINVAL,
                        "thickness rescaling needs at least one station");
    return CF_OK;
}

static double
mono_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/* Akima's slope at a point from the slopes of its four segments. */
static double
akima_slope(double m1, double m2, double m3, double m4)
{
    double wl = fabs(m4 - m3), wr = fabs(m2 - m1);
    if (!(wl + wr > 0.0))
        return 0.5 * (m2 + m3);
    return (wl * m2 + wr * m3) / (wl + wr);
}

/* The Akima interpolant through the four points (s[k], v[k]) at sx,
 * s[0] <= sx <= s[3]. */
static double
akima4(const double s[4], const double v[4], double sx)
{
    double m[7]; /* m[2..4]: the three segments; two added per side */
    for (int j = 0; j < 3; j++)
        m[j + 2] = (v[j + 1] - v[j]) / (s[j + 1] - s[j]);
    m[1] = 2.0 * m[2] - m[3];
    m[0] = 2.0 * m[1] - m[2];
    m[5] = 2.0 * m[4] - m[3];
    m[6] = 2.0 * m[5] - m[4];
    int k = sx > s[2] ? 2 : (sx > s[1] ? 1 : 0); /* interval [s_k, s_k+1] */
    double sl = akima_slope(m[k], m[k + 1], m[k + 2], m[k + 3]);
    double sr = akima_slope(m[k + 1], m[k + 2], m[k + 3], m[k + 4]);
    double h = s[k + 1] - s[k], mk = m[k + 2], d = sx - s[k];
    double p2 = (3.0 * mk - 2.0 * sl - sr) / h;
    double p3 = (sl + sr - 2.0 * mk) / (h * h);
    return v[k] + d * (sl + d * (p2 + d * p3));
}

/* One Jacobi sweep from old into cur over the free points [i0, i1]. */
static void
sweep(const double *s, const double *old, double *cur, int n, int i0, int i1,
      double lambda)
{
    for (int i = i0; i <= i1; i++) {
        int lo = i - 2 < 0 ? 0 : (i - 2 > n - 5 ? n - 5 : i - 2);
        double ps[4], pv[4];
        int k = 0;
        for (int j = lo; j < lo + 5; j++) {
            if (j == i)
                continue;
            ps[k] = s[j];
            pv[k] = old[j];
            k++;
        }
        double ystar = akima4(ps, pv, s[i]);
        cur[i] = lambda * old[i] + (1.0 - lambda) * ystar;
    }
}

/* The rescaling of baseline.h on v (in place); y the input. */
static enum cf_status
rescale(const struct cf__bl_step *st, const struct cf_step_info *info,
        double *v, struct cf_cdisc_info *ci, struct cf_error *err)
{
    const double *x = st->me.x, *y = st->me.y;
    int n = st->me.n, m = 0;
    int idx[CF_MAX_STATIONS + 1];
    double sc[CF_MAX_STATIONS + 1];
    for (int k = 0; k < info->n_stations; k++) {
        int i = info->station_index[k] - 1;
        if (i == 0 || i == n - 1)
            continue; /* an endpoint never moves: nothing to give back */
        int pos = m;
        while (pos > 0 && idx[pos - 1] >= i)
            pos--;
        if (pos < m && idx[pos] == i)
            continue; /* two stations on one point */
        double num = y[i] - y[0], den = v[i] - y[0];
        double f = 1.0;
        if (v[i] != y[i]) {
            if (!(fabs(den) > 0.0))
                return CF_ERROR(err, CF_EINVAL,
                                "thickness rescaling: station %d (point %d) "
                                "lies on the LE line after smoothing",
                                k + 1, i + 1);
            f = num / den;
        }
        memmove(idx + pos + 1, idx + pos, sizeof(int) * (size_t)(m - pos));
        memmove(sc + pos + 1, sc + pos, sizeof(double) * (size_t)(m - pos));
        idx[pos] = i;
        sc[pos] = f;
        m++;
    }
    int seg = 0; /* scale knots idx[seg-1] < i <= idx[seg] */
    for (int i = 1; i < n - 1 && m > 0; i++) {
        while (seg < m && idx[seg] < i)
            seg++;
        double f;
        if (seg < m && idx[seg] == i) {
            v[i] = y[i]; /* the held thickness, exactly */
            continue;
        }
        if (seg == 0) {
            f = sc[0];
        } else {
            int a = idx[seg - 1];
            int b = seg < m ? idx[seg] : n - 1;
            double fb = seg < m ? sc[seg] : 1.0;
            double w = (x[i] - x[a]) / (x[b] - x[a]);
            f = sc[seg - 1] + w * (fb - sc[seg - 1]);
        }
        v[i] = y[0] + f * (v[i] - y[0]);
    }
    if (ci) {
        ci->n_scaled = m;
        for (int k = 0; k < m; k++) {
            ci->scale_index[k] = idx[k] + 1;
            ci->scale[k] = sc[k];
        }
    }
    return CF_OK;
}

enum cf_status
cf_smoother_cdisc(cf_smoother *sm, const struct cf_airfoil *af,
                  const struct cf_cdisc_settings *s, double *y_out,
                  struct cf_step_info *info, struct cf_cdisc_info *cinfo,
                  struct cf_error *err)
{
    if (!info)
        return CF_ERROR(err, CF_EINVAL, "NULL argument");
    memset(info, 0, sizeof *info);
    if (cinfo)
        memset(cinfo, 0, sizeof *cinfo);
    if (!sm || !af || !s || !y_out)
        return CF_ERROR(err, CF_EINVAL, "NULL argument");
    enum cf_status rc = check_settings(s, err);
    if (rc != CF_OK)
        return rc;
    info->epsilon_target = s->epsilon;
    struct cf__bl_common c = {
        s->surface,           s->x_start,  s->x_end,
        s->n_stations,        s->stations, s->thickness_max,
        s->rescale_thickness, s->alpha_bar};
    struct cf__bl_step st;
    rc = cf__bl_begin(sm, af, &c, &st, info, err);
    if (rc != CF_OK)
        return rc;
    int n = st.me.n;
    const double *y = st.me.y;
    const double *sx = s->param == CF_CDISC_PARAM_T ? sm->t : st.me.x;
    if (s->param == CF_CDISC_PARAM_X)
        info->alpha_bar = 1.0;
    double *cur = y_out, *old = sm->v_lo;
    memcpy(cur, y, sizeof(double) * (size_t)n);
    int i0 = info->n1, i1 = info->n2 - 2; /* free points, 0-based */
    int done = 0;
    double e = 0.0;
    info->outcome = CF_REACHED;
    double deadline =
        s->time_limit_ms > 0.0 ? mono_ms() + s->time_limit_ms : 0.0;
    bool timed_out = false;
    for (done = 0; done < s->sweeps;) {
        memcpy(old, cur, sizeof(double) * (size_t)n);
        sweep(sx, old, cur, n, i0, i1, s->lambda);
        done++;
        if (s->epsilon > 0.0) {
            e = cf__bl_epsilon(cur, y, n);
            if (e >= s->epsilon)
                break;
        }
        if (deadline > 0.0 && done < s->sweeps && mono_ms() >= deadline) {
            timed_out = true;
            break;
        }
    }
    if (s->epsilon > 0.0 && !(e >= s->epsilon))
        info->outcome = timed_out ? CF_SEARCH_LIMIT : CF_EPSILON_TOO_LARGE;
    else if (timed_out)
        info->outcome = CF_SEARCH_LIMIT;
    if (cinfo) {
        cinfo->sweeps = done;
        cinfo->epsilon_smoothed = cf__bl_epsilon(cur, y, n);
    }
    if (s->rescale_thickness) {
        rc = rescale(&st, info, cur, cinfo, err);
        if (rc != CF_OK)
            return rc;
    }
    info->reached = info->outcome == CF_REACHED;
    return cf__bl_finish(sm, &st, cur, info, err);
}
