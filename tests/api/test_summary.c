/*
 * test_summary.c - tests for the airfoil geometry summary (api/summary.h).
 *
 * References are analytic: NACA 4-digit sections generated from their
 * formulas on a cosine grid (thickness maximum from the root of dy_t/dx by
 * bisection, LE radius 1.1019 t^2, TE angle from dy_t/dx at x = 1, area
 * from the closed-form integral and from Simpson's rule), shapes for which
 * the cubic interpolant is exact (quadratic surfaces on different grids)
 * and a two-point wedge worked out by hand. Every CF_EINVAL path is forced.
 */
#include "api/summary.h"
#include "tests/check.h"

#include <math.h>
#include <stdbool.h>
#include <string.h>

#define PI 3.14159265358979323846
#define NMAX 400

/* Coefficients of the NACA 4-digit thickness polynomial; a4 is 0.1015 for
 * the original (blunt TE) section, 0.1036 for the closed-TE variant. */
static double
naca_yt(double t, double a4, double x)
{
    return 5.0 * t *
           (0.2969 * sqrt(x) - 0.1260 * x - 0.3516 * x * x +
            0.2843 * x * x * x - a4 * x * x * x * x);
}

static double
naca_dyt(double t, double a4, double x)
{
    return 5.0 * t *
           (0.5 * 0.2969 / sqrt(x) - 0.1260 - 2.0 * 0.3516 * x +
            3.0 * 0.2843 * x * x - 4.0 * a4 * x * x * x);
}

/* A generated section: surfaces LE -> TE. */
struct section {
    double xu[NMAX], yu[NMAX], xl[NMAX], yl[NMAX]; /* coordinates */
    int nu, nl;                                    /* points per surface */
};

static struct cf_airfoil
view(const struct section *s)
{
    return (struct cf_airfoil){s->nu, s->xu, s->yu, s->nl, s->xl, s->yl};
}

/*
 * NACA mpxx (m, p as fractions, thickness t) on a cosine grid of n points
 * per surface, thickness laid off perpendicular to the mean line. With
 * camber the upper surface dips below x = 0 near the nose, so the contour
 * is split again at its smallest x, as a coordinate-file reader does: the
 * upper points before it join the lower surface.
 */
static void
naca4(struct section *s, double m, double p, double t, double a4, int n)
{
    double cx[2][NMAX], cy[2][NMAX]; /* [0] upper, [1] lower, by parameter */
    int k = 0;

    for (int i = 0; i < n; i++) {
        double x = 0.5 * (1.0 - cos(PI * i / (n - 1)));
        double yt = naca_yt(t, a4, x), yc = 0.0, dyc = 0.0, th;

        if (m > 0.0 && x < p) {
            yc = m / (p * p) * (2.0 * p * x - x * x);
            dyc = 2.0 * m / (p * p) * (p - x);
        } else if (m > 0.0) {
            yc = m / ((1 - p) * (1 - p)) * (1 - 2 * p + 2 * p * x - x * x);
            dyc = 2.0 * m / ((1 - p) * (1 - p)) * (p - x);
        }
        th = atan(dyc);
        cx[0][i] = x - yt * sin(th);
        cy[0][i] = yc + yt * cos(th);
        cx[1][i] = x + yt * sin(th);
        cy[1][i] = yc - yt * cos(th);
    }
    for (int i = 1; i < n; i++)
        if (cx[0][i] < cx[0][k])
            k = i;
    s->nu = n - k;
    for (int i = k; i < n; i++) {
        s->xu[i - k] = cx[0][i];
        s->yu[i - k] = cy[0][i];
    }
    s->nl = 0;
    for (int i = k; i >= 1; i--) {
        s->xl[s->nl] = cx[0][i];
        s->yl[s->nl++] = cy[0][i];
    }
    for (int i = 0; i < n; i++) {
        s->xl[s->nl] = cx[1][i];
        s->yl[s->nl++] = cy[1][i];
    }
}

/* x of the maximum thickness: the root of dy_t/dx by bisection. */
static double
naca_xmax(double t, double a4)
{
    double a = 0.1, b = 0.6;

    for (int i = 0; i < 200; i++) {
        double c = 0.5 * (a + b);
        if (naca_dyt(t, a4, c) > 0.0)
            a = c;
        else
            b = c;
    }
    return 0.5 * (a + b);
}

