/*
 * outcome.c - step success and remedies (outcome.h).
 *
 * An upper limit accepts any result whose E exceeds the limit by at most
 * OUTCOME_LIMIT_SLACK relatively: the core resolves E only to about 1e-4
 * on hard data (accuracy_limit, core/smoother.h), so that is the limit
 * itself as well as it can be resolved; every outcome keeps the jump
 * bounds, so E is all that is left to judge.
 */
#include "outcome.h"

#include <stdio.h>

bool
outcome_is_met(enum recipe_epsilon_kind kind, const struct cf_step_info *info,
               const struct goal_result *goal, double given, bool accept_bounds)
{
    switch (kind) {
    case RECIPE_EPS_EXACT:
        return info->reached;
    case RECIPE_EPS_LIMIT:
        return info->reached || info->outcome == CF_NO_FREE_POINT ||
               info->epsilon_achieved <= given * (1.0 + OUTCOME_LIMIT_SLACK);
    case RECIPE_EPS_SEARCH:
        return goal && (goal->met || (goal->at_bounds && accept_bounds));
    }
    return false;
}

/* The remedy of an epsilon step (exact or limit) by its outcome. */
static void
epsilon_remedy(enum recipe_epsilon_kind kind, enum recipe_surface sf,
               const struct cf_step_info *in, double given, char *buf)
{
    bool le = sf == RECIPE_LE;
    const char *surface = recipe_surface_name(sf);
    double eps = kind == RECIPE_EPS_LIMIT ? given : in->epsilon_target;
    switch (in->outcome) {
    case CF_EPSILON_TOO_LARGE:
        snprintf(buf, OUTCOME_REMEDY_SIZE,
                 "%s step: epsilon %g is more than the jump bounds let it "
                 "change (it reached %g); give a smaller epsilon, or "
                 "\"epsilon\": {\"max\": %g} to accept what the bounds allow.",
                 surface, eps, in->epsilon_achieved, eps);
        return;
    case CF_EPSILON_TOO_SMALL:
        snprintf(buf, OUTCOME_REMEDY_SIZE,
                 "%s step: knot reduction alone changes the surface by more "
                 "than epsilon %g; give a larger epsilon or "
                 "\"knot_reduction\": \"off\".",
                 surface, eps);
        return;
    case CF_NO_FREE_POINT:
        snprintf(buf, OUTCOME_REMEDY_SIZE,
                 le ? "%s step: the LE section has no free point on this "
                      "grid; raise \"delta\" to widen it, or give "
                      "\"epsilon\": {\"max\": %g} to accept it as it is."
                    : "%s step: the segment holds no free point on this "
                      "grid; widen \"segment\", or give \"epsilon\": "
                      "{\"max\": %g} to accept it as it is.",
                 surface, eps);
        return;
    case CF_SEARCH_LIMIT:
        snprintf(buf, OUTCOME_REMEDY_SIZE,
                 "%s step: the QP budget or the time limit ran out before "
                 "epsilon %g (it reached %g); allow more time or give a "
                 "smaller epsilon.",
                 surface, eps, in->epsilon_achieved);
        return;
    case CF_ACCURACY_LIMIT:
        if (kind == RECIPE_EPS_LIMIT)
            snprintf(buf, OUTCOME_REMEDY_SIZE,
                     "%s step: E is resolved only roughly on this data and "
                     "ends above the limit %g (at %g) at smaller epsilons "
                     "too; give a larger limit, \"epsilon\": {\"max\": "
                     "%g}, to accept it.",
                     surface, eps, in->epsilon_achieved, in->epsilon_achieved);
        else
            snprintf(buf, OUTCOME_REMEDY_SIZE,
                     "%s step: E can be resolved only to about 1e-4 of "
                     "epsilon %g on this data (it reached %g); give "
                     "\"epsilon\": {\"max\": %g} to accept the closest "
                     "result.",
                     surface, eps, in->epsilon_achieved, in->epsilon_achieved);
        return;
    case CF_REACHED:
        break;
    }
    buf[0] = '\0';
}

const char *
outcome_remedy(enum recipe_epsilon_kind kind, enum recipe_surface surface,
               const struct cf_step_info *info, const struct goal_result *goal,
               const struct recipe_target *target, double given, char *buf)
{
    buf[0] = '\0';
    if (outcome_is_met(kind, info, goal, given,
                       target && target->accept_bounds))
        return buf;
    if (kind != RECIPE_EPS_SEARCH || !goal || !target || goal->n_evals == 0) {
        epsilon_remedy(kind, surface, info, given, buf);
        return buf;
    }
    const char *name = recipe_surface_name(surface);
    const struct goal_eval *best = &goal->eval[goal->chosen];
    const struct goal_eval *last = &goal->eval[goal->n_evals - 1];
    if (last->outcome == CF_EPSILON_TOO_LARGE)
        snprintf(buf, OUTCOME_REMEDY_SIZE,
                 "%s step: the target is not met (best epsilon %g: %d "
                 "curvature extrema, %d in monotone ranges) and from "
                 "epsilon %g on the jump bounds stop the step; allow more "
                 "extrema or fewer monotone ranges.",
                 name, best->epsilon, best->extrema, best->monotone_extrema,
                 last->epsilon);
    else
        snprintf(buf, OUTCOME_REMEDY_SIZE,
                 "%s step: no epsilon in [%g, %g] meets the target (best "
                 "%g: %d curvature extrema, %d in monotone ranges); raise "
                 "\"max\" of \"epsilon\", allow more extrema or fewer "
                 "monotone ranges.",
                 name, target->eps_min, target->eps_max, best->epsilon,
                 best->extrema, best->monotone_extrema);
    return buf;
}
