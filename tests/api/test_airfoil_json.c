/*
 * test_airfoil_json.c - tests of airfoils given as JSON and of bounded
 * JSON document parsing (api/airfoil_json.h).
 *
 * A real file (sc20714.dat) read by airfoil_io_load is turned into each
 * JSON form with cJSON, printed, parsed back and must give bit-identical
 * surfaces; the text form carries the file itself. A table of malformed
 * documents must each give the expected status, error count, JSON pointer
 * and message substring, and leave the output cleared. Run from the repo
 * root. Single-threaded.
 */
#include "api/airfoil_json.h"
#include "tests/check.h"

#include <cJSON.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DATA_FILE "tests/data/airfoils/sc20714.dat"

/* ------------------------------------------------------------ helpers */

static bool
same_surface(const struct airfoil_io_surface *a,
             const struct airfoil_io_surface *b)
{
    return a->n == b->n && a->n > 0 &&
           memcmp(a->x, b->x, a->n * sizeof *a->x) == 0 &&
           memcmp(a->y, b->y, a->n * sizeof *a->y) == 0;
}

static bool
is_cleared(const struct airfoil_json_airfoil *af)
{
    return af->form == AIRFOIL_JSON_NONE && af->normalize &&
           !af->data.name && !af->data.upper.x && !af->data.upper.y &&
           !af->data.upper.line && !af->data.lower.x && af->data.upper.n == 0 &&
           af->data.lower.n == 0;
}

/* Index of the first error with this exact pointer whose message holds
 * substr, or -1. */
static int
find_error(const struct recipe_errors *errs, const char *pointer,
           const char *substr)
{
    int i;

    for (i = 0; i < errs->count; i++)
        if (strcmp(errs->e[i].pointer, pointer) == 0 &&
            strstr(errs->e[i].message, substr))
            return i;
    return -1;
}

static void
dump_errors(const struct recipe_errors *errs)
{
    int i;

    for (i = 0; i < errs->count; i++)
        fprintf(stderr, "    %s: %s\n", errs->e[i].pointer,
                errs->e[i].message);
}

/* Every message is a sentence ending with a period. */
static bool
all_sentences(const struct recipe_errors *errs)
{
    int i;
    size_t n;

    for (i = 0; i < errs->count; i++) {
        n = strlen(errs->e[i].message);
        if (n == 0 || errs->e[i].message[n - 1] != '.')
            return false;
    }
    return true;
}

/* Parses a document text and its "airfoil" member into out. */
static enum cf_status
parse_doc(const char *text, struct airfoil_json_airfoil *out,
          struct recipe_errors *errs)
{
    struct cf_error e;
    cJSON *root = NULL;
    enum cf_status st;

    airfoil_json_init(out);
    recipe_errors_init(errs);
    st = airfoil_json_doc_parse(text, strlen(text), &root, &e);
    if (st != CF_OK) {
        fprintf(stderr, "    document: %s\n", e.msg);
        return st;
    }
    st = airfoil_json_parse(cJSON_GetObjectItemCaseSensitive(root, "airfoil"),
                            "/airfoil", out, errs);
    cJSON_Delete(root);
    return st;
}

static char *
read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    char *buf;
    long n;

    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    buf = malloc((size_t)n + 1);
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        buf = NULL;
    }
    if (buf)
        buf[n] = '\0';
    fclose(f);
    *len = (size_t)n;
    return buf;
}

static cJSON *
points_json(const double *x, const double *y, size_t n, bool reversed)
{
    cJSON *a = cJSON_CreateArray();
    size_t i, k;

    for (i = 0; i < n; i++) {
        k = reversed ? n - 1 - i : i;
        cJSON *p = cJSON_CreateArray();
        cJSON_AddItemToArray(p, cJSON_CreateNumber(x[k]));
        cJSON_AddItemToArray(p, cJSON_CreateNumber(y[k]));
        cJSON_AddItemToArray(a, p);
    }
    return a;
}

/* Wraps the airfoil object in {"airfoil": ...}, prints it and frees it. */
static char *
print_doc(cJSON *airfoil)
{
    cJSON *root = cJSON_CreateObject();
    char *s;

    cJSON_AddItemToObject(root, "airfoil", airfoil);
    s = cJSON_PrintUnformatted(root);
    cJSON_Delete(root);
    return s;
}

/* The Selig contour of ref: upper TE -> LE, lower after the shared LE. */
static cJSON *
contour_json(const struct airfoil_io_data *ref)
{
    cJSON *a = points_json(ref->upper.x, ref->upper.y, ref->upper.n, true);
    cJSON *lo = points_json(ref->lower.x + 1, ref->lower.y + 1,
                            ref->lower.n - 1, false);
    cJSON *it;

    while ((it = cJSON_DetachItemFromArray(lo, 0)) != NULL)
        cJSON_AddItemToArray(a, it);
    cJSON_Delete(lo);
    return a;
}

