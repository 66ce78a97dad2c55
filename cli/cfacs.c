/*
 * cfacs.c - the `cfacs` command: smooth airfoil files offline.
 *
 *   cfacs smooth [--recipe FILE | --preset NAME] [--step JSON]...
 *                [--format json|selig|lednicer] [--decimals N] [-o OUT]
 *                [--report FILE] INPUT
 *   cfacs curvature [-o OUT] INPUT
 *   cfacs compare (--step JSON [--methods LIST] | --request FILE) [-o OUT]
 *                 [INPUT]
 *   cfacs check CASES.json
 *
 * INPUT is a file or "-" (stdin) holding an airfoil coordinate file or a
 * JSON airfoil document (recognised by its leading '{'). Exit status: 0
 * success (every step did what it was asked: an exact epsilon reached,
 * an upper limit kept, a target met; api/outcome.h), 1 a step did not
 * (the result is still written, and stderr names what to change per
 * step), 2 bad input (message on stderr), 3 internal error.
 */
#include "api/airfoil_io.h"
#include "api/airfoil_json.h"
#include "api/document.h"
#include "api/outcome.h"
#include "api/recipe.h"
#include "api/run.h"
#include "check_cmd.h"
#include "cli_io.h"
#include "compare_cmd.h"
#include "core/curvature.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_STEP_OPTIONS 64

static const char usage_smooth[] =
    "usage: cfacs smooth [--recipe FILE | --preset NAME] [--step JSON]...\n"
    "                    [--format json|selig|lednicer] [--decimals N]\n"
    "                    [-o OUT] [--report FILE] INPUT\n"
    "Smooths INPUT (an airfoil file or a JSON airfoil document; - for\n"
    "stdin) with a recipe (default: --preset cleanup). --step adds a step\n"
    "given as JSON, e.g. '{\"surface\":\"upper\",\"epsilon\":0.01}'.\n"
    "--format json (default) writes the result document; selig or lednicer\n"
    "writes coordinates (--decimals N rounds them) and --report the\n"
    "document beside them. Presets: cleanup (the paper's clean-up, upper\n"
    "limits) and auto (each surface's epsilon searched for a clean\n"
    "curvature, then the LE). Exit 0 ok (every step did what it was\n"
    "asked), 1 a step did not (stderr names what to change), 2 bad input,\n"
    "3 internal error.\n";
static const char usage_curvature[] =
    "usage: cfacs curvature [-o OUT] INPUT\n"
    "Writes the curvature and roughness report of INPUT (the result\n"
    "document without steps).\n";
static const char usage_check[] =
    "usage: cfacs check CASES.json\n"
    "Runs reference cases and prints kind input max_dev_rel n0 ok|FAIL.\n";
static const char usage_main[] =
    "usage: cfacs smooth|curvature|compare|check ... (cfacs COMMAND "
    "--help)\n";

/* Options of smooth and curvature. */
struct options {
    const char *recipe_file;              /* --recipe */
    const char *preset;                   /* --preset */
    const char *steps[MAX_STEP_OPTIONS];  /* --step, in order */
    int n_steps;                          /* how many --step */
    enum airfoil_io_format format;        /* AUTO means json output */
    int decimals;                         /* -1: full precision */
    const char *out;                      /* -o, NULL: stdout */
    const char *report;                   /* --report */
    const char *input;                    /* INPUT */
};

