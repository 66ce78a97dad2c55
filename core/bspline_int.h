/*
 * bspline_int.h - the not-a-knot cubic spline in B-spline form (internal).
 *
 * For sites t_1 < ... < t_n (n >= 5) the not-a-knot interpolant is the
 * cubic spline with knots t_1 (x4), t_3, ..., t_{n-2}, t_n (x4): n
 * coefficients, n - 4 interior knots. Its collocation matrix B (v = B a) is
 * banded (at most 4 entries per row), and the third-derivative jumps at
 * the interior knots are J a with 5 consecutive entries per row: row r
 * (0-based) is the jump at t_{r+3} (1-based) and touches coefficients
 * r..r+4. All storage is caller-provided (see cf__spline_size); a spline
 * object borrows nothing after setup. Reentrant.
 */
#ifndef CF_BSPLINE_INT_H
#define CF_BSPLINE_INT_H

#include "status.h"

#include <stddef.h>

#define CF__SPLINE_BAND 3 /* kl = ku used for the LU of B */
#define CF__SPLINE_LDAB (3 * CF__SPLINE_BAND + 1)

/* The spline basis for one set of sites. Arrays point into a block the
 * owner allocated with cf__spline_size(n_max) bytes. */
struct cf__spline {
    int n;          /* number of coefficients (= sites when not reduced) */
    int ns;         /* number of sites (collocation rows) */
    int n_max;      /* capacity the arrays were sized for */
    double *knots;  /* n + 4 knots, t_1 x4, t_3..t_{n-2}, t_n x4 */
    int *col_start; /* n: first column of collocation row i */
    double *col;    /* 4n: collocation row i entries, columns start.. */
    double *lu;     /* LAPACK band LU of B, CF__SPLINE_LDAB x n */
    int *ipiv;      /* n pivots of that LU */
    double *jump;   /* 5(n-4): jump row r, columns r..r+4 */
};

/* Bytes of storage cf__spline_bind needs for up to n_max sites. */
size_t cf__spline_size(int n_max);

/* Points the arrays of sp into mem (cf__spline_size(n_max) bytes, aligned
 * for double). */
void cf__spline_bind(struct cf__spline *sp, void *mem, int n_max);

/* Builds knots, collocation rows, the LU of B and the jump rows for sites
 * t[0..n-1]. CF_EINVAL for n < 5, n > n_max, non-finite or non-increasing
 * sites; CF_ENUMERIC if B is singular. O(n). */
enum cf_status cf__spline_setup(struct cf__spline *sp, const double *t, int n,
                                struct cf_error *err) CF_WARN_UNUSED;

/* Builds the reduced basis of the same sites: the not-a-knot knots with
 * all but the first `kept` interior knots removed (t_1 x4, t_3 ..
 * t_{kept+2}, t_n x4; kept + 4 coefficients). Its splines are exactly the
 * interpolants whose jumps at the removed knots vanish, i.e. the knot
 * reduction (13) of method.md 2.4 as a basis rather than as equality rows.
 * Collocation rows (ns = n sites) and kept jump rows are built; there is
 * no LU (B is n x (kept + 4)). Sites must have passed cf__spline_setup;
 * full (the full basis of the same sites, or NULL) lends the rows that
 * only involve the basis functions both share. When sp already holds the
 * reduced basis of the same sites for `valid` kept knots (0: none), the
 * rows it shares with the new one are left as they are. */
enum cf_status cf__spline_setup_reduced(struct cf__spline *sp,
                                        const struct cf__spline *full,
                                        const double *t, int n, int kept,
                                        int valid,
                                        struct cf_error *err) CF_WARN_UNUSED;

/* Interpolates: solves B a = v for the coefficients a (n values). */
enum cf_status cf__spline_interpolate(const struct cf__spline *sp,
                                      const double *v, double *a,
                                      struct cf_error *err) CF_WARN_UNUSED;

/* Basis functions and derivatives at x (clamped into [t_1, t_n]): fills
 * d[k][j] = k-th derivative (k = 0..3) of basis function first + j
 * (j = 0..3) and returns first. */
int cf__spline_basis(const struct cf__spline *sp, double x, double d[4][4]);

/* Value and first two derivatives of sum a_j B_j at x. */
void cf__spline_eval(const struct cf__spline *sp, const double *a, double x,
                     double *f, double *f1, double *f2);

/* The n - 4 raw third-derivative jumps J a. */
void cf__spline_jumps(const struct cf__spline *sp, const double *a,
                      double *jumps);

/* v = B a, the spline values at the ns sites. */
void cf__spline_values(const struct cf__spline *sp, const double *a, double *v);

#endif /* CF_BSPLINE_INT_H */
