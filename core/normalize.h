/*
 * normalize.h - brings an airfoil into the frame smoothing works in: LE at
 * (0,0), chord 1, each surface LE to TE with strictly increasing x
 * (method.md 1). Reports the transform, the duplicates removed and the
 * source of every output point. Writes only caller arrays (no allocation);
 * reentrant, no global state.
 */
#ifndef CF_NORMALIZE_H
#define CF_NORMALIZE_H

#include "status.h"

#include <stdbool.h>

/* Fewest points a surface may have, on input and after normalization. */
#define CF_NORMALIZE_MIN_POINTS 5
/* Most points a surface may have on input. */
#define CF_NORMALIZE_MAX_POINTS 10000000

/* Borrowed view of the airfoil as read (Lednicer order, caller's frame):
 * two surfaces, each LE to TE. The LE point is normally shared (upper[0]
 * and lower[0] equal); when the first points differ both are contour
 * points. No ordering in x is assumed. */
struct cf_normalize_input {
    int n_upper;      /* upper points, the LE point included */
    const double *xu; /* upper x, LE to TE */
    const double *yu; /* upper y */
    int n_lower;      /* lower points, the LE point included */
    const double *xl; /* lower x, LE to TE */
    const double *yl; /* lower y */
};

/*
 * The map from the caller's frame to the normalized frame, in this order:
 *   1. translate: (x', y') = (x + dx, y + dy), which moves the LE to (0,0);
 *   2. rotate by angle about the origin (only when rotated is true);
 *   3. scale uniformly by scale = 1 / chord.
 * Steps 2 and 3 are evaluated together from the axis (ax, ay) = M - LE,
 * M the TE midpoint, so that the LE maps to exactly (0,0) and M to exactly
 * x = 1 where arithmetic allows: kept frame xn = x'/chord, yn = y'/chord;
 * rotated xn = (ax x' + ay y')/c2, yn = (ax y' - ay x')/c2,
 * c2 = ax^2 + ay^2 (= chord^2).
 */
struct cf_normalize_transform {
    double dx;     /* translation in x, applied first (minus the LE x) */
    double dy;     /* translation in y, applied first (minus the LE y) */
    double angle;  /* rotation in radians, counter-clockwise; 0 if kept */
    double scale;  /* uniform scale factor applied last, 1 / chord */
    double chord;  /* caller units: ax when kept, |M - LE| when rotated */
    double axis_x; /* ax = x of M + dx (TE midpoint after translation) */
    double axis_y; /* ay = y of M + dy */
    bool rotated;  /* false: the caller's frame was kept, no rotation */
};

/* One normalized surface in caller-provided arrays. A source id src names
 * an input point: src < n_upper is input upper[src], otherwise input
 * lower[src - n_upper]. */
struct cf_normalize_surface {
    double *x; /* [capacity] normalized x, LE to TE, x[0] = 0 */
    double *y; /* [capacity] normalized y, y[0] = 0 */
    int *src;  /* [capacity] source id of each point (see above) */
    int n;     /* points written; 0 on failure */
};

/* What cf_normalize_run fills. The caller sets capacity and the six array
 * pointers (distinct arrays, none aliasing the input); the rest is output. */
struct cf_normalize_result {
    int capacity;                            /* entries per array, >= nu + nl */
    struct cf_normalize_surface upper;       /* upper surface from the LE */
    struct cf_normalize_surface lower;       /* lower surface from the LE */
    struct cf_normalize_transform transform; /* caller -> normalized */
    int le_src;        /* source id of the LE point; -1 on failure */
    int removed_upper; /* exact duplicates dropped from input upper */
    int removed_lower; /* same for input lower (shared LE not counted) */
};

/*
 * Normalizes an airfoil (method.md 1).
 *
 * The contour is reverse(upper) followed by lower, lower[0] left out when
 * it equals upper[0]. Exact consecutive duplicates along it (equal x and y
 * values, so +0 and -0 match) are removed, the first kept. M is the
 * midpoint of the contour ends. First the caller's frame: LE = the point of
 * smallest x (ties: farthest from M, then first on the contour), translate,
 * divide by chord = x distance LE to M; kept when both surfaces split at
 * the LE have >= CF_NORMALIZE_MIN_POINTS points and strictly increasing x.
 * Otherwise LE = the point farthest from M (ties: first), translate, rotate
 * M onto +x, scale to chord 1, and split there. The LE is written as
 * exactly (0,0) on both surfaces; every other point is the forward map of
 * its source point (an already normalized input comes back bit-identical).
 *
 * @param in   the airfoil (borrowed for the call)
 * @param[in,out] res  capacity and arrays set by the caller (borrowed);
 *             on success the surfaces, transform, le_src and duplicate
 *             counts. On failure n = 0, le_src = -1, the transform is NaN
 *             (rotated false) and the array contents are unspecified.
 * @param[out] err  optional; the message names surface and 1-based point
 * @return CF_OK; CF_EINVAL for NULL arguments, a capacity below
 *         n_upper + n_lower, fewer than CF_NORMALIZE_MIN_POINTS points on
 *         a surface (input or result), a NaN or infinite coordinate, a
 *         zero chord (every point at M), a chord whose square is not a
 *         normal double, or x not strictly increasing after normalization
 *         ("lower surface: x not increasing at point 37 after
 *         normalization"); CF_ELIMIT for more than CF_NORMALIZE_MAX_POINTS
 *         points on a surface.
 * Complexity O(n_upper + n_lower) time, no allocation.
 */
enum cf_status cf_normalize_run(const struct cf_normalize_input *in,
                                struct cf_normalize_result *res,
                                struct cf_error *err) CF_WARN_UNUSED;

/*
 * Maps a point from the caller's frame to the normalized frame with the
 * exact formulas given at struct cf_normalize_transform.
 * @param t  a transform filled by a successful cf_normalize_run (borrowed)
 * @param[out] xn, yn  the normalized point
 */
void cf_normalize_forward(const struct cf_normalize_transform *t, double x,
                          double y, double *xn, double *yn);

/*
 * Maps a normalized point back to the caller's frame: the inverse of
 * cf_normalize_forward up to rounding (kept frame x = xn chord - dx;
 * rotated x = (ax xn - ay yn) - dx, y = (ay xn + ax yn) - dy). The LE
 * (0,0) maps back to the input LE exactly. Points a later step did not
 * change should be taken from the input via their source id instead.
 * @param t  a transform filled by a successful cf_normalize_run (borrowed)
 * @param[out] x, y  the point in the caller's frame
 */
void cf_normalize_inverse(const struct cf_normalize_transform *t, double xn,
                          double yn, double *x, double *y);

#endif /* CF_NORMALIZE_H */
