/*
 * test_cli.c - the `cfacs` command as a user runs it: the real binary
 * (CFACS_BUILD/cfacs, default build/cfacs) on shipped airfoil files,
 * through a shell; exit codes, the result document, coordinate output and
 * its round trip, the analysis document, the comparison of methods, the
 * reference check, and bad input (exit 2 with the error named on
 * stderr).
 */
#include "../check.h"
#include "api/airfoil_io.h"

#include <cJSON.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

static char bin[256];
static char tmp[128];

/* Runs a shell command line; returns its exit status, stdout (malloc'd,
 * NUL-terminated) in *out and stderr in *errtext. */
static int
run(const char *args, char **out, char **errtext)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "%s %s 2>%s/stderr", bin, args, tmp);
    FILE *p = popen(cmd, "r");
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    size_t got;
    while (p && buf && (got = fread(buf + n, 1, cap - n - 1, p)) > 0) {
        n += got;
        if (cap - n < 4096) {
            cap *= 2;
            buf = realloc(buf, cap);
        }
    }
    if (buf)
        buf[n] = '\0';
    int st = p ? pclose(p) : -1;
    *out = buf;
    char path[160];
    snprintf(path, sizeof path, "%s/stderr", tmp);
    FILE *f = fopen(path, "rb");
    char *e = calloc(1, 65536);
    if (f && e) {
        size_t k = fread(e, 1, 65535, f);
        e[k] = '\0';
    }
    if (f)
        fclose(f);
    *errtext = e;
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static void
check_document(const char *what, const char *text, bool with_steps,
               int n_steps)
{
    cJSON *d = cJSON_Parse(text);
    CHECK(d != NULL, "%s: output is JSON", what);
    if (!d)
        return;
    const char *keys[] = {"airfoil", "curvature", "summary", "warnings"};
    for (size_t k = 0; k < 4; k++)
        CHECK(cJSON_GetObjectItemCaseSensitive(d, keys[k]) != NULL,
              "%s: has %s", what, keys[k]);
    cJSON *steps = cJSON_GetObjectItemCaseSensitive(d, "steps");
    CHECK(with_steps ? cJSON_GetArraySize(steps) == n_steps : steps == NULL,
          "%s: %d steps", what, cJSON_GetArraySize(steps));
    cJSON *coords = cJSON_GetObjectItemCaseSensitive(
        cJSON_GetObjectItemCaseSensitive(d, "airfoil"), "coordinates");
    CHECK(cJSON_GetArraySize(coords) == 205, "%s: 205 coordinates", what);
    cJSON_Delete(d);
}

static void
check_smooth(void)
{
    char *out, *err;
    int rc = run("smooth tests/data/airfoils/sc20714.dat", &out, &err);
    /* the cleanup preset's LE step cannot move sc20714's nose as far as
     * 0.001, which its upper limit accepts: exit 0 (issue 12; exit 1
     * before) */
    CHECK(rc == 0 && err[0] == '\0', "smooth default: exit %d (%s)", rc,
          err);
    check_document("smooth default", out, true, 3);
    free(out);
    free(err);
    rc = run("smooth --step '{\"surface\":\"upper\",\"epsilon\":0.01}' "
             "--step '{\"surface\":\"lower\",\"epsilon\":0.01,"
             "\"segment\":[0.1,0.9]}' tests/data/airfoils/sc20714.dat",
             &out, &err);
    CHECK(rc == 0, "two --step: exit %d (%s)", rc, err);
    check_document("two --step", out, true, 2);
    free(out);
    free(err);
}

/* The value of member key of step k of a result document (borrowed). */
static const cJSON *
step_member(const cJSON *doc, int k, const char *key)
{
    const cJSON *steps = cJSON_GetObjectItemCaseSensitive(doc, "steps");
    return cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(steps, k), key);
}

static bool
is_string(const cJSON *v, const char *s)
{
    return cJSON_IsString(v) && strcmp(v->valuestring, s) == 0;
}

