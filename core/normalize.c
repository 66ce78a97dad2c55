/*
 * normalize.c - airfoil normalization (method.md 1): duplicate removal,
 * the caller's-frame attempt, the rotated fallback and the re-split of the
 * contour at the chosen LE. The contour is held as source ids in the
 * caller's lower.src array, so nothing is allocated.
 */
#include "normalize.h"

#include <math.h>
#include <stddef.h>

/* Why a split of the contour at a candidate LE is unusable. */
enum fault_kind {
    FAULT_NONE = 0,       /* the split is usable */
    FAULT_FEW_POINTS,     /* a surface has fewer than the minimum points */
    FAULT_NOT_INCREASING, /* x[j] <= x[j-1] on a surface */
    FAULT_NOT_FINITE,     /* a normalized coordinate overflowed */
};

/* The first fault found on a split, for the error message. */
struct split_fault {
    enum fault_kind kind; /* what went wrong */
    int surface;          /* 0 upper, 1 lower */
    int point;            /* 1-based point on that surface, or its count */
};

static const char *const surface_names[2] = {"upper", "lower"};

/* Coordinates of the input point with source id `id` (see normalize.h). */
static void
source_point(const struct cf_normalize_input *in, int id, double *x, double *y)
{
    if (id < in->n_upper) {
        *x = in->xu[id];
        *y = in->yu[id];
    } else {
        *x = in->xl[id - in->n_upper];
        *y = in->yl[id - in->n_upper];
    }
}

/* Value equality of two input points, so +0 and -0 count as the same. */
static bool
same_point(const struct cf_normalize_input *in, int a, int b)
{
    double xa, ya, xb, yb;
    source_point(in, a, &xa, &ya);
    source_point(in, b, &xb, &yb);
    return xa == xb && ya == yb;
}

static double
dist2(double x, double y, double mx, double my)
{
    return (x - mx) * (x - mx) + (y - my) * (y - my);
}

/* Leaves res in its documented failure state. */
static void
reset_result(struct cf_normalize_result *res)
{
    res->upper.n = 0;
    res->lower.n = 0;
    res->transform.dx = res->transform.dy = NAN;
    res->transform.angle = res->transform.scale = NAN;
    res->transform.chord = NAN;
    res->transform.axis_x = res->transform.axis_y = NAN;
    res->transform.rotated = false;
    res->le_src = -1;
    res->removed_upper = 0;
    res->removed_lower = 0;
}

static enum cf_status
check_surface(const double *x, const double *y, int n, int s,
              struct cf_error *err)
{
    if (n < CF_NORMALIZE_MIN_POINTS)
        return CF_ERROR(err, CF_EINVAL,
                        "%s surface: %d points (at least %d needed)",
                        surface_names[s], n, CF_NORMALIZE_MIN_POINTS);
    if (n > CF_NORMALIZE_MAX_POINTS)
        return CF_ERROR(err, CF_ELIMIT, "%s surface: %d points (at most %d)",
                        surface_names[s], n, CF_NORMALIZE_MAX_POINTS);
    for (int i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(y[i]))
            return CF_ERROR(err, CF_EINVAL,
                            "%s surface: point %d is not finite (x = %g, "
                            "y = %g)",
                            surface_names[s], i + 1, x[i], y[i]);
    }
    return CF_OK;
}