/* Area of the symmetric section: Simpson's rule on x = s^2, which removes
 * the square-root singularity (the integrand 2 y_t(s^2) 2s is smooth). */
static double
naca_area_simpson(double t, double a4)
{
    const int n = 20000; /* even */
    double h = 1.0 / n, sum = 0.0;

    for (int i = 0; i <= n; i++) {
        double sv = i * h, f = 2.0 * naca_yt(t, a4, sv * sv) * 2.0 * sv;
        sum += (i == 0 || i == n) ? f : (i % 2 ? 4.0 * f : 2.0 * f);
    }
    return sum * h / 3.0;
}

static void
test_naca0012(void)
{
    static struct section s;
    struct cf_airfoil af;
    struct summary sm;
    struct cf_error err;
    const double t = 0.12, a4 = 0.1036;
    double xm = naca_xmax(t, a4);
    double te_half = atan(-naca_dyt(t, a4, 1.0)) * 180.0 / PI;
    double area_cf = 10.0 * t *
                     (0.2969 * 2.0 / 3.0 - 0.1260 / 2.0 - 0.3516 / 3.0 +
                      0.2843 / 4.0 - a4 / 5.0);

    naca4(&s, 0.0, 0.0, t, a4, 200);
    af = view(&s);
    CHECK(summary_compute(&af, &sm, &err) == CF_OK, "NACA 0012: %s",
          err.msg);
    CHECK_REL(sm.max_thickness, 2.0 * naca_yt(t, a4, xm), 1e-6,
              "NACA 0012 max thickness");
    CHECK_ABS(sm.max_thickness, 0.12, 2e-4, "NACA 0012 max thickness ~ t");
    CHECK_ABS(sm.max_thickness_x, xm, 1e-3, "NACA 0012 x of max thickness");
    CHECK_ABS(sm.max_thickness_x, 0.30, 5e-3, "x of max thickness ~ 0.30");
    CHECK_ABS(sm.max_camber, 0.0, 1e-15, "NACA 0012 camber");
    CHECK_REL(sm.le_radius, 1.1019 * t * t, 0.10, "NACA 0012 LE radius");
    CHECK_ABS(sm.te_thickness, 0.0, 1e-12, "closed TE thickness");
    CHECK_REL(sm.te_angle_deg, 2.0 * te_half, 0.01, "NACA 0012 TE angle");
    CHECK_REL(sm.area, area_cf, 1e-3, "area vs closed form");
    CHECK_REL(sm.area, naca_area_simpson(t, a4), 1e-3, "area vs Simpson");
    CHECK_REL(naca_area_simpson(t, a4), area_cf, 1e-10,
              "Simpson reference itself");
}

static void
test_blunt_te(void)
{
    static struct section s;
    struct cf_airfoil af;
    struct summary sm;
    struct cf_error err;
    const double t = 0.12, a4 = 0.1015; /* the original, open-TE section */

    naca4(&s, 0.0, 0.0, t, a4, 200);
    af = view(&s);
    CHECK(summary_compute(&af, &sm, &err) == CF_OK, "blunt: %s", err.msg);
    CHECK_REL(sm.te_thickness, 2.0 * naca_yt(t, a4, 1.0), 1e-12,
              "TE thickness = 2 y_t(1)");
    CHECK_REL(sm.te_thickness, 0.00252, 1e-9, "TE thickness 0.00252");
    CHECK_REL(sm.area, naca_area_simpson(t, a4), 1e-3, "blunt area");
    CHECK_ABS(sm.area, 0.0822, 1e-4, "NACA 0012 area ~ 0.0822");
    CHECK_REL(sm.te_angle_deg,
              2.0 * atan(-naca_dyt(t, a4, 1.0)) * 180.0 / PI, 0.01,
              "blunt TE angle");
}

