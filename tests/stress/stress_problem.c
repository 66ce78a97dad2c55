/*
 * stress_problem.c - the checks every smoothing problem shares (surface
 * and LE steps alike), on the dense reference of stress_ref.h.
 *
 * Tolerances, and why. (12) and (13) compare jumps of the spline through
 * y and through v. A is J with each row scaled by its largest |entry|,
 * and |(A v)_r| <= |(A y)_r| does not depend on that scale, so the weights
 * matter only for the size of the tolerance. Evaluating (A v)_r in double
 * costs about eps * ||A_r||_1 * max|v| (the row has entries up to 1 and
 * decays geometrically; the result is a difference of such terms), and the
 * core's banded evaluation has an error of the same kind, so a row is
 * broken when the excess exceeds
 *   tol_r = 1e-9 max_s |(A y)_s| + 1e3 eps ||A_r||_1 max(|y|, |v|),
 * a relative 1e-9 of the largest jump (what a QP solver's feasibility
 * tolerance can honestly promise) plus a rounding floor with a factor 1e3
 * of slack over the few dozen operations involved. The core also puts back
 * every change at rounding level (|v_i - y_i| <= 8 eps max|y|), which
 * moves E by at most 100 * 8 eps max|y|: that is the absolute slack of the
 * epsilon checks, beside a relative 1e-9 for the order of summation.
 */
#include "stress_check_int.h"

#include "stress_ref.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Largest work the dense n0 bound may take (k^2 |F| multiply-adds). */
#define N0_DENSE_WORK 3e8

/* Scratch of one problem check. */
struct work {
    double *rowmax, *rowl1; /* dense row maxima and 1-norms, n - 4 */
    double *jy, *jv, *jw;   /* jumps of y, v and a candidate w */
    double *rows;           /* dense rows from n0 - 1 (n0 check only) */
    double ymax;            /* max |y|, |v| */
    double amax;            /* max |(A y)_r| */
};

static void
work_free(struct work *w)
{
    free(w->rowmax);
    free(w->rowl1);
    free(w->jy);
    free(w->jv);
    free(w->jw);
    free(w->rows);
}

static double
row_tol(const struct work *w, int r)
{
    return 1e-9 * w->amax +
           1e3 * DBL_EPSILON * w->rowl1[r] / w->rowmax[r] * w->ymax;
}

/* Untouched points and finite values. */
static void
check_untouched(const struct stress_problem *pb, int k,
                struct stress_report *rep)
{
    int moved = 0, first = -1, bad = -1;
    for (int i = 0; i < pb->n; i++) {
        if (!isfinite(pb->v[i]) && bad < 0)
            bad = i;
        if (pb->fixed[i] && memcmp(&pb->y[i], &pb->v[i], sizeof(double))) {
            if (first < 0)
                first = i;
            moved++;
        }
    }
    if (bad >= 0)
        stress_violate(rep, STRESS_P_ERROR, k, "value %d is %g", bad + 1,
                       pb->v[bad]);
    if (moved)
        stress_violate(rep, STRESS_P_UNTOUCHED, k,
                       "%d fixed point(s) moved, first %d: %.17g -> %.17g",
                       moved, first + 1, pb->y[first], pb->v[first]);
}

/* (12) on rows below n0, (13) from n0 on. */
static void
check_jumps(const struct stress_problem *pb, int k, const struct work *w,
            struct stress_step_stat *st, struct stress_report *rep)
{
    int nr = pb->n - 4, bad[2] = {0, 0}, worst_r[2] = {-1, -1};
    double worst[2] = {0.0, 0.0};
    st->jump_worst = 0.0;
    for (int r = 0; r < nr; r++) {
        double ay = fabs(w->jy[r]) / w->rowmax[r];
        double av = fabs(w->jv[r]) / w->rowmax[r];
        int kind = pb->n0 > 0 && r + 1 >= pb->n0;
        double excess = kind ? av : av - ay, ratio = excess / row_tol(w, r);
        st->jump_worst = ratio > st->jump_worst ? ratio : st->jump_worst;
        if (ratio > 1.0) {
            bad[kind]++;
            if (ratio > worst[kind]) {
                worst[kind] = ratio;
                worst_r[kind] = r;
            }
        }
    }
    for (int kind = 0; kind < 2; kind++) {
        if (!bad[kind])
            continue;
        int r = worst_r[kind];
        stress_violate(
            rep, kind ? STRESS_P_KNOTS : STRESS_P_JUMP, k,
            "%s on %d of %d rows; worst row %d: |Av| %.3e vs |Ay| %.3e "
            "(%.3g x tol %.2e; max|Ay| %.2e)",
            kind ? "(13)" : "(12)", bad[kind], nr, r + 1,
            fabs(w->jv[r]) / w->rowmax[r], fabs(w->jy[r]) / w->rowmax[r],
            worst[kind], row_tol(w, r), w->amax);
    }
}

