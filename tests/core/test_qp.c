/*
 * test_qp.c - the banded QP solver's stages against each other and
 * against the KKT conditions, on synthetic problems shaped like the CFACS
 * ones: a banded positive definite H, rows of five consecutive entries
 * with bounds lo <= 0 <= hi (b = 0 feasible, every bound with a zero side
 * tight there, as for the jump bounds), a few equality rows (fixed
 * points), linearly dependent duplicates of rows (method.md 2.5), rows
 * without bounds, conflicting equalities, and more active rows than the
 * dual stage holds. The dual stage (Goldfarb-Idnani) and the primal-dual
 * stage must reach the same unique minimiser, and each result must meet
 * the KKT conditions: feasibility, stationarity, multiplier signs and
 * complementarity. The factorization that keeps equal leading columns,
 * and the solve that skips leading zeros, must match the full ones bit
 * for bit.
 */
#include "../check.h"
#include "core/linalg.h"
#include "core/qp_int.h"

#include <stdlib.h>
#include <string.h>

#define LD CF__QP_LDAB
#define WIDTH CF__QP_ROW_WIDTH

static int compared, binding_max; /* comparisons made, most rows bound */

/* Deterministic uniform numbers in [-1, 1). */
static double
lcg(unsigned long long *state)
{
    *state = *state * 6364136223846793005ull + 1442695040888963407ull;
    return (double)(*state >> 11) / 4503599627370496.0 - 1.0;
}

struct problem {
    struct cf__qp qp;
    void *mem;
    int n, m;
};

static void
problem_init(struct problem *p, int n, int m)
{
    p->n = n;
    p->m = m;
    p->mem = calloc(1, cf__qp_size(n, m));
    cf__qp_bind(&p->qp, p->mem, n, m);
    p->qp.n = n;
    p->qp.m = m;
    cf__qp_reset(&p->qp, n, m);
}

static void
problem_clear(struct problem *p)
{
    free(p->mem);
}

/* H = D + sum of 5-wide outer products (positive definite, half-bandwidth
 * 4); q random of scale qs. */
static void
fill_objective(struct problem *p, unsigned long long *st, double qs)
{
    struct cf__qp *qp = &p->qp;
    memset(qp->h, 0, sizeof(double) * LD * (size_t)p->n);
    for (int j = 0; j < p->n; j++)
        qp->h[LD * j] = 0.5 + 0.25 * (1.0 + lcg(st));
    for (int c0 = 0; c0 + WIDTH <= p->n; c0++) {
        double r[WIDTH];
        for (int a = 0; a < WIDTH; a++)
            r[a] = lcg(st);
        for (int a = 0; a < WIDTH; a++)
            for (int b = a; b < WIDTH; b++)
                qp->h[(b - a) + LD * (c0 + a)] += 0.3 * r[a] * r[b];
    }
    for (int j = 0; j < p->n; j++)
        qp->q[j] = qs * lcg(st);
}

/* Row i: five entries from column c0, bounds [lo, hi]. */
static void
set_row(struct problem *p, int i, int c0, const double *e, double lo,
        double hi)
{
    struct cf__qp *qp = &p->qp;
    qp->row_start[i] = c0;
    for (int a = 0; a < WIDTH; a++)
        qp->row[WIDTH * i + a] = e[a];
    qp->lo[i] = lo;
    qp->hi[i] = hi;
}

/* A random 5-wide row at c0. corner: one side tight at b = 0 (as the
 * jump bounds: the original spline sits on a corner of the box), else
 * both sides away from 0. */
static void
jump_like_row(struct problem *p, unsigned long long *st, int i, int c0,
              bool corner)
{
    double e[WIDTH];
    for (int a = 0; a < WIDTH; a++)
        e[a] = lcg(st);
    double width = 0.2 + 0.1 * (1.0 + lcg(st));
    if (!corner)
        set_row(p, i, c0, e, -width, width);
    else if (lcg(st) > 0.0)
        set_row(p, i, c0, e, -width, 0.0);
    else
        set_row(p, i, c0, e, 0.0, width);
}

/* KKT residuals of (b, y) with their scales: max violation, max |Hb + q
 * + C'y|, wrong-signed multipliers and complementarity. */
struct kkt {
    double primal, dual, sign, slack;
};

