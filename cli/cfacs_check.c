/*
 * cfacs_check.c - `cfacs-check CASES.json`: runs every reference case of a
 * file in the cases.json format and prints one line per case
 * ("kind input max_dev_rel n0 ok|FAIL|skip") and the closing line
 * "N passed, N failed[, N skipped]". Exit 0 when nothing failed, 1 when a
 * case failed, 2 for unusable input.
 */
#include "api/refcheck.h"

#include <stdio.h>
#include <stdlib.h>

#define MAX_FILE (64L << 20)

static char *
slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *buf = NULL;
    size_t cap = 0, n = 0;
    for (;;) {
        if (n + 65536 > cap) {
            cap = cap ? 2 * cap : 1 << 20;
            if ((long)cap > MAX_FILE) {
                free(buf);
                fclose(f);
                return NULL;
            }
            char *nb = realloc(buf, cap);
            if (!nb) {
                free(buf);
                fclose(f);
                return NULL;
            }
            buf = nb;
        }
        size_t got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0)
            break;
    }
    fclose(f);
    *len = n;
    return buf;
}

int
main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: cfacs-check CASES.json\n");
        return 2;
    }
    size_t len = 0;
    char *text = slurp(argv[1], &len);
    if (!text) {
        fprintf(stderr, "cfacs-check: cannot read %s\n", argv[1]);
        return 2;
    }
    struct refcheck_result *res;
    int count;
    struct cf_error err;
    cf_error_init(&err);
    if (refcheck_run(text, len, &res, &count, &err) != CF_OK) {
        fprintf(stderr, "cfacs-check: %s: %s\n", argv[1], err.msg);
        free(text);
        return 2;
    }
    int passed = 0, failed = 0, skipped = 0;
    for (int i = 0; i < count; i++) {
        const struct refcheck_result *r = &res[i];
        const char *verdict = r->skipped ? "skip" : (r->ok ? "ok" : "FAIL");
        if (r->n0 >= 0)
            printf("%s %s %.3e %d %s", r->kind, r->input, r->max_dev_rel,
                   r->n0, verdict);
        else
            printf("%s %s %.3e - %s", r->kind, r->input, r->max_dev_rel,
                   verdict);
        printf(r->note[0] ? " (%s)\n" : "\n", r->note);
        passed += !r->skipped && r->ok;
        failed += !r->skipped && !r->ok;
        skipped += r->skipped;
    }
    printf("%d passed, %d failed", passed, failed);
    if (skipped)
        printf(", %d skipped", skipped);
    printf("\n");
    refcheck_free(res);
    free(text);
    return failed ? 1 : 0;
}
