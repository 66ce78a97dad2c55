/*
 * test_spline.c - the banded B-spline machinery against an independent
 * dense not-a-knot spline: interpolation, values, third-derivative jumps,
 * the O(n) row weights of A, and error paths. Sites come from real
 * airfoils (t = x^abar) and synthetic clustered grids.
 */
#include "../check.h"
#include "core/bspline_int.h"
#include "core/jumpmap_int.h"
#include "testutil.h"

#include <stdio.h>

static void
check_sites(const char *what, const double *t, const double *v, int n)
{
    struct cf__spline sp;
    void *mem = malloc(cf__spline_size(n));
    void *scr = malloc(cf__jumpmap_scratch_size(n));
    double *a = malloc(sizeof(double) * n), *vv = malloc(sizeof(double) * n);
    double *jb = malloc(sizeof(double) * n), *jd = malloc(sizeof(double) * n);
    double *w = malloc(sizeof(double) * n);
    cf__spline_bind(&sp, mem, n);
    struct cf_error err;
    cf_error_init(&err);
    CHECK(cf__spline_setup(&sp, t, n, &err) == CF_OK, "%s: setup: %s", what,
          err.msg);
    CHECK(cf__spline_interpolate(&sp, v, a, &err) == CF_OK, "%s", what);
    cf__spline_values(&sp, a, vv);
    double vmax = 0.0, verr = 0.0;
    for (int i = 0; i < n; i++) {
        vmax = fmax(vmax, fabs(v[i]));
        verr = fmax(verr, fabs(vv[i] - v[i]));
    }
    CHECK(verr <= 1e-13 * vmax, "%s: interpolation error %.3g", what, verr);
    cf__spline_jumps(&sp, a, jb);
    CHECK(tu_jumps(t, v, n, jd) == 0, "%s: dense spline", what);
    double jmax = 0.0, jerr = 0.0;
    for (int r = 0; r < n - 4; r++) {
        jmax = fmax(jmax, fabs(jd[r]));
        jerr = fmax(jerr, fabs(jb[r] - jd[r]));
    }
    CHECK(jerr <= 1e-7 * jmax, /* the dense reference is ill-conditioned */ "%s: jumps differ by %.3g of %.3g", what, jerr,
          jmax);
    /* row weights: exact maxima of the dense map */
    CHECK(cf__jumpmap_weights(&sp, scr, w, &err) == CF_OK, "%s: %s", what,
          err.msg);
    double *map = tu_dense_jump_map(t, n);
    double werr = 0.0;
    for (int r = 0; map && r < n - 4; r++) {
        double mx = 0.0;
        for (int j = 0; j < n; j++)
            mx = fmax(mx, fabs(map[r * n + j]));
        werr = fmax(werr, fabs(w[r] * mx - 1.0));
    }
    CHECK(map && werr <= 1e-9, "%s: row weights off by %.3g relative", what,
          werr);
    /* the spline reproduces cubics exactly: zero jumps */
    for (int i = 0; i < n; i++)
        vv[i] = 0.3 - 1.7 * t[i] + 2.1 * t[i] * t[i] - 0.9 * t[i] * t[i] * t[i];
    CHECK(cf__spline_interpolate(&sp, vv, a, &err) == CF_OK, "%s", what);
    cf__spline_jumps(&sp, a, jb);
    double cmax = 0.0;
    for (int r = 0; r < n - 4; r++)
        cmax = fmax(cmax, fabs(jb[r] * w[r]));
    CHECK(cmax <= 1e-9, "%s: cubic has weighted jumps %.3g", what, cmax);
    free(map);
    free(mem);
    free(scr);
    free(a);
    free(vv);
    free(jb);
    free(jd);
    free(w);
}

static void
check_file(const char *name)
{
    struct airfoil_io_data af;
    CHECK(tu_load(name, &af) == 0, "load %s", name);
    int n = (int)af.upper.n;
    double *t = malloc(sizeof(double) * n);
    for (int i = 0; i < n; i++)
        t[i] = pow(af.upper.x[i] - af.upper.x[0], 0.5);
    check_sites(name, t, af.upper.y, n);
    free(t);
    airfoil_io_clear(&af);
}

static void
check_errors(void)
{
    struct cf__spline sp;
    void *mem = malloc(cf__spline_size(16));
    cf__spline_bind(&sp, mem, 16);
    double t[20] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17};
    struct cf_error err;
    cf_error_init(&err);
    CHECK(cf__spline_setup(&sp, t, 4, &err) == CF_EINVAL, "n < 5 refused");
    CHECK(strstr(err.msg, "at least 5") != NULL, "message: %s", err.msg);
    CHECK(cf__spline_setup(&sp, t, 18, &err) == CF_ELIMIT, "n > n_max");
    t[3] = 2.0;
    CHECK(cf__spline_setup(&sp, t, 8, &err) == CF_EINVAL, "repeated site");
    CHECK(strstr(err.msg, "strictly increasing at 4") != NULL, "message: %s",
          err.msg);
    t[3] = NAN;
    CHECK(cf__spline_setup(&sp, t, 8, &err) == CF_EINVAL, "NaN site");
    free(mem);
}

int
main(void)
{
    /* synthetic: uniform, strongly clustered at both ends, minimal n */
    int sizes[] = {5, 6, 7, 12, 40, 150};
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        int n = sizes[k];
        double t[150], v[150];
        for (int i = 0; i < n; i++) {
            double s = (double)i / (n - 1);
            t[i] = 0.5 * (1.0 - cos(M_PI * s)) * 2.385 + 0.1 * s;
            v[i] = sin(3.1 * t[i]) + 0.01 * cos(37.0 * i);
        }
        char what[32];
        snprintf(what, sizeof what, "synthetic n=%d", n);
        check_sites(what, t, v, n);
    }
    check_file("sc20714.dat");
    check_file("rae2822.dat");
    check_file("naca0012_inv_grid.dat");
    check_file("se2a_root.dat");
    check_errors();
    return check_summary("test_spline");
}
