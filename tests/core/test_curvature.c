/*
 * test_curvature.c - three-point curvature, its sign convention, the LE
 * value, extrema and sign-change counts, total variation; the counts are
 * compared with the measured values of tests/data/airfoils/MANIFEST.md.
 */
#include "../check.h"
#include "core/curvature.h"
#include "core/smoother.h"
#include "testutil.h"

static void
check_circle(void)
{
    /* points on a circle of radius 2.385, counter-clockwise */
    double r = 2.385, x[3], y[3];
    for (int i = 0; i < 3; i++) {
        double a = 0.3 + 0.17 * i;
        x[i] = 1.0 + r * cos(a);
        y[i] = -0.5 + r * sin(a);
    }
    CHECK_REL(cf_curvature_menger(x[0], y[0], x[1], y[1], x[2], y[2]), 1.0 / r,
              1e-12, "ccw circle");
    CHECK_REL(cf_curvature_menger(x[2], y[2], x[1], y[1], x[0], y[0]), -1.0 / r,
              1e-12, "cw circle");
    CHECK(cf_curvature_menger(0, 0, 1, 1, 2, 2) == 0.0, "collinear is 0");
    CHECK(cf_curvature_menger(0, 0, 0, 0, 2, 2) == 0.0, "repeated point is 0");
}

static void
check_convex_sign(void)
{
    /* an ellipse-like convex section: both surfaces positive */
    double xu[21], yu[21], xl[21], yl[21], ku[21], kl[21];
    for (int i = 0; i < 21; i++) {
        double th = M_PI * (1.0 - i / 20.0);
        xu[i] = 0.5 + 0.5 * cos(th);
        yu[i] = 0.06 * sin(th);
        xl[i] = xu[i];
        yl[i] = -yu[i];
    }
    cf_curvature_three_point(xu, yu, 21, CF_UPPER, ku);
    cf_curvature_three_point(xl, yl, 21, CF_LOWER, kl);
    int neg = 0;
    for (int i = 1; i < 20; i++)
        neg += ku[i] <= 0.0 || kl[i] <= 0.0;
    CHECK(neg == 0, "%d non-positive curvatures on a convex section", neg);
    struct cf_airfoil af = {21, xu, yu, 21, xl, yl};
    CHECK(cf_curvature_le(&af) > 0.0, "LE curvature of a convex nose > 0");
    /* on a circle the three-point value is exact */
    for (int i = 0; i < 21; i++) {
        yu[i] = 0.5 * sin(M_PI * (1.0 - i / 20.0));
        yl[i] = -yu[i];
    }
    CHECK_REL(cf_curvature_le(&af), 2.0, 1e-12, "LE curvature of a circle");
}

static void
check_counts(void)
{
    double k[] = {1, 2, 3, 2, 2, 2, 3, -1, -1, 4, 0, 5};
    int ext, sc;
    cf_curvature_counts(k, 0, 11, &ext, &sc);
    /* turns: 3 (max), 2-plateau (min), 3 (max), -1 plateau (min), 4 (max),
     * 0 (min) */
    CHECK(ext == 6, "extrema %d", ext);
    CHECK(sc == 2, "sign changes %d (the 0 is skipped)", sc);
    CHECK_ABS(cf_curvature_total_variation(k, 0, 3), 3.0, 0.0, "TV");
}

static void
check_manifest(const char *file, int ext_u, int ext_l, int sc_u, int sc_l)
{
    struct airfoil_io_data af;
    CHECK(tu_load(file, &af) == 0, "load %s", file);
    int nu = (int)af.upper.n, nl = (int)af.lower.n;
    double *k = calloc((size_t)(nu > nl ? nu : nl), sizeof(double));
    int e, s;
    cf_curvature_three_point(af.upper.x, af.upper.y, nu, CF_UPPER, k);
    cf_curvature_counts(k, 1, nu - 2, &e, &s);
    CHECK(e == ext_u && s == sc_u, "%s upper: %d extrema, %d sign changes "
          "(manifest %d, %d)", file, e, s, ext_u, sc_u);
    cf_curvature_three_point(af.lower.x, af.lower.y, nl, CF_LOWER, k);
    cf_curvature_counts(k, 1, nl - 2, &e, &s);
    CHECK(e == ext_l && s == sc_l, "%s lower: %d extrema, %d sign changes "
          "(manifest %d, %d)", file, e, s, ext_l, sc_l);
    free(k);
    airfoil_io_clear(&af);
}

