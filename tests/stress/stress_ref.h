/*
 * stress_ref.h - an independent dense reference for the stress checker:
 * the not-a-knot cubic spline by its classical second-derivative system
 * and the dense jump map of method.md 2.2, column by column.
 *
 * Nothing here shares code with core/ (no B-splines, no LAPACK): the
 * second derivatives M_i solve the tridiagonal system of C2 continuity with
 * the two not-a-knot rows eliminated into its first and last rows (de Boor,
 * A Practical Guide to Splines, ch. IV), which keeps it strictly
 * diagonally dominant, so plain Thomas elimination is stable. O(n) per
 * spline, O(n^2) for the dense row maxima. Reentrant; a stress_ref object
 * is used by one thread at a time.
 */
#ifndef CFACS_TESTS_STRESS_REF_H
#define CFACS_TESTS_STRESS_REF_H

#include <stdbool.h>

/* A factorized not-a-knot system for one set of sites (opaque). */
struct stress_ref;

/* Creates the reference for sites t[0..n-1] (strictly increasing, n >= 5;
 * copied). Allocates; free with stress_ref_destroy. NULL when n < 5, the
 * sites are not strictly increasing or memory runs out. O(n). */
struct stress_ref *stress_ref_create(const double *t, int n);

/* Frees ref; NULL is a no-op. */
void stress_ref_destroy(struct stress_ref *ref);

/* Second derivatives m[0..n-1] of the spline through values v. O(n). */
void stress_ref_second(const struct stress_ref *ref, const double *v,
                       double *m);

/* Unweighted third-derivative jumps at knots 3..n-2 (1-based) of the
 * spline through v: jump[r], r = 0..n-5, is row r+1 of J. O(n). */
void stress_ref_jumps(const struct stress_ref *ref, const double *v,
                      double *jump);

/* Row maxima rowmax[r] = max_j |J_rj| and 1-norms rowl1[r] = sum_j |J_rj|
 * of the dense map J from values to jumps, by one spline per unit vector.
 * When keep_from >= 0 the rows r >= keep_from are also stored densely in
 * rows (row-major, (n - 4 - keep_from) x n). O(n^2) time, O(n) memory
 * beyond rows. */
void stress_ref_dense_rows(const struct stress_ref *ref, double *rowmax,
                           double *rowl1, int keep_from, double *rows);

/* Value at s of the spline through v with second derivatives m (from
 * stress_ref_second); s is clamped to [t_1, t_n]. O(log n). */
double stress_ref_eval(const struct stress_ref *ref, const double *v,
                       const double *m, double s);

/* Cholesky solve of the SPD system a x = b (k x k, row-major, a
 * overwritten, b replaced by x). false when a is not numerically positive
 * definite (a pivot below 1e-13 of the largest diagonal). O(k^3). */
bool stress_ref_cholesky_solve(double *a, double *b, int k);

#endif /* CFACS_TESTS_STRESS_REF_H */