static struct kkt
kkt_of(const struct cf__qp *qp)
{
    struct kkt k = {0, 0, 0, 0};
    int n = qp->n;
    double *g = calloc((size_t)n, sizeof(double));
    cf__qp_band_times(qp->h, n, qp->b, g);
    for (int j = 0; j < n; j++)
        g[j] += qp->q[j];
    for (int i = 0; i < qp->m; i++) {
        double v = cf__qp_row_value(qp, i, qp->b), y = qp->y[i];
        k.primal = fmax(k.primal, fmax(v - qp->hi[i], qp->lo[i] - v));
        for (int a = 0; a < WIDTH && qp->row_start[i] + a < n; a++)
            g[qp->row_start[i] + a] += y * qp->row[WIDTH * i + a];
        if (qp->lo[i] == qp->hi[i])
            continue;
        /* y > 0 pushes towards hi: it must sit there, and vice versa */
        if (y > 0.0)
            k.slack = fmax(k.slack, y * fabs(qp->hi[i] - v));
        if (y < 0.0)
            k.slack = fmax(k.slack, -y * fabs(v - qp->lo[i]));
        if ((y > 0.0 && !isfinite(qp->hi[i])) ||
            (y < 0.0 && !isfinite(qp->lo[i])))
            k.sign = fmax(k.sign, fabs(y));
    }
    for (int j = 0; j < n; j++)
        k.dual = fmax(k.dual, fabs(g[j]));
    free(g);
    return k;
}

static void
default_settings(struct cf__qp_settings *s)
{
    cf__qp_settings_default(s);
    s->eps_primal = 1e-13;
    s->eps_dual = 1e-11;
}

static void
check_kkt(const char *what, const struct cf__qp *qp)
{
    struct kkt k = kkt_of(qp);
    CHECK(k.primal <= 1e-11, "%s: primal violation %.3g", what, k.primal);
    CHECK(k.dual <= 1e-9, "%s: stationarity %.3g", what, k.dual);
    CHECK(k.sign == 0.0, "%s: multiplier on a missing bound %.3g", what,
          k.sign);
    CHECK(k.slack <= 1e-10, "%s: complementarity %.3g", what, k.slack);
}

/* Builds a CFACS-like problem: jump-like rows on every window, plus
 * extra rows (duplicates, unbounded) per the flags. Small problems put
 * every row on a corner of its box (about half of them bind); larger
 * ones keep the corner rows to the first 20 windows and pull on b at a
 * few spots only, so that a few tens of rows bind, as in the
 * least-distance problems. */
static void
build(struct problem *p, unsigned long long seed, int n, double qs,
      bool duplicates, int n_eq)
{
    unsigned long long st = seed;
    int base = n - WIDTH + 1;
    int m = base + n_eq + (duplicates ? (base + 3) / 4 : 0) + 1;
    problem_init(p, n, m);
    fill_objective(p, &st, qs);
    if (n > 40) {
        for (int j = 0; j < n; j++)
            p->qp.q[j] = 0.0;
        for (int k = 0; k < 3; k++)
            p->qp.q[(int)((0.5 + 0.5 * lcg(&st)) * (n - 1))] = 8.0 * qs;
    }
    int i = 0;
    for (int c0 = 0; c0 < base; c0++)
        jump_like_row(p, &st, i++, c0, n <= 40 || c0 < 20);
    const double e0[WIDTH] = {1, 0, 0, 0, 0};
    for (int k = 0; k < n_eq; k++) /* fixed "points": b_c = 0 */
        set_row(p, i++, k * (n - 1) / (n_eq > 1 ? n_eq - 1 : 1), e0, 0.0, 0.0);
    if (duplicates)
        for (int r = 0; r < base; r += 4) { /* the same functional twice */
            struct cf__qp *qp = &p->qp;
            set_row(p, i++, qp->row_start[r], qp->row + WIDTH * r, qp->lo[r],
                    qp->hi[r]);
        }
    const double e1[WIDTH] = {1, -1, 0.5, 0, 0};
    set_row(p, i++, 0, e1, -HUGE_VAL, HUGE_VAL); /* a row that cannot bind */
    p->qp.m = i;
}

/* Solves with the dual stage, then from cold with the primal-dual stage,
 * and compares. */
