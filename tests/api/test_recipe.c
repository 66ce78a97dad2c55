/*
 * test_recipe.c - tests for recipe validation (api/recipe.h).
 *
 * Valid recipes must map every field onto the core settings; the preset
 * must expand to the paper's clean-up (method.md 5); a table of bad
 * recipes must each give exactly the expected errors (JSON pointer and a
 * message substring), all of them in one call. Single-threaded.
 */
#include "api/recipe.h"
#include "tests/check.h"

#include <cJSON.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

/* One expected error. */
struct expect {
    const char *pointer; /* exact pointer */
    const char *substr;  /* must occur in the message */
};

/* One bad recipe and the errors it must produce (all, in any order). */
struct bad_case {
    const char *json;       /* the recipe object */
    int n;                  /* number of errors expected */
    struct expect e[5];     /* them */
};

#define UP "\"surface\":\"upper\",\"epsilon\":0.01"
#define LE "\"surface\":\"le\",\"epsilon\":0.01"
#define STEP(body) "{\"steps\":[{" body "}]}"

static const struct bad_case bad_cases[] = {
    {"[]", 1, {{"/recipe", "must be an object"}}},
    {"{}", 1, {{"/recipe", "needs \"steps\""}}},
    {"{\"steps\":[{" UP "}],\"preset\":\"cleanup\"}", 1,
     {{"/recipe", "not both"}}},
    {"{\"steps\":[]}", 1, {{"/recipe/steps", "at least one step"}}},
    {"{\"steps\":{}}", 1, {{"/recipe/steps", "must be an array"}}},
    {"{\"preset\":\"tidy\"}", 1, {{"/recipe/preset", "not \"tidy\""}}},
    {"{\"preset\":3}", 1, {{"/recipe/preset", "not a number"}}},
    {"{\"steps\":[{" UP "}],\"color\":1}", 1,
     {{"/recipe/color", "Unknown field \"color\" in a recipe"}}},
    {"{\"steps\":[{" UP "}],\"steps\":[{" UP "}]}", 1,
     {{"/recipe/steps", "appears more than once"}}},
    {"{\"steps\":[5]}", 1, {{"/recipe/steps/0", "step must be an object"}}},
    {STEP("\"epsilon\":0.01"), 1,
     {{"/recipe/steps/0/surface", "\"surface\" is required"}}},
    {STEP("\"surface\":\"lower\""), 1,
     {{"/recipe/steps/0/epsilon", "\"epsilon\" is required"}}},
    {STEP("\"surface\":\"middle\",\"epsilon\":0.01"), 1,
     {{"/recipe/steps/0/surface", "\"upper\", \"lower\" or \"le\""}}},
    {STEP("\"surface\":1,\"epsilon\":0.01"), 1,
     {{"/recipe/steps/0/surface", "not a number"}}},
    {STEP("\"surface\":\"upper\",\"epsilon\":\"0.1\""), 1,
     {{"/recipe/steps/0/epsilon", "must be a number, not a string"}}},
    {STEP("\"surface\":\"upper\",\"epsilon\":0"), 1,
     {{"/recipe/steps/0/epsilon", "greater than 0"}}},
    {STEP("\"surface\":\"upper\",\"epsilon\":-2.5"), 1,
     {{"/recipe/steps/0/epsilon", "(got -2.5)"}}},
    {STEP("\"surface\":\"upper\",\"epsilon\":100.5"), 1,
     {{"/recipe/steps/0/epsilon", "at most 100"}}},
    {STEP("\"surface\":\"upper\",\"epsilon\":1e999"), 1,
     {{"/recipe/steps/0/epsilon", "finite"}}},
    {STEP(UP ",\"segment\":[0.2]"), 1,
     {{"/recipe/steps/0/segment", "two numbers"}}},
    {STEP(UP ",\"segment\":0.2"), 1,
     {{"/recipe/steps/0/segment", "two numbers"}}},
    {STEP(UP ",\"segment\":[0.5,0.2]"), 1,
     {{"/recipe/steps/0/segment", "less than its end"}}},
    {STEP(UP ",\"segment\":[0.3,0.3]"), 1,
     {{"/recipe/steps/0/segment", "less than its end"}}},
    {STEP(UP ",\"segment\":[-0.1,0.5]"), 1,
     {{"/recipe/steps/0/segment/0", "outside the chord"}}},
    {STEP(UP ",\"segment\":[0.1,\"x\"]"), 1,
     {{"/recipe/steps/0/segment/1", "\"x_end\" must be a number"}}},
    {STEP(UP ",\"segment\":[0.1,1.5]"), 1,
     {{"/recipe/steps/0/segment/1", "outside the chord"}}},
    {STEP(UP ",\"thickness\":\"0.3\""), 1,
     {{"/recipe/steps/0/thickness", "must be an object"}}},
    {STEP(UP ",\"thickness\":{\"at\":[0]}"), 1,
     {{"/recipe/steps/0/thickness/at/0", "strictly between 0 and 1"}}},
    {STEP(UP ",\"thickness\":{\"at\":[0.2,1.0]}"), 1,
     {{"/recipe/steps/0/thickness/at/1", "strictly between 0 and 1"}}},
    {STEP(UP ",\"thickness\":{\"at\":0.3}"), 1,
     {{"/recipe/steps/0/thickness/at", "must be an array"}}},
    {STEP(UP ",\"thickness\":{\"at\":[0.3,0.6,0.3]}"), 1,
     {{"/recipe/steps/0/thickness/at/2", "more than once"}}},
    {STEP(UP ",\"thickness\":{\"at\":[0.3,true]}"), 1,
     {{"/recipe/steps/0/thickness/at/1", "not a boolean"}}},
    {STEP(UP ",\"thickness\":{\"max\":\"yes\"}"), 1,
     {{"/recipe/steps/0/thickness/max", "true or false"}}},
    {STEP(UP ",\"thickness\":{\"at\":[0.3],\"mode\":\"closest\"}"), 1,
     {{"/recipe/steps/0/thickness/mode", "\"nearest\" or \"exact\""}}},
    {STEP(UP ",\"thickness\":{}"), 1,
     {{"/recipe/steps/0/thickness", "holds no station"}}},
    {STEP(UP ",\"thickness\":{\"at\":[0.3],\"where\":1}"), 1,
     {{"/recipe/steps/0/thickness/where", "Unknown field \"where\""}}},
    {STEP(UP ",\"thickness\":{\"max\":true,\"max\":false}"), 1,
     {{"/recipe/steps/0/thickness/max", "more than once"}}},
    {STEP(UP ",\"knot_reduction\":\"sometimes\""), 1,
     {{"/recipe/steps/0/knot_reduction", "\"auto\", \"off\" or an integer"}}},
    {STEP(UP ",\"knot_reduction\":0"), 1,
     {{"/recipe/steps/0/knot_reduction", "integer n0 from 1"}}},
    {STEP(UP ",\"knot_reduction\":2.5"), 1,
     {{"/recipe/steps/0/knot_reduction", "integer n0 from 1"}}},
    {STEP(UP ",\"knot_reduction\":1e12"), 1,
     {{"/recipe/steps/0/knot_reduction", "integer n0 from 1"}}},
    {STEP(UP ",\"tau0\":0"), 1, {{"/recipe/steps/0/tau0", "greater than 0"}}},
    {STEP(UP ",\"tau0\":\"1e-6\""), 1,
     {{"/recipe/steps/0/tau0", "not a string"}}},
    {STEP(UP ",\"tau\":\"flat\""), 1,
     {{"/recipe/steps/0/tau", "\"paper\" or \"uniform\""}}},
    {STEP(UP ",\"alpha_bar\":-0.5"), 1,
     {{"/recipe/steps/0/alpha_bar", "greater than 0"}}},
    {STEP(UP ",\"alpha_bar\":null"), 1,
     {{"/recipe/steps/0/alpha_bar", "not null"}}},
    {STEP(UP ",\"beta\":1.0"), 1,
     {{"/recipe/steps/0/beta", "does not apply to an \"upper\" step"}}},
    {STEP("\"surface\":\"lower\",\"epsilon\":0.01,\"fix_le_point\":true"), 1,
     {{"/recipe/steps/0/fix_le_point", "does not apply to a \"lower\""}}},
    {STEP(LE ",\"segment\":[0,1]"), 1,
     {{"/recipe/steps/0/segment", "does not apply to an \"le\" step"}}},
    {STEP(LE ",\"tau\":\"paper\""), 1,
     {{"/recipe/steps/0/tau", "does not apply to an \"le\" step"}}},
    {STEP(LE ",\"beta\":0"), 1, {{"/recipe/steps/0/beta", "greater than 0"}}},
    {STEP(LE ",\"delta\":\"x\""), 1,
     {{"/recipe/steps/0/delta", "must be a number"}}},
    {STEP(LE ",\"fix_le_point\":1"), 1,
     {{"/recipe/steps/0/fix_le_point", "true or false"}}},
    /* R-RECIPE-001, R-RECIPE-002: the baselines: LE steps are CFACS only;
     * each method takes its own fields and rejects the others'. */
    {STEP(LE ",\"method\":\"smoothing_spline\""), 1,
     {{"/recipe/steps/0/method", "upper and lower surfaces only"}}},
    {STEP(LE ",\"method\":\"cdisc\",\"beta\":2"), 1,
     {{"/recipe/steps/0/method", "an \"le\" step uses \"cfacs\""}}},
    {STEP(LE ",\"lambda\":0.5"), 1,
     {{"/recipe/steps/0/lambda", "does not apply to an \"le\" step"}}},
    {STEP(UP ",\"lambda\":0.5"), 1,
     {{"/recipe/steps/0/lambda",
       "does not apply to an \"upper\" step with method \"cfacs\""}}},
    {STEP(UP ",\"method\":\"smoothing_spline\",\"knot_reduction\":\"off\","
          "\"tau\":\"paper\",\"sweeps\":3"),
     3,
     {{"/recipe/steps/0/knot_reduction", "with method \"smoothing_spline\""},
      {"/recipe/steps/0/tau", "does not apply"},
      {"/recipe/steps/0/sweeps", "does not apply"}}},
    {STEP(UP ",\"method\":\"cdisc\",\"tau0\":1e-6,"
          "\"thickness\":{\"at\":[0.3],\"mode\":\"exact\"}"),
     2,
     {{"/recipe/steps/0/tau0", "with method \"cdisc\""},
      {"/recipe/steps/0/thickness/mode",
       "\"thickness\" of an \"upper\" step with method \"cdisc\""}}},
    {STEP(UP ",\"thickness\":{\"at\":[0.3],\"hold\":false}"), 1,
     {{"/recipe/steps/0/thickness/hold", "does not apply"}}},
    {STEP(UP ",\"method\":\"smoothing_spline\",\"thickness\":{\"at\":[0.3],"
          "\"hold\":\"no\",\"mode\":\"nearest\"}"),
     2,
     {{"/recipe/steps/0/thickness/hold", "true or false"},
      {"/recipe/steps/0/thickness/mode", "does not apply"}}},
    {STEP("\"surface\":\"lower\",\"method\":\"smoothing_spline\""), 1,
     {{"/recipe/steps/0/epsilon", "\"epsilon\" is required"}}},
    {STEP("\"surface\":\"lower\",\"method\":\"cdisc\",\"lambda\":0"), 1,
     {{"/recipe/steps/0/lambda", "greater than 0 and at most 1"}}},
    {STEP("\"surface\":\"lower\",\"method\":\"cdisc\",\"lambda\":1.5,"
          "\"sweeps\":0,\"param\":\"s\""),
     3,
     {{"/recipe/steps/0/lambda", "(got 1.5)"},
      {"/recipe/steps/0/sweeps", "integer from 1 to 100000"},
      {"/recipe/steps/0/param", "\"x\" or \"t\""}}},
    {STEP("\"surface\":\"lower\",\"method\":\"cdisc\",\"sweeps\":2.5,"
          "\"rescale_thickness\":1"),
     2,
     {{"/recipe/steps/0/sweeps", "(got 2.5)"},
      {"/recipe/steps/0/rescale_thickness", "true or false"}}},
    {STEP("\"surface\":\"lower\",\"method\":\"cdisc\",\"sweeps\":100001"), 1,
     {{"/recipe/steps/0/sweeps", "integer from 1 to 100000"}}},
    {STEP("\"surface\":\"upper\",\"method\":\"cdisc\","
          "\"rescale_thickness\":true"),
     1,
     {{"/recipe/steps/0/rescale_thickness", "needs thickness stations"}}},
    {STEP(UP ",\"rescale_thickness\":true"), 1,
     {{"/recipe/steps/0/rescale_thickness", "does not apply"}}},
    /* An unknown method: the method-specific fields are not judged. */
    {STEP(UP ",\"method\":\"spline\",\"lambda\":0.5,\"tau\":\"paper\""), 1,
     {{"/recipe/steps/0/method", "not \"spline\""}}},
    {STEP(UP ",\"method\":\"magic\""), 1,
     {{"/recipe/steps/0/method", "not \"magic\""}}},
    {STEP(UP ",\"epsilon\":0.02"), 1,
     {{"/recipe/steps/0/epsilon", "\"epsilon\" appears more than once"}}},
    {STEP(UP ",\"a/b~c\":1"), 1,
     {{"/recipe/steps/0/a~1b~0c", "Unknown field \"a/b~c\""}}},
    {STEP("\"surface\":\"upper\",\"Epsilon\":0.01"), 2,
     {{"/recipe/steps/0/Epsilon", "Unknown field \"Epsilon\""},
      {"/recipe/steps/0/epsilon", "is required"}}},
    /* An unknown surface: surface-specific fields are not judged. */
    {STEP("\"surface\":\"top\",\"epsilon\":0.01,\"beta\":2,\"tau\":\"paper\""),
     1, {{"/recipe/steps/0/surface", "not \"top\""}}},
    /* Targets and epsilon forms (issue 12, R-RECIPE-010, R-RECIPE-011). */
    {STEP("\"surface\":\"upper\",\"target\":{\"max_extrema\":4},"
          "\"epsilon\":0.01"),
     1, {{"/recipe/steps/0/epsilon", "search range"}}},
    {STEP("\"surface\":\"upper\",\"epsilon\":{\"min\":0.01,"
          "\"max\":0.1}"),
     1, {{"/recipe/steps/0/epsilon", "applies to a step with a"}}},
    {STEP("\"surface\":\"upper\",\"epsilon\":{}"), 1,
     {{"/recipe/steps/0/epsilon", "needs \"max\""}}},
    {STEP("\"surface\":\"upper\",\"epsilon\":{\"max\":0,"
          "\"tol\":1}"),
     2,
     {{"/recipe/steps/0/epsilon/max", "greater than 0"},
      {"/recipe/steps/0/epsilon/tol", "Unknown field"}}},
    {STEP("\"surface\":\"upper\",\"target\":{\"max_extrema\":4},"
          "\"epsilon\":{\"min\":0.2,\"max\":0.1}"),
     1, {{"/recipe/steps/0/epsilon", "\"min\" < \"max\""}}},
    {STEP("\"surface\":\"upper\",\"target\":{}"), 1,
     {{"/recipe/steps/0/target", "holds no goal"}}},
    {STEP("\"surface\":\"upper\",\"target\":{\"max_extrema\":-1,"
          "\"monotone\":[[0.5,0.2]],\"x\":1}"),
     3,
     {{"/recipe/steps/0/target/max_extrema", ""},
      {"/recipe/steps/0/target/monotone/0", "less than"},
      {"/recipe/steps/0/target/x", "Unknown field"}}},
    {STEP("\"surface\":\"le\",\"target\":{\"max_extrema\":4}"), 2,
     {{"/recipe/steps/0/target", ""},
      {"/recipe/steps/0/epsilon", "is required"}}},
    {STEP("\"surface\":\"upper\",\"method\":\"cdisc\","
          "\"target\":{\"max_extrema\":4}"),
     1, {{"/recipe/steps/0/target", ""}}},
    /* Several errors at once, across steps and levels. */
    {"{\"steps\":[{\"surface\":\"upper\",\"epsilon\":-1,\"segment\":[0.9,0.1]},"
     "{\"surface\":\"le\",\"epsilon\":0.001},"
     "{\"epsilon\":0.01,\"tau\":\"x\"}],\"extra\":null}",
     5,
     {{"/recipe/steps/0/epsilon", "greater than 0"},
      {"/recipe/steps/0/segment", "less than"},
      {"/recipe/steps/2/tau", "not \"x\""},
      {"/recipe/steps/2/surface", "is required"},
      {"/recipe/extra", "Unknown field"}}},
};

