/*
 * test_goal_seek.c - the search contract of goal-seeking surface steps
 * (api/goal_seek.h, R-RECIPE-011) on real shipped airfoils: the scan and
 * the bisection keep their bracket (every scan point below the chosen
 * epsilon fails, bracket_low fails within the stated resolution), the
 * range is respected, an unreachable target is reported with its best
 * epsilon, the search is deterministic, its result is exactly the
 * ordinary step at the chosen epsilon, and its counts are the step's
 * own. Single-threaded.
 */
#include "api/airfoil_io.h"
#include "api/goal_seek.h"
#include "api/outcome.h"
#include "core/normalize.h"
#include "tests/check.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A normalized airfoil (owned arrays). */
struct foil {
    double *xu, *yu, *xl, *yl;
    int nu, nl;
    struct cf_airfoil af;
};

static bool
foil_load(const char *name, struct foil *f)
{
    char path[160];
    struct airfoil_io_data d;
    struct cf_error err;
    memset(f, 0, sizeof *f);
    cf_error_init(&err);
    airfoil_io_init(&d);
    snprintf(path, sizeof path, "tests/data/airfoils/%s", name);
    if (airfoil_io_load(path, AIRFOIL_IO_AUTO, &d, &err) != CF_OK) {
        CHECK(false, "%s: %s", name, err.msg);
        return false;
    }
    int cap = (int)(d.upper.n + d.lower.n);
    f->xu = malloc(sizeof(double) * (size_t)cap);
    f->yu = malloc(sizeof(double) * (size_t)cap);
    f->xl = malloc(sizeof(double) * (size_t)cap);
    f->yl = malloc(sizeof(double) * (size_t)cap);
    int *su = malloc(sizeof(int) * (size_t)cap);
    int *sl = malloc(sizeof(int) * (size_t)cap);
    struct cf_normalize_result res;
    memset(&res, 0, sizeof res);
    res.capacity = cap;
    res.upper = (struct cf_normalize_surface){f->xu, f->yu, su, 0};
    res.lower = (struct cf_normalize_surface){f->xl, f->yl, sl, 0};
    struct cf_normalize_input in = {(int)d.upper.n, d.upper.x, d.upper.y,
                                    (int)d.lower.n, d.lower.x, d.lower.y};
    bool ok = su && sl && f->xu && f->yu && f->xl && f->yl &&
              cf_normalize_run(&in, &res, &err) == CF_OK;
    CHECK(ok, "%s: normalize: %s", name, err.msg);
    f->nu = res.upper.n;
    f->nl = res.lower.n;
    f->af = (struct cf_airfoil){f->nu, f->xu, f->yu, f->nl, f->xl, f->yl};
    free(su);
    free(sl);
    airfoil_io_clear(&d);
    return ok;
}

static void
foil_free(struct foil *f)
{
    free(f->xu);
    free(f->yu);
    free(f->xl);
    free(f->yl);
}

/* The target's ratio bound between the chosen epsilon and bracket_low. */
static double
resolution(const struct recipe_target *t)
{
    double span = log(t->eps_max / t->eps_min);
    int m = (int)ceil(span / log(GOAL_SCAN_RATIO)) + 1;
    m = m < 2 ? 2 : m > GOAL_SCAN_MAX ? GOAL_SCAN_MAX : m;
    return exp(span / (m - 1) / (double)(1 << GOAL_BISECT_STEPS));
}

/* Every evaluation inside the range, the bound on their number. */
static void
check_range(const char *what, const struct recipe_target *t,
            const struct goal_result *g)
{
    CHECK(g->n_evals >= 1 && g->n_evals <= GOAL_MAX_EVALS, "%s: %d evals",
          what, g->n_evals);
    for (int i = 0; i < g->n_evals; i++)
        CHECK(g->eval[i].epsilon >= t->eps_min * (1 - 1e-15) &&
                  g->eval[i].epsilon <= t->eps_max * (1 + 1e-15),
              "%s: eval %d epsilon %g outside [%g, %g]", what, i,
              g->eval[i].epsilon, t->eps_min, t->eps_max);
}

/* A met search: the chosen evaluation meets, every epsilon tried below
 * it fails (scan points and bisection lows alike), and bracket_low is
 * within the resolution. */
static void
check_bracket(const char *what, const struct recipe_target *t,
              const struct goal_result *g)
{
    CHECK(g->met && g->eval[g->chosen].meets &&
              g->epsilon == g->eval[g->chosen].epsilon,
          "%s: met at the chosen evaluation", what);
    for (int i = 0; i < g->n_evals; i++)
        if (g->eval[i].epsilon < g->epsilon)
            CHECK(!g->eval[i].meets, "%s: eval %d at %g < chosen %g meets",
                  what, i, g->eval[i].epsilon, g->epsilon);
    if (g->epsilon > t->eps_min) {
        CHECK(g->bracket_low > 0 && g->bracket_low < g->epsilon &&
                  g->epsilon / g->bracket_low <= resolution(t) * (1 + 1e-12),
              "%s: bracket [%g, %g] wider than %g", what, g->bracket_low,
              g->epsilon, resolution(t));
    } else {
        CHECK(g->bracket_low == 0.0 && g->n_evals == 1,
              "%s: met at the range's low end at once", what);
    }
}