/* Exit semantics (R-RECIPE-012): an upper limit the bounds stop short
 * of is a success, an exact epsilon not reached is exit 1 naming the
 * remedy, and so is a segment without a free point (an outcome, not bad
 * input); the auto preset succeeds and reports its search. */
static void
check_exit_semantics(void)
{
    char *out, *err;
    int rc = run("smooth tests/data/airfoils/sc20714.dat", &out, &err);
    cJSON *d = cJSON_Parse(out);
    CHECK(is_string(step_member(d, 2, "outcome"), "epsilon_too_large") &&
              cJSON_IsTrue(step_member(d, 2, "met")) &&
              is_string(step_member(d, 2, "epsilon_kind"), "limit") &&
              !step_member(d, 2, "remedy"),
          "default: the LE limit met though epsilon_too_large");
    cJSON_Delete(d);
    free(out);
    free(err);
    rc = run("smooth --step '{\"surface\":\"le\",\"epsilon\":0.001}' "
             "tests/data/airfoils/sc20714.dat",
             &out, &err);
    d = cJSON_Parse(out);
    CHECK(rc == 1 && strstr(err, "step 1: le step") &&
              strstr(err, "{\"max\": 0.001}"),
          "exact LE epsilon not reached: exit %d, stderr '%s'", rc, err);
    CHECK(cJSON_IsFalse(step_member(d, 0, "met")) &&
              cJSON_IsString(step_member(d, 0, "remedy")),
          "exact LE epsilon: met false with a remedy");
    cJSON_Delete(d);
    free(out);
    free(err);
    rc = run("smooth --step '{\"surface\":\"upper\",\"epsilon\":0.01,"
             "\"segment\":[0.5,0.505]}' tests/data/airfoils/sc20714.dat",
             &out, &err);
    d = cJSON_Parse(out);
    CHECK(rc == 1 && strstr(err, "widen \"segment\""),
          "no free point: exit %d (was 2), stderr '%s'", rc, err);
    CHECK(is_string(step_member(d, 0, "outcome"), "no_free_point"),
          "no free point: the outcome");
    cJSON_Delete(d);
    free(out);
    free(err);
    rc = run("smooth --step '{\"surface\":\"upper\",\"epsilon\":"
             "{\"max\":0.01},\"segment\":[0.5,0.505]}' "
             "tests/data/airfoils/sc20714.dat",
             &out, &err);
    CHECK(rc == 0, "no free point under a limit: exit %d (%s)", rc, err);
    free(out);
    free(err);
    rc = run("smooth --preset auto tests/data/airfoils/du84132v.dat", &out,
             &err);
    d = cJSON_Parse(out);
    const cJSON *t = step_member(d, 0, "target");
    CHECK(rc == 0 && is_string(cJSON_GetObjectItemCaseSensitive(t, "outcome"),
                               "target_met"),
          "auto on du84132v: exit %d, %s", rc, err);
    CHECK(cJSON_GetArraySize(
              cJSON_GetObjectItemCaseSensitive(t, "evaluations")) >= 2 &&
              cJSON_IsNumber(step_member(d, 0, "curvature_extrema_after")) &&
              step_member(d, 0, "curvature_extrema_after")->valueint <= 6,
          "auto on du84132v: evaluations and at most 6 extrema");
    cJSON_Delete(d);
    free(out);
    free(err);
}

/* A target in compare: CFACS's search chooses the epsilon every method
 * runs at, the same one `smooth` chooses for the same step; a method
 * that does not reach its epsilon is named on stderr with exit 1. */
/* A target the jump bounds stop short of (s1223's upper surface between
 * 0.3 and 0.6 chord keeps four extrema however large epsilon): exit 1
 * naming the bounds, or with
 * "accept_bounds" (the auto preset's choice) a success that still says
 * target_unreachable and at_bounds. */
