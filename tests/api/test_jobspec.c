/*
 * test_jobspec.c - tests for the POST /v1/jobs body (api/jobspec.h).
 *
 * The three forms on the real airfoil sc20714.dat: a 3 x 2 sweep expands
 * to exactly six recipes, first key slowest, each recipe and parameters
 * text read back and checked value by value; escaped pointers, new
 * members, bad pointers, empty lists, values making a recipe invalid
 * (reported once, at the value), limits (1001 variants, 17 keys,
 * oversized lists) and whitespace-insensitive canonical text. A stored
 * variant is decoded again and run, and its result-table row checked;
 * the presets document lists cleanup. Single-threaded.
 */
#include "api/airfoil_json.h"
#include "api/document.h"
#include "api/jobspec.h"
#include "api/run.h"
#include "tests/check.h"

#include <cJSON.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#define AIRFOIL_FILE "tests/data/airfoils/sc20714.dat"

/* Base recipe of the sweeps: an upper step with a segment and stations,
 * and a lower step. */
#define BASE_RECIPE                                                            \
    "{\"steps\":[{\"surface\":\"upper\",\"epsilon\":0.01,"                     \
    "\"segment\":[0.05,0.9],\"thickness\":{\"at\":[0.3,0.6]}},"                \
    "{\"surface\":\"lower\",\"epsilon\":0.02}]}"

static char *airfoil_text; /* the file's bytes */

static char *
slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *buf = malloc(1 << 20);
    size_t n = buf ? fread(buf, 1, (1 << 20) - 1, f) : 0;
    fclose(f);
    if (buf)
        buf[n] = '\0';
    return buf;
}

/* A job body: the airfoil plus the members in `rest` (JSON text of an
 * object's inside, e.g. "\"recipe\": {...}"). */
static cJSON *
body(const char *rest)
{
    size_t n = strlen(rest) + 3;
    char *txt = malloc(n);
    snprintf(txt, n, "{%s}", rest);
    cJSON *doc = cJSON_Parse(txt);
    CHECK(doc != NULL, "test JSON invalid: %s", txt);
    free(txt);
    if (!doc)
        return NULL;
    cJSON *af = cJSON_CreateObject();
    cJSON_AddStringToObject(af, "text", airfoil_text);
    cJSON_AddItemToObject(doc, "airfoil", af);
    return doc;
}

static bool
has_error(const struct recipe_errors *errs, const char *pointer,
          const char *substr)
{
    for (int i = 0; i < errs->count; i++)
        if (strcmp(errs->e[i].pointer, pointer) == 0 &&
            strstr(errs->e[i].message, substr))
            return true;
    return false;
}

static void
dump(const struct recipe_errors *errs)
{
    for (int i = 0; i < errs->count; i++)
        fprintf(stderr, "  %s: %s\n", errs->e[i].pointer,
                errs->e[i].message);
    if (errs->more)
        fprintf(stderr, "  (%d more)\n", errs->more);
}

/* Parses a job body built by body(rest); the tree is freed. */
static enum cf_status
parse_job(const char *rest, struct jobspec *js, struct recipe_errors *errs)
{
    cJSON *doc = body(rest);
    recipe_errors_init(errs);
    enum cf_status st = jobspec_parse(doc, js, errs);
    cJSON_Delete(doc);
    return st;
}

/* Reads a stored recipe text back through recipe_parse. */
static bool
decode_recipe(const char *text, struct recipe *r)
{
    cJSON *j = cJSON_Parse(text);
    bool ok = j && recipe_parse(j, "", r, NULL) == CF_OK;
    cJSON_Delete(j);
    return ok;
}

/* The 3 x 2 sweep: six variants, first key slowest. */
static void
test_sweep_six(void)
{
    static const double e0[3] = {0.01, 0.02, 0.05};
    static const double e1[2] = {0.005, 0.0375};
    struct jobspec js;
    struct recipe_errors errs;
    struct recipe r;

    enum cf_status st = parse_job(
        "\"name\": \"eps study\", \"recipe\": " BASE_RECIPE ", \"sweep\": "
        "{\"/steps/0/epsilon\": [0.01, 0.02, 0.05], "
        "\"/steps/1/epsilon\": [0.005, 0.0375]}",
        &js, &errs);
    CHECK(st == CF_OK, "six: %s", cf_status_str(st));
    if (st != CF_OK) {
        dump(&errs);
        return;
    }
    CHECK(js.n_variants == 6, "6 variants: %d", js.n_variants);
    CHECK(strcmp(js.name, "eps study") == 0, "name %s", js.name);
    for (int k = 0; k < js.n_variants && k < 6; k++) {
        bool ok = decode_recipe(js.recipes[k], &r);
        CHECK(ok, "variant %d decodes: %s", k, js.recipes[k]);
        if (!ok)
            continue;
        CHECK(r.n_steps == 2, "variant %d: 2 steps", k);
        CHECK(r.steps[0].surf.epsilon == e0[k / 2], "variant %d: eps0 %g", k,
              r.steps[0].surf.epsilon);
        CHECK(r.steps[1].surf.epsilon == e1[k % 2], "variant %d: eps1 %g", k,
              r.steps[1].surf.epsilon);
        CHECK(r.steps[0].surf.x_start == 0.05 && r.steps[0].surf.x_end == 0.9
                  && r.steps[0].surf.n_stations == 2,
              "variant %d: the rest of the base kept", k);
        cJSON *p = cJSON_Parse(js.parameters[k]);
        CHECK(p && cJSON_GetArraySize(p) == 2, "params %d: %s", k,
              js.parameters[k]);
        const cJSON *a = p ? p->child : NULL;
        const cJSON *b = a ? a->next : NULL;
        CHECK(a && strcmp(a->string, "/steps/0/epsilon") == 0 &&
                  a->valuedouble == e0[k / 2],
              "params %d first key", k);
        CHECK(b && strcmp(b->string, "/steps/1/epsilon") == 0 &&
                  b->valuedouble == e1[k % 2],
              "params %d second key", k);
        cJSON_Delete(p);
    }
    /* exact texts of variant 3 (compact, shortest numbers) */
    CHECK(strcmp(js.parameters[3],
                 "{\"/steps/0/epsilon\":0.02,\"/steps/1/epsilon\":0.0375}")
              == 0,
          "params 3: %s", js.parameters[3]);
    CHECK(strcmp(js.recipes[3],
                 "{\"steps\":[{\"surface\":\"upper\",\"epsilon\":0.02,"
                 "\"segment\":[0.05,0.9],\"thickness\":{\"at\":[0.3,0.6]}},"
                 "{\"surface\":\"lower\",\"epsilon\":0.0375}]}") == 0,
          "recipe 3: %s", js.recipes[3]);
    /* the airfoil text decodes to the file's airfoil */
    cJSON *af = cJSON_Parse(js.airfoil);
    struct airfoil_json_airfoil a;
    airfoil_json_init(&a);
    CHECK(af && airfoil_json_parse(af, "", &a, NULL) == CF_OK &&
              a.data.upper.n > 50,
          "airfoil text decodes");
    airfoil_json_clear(&a);
    cJSON_Delete(af);
    jobspec_clear(&js);
    CHECK(js.recipes == NULL && js.n_variants == 0 && js.name == NULL,
          "clear");
    jobspec_clear(&js);
}

