/*
 * document.h - the cfacs result document: one JSON document, the same for
 * the command line and (later) the daemon, written with the streaming
 * writer of jsonw.h (numbers in shortest round-trip form).
 *
 * Members: "airfoil" (smoothed geometry in the caller's frame: upper,
 * lower, coordinates in Selig order; the normalization transform),
 * "steps" (every diagnostic of method.md 4 per step, with its method and
 * the method's own diagnostics), "curvature" (per
 * surface: x and three-point curvature before and after, and the analytic
 * values), "summary" (geometry before and after), and "warnings". The
 * analysis-only document has no "steps". Schema: openapi.yaml,
 * components/schemas/ResultDocument. Reentrant, no I/O.
 */
#ifndef CFACS_API_DOCUMENT_H
#define CFACS_API_DOCUMENT_H

#include "api/jsonw.h"
#include "api/run.h"
#include "core/status.h"

#include <stddef.h>

/* Largest document written (bytes). */
#define DOCUMENT_MAX_BYTES ((size_t)64 << 20)

/* Writes the result document of a run (r from run_recipe, recipe the one
 * it ran, name the airfoil's name) into a malloc'd NUL-terminated string
 * *out of *len bytes; free with free(). With recipe NULL the document is
 * the analysis of the input (no "steps"; r->out_* equal r->in_*).
 * Errors: CF_ENOMEM, CF_ELIMIT (document too large). */
enum cf_status document_write(const struct run_result *r,
                              const struct recipe *recipe, const char *name,
                              char **out, size_t *len,
                              struct cf_error *err) CF_WARN_UNUSED;

/* Writes step k of the run r (0 <= k < r->n_steps) as one Step object of
 * the result document into w: every diagnostic of method.md 4, the
 * method, how the thickness stations were treated, and for CDISC steps
 * the "cdisc" object (sweeps run, scale factors). step is the recipe step
 * that ran (borrowed; its settings give the method's parameters). No
 * allocation beyond w's buffer; errors surface in jsonw_take. */
void document_write_step(struct jsonw *w, const struct run_result *r, int k,
                         const struct recipe_step *step);

/* Writes the member key (a GoalSearch object) of a search g for target
 * t (both borrowed) into w: the target, the range, the outcome, the
 * epsilon chosen and every evaluation. */
void document_write_goal(struct jsonw *w, const char *key,
                         const struct recipe_target *t,
                         const struct goal_result *g);

/* Name of a step outcome as it appears in the document ("reached",
 * "epsilon_too_large", ...). */
const char *document_outcome_name(enum cf_outcome outcome);

#endif /* CFACS_API_DOCUMENT_H */