/* The returned result is the ordinary step at the chosen epsilon, bit
 * for bit, with the step's own extrema count. */
static void
check_is_step(const char *what, cf_smoother *sm, const struct foil *f,
              const struct cf_surface_settings *s, const struct goal_result *g,
              const double *y, const struct cf_step_info *info)
{
    int n = s->surface == CF_UPPER ? f->nu : f->nl;
    double *v = malloc(sizeof(double) * (size_t)n);
    struct cf_surface_settings one = *s;
    struct cf_step_info in1;
    struct cf_error err;
    cf_error_init(&err);
    one.epsilon = g->epsilon;
    CHECK(v && cf_smoother_surface(sm, &f->af, &one, v, &in1, &err) == CF_OK,
          "%s: step at the chosen epsilon: %s", what, err.msg);
    CHECK(v && memcmp(v, y, sizeof(double) * (size_t)n) == 0,
          "%s: result is the step at epsilon %g", what, g->epsilon);
    CHECK(in1.extrema_after == g->eval[g->chosen].extrema &&
              info->extrema_after == in1.extrema_after &&
              info->epsilon_target == g->epsilon,
          "%s: counts are the step's (%d, %d)", what, in1.extrema_after,
          g->eval[g->chosen].extrema);
    free(v);
}

static void
test_met(cf_smoother *sm, struct foil *f, const char *name, enum cf_surface sf,
         int k)
{
    char what[96];
    snprintf(what, sizeof what, "%s %s <= %d", name,
             sf == CF_UPPER ? "upper" : "lower", k);
    struct cf_surface_settings s;
    cf_surface_settings_default(&s);
    s.surface = sf;
    struct recipe_target t = {k, 0, {{0}}, 0.001, 0.25, false};
    int n = sf == CF_UPPER ? f->nu : f->nl;
    double *y = malloc(sizeof(double) * (size_t)n);
    double *y2 = malloc(sizeof(double) * (size_t)n);
    struct cf_step_info info, info2;
    struct goal_result g, g2;
    struct cf_error err;
    cf_error_init(&err);
    enum cf_status st =
        goal_seek_surface(sm, &f->af, &s, &t, y, &info, &g, &err);
    CHECK(st == CF_OK, "%s: %s", what, err.msg);
    if (st == CF_OK) {
        check_range(what, &t, &g);
        check_bracket(what, &t, &g);
        check_is_step(what, sm, f, &s, &g, y, &info);
        /* deterministic: the same evaluations and the same result */
        st = goal_seek_surface(sm, &f->af, &s, &t, y2, &info2, &g2, &err);
        CHECK(st == CF_OK && memcmp(&g, &g2, sizeof g) == 0 &&
                  memcmp(y, y2, sizeof(double) * (size_t)n) == 0,
              "%s: deterministic", what);
    }
    free(y);
    free(y2);
}

/* No extremum at all on a wide monotone range of a noisy surface within
 * a small range: target_unreachable with the best evaluation returned,
 * and a remedy naming the range. */
static void
test_unreachable(cf_smoother *sm, struct foil *f)
{
    struct cf_surface_settings s;
    cf_surface_settings_default(&s);
    s.surface = CF_UPPER;
    struct recipe_target t = {0, 1, {{0.1, 0.9}}, 0.001, 0.002, false};
    double *y = malloc(sizeof(double) * (size_t)f->nu);
    struct cf_step_info info;
    struct goal_result g;
    struct cf_error err;
    cf_error_init(&err);
    CHECK(goal_seek_surface(sm, &f->af, &s, &t, y, &info, &g, &err) == CF_OK,
          "unreachable: %s", err.msg);
    check_range("unreachable", &t, &g);
    CHECK(!g.met && g.n_evals == 2, "unreachable: met %d after %d evals",
          g.met, g.n_evals);
    for (int i = 0; i < g.n_evals; i++) {
        const struct goal_eval *e = &g.eval[i], *b = &g.eval[g.chosen];
        CHECK(!e->meets, "unreachable: eval %d meets", i);
        CHECK(e->extrema + e->monotone_extrema >=
                  b->extrema + b->monotone_extrema,
              "unreachable: eval %d better than the chosen one", i);
    }
    check_is_step("unreachable", sm, f, &s, &g, y, &info);
    char buf[OUTCOME_REMEDY_SIZE];
    CHECK(!outcome_is_met(RECIPE_EPS_SEARCH, &info, &g, 0.002, false) &&
              strstr(outcome_remedy(RECIPE_EPS_SEARCH, RECIPE_UPPER, &info, &g,
                                    &t, 0.002, buf),
                     "raise \"max\""),
          "unreachable: remedy '%s'", buf);
    /* a count any result meets: the low end at once */
    struct recipe_target easy = {RECIPE_MAX_EXTREMA, 0, {{0}}, 0.0123, 0.2, false};
    CHECK(goal_seek_surface(sm, &f->af, &s, &easy, y, &info, &g, &err) ==
                  CF_OK &&
              g.met && g.n_evals == 1 && g.epsilon == 0.0123,
          "easy: met at the low end");
    /* the step's time limit bounds the whole search: with a budget the
     * first evaluation spends, no other one starts */
    struct cf_surface_settings quick = s;
    quick.time_limit_ms = 1e-3;
    struct recipe_target wide = {0, 1, {{0.1, 0.9}}, 0.001, 0.25, false};
    CHECK(goal_seek_surface(sm, &f->af, &quick, &wide, y, &info, &g, &err) ==
                  CF_OK &&
              g.n_evals == 1,
          "time budget shared: %d evaluations", g.n_evals);
    /* a bad range is refused */
    struct recipe_target bad = {3, 0, {{0}}, 0.2, 0.1, false};
    CHECK(goal_seek_surface(sm, &f->af, &s, &bad, y, &info, &g, &err) ==
              CF_EINVAL,
          "bad range refused");
    free(y);
}

