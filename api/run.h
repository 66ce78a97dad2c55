/*
 * run.h - runs a recipe on an airfoil: normalization (method.md 1), the
 * steps in order on one core workspace, and the result mapped back to the
 * caller's frame, where every point no step changed is returned
 * bit-identical to the input (copied, never transformed back and forth).
 * Results are caller-owned (run_result_init/run_result_clear); reentrant,
 * no I/O.
 */
#ifndef CFACS_API_RUN_H
#define CFACS_API_RUN_H

#include "api/airfoil_io.h"
#include "api/goal_seek.h"
#include "api/recipe.h"
#include "api/summary.h"
#include "core/normalize.h"
#include "core/smoother.h"

#include <stdbool.h>
#include <stddef.h>

/* Run-wide warning bits. */
#define RUN_WARN_DUPLICATES 0x1u /* exact duplicate points were removed */
#define RUN_WARN_ROTATED 0x2u    /* the frame had to be rotated */
#define RUN_WARN_NONMONOTONE                                                   \
    0x4u /* a step left x non-increasing near the
                                   * LE: analytic curvature and summary of
                                   * the result are not available */
#define RUN_WARN_TE_CROSSING                                                   \
    0x8u /* the surfaces cross by noise next to a
                                   * closed TE (te_cross_*): smoothed as
                                   * given */

/* The rule for a crossing that is noise: the TE is closed (its two
 * points at most RUN_TE_NOISE_DEPTH apart), and the crossing lies within
 * the last RUN_TE_NOISE_POINTS points of a surface, by at most
 * RUN_TE_NOISE_DEPTH (chord units, normalized frame). */
#define RUN_TE_NOISE_POINTS 4
/* An upper-limit step whose E ends above its limit (the core's
 * accuracy_limit returns the closest checked iterate, which can lie
 * above epsilon) runs again at these fractions of the limit, in order,
 * and keeps the first result within it (else its first result); the
 * runs share the step's time limit. */
#define RUN_LIMIT_BACKOFF                                                      \
    {                                                                          \
        0.9, 0.7, 0.5, 0.25                                                    \
    }
#define RUN_LIMIT_RETRIES 4
#define RUN_TE_NOISE_DEPTH 1e-4

/* One surface, LE to TE (owned arrays). */
struct run_surface {
    double *x, *y; /* coordinates */
    int n;         /* points */
};

/* Curvature of one surface before and after the run, one value per point
 * (normalized frame): three-point with the LE value at 0 and NaN at the
 * TE; analytic with NaN at the LE. */
struct run_curvature {
    double *three_before, *three_after;       /* three-point curvature */
    double *analytic_before, *analytic_after; /* analytic (spline) */
};

/* Everything a run produces. */
struct run_result {
    struct run_surface in_upper, in_lower;         /* normalized input */
    struct run_surface out_upper, out_lower;       /* normalized result */
    struct run_surface caller_upper, caller_lower; /* result, caller frame */
    unsigned char *changed_upper, *changed_lower;  /* 1 where a step moved */
    struct cf_normalize_transform transform;       /* caller -> normalized */
    bool normalized;        /* normalization was applied */
    int removed_duplicates; /* points dropped by normalization */
    int n_steps;            /* steps run (all of the recipe on success) */
    enum recipe_surface step_surface[RECIPE_MAX_STEPS]; /* per step */
    enum recipe_method step_method[RECIPE_MAX_STEPS];   /* per step */
    struct cf_step_info step[RECIPE_MAX_STEPS];   /* per-step diagnostics */
    struct cf_cdisc_info cdisc[RECIPE_MAX_STEPS]; /* CDISC steps only:
                                                   * sweeps, scaling */
    enum recipe_epsilon_kind step_eps_kind[RECIPE_MAX_STEPS]; /* per step */
    double step_given[RECIPE_MAX_STEPS]; /* the epsilon the recipe gave
                                          * (for a limit, the limit) */
    int step_retries[RECIPE_MAX_STEPS];  /* limit steps: runs at a smaller
                                          * epsilon (RUN_LIMIT_BACKOFF) */
    bool step_met[RECIPE_MAX_STEPS];     /* the step did what its recipe asked
                                      * (outcome.h) */
    struct goal_result *goal; /* [RECIPE_MAX_STEPS], allocated when the
                               * recipe has a target step (NULL: none);
                               * entry k valid when step k has one */
    unsigned warnings;        /* RUN_WARN_* bits */
    double te_cross_depth;    /* deepest noise crossing at the TE (chord) */
    double te_cross_x;        /* its x (normalized frame) */
    int te_cross_point;       /* its point, 1-based on its surface */
    bool te_cross_lower;      /* that surface is the lower one */
    bool all_reached;         /* every step reached its epsilon */
    bool all_met; /* every step did what its recipe asked: the run is
                       * a success (exit 0) */
    struct run_curvature curv_upper, curv_lower;  /* analysis */
    struct summary summary_before, summary_after; /* geometry summaries */
    double max_change; /* largest point displacement (normalized) */
};

