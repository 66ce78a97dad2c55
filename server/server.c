/*
 * server.c - the small process-wide helpers declared in server.h: clocks
 * and random identifiers (request ids, job ids, the lease owner id), the
 * latter from getrandom(2) so ids never repeat across restarts.
 */
#include "server/server.h"

#include <stdio.h>
#include <sys/random.h>
#include <time.h>

int64_t
server_now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

int64_t
server_now_ms(void)
{
    return server_now_ns() / 1000000;
}

int64_t
server_wall_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (int64_t)ts.tv_sec * 1000 + ts.tv_nsec / 1000000;
}

void
server_random_hex(char *buf)
{
    unsigned char raw[16];
    size_t got = 0;
    while (got < sizeof raw) {
        ssize_t n = getrandom(raw + got, sizeof raw - got, 0);
        if (n > 0) {
            got += (size_t)n;
            continue;
        }
        /* getrandom cannot fail on Linux >= 3.17 once seeded; fall back to
         * the clock so an id is still produced */
        int64_t t = server_now_ns();
        for (; got < sizeof raw; got++)
            raw[got] = (unsigned char)(t >> (8 * (got % 8)));
    }
    static const char hex[] = "0123456789abcdef";
    for (size_t k = 0; k < sizeof raw; k++) {
        buf[2 * k] = hex[raw[k] >> 4];
        buf[2 * k + 1] = hex[raw[k] & 15];
    }
    buf[32] = '\0';
}