/* Achieved epsilon and the outcome it implies. */
static void
check_epsilon(const struct stress_problem *pb, int k, const struct work *w,
              struct stress_report *rep)
{
    const struct cf_step_info *info = pb->info;
    double ss = 0.0, eps = pb->epsilon;
    bool same = true;
    for (int i = 0; i < pb->n; i++) {
        double d = pb->y[i] - pb->v[i];
        ss += d * d;
        same = same && d == 0.0;
    }
    double e = 100.0 * sqrt(ss) / sqrt((double)pb->n);
    double rep_e = info->epsilon_achieved;
    double slack = 100.0 * 8.0 * DBL_EPSILON * w->ymax;
    if (!(fabs(e - rep_e) <= 1e-9 * fmax(e, fabs(rep_e)) + slack))
        stress_violate(rep, STRESS_P_EPSILON, k,
                       "epsilon_achieved %.17g, recomputed %.17g", rep_e, e);
    if (info->reached != (info->outcome == CF_REACHED))
        stress_violate(rep, STRESS_P_EPSILON, k, "reached %d with outcome %s",
                       (int)info->reached, stress_outcome_name(info->outcome));
    double rel = (e - eps) / eps, lim = 1e-6 + 1e-9 + slack / eps;
    bool ok = true;
    switch (info->outcome) {
    case CF_REACHED:
        ok = fabs(rel) <= lim;
        break;
    case CF_EPSILON_TOO_LARGE:
        ok = rel <= lim;
        break;
    case CF_EPSILON_TOO_SMALL:
        ok = rel >= -lim;
        break;
    case CF_NO_FREE_POINT:
        ok = same;
        break;
    case CF_SEARCH_LIMIT:
    case CF_ACCURACY_LIMIT:
        break; /* an iterate that stopped early: E only has to be true */
    }
    if (!ok)
        stress_violate(rep, STRESS_P_EPSILON, k,
                       "outcome %s with E = %.10g for epsilon %.10g "
                       "(E/eps - 1 = %.3e)",
                       stress_outcome_name(info->outcome), e, eps, rel);
}

/*
 * n0 minimality by a dense bound. With n0 - 1 in place of n0 the rows
 * R = n0 - 1 .. n - 4 must vanish; dropping (12) gives the least-norm
 * problem min ||d|| s.t. C d = -J_R y, C = J_R on the free points, whose
 * solution d = -C' (C C')^-1 J_R y bounds the true minimum from below.
 * If 100 ||d||/sqrt(n) > 0.05 epsilon, n0 - 1 is not admissible (proved).
 * If it is below and y + d also meets (12) on the rows below n0 - 1 to
 * within the rounding floor, n0 is suspect, but that is no proof: (12)
 * is tight at y on every row and the feasible set has an empty interior
 * (method.md 2.5), so a point within rounding of it may be far from it.
 */
static enum stress_n0_check
dense_n0(const struct stress_problem *pb, struct stress_ref *ref,
         struct work *w, double *e_lb)
{
    int n = pb->n, r0 = pb->n0 - 2, kr = n - 4 - r0, nf = 0;
    int *f = malloc(sizeof(int) * (size_t)n);
    double *g = malloc(sizeof(double) * (size_t)kr * (size_t)kr);
    double *b = malloc(sizeof(double) * (size_t)kr);
    double *cand = malloc(sizeof(double) * (size_t)n);
    enum stress_n0_check res = STRESS_N0_INCONCLUSIVE;
    if (!f || !g || !b || !cand)
        goto done;
    for (int i = 0; i < n; i++)
        if (!pb->fixed[i])
            f[nf++] = i;
    for (int a = 0; a < kr; a++) { /* rows scaled to max |entry| 1 */
        double *ra = w->rows + (size_t)a * (size_t)n,
               s = 1.0 / w->rowmax[r0 + a];
        for (int j = 0; j < n; j++)
            ra[j] *= s;
        b[a] = w->jy[r0 + a] * s;
    }
    for (int a = 0; a < kr; a++)
        for (int c = 0; c <= a; c++) {
            const double *ra = w->rows + (size_t)a * (size_t)n;
            const double *rc = w->rows + (size_t)c * (size_t)n;
            double s = 0.0;
            for (int q = 0; q < nf; q++)
                s += ra[f[q]] * rc[f[q]];
            g[(size_t)a * kr + c] = g[(size_t)c * kr + a] = s;
        }
    if (!stress_ref_cholesky_solve(g, b, kr))
        goto done;
    double ss = 0.0;
    memcpy(cand, pb->y, sizeof(double) * (size_t)n);
    for (int q = 0; q < nf; q++) {
        double d = 0.0;
        for (int a = 0; a < kr; a++)
            d -= w->rows[(size_t)a * (size_t)n + f[q]] * b[a];
        cand[f[q]] += d;
        ss += d * d;
    }
    *e_lb = 100.0 * sqrt(ss) / sqrt((double)n);
    double thr = 0.05 * pb->epsilon;
    if (*e_lb > thr * (1.0 + 1e-7)) {
        res = STRESS_N0_PROVED;
        goto done;
    }
    if (*e_lb > thr * (1.0 - 1e-7))
        goto done;
    stress_ref_jumps(ref, cand, w->jw);
    res = STRESS_N0_SUSPECT;
    for (int r = 0; r < r0 && res == STRESS_N0_SUSPECT; r++) {
        double floor_r = row_tol(w, r) - 1e-9 * w->amax; /* rounding only */
        if (fabs(w->jw[r]) / w->rowmax[r] >
            fabs(w->jy[r]) / w->rowmax[r] + floor_r)
            res = STRESS_N0_INCONCLUSIVE;
    }
done:
    free(f);
    free(g);
    free(b);
    free(cand);
    return res;
}