/* Parses text (must be valid JSON) and validates it under prefix. */
static enum cf_status
parse_text(const char *text, const char *prefix, struct recipe *r,
           struct recipe_errors *errs)
{
    cJSON *json = cJSON_ParseWithLengthOpts(text, strlen(text) + 1, NULL, 1);
    CHECK(json != NULL, "test input is not JSON: %s", text);
    if (!json)
        return CF_EPARSE;
    enum cf_status st = recipe_parse(json, prefix, r, errs);
    cJSON_Delete(json);
    return st;
}

/* Does errs hold an error at pointer whose message contains substr? */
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
dump_errors(const char *what, const struct recipe_errors *errs)
{
    for (int i = 0; i < errs->count; i++)
        fprintf(stderr, "  %s: [%s] %s\n", what, errs->e[i].pointer,
                errs->e[i].message);
}

static void
test_bad_cases(void)
{
    static struct recipe r;
    static struct recipe_errors errs;
    int n_cases = (int)(sizeof bad_cases / sizeof bad_cases[0]);
    CHECK(n_cases >= 30, "only %d bad cases", n_cases);
    for (int c = 0; c < n_cases; c++) {
        const struct bad_case *bc = &bad_cases[c];
        recipe_errors_init(&errs);
        enum cf_status st = parse_text(bc->json, "/recipe", &r, &errs);
        CHECK(st == CF_EINVAL, "case %d: status %d for %s", c, st, bc->json);
        CHECK(r.n_steps == 0 && r.preset[0] == '\0',
              "case %d: out not cleared", c);
        bool ok = errs.count == bc->n && errs.more == 0;
        CHECK(ok, "case %d: %d errors, want %d: %s", c, errs.count, bc->n,
              bc->json);
        for (int k = 0; k < bc->n; k++) {
            bool found = has_error(&errs, bc->e[k].pointer, bc->e[k].substr);
            CHECK(found, "case %d: no error at %s containing '%s'", c,
                  bc->e[k].pointer, bc->e[k].substr);
            ok = ok && found;
        }
        for (int i = 0; i < errs.count; i++) {
            size_t len = strlen(errs.e[i].message);
            CHECK(len > 0 && errs.e[i].message[len - 1] == '.',
                  "case %d: message is not a sentence: %s", c,
                  errs.e[i].message);
        }
        if (!ok)
            dump_errors("got", &errs);
    }
}

