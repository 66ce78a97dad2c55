/*
 * test_request.c - tests for the smooth and curvature request bodies
 * (api/request.h).
 *
 * Bodies are built from a real airfoil file (sc20714.dat): the "text" and
 * the "upper"/"lower" forms decode to the file's points, the recipe
 * defaults to the cleanup preset and a decoded request runs through
 * run_recipe; bad bodies must yield all their errors at once with the
 * right pointers and status (limits alone give CF_ELIMIT); curvature
 * requests refuse "recipe". Also the pointer helpers. Single-threaded.
 */
#include "api/airfoil_io.h"
#include "api/request.h"
#include "api/run.h"
#include "tests/check.h"

#include <cJSON.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#define AIRFOIL_FILE "tests/data/airfoils/sc20714.dat"
/* A small valid Selig contour (5 points per surface). */
#define CONTOUR                                                                \
    "[[1,0],[0.75,0.04],[0.5,0.06],[0.25,0.05],[0,0],[0.25,-0.03]," \
    "[0.5,-0.035],[0.75,-0.02],[1,0]]"

/* The file's bytes, NUL-terminated (NULL on failure). */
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

/* [[x, y], ...] of one surface. */
static cJSON *
points(const struct airfoil_io_surface *s)
{
    cJSON *a = cJSON_CreateArray();
    for (size_t i = 0; i < s->n; i++) {
        cJSON *p = cJSON_CreateArray();
        cJSON_AddItemToArray(p, cJSON_CreateNumber(s->x[i]));
        cJSON_AddItemToArray(p, cJSON_CreateNumber(s->y[i]));
        cJSON_AddItemToArray(a, p);
    }
    return a;
}

/* Has errs an error at pointer whose message contains substr? */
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
}

static enum cf_status
parse_text(const char *json, bool curvature, struct request_smooth *req,
           struct recipe_errors *errs)
{
    cJSON *doc = cJSON_Parse(json);
    CHECK(doc != NULL, "test JSON invalid: %s", json);
    enum cf_status st = request_smooth_parse(doc, curvature, req, errs);
    cJSON_Delete(doc);
    return st;
}

static bool
same_surface(const struct airfoil_io_surface *a,
             const struct airfoil_io_surface *b)
{
    if (a->n != b->n)
        return false;
    return memcmp(a->x, b->x, a->n * sizeof *a->x) == 0 &&
           memcmp(a->y, b->y, a->n * sizeof *a->y) == 0;
}

static void
test_valid(const struct airfoil_io_data *ref, const char *text)
{
    struct recipe_errors errs;
    struct request_smooth req;
    struct recipe clean;
    struct cf_error err;

    cf_error_init(&err);
    CHECK(recipe_preset("cleanup", &clean, &err) == CF_OK, "preset");

    /* "text" form, no recipe: the cleanup preset */
    cJSON *doc = cJSON_CreateObject();
    cJSON *af = cJSON_AddObjectToObject(doc, "airfoil");
    cJSON_AddStringToObject(af, "text", text);
    recipe_errors_init(&errs);
    enum cf_status st = request_smooth_parse(doc, false, &req, &errs);
    CHECK(st == CF_OK, "text form: %s", cf_status_str(st));
    if (st != CF_OK)
        dump(&errs);
    CHECK(errs.count == 0, "no errors");
    CHECK(!req.has_recipe, "no recipe given");
    CHECK(req.recipe.n_steps == 3 &&
              memcmp(&req.recipe, &clean, sizeof clean) == 0,
          "recipe is the cleanup preset");
    CHECK(same_surface(&req.airfoil.data.upper, &ref->upper) &&
              same_surface(&req.airfoil.data.lower, &ref->lower),
          "points bit-identical to the file's");
    CHECK(strcmp(req.airfoil.data.name, "NASA SC(2)-0714 AIRFOIL") == 0,
          "name from the title: %s", req.airfoil.data.name);
    CHECK(req.airfoil.normalize, "normalize default true");

    /* the decoded request runs */
    struct run_result r;
    run_result_init(&r);
    st = run_recipe(&req.airfoil.data, req.airfoil.normalize, &req.recipe, &r,
                    &err);
    CHECK(st == CF_OK, "run_recipe: %s", err.msg);
    CHECK(r.n_steps == 3, "3 steps run: %d", r.n_steps);
    run_result_clear(&r);
    request_smooth_clear(&req);
    CHECK(req.airfoil.data.upper.x == NULL && req.recipe.n_steps == 0,
          "clear empties");
    request_smooth_clear(&req); /* twice is fine */

    /* "upper"/"lower" form with a recipe */
    cJSON_DeleteItemFromObject(af, "text");
    cJSON_AddItemToObject(af, "upper", points(&ref->upper));
    cJSON_AddItemToObject(af, "lower", points(&ref->lower));
    cJSON_AddStringToObject(af, "name", "sc2 from points");
    cJSON *rec = cJSON_Parse("{\"steps\":[{\"surface\":\"upper\","
                             "\"epsilon\":0.0235,\"segment\":[0.05,0.95]}]}");
    cJSON_AddItemToObject(doc, "recipe", rec);
    recipe_errors_init(&errs);
    st = request_smooth_parse(doc, false, &req, &errs);
    CHECK(st == CF_OK, "surfaces form: %s", cf_status_str(st));
    if (st != CF_OK)
        dump(&errs);
    CHECK(req.has_recipe, "recipe given");
    CHECK(req.recipe.n_steps == 1 && req.recipe.steps[0].surface ==
                                         RECIPE_UPPER,
          "one upper step");
    CHECK(req.recipe.steps[0].surf.epsilon == 0.0235 &&
              req.recipe.steps[0].surf.x_start == 0.05 &&
              req.recipe.steps[0].surf.x_end == 0.95,
          "step settings");
    CHECK(same_surface(&req.airfoil.data.upper, &ref->upper), "upper");
    CHECK(strcmp(req.airfoil.data.name, "sc2 from points") == 0, "name");
    run_result_init(&r);
    st = run_recipe(&req.airfoil.data, true, &req.recipe, &r, &err);
    CHECK(st == CF_OK && r.n_steps == 1, "run: %s", err.msg);
    run_result_clear(&r);
    request_smooth_clear(&req);

    /* curvature: the same airfoil, no recipe: analysis only */
    cJSON_DeleteItemFromObject(doc, "recipe");
    recipe_errors_init(&errs);
    st = request_smooth_parse(doc, true, &req, &errs);
    CHECK(st == CF_OK, "curvature: %s", cf_status_str(st));
    CHECK(!req.has_recipe && req.recipe.n_steps == 0, "no steps");
    run_result_init(&r);
    st = run_recipe(&req.airfoil.data, true, &req.recipe, &r, &err);
    CHECK(st == CF_OK && r.n_steps == 0, "analysis run: %s", err.msg);
    run_result_clear(&r);
    request_smooth_clear(&req);
    cJSON_Delete(doc);
}

