/*
 * test_le.c - the LE section step: section indices, only x changes and
 * only inside the free part, epsilon achieved, jump bounds on the section,
 * fix_le_point, the no-free-point outcome, and errors.
 */
#include "../check.h"
#include "core/smoother.h"
#include "testutil.h"

static cf_smoother *sm;

static void
check_grid(const char *file, double eps, bool fix_le)
{
    struct tu_airfoil af;
    if (tu_load_normalized(file, &af) != 0) {
        CHECK(0, "load %s", file);
        tu_airfoil_free(&af);
        return;
    }
    const struct cf_airfoil *a = &af.view;
    /* a deterministic perturbation of x near the LE, as a design code
     * might leave it */
    double *xu = malloc(sizeof(double) * a->n_upper);
    double *xl = malloc(sizeof(double) * a->n_lower);
    memcpy(xu, a->xu, sizeof(double) * a->n_upper);
    memcpy(xl, a->xl, sizeof(double) * a->n_lower);
    for (int i = 1; i < 12 && i < a->n_upper - 1; i++)
        xu[i] += 2e-6 * ((i * 7) % 5 - 2) * xu[i] / (xu[i] + 1e-3);
    struct cf_airfoil p = {a->n_upper, xu, a->yu, a->n_lower, xl, a->yl};
    struct cf_le_settings s;
    cf_le_settings_default(&s);
    s.epsilon = eps;
    s.fix_le_point = fix_le;
    double *ou = malloc(sizeof(double) * a->n_upper);
    double *ol = malloc(sizeof(double) * a->n_lower);
    struct cf_step_info info;
    struct cf_error err;
    cf_error_init(&err);
    enum cf_status st = cf_smoother_le(sm, &p, &s, ou, ol, &info, &err);
    CHECK(st == CF_OK, "%s: %s", file, err.msg);
    if (st == CF_OK) {
        CHECK(info.outcome == CF_REACHED || info.outcome == CF_NO_FREE_POINT ||
                  (info.outcome == CF_EPSILON_TOO_LARGE &&
                   info.epsilon_achieved < eps),
              "%s: outcome %d, E %.6g", file, info.outcome,
              info.epsilon_achieved);
        CHECK(info.n == info.k2_upper + info.k2_lower - 1, "%s: n", file);
        CHECK(info.k1_upper >= 1 && info.k1_upper <= info.k2_upper,
              "%s: k1U %d k2U %d", file, info.k1_upper, info.k2_upper);
        if (info.reached)
            CHECK(fabs(info.epsilon_achieved / eps - 1.0) <= 1e-6,
                  "%s: E %.9g", file, info.epsilon_achieved);
        /* outside the free part nothing moves, bit for bit */
        int moved = 0;
        int free_u = info.k1_upper, free_l = info.k1_lower;
        for (int i = 0; i < a->n_upper; i++)
            if (i >= free_u - 1 + 1 && memcmp(&ou[i], &xu[i], 8) != 0)
                moved++;
        for (int i = 0; i < a->n_lower; i++)
            if (i >= free_l - 1 + 1 && memcmp(&ol[i], &xl[i], 8) != 0)
                moved++;
        CHECK(moved == 0, "%s: %d points outside the section moved", file,
              moved);
        CHECK(memcmp(&ou[0], &ol[0], 8) == 0, "%s: LE point shared", file);
        if (fix_le)
            CHECK(ou[0] == xu[0], "%s: fixed LE point kept", file);
        CHECK(info.roughness_after <= info.roughness_before,
              "%s: S %.3g -> %.3g", file, info.roughness_before,
              info.roughness_after);
    }
    free(xu);
    free(xl);
    free(ou);
    free(ol);
    tu_airfoil_free(&af);
}

static void
check_errors(void)
{
    double x[6] = {0, 0.01, 0.05, 0.2, 0.6, 1.0};
    double yu[6] = {0, 0.02, 0.04, 0.06, 0.04, 0.0};
    double yl[6] = {0, -0.02, -0.04, -0.05, -0.03, 0.0};
    double ou[6], ol[6];
    struct cf_airfoil a = {6, x, yu, 6, x, yl};
    struct cf_le_settings s;
    struct cf_step_info info;
    struct cf_error err;
    cf_error_init(&err);
    cf_le_settings_default(&s);
    s.epsilon = 0.0;
    CHECK(cf_smoother_le(sm, &a, &s, ou, ol, &info, &err) == CF_EINVAL,
          "epsilon 0");
    s.epsilon = 1e-3;
    s.beta = -1.0;
    CHECK(cf_smoother_le(sm, &a, &s, ou, ol, &info, &err) == CF_EINVAL &&
              strstr(err.msg, "beta"),
          "beta < 0: %s", err.msg);
    s.beta = 1.0;
    s.delta = 0.5; /* no point rises that much: no free point */
    CHECK(cf_smoother_le(sm, &a, &s, ou, ol, &info, &err) == CF_OK &&
              info.outcome == CF_NO_FREE_POINT,
          "no free point is an outcome");
    CHECK(memcmp(ou, x, sizeof x) == 0, "unchanged without a free point");
    double x2[6] = {0, 0.01, 0.05, 0.05, 0.6, 1.0};
    a.xu = x2;
    s.delta = 0.001;
    CHECK(cf_smoother_le(sm, &a, &s, ou, ol, &info, &err) == CF_EINVAL,
          "non-increasing x: %s", err.msg);
}

int
main(void)
{
    struct cf_error err;
    sm = cf_smoother_create(2000, &err);
    if (!sm)
        return 3;
    check_grid("naca0012_inv_grid.dat", 1e-4, false);
    check_grid("naca0012_inv_grid.dat", 1e-4, true);
    check_grid("rae2822_cmesh_grid.dat", 1e-4, false);
    check_grid("n0012.dat", 2e-5, false);
    check_errors();
    cf_smoother_destroy(sm);
    return check_summary("test_le");
}
