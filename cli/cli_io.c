/*
 * cli_io.c - messages, input and output of the `cfacs` subcommands
 * (cli_io.h).
 */
#include "cli_io.h"

#include "check_cmd.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Prints "cfacs: <message>" and returns the bad-input exit status. */
int
cli_bad(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "cfacs: ");
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
    va_end(ap);
    return EXIT_BAD_INPUT;
}

void
cli_print_field_errors(const struct recipe_errors *errs)
{
    for (int k = 0; k < errs->count; k++)
        fprintf(stderr, "cfacs: %s: %s\n",
                errs->e[k].pointer[0] ? errs->e[k].pointer : "/",
                errs->e[k].message);
    if (errs->more)
        fprintf(stderr, "cfacs: ... and %d more errors\n", errs->more);
}

static const char *
first_nonspace(const char *s)
{
    while (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\n')
        s++;
    return s;
}

/* Reads INPUT into af (file formats or a JSON airfoil document). */
int
cli_load_input(const char *path, struct airfoil_json_airfoil *af)
{
    size_t len = 0;
    const char *why = NULL;
    char *text = check_cmd_slurp(path, CLI_MAX_INPUT, &len, &why);
    if (!text) {
        fprintf(stderr, "cfacs: %s: %s\n", path, why);
        return EXIT_BAD_INPUT;
    }
    struct cf_error err;
    cf_error_init(&err);
    int rc = 0;
    if (*first_nonspace(text) == '{') {
        cJSON *doc = NULL;
        struct recipe_errors errs;
        recipe_errors_init(&errs);
        if (airfoil_json_doc_parse(text, len, &doc, &err) != CF_OK) {
            fprintf(stderr, "cfacs: %s: %s\n", path, err.msg);
            rc = EXIT_BAD_INPUT;
        } else if (airfoil_json_parse(doc, "", af, &errs) != CF_OK) {
            cli_print_field_errors(&errs);
            rc = EXIT_BAD_INPUT;
        }
        cJSON_Delete(doc);
    } else {
        af->normalize = true;
        if (airfoil_io_parse(text, len, AIRFOIL_IO_AUTO, &af->data, &err) !=
            CF_OK) {
            fprintf(stderr, "cfacs: %s: %s\n", path, err.msg);
            rc = err.code == CF_ENOMEM ? EXIT_INTERNAL : EXIT_BAD_INPUT;
        }
    }
    free(text);
    return rc;
}

int
cli_write_text(const char *path, const char *text, size_t len)
{
    FILE *f = path && strcmp(path, "-") != 0 ? fopen(path, "wb") : stdout;
    if (!f) {
        fprintf(stderr, "cfacs: cannot write %s\n", path);
        return EXIT_BAD_INPUT;
    }
    size_t put = fwrite(text, 1, len, f);
    int bad_close = f != stdout ? fclose(f) : fflush(f);
    if (put != len || bad_close) {
        fprintf(stderr, "cfacs: writing %s failed\n", path ? path : "stdout");
        return EXIT_INTERNAL;
    }
    return 0;
}

int
cli_status_exit(enum cf_status st)
{
    return st == CF_EINVAL || st == CF_EPARSE || st == CF_ELIMIT
               ? EXIT_BAD_INPUT
               : EXIT_INTERNAL;
}