static void
test_valid_surface(void)
{
    static struct recipe r;
    static struct recipe_errors errs;
    const char *text =
        "{\"steps\":[{\"surface\":\"upper\",\"epsilon\":0.0237,"
        "\"segment\":[0.125,0.875],"
        "\"thickness\":{\"at\":[0.15,0.6],\"max\":true,\"mode\":\"exact\"},"
        "\"knot_reduction\":37,\"tau0\":2.5e-6,\"tau\":\"uniform\","
        "\"alpha_bar\":0.4375,\"method\":\"cfacs\"},"
        "{\"surface\":\"lower\",\"epsilon\":1.385,\"knot_reduction\":\"off\","
        "\"thickness\":{\"at\":[0.35]}},"
        "{\"surface\":\"upper\",\"epsilon\":100,\"knot_reduction\":\"auto\","
        "\"tau\":\"paper\",\"segment\":[0,1],\"thickness\":{\"max\":true,"
        "\"mode\":\"nearest\"}}]}";
    recipe_errors_init(&errs);
    enum cf_status st = parse_text(text, "/recipe", &r, &errs);
    CHECK(st == CF_OK, "status %d", st);
    if (st != CF_OK)
        dump_errors("valid", &errs);
    CHECK(errs.count == 0, "%d errors", errs.count);
    CHECK(r.n_steps == 3, "n_steps %d", r.n_steps);
    CHECK(r.preset[0] == '\0', "preset '%s'", r.preset);

    const struct recipe_step *s = &r.steps[0];
    const struct cf_surface_settings *u = &s->surf;
    CHECK(s->surface == RECIPE_UPPER && s->method == RECIPE_CFACS,
          "step 0 kind %d method %d", s->surface, s->method);
    CHECK(u->surface == CF_UPPER, "step 0 core surface %d", u->surface);
    CHECK_REL(u->epsilon, 0.0237, 0.0, "epsilon");
    CHECK_REL(u->x_start, 0.125, 0.0, "x_start");
    CHECK_REL(u->x_end, 0.875, 0.0, "x_end");
    CHECK(u->n_stations == 2, "n_stations %d", u->n_stations);
    CHECK_REL(u->stations[0], 0.15, 0.0, "station 0");
    CHECK_REL(u->stations[1], 0.6, 0.0, "station 1");
    CHECK(u->thickness_max, "thickness_max");
    CHECK(u->thickness_mode == CF_THICKNESS_EXACT, "mode %d",
          u->thickness_mode);
    CHECK(u->knot_reduction == CF_KNOTS_FIXED && u->n0 == 37,
          "knots %d n0 %d", u->knot_reduction, u->n0);
    CHECK_REL(u->tau0, 2.5e-6, 0.0, "tau0");
    CHECK(u->tau == CF_TAU_UNIFORM, "tau %d", u->tau);
    CHECK_REL(u->alpha_bar, 0.4375, 0.0, "alpha_bar");
    CHECK(u->max_qp_solves == 400, "max_qp_solves %d", u->max_qp_solves);

    s = &r.steps[1];
    u = &s->surf;
    CHECK(s->surface == RECIPE_LOWER && u->surface == CF_LOWER,
          "step 1 kind %d core %d", s->surface, u->surface);
    CHECK_REL(u->epsilon, 1.385, 0.0, "epsilon 1");
    CHECK(u->knot_reduction == CF_KNOTS_OFF, "knots %d", u->knot_reduction);
    CHECK(u->n_stations == 1 && !u->thickness_max, "stations %d max %d",
          u->n_stations, u->thickness_max);
    CHECK(u->thickness_mode == CF_THICKNESS_NEAREST, "default mode");
    CHECK(u->x_start == 0.0 && u->x_end == 1.0, "default segment");
    CHECK(u->tau == CF_TAU_PAPER && u->tau0 == 1e-6, "default tau");
    CHECK(u->alpha_bar == 0.0, "default alpha_bar %g", u->alpha_bar);

    s = &r.steps[2];
    u = &s->surf;
    CHECK(s->surface == RECIPE_UPPER, "step 2 kind %d", s->surface);
    CHECK_REL(u->epsilon, 100.0, 0.0, "epsilon 2");
    CHECK(u->knot_reduction == CF_KNOTS_AUTO, "knots %d", u->knot_reduction);
    CHECK(u->n_stations == 0 && u->thickness_max, "max-only thickness");
}