/* The shipped example job (examples/sweep-job.json): epsilon 3 values
 * (slowest) x segment 2 values (fastest). */
static void
test_example_job(void)
{
    static const double eps[3] = {0.01, 0.02, 0.03};
    static const double x0[2] = {0.04, 0.07};
    char *text = slurp("examples/sweep-job.json");
    cJSON *doc = NULL;
    struct jobspec js;
    struct recipe_errors errs;
    struct recipe r;

    CHECK(text != NULL, "read examples/sweep-job.json");
    if (!text)
        return;
    enum cf_status st = airfoil_json_doc_parse(text, strlen(text), &doc,
                                               NULL);
    free(text);
    CHECK(st == CF_OK, "example is JSON");
    recipe_errors_init(&errs);
    st = jobspec_parse(doc, &js, &errs);
    cJSON_Delete(doc);
    CHECK(st == CF_OK && js.n_variants == 6, "example: %s, %d variants",
          cf_status_str(st), js.n_variants);
    if (st != CF_OK) {
        dump(&errs);
        return;
    }
    CHECK(strcmp(js.name, "sc20714 upper segment study") == 0, "name %s",
          js.name);
    for (int k = 0; k < 6; k++) {
        CHECK(decode_recipe(js.recipes[k], &r) && r.n_steps == 1 &&
                  r.steps[0].surf.epsilon == eps[k / 2] &&
                  r.steps[0].surf.x_start == x0[k % 2] &&
                  r.steps[0].surf.x_end == 0.5,
              "example variant %d: %s", k, js.recipes[k]);
        char want[160];
        snprintf(want, sizeof want, "{\"/steps/0/epsilon\":%g,"
                 "\"/steps/0/segment\":[%g,0.5]}", eps[k / 2], x0[k % 2]);
        CHECK(strcmp(js.parameters[k], want) == 0, "parameters %d: %s", k,
              js.parameters[k]);
    }
    jobspec_clear(&js);
}

/* Escapes, new members, array elements, objects as values. */
static void
test_sweep_pointers(void)
{
    struct jobspec js;
    struct recipe_errors errs;
    struct recipe r;

    /* a new member of an existing object (tau0 is not in the base) and an
     * array element */
    enum cf_status st = parse_job(
        "\"recipe\": " BASE_RECIPE ", \"sweep\": {\"/steps/0/tau0\": "
        "[1e-6, 2.5e-5], \"/steps/0/segment/1\": [0.8, 0.95]}",
        &js, &errs);
    CHECK(st == CF_OK && js.n_variants == 4, "new member: %s %d",
          cf_status_str(st), js.n_variants);
    if (st == CF_OK) {
        CHECK(decode_recipe(js.recipes[1], &r) &&
                  r.steps[0].surf.tau0 == 1e-6 &&
                  r.steps[0].surf.x_end == 0.95,
              "variant 1: tau0 1e-6, x_end 0.95: %s", js.recipes[1]);
        CHECK(decode_recipe(js.recipes[2], &r) &&
                  r.steps[0].surf.tau0 == 2.5e-5 &&
                  r.steps[0].surf.x_end == 0.8,
              "variant 2: tau0 2.5e-5, x_end 0.8");
        CHECK(strstr(js.recipes[0], "\"tau0\":1e-06}") != NULL,
              "new member appended last in its object: %s", js.recipes[0]);
    } else {
        dump(&errs);
    }
    jobspec_clear(&js);

    /* ~1 and ~0: the key decodes to member "thickness/at~" (not a field),
     * and the error comes back at the sweep value, escaped again */
    st = parse_job("\"recipe\": " BASE_RECIPE ", \"sweep\": "
                   "{\"/steps/0/thickness~1at~0\": [[0.3]]}",
                   &js, &errs);
    CHECK(st == CF_EINVAL && errs.count == 1, "escaped key: %s %d",
          cf_status_str(st), errs.count);
    CHECK(has_error(&errs, "/sweep/~1steps~10~1thickness~01at~00/0",
                    "Unknown field \"thickness/at~\""),
          "decoded member name and re-escaped pointer");
    if (errs.count != 1)
        dump(&errs);

    /* a whole step object as the swept value; an escape inside a member
     * of a new object value */
    st = parse_job("\"recipe\": " BASE_RECIPE ", \"sweep\": {\"/steps/1\": "
                   "[{\"surface\":\"le\",\"epsilon\":0.001}, "
                   "{\"surface\":\"lower\",\"epsilon\":0.3}]}",
                   &js, &errs);
    CHECK(st == CF_OK && js.n_variants == 2, "object values: %s",
          cf_status_str(st));
    if (st == CF_OK)
        CHECK(decode_recipe(js.recipes[0], &r) &&
                  r.steps[1].surface == RECIPE_LE && r.steps[1].le.epsilon ==
                  0.001,
              "variant 0: LE step");
    jobspec_clear(&js);

    /* an empty sweep: the product of no lists, one variant (the base) */
    st = parse_job("\"recipe\": " BASE_RECIPE ", \"sweep\": {}", &js, &errs);
    CHECK(st == CF_OK && js.n_variants == 1 &&
              strcmp(js.parameters[0], "{}") == 0,
          "empty sweep: %s", cf_status_str(st));
    jobspec_clear(&js);

    /* a long key of 2-byte characters: messages stay valid UTF-8 and the
     * pointer is cut at a character boundary */
    char rest[1200];
    int n = snprintf(rest, sizeof rest, "\"recipe\": " BASE_RECIPE ", "
                     "\"sweep\": {\"/steps/");
    for (int k = 0; k < 150; k++)
        n += snprintf(rest + n, sizeof rest - (size_t)n, "\xc3\xa9");
    snprintf(rest + n, sizeof rest - (size_t)n, "/x\": [1]}");
    st = parse_job(rest, &js, &errs);
    CHECK(st == CF_EINVAL && errs.count == 1, "long key: %d", errs.count);
    if (errs.count == 1) {
        const char *p = errs.e[0].pointer, *m = errs.e[0].message;
        size_t pl = strlen(p);
        CHECK(pl >= RECIPE_POINTER_SIZE - 3 && pl < RECIPE_POINTER_SIZE &&
                  ((unsigned char)p[pl - 1] == 0xA9),
              "pointer cut after a whole character (%zu bytes)", pl);
        CHECK(strstr(m, "is not an index of the array \"/steps\"") &&
                  strstr(m, "...\""),
              "message: %s", m);
        bool bad = false;
        for (const unsigned char *c = (const unsigned char *)m; *c; c++)
            if (*c == 0xC3 && c[1] != 0xA9)
                bad = true;
        CHECK(!bad, "no split character in the message");
    }
}

