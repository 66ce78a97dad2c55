/*
 * test_problem.c - tests for problem documents and the error table
 * (api/problem.h).
 *
 * Every kind is written and parsed back with cJSON; its members must
 * match the table of docs/http-api.md (typed out again here, so a change
 * of either shows). Every cf_status maps to a sensible kind; real parse
 * and run failures map as the contract says; field errors, the 64-error
 * cap, ill-formed UTF-8 and over-long text give valid documents.
 * Single-threaded.
 */
#include "api/airfoil_json.h"
#include "api/problem.h"
#include "api/run.h"
#include "tests/check.h"

#include <cJSON.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

/* The table of docs/http-api.md, in its order. */
static const struct {
    enum problem_kind kind; /* the enum value */
    const char *slug;       /* type after urn:cfacs:problem: */
    int status;             /* HTTP status */
} expected[] = {
    {PROBLEM_INVALID_JSON, "invalid-json", 400},
    {PROBLEM_TOO_DEEP, "too-deep", 400},
    {PROBLEM_INVALID_PARAMETER, "invalid-parameter", 400},
    {PROBLEM_NOT_FOUND, "not-found", 404},
    {PROBLEM_METHOD_NOT_ALLOWED, "method-not-allowed", 405},
    {PROBLEM_NOT_ACCEPTABLE, "not-acceptable", 406},
    {PROBLEM_CONFLICT, "conflict", 409},
    {PROBLEM_BODY_TOO_LARGE, "body-too-large", 413},
    {PROBLEM_LIMIT_EXCEEDED, "limit-exceeded", 413},
    {PROBLEM_UNSUPPORTED_MEDIA_TYPE, "unsupported-media-type", 415},
    {PROBLEM_INVALID_FIELD, "invalid-field", 422},
    {PROBLEM_UNUSABLE_GEOMETRY, "unusable-geometry", 422},
    {PROBLEM_NUMERICAL_FAILURE, "numerical-failure", 422},
    {PROBLEM_IDEMPOTENCY_KEY_REUSE, "idempotency-key-reuse", 422},
    {PROBLEM_INTERNAL, "internal", 500},
    {PROBLEM_OVERLOADED, "overloaded", 503},
    {PROBLEM_DEADLINE_EXCEEDED, "deadline-exceeded", 503},
    {PROBLEM_OUT_OF_MEMORY, "out-of-memory", 503},
    {PROBLEM_UNAVAILABLE, "unavailable", 503},
    {PROBLEM_UNAUTHORIZED, "unauthorized", 401},
    {PROBLEM_FORBIDDEN, "forbidden", 403},
    {PROBLEM_MISDIRECTED, "misdirected-request", 421},
    {PROBLEM_BAD_REQUEST, "bad-request", 400},
    {PROBLEM_NOT_IMPLEMENTED, "not-implemented", 501},
};
#define N_EXPECTED ((int)(sizeof expected / sizeof expected[0]))

/* Whether s[0..n) is well-formed UTF-8 (written independently of the
 * library's writer: decode each sequence and check its range). */
static bool
valid_utf8(const char *str, size_t n)
{
    const unsigned char *s = (const unsigned char *)str;
    size_t i = 0;
    while (i < n) {
        unsigned long cp;
        int extra;
        if (s[i] < 0x80) {
            i++;
            continue;
        } else if ((s[i] & 0xE0) == 0xC0) {
            cp = s[i] & 0x1F;
            extra = 1;
        } else if ((s[i] & 0xF0) == 0xE0) {
            cp = s[i] & 0x0F;
            extra = 2;
        } else if ((s[i] & 0xF8) == 0xF0) {
            cp = s[i] & 0x07;
            extra = 3;
        } else {
            return false;
        }
        if (i + (size_t)extra >= n)
            return false;
        for (int k = 1; k <= extra; k++) {
            if ((s[i + k] & 0xC0) != 0x80)
                return false;
            cp = (cp << 6) | (s[i + k] & 0x3F);
        }
        static const unsigned long min[4] = {0, 0x80, 0x800, 0x10000};
        if (cp < min[extra] || cp > 0x10FFFF ||
            (cp >= 0xD800 && cp <= 0xDFFF))
            return false;
        i += (size_t)extra + 1;
    }
    return true;
}

