/*
 * smoothing_spline.c - the classical cubic smoothing spline as a baseline
 * (method.md 6; the paper's Eq. 1 with r = 2 and its Fig. 5).
 *
 * Problem: over natural cubic splines f with knots t_1 < ... < t_n
 * (t = (x - x_LE)^abar, as CFACS), minimise
 *     rho * sum_i d_i (y_i - f(t_i))^2 + int_{t_1}^{t_n} f''(t)^2 dt,
 * rho = theta / (1 - theta), d_i = 1 at free points (tau_i = 1) and
 * f(t_i) = y_i at held ones (the endpoints always; outside the segment;
 * optionally the stations): the limit d_i = 1/tau_i^2 -> infinity, which
 * the paper approximates with tau_1 = tau_n = 1e-15 in SMOOTH.
 *
 * Reinsch (1967), "Smoothing by spline functions", Numer. Math. 10,
 * 177-183; in the notation of Green and Silverman (1994), Sec. 2.1-2.3:
 * h_i = t_{i+1} - t_i, Q (n x (n-2)) the second-difference matrix with
 * Q(k-1,k) = 1/h_{k-1}, Q(k,k) = -1/h_{k-1} - 1/h_k, Q(k+1,k) = 1/h_k, and
 * R ((n-2) x (n-2)) tridiagonal with R(k,k) = (h_{k-1} + h_k)/3,
 * R(k,k+1) = h_k/6. The values g and second derivatives gamma (zero at
 * both ends: natural conditions) of a natural spline satisfy Q'g = R gamma
 * and int f''^2 = gamma' R gamma. Stationarity gives g = y - D Q u with
 *     (Q' D Q + rho R) u = Q' y,     gamma = rho u,
 * a pentadiagonal SPD system of order n - 2 (R is SPD): one band Cholesky
 * (LAPACK dpbtrf, kd = 2) per rho, O(n). Held points get g_i = y_i
 * exactly, so they are copied bit-identically.
 *
 * The residual r = y - g = D Q u is formed directly (no cancellation), and
 * F = |r|^2 is differentiated with the same factor:
 *     dF/drho = -2 r' D Q w,   (Q' D Q + rho R) w = R u.
 * E = 100 sqrt(F / n) falls as rho grows. Its limit rho -> 0 is the
 * natural spline g0 through the held points alone (the straight line in t
 * through the endpoints on a full chord), computed first from the
 * tridiagonal system of those points: epsilon at or above its E_max is
 * "epsilon too large" and returns g0 (theta = 0). The system is then
 * solved for the data r0 = y - g0 instead of y (the same minimiser: g0
 * minimises int f''^2 through the held points, so the cross term
 * vanishes). This matters when interior points are held (segment,
 * stations): Q'DQ is singular there (null space: u piecewise linear in t
 * with kinks only at held points), and with the data y the solution u =
 * gamma / rho would grow like 1/rho and r = D Q u lose every digit as
 * rho -> 0; with r0, which vanishes at the held points, Q'r0 is
 * orthogonal to that null space and u stays bounded (1e-10 relative
 * agreement with a dense solve down to rho = 1e-30 p0 in our tests; the
 * factorization may break down below about 1e-16 p0, where E is within
 * 1e-11 of E_max, which ends the search with CF_SEARCH_LIMIT).
 *
 * Reinsch solves F = S by Newton's method on rho; we run Newton on ln E
 * against ln rho (the curve is nearly straight there), safeguarded by the
 * bracket once E - epsilon has changed sign, until |E/epsilon - 1| <= 1e-6
 * (method.md 2.6). rho is searched in p0 [1e-24, 1e16], p0 =
 * trace(Q'DQ)/trace(R) the balance of the two terms; "epsilon too small"
 * above.
 */
#include "baseline_int.h"

#include "linalg.h"

#include <math.h>
#include <string.h>

#define KD 2   /* half-bandwidth of Q'DQ + rho R */
#define LDAB 3 /* KD + 1 */
#define EPS_REL_TOL 1e-6
#define LOG_SPAN_LO 55.26 /* ln 1e24 below p0 */
#define LOG_SPAN_HI 36.84 /* ln 1e16 above p0 */
#define MAX_LOG_STEP 4.6  /* at most a factor 100 per Newton step */

