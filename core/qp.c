/*
 * qp.c - the QP solver's driver and its last-resort stage.
 *
 * cf__qp_solve runs the active-set stages of active_set.c (primal-dual,
 * then primal from a feasible point) and, only when both fail, the
 * proximal augmented Lagrangian with semismooth Newton below, polished by
 * one more active-set run from the working set its multipliers identify.
 *
 * Outer loop (method of multipliers, Hestenes/Powell; proximal variant of
 * Rockafellar 1976): y_i <- mu_i (z_i - P_i(z_i)), z_i = C_i b + y_i/mu_i,
 * where b minimises the augmented Lagrangian
 *   phi(b) = 1/2 b'Hb + q'b + sigma/2 |b - b_prox|^2
 *            + sum_i mu_i/2 dist(C_i b + y_i/mu_i, [lo_i, hi_i])^2.
 * phi is convex, piecewise quadratic and C^1; its generalised Newton
 * matrix is H + sigma I + sum over rows outside their interval of
 * mu_i C_i'C_i. The step length is exact: phi' along the direction is
 * piecewise linear and nondecreasing, so its root is found by walking the
 * breakpoints in increasing order, popped from a binary heap (O(m) to
 * build, O(log m) per breakpoint crossed, instead of sorting all of them
 * every step). The Newton matrix is refactored only when its row set,
 * the penalties or sigma changed; otherwise the factor in k is reused
 * (same matrix, same result), which is the common case late in an inner
 * solve and across multiplier updates. An inner solve also ends when the
 * iterate stagnates (two steps in a row move b by less than 1e-10 of
 * |b|: with large penalties the gradient test can sit at rounding level
 * while the line search takes ever smaller steps across nearly tied
 * breakpoints); the outer loop then updates the multipliers as usual and
 * its primal test is unchanged. Penalties grow per row (x10) when that
 * row's violation did not shrink by 4. sigma is 0 while H is positive
 * definite and becomes a small proximal term only if a factorization
 * fails. Deterministic: fixed loop order, ties between breakpoints
 * broken by index.
 */
#include "qp_int.h"

#include "linalg.h"

#include <math.h>
#include <string.h>

#define W CF__QP_ROW_WIDTH
#define LD CF__QP_LDAB
#define STAG_REL 1e-10 /* a Newton move below this, relative to |b|, ... */
#define STAG_COUNT 2   /* ... this many times in a row ends an inner solve */

struct event {
    double t; /* breakpoint along the direction */
    int code; /* 2 * row + (0: lower bound, 1: upper bound) */
};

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
    return align8(d * LD * n) * 2 + align8(d * n) * 9 +
           align8(sizeof(int) * m) + align8(d * W * m) + align8(d * m) * 7 +
           align8(sizeof(struct event) * 2 * m) + align8(m) * 2 +
           align8(d * m) + align8(d * k * k) + align8(d * 4 * k) +
           align8(sizeof(int) * k) + align8(k) + align8(sizeof(int) * m) +
           align8(d * m) * 2 + align8(m) + align8(d * n) * 6 +
           align8(d * LD * n) * 2 + align8(d * n * CF__QP_DUAL_UCOLS) +
           align8(sizeof(int) * CF__QP_DUAL_UCOLS) * 2;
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
    qp->hd = take(&p, d * n);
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
    qp->mu = take(&p, d * m);
    qp->cb = take(&p, d * m);
    qp->cd = take(&p, d * m);
    qp->viol = take(&p, d * m);
    qp->events = take(&p, sizeof(struct event) * 2 * m);
    qp->in_k = take(&p, m);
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
    qp->sigma = 0.0;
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
    memset(qp->mu, 0, sizeof(double) * (size_t)m);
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

