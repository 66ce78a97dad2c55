/*
 * cfacs_check.c - `cfacs-check CASES.json`: the reference check as its own
 * program (the same as `cfacs check`). Exit 0 when nothing failed, 1 when
 * a case failed, 2 for unusable input.
 */
#include "check_cmd.h"

#include <stdio.h>

int
main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: cfacs-check CASES.json\n");
        return 2;
    }
    return check_cmd_run(argv[1]);
}