/* The banded pieces of Reinsch's system for one data set (arrays in the
 * workspace; k = 0..m-1 is the interior point k + 1, m = n - 2). */
struct reinsch {
    int n, m;                  /* points, unknowns */
    const double *t;           /* sites */
    const double *y;           /* data */
    const unsigned char *held; /* 1 where f(t_i) = y_i */
    double *ih;                /* n - 1 inverse knot spacings 1/h_i */
    double *nq;         /* 3m: bands of Q'DQ, column-major lower (LDAB) */
    double *rd, *ro;    /* m: diagonal and subdiagonal of R */
    double *ab;         /* 3m: Q'DQ + rho R, then its Cholesky factor */
    double *qty;        /* m: Q' r0, r0 = y - g0 the limit's residual */
    double *u, *w;      /* m: solutions */
    double *r;          /* n: residual y - g */
    double *z;          /* n: D Q w */
    double *lim_band;   /* 2n: tridiagonal band of the rho -> 0 limit */
    double *lim_gamma;  /* n: its second derivatives at the held points */
    double *r_lim;      /* n: residual y - g of the limit */
    int factorizations; /* band Cholesky factorizations done */
    int solves;         /* values of rho tried */
};

static enum cf_status
check_settings(const struct cf_smoothing_spline_settings *s,
               struct cf_error *err)
{
    struct cf__bl_common c = {s->surface,    s->x_start,  s->x_end,
                              s->n_stations, s->stations, s->thickness_max,
                              false,         s->alpha_bar};
    enum cf_status rc = cf__bl_check_common(&c, err);
    if (rc != CF_OK)
        return rc;
    if (!isfinite(s->epsilon) || !(s->epsilon > 0.0))
        return CF_ERROR(err, CF_EINVAL, "epsilon must be > 0 (got %g)",
                        s->epsilon);
    if (s->max_solves < 1)
        return CF_ERROR(err, CF_EINVAL, "max_solves must be >= 1 (got %d)",
                        s->max_solves);
    if (!isfinite(s->time_limit_ms) || s->time_limit_ms < 0.0)
        return CF_ERROR(err, CF_EINVAL, "time_limit_ms must be >= 0");
    return CF_OK;
}

/* Q' D Q and R, which do not depend on rho. */
static void
assemble(struct reinsch *rs)
{
    const double *ih = rs->ih, *t = rs->t;
    const unsigned char *held = rs->held;
    for (int i = 0; i + 1 < rs->n; i++)
        rs->ih[i] = 1.0 / (t[i + 1] - t[i]);
    for (int j = 0; j < rs->m; j++) {
        int k = j + 1; /* interior point */
        double dl = held[k - 1] ? 0.0 : 1.0, dc = held[k] ? 0.0 : 1.0;
        double dr = held[k + 1] ? 0.0 : 1.0;
        double qc = ih[k - 1] + ih[k];
        rs->nq[LDAB * j] =
            dl * ih[k - 1] * ih[k - 1] + dc * qc * qc + dr * ih[k] * ih[k];
        rs->nq[LDAB * j + 1] = 0.0;
        rs->nq[LDAB * j + 2] = 0.0;
        if (j + 1 < rs->m) /* Q(k,k) Q(k,k+1) and Q(k+1,k) Q(k+1,k+1) */
            rs->nq[LDAB * j + 1] =
                -dc * ih[k] * qc - dr * ih[k] * (ih[k] + ih[k + 1]);
        if (j + 2 < rs->m) /* Q(k+1,k) Q(k+1,k+2) */
            rs->nq[LDAB * j + 2] = dr * ih[k] * ih[k + 1];
        rs->rd[j] = (t[k + 1] - t[k - 1]) / 3.0;
        rs->ro[j] = j + 1 < rs->m ? (t[k + 1] - t[k]) / 6.0 : 0.0;
    }
}