/* Writes a problem and parses it back (NULL on any failure). */
static cJSON *
write_parse(enum problem_kind kind, const char *detail, const char *instance,
            const char *rid, const struct recipe_errors *errs)
{
    char *text = NULL;
    size_t len = 0;
    struct cf_error err;
    cf_error_init(&err);
    enum cf_status st =
        problem_write(kind, detail, instance, rid, errs, &text, &len, &err);
    CHECK(st == CF_OK, "problem_write(%d): %s", (int)kind, err.msg);
    if (st != CF_OK)
        return NULL;
    CHECK(len == strlen(text), "length %zu vs strlen %zu", len, strlen(text));
    CHECK(valid_utf8(text, len), "kind %d: output is not valid UTF-8",
          (int)kind);
    cJSON *doc = cJSON_ParseWithLengthOpts(text, len, NULL, 0);
    CHECK(doc != NULL, "kind %d: output is not JSON: %s", (int)kind, text);
    free(text);
    return doc;
}

static const char *
str_member(const cJSON *doc, const char *key)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(doc, key);
    return cJSON_IsString(v) ? v->valuestring : NULL;
}

static void
test_table(void)
{
    CHECK(N_EXPECTED == PROBLEM_KIND_COUNT, "table has %d rows, enum %d",
          N_EXPECTED, (int)PROBLEM_KIND_COUNT);
    for (int i = 0; i < N_EXPECTED; i++) {
        enum problem_kind k = expected[i].kind;
        char uri[80];
        snprintf(uri, sizeof uri, "urn:cfacs:problem:%s", expected[i].slug);
        CHECK((int)k == i, "%s: enum value %d, row %d", expected[i].slug,
              (int)k, i);
        CHECK(problem_status(k) == expected[i].status, "%s: status %d",
              expected[i].slug, problem_status(k));
        CHECK(strcmp(problem_type_uri(k), uri) == 0, "%s: uri %s",
              expected[i].slug, problem_type_uri(k));
        CHECK(strcmp(problem_slug(k), expected[i].slug) == 0, "slug %s",
              problem_slug(k));
        CHECK(problem_title(k)[0] != '\0', "%s: empty title",
              expected[i].slug);
        for (int j = 0; j < i; j++)
            CHECK(strcmp(problem_title(k), problem_title(expected[j].kind)),
                  "%s and %s share a title", expected[i].slug,
                  expected[j].slug);

        cJSON *doc = write_parse(k, "Something specific.", "/v1/smooth",
                                 "req-42.a_b", NULL);
        if (!doc)
            continue;
        const cJSON *st = cJSON_GetObjectItemCaseSensitive(doc, "status");
        CHECK(cJSON_IsNumber(st) && st->valuedouble == expected[i].status,
              "%s: status member", expected[i].slug);
        const char *t = str_member(doc, "type");
        CHECK(t && strcmp(t, uri) == 0, "%s: type %s", expected[i].slug,
              t ? t : "(none)");
        t = str_member(doc, "title");
        CHECK(t && strcmp(t, problem_title(k)) == 0, "%s: title",
              expected[i].slug);
        t = str_member(doc, "detail");
        CHECK(t && strcmp(t, "Something specific.") == 0, "detail");
        t = str_member(doc, "instance");
        CHECK(t && strcmp(t, "/v1/smooth") == 0, "instance");
        t = str_member(doc, "request_id");
        CHECK(t && strcmp(t, "req-42.a_b") == 0, "request_id");
        CHECK(!cJSON_HasObjectItem(doc, "errors") &&
                  !cJSON_HasObjectItem(doc, "errors_more"),
              "%s: errors without a list", expected[i].slug);
        CHECK(cJSON_GetArraySize(doc) == 6, "%s: %d members",
              expected[i].slug, cJSON_GetArraySize(doc));
        cJSON_Delete(doc);
    }
    /* R-HTTP-006: out of range: treated as internal (500) */
    CHECK(problem_status((enum problem_kind)PROBLEM_KIND_COUNT) == 500,
          "count -> 500");
    CHECK(problem_status((enum problem_kind)-3) == 500, "-3 -> 500");
    CHECK(strcmp(problem_type_uri((enum problem_kind)99),
                 "urn:cfacs:problem:internal") == 0, "99 -> internal uri");
}