static int
parse_options(int argc, char **argv, bool smooth, struct options *o)
{
    memset(o, 0, sizeof *o);
    o->decimals = -1;
    o->format = AIRFOIL_IO_AUTO;
    for (int i = 2; i < argc; i++) {
        const char *a = argv[i];
        bool has_value = i + 1 < argc;
        if (strcmp(a, "-o") == 0 && has_value) {
            o->out = argv[++i];
        } else if (smooth && strcmp(a, "--recipe") == 0 && has_value) {
            o->recipe_file = argv[++i];
        } else if (smooth && strcmp(a, "--preset") == 0 && has_value) {
            o->preset = argv[++i];
        } else if (smooth && strcmp(a, "--step") == 0 && has_value) {
            if (o->n_steps == MAX_STEP_OPTIONS)
                return cli_bad("at most %d --step options", MAX_STEP_OPTIONS);
            o->steps[o->n_steps++] = argv[++i];
        } else if (smooth && strcmp(a, "--report") == 0 && has_value) {
            o->report = argv[++i];
        } else if (smooth && strcmp(a, "--format") == 0 && has_value) {
            const char *f = argv[++i];
            if (strcmp(f, "json") == 0)
                o->format = AIRFOIL_IO_AUTO;
            else if (strcmp(f, "selig") == 0)
                o->format = AIRFOIL_IO_SELIG;
            else if (strcmp(f, "lednicer") == 0)
                o->format = AIRFOIL_IO_LEDNICER;
            else
                return cli_bad("unknown --format '%s' (json, selig, "
                               "lednicer)", f);
        } else if (smooth && strcmp(a, "--decimals") == 0 && has_value) {
            char *end = NULL;
            long d = strtol(argv[++i], &end, 10);
            if (!end || *end || d < 0 || d > AIRFOIL_IO_MAX_DECIMALS)
                return cli_bad("--decimals '%s' must be an integer 0..30",
                               argv[i]);
            o->decimals = (int)d;
        } else if (a[0] == '-' && a[1] != '\0') {
            return cli_bad("unknown or incomplete option '%s' (see --help)",
                           a);
        } else if (!o->input) {
            o->input = a;
        } else {
            return cli_bad("more than one INPUT ('%s')", a);
        }
    }
    if (!o->input)
        return cli_bad("%s", "no INPUT given (a file, or - for stdin)");
    if (o->recipe_file && o->preset)
        return cli_bad("%s", "--recipe and --preset exclude each other");
    if (o->decimals >= 0 && o->format == AIRFOIL_IO_AUTO)
        return cli_bad("%s", "--decimals applies to --format selig or "
                             "lednicer");
    if (o->report && o->format == AIRFOIL_IO_AUTO)
        return cli_bad("%s", "--report applies to --format selig or "
                             "lednicer");
    return 0;
}

/* The recipe: --recipe or --preset (default cleanup), then --step ones. */
static int
build_recipe(const struct options *o, struct recipe *r)
{
    struct cf_error err;
    cf_error_init(&err);
    struct recipe_errors errs;
    recipe_errors_init(&errs);
    cJSON *doc = NULL;
    memset(r, 0, sizeof *r);
    if (o->recipe_file) {
        size_t len;
        const char *why;
        char *text = check_cmd_slurp(o->recipe_file, CLI_MAX_INPUT, &len, &why);
        if (!text)
            return cli_bad("cannot read the recipe file (%s)", why);
        enum cf_status st = airfoil_json_doc_parse(text, len, &doc, &err);
        free(text);
        if (st != CF_OK)
            return cli_bad("recipe file: %s", err.msg);
        if (recipe_parse(doc, "", r, &errs) != CF_OK) {
            cli_print_field_errors(&errs);
            cJSON_Delete(doc);
            return EXIT_BAD_INPUT;
        }
        cJSON_Delete(doc);
    } else if (o->preset || o->n_steps == 0) {
        if (recipe_preset(o->preset ? o->preset : "cleanup", r, &err) !=
            CF_OK)
            return cli_bad("%s", err.msg);
    }
    if (o->n_steps == 0)
        return 0;
    /* the --step options, validated together as {"steps": [...]} */
    cJSON *wrap = cJSON_CreateObject(), *arr = cJSON_AddArrayToObject(wrap,
                                                                      "steps");
    int rc = 0;
    for (int k = 0; k < o->n_steps && !rc; k++) {
        cJSON *step = NULL;
        size_t len = strlen(o->steps[k]);
        if (airfoil_json_doc_parse(o->steps[k], len, &step, &err) != CF_OK) {
            fprintf(stderr, "cfacs: --step %d: %s\n", k + 1, err.msg);
            rc = EXIT_BAD_INPUT;
        } else {
            cJSON_AddItemToArray(arr, step);
        }
    }
    struct recipe extra;
    if (!rc && recipe_parse(wrap, "", &extra, &errs) != CF_OK) {
        fprintf(stderr, "cfacs: in the --step options (counted from 0):\n");
        cli_print_field_errors(&errs);
        rc = EXIT_BAD_INPUT;
    }
    cJSON_Delete(wrap);
    if (rc)
        return rc;
    if (r->n_steps + extra.n_steps > RECIPE_MAX_STEPS)
        return cli_bad("more than %d steps in all", RECIPE_MAX_STEPS);
    for (int k = 0; k < extra.n_steps; k++)
        r->steps[r->n_steps++] = extra.steps[k];
    return 0;
}