/* The right-hand side Q' r0 from the residual r0 = y - g0 of the limit
 * (exactly zero at held points, so Q' r0 is orthogonal to the null space
 * of Q'DQ; see the file comment). */
static void
assemble_rhs(struct reinsch *rs)
{
    const double *ih = rs->ih, *r0 = rs->r_lim;
    for (int j = 0; j < rs->m; j++) {
        int k = j + 1;
        rs->qty[j] =
            ih[k] * (r0[k + 1] - r0[k]) - ih[k - 1] * (r0[k] - r0[k - 1]);
    }
}

/* out = D Q v (n values; v holds the m interior unknowns). */
static void
apply_dq(const struct reinsch *rs, const double *v, double *out)
{
    int n = rs->n;
    out[0] = out[n - 1] = 0.0;
    for (int i = 1; i + 1 < n; i++) {
        if (rs->held[i]) {
            out[i] = 0.0;
            continue;
        }
        double vl = i >= 2 ? v[i - 2] : 0.0, vc = v[i - 1];
        double vr = i + 1 <= rs->m ? v[i] : 0.0;
        out[i] = rs->ih[i - 1] * vl - (rs->ih[i - 1] + rs->ih[i]) * vc +
                 rs->ih[i] * vr;
    }
}

/* Solves at rho: the residual into rs->r, E and d ln E / d ln rho. */
static enum cf_status
solve_at(struct reinsch *rs, double rho, double *e, double *dlne,
         struct cf_error *err)
{
    int m = rs->m;
    for (int j = 0; j < m; j++) {
        rs->ab[LDAB * j] = rs->nq[LDAB * j] + rho * rs->rd[j];
        rs->ab[LDAB * j + 1] = rs->nq[LDAB * j + 1] + rho * rs->ro[j];
        rs->ab[LDAB * j + 2] = rs->nq[LDAB * j + 2];
    }
    enum cf_status rc = cf__linalg_band_cholesky(m, KD, rs->ab, LDAB, err);
    rs->factorizations++;
    rs->solves++;
    if (rc != CF_OK)
        return rc;
    memcpy(rs->u, rs->qty, sizeof(double) * (size_t)m);
    rc = cf__linalg_band_cholesky_solve(m, KD, rs->ab, LDAB, rs->u, err);
    if (rc != CF_OK)
        return rc;
    apply_dq(rs, rs->u, rs->r);
    for (int j = 0; j < m; j++) /* w = R u */
        rs->w[j] = rs->rd[j] * rs->u[j] +
                   (j > 0 ? rs->ro[j - 1] * rs->u[j - 1] : 0.0) +
                   (j + 1 < m ? rs->ro[j] * rs->u[j + 1] : 0.0);
    rc = cf__linalg_band_cholesky_solve(m, KD, rs->ab, LDAB, rs->w, err);
    if (rc != CF_OK)
        return rc;
    apply_dq(rs, rs->w, rs->z);
    double f = 0.0, rz = 0.0;
    for (int i = 0; i < rs->n; i++) {
        f += rs->r[i] * rs->r[i];
        rz += rs->r[i] * rs->z[i];
    }
    *e = 100.0 * sqrt(f / rs->n);
    *dlne = f > 0.0 ? -rho * rz / f : 0.0;
    if (!isfinite(*e) || !isfinite(*dlne))
        return CF_ERROR(err, CF_ENUMERIC,
                        "smoothing spline: E not finite at rho = %g", rho);
    return CF_OK;
}

/* The rho -> 0 limit: the natural spline through the held points
 * (t_a, y_a), with second derivatives from the tridiagonal system of
 * those points (the same Q'g = R gamma on the held subsequence), at the
 * free points; residual into rs->r_lim and its E. */
