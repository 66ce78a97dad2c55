/*
 * qp.c - the QP solver's storage and driver, and the primitives the stages
 * share (banded products, the factorization that keeps leading columns).
 *
 * cf__qp_solve runs the stages in turn until one finishes: the equality
 * fast path (no inequality rows; when it does not settle, the
 * interior-point stage's regularised block), the dual active-set method
 * (first for the least-distance QPs of the n0 search), the primal-dual
 * active-set method (warm-started: the stage of the epsilon search), the
 * dual method again when its guesses cycle, the primal active-set method
 * from a feasible point, and last the interior-point method of
 * interior_point.c, polished by the primal-dual method from the working
 * set it identifies. No stage gives up with an error: an unfinished QP
 * returns its best iterate with outcome MAX_ITER and its residuals, and
 * the fit layer decides (core/README.md).
 */
#include "qp_int.h"

#include "linalg.h"

#include <math.h>
#include <string.h>

#define W CF__QP_ROW_WIDTH
#define LD CF__QP_LDAB

static size_t
align8(size_t bytes)
{
    return (bytes + 7u) & ~(size_t)7u;
}

/* Working rows the dual stage can hold: independent rows number at most
 * the variables. */
static int
dual_capacity(int n_max)
{
    int k = n_max + 4;
    return k < CF__QP_DUAL_MAX ? k : CF__QP_DUAL_MAX;
}

size_t
cf__qp_size(int n_max, int m_max)
{
    size_t n = (size_t)(n_max > 1 ? n_max : 1);
    size_t m = (size_t)(m_max > 1 ? m_max : 1);
    size_t d = sizeof(double);
    size_t k = (size_t)dual_capacity(n_max);
    return align8(d * LD * n) * 2 + align8(d * n) * 8 +
           align8(sizeof(int) * m) + align8(d * W * m) + align8(d * m) * 5 +
           align8(m) + align8(d * m) + align8(d * k * k) + align8(d * 4 * k) +
           align8(sizeof(int) * k) + align8(k) + align8(sizeof(int) * m) +
           align8(d * m) * 2 + align8(m) + align8(d * n) * 6 +
           align8(d * LD * n) * 2 + align8(d * n * CF__QP_DUAL_UCOLS) +
           align8(sizeof(int) * CF__QP_DUAL_UCOLS) * 2 +
           align8(cf__qp_ipm_size(m_max));
}

static void *
take(char **p, size_t bytes)
{
    void *r = *p;
    *p += align8(bytes);
    return r;
}