static void
check_target_at_bounds(void)
{
    char *out, *err;
    int rc = run("smooth --step '{\"surface\":\"upper\",\"segment\":[0.3,0.6],"
                 "\"target\":{\"max_extrema\":0},\"epsilon\":{\"min\":20,"
                 "\"max\":90}}' "
                 "tests/data/airfoils/s1223.dat",
                 &out, &err);
    CHECK(rc == 1 && strstr(err, "jump bounds"),
          "target at the bounds: exit %d, '%s'", rc, err);
    free(out);
    free(err);
    rc = run("smooth --step '{\"surface\":\"upper\",\"segment\":[0.3,0.6],"
             "\"target\":{\"max_extrema\":0,\"accept_bounds\":true},\"epsilon\":"
             "{\"min\":20,\"max\":90}}' tests/data/airfoils/s1223.dat",
             &out, &err);
    cJSON *d = cJSON_Parse(out);
    const cJSON *t = step_member(d, 0, "target");
    CHECK(rc == 0 &&
              is_string(cJSON_GetObjectItemCaseSensitive(t, "outcome"),
                        "target_unreachable") &&
              cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(t, "at_bounds")) &&
              cJSON_IsTrue(step_member(d, 0, "met")),
          "accept_bounds: exit %d (%s)", rc, err);
    cJSON_Delete(d);
    free(out);
    free(err);
}

static void
check_compare_target(void)
{
    char *out, *err, *out2, *err2;
    int rc = run("compare --step '{\"surface\":\"upper\",\"target\":"
                 "{\"max_extrema\":6},\"epsilon\":{\"min\":0.001,"
                 "\"max\":0.25}}' tests/data/airfoils/du84132v.dat",
                 &out, &err);
    int rc2 = run("smooth --step '{\"surface\":\"upper\",\"target\":"
                  "{\"max_extrema\":6},\"epsilon\":{\"min\":0.001,"
                  "\"max\":0.25}}' tests/data/airfoils/du84132v.dat",
                  &out2, &err2);
    cJSON *c = cJSON_Parse(out), *d = cJSON_Parse(out2);
    const cJSON *ce = cJSON_GetObjectItemCaseSensitive(
        cJSON_GetObjectItemCaseSensitive(c, "search"), "epsilon");
    const cJSON *de = cJSON_GetObjectItemCaseSensitive(
        step_member(d, 0, "target"), "epsilon");
    CHECK(rc == 0 && rc2 == 0 && cJSON_IsNumber(ce) && cJSON_IsNumber(de) &&
              ce->valuedouble == de->valuedouble,
          "compare and smooth choose the same epsilon: exit %d/%d (%s%s)", rc,
          rc2, err, err2);
    cJSON_Delete(c);
    cJSON_Delete(d);
    free(out);
    free(err);
    free(out2);
    free(err2);
    rc = run("compare --step '{\"surface\":\"upper\",\"epsilon\":5}' "
             "--methods cfacs tests/data/airfoils/s1223.dat",
             &out, &err);
    CHECK(rc == 1 && strstr(err, "cfacs did not reach epsilon 5") &&
              strstr(err, "smaller epsilon"),
          "compare, not reached: exit %d, stderr '%s'", rc, err);
    free(out);
    free(err);
}

