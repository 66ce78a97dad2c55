/*
 * test_jsonw.c - tests for the streaming JSON writer (api/jsonw.h).
 *
 * Every document is parsed back with cJSON (require_null_terminated) and
 * compared with what was written: doubles bit for bit (and again through
 * strtod of the raw tokens), strings byte for byte, including every control
 * character and ill-formed UTF-8 replaced by U+FFFD. Also: nesting and
 * structure errors, the size limit at its exact boundary for every write
 * path, sticky errors, non-finite refusal and failed allocations (with a
 * counting allocator that checks for leaks).
 */
#include "api/jsonw.h"
#include "tests/check.h"

#include <cJSON.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* Parses text[0..len) (NUL-terminated) with cJSON; NULL on failure. */
static cJSON *
parse(const char *text, size_t len)
{
    const char *end = NULL;

    if (!text || strlen(text) != len)
        return NULL;
    return cJSON_ParseWithLengthOpts(text, len + 1, &end, 1);
}

static uint64_t
bits(double v)
{
    uint64_t u;
    memcpy(&u, &v, sizeof u);
    return u;
}

/* xorshift64*: fixed seed, so a failure reproduces. */
static uint64_t
rng_next(uint64_t *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return *s * 2685821657736338717ull;
}

/* A mixed document with every value kind. */
static void
test_document(void)
{
    struct jsonw w;
    char *text = NULL;
    size_t len = 0;
    struct cf_error err;
    const double xs[3] = {0.1, -2.5e-7, 1e300};
    cJSON *root, *it;

    jsonw_init(&w, 0);
    jsonw_begin_object(&w);
    jsonw_key(&w, "name");
    jsonw_string(&w, "NACA 0012");
    jsonw_key(&w, "n");
    jsonw_int(&w, 201);
    jsonw_key(&w, "min");
    jsonw_int(&w, LLONG_MIN);
    jsonw_key(&w, "max");
    jsonw_int(&w, LLONG_MAX);
    jsonw_key(&w, "ok");
    jsonw_bool(&w, true);
    jsonw_key(&w, "bad");
    jsonw_bool(&w, false);
    jsonw_key(&w, "none");
    jsonw_null(&w);
    jsonw_key(&w, "nan");
    jsonw_number_or_null(&w, NAN);
    jsonw_key(&w, "pi");
    jsonw_number(&w, 3.141592653589793);
    jsonw_key(&w, "x");
    jsonw_doubles(&w, xs, 3);
    jsonw_key(&w, "empty");
    jsonw_doubles(&w, NULL, 0);
    jsonw_key(&w, "nested");
    jsonw_begin_array(&w);
    jsonw_begin_object(&w);
    jsonw_end_object(&w);
    jsonw_begin_array(&w);
    jsonw_end_array(&w);
    jsonw_number(&w, -0.0);
    jsonw_string(&w, "");
    jsonw_end_array(&w);
    jsonw_end_object(&w);
    CHECK(jsonw_status(&w) == CF_OK, "status %d: %s", jsonw_status(&w),
          w.err.msg);
    CHECK(jsonw_take(&w, &text, &len, &err) == CF_OK, "take: %s", err.msg);
    root = parse(text, len);
    CHECK(root != NULL, "document parses: %s", text ? text : "(null)");
    if (root) {
        it = cJSON_GetObjectItemCaseSensitive(root, "name");
        CHECK(cJSON_IsString(it) && !strcmp(it->valuestring, "NACA 0012"),
              "name");
        it = cJSON_GetObjectItemCaseSensitive(root, "n");
        CHECK(cJSON_IsNumber(it) && it->valuedouble == 201.0, "n");
        it = cJSON_GetObjectItemCaseSensitive(root, "ok");
        CHECK(cJSON_IsTrue(it), "ok");
        it = cJSON_GetObjectItemCaseSensitive(root, "bad");
        CHECK(cJSON_IsFalse(it), "bad");
        it = cJSON_GetObjectItemCaseSensitive(root, "none");
        CHECK(cJSON_IsNull(it), "none");
        it = cJSON_GetObjectItemCaseSensitive(root, "nan");
        CHECK(cJSON_IsNull(it), "NaN written as null");
        it = cJSON_GetObjectItemCaseSensitive(root, "pi");
        CHECK(cJSON_IsNumber(it) &&
                  bits(it->valuedouble) == bits(3.141592653589793),
              "pi bits");
        it = cJSON_GetObjectItemCaseSensitive(root, "x");
        CHECK(cJSON_GetArraySize(it) == 3, "x size");
        for (int i = 0; i < 3; i++) {
            cJSON *e = cJSON_GetArrayItem(it, i);
            CHECK(e && bits(e->valuedouble) == bits(xs[i]), "x[%d]", i);
        }
        it = cJSON_GetObjectItemCaseSensitive(root, "empty");
        CHECK(cJSON_IsArray(it) && cJSON_GetArraySize(it) == 0, "empty");
        it = cJSON_GetObjectItemCaseSensitive(root, "nested");
        CHECK(cJSON_GetArraySize(it) == 4, "nested size");
        cJSON_Delete(root);
    }
    CHECK(text && strstr(text, "\"min\":-9223372036854775808,") != NULL,
          "LLONG_MIN digits: %s", text ? text : "");
    CHECK(text && strstr(text, "\"max\":9223372036854775807,") != NULL,
          "LLONG_MAX digits");
    CHECK(text && strstr(text, "[{},[],-0,\"\"]") != NULL,
          "compact nested form: %s", text ? text : "");
    free(text);
    jsonw_clear(&w);
}

