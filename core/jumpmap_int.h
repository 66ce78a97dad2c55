/*
 * jumpmap_int.h - the row weights of the CFACS smoothness matrix A
 * (internal to core).
 *
 * A = D J B^-1 maps spline values v to weighted third-derivative jumps;
 * D is chosen so that the largest |entry| of each row of the dense map
 * J B^-1 is exactly 1 (paper Eq. 7, method.md 2.2). The dense rows decay
 * geometrically away from the diagonal, so each row maximum is found by a
 * local triangular solve that stops once the entries have decayed below
 * CF__JUMPMAP_DECAY of the largest one: O(n) for all rows together.
 */
#ifndef CF_JUMPMAP_INT_H
#define CF_JUMPMAP_INT_H

#include "bspline_int.h"
#include "status.h"

#include <stddef.h>

/* The forward sweep's neglected tail, below DECAY of the peak, reaches the
 * peak of the backward sweep only through the same geometric decay again:
 * its effect on the maximum is about DECAY^2 relative, 1e-16 here. */
#define CF__JUMPMAP_DECAY 1e-8

/* Bytes of scratch cf__jumpmap_weights needs for up to n_max points. */
size_t cf__jumpmap_scratch_size(int n_max);

/* Fills weight[r] = 1 / max_j |(J B^-1)_{r j}| for the n - 4 rows of the
 * spline's jump map, using scratch (cf__jumpmap_scratch_size bytes).
 * CF_ENUMERIC if a row is identically zero or the elimination breaks down. */
enum cf_status cf__jumpmap_weights(const struct cf__spline *sp, void *scratch,
                                   double *weight,
                                   struct cf_error *err) CF_WARN_UNUSED;

#endif /* CF_JUMPMAP_INT_H */