void
cf__qp_bind(struct cf__qp *qp, void *mem, int n_max, int m_max)
{
    size_t n = (size_t)(n_max > 1 ? n_max : 1);
    size_t m = (size_t)(m_max > 1 ? m_max : 1);
    size_t d = sizeof(double);
    char *p = mem;
    qp->n_max = n_max;
    qp->m_max = m_max;
    qp->n = qp->m = 0;
    qp->h = take(&p, d * LD * n);
    qp->k = take(&p, d * LD * n);
    qp->q = take(&p, d * n);
    qp->b = take(&p, d * n);
    qp->g = take(&p, d * n);
    qp->d = take(&p, d * n);
    qp->bprox = take(&p, d * n);
    qp->rhs = take(&p, d * n);
    qp->bfeas = take(&p, d * n);
    qp->x = take(&p, d * n);
    qp->has_feas = 0;
    qp->feas_source = NULL;
    qp->feas_ctx = NULL;
    qp->row_start = take(&p, sizeof(int) * m);
    qp->row = take(&p, d * W * m);
    qp->lo = take(&p, d * m);
    qp->hi = take(&p, d * m);
    qp->y = take(&p, d * m);
    qp->cb = take(&p, d * m);
    qp->viol = take(&p, d * m);
    qp->act = take(&p, m);
    qp->pmu = take(&p, d * m);
    size_t k = (size_t)dual_capacity(n_max);
    qp->dual_kmax = (int)k;
    qp->dual_l = take(&p, d * k * k);
    qp->dual_vec = take(&p, d * 4 * k);
    qp->dual_row = take(&p, sizeof(int) * k);
    qp->dual_side = take(&p, k);
    qp->dual_eq = take(&p, sizeof(int) * m);
    qp->dual_ye = take(&p, d * m);
    qp->dual_re = take(&p, d * m);
    qp->dual_mark = take(&p, m);
    qp->dual_x = take(&p, d * n);
    qp->dual_u = take(&p, d * n);
    qp->dual_z = take(&p, d * n);
    qp->dual_w = take(&p, d * n);
    qp->dual_ucap = CF__QP_DUAL_UCOLS;
    qp->dual_handoff = 0;
    qp->dual_upool = take(&p, d * n * CF__QP_DUAL_UCOLS);
    qp->dual_uslot = take(&p, sizeof(int) * CF__QP_DUAL_UCOLS);
    qp->dual_ufree = take(&p, sizeof(int) * CF__QP_DUAL_UCOLS);
    qp->ipm = take(&p, cf__qp_ipm_size(m_max));
    qp->polish = 0;
    qp->kraw = take(&p, d * LD * n);
    qp->kfac = take(&p, d * LD * n);
    qp->kprev_n = 0;
    qp->kept_cols = 0;
    qp->pen_r = take(&p, d * n);
    qp->pen_z = take(&p, d * n);
    qp->pen_n = 0;
    qp->reuse_factor = 0;
    qp->dual_ne = 0;
    qp->use_dual = 0;
    qp->may_be_infeasible = 0;
    qp->act_valid = 0;
    qp->k_valid = 0;
}

void
cf__qp_settings_default(struct cf__qp_settings *s)
{
    s->eps_primal = 1e-12;
    s->eps_dual = 1e-12;
    s->mu_init = 1e4;
    s->mu_max = 1e10;
    s->max_outer = 200;
    s->max_newton = 60;
}

void
cf__qp_reset(struct cf__qp *qp, int n, int m)
{
    n = n < qp->n_max ? n : qp->n_max;
    m = m < qp->m_max ? m : qp->m_max;
    memset(qp->b, 0, sizeof(double) * (size_t)n);
    memset(qp->y, 0, sizeof(double) * (size_t)m);
    qp->act_valid = 0;
    qp->act_m = 0;
}

void
cf__qp_rows_times(const struct cf__qp *qp, const double *b, double *r)
{
    for (int i = 0; i < qp->m; i++)
        r[i] = cf__qp_row_value(qp, i, b);
}

/* out = H x for the symmetric band H. Row i gathers its terms in the
 * order diagonal, H(i, i-4..i-1), H(i+1..i+4, i): the order a column sweep
 * adds them in, so results do not depend on this loop's shape. Interior
 * rows have all nine terms and run unrolled (this product is called
 * about ten times per factorization). */
_Static_assert(LD == 5, "band_times is unrolled for half-bandwidth 4");
void
cf__qp_band_times(const double *h, int n, const double *x, double *out)
{
    for (int i = 0; i < n; i++) {
        const double *c = h + LD * i;
        double s = c[0] * x[i];
        if (i >= 4 && i + 4 < n) {
            s += h[4 + LD * (i - 4)] * x[i - 4];
            s += h[3 + LD * (i - 3)] * x[i - 3];
            s += h[2 + LD * (i - 2)] * x[i - 2];
            s += h[1 + LD * (i - 1)] * x[i - 1];
            s += c[1] * x[i + 1];
            s += c[2] * x[i + 2];
            s += c[3] * x[i + 3];
            s += c[4] * x[i + 4];
        } else {
            for (int k = 4; k >= 1; k--)
                if (i - k >= 0)
                    s += h[k + LD * (i - k)] * x[i - k]; /* H(i, i-k) */
            for (int k = 1; k <= 4 && i + k < n; k++)
                s += c[k] * x[i + k]; /* H(i+k, i) */
        }
        out[i] = s;
    }
}

/* Columns at the start of the band matrices a (n columns) and b (nb)
 * that are equal, entry for entry. */
