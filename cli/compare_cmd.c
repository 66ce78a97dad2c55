/*
 * compare_cmd.c - `cfacs compare` (compare_cmd.h).
 *
 *   cfacs compare --step JSON [--methods LIST] [-o OUT] INPUT
 *   cfacs compare --request FILE [-o OUT] [INPUT]
 *
 * Both forms become one POST /v1/compare body, decoded by
 * compare_request_parse, so the command line and the daemon accept and
 * reject exactly the same things (with the same JSON pointers). INPUT,
 * when given, supplies the airfoil; a --request body must then leave
 * "airfoil" out.
 */
#include "compare_cmd.h"

#include "api/airfoil_json.h"
#include "api/compare.h"
#include "api/document.h"
#include "api/compare_request.h"
#include "check_cmd.h"
#include "cli_io.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char compare_cmd_usage[] =
    "usage: cfacs compare --step JSON [--methods LIST] [-o OUT] INPUT\n"
    "       cfacs compare --request FILE [-o OUT] [INPUT]\n"
    "Runs one step with every method (cfacs, smoothing_spline, cdisc) at\n"
    "the same epsilon on INPUT (an airfoil file or a JSON airfoil; - for\n"
    "stdin) and writes the comparison document (JSON): per method the\n"
    "step's diagnostics, geometry change, curvature bias over the LE,\n"
    "midchord and TE regions, curvature extrema, blending at the segment\n"
    "ends, thickness changes and time.\n"
    "--step JSON    the step, e.g. '{\"surface\":\"lower\",\"epsilon\":0.01,\n"
    "               \"segment\":[0.04,0.5],\"thickness\":{\"at\":[0.6]},\n"
    "               \"knot_reduction\":\"auto\",\"cdisc\":{\"lambda\":0.5}}'\n"
    "--methods LIST comma-separated methods to run (default all three)\n"
    "--request FILE a POST /v1/compare body {\"airfoil\", \"step\",\n"
    "               \"methods\"}; with INPUT it must not hold \"airfoil\"\n"
    "Exit 0 ok, 1 a method did not reach epsilon (the document is still\n"
    "written), 2 bad input, 3 internal error.\n";

/* Options of compare. */
struct options {
    const char *step;    /* --step JSON */
    const char *methods; /* --methods LIST */
    const char *request; /* --request FILE */
    const char *out;     /* -o, NULL: stdout */
    const char *input;   /* INPUT */
};

static int
parse_options(int argc, char **argv, struct options *o)
{
    memset(o, 0, sizeof *o);
    for (int i = 2; i < argc; i++) {
        const char *a = argv[i];
        bool has_value = i + 1 < argc;
        if (strcmp(a, "-o") == 0 && has_value)
            o->out = argv[++i];
        else if (strcmp(a, "--step") == 0 && has_value && !o->step)
            o->step = argv[++i];
        else if (strcmp(a, "--methods") == 0 && has_value && !o->methods)
            o->methods = argv[++i];
        else if (strcmp(a, "--request") == 0 && has_value && !o->request)
            o->request = argv[++i];
        else if (a[0] == '-' && a[1] != '\0')
            return cli_bad("unknown, repeated or incomplete option '%s' "
                           "(see cfacs compare --help)", a);
        else if (!o->input)
            o->input = a;
        else
            return cli_bad("more than one INPUT ('%s')", a);
    }
    if (!o->step == !o->request)
        return cli_bad("%s", "give exactly one of --step JSON and --request "
                             "FILE");
    if (o->methods && !o->step)
        return cli_bad("%s", "--methods goes with --step (a --request body "
                             "has its own \"methods\")");
    if (o->step && !o->input)
        return cli_bad("%s", "no INPUT given (a file, or - for stdin)");
    return 0;
}

/* "a,b" into a JSON array of strings appended to body as "methods". */
static int
add_methods(cJSON *body, const char *list)
{
    cJSON *arr = cJSON_AddArrayToObject(body, "methods");
    const char *s = list;
    while (arr) {
        size_t n = strcspn(s, ",");
        char name[64];
        if (n == 0 || n >= sizeof name)
            return cli_bad("--methods '%s': empty or overlong name", list);
        memcpy(name, s, n);
        name[n] = '\0';
        if (!cJSON_AddItemToArray(arr, cJSON_CreateString(name)))
            break;
        if (!s[n])
            return 0;
        s += n + 1;
    }
    fprintf(stderr, "cfacs: out of memory\n");
    return EXIT_INTERNAL;
}