static void
test_valid_le(void)
{
    static struct recipe r;
    struct cf_le_settings dflt;
    const char *text =
        "{\"steps\":[{\"surface\":\"le\",\"epsilon\":0.00135,\"beta\":0.75,"
        "\"delta\":0.0025,\"fix_le_point\":true,\"method\":\"cfacs\"},"
        "{\"epsilon\":0.002,\"surface\":\"le\"}]}";
    /* No error list: only the status matters. */
    enum cf_status st = parse_text(text, "", &r, NULL);
    CHECK(st == CF_OK, "status %d", st);
    CHECK(r.n_steps == 2, "n_steps %d", r.n_steps);
    const struct cf_le_settings *le = &r.steps[0].le;
    CHECK(r.steps[0].surface == RECIPE_LE, "kind %d", r.steps[0].surface);
    CHECK_REL(le->epsilon, 0.00135, 0.0, "le epsilon");
    CHECK_REL(le->beta, 0.75, 0.0, "beta");
    CHECK_REL(le->delta, 0.0025, 0.0, "delta");
    CHECK(le->fix_le_point, "fix_le_point");
    cf_le_settings_default(&dflt);
    le = &r.steps[1].le;
    CHECK_REL(le->epsilon, 0.002, 0.0, "le epsilon 1");
    CHECK(le->beta == dflt.beta && le->delta == dflt.delta &&
              !le->fix_le_point && le->max_qp_solves == dflt.max_qp_solves,
          "LE defaults beta %g delta %g", le->beta, le->delta);
}

