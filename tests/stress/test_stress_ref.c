/*
 * test_stress_ref.c - the stress checker's dense reference (stress_ref.h)
 * against first principles: cubics are reproduced exactly (no jumps, exact
 * values), and jumps, dense row maxima and 1-norms agree with the O(n^3)
 * dense-elimination spline of tests/core/testutil.h on clustered sites.
 */
#include "tests/check.h"
#include "tests/core/testutil.h"
#include "tests/stress/stress_ref.h"

#include <math.h>
#include <stdlib.h>

/* Clustered sites t_i = (i/(n-1))^p times 1.37, with a small jitter. */
static void
sites(double *t, int n, double p)
{
    for (int i = 0; i < n; i++)
        t[i] =
            1.37 *
            pow((i + 0.173 * sin(7.1 * i) * (i > 0 && i < n - 1)) / (n - 1), p);
}

static double
cubic(double s)
{
    return 0.2385 - 1.117 * s + 0.733 * s * s - 2.049 * s * s * s;
}

static void
check_cubic(int n, double p)
{
    double t[200], v[200], j[200], m[200];
    sites(t, n, p);
    for (int i = 0; i < n; i++)
        v[i] = cubic(t[i]);
    struct stress_ref *ref = stress_ref_create(t, n);
    CHECK(ref != NULL, "create n %d", n);
    if (!ref)
        return;
    stress_ref_jumps(ref, v, j);
    double jmax = 0.0;
    for (int r = 0; r < n - 4; r++)
        jmax = fmax(jmax, fabs(j[r]));
    double h = t[1] - t[0];
    CHECK(jmax <= 1e-6 / (h * h * h) * 1e-6, "cubic jumps %g (n %d)", jmax, n);
    stress_ref_second(ref, v, m);
    for (double s = 0.0; s <= 1.37; s += 0.0913)
        CHECK_ABS(stress_ref_eval(ref, v, m, s), cubic(s), 1e-12,
                  "cubic value");
    stress_ref_destroy(ref);
}

static void
check_against_dense(int n, double p)
{
    double t[200], v[200], j[200], jd[200], rmax[200], rl1[200];
    if (n < 5 || n > 200) /* also tells the compiler the sizes are sane */
        return;
    sites(t, n, p);
    for (int i = 0; i < n; i++)
        v[i] = 0.05 * sin(3.3 * t[i]) + 1e-4 * cos(91.0 * i);
    struct stress_ref *ref = stress_ref_create(t, n);
    double *map = tu_dense_jump_map(t, n);
    CHECK(ref && map && tu_jumps(t, v, n, jd) == 0, "set-up n %d", n);
    if (ref && map) {
        stress_ref_jumps(ref, v, j);
        stress_ref_dense_rows(ref, rmax, rl1, -1, NULL);
        double jmax = 0.0;
        for (int r = 0; r < n - 4; r++)
            jmax = fmax(jmax, fabs(jd[r]));
        for (int r = 0; r < n - 4; r++) {
            double mx = 0.0, l1 = 0.0;
            for (int c = 0; c < n; c++) {
                mx = fmax(mx, fabs(map[r * n + c]));
                l1 += fabs(map[r * n + c]);
            }
            CHECK_ABS(j[r], jd[r], 1e-9 * jmax, "jump row");
            CHECK_REL(rmax[r], mx, 1e-9, "row max");
            CHECK_REL(rl1[r], l1, 1e-9, "row 1-norm");
        }
    }
    free(map);
    stress_ref_destroy(ref);
}

static void
check_cholesky(void)
{
    double a[9] = {4.1, 1.2, -0.3, 1.2, 3.3, 0.7, -0.3, 0.7, 2.2};
    double x[3] = {0.37, -1.21, 2.05}, b[3];
    for (int i = 0; i < 3; i++)
        b[i] = a[3 * i] * x[0] + a[3 * i + 1] * x[1] + a[3 * i + 2] * x[2];
    CHECK(stress_ref_cholesky_solve(a, b, 3), "SPD solve");
    for (int i = 0; i < 3; i++)
        CHECK_ABS(b[i], x[i], 1e-13, "solution");
    double s[4] = {1.0, 2.0, 2.0, 4.0}, c[2] = {1.0, 2.0};
    CHECK(!stress_ref_cholesky_solve(s, c, 2), "singular refused");
}

int
main(void)
{
    double t[5] = {0.0, 0.1, 0.1, 0.3, 0.4};
    CHECK(stress_ref_create(t, 5) == NULL, "repeated site refused");
    CHECK(stress_ref_create(t, 4) == NULL, "n < 5 refused");
    int ns[] = {5, 6, 9, 23, 71};
    for (int k = 0; k < 5; k++) {
        check_cubic(ns[k], 1.0);
        check_cubic(ns[k], 2.3);
        check_against_dense(ns[k], 1.0);
        check_against_dense(ns[k], 2.7);
    }
    check_cholesky();
    return check_summary("test_stress_ref");
}
