/*
 * test_openapi.c - keeps openapi.yaml in sync with the result document
 * and the comparison document.
 *
 * Runs the real command line (`$CFACS_BUILD/cfacs smooth ...` with CFACS
 * and baseline recipes, the analysis `cfacs curvature ...`, and `cfacs
 * compare ...`), parses its stdout with cJSON and walks each document
 * against the result schemas of openapi.yaml, read as plain
 * text: a tiny line reader takes, for each schema named in
 * result_schemas[], the keys of its `properties:` block (schema names at
 * indent 4, their keywords at 6, property names at 8, as the file's
 * header asks) with each property's `type:` and `$ref`. Checks:
 *   - every member of every object in the output is a property of the
 *     schema for that object (nested objects reached through the $ref of
 *     their property) and appears in the file as a `<indent><name>:` line;
 *   - its JSON type is allowed by the property's `type:`;
 *   - every property of every listed schema occurs in some output, and
 *     every listed schema is reached;
 *   - the LE-only members (k1_lower, ...) occur exactly in "le" steps, and
 *     the analysis document has no "steps".
 * Run from the repository root. No YAML library: the reader relies only
 * on the indentation rule above.
 */
#include "tests/check.h"

#include <cJSON.h>
#include <ctype.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#define SPEC_PATH "openapi.yaml"
#define AIRFOIL "tests/data/airfoils/sc20714.dat"
#define NAME_SIZE 64
#define MAX_PROPS 64
#define MAX_LINES 4096
#define OUTPUT_MAX ((size_t)64 << 20)

/* The schemas that describe the result document (api/document.c). */
static const char *const result_schemas[] = {
    "ResultDocument", "ResultAirfoil",    "Transform", "Step",
    "ThicknessStation", "N0Try",          "Curvature", "SurfaceCurvature",
    "Summary",        "GeometrySummary",  "CdiscStep", "CdiscScale",
    "GoalSearch",     "GoalEvaluation",   "EpsilonRange", "RecipeTarget",
    /* the comparison document (api/compare_doc.c) */
    "CompareDocument", "CompareAirfoil",  "CompareStep", "CompareStations",
    "CompareCdisc",   "CompareRegion",    "CompareMethod", "CompareGeometry",
    "CompareBias",    "CompareExtrema",   "CompareBlend",
    "CompareStationChange", "CompareMaxThickness",
};
#define N_SCHEMAS ((int)(sizeof result_schemas / sizeof result_schemas[0]))

/* Members written only for LE steps. */
static const char *const le_only[] = {"k1_lower", "k2_lower", "k1_upper",
                                      "k2_upper"};

struct prop {
    char name[NAME_SIZE]; /* property key */
    char type[NAME_SIZE]; /* value of its `type:` line, "" if none */
    char ref[NAME_SIZE];  /* schema name of its first $ref, "" if none */
    int seen;             /* times it occurred in the outputs */
};

struct schema {
    const char *name;
    bool found;   /* present in the file */
    int visited;  /* objects of the outputs checked against it */
    int n_props;
    struct prop props[MAX_PROPS];
};

static struct schema schemas[N_SCHEMAS];
static char *spec_text;
static char *lines[MAX_LINES];
static int n_lines;

/* ---------------------------------------------------------- the file */

static char *
slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    char *buf = NULL;
    size_t len = 0, cap = 0, got;

    if (!f)
        return NULL;
    do {
        if (cap - len < 4096) {
            char *nb = realloc(buf, cap ? 2 * cap : 65536);
            if (!nb) {
                free(buf);
                fclose(f);
                return NULL;
            }
            buf = nb;
            cap = cap ? 2 * cap : 65536;
        }
        got = fread(buf + len, 1, cap - len - 1, f);
        len += got;
    } while (got > 0);
    fclose(f);
    buf[len] = '\0';
    return buf;
}

static int
indent_of(const char *s)
{
    int n = 0;
    while (s[n] == ' ')
        n++;
    return n;
}

