/*
 * fit.c - one CFACS data set: assembly of the banded QP, the solves at a
 * given rho, and the epsilon search on log rho (the n0 search, which
 * uses these solves, is knot_search.c).
 *
 * The epsilon search works on s = ln rho, theta = rho / (1 + rho)
 * (method.md 2.4): E(s) decreases in s. It first finds the root of the
 * relaxation without the jump bounds, then steps from there by secant
 * predictions until E - epsilon changes sign, and runs the Illinois
 * variant of regula falsi on ln(E / epsilon), which converges
 * superlinearly, with every QP warm-started from the previous one.
 */
#include "smoother_int.h"

#include "jumpmap_int.h"
#include "linalg.h"

#include <float.h>
#include <math.h>
#include <string.h>
#include <time.h>

#define LD CF__QP_LDAB
#define LOG_RHO_MIN (-20.7) /* rho ~ 1e-9: theta -> 0 */
#define LOG_RHO_MAX (39.0)  /* rho ~ 8.7e16: theta -> 1 */
#define EPS_REL_TOL 1e-6    /* |E / epsilon - 1| */
#define LN10 2.302585092994046
#define PRE_SEARCH_QPS 16 /* QPs the relaxed start may take */
/* E outside its bracket's values by more than this (in ln E): the QPs do
 * not resolve E finer (CF_ACCURACY_LIMIT). */
#define E_NOISE 1e-7
/* meet_epsilon moves an iterate at most this far above epsilon (relative
 * E) */
#define INTERP_GAP 1e-3
/* A bracket of ln rho this narrow (relative) with E still off by more
 * than the tolerance: E is not resolved that finely (CF_ACCURACY_LIMIT). */
#define BRACKET_MIN 1e-9
/* Rounding of a weighted jump (row entries <= 1, decaying), per unit of
 * max |v|. */
#define BOUND_ROUNDING (2e3 * DBL_EPSILON)
/* Rounding of a spline value from its interpolant, per unit of max |v|. */
#define STATION_ROUNDING (1e3 * DBL_EPSILON)
/* LE step: gaps of x at least this times the growth of y^2 (1/2, with
 * margin). */
#define LE_FARTHEST 0.55
/* Caller-x rows for the points whose caller x is within this (of the
 * chord) of the smallest: the changes of a step stay far below it. */
#define CALLER_X_RANGE 0.05

/* Adds w row'row (row: width entries from column c0) to the band, only
 * the entries whose lower column is >= from. */
static void
band_add_outer(double *band, int c0, const double *row, int width, int n,
               double w, int from)
{
    for (int a = 0; a < width && c0 + a < n; a++) {
        if (row[a] == 0.0 || c0 + a < from)
            continue;
        for (int b = a; b < width && c0 + b < n; b++)
            band[(b - a) + LD * (c0 + a)] += w * row[a] * row[b];
    }
}

/* The first band column that differs between the reduced bases of
 * n0 = a and n0 = b (both > 0): their first min(a, b) - 1 interior knots
 * agree, so the basis functions, and with them every band column, agree
 * up to a few columns before the first knot that differs. */
static int
first_changed_column(int a, int b)
{
    int kept = (a < b ? a : b) - 1;
    return kept > 8 ? kept - 8 : 0;
}

/* Builds the bands and linear terms for the basis of the current n0.
 * Variables x: the change of the full coefficients (n0 = 0; a0 = a_y, so
 * the fit target e is 0 and the jump offset c0 is c), or the reduced
 * coefficients themselves (n0 > 0; a0 = 0, e = y, c0 = 0). Moving between
 * two reduced bases (the n0 search) rebuilds only the columns from the
 * first one that differs: O(n - n0) instead of O(n). */
static enum cf_status
assemble_bands(cf_smoother *sm, struct cf_error *err)
{
    int n = sm->n;
    int from = sm->n0 > 0 && sm->basis_n0 > 0 && !sm->ref_on
                   ? first_changed_column(sm->n0, sm->basis_n0)
                   : 0;
    if (sm->ref_on) { /* back to the coefficients themselves */
        sm->ref_on = false;
        sm->rows_n0 = 0;
    }
    if (sm->n0 > 0) {
        enum cf_status st = cf__spline_setup_reduced(
            &sm->red, &sm->sp, sm->t, n, sm->n0 - 1,
            sm->basis_n0 > 0 ? sm->basis_n0 - 1 : 0, err);
        if (st != CF_OK)
            return st;
        sm->basis = &sm->red;
    } else {
        sm->basis = &sm->sp;
    }
    const struct cf__spline *sp = sm->basis;
    int nv = sp->n;
    sm->nj = nv - 4;
    size_t cols = (size_t)(nv - from);
    memset(sm->p1 + LD * from, 0, sizeof(double) * LD * cols);
    memset(sm->p1u + LD * from, 0, sizeof(double) * LD * cols);
    memset(sm->p2 + LD * from, 0, sizeof(double) * LD * cols);
    memset(sm->q + from, 0, sizeof(double) * cols);
    memset(sm->qf + from, 0, sizeof(double) * cols);
    memset(sm->qfu + from, 0, sizeof(double) * cols);
    int first = n; /* sites whose row reaches column from */
    while (first > 0 && sp->col_start[first - 1] + 3 >= from)
        first--;
    for (int i = from > 0 ? first : 0; i < n; i++) {
        const double *row = sp->col + 4 * i;
        int c0 = sp->col_start[i];
        sm->e[i] = sm->n0 > 0 ? sm->y[i] : 0.0;
        band_add_outer(sm->p1, c0, row, 4, nv, sm->w[i], from);
        band_add_outer(sm->p1u, c0, row, 4, nv, 1.0, from);
        for (int j = 0; j < 4 && c0 + j < nv; j++) {
            if (c0 + j < from)
                continue;
            sm->qf[c0 + j] -= sm->w[i] * sm->e[i] * row[j];
            sm->qfu[c0 + j] -= sm->e[i] * row[j];
        }
    }
    for (int r = from > 4 ? from - 4 : 0; r < sm->nj; r++) {
        double g[5];
        double c0 = sm->n0 > 0 ? 0.0 : sm->c[r];
        for (int j = 0; j < 5; j++)
            g[j] = sm->dw[r] * sp->jump[5 * r + j];
        band_add_outer(sm->p2, r, g, 5, nv, 1.0, from);
        for (int j = 0; j < 5; j++)
            if (r + j >= from)
                sm->q[r + j] += g[j] * c0;
    }
    sm->basis_n0 = sm->n0;
    return CF_OK;
}

static void feasible_start_now(void *ctx);