static void
check_selig_round_trip(void)
{
    char args[512], *out, *err;
    snprintf(args, sizeof args,
             "smooth --preset cleanup --format selig -o %s/out.dat --report "
             "%s/report.json tests/data/airfoils/sc20714.dat",
             tmp, tmp);
    int rc = run(args, &out, &err);
    CHECK(rc == 0 || rc == 1, "selig output: exit %d (%s)", rc, err);
    char path[200];
    snprintf(path, sizeof path, "%s/out.dat", tmp);
    struct airfoil_io_data af;
    airfoil_io_init(&af);
    struct cf_error e;
    cf_error_init(&e);
    CHECK(airfoil_io_load(path, AIRFOIL_IO_AUTO, &af, &e) == CF_OK,
          "written file reads back: %s", e.msg);
    /* the coordinates equal the report's, bit for bit */
    snprintf(path, sizeof path, "%s/report.json", tmp);
    FILE *f = fopen(path, "rb");
    char *rep = calloc(1, 1 << 20);
    size_t n = f ? fread(rep, 1, (1 << 20) - 1, f) : 0;
    if (f)
        fclose(f);
    cJSON *d = n ? cJSON_Parse(rep) : NULL;
    cJSON *up = cJSON_GetObjectItemCaseSensitive(
        cJSON_GetObjectItemCaseSensitive(d, "airfoil"), "upper");
    int same = 0, total = cJSON_GetArraySize(up);
    for (int i = 0; i < total && i < (int)af.upper.n; i++) {
        cJSON *pt = cJSON_GetArrayItem(up, i);
        same += cJSON_GetArrayItem(pt, 0)->valuedouble == af.upper.x[i] &&
                cJSON_GetArrayItem(pt, 1)->valuedouble == af.upper.y[i];
    }
    CHECK(total == 103 && same == total && af.upper.n == 103,
          "selig output = report (%d of %d)", same, total);
    cJSON_Delete(d);
    free(rep);
    airfoil_io_clear(&af);
    free(out);
    free(err);
    /* rounding to few decimals brings the roughness back: warned */
    snprintf(args, sizeof args,
             "smooth --format lednicer --decimals 3 -o %s/r.dat "
             "tests/data/airfoils/sc20714.dat",
             tmp);
    rc = run(args, &out, &err);
    CHECK((rc == 0 || rc == 1) && strstr(err, "decimals"),
          "rounding warning: %s", err);
    free(out);
    free(err);
}

static void
check_curvature_and_check(void)
{
    char *out, *err;
    int rc = run("curvature tests/data/airfoils/sc20714.dat", &out, &err);
    CHECK(rc == 0, "curvature: exit %d (%s)", rc, err);
    check_document("curvature", out, false, 0);
    free(out);
    free(err);
    rc = run("check tests/data/reference/cases.json", &out, &err);
    CHECK(rc == 0 && strstr(out, "7 passed, 0 failed") &&
              !strstr(out, "skipped"),
          "check: exit %d: %s", rc, out);
    free(out);
    free(err);
    rc = run("smooth --help", &out, &err);
    CHECK(rc == 0 && strstr(out, "usage: cfacs smooth"), "--help");
    free(out);
    free(err);
}

static void
check_json_input(void)
{
    char path[200], args[300], *out, *err;
    snprintf(path, sizeof path, "%s/af.json", tmp);
    FILE *f = fopen(path, "wb");
    if (f) {
        fputs("{\"name\": \"wedge-like test\", \"upper\": [[0,0],[0.01,0.02],"
              "[0.1,0.05],[0.3,0.07],[0.5,0.065],[0.7,0.05],[0.9,0.02],"
              "[1,0.002]], \"lower\": [[0,0],[0.01,-0.015],[0.1,-0.04],"
              "[0.3,-0.05],[0.5,-0.045],[0.7,-0.03],[0.9,-0.01],"
              "[1,-0.002]]}",
              f);
        fclose(f);
    }
    snprintf(args, sizeof args,
             "smooth --step '{\"surface\":\"upper\",\"epsilon\":0.05}' %s",
             path);
    int rc = run(args, &out, &err);
    CHECK(rc == 0 || rc == 1, "JSON input: exit %d (%s)", rc, err);
    cJSON *d = cJSON_Parse(out);
    CHECK(d && cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(
                   cJSON_GetObjectItemCaseSensitive(d, "airfoil"), "upper")) ==
                   8,
          "JSON input document");
    cJSON_Delete(d);
    free(out);
    free(err);
}

/* Bad input: exit 2, and stderr names the problem. */
static void
check_bad(const char *args, const char *needle)
{
    char *out, *err;
    int rc = run(args, &out, &err);
    CHECK(rc == 2 && strstr(err, needle), "'%s': exit %d, stderr: %s", args,
          rc, err);
    free(out);
    free(err);
}

/* `cfacs compare`: the document, --methods, a --request body with and
 * without INPUT, and the help. */
