/*
 * status.h - status codes and the error record shared by every cfacs layer.
 *
 * Every fallible function returns an enum cf_status and, when given a
 * non-NULL struct cf_error, fills it with the code and a specific message.
 * Codes are never renumbered or reused; new ones are added last. Numerical
 * outcomes ("epsilon not reached") are not errors: they are reported in the
 * result structs of a CF_OK call. Reentrant: no global state.
 */
#ifndef CF_STATUS_H
#define CF_STATUS_H

#include <stddef.h>

#if defined(__GNUC__)
#define CF_WARN_UNUSED __attribute__((warn_unused_result))
#define CF_PRINTF(fmt, args) __attribute__((format(printf, fmt, args)))
#else
#define CF_WARN_UNUSED
#define CF_PRINTF(fmt, args)
#endif

enum cf_status {
    CF_OK = 0,        /* success */
    CF_EINVAL = 1,    /* invalid argument or input data */
    CF_ENOMEM = 2,    /* out of memory */
    CF_ELIMIT = 3,    /* a size or count limit was exceeded */
    CF_ENUMERIC = 4,  /* numerical failure (factorization, non-finite) */
    CF_EPARSE = 5,    /* malformed text input (file or JSON) */
    CF_EINTERNAL = 6, /* an internal invariant failed (a bug) */
    CF_EMAXITER = 7,  /* an iteration limit was hit without convergence */
    CF_EIO = 8,       /* reading or writing a file failed */
    CF_STATUS_COUNT   /* number of codes; not a code */
};

#define CF_ERROR_MSG_SIZE 256

/* An error record: the code, a message naming the offending item, and the
 * source location that raised it (for bug reports, not for users). */
struct cf_error {
    enum cf_status code;         /* CF_OK when no error was recorded */
    char msg[CF_ERROR_MSG_SIZE]; /* specific, human-readable message */
    const char *file;            /* source file that set the error */
    int line;                    /* source line that set the error */
};

/* Returns a static, never-NULL description of a status code ("unknown
 * status" for values out of range). */
const char *cf_status_str(int code);

/* Resets an error record to CF_OK with an empty message. NULL is a no-op. */
void cf_error_init(struct cf_error *err);

/* Records code and a printf-style message in err (NULL-safe) and returns
 * code, so call sites can write `return cf_error_set(...)`. Use the
 * CF_ERROR macro, which adds the source location. */
enum cf_status cf_error_set_at(struct cf_error *err, const char *file, int line,
                               enum cf_status code, const char *fmt, ...)
    CF_PRINTF(5, 6);

#define CF_ERROR(err, code, ...)                                               \
    cf_error_set_at((err), __FILE__, __LINE__, (code), __VA_ARGS__)

#endif /* CF_STATUS_H */