/* Baseline steps map onto the core settings of core/baseline.h. */
static void
test_valid_baselines(void)
{
    static struct recipe r;
    static struct recipe_errors errs;
    const char *text =
        "{\"steps\":[{\"surface\":\"lower\",\"method\":\"smoothing_spline\","
        "\"epsilon\":0.0375,\"segment\":[0.125,0.8125],\"alpha_bar\":0.4375,"
        "\"thickness\":{\"at\":[0.15,0.6],\"max\":true}},"
        "{\"surface\":\"upper\",\"method\":\"smoothing_spline\","
        "\"epsilon\":0.02,\"thickness\":{\"at\":[0.3],\"hold\":false}},"
        "{\"surface\":\"upper\",\"method\":\"cdisc\",\"epsilon\":0.0125,"
        "\"lambda\":0.625,\"sweeps\":2385,\"param\":\"t\","
        "\"segment\":[0.04,0.9],\"thickness\":{\"at\":[0.15,0.6],\"max\":true},"
        "\"rescale_thickness\":true},"
        "{\"surface\":\"lower\",\"method\":\"cdisc\"}]}";
    recipe_errors_init(&errs);
    enum cf_status st = parse_text(text, "/recipe", &r, &errs);
    CHECK(st == CF_OK && errs.count == 0 && r.n_steps == 4,
          "status %d errors %d steps %d", st, errs.count, r.n_steps);
    if (st != CF_OK) {
        dump_errors("baselines", &errs);
        return;
    }
    const struct cf_smoothing_spline_settings *a = &r.steps[0].spline;
    CHECK(r.steps[0].surface == RECIPE_LOWER &&
              r.steps[0].method == RECIPE_SMOOTHING_SPLINE &&
              a->surface == CF_LOWER,
          "step 0 kind");
    CHECK_REL(a->epsilon, 0.0375, 0.0, "spline epsilon");
    CHECK(a->x_start == 0.125 && a->x_end == 0.8125, "spline segment");
    CHECK(a->n_stations == 2 && a->stations[1] == 0.6 && a->thickness_max,
          "spline stations");
    CHECK(a->hold_stations, "stations held by default");
    CHECK_REL(a->alpha_bar, 0.4375, 0.0, "spline alpha_bar");
    CHECK(a->max_solves == 200 && a->time_limit_ms == 0.0, "spline budget");
    a = &r.steps[1].spline;
    CHECK(a->surface == CF_UPPER && !a->hold_stations && a->n_stations == 1 &&
              a->x_start == 0.0 && a->x_end == 1.0,
          "spline step 1: hold false, full chord");
    const struct cf_cdisc_settings *c = &r.steps[2].cdisc;
    CHECK(r.steps[2].method == RECIPE_CDISC && c->surface == CF_UPPER,
          "step 2 kind");
    CHECK_REL(c->epsilon, 0.0125, 0.0, "cdisc epsilon");
    CHECK_REL(c->lambda, 0.625, 0.0, "cdisc lambda");
    CHECK(c->sweeps == 2385 && c->param == CF_CDISC_PARAM_T,
          "cdisc sweeps %d param %d", c->sweeps, c->param);
    CHECK(c->x_start == 0.04 && c->x_end == 0.9 && c->n_stations == 2 &&
              c->thickness_max && c->rescale_thickness,
          "cdisc segment and rescaling");
    c = &r.steps[3].cdisc;
    CHECK(c->surface == CF_LOWER && c->epsilon == 0.0 && c->lambda == 0.5 &&
              c->sweeps == 100 && c->param == CF_CDISC_PARAM_X &&
              !c->rescale_thickness && c->n_stations == 0,
          "cdisc defaults (no epsilon: all sweeps)");
    CHECK(strcmp(recipe_method_name(RECIPE_SMOOTHING_SPLINE),
                 "smoothing_spline") == 0 &&
              strcmp(recipe_method_name(RECIPE_CDISC), "cdisc") == 0 &&
              strcmp(recipe_method_name((enum recipe_method)7), "unknown") ==
                  0,
          "method names");
    /* time limits reach CFACS, LE and spline steps, not CDISC */
    recipe_set_time_limit(&r, 125.0);
    CHECK(r.steps[0].spline.time_limit_ms == 125.0 &&
              r.steps[1].spline.time_limit_ms == 125.0 &&
              r.steps[2].cdisc.sweeps == 2385,
          "recipe_set_time_limit");
    recipe_set_time_limit(NULL, 1.0);
}