static int
equal_prefix(const double *a, int n, const double *b, int nb)
{
    int lim = (n < nb ? n : nb) - LD;
    int j = 0;
    while (j < lim && memcmp(a + LD * j, b + LD * j, sizeof(double) * LD) == 0)
        j++;
    return j;
}

enum cf_status
cf__qp_factor(struct cf__qp *qp, struct cf_error *err)
{
    int n = qp->n;
    double *k = qp->k;
    qp->kept_cols = 0;
    qp->pen_n = 0; /* another matrix: the penalised solve's z is stale */
    if (!qp->reuse_factor) {
        qp->kprev_n = 0;
        return cf__linalg_band_cholesky(n, CF__QP_KD, k, LD, err);
    }
    int f = qp->kprev_n > 0 ? equal_prefix(k, n, qp->kraw, qp->kprev_n) : 0;
    if (f < 2 * LD)
        f = 0;
    size_t tail = sizeof(double) * LD * (size_t)(n - f);
    memcpy(qp->kraw + LD * f, k + LD * f, tail);
    qp->kprev_n = 0; /* until the factorization below succeeds */
    if (f > 0) {
        memcpy(k, qp->kfac, sizeof(double) * LD * (size_t)f);
        /* the updates the kept columns p < f make to the entries (i, j),
         * i, j >= f, in the order and form dpbtf2's dsyr applies them */
        for (int j = f; j < f + CF__QP_KD && j < n; j++)
            for (int i = j; i <= j + CF__QP_KD && i < n; i++)
                for (int p = i - CF__QP_KD; p < f; p++)
                    if (p >= 0)
                        k[(i - j) + LD * j] +=
                            k[(i - p) + LD * p] * -k[(j - p) + LD * p];
    }
    enum cf_status st =
        cf__linalg_band_cholesky(n - f, CF__QP_KD, k + LD * f, LD, err);
    if (st != CF_OK)
        return st;
    memcpy(qp->kfac + LD * f, k + LD * f, tail);
    qp->kprev_n = n;
    qp->kept_cols = f;
    return CF_OK;
}

/* Adds w * C_i^T C_i to the band matrix k. */
void
cf__qp_add_row_outer(const struct cf__qp *qp, double *k, int i, double w)
{
    const double *row = qp->row + W * i;
    int c0 = qp->row_start[i];
    int width = qp->n - c0 < W ? qp->n - c0 : W;
    for (int a = 0; a < width; a++) {
        if (row[a] == 0.0)
            continue;
        double wa = w * row[a];
        for (int b = a; b < width; b++)
            k[(b - a) + LD * (c0 + a)] += wa * row[b];
    }
}

/* A stage whose iterate is not finite (a nearly singular working set)
 * leaves nothing to build on: b = 0 again (the change 0, or the
 * reference of a reduced basis) and no warm start, for the next stage. */
static bool
stage_blew_up(struct cf__qp *qp, bool *solved)
{
    for (int j = 0; j < qp->n; j++)
        if (!isfinite(qp->b[j])) {
            memset(qp->b, 0, sizeof(double) * (size_t)qp->n);
            qp->act_valid = 0;
            qp->k_valid = 0;
            *solved = false;
            return true;
        }
    return false;
}

/* The interior-point stage, then the primal-dual active-set stage from
 * the working set it identifies (exact when it converges; otherwise the
 * interior-point solution stands when it met its tolerances). Counts of
 * both go into info. */