/* Blank and comment-only lines do not end blocks. */
static bool
is_blank(const char *s)
{
    s += indent_of(s);
    return *s == '\0' || *s == '#';
}

/* If line is `<indent spaces><key>:` followed by nothing or a space,
 * copies key into out and returns true. */
static bool
key_at(const char *line, int indent, char out[NAME_SIZE])
{
    const char *s = line + indent;
    size_t n = 0;

    if (indent_of(line) != indent)
        return false;
    while (s[n] && s[n] != ':' && s[n] != ' ')
        n++;
    if (n == 0 || n >= NAME_SIZE || s[n] != ':' ||
        (s[n + 1] != '\0' && s[n + 1] != ' '))
        return false;
    memcpy(out, s, n);
    out[n] = '\0';
    return true;
}

/* Whether any line of the file is `<some indent><name>:`. */
static bool
file_has_key(const char *name)
{
    char k[NAME_SIZE];
    for (int i = 0; i < n_lines; i++)
        if (key_at(lines[i], indent_of(lines[i]), k) && strcmp(k, name) == 0)
            return true;
    return false;
}

/* The value after `key:` on line (trimmed), or NULL. */
static const char *
value_of(const char *line, const char *key)
{
    const char *s = line + indent_of(line);
    size_t n = strlen(key);
    if (strncmp(s, key, n) != 0 || s[n] != ':')
        return NULL;
    s += n + 1;
    while (*s == ' ')
        s++;
    return s;
}

/* Reads the properties of the schema starting at line `at` (indent 4). */
static void
read_schema(struct schema *sc, int at)
{
    int i = at + 1, end;
    char k[NAME_SIZE];

    for (end = i; end < n_lines; end++)
        if (!is_blank(lines[end]) && indent_of(lines[end]) <= 4)
            break;
    for (; i < end; i++)
        if (key_at(lines[i], 6, k) && strcmp(k, "properties") == 0)
            break;
    for (i++; i < end; i++) {
        if (is_blank(lines[i]))
            continue;
        if (indent_of(lines[i]) <= 6)
            break;
        if (!key_at(lines[i], 8, k))
            continue;
        CHECK(sc->n_props < MAX_PROPS, "%s: too many properties", sc->name);
        if (sc->n_props >= MAX_PROPS)
            return;
        struct prop *p = &sc->props[sc->n_props++];
        memset(p, 0, sizeof *p);
        snprintf(p->name, sizeof p->name, "%s", k);
        for (int j = i + 1; j < end; j++) {
            if (is_blank(lines[j]))
                continue;
            if (indent_of(lines[j]) <= 8)
                break;
            const char *v = value_of(lines[j], "type");
            if (v && indent_of(lines[j]) == 10 && !p->type[0])
                snprintf(p->type, sizeof p->type, "%s", v);
            v = value_of(lines[j], "$ref");
            const char *pre = "'#/components/schemas/";
            if (v && !p->ref[0] && strncmp(v, pre, strlen(pre)) == 0) {
                v += strlen(pre);
                size_t n = strcspn(v, "'");
                if (n < sizeof p->ref) {
                    memcpy(p->ref, v, n);
                    p->ref[n] = '\0';
                }
            }
        }
    }
}

