/*
 * summary.c - airfoil geometry summary (see summary.h).
 *
 * Why cubic rather than linear interpolation: the maximum thickness of a
 * smooth airfoil lies between nodes, and the two surfaces rarely share x
 * values, so linear interpolation under-reads t(x) by O(h^2 t'') between
 * nodes. A local cubic Hermite interpolant with Bessel slopes (de Boor,
 * "A Practical Guide to Splines", ch. IV; the slope of the parabola
 * through three neighbouring nodes) brings that to O(h^3) without a
 * global solve, so no workspace is needed. It is not shape-preserving
 * (it may overshoot at sharp corners), which does not matter for smooth
 * surfaces and cannot create a maximum far from a node maximum, because
 * the search is started from the best node.
 */
#include "summary.h"

#include "core/curvature.h"

#include <math.h>
#include <stdbool.h>

/* Golden-section stopping rule: bracket width below this times (1 + |x|),
 * or this many iterations (0.618^200 is far below the width rule). */
#define SUMMARY_GOLDEN_TOL 1e-12
#define SUMMARY_GOLDEN_MAX_ITER 200

/* One surface as seen by the interpolant. */
struct curve {
    const double *x; /* strictly increasing */
    const double *y; /* ordinates */
    int n;           /* points, >= 2 */
};

/* The slope at node i: from the parabola through nodes i-1, i, i+1 (at the
 * ends, through the three end nodes); the secant when n == 2. */
static double
node_slope(const struct curve *c, int i)
{
    const double *x = c->x, *y = c->y;
    int n = c->n;
    int k = i == 0 ? 1 : (i == n - 1 ? n - 2 : i); /* middle of the three */
    double h0, h1, s0, s1;

    if (n == 2)
        return (y[1] - y[0]) / (x[1] - x[0]);
    h0 = x[k] - x[k - 1];
    h1 = x[k + 1] - x[k];
    s0 = (y[k] - y[k - 1]) / h0;
    s1 = (y[k + 1] - y[k]) / h1;
    if (i == 0)
        return ((2.0 * h0 + h1) * s0 - h0 * s1) / (h0 + h1);
    if (i == n - 1)
        return ((2.0 * h1 + h0) * s1 - h1 * s0) / (h0 + h1);
    return (h1 * s0 + h0 * s1) / (h0 + h1);
}

/* The interpolant at xq, x[0] <= xq <= x[n-1]; O(log n). */
static double
curve_eval(const struct curve *c, double xq)
{
    int lo = 0, hi = c->n - 1;
    double h, t, u;

    while (hi - lo > 1) { /* x[lo] <= xq <= x[hi] */
        int mid = lo + (hi - lo) / 2;
        if (c->x[mid] <= xq)
            lo = mid;
        else
            hi = mid;
    }
    h = c->x[hi] - c->x[lo];
    t = (xq - c->x[lo]) / h;
    u = 1.0 - t;
    /* cubic Hermite basis (1+2t)u^2, t u^2 h, t^2 (3-2t), -t^2 u h */
    return (1.0 + 2.0 * t) * u * u * c->y[lo] +
           t * u * u * h * node_slope(c, lo) +
           t * t * (3.0 - 2.0 * t) * c->y[hi] -
           t * t * u * h * node_slope(c, hi);
}

/* t(x) (camber false) or c(x) (camber true), times sign. */
struct profile {
    struct curve upper; /* upper surface */
    struct curve lower; /* lower surface */
    bool camber;        /* evaluate the mean line instead of thickness */
    double sign;        /* +1 or -1: the search maximizes sign * value */
};

static double
profile_eval(const struct profile *p, double x)
{
    double yu = curve_eval(&p->upper, x), yl = curve_eval(&p->lower, x);

    return p->sign * (p->camber ? 0.5 * (yu + yl) : yu - yl);
}

/* Golden-section search for the maximum of profile_eval on [a, b]
 * (Press et al., Numerical Recipes, 3rd ed., 10.2). */
static double
golden_max(const struct profile *p, double a, double b, double *fmax)
{
    const double r = 0.6180339887498949; /* (sqrt(5) - 1) / 2 */
    double x1 = b - r * (b - a), x2 = a + r * (b - a);
    double f1 = profile_eval(p, x1), f2 = profile_eval(p, x2);

    for (int it = 0; it < SUMMARY_GOLDEN_MAX_ITER; it++) {
        if (b - a <= SUMMARY_GOLDEN_TOL * (1.0 + fabs(a)))
            break;
        if (f1 >= f2) { /* the maximum is in [a, x2] */
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - r * (b - a);
            f1 = profile_eval(p, x1);
        } else { /* in [x1, b] */
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + r * (b - a);
            f2 = profile_eval(p, x2);
        }
    }
    *fmax = f1 >= f2 ? f1 : f2;
    return f1 >= f2 ? x1 : x2;
}

/* The maximum of p over [xa, xb] (p->sign is set here for the camber,
 * whose largest magnitude is wanted): best point of the union of both
 * surfaces' x values, refined between its union neighbours. Writes the
 * signed value and its x. */