/* Curvature extrema of both surfaces (three-point, whole surface). */
static int
extrema(const double *ux, const double *uy, int nu, const double *lx,
        const double *ly, int nl)
{
    int n = nu > nl ? nu : nl, total = 0, e;
    double *k = calloc((size_t)n, sizeof(double));
    if (!k)
        return 0;
    cf_curvature_three_point(ux, uy, nu, CF_UPPER, k);
    cf_curvature_counts(k, 1, nu - 2, &e, NULL);
    total += e;
    cf_curvature_three_point(lx, ly, nl, CF_LOWER, k);
    cf_curvature_counts(k, 1, nl - 2, &e, NULL);
    free(k);
    return total + e;
}

/* Extrema after rounding both surfaces to d decimals. */
static int
rounded_extrema(const struct run_result *r, int d)
{
    const struct run_surface *u = &r->caller_upper, *l = &r->caller_lower;
    double *b = malloc(sizeof(double) * 2 * (size_t)(u->n + l->n));
    if (!b)
        return 0;
    double s = 1.0;
    for (int k = 0; k < d; k++)
        s *= 10.0;
    double *ux = b, *uy = b + u->n, *lx = uy + u->n, *ly = lx + l->n;
    for (int i = 0; i < u->n; i++) {
        ux[i] = round(u->x[i] * s) / s;
        uy[i] = round(u->y[i] * s) / s;
    }
    for (int i = 0; i < l->n; i++) {
        lx[i] = round(l->x[i] * s) / s;
        ly[i] = round(l->y[i] * s) / s;
    }
    int e = extrema(ux, uy, u->n, lx, ly, l->n);
    free(b);
    return e;
}

/* Warns when --decimals rounding brings curvature roughness back. */
static void
check_rounding(const struct run_result *r, int decimals)
{
    const struct run_surface *u = &r->caller_upper, *l = &r->caller_lower;
    int exact = extrema(u->x, u->y, u->n, l->x, l->y, l->n);
    int at = rounded_extrema(r, decimals);
    if (at <= exact)
        return;
    int keep = -1;
    for (int d = decimals + 1; d <= 17 && keep < 0; d++)
        if (rounded_extrema(r, d) <= exact)
            keep = d;
    fprintf(stderr,
            "cfacs: warning: rounding to %d decimals brings curvature "
            "extrema back (%d, unrounded %d)",
            decimals, at, exact);
    if (keep >= 0)
        fprintf(stderr, "; %d decimals keep them\n", keep);
    else
        fprintf(stderr, "; use full precision (omit --decimals)\n");
}