static void
test_errors(void)
{
    struct recipe_errors errs;
    struct request_smooth req;
    enum cf_status st;

    /* four problems in three members, and a repeated member */
    recipe_errors_init(&errs);
    st = parse_text(
        "{\"airfoil\":{\"coordinates\":[[1,0],[0.5,\"x\"],[0,0],[0.5,-0.05],"
        "[1,0]]},\"recipe\":{\"steps\":[{\"surface\":\"upper\","
        "\"epsilon\":-1}]},\"colour\":1,\"airfoil\":{},\"a/b~\":null}",
        false, &req, &errs);
    CHECK(st == CF_EINVAL, "status %s", cf_status_str(st));
    CHECK(errs.count == 5, "5 errors: %d", errs.count);
    CHECK(has_error(&errs, "/colour", "Unknown field \"colour\""), "colour");
    CHECK(has_error(&errs, "/airfoil", "more than once"), "repeat");
    CHECK(has_error(&errs, "/a~1b~0", "Unknown field \"a/b~\""), "escaped");
    CHECK(has_error(&errs, "/airfoil/coordinates/1/1", ""), "point");
    CHECK(has_error(&errs, "/recipe/steps/0/epsilon", "greater than 0"),
          "epsilon");
    if (errs.count != 5)
        dump(&errs);
    CHECK(req.airfoil.data.upper.x == NULL && req.recipe.n_steps == 0 &&
              !req.has_recipe,
          "out left empty on failure");

    /* missing airfoil; the recipe is still checked */
    recipe_errors_init(&errs);
    st = parse_text("{\"recipe\":{\"preset\":\"tidy\"}}", false, &req, &errs);
    CHECK(st == CF_EINVAL && errs.count == 2, "missing airfoil: %d",
          errs.count);
    CHECK(has_error(&errs, "/airfoil", "\"airfoil\" is required"), "req");
    CHECK(has_error(&errs, "/recipe/preset", "\"tidy\""), "preset");

    /* curvature refuses "recipe", even a valid one */
    recipe_errors_init(&errs);
    st = parse_text("{\"airfoil\":{\"coordinates\":" CONTOUR "},"
                    "\"recipe\":{\"preset\":\"cleanup\"}}", true, &req,
                    &errs);
    CHECK(st == CF_EINVAL && errs.count == 1, "curvature with recipe: %s %d",
          cf_status_str(st), errs.count);
    CHECK(has_error(&errs, "/recipe", "curvature request"), "recipe refused");

    /* not an object */
    static const char *const non_objects[] = {"[]", "3", "\"x\"", "null"};
    for (int i = 0; i < 4; i++) {
        recipe_errors_init(&errs);
        st = parse_text(non_objects[i], false, &req, &errs);
        CHECK(st == CF_EINVAL && errs.count == 1 &&
                  has_error(&errs, "", "must be a JSON object"),
              "%s refused", non_objects[i]);
    }
    recipe_errors_init(&errs);
    CHECK(request_smooth_parse(NULL, false, &req, &errs) == CF_EINVAL &&
              has_error(&errs, "", "not nothing"), "NULL doc");

    /* errs NULL: same status */
    CHECK(parse_text("{\"airfoil\":5}", false, &req, NULL) == CF_EINVAL,
          "errs NULL");
    CHECK(parse_text("{\"airfoil\":{\"coordinates\":" CONTOUR "}}", false,
                     &req, NULL) == CF_OK, "errs NULL ok");
    CHECK(req.airfoil.data.upper.n == 5 && req.airfoil.data.lower.n == 5 &&
              req.recipe.n_steps == 3, "small contour decoded");
    request_smooth_clear(&req);
}