enum cf_status
cf__fit_prepare(cf_smoother *sm, const double *t, const double *y,
                const double *w, int n, struct cf_error *err)
{
    if (n > sm->n_max)
        return CF_ERROR(err, CF_ELIMIT, "%d points exceed the workspace (%d)",
                        n, sm->n_max);
    enum cf_status st = cf__spline_setup(&sm->sp, t, n, err);
    if (st != CF_OK)
        return st;
    sm->n = n;
    memcpy(sm->t, t, sizeof(double) * (size_t)n);
    memcpy(sm->y, y, sizeof(double) * (size_t)n);
    memcpy(sm->w, w, sizeof(double) * (size_t)n);
    st = cf__jumpmap_weights(&sm->sp, sm->jm_scratch, sm->dw, err);
    if (st != CF_OK)
        return st;
    st = cf__spline_interpolate(&sm->sp, y, sm->ay, err);
    if (st != CF_OK)
        return st;
    cf__spline_jumps(&sm->sp, sm->ay, sm->c);
    for (int r = 0; r < n - 4; r++)
        sm->c[r] *= sm->dw[r];
    memset(sm->fixed, 0, (size_t)n);
    sm->n_exact = 0;
    sm->n0 = 0;
    sm->best_ok = sm->above_ok = sm->record_best = false;
    sm->basis_n0 = -1;
    sm->rows_n0 = 0;
    sm->ref_on = false;
    sm->ref_v = NULL;
    sm->basis = &sm->sp;
    sm->nj = n - 4;
    sm->lo_ok = sm->hi_ok = false;
    cf__qp_reset(&sm->qp, n, CF__FIT_ROWS(n));
    sm->order_le = -1;
    sm->order_slope = 0.0;
    sm->surf_slope = 0.0;
    sm->gap_sign = 0.0;
    sm->qp.has_feas = 0;
    sm->qp.feas_source = feasible_start_now;
    sm->qp.feas_ctx = sm;
    sm->feas_pending = false;
    return CF_OK;
}

static void
set_row(struct cf__qp *qp, int i, int start, const double *e, int width,
        double scale, double lo, double hi)
{
    qp->row_start[i] = start;
    for (int j = 0; j < CF__QP_ROW_WIDTH; j++)
        qp->row[CF__QP_ROW_WIDTH * i + j] = j < width ? scale * e[j] : 0.0;
    qp->lo[i] = lo;
    qp->hi[i] = hi;
}

/* Entry (i, j) of the full collocation matrix. */
static double
colloc_at(const struct cf__spline *sp, int i, int j)
{
    int k = j - sp->col_start[i];
    return k >= 0 && k < 4 ? sp->col[4 * i + k] : 0.0;
}

/* The one-parameter family of method.md 2.5 on a fixed end region of L
 * points: coefficients f (in f[0..L], mirrored when right) of the spline
 * change that vanishes at those points. Returns false if L < 3 or a pivot
 * vanishes. The recurrence grows geometrically; it is rescaled on the way
 * (only signs matter to the caller). */
static bool
end_family(const struct cf__spline *sp, int L, bool right, double *f)
{
    int n = sp->n;
#define MAP(k) (right ? n - 1 - (k) : (k))
#define BM(i, j) colloc_at(sp, MAP(i), MAP(j))
    if (L < 3)
        return false;
    f[0] = 0.0;
    f[1] = 1.0;
    double a11 = BM(1, 2), a12 = BM(1, 3), a21 = BM(2, 2), a22 = BM(2, 3);
    double r1 = -BM(1, 1), r2 = -BM(2, 1);
    double det = a11 * a22 - a12 * a21;
    if (!(fabs(det) > 0.0))
        return false;
    f[2] = (r1 * a22 - a12 * r2) / det;
    f[3] = (a11 * r2 - a21 * r1) / det;
    for (int i = 3; i < L; i++) {
        double piv = BM(i, i + 1);
        if (!(fabs(piv) > 0.0))
            return false;
        f[i + 1] = -(BM(i, i - 1) * f[i - 1] + BM(i, i) * f[i]) / piv;
        if (fabs(f[i + 1]) > 1e100)
            for (int k = 0; k <= i + 1; k++)
                f[k] *= 1e-100;
    }
#undef BM
#undef MAP
    return true;
}

/* True when the jump bounds force the family to zero: two rows inside
 * the region ask for opposite signs of its parameter, or a row whose
 * original jump is zero is moved by it. */
static bool
region_frozen(const cf_smoother *sm, int L, bool right, double *f)
{
    const struct cf__spline *sp = &sm->sp;
    int n = sm->n;
    if (!end_family(sp, L, right, f))
        return false;
    int pos = 0, neg = 0;
    for (int r = 0; r < n - 4; r++) {
        int lo_col = r, hi_col = r + 4;
        bool inside = right ? lo_col >= n - 1 - L : hi_col <= L;
        if (!inside)
            continue;
        double g = 0.0, mag = 0.0;
        for (int j = 0; j < 5; j++) {
            int col = r + j, k = right ? n - 1 - col : col;
            double term = sp->jump[5 * r + j] * f[k];
            g += term;
            mag += fabs(term);
        }
        if (!(fabs(g) > 1e-10 * mag))
            continue;
        if (sm->c[r] == 0.0)
            return true;
        if (g * sm->c[r] > 0.0)
            pos = 1;
        else
            neg = 1;
    }
    return pos && neg;
}

/* Decides which end regions are frozen (method.md 2.5): there the spline
 * cannot change, so the coefficients of the basis functions living on the
 * region keep their values. Writing that as unit rows replaces the fixed
 * points and the jump rows inside, which are linearly dependent on each
 * other, by independent rows. In the reduced basis only the left region
 * qualifies, and only while its basis functions are the full ones. */
static void
choose_frozen(cf_smoother *sm)
{
    int n = sm->n, left = 0, right = 0;
    while (left < n && sm->fixed[left])
        left++;
    while (right < n && sm->fixed[n - 1 - right])
        right++;
    sm->frozen_lo = sm->frozen_hi = 0;
    if (left >= n - 1)
        return;
    double *f = sm->scratch2;
    bool left_ok = sm->n0 == 0 || left <= sm->n0 - 3;
    if (left_ok && left >= 5 && region_frozen(sm, left, false, f))
        sm->frozen_lo = left + 1;
    if (sm->n0 == 0 && right >= 5 && right + left + 2 < n &&
        region_frozen(sm, right, true, f))
        sm->frozen_hi = right + 1;
}

static bool
row_in_frozen(const cf_smoother *sm, int first, int last)
{
    int nv = sm->basis->n;
    return last < sm->frozen_lo || first >= nv - sm->frozen_hi;
}

/* The LE step's ordering rows after row m (returns the new count): for
 * each pair of neighbours not both fixed, sign (v_{i+1} - v_i) >= 0.1 of
 * the original gap, sign -1 on the lower surface (before the LE point)
 * and +1 after it, so x stays strictly increasing from the LE on both
 * surfaces and the LE point stays the foremost. The rows are differences
 * of two collocation rows: at most 5 consecutive columns, like the jump
 * rows, and v = y (the change 0) keeps every one of them strictly. */
/* A surface step in a rotated caller's frame: near the LE the pairs that
 * keep_le_rule (surface.c) left free keep 0.1 of their caller gap
 * g = dx - slope dv (dx fixed): slope (v_{i+1} - v_i) <= slope dy + 0.9 g,
 * a row of 5 consecutive columns in either basis, kept by v = y. */
