/*
 * testutil.h - helpers shared by the core tests (header only): loading a
 * real airfoil file, and an independent dense not-a-knot cubic spline used
 * to check the banded core against first principles.
 *
 * The dense spline solves for the second derivatives M_i with the
 * classical tridiagonal conditions (continuity of f') plus the two
 * not-a-knot conditions (continuity of f''' at t_2 and t_{n-1}) by dense
 * Gaussian elimination with partial pivoting: O(n^3), fine for tests.
 * The jump at knot i is (M_{i+1} - M_i)/h_i - (M_i - M_{i-1})/h_{i-1}.
 */
#ifndef CFACS_TESTS_TESTUTIL_H
#define CFACS_TESTS_TESTUTIL_H

#include "api/airfoil_io.h"
#include "core/airfoil.h"
#include "core/normalize.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Solves the dense system a x = b (n x n, row-major) in place; returns 0
 * on success, -1 if singular. */
static inline int
tu_dense_solve(double *a, double *b, int n)
{
    for (int k = 0; k < n; k++) {
        int p = k;
        for (int i = k + 1; i < n; i++)
            if (fabs(a[i * n + k]) > fabs(a[p * n + k]))
                p = i;
        if (a[p * n + k] == 0.0)
            return -1;
        if (p != k) {
            for (int j = 0; j < n; j++) {
                double t = a[k * n + j];
                a[k * n + j] = a[p * n + j];
                a[p * n + j] = t;
            }
            double t = b[k];
            b[k] = b[p];
            b[p] = t;
        }
        for (int i = k + 1; i < n; i++) {
            double f = a[i * n + k] / a[k * n + k];
            if (f == 0.0)
                continue;
            for (int j = k; j < n; j++)
                a[i * n + j] -= f * a[k * n + j];
            b[i] -= f * b[k];
        }
    }
    for (int k = n - 1; k >= 0; k--) {
        double s = b[k];
        for (int j = k + 1; j < n; j++)
            s -= a[k * n + j] * b[j];
        b[k] = s / a[k * n + k];
    }
    return 0;
}

/* Second derivatives m[n] of the not-a-knot interpolant of (t, v). */
static inline int
tu_spline_m(const double *t, const double *v, int n, double *m)
{
    double *a = calloc((size_t)n * n, sizeof(double));
    if (!a)
        return -1;
    for (int i = 1; i < n - 1; i++) {
        double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
        a[i * n + i - 1] = h0 / 6.0;
        a[i * n + i] = (h0 + h1) / 3.0;
        a[i * n + i + 1] = h1 / 6.0;
        m[i] = (v[i + 1] - v[i]) / h1 - (v[i] - v[i - 1]) / h0;
    }
    /* f''' continuous at t_2: (M1-M0)/h0 = (M2-M1)/h1 */
    double h0 = t[1] - t[0], h1 = t[2] - t[1];
    a[0] = -1.0 / h0 - 0.0;
    a[0] = -1.0 / h0;
    a[1] = 1.0 / h0 + 1.0 / h1;
    a[2] = -1.0 / h1;
    m[0] = 0.0;
    double g0 = t[n - 2] - t[n - 3], g1 = t[n - 1] - t[n - 2];
    a[(n - 1) * n + n - 3] = -1.0 / g0;
    a[(n - 1) * n + n - 2] = 1.0 / g0 + 1.0 / g1;
    a[(n - 1) * n + n - 1] = -1.0 / g1;
    m[n - 1] = 0.0;
    int rc = tu_dense_solve(a, m, n);
    free(a);
    return rc;
}

/* Raw third-derivative jumps (n - 4) of the interpolant of (t, v). */
static inline int
tu_jumps(const double *t, const double *v, int n, double *jumps)
{
    double *m = malloc(sizeof(double) * (size_t)n);
    if (!m || tu_spline_m(t, v, n, m) != 0) {
        free(m);
        return -1;
    }
    for (int r = 0; r < n - 4; r++) {
        int i = r + 2; /* 0-based knot t_{r+3} */
        double hl = t[i] - t[i - 1], hr = t[i + 1] - t[i];
        jumps[r] = (m[i + 1] - m[i]) / hr - (m[i] - m[i - 1]) / hl;
    }
    free(m);
    return 0;
}