static bool
read_spec(void)
{
    char k[NAME_SIZE];
    int comp = -1, sch = -1;

    spec_text = slurp(SPEC_PATH);
    CHECK(spec_text != NULL, "cannot read %s (run from the repo root)",
          SPEC_PATH);
    if (!spec_text)
        return false;
    for (char *s = spec_text; s && *s && n_lines < MAX_LINES;) {
        char *nl = strchr(s, '\n');
        lines[n_lines++] = s;
        if (nl) {
            *nl = '\0';
            if (nl > s && nl[-1] == '\r')
                nl[-1] = '\0';
        }
        s = nl ? nl + 1 : NULL;
    }
    CHECK(n_lines < MAX_LINES, "%s has too many lines", SPEC_PATH);

    bool has_openapi = false, has_paths = false, has_dialect = false;
    for (int i = 0; i < n_lines; i++) {
        has_openapi |= strcmp(lines[i], "openapi: 3.1.0") == 0;
        has_paths |= key_at(lines[i], 0, k) && strcmp(k, "paths") == 0;
        has_dialect |= strcmp(lines[i], "jsonSchemaDialect: "
                                        "https://json-schema.org/draft/"
                                        "2020-12/schema") == 0;
        if (comp < 0 && key_at(lines[i], 0, k) && strcmp(k, "components") == 0)
            comp = i;
        if (comp >= 0 && sch < 0 && key_at(lines[i], 2, k) &&
            strcmp(k, "schemas") == 0)
            sch = i;
    }
    CHECK(has_openapi, "%s", "no line 'openapi: 3.1.0'");
    CHECK(has_paths, "%s", "no top-level 'paths:' key");
    CHECK(has_dialect, "%s", "no 2020-12 jsonSchemaDialect line");
    CHECK(sch >= 0, "%s", "no components/schemas block");
    if (sch < 0)
        return false;
    for (int s = 0; s < N_SCHEMAS; s++)
        schemas[s].name = result_schemas[s];
    for (int i = sch + 1; i < n_lines; i++) {
        if (is_blank(lines[i]))
            continue;
        if (indent_of(lines[i]) <= 2)
            break;
        if (!key_at(lines[i], 4, k))
            continue;
        for (int s = 0; s < N_SCHEMAS; s++)
            if (strcmp(k, schemas[s].name) == 0) {
                CHECK(!schemas[s].found, "schema %s defined twice", k);
                schemas[s].found = true;
                read_schema(&schemas[s], i);
            }
    }
    for (int s = 0; s < N_SCHEMAS; s++) {
        CHECK(schemas[s].found, "schema %s missing from %s", schemas[s].name,
              SPEC_PATH);
        CHECK(!schemas[s].found || schemas[s].n_props > 0,
              "schema %s has no properties block", schemas[s].name);
    }
    return true;
}

static struct schema *
find_schema(const char *name)
{
    for (int s = 0; s < N_SCHEMAS; s++)
        if (strcmp(schemas[s].name, name) == 0)
            return &schemas[s];
    return NULL;
}

static struct prop *
find_prop(struct schema *sc, const char *name)
{
    for (int k = 0; k < sc->n_props; k++)
        if (strcmp(sc->props[k].name, name) == 0)
            return &sc->props[k];
    return NULL;
}

/* ------------------------------------------------------ the documents */

/* Whether `type` (a YAML scalar or flow list, "" meaning a $ref object)
 * names the word, as a whole word. */
static bool
type_has(const char *type, const char *word)
{
    size_t n = strlen(word);
    for (const char *s = strstr(type, word); s; s = strstr(s + 1, word))
        if ((s == type || !isalnum((unsigned char)s[-1])) &&
            !isalnum((unsigned char)s[n]))
            return true;
    return false;
}

/* Whether value v fits the property's declared type. */
static bool
type_ok(const struct prop *p, const cJSON *v)
{
    const char *t = p->type;
    if (!t[0])
        return cJSON_IsObject(v) && p->ref[0];
    if (cJSON_IsNull(v))
        return type_has(t, "null");
    if (cJSON_IsBool(v))
        return type_has(t, "boolean");
    if (cJSON_IsString(v))
        return type_has(t, "string");
    if (cJSON_IsArray(v))
        return type_has(t, "array");
    if (cJSON_IsObject(v))
        return type_has(t, "object");
    if (cJSON_IsNumber(v))
        return type_has(t, "number") ||
               (type_has(t, "integer") && isfinite(v->valuedouble) &&
                floor(v->valuedouble) == v->valuedouble);
    return false;
}

static void check_object(const cJSON *obj, struct schema *sc,
                         const char *path);