static double
project(double z, double lo, double hi)
{
    return z < lo ? lo : (z > hi ? hi : z);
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

/* Gradient of phi at b given cb = C b; returns max |g| and, in *gscale,
 * the largest term that entered it (for a relative stopping test). */
static double
gradient(struct cf__qp *qp, double *gscale)
{
    int n = qp->n;
    cf__qp_band_times(qp->h, n, qp->b, qp->g);
    for (int j = 0; j < n; j++) {
        qp->hd[j] = fabs(qp->g[j]) + fabs(qp->q[j]); /* scale record */
        qp->g[j] += qp->q[j] + qp->sigma * (qp->b[j] - qp->bprox[j]);
    }
    for (int i = 0; i < qp->m; i++) {
        double z = qp->cb[i] + qp->y[i] / qp->mu[i];
        double v = z - project(z, qp->lo[i], qp->hi[i]);
        if (v == 0.0)
            continue;
        const double *row = qp->row + W * i;
        int c0 = qp->row_start[i];
        int width = n - c0 < W ? n - c0 : W;
        for (int a = 0; a < width; a++) {
            double term = qp->mu[i] * v * row[a];
            qp->g[c0 + a] += term;
            qp->hd[c0 + a] += fabs(term);
        }
    }
    double gmax = 0.0, hmax = 0.0;
    for (int j = 0; j < n; j++) {
        if (fabs(qp->g[j]) > gmax)
            gmax = fabs(qp->g[j]);
        if (fabs(qp->hd[j]) > hmax)
            hmax = fabs(qp->hd[j]);
    }
    *gscale = hmax;
    return gmax;
}

/* Breakpoint order: by t, ties broken by the row code (deterministic). */
static int
event_less(const struct event *a, const struct event *b)
{
    return a->t < b->t || (a->t == b->t && a->code < b->code);
}

static void
sift_down(struct event *ev, int ne, int i)
{
    for (;;) {
        int l = 2 * i + 1, r = l + 1, s = i;
        if (l < ne && event_less(&ev[l], &ev[s]))
            s = l;
        if (r < ne && event_less(&ev[r], &ev[s]))
            s = r;
        if (s == i)
            return;
        struct event tmp = ev[i];
        ev[i] = ev[s];
        ev[s] = tmp;
        i = s;
    }
}

/* Removes and returns the earliest breakpoint of the heap ev[0..*ne). */
static struct event
heap_pop(struct event *ev, int *ne)
{
    struct event top = ev[0];
    ev[0] = ev[--*ne];
    sift_down(ev, *ne, 0);
    return top;
}

/* Exact minimiser t > 0 of phi(b + t d): root of the piecewise-linear,
 * nondecreasing phi'(t). *crossed counts the breakpoints passed (0: the
 * active set did not change, so a unit step is the exact minimiser). */
static double
line_search(struct cf__qp *qp, int *crossed)
{
    int n = qp->n;
    cf__qp_band_times(qp->h, n, qp->d, qp->hd);
    double slope = 0.0, val = 0.0;
    for (int j = 0; j < n; j++) {
        slope += qp->d[j] * (qp->hd[j] + qp->sigma * qp->d[j]);
        val += qp->d[j] * qp->g[j];
    }
    cf__qp_rows_times(qp, qp->d, qp->cd);
    struct event *ev = qp->events;
    int ne = 0;
    for (int i = 0; i < qp->m; i++) {
        double a = qp->cd[i];
        if (a == 0.0)
            continue;
        double z = qp->cb[i] + qp->y[i] / qp->mu[i];
        double lo = qp->lo[i], hi = qp->hi[i], w = qp->mu[i] * a * a;
        if (lo == hi) { /* an equality is penalised on both sides */
            slope += w;
            continue;
        }
        if (!isfinite(lo) && !isfinite(hi)) /* a row that cannot bind */
            continue;
        if ((z < lo || (z == lo && a < 0.0)) ||
            (z > hi || (z == hi && a > 0.0)))
            slope += w;
        if (a > 0.0) {
            if (z < lo)
                ev[ne++] = (struct event){(lo - z) / a, 2 * i};
            if (z < hi)
                ev[ne++] = (struct event){(hi - z) / a, 2 * i + 1};
        } else {
            if (z > hi)
                ev[ne++] = (struct event){(hi - z) / a, 2 * i + 1};
            if (z > lo)
                ev[ne++] = (struct event){(lo - z) / a, 2 * i};
        }
    }
    *crossed = 0;
    if (val >= 0.0)
        return 0.0;
    /* a binary heap visits the breakpoints in sorted order at O(log m)
     * each: only the few crossed before the root are ever extracted */
    for (int e = ne / 2 - 1; e >= 0; e--)
        sift_down(ev, ne, e);
    double t = 0.0;
    for (int e = 0; ne > 0; e++) {
        if (slope > 0.0) {
            double root = t - val / slope;
            if (root <= ev[0].t)
                return root;
        }
        struct event next = heap_pop(ev, &ne);
        *crossed = e + 1;
        val += slope * (next.t - t);
        t = next.t;
        int i = next.code / 2, upper = next.code % 2;
        double a = qp->cd[i], w = qp->mu[i] * a * a;
        /* crossing a lower bound upwards or an upper bound downwards
         * leaves the penalised region; the other two crossings enter it */
        if ((!upper && a > 0.0) || (upper && a < 0.0))
            slope -= w;
        else
            slope += w;
        if (slope < 0.0)
            slope = 0.0;
    }
    return slope > 0.0 ? t - val / slope : t;
}

/* Newton direction d = -K^-1 g. K = H + sigma I + sum of mu_i C_i'C_i over
 * the equality rows and the rows outside their interval; when that set,
 * the penalties and sigma are those of the factor already in qp->k (the
 * usual case late in an inner solve and across multiplier updates), the
 * factor is reused: the matrix is bit-identical, so is the result. */
static enum cf_status
newton_step(struct cf__qp *qp, double hscale, struct cf__qp_info *info,
            struct cf_error *err)
{
    int n = qp->n;
    int same = qp->k_valid;
    for (int i = 0; i < qp->m; i++) {
        double z = qp->cb[i] + qp->y[i] / qp->mu[i];
        unsigned char in =
            qp->lo[i] == qp->hi[i] || z < qp->lo[i] || z > qp->hi[i];
        if (in != qp->in_k[i]) {
            same = 0;
            qp->in_k[i] = in;
        }
    }
    while (!same) {
        memcpy(qp->k, qp->h, sizeof(double) * LD * (size_t)n);
        for (int j = 0; j < n; j++)
            qp->k[LD * j] += qp->sigma;
        for (int i = 0; i < qp->m; i++)
            if (qp->in_k[i])
                cf__qp_add_row_outer(qp, qp->k, i, qp->mu[i]);
        struct cf_error local;
        cf_error_init(&local);
        info->factorizations++;
        if (cf__linalg_band_cholesky(n, CF__QP_KD, qp->k, LD, &local) ==
            CF_OK) {
            qp->k_valid = 1;
            break;
        }
        qp->k_valid = 0;
        /* H is only semidefinite in floating point: regularise */
        double next = qp->sigma > 0.0 ? qp->sigma * 100.0 : 1e-13 * hscale;
        if (!(next < 1e-2 * hscale) || !isfinite(next))
            return CF_ERROR(err, CF_ENUMERIC,
                            "Newton matrix not positive definite (%s)",
                            local.msg);
        qp->sigma = next;
    }
    for (int j = 0; j < n; j++)
        qp->d[j] = -qp->g[j];
    return cf__linalg_band_cholesky_solve(n, CF__QP_KD, qp->k, LD, qp->d, err);
}

static void
init_penalties(struct cf__qp *qp, const struct cf__qp_settings *s,
               double hscale)
{
    for (int i = 0; i < qp->m; i++) {
        if (qp->mu[i] > 0.0)
            continue;
        const double *row = qp->row + W * i;
        double nrm = 0.0;
        for (int a = 0; a < W; a++)
            nrm += row[a] * row[a];
        qp->mu[i] = s->mu_init * hscale / (nrm > 0.0 ? nrm : 1.0);
    }
}

static double
primal_residual(const struct cf__qp *qp)
{
    double r = 0.0;
    for (int i = 0; i < qp->m; i++) {
        double v = fabs(qp->cb[i] - project(qp->cb[i], qp->lo[i], qp->hi[i]));
        if (v > r)
            r = v;
    }
    return r;
}

/* Inner problem: Newton steps until the gradient of phi is small. */
static enum cf_status
inner_solve(struct cf__qp *qp, const struct cf__qp_settings *s, double hscale,
            double tol, struct cf__qp_info *info, struct cf_error *err)
{
    int stag = 0;
    for (int it = 0; it < s->max_newton; it++) {
        cf__qp_rows_times(qp, qp->b, qp->cb);
        double gscale;
        double gmax = gradient(qp, &gscale);
        if (gmax <= tol || gmax <= 1e-14 * gscale)
            return CF_OK;
        enum cf_status st = newton_step(qp, hscale, info, err);
        if (st != CF_OK)
            return st;
        info->newton++;
        int crossed;
        double t = line_search(qp, &crossed);
        if (!(t > 0.0) || !isfinite(t))
            break;
        double dmax = 0.0, bmax = 0.0;
        for (int j = 0; j < qp->n; j++) {
            qp->b[j] += t * qp->d[j];
            if (fabs(t * qp->d[j]) > dmax)
                dmax = fabs(t * qp->d[j]);
            if (fabs(qp->b[j]) > bmax)
                bmax = fabs(qp->b[j]);
        }
        if (dmax <= STAG_REL * bmax) {
            if (++stag >= STAG_COUNT)
                break;
        } else {
            stag = 0;
        }
        /* a full step inside one quadratic piece is its exact minimiser */
        if (crossed == 0 && fabs(t - 1.0) < 1e-9)
            break;
    }
    cf__qp_rows_times(qp, qp->b, qp->cb);
    return CF_OK;
}

/* The augmented Lagrangian stage: robust, slower, accurate to its
 * tolerances; used when the active-set stage cycles. */
static enum cf_status
alm_solve(struct cf__qp *qp, const struct cf__qp_settings *s, double hscale,
          struct cf__qp_info *info, struct cf_error *err)
{
    int n = qp->n;
    init_penalties(qp, s, hscale);
    qp->sigma = 0.0;
    qp->k_valid = 0; /* H, the rows or their number may have changed */
    double *prev_viol = qp->viol;
    double best = HUGE_VAL;
    int stall = 0;
    for (int outer = 0; outer < s->max_outer; outer++) {
        memcpy(qp->bprox, qp->b, sizeof(double) * (size_t)n);
        enum cf_status st =
            inner_solve(qp, s, hscale, 0.1 * s->eps_dual, info, err);
        if (st != CF_OK)
            return st;
        info->outer = outer + 1;
        for (int i = 0; i < qp->m; i++) {
            double z = qp->cb[i] + qp->y[i] / qp->mu[i];
            qp->y[i] = qp->mu[i] * (z - project(z, qp->lo[i], qp->hi[i]));
        }
        double pr = primal_residual(qp);
        double dr = 0.0;
        for (int j = 0; j < n; j++) {
            double v = fabs(qp->sigma * (qp->b[j] - qp->bprox[j]));
            if (v > dr)
                dr = v;
        }
        info->primal_res = pr;
        info->dual_res = dr + 0.1 * s->eps_dual;
        if (pr <= s->eps_primal && dr <= 0.9 * s->eps_dual)
            return CF_OK;
        if (pr < 0.5 * best) {
            best = pr;
            stall = 0;
        } else if (++stall > 8) {
            int grown = 0;
            for (int i = 0; i < qp->m; i++)
                grown |= qp->mu[i] < s->mu_max * hscale;
            if (!grown) {
                info->outcome = CF__QP_INFEASIBLE;
                return CF_OK;
            }
        }
        for (int i = 0; i < qp->m; i++) {
            double v =
                fabs(qp->cb[i] - project(qp->cb[i], qp->lo[i], qp->hi[i]));
            if (v > s->eps_primal && outer > 0 && v > 0.25 * prev_viol[i] &&
                qp->mu[i] < s->mu_max * hscale) {
                qp->mu[i] *= 10.0;
                qp->k_valid = 0;
            }
            prev_viol[i] = v;
        }
    }
    info->outcome = CF__QP_MAX_ITER;
    return CF_OK;
}

/* The working set the augmented Lagrangian iterate points at: the rows
 * with a nonzero multiplier, on the side of its sign. */
static void
working_set_from_multipliers(struct cf__qp *qp)
{
    for (int i = 0; i < qp->m; i++) {
        if (qp->lo[i] == qp->hi[i])
            qp->act[i] = 2;
        else
            qp->act[i] = qp->y[i] > 0.0 ? 1 : (qp->y[i] < 0.0 ? -1 : 0);
    }
    qp->act_valid = 1;
    if (qp->m > qp->act_m)
        qp->act_m = qp->m;
}

enum cf_status
cf__qp_solve(struct cf__qp *qp, const struct cf__qp_settings *s,
             struct cf__qp_info *info, struct cf_error *err)
{
    int n = qp->n;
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
    }
    if (qp->use_dual == 1 && bounded) {
        st = cf__qp_solve_dual(qp, s, info, &solved, err);
        if (st != CF_OK || solved || info->outcome == CF__QP_INFEASIBLE)
            return st;
    }
    st = cf__qp_solve_active_set(qp, s, info, &solved, err);
    if (st != CF_OK || solved)
        return st;
    if (!qp->use_dual) {
        /* the guesses cycled: the dual method is exact where it applies */
        st = cf__qp_solve_dual(qp, s, info, &solved, err);
        if (st != CF_OK || solved || info->outcome == CF__QP_INFEASIBLE)
            return st;
        if (qp->dual_handoff) {
            /* its working set is close: the primal-dual method again */
            st = cf__qp_solve_active_set(qp, s, info, &solved, err);
            if (st != CF_OK || solved)
                return st;
        }
    }
    if (!qp->has_feas && qp->feas_source)
        qp->feas_source(qp->feas_ctx);
    if (qp->has_feas) {
        int fact0 = info->factorizations, newton0 = info->newton;
        st = cf__qp_solve_primal(qp, s, info, &solved, err);
        if (st != CF_OK)
            return st;
        info->factorizations += fact0;
        info->newton += newton0;
        if (solved)
            return CF_OK;
    }
    struct cf__qp_info alm;
    memset(&alm, 0, sizeof alm);
    st = alm_solve(qp, s, hscale, &alm, err);
    if (st != CF_OK)
        return st;
    int fact = info->factorizations + alm.factorizations;
    int newton = info->newton + alm.newton;
    /* polish: the active-set stage restarted from the working set the
     * multipliers identify; it is exact when it converges, otherwise the
     * augmented Lagrangian result stands */
    memcpy(qp->bprox, qp->b, sizeof(double) * (size_t)n);
    memcpy(qp->viol, qp->y, sizeof(double) * (size_t)qp->m);
    working_set_from_multipliers(qp);
    memset(info, 0, sizeof *info);
    st = cf__qp_solve_active_set(qp, s, info, &solved, err);
    if (st != CF_OK)
        return st;
    fact += info->factorizations;
    newton += info->newton;
    if (!solved) {
        memcpy(qp->b, qp->bprox, sizeof(double) * (size_t)n);
        memcpy(qp->y, qp->viol, sizeof(double) * (size_t)qp->m);
        *info = alm;
    }
    info->factorizations = fact;
    info->newton = newton;
    return CF_OK;
}