/* Doubles from several families: bit-identical through cJSON and strtod. */
static void
test_doubles_roundtrip(void)
{
    enum { N = 20000 };
    double *v = malloc(N * sizeof *v);
    uint64_t seed = 0x2385a1f0c0ffee01ull;
    struct jsonw w;
    char *text = NULL, *p;
    size_t len = 0;
    long bad_cjson = 0, bad_strtod = 0, count = 0;
    cJSON *root;

    if (!v) {
        CHECK(0, "malloc");
        return;
    }
    for (int i = 0; i < N; i++) {
        uint64_t r = rng_next(&seed);
        double d;
        switch (i % 4) {
        case 0: /* any finite bit pattern */
            memcpy(&d, &r, sizeof d);
            if (!isfinite(d))
                d = 1.0 / 3.0;
            break;
        case 1: /* airfoil-like coordinates */
            d = (double)(r >> 11) * 0x1p-53 - 0.5;
            break;
        case 2: /* tiny and subnormal */
            d = (double)(r >> 11) * 0x1p-1070;
            break;
        default: /* integers and powers */
            d = (double)(int64_t)(r >> 12) * ((r & 1) ? 1.0 : -1.0);
            break;
        }
        v[i] = d;
    }
    jsonw_init(&w, 0);
    jsonw_doubles(&w, v, N);
    CHECK(jsonw_take(&w, &text, &len, NULL) == CF_OK, "take doubles");
    root = parse(text, len);
    CHECK(cJSON_GetArraySize(root) == N, "array of %d parses", (int)N);
    if (root && cJSON_GetArraySize(root) == N) {
        int i = 0;
        for (cJSON *e = root->child; e; e = e->next, i++)
            bad_cjson += bits(e->valuedouble) != bits(v[i]);
    }
    CHECK(bad_cjson == 0, "%ld doubles differ after cJSON", bad_cjson);
    /* independent of cJSON: strtod over the raw tokens */
    p = text ? text + 1 : NULL;
    while (p && *p && *p != ']' && count < N) {
        char *end;
        double d = strtod(p, &end);
        bad_strtod += end == p || bits(d) != bits(v[count]);
        count++;
        p = *end == ',' ? end + 1 : end;
    }
    CHECK(count == N && bad_strtod == 0, "strtod tokens %ld, differing %ld",
          count, bad_strtod);
    cJSON_Delete(root);
    free(text);
    free(v);
}

/* Writes s[0..n) as the only value; returns the text (caller frees). */
static char *
string_doc(const char *s, size_t n, size_t *len)
{
    struct jsonw w;
    char *text = NULL;

    jsonw_init(&w, 0);
    jsonw_string_n(&w, s, n);
    if (jsonw_take(&w, &text, len, NULL) != CF_OK)
        return NULL;
    return text;
}

