/*
 * harness.c - the daemon under test as a child process (see harness.h).
 *
 * Each daemon lives in its own mkdtemp folder (database + log). The child
 * asks the kernel to SIGKILL it when the test's main thread dies
 * (PR_SET_PDEATHSIG), so no daemon outlives a crashed or killed test; an
 * atexit handler and the handlers of the usual termination signals kill
 * the children too and remove the folders (the signal path with
 * async-signal-safe calls only: kill, unlink, rmdir).
 */
#include "tests/http/harness.h"

#include <curl/curl.h>
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#define MAX_DAEMONS 32
#define START_TIMEOUT_MS 20000 /* sanitizer builds start slowly */

static char root[PATH_MAX];
static char build[PATH_MAX];
static char program[64] = "test";

/* Daemons alive (not destroyed); slots read by the signal handler. */
static struct hdaemon *registry[MAX_DAEMONS];
static volatile pid_t slot_pid[MAX_DAEMONS];
static char slot_dir[MAX_DAEMONS][256];
static volatile sig_atomic_t slot_used[MAX_DAEMONS];
static bool keep_tmp;

/* Files a daemon folder may hold, for the signal-safe removal. */
static const char *const folder_files[] = {
    "x.db", "x.db-wal", "x.db-shm", "x.db-journal", "cfacsd.log"};

const char *
harness_root(void)
{
    return root;
}

const char *
harness_build(void)
{
    return build;
}

const char *
harness_program(void)
{
    return program;
}

/* Appends src to dst (size bytes) with plain loops (signal-safe). */
static void
safe_cat(char *dst, size_t size, const char *src)
{
    size_t n = 0;
    while (n < size && dst[n])
        n++;
    while (*src && n + 1 < size)
        dst[n++] = *src++;
    if (n < size)
        dst[n] = '\0';
}

static void
remove_folder_safe(const char *dir)
{
    for (size_t k = 0; k < sizeof folder_files / sizeof folder_files[0];
         k++) {
        char p[320] = "";
        safe_cat(p, sizeof p, dir);
        safe_cat(p, sizeof p, "/");
        safe_cat(p, sizeof p, folder_files[k]);
        unlink(p);
    }
    rmdir(dir);
}

static void
on_fatal_signal(int sig)
{
    for (int k = 0; k < MAX_DAEMONS; k++) {
        if (!slot_used[k])
            continue;
        if (slot_pid[k] > 0)
            kill(slot_pid[k], SIGKILL);
        if (!keep_tmp)
            remove_folder_safe(slot_dir[k]);
    }
    signal(sig, SIG_DFL);
    raise(sig);
}

static void
at_exit_cleanup(void)
{
    for (int k = 0; k < MAX_DAEMONS; k++)
        if (registry[k])
            hd_destroy(registry[k]);
}

static bool
is_root(const char *dir)
{
    char p[PATH_MAX + 16];
    snprintf(p, sizeof p, "%s/openapi.yaml", dir);
    return access(p, R_OK) == 0;
}

/* $CFACS_ROOT, the current folder, or four levels above the program
 * (BUILD/tests/http/test_x). */
static int
find_root(void)
{
    const char *env = getenv("CFACS_ROOT");
    if (env && is_root(env)) {
        snprintf(root, sizeof root, "%s", env);
    } else if (getcwd(root, sizeof root) && is_root(root)) {
        /* the usual case: run from the repository */
    } else {
        ssize_t n = readlink("/proc/self/exe", root, sizeof root - 1);
        if (n <= 0)
            return -1;
        root[n] = '\0';
        for (int up = 0; up < 4; up++) {
            char *slash = strrchr(root, '/');
            if (!slash || slash == root)
                return -1;
            *slash = '\0';
        }
        if (!is_root(root))
            return -1;
    }
    char real[PATH_MAX];
    if (realpath(root, real))
        snprintf(root, sizeof root, "%s", real);
    return chdir(root) == 0 ? 0 : -1;
}

