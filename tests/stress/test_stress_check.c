/*
 * test_stress_check.c - the stress checker catches what it is meant to:
 * synthetic problems (stress_check_int.h) with a moved fixed point, a
 * grown jump, a knot-reduced row left non-zero, a wrong epsilon and a
 * wrong outcome are each flagged under the right promise, and a clean
 * problem is not.
 */
#include "tests/check.h"
#include "tests/stress/stress_check_int.h"

#include <math.h>
#include <string.h>

#define N 40

/* Sites, data and fixed set of the synthetic problem. */
static double t[N], y[N], v[N];
static unsigned char fixed[N];

static void
setup(void)
{
    for (int i = 0; i < N; i++) {
        double s = (double)i / (N - 1);
        t[i] = s * s * 0.93 + 0.07 * s;
        y[i] = 0.06 * sqrt(t[i]) * (1.0 - t[i]) + 2e-5 * sin(17.3 * i);
        fixed[i] = i < 3 || i >= N - 3;
    }
    memcpy(v, y, sizeof v);
}

/* Runs the problem checks and returns the promise bits broken. */
static unsigned
run(int n0, double eps, enum cf_outcome outcome, double e_reported)
{
    struct cf_step_info info;
    memset(&info, 0, sizeof info);
    info.outcome = outcome;
    info.reached = outcome == CF_REACHED;
    info.epsilon_achieved = e_reported;
    struct stress_problem pb = {N, t, y, v, fixed, n0, eps, false, &info};
    struct stress_report rep;
    memset(&rep, 0, sizeof rep);
    struct stress_step_stat st;
    memset(&st, 0, sizeof st);
    CHECK(stress_check_problem(&pb, 0, &st, &rep), "set up");
    return rep.violated;
}

static double
e_of(void)
{
    double ss = 0.0;
    for (int i = 0; i < N; i++)
        ss += (y[i] - v[i]) * (y[i] - v[i]);
    return 100.0 * sqrt(ss / N);
}

int
main(void)
{
    setup();
    unsigned b = run(0, 0.01, CF_NO_FREE_POINT, 0.0);
    CHECK(b == 0, "unchanged data: bits %#x", b);
    b = run(0, 0.01, CF_REACHED, 0.0);
    CHECK(b == 1u << STRESS_P_EPSILON, "E 0 reported reached: bits %#x", b);

    v[1] += 1e-3;
    b = run(0, 0.01, CF_SEARCH_LIMIT, e_of());
    CHECK(b & (1u << STRESS_P_UNTOUCHED), "moved fixed point: bits %#x", b);
    setup();

    v[20] += 1e-4; /* a spike grows the jumps around it */
    b = run(0, 0.01, CF_SEARCH_LIMIT, e_of());
    CHECK(b == 1u << STRESS_P_JUMP, "spike: bits %#x", b);
    double e = e_of();
    b = run(0, e * (1.0 + 1e-7), CF_REACHED, e);
    CHECK(b == 1u << STRESS_P_JUMP, "spike reached: bits %#x", b);
    b = run(0, e * 1.01, CF_REACHED, e);
    CHECK(b & (1u << STRESS_P_EPSILON), "1 %% off reached: bits %#x", b);
    b = run(0, e * 0.99, CF_EPSILON_TOO_LARGE, e);
    CHECK(b & (1u << STRESS_P_EPSILON), "too large above eps: bits %#x", b);
    b = run(0, e, CF_SEARCH_LIMIT, e * (1.0 + 1e-6));
    CHECK(b & (1u << STRESS_P_EPSILON), "E misreported: bits %#x", b);
    setup();

    b = run(30, 0.01, CF_SEARCH_LIMIT, 0.0); /* rows 30.. not zero */
    CHECK(b == 1u << STRESS_P_KNOTS, "knot rows: bits %#x", b);
    return check_summary("test_stress_check");
}