/* Sets every member empty. NULL is a no-op. */
void run_result_init(struct run_result *r);

/* Frees what r owns and re-initializes it. NULL is a no-op. */
void run_result_clear(struct run_result *r);

/* Runs recipe on the airfoil af (recipe with no steps: the analysis of
 * the input only) (caller frame, both surfaces LE to TE;
 * borrowed). Each upper or lower step runs its method: CFACS
 * (cf_smoother_surface), the smoothing spline or CDISC (core/baseline.h);
 * LE steps run cf_smoother_le. With normalize false the surfaces are
 * used as given and must start at the same point (0, 0). Surfaces that
 * cross are refused (CF_EINVAL naming the place) unless the crossing is
 * noise next to a closed TE (RUN_TE_NOISE_*: RUN_WARN_TE_CROSSING and
 * te_cross_*); points all at one x are refused as zero chord.
 * Allocates r's arrays (r must be
 * initialized or cleared). Errors: CF_EINVAL (geometry the method cannot
 * use, message names surface and point: non-increasing x, crossed
 * surfaces; or a step's settings), CF_ENOMEM,
 * CF_ENUMERIC. A step whose epsilon is not reached is an outcome
 * (r->all_reached false), not an error, and so is a segment that maps to
 * no free point (outcome no_free_point, the surface kept); whether each
 * step did what it was asked is in r->step_met and r->all_met. A CFACS
 * step with a target runs goal_seek_surface (r->goal). Cost: the steps'
 * cost. */
enum cf_status run_recipe(const struct airfoil_io_data *af, bool normalize,
                          const struct recipe *recipe, struct run_result *r,
                          struct cf_error *err) CF_WARN_UNUSED;

/* Watches a run step by step (tests use it to check each step's promises
 * against an independent reference) and may bound it. step_done is
 * called after each step that succeeded, before its result replaces the
 * geometry: k is the step (0-based), before the geometry the step
 * received and after the one it produced (normalized frame; borrowed for
 * the call only), info its diagnostics. budget is called before each
 * step k: a value > 0 becomes that step's wall-time budget in ms
 * (time_limit_ms of its method's settings, in place of the recipe's),
 * <= 0 stops the run before the step with CF_ELIMIT (the daemon passes
 * what is left of a request's deadline, and 0 once its client has gone).
 * Neither may call back into the run. */
struct run_observer {
    void (*step_done)(void *ctx, int k, const struct recipe_step *step,
                      const struct cf_airfoil *before,
                      const struct cf_airfoil *after,
                      const struct cf_step_info *info); /* NULL: none */
    double (*budget)(void *ctx, int k);                 /* NULL: none */
    void *ctx;                                          /* passed to both */
};

/* run_recipe with an observer (NULL: none, exactly run_recipe). */
enum cf_status run_recipe_observed(const struct airfoil_io_data *af,
                                   bool normalize, const struct recipe *recipe,
                                   const struct run_observer *obs,
                                   struct run_result *r,
                                   struct cf_error *err) CF_WARN_UNUSED;

#endif /* CFACS_API_RUN_H */