/* Objects inside the array v (at any depth) are checked against the
 * schema named ref. */
static void
check_array(const cJSON *v, const char *ref, const char *path)
{
    char p[256];
    int i = 0;
    for (const cJSON *e = v->child; e; e = e->next, i++) {
        snprintf(p, sizeof p, "%s/%d", path, i);
        if (cJSON_IsArray(e)) {
            check_array(e, ref, p);
        } else if (cJSON_IsObject(e)) {
            struct schema *sub = ref[0] ? find_schema(ref) : NULL;
            CHECK(sub != NULL, "object at %s: its property has no $ref to a "
                  "listed result schema (ref '%s')", p, ref);
            if (sub)
                check_object(e, sub, p);
        }
    }
}

static void
check_object(const cJSON *obj, struct schema *sc, const char *path)
{
    char p[256];
    sc->visited++;
    for (const cJSON *m = obj->child; m; m = m->next) {
        const char *key = m->string ? m->string : "";
        snprintf(p, sizeof p, "%s/%s", path, key);
        CHECK(file_has_key(key), "member %s: no '%s:' line in %s", p, key,
              SPEC_PATH);
        struct prop *pr = find_prop(sc, key);
        CHECK(pr != NULL, "member %s is not a property of schema %s", p,
              sc->name);
        if (!pr)
            continue;
        pr->seen++;
        if (!type_ok(pr, m)) /* one check per property, not per value */
            CHECK(false, "member %s: value does not fit type '%s' of %s.%s",
                  p, pr->type, sc->name, key);
        if (cJSON_IsObject(m)) {
            struct schema *sub = pr->ref[0] ? find_schema(pr->ref) : NULL;
            CHECK(sub != NULL, "object %s: %s.%s has no $ref to a listed "
                  "result schema", p, sc->name, key);
            if (sub)
                check_object(m, sub, p);
        } else if (cJSON_IsArray(m)) {
            check_array(m, pr->ref, p);
        }
    }
}

/* Runs cmd, returns its stdout (malloc'd) and exit status. */
static char *
run(const char *cmd, int *status)
{
    FILE *f = popen(cmd, "r");
    char *buf = NULL;
    size_t len = 0, cap = 0, got;

    *status = -1;
    if (!f)
        return NULL;
    do {
        if (cap - len < 65536) {
            size_t nc = cap ? 2 * cap : 1 << 20;
            char *nb = nc <= OUTPUT_MAX ? realloc(buf, nc) : NULL;
            if (!nb) {
                free(buf);
                pclose(f);
                return NULL;
            }
            buf = nb;
            cap = nc;
        }
        got = fread(buf + len, 1, cap - len - 1, f);
        len += got;
    } while (got > 0);
    buf[len] = '\0';
    int st = pclose(f);
    *status = st != -1 && WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return buf;
}

/* Runs cmd and checks its document against the schema root; returns
 * the tree (or NULL). */
static cJSON *
run_doc_as(const char *cmd, const char *root_name)
{
    int status;
    char *out = run(cmd, &status);
    CHECK(out != NULL, "cannot run: %s", cmd);
    CHECK(status == 0 || status == 1, "exit status %d of: %s", status, cmd);
    cJSON *doc = out ? cJSON_Parse(out) : NULL;
    free(out);
    CHECK(cJSON_IsObject(doc), "stdout is not a JSON object: %s", cmd);
    if (!cJSON_IsObject(doc)) {
        cJSON_Delete(doc);
        return NULL;
    }
    struct schema *root = find_schema(root_name);
    if (root && root->found)
        check_object(doc, root, "");
    return doc;
}

static cJSON *
run_doc(const char *cmd)
{
    return run_doc_as(cmd, "ResultDocument");
}

