/*
 * stress_driver.c - population x recipes through the checker, and the
 * summary (stress_driver.h).
 *
 * A generated case is regenerated alone with --seed S --only ID; an
 * external population is read from DIR/manifest.json (valid cases only),
 * DIR/<file> and DIR/recipes/<id>_<k>.json (k = 0 is --preset cleanup).
 * Steps get a wall-time budget (--time-limit, through
 * recipe_set_time_limit) so that a runaway search ends as an outcome.
 */
#include "stress_driver.h"

#include "stress_check.h"
#include "stress_gen.h"

#include "api/airfoil_json.h"
#include "api/recipe.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <dirent.h>
#include <sys/stat.h>

/* Options. */
struct options {
    unsigned long long seed; /* --seed */
    int count;               /* --count: airfoils */
    int recipes;             /* --recipes: per airfoil, cleanup first */
    int max_points;          /* --max-points per surface */
    double time_limit_ms;    /* --time-limit per step */
    const char *cases;       /* --cases DIR */
    const char *only;        /* --only ID */
    const char *name;        /* --name of the closing line */
    const char *dump;        /* --dump DIR: write the generated cases */
    const char *airfoils;    /* --airfoils DIR: its *.dat, cleanup only */
    int verbose;             /* --verbose: a line per run */
    int list;                /* --list: print the cases, run nothing */
};

/* Step time above which a step is flagged (<= 5000 points). */
#define SLOW_MS 500.0
/* Failed runs listed again at the end. */
#define MAX_LISTED 60

/* What the whole run gathers. */
struct stats {
    int runs, passed, failed, invalid_recipes, cases, rejected;
    int outcomes[STRESS_OUTCOMES];    /* per step */
    int promise_runs[STRESS_P_COUNT]; /* runs breaking each promise */
    int n0_checks[STRESS_N0_KINDS];   /* per auto step */
    int internal, bad_input;          /* error runs */
    double *ms;                       /* per step */
    double *fact;                     /* per step */
    int n_steps, cap;                 /* entries in ms/fact */
    int slow;                         /* steps over SLOW_MS */
    char listed[MAX_LISTED][32];      /* failed runs */
    int n_listed;
};

static void
stats_add_step(struct stats *s, const struct stress_step_stat *st)
{
    if (s->n_steps == s->cap) {
        int cap = s->cap ? 2 * s->cap : 1024;
        double *a = realloc(s->ms, sizeof(double) * (size_t)cap);
        double *b = a ? realloc(s->fact, sizeof(double) * (size_t)cap) : NULL;
        if (a)
            s->ms = a;
        if (!b)
            return;
        s->fact = b;
        s->cap = cap;
    }
    s->ms[s->n_steps] = st->elapsed_ms;
    s->fact[s->n_steps++] = st->factorizations;
    if ((int)st->outcome >= 0 && st->outcome < STRESS_OUTCOMES)
        s->outcomes[st->outcome]++;
    if (st->n0_check != STRESS_N0_NA)
        s->n0_checks[st->n0_check]++;
}

static char *
slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *buf = NULL;
    size_t cap = 0, n = 0, got;
    do {
        if (n + 65536 > cap) {
            cap = cap ? 2 * cap : 1 << 17;
            char *b = realloc(buf, cap + 1);
            if (!b) {
                free(buf);
                fclose(f);
                return NULL;
            }
            buf = b;
        }
        got = fread(buf + n, 1, cap - n, f);
        n += got;
    } while (got > 0);
    fclose(f);
    buf[n] = '\0';
    *len = n;
    return buf;
}

/* Reads an airfoil file's text as cfacs does (JSON document when it
 * starts with '{'). */
static bool
load_airfoil(const char *text, size_t len, struct airfoil_json_airfoil *af,
             char *why, size_t why_size)
{
    const char *p = text;
    while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')
        p++;
    struct cf_error err;
    cf_error_init(&err);
    airfoil_json_init(af);
    if (*p != '{') {
        af->normalize = true;
        if (airfoil_io_parse(text, len, AIRFOIL_IO_AUTO, &af->data, &err) ==
            CF_OK)
            return true;
        snprintf(why, why_size, "%s", err.msg);
        return false;
    }
    cJSON *doc = NULL;
    struct recipe_errors errs;
    recipe_errors_init(&errs);
    bool ok = airfoil_json_doc_parse(text, len, &doc, &err) == CF_OK &&
              airfoil_json_parse(doc, "", af, &errs) == CF_OK;
    if (!ok)
        snprintf(why, why_size, "%s", errs.count ? errs.e[0].message : err.msg);
    cJSON_Delete(doc);
    return ok;
}