/* ------------------------------------------------------- real file */

static void
test_coordinates_form(const struct airfoil_io_data *ref)
{
    struct airfoil_json_airfoil af;
    struct recipe_errors errs;
    cJSON *obj = cJSON_CreateObject();
    enum cf_status st;
    char *doc;

    cJSON_AddItemToObject(obj, "coordinates", contour_json(ref));
    cJSON_AddStringToObject(obj, "name", ref->name);
    doc = print_doc(obj);
    st = parse_doc(doc, &af, &errs);
    CHECK(st == CF_OK, "coordinates form: status %d", (int)st);
    dump_errors(&errs);
    CHECK(af.form == AIRFOIL_JSON_COORDINATES, "form %d", (int)af.form);
    CHECK(af.data.format == AIRFOIL_IO_SELIG, "format %d",
          (int)af.data.format);
    CHECK(af.data.upper.n == 103 && af.data.lower.n == 103,
          "counts %zu/%zu, want 103/103", af.data.upper.n, af.data.lower.n);
    CHECK(same_surface(&af.data.upper, &ref->upper), "upper bit-identical");
    CHECK(same_surface(&af.data.lower, &ref->lower), "lower bit-identical");
    CHECK(af.normalize, "normalize defaults to true");
    CHECK(af.data.name && strcmp(af.data.name, ref->name) == 0, "name '%s'",
          af.data.name ? af.data.name : "(null)");
    CHECK(af.data.upper.n && af.data.upper.line[0] == 102 &&
              af.data.upper.line[102] == 0 && af.data.lower.line[0] == 102 &&
              af.data.lower.line[102] == 204,
          "source indexes of the LE and both TEs");
    airfoil_json_clear(&af);
    CHECK(is_cleared(&af), "clear leaves the struct as init does");
    cJSON_free(doc);
}

/* The same contour with point 17's y turned into a string. */
static void
test_coordinates_bad_point(const struct airfoil_io_data *ref)
{
    struct airfoil_json_airfoil af;
    struct recipe_errors errs;
    cJSON *obj = cJSON_CreateObject(), *c = contour_json(ref), *pt;
    enum cf_status st;
    char *doc;

    pt = cJSON_GetArrayItem(c, 17);
    cJSON_ReplaceItemInArray(pt, 1, cJSON_CreateString("0.1"));
    cJSON_AddItemToObject(obj, "coordinates", c);
    doc = print_doc(obj);
    st = parse_doc(doc, &af, &errs);
    CHECK(st == CF_EINVAL, "status %d", (int)st);
    CHECK(errs.count == 1 &&
              find_error(&errs, "/airfoil/coordinates/17/1",
                         "y coordinate must be a number, not a string") == 0,
          "pointer /airfoil/coordinates/17/1 (%d errors)", errs.count);
    CHECK(is_cleared(&af), "output cleared");
    cJSON_free(doc);
}

static void
test_surfaces_form(const struct airfoil_io_data *ref)
{
    struct airfoil_json_airfoil af;
    struct recipe_errors errs;
    cJSON *obj = cJSON_CreateObject();
    enum cf_status st;
    char *doc;

    cJSON_AddItemToObject(obj, "upper", points_json(ref->upper.x, ref->upper.y,
                                                    ref->upper.n, false));
    cJSON_AddItemToObject(obj, "lower", points_json(ref->lower.x, ref->lower.y,
                                                    ref->lower.n, false));
    cJSON_AddBoolToObject(obj, "normalize", 0);
    doc = print_doc(obj);
    st = parse_doc(doc, &af, &errs);
    CHECK(st == CF_OK, "surfaces form: status %d", (int)st);
    dump_errors(&errs);
    CHECK(af.form == AIRFOIL_JSON_SURFACES, "form %d", (int)af.form);
    CHECK(af.data.format == AIRFOIL_IO_TWO_SURFACES, "format %d",
          (int)af.data.format);
    CHECK(af.data.upper.n == 103 && af.data.lower.n == 103,
          "counts %zu/%zu, want 103/103", af.data.upper.n, af.data.lower.n);
    CHECK(same_surface(&af.data.upper, &ref->upper), "upper bit-identical");
    CHECK(same_surface(&af.data.lower, &ref->lower), "lower bit-identical");
    CHECK(!af.normalize, "normalize false kept");
    CHECK(af.data.name && af.data.name[0] == '\0', "no name gives \"\"");
    CHECK(af.data.lower.n && af.data.lower.line[5] == 5, "source index");
    airfoil_json_clear(&af);
    cJSON_free(doc);
}

