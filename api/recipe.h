/*
 * recipe.h - smoothing recipes: an ordered list of steps (upper, lower or
 * LE section) read from JSON and validated into core settings (method.md 5).
 *
 * A recipe is {"steps": [...]} or {"preset": "cleanup"}. An upper or lower
 * step runs CFACS (core/smoother.h) or one of the baselines of method.md 6
 * (core/baseline.h), chosen by its "method"; LE section steps are CFACS
 * only. Validation never stops at the first problem: every error is
 * collected with the RFC 6901 JSON pointer of the offending value and a
 * sentence. All structs are fixed-size and caller-owned; nothing here
 * allocates, prints or keeps global state, so every function is reentrant.
 */
#ifndef CFACS_API_RECIPE_H
#define CFACS_API_RECIPE_H

#include "core/baseline.h"
#include "core/smoother.h"
#include "core/status.h"

#include <cJSON.h>
#include <stdbool.h>

/* Most steps a recipe may hold. */
#define RECIPE_MAX_STEPS 64
/* Most errors kept in a struct recipe_errors; further ones are counted. */
#define RECIPE_MAX_ERRORS 64
/* Buffer sizes of one error (longer pointers/messages are truncated at a
 * UTF-8 character boundary, so the text stays valid UTF-8). */
#define RECIPE_POINTER_SIZE 128
#define RECIPE_MESSAGE_SIZE 200
/* Buffer size of a preset name. */
#define RECIPE_PRESET_SIZE 32

/* What a step treats. */
enum recipe_surface {
    RECIPE_UPPER = 0, /* upper surface step (method.md 2) */
    RECIPE_LOWER = 1, /* lower surface step (method.md 2) */
    RECIPE_LE = 2,    /* LE section step (method.md 3) */
};

/* The smoothing method of a step ("method" in JSON). */
enum recipe_method {
    RECIPE_CFACS = 0,            /* "cfacs": method.md 2 and 3 */
    RECIPE_SMOOTHING_SPLINE = 1, /* "smoothing_spline": method.md 6 */
    RECIPE_CDISC = 2,            /* "cdisc": method.md 6 */
};

/* Number of methods (enum recipe_method runs 0 .. RECIPE_N_METHODS - 1). */
#define RECIPE_N_METHODS 3

/* Most monotone sub-ranges of a curvature target. */
#define RECIPE_MAX_MONOTONE 8
/* The search range a target takes when its step gives no "min" or no
 * "max" in "epsilon" (percent of chord). */
#define RECIPE_TARGET_EPS_MIN 0.0005
#define RECIPE_TARGET_EPS_MAX 0.5
/* Largest "max_extrema" accepted. */
#define RECIPE_MAX_EXTREMA 100000

/* How a step's "epsilon" is meant. */
enum recipe_epsilon_kind {
    RECIPE_EPS_EXACT = 0,  /* a number: the step is to reach it */
    RECIPE_EPS_LIMIT = 1,  /* {"max": x}: a change of at most x; a step
                            * the bounds stop short of x (epsilon_too_large,
                            * no_free_point) did all it may */
    RECIPE_EPS_SEARCH = 2, /* with a "target": the range searched */
};

/* A curvature target of a CFACS upper or lower step ("target"): met by a
 * result with at most max_extrema local extrema of the three-point
 * curvature in the segment (the step's curvature_extrema_after) and no
 * extremum inside any monotone range. */
struct recipe_target {
    int max_extrema; /* -1: no count limit */
    int n_monotone;  /* ranges in use, 0..RECIPE_MAX_MONOTONE */
    double monotone[RECIPE_MAX_MONOTONE][2]; /* [x_a, x_b], chord */
    double eps_min, eps_max;                 /* search range, 0 < min < max */
    bool accept_bounds; /* "accept_bounds": a search that ends where the
                         * jump bounds stop the step (epsilon_too_large)
                         * did all they allow, and is met without the
                         * count (the auto preset's choice) */
};

/* One validated step. surface and method select the member of the union:
 * le for RECIPE_LE (always CFACS), else surf, spline or cdisc by method. */
struct recipe_step {
    enum recipe_surface surface;       /* what the step treats */
    enum recipe_method method;         /* smoothing method */
    enum recipe_epsilon_kind eps_kind; /* how "epsilon" is meant */
    bool has_target;                   /* a "target" (CFACS surface only;
                                        * eps_kind RECIPE_EPS_SEARCH) */
    struct recipe_target target;       /* valid when has_target */
    union {
        struct cf_surface_settings surf;            /* upper/lower CFACS */
        struct cf_le_settings le;                   /* RECIPE_LE */
        struct cf_smoothing_spline_settings spline; /* smoothing spline */
        struct cf_cdisc_settings cdisc;             /* CDISC */
    };
};

/* A validated recipe. */
struct recipe {
    int n_steps;                                /* steps in use, 1..MAX */
    struct recipe_step steps[RECIPE_MAX_STEPS]; /* in execution order */
    char preset[RECIPE_PRESET_SIZE];            /* preset used, "" if none */
};

/* One validation error. */
struct recipe_error {
    char pointer[RECIPE_POINTER_SIZE]; /* RFC 6901 pointer, "/recipe/..." */
    char message[RECIPE_MESSAGE_SIZE]; /* one sentence saying what is wrong */
};

