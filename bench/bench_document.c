/*
 * bench_document.c - cost of writing the result document: the sc20714
 * file through the cleanup preset once, then document_write repeated;
 * prints the median time per document and per number written (numbers
 * counted in the output text), as "bench document ns_per_number=...".
 */
#include "api/airfoil_io.h"
#include "api/document.h"
#include "api/recipe.h"
#include "api/run.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double
now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e9 + ts.tv_nsec;
}

static int
cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Numbers in a JSON text: maximal runs starting with a digit or '-'
 * outside strings. */
static long
count_numbers(const char *s, size_t n)
{
    long count = 0;
    bool in_str = false, in_num = false;
    for (size_t i = 0; i < n; i++) {
        char c = s[i];
        if (in_str) {
            if (c == '\\')
                i++;
            else if (c == '"')
                in_str = false;
            continue;
        }
        bool numch = (c >= '0' && c <= '9') || c == '-' || c == '+' ||
                     c == '.' || c == 'e' || c == 'E';
        if (c == '"')
            in_str = true;
        if (numch && !in_num && (c == '-' || (c >= '0' && c <= '9')))
            count++;
        in_num = numch && (in_num || c == '-' || (c >= '0' && c <= '9'));
    }
    return count;
}

int
main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "tests/data/airfoils/sc20714.dat";
    struct airfoil_io_data af;
    airfoil_io_init(&af);
    struct cf_error err;
    cf_error_init(&err);
    struct recipe r;
    struct run_result res;
    run_result_init(&res);
    if (airfoil_io_load(path, AIRFOIL_IO_AUTO, &af, &err) != CF_OK ||
        recipe_preset("cleanup", &r, &err) != CF_OK ||
        run_recipe(&af, true, &r, &res, &err) != CF_OK) {
        fprintf(stderr, "bench document: %s\n", err.msg);
        return 1;
    }
    enum { REPS = 201 };
    double t[REPS];
    long numbers = 0;
    size_t bytes = 0;
    for (int k = 0; k < REPS; k++) {
        char *doc;
        size_t len;
        double t0 = now_ns();
        if (document_write(&res, &r, af.name, &doc, &len, &err) != CF_OK) {
            fprintf(stderr, "bench document: %s\n", err.msg);
            return 1;
        }
        t[k] = now_ns() - t0;
        if (k == 0) {
            numbers = count_numbers(doc, len);
            bytes = len;
        }
        free(doc);
    }
    qsort(t, REPS, sizeof t[0], cmp);
    printf("bench document bytes=%zu numbers=%ld median_us=%.1f "
           "ns_per_number=%.1f (goal <= 60)\n",
           bytes, numbers, t[REPS / 2] / 1e3, t[REPS / 2] / numbers);
    run_result_clear(&res);
    airfoil_io_clear(&af);
    return 0;
}