static enum cf_status
check_args(const struct cf_normalize_input *in, struct cf_normalize_result *res,
           struct cf_error *err)
{
    if (!res)
        return CF_ERROR(err, CF_EINVAL, "result is NULL");
    reset_result(res);
    if (!in || !in->xu || !in->yu || !in->xl || !in->yl)
        return CF_ERROR(err, CF_EINVAL, "input or an input array is NULL");
    if (!res->upper.x || !res->upper.y || !res->upper.src || !res->lower.x ||
        !res->lower.y || !res->lower.src)
        return CF_ERROR(err, CF_EINVAL, "a result array is NULL");
    enum cf_status st = check_surface(in->xu, in->yu, in->n_upper, 0, err);
    if (st != CF_OK)
        return st;
    st = check_surface(in->xl, in->yl, in->n_lower, 1, err);
    if (st != CF_OK)
        return st;
    /* both counts are <= CF_NORMALIZE_MAX_POINTS, so the sum fits an int */
    if (res->capacity < in->n_upper + in->n_lower)
        return CF_ERROR(err, CF_EINVAL,
                        "result capacity %d < n_upper + n_lower = %d",
                        res->capacity, in->n_upper + in->n_lower);
    return CF_OK;
}

/*
 * Writes the contour reverse(upper) + lower as source ids into ids,
 * dropping every point equal to the last one kept; returns its length. A
 * dropped lower[0] equals upper[0] (the last kept point always has
 * upper[0]'s value then): that is the shared LE, not a duplicate.
 */
static int
build_contour(const struct cf_normalize_input *in, int *ids, int *removed_u,
              int *removed_l)
{
    int n = 0;
    *removed_u = 0;
    *removed_l = 0;
    for (int i = in->n_upper - 1; i >= 0; i--) {
        if (n > 0 && same_point(in, i, ids[n - 1])) {
            (*removed_u)++;
            continue;
        }
        ids[n++] = i;
    }
    for (int j = 0; j < in->n_lower; j++) {
        int id = in->n_upper + j;
        if (same_point(in, id, ids[n - 1])) {
            if (j > 0)
                (*removed_l)++;
            continue;
        }
        ids[n++] = id;
    }
    return n;
}

/* Caller's-frame LE: smallest x, ties farthest from M, then first. */
static int
le_smallest_x(const struct cf_normalize_input *in, const int *ids, int n,
              double mx, double my)
{
    int best = 0;
    double bx, by;
    source_point(in, ids[0], &bx, &by);
    double bd = dist2(bx, by, mx, my);
    for (int k = 1; k < n; k++) {
        double x, y;
        source_point(in, ids[k], &x, &y);
        double d = dist2(x, y, mx, my);
        if (x < bx || (x == bx && d > bd)) {
            best = k;
            bx = x;
            bd = d;
        }
    }
    return best;
}

/* Rotated-frame LE: farthest from M, ties the first on the contour. */
static int
le_farthest(const struct cf_normalize_input *in, const int *ids, int n,
            double mx, double my)
{
    int best = 0;
    double bd = -1.0;
    for (int k = 0; k < n; k++) {
        double x, y;
        source_point(in, ids[k], &x, &y);
        double d = dist2(x, y, mx, my);
        if (d > bd) {
            best = k;
            bd = d;
        }
    }
    return best;
}

/* Translation to the LE and the axis M - LE, shared by both frames. The
 * translation is the exact negation of the LE, so the LE lands on +0. */
static void
set_translation(struct cf_normalize_transform *t, double lex, double ley,
                double mx, double my)
{
    t->dx = -lex;
    t->dy = -ley;
    t->axis_x = mx + t->dx;
    t->axis_y = my + t->dy;
}

/* The caller's frame: usable only with a positive, normal x chord. */
static bool
kept_frame(struct cf_normalize_transform *t, double lex, double ley, double mx,
           double my)
{
    set_translation(t, lex, ley, mx, my);
    t->angle = 0.0;
    t->chord = t->axis_x;
    t->scale = 1.0 / t->chord;
    t->rotated = false;
    return t->chord > 0.0 && isnormal(t->chord);
}