static void
test_optional_members(void)
{
    cJSON *doc = write_parse(PROBLEM_NOT_FOUND, NULL, NULL, NULL, NULL);
    if (doc) {
        CHECK(cJSON_GetArraySize(doc) == 3, "only type, title, status: %d",
              cJSON_GetArraySize(doc));
        CHECK(!cJSON_HasObjectItem(doc, "detail") &&
                  !cJSON_HasObjectItem(doc, "instance") &&
                  !cJSON_HasObjectItem(doc, "request_id"),
              "NULL members left out");
        cJSON_Delete(doc);
    }
    doc = write_parse(PROBLEM_CONFLICT, "", NULL, "abc", NULL);
    if (doc) {
        const char *d = str_member(doc, "detail");
        CHECK(d && d[0] == '\0', "empty detail kept");
        CHECK(!cJSON_HasObjectItem(doc, "instance"), "no instance");
        cJSON_Delete(doc);
    }
    size_t len = 7;
    CHECK(problem_write(PROBLEM_INTERNAL, NULL, NULL, NULL, NULL, NULL, &len,
                        NULL) == CF_EINVAL && len == 0, "out NULL");
}

static void
test_field_errors(void)
{
    struct recipe_errors errs;
    recipe_errors_init(&errs);
    cJSON *doc = write_parse(PROBLEM_INVALID_FIELD, "0 fields are invalid.",
                             NULL, NULL, &errs);
    if (doc) {
        const cJSON *e = cJSON_GetObjectItemCaseSensitive(doc, "errors");
        CHECK(cJSON_IsArray(e) && cJSON_GetArraySize(e) == 0,
              "empty list present");
        const cJSON *m = cJSON_GetObjectItemCaseSensitive(doc, "errors_more");
        CHECK(cJSON_IsNumber(m) && m->valuedouble == 0, "errors_more 0");
        cJSON_Delete(doc);
    }

    /* A real recipe with two bad fields, read by recipe_parse. */
    const char *bad = "{\"steps\":[{\"surface\":\"upper\",\"epsilon\":-2.5,"
                      "\"a/b\":1}]}";
    cJSON *r = cJSON_Parse(bad);
    struct recipe rec;
    CHECK(recipe_parse(r, "/recipe", &rec, &errs) == CF_EINVAL, "bad recipe");
    cJSON_Delete(r);
    CHECK(errs.count == 2, "two errors: %d", errs.count);
    char detail[64];
    problem_detail_for_errors(&errs, detail, sizeof detail);
    CHECK(strcmp(detail, "2 fields are invalid.") == 0, "detail %s", detail);
    doc = write_parse(PROBLEM_INVALID_FIELD, detail, "/v1/smooth", "x1",
                      &errs);
    if (doc) {
        const cJSON *e = cJSON_GetObjectItemCaseSensitive(doc, "errors");
        CHECK(cJSON_GetArraySize(e) == 2, "two entries");
        for (int i = 0; i < 2 && i < cJSON_GetArraySize(e); i++) {
            const cJSON *it = cJSON_GetArrayItem(e, i);
            const char *p = str_member(it, "pointer");
            const char *msg = str_member(it, "message");
            CHECK(p && strcmp(p, errs.e[i].pointer) == 0, "pointer %d", i);
            CHECK(msg && strcmp(msg, errs.e[i].message) == 0, "message %d",
                  i);
            CHECK(cJSON_GetArraySize(it) == 2, "entry has 2 members");
        }
        const char *p1 = str_member(cJSON_GetArrayItem(e, 1), "pointer");
        CHECK(p1 && strcmp(p1, "/recipe/steps/0/a~1b") == 0, "escaped: %s",
              p1 ? p1 : "(none)");
        CHECK(cJSON_GetArraySize(doc) == 8, "8 members");
        cJSON_Delete(doc);
    }

    /* More errors than kept: 64 listed, the rest counted. */
    recipe_errors_init(&errs);
    for (int i = 0; i < 70; i++)
        recipe_errors_add(&errs, "/airfoil/coordinates/3", "error %d", i);
    problem_detail_for_errors(&errs, detail, sizeof detail);
    CHECK(strcmp(detail, "70 fields are invalid.") == 0, "detail %s", detail);
    doc = write_parse(PROBLEM_INVALID_FIELD, detail, NULL, NULL, &errs);
    if (doc) {
        const cJSON *e = cJSON_GetObjectItemCaseSensitive(doc, "errors");
        CHECK(cJSON_GetArraySize(e) == RECIPE_MAX_ERRORS, "64 listed: %d",
              cJSON_GetArraySize(e));
        const cJSON *m = cJSON_GetObjectItemCaseSensitive(doc, "errors_more");
        CHECK(cJSON_IsNumber(m) && m->valuedouble == 6, "6 more");
        cJSON_Delete(doc);
    }
    recipe_errors_init(&errs);
    recipe_errors_add(&errs, "", "one");
    problem_detail_for_errors(&errs, detail, sizeof detail);
    CHECK(strcmp(detail, "1 field is invalid.") == 0, "singular: %s", detail);
}