static void
check_cleanup(const struct recipe *r, const char *what)
{
    static const enum recipe_surface kind[] = {RECIPE_UPPER, RECIPE_LOWER,
                                               RECIPE_LE};
    static const double eps[] = {0.001, 0.01, 0.001};
    CHECK(r->n_steps == 3, "%s: n_steps %d", what, r->n_steps);
    CHECK(strcmp(r->preset, "cleanup") == 0, "%s: preset '%s'", what,
          r->preset);
    for (int i = 0; i < 3 && i < r->n_steps; i++) {
        const struct recipe_step *s = &r->steps[i];
        CHECK(s->surface == kind[i] && s->method == RECIPE_CFACS,
              "%s: step %d kind %s", what, i, recipe_surface_name(s->surface));
        double e = s->surface == RECIPE_LE ? s->le.epsilon : s->surf.epsilon;
        CHECK_REL(e, eps[i], 0.0, "cleanup epsilon");
        if (s->surface != RECIPE_LE) {
            CHECK(s->surf.x_start == 0.0 && s->surf.x_end == 1.0,
                  "%s: step %d not full chord", what, i);
            CHECK(s->surf.surface == (i == 0 ? CF_UPPER : CF_LOWER),
                  "%s: step %d core surface %d", what, i, s->surf.surface);
            CHECK(s->surf.knot_reduction == CF_KNOTS_AUTO &&
                      s->surf.n_stations == 0,
                  "%s: step %d not default", what, i);
        } else {
            CHECK(s->le.beta == 1.0 && s->le.delta == 0.001,
                  "%s: LE defaults", what);
        }
    }
}

static void
test_preset(void)
{
    static struct recipe r;
    static struct recipe_errors errs;
    struct cf_error err;
    recipe_errors_init(&errs);
    enum cf_status st = parse_text("{\"preset\":\"cleanup\"}", "/recipe", &r,
                                   &errs);
    CHECK(st == CF_OK && errs.count == 0, "status %d errors %d", st,
          errs.count);
    check_cleanup(&r, "parsed");
    st = recipe_preset("cleanup", &r, &err);
    CHECK(st == CF_OK, "recipe_preset status %d", st);
    check_cleanup(&r, "direct");
    cf_error_init(&err);
    st = recipe_preset("Cleanup", &r, &err);
    CHECK(st == CF_EINVAL && err.code == CF_EINVAL && r.n_steps == 0,
          "unknown preset: status %d n_steps %d", st, r.n_steps);
    CHECK(strstr(err.msg, "unknown preset \"Cleanup\"") != NULL, "msg '%s'",
          err.msg);
    CHECK(recipe_preset(NULL, &r, NULL) == CF_EINVAL, "NULL preset name");
    CHECK(strcmp(recipe_surface_name(RECIPE_LE), "le") == 0 &&
              strcmp(recipe_method_name(RECIPE_CFACS), "cfacs") == 0,
          "names");
}

/* Targets, ranges and upper limits map onto the step (R-RECIPE-010,
 * R-RECIPE-011); the auto preset holds two searches and an LE limit. */