static int
load_surface_order_rows(cf_smoother *sm, int m)
{
    struct cf__qp *qp = &sm->qp;
    const struct cf__spline *sp = sm->basis;
    double k = sm->surf_slope;
    for (int i = 0; k != 0.0 && i + 1 < sm->n; i++) {
        if (sm->fixed[i] && sm->fixed[i + 1])
            continue;
        double dx = sm->xsurf[i + 1] - sm->xsurf[i];
        double dy = sm->y[i + 1] - sm->y[i];
        if (!(fabs(k * dy) >= 1e-2 * dx))
            continue;
        double g = dx - k * dy;
        int c0 = sp->col_start[i], c1 = sp->col_start[i + 1];
        if (!(g > 0.0) || c1 < c0 || c1 + 4 - c0 > CF__QP_ROW_WIDTH)
            continue;
        double e[CF__QP_ROW_WIDTH] = {0.0};
        for (int j = 0; j < 4; j++) {
            e[c1 - c0 + j] += k * sp->col[4 * (i + 1) + j];
            e[j] -= k * sp->col[4 * i + j];
        }
        /* variables: the change (n0 = 0) or the values (reduced basis) */
        double hi = (1.0 - CF__LE_MIN_GAP) * g + (sm->n0 > 0 ? k * dy : 0.0);
        set_row(qp, m++, c0, e, c1 + 4 - c0, 1.0, -HUGE_VAL, hi);
    }
    /* caller-x rows: every free point near the LE keeps 0.1 of its caller
     * gap above the smallest caller x (keep_le_rule):
     * slope v_i <= slope y_i + 0.9 (x_i - slope y_i - xc_min) */
    for (int i = 0; k != 0.0 && i < sm->n; i++) {
        double gap = sm->xsurf[i] - k * sm->y[i] - sm->surf_xc_min;
        if (sm->fixed[i] || !(gap >= 0.0 && gap < CALLER_X_RANGE))
            continue;
        double e[4];
        for (int j = 0; j < 4; j++)
            e[j] = k * sp->col[4 * i + j];
        double hi =
            (1.0 - CF__LE_MIN_GAP) * gap + (sm->n0 > 0 ? k * sm->y[i] : 0.0);
        set_row(qp, m++, sp->col_start[i], e, 4, 1.0, -HUGE_VAL, hi);
        /* and no point comes farther from the TE midpoint (1, 0) than the
         * LE (distance 1), the rule the reader splits at in a rotated
         * frame: |v_i| <= sqrt(2 x - x^2), keeping 0.1 of the room */
        double x = sm->xsurf[i], r2 = 2.0 * x - x * x, ay = fabs(sm->y[i]);
        if (!(r2 > 0.0) || !(ay < sqrt(r2)))
            continue;
        double lim = ay + (1.0 - CF__LE_MIN_GAP) * (sqrt(r2) - ay),
               off = sm->n0 > 0 ? 0.0 : sm->y[i];
        set_row(qp, m++, sp->col_start[i], sp->col + 4 * i, 4, 1.0, -lim - off,
                lim - off);
    }
    return m;
}

/* A surface step's crossing rows (surface.c's keep_off_other): where the
 * other surface is near, the point keeps 0.1 of its room to it:
 * sign (v_i - y_i) <= 0.9 gap_i, a collocation row, kept by v = y. */
static int
load_crossing_rows(cf_smoother *sm, int m)
{
    struct cf__qp *qp = &sm->qp;
    const struct cf__spline *sp = sm->basis;
    double k = sm->gap_sign;
    for (int i = 0; i < sm->n; i++) {
        if (sm->fixed[i] || !(sm->gap_other[i] > 0.0))
            continue;
        double e[4];
        for (int j = 0; j < 4; j++)
            e[j] = k * sp->col[4 * i + j];
        double hi = (1.0 - CF__LE_MIN_GAP) * sm->gap_other[i] +
                    (sm->n0 > 0 ? k * sm->y[i] : 0.0);
        set_row(qp, m++, sp->col_start[i], e, 4, 1.0, -HUGE_VAL, hi);
    }
    return m;
}

static int
load_order_rows(cf_smoother *sm, int m)
{
    if (sm->order_le < 0 && sm->gap_sign != 0.0)
        m = load_crossing_rows(sm, m);
    if (sm->surf_slope != 0.0 && sm->order_le < 0)
        return load_surface_order_rows(sm, m);
    if (sm->order_le < 0 || sm->n0 > 0)
        return m;
    struct cf__qp *qp = &sm->qp;
    const struct cf__spline *sp = sm->basis;
    for (int i = 0; i + 1 < sm->n; i++) {
        if (sm->fixed[i] && sm->fixed[i + 1])
            continue;
        double sign = i < sm->order_le ? -1.0 : 1.0;
        double gap = sign * (sm->y[i + 1] - sm->y[i]);
        int c0 = sp->col_start[i], c1 = sp->col_start[i + 1];
        if (!(gap > 0.0) || c1 < c0 || c1 + 4 - c0 > CF__QP_ROW_WIDTH)
            continue;
        double e[CF__QP_ROW_WIDTH] = {0.0};
        for (int j = 0; j < 4; j++) {
            e[c1 - c0 + j] += sign * sp->col[4 * (i + 1) + j];
            e[j] -= sign * sp->col[4 * i + j];
        }
        /* the LE point also stays the farthest from the TE midpoint
         * (1, 0), the rule that finds it in a rotated frame: x_i - x_LE
         * >= y_i^2 / (2 (1 - x_LE)) with margin, which the gaps add up
         * to (y grows away from the LE along the section); a gap that is
         * already smaller keeps its size */
        double dy2 = fabs(sm->t[i + 1] * sm->t[i + 1] - sm->t[i] * sm->t[i]);
        double need = CF__LE_MIN_GAP * gap;
        if (need < LE_FARTHEST * dy2)
            need = LE_FARTHEST * dy2 < gap ? LE_FARTHEST * dy2 : gap;
        /* in the caller's frame the gap is sign (dx - slope dy): it keeps
         * 0.1 of itself where positive and does not shrink otherwise (a
         * tie of x at the LE stays a tie), which the gap here can meet
         * at v = y */
        double dyc = sign * sm->order_slope * (sm->t[i + 1] - sm->t[i]);
        double gap_c = gap - dyc;
        double need_c = (gap_c > 0.0 ? CF__LE_MIN_GAP * gap_c : gap_c) + dyc;
        if (need < need_c)
            need = need_c < gap ? need_c : gap;
        set_row(qp, m++, c0, e, c1 + 4 - c0, 1.0, need - gap, HUGE_VAL);
    }
    return m;
}