static void
test_text_safety(void)
{
    /* ill-formed UTF-8, controls, quotes, a lone surrogate encoding */
    const char *nasty = "bad \xff\xfe byte, cut \xc3, \"quoted\"\n\t\x01 "
                        "\xed\xa0\x80 end \xe2\x82\xac";
    cJSON *doc = write_parse(PROBLEM_INTERNAL, nasty, "/v1/jobs/\xc0\xaf",
                             "id\x7f", NULL);
    if (doc) {
        const char *d = str_member(doc, "detail");
        CHECK(d && strstr(d, "\"quoted\"\n\t\x01 ") != NULL,
              "escaped controls and quotes read back");
        CHECK(d && strstr(d, "\xef\xbf\xbd") != NULL, "U+FFFD for bad bytes");
        CHECK(d && strstr(d, "end \xe2\x82\xac") != NULL, "euro sign kept");
        CHECK(d && valid_utf8(d, strlen(d)), "detail valid UTF-8");
        cJSON_Delete(doc);
    }

    /* A detail of 10000 bytes of a 2-byte character is cut at a
     * character boundary, within the bound. */
    size_t n = 10000;
    char *big = malloc(n + 2);
    CHECK(big != NULL, "malloc");
    if (!big)
        return;
    big[0] = 'x'; /* shift: the cut point falls inside a character */
    for (size_t i = 1; i + 1 < n; i += 2) {
        big[i] = (char)0xC3;
        big[i + 1] = (char)0xA9; /* e acute */
    }
    big[n - 1] = '\0';
    doc = write_parse(PROBLEM_INTERNAL, big, NULL, NULL, NULL);
    if (doc) {
        const char *d = str_member(doc, "detail");
        size_t dl = d ? strlen(d) : 0;
        CHECK(d && dl <= PROBLEM_TEXT_MAX && dl > PROBLEM_TEXT_MAX - 4,
              "cut to %zu bytes", dl);
        CHECK(d && valid_utf8(d, dl) && !strstr(d, "\xef\xbf\xbd"),
              "cut at a boundary (no replacement character)");
        cJSON_Delete(doc);
    }
    free(big);
}

