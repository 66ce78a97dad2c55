/*
 * test_compare.c - the comparison of methods (api/compare.h,
 * api/compare_request.h) and the baselines through the recipe path.
 *
 * The claims, on the shipped NASA SC(2)-0714 file:
 *   - lower surface, full chord, epsilon 0.01: the smoothing spline's TE
 *     curvature bias is larger than CFACS's (paper Fig. 5);
 *   - upper surface segment 0.04-0.5 (the paper's D2s7 first segment),
 *     epsilon 0.02: CDISC's curvature variation at both segment ends is
 *     larger than CFACS's (paper Fig. 11, "curvature bumps at the end of
 *     the smoothed segments");
 *   - CDISC leaves every point outside its segment bit-identical;
 *   - the smoothing spline meets epsilon with exact endpoints.
 * Also: recipes with each method validate and run, the document's
 * numbers agree with an independent recomputation from its own arrays,
 * and the request decoder reports every field error at its pointer.
 * Run from the repository root. Single-threaded.
 */
#include "api/compare.h"
#include "api/compare_request.h"
#include "api/document.h"
#include "api/run.h"
#include "tests/check.h"

#include <cJSON.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SC20714 "tests/data/airfoils/sc20714.dat"

static struct airfoil_io_data sc;

/* ------------------------------------------------------------- helpers */