static enum cf_status
rotated_frame(struct cf_normalize_transform *t, double lex, double ley,
              double mx, double my, struct cf_error *err)
{
    set_translation(t, lex, ley, mx, my);
    double ax = t->axis_x, ay = t->axis_y;
    double c2 = ax * ax + ay * ay;
    if (ax == 0.0 && ay == 0.0)
        return CF_ERROR(err, CF_EINVAL,
                        "zero chord: every point lies at the TE midpoint "
                        "(%g, %g)",
                        mx, my);
    if (!isnormal(c2))
        return CF_ERROR(err, CF_EINVAL,
                        "chord out of range: squared chord %g is not a "
                        "normal double",
                        c2);
    t->chord = sqrt(c2);
    t->scale = 1.0 / t->chord;
    t->angle = -atan2(ay, ax);
    t->rotated = true;
    return CF_OK;
}

void
cf_normalize_forward(const struct cf_normalize_transform *t, double x, double y,
                     double *xn, double *yn)
{
    double xp = x + t->dx, yp = y + t->dy;
    if (!t->rotated) {
        /* division, not multiplication by scale: M lands on exactly 1 */
        *xn = xp / t->chord;
        *yn = yp / t->chord;
        return;
    }
    double ax = t->axis_x, ay = t->axis_y;
    double c2 = ax * ax + ay * ay;
    *xn = (ax * xp + ay * yp) / c2;
    *yn = (ax * yp - ay * xp) / c2;
}

void
cf_normalize_inverse(const struct cf_normalize_transform *t, double xn,
                     double yn, double *x, double *y)
{
    if (!t->rotated) {
        *x = xn * t->chord - t->dx;
        *y = yn * t->chord - t->dy;
        return;
    }
    double ax = t->axis_x, ay = t->axis_y;
    *x = (ax * xn - ay * yn) - t->dx;
    *y = (ay * xn + ax * yn) - t->dy;
}

/* Source id of point j (0 = LE) of surface s when the contour is split at
 * k: the upper surface runs back along the contour, the lower forward. */
static int
split_id(const int *ids, int k, int s, int j)
{
    return s == 0 ? ids[k - j] : ids[k + j];
}

/* Checks one surface of the split at k in frame t; false with *f set. */
static bool
surface_is_valid(const struct cf_normalize_input *in, const int *ids, int len,
                 int k, int s, const struct cf_normalize_transform *t,
                 struct split_fault *f)
{
    f->surface = s;
    if (len < CF_NORMALIZE_MIN_POINTS) {
        f->kind = FAULT_FEW_POINTS;
        f->point = len;
        return false;
    }
    double prev = 0.0; /* the LE maps to x = 0 */
    for (int j = 1; j < len; j++) {
        double x, y, xn, yn;
        source_point(in, split_id(ids, k, s, j), &x, &y);
        cf_normalize_forward(t, x, y, &xn, &yn);
        f->point = j + 1;
        if (!isfinite(xn) || !isfinite(yn)) {
            f->kind = FAULT_NOT_FINITE;
            return false;
        }
        if (!(xn > prev)) {
            f->kind = FAULT_NOT_INCREASING;
            return false;
        }
        prev = xn;
    }
    f->kind = FAULT_NONE;
    return true;
}

static bool
split_is_valid(const struct cf_normalize_input *in, const int *ids, int n,
               int k, const struct cf_normalize_transform *t,
               struct split_fault *f)
{
    return surface_is_valid(in, ids, k + 1, k, 0, t, f) &&
           surface_is_valid(in, ids, n - k, k, 1, t, f);
}

static enum cf_status
report_fault(const struct split_fault *f, struct cf_error *err)
{
    const char *name = surface_names[f->surface];
    switch (f->kind) {
    case FAULT_FEW_POINTS:
        return CF_ERROR(err, CF_EINVAL,
                        "%s surface: %d points after normalization (at "
                        "least %d needed)",
                        name, f->point, CF_NORMALIZE_MIN_POINTS);
    case FAULT_NOT_FINITE:
        return CF_ERROR(err, CF_EINVAL,
                        "%s surface: point %d not finite after "
                        "normalization",
                        name, f->point);
    case FAULT_NOT_INCREASING:
        return CF_ERROR(err, CF_EINVAL,
                        "%s surface: x not increasing at point %d after "
                        "normalization",
                        name, f->point);
    case FAULT_NONE:
        break;
    }
    return CF_ERROR(err, CF_EINTERNAL, "split fault without a kind");
}