static void
compare_stages(const char *what, unsigned long long seed, int n, double qs,
               bool duplicates, int n_eq)
{
    struct problem p;
    build(&p, seed, n, qs, duplicates, n_eq);
    struct cf__qp_settings s;
    default_settings(&s);
    struct cf__qp_info info;
    struct cf_error err;
    cf_error_init(&err);
    memset(&info, 0, sizeof info);
    bool solved = false;
    CHECK(cf__qp_solve_dual(&p.qp, &s, &info, &solved, &err) == CF_OK,
          "%s: dual: %s", what, err.msg);
    CHECK(solved, "%s: dual stage solved it", what);
    CHECK(info.factorizations == 1, "%s: dual stage factored %d times", what,
          info.factorizations);
    check_kkt(what, &p.qp);
    int active = 0;
    for (int i = 0; i < p.qp.m; i++)
        active += p.qp.act[i] == 1 || p.qp.act[i] == -1;
    CHECK(active > 0, "%s: some rows bind (%d)", what, active);
    binding_max = active > binding_max ? active : binding_max;
    double *bd = malloc(sizeof(double) * (size_t)n);
    memcpy(bd, p.qp.b, sizeof(double) * (size_t)n);

    cf__qp_reset(&p.qp, n, p.qp.m);
    memset(&info, 0, sizeof info);
    CHECK(cf__qp_solve_active_set(&p.qp, &s, &info, &solved, &err) == CF_OK,
          "%s: primal-dual: %s", what, err.msg);
    if (solved) {
        compared++;
        double diff = 0.0, scale = 0.0;
        for (int j = 0; j < n; j++) {
            diff = fmax(diff, fabs(bd[j] - p.qp.b[j]));
            scale = fmax(scale, fabs(bd[j]));
        }
        CHECK(diff <= 1e-9 * scale, "%s: stages differ by %.3g (scale %.3g)",
              what, diff, scale);
    }
    /* the interior-point stage from cold: the same minimiser to its
     * accuracy (about 1e-6 where rows are dependent; the polish of qp.c
     * makes it exact), every bound kept, a few dozen iterations */
    cf__qp_reset(&p.qp, n, p.qp.m);
    memset(&info, 0, sizeof info);
    CHECK(cf__qp_solve_interior(&p.qp, &s, &info, &solved, &err) == CF_OK,
          "%s: interior point: %s", what, err.msg);
    CHECK(solved && info.newton <= 60,
          "%s: interior point converged (%d iterations)", what, info.newton);
    {
        double diff = 0.0, scale = 0.0;
        for (int j = 0; j < n; j++) {
            diff = fmax(diff, fabs(bd[j] - p.qp.b[j]));
            scale = fmax(scale, fabs(bd[j]));
        }
        CHECK(diff <= 1e-5 * scale,
              "%s: interior point differs by %.3g (scale %.3g)", what, diff,
              scale);
        CHECK(kkt_of(&p.qp).primal <= 1e-12,
              "%s: interior point keeps the bounds (%.3g)", what,
              kkt_of(&p.qp).primal);
    }
    /* the full driver warm-started from the dual answer agrees at once */
    memcpy(p.qp.b, bd, sizeof(double) * (size_t)n);
    p.qp.use_dual = 1;
    memset(&info, 0, sizeof info);
    CHECK(cf__qp_solve(&p.qp, &s, &info, &err) == CF_OK &&
              info.outcome == CF__QP_SOLVED,
          "%s: driver", what);
    double diff = 0.0;
    for (int j = 0; j < n; j++)
        diff = fmax(diff, fabs(bd[j] - p.qp.b[j]));
    CHECK(diff == 0.0, "%s: the dual stage is deterministic (%.3g)", what,
          diff);
    free(bd);
    problem_clear(&p);
}

/* Conflicting equalities: the dual stage must say it did not solve, and
 * leave the warm start as it was. */
static void
conflict(void)
{
    struct problem p;
    problem_init(&p, 12, 2);
    unsigned long long st = 7;
    fill_objective(&p, &st, 1.0);
    const double e[WIDTH] = {1, 2, 1, 0, 0};
    set_row(&p, 0, 3, e, 1.0, 1.0);
    set_row(&p, 1, 3, e, 2.0, 2.0);
    for (int j = 0; j < 12; j++)
        p.qp.b[j] = 0.125 * j;
    struct cf__qp_settings s;
    default_settings(&s);
    struct cf__qp_info info;
    memset(&info, 0, sizeof info);
    struct cf_error err;
    cf_error_init(&err);
    bool solved = true;
    CHECK(cf__qp_solve_dual(&p.qp, &s, &info, &solved, &err) == CF_OK,
          "conflict: status");
    CHECK(!solved, "conflicting equalities are not solved");
    bool same = true;
    for (int j = 0; j < 12; j++)
        same = same && p.qp.b[j] == 0.125 * j;
    CHECK(same, "conflict: warm start left as it was");
    problem_clear(&p);
}

/* More binding rows than the dual stage holds: it gives up, the driver
 * still solves the problem (primal-dual stage). */
