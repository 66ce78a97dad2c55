/*
 * outcome.h - whether a step did what its recipe asked, and for one that
 * did not, the sentence telling the user what to change. One place for
 * the exit semantics of the command line, the result document and jobs:
 * an exact epsilon is to be reached; an upper limit ({"max": x}) is met
 * by any result whose E stays within it, such as a step the jump bounds
 * stop short of it (epsilon_too_large) or one with nothing to move
 * (no_free_point); a target step by target_met. Pure functions, static
 * strings; reentrant.
 */
#ifndef CFACS_API_OUTCOME_H
#define CFACS_API_OUTCOME_H

#include "api/goal_seek.h"
#include "api/recipe.h"
#include "core/smoother.h"

#include <stdbool.h>
#include <stddef.h>

/* Relative excess of E over an upper limit still taken as within it: the
 * core resolves E to about 1e-4 on hard data (accuracy_limit). */
#define OUTCOME_LIMIT_SLACK 1e-3

/* Bytes of a remedy sentence. */
#define OUTCOME_REMEDY_SIZE 320

/* Whether a step whose epsilon is meant as kind, with diagnostics info
 * (and goal, for RECIPE_EPS_SEARCH; else may be NULL), did what it was
 * asked. given is the epsilon the recipe gave (for a limit, the limit:
 * met by any result whose E is at most given, OUTCOME_LIMIT_SLACK
 * relative allowed for the core's resolution of E). A search is met by
 * target_met, or with accept_bounds (the target's) by ending where the
 * jump bounds stop the step. */
bool outcome_is_met(enum recipe_epsilon_kind kind,
                    const struct cf_step_info *info,
                    const struct goal_result *goal, double given,
                    bool accept_bounds);

/* Writes into buf (OUTCOME_REMEDY_SIZE bytes) one sentence naming what
 * the user can change for a step on surface that was not met (given as
 * for outcome_is_met); "" for a met one. Returns buf. */
const char *
outcome_remedy(enum recipe_epsilon_kind kind, enum recipe_surface surface,
               const struct cf_step_info *info, const struct goal_result *goal,
               const struct recipe_target *target, double given, char *buf);

#endif /* CFACS_API_OUTCOME_H */