static void
test_text_form(const struct airfoil_io_data *ref, const char *text,
               const char *format, const char *name)
{
    struct airfoil_json_airfoil af;
    struct recipe_errors errs;
    cJSON *obj = cJSON_CreateObject();
    enum cf_status st;
    char *doc;

    cJSON_AddStringToObject(obj, "text", text);
    if (format)
        cJSON_AddStringToObject(obj, "format", format);
    if (name)
        cJSON_AddStringToObject(obj, "name", name);
    doc = print_doc(obj);
    st = parse_doc(doc, &af, &errs);
    CHECK(st == CF_OK, "text form (%s): status %d", format ? format : "-",
          (int)st);
    dump_errors(&errs);
    CHECK(af.form == AIRFOIL_JSON_TEXT, "form %d", (int)af.form);
    CHECK(af.data.format == AIRFOIL_IO_SELIG, "format %d",
          (int)af.data.format);
    CHECK(af.data.upper.n == 103 && af.data.lower.n == 103,
          "counts %zu/%zu, want 103/103", af.data.upper.n, af.data.lower.n);
    CHECK(same_surface(&af.data.upper, &ref->upper), "upper bit-identical");
    CHECK(same_surface(&af.data.lower, &ref->lower), "lower bit-identical");
    CHECK(af.data.name &&
              strcmp(af.data.name, name ? name : ref->name) == 0,
          "name '%s'", af.data.name ? af.data.name : "(null)");
    CHECK(af.data.upper.n && af.data.upper.line[0] == ref->upper.line[0],
          "line numbers as the file reader gives");
    airfoil_json_clear(&af);
    cJSON_free(doc);
}

static void
test_real_file(void)
{
    struct airfoil_io_data ref;
    struct cf_error e;
    size_t len = 0;
    char *text;

    airfoil_io_init(&ref);
    if (airfoil_io_load(DATA_FILE, AIRFOIL_IO_AUTO, &ref, &e) != CF_OK) {
        CHECK(0, "cannot load %s: %s", DATA_FILE, e.msg);
        return;
    }
    text = read_file(DATA_FILE, &len);
    CHECK(text != NULL, "cannot read %s", DATA_FILE);
    test_coordinates_form(&ref);
    test_coordinates_bad_point(&ref);
    test_surfaces_form(&ref);
    if (text) {
        test_text_form(&ref, text, NULL, NULL);
        test_text_form(&ref, text, "auto", NULL);
        test_text_form(&ref, text, "selig", "SC(2)-0714 from JSON");
    }
    free(text);
    airfoil_io_clear(&ref);
}

/* ----------------------------------------------------- malformed table */

/* One malformed document: pointer NULL means the document itself fails
 * (airfoil_json_doc_parse), and substr is then looked for in its
 * message. */
struct bad_case {
    const char *json;    /* the whole document */
    enum cf_status st;   /* expected status */
    int n;               /* errors expected (field errors only) */
    const char *pointer; /* one of them has this exact pointer ... */
    const char *substr;  /* ... and a message holding this */
};

#define AF(body) "{\"airfoil\":{" body "}}"
/* A valid 9-point contour; POINT3(p) replaces its point 3 by p. */
#define P9_HEAD "[[1,0],[0.5,0.05],[0.25,0.04],"
#define P9_TAIL ",[0,0],[0.1,-0.02],[0.25,-0.03],[0.5,-0.02],[1,0]]"
#define POINT3(p) P9_HEAD p P9_TAIL
#define P9 POINT3("[0.1,0.02]")
#define S5 "[[0,0],[0.1,0.02],[0.25,0.04],[0.5,0.05],[1,0]]"
#define T9                                                                     \
    "1 0\\n0.5 0.05\\n0.25 0.04\\n0.1 0.02\\n0 0\\n0.1 -0.02\\n0.25 "          \
    "-0.03\\n0.5 -0.02\\n1 0\\n"
#define NAME50 "abcdefghijabcdefghijabcdefghijabcdefghijabcdefghij"