static void
too_many_active(void)
{
    int n = 3 * CF__QP_DUAL_MAX + 20;
    struct problem p;
    problem_init(&p, n, n);
    unsigned long long st = 99;
    fill_objective(&p, &st, 0.0);
    for (int j = 0; j < n; j++)
        p.qp.q[j] = -1.0; /* every b_j wants to grow ... */
    for (int i = 0; i < n; i++) {
        const double e[WIDTH] = {1, 0, 0, 0, 0};
        set_row(&p, i, i, e, -1.0, 1e-3); /* ... and every bound stops it */
    }
    struct cf__qp_settings s;
    default_settings(&s);
    struct cf__qp_info info;
    memset(&info, 0, sizeof info);
    struct cf_error err;
    cf_error_init(&err);
    bool solved = true;
    CHECK(cf__qp_solve_dual(&p.qp, &s, &info, &solved, &err) == CF_OK,
          "too many: status");
    CHECK(!solved, "the dual stage gives up past %d rows", CF__QP_DUAL_MAX);
    p.qp.use_dual = 1;
    memset(&info, 0, sizeof info);
    CHECK(cf__qp_solve(&p.qp, &s, &info, &err) == CF_OK &&
              info.outcome == CF__QP_SOLVED,
          "too many: the driver solves it");
    check_kkt("too many", &p.qp);
    problem_clear(&p);
}

/* cf__qp_factor with its leading columns kept gives the same factor, bit
 * for bit, as a full banded Cholesky: two matrices equal in their first
 * columns (the n0 search's case), factored one after the other. */
static void
factor_reuse(void)
{
    int n = 300;
    struct problem p;
    problem_init(&p, n, 1);
    unsigned long long st = 5;
    fill_objective(&p, &st, 1.0);
    struct cf__qp *qp = &p.qp;
    double *second = malloc(sizeof(double) * LD * n);
    double *full = malloc(sizeof(double) * LD * n);
    struct cf_error err;
    cf_error_init(&err);
    qp->reuse_factor = 1;
    memcpy(qp->k, qp->h, sizeof(double) * LD * n);
    CHECK(cf__qp_factor(qp, &err) == CF_OK, "reuse: first factor");
    /* the second matrix differs from column 240 on, and is 20 smaller */
    memcpy(second, qp->h, sizeof(double) * LD * n);
    for (int j = 240; j < n; j++)
        second[LD * j] += 0.75;
    qp->n = n - 20;
    memcpy(qp->k, second, sizeof(double) * LD * (n - 20));
    CHECK(cf__qp_factor(qp, &err) == CF_OK, "reuse: second factor");
    memcpy(full, second, sizeof(double) * LD * (n - 20));
    CHECK(cf__linalg_band_cholesky(n - 20, CF__QP_KD, full, LD, &err) == CF_OK,
          "reuse: reference factor");
    int differ = 0;
    for (int j = 0; j < n - 20; j++)
        for (int a = 0; a < LD && j + a < n - 20; a++)
            differ += memcmp(&qp->k[a + LD * j], &full[a + LD * j],
                             sizeof(double)) != 0;
    CHECK(differ == 0, "reuse: %d factor entries differ from a full "
                       "factorization", differ);
    free(second);
    free(full);
    problem_clear(&p);
}

/* The penalised solve keeps the forward substitution's leading part
 * from the last one when factor and right-hand side agree there (the n0
 * search's neighbouring problems): the answer must equal that of a solve
 * from scratch bit for bit, and an intervening factorization must not
 * leave the kept part in use. */
