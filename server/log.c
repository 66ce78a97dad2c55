/*
 * log.c - formatting of structured log lines (see log.h). A line is built
 * in a stack buffer and written with a single write(2); there is no lock
 * and no shared buffer.
 */
#include "server/log.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define LINE_MAX_BYTES 4096

struct line {
    char buf[LINE_MAX_BYTES];
    size_t len;
};

static void
put(struct line *l, const char *s, size_t n)
{
    if (l->len + n > sizeof l->buf - 2)
        n = sizeof l->buf - 2 - l->len;
    memcpy(l->buf + l->len, s, n);
    l->len += n;
}

static void
puts_(struct line *l, const char *s)
{
    put(l, s, strlen(s));
}

static void
put_escaped(struct line *l, const char *s, bool json)
{
    bool quote = json || !*s || strpbrk(s, " \"=\\") != NULL;
    for (const char *p = s; *p && !quote; p++)
        quote = (unsigned char)*p < 0x20;
    if (quote)
        put(l, "\"", 1);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        char tmp[8];
        if (*p == '"' || *p == '\\') {
            tmp[0] = '\\';
            tmp[1] = (char)*p;
            put(l, tmp, 2);
        } else if (*p < 0x20) {
            snprintf(tmp, sizeof tmp, "\\u%04x", *p);
            put(l, tmp, 6);
        } else {
            put(l, (const char *)p, 1);
        }
    }
    if (quote)
        put(l, "\"", 1);
}

struct log_field
log_str(const char *key, const char *value)
{
    struct log_field f = {key, LOG_STR, value, 0, 0.0};
    return f;
}

struct log_field
log_int(const char *key, long long value)
{
    struct log_field f = {key, LOG_INT, NULL, value, 0.0};
    return f;
}

struct log_field
log_num(const char *key, double value)
{
    struct log_field f = {key, LOG_NUM, NULL, 0, value};
    return f;
}

static void
put_value(struct line *l, const struct log_field *f, bool json)
{
    char tmp[64];
    if (f->kind == LOG_STR) {
        put_escaped(l, f->s ? f->s : "", json);
    } else if (f->kind == LOG_INT) {
        snprintf(tmp, sizeof tmp, "%lld", f->i);
        puts_(l, tmp);
    } else if (isfinite(f->d)) {
        snprintf(tmp, sizeof tmp, "%.6g", f->d);
        puts_(l, tmp);
    } else {
        puts_(l, json ? "null" : "nan");
    }
}

static void
put_time(struct line *l)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    struct tm tm;
    gmtime_r(&ts.tv_sec, &tm);
    char tmp[64];
    snprintf(tmp, sizeof tmp, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ",
             tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday, tm.tm_hour,
             tm.tm_min, tm.tm_sec, (int)(ts.tv_nsec / 1000000));
    puts_(l, tmp);
}

void
log_write(const struct logger *lg, enum log_level level, const char *event,
          int n, const struct log_field *fields)
{
    static const char *const names[] = {"debug", "info", "warn", "error"};
    const char *lvl = names[level >= LOG_DEBUG && level <= LOG_ERROR ? level
                                                                     : 1];
    bool json = lg->format == CONFIG_LOG_JSON;
    struct line l;
    l.len = 0;
    if (json) {
        puts_(&l, "{\"ts\":\"");
        put_time(&l);
        puts_(&l, "\",\"level\":\"");
        puts_(&l, lvl);
        puts_(&l, "\",\"event\":");
        put_escaped(&l, event, true);
    } else {
        put_time(&l);
        puts_(&l, " ");
        puts_(&l, lvl);
        puts_(&l, " ");
        put_escaped(&l, event, false);
    }
    for (int k = 0; k < n; k++) {
        puts_(&l, json ? ",\"" : " ");
        puts_(&l, fields[k].key);
        puts_(&l, json ? "\":" : "=");
        put_value(&l, &fields[k], json);
    }
    if (json)
        put(&l, "}", 1);
    l.buf[l.len++] = '\n';
    ssize_t w = write(lg->fd, l.buf, l.len);
    (void)w; /* a log line that cannot be written is dropped */
}