enum cf_status
cf__fit_load_rows(cf_smoother *sm, struct cf_error *err)
{
    struct cf__qp *qp = &sm->qp;
    if (sm->basis_n0 != sm->n0) {
        enum cf_status st = assemble_bands(sm, err);
        if (st != CF_OK)
            return st;
        /* the variables changed meaning: restart the primal iterate; the
         * row states (same functionals, same order) stay a warm start */
        memset(qp->b, 0, sizeof(double) * (size_t)sm->basis->n);
        qp->k_valid = 0;
        qp->has_feas = 0;
        sm->feas_pending = false;
    }
    int rows_n0 = sm->rows_n0, frozen_lo = sm->frozen_lo;
    choose_frozen(sm);
    const struct cf__spline *sp = sm->basis;
    int n = sm->n, nv = sp->n, m = 0;
    qp->n = nv;
    /* jump rows first, so that row r is always jump r (warm starts); the
     * rows two reduced bases share are in place already */
    if (sm->n0 > 0 && rows_n0 > 0 && frozen_lo == sm->frozen_lo &&
        sm->frozen_hi == 0)
        m = first_changed_column(sm->n0, rows_n0) > 4
                ? first_changed_column(sm->n0, rows_n0) - 4
                : 0;
    sm->rows_n0 = sm->n0;
    for (int r = m; r < sm->nj; r++) {
        double c = sm->c[r], c0 = sm->n0 > 0 ? 0.0 : c;
        double lo = -fabs(c) - c0, hi = fabs(c) - c0;
        if (row_in_frozen(sm, r, r + 4))
            lo = -HUGE_VAL, hi = HUGE_VAL; /* implied by the frozen rows */
        set_row(qp, m++, r, sp->jump + 5 * r, 5, sm->dw[r], lo, hi);
    }
    const double one = 1.0;
    for (int j = 0; j < nv; j++) {
        if (!row_in_frozen(sm, j, j))
            continue;
        double target = sm->n0 > 0 ? sm->ay[j] : 0.0;
        set_row(qp, m++, j, &one, 1, 1.0, target, target);
    }
    for (int i = 0; i < n; i++) {
        int first = sp->col_start[i];
        if (!sm->fixed[i] || row_in_frozen(sm, first, first + 3))
            continue;
        double target = sm->n0 > 0 ? sm->y[i] : 0.0;
        set_row(qp, m++, first, sp->col + 4 * i, 4, 1.0, target, target);
    }
    for (int k = 0; k < sm->n_exact; k++) {
        double d[4][4], f = 0.0;
        int first = cf__spline_basis(sp, sm->exact_t[k], d);
        if (sm->n0 > 0)
            cf__spline_eval(&sm->sp, sm->ay, sm->exact_t[k], &f, NULL, NULL);
        set_row(qp, m++, first, d[0], 4, 1.0, f, f);
    }
    m = load_order_rows(sm, m);
    qp->m = m;
    if (sm->ref_on) /* rows of a, shifted to rows of x = a - a_ref */
        for (int i = 0; i < m; i++) {
            double r0 = cf__qp_row_value(qp, i, sm->a_ref);
            if (isfinite(qp->lo[i]))
                qp->lo[i] -= r0;
            if (isfinite(qp->hi[i]))
                qp->hi[i] -= r0;
        }
    return CF_OK;
}

/* In a reduced basis (n0 > 0) the variables become x = a - a0, a0 the
 * coefficients closest to values v (the n0 search's least-distance
 * solution, else y): the QP's answer is then a small change, solved to
 * the accuracy of the change rather than of the coefficients. Without it
 * E(rho) near rho = 1e-8 (a few thousand smooth points) carried the
 * rounding of coefficients 1e4 times larger than the change, and the
 * epsilon search saw E jump by a quarter between neighbouring rho. The
 * terms q, qf, qfu, e and every row's bounds follow a0 (as they follow
 * a_y in the full basis). One factorization of B'B. */
static enum cf_status
set_reference(cf_smoother *sm, const double *v, struct cf_error *err)
{
    struct cf__qp *qp = &sm->qp;
    const struct cf__spline *sp = sm->basis;
    int n = sm->n, nv = sp->n;
    double *a0 = sm->a_ref;
    memset(a0, 0, sizeof(double) * (size_t)nv);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < 4 && sp->col_start[i] + j < nv; j++)
            a0[sp->col_start[i] + j] += sp->col[4 * i + j] * v[i];
    memcpy(qp->k, sm->p1u, sizeof(double) * LD * (size_t)nv);
    qp->k_valid = 0;
    sm->factorizations++;
    enum cf_status st = cf__linalg_band_cholesky(nv, CF__QP_KD, qp->k, LD, err);
    if (st == CF_OK)
        st = cf__linalg_band_cholesky_solve(nv, CF__QP_KD, qp->k, LD, a0, err);
    if (st != CF_OK)
        return st;
    cf__spline_values(sp, a0, sm->scratch1);
    double dev = 0.0; /* v in the basis' span: x = 0 is v itself */
    for (int i = 0; i < n; i++)
        dev = cf__qp_max(dev, fabs(sm->scratch1[i] - v[i]));
    sm->ref_v = dev <= BOUND_ROUNDING * cf__fit_max_abs(v, n) ? v : NULL;
    memset(sm->q, 0, sizeof(double) * (size_t)nv);
    memset(sm->qf, 0, sizeof(double) * (size_t)nv);
    memset(sm->qfu, 0, sizeof(double) * (size_t)nv);
    for (int i = 0; i < n; i++) {
        const double *row = sp->col + 4 * i;
        int c0 = sp->col_start[i];
        sm->e[i] = sm->y[i] - sm->scratch1[i];
        for (int j = 0; j < 4 && c0 + j < nv; j++) {
            sm->qf[c0 + j] -= sm->w[i] * sm->e[i] * row[j];
            sm->qfu[c0 + j] -= sm->e[i] * row[j];
        }
    }
    for (int r = 0; r < sm->nj; r++) {
        double g[5], c0 = 0.0;
        for (int j = 0; j < 5; j++) {
            g[j] = sm->dw[r] * sp->jump[5 * r + j];
            c0 += g[j] * a0[r + j];
        }
        for (int j = 0; j < 5; j++)
            sm->q[r + j] += g[j] * c0;
    }
    sm->ref_on = true;
    sm->rows_n0 = 0; /* every row again, then shifted */
    st = cf__fit_load_rows(sm, err);
    memset(qp->b, 0, sizeof(double) * (size_t)nv); /* a = a0 */
    qp->k_valid = 0;
    qp->has_feas = 0;
    return st;
}

double
cf__fit_max_abs(const double *v, int n)
{
    double m = 0.0;
    for (int i = 0; i < n; i++)
        if (fabs(v[i]) > m)
            m = fabs(v[i]);
    return m;
}

enum cf_status
cf__fit_values_and_error(cf_smoother *sm, double *e, struct cf_error *err)
{
    int n = sm->n;
    cf__spline_values(sm->basis, sm->qp.b, sm->scratch1);
    double ss = 0.0;
    for (int i = 0; i < n; i++) {
        double d = sm->scratch1[i] - sm->e[i]; /* v - y */
        sm->v[i] = sm->fixed[i] ? sm->y[i] : sm->y[i] + d;
        double dv = sm->v[i] - sm->y[i];
        ss += dv * dv;
    }
    *e = 100.0 * sqrt(ss / n);
    if (!isfinite(*e))
        return CF_ERROR(err, CF_ENUMERIC, "QP solution is not finite");
    return CF_OK;
}

/* Solves the loaded QP with tolerances scaled to the data, then forms v
 * and E. */
