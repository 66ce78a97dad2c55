/*
 * compare_cmd.h - `cfacs compare`: one airfoil, one step description,
 * every method at the same epsilon (api/compare.h), written as the
 * comparison document.
 */
#ifndef CFACS_CLI_COMPARE_CMD_H
#define CFACS_CLI_COMPARE_CMD_H

/* Usage text of `cfacs compare`. */
extern const char compare_cmd_usage[];

/* Runs `cfacs compare` with the command line argv[0..argc) (argv[1] is
 * "compare"). Returns the exit status: 0 success, 1 a method did not
 * reach epsilon (the document is still written), 2 bad input, 3
 * internal error. */
int compare_cmd_run(int argc, char **argv);

#endif /* CFACS_CLI_COMPARE_CMD_H */