/* Dense unweighted jump map (n-4) x n, row-major, by unit vectors. */
static inline double *
tu_dense_jump_map(const double *t, int n)
{
    double *map = malloc(sizeof(double) * (size_t)(n - 4) * n);
    double *e = calloc((size_t)n, sizeof(double));
    double *col = malloc(sizeof(double) * (size_t)n);
    if (!map || !e || !col) {
        free(map);
        free(e);
        free(col);
        return NULL;
    }
    for (int j = 0; j < n; j++) {
        e[j] = 1.0;
        if (tu_jumps(t, e, n, col) != 0) {
            free(map);
            map = NULL;
            break;
        }
        for (int r = 0; r < n - 4; r++)
            map[r * n + j] = col[r];
        e[j] = 0.0;
    }
    free(e);
    free(col);
    return map;
}

/* Weighted dense map A (rows scaled to max |entry| 1) from the raw map. */
static inline void
tu_weight_rows(double *map, int n)
{
    for (int r = 0; r < n - 4; r++) {
        double mx = 0.0;
        for (int j = 0; j < n; j++)
            mx = fmax(mx, fabs(map[r * n + j]));
        for (int j = 0; j < n; j++)
            map[r * n + j] /= mx;
    }
}

/* out = A v for a dense (n-4) x n matrix. */
static inline void
tu_apply(const double *a, const double *v, int n, double *out)
{
    for (int r = 0; r < n - 4; r++) {
        double s = 0.0;
        for (int j = 0; j < n; j++)
            s += a[r * n + j] * v[j];
        out[r] = s;
    }
}

/* Loads tests/data/airfoils/NAME; 0 on success. */
static inline int
tu_load(const char *name, struct airfoil_io_data *af)
{
    char path[256];
    snprintf(path, sizeof path, "tests/data/airfoils/%s", name);
    airfoil_io_init(af);
    struct cf_error err;
    cf_error_init(&err);
    return airfoil_io_load(path, AIRFOIL_IO_AUTO, af, &err) == CF_OK ? 0 : -1;
}

/* A normalized airfoil with owned arrays (method.md 1). */
struct tu_airfoil {
    struct cf_normalize_result res; /* arrays and transform */
    struct cf_airfoil view;         /* borrowed view for the core */
    void *block;                    /* owns all arrays */
};

/* Loads tests/data/airfoils/NAME and normalizes it; 0 on success. */
static inline int
tu_load_normalized(const char *name, struct tu_airfoil *out)
{
    struct airfoil_io_data af;
    memset(out, 0, sizeof *out);
    if (tu_load(name, &af) != 0)
        return -1;
    int cap = (int)(af.upper.n + af.lower.n);
    out->block = malloc((sizeof(double) * 4 + sizeof(int) * 2) * (size_t)cap);
    if (!out->block) {
        airfoil_io_clear(&af);
        return -1;
    }
    double *d = out->block;
    out->res.capacity = cap;
    out->res.upper.x = d;
    out->res.upper.y = d + cap;
    out->res.lower.x = d + 2 * cap;
    out->res.lower.y = d + 3 * cap;
    out->res.upper.src = (int *)(void *)(d + 4 * cap);
    out->res.lower.src = out->res.upper.src + cap;
    struct cf_normalize_input in = {(int)af.upper.n, af.upper.x, af.upper.y,
                                    (int)af.lower.n, af.lower.x, af.lower.y};
    struct cf_error err;
    cf_error_init(&err);
    int rc = cf_normalize_run(&in, &out->res, &err) == CF_OK ? 0 : -1;
    airfoil_io_clear(&af);
    out->view = (struct cf_airfoil){out->res.upper.n, out->res.upper.x,
                                    out->res.upper.y, out->res.lower.n,
                                    out->res.lower.x, out->res.lower.y};
    return rc;
}

static inline void
tu_airfoil_free(struct tu_airfoil *a)
{
    free(a->block);
    a->block = NULL;
}

#endif /* CFACS_TESTS_TESTUTIL_H */