static const struct bad_case bad_cases[] = {
    /* the object and its form */
    {"{\"airfoil\":[]}", CF_EINVAL, 1, "/airfoil", "must be an object"},
    {"{\"airfoil\":3}", CF_EINVAL, 1, "/airfoil", "not a number"},
    {AF(""), CF_EINVAL, 1, "/airfoil", "needs \"coordinates\""},
    {AF("\"name\":\"x\""), CF_EINVAL, 1, "/airfoil", "needs \"coordinates\""},
    {AF("\"coordinates\":" P9 ",\"text\":\"" T9 "\""), CF_EINVAL, 1,
     "/airfoil", "gives \"coordinates\" and \"text\""},
    {AF("\"coordinates\":" P9 ",\"upper\":" S5 ",\"lower\":" S5), CF_EINVAL,
     1, "/airfoil", "exactly one of"},
    {AF("\"coordinates\":" P9 ",\"upper\":" S5 ",\"lower\":" S5
        ",\"text\":\"" T9 "\""),
     CF_EINVAL, 1, "/airfoil",
     "gives \"coordinates\", \"upper\"/\"lower\" and \"text\""},
    {AF("\"upper\":" S5), CF_EINVAL, 1, "/airfoil/lower",
     "\"upper\" is given without \"lower\""},
    {AF("\"lower\":" S5), CF_EINVAL, 1, "/airfoil/upper",
     "\"lower\" is given without \"upper\""},
    {AF("\"coordinates\":" P9 ",\"color\":\"red\""), CF_EINVAL, 1,
     "/airfoil/color", "Unknown field \"color\""},
    {AF("\"coordinates\":" P9 ",\"a/b~c\":1"), CF_EINVAL, 1,
     "/airfoil/a~1b~0c", "Unknown field \"a/b~c\""},
    {AF("\"coordinates\":" P9 ",\"Name\":\"x\""), CF_EINVAL, 1,
     "/airfoil/Name", "Unknown field"},
    {AF("\"coordinates\":" P9 ",\"name\":\"a\",\"name\":\"b\""), CF_EINVAL,
     1, "/airfoil/name", "appears more than once"},
    {AF("\"coordinates\":" P9 ",\"coordinates\":" P9), CF_EINVAL, 1,
     "/airfoil/coordinates", "appears more than once"},
    /* points */
    {AF("\"coordinates\":{}"), CF_EINVAL, 1, "/airfoil/coordinates",
     "must be an array of points [x, y], not an object"},
    {AF("\"coordinates\":[]"), CF_EINVAL, 1, "/airfoil/coordinates",
     "holds no points"},
    {AF("\"coordinates\":" POINT3("\"0.1 0.02\"")), CF_EINVAL, 1,
     "/airfoil/coordinates/3", "array of two numbers [x, y], not a string"},
    {AF("\"coordinates\":" POINT3("{\"x\":0.1,\"y\":0.02}")), CF_EINVAL, 1,
     "/airfoil/coordinates/3", "not an object"},
    {AF("\"coordinates\":" POINT3("[0.1,0.02,0]")), CF_EINVAL, 1,
     "/airfoil/coordinates/3", "has 3 entries"},
    {AF("\"coordinates\":" POINT3("[0.1]")), CF_EINVAL, 1,
     "/airfoil/coordinates/3", "has 1 entry."},
    {AF("\"coordinates\":" POINT3("[]")), CF_EINVAL, 1,
     "/airfoil/coordinates/3", "has 0 entries"},
    {AF("\"coordinates\":" POINT3("[0.1,\"0.02\"]")), CF_EINVAL, 1,
     "/airfoil/coordinates/3/1", "y coordinate must be a number, not a "
                                 "string"},
    {AF("\"coordinates\":" POINT3("[null,0.02]")), CF_EINVAL, 1,
     "/airfoil/coordinates/3/0", "x coordinate must be a number, not null"},
    {AF("\"coordinates\":" POINT3("[true,[0]]")), CF_EINVAL, 2,
     "/airfoil/coordinates/3/1", "not an array"},
    {AF("\"coordinates\":" POINT3("[0.1,1e999]")), CF_EINVAL, 1,
     "/airfoil/coordinates/3/1", "y coordinate must be a finite number"},
    {AF("\"upper\":[[0,0],[0.1,0.02],[-1e999,0.04],[0.5,0.05],[1,0]],"
        "\"lower\":" S5),
     CF_EINVAL, 1, "/airfoil/upper/2/0", "finite"},
    {AF("\"coordinates\":[[1,0],[0,0],[1,0.1]]"), CF_EINVAL, 2,
     "/airfoil/coordinates",
     "upper surface (points 0 to 1, TE to LE) has 2 points; at least 5"},
    {AF("\"coordinates\":[[1,0],[0.5,0.05],[0.25,0.04],[0.1,0.02],[0,0],"
        "[0.5,-0.02],[1,0]]"),
     CF_EINVAL, 1, "/airfoil/coordinates",
     "lower surface (points 4 to 6, LE to TE) has 3 points"},
    {AF("\"upper\":[[0,0],[0.5,0.05],[1,0]],\"lower\":" S5), CF_EINVAL, 1,
     "/airfoil/upper", "\"upper\" has 3 points; at least 5 are needed"},
    {AF("\"upper\":" S5 ",\"lower\":\"none\""), CF_EINVAL, 1,
     "/airfoil/lower", "must be an array of points"},
    /* name and normalize */
    {AF("\"coordinates\":" P9 ",\"name\":\"" NAME50 NAME50 NAME50 NAME50
        "x\""),
     CF_EINVAL, 1, "/airfoil/name", "201 bytes long; at most 200"},
    {AF("\"coordinates\":" P9 ",\"name\":12"), CF_EINVAL, 1, "/airfoil/name",
     "must be a string, not a number"},
    {AF("\"coordinates\":" P9 ",\"normalize\":\"yes\""), CF_EINVAL, 1,
     "/airfoil/normalize", "true or false, not a string"},
    {AF("\"coordinates\":" P9 ",\"normalize\":1"), CF_EINVAL, 1,
     "/airfoil/normalize", "true or false, not a number"},
    {AF("\"coordinates\":" P9 ",\"normalize\":null"), CF_EINVAL, 1,
     "/airfoil/normalize", "not null"},
    /* text form */
    {AF("\"text\":\"" T9 "\",\"format\":\"xfoil\""), CF_EINVAL, 1,
     "/airfoil/format", "not \"xfoil\""},
    {AF("\"text\":\"" T9 "\",\"format\":2"), CF_EINVAL, 1, "/airfoil/format",
     "must be a string"},
    {AF("\"coordinates\":" P9 ",\"format\":\"selig\""), CF_EINVAL, 1,
     "/airfoil/format", "applies only with \"text\""},
    {AF("\"text\":[\"1 0\"]"), CF_EINVAL, 1, "/airfoil/text",
     "must be a string holding a coordinate file, not an array"},
    {AF("\"text\":\"1 0\\n0.5 0.0.5\\n0.25 0.04\\n0.1 0.02\\n0 0\\n0.1 "
        "-0.02\\n0.25 -0.03\\n0.5 -0.02\\n1 0\\n\""),
     CF_EINVAL, 1, "/airfoil/text", "Cannot read \"text\": line 2"},
    {AF("\"text\":\"1 0\\n0.5 0.05\\n0.25 0.04 7\\n\""), CF_EINVAL, 1,
     "/airfoil/text", "line 3: expected two numbers"},
    {AF("\"text\":\"1 0\\n0.5 0.05\\nnan 0.04\\n0.1 0.02\\n0 0\\n0.1 "
        "-0.02\\n0.25 -0.03\\n0.5 -0.02\\n1 0\\n\""),
     CF_EINVAL, 1, "/airfoil/text", "line 3: number 'nan' is not finite"},
    {AF("\"text\":\"1 0\\n0.5 1e999\\n\""), CF_EINVAL, 1, "/airfoil/text",
     "'1e999' is not finite"},
    {AF("\"text\":\"1 0\\n0x1p-1 0.05\\n\""), CF_EINVAL, 1, "/airfoil/text",
     "not a decimal number"},
    {AF("\"text\":\"1 0\\n0 0\\n1 0.1\\n\""), CF_EINVAL, 1, "/airfoil/text",
     "at least 5 needed"},
    {AF("\"text\":\"\""), CF_EINVAL, 1, "/airfoil/text", "empty input"},
    {AF("\"text\":\"title only\\n\""), CF_EINVAL, 1, "/airfoil/text",
     "no x y coordinate pairs"},
    {AF("\"text\":\"5. 5.\\n0 0\\n1 0\\n\",\"format\":\"lednicer\""),
     CF_EINVAL, 1, "/airfoil/text", "do not match"},
    /* several errors in one call */
    {AF("\"coordinates\":" POINT3("[0.1,\"y\"]") ",\"x\":1,\"name\":[]"),
     CF_EINVAL, 3, "/airfoil/x", "Unknown field \"x\""},
    /* the document itself */
    {"{\"airfoil\":{}} x", CF_EPARSE, 0, NULL,
     "byte 15: unexpected data after the JSON value"},
    {"{\"airfoil\":{}}{}", CF_EPARSE, 0, NULL, "byte 14: unexpected data"},
    {"{\"airfoil\":{\"coordinates\":[1,}}", CF_EPARSE, 0, NULL,
     "invalid JSON"},
    {"{\"airfoil\":{\"coordinates\":[[NaN,0]]}}", CF_EPARSE, 0, NULL,
     "invalid JSON"},
    {"{\"airfoil\":{\"coordinates\":[[0.1.2,0]]}}", CF_EPARSE, 0, NULL,
     "invalid JSON"},
    {"", CF_EPARSE, 0, NULL, "empty JSON document"},
    {" \n\t", CF_EPARSE, 0, NULL, "empty JSON document"},
};