static bool
parse_recipe(const char *text, struct recipe *r, char *why, size_t why_size)
{
    cJSON *doc = NULL;
    struct cf_error err;
    cf_error_init(&err);
    struct recipe_errors errs;
    recipe_errors_init(&errs);
    bool ok = airfoil_json_doc_parse(text, strlen(text), &doc, &err) == CF_OK &&
              recipe_parse(doc, "", r, &errs) == CF_OK;
    if (!ok)
        snprintf(why, why_size, "%s: %s", errs.count ? errs.e[0].pointer : "",
                 errs.count ? errs.e[0].message : err.msg);
    cJSON_Delete(doc);
    return ok;
}

static void
print_report(const char *id, int k, const struct stress_report *rep,
             bool verbose)
{
    bool ok = rep->violated == 0;
    if (!ok || verbose) {
        printf("%s %s/%d: %d step(s) %.0f ms", ok ? "ok  " : "FAIL", id, k,
               rep->n_steps, rep->wall_ms);
        for (int s = 0; s < rep->n_steps; s++)
            printf(" [%s n %d %s n0 %d %.0f ms %d fact]",
                   recipe_surface_name(rep->step[s].surface), rep->step[s].n,
                   stress_outcome_name(rep->step[s].outcome), rep->step[s].n0,
                   rep->step[s].elapsed_ms, rep->step[s].factorizations);
        if (rep->recipe_invalid)
            printf(" (recipe invalid for this geometry: %s)", rep->error);
        printf("\n");
    }
    for (int v = 0; v < rep->n_violations; v++) {
        const struct stress_violation *x = &rep->v[v];
        if (x->step >= 0)
            printf("    %s, step %d (%s): %s\n",
                   stress_promise_name(x->promise), x->step + 1,
                   x->step < rep->n_steps
                       ? recipe_surface_name(rep->step[x->step].surface)
                       : "failed",
                   x->msg);
        else
            printf("    %s, result: %s\n", stress_promise_name(x->promise),
                   x->msg);
    }
    if (rep->more)
        printf("    ... and %d more\n", rep->more);
}

/* One run: airfoil x recipe k. */
static void
run_one(const struct options *o, const char *id, int k,
        const struct airfoil_json_airfoil *af, const char *recipe_text,
        struct stats *s)
{
    struct stress_report *rep = calloc(1, sizeof *rep);
    struct recipe *rc = calloc(1, sizeof *rc);
    char why[600];
    if (!rep || !rc) {
        free(rep);
        free(rc);
        s->runs++;
        s->failed++;
        return;
    }
    bool ok;
    if (!parse_recipe(recipe_text, rc, why, sizeof why)) {
        printf("FAIL %s/%d: recipe rejected: %s\n    %s\n", id, k, why,
               recipe_text);
        ok = false;
    } else {
        recipe_set_time_limit(rc, o->time_limit_ms);
        ok = stress_check_run(&af->data, af->normalize, rc, rep);
        print_report(id, k, rep, o->verbose);
        if (!ok && k > 0)
            printf("    recipe %s\n", recipe_text);
    }
    s->runs++;
    if (ok) {
        s->passed++;
    } else {
        s->failed++;
        if (s->n_listed < MAX_LISTED)
            snprintf(s->listed[s->n_listed++], sizeof s->listed[0], "%s/%d", id,
                     k);
    }
    s->invalid_recipes += rep->recipe_invalid;
    if (rep->status != CF_OK && !rep->recipe_invalid) {
        bool bad = rep->status == CF_EINVAL || rep->status == CF_EPARSE ||
                   rep->status == CF_ELIMIT;
        s->bad_input += bad;
        s->internal += !bad;
    }
    for (int p = 0; p < STRESS_P_COUNT; p++)
        s->promise_runs[p] += (rep->violated >> p) & 1u;
    for (int st = 0; st < rep->n_steps; st++) {
        stats_add_step(s, &rep->step[st]);
        s->slow += rep->step[st].elapsed_ms > SLOW_MS;
    }
    free(rep);
    free(rc);
}

/* One airfoil with its recipes. */
static void
run_case(const struct options *o, const char *id, const char *desc,
         const char *text, size_t len, const char *const *recipes,
         int n_recipes, struct stats *s)
{
    struct airfoil_json_airfoil af;
    char why[600];
    s->cases++;
    if (o->verbose)
        printf("case %s: %s\n", id, desc);
    if (!load_airfoil(text, len, &af, why, sizeof why)) {
        printf("FAIL %s: the file is rejected: %s (%s)\n", id, why, desc);
        s->runs += n_recipes;
        s->failed += n_recipes;
        s->promise_runs[STRESS_P_ERROR] += n_recipes;
        s->bad_input += n_recipes;
        airfoil_json_clear(&af);
        return;
    }
    for (int k = 0; k < n_recipes; k++)
        if (recipes[k])
            run_one(o, id, k, &af, recipes[k], s);
    airfoil_json_clear(&af);
    fflush(stdout);
}