static bool
bits_equal(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

static cJSON *
parse_json(const char *text)
{
    cJSON *j = cJSON_ParseWithLengthOpts(text, strlen(text) + 1, NULL, 1);
    CHECK(j != NULL, "test input is not JSON: %s", text);
    return j;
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

static const struct compare_method *
find_method(const struct compare_result *r, enum recipe_method m)
{
    for (int k = 0; k < r->n_methods; k++)
        if (r->m[k].method == m)
            return &r->m[k];
    return NULL;
}

/* Runs spec on sc20714 into r; false (and a failed check) on error. */
static bool
run_sc(const struct compare_spec *spec, struct compare_result *r)
{
    struct cf_error err;
    cf_error_init(&err);
    compare_result_init(r);
    enum cf_status st = compare_run(&sc, true, spec, r, &err);
    CHECK(st == CF_OK, "compare_run: %s", err.msg);
    return st == CF_OK;
}

/* ----------------------------------------------------- the claims */

/* Paper Fig. 5: the smoothing spline flattens the lower-surface TE
 * curvature; CFACS does not. */
static void
test_te_bias(void)
{
    struct compare_spec spec;
    struct compare_result r;
    compare_spec_default(&spec);
    spec.surface = RECIPE_LOWER;
    spec.epsilon = 0.01;
    if (!run_sc(&spec, &r))
        return;
    CHECK(r.n_methods == 3, "methods %d", r.n_methods);
    const struct compare_method *cf = find_method(&r, RECIPE_CFACS);
    const struct compare_method *ss = find_method(&r, RECIPE_SMOOTHING_SPLINE);
    const struct compare_method *cd = find_method(&r, RECIPE_CDISC);
    CHECK(cf && ss && cd, "%s", "every method ran");
    if (!cf || !ss || !cd) {
        compare_result_clear(&r);
        return;
    }
    for (int k = 0; k < 3; k++) {
        const struct cf_step_info *in = &r.m[k].run.step[0];
        CHECK(in->reached, "%s reached", recipe_method_name(r.m[k].method));
    }
    /* the same tolerance: CFACS and the spline exactly, CDISC by its
     * early stop (at or just above epsilon) */
    CHECK_REL(cf->run.step[0].epsilon_achieved, 0.01, 1e-6, "CFACS E");
    CHECK_REL(ss->run.step[0].epsilon_achieved, 0.01, 1e-6, "spline E");
    CHECK(cd->run.step[0].epsilon_achieved >= 0.01 &&
              cd->run.step[0].epsilon_achieved < 0.015,
          "CDISC E %g", cd->run.step[0].epsilon_achieved);
    double b_cf = cf->bias[2].mean_change, b_ss = ss->bias[2].mean_change;
    CHECK(cf->bias[2].points > 10 && cf->bias[2].points == ss->bias[2].points,
          "TE points %d %d", cf->bias[2].points, ss->bias[2].points);
    CHECK(fabs(b_ss) > fabs(b_cf), "TE bias: spline %g, CFACS %g", b_ss,
          b_cf);
    /* and by a wide margin, with the sign of a flattened concave TE */
    CHECK(b_ss > 0.0 && fabs(b_ss) > 10.0 * fabs(b_cf),
          "TE bias spline %g vs CFACS %g", b_ss, b_cf);
    printf("TE bias (lower, epsilon 0.01): cfacs %.4g, smoothing_spline "
           "%.4g, cdisc %.4g\n",
           b_cf, b_ss, cd->bias[2].mean_change);
    /* full chord: no segment end inside the surface */
    CHECK(!cf->blend[0].defined && !cf->blend[1].defined, "%s",
          "no blending on a full-chord step");
    compare_result_clear(&r);
}

/* Paper Fig. 11: CDISC's segment-end bumps. */
static void
test_segment_ends(void)
{
    struct compare_spec spec;
    struct compare_result r;
    compare_spec_default(&spec);
    spec.surface = RECIPE_UPPER;
    spec.epsilon = 0.02;
    spec.x_start = 0.04;
    spec.x_end = 0.5;
    if (!run_sc(&spec, &r))
        return;
    const struct compare_method *cf = find_method(&r, RECIPE_CFACS);
    const struct compare_method *cd = find_method(&r, RECIPE_CDISC);
    if (!cf || !cd) {
        CHECK(0, "%s", "methods missing");
        compare_result_clear(&r);
        return;
    }
    /* R-CMP-007: the junction windows of both segment ends */
    for (int e = 0; e < 2; e++) {
        const struct compare_blend *a = &cf->blend[e], *b = &cd->blend[e];
        CHECK(a->defined && b->defined && a->index == b->index,
              "end %d defined, same index", e);
        CHECK(b->after > a->after, "end %d: CDISC %g, CFACS %g", e, b->after,
              a->after);
        CHECK(bits_equal(a->before, b->before), "end %d: same input", e);
        printf("blending %s (point %d, x = %g): before %.4g, cfacs %.4g, "
               "cdisc %.4g\n",
               e ? "end" : "start", a->index, a->x, a->before, a->after,
               b->after);
    }
    CHECK(cf->blend[0].from == cf->blend[0].index - 1 &&
              cf->blend[0].to == cf->blend[0].index + 2 &&
              cf->blend[1].from == cf->blend[1].index - 2 &&
              cf->blend[1].to == cf->blend[1].index + 1,
          "%s", "blending windows");
    /* CDISC (no stations, so no rescaling) leaves every point outside
     * the segment bit-identical, in both frames */
    const struct run_result *run = &cd->run;
    int n1 = run->step[0].n1, n2 = run->step[0].n2, bad = 0, moved = 0;
    for (int i = 0; i < run->out_upper.n; i++) {
        bool outside = i + 1 <= n1 || i + 1 >= n2;
        bool same = bits_equal(run->out_upper.y[i], run->in_upper.y[i]);
        bad += outside && (!same || run->changed_upper[i]);
        moved += !outside && !same;
    }
    for (int i = 0; i < run->out_lower.n; i++)
        bad += run->changed_lower[i] != 0;
    CHECK(n1 > 1 && n2 < run->out_upper.n, "segment %d..%d", n1, n2);
    CHECK(bad == 0, "%d points outside the CDISC segment changed", bad);
    CHECK(moved > 10, "CDISC moved only %d points", moved);
    compare_result_clear(&r);
}

/* The smoothing spline's epsilon search meets epsilon, endpoints exact,
 * through a recipe; on a segment the rest stays bit-identical too. */
static void
test_spline_recipe(void)
{
    static const char *const texts[] = {
        "{\"steps\":[{\"surface\":\"lower\",\"method\":\"smoothing_spline\","
        "\"epsilon\":0.01}]}",
        "{\"steps\":[{\"surface\":\"upper\",\"method\":\"smoothing_spline\","
        "\"epsilon\":0.0237,\"segment\":[0.2,0.7],"
        "\"thickness\":{\"at\":[0.3]}}]}",
    };
    for (int c = 0; c < 2; c++) {
        static struct recipe rec;
        cJSON *j = parse_json(texts[c]);
        CHECK(recipe_parse(j, "", &rec, NULL) == CF_OK, "recipe %d", c);
        cJSON_Delete(j);
        struct run_result r;
        struct cf_error err;
        run_result_init(&r);
        cf_error_init(&err);
        enum cf_status st = run_recipe(&sc, true, &rec, &r, &err);
        CHECK(st == CF_OK, "run %d: %s", c, err.msg);
        if (st != CF_OK)
            continue;
        const struct cf_step_info *in = &r.step[0];
        double eps = rec.steps[0].spline.epsilon;
        CHECK(in->reached && fabs(in->epsilon_achieved / eps - 1.0) <= 1e-6,
              "case %d: E %.10g for %g", c, in->epsilon_achieved, eps);
        CHECK(r.step_method[0] == RECIPE_SMOOTHING_SPLINE, "method recorded");
        bool up = rec.steps[0].surface == RECIPE_UPPER;
        const struct run_surface *a = up ? &r.in_upper : &r.in_lower;
        const struct run_surface *b = up ? &r.out_upper : &r.out_lower;
        int n = a->n, bad = 0;
        CHECK(bits_equal(a->y[0], b->y[0]) && bits_equal(a->y[n - 1],
                                                         b->y[n - 1]),
              "case %d: endpoints exact", c);
        for (int i = 0; i < n; i++) {
            bool fixed = i + 1 <= in->n1 || i + 1 >= in->n2;
            bad += fixed && !bits_equal(a->y[i], b->y[i]);
        }
        CHECK(bad == 0, "case %d: %d fixed points moved", c, bad);
        if (c == 1) {
            int k = in->station_index[0] - 1;
            CHECK(k > 0 && bits_equal(a->y[k], b->y[k]),
                  "held station point %d", k + 1);
        }
        run_result_clear(&r);
    }
}

/* A recipe with every method (and an LE step) validates, runs and is
 * written with each step's method. */
static void
test_mixed_recipe(void)
{
    static struct recipe rec;
    static struct recipe_errors errs;
    const char *text =
        "{\"steps\":[{\"surface\":\"upper\",\"epsilon\":0.01,"
        "\"segment\":[0.04,0.5]},"
        "{\"surface\":\"upper\",\"method\":\"cdisc\",\"epsilon\":0.005,"
        "\"segment\":[0.3,0.9],\"thickness\":{\"at\":[0.6]},"
        "\"rescale_thickness\":true},"
        "{\"surface\":\"lower\",\"method\":\"smoothing_spline\","
        "\"epsilon\":0.01,\"thickness\":{\"at\":[0.6],\"hold\":false}},"
        "{\"surface\":\"lower\",\"method\":\"cdisc\",\"sweeps\":7,"
        "\"param\":\"t\",\"lambda\":0.8},"
        "{\"surface\":\"le\",\"epsilon\":0.001}]}";
    cJSON *j = parse_json(text);
    recipe_errors_init(&errs);
    enum cf_status st = recipe_parse(j, "/recipe", &rec, &errs);
    cJSON_Delete(j);
    CHECK(st == CF_OK && rec.n_steps == 5, "mixed recipe: %d errors (%s)",
          errs.count, errs.count ? errs.e[0].message : "");
    if (st != CF_OK)
        return;
    struct run_result r;
    struct cf_error err;
    run_result_init(&r);
    cf_error_init(&err);
    st = run_recipe(&sc, true, &rec, &r, &err);
    CHECK(st == CF_OK && r.n_steps == 5, "mixed run: %s", err.msg);
    if (st != CF_OK)
        return;
    CHECK(r.cdisc[3].sweeps == 7 && r.cdisc[1].n_scaled == 1 &&
              r.cdisc[1].sweeps >= 1,
          "cdisc info: %d sweeps, %d scaled", r.cdisc[3].sweeps,
          r.cdisc[1].n_scaled);
    char *doc = NULL;
    size_t len = 0;
    st = document_write(&r, &rec, "mixed", &doc, &len, &err);
    CHECK(st == CF_OK, "document: %s", err.msg);
    cJSON *d = doc ? cJSON_Parse(doc) : NULL;
    const cJSON *steps = cJSON_GetObjectItemCaseSensitive(d, "steps");
    static const char *const want[] = {"cfacs", "cdisc", "smoothing_spline",
                                       "cdisc", "cfacs"};
    static const char *const held[] = {"none", "rescaled", "reported",
                                       "none", "none"};
    for (int k = 0; k < 5; k++) {
        const cJSON *s = cJSON_GetArrayItem(steps, k);
        const cJSON *m = cJSON_GetObjectItemCaseSensitive(s, "method");
        const cJSON *t = cJSON_GetObjectItemCaseSensitive(
            s, "thickness_constraint");
        CHECK(cJSON_IsString(m) && strcmp(m->valuestring, want[k]) == 0,
              "step %d method", k);
        CHECK(cJSON_IsString(t) && strcmp(t->valuestring, held[k]) == 0,
              "step %d thickness_constraint", k);
        CHECK(cJSON_HasObjectItem(s, "cdisc") == (k == 1 || k == 3),
              "step %d cdisc object", k);
    }
    /* the CDISC step without epsilon has no target: null, all sweeps */
    const cJSON *s3 = cJSON_GetArrayItem(steps, 3);
    CHECK(cJSON_IsNull(cJSON_GetObjectItemCaseSensitive(s3, "epsilon_target")),
          "%s", "no target epsilon");
    cJSON_Delete(d);
    free(doc);
    run_result_clear(&r);
}

/* ------------------------------------------------------- the document */

/* Mean of after - before over x in [lo, hi) from the JSON arrays. */
static double
doc_bias(const cJSON *x, const cJSON *before, const cJSON *after, double lo,
         double hi, int *count)
{
    double sum = 0.0;
    int n = 0, size = cJSON_GetArraySize(x);
    for (int i = 1; i < size; i++) {
        const cJSON *xi = cJSON_GetArrayItem(x, i);
        const cJSON *b = cJSON_GetArrayItem(before, i);
        const cJSON *a = cJSON_GetArrayItem(after, i);
        if (!cJSON_IsNumber(b) || !cJSON_IsNumber(a) ||
            !(xi->valuedouble >= lo && xi->valuedouble < hi))
            continue;
        sum += a->valuedouble - b->valuedouble;
        n++;
    }
    *count = n;
    return n ? sum / n : NAN;
}

/* The document's measures agree with a recomputation from its arrays. */
static void
test_document(void)
{
    struct compare_spec spec;
    struct compare_result r;
    compare_spec_default(&spec);
    spec.surface = RECIPE_UPPER;
    spec.epsilon = 0.015;
    spec.x_start = 0.1;
    spec.x_end = 0.85;
    spec.n_stations = 1;
    spec.stations[0] = 0.6;
    spec.n_methods = 2;
    spec.methods[0] = RECIPE_CDISC;
    spec.methods[1] = RECIPE_CFACS;
    if (!run_sc(&spec, &r))
        return;
    char *text = NULL;
    size_t len = 0;
    struct cf_error err;
    cf_error_init(&err);
    CHECK(compare_document_write(&r, "SC(2)-0714", &text, &len, &err) ==
              CF_OK && text && len == strlen(text),
          "document: %s", err.msg);
    cJSON *d = text ? cJSON_Parse(text) : NULL;
    CHECK(d != NULL, "%s", "document is JSON");
    const cJSON *af = cJSON_GetObjectItemCaseSensitive(d, "airfoil");
    const cJSON *x = cJSON_GetObjectItemCaseSensitive(af, "x");
    const cJSON *kb = cJSON_GetObjectItemCaseSensitive(af, "curvature");
    const cJSON *ms = cJSON_GetObjectItemCaseSensitive(d, "methods");
    const cJSON *cv = cJSON_GetObjectItemCaseSensitive(d, "curvature");
    CHECK(cJSON_IsString(cv) && strcmp(cv->valuestring, "analytic") == 0,
          "%s", "curvature kind named");
    CHECK(cJSON_GetArraySize(ms) == 2, "%s", "two methods");
    static const double lo[3] = {0.0, COMPARE_LE_END, COMPARE_TE_START};
    static const double hi[3] = {COMPARE_LE_END, COMPARE_TE_START, 2.0};
    for (int k = 0; k < cJSON_GetArraySize(ms); k++) {
        const cJSON *m = cJSON_GetArrayItem(ms, k);
        const cJSON *name = cJSON_GetObjectItemCaseSensitive(m, "method");
        CHECK(cJSON_IsString(name) &&
                  strcmp(name->valuestring, k ? "cfacs" : "cdisc") == 0,
              "method %d in request order", k);
        const cJSON *ka = cJSON_GetObjectItemCaseSensitive(m, "curvature");
        const cJSON *bias = cJSON_GetObjectItemCaseSensitive(m,
                                                             "curvature_bias");
        for (int g = 0; g < 3; g++) {
            int cnt = 0;
            double want = doc_bias(x, kb, ka, lo[g], hi[g], &cnt);
            const cJSON *e = cJSON_GetArrayItem(bias, g);
            const cJSON *mc = cJSON_GetObjectItemCaseSensitive(e,
                                                               "mean_change");
            const cJSON *pts = cJSON_GetObjectItemCaseSensitive(e, "points");
            CHECK(cJSON_IsNumber(pts) && pts->valueint == cnt,
                  "method %d region %d points", k, g);
            CHECK(cJSON_IsNumber(mc) &&
                      fabs(mc->valuedouble - want) <=
                          1e-12 * (1.0 + fabs(want)),
                  "method %d region %d bias %g vs %g", k, g,
                  mc ? mc->valuedouble : NAN, want);
        }
        const cJSON *bl = cJSON_GetObjectItemCaseSensitive(m, "blending");
        for (int e = 0; e < cJSON_GetArraySize(bl); e++) {
            const cJSON *b = cJSON_GetArrayItem(bl, e);
            int from = cJSON_GetObjectItemCaseSensitive(b, "from")->valueint;
            int to = cJSON_GetObjectItemCaseSensitive(b, "to")->valueint;
            double tv = 0.0;
            for (int i = from; i < to; i++)
                tv += fabs(cJSON_GetArrayItem(ka, i)->valuedouble -
                           cJSON_GetArrayItem(ka, i - 1)->valuedouble);
            double got =
                cJSON_GetObjectItemCaseSensitive(b, "after")->valuedouble;
            CHECK(fabs(got - tv) <= 1e-12 * (1.0 + tv),
                  "method %d end %d: blending %g vs %g", k, e, got, tv);
        }
        CHECK(cJSON_GetArraySize(bl) == 2, "method %d: both ends", k);
        const cJSON *th = cJSON_GetObjectItemCaseSensitive(m, "thickness");
        CHECK(cJSON_GetArraySize(th) == 1, "method %d: one station", k);
    }
    /* R-RECIPE-003: with a station, CDISC is the constrained CDISC:
     * rescaled, and the station's point gets its thickness back */
    const struct compare_method *cd = find_method(&r, RECIPE_CDISC);
    CHECK(cd && cd->step.cdisc.rescale_thickness &&
              cd->run.cdisc[0].n_scaled == 1,
          "%s", "CDISC rescaled at the station");
    if (cd)
        CHECK_ABS(cd->run.step[0].thickness_after[0],
                  cd->run.step[0].thickness_before[0], 1e-4,
                  "CDISC thickness at 0.6");
    cJSON_Delete(d);
    free(text);
    compare_result_clear(&r);
}

/* compare_run refuses a bad spec and names the method a geometry fails. */
static void
test_run_errors(void)
{
    struct compare_spec spec;
    struct compare_result r;
    struct cf_error err;
    compare_spec_default(&spec);
    spec.epsilon = 0.01;
    spec.surface = RECIPE_LE;
    cf_error_init(&err);
    CHECK(compare_run(&sc, true, &spec, &r, &err) == CF_EINVAL && !r.m,
          "%s", "LE refused");
    compare_spec_default(&spec);
    spec.epsilon = 0.01;
    spec.methods[1] = RECIPE_CFACS;
    CHECK(compare_run(&sc, true, &spec, &r, &err) == CF_EINVAL &&
              strstr(err.msg, "twice"),
          "duplicate method: %s", err.msg);
    spec.n_methods = 0;
    CHECK(compare_run(&sc, true, &spec, &r, &err) == CF_EINVAL, "%s",
          "no method");
    /* without normalization the file's surfaces are not at (0, 0) */
    compare_spec_default(&spec);
    spec.epsilon = 0.01;
    spec.methods[0] = RECIPE_SMOOTHING_SPLINE;
    spec.n_methods = 1;
    struct airfoil_io_data moved = sc;
    double *y = malloc(sizeof(double) * moved.upper.n);
    if (!y)
        return;
    memcpy(y, sc.upper.y, sizeof(double) * moved.upper.n);
    y[0] += 0.01;
    moved.upper.y = y;
    cf_error_init(&err);
    CHECK(compare_run(&moved, false, &spec, &r, &err) == CF_EINVAL &&
              strncmp(err.msg, "smoothing_spline: ", 18) == 0 && !r.m &&
              r.n_methods == 0,
          "geometry error names the method: %s", err.msg);
    free(y);
    compare_result_clear(&r);
    compare_result_clear(NULL);
}

/* ------------------------------------------------------- the request */

static void
test_request_valid(void)
{
    static struct compare_request req;
    static struct recipe_errors errs;
    const char *text =
        "{\"methods\":[\"cdisc\",\"smoothing_spline\"],"
        "\"step\":{\"surface\":\"lower\",\"epsilon\":0.0125,"
        "\"segment\":[0.125,0.875],\"thickness\":{\"at\":[0.15,0.6],"
        "\"max\":true},\"knot_reduction\":37,"
        "\"cdisc\":{\"lambda\":0.625,\"sweeps\":2385,\"param\":\"t\"}},"
        "\"airfoil\":{\"upper\":[[0,0],[0.1,0.05],[0.4,0.06],[0.7,0.04],"
        "[1,0]],\"lower\":[[0,0],[0.1,-0.04],[0.4,-0.05],[0.7,-0.03],"
        "[1,0]]}}";
    cJSON *j = parse_json(text);
    recipe_errors_init(&errs);
    enum cf_status st = compare_request_parse(j, false, &req, &errs);
    CHECK(st == CF_OK && errs.count == 0, "valid request: %d errors (%s)",
          errs.count, errs.count ? errs.e[0].message : "");
    const struct compare_spec *s = &req.spec;
    CHECK(req.has_airfoil && req.airfoil.data.upper.n == 5, "%s",
          "airfoil read");
    CHECK(s->surface == RECIPE_LOWER && s->epsilon == 0.0125 &&
              s->x_start == 0.125 && s->x_end == 0.875,
          "%s", "surface, epsilon, segment");
    CHECK(s->n_stations == 2 && s->stations[1] == 0.6 && s->thickness_max,
          "%s", "stations");
    CHECK(s->knot_reduction == CF_KNOTS_FIXED && s->n0 == 37, "%s",
          "knot reduction");
    CHECK(s->lambda == 0.625 && s->sweeps == 2385 &&
              s->param == CF_CDISC_PARAM_T,
          "%s", "cdisc parameters");
    CHECK(s->n_methods == 2 && s->methods[0] == RECIPE_CDISC &&
              s->methods[1] == RECIPE_SMOOTHING_SPLINE,
          "%s", "methods in order");
    compare_request_clear(&req);
    cJSON_Delete(j);

    /* defaults; the airfoil given elsewhere; NULL error list */
    j = parse_json("{\"step\":{\"surface\":\"upper\",\"epsilon\":0.01}}");
    st = compare_request_parse(j, true, &req, NULL);
    s = &req.spec;
    CHECK(st == CF_OK && !req.has_airfoil && s->n_methods == 3 &&
              s->methods[0] == RECIPE_CFACS && s->methods[2] == RECIPE_CDISC &&
              s->x_start == 0.0 && s->x_end == 1.0 && s->n_stations == 0 &&
              s->knot_reduction == CF_KNOTS_AUTO && s->lambda == 0.5 &&
              s->sweeps == COMPARE_CDISC_SWEEPS,
          "defaults: status %d", st);
    compare_request_clear(&req);
    st = compare_request_parse(j, false, &req, NULL);
    CHECK(st == CF_EINVAL, "%s", "airfoil required (NULL errs still fails)");
    cJSON_Delete(j);
    compare_request_clear(NULL);
    compare_request_init(NULL);
}

/* One bad body and the errors it must give (all of them, any order). */
struct bad_body {
    const char *json;
    bool elsewhere;       /* airfoil_elsewhere */
    int n;                /* errors expected */
    const char *e[4][2];  /* pointer, message substring */
};

#define AF "\"airfoil\":{\"coordinates\":[[1,0],[0.5,0.05],[0.2,0.04]," \
           "[0.05,0.02],[0,0],[0.05,-0.02],[0.2,-0.03],[0.5,-0.03],[1,0]]}"
#define OK_STEP "\"step\":{\"surface\":\"upper\",\"epsilon\":0.01}"

static const struct bad_body bad_bodies[] = {
    {"[]", false, 1, {{"", "must be a JSON object"}}},
    {"{" OK_STEP "}", false, 1, {{"/airfoil", "\"airfoil\" is required"}}},
    {"{" AF "," OK_STEP "}", true, 1, {{"/airfoil", "given elsewhere"}}},
    {"{" AF "}", false, 1, {{"/step", "\"step\" is required"}}},
    {"{" AF ",\"step\":3}", false, 1, {{"/step", "must be an object"}}},
    {"{" AF "," OK_STEP ",\"recipe\":{}}", false, 1,
     {{"/recipe", "Unknown field \"recipe\" in a comparison request"}}},
    {"{" AF ",\"step\":{}}", false, 2,
     {{"/step/surface", "is required"}, {"/step/epsilon", "is required"}}},
    {"{" AF ",\"step\":{\"surface\":\"le\",\"epsilon\":0,"
     "\"method\":\"cdisc\"}}",
     false, 3,
     {{"/step/surface", "\"upper\" or \"lower\""},
      {"/step/epsilon", "greater than 0"},
      {"/step/method", "Unknown field \"method\" in a comparison step"}}},
    {"{" AF ",\"step\":{\"surface\":\"upper\",\"epsilon\":0.01,"
     "\"segment\":[0.5,0.2],\"thickness\":{},\"knot_reduction\":0}}",
     false, 3,
     {{"/step/segment", "less than its end"},
      {"/step/thickness", "holds no station"},
      {"/step/knot_reduction", "integer n0 from 1"}}},
    {"{" AF ",\"step\":{\"surface\":\"upper\",\"epsilon\":0.01,"
     "\"thickness\":{\"at\":[0.3,1],\"mode\":\"exact\"}}}",
     false, 2,
     {{"/step/thickness/at/1", "strictly between 0 and 1"},
      {"/step/thickness/mode", "Unknown field \"mode\""}}},
    {"{" AF ",\"step\":{\"surface\":\"upper\",\"epsilon\":0.01,"
     "\"cdisc\":{\"lambda\":0,\"sweeps\":0.5,\"param\":\"s\",\"x\":1}}}",
     false, 4,
     {{"/step/cdisc/lambda", "greater than 0 and at most 1"},
      {"/step/cdisc/sweeps", "integer from 1"},
      {"/step/cdisc/param", "\"x\" or \"t\""},
      {"/step/cdisc/x", "Unknown field"}}},
    {"{" AF ",\"step\":{\"surface\":\"upper\",\"epsilon\":0.01,"
     "\"cdisc\":[]}}",
     false, 1, {{"/step/cdisc", "must be an object"}}},
    {"{" AF "," OK_STEP ",\"methods\":[]}", false, 1,
     {{"/methods", "non-empty array"}}},
    {"{" AF "," OK_STEP ",\"methods\":\"cfacs\"}", false, 1,
     {{"/methods", "not a string"}}},
    {"{" AF "," OK_STEP ",\"methods\":[\"cdisc\",\"spline\",\"cdisc\",1]}",
     false, 3,
     {{"/methods/1", "not \"spline\""},
      {"/methods/2", "listed more than once"},
      {"/methods/3", "not a number"}}},
    {"{\"airfoil\":{\"upper\":[]}," OK_STEP ",\"step\":{}}", false, 2,
     {{"/airfoil/upper", ""}, {"/step", "appears more than once"}}},
};

static void
test_request_bad(void)
{
    static struct compare_request req;
    static struct recipe_errors errs;
    int n = (int)(sizeof bad_bodies / sizeof bad_bodies[0]);
    for (int c = 0; c < n; c++) {
        const struct bad_body *b = &bad_bodies[c];
        cJSON *j = parse_json(b->json);
        recipe_errors_init(&errs);
        enum cf_status st = compare_request_parse(j, b->elsewhere, &req,
                                                  &errs);
        cJSON_Delete(j);
        CHECK(st == CF_EINVAL, "case %d: status %d", c, st);
        CHECK(!req.has_airfoil && req.airfoil.data.upper.n == 0,
              "case %d: out cleared", c);
        bool ok = b->n <= 0 || errs.count >= b->n;
        for (int k = 0; k < b->n; k++)
            ok &= has_error(&errs, b->e[k][0], b->e[k][1]);
        if (b->json[0] != '[' && strstr(b->json, "\"upper\":[]") == NULL)
            ok &= errs.count == b->n;
        CHECK(ok, "case %d: %d errors for %s", c, errs.count, b->json);
        if (!ok)
            for (int i = 0; i < errs.count; i++)
                fprintf(stderr, "  got [%s] %s\n", errs.e[i].pointer,
                        errs.e[i].message);
        for (int i = 0; i < errs.count; i++) {
            size_t len = strlen(errs.e[i].message);
            CHECK(len > 0 && errs.e[i].message[len - 1] == '.',
                  "case %d: not a sentence: %s", c, errs.e[i].message);
        }
        compare_request_clear(&req);
    }
}

int
main(void)
{
    struct cf_error err;
    cf_error_init(&err);
    airfoil_io_init(&sc);
    if (airfoil_io_load(SC20714, AIRFOIL_IO_AUTO, &sc, &err) != CF_OK) {
        CHECK(0, "%s: %s (run from the repository root)", SC20714, err.msg);
        return check_summary("test_compare");
    }
    test_te_bias();
    test_segment_ends();
    test_spline_recipe();
    test_mixed_recipe();
    test_document();
    test_run_errors();
    test_request_valid();
    test_request_bad();
    airfoil_io_clear(&sc);
    return check_summary("test_compare");
}