/* The LE-only members occur in exactly the "le" steps. */
static int
check_le_only(const cJSON *doc)
{
    const cJSON *steps = cJSON_GetObjectItemCaseSensitive(doc, "steps");
    int n_le = 0;
    CHECK(cJSON_IsArray(steps), "%s", "smooth document has no steps array");
    for (const cJSON *s = steps ? steps->child : NULL; s; s = s->next) {
        const cJSON *sf = cJSON_GetObjectItemCaseSensitive(s, "surface");
        bool le = cJSON_IsString(sf) && strcmp(sf->valuestring, "le") == 0;
        n_le += le;
        for (size_t k = 0; k < sizeof le_only / sizeof le_only[0]; k++)
            CHECK(cJSON_HasObjectItem(s, le_only[k]) == le,
                  "%s present in a step exactly when surface is le",
                  le_only[k]);
    }
    return n_le;
}

/* The baseline document: methods, the "cdisc" object only on the CDISC
 * step, its scale factors, null theta. */
static void
check_baseline_steps(const cJSON *doc)
{
    const cJSON *st = cJSON_GetObjectItemCaseSensitive(doc, "steps");
    const cJSON *a = cJSON_GetArrayItem(st, 0), *b = cJSON_GetArrayItem(st, 1);
    CHECK(cJSON_GetArraySize(st) == 2, "baseline steps: %d",
          cJSON_GetArraySize(st));
    if (!a || !b)
        return;
    const cJSON *ma = cJSON_GetObjectItemCaseSensitive(a, "method");
    const cJSON *mb = cJSON_GetObjectItemCaseSensitive(b, "method");
    CHECK(cJSON_IsString(ma) &&
              strcmp(ma->valuestring, "smoothing_spline") == 0 &&
              cJSON_IsString(mb) && strcmp(mb->valuestring, "cdisc") == 0,
          "%s", "step methods");
    CHECK(!cJSON_HasObjectItem(a, "cdisc") && cJSON_HasObjectItem(b, "cdisc"),
          "%s", "\"cdisc\" exactly on the CDISC step");
    const cJSON *sc = cJSON_GetObjectItemCaseSensitive(
        cJSON_GetObjectItemCaseSensitive(b, "cdisc"), "scale");
    CHECK(cJSON_GetArraySize(sc) == 2, "scale factors: %d",
          cJSON_GetArraySize(sc));
    CHECK(cJSON_IsNull(cJSON_GetObjectItemCaseSensitive(b, "theta")), "%s",
          "CDISC theta is null");
    const cJSON *tc = cJSON_GetObjectItemCaseSensitive(b,
                                                       "thickness_constraint");
    CHECK(cJSON_IsString(tc) && strcmp(tc->valuestring, "rescaled") == 0,
          "%s", "CDISC thickness rescaled");
}