static void
test_escaping(void)
{
    char in[40];
    size_t n = 0, len = 0;
    char *text;
    cJSON *root;
    bool raw_control = false;

    for (int c = 1; c < 0x20; c++)
        in[n++] = (char)c;
    in[n++] = '"';
    in[n++] = '\\';
    in[n++] = '/';
    in[n++] = 0x7f;
    in[n++] = 'z';
    in[n] = '\0';
    text = string_doc(in, n, &len);
    for (size_t i = 0; text && i < len; i++)
        raw_control |= (unsigned char)text[i] < 0x20;
    CHECK(text && !raw_control, "no raw control byte in the output");
    root = parse(text, len);
    CHECK(cJSON_IsString(root) && !strcmp(root->valuestring, in),
          "every control character, quote and backslash round-trips");
    CHECK(text && strstr(text, "\\u0001\\u0002") && strstr(text, "\\n") &&
              strstr(text, "\\t") && strstr(text, "\\u001f") &&
              strstr(text, "\\\"\\\\/"),
          "escape forms: %s", text ? text : "");
    cJSON_Delete(root);
    free(text);

    /* an embedded NUL (cJSON's C strings stop there: check the text) */
    text = string_doc("a\0b", 3, &len);
    CHECK(text && !strcmp(text, "\"a\\u0000b\""), "NUL: %s",
          text ? text : "");
    free(text);
}

/* Ill-formed UTF-8 and the expected replacement (U+FFFD = EF BF BD). */
static void
test_utf8(void)
{
#define R "\xEF\xBF\xBD"
    static const struct {
        const char *in, *out; /* raw input, expected string contents */
    } cases[] = {
        {"plain", "plain"},
        {"\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80", /* valid: e-acute, euro */
         "\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80"},
        {"\xF4\x8F\xBF\xBF", "\xF4\x8F\xBF\xBF"}, /* U+10FFFF is valid */
        {"a\x80" "b", "a" R "b"},                  /* stray continuation */
        {"\xC0\xAF", R R},                         /* overlong '/' */
        {"\xC1\xBF", R R},                         /* overlong */
        {"\xE0\x80\x80", R R R},                   /* overlong 3-byte */
        {"\xED\xA0\x80", R R R},                   /* surrogate D800 */
        {"\xF4\x90\x80\x80", R R R R},             /* past U+10FFFF */
        {"\xF5\x80", R R},                         /* invalid lead */
        {"\xFF", R},
        {"\xE2\x82", R},                           /* truncated at end */
        {"\xE2\x82x", R "x"},                      /* truncated */
        {"\xF0\x9F\x98" "A", R "A"},               /* truncated 4-byte */
        {"\xC3" "\xC3\xA9", R "\xC3\xA9"},         /* lead then valid */
        {"\xE2\x82\"", R "\\\""},                  /* then an escape */
    };
#undef R
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        size_t len = 0, n = strlen(cases[i].out);
        char *text = string_doc(cases[i].in, strlen(cases[i].in), &len);
        bool same = text && len == n + 2 && !memcmp(text + 1, cases[i].out, n);
        cJSON *root = parse(text, len);
        CHECK(same, "UTF-8 case %zu: got %s", i, text ? text : "(null)");
        CHECK(cJSON_IsString(root), "UTF-8 case %zu parses", i);
        cJSON_Delete(root);
        free(text);
    }
}

