/*
 * check_cmd.c - shared body of `cfacs check` and `cfacs-check`, and the
 * bounded file reader of the command-line tools.
 */
#include "check_cmd.h"

#include "api/refcheck.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

char *
check_cmd_slurp(const char *path, long max, size_t *len, const char **why)
{
    FILE *f = strcmp(path, "-") == 0 ? stdin : fopen(path, "rb");
    *why = "cannot open";
    if (!f)
        return NULL;
    char *buf = NULL;
    size_t cap = 0, n = 0;
    for (;;) {
        if (n + 65536 + 1 > cap) {
            size_t next = cap ? 2 * cap : 1 << 16;
            if ((long)n > max) {
                *why = "too large";
                free(buf);
                buf = NULL;
                break;
            }
            char *nb = realloc(buf, next);
            if (!nb) {
                *why = "out of memory";
                free(buf);
                buf = NULL;
                break;
            }
            buf = nb;
            cap = next;
        }
        size_t got = fread(buf + n, 1, cap - n - 1, f);
        n += got;
        if (got == 0) {
            if (ferror(f)) {
                *why = "read error";
                free(buf);
                buf = NULL;
            }
            break;
        }
    }
    if (f != stdin)
        fclose(f);
    if (buf && (long)n > max) {
        *why = "too large";
        free(buf);
        return NULL;
    }
    if (buf) {
        buf[n] = '\0';
        *len = n;
    }
    return buf;
}

int
check_cmd_run(const char *path)
{
    size_t len = 0;
    const char *why = NULL;
    char *text = check_cmd_slurp(path, 64L << 20, &len, &why);
    if (!text) {
        fprintf(stderr, "cfacs check: %s: %s\n", path, why);
        return 2;
    }
    struct refcheck_result *res;
    int count;
    struct cf_error err;
    cf_error_init(&err);
    if (refcheck_run(text, len, &res, &count, &err) != CF_OK) {
        fprintf(stderr, "cfacs check: %s: %s\n", path, err.msg);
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