#define N_BAD (sizeof bad_cases / sizeof bad_cases[0])

static void
run_bad_case(size_t k, const struct bad_case *c)
{
    struct airfoil_json_airfoil af;
    struct recipe_errors errs;
    struct cf_error e;
    cJSON *root = NULL;
    enum cf_status st;

    cf_error_init(&e);
    st = airfoil_json_doc_parse(c->json, strlen(c->json), &root, &e);
    if (!c->pointer) {
        CHECK(st == c->st && !root && strstr(e.msg, c->substr),
              "case %zu: document status %d (want %d), message '%s'", k,
              (int)st, (int)c->st, e.msg);
        cJSON_Delete(root);
        return;
    }
    CHECK(st == CF_OK, "case %zu: document: %s", k, e.msg);
    if (st != CF_OK)
        return;
    recipe_errors_init(&errs);
    st = airfoil_json_parse(cJSON_GetObjectItemCaseSensitive(root, "airfoil"),
                            "/airfoil", &af, &errs);
    CHECK(st == c->st, "case %zu: status %d, want %d", k, (int)st, (int)c->st);
    CHECK(errs.count == c->n, "case %zu: %d errors, want %d", k, errs.count,
          c->n);
    CHECK(find_error(&errs, c->pointer, c->substr) >= 0,
          "case %zu: no error at '%s' holding '%s'", k, c->pointer,
          c->substr);
    CHECK(all_sentences(&errs), "case %zu: messages end with a period", k);
    CHECK(is_cleared(&af), "case %zu: output cleared on failure", k);
    if (errs.count != c->n || find_error(&errs, c->pointer, c->substr) < 0)
        dump_errors(&errs);
    airfoil_json_clear(&af);
    cJSON_Delete(root);
}

