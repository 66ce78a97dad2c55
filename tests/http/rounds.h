/*
 * rounds.h - the driver every HTTP test program shares: a "round" is one
 * daemon (one --workers setting) running a list of scenarios, each of
 * which returns bit-coded failed steps, then a SIGTERM stop that must
 * exit 0 with no sanitizer report. Helpers report through return values
 * (the CHECK counters of tests/check.h belong to each program).
 */
#ifndef CFACS_TESTS_HTTP_ROUNDS_H
#define CFACS_TESTS_HTTP_ROUNDS_H

#include "tests/http/harness.h"

#include <stdbool.h>
#include <stddef.h>

/* One scenario of a round. */
struct h_scenario {
    const char *name;       /* printed when it fails */
    unsigned (*run)(void);  /* returns the failed steps' bits, 0 = ok */
    bool once;              /* only in the first round */
};

/* Runs list[0..n) on d (skipping "once" ones unless first_round); for
 * each failing scenario prints its bits, its time and the daemon's log
 * tail. Returns the number of scenarios that failed. */
int h_run_scenarios(struct hdaemon *d, int workers,
                    const struct h_scenario *list, size_t n,
                    bool first_round);

/* The end of a round: whether d was still alive, its exit status after
 * SIGTERM (20 s) and its sanitizer reports; prints its log tail when the
 * exit was bad; destroys d. */
struct h_round_end {
    bool alive;      /* running when the round ended */
    int exit_status; /* of the SIGTERM stop */
    int reports;     /* sanitizer reports in its log */
};
struct h_round_end h_end_round(struct hdaemon *d);

/* s, or "" when NULL. */
const char *h_sv(const char *s);

/* Posts {"airfoil": airfoil, "recipe": recipe} as a job and waits (20 s)
 * until it ends; job_id (64 bytes) receives its id. 0 when it
 * succeeded, -1 otherwise. */
int h_finished_job(struct hdaemon *d, const char *airfoil,
                   const char *recipe, char *job_id);

#endif /* CFACS_TESTS_HTTP_ROUNDS_H */