int
harness_init(const char *argv0)
{
    const char *base = argv0 ? strrchr(argv0, '/') : NULL;
    snprintf(program, sizeof program, "%s",
             base ? base + 1 : argv0 ? argv0 : "test");
    if (find_root() != 0) {
        fprintf(stderr, "%s: repository root (openapi.yaml) not found; run "
                "from the repository or set CFACS_ROOT\n", program);
        return -1;
    }
    const char *b = getenv("CFACS_BUILD");
    snprintf(build, sizeof build, "%s", b && *b ? b : "build");
    const char *keep = getenv("CFACS_KEEP_TMP");
    keep_tmp = keep && *keep && strcmp(keep, "0") != 0;
    curl_global_init(CURL_GLOBAL_DEFAULT);
    atexit(at_exit_cleanup);
    static const int sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGABRT};
    for (size_t k = 0; k < sizeof sigs / sizeof sigs[0]; k++)
        signal(sigs[k], on_fatal_signal);
    signal(SIGPIPE, SIG_IGN);
    return 0;
}

static int
register_daemon(struct hdaemon *d)
{
    for (int k = 0; k < MAX_DAEMONS; k++)
        if (!registry[k]) {
            registry[k] = d;
            snprintf(slot_dir[k], sizeof slot_dir[k], "%s", d->dir);
            slot_pid[k] = 0;
            slot_used[k] = 1;
            return 0;
        }
    return -1;
}

static int
slot_of(const struct hdaemon *d)
{
    for (int k = 0; k < MAX_DAEMONS; k++)
        if (registry[k] == d)
            return k;
    return -1;
}

static void
set_pid(struct hdaemon *d, pid_t pid)
{
    d->pid = pid;
    int k = slot_of(d);
    if (k >= 0)
        slot_pid[k] = pid;
}

static void
remove_folder(const char *dir)
{
    DIR *dp = opendir(dir);
    if (dp) {
        struct dirent *e;
        while ((e = readdir(dp)) != NULL) {
            if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
                continue;
            char p[PATH_MAX];
            snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
            unlink(p);
        }
        closedir(dp);
    }
    rmdir(dir);
}

static int
decode_status(int st)
{
    if (WIFEXITED(st))
        return WEXITSTATUS(st);
    if (WIFSIGNALED(st))
        return 128 + WTERMSIG(st);
    return -1;
}

int
hd_wait(struct hdaemon *d, int timeout_ms)
{
    if (d->pid <= 0)
        return d->last_status;
    double end = h_now() + timeout_ms / 1000.0;
    for (;;) {
        int st = 0;
        pid_t r = waitpid(d->pid, &st, WNOHANG);
        if (r == d->pid || (r < 0 && errno == ECHILD)) {
            d->last_status = r == d->pid ? decode_status(st) : -1;
            set_pid(d, 0);
            return d->last_status;
        }
        if (h_now() >= end)
            return -1;
        h_sleep_ms(5);
    }
}

bool
hd_alive(struct hdaemon *d)
{
    return d->pid > 0 && hd_wait(d, 0) == -1 && d->pid > 0;
}

void
hd_signal(struct hdaemon *d, int sig)
{
    if (d->pid > 0)
        kill(d->pid, sig);
}

int
hd_stop(struct hdaemon *d, int sig, int timeout_ms)
{
    if (d->pid <= 0)
        return d->last_status;
    kill(d->pid, sig);
    int rc = hd_wait(d, timeout_ms);
    if (rc == -1 && d->pid > 0) {
        fprintf(stderr, "harness: cfacsd %d did not exit within %d ms of "
                "signal %d; killing it\n", (int)d->pid, timeout_ms, sig);
        kill(d->pid, SIGKILL);
        hd_wait(d, 10000);
        return -1;
    }
    return rc;
}