/* A range far beyond what the jump bounds allow on s1223's upper
 * surface between 0.3 and 0.6 chord, whose bounded limit keeps four
 * curvature extrema: the first
 * step is epsilon_too_large, a larger epsilon cannot change more, so the
 * search stops there unreachable, and the remedy says so. */
static void
test_too_large(cf_smoother *sm, struct foil *f)
{
    struct cf_surface_settings s;
    cf_surface_settings_default(&s);
    s.surface = CF_UPPER;
    s.x_start = 0.3;
    s.x_end = 0.6;
    double *y = malloc(sizeof(double) * (size_t)f->nu);
    struct cf_step_info info;
    struct goal_result g;
    struct cf_error err;
    char buf[OUTCOME_REMEDY_SIZE];
    cf_error_init(&err);
    struct recipe_target big = {0, 0, {{0}}, 20.0, 90.0, false};
    enum cf_status st =
        goal_seek_surface(sm, &f->af, &s, &big, y, &info, &g, &err);
    CHECK(st == CF_OK && !g.met && g.n_evals == 1 &&
              g.eval[0].outcome == CF_EPSILON_TOO_LARGE,
          "too large: status %d, %d evals, outcome %d", st, g.n_evals,
          g.eval[0].outcome);
    outcome_remedy(RECIPE_EPS_SEARCH, RECIPE_UPPER, &info, &g, &big, 90.0,
                   buf);
    CHECK(strstr(buf, "jump bounds"), "too large: remedy '%s'", buf);
    /* it did all the bounds allow: met only where the target accepts
     * that (accept_bounds, the auto preset's choice) */
    CHECK(g.at_bounds &&
              !outcome_is_met(RECIPE_EPS_SEARCH, &info, &g, 90.0, false) &&
              outcome_is_met(RECIPE_EPS_SEARCH, &info, &g, 90.0, true),
          "at the bounds: met with accept_bounds only");
    free(y);
}

/* The monotone count is the curvature extrema inside the range. */
static void
test_monotone_count(void)
{
    enum { N = 41 };
    double x[N], y[N], k[N];
    for (int i = 0; i < N; i++) {
        x[i] = i / (double)(N - 1);
        /* a convex arc with one wiggle between 0.4 and 0.6 */
        y[i] = 0.2 * sqrt(x[i]) * (1 - x[i]) +
               (x[i] > 0.4 && x[i] < 0.6 ? 1e-3 * sin(20 * M_PI * x[i]) : 0);
    }
    struct recipe_target none = {-1, 0, {{0}}, 0.1, 0.2, false};
    struct recipe_target out = {-1, 1, {{0.7, 0.95}}, 0.1, 0.2, false};
    struct recipe_target in = {-1, 1, {{0.35, 0.65}}, 0.1, 0.2, false};
    CHECK(goal_monotone_extrema(x, y, N, CF_UPPER, &none, k) == 0,
          "no ranges: 0");
    CHECK(goal_monotone_extrema(x, y, N, CF_UPPER, &out, k) == 0,
          "smooth range: monotone");
    CHECK(goal_monotone_extrema(x, y, N, CF_UPPER, &in, k) >= 2,
          "wiggly range: extrema counted");
}

int
main(void)
{
    struct cf_error err;
    cf_error_init(&err);
    cf_smoother *sm = cf_smoother_create(2000, &err);
    CHECK(sm != NULL, "workspace: %s", err.msg);
    static const char *const files[] = {"du84132v.dat", "sc20714.dat",
                                        "s1223.dat", "whitcomb.dat"};
    for (size_t i = 0; sm && i < sizeof files / sizeof files[0]; i++) {
        struct foil f;
        if (foil_load(files[i], &f)) {
            test_met(sm, &f, files[i], CF_UPPER, 6);
            test_met(sm, &f, files[i], CF_LOWER, 8);
            test_met(sm, &f, files[i], CF_UPPER, 12);
            if (i == 1)
                test_unreachable(sm, &f);
            if (i == 2)
                test_too_large(sm, &f);
        }
        foil_free(&f);
    }
    test_monotone_count();
    cf_smoother_destroy(sm);
    return check_summary("test_goal_seek");
}
