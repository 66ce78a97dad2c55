/*
 * goal_seek.h - a CFACS surface step that finds its own epsilon: the
 * paper's Step 3 ("if the curvature is not smooth enough, raise epsilon
 * and repeat") as a bounded, deterministic bracketing search over
 * ordinary core steps (core/smoother.h), one workspace reused for every
 * evaluation. Results are plain caller-owned structs; reentrant, no I/O.
 */
#ifndef CFACS_API_GOAL_SEEK_H
#define CFACS_API_GOAL_SEEK_H

#include "api/recipe.h"
#include "core/smoother.h"
#include "core/status.h"

#include <stdbool.h>

/* Points of the geometric scan at most (the range's ends included). */
#define GOAL_SCAN_MAX 7
/* Bisection steps on the first bracket that meets the target. */
#define GOAL_BISECT_STEPS 4
/* Most evaluations of one search (each one ordinary step). */
#define GOAL_MAX_EVALS (GOAL_SCAN_MAX + GOAL_BISECT_STEPS)
/* Largest ratio between neighbouring scan points. */
#define GOAL_SCAN_RATIO 4.0

/* One evaluation: the step at one epsilon. */
struct goal_eval {
    double epsilon;          /* the epsilon the step ran with */
    enum cf_outcome outcome; /* the step's outcome there */
    double epsilon_achieved; /* its E */
    int extrema;             /* curvature extrema in the segment, as the
                              * step counts them (extrema_after) */
    int monotone_extrema;    /* extrema inside the target's monotone
                              * ranges (0: all monotone) */
    bool meets;              /* the target holds at this epsilon */
};

/* What a search did. */
struct goal_result {
    bool met;           /* target_met: eval[chosen] meets the target */
    int chosen;         /* index of the returned evaluation: the smallest
                       * meeting epsilon found, or when none meets the
                       * best one (fewest excess extrema, then smallest
                       * epsilon) */
    double epsilon;     /* eval[chosen].epsilon */
    double bracket_low; /* met above eps_min: the largest epsilon tried
                         * below the chosen one that does not meet (the
                         * resolution is epsilon / bracket_low); else 0 */
    bool at_bounds;     /* not met, and the search ended where the jump
                         * bounds stop the step (epsilon_too_large): no
                         * larger epsilon changes more */
    int n_evals;        /* evaluations run, 1..GOAL_MAX_EVALS */
    struct goal_eval eval[GOAL_MAX_EVALS]; /* in the order run */
};

/* Runs the surface step s (its epsilon is ignored) on af (borrowed)
 * with the target t: a geometric scan of t->eps_min .. t->eps_max
 * upward (evenly spaced in log epsilon, neighbours at most
 * GOAL_SCAN_RATIO apart, at most GOAL_SCAN_MAX points: a range wider
 * than GOAL_SCAN_RATIO^6 spreads 7 points wider) that stops at the
 * first point meeting the target or at a step whose outcome is
 * epsilon_too_large (larger epsilons give the same result), then
 * GOAL_BISECT_STEPS bisections in log epsilon of the bracket between
 * the last point that does not meet and the first that does. "Smallest"
 * is in this sense: every scan point below the chosen epsilon fails, and
 * so does bracket_low, within a ratio of q^(1/2^GOAL_BISECT_STEPS) of it,
 * q the scan's neighbour ratio (at most 4^(1/16) = 1.09); the count
 * is not monotone in epsilon, so a smaller meeting epsilon between scan
 * points is not excluded. The chosen evaluation's result is written to
 * y_out and its diagnostics to info. The step's time_limit_ms (if any)
 * is the budget of the whole search: each evaluation gets what is left,
 * and none starts once it is spent (those run so far are then judged as
 * above). Deterministic without a time limit: the same input gives the
 * same evaluations. Allocates two surface-sized buffers for the
 * call. Errors: those of cf_smoother_surface (the first evaluation that
 * fails ends the search), CF_ENOMEM, CF_EINVAL (NULL argument or a range
 * without 0 < eps_min < eps_max). Cost: at most GOAL_MAX_EVALS steps. */
enum cf_status goal_seek_surface(cf_smoother *sm, const struct cf_airfoil *af,
                                 const struct cf_surface_settings *s,
                                 const struct recipe_target *t, double *y_out,
                                 struct cf_step_info *info,
                                 struct goal_result *res,
                                 struct cf_error *err) CF_WARN_UNUSED;

/* Extrema of the three-point curvature of the surface (x, y, n; LE to TE)
 * inside the target's monotone ranges, counted by cf_curvature_counts as
 * the step counts its own (kappa: scratch of n entries). 0 without
 * ranges. */
int goal_monotone_extrema(const double *x, const double *y, int n,
                          enum cf_surface side, const struct recipe_target *t,
                          double *kappa);

#endif /* CFACS_API_GOAL_SEEK_H */
