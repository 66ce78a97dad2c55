/*
 * jobspec.h - the body of POST /v1/jobs (docs/http-api.md, "Request
 * bodies"), validated up front and expanded into one recipe per variant,
 * plus the job-side documents built from api/ data: one result-table row
 * and the presets list.
 *
 * A job body is {"airfoil": A, "recipe": R}, {"airfoil": A, "variants":
 * [R, ...]} or {"airfoil": A, "recipe": R, "sweep": {"<pointer>": [v,
 * ...], ...}}, each with an optional "name". Everything a variant needs
 * is checked here, so a job accepted with 202 never fails on its input
 * format; what is kept is compact JSON text (the job store's format).
 * Reentrant: no global state, nothing printed.
 */
#ifndef CFACS_API_JOBSPEC_H
#define CFACS_API_JOBSPEC_H

#include "api/recipe.h"
#include "api/run.h"
#include "core/status.h"

#include <cJSON.h>
#include <stddef.h>

/* Most variants of a job (the "variants" list, or the sweep product). */
#define JOBSPEC_MAX_VARIANTS 1000
/* Most keys of a "sweep". */
#define JOBSPEC_MAX_SWEEP_KEYS 16
/* Longest "name", in bytes (excluding the NUL). */
#define JOBSPEC_NAME_MAX ((size_t)200)
/* Most bytes of recipe and parameter text a job may expand to (a 30 kB
 * recipe swept 1000 times stays below it; beyond is a limit error). */
#define JOBSPEC_MAX_TEXT_BYTES ((size_t)64 << 20)

/* A decoded job body. Caller-owned: jobspec_init, then a successful
 * jobspec_parse fills it, jobspec_clear frees it. Every string is
 * malloc'd, NUL-terminated compact JSON (name excepted) and owned. */
struct jobspec {
    char *name;        /* "name" as given (valid UTF-8), "" when absent */
    char *airfoil;     /* the "airfoil" object, for airfoil_json_parse */
    int n_variants;    /* 1..JOBSPEC_MAX_VARIANTS; 0 when empty */
    char **recipes;    /* [n_variants] recipe object of each variant (the
                          sweep values substituted), for recipe_parse */
    char **parameters; /* [n_variants] object mapping each sweep pointer
                          to the variant's value, in sweep key order;
                          "{}" without a sweep */
    char *canonical;   /* the whole body, to compare Idempotency-Key
                          retries: equal for bodies that differ only in
                          whitespace or number spelling (1.0 vs 1) */
};

/* Sets js empty (NULL pointers, 0 variants). NULL is a no-op. */
void jobspec_init(struct jobspec *js);

/* Frees what js owns and leaves it as jobspec_init does. NULL is a no-op.
 * Also frees a partly filled js. */
void jobspec_clear(struct jobspec *js);

/* Validates the job body doc (borrowed for the call) and fills out.
 *
 * Checks, collecting every error into errs (appended, not cleared; may
 * be NULL) with its RFC 6901 pointer: doc an object whose members are
 * "airfoil" (required; airfoil_json_parse at "/airfoil", result
 * discarded), "name" (a string of valid UTF-8, at most JOBSPEC_NAME_MAX
 * bytes), and exactly one of "recipe" (recipe_parse at "/recipe") or
 * "variants" (a non-empty array of at most JOBSPEC_MAX_VARIANTS recipes,
 * each at "/variants/<k>"); "sweep" only with "recipe". Unknown and
 * repeated members are errors.
 *
 * Sweep: an object of at most JOBSPEC_MAX_SWEEP_KEYS members; each key an
 * RFC 6901 pointer (~0 for '~', ~1 for '/') naming an existing member or
 * array element (decimal index, no leading zeros, no "-") of the base
 * recipe, or a new member of an existing object; no key may point inside
 * another's value; each value a non-empty array. The variants are the
 * Cartesian product, keys in document order, the first varying slowest;
 * more than JOBSPEC_MAX_VARIANTS is a limit error at "/sweep". Every
 * expanded recipe is validated; an error inside a swept value is reported
 * at that value ("/sweep/~1steps~10~1epsilon/2", with the recipe's
 * message, once however many variants share it), any other at the
 * recipe's pointer ("/recipe/..."), once per distinct message with the
 * first variant and the number of variants it occurs in. After 32
 * distinct errors checking stops, which an error at "/sweep" says.
 *
 * @param[out] out  treated as uninitialized; filled on success, left as
 *             jobspec_init leaves it on failure. Allocates; free with
 *             jobspec_clear.
 * @return CF_OK; CF_ELIMIT when every error is a limit (variants, sweep
 *         keys, expanded text, airfoil points); CF_ENOMEM on allocation
 *         failure; CF_EINVAL for any other error (or doc/out NULL).
 * Complexity O(size of doc + variants x recipe size). */
