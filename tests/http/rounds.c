/*
 * rounds.c - the shared round driver of the HTTP test programs (see
 * rounds.h).
 */
#include "tests/http/rounds.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int
h_run_scenarios(struct hdaemon *d, int workers, const struct h_scenario *list,
                size_t n, bool first_round)
{
    int failed = 0;
    for (size_t k = 0; k < n; k++) {
        if (list[k].once && !first_round)
            continue;
        double t0 = h_now();
        unsigned fails = list[k].run();
        if (!fails)
            continue;
        failed++;
        fprintf(stderr, "scenario %s (workers %d): failed steps 0x%x "
                "(%.2f s)\n", list[k].name, workers, fails, h_now() - t0);
        hd_log_tail(d, 12);
    }
    return failed;
}

struct h_round_end
h_end_round(struct hdaemon *d)
{
    struct h_round_end e;
    e.alive = hd_alive(d);
    e.exit_status = hd_stop(d, SIGTERM, 20000);
    e.reports = hd_sanitizer_reports(d);
    if (e.exit_status != 0 || e.reports != 0)
        hd_log_tail(d, 30);
    hd_destroy(d);
    return e;
}

const char *
h_sv(const char *s)
{
    return s ? s : "";
}

int
h_finished_job(struct hdaemon *d, const char *airfoil, const char *recipe,
               char *job_id)
{
    char *body = h_fmt("{\"airfoil\":%s,\"recipe\":%s}", airfoil, recipe);
    long st = body ? h_post_job(d, body, NULL, job_id) : 0;
    free(body);
    if (st != 202)
        return -1;
    cJSON *j = h_wait_job(d, job_id, 20000);
    bool ok = j && !strcmp(h_sv(hj_str(j, "state")), "succeeded");
    cJSON_Delete(j);
    return ok ? 0 : -1;
}
