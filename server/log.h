/*
 * log.h - structured one-line logs on stderr: a timestamp, a level, an
 * event name and key/value fields, as `key=value` text or as one JSON
 * object per line (--log-format). Each line is written with one write(2),
 * so lines from different threads never interleave. The logger is plain
 * data set up before threads start and read-only afterwards.
 */
#ifndef CFACS_SERVER_LOG_H
#define CFACS_SERVER_LOG_H

#include "server/config.h"

enum log_level { LOG_DEBUG = 0, LOG_INFO = 1, LOG_WARN = 2, LOG_ERROR = 3 };

enum log_kind { LOG_STR, LOG_INT, LOG_NUM };

/* One field of a log line. */
struct log_field {
    const char *key;   /* name (plain ASCII) */
    enum log_kind kind; /* which value member is used */
    const char *s;     /* LOG_STR (NULL written as empty) */
    long long i;       /* LOG_INT */
    double d;          /* LOG_NUM */
};

struct logger {
    enum config_log_format format; /* text or json */
    int fd;                        /* where lines go (2) */
};

/* Field constructors. */
struct log_field log_str(const char *key, const char *value);
struct log_field log_int(const char *key, long long value);
struct log_field log_num(const char *key, double value);

/* Writes one line: event and n fields. Values are escaped (JSON) or quoted
 * when they hold spaces, quotes or control characters (text). Lines longer
 * than 4 KiB are cut. Thread-safe. */
void log_write(const struct logger *lg, enum log_level level,
               const char *event, int n, const struct log_field *fields);

#endif /* CFACS_SERVER_LOG_H */