static enum cf_status
solve_loaded(cf_smoother *sm, double *e, bool *feasible, struct cf_error *err)
{
    struct cf__qp *qp = &sm->qp;
    int n = sm->n;
    double yscale = cf__fit_max_abs(sm->y, n);
    double cscale = cf__fit_max_abs(sm->c, n - 4);
    double scale = yscale > cscale ? yscale : cscale;
    if (!(scale > 0.0))
        scale = 1.0;
    struct cf__qp_settings s;
    cf__qp_settings_default(&s);
    s.eps_primal = 1e-13 * scale;
    double qs = cf__fit_max_abs(qp->q, qp->n);
    double hs = cf__qp_diag_max(qp);
    s.eps_dual = 1e-12 * (qs > hs * scale ? qs : hs * scale);
    struct cf__qp_info info;
    memset(&info, 0, sizeof info);
    enum cf_status st = cf__qp_solve(qp, &s, &info, err);
    sm->qp_solves++;
    sm->factorizations += info.factorizations;
    if (st == CF_OK && info.outcome != CF__QP_SOLVED &&
        info.primal_res > 1e-7 * scale && !qp->may_be_infeasible) {
        /* a warm start can lead every stage astray: once more from cold
         * (not for the n0 search's least-distance QPs, where an
         * unfinished solve only means "no evidence for this n0") */
        cf__qp_reset(qp, qp->n, qp->m);
        st = cf__qp_solve(qp, &s, &info, err);
        sm->factorizations += info.factorizations;
    }
    if (st != CF_OK)
        return st;
    sm->kkt = info.dual_res;
    /* The multiplier method stalls at a residual far above rounding only
     * when the rows conflict; a stall within 1e-7 of the data scale is
     * ill-conditioning (theta -> 0), and its iterate is accurate to that
     * level, which the searches tolerate. */
    *feasible = true;
    if (info.outcome != CF__QP_SOLVED && info.primal_res > 1e-7 * scale) {
        /* unfinished (or the rows look inconsistent): the least-distance
         * QPs of the n0 search take it as "no such n0", the epsilon
         * search as an inaccurate iterate that the step's bound check
         * keeps out of the result */
        *feasible = false;
    }
    return cf__fit_values_and_error(sm, e, err);
}

enum cf_status
cf__fit_solve_rho(cf_smoother *sm, double rho, double *e, bool *feasible,
                  struct cf_error *err)
{
    struct cf__qp *qp = &sm->qp;
    int nv = qp->n;
    for (size_t k = 0; k < LD * (size_t)nv; k++)
        qp->h[k] = rho * sm->p1[k] + sm->p2[k];
    for (int j = 0; j < nv; j++)
        qp->q[j] = sm->q[j] + rho * sm->qf[j];
    qp->use_dual = sm->exact_qp;
    enum cf_status st = solve_loaded(sm, e, feasible, err);
    qp->use_dual = 0;
    return st;
}

enum cf_status
cf__fit_least_distance(cf_smoother *sm, double *e, bool *feasible,
                       struct cf_error *err)
{
    struct cf__qp *qp = &sm->qp;
    int nv = qp->n;
    memcpy(qp->h, sm->p1u, sizeof(double) * LD * (size_t)nv);
    memcpy(qp->q, sm->qfu, sizeof(double) * (size_t)nv);
    qp->use_dual = 1;     /* few rows bind: the dual active-set stage first */
    qp->reuse_factor = 1; /* the n0 search's bases differ near the TE */
    qp->may_be_infeasible = 1; /* knot reduction against fixed points */
    enum cf_status st = solve_loaded(sm, e, feasible, err);
    qp->use_dual = qp->reuse_factor = qp->may_be_infeasible = 0;
    return st;
}

static void
record_theta(struct cf_step_info *info, double s)
{
    double rho = exp(s);
    info->rho = rho;
    info->theta = rho / (1.0 + rho);
    info->one_minus_theta = 1.0 / (1.0 + rho);
}

/* Whether the step may solve another QP: the QP budget and, when set,
 * the wall-time deadline (checked between solves, so a step overruns it by
 * at most one QP). */
static bool
budget_left(const cf_smoother *sm)
{
    if (sm->qp_solves >= sm->max_qp)
        return false;
    if (sm->deadline_ms > 0.0) {
        struct timespec ts;
        clock_gettime(CLOCK_MONOTONIC, &ts);
        if (ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6 >= sm->deadline_ms)
            return false;
    }
    return true;
}

/* Evaluates f(s) = ln(E(e^s) / epsilon); the budget check is the
 * caller's. */
static enum cf_status
eval_log(cf_smoother *sm, double s, double epsilon, double *f, double *e,
         struct cf_error *err)
{
    bool feasible = true;
    enum cf_status st = cf__fit_solve_rho(sm, exp(s), e, &feasible, err);
    if (st != CF_OK)
        return st;
    /* v = y is feasible at every rho: a solve that says otherwise was
     * inaccurate; its E still steers the search, and only iterates that
     * pass the bound check become the step's fallback */
    (void)feasible;
    *f = *e > 0.0 ? log(*e / epsilon) : -HUGE_VAL;
    if (sm->record_best && cf__fit_keeps_bounds(sm, sm->v)) {
        double cand = fabs(log(*e / epsilon)),
               cur = fabs(log(sm->best_e / epsilon));
        if (!sm->best_ok || (*e > 0.0 && cand < cur)) {
            memcpy(sm->v_best, sm->v, sizeof(double) * (size_t)sm->n);
            sm->best_ok = true;
            sm->best_e = *e;
            sm->best_s = s;
        }
        if (*e >= epsilon && (!sm->above_ok || *e < sm->above_e)) {
            memcpy(sm->v_above, sm->v, sizeof(double) * (size_t)sm->n);
            sm->above_ok = true;
            sm->above_e = *e;
            sm->above_s = s;
        }
    }
    return CF_OK;
}

/* Illinois regula falsi on a bracket fa > 0 > fb. */
static enum cf_status
refine(cf_smoother *sm, double epsilon, double sa, double fa, double sb,
       double fb, struct cf_step_info *info, struct cf_error *err)
{
    int side = 0;
    double s = sb, e = 0.0, ta = fa, tb = fb; /* f at the bracket's ends */
    while (budget_left(sm)) {
        double fa_c = isfinite(fa) ? fa : 50.0,
               fb_c = isfinite(fb) ? fb : -50.0;
        s = sb - fb_c * (sb - sa) / (fb_c - fa_c);
        if (!(s > fmin(sa, sb) && s < fmax(sa, sb)))
            s = 0.5 * (sa + sb);
        double f;
        enum cf_status st = eval_log(sm, s, epsilon, &f, &e, err);
        if (st != CF_OK)
            return st;
        record_theta(info, s);
        info->epsilon_achieved = e;
        if (fabs(e / epsilon - 1.0) <= sm->search_tol) {
            info->outcome = CF_REACHED;
            return CF_OK;
        }
        if (f > ta + E_NOISE || f < tb - E_NOISE ||
            fabs(sb - sa) < BRACKET_MIN * fmax(1.0, fabs(s))) {
            /* E falls outside the bracket's values (it decreases in rho)
             * or jumps across a bracket shrunk to rounding: a QP stopped
             * at a working set that meets the tolerances but is not
             * optimal (a near-zero multiplier of the wrong sign along a
             * direction the objective hardly sees, which moves E), or one
             * solved only as finely as the data allow (the interior-point
             * stage). The caller searches again with the dual stage
             * first, then meets epsilon between checked solutions */
            sm->jumped = true;
            info->outcome = CF_ACCURACY_LIMIT;
            return CF_OK;
        }
        if (f > 0.0) {
            sa = s;
            fa = ta = f;
            if (side == -1)
                fb *= 0.5;
            side = -1;
        } else {
            sb = s;
            fb = tb = f;
            if (side == 1)
                fa *= 0.5;
            side = 1;
        }
    }
    info->outcome = CF_SEARCH_LIMIT;
    return CF_OK;
}

