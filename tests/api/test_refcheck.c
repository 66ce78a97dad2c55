/*
 * test_refcheck.c - the reference-case runner on files other than the
 * shipped one: a subset of the cases, a case whose reference solution was
 * perturbed (must fail), a case with a wrong n0 (must fail), an unknown
 * kind (skipped), a cdisc reference off at 1e-9 (must fail: rounding-level
 * rule), and malformed files (errors, not crashes).
 */
#include "../check.h"
#include "api/refcheck.h"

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
    cJSON_Delete(all);
    free(text);
    return check_summary("test_refcheck");
}