/* Analytic curvature of the spline representation against the exact
 * curvature of an ellipse x = a (1 - cos th), y = +-b sin th. */
static void
check_analytic(void)
{
    enum { N = 201 };
    const double a = 0.5, b = 0.0617;
    double x[N], yu[N], yl[N], ku[N], kl[N], k3[N];
    for (int i = 0; i < N; i++) {
        double th = M_PI * (1.0 - cos(M_PI * i / (N - 1))) / 2.0;
        x[i] = a * (1.0 - cos(th));
        yu[i] = b * sin(th);
        yl[i] = -yu[i];
    }
    x[0] = 0.0;
    yu[0] = yl[0] = 0.0;
    struct cf_error err;
    cf_error_init(&err);
    cf_smoother *sm = cf_smoother_create(N, &err);
    double abar = 0.0;
    CHECK(sm && cf_smoother_analytic_curvature(sm, x, yu, N, CF_UPPER, 0.0, ku,
                                               &abar, &err) == CF_OK,
          "analytic upper: %s", err.msg);
    CHECK(cf_smoother_analytic_curvature(sm, x, yl, N, CF_LOWER, 0.0, kl,
                                         NULL, &err) == CF_OK,
          "analytic lower: %s", err.msg);
    CHECK_ABS(abar, 0.5, 0.02, "abar of an elliptic nose");
    cf_curvature_three_point(x, yu, N, CF_UPPER, k3);
    double worst = 0.0, worst3 = 0.0, worst_sym = 0.0;
    /* the ellipse's TE is a second vertical tangent, which y = f(t)
     * cannot follow: compare up to x = 0.9 (airfoils have finite TE
     * slopes) */
    for (int i = 1; x[i] < 0.9; i++) {
        double th = M_PI * (1.0 - cos(M_PI * i / (N - 1))) / 2.0;
        double s = sin(th), c = cos(th);
        double exact = a * b / pow(a * a * s * s + b * b * c * c, 1.5);
        worst = fmax(worst, fabs(ku[i] - exact) / exact);
        worst3 = fmax(worst3, fabs(k3[i] - exact) / exact);
        worst_sym = fmax(worst_sym, fabs(ku[i] - kl[i]) / exact);
    }
    CHECK(worst < 3e-3, "analytic curvature off by %.3g relative", worst);
    CHECK(worst3 < 1e-2, "three-point curvature off by %.3g relative", worst3);
    CHECK(worst_sym < 1e-12, "upper and lower differ by %.3g", worst_sym);
    /* errors */
    double xbad[N];
    memcpy(xbad, x, sizeof x);
    xbad[7] = xbad[6];
    CHECK(cf_smoother_analytic_curvature(sm, xbad, yu, N, CF_UPPER, 0.0, ku,
                                         NULL, &err) == CF_EINVAL,
          "non-increasing x refused");
    CHECK(cf_smoother_analytic_curvature(sm, x, yu, N, CF_UPPER, -1.0, ku,
                                         NULL, &err) == CF_EINVAL,
          "negative alpha_bar refused");
    cf_smoother_destroy(sm);
}

int
main(void)
{
    check_circle();
    check_convex_sign();
    check_counts();
    check_analytic();
    /* MANIFEST.md columns "sc U/L" and "ext U/L" (whole surface) */
    check_manifest("sc20714.dat", 68, 53, 32, 19);
    check_manifest("rae2822.dat", 6, 5, 0, 1);
    check_manifest("n0012.dat", 3, 3, 0, 0);
    check_manifest("whitcomb.dat", 17, 14, 0, 1);
    return check_summary("test_curvature");
}
