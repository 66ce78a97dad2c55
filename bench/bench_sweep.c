/*
 * bench_sweep.c - `make sweep`: the solver's robustness and work over real
 * airfoils, one CFACS surface step per case.
 *
 *   bench-sweep [--compare FILE] [DIR]
 *       runs every *.dat file of DIR (tests/data/airfoils by default) x
 *       upper/lower x epsilon 0.001, 0.005, 0.02, 0.05 x segment [0,1],
 *       [0.04,0.96], [0.2,0.7], [0.5,1] (default settings otherwise, the
 *       input normalized as the daemon does) and prints one line per case
 *           FILE SURFACE EPSILON SEGMENT OUTCOME QP_SOLVES FACTORIZATIONS E N0
 *       (OUTCOME: reached, epsilon_too_large, epsilon_too_small,
 *       search_limit, accuracy_limit, or error:<status>), then the counts
 *       per outcome and
 *       the totals of QP solves and factorizations. --compare FILE reads
 *       an earlier run's output and adds the cases whose outcome changed
 *       and the totals over the cases both runs reached.
 *
 * Not a test: it asserts nothing. It is how a change to the solver is
 * judged beyond the benchmark's synthetic surfaces (core/README.md); the
 * whole sweep takes a few seconds. Output is deterministic.
 */
#include "api/airfoil_io.h"
#include "api/document.h"
#include "api/recipe.h"
#include "api/run.h"

#include <cJSON.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_FILES 256
#define MAX_CASES 4096
#define NAME_LEN 96

static const char *const surfaces[] = {"upper", "lower"};
static const char *const epsilons[] = {"0.001", "0.005", "0.02", "0.05"};
static const char *const segments[] = {"[0,1]", "[0.04,0.96]", "[0.2,0.7]",
                                       "[0.5,1]"};

/* One case of a run: its key (file surface epsilon segment) and result. */
struct sweep_case {
    char key[2 * NAME_LEN];
    char outcome[32];
    long qp, fact;
};

static int
by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* The .dat files of dir, sorted, as malloc'ed names; returns the count. */
static int
list_files(const char *dir, char **names)
{
    DIR *d = opendir(dir);
    if (!d)
        return -1;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)) && n < MAX_FILES) {
        size_t len = strlen(e->d_name);
        if (len > 4 && len < NAME_LEN &&
            strcmp(e->d_name + len - 4, ".dat") == 0)
            names[n++] = strdup(e->d_name);
    }
    closedir(d);
    qsort(names, (size_t)n, sizeof names[0], by_name);
    return n;
}

/* Runs one case; prints its line and fills c. */
static void
run_case(const struct airfoil_io_data *af, const char *file, int s, int e,
         int g, struct sweep_case *c)
{
    char json[256];
    snprintf(json, sizeof json,
             "{\"steps\":[{\"surface\":\"%s\",\"epsilon\":%s,\"segment\":%s}]}",
             surfaces[s], epsilons[e], segments[g]);
    snprintf(c->key, sizeof c->key, "%s %s %s %s", file, surfaces[s],
             epsilons[e], segments[g]);
    c->qp = c->fact = 0;
    cJSON *doc = cJSON_Parse(json);
    struct recipe recipe;
    struct recipe_errors errs;
    recipe_errors_init(&errs);
    struct run_result r;
    run_result_init(&r);
    struct cf_error err;
    cf_error_init(&err);
    enum cf_status st = doc ? recipe_parse(doc, "", &recipe, &errs) : CF_ENOMEM;
    if (st == CF_OK)
        st = run_recipe(af, true, &recipe, &r, &err);
    if (st != CF_OK) {
        snprintf(c->outcome, sizeof c->outcome, "error:%d", (int)st);
        printf("%s %s 0 0 nan 0\n", c->key, c->outcome);
    } else {
        const struct cf_step_info *info = &r.step[0];
        snprintf(c->outcome, sizeof c->outcome, "%s",
                 document_outcome_name(info->outcome));
        c->qp = info->qp_solves;
        c->fact = info->factorizations;
        printf("%s %s %ld %ld %.9g %d\n", c->key, c->outcome, c->qp, c->fact,
               info->epsilon_achieved, info->n0);
    }
    run_result_clear(&r);
    cJSON_Delete(doc);
}

