/*
 * check.h - the project's tiny test harness (header only).
 *
 * A test program includes this file once, calls CHECK* macros, and ends
 * main() with `return check_summary("name");`, which prints the closing
 * line "N passed, N failed" and returns non-zero on any failure. Each failed
 * check prints one line with file, line and both values. Not thread-safe:
 * checks run on the main thread only.
 */
#ifndef CFACS_TESTS_CHECK_H
#define CFACS_TESTS_CHECK_H

#include <math.h>
#include <stdio.h>

static int check_passed_count; /* checks that held */
static int check_failed_count; /* checks that failed */

static inline int
check_record(int ok, const char *file, int line, const char *expr,
             const char *detail)
{
    if (ok) {
        check_passed_count++;
        return 1;
    }
    check_failed_count++;
    fprintf(stderr, "FAIL %s:%d: %s%s%s\n", file, line, expr,
            detail[0] ? ": " : "", detail);
    return 0;
}

/* CHECK(cond, fmt, ...): cond must hold; the message explains a failure. */
#define CHECK(cond, ...)                                                       \
    do {                                                                       \
        char check_detail_[512];                                               \
        snprintf(check_detail_, sizeof check_detail_, __VA_ARGS__);           \
        check_record((cond) ? 1 : 0, __FILE__, __LINE__, #cond,               \
                     check_detail_);                                           \
    } while (0)

/* CHECK_REL(x, ref, rtol, what): |x - ref| <= rtol * |ref|, both finite. */
#define CHECK_REL(x, ref, rtol, what)                                          \
    do {                                                                       \
        double cx_ = (x), cr_ = (ref), ct_ = (rtol);                           \
        char check_detail_[512];                                               \
        snprintf(check_detail_, sizeof check_detail_,                         \
                 "%s: got %.17g, want %.17g (rtol %.3g)", (what), cx_, cr_,    \
                 ct_);                                                         \
        check_record(isfinite(cx_) && fabs(cx_ - cr_) <= ct_ * fabs(cr_),     \
                     __FILE__, __LINE__, #x " ~ " #ref, check_detail_);        \
    } while (0)

/* CHECK_ABS(x, ref, atol, what): |x - ref| <= atol, both finite. */
#define CHECK_ABS(x, ref, atol, what)                                          \
    do {                                                                       \
        double cx_ = (x), cr_ = (ref), ct_ = (atol);                           \
        char check_detail_[512];                                               \
        snprintf(check_detail_, sizeof check_detail_,                         \
                 "%s: got %.17g, want %.17g (atol %.3g)", (what), cx_, cr_,    \
                 ct_);                                                         \
        check_record(isfinite(cx_) && fabs(cx_ - cr_) <= ct_, __FILE__,       \
                     __LINE__, #x " ~ " #ref, check_detail_);                  \
    } while (0)

/* Prints the closing line and returns the process exit status. */
static inline int
check_summary(const char *name)
{
    printf("%s: %d passed, %d failed\n", name, check_passed_count,
           check_failed_count);
    return check_failed_count ? 1 : 0;
}

#endif /* CFACS_TESTS_CHECK_H */
