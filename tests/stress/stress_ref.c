/*
 * stress_ref.c - the dense not-a-knot reference (stress_ref.h).
 *
 * With h_i = t_{i+1} - t_i and d_i = (v_{i+1} - v_i)/h_i, C2 continuity at
 * the interior sites gives, for i = 2..n-1 (1-based),
 *   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}),
 * and not-a-knot (no jump of f''' at t_2 and t_{n-1}) gives
 *   M_1 = (1 + h_1/h_2) M_2 - (h_1/h_2) M_3 and the mirror at the end.
 * Substituting those two into the first and last C2 rows leaves a
 * tridiagonal system in M_2..M_{n-1} whose first row is
 *   (3 h_1 + 2 h_2 + h_1^2/h_2) M_2 + (h_2 - h_1^2/h_2) M_3,
 * strictly diagonally dominant like every other row. The jump at knot i
 * is (M_{i+1} - M_i)/h_i - (M_i - M_{i-1})/h_{i-1}.
 */
#include "stress_ref.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

struct stress_ref {
    int n;       /* sites */
    double *t;   /* sites, copied */
    double *h;   /* h[i] = t[i+1] - t[i], n - 1 */
    double *sub; /* tridiagonal rows 1..n-2 (0-based unknowns M[1..n-2]) */
    double *cp;  /* Thomas: modified super-diagonal */
    double *den; /* Thomas: pivots */
    double *rhs; /* work: right-hand side, n */
    double *m;   /* work: second derivatives, n */
    double *e;   /* work: a unit vector, n */
};

void
stress_ref_destroy(struct stress_ref *ref)
{
    if (!ref)
        return;
    free(ref->t);
    free(ref->h);
    free(ref->sub);
    free(ref->cp);
    free(ref->den);
    free(ref->rhs);
    free(ref->m);
    free(ref->e);
    free(ref);
}

/* Fills the tridiagonal rows and factorizes them (Thomas, no pivoting:
 * the system is strictly diagonally dominant). */
static void
factorize(struct stress_ref *ref)
{
    int n = ref->n;
    const double *h = ref->h;
    for (int i = 1; i <= n - 2; i++) {
        double a = h[i - 1], b = 2.0 * (h[i - 1] + h[i]), c = h[i];
        if (i == 1) {
            b = 3.0 * h[0] + 2.0 * h[1] + h[0] * h[0] / h[1];
            c = h[1] - h[0] * h[0] / h[1];
            a = 0.0;
        }
        if (i == n - 2) { /* n >= 5, so never also the first row */
            double g = h[n - 2] / h[n - 3];
            b = 2.0 * h[n - 3] + 3.0 * h[n - 2] + h[n - 2] * g;
            a = h[n - 3] - h[n - 2] * g;
            c = 0.0;
        }
        ref->sub[i] = a;
        double piv = b - (i > 1 ? a * ref->cp[i - 1] : 0.0);
        ref->den[i] = piv;
        ref->cp[i] = c / piv;
    }
}

struct stress_ref *
stress_ref_create(const double *t, int n)
{
    if (n < 5)
        return NULL;
    for (int i = 0; i + 1 < n; i++)
        if (!(t[i + 1] > t[i]))
            return NULL;
    struct stress_ref *ref = calloc(1, sizeof *ref);
    if (!ref)
        return NULL;
    size_t sz = sizeof(double) * (size_t)n;
    ref->n = n;
    ref->t = malloc(sz);
    ref->h = malloc(sz);
    ref->sub = calloc((size_t)n, sizeof(double));
    ref->cp = calloc((size_t)n, sizeof(double));
    ref->den = calloc((size_t)n, sizeof(double));
    ref->rhs = malloc(sz);
    ref->m = malloc(sz);
    ref->e = calloc((size_t)n, sizeof(double));
    if (!ref->t || !ref->h || !ref->sub || !ref->cp || !ref->den || !ref->rhs ||
        !ref->m || !ref->e) {
        stress_ref_destroy(ref);
        return NULL;
    }
    memcpy(ref->t, t, sz);
    for (int i = 0; i + 1 < n; i++)
        ref->h[i] = t[i + 1] - t[i];
    factorize(ref);
    return ref;
}

