/*
 * fsync_delay.c - an LD_PRELOAD library for `make bench-jobs` that makes
 * every fsync and fdatasync of the process it is loaded into take
 * CFACS_FSYNC_DELAY_MS milliseconds longer (default 5), standing in for
 * slow or networked storage (a cloud volume, a remote database with
 * synchronous commit). The real call runs after the pause, so the data
 * is as durable as without the library. Counts are printed to stderr at
 * exit when CFACS_FSYNC_REPORT is set.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static atomic_long syncs;

static void
pause_ms(void)
{
    const char *v = getenv("CFACS_FSYNC_DELAY_MS");
    long ms = v ? strtol(v, NULL, 10) : 5;
    if (ms <= 0 || ms > 10000)
        return;
    struct timespec ts = {ms / 1000, (ms % 1000) * 1000000L};
    while (nanosleep(&ts, &ts) != 0) {
    }
}

int fsync(int fd);
int fdatasync(int fd);

int
fsync(int fd)
{
    static int (*real)(int);
    if (!real)
        *(void **)&real = dlsym(RTLD_NEXT, "fsync");
    atomic_fetch_add(&syncs, 1);
    pause_ms();
    return real ? real(fd) : -1;
}

int
fdatasync(int fd)
{
    static int (*real)(int);
    if (!real)
        *(void **)&real = dlsym(RTLD_NEXT, "fdatasync");
    atomic_fetch_add(&syncs, 1);
    pause_ms();
    return real ? real(fd) : -1;
}

__attribute__((destructor)) static void
report(void)
{
    if (getenv("CFACS_FSYNC_REPORT"))
        fprintf(stderr, "fsync_delay: %ld syncs\n", atomic_load(&syncs));
}