static enum cf_status
limit_solution(struct reinsch *rs, double *e, struct cf_error *err)
{
    const double *t = rs->t, *y = rs->y;
    int n = rs->n, mh = -2, prev = -1, pprev = -1;
    for (int i = 0; i < n; i++) { /* rows: the interior held points */
        if (!rs->held[i])
            continue;
        if (prev >= 0 && pprev >= 0) {
            int j = mh; /* row of held point prev */
            double h0 = t[prev] - t[pprev], h1 = t[i] - t[prev];
            rs->lim_band[2 * j] = (h0 + h1) / 3.0;
            rs->lim_band[2 * j + 1] = h1 / 6.0; /* coupling to the next */
            rs->lim_gamma[j] =
                (y[i] - y[prev]) / h1 - (y[prev] - y[pprev]) / h0;
        }
        pprev = prev;
        prev = i;
        mh++;
    }
    if (mh > 0) {
        rs->lim_band[2 * (mh - 1) + 1] = 0.0;
        enum cf_status rc =
            cf__linalg_band_cholesky(mh, 1, rs->lim_band, 2, err);
        rs->factorizations++;
        if (rc != CF_OK)
            return rc;
        rc = cf__linalg_band_cholesky_solve(mh, 1, rs->lim_band, 2,
                                            rs->lim_gamma, err);
        if (rc != CF_OK)
            return rc;
    }
    /* evaluate between consecutive held points a < b; gamma index of a
     * held point: its rank among the held points minus 1 (ends: 0) */
    int a = 0, rank = 0;
    double f = 0.0;
    rs->r_lim[0] = 0.0;
    for (int b = 1; b < n; b++) {
        if (!rs->held[b])
            continue;
        double ga = rank >= 1 ? rs->lim_gamma[rank - 1] : 0.0;
        double gb = rank + 1 <= mh ? rs->lim_gamma[rank] : 0.0;
        double hh = t[b] - t[a];
        for (int i = a + 1; i < b; i++) {
            double A = (t[b] - t[i]) / hh, B = (t[i] - t[a]) / hh;
            double g =
                A * y[a] + B * y[b] +
                ((A * A * A - A) * ga + (B * B * B - B) * gb) * hh * hh / 6.0;
            rs->r_lim[i] = y[i] - g;
            f += rs->r_lim[i] * rs->r_lim[i];
        }
        rs->r_lim[b] = 0.0;
        a = b;
        rank++;
    }
    *e = 100.0 * sqrt(f / n);
    if (!isfinite(*e))
        return CF_ERROR(err, CF_ENUMERIC, "smoothing spline: limit not finite");
    return CF_OK;
}

/* The search of the file comment; info gets rho, theta, outcome;
 * *res points to the residual of the result. */
static enum cf_status
search(struct reinsch *rs, const struct cf_smoothing_spline_settings *s,
       double deadline_ms, struct cf_step_info *info, const double **res,
       struct cf_error *err)
{
    double e_max = 0.0, target = s->epsilon;
    enum cf_status rc = limit_solution(rs, &e_max, err);
    if (rc != CF_OK)
        return rc;
    if (e_max <= target || fabs(e_max / target - 1.0) <= EPS_REL_TOL) {
        info->outcome = e_max <= target * (1.0 - EPS_REL_TOL)
                            ? CF_EPSILON_TOO_LARGE
                            : CF_REACHED;
        info->rho = info->theta = 0.0;
        info->one_minus_theta = 1.0;
        info->epsilon_achieved = e_max;
        *res = rs->r_lim;
        return CF_OK;
    }
    *res = rs->r;
    assemble_rhs(rs);
    double trn = 0.0, trr = 0.0;
    bool held_inside = false;
    for (int j = 0; j < rs->m; j++) {
        trn += rs->nq[LDAB * j];
        trr += rs->rd[j];
        held_inside = held_inside || rs->held[j + 1];
    }
    double s0 = log(trn / trr); /* trn > 0: a point is free */
    double s_min = s0 - LOG_SPAN_LO;
    double s_max = s0 + LOG_SPAN_HI;
    double x = s0, xa = 0.0, xb = 0.0, e = 0.0, d = 0.0;
    bool have_a = false, have_b = false; /* E above / below epsilon */
    info->outcome = CF_SEARCH_LIMIT;
    for (int it = 0; it < s->max_solves; it++) {
        rc = solve_at(rs, exp(x), &e, &d, err);
        if (rc == CF_ENUMERIC && held_inside && it > 0 && x < s0) {
            cf_error_init(err); /* past where the factor holds: keep the
                                 * last solve, CF_SEARCH_LIMIT */
            break;
        }
        if (rc != CF_OK)
            return rc;
        info->rho = exp(x);
        double f = log(e / target);
        if (fabs(e / target - 1.0) <= EPS_REL_TOL) {
            info->outcome = CF_REACHED;
            break;
        }
        if (f > 0.0) {
            xa = x;
            have_a = true;
        } else {
            xb = x;
            have_b = true;
        }
        if (f > 0.0 && x >= s_max) {
            info->outcome = CF_EPSILON_TOO_SMALL;
            break;
        }
        if (f < 0.0 && x <= s_min)
            break; /* between E(s_min) and E_max: CF_SEARCH_LIMIT */
        if (deadline_ms > 0.0 && cf__bl_now_ms() > deadline_ms)
            break;
        double step = d < 0.0 ? -f / d : (f > 0.0 ? 2.3 : -2.3);
        if (step > MAX_LOG_STEP)
            step = MAX_LOG_STEP;
        if (step < -MAX_LOG_STEP)
            step = -MAX_LOG_STEP;
        double next = x + step;
        if (have_a && have_b && !(next > xa && next < xb))
            next = 0.5 * (xa + xb);
        next = fmin(fmax(next, s_min), s_max);
        if (have_a && have_b && !(xb - xa > 1e-15 * fmax(1.0, fabs(x))))
            break; /* the bracket cannot shrink further */
        x = next;
    }
    info->epsilon_achieved = e;
    info->theta = info->rho / (1.0 + info->rho);
    info->one_minus_theta = 1.0 / (1.0 + info->rho);
    return CF_OK;
}