/* A capped list of validation errors, in document order. */
struct recipe_errors {
    int count;   /* entries in e, 0..MAX */
    int more;    /* errors dropped past MAX */
    int n_limit; /* of all the errors, those recipe_parse recorded as a
                    * count limit (steps, stations) */
    struct recipe_error e[RECIPE_MAX_ERRORS]; /* the kept errors */
};

/* Empties an error list. NULL is a no-op. */
void recipe_errors_init(struct recipe_errors *errs);

/* Appends an error (or counts it in errs->more when the list is full), so
 * callers validating a larger document can share one list. pointer NULL
 * means "". NULL errs is a no-op. */
void recipe_errors_add(struct recipe_errors *errs, const char *pointer,
                       const char *fmt, ...) CF_PRINTF(3, 4);

/* Total number of errors recorded, kept or dropped. */
int recipe_errors_total(const struct recipe_errors *errs);

/* Validates the recipe object json (borrowed for the call) and fills out.
 * prefix is the JSON pointer of json inside the caller's document ("" for
 * the root, "/recipe" when embedded); every error pointer starts with it.
 * Errors are appended to errs without clearing it first (call
 * recipe_errors_init), so several parts of a document can share a list;
 * errs may be NULL when only the status matters.
 * Checks types, finiteness, ranges, unknown and duplicate fields, fields
 * that do not apply to the step's surface or method, the step limit and
 * presets; the n0 upper bound and geometry-dependent checks are left to
 * the core.
 * "epsilon" is a number (exact: the step is to reach it) or {"max": x}
 * (an upper limit: the step changes the surface by x, or by as much as
 * its bounds allow when that is less). A CFACS upper or lower step may
 * give "target" {"max_extrema": K, "monotone": [[x_a, x_b], ...]} (at
 * least one of the two) instead of a number: then "epsilon" is optional
 * and, when given, the search range {"min": a, "max": b} (either may be
 * omitted: RECIPE_TARGET_EPS_MIN / _MAX; a < b); see goal_seek.h.
 * Fields by method of an upper or lower step (all take "surface",
 * "method", "segment" and "alpha_bar"):
 *   cfacs: "epsilon" (required unless "target"), "target", "thickness"
 *     {"at", "max", "mode"}, "knot_reduction", "tau0", "tau";
 *   smoothing_spline: "epsilon" (required), "thickness" {"at", "max",
 *     "hold"} ("hold", default true, holds the point nearest each station
 *     as CFACS's nearest mode; false only reports the thickness there);
 *   cdisc: "epsilon" (optional: the sweeps stop at the first one whose E
 *     reaches it; without it all sweeps run), "lambda" (0, 1], "sweeps"
 *     1..CF_CDISC_MAX_SWEEPS, "param" "x" | "t", "thickness" {"at",
 *     "max"} (reported), "rescale_thickness" (default false; true scales
 *     the surface afterwards to give back the thickness at the stations,
 *     which moves points outside the segment; needs a station).
 * An "le" step takes "surface", "epsilon", "method" ("cfacs" only),
 * "beta", "delta" and "fix_le_point".
 * Returns CF_OK; CF_ELIMIT when every error this call recorded is a count
 * limit (more than RECIPE_MAX_STEPS steps, more than CF_MAX_STATIONS
 * stations), CF_EINVAL when it recorded any other; then out holds no
 * steps (n_steps 0, preset ""). Cost O(size of json). */
enum cf_status recipe_parse(const cJSON *json, const char *prefix,
                            struct recipe *out,
                            struct recipe_errors *errs) CF_WARN_UNUSED;

/* Expands the named preset into out ("cleanup": upper full chord epsilon
 * at most 0.001, lower full chord at most 0.01, LE section at most 0.001,
 * all as upper limits; "auto": a curvature target on each surface, then
 * the LE section; all else default; see recipe.c for the figures).
 * CF_EINVAL for an unknown name (out then holds no steps). */
enum cf_status recipe_preset(const char *name, struct recipe *out,
                             struct cf_error *err) CF_WARN_UNUSED;

/* Number of presets recipe_preset knows (at least 1). */
int recipe_preset_count(void);

/* Name of preset i (0 <= i < recipe_preset_count(), in a fixed order),
 * as recipe_preset takes it; NULL out of range. Static string. */
const char *recipe_preset_name(int i);

/* One sentence describing preset i; NULL out of range. Static string. */
const char *recipe_preset_description(int i);

/* "upper", "lower" or "le"; "unknown" out of range. Static string. */
const char *recipe_surface_name(enum recipe_surface surface);

/* "cfacs", "smoothing_spline" or "cdisc"; "unknown" out of range. Static
 * string. */
const char *recipe_method_name(enum recipe_method method);

/* Sets the wall-time budget (ms, > 0; 0 = none) of every step of r:
 * time_limit_ms of its method's settings (the core checks it between QP
 * solves, or between CDISC sweeps). NULL is a no-op. */
void recipe_set_time_limit(struct recipe *r, double ms);

/* The same for one step (not NULL). */
void recipe_step_set_time_limit(struct recipe_step *s, double ms);

#endif /* CFACS_API_RECIPE_H */