/* Too many points is a limit; with another error it is invalid. */
static void
test_limits(void)
{
    size_t n = AIRFOIL_IO_MAX_POINTS + 1;
    cJSON *doc = cJSON_CreateObject();
    cJSON *af = cJSON_AddObjectToObject(doc, "airfoil");
    cJSON *up = cJSON_AddArrayToObject(af, "upper");
    cJSON *lo = cJSON_AddArrayToObject(af, "lower");
    for (size_t i = 0; i < n; i++) {
        double x = (double)i / (double)(n - 1);
        const double pu[2] = {x, 0.06 * x * (1 - x)};
        cJSON_AddItemToArray(up, cJSON_CreateDoubleArray(pu, 2));
        if (i % 100 == 0) {
            const double pl[2] = {x, -0.04 * x * (1 - x)};
            cJSON_AddItemToArray(lo, cJSON_CreateDoubleArray(pl, 2));
        }
    }
    struct recipe_errors errs;
    struct request_smooth req;
    recipe_errors_init(&errs);
    enum cf_status st = request_smooth_parse(doc, false, &req, &errs);
    CHECK(st == CF_ELIMIT, "too many points: %s", cf_status_str(st));
    CHECK(errs.count == 1 && strncmp(errs.e[0].pointer, "/airfoil/upper",
                                     14) == 0,
          "one error at /airfoil/upper: %s",
          errs.count ? errs.e[0].pointer : "(none)");
    cJSON_AddNumberToObject(doc, "extra", 1);
    recipe_errors_init(&errs);
    st = request_smooth_parse(doc, false, &req, &errs);
    CHECK(st == CF_EINVAL && errs.count == 2, "limit + unknown: %s",
          cf_status_str(st));
    cJSON_Delete(doc);
}

static void
test_pointers(void)
{
    char p[RECIPE_POINTER_SIZE];
    request_pointer_append(p, sizeof p, "/sweep", "/steps/0/epsilon");
    CHECK(strcmp(p, "/sweep/~1steps~10~1epsilon") == 0, "escape: %s", p);
    request_pointer_append(p, sizeof p, "", "a~b");
    CHECK(strcmp(p, "/a~0b") == 0, "tilde: %s", p);
    request_pointer_append(p, sizeof p, NULL, "");
    CHECK(strcmp(p, "/") == 0, "empty token: %s", p);

    /* cut inside a 2-byte character: dropped whole */
    char small[8];
    request_pointer_append(small, sizeof small, "/ab", "c\xc3\xa9\xc3\xa9");
    CHECK(strcmp(small, "/ab/c\xc3\xa9") == 0, "utf-8 cut: %s", small);
    /* an escape that does not fit is not split */
    request_pointer_append(small, sizeof small, "/abc", "d/e");
    CHECK(strcmp(small, "/abc/d") == 0, "escape cut: %s", small);
    /* base longer than the buffer */
    request_pointer_append(small, sizeof small, "/abcdefghij", "k");
    CHECK(strlen(small) == 7 && strncmp(small, "/abcdef", 7) == 0,
          "base cut: %s", small);

    char q[48];
    CHECK(strcmp(request_quote(q, sizeof q, "short"), "short") == 0, "quote");
    char longkey[100];
    memset(longkey, 'k', 99);
    longkey[99] = '\0';
    longkey[39] = (char)0xC3;
    longkey[40] = (char)0xA9;
    request_quote(q, sizeof q, longkey);
    CHECK(strlen(q) == 42 && strcmp(q + 39, "...") == 0, "quote cut: %s", q);
}

int
main(void)
{
    struct airfoil_io_data ref;
    struct cf_error err;
    airfoil_io_init(&ref);
    cf_error_init(&err);
    char *text = slurp(AIRFOIL_FILE);
    CHECK(text != NULL, "read %s", AIRFOIL_FILE);
    CHECK(airfoil_io_load(AIRFOIL_FILE, AIRFOIL_IO_AUTO, &ref, &err) == CF_OK,
          "load: %s", err.msg);
    if (text && ref.upper.n > 0)
        test_valid(&ref, text);
    free(text);
    airfoil_io_clear(&ref);
    test_errors();
    test_limits();
    test_pointers();
    return check_summary("test_request");
}