static bool
work_alloc(struct work *w, int n, int keep_rows)
{
    size_t nr = (size_t)(n - 4), sz = sizeof(double) * nr;
    memset(w, 0, sizeof *w);
    w->rowmax = malloc(sz);
    w->rowl1 = malloc(sz);
    w->jy = malloc(sz);
    w->jv = malloc(sz);
    w->jw = malloc(sz);
    if (keep_rows > 0)
        w->rows = malloc(sizeof(double) * (size_t)keep_rows * (size_t)n);
    return w->rowmax && w->rowl1 && w->jy && w->jv && w->jw &&
           (keep_rows <= 0 || w->rows);
}

/* Rows the dense n0 bound would keep, 0 when it is not affordable. */
static int
n0_rows(const struct stress_problem *pb)
{
    if (!pb->n0_dense || pb->n0 < 2)
        return 0;
    int kr = pb->n - pb->n0 - 2, nf = 0;
    for (int i = 0; i < pb->n; i++)
        nf += !pb->fixed[i];
    return (double)kr * kr * nf <= N0_DENSE_WORK && kr > 0 ? kr : 0;
}

bool
stress_check_problem(const struct stress_problem *pb, int k,
                     struct stress_step_stat *st, struct stress_report *rep)
{
    check_untouched(pb, k, rep);
    struct stress_ref *ref = stress_ref_create(pb->t, pb->n);
    if (!ref) {
        stress_violate(rep, STRESS_P_SETUP, k,
                       "the %d sites are not strictly increasing (or no "
                       "memory)",
                       pb->n);
        return false;
    }
    struct work w;
    int keep = n0_rows(pb);
    if (!work_alloc(&w, pb->n, keep)) {
        work_free(&w);
        stress_ref_destroy(ref);
        stress_violate(rep, STRESS_P_ERROR, k, "checker out of memory");
        return false;
    }
    stress_ref_dense_rows(ref, w.rowmax, w.rowl1, keep ? pb->n0 - 2 : -1,
                          w.rows);
    /* J v as J y + J (v - y): the change is small, so its jumps carry
     * far less rounding than J v evaluated from v itself */
    double *d = malloc(sizeof(double) * (size_t)pb->n);
    if (!d) {
        work_free(&w);
        stress_ref_destroy(ref);
        stress_violate(rep, STRESS_P_ERROR, k, "checker out of memory");
        return false;
    }
    for (int i = 0; i < pb->n; i++)
        d[i] = pb->v[i] - pb->y[i];
    stress_ref_jumps(ref, pb->y, w.jy);
    stress_ref_jumps(ref, d, w.jv);
    for (int r = 0; r < pb->n - 4; r++)
        w.jv[r] += w.jy[r];
    free(d);
    w.ymax = w.amax = 0.0;
    for (int i = 0; i < pb->n; i++)
        w.ymax = fmax(w.ymax, fmax(fabs(pb->y[i]), fabs(pb->v[i])));
    for (int r = 0; r < pb->n - 4; r++)
        w.amax = fmax(w.amax, fabs(w.jy[r]) / w.rowmax[r]);
    check_jumps(pb, k, &w, st, rep);
    check_epsilon(pb, k, &w, rep);
    st->n0_check =
        pb->n0_dense && pb->n0 > 1 ? STRESS_N0_INCONCLUSIVE : STRESS_N0_NA;
    if (keep) {
        double e_lb = 0.0;
        st->n0_check = dense_n0(pb, ref, &w, &e_lb);
    }
    work_free(&w);
    stress_ref_destroy(ref);
    return true;
}
