/*
 * linalg.h - the only door from core/ to LAPACK (internal to core).
 *
 * Thin wrappers over the banded routines the solver needs: symmetric
 * positive definite band Cholesky (dpbtrf/dpbtrs, and BLAS's triangular
 * band solve dtbsv for right-hand sides with leading zeros) and general
 * band LU (dgbtrf/dgbtrs). Storage is LAPACK's column-major band layout; callers
 * own every array. LAPACK's info codes become cf_status values with a
 * message naming the routine and the info value. Reentrant: reference
 * LAPACK keeps no state between calls.
 */
#ifndef CF_LINALG_H
#define CF_LINALG_H

#include "status.h"

/* Cholesky factorization of an n x n SPD band matrix with kd
 * subdiagonals, stored lower ('L') in ab[ldab * n], ldab >= kd + 1:
 * ab[(i - j) + j * ldab] = A(i, j) for j <= i <= min(n - 1, j + kd).
 * Overwrites ab with the factor. O(n kd^2). CF_ENUMERIC when the matrix
 * is not positive definite. */
enum cf_status cf__linalg_band_cholesky(int n, int kd, double *ab, int ldab,
                                        struct cf_error *err) CF_WARN_UNUSED;

/* Solves A x = b in place (b holds x on return) with the factor from
 * cf__linalg_band_cholesky. O(n kd). */
enum cf_status
cf__linalg_band_cholesky_solve(int n, int kd, const double *ab, int ldab,
                               double *b, struct cf_error *err) CF_WARN_UNUSED;

/* As cf__linalg_band_cholesky_solve for a right-hand side that is zero
 * before index first (0 <= first <= n): the forward substitution starts
 * there (its leading part would only produce those zeros), the backward
 * one runs over all of x. Bit for bit the same x; O((n - first) kd) +
 * O(n kd). For the solves with one constraint row (5 nonzeros). */
enum cf_status
cf__linalg_band_cholesky_solve_from(int n, int kd, const double *ab, int ldab,
                                    double *b, int first,
                                    struct cf_error *err) CF_WARN_UNUSED;

/* One triangular half of that solve, in place: L x = b (trans 0) or
 * L' x = b (trans 1), L the factor from cf__linalg_band_cholesky (dtbsv,
 * as dpbtrs uses it). O(n kd). */
void cf__linalg_band_triangular_solve(int n, int kd, const double *ab, int ldab,
                                      int trans, double *x);

/* LU factorization with partial pivoting of an n x n band matrix with kl
 * sub- and ku superdiagonals, in LAPACK dgbtrf layout: ldab >= 2kl+ku+1,
 * A(i, j) stored at ab[(kl + ku + i - j) + j * ldab]. ipiv has n entries.
 * CF_ENUMERIC when the matrix is singular. */
enum cf_status cf__linalg_band_lu(int n, int kl, int ku, double *ab, int ldab,
                                  int *ipiv,
                                  struct cf_error *err) CF_WARN_UNUSED;

/* Solves A x = b (trans = 0) or A^T x = b (trans = 1) in place with the
 * factors from cf__linalg_band_lu. O(n (kl + ku)). */
enum cf_status cf__linalg_band_lu_solve(int n, int kl, int ku, int trans,
                                        const double *ab, int ldab,
                                        const int *ipiv, double *b,
                                        struct cf_error *err) CF_WARN_UNUSED;

#endif /* CF_LINALG_H */