int
main(void)
{
    const char *b = getenv("CFACS_BUILD");
    char bin[512], cmd[1200], recipe_path[] = "/tmp/cfacs_openapi_XXXXXX";
    cJSON *doc;

    b = b && b[0] ? b : "build";
    snprintf(bin, sizeof bin, "%s/cfacs", b);
    if (!read_spec())
        return check_summary("test_openapi");
    CHECK(strchr(bin, '\'') == NULL, "%s", "build path holds a quote");

    /* 1. the default smoothing (preset cleanup: upper, lower, le steps) */
    snprintf(cmd, sizeof cmd, "'%s' smooth %s", bin, AIRFOIL);
    doc = run_doc(cmd);
    if (doc)
        CHECK(check_le_only(doc) == 1, "%s", "cleanup has one le step");
    cJSON_Delete(doc);

    /* 1b. the auto preset (R-RECIPE-011): its surface steps write the
     * search ("target"), met and epsilon_kind; and an unreachable target
     * (no extremum on [0.1, 0.9] below epsilon 0.002) writes "remedy" */
    snprintf(cmd, sizeof cmd,
             "'%s' smooth --preset auto --step '{\"surface\": \"upper\", "
             "\"target\": {\"max_extrema\": 0, \"monotone\": [[0.1, "
             "0.9]]}, \"epsilon\": {\"min\": 0.001, \"max\": 0.002}}' %s",
             bin, AIRFOIL);
    doc = run_doc(cmd);
    if (doc) {
        const cJSON *st = cJSON_GetObjectItemCaseSensitive(doc, "steps");
        const cJSON *s0 = cJSON_GetArrayItem(st, 0), *s3 = cJSON_GetArrayItem(st, 3);
        const cJSON *t0 = cJSON_GetObjectItemCaseSensitive(s0, "target");
        const cJSON *t3 = cJSON_GetObjectItemCaseSensitive(s3, "target");
        const cJSON *o0 = cJSON_GetObjectItemCaseSensitive(t0, "outcome");
        const cJSON *o3 = cJSON_GetObjectItemCaseSensitive(t3, "outcome");
        CHECK(cJSON_IsString(o0) && strcmp(o0->valuestring, "target_met") == 0,
              "%s", "auto upper step: target_met");
        CHECK(cJSON_IsString(o3) &&
                  strcmp(o3->valuestring, "target_unreachable") == 0 &&
                  cJSON_IsString(cJSON_GetObjectItemCaseSensitive(s3, "remedy")),
              "%s", "unreachable target: outcome and remedy");
    }
    cJSON_Delete(doc);

    /* 2. a recipe with thickness stations, so "thickness" has entries */
    int fd = mkstemp(recipe_path);
    CHECK(fd >= 0, "%s", "mkstemp for the recipe");
    if (fd >= 0) {
        static const char recipe[] =
            "{\"steps\": [{\"surface\": \"upper\", \"epsilon\": 0.001, "
            "\"thickness\": {\"at\": [0.5], \"max\": true}}, "
            "{\"surface\": \"le\", \"epsilon\": 0.001}]}\n";
        FILE *f = fdopen(fd, "w");
        bool ok = f && fputs(recipe, f) >= 0;
        ok = f && fclose(f) == 0 && ok;
        if (!f)
            close(fd);
        CHECK(ok, "%s", "writing the recipe");
        snprintf(cmd, sizeof cmd, "'%s' smooth --recipe %s %s", bin,
                 recipe_path, AIRFOIL);
        doc = run_doc(cmd);
        if (doc) {
            check_le_only(doc);
            const cJSON *st = cJSON_GetObjectItemCaseSensitive(doc, "steps");
            const cJSON *th = cJSON_GetObjectItemCaseSensitive(
                cJSON_GetArrayItem(st, 0), "thickness");
            CHECK(cJSON_GetArraySize(th) == 2, "thickness entries: %d",
                  cJSON_GetArraySize(th));
        }
        cJSON_Delete(doc);
        unlink(recipe_path);
    }

    /* 2b. the baselines: a smoothing spline and a rescaled CDISC step, so
     * the "cdisc" object and its scale factors are written */
    snprintf(recipe_path, sizeof recipe_path, "/tmp/cfacs_openapi_XXXXXX");
    fd = mkstemp(recipe_path);
    CHECK(fd >= 0, "%s", "mkstemp for the baseline recipe");
    if (fd >= 0) {
        static const char recipe[] =
            "{\"steps\": [{\"surface\": \"lower\", \"epsilon\": 0.01, "
            "\"method\": \"smoothing_spline\", \"thickness\": {\"at\": "
            "[0.6]}}, {\"surface\": \"upper\", \"method\": \"cdisc\", "
            "\"epsilon\": 0.01, \"sweeps\": 1000, \"segment\": [0.04, 0.9], "
            "\"thickness\": {\"at\": [0.15, 0.6]}, \"rescale_thickness\": "
            "true}]}\n";
        FILE *f = fdopen(fd, "w");
        bool ok = f && fputs(recipe, f) >= 0;
        ok = f && fclose(f) == 0 && ok;
        if (!f)
            close(fd);
        CHECK(ok, "%s", "writing the baseline recipe");
        snprintf(cmd, sizeof cmd, "'%s' smooth --recipe %s %s", bin,
                 recipe_path, AIRFOIL);
        doc = run_doc(cmd);
        check_baseline_steps(doc);
        cJSON_Delete(doc);
        unlink(recipe_path);
    }

    /* 3. the analysis document: no "steps" */
    snprintf(cmd, sizeof cmd, "'%s' curvature %s", bin, AIRFOIL);
    doc = run_doc(cmd);
    if (doc)
        CHECK(!cJSON_HasObjectItem(doc, "steps"), "%s",
              "the analysis document has no steps");
    cJSON_Delete(doc);

    /* 4. comparison documents: a constrained full-chord one (stations,
     * so "thickness" is written) and a segment one (so "blending" is) */
    snprintf(cmd, sizeof cmd,
             "'%s' compare --step '{\"surface\": \"upper\", \"epsilon\": "
             "0.01, \"thickness\": {\"at\": [0.15, 0.6], \"max\": true}, "
             "\"knot_reduction\": \"off\", \"cdisc\": {\"lambda\": 0.75, "
             "\"sweeps\": 2000, \"param\": \"t\"}}' %s",
             bin, AIRFOIL);
    doc = run_doc_as(cmd, "CompareDocument");
    CHECK(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(doc,
                                                              "methods")) ==
              3,
          "%s", "three methods compared");
    cJSON_Delete(doc);
    snprintf(cmd, sizeof cmd,
             "'%s' compare --step '{\"surface\": \"upper\", \"epsilon\": "
             "0.02, \"segment\": [0.04, 0.5]}' --methods cfacs,cdisc %s",
             bin, AIRFOIL);
    doc = run_doc_as(cmd, "CompareDocument");
    const cJSON *m0 = cJSON_GetArrayItem(
        cJSON_GetObjectItemCaseSensitive(doc, "methods"), 0);
    CHECK(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(m0,
                                                              "blending")) ==
              2,
          "%s", "both segment ends blended");
    cJSON_Delete(doc);
    /* a comparison with a target (R-RECIPE-011): the step reads back with
     * its range and target, "search" holds the search, and every method
     * ran at the epsilon it chose */
    snprintf(cmd, sizeof cmd,
             "'%s' compare --step '{\"surface\": \"upper\", \"target\": "
             "{\"max_extrema\": 6, \"monotone\": [[0.3, 0.4]]}, "
             "\"epsilon\": {\"min\": 0.001, \"max\": 0.25}}' %s",
             bin, AIRFOIL);
    doc = run_doc_as(cmd, "CompareDocument");
    const cJSON *se = cJSON_GetObjectItemCaseSensitive(doc, "search");
    const cJSON *ch = cJSON_GetObjectItemCaseSensitive(se, "epsilon");
    int same = 0;
    const cJSON *mm;
    cJSON_ArrayForEach(mm, cJSON_GetObjectItemCaseSensitive(doc, "methods"))
    {
        const cJSON *et = cJSON_GetObjectItemCaseSensitive(
            cJSON_GetObjectItemCaseSensitive(mm, "step"), "epsilon_target");
        same += cJSON_IsNumber(et) && cJSON_IsNumber(ch) &&
                et->valuedouble == ch->valuedouble;
    }
    CHECK(same == 3, "every method at the chosen epsilon (%d of 3)", same);
    cJSON_Delete(doc);

    /* every listed schema reached, every property written somewhere */
    for (int s = 0; s < N_SCHEMAS; s++) {
        CHECK(schemas[s].visited > 0, "schema %s describes no object of the "
              "outputs", schemas[s].name);
        for (int k = 0; k < schemas[s].n_props; k++)
            CHECK(schemas[s].props[k].seen > 0, "property %s.%s of %s is "
                  "never written by the document", schemas[s].name,
                  schemas[s].props[k].name, SPEC_PATH);
    }
    free(spec_text);
    return check_summary("test_openapi");
}
