/*
 * status.c - message table for enum cf_status and the error-record helpers.
 *
 * The table is indexed by code and bounds-checked; messages are formatted
 * with vsnprintf into the caller's record, never to a global.
 */
#include "status.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static const char *const status_messages[CF_STATUS_COUNT] = {
    [CF_OK] = "success",
    [CF_EINVAL] = "invalid input",
    [CF_ENOMEM] = "out of memory",
    [CF_ELIMIT] = "limit exceeded",
    [CF_ENUMERIC] = "numerical failure",
    [CF_EPARSE] = "malformed input",
    [CF_EINTERNAL] = "internal error",
    [CF_EMAXITER] = "iteration limit reached",
    [CF_EIO] = "input/output error",
};

const char *
cf_status_str(int code)
{
    if (code < 0 || code >= CF_STATUS_COUNT || !status_messages[code])
        return "unknown status";
    return status_messages[code];
}

void
cf_error_init(struct cf_error *err)
{
    if (!err)
        return;
    err->code = CF_OK;
    err->msg[0] = '\0';
    err->file = NULL;
    err->line = 0;
}

enum cf_status
cf_error_set_at(struct cf_error *err, const char *file, int line,
                enum cf_status code, const char *fmt, ...)
{
    if (!err)
        return code;
    err->code = code;
    err->file = file;
    err->line = line;
    va_list ap;
    va_start(ap, fmt);
    int len = vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
    if (len < 0)
        err->msg[0] = '\0';
    return code;
}