static void
test_bad_cases(void)
{
    size_t k;

    CHECK(N_BAD >= 30, "at least 30 malformed inputs (%zu)", N_BAD);
    for (k = 0; k < N_BAD; k++)
        run_bad_case(k, &bad_cases[k]);
}

/* ----------------------------------------------------- limits */

/* A document with n points in "coordinates" (x falling to the LE at
 * le, then rising), or in "upper" (n) and "lower" (5). */
static char *
big_doc(size_t n, size_t le, bool surfaces)
{
    size_t cap = 64 + 40 * (n + 8), len = 0, i;
    char *s = malloc(cap);
    double x;

    if (!s)
        return NULL;
    len += (size_t)snprintf(s, cap, "{\"airfoil\":{\"%s\":[",
                            surfaces ? "upper" : "coordinates");
    for (i = 0; i < n; i++) {
        x = surfaces ? (double)i / (double)n
            : i <= le ? 1.0 - (double)i / (double)le
                      : (double)(i - le) / (double)(n - 1 - le);
        len += (size_t)snprintf(s + len, cap - len, "%s[%.17g,%g]",
                                i ? "," : "", x, i <= le ? 0.01 : -0.01);
    }
    len += (size_t)snprintf(s + len, cap - len, "]%s}}",
                            surfaces ? ",\"lower\":" S5 : "");
    return s;
}

static void
check_limit(const char *doc, enum cf_status want, const char *pointer,
            const char *substr, const char *what)
{
    struct airfoil_json_airfoil af;
    struct recipe_errors errs;
    enum cf_status st;

    if (!doc) {
        CHECK(0, "%s: out of memory in the test", what);
        return;
    }
    st = parse_doc(doc, &af, &errs);
    CHECK(st == want, "%s: status %d, want %d", what, (int)st, (int)want);
    CHECK(want == CF_OK || find_error(&errs, pointer, substr) >= 0,
          "%s: no error at %s holding '%s'", what, pointer, substr);
    if (want != CF_OK && find_error(&errs, pointer, substr) < 0)
        dump_errors(&errs);
    CHECK(want != CF_OK || (af.data.upper.n + af.data.lower.n > 0),
          "%s: filled", what);
    airfoil_json_clear(&af);
}

static void
test_limits(void)
{
    const size_t max = AIRFOIL_IO_MAX_POINTS;
    char *d;

    /* the limit holds for the two surfaces together (the solver's
     * workspace holds both; the LE point counts on each) */
    d = big_doc(max - 1, max / 2, false);
    check_limit(d, CF_OK, "", "", "contour of the limit");
    free(d);
    d = big_doc(max, max / 2, false);
    check_limit(d, CF_ELIMIT, "/airfoil/coordinates",
                "holds 100000 points; at most 99999", "contour too long");
    free(d);
    d = big_doc(max - 10, max - 20, false);
    check_limit(d, CF_OK, "", "", "contour with a long upper part");
    free(d);
    d = big_doc(max - 5, 0, true);
    check_limit(d, CF_OK, "", "", "upper and lower of the limit together");
    free(d);
    d = big_doc(max - 4, 0, true);
    check_limit(d, CF_ELIMIT, "/airfoil",
                "100001 points together (99996 upper, 5 lower); at most "
                "100000",
                "upper and lower past the limit together");
    free(d);
    d = big_doc(max + 1, 0, true);
    check_limit(d, CF_ELIMIT, "/airfoil/upper",
                "holds 100001 points; at most 100000", "upper too long");
    free(d);
}

