/*
 * airfoil.h - the airfoil as the core sees it, and geometry helpers.
 *
 * Two surfaces, each ordered LE to TE with strictly increasing x, sharing
 * the LE point at index 0, in the normalized frame (LE near (0,0), chord
 * 1). Arrays are borrowed by every function. Also: the spline
 * parameterization exponent abar (paper Eq. 5), thickness of the spline
 * representation at a station and its maximum. Reentrant, no allocation.
 */
#ifndef CF_AIRFOIL_H
#define CF_AIRFOIL_H

#include "status.h"

#include <stdbool.h>
#include <stddef.h>

enum cf_surface {
    CF_UPPER = 0, /* suction side, y >= lower */
    CF_LOWER = 1, /* pressure side */
};

/* Borrowed view of an airfoil. */
struct cf_airfoil {
    int n_upper;      /* points on the upper surface */
    const double *xu; /* upper x, LE to TE */
    const double *yu; /* upper y */
    int n_lower;      /* points on the lower surface */
    const double *xl; /* lower x, LE to TE */
    const double *yl; /* lower y */
};

/* Allocation hooks: malloc/free-like functions and their context. */
struct cf_allocator {
    void *(*alloc)(void *ctx, size_t bytes); /* NULL on failure */
    void (*release)(void *ctx, void *p);     /* NULL-safe */
    void *ctx;                               /* passed to both */
};

/* Checks one surface: n >= 5, finite, x strictly increasing. name is used
 * in the message ("upper"). */
enum cf_status cf_airfoil_check_surface(const double *x, const double *y, int n,
                                        const char *name,
                                        struct cf_error *err) CF_WARN_UNUSED;

/* abar = (1 + alpha)/3, alpha from points 2 and 3 relative to the LE point
 * (Eq. 4-5). Returns false (and *abar = 0.5) when undefined. */
bool cf_airfoil_alpha_bar(const double *x, const double *y, int n,
                          double *abar);

#endif /* CF_AIRFOIL_H */
