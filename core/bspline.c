/*
 * bspline.c - not-a-knot cubic splines in B-spline form.
 *
 * Basis values and derivatives come from the Cox-de Boor recurrence and
 * the derivative formula d/dx N_{j,k} = k (N_{j,k-1}/(tau_{j+k} - tau_j)
 * - N_{j+1,k-1}/(tau_{j+k+1} - tau_{j+1})) (de Boor, A Practical Guide to
 * Splines, ch. IX-X), applied repeatedly down to degree 0 so that third
 * derivatives, constant per knot interval, are exact to rounding. The
 * collocation matrix is totally positive and banded; it is factored once
 * per set of sites with LAPACK's band LU.
 */
#include "bspline_int.h"

#include "linalg.h"

#include <math.h>
#include <string.h>

static size_t
align8(size_t bytes)
{
    return (bytes + 7u) & ~(size_t)7u;
}

size_t
cf__spline_size(int n_max)
{
    size_t n = (size_t)(n_max > 5 ? n_max : 5);
    return align8(sizeof(double) * (n + 4)) + align8(sizeof(int) * n) +
           align8(sizeof(double) * 4 * n) +
           align8(sizeof(double) * CF__SPLINE_LDAB * n) +
           align8(sizeof(int) * n) + align8(sizeof(double) * 5 * n);
}

void
cf__spline_bind(struct cf__spline *sp, void *mem, int n_max)
{
    size_t n = (size_t)(n_max > 5 ? n_max : 5);
    char *p = mem;
    sp->n = sp->ns = 0;
    sp->n_max = n_max;
    sp->knots = (double *)(void *)p;
    p += align8(sizeof(double) * (n + 4));
    sp->col_start = (int *)(void *)p;
    p += align8(sizeof(int) * n);
    sp->col = (double *)(void *)p;
    p += align8(sizeof(double) * 4 * n);
    sp->lu = (double *)(void *)p;
    p += align8(sizeof(double) * CF__SPLINE_LDAB * n);
    sp->ipiv = (int *)(void *)p;
    p += align8(sizeof(int) * n);
    sp->jump = (double *)(void *)p;
}