/* A limit error together with another error gives CF_EINVAL. */
static void
test_limit_and_other(void)
{
    struct airfoil_json_airfoil af;
    struct recipe_errors errs;
    char *d = big_doc(AIRFOIL_IO_MAX_POINTS + 1, 0, true), *p;
    enum cf_status st;

    if (!d)
        return;
    p = strstr(d, "\"lower\"");
    memcpy(p, "\"LOWER\"", 7);
    st = parse_doc(d, &af, &errs);
    CHECK(st == CF_EINVAL, "limit plus unknown field: status %d", (int)st);
    CHECK(errs.count == 3, "limit, unknown field, missing lower: %d",
          errs.count);
    free(d);
}

/* ---------------------------------------------- depth and documents */

static char *
nested(size_t depth, const char *inner)
{
    size_t n = strlen(inner), i;
    char *s = malloc(2 * depth + n + 1);

    if (!s)
        return NULL;
    for (i = 0; i < depth; i++) {
        s[i] = '[';
        s[depth + n + i] = ']';
    }
    memcpy(s + depth, inner, n);
    s[2 * depth + n] = '\0';
    return s;
}

static void
test_depth(void)
{
    struct cf_error e;
    cJSON *root = NULL;
    enum cf_status st;
    char *s;
    const char *str = "{\"a\":\"[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[\","
                      "\"b\":\"\\\"[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[\"}";

    s = nested(AIRFOIL_JSON_MAX_DEPTH, "1");
    CHECK(s && airfoil_json_check_depth(s, strlen(s), AIRFOIL_JSON_MAX_DEPTH,
                                        &e) == CF_OK,
          "depth exactly the limit is accepted");
    st = s ? airfoil_json_doc_parse(s, strlen(s), &root, &e) : CF_ENOMEM;
    CHECK(st == CF_OK && root, "document at the depth limit parses: %s",
          e.msg);
    cJSON_Delete(root);
    root = NULL;
    free(s);
    s = nested(AIRFOIL_JSON_MAX_DEPTH + 1, "1");
    st = s ? airfoil_json_doc_parse(s, strlen(s), &root, &e) : CF_ENOMEM;
    CHECK(st == CF_ELIMIT && !root && strstr(e.msg, "byte 32: JSON nesting "
                                                    "deeper than 32"),
          "one level too deep: %d '%s'", (int)st, e.msg);
    free(s);
    /* 1000 levels is within cJSON's own limit (CJSON_NESTING_LIMIT), so
     * CF_ELIMIT rather than cJSON's CF_EPARSE shows the depth check ran
     * first; 1,000,000 levels would overflow cJSON's recursion. */
    s = nested(1000, "{\"x\":1}");
    st = s ? airfoil_json_doc_parse(s, strlen(s), &root, &e) : CF_ENOMEM;
    CHECK(st == CF_ELIMIT && !root && strstr(e.msg, "nesting"),
          "1000 levels rejected by the depth check: %d '%s'", (int)st, e.msg);
    free(s);
    s = nested(1000000, "");
    st = s ? airfoil_json_doc_parse(s, strlen(s), &root, &e) : CF_ENOMEM;
    CHECK(st == CF_ELIMIT && !root, "1,000,000 levels rejected: %d", (int)st);
    free(s);
    st = airfoil_json_check_depth(str, strlen(str), 1, &e);
    CHECK(st == CF_OK, "brackets inside strings (and after \\\") do not "
                       "count: %s", e.msg);
    st = airfoil_json_check_depth("[\"\\\\\",[]]", 9, 1, &e);
    CHECK(st == CF_ELIMIT && strstr(e.msg, "byte 6"),
          "an escaped backslash ends the escape: %d '%s'", (int)st, e.msg);
    st = airfoil_json_check_depth("]]]][", 5, 1, &e);
    CHECK(st == CF_OK, "unbalanced closers do not go negative");
    st = airfoil_json_check_depth(NULL, 0, 1, &e);
    CHECK(st == CF_OK, "empty input");
    st = airfoil_json_check_depth("[]", 2, 0, &e);
    CHECK(st == CF_EINVAL, "max_depth 0 is invalid");
}

