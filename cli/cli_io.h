/*
 * cli_io.h - what the `cfacs` subcommands share: exit codes, messages on
 * stderr ("cfacs: ..."), reading INPUT (a coordinate file or a JSON
 * airfoil document) and writing an output file or stdout.
 * Single-threaded command-line code; prints, never exits.
 */
#ifndef CFACS_CLI_CLI_IO_H
#define CFACS_CLI_CLI_IO_H

#include "api/airfoil_json.h"
#include "api/recipe.h"
#include "core/status.h"

#include <stddef.h>

/* Exit statuses of every subcommand. */
#define EXIT_NOT_REACHED 1 /* a step did not reach its epsilon */
#define EXIT_BAD_INPUT 2   /* bad input, message on stderr */
#define EXIT_INTERNAL 3    /* internal error (out of memory, I/O) */

/* Largest input file or recipe read (bytes). */
#define CLI_MAX_INPUT (16L << 20)

/* Prints "cfacs: <message>" on stderr; returns EXIT_BAD_INPUT. */
int cli_bad(const char *fmt, ...) CF_PRINTF(1, 2);

/* Prints each field error as "cfacs: <pointer>: <message>". */
void cli_print_field_errors(const struct recipe_errors *errs);

/* Reads INPUT (path, or "-" for stdin) into af: a JSON airfoil document
 * when its first non-blank byte is '{', else a coordinate file (format
 * detected, normalized). Returns 0 or an exit status (message printed). */
int cli_load_input(const char *path, struct airfoil_json_airfoil *af);

/* Writes text to path (NULL or "-": stdout). Returns 0 or an exit
 * status (message printed). */
int cli_write_text(const char *path, const char *text, size_t len);

/* The exit status of an api/ error code. */
int cli_status_exit(enum cf_status st);

#endif /* CFACS_CLI_CLI_IO_H */