static bool
write_file(const char *dir, const char *sub, const char *name, const char *text,
           size_t len)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, sub);
    mkdir(dir, 0777);
    mkdir(path, 0777);
    snprintf(path, sizeof path, "%s/%s/%s", dir, sub, name);
    FILE *f = fopen(path, "wb");
    bool ok = f && fwrite(text, 1, len, f) == len;
    if (f)
        ok = fclose(f) == 0 && ok;
    return ok;
}

/* Writes case c in gen_stress.py's layout under dir; appends its
 * manifest entry to man. */
static void
dump_case(const char *dir, const struct stress_case *c, cJSON *man)
{
    char name[64];
    snprintf(name, sizeof name, "%s.%s", c->id, c->json ? "json" : "dat");
    bool ok = write_file(dir, "cases", name, c->text, c->len);
    for (int k = 1; k < c->n_recipes; k++) {
        snprintf(name, sizeof name, "%s_%d.json", c->id, k);
        ok = write_file(dir, "recipes", name, c->recipe[k],
                        strlen(c->recipe[k])) &&
             ok;
    }
    if (!ok)
        fprintf(stderr, "stress: cannot write %s under %s\n", c->id, dir);
    cJSON *e = cJSON_CreateObject();
    cJSON_AddStringToObject(e, "id", c->id);
    cJSON_AddBoolToObject(e, "valid", 1);
    cJSON_AddStringToObject(e, "family", c->desc);
    snprintf(name, sizeof name, "cases/%s.%s", c->id, c->json ? "json" : "dat");
    cJSON_AddStringToObject(e, "file", name);
    cJSON_AddItemToArray(man, e);
}

static int
run_generated(const struct options *o, struct stats *s)
{
    cJSON *man = o->dump ? cJSON_CreateArray() : NULL;
    int made = 0;
    for (int i = 0; made < o->count && i < 100 * (o->count + 10); i++) {
        char id[16];
        snprintf(id, sizeof id, "g%05d", i);
        if (o->only && strcmp(o->only, id) != 0)
            continue;
        struct stress_case c;
        int rc = stress_gen_case(o->seed, i, o->recipes, o->max_points, &c);
        if (rc < 0) {
            fprintf(stderr, "stress: out of memory generating %s\n", id);
            return 2;
        }
        if (rc > 0) {
            s->rejected++;
            if (o->only)
                printf("%s: the draw is rejected by the generator\n", id);
            if (o->only)
                break;
            continue;
        }
        if (man)
            dump_case(o->dump, &c, man);
        if (o->list) {
            printf("%s %s\n", c.id, c.desc);
            for (int k = 1; k < c.n_recipes; k++)
                printf("    %s\n", c.recipe[k]);
            stress_case_clear(&c);
            made++;
            continue;
        }
        run_case(o, c.id, c.desc, c.text, c.len, (const char *const *)c.recipe,
                 c.n_recipes, s);
        stress_case_clear(&c);
        made++;
        if (o->only)
            break;
    }
    if (man) {
        cJSON *doc = cJSON_CreateObject();
        cJSON_AddNumberToObject(doc, "seed", (double)o->seed);
        cJSON_AddItemToObject(doc, "cases", man);
        char *text = cJSON_Print(doc);
        if (!text ||
            !write_file(o->dump, ".", "manifest.json", text, strlen(text)))
            fprintf(stderr, "stress: cannot write the manifest\n");
        free(text);
        cJSON_Delete(doc);
    }
    return 0;
}