/* The child: stdout to the pipe, stderr to the log, then exec. */
static void
child_exec(const struct hdaemon *d, int out_fd, char **argv, pid_t parent)
{
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent)
        _exit(126);
    int logfd = open(d->log, O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (logfd < 0 || dup2(out_fd, 1) < 0 || dup2(logfd, 2) < 0)
        _exit(126);
    close(out_fd);
    close(logfd);
    execv(argv[0], argv);
    static const char msg[] = "harness: cannot execute cfacsd\n";
    ssize_t ignored = write(2, msg, sizeof msg - 1);
    (void)ignored;
    _exit(127);
}

/* Reads the "listening http[s]://HOST:PORT" line; the port or -1. */
static int
read_port(int fd)
{
    char line[256];
    size_t n = 0;
    double end = h_now() + START_TIMEOUT_MS / 1000.0;
    while (n + 1 < sizeof line) {
        int left = (int)((end - h_now()) * 1000);
        struct pollfd p = {fd, POLLIN, 0};
        if (left <= 0 || poll(&p, 1, left) <= 0)
            return -1;
        ssize_t r = read(fd, line + n, 1);
        if (r <= 0)
            return -1;
        if (line[n] == '\n')
            break;
        n++;
    }
    line[n] = '\0';
    static const char pre[] = "listening http://127.0.0.1:";
    static const char pre_tls[] = "listening https://127.0.0.1:";
    size_t skip = !strncmp(line, pre, sizeof pre - 1) ? sizeof pre - 1
                  : !strncmp(line, pre_tls, sizeof pre_tls - 1)
                      ? sizeof pre_tls - 1
                      : 0;
    if (skip == 0) {
        fprintf(stderr, "harness: unexpected first line from cfacsd: %s\n",
                line);
        return -1;
    }
    char *endp = NULL;
    long port = strtol(line + skip, &endp, 10);
    return *endp == '\0' && port > 0 && port < 65536 ? (int)port : -1;
}

static long long
file_size(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 ? (long long)st.st_size : 0;
}

static int
spawn(struct hdaemon *d)
{
    char bin[2 * PATH_MAX + 16];
    h_detail(bin, sizeof bin, "%s%s%s/cfacsd", build[0] == '/' ? "" : root,
             build[0] == '/' ? "" : "/", build);
    static char listen_flag[] = "--listen", listen_addr[] = "127.0.0.1:0",
                db_flag[] = "--db", root_flag[] = "--allow-root";
    char *argv[HD_MAX_FLAGS + 8];
    int a = 0;
    argv[a++] = bin;
    argv[a++] = listen_flag;
    argv[a++] = listen_addr;
    argv[a++] = db_flag;
    argv[a++] = d->db;
    /* CI runs the tests as root; the daemon refuses uid 0 without this */
    if (geteuid() == 0)
        argv[a++] = root_flag;
    for (int k = 0; k < d->n_flags; k++)
        argv[a++] = d->flags[k];
    argv[a] = NULL;
    int fds[2];
    if (pipe(fds) != 0)
        return -1;
    fcntl(fds[0], F_SETFD, FD_CLOEXEC);
    fcntl(fds[1], F_SETFD, FD_CLOEXEC);
    d->log_mark = file_size(d->log);
    pid_t parent = getpid();
    pid_t pid = fork();
    if (pid < 0) {
        close(fds[0]);
        close(fds[1]);
        return -1;
    }
    if (pid == 0)
        child_exec(d, fds[1], argv, parent);
    close(fds[1]);
    set_pid(d, pid);
    d->port = read_port(fds[0]);
    close(fds[0]);
    if (d->port < 0) {
        fprintf(stderr, "harness: %s did not come up (exit %d)\n", bin,
                hd_stop(d, SIGKILL, 5000));
        hd_log_tail(d, 30);
        return -1;
    }
    return 0;
}