enum cf_status jobspec_parse(const cJSON *doc, struct jobspec *out,
                             struct recipe_errors *errs) CF_WARN_UNUSED;

/* Writes v (borrowed) as compact JSON text in a canonical form: no
 * whitespace, members in document order, numbers in shortest round-trip
 * form (numfmt.h; -0 stays "-0"), strings as jsonw writes them.
 * @param[out] out  malloc'd NUL-terminated text; NULL on failure
 * @param[out] len  its length; 0 on failure; may be NULL
 * @return CF_OK; CF_EINVAL for a NULL v, a non-finite number or a raw
 *         item; CF_ELIMIT for nesting deeper than JSONW_MAX_DEPTH;
 *         CF_ENOMEM. */
enum cf_status jobspec_compact(const cJSON *v, char **out, size_t *len,
                               struct cf_error *err) CF_WARN_UNUSED;

/* Writes the numeric part of one result-table row of a succeeded variant
 * as a compact JSON object: {"all_reached", "all_met", "max_change",
 * "steps": [{"surface", "method", "outcome", "met", "target_outcome"
 * (steps with a target only), "epsilon_target", "epsilon_achieved",
 * "max_abs_change", "roughness_before", "roughness_after", "thickness":
 * [{"x", "before", "after"}]}]}, one step per step run, non-finite
 * numbers as null. r comes from run_recipe (borrowed); recipe is the one
 * it ran (borrowed; may be NULL) and, when given, must have as many steps
 * as r.
 * @param[out] out  malloc'd NUL-terminated text; NULL on failure
 * @param[out] len  its length; 0 on failure; may be NULL
 * @return CF_OK; CF_EINVAL (NULL r or out, step counts that differ);
 *         CF_ENOMEM. */
enum cf_status jobspec_summary_row(const struct run_result *r,
                                   const struct recipe *recipe, char **out,
                                   size_t *len,
                                   struct cf_error *err) CF_WARN_UNUSED;

/* Writes the GET /v1/presets document: {"presets": [{"name",
 * "description", "steps": [step, ...]}]}, every preset recipe_preset
 * knows, in recipe_preset_name order. Each step is written with every
 * recipe member that applies to its surface ("surface", "method",
 * "epsilon", then "segment": [x_start, x_end], "thickness" when it holds
 * stations, "knot_reduction", "tau0", "tau", "alpha_bar" when set; or
 * "beta", "delta", "fix_le_point" for "le"), so {"steps": [...]} of a
 * preset is a recipe that recipe_parse reads back to the preset.
 * @param[out] out  malloc'd NUL-terminated text; NULL on failure
 * @param[out] len  its length; 0 on failure; may be NULL
 * @return CF_OK; CF_ENOMEM; CF_EINTERNAL if a listed preset does not
 *         expand. */
enum cf_status jobspec_presets_write(char **out, size_t *len,
                                     struct cf_error *err) CF_WARN_UNUSED;

#endif /* CFACS_API_JOBSPEC_H */