/* Depth limit and structure misuse. */
static void
test_structure(void)
{
    struct jsonw w;
    char *text = NULL;
    size_t len = 0;
    struct cf_error err;
    cJSON *root;

    jsonw_init(&w, 0);
    for (int i = 0; i < JSONW_MAX_DEPTH; i++) {
        if (i % 2) {
            jsonw_begin_object(&w);
            jsonw_key(&w, "k");
        } else {
            jsonw_begin_array(&w);
        }
    }
    jsonw_int(&w, 7);
    for (int i = JSONW_MAX_DEPTH - 1; i >= 0; i--) {
        if (i % 2)
            jsonw_end_object(&w);
        else
            jsonw_end_array(&w);
    }
    CHECK(jsonw_take(&w, &text, &len, &err) == CF_OK, "depth %d: %s",
          JSONW_MAX_DEPTH, err.msg);
    root = parse(text, len);
    CHECK(root != NULL, "deep document parses");
    cJSON_Delete(root);
    free(text);

    jsonw_init(&w, 0);
    for (int i = 0; i < JSONW_MAX_DEPTH; i++)
        jsonw_begin_array(&w);
    CHECK(jsonw_status(&w) == CF_OK, "at the depth limit");
    CHECK(jsonw_begin_array(&w) == CF_ELIMIT, "one past the depth limit");
    CHECK(jsonw_end_array(&w) == CF_ELIMIT, "sticky after ELIMIT");
    CHECK(jsonw_take(&w, &text, &len, &err) == CF_ELIMIT && !text &&
              len == 0 && err.code == CF_ELIMIT,
          "take reports ELIMIT: %s", err.msg);

    /* each misuse: value without key, key in array, mismatched end, key
     * twice, end after key, second top-level value, NULL string */
    for (int k = 0; k < 7; k++) {
        jsonw_init(&w, 0);
        switch (k) {
        case 0:
            jsonw_begin_object(&w);
            jsonw_int(&w, 1);
            break;
        case 1:
            jsonw_begin_array(&w);
            jsonw_key(&w, "a");
            break;
        case 2:
            jsonw_begin_array(&w);
            jsonw_end_object(&w);
            break;
        case 3:
            jsonw_begin_object(&w);
            jsonw_key(&w, "a");
            jsonw_key(&w, "b");
            break;
        case 4:
            jsonw_begin_object(&w);
            jsonw_key(&w, "a");
            jsonw_end_object(&w);
            break;
        case 5:
            jsonw_null(&w);
            jsonw_null(&w);
            break;
        default:
            jsonw_string(&w, NULL);
            break;
        }
        CHECK(jsonw_status(&w) == CF_EINVAL, "misuse %d: status %d", k,
              jsonw_status(&w));
        CHECK(jsonw_null(&w) == CF_EINVAL, "misuse %d sticky", k);
        CHECK(jsonw_take(&w, &text, &len, NULL) == CF_EINVAL && !text,
              "misuse %d take", k);
    }

    /* incomplete documents */
    jsonw_init(&w, 0);
    CHECK(jsonw_take(&w, &text, &len, &err) == CF_EINVAL && !text,
          "nothing written");
    jsonw_begin_object(&w);
    jsonw_key(&w, "a");
    CHECK(jsonw_take(&w, &text, &len, &err) == CF_EINVAL && !text,
          "pending key: %s", err.msg);
    jsonw_begin_array(&w);
    CHECK(jsonw_take(&w, &text, &len, &err) == CF_EINVAL && !text,
          "open array: %s", err.msg);
    /* the writer is reusable after take */
    jsonw_bool(&w, true);
    CHECK(jsonw_take(&w, &text, &len, NULL) == CF_OK && text &&
              !strcmp(text, "true"),
          "reuse after take");
    free(text);

    jsonw_init(&w, JSONW_MAX_BYTES + 1);
    CHECK(jsonw_status(&w) == CF_EINVAL, "limit above JSONW_MAX_BYTES");
    jsonw_clear(&w);
    CHECK(jsonw_status(&w) == CF_EINVAL, "clear keeps the bad limit");
    jsonw_clear(&w);
    jsonw_clear(NULL);
}

/* Builders of one document each, for the exact size-limit boundary. */
static void
build(struct jsonw *w, int which)
{
    static const double v[4] = {0.125, -1e-300, 12345.678, 5e-324};

    switch (which) {
    case 0:
        jsonw_doubles(w, v, 4);
        break;
    case 1:
        jsonw_doubles_or_null(w, (const double[]){1.5, NAN, 2.0}, 3);
        break;
    case 2:
        jsonw_string(w, "abc\n\x01\xFF" "def");
        break;
    case 3:
        jsonw_number(w, 0.30000000000000004);
        break;
    case 4:
        jsonw_int(w, -1234567);
        break;
    case 5:
        jsonw_begin_object(w);
        jsonw_key(w, "k\"ey");
        jsonw_bool(w, false);
        jsonw_key(w, "a");
        jsonw_begin_array(w);
        jsonw_null(w);
        jsonw_number_or_null(w, INFINITY);
        jsonw_end_array(w);
        jsonw_end_object(w);
        break;
    default: { /* longer than the first allocation */
        double big[300];
        for (int i = 0; i < 300; i++)
            big[i] = 1.0 / (i + 3);
        jsonw_doubles(w, big, 300);
        break;
    }
    }
}

static void
test_limit(void)
{
    for (int which = 0; which < 7; which++) {
        struct jsonw w;
        char *ref = NULL, *text = NULL;
        size_t ref_len = 0, len = 0;
        enum cf_status st;

        jsonw_init(&w, 0);
        build(&w, which);
        st = jsonw_take(&w, &ref, &ref_len, NULL);
        CHECK(st == CF_OK && ref_len > 1, "builder %d: status %d", which,
              st);
        if (st != CF_OK)
            continue;
        jsonw_init(&w, ref_len);
        build(&w, which);
        st = jsonw_take(&w, &text, &len, NULL);
        CHECK(st == CF_OK && len == ref_len && !strcmp(text, ref),
              "builder %d fits in exactly %zu bytes (status %d)", which,
              ref_len, st);
        free(text);
        for (size_t max = 1; max < ref_len; max++) {
            jsonw_init(&w, max);
            build(&w, which);
            st = jsonw_status(&w);
            if (st != CF_ELIMIT || jsonw_int(&w, 1) != CF_ELIMIT ||
                w.len > max) {
                CHECK(0, "builder %d with max %zu: status %d, len %zu",
                      which, max, st, w.len);
                break;
            }
            st = jsonw_take(&w, &text, &len, NULL);
            if (st != CF_ELIMIT || text) {
                CHECK(0, "builder %d with max %zu: take %d", which, max, st);
                free(text);
                break;
            }
        }
        CHECK(1, "builder %d: every max below %zu gives ELIMIT", which,
              ref_len);
        free(ref);
    }
}

