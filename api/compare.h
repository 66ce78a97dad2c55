/*
 * compare.h - side-by-side comparison of smoothing methods: one airfoil,
 * one step description, every chosen method (CFACS and the baselines of
 * method.md 6) run at the same epsilon through the recipe path
 * (run_recipe), and one comparison document with the same diagnostics
 * for each (method.md 4, plus geometry change, curvature bias by chord
 * region, curvature extrema, blending at the segment ends, thickness).
 *
 * The comparison's curvature is the analytic curvature of the
 * representation x = t^(1/abar), y = f(t) at the data points (the
 * result document's "analytic_*" arrays). Schema: openapi.yaml,
 * components/schemas/CompareDocument. Implemented in compare.c (runs
 * and measures) and compare_doc.c (the document). Results are
 * caller-owned (compare_result_init / compare_result_clear); reentrant,
 * no I/O.
 */
#ifndef CFACS_API_COMPARE_H
#define CFACS_API_COMPARE_H

#include "api/airfoil_io.h"
#include "api/recipe.h"
#include "api/run.h"
#include "core/status.h"

#include <stdbool.h>
#include <stddef.h>

/* The chord regions of the curvature bias (normalized x): LE [0, 0.05),
 * midchord [0.05, 0.8), TE [0.8, 1]. The LE point itself has no
 * analytic curvature and is never counted. */
#define COMPARE_N_REGIONS 3
#define COMPARE_LE_END 0.05
#define COMPARE_TE_START 0.8

/* CDISC's sweep limit in a comparison unless the step sets one: high
 * enough that the early stop at epsilon, not the count, ends the run. */
#define COMPARE_CDISC_SWEEPS 10000

/* Largest document written (bytes). */
#define COMPARE_MAX_BYTES ((size_t)64 << 20)

/* One step description, shared by every method. */
struct compare_spec {
    enum recipe_surface surface;           /* RECIPE_UPPER or RECIPE_LOWER */
    double epsilon;                        /* shared target E, % of chord */
    double x_start, x_end;                 /* segment; 0, 1 = full chord */
    int n_stations;                        /* thickness stations */
    double stations[CF_MAX_STATIONS];      /* their x, each in (0, 1) */
    bool thickness_max;                    /* also the max-thickness station */
    enum cf_knot_reduction knot_reduction; /* CFACS's knot reduction */
    int n0;                                /* its fixed n0 (CF_KNOTS_FIXED) */
    double lambda;                         /* CDISC's lambda, (0, 1] */
    int sweeps;                            /* CDISC's sweep limit */
    enum cf_cdisc_param param;             /* CDISC's interpolation variable */
    int n_methods;                         /* methods to run, 1..3 */
    enum recipe_method methods[RECIPE_N_METHODS]; /* in order, distinct */
    double time_limit_ms;        /* per step (not CDISC); 0 = none */
    bool has_target;             /* epsilon is searched for CFACS by target
                           * (goal_seek.h), then shared by every method */
    struct recipe_target target; /* valid when has_target */
    /* bounds the whole comparison (run.h: budget is asked before each
     * method, so every method gets what the ones before it left); NULL:
     * none. Borrowed. */
    const struct run_observer *bound;
};

/* Curvature bias over one chord region: kappa_after - kappa_before at
 * the points of the treated surface whose x lies in the region and whose
 * curvature is finite before and after. */
struct compare_bias {
    int points;         /* points counted */
    double mean_change; /* mean signed change (NaN without points) */
    double rms_change;  /* root mean square change (NaN without points) */
};

/* Blending at one segment end: the total variation sum |kappa_{i+1} -
 * kappa_i| of the curvature over the four points around the junction of
 * the fixed and the free part (start: points n1-1, n1, n1+1, n1+2; end:
 * n2-2, n2-1, n2, n2+1; 1-based, n1 and n2 the last fixed points). A
 * bump at the junction adds twice its height. Undefined when the end is
 * the surface's end or the window reaches the LE point or past the TE. */
struct compare_blend {
    bool defined;  /* the window lies inside the surface */
    int index;     /* n1 or n2 (1-based) */
    int from, to;  /* the window's first and last point (1-based) */
    double x;      /* x of point index */
    double before; /* total variation before the step */
    double after;  /* and after it */
};

/* One method's run and what the comparison measured on it. */
struct compare_method {
    enum recipe_method method;                   /* which */
    struct recipe_step step;                     /* the step it ran */
    struct run_result run;                       /* its result (owned arrays) */
    struct compare_bias bias[COMPARE_N_REGIONS]; /* LE, midchord, TE */
    struct compare_blend blend[2];     /* segment start (n1), end (n2) */
    int extrema_before, extrema_after; /* curvature extrema, surface */
    int segment_extrema_before, segment_extrema_after; /* in n1..n2 */
};

/* A comparison. */
struct compare_result {
    struct compare_spec spec; /* what was compared (with a target: epsilon
                               * is the one the search chose) */
    bool has_goal;            /* a target was searched */
    struct goal_result goal;  /* the search (valid when has_goal) */
    int n_methods;            /* entries in m */
    struct compare_method *m; /* per method, spec order (owned) */
};

/* Fills s with the defaults: upper surface, full chord, no stations,
 * automatic knot reduction, lambda 0.5, COMPARE_CDISC_SWEEPS, param x,
 * every method (cfacs, smoothing_spline, cdisc), no time limit; epsilon
 * must still be set. */
void compare_spec_default(struct compare_spec *s);

/* The recipe step method m runs for spec: CFACS with the stations held
 * at their nearest points, the smoothing spline with them held likewise,
 * CDISC with epsilon as its early-stop target and, when there are
 * stations, its thickness rescaling (the paper's constrained CDISC).
 * @param[out] out the step (all of it defined) */
void compare_step(const struct compare_spec *spec, enum recipe_method m,
                  struct recipe_step *out);

/* Sets every member empty. NULL is a no-op. */
void compare_result_init(struct compare_result *r);

/* Frees what r owns and re-initializes it. NULL is a no-op. */
void compare_result_clear(struct compare_result *r);

/* Runs every method of spec on af (caller frame, borrowed; normalize as
 * for run_recipe) and measures the results. r must be initialized or
 * cleared; allocates its arrays (free with compare_result_clear).
 * Errors: CF_EINVAL (spec invalid: surface, methods; or geometry or
 * settings a method refuses, the message naming the method),
 * CF_ENOMEM, CF_ENUMERIC; r is cleared then. A method whose epsilon is
 * not reached is an outcome in its step. With a target, CFACS's search
 * runs first (r->goal) and every method then runs at the epsilon it
 * chose (the best one when unreachable). Cost: the methods' runs, plus
 * the search. */
enum cf_status compare_run(const struct airfoil_io_data *af, bool normalize,
                           const struct compare_spec *spec,
                           struct compare_result *r,
                           struct cf_error *err) CF_WARN_UNUSED;

/* Whether every method's step reached its epsilon. */
bool compare_is_all_reached(const struct compare_result *r);

/* Whether the comparison's target, if any, was met. */
bool compare_is_target_met(const struct compare_result *r);

/* Writes the comparison document of r (name: the airfoil's name) into a
 * malloc'd NUL-terminated string *out of *len bytes; free with free().
 * Errors: CF_ENOMEM, CF_ELIMIT (larger than COMPARE_MAX_BYTES). */
enum cf_status compare_document_write(const struct compare_result *r,
                                      const char *name, char **out, size_t *len,
                                      struct cf_error *err) CF_WARN_UNUSED;

#endif /* CFACS_API_COMPARE_H */