static void
check_compare(void)
{
    char *out = NULL, *err = NULL, args[1024];
    int rc = run("compare --step '{\"surface\":\"lower\",\"epsilon\":0.01}' "
                 "--methods smoothing_spline,cfacs "
                 "tests/data/airfoils/sc20714.dat",
                 &out, &err);
    cJSON *doc = out ? cJSON_Parse(out) : NULL;
    const cJSON *ms = cJSON_GetObjectItemCaseSensitive(doc, "methods");
    const cJSON *m0 = cJSON_GetObjectItemCaseSensitive(
        cJSON_GetArrayItem(ms, 0), "method");
    CHECK(rc == 0 && cJSON_GetArraySize(ms) == 2 && cJSON_IsString(m0) &&
              strcmp(m0->valuestring, "smoothing_spline") == 0,
          "compare --methods: exit %d, stderr %s", rc, err ? err : "");
    cJSON_Delete(doc);
    free(out);
    free(err);
    /* a request body on disk, its airfoil taken from INPUT */
    snprintf(args, sizeof args, "%s/req.json", tmp);
    FILE *f = fopen(args, "w");
    if (f) {
        fputs("{\"step\":{\"surface\":\"upper\",\"epsilon\":0.02,"
              "\"segment\":[0.04,0.5]},\"methods\":[\"cdisc\"]}\n", f);
        fclose(f);
    }
    snprintf(args, sizeof args,
             "compare --request %s/req.json -o %s/cmp.json "
             "tests/data/airfoils/sc20714.dat", tmp, tmp);
    rc = run(args, &out, &err);
    CHECK(rc == 0 && out && out[0] == '\0',
          "compare --request -o: exit %d %s", rc, err ? err : "");
    free(out);
    free(err);
    /* the same body without INPUT lacks the airfoil */
    snprintf(args, sizeof args, "compare --request %s/req.json", tmp);
    rc = run(args, &out, &err);
    CHECK(rc == 2 && err && strstr(err, "/airfoil"), "no airfoil: exit %d %s",
          rc, err ? err : "");
    free(out);
    free(err);
    rc = run("compare --help", &out, &err);
    CHECK(rc == 0 && out && strstr(out, "usage: cfacs compare"), "help %d",
          rc);
    free(out);
    free(err);
}

int
main(void)
{
    const char *build = getenv("CFACS_BUILD");
    snprintf(bin, sizeof bin, "%s/cfacs", build ? build : "build");
    snprintf(tmp, sizeof tmp, "/tmp/cfacs-cli-test-%d", (int)getpid());
    char mk[200];
    snprintf(mk, sizeof mk, "mkdir -p %s", tmp);
    if (system(mk) != 0)
        return 3;
    check_smooth();
    check_exit_semantics();
    check_compare_target();
    check_target_at_bounds();
    check_selig_round_trip();
    check_curvature_and_check();
    check_json_input();
    check_compare();
    check_bad("compare --step '{\"surface\":\"le\",\"epsilon\":0.01}' "
              "tests/data/airfoils/sc20714.dat",
              "/step/surface");
    check_bad("compare --step '{\"surface\":\"upper\",\"epsilon\":0.01}' "
              "--methods cfacs,magic tests/data/airfoils/sc20714.dat",
              "/methods/1");
    check_bad("compare tests/data/airfoils/sc20714.dat", "exactly one of");
    check_bad("smooth no/such/file.dat", "cannot open");
    check_bad("smooth --step '{\"surface\":\"upper\"}' "
              "tests/data/airfoils/sc20714.dat",
              "/steps/0/epsilon");
    check_bad("smooth --format xyz tests/data/airfoils/sc20714.dat",
              "--format");
    check_bad("smooth --decimals 3 tests/data/airfoils/sc20714.dat",
              "--decimals");
    check_bad("smooth --preset nope tests/data/airfoils/sc20714.dat", "nope");
    check_bad("smooth --step '{\"surface\":\"upper\",\"epsilon\":-1}' "
              "tests/data/airfoils/sc20714.dat",
              "/steps/0/epsilon");
    check_bad("smooth tests/data/airfoils/MANIFEST.md", "line");
    check_bad("smooth", "no INPUT");
    check_bad("frobnicate", "unknown command");
    char rm[200];
    snprintf(rm, sizeof rm, "rm -rf %s", tmp);
    if (system(rm) != 0)
        return 3;
    return check_summary("test_cli");
}