static void
find_max(struct profile *p, double xa, double xb, double *value, double *at)
{
    const struct curve *u = &p->upper, *l = &p->lower;
    int i = 0, j = 0;
    double prev = xa, lo = xa, hi = xb, bx = xa, bf = 0.0, f, x;
    double best = -INFINITY; /* f, or |f| for the camber, at bx */
    bool want_next = false, first = true;

    p->sign = 1.0;
    while (i < u->n || j < l->n) { /* merge the two sorted x sets */
        x = (j >= l->n || (i < u->n && u->x[i] <= l->x[j])) ? u->x[i++]
                                                            : l->x[j++];
        if (x < xa || x > xb || (!first && x <= prev))
            continue;
        if (want_next) {
            hi = x;
            want_next = false;
        }
        f = profile_eval(p, x);
        if ((p->camber ? fabs(f) : f) > best) {
            best = p->camber ? fabs(f) : f;
            bf = f;
            bx = x;
            lo = prev;
            hi = x;
            want_next = true;
        }
        prev = x;
        first = false;
    }
    p->sign = p->camber && bf < 0.0 ? -1.0 : 1.0;
    bf *= p->sign;
    if (hi > lo) {
        double xg = golden_max(p, lo, hi, &f);
        if (f > bf) {
            bf = f;
            bx = xg;
        }
    }
    *value = p->sign * bf;
    *at = bx;
}

/* Checks one surface: enough points, finite, x strictly increasing. */
static enum cf_status
check_surface(const double *x, const double *y, int n, const char *name,
              struct cf_error *err)
{
    if (!x || !y)
        return CF_ERROR(err, CF_EINVAL, "%s surface: NULL array", name);
    if (n < SUMMARY_MIN_POINTS)
        return CF_ERROR(err, CF_EINVAL,
                        "%s surface: %d points, at least %d needed", name, n,
                        SUMMARY_MIN_POINTS);
    for (int i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(y[i]))
            return CF_ERROR(err, CF_EINVAL,
                            "%s surface: point %d is not finite", name, i);
        if (i > 0 && !(x[i] > x[i - 1]))
            return CF_ERROR(err, CF_EINVAL,
                            "%s surface: x[%d] = %.17g not above x[%d]", name,
                            i, x[i], i - 1);
    }
    return CF_OK;
}

/* Shoelace sum over the contour upper TE->LE, lower LE->TE and the TE
 * closure, relative to the upper LE point to limit cancellation. */
static double
contour_area(const struct cf_airfoil *af)
{
    double x0 = af->xu[0], y0 = af->yu[0], s = 0.0;
    double px = af->xu[af->n_upper - 1] - x0, py = af->yu[af->n_upper - 1] - y0;
    int total = af->n_upper + af->n_lower;

    for (int k = 1; k <= total; k++) { /* k == total closes the contour */
        int m = k % total;
        int iu = af->n_upper - 1 - m;
        double qx = m < af->n_upper ? af->xu[iu] : af->xl[m - af->n_upper];
        double qy = m < af->n_upper ? af->yu[iu] : af->yl[m - af->n_upper];

        qx -= x0;
        qy -= y0;
        s += px * qy - qx * py;
        px = qx;
        py = qy;
    }
    return 0.5 * s;
}

static void
fill_nan(struct summary *out)
{
    out->max_thickness = out->max_thickness_x = NAN;
    out->max_camber = out->max_camber_x = NAN;
    out->le_radius = out->te_thickness = out->te_angle_deg = NAN;
    out->area = NAN;
}

enum cf_status
summary_compute(const struct cf_airfoil *af, struct summary *out,
                struct cf_error *err)
{
    struct profile p;
    enum cf_status st;
    double xa, xb, dux, duy, dlx, dly, kappa;
    int nu, nl;

    if (out)
        fill_nan(out);
    if (!af || !out)
        return CF_ERROR(err, CF_EINVAL, "summary_compute: NULL argument");
    st = check_surface(af->xu, af->yu, af->n_upper, "upper", err);
    if (st == CF_OK)
        st = check_surface(af->xl, af->yl, af->n_lower, "lower", err);
    if (st != CF_OK)
        return st;
    nu = af->n_upper;
    nl = af->n_lower;
    xa = fmax(af->xu[0], af->xl[0]);
    xb = fmin(af->xu[nu - 1], af->xl[nl - 1]);
    if (!(xa < xb))
        return CF_ERROR(err, CF_EINVAL,
                        "surfaces share no x range ([%.17g, %.17g] upper, "
                        "[%.17g, %.17g] lower)",
                        af->xu[0], af->xu[nu - 1], af->xl[0], af->xl[nl - 1]);

    p.upper = (struct curve){af->xu, af->yu, nu};
    p.lower = (struct curve){af->xl, af->yl, nl};
    p.camber = false;
    find_max(&p, xa, xb, &out->max_thickness, &out->max_thickness_x);
    p.camber = true;
    find_max(&p, xa, xb, &out->max_camber, &out->max_camber_x);

    kappa = cf_curvature_le(af);
    out->le_radius = kappa != 0.0 ? 1.0 / kappa : INFINITY;
    out->te_thickness =
        hypot(af->xu[nu - 1] - af->xl[nl - 1], af->yu[nu - 1] - af->yl[nl - 1]);
    dux = af->xu[nu - 1] - af->xu[nu - 2];
    duy = af->yu[nu - 1] - af->yu[nu - 2];
    dlx = af->xl[nl - 1] - af->xl[nl - 2];
    dly = af->yl[nl - 1] - af->yl[nl - 2];
    out->te_angle_deg = atan2(dux * dly - duy * dlx, dux * dlx + duy * dly) *
                        (180.0 / 3.14159265358979323846);
    out->area = contour_area(af);
    return CF_OK;
}