/* Knot span l with knots[l] <= x < knots[l+1], l in [3, n-1]. */
static int
find_span(const struct cf__spline *sp, double x)
{
    const double *k = sp->knots;
    int lo = 3, hi = sp->n - 1;
    if (x >= k[hi])
        return hi;
    while (hi - lo > 1) {
        int mid = lo + (hi - lo) / 2;
        if (x >= k[mid])
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* The Cox-de Boor triangle on span l at x: val[k][i] = N_{l-k+i,k}(x),
 * i = 0..k, for degrees k = 0..3. */
static void
basis_triangle(const double *kn, int l, double x, double val[4][4])
{
    memset(val, 0, sizeof(double) * 16);
    val[0][0] = 1.0;
    for (int k = 1; k <= 3; k++) {
        for (int i = 0; i <= k; i++) {
            int j = l - k + i;
            double s = 0.0;
            if (i > 0) {
                double den = kn[j + k] - kn[j];
                if (den > 0.0)
                    s += (x - kn[j]) / den * val[k - 1][i - 1];
            }
            if (i < k) {
                double den = kn[j + k + 1] - kn[j + 1];
                if (den > 0.0)
                    s += (kn[j + k + 1] - x) / den * val[k - 1][i];
            }
            val[k][i] = s;
        }
    }
}

/* The four cubic basis values at x (the collocation rows need no
 * derivatives; this skips their propagation). Returns the first basis
 * index. */
static int
basis_values(const struct cf__spline *sp, double x, double v[4])
{
    double lo = sp->knots[0], hi = sp->knots[sp->n + 3];
    x = x < lo ? lo : (x > hi ? hi : x);
    int l = find_span(sp, x);
    double val[4][4];
    basis_triangle(sp->knots, l, x, val);
    for (int j = 0; j < 4; j++)
        v[j] = val[3][j];
    return l - 3;
}

/* Coefficients of derivative r of N_{l-3+jj,3} over the degree 3-r basis
 * functions l-(3-r)..l, from those of derivative r-1 (c, degree k = 4-r,
 * basis j = l - k + i, i = 0..k) into c itself (degree k-1). */
static void
differentiate(const double *kn, int l, int k, double c[5])
{
    double nc[5] = {0};
    for (int i = 0; i <= k; i++) {
        int j = l - k + i;
        if (c[i] == 0.0)
            continue;
        double den1 = kn[j + k] - kn[j];
        double den2 = kn[j + k + 1] - kn[j + 1];
        if (den1 > 0.0 && i - 1 >= 0)
            nc[i - 1] += k * c[i] / den1;
        if (den2 > 0.0 && i <= k - 1)
            nc[i] -= k * c[i] / den2;
    }
    for (int i = 0; i <= k - 1; i++)
        c[i] = nc[i];
    c[k] = 0.0;
}

/* Third derivatives (constant on the span) of the four cubic basis
 * functions on span l: the jump rows need nothing else. */
static void
third_derivatives(const double *kn, int l, double d3[4])
{
    for (int jj = 0; jj < 4; jj++) {
        double c[5] = {0};
        c[jj] = 1.0;
        for (int r = 1; r <= 3; r++)
            differentiate(kn, l, 4 - r, c);
        d3[jj] = c[0] * 1.0; /* times N_{l,0} = 1 on the span */
    }
}

/* Basis derivatives on span l at x: d[k][j] for basis l - 3 + j. */
static void
basis_on_span(const double *kn, int l, double x, double d[4][4])
{
    double val[4][4];
    basis_triangle(kn, l, x, val);
    for (int jj = 0; jj < 4; jj++) {
        /* coefficients of derivative r of N_{l-3+jj,3} over the degree
         * 3-r basis functions l-(3-r)..l, propagated one order at a time */
        double c[5] = {0};
        c[jj] = 1.0; /* index relative to l - 3 at degree 3 */
        d[0][jj] = val[3][jj];
        for (int r = 1; r <= 3; r++) {
            int k = 4 - r; /* order being differentiated is degree k */
            differentiate(kn, l, k, c);
            double s = 0.0;
            for (int i = 0; i <= k - 1; i++)
                s += c[i] * val[k - 1][i];
            d[r][jj] = s;
        }
    }
}

int
cf__spline_basis(const struct cf__spline *sp, double x, double d[4][4])
{
    double lo = sp->knots[0], hi = sp->knots[sp->n + 3];
    if (x < lo)
        x = lo;
    if (x > hi)
        x = hi;
    int l = find_span(sp, x);
    basis_on_span(sp->knots, l, x, d);
    return l - 3;
}

static enum cf_status
check_sites(const double *t, int n, int n_max, struct cf_error *err)
{
    if (n < 5)
        return CF_ERROR(err, CF_EINVAL, "need at least 5 points, got %d", n);
    if (n > n_max)
        return CF_ERROR(err, CF_ELIMIT,
                        "%d points exceed the workspace size %d", n, n_max);
    for (int i = 0; i < n; i++) {
        if (!isfinite(t[i]))
            return CF_ERROR(err, CF_EINVAL, "site %d is not finite", i + 1);
        if (i > 0 && !(t[i] > t[i - 1]))
            return CF_ERROR(err, CF_EINVAL,
                            "sites not strictly increasing at %d", i + 1);
    }
    return CF_OK;
}

/* Jump rows first .. n - 5 (row r: knot r + 4, basis r .. r + 4). */
static void
build_jump_rows_from(struct cf__spline *sp, int first)
{
    int n = sp->n;
    for (int r = first; r < n - 4; r++) {
        int m = r + 4; /* knot index of this interior knot */
        double right[4], left[4];
        third_derivatives(sp->knots, m, right);
        third_derivatives(sp->knots, m - 1, left);
        double *row = sp->jump + 5 * r; /* columns m-4 .. m */
        for (int j = 0; j < 5; j++)
            row[j] = 0.0;
        for (int j = 0; j < 4; j++) {
            row[j + 1] += right[j]; /* basis m-3+j */
            row[j] -= left[j];      /* basis m-4+j */
        }
    }
}

enum cf_status
cf__spline_setup(struct cf__spline *sp, const double *t, int n,
                 struct cf_error *err)
{
    enum cf_status st = check_sites(t, n, sp->n_max, err);
    if (st != CF_OK)
        return st;
    sp->n = sp->ns = n;
    double *k = sp->knots;
    for (int j = 0; j < 4; j++) {
        k[j] = t[0];
        k[n + j] = t[n - 1];
    }
    for (int j = 4; j < n; j++)
        k[j] = t[j - 2];
    const int bw = CF__SPLINE_BAND, ldab = CF__SPLINE_LDAB;
    memset(sp->lu, 0, sizeof(double) * (size_t)ldab * (size_t)n);
    for (int i = 0; i < n; i++) {
        double vals[4];
        int first = basis_values(sp, t[i], vals);
        sp->col_start[i] = first;
        for (int j = 0; j < 4; j++) {
            double v = vals[j];
            sp->col[4 * i + j] = v;
            int c = first + j;
            if (v == 0.0)
                continue;
            if (c - i > bw || i - c > bw)
                return CF_ERROR(err, CF_EINTERNAL,
                                "collocation entry (%d,%d) outside the band", i,
                                c);
            sp->lu[(2 * bw + i - c) + (size_t)c * ldab] = v;
        }
    }
    st = cf__linalg_band_lu(n, bw, bw, sp->lu, ldab, sp->ipiv, err);
    if (st != CF_OK)
        return st;
    build_jump_rows_from(sp, 0);
    return CF_OK;
}

enum cf_status
cf__spline_setup_reduced(struct cf__spline *sp, const struct cf__spline *full,
                         const double *t, int n, int kept, int valid,
                         struct cf_error *err)
{
    if (n < 5 || n > sp->n_max || kept < 0 || kept > n - 4)
        return CF_ERROR(err, CF_EINTERNAL,
                        "reduced basis: %d kept knots of %d sites", kept, n);
    int nc = kept + 4;
    double *k = sp->knots;
    for (int j = 0; j < 4; j++) {
        k[j] = t[0];
        k[nc + j] = t[n - 1];
    }
    for (int j = 4; j < nc; j++)
        k[j] = t[j - 2];
    sp->n = nc;
    sp->ns = n;
    /* basis functions 0 .. kept - 1 have the same knots as in the full
     * basis: rows that only use them are copied from it (or are there
     * already, copied for the previous reduced basis) */
    int same = full && valid > 0 ? (valid < kept ? valid : kept) : 0;
    int i0 = 0;
    while (i0 < n && full && full->col_start[i0] + 3 <= same - 1)
        i0++;
    for (int i = i0; i < n; i++) {
        if (full && full->col_start[i] + 3 <= kept - 1) {
            sp->col_start[i] = full->col_start[i];
            memcpy(sp->col + 4 * i, full->col + 4 * i, 4 * sizeof(double));
            continue;
        }
        sp->col_start[i] = basis_values(sp, t[i], sp->col + 4 * i);
    }
    int copied = full ? kept - 4 : 0; /* jump rows over shared functions */
    int there = same - 4 > 0 ? same - 4 : 0;
    if (copied > there)
        memcpy(sp->jump + 5 * there, full->jump + 5 * there,
               5 * sizeof(double) * (size_t)(copied - there));
    build_jump_rows_from(sp, copied > 0 ? copied : 0);
    return CF_OK;
}

enum cf_status
cf__spline_interpolate(const struct cf__spline *sp, const double *v, double *a,
                       struct cf_error *err)
{
    memcpy(a, v, sizeof(double) * (size_t)sp->n);
    return cf__linalg_band_lu_solve(sp->n, CF__SPLINE_BAND, CF__SPLINE_BAND, 0,
                                    sp->lu, CF__SPLINE_LDAB, sp->ipiv, a, err);
}

void
cf__spline_eval(const struct cf__spline *sp, const double *a, double x,
                double *f, double *f1, double *f2)
{
    double d[4][4];
    int first = cf__spline_basis(sp, x, d);
    double s0 = 0.0, s1 = 0.0, s2 = 0.0;
    for (int j = 0; j < 4; j++) {
        s0 += a[first + j] * d[0][j];
        s1 += a[first + j] * d[1][j];
        s2 += a[first + j] * d[2][j];
    }
    if (f)
        *f = s0;
    if (f1)
        *f1 = s1;
    if (f2)
        *f2 = s2;
}

void
cf__spline_jumps(const struct cf__spline *sp, const double *a, double *jumps)
{
    for (int r = 0; r < sp->n - 4; r++) {
        const double *row = sp->jump + 5 * r;
        double s = 0.0;
        for (int j = 0; j < 5; j++)
            s += row[j] * a[r + j];
        jumps[r] = s;
    }
}

void
cf__spline_values(const struct cf__spline *sp, const double *a, double *v)
{
    for (int i = 0; i < sp->ns; i++) {
        const double *row = sp->col + 4 * i;
        const double *ai = a + sp->col_start[i];
        v[i] =
            row[0] * ai[0] + row[1] * ai[1] + row[2] * ai[2] + row[3] * ai[3];
    }
}