static void
test_naca2412(void)
{
    static struct section s;
    struct cf_airfoil af;
    struct summary sm;
    struct cf_error err;

    naca4(&s, 0.02, 0.4, 0.12, 0.1015, 200);
    af = view(&s);
    CHECK(s.nu < 200 && s.xu[0] < 0.0, "the nose was re-split (nu %d)",
          s.nu);
    CHECK(summary_compute(&af, &sm, &err) == CF_OK, "NACA 2412: %s",
          err.msg);
    CHECK_ABS(sm.max_camber, 0.02, 1e-4, "NACA 2412 max camber");
    CHECK_ABS(sm.max_camber_x, 0.4, 0.01, "NACA 2412 x of max camber");
    CHECK_ABS(sm.max_thickness, 0.12, 1e-3, "NACA 2412 max thickness");
    CHECK(sm.area > 0.08 && sm.area < 0.085, "NACA 2412 area %g", sm.area);
}

/* Quadratic surfaces on unrelated grids: the interpolant is exact, so
 * t = 0.3 x (1 - x) peaks at 0.075 and c = 0.05 x (1 - x) at 0.0125, both
 * at x = 0.5; the area is that of the polygon (trapezoid rule per
 * surface). Then the same section upside down: negative camber, area and
 * thickness. */
static void
test_quadratic(void)
{
    static struct section s;
    struct cf_airfoil af;
    struct summary sm;
    struct cf_error err;
    double trap = 0.0;

    s.nu = 41;
    s.nl = 33;
    for (int i = 0; i < s.nu; i++) {
        double x = (double)i / (s.nu - 1);
        s.xu[i] = x;
        s.yu[i] = 0.2 * x * (1.0 - x);
    }
    for (int i = 0; i < s.nl; i++) {
        double x = 0.5 * (1.0 - cos(PI * i / (s.nl - 1)));
        s.xl[i] = x;
        s.yl[i] = -0.1 * x * (1.0 - x);
    }
    for (int i = 1; i < s.nu; i++)
        trap += 0.5 * (s.yu[i] + s.yu[i - 1]) * (s.xu[i] - s.xu[i - 1]);
    for (int i = 1; i < s.nl; i++)
        trap -= 0.5 * (s.yl[i] + s.yl[i - 1]) * (s.xl[i] - s.xl[i - 1]);
    af = view(&s);
    CHECK(summary_compute(&af, &sm, &err) == CF_OK, "quadratic: %s",
          err.msg);
    CHECK_ABS(sm.max_thickness, 0.075, 1e-14, "quadratic max thickness");
    CHECK_ABS(sm.max_thickness_x, 0.5, 1e-6, "quadratic thickness x");
    CHECK_ABS(sm.max_camber, 0.0125, 1e-14, "quadratic max camber");
    CHECK_ABS(sm.max_camber_x, 0.5, 1e-6, "quadratic camber x");
    CHECK_REL(sm.area, trap, 1e-12, "shoelace = trapezoid sums");
    CHECK_ABS(sm.te_thickness, 0.0, 1e-15, "quadratic closed TE");
    /* slopes of the last chords: upper -0.2 (1 - h), lower 0.1 (1 - h') */
    CHECK(sm.te_angle_deg > 15.0 && sm.te_angle_deg < 17.0,
          "quadratic TE angle %g", sm.te_angle_deg);

    for (int i = 0; i < s.nu; i++)
        s.yu[i] = -s.yu[i];
    for (int i = 0; i < s.nl; i++)
        s.yl[i] = -s.yl[i];
    CHECK(summary_compute(&af, &sm, &err) == CF_OK, "flipped: %s",
          err.msg);
    CHECK_ABS(sm.max_camber, -0.0125, 1e-14, "negative camber kept signed");
    CHECK_ABS(sm.max_camber_x, 0.5, 1e-6, "negative camber x");
    CHECK(sm.area < 0.0 && sm.max_thickness <= 0.0,
          "flipped: area %g, thickness %g", sm.area, sm.max_thickness);
    CHECK(sm.te_angle_deg < 0.0, "flipped: diverging TE angle %g",
          sm.te_angle_deg);
}

/* A two-point wedge opening towards the TE, worked out by hand: LE circle
 * through (1, -0.02), (0, 0), (1, 0.02) has radius 0.5002. */