static int
write_outputs(const struct options *o, const struct run_result *r,
              const struct recipe *recipe, const char *name)
{
    struct cf_error err;
    cf_error_init(&err);
    char *doc = NULL;
    size_t len = 0;
    bool want_doc = o->format == AIRFOIL_IO_AUTO || o->report;
    if (want_doc &&
        document_write(r, recipe, name, &doc, &len, &err) != CF_OK) {
        fprintf(stderr, "cfacs: %s\n", err.msg);
        return cli_status_exit(err.code);
    }
    int rc = 0;
    if (o->format == AIRFOIL_IO_AUTO) {
        rc = cli_write_text(o->out, doc, len);
    } else {
        struct airfoil_io_view v = {name, r->caller_upper.x,
                                    r->caller_upper.y,
                                    (size_t)r->caller_upper.n,
                                    r->caller_lower.x, r->caller_lower.y,
                                    (size_t)r->caller_lower.n};
        char *dat = NULL;
        size_t dlen = 0;
        if (airfoil_io_write(&v, o->format, o->decimals, 0, &dat, &dlen,
                             &err) != CF_OK) {
            fprintf(stderr, "cfacs: %s\n", err.msg);
            rc = cli_status_exit(err.code);
        } else {
            rc = cli_write_text(o->out, dat, dlen);
        }
        free(dat);
        if (!rc && o->report)
            rc = cli_write_text(o->report, doc, len);
        if (!rc && o->decimals >= 0)
            check_rounding(r, o->decimals);
    }
    free(doc);
    return rc;
}

/* One line on stderr per step that did not do what it was asked,
 * naming what to change. */
static void
print_remedies(const struct run_result *r, const struct recipe *recipe)
{
    char buf[OUTCOME_REMEDY_SIZE];
    for (int k = 0; k < r->n_steps; k++) {
        if (r->step_met[k])
            continue;
        const struct recipe_step *st = &recipe->steps[k];
        const struct goal_result *g =
            r->goal && st->has_target ? &r->goal[k] : NULL;
        fprintf(stderr, "cfacs: step %d: %s\n", k + 1,
                outcome_remedy(r->step_eps_kind[k], r->step_surface[k],
                               &r->step[k], g, g ? &st->target : NULL,
                               r->step_given[k], buf));
    }
}

static int
cmd_run(int argc, char **argv, bool smooth)
{
    for (int i = 2; i < argc; i++)
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            fputs(smooth ? usage_smooth : usage_curvature, stdout);
            return 0;
        }
    struct options o;
    int rc = parse_options(argc, argv, smooth, &o);
    if (rc)
        return rc;
    struct recipe recipe;
    memset(&recipe, 0, sizeof recipe);
    if (smooth && (rc = build_recipe(&o, &recipe)) != 0)
        return rc;
    struct airfoil_json_airfoil af;
    airfoil_json_init(&af);
    if ((rc = cli_load_input(o.input, &af)) != 0) {
        airfoil_json_clear(&af);
        return rc;
    }
    struct run_result r;
    run_result_init(&r);
    struct cf_error err;
    cf_error_init(&err);
    enum cf_status st = run_recipe(&af.data, af.normalize, &recipe, &r, &err);
    if (st != CF_OK) {
        fprintf(stderr, "cfacs: %s: %s\n", o.input, err.msg);
        rc = cli_status_exit(st);
    } else {
        const char *name = af.data.name ? af.data.name : "";
        rc = write_outputs(&o, &r, smooth ? &recipe : NULL, name);
        if (!rc && smooth && !r.all_met) {
            print_remedies(&r, &recipe);
            rc = EXIT_NOT_REACHED;
        }
    }
    run_result_clear(&r);
    airfoil_json_clear(&af);
    return rc;
}

int
main(int argc, char **argv)
{
    if (argc < 2 || strcmp(argv[1], "--help") == 0 ||
        strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "help") == 0) {
        fputs(usage_main, argc < 2 ? stderr : stdout);
        return argc < 2 ? EXIT_BAD_INPUT : 0;
    }
    if (strcmp(argv[1], "smooth") == 0)
        return cmd_run(argc, argv, true);
    if (strcmp(argv[1], "curvature") == 0)
        return cmd_run(argc, argv, false);
    if (strcmp(argv[1], "compare") == 0)
        return compare_cmd_run(argc, argv);
    if (strcmp(argv[1], "check") == 0) {
        if (argc == 3 && strcmp(argv[2], "--help") != 0)
            return check_cmd_run(argv[2]);
        fputs(usage_check, argc == 3 ? stdout : stderr);
        return argc == 3 ? 0 : EXIT_BAD_INPUT;
    }
    fprintf(stderr, "cfacs: unknown command '%s'\n%s", argv[1], usage_main);
    return EXIT_BAD_INPUT;
}