/* The request body from --step/--methods or --request into *body. */
static int
build_body(const struct options *o, cJSON **body)
{
    struct cf_error err;
    cf_error_init(&err);
    *body = NULL;
    if (o->request) {
        size_t len = 0;
        const char *why = NULL;
        char *text = check_cmd_slurp(o->request, CLI_MAX_INPUT, &len, &why);
        if (!text)
            return cli_bad("%s: %s", o->request, why);
        enum cf_status st = airfoil_json_doc_parse(text, len, body, &err);
        free(text);
        return st == CF_OK ? 0 : cli_bad("%s: %s", o->request, err.msg);
    }
    cJSON *step = NULL;
    if (airfoil_json_doc_parse(o->step, strlen(o->step), &step, &err) !=
        CF_OK)
        return cli_bad("--step: %s", err.msg);
    *body = cJSON_CreateObject();
    if (!*body || !cJSON_AddItemToObject(*body, "step", step)) {
        cJSON_Delete(step);
        fprintf(stderr, "cfacs: out of memory\n");
        return EXIT_INTERNAL;
    }
    return o->methods ? add_methods(*body, o->methods) : 0;
}

/* Runs the decoded request and writes the document. */

/* One line on stderr per method whose step did not reach the shared
 * epsilon, naming what to change. */
static void
print_remedies(const struct compare_result *r)
{
    for (int k = 0; k < r->n_methods; k++) {
        const struct run_result *run = &r->m[k].run;
        const struct cf_step_info *in = &run->step[0];
        if (run->n_steps < 1 || in->reached)
            continue;
        fprintf(stderr,
                "cfacs: %s did not reach epsilon %g (%s, E %g); give a "
                "smaller epsilon%s\n",
                recipe_method_name(r->m[k].method), r->spec.epsilon,
                document_outcome_name(in->outcome), in->epsilon_achieved,
                r->m[k].method == RECIPE_CDISC ? " or more \"sweeps\"" : "");
    }
}

static int
run_compare(const struct options *o, const struct compare_request *req)
{
    struct compare_result r;
    struct cf_error err;
    compare_result_init(&r);
    cf_error_init(&err);
    const struct airfoil_json_airfoil *af = &req->airfoil;
    const char *src = o->input ? o->input : o->request;
    if (compare_run(&af->data, af->normalize, &req->spec, &r, &err) !=
        CF_OK) {
        fprintf(stderr, "cfacs: %s: %s\n", src, err.msg);
        return cli_status_exit(err.code);
    }
    char *doc = NULL;
    size_t len = 0;
    int rc;
    if (compare_document_write(&r, af->data.name ? af->data.name : "", &doc,
                               &len, &err) != CF_OK) {
        fprintf(stderr, "cfacs: %s\n", err.msg);
        rc = cli_status_exit(err.code);
    } else {
        rc = cli_write_text(o->out, doc, len);
        if (!rc && !compare_is_target_met(&r)) {
            fprintf(stderr, "cfacs: the target is not met in [%g, %g]: the "
                            "methods ran at the best epsilon, %g; raise "
                            "\"max\" of \"epsilon\" or relax the target\n",
                    r.spec.target.eps_min, r.spec.target.eps_max,
                    r.spec.epsilon);
            rc = EXIT_NOT_REACHED;
        } else if (!rc && !compare_is_all_reached(&r)) {
            print_remedies(&r);
            rc = EXIT_NOT_REACHED;
        }
    }
    free(doc);
    compare_result_clear(&r);
    return rc;
}

int
compare_cmd_run(int argc, char **argv)
{
    for (int i = 2; i < argc; i++)
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            fputs(compare_cmd_usage, stdout);
            return 0;
        }
    struct options o;
    int rc = parse_options(argc, argv, &o);
    cJSON *body = NULL;
    if (!rc)
        rc = build_body(&o, &body);
    if (rc) {
        cJSON_Delete(body);
        return rc;
    }
    struct compare_request req;
    struct recipe_errors errs;
    recipe_errors_init(&errs);
    enum cf_status st = compare_request_parse(body, o.input != NULL, &req,
                                              &errs);
    cJSON_Delete(body);
    if (st != CF_OK) {
        if (o.step)
            fprintf(stderr, "cfacs: in the --step and --methods options "
                            "(read as /step and /methods):\n");
        cli_print_field_errors(&errs);
        return st == CF_ENOMEM ? EXIT_INTERNAL : EXIT_BAD_INPUT;
    }
    if (o.input)
        rc = cli_load_input(o.input, &req.airfoil);
    if (!rc)
        rc = run_compare(&o, &req);
    compare_request_clear(&req);
    return rc;
}
