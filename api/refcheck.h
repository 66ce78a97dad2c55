/*
 * refcheck.h - runs reference cases (the cases.json format of
 * tests/data/reference/README.md) through the core and judges agreement.
 *
 * Agreement: max|v - ref| <= 1e-4 * max|y - ref| at the case's epsilon,
 * and n0 equal to the reference's (or adjacent when the reference's own
 * n0 history shows a minimum error within 1e-6 relative of 0.05 epsilon,
 * i.e. the choice is a tie at rounding level). The baselines of
 * method.md 6: `smoothing_spline` by the same deviation rule (and the
 * reference's outcome); `cdisc`, deterministic with no search, to 1e-9
 * (rounding level). Unknown kinds are reported as skipped. No I/O:
 * results are returned.
 */
#ifndef CFACS_API_REFCHECK_H
#define CFACS_API_REFCHECK_H

#include "core/status.h"

#include <stdbool.h>
#include <stddef.h>

/* Verdict on one case. */
struct refcheck_result {
    char kind[32];      /* cfacs_surface, le_section, ... */
    char input[96];     /* the case's input name (and surface) */
    double max_dev_rel; /* max|v - ref| / max|y - ref| */
    int n0;             /* our n0 (0 = none, -1 = not applicable) */
    int n0_ref;         /* the reference's n0, same coding */
    bool ok;            /* agreement holds */
    bool skipped;       /* kind not implemented: neither ok nor failed */
    char note[300];     /* why it failed or was skipped */
};

/* Parses a cases file (len bytes of JSON) and runs every case. On CF_OK
 * *results holds *count entries (allocated; free with refcheck_free).
 * CF_EPARSE for malformed JSON or a case missing required fields. */
enum cf_status refcheck_run(const char *json, size_t len,
                            struct refcheck_result **results, int *count,
                            struct cf_error *err) CF_WARN_UNUSED;

/* Frees what refcheck_run returned; NULL is a no-op. */
void refcheck_free(struct refcheck_result *results);

#endif /* CFACS_API_REFCHECK_H */