static void
test_targets(void)
{
    static struct recipe r;
    static struct recipe_errors errs;
    struct cf_error err;
    recipe_errors_init(&errs);
    enum cf_status st = parse_text(
        "{\"steps\":[{\"surface\":\"lower\",\"target\":{\"max_extrema\":"
        "3,\"monotone\":[[0.2,0.45],[0.6,0.8]]},\"epsilon\":{\"min\":"
        "0.00238}},{\"surface\":\"upper\",\"target\":{\"monotone\":[[0.1,"
        "0.3]],\"accept_bounds\":true}},{\"surface\":\"le\",\"epsilon\":"
        "{\"max\":0.0021}},"
        "{\"surface\":\"upper\",\"epsilon\":0.0137}]}",
        "/recipe", &r, &errs);
    dump_errors("targets", &errs);
    CHECK(st == CF_OK && r.n_steps == 4, "targets parse: %d", st);
    const struct recipe_step *a = &r.steps[0], *b = &r.steps[1];
    CHECK(a->has_target && a->eps_kind == RECIPE_EPS_SEARCH &&
              a->target.max_extrema == 3 && a->target.n_monotone == 2 &&
              a->target.monotone[1][0] == 0.6 &&
              a->target.monotone[1][1] == 0.8 &&
              a->target.eps_min == 0.00238 &&
              a->target.eps_max == RECIPE_TARGET_EPS_MAX &&
              a->surf.surface == CF_LOWER,
          "lower target, range min given");
    CHECK(!a->target.accept_bounds && b->target.accept_bounds,
          "accept_bounds parsed (default false)");
    CHECK(b->has_target && b->target.max_extrema == -1 &&
              b->target.n_monotone == 1 &&
              b->target.eps_min == RECIPE_TARGET_EPS_MIN &&
              b->target.eps_max == RECIPE_TARGET_EPS_MAX,
          "monotone-only target, default range");
    CHECK(r.steps[2].eps_kind == RECIPE_EPS_LIMIT &&
              r.steps[2].le.epsilon == 0.0021 && !r.steps[2].has_target,
          "LE upper limit");
    CHECK(r.steps[3].eps_kind == RECIPE_EPS_EXACT &&
              r.steps[3].surf.epsilon == 0.0137,
          "a number stays exact");
    recipe_errors_init(&errs);
    st = parse_text("{\"preset\":\"auto\"}", "/recipe", &r, &errs);
    CHECK(st == CF_OK && r.n_steps == 3 && strcmp(r.preset, "auto") == 0,
          "auto preset parses: %d", st);
    CHECK(r.steps[0].target.accept_bounds && r.steps[1].target.accept_bounds,
          "auto: a search the bounds stop is accepted");
    CHECK(r.steps[0].has_target && r.steps[0].surface == RECIPE_UPPER &&
              r.steps[1].has_target && r.steps[1].surface == RECIPE_LOWER &&
              r.steps[0].target.max_extrema > 0 &&
              r.steps[0].target.eps_min < r.steps[0].target.eps_max &&
              r.steps[2].surface == RECIPE_LE &&
              r.steps[2].eps_kind == RECIPE_EPS_LIMIT,
          "auto: two searches, then the LE section");
    CHECK(recipe_preset("cleanup", &r, &err) == CF_OK &&
              r.steps[0].eps_kind == RECIPE_EPS_LIMIT &&
              r.steps[1].eps_kind == RECIPE_EPS_LIMIT &&
              r.steps[2].eps_kind == RECIPE_EPS_LIMIT,
          "cleanup's epsilons are upper limits");
}

/* Appends s to buf (capacity cap). */
static void
append(char *buf, size_t cap, const char *s)
{
    size_t len = strlen(buf);
    snprintf(buf + len, cap - len, "%s", s);
}

/* Appends n copies of step (comma separated) to buf. */
static void
repeat_steps(char *buf, size_t cap, const char *step, int n)
{
    size_t len = strlen(buf);
    for (int i = 0; i < n; i++)
        len += (size_t)snprintf(buf + len, cap - len, "%s%s", i ? "," : "",
                                step);
}