/* The next step of the bracketing walk in s = ln rho, from the last two
 * points (s0, f0), (s1, f1) on the same side of the root: the secant
 * prediction of the root, lengthened by a quarter so that it usually
 * lands just past the root (a tight bracket for the refinement), kept
 * between the last step and eight times it. Where the secant says
 * nothing (f not falling towards the root), the step doubles. */
static double
next_step(double s0, double f0, double s1, double f1, double step)
{
    double slope = (f1 - f0) / (s1 - s0);
    double lo = fabs(step), hi = 8.0 * fabs(step), len = 2.0 * fabs(step);
    if (isfinite(slope) && isfinite(f1) && slope * f1 * step < 0.0) {
        len = 1.25 * fabs(f1 / slope);
        len = len < lo ? lo : (len > hi ? hi : len);
    }
    return step > 0.0 ? len : -len;
}

/* The search from s = ln rho: steps of step0 (0: 0.1 if E is within 10%
 * of epsilon at s, else a decade), then secant steps, until E - epsilon
 * changes sign, then the refinement, to |E/eps - 1| <= sm->search_tol. */
static enum cf_status
search(cf_smoother *sm, double epsilon, double s, double step0,
       struct cf_step_info *info, struct cf_error *err)
{
    double f, e;
    enum cf_status st = eval_log(sm, s, epsilon, &f, &e, err);
    if (st != CF_OK)
        return st;
    record_theta(info, s);
    info->epsilon_achieved = e;
    if (fabs(e / epsilon - 1.0) <= sm->search_tol) {
        info->outcome = CF_REACHED;
        return CF_OK;
    }
    if (step0 <= 0.0) /* near a root found elsewhere */
        step0 = fabs(f) < 0.1 ? 0.1 : LN10;
    double step = f > 0.0 ? step0 : -step0;
    double sp = s, fp = f;
    while (budget_left(sm)) {
        double sn = sp + step;
        if (sn > LOG_RHO_MAX || sn < LOG_RHO_MIN) {
            sn = step > 0.0 ? LOG_RHO_MAX : LOG_RHO_MIN;
            if (sn == sp)
                break;
        }
        double fn;
        st = eval_log(sm, sn, epsilon, &fn, &e, err);
        if (st != CF_OK)
            return st;
        record_theta(info, sn);
        info->epsilon_achieved = e;
        if (fabs(e / epsilon - 1.0) <= sm->search_tol) {
            info->outcome = CF_REACHED;
            return CF_OK;
        }
        if ((fn > 0.0) != (fp > 0.0)) {
            if (fp > 0.0)
                return refine(sm, epsilon, sp, fp, sn, fn, info, err);
            return refine(sm, epsilon, sn, fn, sp, fp, info, err);
        }
        if (sn == LOG_RHO_MAX || sn == LOG_RHO_MIN) {
            info->outcome =
                step > 0.0 ? CF_EPSILON_TOO_SMALL : CF_EPSILON_TOO_LARGE;
            return CF_OK;
        }
        step = next_step(sp, fp, sn, fn, step);
        sp = sn;
        fp = fn;
    }
    info->outcome = CF_SEARCH_LIMIT;
    return CF_OK;
}

struct cf__fit_kept
cf__fit_drop_jump_bounds(cf_smoother *sm)
{
    struct cf__qp *qp = &sm->qp;
    int m = qp->m, nj = sm->nj;
    double *lo = sm->y_save + sm->m_save, *hi = lo + sm->m_save;
    memcpy(lo, qp->lo, sizeof(double) * (size_t)nj);
    memcpy(hi, qp->hi, sizeof(double) * (size_t)nj);
    memcpy(sm->y_save, qp->y, sizeof(double) * (size_t)m);
    memcpy(sm->act_save, qp->act, (size_t)m);
    struct cf__fit_kept kept = {qp->act_valid, qp->act_m};
    for (int r = 0; r < nj; r++) {
        qp->lo[r] = -HUGE_VAL;
        qp->hi[r] = HUGE_VAL;
    }
    qp->act_valid = 0;
    return kept;
}

void
cf__fit_restore_jump_bounds(cf_smoother *sm, struct cf__fit_kept kept)
{
    struct cf__qp *qp = &sm->qp;
    int m = qp->m, nj = sm->nj;
    const double *lo = sm->y_save + sm->m_save, *hi = lo + sm->m_save;
    memcpy(qp->lo, lo, sizeof(double) * (size_t)nj);
    memcpy(qp->hi, hi, sizeof(double) * (size_t)nj);
    memcpy(qp->y, sm->y_save, sizeof(double) * (size_t)m);
    memcpy(qp->act, sm->act_save, (size_t)m);
    qp->act_valid = kept.act_valid;
    qp->act_m = kept.act_m;
    qp->k_valid = 0;
}

/* The start of the search: the root of E(rho) = epsilon without the
 * jump bounds, to 1e-3 (each of its QPs is one equality-constrained
 * solve, no working set to find). The constrained root lies near it
 * (within a few percent of rho on the benchmark data), where the
 * constrained QPs from a distant start would each cost several
 * working-set iterations. The working set and multipliers are restored
 * for the constrained search. */
static enum cf_status
relaxed_start(cf_smoother *sm, double epsilon, double *s,
              struct cf_step_info *info, struct cf_error *err)
{
    struct cf__fit_kept kept = cf__fit_drop_jump_bounds(sm);
    struct cf_step_info pre = *info;
    sm->search_tol = 1e-3;
    /* a start is worth a few solves, not many: near rho = 1e-9 the
     * relaxation can be too ill-conditioned for E to settle */
    int max_qp = sm->max_qp;
    if (sm->qp_solves + PRE_SEARCH_QPS < max_qp)
        sm->max_qp = sm->qp_solves + PRE_SEARCH_QPS;
    enum cf_status st = search(sm, epsilon, *s, LN10, &pre, err);
    sm->max_qp = max_qp;
    sm->search_tol = EPS_REL_TOL;
    sm->jumped = false; /* a jump of the relaxation says nothing here */
    cf__fit_restore_jump_bounds(sm, kept);
    if (st == CF_OK && pre.outcome == CF_REACHED)
        *s = log(pre.rho);
    return st;
}

/* E of values v (method.md 2.6). */
static double
error_of(const cf_smoother *sm, const double *v)
{
    double ss = 0.0;
    for (int i = 0; i < sm->n; i++)
        ss += (v[i] - sm->y[i]) * (v[i] - sm->y[i]);
    return 100.0 * sqrt(ss / sm->n);
}

/* The step's promise, whatever the outcome: the result keeps every bound
 * (12) and reduced row (13). When the last solution does not (an
 * unfinished QP), the best checked iterate replaces it, or the input
 * (always feasible) when there is none; the outcome then says the search
 * did not finish, and a warning says why. */