static void
penalized_reuse(void)
{
    int n = 300;
    struct problem p, ref;
    problem_init(&p, n, 3);
    problem_init(&ref, n, 3);
    unsigned long long st = 21;
    fill_objective(&p, &st, 1.0);
    double e0[WIDTH] = {1.0, 0.0, 0.0, 0.0, 0.0};
    double e1[WIDTH] = {0.3, -0.7, 0.2, 0.1, 0.4};
    set_row(&p, 0, 0, e0, 0.25, 0.25);      /* an LE fixed point */
    set_row(&p, 1, n - 5, e1, -0.1, -0.1);  /* one near the TE */
    set_row(&p, 2, 100, e1, -1.0, 1.0);     /* not an equality */
    struct cf_error err;
    cf_error_init(&err);
    struct cf__qp *qp = &p.qp, *rq = &ref.qp;
    int differ = 0, failed = 0;
    qp->reuse_factor = 1;
    double *scratch = malloc(sizeof(double) * n);
    for (int round = 0; round < 5; round++) {
        if (round > 0 && round < 4) { /* change the tail: H (and q but in
                                       * round 3) from column 260 */
            for (int j = 260; j < n; j++) {
                qp->h[LD * j] += 0.125 * round;
                qp->q[j] += round < 3 ? 0.0625 : 0.0;
            }
        }
        if (round == 2) { /* another factorization in between */
            memcpy(qp->k, qp->h, sizeof(double) * LD * n);
            failed += cf__qp_factor(qp, &err) != CF_OK;
        }
        if (round == 4) {
            /* H changes near the start, q not; the new penalised matrix is
             * factored just before, so its whole factor counts as kept:
             * the z of round 3 must not be */
            qp->h[LD * 10] += 0.1;
            cf__qp_penalize_equalities(qp, scratch);
            failed += cf__qp_factor(qp, &err) != CF_OK;
        }
        failed += cf__qp_solve_penalized(qp, &err) != CF_OK;
        memcpy(rq->h, qp->h, sizeof(double) * LD * n);
        memcpy(rq->q, qp->q, sizeof(double) * n);
        memcpy(rq->row, qp->row, sizeof(double) * WIDTH * 3);
        memcpy(rq->row_start, qp->row_start, sizeof(int) * 3);
        memcpy(rq->lo, qp->lo, sizeof(double) * 3);
        memcpy(rq->hi, qp->hi, sizeof(double) * 3);
        rq->reuse_factor = 0;
        failed += cf__qp_solve_penalized(rq, &err) != CF_OK;
        differ += memcmp(qp->b, rq->b, sizeof(double) * n) != 0;
    }
    CHECK(failed == 0 && differ == 0,
          "penalized reuse: %d solves failed, %d of 5 differ from a solve "
          "from scratch", failed, differ);
    free(scratch);
    problem_clear(&p);
    problem_clear(&ref);
}

/* The solve for a right-hand side with leading zeros equals the full
 * banded solve bit for bit, for every start from 0 to n; bad arguments
 * are refused. */
static void
solve_from(void)
{
    int n = 200;
    struct problem p;
    problem_init(&p, n, 1);
    unsigned long long st = 9;
    fill_objective(&p, &st, 1.0);
    struct cf_error err;
    cf_error_init(&err);
    double *fac = p.qp.k, *a = malloc(sizeof(double) * n),
           *b = malloc(sizeof(double) * n);
    memcpy(fac, p.qp.h, sizeof(double) * LD * n);
    CHECK(cf__linalg_band_cholesky(n, CF__QP_KD, fac, LD, &err) == CF_OK,
          "solve_from: factor");
    int differ = 0, failed = 0;
    for (int first = 0; first <= n; first += 7) {
        for (int i = 0; i < n; i++)
            a[i] = i < first ? 0.0 : lcg(&st);
        memcpy(b, a, sizeof(double) * n);
        failed += cf__linalg_band_cholesky_solve(n, CF__QP_KD, fac, LD, a,
                                                 &err) != CF_OK;
        failed += cf__linalg_band_cholesky_solve_from(n, CF__QP_KD, fac, LD,
                                                      b, first, &err) != CF_OK;
        differ += memcmp(a, b, sizeof(double) * n) != 0;
    }
    CHECK(failed == 0 && differ == 0,
          "solve_from: %d solves failed, %d differ from the full solve",
          failed, differ);
    CHECK(cf__linalg_band_cholesky_solve_from(n, CF__QP_KD, fac, LD, b,
                                              n + 1, &err) == CF_EINTERNAL,
          "solve_from: a start past n is refused");
    free(a);
    free(b);
    problem_clear(&p);
}

int
main(void)
{
    static const int sizes[] = {12, 40, 103, 400};
    for (int k = 0; k < 4; k++)
        for (unsigned long long seed = 1; seed <= 6; seed++) {
            char what[96];
            int n = sizes[k];
            snprintf(what, sizeof what, "n=%d seed=%llu", n, seed);
            compare_stages(what, seed, n, 1.0, false, 0);
            snprintf(what, sizeof what, "n=%d seed=%llu fixed", n, seed);
            compare_stages(what, seed * 31, n, 1.0, false, 3);
            snprintf(what, sizeof what, "n=%d seed=%llu dependent", n, seed);
            compare_stages(what, seed * 77, n, 1.0, true, 2);
        }
    CHECK(compared >= 36, "the stages were compared on %d of 72 problems",
          compared);
    CHECK(binding_max >= 16, "up to %d rows bound", binding_max);
    conflict();
    too_many_active();
    factor_reuse();
    penalized_reuse();
    solve_from();
    return check_summary("test_qp");
}