static void
set_flags(struct hdaemon *d, const char *const *flags)
{
    for (int k = 0; k < d->n_flags; k++)
        free(d->flags[k]);
    d->n_flags = 0;
    for (int k = 0; flags && flags[k] && k < HD_MAX_FLAGS; k++)
        d->flags[d->n_flags++] = strdup(flags[k]);
}

struct hdaemon *
hd_start(const char *const *flags)
{
    struct hdaemon *d = calloc(1, sizeof *d);
    if (!d)
        return NULL;
    d->last_status = -1;
    const char *tmp = getenv("TMPDIR");
    snprintf(d->dir, sizeof d->dir, "%s/cfacs-http-XXXXXX",
             tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(d->dir)) {
        fprintf(stderr, "harness: mkdtemp %s: %s\n", d->dir,
                strerror(errno));
        free(d);
        return NULL;
    }
    snprintf(d->db, sizeof d->db, "%s/x.db", d->dir);
    snprintf(d->log, sizeof d->log, "%s/cfacsd.log", d->dir);
    set_flags(d, flags);
    if (register_daemon(d) != 0 || spawn(d) != 0) {
        hd_destroy(d);
        return NULL;
    }
    return d;
}

int
hd_restart(struct hdaemon *d, const char *const *flags)
{
    if (d->pid > 0 && hd_alive(d)) {
        fprintf(stderr, "harness: restart of a running daemon\n");
        return -1;
    }
    if (flags)
        set_flags(d, flags);
    return spawn(d);
}

void
hd_log_tail(const struct hdaemon *d, int lines)
{
    size_t len = 0;
    char *text = h_read_file(d->log, &len);
    if (!text) {
        fprintf(stderr, "  (no daemon log at %s)\n", d->log);
        return;
    }
    size_t start = len;
    int seen = 0;
    while (start > 0) {
        if (text[start - 1] == '\n' && start != len && ++seen >= lines)
            break;
        start--;
    }
    fprintf(stderr, "  --- last %d lines of %s ---\n", lines, d->log);
    for (char *p = text + start; *p;) {
        char *nl = strchr(p, '\n');
        size_t n = nl ? (size_t)(nl - p) : strlen(p);
        fprintf(stderr, "  | %.*s\n", (int)(n > 400 ? 400 : n), p);
        p += n + (nl ? 1 : 0);
    }
    free(text);
}

bool
hd_log_contains(const struct hdaemon *d, const char *needle)
{
    size_t len = 0;
    char *text = h_read_file(d->log, &len);
    if (!text)
        return false;
    size_t from = d->log_mark >= 0 && (size_t)d->log_mark <= len
                      ? (size_t)d->log_mark
                      : 0;
    bool found = strstr(text + from, needle) != NULL;
    free(text);
    return found;
}

int
hd_sanitizer_reports(const struct hdaemon *d)
{
    static const char *const marks[] = {"ERROR: AddressSanitizer",
                                        "ERROR: LeakSanitizer",
                                        "WARNING: ThreadSanitizer",
                                        "runtime error:"};
    char *text = h_read_file(d->log, NULL);
    int n = 0;
    for (size_t k = 0; text && k < sizeof marks / sizeof marks[0]; k++)
        for (const char *p = strstr(text, marks[k]); p;
             p = strstr(p + 1, marks[k])) {
            const char *bol = p;
            while (bol > text && bol[-1] != '\n')
                bol--;
            fprintf(stderr, "  sanitizer in %s: %.300s\n", d->log, bol);
            n++;
        }
    free(text);
    return n;
}

void
hd_destroy(struct hdaemon *d)
{
    if (!d)
        return;
    if (d->pid > 0) {
        kill(d->pid, SIGKILL);
        hd_wait(d, 10000);
    }
    int k = slot_of(d);
    if (k >= 0) {
        slot_used[k] = 0;
        registry[k] = NULL;
    }
    if (!keep_tmp)
        remove_folder(d->dir);
    set_flags(d, NULL);
    free(d);
}