static void
test_nonfinite(void)
{
    struct jsonw w;
    struct cf_error err;
    char *text = NULL;
    size_t len = 0;
    const double v[5] = {1.0, 2.0, 3.0, -INFINITY, 5.0};
    cJSON *root;

    jsonw_init(&w, 0);
    CHECK(jsonw_number(&w, NAN) == CF_EINVAL, "NaN refused");
    CHECK(jsonw_number(&w, 1.0) == CF_EINVAL, "sticky after NaN");
    CHECK(jsonw_take(&w, &text, &len, &err) == CF_EINVAL && !text,
          "take after NaN: %s", err.msg);

    jsonw_init(&w, 0);
    jsonw_begin_array(&w);
    jsonw_number(&w, INFINITY);
    CHECK(jsonw_status(&w) == CF_EINVAL, "infinity refused");
    jsonw_clear(&w);

    jsonw_init(&w, 0);
    CHECK(jsonw_doubles(&w, v, 5) == CF_EINVAL, "array with -inf refused");
    CHECK(jsonw_take(&w, &text, &len, &err) == CF_EINVAL &&
              strstr(err.msg, "[3]") != NULL,
          "message names the index: %s", err.msg);

    jsonw_init(&w, 0);
    jsonw_doubles_or_null(&w, v, 5);
    CHECK(jsonw_take(&w, &text, &len, NULL) == CF_OK && text &&
              !strcmp(text, "[1,2,3,null,5]"),
          "or_null: %s", text ? text : "(null)");
    root = parse(text, len);
    CHECK(cJSON_IsNull(cJSON_GetArrayItem(root, 3)), "null parses");
    cJSON_Delete(root);
    free(text);
}

/* An allocator failing the fail_at-th call (1-based; 0 never), counting
 * live blocks. */
struct counting {
    int calls;   /* alloc calls so far */
    int fail_at; /* call number that fails */
    int live;    /* blocks not yet released */
};

static void *
counting_alloc(void *ctx, size_t bytes)
{
    struct counting *c = ctx;

    if (++c->calls == c->fail_at)
        return NULL;
    c->live++;
    return malloc(bytes);
}

static void
counting_release(void *ctx, void *p)
{
    struct counting *c = ctx;

    if (p)
        c->live--;
    free(p);
}

static void
test_enomem(void)
{
    double v[2000];
    int total = 0;

    for (int i = 0; i < 2000; i++)
        v[i] = 0.001 * i + 1e-9;
    for (int fail_at = 0; fail_at < 12; fail_at++) {
        struct counting c = {0, fail_at, 0};
        struct cf_allocator a = {counting_alloc, counting_release, &c};
        struct jsonw w;
        char *text = NULL;
        size_t len = 0;
        enum cf_status st;

        jsonw_init_with(&w, 0, &a);
        jsonw_begin_object(&w);
        jsonw_key(&w, "x");
        jsonw_doubles(&w, v, 2000);
        jsonw_end_object(&w);
        st = jsonw_take(&w, &text, &len, NULL);
        if (fail_at == 0) {
            total = c.calls;
            CHECK(st == CF_OK && total > 2, "no failure: %d allocations",
                  total);
        } else if (fail_at <= total) {
            CHECK(st == CF_ENOMEM && !text, "allocation %d fails: status %d",
                  fail_at, st);
        }
        if (text)
            a.release(a.ctx, text);
        CHECK(c.live == 0, "fail_at %d: %d blocks leaked", fail_at, c.live);
    }
}

int
main(void)
{
    test_document();
    test_doubles_roundtrip();
    test_escaping();
    test_utf8();
    test_structure();
    test_limit();
    test_nonfinite();
    test_enomem();
    return check_summary("test_jsonw");
}