enum cf_status
cf_smoother_smoothing_spline(cf_smoother *sm, const struct cf_airfoil *af,
                             const struct cf_smoothing_spline_settings *s,
                             double *y_out, struct cf_step_info *info,
                             struct cf_error *err)
{
    if (!info)
        return CF_ERROR(err, CF_EINVAL, "NULL argument");
    memset(info, 0, sizeof *info);
    if (!sm || !af || !s || !y_out)
        return CF_ERROR(err, CF_EINVAL, "NULL argument");
    enum cf_status rc = check_settings(s, err);
    if (rc != CF_OK)
        return rc;
    info->epsilon_target = s->epsilon;
    struct cf__bl_common c = {s->surface,       s->x_start,  s->x_end,
                              s->n_stations,    s->stations, s->thickness_max,
                              s->hold_stations, s->alpha_bar};
    struct cf__bl_step st;
    rc = cf__bl_begin(sm, af, &c, &st, info, err);
    if (rc != CF_OK)
        return rc;
    double deadline =
        s->time_limit_ms > 0.0 ? st.t0_ms + s->time_limit_ms : 0.0;
    int n = st.me.n;
    if (s->hold_stations)
        for (int k = 0; k < info->n_stations; k++)
            sm->fixed[info->station_index[k] - 1] = 1;
    struct reinsch rs = {
        .n = n,
        .m = n - 2,
        .t = sm->t,
        .y = st.me.y,
        .held = sm->fixed,
        .ih = sm->v_hi,
        .nq = sm->p2,
        .rd = sm->qf,
        .ro = sm->qfu,
        .ab = sm->p1,
        .qty = sm->e,
        .u = sm->p1u,
        .w = sm->p1u + n,
        .r = sm->v_lo,
        .z = sm->v,
        .lim_band = sm->p2 + 3 * n,
        .lim_gamma = sm->q,
        .r_lim = sm->p1 + 3 * n,
    };
    assemble(&rs);
    const double *res = rs.r;
    rc = search(&rs, s, deadline, info, &res, err);
    if (rc != CF_OK)
        return rc;
    for (int i = 0; i < n; i++)
        y_out[i] = sm->fixed[i] ? st.me.y[i] : st.me.y[i] - res[i];
    info->reached = info->outcome == CF_REACHED;
    info->qp_solves = rs.solves;
    info->factorizations = rs.factorizations;
    return cf__bl_finish(sm, &st, y_out, info, err);
}
