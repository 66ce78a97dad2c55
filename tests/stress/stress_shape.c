/*
 * stress_shape.c - shape families and spacings of the stress generator
 * (stress_shape.h).
 *
 * NACA thickness: yt = 5 t (0.2969 sqrt(x) - 0.1260 x - 0.3516 x^2 +
 * 0.2843 x^3 - 0.1036 x^4) (the closed-TE coefficient), plus te_gap x / 2.
 * NACA 5-digit mean lines (non-reflexed, design CL 0.3, scaled by
 * 0.15 L / 0.3): yc = k1/6 (x^3 - 3 r x^2 + r^2 (3 - r) x) for x < r,
 * k1 r^3/6 (1 - x) aft. CST: y = sqrt(x) (1 - x) sum a_i B_i,N(x) + x dz.
 */
#include "stress_shape.h"

#include <math.h>
#include <string.h>

#define PI 3.141592653589793

static double
naca_thickness(double x, double t, double te_gap)
{
    return 5.0 * t *
               (0.2969 * sqrt(x) - 0.1260 * x - 0.3516 * x * x +
                0.2843 * x * x * x - 0.1036 * x * x * x * x) +
           0.5 * te_gap * x;
}

/* Camber line and slope of the NACA families at x. */
static void
camber(const struct stress_shape *s, double x, double *yc, double *dyc)
{
    *yc = *dyc = 0.0;
    if (s->family == STRESS_NACA4 && s->m > 0.0) {
        double m = s->m, p = s->p;
        if (x < p) {
            *yc = m / (p * p) * (2.0 * p * x - x * x);
            *dyc = 2.0 * m / (p * p) * (p - x);
        } else {
            *yc = m / ((1 - p) * (1 - p)) * ((1 - 2 * p) + 2 * p * x - x * x);
            *dyc = 2.0 * m / ((1 - p) * (1 - p)) * (p - x);
        }
    } else if (s->family == STRESS_NACA5) {
        static const double rr[5] = {0.0580, 0.1260, 0.2025, 0.2900, 0.3910};
        static const double kk[5] = {361.400, 51.640, 15.957, 6.643, 3.230};
        double r = rr[s->p5 - 1], k1 = kk[s->p5 - 1], sc = 0.15 * s->l5 / 0.3;
        if (x < r) {
            *yc = k1 / 6.0 * (x * x * x - 3 * r * x * x + r * r * (3 - r) * x);
            *dyc = k1 / 6.0 * (3 * x * x - 6 * r * x + r * r * (3 - r));
        } else {
            *yc = k1 * r * r * r / 6.0 * (1 - x);
            *dyc = -k1 * r * r * r / 6.0;
        }
        *yc *= sc;
        *dyc *= sc;
    }
}

static double
cst(const double *a, int na, double x, double dz)
{
    int nn = na - 1;
    double sum = 0.0, binom = 1.0;
    for (int i = 0; i <= nn; i++) {
        sum += a[i] * binom * pow(x, i) * pow(1.0 - x, nn - i);
        binom = binom * (nn - i) / (i + 1);
    }
    return sqrt(x) * (1.0 - x) * sum + x * dz;
}

static int
inflections(const double *y, int n)
{
    int count = 0, last = 0;
    for (int i = 1; i + 1 < n; i++) {
        double d2 = y[i + 1] - 2.0 * y[i] + y[i - 1];
        if (fabs(d2) <= 1e-12)
            continue;
        int sg = d2 > 0.0 ? 1 : -1;
        count += last != 0 && sg != last;
        last = sg;
    }
    return count;
}

#define GRID 2001

/* Thickness, camber and inflections of a CST candidate on a grid. */
static bool
cst_ok(const struct stress_shape *s, double dz, double *tmax, bool final)
{
    static const int n = GRID;
    double yu[GRID], yl[GRID];
    *tmax = 0.0;
    double xt = 0.0, cmax = 0.0;
    for (int i = 0; i < n; i++) {
        double x = (double)i / (n - 1);
        yu[i] = cst(s->au, s->n_cst, x, dz);
        yl[i] = cst(s->al, s->n_cst, x, -dz);
        double t = yu[i] - yl[i];
        if (i > 0 && i < n - 1 && !(t > 0.0))
            return false;
        if (t > *tmax) {
            *tmax = t;
            xt = x;
        }
        cmax = fmax(cmax, fabs(0.5 * (yu[i] + yl[i])));
    }
    if (!final)
        return true;
    return xt >= 0.15 && xt <= 0.55 && cmax <= 0.07 &&
           inflections(yu, n) <= 4 && inflections(yl, n) <= 4;
}

/* A smooth random walk of coefficients, clipped to [lo, hi]. */
static void
walk(struct stress_rng *r, double *a, int n, double start, double lo, double hi)
{
    a[0] = start;
    for (int i = 1; i < n; i++)
        a[i] = fmin(hi, fmax(lo, a[i - 1] + 0.035 * stress_rng_normal(r)));
}