/* An external population in gen_stress.py's layout. */
static int
run_external(const struct options *o, bool count_set, struct stats *s)
{
    char path[4096];
    size_t len = 0;
    snprintf(path, sizeof path, "%s/manifest.json", o->cases);
    char *text = slurp(path, &len);
    cJSON *doc = text ? cJSON_ParseWithLength(text, len) : NULL;
    free(text);
    const cJSON *cases = cJSON_GetObjectItemCaseSensitive(doc, "cases");
    if (!cJSON_IsArray(cases)) {
        fprintf(stderr, "stress: cannot read %s\n", path);
        cJSON_Delete(doc);
        return 2;
    }
    int done = 0;
    const cJSON *c;
    cJSON_ArrayForEach(c, cases)
    {
        const cJSON *id = cJSON_GetObjectItemCaseSensitive(c, "id");
        const cJSON *file = cJSON_GetObjectItemCaseSensitive(c, "file");
        if (!cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(c, "valid")) ||
            !cJSON_IsString(id) || !cJSON_IsString(file))
            continue;
        if (o->only && strcmp(o->only, id->valuestring) != 0)
            continue;
        if (count_set && done >= o->count)
            break;
        char *recipes[STRESS_MAX_RECIPES] = {NULL};
        recipes[0] = strdup("{\"preset\":\"cleanup\"}");
        for (int k = 1; k < o->recipes; k++) {
            snprintf(path, sizeof path, "%s/recipes/%s_%d.json", o->cases,
                     id->valuestring, k);
            recipes[k] = slurp(path, &len);
        }
        snprintf(path, sizeof path, "%s/%s", o->cases, file->valuestring);
        text = slurp(path, &len);
        const cJSON *fam = cJSON_GetObjectItemCaseSensitive(c, "family");
        if (text)
            run_case(o, id->valuestring,
                     cJSON_IsString(fam) ? fam->valuestring : "", text, len,
                     (const char *const *)recipes, o->recipes, s);
        else
            fprintf(stderr, "stress: cannot read %s\n", path);
        free(text);
        for (int k = 0; k < STRESS_MAX_RECIPES; k++)
            free(recipes[k]);
        done++;
    }
    cJSON_Delete(doc);
    return 0;
}

static int
cmp_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Every *.dat file of a folder (sorted) with the cleanup preset. */
static int
run_files(const struct options *o, struct stats *s)
{
    DIR *dir = opendir(o->airfoils);
    if (!dir) {
        fprintf(stderr, "stress: cannot open %s\n", o->airfoils);
        return 2;
    }
    char *names[1024];
    int n = 0;
    const struct dirent *e;
    while (n < 1024 && (e = readdir(dir)) != NULL) {
        size_t len = strlen(e->d_name);
        if (len > 4 && strcmp(e->d_name + len - 4, ".dat") == 0)
            names[n++] = strdup(e->d_name);
    }
    closedir(dir);
    qsort(names, (size_t)n, sizeof names[0], cmp_name);
    const char *recipes[1] = {"{\"preset\":\"cleanup\"}"};
    for (int k = 0; k < n; k++) {
        char path[4096];
        size_t len = 0;
        snprintf(path, sizeof path, "%s/%s", o->airfoils, names[k]);
        char *text = names[k] ? slurp(path, &len) : NULL;
        if (text && (!o->only || strcmp(o->only, names[k]) == 0))
            run_case(o, names[k], path, text, len, recipes, 1, s);
        free(text);
        free(names[k]);
    }
    return 0;
}

static int
cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* median, p90 and max of v (sorted in place). */
static void
print_dist(const char *what, double *v, int n, const char *unit)
{
    if (n == 0) {
        printf("  %-16s no steps\n", what);
        return;
    }
    qsort(v, (size_t)n, sizeof(double), cmp_double);
    printf("  %-16s median %.4g, p90 %.4g, max %.4g %s (%d steps)\n", what,
           v[n / 2], v[(int)floor(0.9 * (n - 1))], v[n - 1], unit, n);
}