void
stress_ref_second(const struct stress_ref *ref, const double *v, double *m)
{
    int n = ref->n;
    const double *h = ref->h;
    double *r = ref->rhs;
    for (int i = 1; i <= n - 2; i++) {
        double d1 = (v[i + 1] - v[i]) / h[i], d0 = (v[i] - v[i - 1]) / h[i - 1];
        r[i] = 6.0 * (d1 - d0);
    }
    /* forward sweep, then back substitution */
    m[1] = r[1] / ref->den[1];
    for (int i = 2; i <= n - 2; i++)
        m[i] = (r[i] - ref->sub[i] * m[i - 1]) / ref->den[i];
    for (int i = n - 3; i >= 1; i--)
        m[i] -= ref->cp[i] * m[i + 1];
    double g0 = h[0] / h[1], g1 = h[n - 2] / h[n - 3];
    m[0] = (1.0 + g0) * m[1] - g0 * m[2];
    m[n - 1] = (1.0 + g1) * m[n - 2] - g1 * m[n - 3];
}

/* Jumps from second derivatives. */
static void
jumps_of(const struct stress_ref *ref, const double *m, double *jump)
{
    const double *h = ref->h;
    for (int i = 2; i <= ref->n - 3; i++)
        jump[i - 2] = (m[i + 1] - m[i]) / h[i] - (m[i] - m[i - 1]) / h[i - 1];
}

void
stress_ref_jumps(const struct stress_ref *ref, const double *v, double *jump)
{
    stress_ref_second(ref, v, ref->m);
    jumps_of(ref, ref->m, jump);
}

void
stress_ref_dense_rows(const struct stress_ref *ref, double *rowmax,
                      double *rowl1, int keep_from, double *rows)
{
    int n = ref->n, nr = n - 4;
    double *col = malloc(sizeof(double) * (size_t)(nr > 0 ? nr : 1));
    for (int r = 0; r < nr; r++)
        rowmax[r] = rowl1[r] = 0.0;
    if (!col)
        return;
    for (int j = 0; j < n; j++) {
        ref->e[j] = 1.0;
        stress_ref_jumps(ref, ref->e, col);
        ref->e[j] = 0.0;
        for (int r = 0; r < nr; r++) {
            double a = fabs(col[r]);
            rowmax[r] = a > rowmax[r] ? a : rowmax[r];
            rowl1[r] += a;
            if (keep_from >= 0 && r >= keep_from)
                rows[(size_t)(r - keep_from) * (size_t)n + (size_t)j] = col[r];
        }
    }
    free(col);
}

double
stress_ref_eval(const struct stress_ref *ref, const double *v, const double *m,
                double s)
{
    const double *t = ref->t;
    int n = ref->n, lo = 0, hi = n - 1;
    if (s <= t[0])
        return v[0];
    if (s >= t[n - 1])
        return v[n - 1];
    while (hi - lo > 1) {
        int mid = lo + (hi - lo) / 2;
        if (t[mid] <= s)
            lo = mid;
        else
            hi = mid;
    }
    double h = t[hi] - t[lo], a = (t[hi] - s) / h, b = (s - t[lo]) / h;
    return a * v[lo] + b * v[hi] +
           ((a * a * a - a) * m[lo] + (b * b * b - b) * m[hi]) * h * h / 6.0;
}

bool
stress_ref_cholesky_solve(double *a, double *b, int k)
{
    double dmax = 0.0;
    for (int i = 0; i < k; i++)
        dmax = a[(size_t)i * k + i] > dmax ? a[(size_t)i * k + i] : dmax;
    for (int j = 0; j < k; j++) {
        double *aj = a + (size_t)j * k;
        double d = aj[j];
        for (int p = 0; p < j; p++)
            d -= aj[p] * aj[p];
        if (!(d > 1e-13 * dmax))
            return false;
        d = sqrt(d);
        aj[j] = d;
        for (int i = j + 1; i < k; i++) {
            double *ai = a + (size_t)i * k;
            double s = ai[j];
            for (int p = 0; p < j; p++)
                s -= ai[p] * aj[p];
            ai[j] = s / d;
        }
    }
    for (int i = 0; i < k; i++) { /* L z = b */
        const double *ai = a + (size_t)i * k;
        double s = b[i];
        for (int p = 0; p < i; p++)
            s -= ai[p] * b[p];
        b[i] = s / ai[i];
    }
    for (int i = k - 1; i >= 0; i--) { /* L' x = z */
        double s = b[i];
        for (int p = i + 1; p < k; p++)
            s -= a[(size_t)p * k + i] * b[p];
        b[i] = s / a[(size_t)i * k + i];
    }
    return true;
}