void
cf__fit_keep_promises(cf_smoother *sm, struct cf_step_info *info)
{
    if (cf__fit_keeps_bounds(sm, sm->v))
        return;
    info->warnings |= CF_WARN_BEST_FEASIBLE;
    int n = sm->n;
    if (sm->best_ok) {
        memcpy(sm->v, sm->v_best, sizeof(double) * (size_t)n);
        info->epsilon_achieved = sm->best_e;
        record_theta(info, sm->best_s);
    } else if (sm->n0 > 0 && sm->hi_ok && cf__fit_keeps_bounds(sm, sm->v_hi)) {
        /* the least-distance solution of the n0 search: feasible for
         * (10)-(13), theta -> 1 */
        memcpy(sm->v, sm->v_hi, sizeof(double) * (size_t)n);
        info->epsilon_achieved = error_of(sm, sm->v);
        record_theta(info, LOG_RHO_MAX);
    } else {
        /* the input: feasible for (10)-(12); knot reduction undone */
        memcpy(sm->v, sm->y, sizeof(double) * (size_t)n);
        info->epsilon_achieved = 0.0;
        sm->n0 = 0;
        info->n0 = 0;
    }
    if (info->outcome == CF_REACHED &&
        !(fabs(info->epsilon_achieved / info->epsilon_target - 1.0) <=
          EPS_REL_TOL))
        info->outcome = CF_ACCURACY_LIMIT;
}

/* Where the QPs do not resolve E to 1e-6 (CF_ACCURACY_LIMIT): the
 * checked iterate with the smallest E >= epsilon, moved on the segment to
 * a point that keeps every constraint and has E <= epsilon (the input;
 * with knot reduction the n0 search's least-distance solution, which
 * keeps (13) too) until E = epsilon. Both ends are feasible and the
 * constraints are convex, so every point between is; E along the segment
 * is a quadratic's root. The step then reaches epsilon, within the QPs'
 * resolution of the method's answer, and says so (CF_WARN_INTERPOLATED). */
static void
meet_epsilon(cf_smoother *sm, double epsilon, struct cf_step_info *info)
{
    int n = sm->n;
    const double *ref = sm->y;
    if (sm->n0 > 0)
        ref = sm->hi_ok && cf__fit_keeps_bounds(sm, sm->v_hi) ? sm->v_hi : NULL;
    if (!sm->above_ok || !ref || !(error_of(sm, ref) <= epsilon) ||
        !(sm->above_e <= (1.0 + INTERP_GAP) * epsilon))
        return;
    /* |ref - y + l (v_above - ref)|^2 = n (epsilon / 100)^2 */
    double a = 0.0, b = 0.0, c = 0.0,
           t = n * (epsilon / 100.0) * (epsilon / 100.0);
    for (int i = 0; i < n; i++) {
        double d0 = ref[i] - sm->y[i], d1 = sm->v_above[i] - ref[i];
        a += d1 * d1;
        b += 2.0 * d0 * d1;
        c += d0 * d0;
    }
    c -= t;
    double disc = b * b - 4.0 * a * c;
    if (!(a > 0.0) || !(disc >= 0.0))
        return;
    double l = (-b + sqrt(disc)) / (2.0 * a);
    if (!(l >= 0.0 && l <= 1.0))
        return;
    double *w = sm->v_best; /* its iterate is not needed any more */
    for (int i = 0; i < n; i++)
        w[i] = ref[i] + l * (sm->v_above[i] - ref[i]);
    double e = error_of(sm, w);
    if (!(fabs(e / epsilon - 1.0) <= EPS_REL_TOL) ||
        !cf__fit_keeps_bounds(sm, w))
        return;
    memcpy(sm->v, w, sizeof(double) * (size_t)n);
    sm->best_ok = false;
    info->epsilon_achieved = e;
    record_theta(info, sm->above_s);
    info->outcome = CF_REACHED;
    info->warnings |= CF_WARN_INTERPOLATED;
}

/* An upper bound on E at every rho >= the search's floor, from v = y
 * (full basis: feasible, objective rho F(y) + R(y) = R(y)): the solution
 * has rho F <= R(y), F = sum w (v - y)^2 over the free points, so
 * E <= 100 sqrt(R(y) / (rho n min w)). On a smooth full-precision surface
 * R(y) is near 1e-20 and the bound settles "epsilon too large" before
 * the search (which took 50 QPs of a thousand nearly tight bounds each).
 * HUGE_VAL in a reduced basis (y is not feasible there). */
static double
floor_bound(const cf_smoother *sm)
{
    if (sm->n0 > 0 || sm->basis != &sm->sp)
        return HUGE_VAL;
    int n = sm->n;
    double r = 0.0, wmin = HUGE_VAL;
    for (int k = 0; k < n - 4; k++)
        r += sm->c[k] * sm->c[k];
    for (int i = 0; i < n; i++)
        if (!sm->fixed[i] && sm->w[i] < wmin)
            wmin = sm->w[i];
    if (!(wmin > 0.0) || !isfinite(wmin))
        return HUGE_VAL;
    /* 1 + 1e-6: the rounding of the sums, on the safe side */
    return 100.0 * sqrt(r / (exp(LOG_RHO_MIN) * n * wmin)) * (1.0 + 1e-6);
}

enum cf_status
cf__fit_search_epsilon(cf_smoother *sm, double epsilon,
                       struct cf_step_info *info, struct cf_error *err)
{
    if (sm->n0 > 0) {
        enum cf_status st0 =
            set_reference(sm, sm->hi_ok ? sm->v_hi : sm->y, err);
        if (st0 != CF_OK)
            return st0;
    }
    cf__fit_request_feasible_start(sm, sm->hi_ok ? sm->v_hi : NULL);
    double s = info->rho > 0.0 ? log(info->rho) : 0.0;
    sm->best_ok = sm->above_ok = false;
    sm->best_e = 0.0;
    sm->best_s = s;
    sm->search_tol = EPS_REL_TOL;
    sm->exact_qp = sm->jumped = false;
    double s0 = s, step0 = LN10;
    if (floor_bound(sm) < epsilon) {
        /* even theta -> 0 cannot reach epsilon: one solve at the floor */
        sm->record_best = true;
        double f, e;
        enum cf_status st = eval_log(sm, LOG_RHO_MIN, epsilon, &f, &e, err);
        sm->record_best = false;
        sm->feas_pending = false;
        if (st != CF_OK)
            return st;
        record_theta(info, LOG_RHO_MIN);
        info->epsilon_achieved = e;
        info->outcome = CF_EPSILON_TOO_LARGE;
        cf__fit_keep_promises(sm, info);
        return CF_OK;
    }
    enum cf_status st = relaxed_start(sm, epsilon, &s, info, err);
    if (st != CF_OK)
        return st;
    if (s != s0)
        step0 = 0.0; /* the constrained root is near: search decides */
    sm->record_best = true;
    st = search(sm, epsilon, s, step0, info, err);
    if (st == CF_OK && sm->jumped && info->outcome == CF_ACCURACY_LIMIT &&
        budget_left(sm)) {
        /* once more from where it stopped, every QP solved by the dual
         * stage first: exact and independent of the warm start, so E is
         * continuous in rho again */
        sm->exact_qp = true;
        st = search(sm, epsilon, log(info->rho), 0.01, info, err);
    }
    sm->record_best = false;
    sm->feas_pending = false;
    if (st == CF_OK && info->outcome == CF_ACCURACY_LIMIT)
        meet_epsilon(sm, epsilon, info);
    if (st == CF_OK)
        cf__fit_keep_promises(sm, info);
    return st;
}