static void
summary(const struct options *o, struct stats *s)
{
    static const char *const n0names[STRESS_N0_KINDS] = {
        "n/a",          "proved (dense bound)",  "by history only",
        "inconclusive", "suspect (not counted)", "violated (history)"};
    printf("\n%s summary: %d airfoils", o->name, s->cases);
    if (!o->cases && !o->airfoils)
        printf(" (seed %llu, %d draws rejected by the generator)", o->seed,
               s->rejected);
    printf(" x %d recipes = %d runs\n", o->recipes, s->runs);
    printf("  step outcomes:");
    for (int k = 0; k < STRESS_OUTCOMES; k++)
        printf(" %s %d%s", stress_outcome_name((enum cf_outcome)k),
               s->outcomes[k], k + 1 < STRESS_OUTCOMES ? "," : "\n");
    printf("  errors: %d internal (exit 3), %d bad input on a valid case "
           "(exit 2); %d recipes invalid for their geometry (not counted)\n",
           s->internal, s->bad_input, s->invalid_recipes);
    printf("  runs breaking each promise:");
    for (int p = 0; p < STRESS_P_COUNT; p++)
        printf(" %s %d%s", stress_promise_name((enum stress_promise)p),
               s->promise_runs[p], p + 1 < STRESS_P_COUNT ? "," : "\n");
    printf("  n0 minimality (auto steps with n0 > 1):");
    for (int k = 1; k < STRESS_N0_KINDS; k++)
        printf(" %s %d%s", n0names[k], s->n0_checks[k],
               k + 1 < STRESS_N0_KINDS ? "," : "\n");
    double *copy = malloc(sizeof(double) * (size_t)(s->n_steps + 1));
    if (copy) {
        memcpy(copy, s->ms, sizeof(double) * (size_t)s->n_steps);
        print_dist("time per step", copy, s->n_steps, "ms");
        memcpy(copy, s->fact, sizeof(double) * (size_t)s->n_steps);
        print_dist("factorizations", copy, s->n_steps, "per step");
        free(copy);
    }
    printf("  steps over %.1f s: %d\n", SLOW_MS / 1e3, s->slow);
    if (s->n_listed) {
        printf("  failed runs:");
        for (int k = 0; k < s->n_listed; k++)
            printf(" %s", s->listed[k]);
        printf("%s\n", s->failed > s->n_listed ? " ..." : "");
        if (!o->cases && !o->airfoils)
            printf("  regenerate one: cfacs-stress --seed %llu --only ID "
                   "--recipes %d --max-points %d --verbose\n",
                   o->seed, o->recipes, o->max_points);
    }
    printf("%s: %d passed, %d failed\n", o->name, s->passed, s->failed);
}

static int
usage(void)
{
    fprintf(stderr,
            "usage: cfacs-stress [--seed S] [--count N] [--recipes K]\n"
            "       [--max-points P] [--time-limit MS] [--cases DIR]\n"
            "       [--only ID] [--verbose] [--name NAME] [--dump DIR]\n"
            "       [--airfoils DIR] [--list]\n");
    return 2;
}

static bool
num_arg(const char *s, double lo, double hi, double *out)
{
    char *end = NULL;
    double v = strtod(s, &end);
    if (!end || *end || !(v >= lo) || !(v <= hi))
        return false;
    *out = v;
    return true;
}

int
stress_driver_run(int argc, const char *const *argv, int *passed, int *failed)
{
    struct options o = {.seed = STRESS_DEFAULT_SEED,
                        .count = 440,
                        .recipes = 4,
                        .max_points = 5000,
                        .time_limit_ms = 60000.0,
                        .name = "stress"};
    bool count_set = false;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        double x = 0.0;
        if (strcmp(a, "--verbose") == 0 || strcmp(a, "--list") == 0) {
            *(a[2] == 'v' ? &o.verbose : &o.list) = 1;
            continue;
        }
        if (!v)
            return usage();
        i++;
        if (strcmp(a, "--seed") == 0 && num_arg(v, 0, 1.8e19, &x))
            o.seed = strtoull(v, NULL, 10);
        else if (strcmp(a, "--count") == 0 && num_arg(v, 1, 1e7, &x))
            o.count = (int)x, count_set = true;
        else if (strcmp(a, "--recipes") == 0 &&
                 num_arg(v, 1, STRESS_MAX_RECIPES, &x))
            o.recipes = (int)x;
        else if (strcmp(a, "--max-points") == 0 && num_arg(v, 25, 5000, &x))
            o.max_points = (int)x;
        else if (strcmp(a, "--time-limit") == 0 && num_arg(v, 0, 1e9, &x))
            o.time_limit_ms = x;
        else if (strcmp(a, "--cases") == 0)
            o.cases = v;
        else if (strcmp(a, "--only") == 0)
            o.only = v;
        else if (strcmp(a, "--name") == 0)
            o.name = v;
        else if (strcmp(a, "--dump") == 0)
            o.dump = v;
        else if (strcmp(a, "--airfoils") == 0)
            o.airfoils = v;
        else
            return usage();
    }
    if (o.cases && o.recipes > 4)
        o.recipes = 4; /* gen_stress.py writes recipes 1..3 */
    struct stats *s = calloc(1, sizeof *s);
    if (!s)
        return 2;
    if (o.airfoils)
        o.recipes = 1;
    int rc = o.airfoils ? run_files(&o, s)
             : o.cases  ? run_external(&o, count_set, s)
                        : run_generated(&o, s);
    if (rc == 0 && !o.list) {
        summary(&o, s);
        rc = s->failed ? 1 : 0;
    }
    *passed = s->passed;
    *failed = s->failed;
    free(s->ms);
    free(s->fact);
    free(s);
    return rc;
}

int
stress_driver_main(int argc, const char *const *argv)
{
    int passed, failed;
    return stress_driver_run(argc, argv, &passed, &failed);
}