static enum cf_status
interior_then_polish(struct cf__qp *qp, const struct cf__qp_settings *s,
                     struct cf__qp_info *info, bool *solved,
                     struct cf_error *err)
{
    int n = qp->n;
    struct cf__qp_info ipm;
    memset(&ipm, 0, sizeof ipm);
    bool ipm_solved = false;
    enum cf_status st = cf__qp_solve_interior(qp, s, &ipm, &ipm_solved, err);
    if (st != CF_OK)
        return st;
    int fact = info->factorizations + ipm.factorizations;
    int newton = info->newton + ipm.newton;
    memcpy(qp->bprox, qp->b, sizeof(double) * (size_t)n);
    memcpy(qp->viol, qp->y, sizeof(double) * (size_t)qp->m);
    memset(info, 0, sizeof *info);
    qp->polish = 1;
    st = cf__qp_solve_active_set(qp, s, info, solved, err);
    qp->polish = 0;
    if (st != CF_OK)
        return st;
    (void)stage_blew_up(qp, solved);
    fact += info->factorizations;
    newton += info->newton;
    if (!*solved) {
        memcpy(qp->b, qp->bprox, sizeof(double) * (size_t)n);
        memcpy(qp->y, qp->viol, sizeof(double) * (size_t)qp->m);
        *info = ipm;
        *solved = ipm_solved;
    }
    info->factorizations = fact;
    info->newton = newton;
    return CF_OK;
}

enum cf_status
cf__qp_solve(struct cf__qp *qp, const struct cf__qp_settings *s,
             struct cf__qp_info *info, struct cf_error *err)
{
    double hscale = cf__qp_diag_max(qp);
    if (!(hscale > 0.0) || !isfinite(hscale))
        return CF_ERROR(err, CF_ENUMERIC,
                        "QP Hessian has no positive diagonal");
    memset(info, 0, sizeof *info);
    bool solved = false;
    enum cf_status st = CF_OK;
    bool bounded = false;
    for (int i = 0; i < qp->m && !bounded; i++)
        bounded = qp->lo[i] != qp->hi[i] &&
                  (isfinite(qp->lo[i]) || isfinite(qp->hi[i]));
    if (!bounded) {
        st = cf__qp_solve_equality(qp, s, info, &solved, err);
        if (st != CF_OK || solved)
            return st;
        /* equality rows only, the refinement did not settle (dependent
         * rows): the interior-point stage's regularised block, no
         * working set to find */
        int fact0 = info->factorizations;
        memset(info, 0, sizeof *info);
        st = cf__qp_solve_interior(qp, s, info, &solved, err);
        info->factorizations += fact0;
        return st;
    }
    if (qp->use_dual == 1 && bounded) {
        st = cf__qp_solve_dual(qp, s, info, &solved, err);
        if (st != CF_OK)
            return st;
        if (!stage_blew_up(qp, &solved) &&
            (solved || info->outcome == CF__QP_INFEASIBLE))
            return st;
    }
    st = cf__qp_solve_active_set(qp, s, info, &solved, err);
    if (st == CF_OK)
        (void)stage_blew_up(qp, &solved);
    if (st != CF_OK || solved)
        return st;
    if (!qp->use_dual) {
        /* the guesses cycled: the dual method is exact where it applies */
        st = cf__qp_solve_dual(qp, s, info, &solved, err);
        if (st == CF_OK && stage_blew_up(qp, &solved))
            qp->dual_handoff = 0;
        else if (st != CF_OK || solved || info->outcome == CF__QP_INFEASIBLE)
            return st;
        if (qp->dual_handoff) {
            /* its working set is close: the primal-dual method again */
            st = cf__qp_solve_active_set(qp, s, info, &solved, err);
            if (st == CF_OK)
                (void)stage_blew_up(qp, &solved);
            if (st != CF_OK || solved)
                return st;
        }
    }
    /* the primal stage, exact from a feasible point: cheap where the
     * guesses only cycled on a few coupled rows */
    if (!qp->has_feas && qp->feas_source)
        qp->feas_source(qp->feas_ctx);
    if (qp->has_feas) {
        int fact0 = info->factorizations, newton0 = info->newton;
        st = cf__qp_solve_primal(qp, s, info, &solved, err);
        if (st != CF_OK)
            return st;
        (void)stage_blew_up(qp, &solved);
        info->factorizations += fact0;
        info->newton += newton0;
        if (solved)
            return CF_OK;
    }
    /* the interior-point stage; its iterate keeps every bound up to its
     * primal residual and stands when not finished (outcome MAX_ITER,
     * the caller judges the residual) */
    return interior_then_polish(qp, s, info, &solved, err);
}
