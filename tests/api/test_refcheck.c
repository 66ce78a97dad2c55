/*
 * test_refcheck.c - the reference-case runner on files other than the
 * shipped one: a subset of the cases, a case whose reference solution was
 * perturbed (must fail), a case with a wrong n0 (must fail), an unknown
 * kind (skipped), a cdisc reference off at 1e-9 (must fail: rounding-level
 * rule), malformed files (errors, not crashes), and thickness cases of
 * a single surface (thickness_x held at the nearest point, which needs
 * no other surface: the answer of a two-surface step).
 */
#include "../check.h"
#include "api/refcheck.h"
#include "core/smoother.h"

#include <cJSON.h>
#include <stdlib.h>
#include <string.h>

static char *
slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long sz = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *buf = malloc((size_t)sz + 1);
    if (buf && fread(buf, 1, (size_t)sz, f) != (size_t)sz) {
        free(buf);
        buf = NULL;
    }
    fclose(f);
    if (buf)
        buf[sz] = '\0';
    *len = (size_t)sz;
    return buf;
}

/* Runs the cases of a JSON array; returns the results (count in *n). */
static struct refcheck_result *
run(cJSON *arr, int *n)
{
    char *text = cJSON_PrintUnformatted(arr);
    struct refcheck_result *res = NULL;
    struct cf_error err;
    cf_error_init(&err);
    enum cf_status st = refcheck_run(text, strlen(text), &res, n, &err);
    CHECK(st == CF_OK, "refcheck_run: %s", err.msg);
    free(text);
    return res;
}

/* A number array of item key of c, copied into a new malloc'd array. */
static double *
numbers(const cJSON *c, const char *key, int *n)
{
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(c, key);
    *n = cJSON_GetArraySize(a);
    double *v = malloc(sizeof(double) * (size_t)(*n > 0 ? *n : 1));
    int i = 0;
    const cJSON *it;
    cJSON_ArrayForEach(it, a)
    {
        if (v)
            v[i++] = it->valuedouble;
    }
    return v;
}

/* Issue 12: a cfacs_surface case with thickness_x and no other surface
 * runs (it used to fail with "lower surface: no coordinates"), and its
 * answer is the two-surface step's with a real other surface, whatever
 * that surface is: the station's nearest point is held, and nothing else
 * of the other surface matters. */
static void
test_thickness_case(const cJSON *all)
{
    const cJSON *c = NULL, *it;
    cJSON_ArrayForEach(it, all)
    {
        const cJSON *in = cJSON_GetObjectItemCaseSensitive(it, "input");
        if (!c && cJSON_IsString(in) &&
            strcmp(in->valuestring, "sc20714_upper") == 0)
            c = it;
    }
    CHECK(c != NULL, "the sc20714 upper case");
    if (!c)
        return;
    int n = 0, ny = 0;
    double *x = numbers(c, "x", &n), *y = numbers(c, "y", &ny);
    double *other = malloc(sizeof(double) * (size_t)n);
    double *v = malloc(sizeof(double) * (size_t)n);
    struct cf_error err;
    cf_error_init(&err);
    cf_smoother *sm = cf_smoother_create(n, &err);
    CHECK(x && y && other && v && sm && n == ny && n > 10, "set-up: %s",
          err.msg);
    if (!(x && y && other && v && sm && n == ny && n > 10))
        goto done;
    /* a real, different lower surface: thinner, sharing the LE */
    for (int i = 0; i < n; i++)
        other[i] = y[0] - 0.37 * (y[i] - y[0]) - 0.01 * x[i] * (1 - x[i]);
    struct cf_airfoil af = {n, x, y, n, x, other};
    struct cf_surface_settings s;
    struct cf_step_info info;
    cf_surface_settings_default(&s);
    s.surface = CF_UPPER;
    s.epsilon = 0.001;
    s.n_stations = 1;
    s.stations[0] = 0.4;
    CHECK(cf_smoother_surface(sm, &af, &s, v, &info, &err) == CF_OK,
          "two-surface step: %s", err.msg);
    int idx = info.station_index[0] - 1;
    CHECK(idx > 0 && idx < n && v[idx] == y[idx],
          "the nearest point %d is held", idx + 1);
    cJSON *arr = cJSON_CreateArray();
    cJSON *cs = cJSON_Duplicate(c, 1);
    cJSON *opt = cJSON_GetObjectItemCaseSensitive(cs, "options");
    cJSON_AddItemToObject(opt, "thickness_x", cJSON_CreateNumber(0.4));
    cJSON_ReplaceItemInObjectCaseSensitive(cs, "ybar",
                                           cJSON_CreateDoubleArray(v, n));
    cJSON_AddItemToArray(arr, cs);
    int count = 0;
    struct refcheck_result *res = run(arr, &count);
    CHECK(res && count == 1 && res[0].ok && res[0].max_dev_rel <= 1e-9 &&
              strstr(res[0].note, "core error") == NULL,
          "single-surface thickness case: ok %d, dev %g, note '%s'",
          res && count ? res[0].ok : -1, res && count ? res[0].max_dev_rel : -1,
          res && count ? res[0].note : "");
    refcheck_free(res);
    cJSON_Delete(arr);
done:
    cf_smoother_destroy(sm);
    free(x);
    free(y);
    free(other);
    free(v);
}