static void
test_limits(void)
{
    static char text[16384];
    static struct recipe r;
    static struct recipe_errors errs;

    /* Exactly 64 steps are fine. */
    snprintf(text, sizeof text, "{\"steps\":[");
    repeat_steps(text, sizeof text, "{" UP "}", RECIPE_MAX_STEPS);
    append(text, sizeof text, "]}");
    recipe_errors_init(&errs);
    CHECK(parse_text(text, "/recipe", &r, &errs) == CF_OK &&
              r.n_steps == RECIPE_MAX_STEPS,
          "64 steps: n_steps %d errors %d", r.n_steps, errs.count);

    /* 65 steps: the limit error, and the extra step is still validated. */
    snprintf(text, sizeof text, "{\"steps\":[");
    repeat_steps(text, sizeof text, "{" UP "}", RECIPE_MAX_STEPS);
    append(text, sizeof text, ",{\"surface\":\"upper\",\"epsilon\":-1}]}");
    recipe_errors_init(&errs);
    CHECK(parse_text(text, "/recipe", &r, &errs) == CF_EINVAL, "65 steps");
    CHECK(errs.count == 2 &&
              has_error(&errs, "/recipe/steps", "at most 64 are allowed") &&
              has_error(&errs, "/recipe/steps/64/epsilon", "greater than 0"),
          "65 steps: %d errors", errs.count);

    /* 70 bad steps: 71 errors, 64 kept, 7 counted. */
    snprintf(text, sizeof text, "{\"steps\":[");
    repeat_steps(text, sizeof text, "{\"surface\":\"le\",\"epsilon\":0}", 70);
    append(text, sizeof text, "]}");
    recipe_errors_init(&errs);
    CHECK(parse_text(text, "/recipe", &r, &errs) == CF_EINVAL, "70 steps");
    CHECK(errs.count == RECIPE_MAX_ERRORS && errs.more == 7 &&
              recipe_errors_total(&errs) == 71,
          "cap: count %d more %d", errs.count, errs.more);

    /* 16 stations are fine, 17 are not. */
    snprintf(text, sizeof text, STEP(UP ",\"thickness\":{\"at\":[%s]}"),
             "0.01,0.02,0.03,0.04,0.05,0.06,0.07,0.08,0.09,0.1,0.11,0.12,"
             "0.13,0.14,0.15,0.16");
    recipe_errors_init(&errs);
    CHECK(parse_text(text, "/recipe", &r, &errs) == CF_OK &&
              r.steps[0].surf.n_stations == CF_MAX_STATIONS,
          "16 stations: errors %d", errs.count);
    snprintf(text, sizeof text, STEP(UP ",\"thickness\":{\"at\":[%s]}"),
             "0.01,0.02,0.03,0.04,0.05,0.06,0.07,0.08,0.09,0.1,0.11,0.12,"
             "0.13,0.14,0.15,0.16,0.17");
    recipe_errors_init(&errs);
    CHECK(parse_text(text, "/recipe", &r, &errs) == CF_ELIMIT &&
              errs.count == 1 && errs.n_limit == 1 &&
              has_error(&errs, "/recipe/steps/0/thickness/at", "17 stations"),
          "17 stations: %d errors", errs.count);
    /* 65 valid steps: only the count limit, so CF_ELIMIT (413) */
    snprintf(text, sizeof text, "{\"steps\":[");
    repeat_steps(text, sizeof text, "{" UP "}", RECIPE_MAX_STEPS + 1);
    append(text, sizeof text, "]}");
    recipe_errors_init(&errs);
    CHECK(parse_text(text, "/recipe", &r, &errs) == CF_ELIMIT &&
              errs.count == 1 && r.n_steps == 0,
          "65 valid steps: %d errors", errs.count);
}

static void
test_pointers(void)
{
    static char text[2048];
    static struct recipe r;
    static struct recipe_errors errs;
    char name[400] = "";

    /* Root prefix and NULL prefix. */
    recipe_errors_init(&errs);
    CHECK(parse_text(STEP(UP ",\"tau0\":-1"), "", &r, &errs) == CF_EINVAL &&
              has_error(&errs, "/steps/0/tau0", "greater than 0"),
          "root prefix");
    recipe_errors_init(&errs);
    CHECK(parse_text(STEP(UP ",\"tau0\":-1"), NULL, &r, &errs) == CF_EINVAL &&
              has_error(&errs, "/steps/0/tau0", "greater than 0"),
          "NULL prefix");
    recipe_errors_init(&errs);
    CHECK(parse_text("{}", "", &r, &errs) == CF_EINVAL &&
              has_error(&errs, "", "needs"),
          "root pointer is empty");

    /* A long unknown name of 3-byte characters: the pointer and message
     * are cut at a character boundary. */
    for (int i = 0; i < 100; i++)
        append(name, sizeof name, "\xe2\x82\xac"); /* U+20AC */
    snprintf(text, sizeof text, STEP(UP ",\"%s\":1"), name);
    recipe_errors_init(&errs);
    CHECK(parse_text(text, "/recipe", &r, &errs) == CF_EINVAL &&
              errs.count == 1,
          "long name: %d errors", errs.count);
    const char *p = errs.e[0].pointer, *m = errs.e[0].message;
    size_t plen = strlen(p);
    CHECK(plen < RECIPE_POINTER_SIZE && plen > 60, "pointer length %zu",
          plen);
    CHECK((plen - strlen("/recipe/steps/0/")) % 3 == 0,
          "pointer cut mid-character (%zu bytes)", plen);
    CHECK(strstr(m, "...\" in an \"upper\" step with method \"cfacs\".") !=
              NULL,
          "message '%s'", m);

    /* Errors accumulate across calls; a valid part adds none. */
    recipe_errors_init(&errs);
    recipe_errors_add(&errs, "/airfoil", "The airfoil is %s.", "missing");
    CHECK(parse_text(STEP(UP), "/recipe", &r, &errs) == CF_OK &&
              errs.count == 1 && r.n_steps == 1,
          "accumulate: count %d", errs.count);
    CHECK(parse_text(STEP(LE ",\"beta\":-1"), "/recipe", &r, &errs) ==
                  CF_EINVAL &&
              errs.count == 2 && has_error(&errs, "/airfoil", "missing"),
          "accumulate bad: count %d", errs.count);

    /* NULL json. */
    recipe_errors_init(&errs);
    CHECK(recipe_parse(NULL, "/recipe", &r, &errs) == CF_EINVAL &&
              has_error(&errs, "/recipe", "not nothing"),
          "NULL json");
}

int
main(void)
{
    test_bad_cases();
    test_valid_surface();
    test_valid_le();
    test_valid_baselines();
    test_preset();
    test_targets();
    test_limits();
    test_pointers();
    return check_summary("test_recipe");
}