static void
test_wedge(void)
{
    const double xu[2] = {0.0, 1.0}, yu[2] = {0.0, 0.02};
    const double xl[2] = {0.0, 1.0}, yl[2] = {0.0, -0.02};
    struct cf_airfoil af = {2, xu, yu, 2, xl, yl};
    struct summary sm;
    struct cf_error err;

    CHECK(summary_compute(&af, &sm, &err) == CF_OK, "wedge: %s", err.msg);
    CHECK_ABS(sm.max_thickness, 0.04, 1e-15, "wedge max thickness");
    CHECK_ABS(sm.max_thickness_x, 1.0, 0.0, "wedge thickness at the TE");
    CHECK_ABS(sm.max_camber, 0.0, 0.0, "wedge camber");
    CHECK_REL(sm.le_radius, 0.5002, 1e-12, "wedge LE radius");
    CHECK_REL(sm.te_thickness, 0.04, 1e-14, "wedge TE thickness");
    CHECK_REL(sm.te_angle_deg, -2.0 * atan(0.02) * 180.0 / PI, 1e-12,
              "wedge TE angle (diverging: negative)");
    CHECK_REL(sm.area, 0.02, 1e-14, "wedge area");

    /* collinear nose points: infinite radius */
    const double yl0[2] = {0.0, 0.0}, yu0[2] = {0.0, 0.0};
    af.yu = yu0;
    af.yl = yl0;
    CHECK(summary_compute(&af, &sm, &err) == CF_OK, "flat: %s", err.msg);
    CHECK(isinf(sm.le_radius) && sm.le_radius > 0.0, "flat LE radius %g",
          sm.le_radius);
}

static bool
all_nan(const struct summary *sm)
{
    return isnan(sm->max_thickness) && isnan(sm->max_thickness_x) &&
           isnan(sm->max_camber) && isnan(sm->max_camber_x) &&
           isnan(sm->le_radius) && isnan(sm->te_thickness) &&
           isnan(sm->te_angle_deg) && isnan(sm->area);
}

static void
test_errors(void)
{
    double xu[3] = {0.0, 0.5, 1.0}, yu[3] = {0.0, 0.06, 0.0};
    double xl[3] = {0.0, 0.5, 1.0}, yl[3] = {0.0, -0.06, 0.0};
    struct cf_airfoil good = {3, xu, yu, 3, xl, yl}, af;
    struct summary sm;
    struct cf_error err;
    enum cf_status st;

    CHECK(summary_compute(&good, &sm, NULL) == CF_OK, "good input");
    CHECK(summary_compute(NULL, &sm, &err) == CF_EINVAL && all_nan(&sm),
          "NULL airfoil");
    CHECK(summary_compute(&good, NULL, &err) == CF_EINVAL, "NULL out");
    for (int k = 0; k < 9; k++) {
        double bad[3] = {0.0, 0.5, 1.0};
        const char *want = "";

        af = good;
        switch (k) {
        case 0:
            af.n_upper = 1, want = "upper surface: 1 points";
            break;
        case 1:
            af.n_lower = 0, want = "lower surface: 0 points";
            break;
        case 2:
            bad[1] = NAN, af.yu = bad, want = "upper surface: point 1";
            break;
        case 3:
            bad[2] = INFINITY, af.xl = bad, want = "lower surface: point 2";
            break;
        case 4:
            bad[2] = 0.5, af.xu = bad, want = "x[2] = 0.5 not above x[1]";
            break;
        case 5:
            bad[1] = -0.1, af.xl = bad, want = "x[1]";
            break;
        case 6:
            af.xu = NULL, want = "upper surface: NULL";
            break;
        case 7:
            af.yl = NULL, want = "lower surface: NULL";
            break;
        default: /* disjoint x ranges */
            bad[0] = 2.0, bad[1] = 2.5, bad[2] = 3.0, af.xl = bad;
            want = "share no x range";
            break;
        }
        memset(&sm, 0, sizeof sm);
        cf_error_init(&err);
        st = summary_compute(&af, &sm, &err);
        CHECK(st == CF_EINVAL && err.code == CF_EINVAL && all_nan(&sm),
              "error case %d: status %d", k, st);
        CHECK(strstr(err.msg, want) != NULL, "error case %d message: %s", k,
              err.msg);
    }
}

int
main(void)
{
    test_naca0012();
    test_blunt_te();
    test_naca2412();
    test_quadratic();
    test_wedge();
    test_errors();
    return check_summary("test_summary");
}