static void
test_documents(void)
{
    const char *text = "{\"airfoil\":{\"coordinates\":" P9 "}} \r\n\t";
    size_t n = strlen(text), big = AIRFOIL_JSON_DOC_MAX_BYTES + 1;
    struct cf_error e;
    cJSON *root = NULL;
    char *exact = malloc(n), *huge;
    enum cf_status st;

    /* Not NUL-terminated: exactly n bytes (ASan sees any overread). */
    if (exact) {
        memcpy(exact, text, n);
        st = airfoil_json_doc_parse(exact, n, &root, &e);
        CHECK(st == CF_OK && root, "unterminated buffer with trailing "
                                   "whitespace: %s", e.msg);
        cJSON_Delete(root);
        root = NULL;
        st = airfoil_json_doc_parse(exact, n - 6, &root, &e);
        CHECK(st == CF_EPARSE && !root, "cut-off document: %d", (int)st);
        free(exact);
    }
    huge = malloc(big);
    if (huge) {
        memset(huge, ' ', big);
        huge[0] = '1';
        st = airfoil_json_doc_parse(huge, big, &root, &e);
        CHECK(st == CF_ELIMIT && !root && strstr(e.msg, "limit"),
              "document over 16 MiB: %d '%s'", (int)st, e.msg);
        st = airfoil_json_doc_parse(huge, big - 1, &root, &e);
        CHECK(st == CF_OK && root && cJSON_IsNumber(root),
              "document of exactly 16 MiB: %d '%s'", (int)st, e.msg);
        cJSON_Delete(root);
        root = NULL;
        free(huge);
    }
    st = airfoil_json_doc_parse(NULL, 1, &root, &e);
    CHECK(st == CF_EINVAL, "NULL buffer");
    st = airfoil_json_doc_parse("1", 1, NULL, &e);
    CHECK(st == CF_EINVAL, "NULL out");
}

/* ---------------------------------------------------- API contract */

static void
test_api(void)
{
    struct airfoil_json_airfoil af;
    struct recipe_errors errs;
    cJSON *obj = cJSON_Parse("{\"coordinates\":" P9 ",\"name\":\"tiny\","
                             "\"normalize\":true}");
    cJSON *bad = cJSON_Parse("{\"coordinates\":3}");
    enum cf_status st;

    st = airfoil_json_parse(obj, NULL, &af, NULL);
    CHECK(st == CF_OK && af.data.upper.n == 5 && af.data.lower.n == 5 &&
              af.normalize && strcmp(af.data.name, "tiny") == 0,
          "root prefix, errs NULL: %d", (int)st);
    CHECK(af.data.upper.x[0] == 0.0 && af.data.upper.x[4] == 1.0 &&
              af.data.lower.y[2] == -0.03,
          "surfaces LE -> TE");
    airfoil_json_clear(&af);
    airfoil_json_clear(&af);
    airfoil_json_clear(NULL);
    airfoil_json_init(NULL);
    recipe_errors_init(&errs);
    recipe_errors_add(&errs, "/recipe", "Earlier error.");
    st = airfoil_json_parse(bad, "", &af, &errs);
    CHECK(st == CF_EINVAL && errs.count == 2 &&
              strcmp(errs.e[1].pointer, "/coordinates") == 0,
          "errors appended to a shared list, root prefix: %d %d", (int)st,
          errs.count);
    st = airfoil_json_parse(NULL, "/airfoil", &af, &errs);
    CHECK(st == CF_EINVAL && is_cleared(&af), "NULL json");
    st = airfoil_json_parse(obj, "/airfoil", NULL, NULL);
    CHECK(st == CF_EINVAL, "NULL out");
    cJSON_Delete(obj);
    cJSON_Delete(bad);
}

/* RFC 8259 numbers only (cJSON alone takes 01, 1. and .5). */
static void
test_strict_numbers(void)
{
    static const char *const bad[] = {"[01]", "[1.]", "[.5]", "[-]",
                                      "[1e]", "[1e+]", "[--1]", "[+1]",
                                      "{\"a\":00}", "[1.5.2]", "[0x10]"};
    static const char *const good[] = {"[0]", "[-0]", "[10]", "[-0.5e+3]",
                                       "[1E5]", "[0.25]", "[\"01\"]",
                                       "{\"a\\\"1.\":[1e-7,true,null]}"};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        cJSON *doc = NULL;
        struct cf_error err;
        cf_error_init(&err);
        enum cf_status st =
            airfoil_json_doc_parse(bad[k], strlen(bad[k]), &doc, &err);
        CHECK(st == CF_EPARSE && doc == NULL, "%s refused: %d %s", bad[k],
              (int)st, err.msg);
        cJSON_Delete(doc);
    }
    for (size_t k = 0; k < sizeof good / sizeof good[0]; k++) {
        cJSON *doc = NULL;
        struct cf_error err;
        cf_error_init(&err);
        enum cf_status st =
            airfoil_json_doc_parse(good[k], strlen(good[k]), &doc, &err);
        CHECK(st == CF_OK && doc != NULL, "%s accepted: %s", good[k],
              err.msg);
        cJSON_Delete(doc);
    }
}

int
main(void)
{
    test_strict_numbers();
    test_real_file();
    test_bad_cases();
    test_limits();
    test_limit_and_other();
    test_depth();
    test_documents();
    test_api();
    return check_summary("test_airfoil_json");
}