void
cf__fit_request_feasible_start(cf_smoother *sm, const double *v)
{
    struct cf__qp *qp = &sm->qp;
    qp->has_feas = 0;
    sm->feas_v = v;
    sm->feas_pending = false;
    if (sm->basis == &sm->sp || (v && sm->ref_on && v == sm->ref_v)) {
        /* x = 0 is v itself: the change of the full basis, or a reduced
         * basis' reference fitted to v */
        memset(qp->bfeas, 0, sizeof(double) * (size_t)sm->basis->n);
        qp->has_feas = 1;
    } else if (v) {
        sm->feas_pending = true;
    }
}

/* The qp's feas_source: the requested point's coefficients, now. */
static void
feasible_start_now(void *ctx)
{
    cf_smoother *sm = ctx;
    struct cf__qp *qp = &sm->qp;
    const struct cf__spline *sp = sm->basis;
    const double *v = sm->feas_v;
    int nv = sp->n;
    if (!sm->feas_pending)
        return;
    sm->feas_pending = false;
    sm->factorizations++;
    /* v lies in this basis' span: the normal equations recover it */
    memset(qp->bfeas, 0, sizeof(double) * (size_t)nv);
    for (int i = 0; i < sm->n; i++)
        for (int j = 0; j < 4 && sp->col_start[i] + j < nv; j++)
            qp->bfeas[sp->col_start[i] + j] += sp->col[4 * i + j] * v[i];
    memcpy(qp->k, sm->p1u, sizeof(double) * LD * (size_t)nv);
    qp->k_valid = 0;
    if (cf__linalg_band_cholesky(nv, CF__QP_KD, qp->k, LD, NULL) != CF_OK ||
        cf__linalg_band_cholesky_solve(nv, CF__QP_KD, qp->k, LD, qp->bfeas,
                                       NULL) != CF_OK)
        return;
    if (sm->ref_on)
        for (int j = 0; j < nv; j++)
            qp->bfeas[j] -= sm->a_ref[j];
    qp->has_feas = 1;
}

/* Weighted jumps A v into out (n - 4 values). */
static enum cf_status
weighted_jumps(cf_smoother *sm, const double *v, double *out,
               struct cf_error *err)
{
    enum cf_status st = cf__spline_interpolate(&sm->sp, v, sm->scratch2, err);
    if (st != CF_OK)
        return st;
    cf__spline_jumps(&sm->sp, sm->scratch2, out);
    for (int r = 0; r < sm->n - 4; r++)
        out[r] *= sm->dw[r];
    return CF_OK;
}

bool
cf__fit_keeps_bounds(cf_smoother *sm, const double *v)
{
    int n = sm->n;
    if (weighted_jumps(sm, v, sm->scratch1, NULL) != CF_OK)
        return false;
    double cs = cf__fit_max_abs(sm->c, n - 4);
    double vs = cf__fit_max_abs(sm->y, n), vv = cf__fit_max_abs(v, n);
    double floor_abs = 1e-9 * cs + BOUND_ROUNDING * (vs > vv ? vs : vv);
    for (int r = 0; r < n - 4; r++) {
        double a = fabs(sm->scratch1[r]);
        bool reduced = sm->n0 > 0 && r + 1 >= sm->n0;
        double bound = reduced ? 0.0 : fabs(sm->c[r]);
        if (!(a <= bound * (1.0 + 1e-9) + floor_abs))
            return false;
    }
    for (int i = 0; sm->order_le >= 0 && i + 1 < n; i++) {
        double sign = i < sm->order_le ? -1.0 : 1.0;
        if (!(sign * (v[i + 1] - v[i]) > 0.0))
            return false;
    }
    for (int i = 0; sm->surf_slope != 0.0 && sm->order_le < 0 && i + 1 < n;
         i++) {
        double dx = sm->xsurf[i + 1] - sm->xsurf[i];
        double dy = sm->y[i + 1] - sm->y[i];
        if (fabs(sm->surf_slope * dy) >= 1e-2 * dx &&
            dx - sm->surf_slope * dy > 0.0 &&
            !(dx - sm->surf_slope * (v[i + 1] - v[i]) > 0.0))
            return false;
    }
    for (int i = 0; sm->surf_slope != 0.0 && sm->order_le < 0 && i < n; i++) {
        double k = sm->surf_slope, xc = sm->xsurf[i] - k * v[i];
        if (i != sm->surf_xc_point &&
            sm->xsurf[i] - k * sm->y[i] > sm->surf_xc_min &&
            !(xc > sm->surf_xc_min))
            return false;
        double x = sm->xsurf[i], r2 = 2.0 * x - x * x;
        if (i > 0 && sm->y[i] * sm->y[i] < r2 && !(v[i] * v[i] < r2))
            return false;
    }
    for (int i = 0; sm->order_le < 0 && sm->gap_sign != 0.0 && i < n; i++)
        if (sm->gap_other[i] > 0.0 &&
            !(sm->gap_sign * (v[i] - sm->y[i]) < sm->gap_other[i]))
            return false;
    /* exact-mode stations (11): the spline through v (its coefficients
     * are in scratch2 now) keeps the value there */
    for (int k = 0; k < sm->n_exact; k++) {
        double fy = 0.0, fv = 0.0;
        cf__spline_eval(&sm->sp, sm->ay, sm->exact_t[k], &fy, NULL, NULL);
        cf__spline_eval(&sm->sp, sm->scratch2, sm->exact_t[k], &fv, NULL, NULL);
        if (!(fabs(fv - fy) <= STATION_ROUNDING * (vs > vv ? vs : vv)))
            return false;
    }
    return true;
}

enum cf_status
cf__fit_roughness(cf_smoother *sm, const double *v, double *s,
                  struct cf_error *err)
{
    enum cf_status st = weighted_jumps(sm, v, sm->scratch1, err);
    if (st != CF_OK)
        return st;
    double sum = 0.0;
    for (int r = 0; r < sm->n - 4; r++)
        sum += sm->scratch1[r] * sm->scratch1[r];
    *s = sum;
    return CF_OK;
}

int
cf__fit_active_bounds(cf_smoother *sm, const double *v)
{
    if (weighted_jumps(sm, v, sm->scratch1, NULL) != CF_OK)
        return 0;
    double cs = cf__fit_max_abs(sm->c, sm->n - 4);
    int count = 0;
    for (int r = 0; r < sm->n - 4; r++) {
        if (sm->n0 > 0 && r + 1 >= sm->n0)
            continue;
        double bound = fabs(sm->c[r]);
        if (fabs(sm->scratch1[r]) >= bound - 1e-9 * bound - 1e-12 * cs)
            count++;
    }
    return count;
}