/* Writes the split at k. ids aliases res->lower.src: the upper surface is
 * written first (it reads ids[0..k]); the lower one then moves ids[k+j] to
 * index j <= k+j in increasing j, reading every entry before it is
 * overwritten. */
static void
write_split(const struct cf_normalize_input *in, int *ids, int n, int k,
            const struct cf_normalize_transform *t,
            struct cf_normalize_result *res)
{
    struct cf_normalize_surface *up = &res->upper, *lo = &res->lower;
    for (int j = 0; j <= k; j++) {
        double x, y;
        up->src[j] = ids[k - j];
        source_point(in, up->src[j], &x, &y);
        cf_normalize_forward(t, x, y, &up->x[j], &up->y[j]);
    }
    for (int j = 0; j < n - k; j++) {
        double x, y;
        lo->src[j] = ids[k + j];
        source_point(in, lo->src[j], &x, &y);
        cf_normalize_forward(t, x, y, &lo->x[j], &lo->y[j]);
    }
    /* (0,0) by construction; set it so a rotation cannot leave a -0 */
    up->x[0] = up->y[0] = lo->x[0] = lo->y[0] = 0.0;
    up->n = k + 1;
    lo->n = n - k;
}

/* M, the midpoint of the contour ends (the two TE points). Halves first:
 * no overflow, and exact unless the halves are subnormal. */
static void
te_midpoint(const struct cf_normalize_input *in, const int *ids, int n,
            double *mx, double *my)
{
    double x0, y0, x1, y1;
    source_point(in, ids[0], &x0, &y0);
    source_point(in, ids[n - 1], &x1, &y1);
    *mx = 0.5 * x0 + 0.5 * x1;
    *my = 0.5 * y0 + 0.5 * y1;
}

/* method.md 1: the caller's frame when its split works, else the rotated
 * frame at the point farthest from M. Sets *t and the LE contour index. */
static enum cf_status
choose_frame(const struct cf_normalize_input *in, const int *ids, int n,
             struct cf_normalize_transform *t, int *le, struct cf_error *err)
{
    double mx, my, lex, ley;
    struct split_fault f;
    te_midpoint(in, ids, n, &mx, &my);
    int k = le_smallest_x(in, ids, n, mx, my);
    source_point(in, ids[k], &lex, &ley);
    if (!kept_frame(t, lex, ley, mx, my) ||
        !split_is_valid(in, ids, n, k, t, &f)) {
        k = le_farthest(in, ids, n, mx, my);
        source_point(in, ids[k], &lex, &ley);
        enum cf_status st = rotated_frame(t, lex, ley, mx, my, err);
        if (st != CF_OK)
            return st;
        if (!split_is_valid(in, ids, n, k, t, &f))
            return report_fault(&f, err);
    }
    *le = k;
    return CF_OK;
}

enum cf_status
cf_normalize_run(const struct cf_normalize_input *in,
                 struct cf_normalize_result *res, struct cf_error *err)
{
    enum cf_status st = check_args(in, res, err);
    if (st != CF_OK)
        return st;
    int *ids = res->lower.src; /* contour scratch, see write_split */
    int removed_u, removed_l, k = 0;
    int n = build_contour(in, ids, &removed_u, &removed_l);
    struct cf_normalize_transform t;
    st = choose_frame(in, ids, n, &t, &k, err);
    if (st != CF_OK)
        return st;
    res->le_src = ids[k]; /* before write_split reuses ids */
    write_split(in, ids, n, k, &t, res);
    res->transform = t;
    res->removed_upper = removed_u;
    res->removed_lower = removed_l;
    return CF_OK;
}