static bool
draw_cst(struct stress_rng *r, struct stress_shape *s)
{
    bool sc = s->family == STRESS_SUPERCRITICAL;
    for (int attempt = 0; attempt < 200; attempt++) {
        int n = sc ? stress_rng_int(r, 7, 10) : stress_rng_int(r, 6, 10);
        s->n_cst = n;
        if (sc) {
            for (int i = 0; i < n; i++) {
                double u = (double)i / (n - 1);
                s->au[i] = 0.18 + 0.12 * u + 0.02 * sin(PI * u) +
                           0.01 * stress_rng_normal(r);
                s->al[i] = -0.18 + 0.05 * u - 0.05 * sin(PI * u) +
                           0.37 * u * u * u + 0.01 * stress_rng_normal(r);
            }
        } else {
            walk(r, s->au, n, stress_rng_range(r, 0.12, 0.30), 0.04, 0.45);
            walk(r, s->al, n, -stress_rng_range(r, 0.10, 0.28), -0.45, 0.12);
        }
        double tmax;
        if (!cst_ok(s, 0.0, &tmax, false) || !(tmax > 0.0))
            continue;
        for (int i = 0; i < n; i++) {
            s->au[i] *= s->tc / tmax;
            s->al[i] *= s->tc / tmax;
        }
        if (cst_ok(s, 0.5 * s->te_gap, &tmax, true))
            return true;
    }
    return false;
}

bool
stress_shape_draw(struct stress_rng *r, enum stress_family f, double tc,
                  double te_gap, struct stress_shape *s)
{
    memset(s, 0, sizeof *s);
    s->family = f;
    s->tc = tc;
    s->te_gap = te_gap;
    switch (f) {
    case STRESS_NACA4:
        s->m = stress_rng_uniform(r) < 0.25
                   ? 0.0
                   : round(stress_rng_range(r, 0.01, 0.06) * 1e3) / 1e3;
        s->p = round(stress_rng_range(r, 0.2, 0.6) * 1e2) / 1e2;
        s->perpendicular = stress_rng_uniform(r) < 0.6;
        return true;
    case STRESS_NACA5:
        s->l5 = stress_rng_int(r, 1, 4);
        s->p5 = stress_rng_int(r, 1, 5);
        s->perpendicular = stress_rng_uniform(r) < 0.6;
        return true;
    default:
        return draw_cst(r, s);
    }
}

void
stress_shape_surface(const struct stress_shape *s, bool upper, const double *xs,
                     int n, double *x, double *y)
{
    double sg = upper ? 1.0 : -1.0, dz = 0.5 * s->te_gap * sg;
    for (int i = 0; i < n; i++) {
        if (s->family == STRESS_CST || s->family == STRESS_SUPERCRITICAL) {
            x[i] = xs[i];
            y[i] = cst(upper ? s->au : s->al, s->n_cst, xs[i], dz);
            continue;
        }
        double yc, dyc, yt = naca_thickness(xs[i], s->tc, s->te_gap);
        camber(s, xs[i], &yc, &dyc);
        if (s->perpendicular) {
            double th = atan(dyc);
            x[i] = xs[i] - sg * yt * sin(th);
            y[i] = yc + sg * yt * cos(th);
        } else {
            x[i] = xs[i];
            y[i] = yc + sg * yt;
        }
    }
    x[0] = y[0] = 0.0;
}

void
stress_spacing(struct stress_rng *r, enum stress_spacing k, int n, double *x)
{
    double p = k == STRESS_LE_CLUSTERED ? stress_rng_range(r, 1.6, 3.0) : 1.0;
    double fa = 0.0, fb = 0.0, h = 1.0 / (n - 1);
    if (k == STRESS_IRREGULAR) {
        fa = stress_rng_range(r, 1.0, 3.0);
        fb = stress_rng_uniform(r);
    }
    for (int i = 0; i < n; i++) {
        double s = (double)i / (n - 1);
        switch (k) {
        case STRESS_COSINE:
            x[i] = 0.5 * (1.0 - cos(PI * s));
            break;
        case STRESS_HALF_COSINE:
            x[i] = 1.0 - cos(0.5 * PI * s);
            break;
        case STRESS_UNIFORM:
            x[i] = s;
            break;
        case STRESS_LE_CLUSTERED:
            x[i] = pow(s, p);
            break;
        default: /* jittered parameter, kept in order (|jitter| < h/2) */
            x[i] = i == 0 || i == n - 1
                       ? s
                       : s + stress_rng_range(r, -0.35, 0.35) * h;
            break;
        }
    }
    if (k == STRESS_IRREGULAR) { /* density w(u), then cosine */
        double g = 0.0, prev = 0.0, wprev = 0.0;
        for (int i = 0; i < n; i++) {
            double u = x[i], w = 1.0 + 0.6 * sin(2.0 * PI * (u * fa + fb));
            g += i ? 0.5 * (w + wprev) * (u - prev) : 0.0;
            prev = u;
            wprev = w;
            x[i] = g;
        }
        for (int i = 0; i < n; i++)
            x[i] = 0.5 * (1.0 - cos(PI * x[i] / g));
    }
    x[0] = 0.0;
    x[n - 1] = 1.0;
}

const char *
stress_family_name(enum stress_family f)
{
    static const char *const names[] = {"naca4", "naca5", "cst",
                                        "supercritical"};
    return (int)f >= 0 && f < STRESS_FAMILIES ? names[f] : "unknown";
}

const char *
stress_spacing_name(enum stress_spacing k)
{
    static const char *const names[] = {"cosine", "half_cosine", "uniform",
                                        "le_clustered", "irregular"};
    return (int)k >= 0 && k < STRESS_SPACINGS ? names[k] : "unknown";
}
