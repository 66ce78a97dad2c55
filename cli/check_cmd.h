/*
 * check_cmd.h - the reference check as a command (`cfacs check` and the
 * standalone `cfacs-check`): runs a cases file and prints one line per
 * case and the closing "N passed, N failed[, N skipped]" line.
 */
#ifndef CFACS_CLI_CHECK_CMD_H
#define CFACS_CLI_CHECK_CMD_H

#include <stddef.h>

/* Runs the cases file at path. Returns the exit status: 0 all passed, 1 a
 * case failed, 2 the file is unusable. */
int check_cmd_run(const char *path);

/* Reads a whole file (or stdin for "-") into a malloc'd NUL-terminated
 * buffer of at most max bytes; NULL on failure (errno-style message in
 * why). */
char *check_cmd_slurp(const char *path, long max, size_t *len,
                      const char **why);

#endif /* CFACS_CLI_CHECK_CMD_H */