static void
test_status_maps(void)
{
    for (int c = 0; c <= CF_STATUS_COUNT + 1; c++) {
        enum problem_kind kp = problem_kind_for_parse((enum cf_status)c);
        enum problem_kind kr = problem_kind_for_run((enum cf_status)c);
        int sp = problem_status(kp), sr = problem_status(kr);
        CHECK((int)kp >= 0 && kp < PROBLEM_KIND_COUNT, "parse %d in range",
              c);
        CHECK((int)kr >= 0 && kr < PROBLEM_KIND_COUNT, "run %d in range", c);
        /* a request error is the client's (4xx) or ours (500/503) */
        CHECK(sp == 400 || sp == 413 || sp == 422 || sp == 500 || sp == 503,
              "parse %s -> %d", cf_status_str(c), sp);
        CHECK(sr == 413 || sr == 422 || sr == 500 || sr == 503,
              "run %s -> %d", cf_status_str(c), sr);
    }
    CHECK(problem_kind_for_parse(CF_EPARSE) == PROBLEM_INVALID_JSON, "EPARSE");
    CHECK(problem_kind_for_parse(CF_ELIMIT) == PROBLEM_LIMIT_EXCEEDED,
          "ELIMIT");
    CHECK(problem_kind_for_parse(CF_EINVAL) == PROBLEM_INVALID_FIELD,
          "EINVAL");
    CHECK(problem_kind_for_parse(CF_ENOMEM) == PROBLEM_OUT_OF_MEMORY,
          "ENOMEM");
    CHECK(problem_kind_for_parse(CF_EIO) == PROBLEM_INTERNAL, "EIO");
    CHECK(problem_kind_for_parse(CF_EINTERNAL) == PROBLEM_INTERNAL, "EINT");
    CHECK(problem_kind_for_parse(CF_OK) == PROBLEM_INTERNAL, "OK");
    CHECK(problem_kind_for_run(CF_EINVAL) == PROBLEM_UNUSABLE_GEOMETRY,
          "run EINVAL");
    CHECK(problem_kind_for_run(CF_ENUMERIC) == PROBLEM_NUMERICAL_FAILURE,
          "run ENUMERIC");
    CHECK(problem_kind_for_run(CF_EMAXITER) == PROBLEM_NUMERICAL_FAILURE,
          "run EMAXITER");
    CHECK(problem_kind_for_run(CF_ELIMIT) == PROBLEM_LIMIT_EXCEEDED,
          "run ELIMIT");
    CHECK(problem_kind_for_run(CF_ENOMEM) == PROBLEM_OUT_OF_MEMORY,
          "run ENOMEM");
    CHECK(problem_kind_for_run(CF_EPARSE) == PROBLEM_INTERNAL, "run EPARSE");
    CHECK(problem_kind_for_run(CF_EINTERNAL) == PROBLEM_INTERNAL, "run EINT");
}

/* Real failures map as the contract says: a truncated body, a body
 * nested too deep (limit), and a geometry run_recipe cannot use. */
static void
test_real_failures(void)
{
    cJSON *doc = NULL;
    struct cf_error err;
    const char *body = "{\"airfoil\": {\"coordinates\": [[1, 0], [0.5";
    cf_error_init(&err);
    enum cf_status st = airfoil_json_doc_parse(body, strlen(body), &doc,
                                               &err);
    CHECK(st == CF_EPARSE && !doc, "truncated body: %s", err.msg);
    CHECK(problem_status(problem_kind_for_parse(st)) == 400, "-> 400");

    char deep[80];
    memset(deep, '[', 40);
    memset(deep + 40, ']', 39);
    deep[79] = '\0';
    st = airfoil_json_doc_parse(deep, 79, &doc, &err);
    CHECK(st == CF_ELIMIT, "deep body: %s", err.msg);

    struct airfoil_io_data af;
    airfoil_io_init(&af);
    st = airfoil_io_load("tests/data/airfoils/sc20714.dat", AIRFOIL_IO_AUTO,
                         &af, &err);
    CHECK(st == CF_OK, "load: %s", err.msg);
    if (st != CF_OK)
        return;
    /* swap two upper x values: x is no longer increasing */
    double tmp = af.upper.x[40];
    af.upper.x[40] = af.upper.x[41];
    af.upper.x[41] = tmp;
    struct recipe rec;
    CHECK(recipe_preset("cleanup", &rec, &err) == CF_OK, "preset");
    struct run_result r;
    run_result_init(&r);
    cf_error_init(&err);
    st = run_recipe(&af, true, &rec, &r, &err);
    CHECK(st == CF_EINVAL, "run on non-increasing x: %s (%s)",
          cf_status_str(st), err.msg);
    enum problem_kind k = problem_kind_for_run(st);
    CHECK(k == PROBLEM_UNUSABLE_GEOMETRY && problem_status(k) == 422,
          "-> unusable-geometry 422");
    doc = write_parse(k, err.msg, "/v1/smooth", NULL, NULL);
    if (doc) {
        const char *d = str_member(doc, "detail");
        CHECK(d && strcmp(d, err.msg) == 0, "run message carried: %s",
              d ? d : "(none)");
        cJSON_Delete(doc);
    }
    run_result_clear(&r);
    airfoil_io_clear(&af);
}

int
main(void)
{
    test_table();
    test_optional_members();
    test_field_errors();
    test_text_safety();
    test_status_maps();
    test_real_failures();
    return check_summary("test_problem");
}
