/*
 * store.c - the backend-independent part of the job store: default
 * settings, init/clear of the caller-owned out-structs and the state name
 * tables. Reentrant: no state, the tables are const.
 */
#include "store.h"

#include <stdlib.h>
#include <string.h>

/* Defaults of struct store_settings. */
#define STORE_DEFAULT_BUSY_TIMEOUT_MS 5000
#define STORE_DEFAULT_MAX_ATTEMPTS 3
#define STORE_DEFAULT_RETENTION_MS ((int64_t)7 * 24 * 3600 * 1000)
#define STORE_DEFAULT_RETRY_BASE_MS 1000
#define STORE_DEFAULT_RETRY_CAP_MS 30000

/* Names shared by jobs and variants: both enums use the same words for the
 * same numbers (checked below), so one table serves both. */
static const char *const state_names[] = {
    [STORE_JOB_QUEUED] = "queued",       [STORE_JOB_RUNNING] = "running",
    [STORE_JOB_SUCCEEDED] = "succeeded", [STORE_JOB_FAILED] = "failed",
    [STORE_JOB_CANCELLED] = "cancelled",
};

_Static_assert(sizeof state_names / sizeof state_names[0] ==
                   STORE_JOB_STATE_COUNT,
               "one name per job state");
_Static_assert((int)STORE_JOB_STATE_COUNT == (int)STORE_VARIANT_STATE_COUNT &&
                   (int)STORE_JOB_CANCELLED == (int)STORE_VARIANT_CANCELLED &&
                   (int)STORE_JOB_FAILED == (int)STORE_VARIANT_FAILED &&
                   (int)STORE_JOB_SUCCEEDED ==
                       (int)STORE_VARIANT_SUCCEEDED &&
                   (int)STORE_JOB_RUNNING == (int)STORE_VARIANT_RUNNING,
               "job and variant states share their names");

void
store_settings_default(struct store_settings *s)
{
    if (!s)
        return;
    s->busy_timeout_ms = STORE_DEFAULT_BUSY_TIMEOUT_MS;
    s->max_attempts = STORE_DEFAULT_MAX_ATTEMPTS;
    s->retention_ms = STORE_DEFAULT_RETENTION_MS;
    s->retry_base_ms = STORE_DEFAULT_RETRY_BASE_MS;
    s->retry_cap_ms = STORE_DEFAULT_RETRY_CAP_MS;
}

void
store_claim_init(struct store_claim *c)
{
    if (c)
        memset(c, 0, sizeof *c);
}

void
store_claim_clear(struct store_claim *c)
{
    if (!c)
        return;
    free(c->airfoil);
    free(c->recipe);
    store_claim_init(c);
}

void
store_variant_init(struct store_variant *v)
{
    if (!v)
        return;
    memset(v, 0, sizeof *v);
    v->state = STORE_VARIANT_QUEUED;
}

void
store_variant_clear(struct store_variant *v)
{
    if (!v)
        return;
    free(v->parameters);
    free(v->summary);
    free(v->document);
    free(v->error);
    store_variant_init(v);
}

static const char *
state_name(int s)
{
    if (s < 0 || s >= STORE_JOB_STATE_COUNT)
        return "unknown";
    return state_names[s];
}

const char *
store_job_state_name(enum store_job_state s)
{
    return state_name((int)s);
}

const char *
store_variant_state_name(enum store_variant_state s)
{
    return state_name((int)s);
}

int
store_job_state_parse(const char *name)
{
    if (!name)
        return -1;
    for (int s = 0; s < STORE_JOB_STATE_COUNT; s++) {
        if (strcmp(name, state_names[s]) == 0)
            return s;
    }
    return -1;
}