static void
test_sweep_errors(void)
{
    struct jobspec js;
    struct recipe_errors errs;
    static const struct {
        const char *sweep;   /* the "sweep" member's value */
        const char *pointer; /* expected error pointer */
        const char *substr;  /* in its message */
    } cases[] = {
        {"{\"/steps/5/epsilon\": [0.1]}", "/sweep/~1steps~15~1epsilon",
         "not an index"},
        {"{\"/steps/01/epsilon\": [0.1]}", "/sweep/~1steps~101~1epsilon",
         "not an index"},
        {"{\"/steps/-\": [0.1]}", "/sweep/~1steps~1-", "not an index"},
        {"{\"/stepz/0\": [0.1]}", "/sweep/~1stepz~10", "no member \"stepz\""},
        {"{\"/steps/0/thickness/where/x\": [1]}",
         "/sweep/~1steps~10~1thickness~1where~1x", "has no member \"where\""},
        {"{\"/steps/0/epsilon/x\": [1]}", "/sweep/~1steps~10~1epsilon~1x",
         "is a number, which has no members"},
        {"{\"steps/0/epsilon\": [1]}", "/sweep/steps~10~1epsilon",
         "must start with '/'"},
        {"{\"\": [1]}", "/sweep/", "must start with '/'"},
        {"{\"/steps/0/a~2\": [1]}", "/sweep/~1steps~10~1a~02",
         "'~' must be followed by 0 or 1"},
        {"{\"/steps/0/epsilon\": []}", "/sweep/~1steps~10~1epsilon",
         "non-empty list"},
        {"{\"/steps/0/epsilon\": 0.1}", "/sweep/~1steps~10~1epsilon",
         "not a number"},
        {"{\"/steps/0\": [1], \"/steps/0/epsilon\": [0.1]}",
         "/sweep/~1steps~10~1epsilon", "overlap"},
        {"{\"/steps/0/epsilon\": [0.1], \"/steps/0/epsilon\": [0.2]}",
         "/sweep/~1steps~10~1epsilon", "more than once"},
        {"[]", "/sweep", "must be an object"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char rest[600];
        snprintf(rest, sizeof rest, "\"recipe\": %s, \"sweep\": %s",
                 BASE_RECIPE, cases[i].sweep);
        enum cf_status st = parse_job(rest, &js, &errs);
        bool ok = st == CF_EINVAL && errs.count == 1 &&
                  has_error(&errs, cases[i].pointer, cases[i].substr);
        CHECK(ok, "sweep %s: %s, %d errors", cases[i].sweep,
              cf_status_str(st), errs.count);
        if (!ok)
            dump(&errs);
        CHECK(js.n_variants == 0 && !js.recipes && !js.canonical,
              "out empty after failure");
    }
    /* "/steps/1" and "/steps/10" do not overlap (the second is bad for
     * being past the end, not for overlapping) */
    enum cf_status st = parse_job("\"recipe\": " BASE_RECIPE ", \"sweep\": "
                                  "{\"/steps/1\": [{\"surface\":\"le\","
                                  "\"epsilon\":0.1}], \"/steps/10\": [1]}",
                                  &js, &errs);
    CHECK(st == CF_EINVAL && errs.count == 1 &&
              has_error(&errs, "/sweep/~1steps~110", "not an index"),
          "no false overlap");

    /* sweep without a recipe, with variants */
    st = parse_job("\"variants\": [" BASE_RECIPE "], \"sweep\": "
                   "{\"/steps/0/epsilon\": [0.1]}", &js, &errs);
    CHECK(st == CF_EINVAL && errs.count == 1 &&
              has_error(&errs, "/sweep", "needs a base \"recipe\""),
          "sweep without recipe");
}

/* A value that makes the recipe invalid is reported at the value, once,
 * though 4 of the 12 variants use it. */
static void
test_sweep_bad_value(void)
{
    struct jobspec js;
    struct recipe_errors errs;
    enum cf_status st = parse_job(
        "\"recipe\": " BASE_RECIPE ", \"sweep\": {\"/steps/0/epsilon\": "
        "[0.01, 0.02, -1], \"/steps/1/epsilon\": [0.01, 0.02, 0.03, 0.04]}",
        &js, &errs);
    CHECK(st == CF_EINVAL, "bad value: %s", cf_status_str(st));
    CHECK(errs.count == 1 && has_error(&errs, "/sweep/~1steps~10~1epsilon/2",
                                       "greater than 0 and at most 100 "
                                       "percent of chord (got -1)"),
          "one error at the value: %d", errs.count);
    if (errs.count != 1)
        dump(&errs);
    CHECK(!js.recipes, "nothing stored");

    /* inside a swept array value: the path continues into the value */
    st = parse_job("\"recipe\": " BASE_RECIPE ", \"sweep\": "
                   "{\"/steps/0/segment\": [[0.1, 0.9], [0.1, \"end\"]]}",
                   &js, &errs);
    CHECK(st == CF_EINVAL && errs.count == 1 &&
              has_error(&errs, "/sweep/~1steps~10~1segment/1/1",
                        "must be a number"),
          "path inside the value");
    if (errs.count != 1)
        dump(&errs);

    /* an error elsewhere in the recipe: at its pointer, with the variants
     * (here switching step 0 to "le" makes its segment and thickness
     * inapplicable, in variants 1 and 3 of 4) */
    st = parse_job("\"recipe\": " BASE_RECIPE ", \"sweep\": "
                   "{\"/steps/0/surface\": [\"upper\", \"le\"], "
                   "\"/steps/1/epsilon\": [0.01, 0.02]}",
                   &js, &errs);
    CHECK(st == CF_EINVAL && errs.count == 2, "elsewhere: %d", errs.count);
    CHECK(has_error(&errs, "/recipe/steps/0/segment",
                    "In 2 sweep variants (the first is variant 2): Field "
                    "\"segment\" does not apply"),
          "segment error once, counted");
    CHECK(has_error(&errs, "/recipe/steps/0/thickness", "In 2 sweep "
                    "variants"), "thickness error once");
    if (errs.count != 2)
        dump(&errs);

    /* 40 distinct bad values: checking stops after 32, and says so */
    char rest[1500];
    int n = snprintf(rest, sizeof rest, "\"recipe\": " BASE_RECIPE ", "
                     "\"sweep\": {\"/steps/1/epsilon\": [");
    for (int k = 0; k < 40; k++)
        n += snprintf(rest + n, sizeof rest - (size_t)n, "%s%d",
                      k ? "," : "", -k - 1);
    snprintf(rest + n, sizeof rest - (size_t)n, "]}");
    st = parse_job(rest, &js, &errs);
    CHECK(st == CF_EINVAL && errs.count == 33, "stopped: %d errors",
          errs.count);
    CHECK(has_error(&errs, "/sweep/~1steps~11~1epsilon/31", "(got -32)"),
          "32nd value reported");
    CHECK(!has_error(&errs, "/sweep/~1steps~11~1epsilon/32", ""),
          "33rd value not reported");
    CHECK(has_error(&errs, "/sweep", "Checking stopped at sweep variant 32 "
                    "of 40"), "stop note");
}

static void
test_limits(void)
{
    struct jobspec js;
    struct recipe_errors errs;

    /* 7 x 11 x 13 = 1001 */
    char rest[2000];
    int n = snprintf(rest, sizeof rest, "\"recipe\": " BASE_RECIPE ", "
                     "\"sweep\": {");
    static const int sizes[3] = {7, 11, 13};
    static const char *const keys[3] = {"/steps/0/epsilon",
                                        "/steps/1/epsilon", "/steps/0/tau0"};
    for (int j = 0; j < 3; j++) {
        n += snprintf(rest + n, sizeof rest - (size_t)n, "%s\"%s\": [",
                      j ? ", " : "", keys[j]);
        for (int k = 0; k < sizes[j]; k++)
            n += snprintf(rest + n, sizeof rest - (size_t)n, "%s%g",
                          k ? "," : "", 0.001 * (k + 1));
        n += snprintf(rest + n, sizeof rest - (size_t)n, "]");
    }
    snprintf(rest + n, sizeof rest - (size_t)n, "}");
    enum cf_status st = parse_job(rest, &js, &errs);
    CHECK(st == CF_ELIMIT && errs.count == 1 &&
              has_error(&errs, "/sweep", "makes 1001 variants"),
          "1001 variants: %s", cf_status_str(st));
    /* 10 x 10 x 10 = 1000 is fine */
    n = snprintf(rest, sizeof rest, "\"recipe\": " BASE_RECIPE ", "
                 "\"sweep\": {");
    for (int j = 0; j < 3; j++) {
        n += snprintf(rest + n, sizeof rest - (size_t)n, "%s\"%s\": [",
                      j ? ", " : "", keys[j]);
        for (int k = 0; k < 10; k++)
            n += snprintf(rest + n, sizeof rest - (size_t)n, "%s%g",
                          k ? "," : "", 0.001 * (k + 1));
        n += snprintf(rest + n, sizeof rest - (size_t)n, "]");
    }
    snprintf(rest + n, sizeof rest - (size_t)n, "}");
    st = parse_job(rest, &js, &errs);
    CHECK(st == CF_OK && js.n_variants == 1000, "1000 variants: %s",
          cf_status_str(st));
    if (st == CF_OK) {
        struct recipe r;
        /* variant 999: last value of each key */
        CHECK(decode_recipe(js.recipes[999], &r) &&
                  r.steps[0].surf.epsilon == 0.01 &&
                  r.steps[1].surf.epsilon == 0.01 &&
                  r.steps[0].surf.tau0 == 0.01,
              "variant 999");
        /* variant 123: indices 1, 2, 3 */
        CHECK(decode_recipe(js.recipes[123], &r) &&
                  r.steps[0].surf.epsilon == 0.002 &&
                  r.steps[1].surf.epsilon == 0.003 &&
                  r.steps[0].surf.tau0 == 0.004,
              "variant 123: %s", js.parameters[123]);
    }
    jobspec_clear(&js);

    /* 17 keys */
    n = snprintf(rest, sizeof rest, "\"recipe\": " BASE_RECIPE ", "
                 "\"sweep\": {");
    for (int j = 0; j < 17; j++)
        n += snprintf(rest + n, sizeof rest - (size_t)n,
                      "%s\"/steps/0/x%d\": [1]", j ? ", " : "", j);
    snprintf(rest + n, sizeof rest - (size_t)n, "}");
    st = parse_job(rest, &js, &errs);
    CHECK(st == CF_ELIMIT && errs.count == 1 &&
              has_error(&errs, "/sweep", "17 pointers; at most 16"),
          "17 keys: %s", cf_status_str(st));

    /* 1001 variants as a list; then 1000 */
    size_t cap = 40 * 1001 + 100;
    char *big = malloc(cap);
    size_t m = (size_t)snprintf(big, cap, "\"variants\": [");
    for (int k = 0; k < 1001; k++)
        m += (size_t)snprintf(big + m, cap - m, "%s{\"preset\":\"cleanup\"}",
                              k ? "," : "");
    snprintf(big + m, cap - m, "]");
    st = parse_job(big, &js, &errs);
    CHECK(st == CF_ELIMIT && errs.count == 1 &&
              has_error(&errs, "/variants", "1001 recipes"),
          "1001 listed: %s", cf_status_str(st));
    /* a limit together with a field error is a field error */
    cJSON *doc = body(big);
    cJSON_AddNumberToObject(doc, "priority", 3);
    recipe_errors_init(&errs);
    st = jobspec_parse(doc, &js, &errs);
    CHECK(st == CF_EINVAL && errs.count == 2, "limit + unknown: %s",
          cf_status_str(st));
    cJSON_Delete(doc);
    /* drop one: 1000 */
    char *last = strrchr(big, ',');
    last[0] = ']'; /* the list ends where its last element began */
    last[1] = '\0';
    st = parse_job(big, &js, &errs);
    CHECK(st == CF_OK && js.n_variants == 1000, "1000 listed: %s",
          cf_status_str(st));
    if (st == CF_OK)
        CHECK(strcmp(js.recipes[999], "{\"preset\":\"cleanup\"}") == 0 &&
                  strcmp(js.parameters[999], "{}") == 0,
              "variant 999 text");
    jobspec_clear(&js);
    free(big);
}

static void
test_forms(void)
{
    struct jobspec js;
    struct recipe_errors errs;
    enum cf_status st;

    /* single recipe */
    st = parse_job("\"recipe\": {\"preset\": \"cleanup\"}", &js, &errs);
    CHECK(st == CF_OK && js.n_variants == 1 &&
              strcmp(js.recipes[0], "{\"preset\":\"cleanup\"}") == 0 &&
              strcmp(js.parameters[0], "{}") == 0 && strcmp(js.name, "") == 0,
          "single recipe: %s", cf_status_str(st));
    jobspec_clear(&js);

    /* variants, one of them bad */
    st = parse_job("\"variants\": [" BASE_RECIPE ", {\"steps\": [{\"surface\":"
                   "\"lower\", \"epsilon\": 0}]}, {\"preset\":\"cleanup\"}]",
                   &js, &errs);
    CHECK(st == CF_EINVAL && errs.count == 1 &&
              has_error(&errs, "/variants/1/steps/0/epsilon", "greater than"),
          "bad variant");
    st = parse_job("\"variants\": [" BASE_RECIPE ", {\"preset\":\"cleanup\"}]",
                   &js, &errs);
    CHECK(st == CF_OK && js.n_variants == 2, "two variants");
    if (st == CF_OK) {
        cJSON *a = cJSON_Parse(js.recipes[0]), *b = cJSON_Parse(BASE_RECIPE);
        CHECK(cJSON_Compare(a, b, 1), "variant 0 text equals its input");
        cJSON_Delete(a);
        cJSON_Delete(b);
    }
    jobspec_clear(&js);

    static const struct {
        const char *rest, *pointer, *substr;
    } cases[] = {
        {"\"variants\": []", "/variants", "at least one"},
        {"\"variants\": {}", "/variants", "non-empty list"},
        {"\"recipe\": " BASE_RECIPE ", \"variants\": [" BASE_RECIPE "]", "",
         "not both"},
        {"\"name\": \"x\"", "", "needs \"recipe\""},
        {"\"recipe\": {\"preset\": \"cleanup\"}, \"priority\": 1",
         "/priority", "Unknown field \"priority\" in a job"},
        {"\"recipe\": {\"preset\": \"cleanup\"}, \"recipe\": {}", "/recipe",
         "more than once"},
        {"\"recipe\": {\"preset\": \"cleanup\"}, \"name\": 5", "/name",
         "must be a string"},
        {"\"recipe\": {\"preset\": \"cleanup\"}, \"name\": \"bad \xff\"",
         "/name", "not valid UTF-8"},
        {"\"recipe\": {\"preset\": \"tidy\"}", "/recipe/preset", "\"tidy\""},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        st = parse_job(cases[i].rest, &js, &errs);
        bool ok = st == CF_EINVAL && errs.count == 1 &&
                  has_error(&errs, cases[i].pointer, cases[i].substr);
        CHECK(ok, "case %s: %s %d", cases[i].rest, cf_status_str(st),
              errs.count);
        if (!ok)
            dump(&errs);
    }
    /* name: 200 bytes fine, 201 not */
    char rest[400];
    char name[202];
    memset(name, 'n', 201);
    name[201] = '\0';
    snprintf(rest, sizeof rest, "\"recipe\": {\"preset\": \"cleanup\"}, "
             "\"name\": \"%s\"", name);
    st = parse_job(rest, &js, &errs);
    CHECK(st == CF_EINVAL && has_error(&errs, "/name", "201 bytes"),
          "201-byte name");
    name[200] = '\0';
    snprintf(rest, sizeof rest, "\"recipe\": {\"preset\": \"cleanup\"}, "
             "\"name\": \"%s\"", name);
    st = parse_job(rest, &js, &errs);
    CHECK(st == CF_OK && strlen(js.name) == 200, "200-byte name");
    jobspec_clear(&js);

    /* errors everywhere at once: airfoil, name, recipe, sweep */
    cJSON *doc = cJSON_Parse("{\"airfoil\": {\"coordinates\": 3}, \"name\": "
                             "[], \"recipe\": {\"steps\": [{\"surface\": "
                             "\"upper\"}]}, \"sweep\": {\"/nope/1\": [1]}}");
    recipe_errors_init(&errs);
    st = jobspec_parse(doc, &js, &errs);
    CHECK(st == CF_EINVAL && errs.count == 4, "all errors at once: %d",
          errs.count);
    CHECK(has_error(&errs, "/airfoil/coordinates", "") &&
              has_error(&errs, "/name", "") &&
              has_error(&errs, "/recipe/steps/0/epsilon", "required") &&
              has_error(&errs, "/sweep/~1nope~11", "no member"),
          "their pointers");
    if (errs.count != 4)
        dump(&errs);
    cJSON_Delete(doc);

    /* not an object; missing airfoil */
    doc = cJSON_Parse("[1]");
    recipe_errors_init(&errs);
    CHECK(jobspec_parse(doc, &js, &errs) == CF_EINVAL &&
              has_error(&errs, "", "not an array"), "array body");
    cJSON_Delete(doc);
    doc = cJSON_Parse("{\"recipe\": {\"preset\": \"cleanup\"}}");
    recipe_errors_init(&errs);
    CHECK(jobspec_parse(doc, &js, NULL) == CF_EINVAL, "errs NULL");
    CHECK(jobspec_parse(doc, &js, &errs) == CF_EINVAL &&
              has_error(&errs, "/airfoil", "required"), "no airfoil");
    cJSON_Delete(doc);
}

static void
test_canonical(void)
{
    const char *a = "{\"airfoil\":{\"coordinates\":[[1,0],[0.75,0.04],"
                    "[0.5,0.06],[0.25,0.05],[0,0],[0.25,-0.03],[0.5,-0.035],"
                    "[0.75,-0.02],[1,0]]},\"recipe\":{\"steps\":[{\"surface\""
                    ":\"upper\",\"epsilon\":0.01}]},\"sweep\":{\"/steps/0/"
                    "epsilon\":[0.01,0.02]},\"name\":\"n\"}";
    const char *b = "{ \"airfoil\" : { \"coordinates\" : [ [ 1.0, 0 ] ,\n"
                    "[0.75, 4e-2], [0.50, 0.06], [0.25, 0.05], [0, 0.0],\r\n"
                    " [0.25, -0.03], [0.5, -0.035], [0.75, -0.02], [1, 0] ] "
                    "},\n\t\"recipe\" : {\"steps\" : [ {\"surface\" : "
                    "\"upper\", \"epsilon\" : 1e-2 } ] } , \"sweep\": "
                    "{\"/steps/0/epsilon\": [0.010, 0.02]}, \"name\":\"n\" }\n";
    const char *c = "{\"airfoil\":{\"coordinates\":[[1,0],[0.75,0.04],"
                    "[0.5,0.06],[0.25,0.05],[0,0],[0.25,-0.03],[0.5,-0.035],"
                    "[0.75,-0.02],[1,0]]},\"recipe\":{\"steps\":[{\"surface\""
                    ":\"upper\",\"epsilon\":0.01}]},\"sweep\":{\"/steps/0/"
                    "epsilon\":[0.01,0.03]},\"name\":\"n\"}";
    const char *texts[3] = {a, b, c};
    char *canon[3] = {NULL, NULL, NULL};
    for (int i = 0; i < 3; i++) {
        cJSON *doc = NULL;
        struct cf_error err;
        struct jobspec js;
        cf_error_init(&err);
        enum cf_status st = airfoil_json_doc_parse(texts[i], strlen(texts[i]),
                                                   &doc, &err);
        CHECK(st == CF_OK, "doc %d: %s", i, err.msg);
        st = jobspec_parse(doc, &js, NULL);
        CHECK(st == CF_OK, "job %d: %s", i, cf_status_str(st));
        if (st == CF_OK) {
            canon[i] = js.canonical;
            js.canonical = NULL;
            if (i == 0)
                CHECK(strcmp(canon[0], a) == 0, "compact input is its own "
                      "canonical form: %s", canon[0]);
        }
        jobspec_clear(&js);
        cJSON_Delete(doc);
    }
    CHECK(canon[0] && canon[1] && strcmp(canon[0], canon[1]) == 0,
          "whitespace and number spelling do not matter: %s vs %s",
          canon[0] ? canon[0] : "", canon[1] ? canon[1] : "");
    CHECK(canon[0] && canon[2] && strcmp(canon[0], canon[2]) != 0,
          "another body differs");
    for (int i = 0; i < 3; i++)
        free(canon[i]);

    /* -0 in the airfoil survives into the stored text */
    cJSON *d0 = cJSON_Parse("{\"airfoil\":{\"coordinates\":[[1,0],"
                            "[0.75,0.04],[0.5,0.06],[0.25,0.05],[0,-0.0],"
                            "[0.25,-0.03],[0.5,-0.035],[0.75,-0.02],[1,0]]},"
                            "\"recipe\":{\"preset\":\"cleanup\"}}");
    struct jobspec j0;
    enum cf_status s0 = jobspec_parse(d0, &j0, NULL);
    CHECK(s0 == CF_OK && strstr(j0.airfoil, "[0,-0]") != NULL,
          "-0 kept: %s", j0.airfoil ? j0.airfoil : "");
    jobspec_clear(&j0);
    cJSON_Delete(d0);

    /* jobspec_compact on its own: -0 kept, strings escaped */
    cJSON *v = cJSON_Parse("{\"z\":-0.0,\"s\":\"a\\\"b\\n\\u00e9\","
                           "\"t\":[true,false,null,1e300,-2.5e-7]}");
    char *out = NULL;
    size_t len = 0;
    enum cf_status sc = jobspec_compact(v, &out, &len, NULL);
    CHECK(sc == CF_OK && out &&
              strcmp(out, "{\"z\":-0,\"s\":\"a\\\"b\\n\xc3\xa9\",\"t\":"
                          "[true,false,null,1e+300,-2.5e-07]}") == 0 &&
              len == strlen(out),
          "compact: %s", out ? out : "(null)");
    free(out);
    cJSON_Delete(v);
    v = cJSON_CreateNumber(INFINITY);
    CHECK(jobspec_compact(v, &out, &len, NULL) == CF_EINVAL && !out &&
              len == 0, "infinite refused");
    cJSON_Delete(v);
    v = cJSON_CreateRaw("1");
    CHECK(jobspec_compact(v, &out, &len, NULL) == CF_EINVAL && !out,
          "raw refused");
    cJSON_Delete(v);
}

/* A stored variant decoded again, run, and its row written. */
static void
test_summary_row(void)
{
    struct jobspec js;
    struct recipe_errors errs;
    enum cf_status st = parse_job(
        "\"recipe\": " BASE_RECIPE ", \"sweep\": {\"/steps/1/epsilon\": "
        "[0.02, 0.05]}",
        &js, &errs);
    CHECK(st == CF_OK, "job: %s", cf_status_str(st));
    if (st != CF_OK)
        return;
    cJSON *af_json = cJSON_Parse(js.airfoil);
    struct airfoil_json_airfoil af;
    struct recipe rec;
    CHECK(airfoil_json_parse(af_json, "/airfoil", &af, NULL) == CF_OK,
          "stored airfoil");
    CHECK(decode_recipe(js.recipes[1], &rec), "stored recipe 1");
    cJSON_Delete(af_json);

    struct run_result r;
    struct cf_error err;
    run_result_init(&r);
    cf_error_init(&err);
    st = run_recipe(&af.data, af.normalize, &rec, &r, &err);
    CHECK(st == CF_OK, "run: %s", err.msg);
    char *row = NULL;
    size_t len = 0;
    if (st == CF_OK)
        st = jobspec_summary_row(&r, &rec, &row, &len, &err);
    CHECK(st == CF_OK && row && len == strlen(row), "row: %s", err.msg);
    cJSON *doc = row ? cJSON_Parse(row) : NULL;
    CHECK(doc != NULL, "row is JSON");
    if (doc) {
        const cJSON *ar = cJSON_GetObjectItemCaseSensitive(doc, "all_reached");
        CHECK(cJSON_IsBool(ar) && cJSON_IsTrue(ar) == r.all_reached,
              "all_reached");
        const cJSON *mc = cJSON_GetObjectItemCaseSensitive(doc, "max_change");
        CHECK(cJSON_IsNumber(mc) && mc->valuedouble == r.max_change &&
                  mc->valuedouble > 0 && mc->valuedouble < 0.01,
              "max_change %g", mc ? mc->valuedouble : -1);
        const cJSON *steps = cJSON_GetObjectItemCaseSensitive(doc, "steps");
        CHECK(cJSON_GetArraySize(steps) == 2, "two steps");
        static const char *const keys[5] = {
            "epsilon_target", "epsilon_achieved", "max_abs_change",
            "roughness_before", "roughness_after"};
        int i = 0;
        for (const cJSON *s = steps ? steps->child : NULL; s;
             s = s->next, i++) {
            const cJSON *sf = cJSON_GetObjectItemCaseSensitive(s, "surface");
            CHECK(cJSON_IsString(sf) &&
                      strcmp(sf->valuestring, i ? "lower" : "upper") == 0,
                  "step %d surface", i);
            const cJSON *oc = cJSON_GetObjectItemCaseSensitive(s, "outcome");
            CHECK(cJSON_IsString(oc) &&
                      strcmp(oc->valuestring,
                             document_outcome_name(r.step[i].outcome)) == 0,
                  "step %d outcome", i);
            for (int k = 0; k < 5; k++) {
                const cJSON *v = cJSON_GetObjectItemCaseSensitive(s, keys[k]);
                CHECK(cJSON_IsNumber(v) && isfinite(v->valuedouble),
                      "step %d %s finite", i, keys[k]);
            }
            const cJSON *et = cJSON_GetObjectItemCaseSensitive(s,
                                                               "epsilon_target");
            CHECK(et && et->valuedouble == (i ? 0.05 : 0.01),
                  "step %d epsilon_target %g", i, et ? et->valuedouble : 0);
            const cJSON *th = cJSON_GetObjectItemCaseSensitive(s, "thickness");
            CHECK(cJSON_GetArraySize(th) == r.step[i].n_stations,
                  "step %d stations", i);
            if (i == 0) {
                CHECK(r.step[0].n_stations >= 2, "upper step has stations");
                const cJSON *t0 = cJSON_GetArrayItem(th, 0);
                const cJSON *x = cJSON_GetObjectItemCaseSensitive(t0, "x");
                const cJSON *bf = cJSON_GetObjectItemCaseSensitive(t0,
                                                                   "before");
                const cJSON *af2 = cJSON_GetObjectItemCaseSensitive(t0,
                                                                    "after");
                CHECK(x && x->valuedouble > 0 && x->valuedouble < 1 && bf &&
                          bf->valuedouble > 0.02 && af2 &&
                          fabs(af2->valuedouble - bf->valuedouble) < 1e-3,
                      "station 0: thickness about kept");
            }
        }
        cJSON_Delete(doc);
    }
    free(row);

    /* non-finite numbers become null */
    r.step[0].roughness_after = NAN;
    r.max_change = INFINITY;
    st = jobspec_summary_row(&r, NULL, &row, &len, &err);
    CHECK(st == CF_OK && strstr(row, "\"max_change\":null") &&
              strstr(row, "\"roughness_after\":null"),
          "nulls: %s", row ? row : "");
    free(row);
    /* a recipe with another step count */
    rec.n_steps = 1;
    st = jobspec_summary_row(&r, &rec, &row, &len, &err);
    CHECK(st == CF_EINVAL && !row && len == 0, "step count mismatch");
    run_result_clear(&r);
    airfoil_json_clear(&af);
    jobspec_clear(&js);
}

static void
test_presets(void)
{
    char *out = NULL;
    size_t len = 0;
    struct cf_error err;
    cf_error_init(&err);
    enum cf_status st = jobspec_presets_write(&out, &len, &err);
    CHECK(st == CF_OK && out && len == strlen(out), "presets: %s", err.msg);
    cJSON *doc = out ? cJSON_Parse(out) : NULL;
    const cJSON *list = cJSON_GetObjectItemCaseSensitive(doc, "presets");
    CHECK(cJSON_IsArray(list) &&
              cJSON_GetArraySize(list) == recipe_preset_count(),
          "one entry per preset");
    const cJSON *clean = NULL;
    for (const cJSON *p = list ? list->child : NULL; p; p = p->next) {
        const cJSON *nm = cJSON_GetObjectItemCaseSensitive(p, "name");
        if (cJSON_IsString(nm) && strcmp(nm->valuestring, "cleanup") == 0)
            clean = p;
    }
    CHECK(clean != NULL, "cleanup listed: %s", out ? out : "");
    if (clean) {
        struct recipe r;
        CHECK(recipe_preset("cleanup", &r, &err) == CF_OK, "expand");
        const cJSON *d = cJSON_GetObjectItemCaseSensitive(clean,
                                                          "description");
        CHECK(cJSON_IsString(d) && strlen(d->valuestring) > 20,
              "description");
        const cJSON *steps = cJSON_GetObjectItemCaseSensitive(clean, "steps");
        CHECK(cJSON_GetArraySize(steps) == r.n_steps && r.n_steps == 3,
              "three steps");
        static const char *const surf[3] = {"upper", "lower", "le"};
        static const double eps[3] = {0.001, 0.01, 0.001};
        int i = 0;
        for (const cJSON *s = steps ? steps->child : NULL; s && i < 3;
             s = s->next, i++) {
            const cJSON *sf = cJSON_GetObjectItemCaseSensitive(s, "surface");
            const cJSON *e = cJSON_GetObjectItemCaseSensitive(s, "epsilon");
            const cJSON *seg = cJSON_GetObjectItemCaseSensitive(s, "segment");
            CHECK(cJSON_IsString(sf) && strcmp(sf->valuestring, surf[i]) == 0,
                  "step %d surface", i);
            /* the clean-up's epsilons are upper limits (issue 12) */
            const cJSON *mx = cJSON_GetObjectItemCaseSensitive(e, "max");
            CHECK(cJSON_IsObject(e) && cJSON_IsNumber(mx) &&
                      mx->valuedouble == eps[i] &&
                      cJSON_GetArraySize(e) == 1,
                  "step %d epsilon {\"max\": %g}", i, eps[i]);
            if (i < 2)
                CHECK(cJSON_GetArraySize(seg) == 2 &&
                          cJSON_GetArrayItem(seg, 0)->valuedouble == 0 &&
                          cJSON_GetArrayItem(seg, 1)->valuedouble == 1,
                      "step %d full chord", i);
            else
                CHECK(seg == NULL, "le step has no segment");
        }
        /* the steps read back as a recipe: the preset itself */
        cJSON *again = cJSON_CreateObject();
        cJSON_AddItemToObject(again, "steps", cJSON_Duplicate(steps, 1));
        struct recipe back;
        struct recipe_errors errs;
        recipe_errors_init(&errs);
        enum cf_status sb = recipe_parse(again, "", &back, &errs);
        CHECK(sb == CF_OK && back.n_steps == r.n_steps,
              "preset steps are a valid recipe: %s",
              errs.count ? errs.e[0].message : "");
        for (int k = 0; sb == CF_OK && k < r.n_steps; k++) {
            const struct recipe_step *x = &back.steps[k], *y = &r.steps[k];
            CHECK(x->surface == y->surface && x->method == y->method,
                  "step %d kind", k);
            if (y->surface == RECIPE_LE)
                CHECK(x->le.epsilon == y->le.epsilon &&
                          x->le.beta == y->le.beta &&
                          x->le.delta == y->le.delta &&
                          x->le.fix_le_point == y->le.fix_le_point &&
                          x->le.max_qp_solves == y->le.max_qp_solves,
                      "step %d le settings", k);
            else
                CHECK(x->surf.surface == y->surf.surface &&
                          x->surf.epsilon == y->surf.epsilon &&
                          x->surf.x_start == y->surf.x_start &&
                          x->surf.x_end == y->surf.x_end &&
                          x->surf.n_stations == y->surf.n_stations &&
                          x->surf.thickness_max == y->surf.thickness_max &&
                          x->surf.knot_reduction == y->surf.knot_reduction &&
                          x->surf.tau0 == y->surf.tau0 &&
                          x->surf.tau == y->surf.tau &&
                          x->surf.alpha_bar == y->surf.alpha_bar,
                      "step %d surface settings", k);
        }
        cJSON_Delete(again);
    }
    /* every preset's listed steps read back to the preset, epsilon kinds
     * and targets included */
    int n_presets = 0;
    for (const cJSON *p = list ? list->child : NULL; p; p = p->next) {
        const cJSON *nm = cJSON_GetObjectItemCaseSensitive(p, "name");
        struct recipe r, back;
        struct recipe_errors errs;
        recipe_errors_init(&errs);
        if (!cJSON_IsString(nm) ||
            recipe_preset(nm->valuestring, &r, &err) != CF_OK) {
            CHECK(false, "listed preset expands: %s", err.msg);
            continue;
        }
        n_presets++;
        cJSON *again = cJSON_CreateObject();
        cJSON_AddItemToObject(
            again, "steps",
            cJSON_Duplicate(cJSON_GetObjectItemCaseSensitive(p, "steps"), 1));
        enum cf_status sb = recipe_parse(again, "", &back, &errs);
        CHECK(sb == CF_OK && back.n_steps == r.n_steps,
              "preset %s reads back: %s", nm->valuestring,
              errs.count ? errs.e[0].message : "");
        for (int k = 0; sb == CF_OK && k < r.n_steps; k++) {
            const struct recipe_step *x = &back.steps[k], *y = &r.steps[k];
            CHECK(x->eps_kind == y->eps_kind &&
                      x->has_target == y->has_target &&
                      (!y->has_target ||
                       (x->target.max_extrema == y->target.max_extrema &&
                        x->target.n_monotone == y->target.n_monotone &&
                        x->target.eps_min == y->target.eps_min &&
                        x->target.eps_max == y->target.eps_max)),
                  "preset %s step %d: epsilon kind and target", nm->valuestring,
                  k);
        }
        cJSON_Delete(again);
    }
    CHECK(n_presets == 2, "cleanup and auto listed (%d)", n_presets);
    CHECK(recipe_preset_name(-1) == NULL &&
              recipe_preset_name(recipe_preset_count()) == NULL &&
              recipe_preset_description(recipe_preset_count()) == NULL,
          "out of range names");
    cJSON_Delete(doc);
    free(out);
}

int
main(void)
{
    airfoil_text = slurp(AIRFOIL_FILE);
    CHECK(airfoil_text != NULL, "read %s", AIRFOIL_FILE);
    if (!airfoil_text)
        return check_summary("test_jobspec");
    test_sweep_six();
    test_example_job();
    test_sweep_pointers();
    test_sweep_errors();
    test_sweep_bad_value();
    test_limits();
    test_forms();
    test_canonical();
    test_summary_row();
    test_presets();
    free(airfoil_text);
    return check_summary("test_jobspec");
}
