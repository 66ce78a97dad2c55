/*
 * stress_check.h - the stress test's independent checker: runs a recipe
 * through api/run.h with an observer and checks every promise of
 * issue 11 on each step and on the result, with its own dense reference
 * (stress_ref.h), never with core/'s spline or QP.
 *
 * Promises (stress_promise): no error on a valid input and recipe, no
 * NaN; points outside a step's free range bit-identical (and, in the
 * caller's frame, every point no step moved); (12) and (13) on the dense
 * jump map; the achieved epsilon and the outcome; x order after LE steps
 * and a valid result; n0 minimal where checkable; the step set-up (n1, n2,
 * stations, k1, k2) as method.md defines it. Reports are plain
 * caller-owned structs; reentrant, no output.
 */
#ifndef CFACS_TESTS_STRESS_CHECK_H
#define CFACS_TESTS_STRESS_CHECK_H

#include "api/airfoil_io.h"
#include "api/recipe.h"
#include "core/smoother.h"

#include <stdbool.h>

enum stress_promise {
    STRESS_P_ERROR = 0, /* 1: no error on valid input, no NaN */
    STRESS_P_UNTOUCHED, /* 2: fixed points bit-identical */
    STRESS_P_JUMP,      /* 3: (12) |(A v)_r| <= |(A y)_r| */
    STRESS_P_KNOTS,     /* 4: (13) (A v)_r = 0 for r >= n0 */
    STRESS_P_EPSILON,   /* 5: E recomputed = reported; outcome holds */
    STRESS_P_LE_ORDER,  /* 6: x strictly increasing after every step */
    STRESS_P_VALID,     /* 6: the result is accepted again as input */
    STRESS_P_N0,        /* 7: n0 minimal (where checkable) */
    STRESS_P_SETUP,     /* n1, n2, stations, k1, k2 as method.md says */
    STRESS_P_COUNT      /* number of promises; not one */
};

/* How the minimality of an auto n0 was settled. */
enum stress_n0_check {
    STRESS_N0_NA = 0,       /* not an auto step with n0 > 1 */
    STRESS_N0_PROVED,       /* dense bound: n0 - 1 is not admissible */
    STRESS_N0_HISTORY,      /* only the reported n0 history says so */
    STRESS_N0_INCONCLUSIVE, /* neither settles it */
    STRESS_N0_SUSPECT,      /* a point within rounding of feasibility for
                             * n0 - 1 has E <= 0.05 eps (no proof: the
                             * feasible set has an empty interior) */
    STRESS_N0_VIOLATED,     /* the history shows a smaller admissible n0 */
    STRESS_N0_KINDS         /* number of kinds */
};

/* Most violations kept per run (further ones are counted). */
#define STRESS_OUTCOMES 6 /* enum cf_outcome values, CF_ACCURACY_LIMIT last */
#define STRESS_MAX_VIOLATIONS 16
#define STRESS_MSG_SIZE 240

/* One broken promise. */
struct stress_violation {
    enum stress_promise promise; /* which */
    int step;                    /* 0-based step, -1 for the whole run */
    char msg[STRESS_MSG_SIZE];   /* what was seen */
};

/* What one step did (as reported) and what the checker measured. */
struct stress_step_stat {
    enum recipe_surface surface;   /* upper, lower or le */
    int n;                         /* points smoothed */
    enum cf_outcome outcome;       /* reported outcome */
    int n0;                        /* reported n0 (0: none) */
    double epsilon_achieved;       /* reported E */
    double max_abs_change;         /* reported max |v - y| */
    double rho;                    /* reported rho = theta / (1 - theta) */
    double elapsed_ms;             /* reported wall time */
    int factorizations;            /* reported banded factorizations */
    int qp_solves;                 /* reported QP solves */
    double jump_worst;             /* worst (12)/(13) excess / tolerance */
    enum stress_n0_check n0_check; /* how n0 minimality was settled */
};

/* Everything one run (airfoil x recipe) produced. */
struct stress_report {
    enum cf_status status;         /* run_recipe's status */
    char error[CF_ERROR_MSG_SIZE]; /* its message when not CF_OK */
    bool recipe_invalid; /* the recipe does not fit the geometry (a fixed
                          * n0 that conflicts with the fixed points, a
                          * segment with no free point): an invalid
                          * recipe, not a failure */
    int n_steps;         /* steps observed */
    struct stress_step_stat step[RECIPE_MAX_STEPS]; /* per step */
    int n_violations;                               /* kept in v */
    int more;                                       /* dropped past MAX */
    unsigned violated; /* bit (1u << promise) per broken promise */
    struct stress_violation v[STRESS_MAX_VIOLATIONS]; /* first ones */
    double wall_ms;                                   /* the whole run */
};

/* Name of a promise ("jump_bound", ...); "unknown" out of range. */
const char *stress_promise_name(enum stress_promise p);

/* Name of an outcome ("reached", ...); "unknown" out of range. */
const char *stress_outcome_name(enum cf_outcome o);

/* Runs recipe on af (borrowed; normalize as the input says) and checks
 * every promise; fills rep (cleared first). Returns true when every
 * promise held (an invalid recipe counts as held). Cost: the run plus
 * O(n^2) per step for the dense reference. */
bool stress_check_run(const struct airfoil_io_data *af, bool normalize,
                      const struct recipe *recipe, struct stress_report *rep);

#endif /* CFACS_TESTS_STRESS_CHECK_H */