/* Reads an earlier run's case lines; returns the count (-1: unreadable). */
static int
read_cases(const char *path, struct sweep_case *cases)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    int n = 0;
    char line[512];
    while (n < MAX_CASES && fgets(line, sizeof line, f)) {
        char a[NAME_LEN], b[16], e[16], g[32], o[32];
        long qp, fact;
        if (sscanf(line, "%95s %15s %15s %31s %31s %ld %ld", a, b, e, g, o, &qp,
                   &fact) != 7)
            continue;
        struct sweep_case *c = &cases[n++];
        snprintf(c->key, sizeof c->key, "%s %s %s %s", a, b, e, g);
        snprintf(c->outcome, sizeof c->outcome, "%s", o);
        c->qp = qp;
        c->fact = fact;
    }
    fclose(f);
    return n;
}

static void
summarize(const struct sweep_case *cases, int n)
{
    const char *names[] = {"reached", "epsilon_too_large", "epsilon_too_small",
                           "search_limit", "accuracy_limit"};
    enum { NAMES = sizeof names / sizeof names[0] };
    long qp = 0, fact = 0;
    int counts[NAMES + 1] = {0};
    for (int i = 0; i < n; i++) {
        int k = NAMES; /* anything else: an error */
        for (int j = 0; j < NAMES; j++)
            if (strcmp(cases[i].outcome, names[j]) == 0)
                k = j;
        counts[k]++;
        qp += cases[i].qp;
        fact += cases[i].fact;
    }
    printf("sweep cases=%d reached=%d epsilon_too_large=%d "
           "epsilon_too_small=%d search_limit=%d accuracy_limit=%d errors=%d "
           "qp_solves=%ld factorizations=%ld\n",
           n, counts[0], counts[1], counts[2], counts[3], counts[4], counts[5],
           qp, fact);
}

static void
compare(const struct sweep_case *now, int n, const struct sweep_case *before,
        int nb)
{
    long qp_b = 0, qp_n = 0, f_b = 0, f_n = 0;
    int both = 0, changed = 0;
    for (int i = 0; i < n; i++) {
        const struct sweep_case *b = NULL;
        for (int j = 0; j < nb && !b; j++)
            if (strcmp(before[j].key, now[i].key) == 0)
                b = &before[j];
        if (!b)
            continue;
        if (strcmp(b->outcome, now[i].outcome) != 0) {
            printf("changed %s: %s (%ld QPs) -> %s (%ld QPs)\n", now[i].key,
                   b->outcome, b->qp, now[i].outcome, now[i].qp);
            changed++;
        } else if (strcmp(b->outcome, "reached") == 0) {
            both++;
            qp_b += b->qp;
            qp_n += now[i].qp;
            f_b += b->fact;
            f_n += now[i].fact;
        }
    }
    printf("compare changed=%d both_reached=%d qp_solves=%ld->%ld "
           "factorizations=%ld->%ld\n",
           changed, both, qp_b, qp_n, f_b, f_n);
}

int
main(int argc, char **argv)
{
    const char *dir = "tests/data/airfoils", *cmp = NULL;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--compare") == 0 && i + 1 < argc)
            cmp = argv[++i];
        else if (argv[i][0] != '-')
            dir = argv[i];
        else {
            fprintf(stderr, "usage: bench-sweep [--compare FILE] [DIR]\n");
            return 2;
        }
    }
    static struct sweep_case cases[MAX_CASES], before[MAX_CASES];
    int nb = 0;
    if (cmp && (nb = read_cases(cmp, before)) < 0) {
        fprintf(stderr, "bench-sweep: cannot read %s\n", cmp);
        return 2;
    }
    char *names[MAX_FILES];
    int nf = list_files(dir, names);
    if (nf <= 0) {
        fprintf(stderr, "bench-sweep: no .dat files in %s\n", dir);
        return 2;
    }
    int n = 0;
    for (int f = 0; f < nf; f++) {
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", dir, names[f]);
        struct airfoil_io_data af;
        struct cf_error err;
        airfoil_io_init(&af);
        cf_error_init(&err);
        if (airfoil_io_load(path, AIRFOIL_IO_AUTO, &af, &err) != CF_OK) {
            fprintf(stderr, "bench-sweep: %s: %s\n", path, err.msg);
            airfoil_io_clear(&af);
            continue;
        }
        for (int s = 0; s < 2; s++)
            for (int e = 0; e < 4; e++)
                for (int g = 0; g < 4 && n < MAX_CASES; g++)
                    run_case(&af, names[f], s, e, g, &cases[n++]);
        airfoil_io_clear(&af);
    }
    for (int f = 0; f < nf; f++)
        free(names[f]);
    summarize(cases, n);
    if (cmp)
        compare(cases, n, before, nb);
    return 0;
}