int
main(void)
{
    size_t len = 0;
    char *text = slurp("tests/data/reference/cases.json", &len);
    cJSON *all = text ? cJSON_ParseWithLength(text, len) : NULL;
    CHECK(all && cJSON_IsArray(all), "shipped cases parse");
    if (!all)
        return check_summary("test_refcheck");
    /* a file with two of the cases, in another order */
    cJSON *sub = cJSON_CreateArray();
    cJSON_AddItemToArray(sub, cJSON_Duplicate(cJSON_GetArrayItem(all, 6), 1));
    cJSON_AddItemToArray(sub, cJSON_Duplicate(cJSON_GetArrayItem(all, 3), 1));
    int n = 0;
    struct refcheck_result *res = run(sub, &n);
    CHECK(n == 2 && res && res[0].ok && res[1].ok &&
              strcmp(res[0].kind, "le_section") == 0,
          "subset runs and agrees");
    refcheck_free(res);
    /* a perturbed reference solution must fail */
    cJSON *bad = cJSON_CreateArray();
    cJSON *c = cJSON_Duplicate(cJSON_GetArrayItem(all, 2), 1);
    cJSON *ybar = cJSON_GetObjectItemCaseSensitive(c, "ybar");
    cJSON *item = cJSON_GetArrayItem(ybar, 50);
    cJSON_SetNumberValue(item, item->valuedouble + 1e-5);
    cJSON_AddItemToArray(bad, c);
    /* a wrong n0 must fail */
    cJSON *c2 = cJSON_Duplicate(cJSON_GetArrayItem(all, 3), 1);
    cJSON_ReplaceItemInObjectCaseSensitive(c2, "n0", cJSON_CreateNumber(40));
    cJSON_AddItemToArray(bad, c2);
    /* an unknown kind is skipped */
    cJSON *c3 = cJSON_Duplicate(cJSON_GetArrayItem(all, 0), 1);
    cJSON_ReplaceItemInObjectCaseSensitive(c3, "kind",
                                           cJSON_CreateString("future"));
    cJSON_AddItemToArray(bad, c3);
    /* cdisc is judged at rounding level: 1e-9 of the change fails it */
    cJSON *c5 = cJSON_Duplicate(cJSON_GetArrayItem(all, 5), 1);
    cJSON *yb5 = cJSON_GetObjectItemCaseSensitive(c5, "ybar");
    cJSON *it5 = cJSON_GetArrayItem(yb5, 50);
    cJSON_SetNumberValue(it5, it5->valuedouble + 1e-9);
    cJSON_AddItemToArray(bad, c5);
    /* a case without data fails with a note, the file still runs */
    cJSON *c4 = cJSON_CreateObject();
    cJSON_AddStringToObject(c4, "kind", "cfacs_surface");
    cJSON_AddItemToArray(bad, c4);
    res = run(bad, &n);
    CHECK(n == 5 && res, "five results");
    if (res && n == 5) {
        CHECK(!res[0].ok && res[0].max_dev_rel > 1e-4,
              "perturbed reference detected (%.3g)", res[0].max_dev_rel);
        CHECK(!res[1].ok && strstr(res[1].note, "n0"),
              "wrong n0 detected: %s", res[1].note);
        CHECK(res[2].skipped, "unknown kind skipped");
        CHECK(!res[3].ok && strcmp(res[3].kind, "cdisc") == 0 &&
                  res[3].max_dev_rel > 1e-9 && res[3].max_dev_rel < 1e-4,
              "cdisc off by 1e-9 detected (%.3g)", res[3].max_dev_rel);
        CHECK(!res[4].ok && !res[4].skipped && res[4].note[0],
              "empty case fails with a note: %s", res[4].note);
    }
    refcheck_free(res);
    /* malformed files */
    struct cf_error err;
    int cnt;
    struct refcheck_result *r2 = NULL;
    CHECK(refcheck_run("[{", 2, &r2, &cnt, &err) == CF_EPARSE, "bad JSON");
    CHECK(refcheck_run("{}", 2, &r2, &cnt, &err) == CF_EPARSE,
          "not an array: %s", err.msg);
    cJSON_Delete(sub);
    cJSON_Delete(bad);
    test_thickness_case(all);
    cJSON_Delete(all);
    free(text);
    return check_summary("test_refcheck");
}
