/*
 * config.c - settings of the daemon from defaults, environment and flags.
 *
 * One table lists every option with its kind and bounds, so the flag, the
 * environment variable (CFACSD_ + upper-case name, '-' as '_') and the
 * help text cannot drift apart. Numbers are read with strtoll/strtod and
 * end-pointer checks; nothing is silently clamped.
 */
#include "server/config.h"

#include <arpa/inet.h>
#include <ctype.h>
#include <errno.h>
#include <netinet/in.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

enum opt_kind { OPT_INT, OPT_LONG, OPT_SIZE, OPT_I64, OPT_SPECIAL,
                OPT_BOOL, OPT_PATH };

struct opt {
    const char *name;  /* flag without "--" */
    enum opt_kind kind; /* how the value is read */
    size_t offset;     /* member of struct config */
    long long lo, hi;  /* accepted range (numbers) */
};

#define OFF(m) offsetof(struct config, m)

static const struct opt options[] = {
    {"listen", OPT_SPECIAL, 0, 0, 0},
    {"workers", OPT_INT, OFF(workers), 1, 256},
    {"job-workers", OPT_INT, OFF(job_workers), 0, 256},
    {"io-threads", OPT_INT, OFF(io_threads), 1, 64},
    {"queue-max", OPT_INT, OFF(queue_max), 0, 1000000},
    {"job-queue-max", OPT_LONG, OFF(job_queue_max), 1, 100000000},
    {"db", OPT_SPECIAL, 0, 0, 0},
    {"body-max", OPT_SIZE, OFF(body_max), 1024, (long long)1 << 30},
    {"body-memory", OPT_SIZE, OFF(body_memory), 1024, (long long)1 << 40},
    {"deadline-ms", OPT_INT, OFF(deadline_ms), 1, 86400000},
    {"job-deadline-ms", OPT_INT, OFF(job_deadline_ms), 1, 86400000},
    {"connection-timeout", OPT_INT, OFF(connection_timeout_s), 1, 86400},
    {"max-connections", OPT_INT, OFF(max_connections), 1, 100000},
    {"header-timeout-ms", OPT_INT, OFF(header_timeout_ms), 100, 86400000},
    {"body-timeout-ms", OPT_INT, OFF(body_timeout_ms), 100, 86400000},
    {"per-ip-connections", OPT_INT, OFF(per_ip_connections), 1, 100000},
    {"connection-memory", OPT_SIZE, OFF(connection_memory), 8192,
     (long long)16 << 20},
    {"worker-stack", OPT_SIZE, OFF(worker_stack), 256 * 1024,
     (long long)1 << 30},
    {"lease-ms", OPT_INT, OFF(lease_ms), 100, 86400000},
    {"retention", OPT_I64, OFF(retention_s), 1, (long long)1 << 40},
    {"max-attempts", OPT_INT, OFF(max_attempts), 1, 100},
    {"drain-timeout-ms", OPT_INT, OFF(drain_timeout_ms), 0, 86400000},
    {"cors-origins", OPT_SPECIAL, 0, 0, 0},
    {"log-format", OPT_SPECIAL, 0, 0, 0},
    {"log-requests", OPT_SPECIAL, 0, 0, 0},
    {"tokens", OPT_PATH, OFF(tokens), 0, 0},
    {"insecure-no-auth", OPT_BOOL, OFF(insecure_no_auth), 0, 0},
    {"allowed-hosts", OPT_SPECIAL, 0, 0, 0},
    {"tls-cert", OPT_PATH, OFF(tls_cert), 0, 0},
    {"tls-key", OPT_PATH, OFF(tls_key), 0, 0},
    {"allow-root", OPT_BOOL, OFF(allow_root), 0, 0},
};

#define N_OPTIONS (sizeof options / sizeof options[0])

void
config_default(struct config *c)
{
    memset(c, 0, sizeof *c);
    snprintf(c->host, sizeof c->host, "127.0.0.1");
    c->port = 8080;
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    /* at least 2, so that the default job_workers (workers - 1) leaves
     * one worker for synchronous requests while jobs run */
    c->workers = cores > 2 && cores <= 256 ? (int)cores : 2;
    c->job_workers = 0; /* 0: workers - 1 (pool.h) */
    c->io_threads = 2;
    c->queue_max = 64;
    c->job_queue_max = 100000;
    snprintf(c->db, sizeof c->db, "data/cfacs.db");
    c->body_max = (size_t)16 << 20;
    c->body_memory = (size_t)256 << 20;
    c->deadline_ms = 30000;
    c->job_deadline_ms = 300000;
    c->connection_timeout_s = 30;
    c->max_connections = 256;
    c->header_timeout_ms = 10000;
    c->body_timeout_ms = 60000;
    c->per_ip_connections = 64;
    c->connection_memory = (size_t)64 << 10;
    c->worker_stack = (size_t)8 << 20;
    c->lease_ms = 30000;
    c->retention_s = 7 * 86400;
    c->max_attempts = 3;
    c->drain_timeout_ms = 30000;
    c->log_format = CONFIG_LOG_TEXT;
    c->log_requests = true;
}

/* "host:port", "[v6]:port" or ":port" into c. */
static enum cf_status
parse_listen(struct config *c, const char *v, struct cf_error *err)
{
    const char *colon = strrchr(v, ':');
    if (!colon)
        return CF_ERROR(err, CF_EINVAL, "--listen %s: expected HOST:PORT", v);
    size_t hl = (size_t)(colon - v);
    const char *h = v;
    if (hl >= 2 && v[0] == '[' && v[hl - 1] == ']') {
        h = v + 1;
        hl -= 2;
    }
    if (hl >= sizeof c->host)
        return CF_ERROR(err, CF_EINVAL, "--listen %s: host too long", v);
    char *end = NULL;
    errno = 0;
    long p = strtol(colon + 1, &end, 10);
    if (errno || end == colon + 1 || *end || p < 0 || p > 65535)
        return CF_ERROR(err, CF_EINVAL, "--listen %s: port must be 0..65535",
                        v);
    if (hl == 0) {
        snprintf(c->host, sizeof c->host, "127.0.0.1");
    } else {
        memcpy(c->host, h, hl);
        c->host[hl] = '\0';
    }
    c->port = (int)p;
    return CF_OK;
}

/* A comma-separated list into max strings of size bytes each (list is
 * max * size chars); *n receives the count. flag names the option. */
static enum cf_status
parse_list(const char *flag, const char *v, char *list, int max,
           size_t size, int *n, struct cf_error *err)
{
    *n = 0;
    while (*v) {
        const char *comma = strchr(v, ',');
        size_t len = comma ? (size_t)(comma - v) : strlen(v);
        while (len > 0 && v[0] == ' ') {
            v++;
            len--;
        }
        while (len > 0 && v[len - 1] == ' ')
            len--;
        if (len > 0) {
            if (*n == max)
                return CF_ERROR(err, CF_EINVAL, "--%s: more than %d names",
                                flag, max);
            if (len >= size)
                return CF_ERROR(err, CF_EINVAL, "--%s: a name longer than "
                                "%zu bytes", flag, size - 1);
            char *dst = list + (size_t)*n * size;
            memcpy(dst, v, len);
            dst[len] = '\0';
            (*n)++;
        }
        if (!comma)
            break;
        v = comma + 1;
    }
    return CF_OK;
}

/* A number with an optional K/M/G suffix (sizes only). */
static enum cf_status
parse_number(const struct opt *o, const char *v, long long *out,
             struct cf_error *err)
{
    char *end = NULL;
    errno = 0;
    long long x = strtoll(v, &end, 10);
    if (errno || end == v)
        return CF_ERROR(err, CF_EINVAL, "--%s %s: not a number", o->name, v);
    if (o->kind == OPT_SIZE && *end) {
        int shift = *end == 'K' || *end == 'k'   ? 10
                    : *end == 'M' || *end == 'm' ? 20
                    : *end == 'G' || *end == 'g' ? 30
                                                 : -1;
        if (shift < 0 || end[1] || x > (1LL << 40))
            return CF_ERROR(err, CF_EINVAL, "--%s %s: use bytes or a K, M "
                            "or G suffix", o->name, v);
        x <<= shift;
        end++;
    }
    if (*end)
        return CF_ERROR(err, CF_EINVAL, "--%s %s: not a number", o->name, v);
    if (x < o->lo || x > o->hi)
        return CF_ERROR(err, CF_EINVAL, "--%s %s: must be in %lld..%lld",
                        o->name, v, o->lo, o->hi);
    *out = x;
    return CF_OK;
}

static enum cf_status
apply_special(struct config *c, const struct opt *o, const char *v,
              struct cf_error *err)
{
    if (!strcmp(o->name, "listen"))
        return parse_listen(c, v, err);
    if (!strcmp(o->name, "cors-origins"))
        return parse_list(o->name, v, &c->origins[0][0], CONFIG_MAX_ORIGINS,
                          CONFIG_ORIGIN_SIZE, &c->n_origins, err);
    if (!strcmp(o->name, "allowed-hosts"))
        return parse_list(o->name, v, &c->allowed_hosts[0][0],
                          CONFIG_MAX_HOSTS, CONFIG_HOST_SIZE,
                          &c->n_allowed_hosts, err);
    if (!strcmp(o->name, "db")) {
        if (!*v || strlen(v) >= sizeof c->db)
            return CF_ERROR(err, CF_EINVAL, "--db: path empty or longer than "
                            "%zu bytes", sizeof c->db - 1);
        snprintf(c->db, sizeof c->db, "%s", v);
        return CF_OK;
    }
    if (!strcmp(o->name, "log-format")) {
        if (!strcmp(v, "text") || !strcmp(v, "json")) {
            c->log_format = v[0] == 'j' ? CONFIG_LOG_JSON : CONFIG_LOG_TEXT;
            return CF_OK;
        }
        return CF_ERROR(err, CF_EINVAL, "--log-format %s: text or json", v);
    }
    /* log-requests */
    if (!strcmp(v, "on") || !strcmp(v, "off")) {
        c->log_requests = v[1] == 'n';
        return CF_OK;
    }
    return CF_ERROR(err, CF_EINVAL, "--%s %s: on or off", o->name, v);
}

static enum cf_status
apply(struct config *c, const struct opt *o, const char *v,
      struct cf_error *err)
{
    if (o->kind == OPT_SPECIAL)
        return apply_special(c, o, v, err);
    char *p = (char *)c + o->offset;
    if (o->kind == OPT_PATH) {
        if (!*v || strlen(v) >= CONFIG_PATH_SIZE)
            return CF_ERROR(err, CF_EINVAL, "--%s: path empty or longer "
                            "than %d bytes", o->name, CONFIG_PATH_SIZE - 1);
        snprintf(p, CONFIG_PATH_SIZE, "%s", v);
        return CF_OK;
    }
    if (o->kind == OPT_BOOL) {
        bool on = !strcmp(v, "on") || !strcmp(v, "1") || !strcmp(v, "true");
        bool off = !strcmp(v, "off") || !strcmp(v, "0") || !strcmp(v, "false");
        if (!on && !off)
            return CF_ERROR(err, CF_EINVAL, "--%s=%s: on or off", o->name, v);
        *(bool *)(void *)p = on;
        return CF_OK;
    }
    long long x = 0;
    enum cf_status st = parse_number(o, v, &x, err);
    if (st != CF_OK)
        return st;
    if (o->kind == OPT_INT)
        *(int *)(void *)p = (int)x;
    else if (o->kind == OPT_LONG)
        *(long *)(void *)p = (long)x;
    else if (o->kind == OPT_SIZE)
        *(size_t *)(void *)p = (size_t)x;
    else
        *(int64_t *)(void *)p = (int64_t)x;
    return CF_OK;
}

static const struct opt *
find_option(const char *name, size_t len)
{
    for (size_t k = 0; k < N_OPTIONS; k++)
        if (strlen(options[k].name) == len &&
            !strncmp(options[k].name, name, len))
            return &options[k];
    return NULL;
}

static enum cf_status
apply_environment(struct config *c, struct cf_error *err)
{
    for (size_t k = 0; k < N_OPTIONS; k++) {
        char var[64] = "CFACSD_";
        size_t j = strlen(var);
        for (const char *s = options[k].name; *s && j + 1 < sizeof var; s++)
            var[j++] = *s == '-' ? '_' : (char)toupper((unsigned char)*s);
        var[j] = '\0';
        const char *v = getenv(var);
        if (!v)
            continue;
        enum cf_status st = apply(c, &options[k], v, err);
        if (st != CF_OK)
            return CF_ERROR(err, st, "%s: %s", var, err ? err->msg : "");
    }
    return CF_OK;
}

enum cf_status
config_parse(struct config *c, int argc, char **argv, bool *help,
             struct cf_error *err)
{
    *help = false;
    enum cf_status st = apply_environment(c, err);
    if (st != CF_OK)
        return st;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            *help = true;
            return CF_OK;
        }
        if (strncmp(a, "--", 2) != 0)
            return CF_ERROR(err, CF_EINVAL, "unexpected argument %s", a);
        const char *eq = strchr(a + 2, '=');
        size_t len = eq ? (size_t)(eq - a - 2) : strlen(a + 2);
        const struct opt *o = find_option(a + 2, len);
        if (!o)
            return CF_ERROR(err, CF_EINVAL, "unknown option %s (see --help)",
                            a);
        const char *v = eq ? eq + 1 : o->kind == OPT_BOOL ? "on"
                                    : (i + 1 < argc ? argv[++i] : NULL);
        if (!v)
            return CF_ERROR(err, CF_EINVAL, "--%s needs a value", o->name);
        st = apply(c, o, v, err);
        if (st != CF_OK)
            return st;
    }
    if (c->job_workers > c->workers)
        return CF_ERROR(err, CF_EINVAL, "--job-workers %d exceeds --workers "
                        "%d", c->job_workers, c->workers);
    if ((c->tls_cert[0] != '\0') != (c->tls_key[0] != '\0'))
        return CF_ERROR(err, CF_EINVAL, "--tls-cert and --tls-key go "
                        "together");
    return CF_OK;
}

bool
config_is_loopback(const struct config *c)
{
    struct in_addr a4;
    struct in6_addr a6;
    if (inet_pton(AF_INET, c->host, &a4) == 1)
        return (ntohl(a4.s_addr) >> 24) == 127;
    if (inet_pton(AF_INET6, c->host, &a6) == 1)
        return IN6_IS_ADDR_LOOPBACK(&a6);
    return false;
}

/* Whether the listen address is a wildcard (every interface). */
static bool
is_wildcard(const struct config *c)
{
    struct in_addr a4;
    struct in6_addr a6;
    if (inet_pton(AF_INET, c->host, &a4) == 1)
        return a4.s_addr == htonl(INADDR_ANY);
    if (inet_pton(AF_INET6, c->host, &a6) == 1)
        return IN6_IS_ADDR_UNSPECIFIED(&a6);
    return false;
}

/* The name part of a Host value ("[::1]:80" -> "::1", "a.b:80" -> "a.b")
 * into buf; false when it is malformed or too long. */
static bool
host_name(const char *host, char *buf, size_t size)
{
    const char *s = host, *e;
    if (*s == '[') {
        e = strchr(s, ']');
        if (!e || (e[1] && e[1] != ':'))
            return false;
        s++;
    } else {
        e = strchr(s, ':');
        if (!e)
            e = s + strlen(s);
    }
    size_t n = (size_t)(e - s);
    if (n == 0 || n >= size)
        return false;
    memcpy(buf, s, n);
    buf[n] = '\0';
    for (size_t k = 0; k < n; k++)
        if (buf[k] <= ' ' || buf[k] == '/' || buf[k] == '@')
            return false;
    return true;
}

static bool
is_ip_literal(const char *name)
{
    unsigned char b[sizeof(struct in6_addr)];
    return inet_pton(AF_INET, name, b) == 1 || inet_pton(AF_INET6, name, b) == 1;
}

bool
config_is_host_allowed(const struct config *c, const char *host)
{
    if (!host)
        return true;
    char name[CONFIG_HOST_SIZE];
    if (!host_name(host, name, sizeof name))
        return false;
    for (int k = 0; k < c->n_allowed_hosts; k++)
        if (!strcmp(c->allowed_hosts[k], "*") ||
            !strcasecmp(c->allowed_hosts[k], name))
            return true;
    if (!strcasecmp(name, c->host))
        return true;
    if (config_is_loopback(c) && !strcasecmp(name, "localhost"))
        return true;
    return is_wildcard(c) && is_ip_literal(name);
}

bool
config_is_origin_allowed(const struct config *c, const char *origin)
{
    if (!origin)
        return false;
    for (int k = 0; k < c->n_origins; k++)
        if (!strcmp(c->origins[k], "*") || !strcmp(c->origins[k], origin))
            return true;
    return false;
}

const char *
config_usage(void)
{
    return "usage: cfacsd [options]\n"
           "Every option can also be set as CFACSD_<NAME> in the environment\n"
           "(upper case, '-' as '_'); flags win over the environment.\n"
           "  --listen HOST:PORT        address (127.0.0.1:8080; port 0 picks\n"
           "                            a free port, printed on stdout)\n"
           "  --workers N               worker threads (one per core, >= 2)\n"
           "  --job-workers N           most workers on job variants at once\n"
           "                            (0 = workers - 1: one stays free for\n"
           "                            synchronous requests; 1 if --workers 1)\n"
           "  --io-threads N            HTTP I/O threads (2)\n"
           "  --queue-max N             synchronous requests waiting (64);\n"
           "                            beyond it: 503 at once\n"
           "  --job-queue-max N         queued job variants (100000)\n"
           "  --db PATH                 SQLite job store (data/cfacs.db)\n"
           "  --body-max BYTES          request body limit (16M)\n"
           "  --body-memory BYTES       bodies held at once, all requests\n"
           "                            (256M); past it 503 at header time\n"
           "  --deadline-ms MS          synchronous request deadline (30000)\n"
           "  --job-deadline-ms MS      one job variant's deadline (300000)\n"
           "  --connection-timeout S    idle connection timeout (30)\n"
           "  --max-connections N       open connections (256); at the limit\n"
           "                            the oldest one still sending headers\n"
           "                            is closed for a new one, or the new\n"
           "                            one is refused at once\n"
           "  --header-timeout-ms MS    time for a request's headers (10000)\n"
           "  --body-timeout-ms MS      time for its body after them (60000)\n"
           "  --per-ip-connections N    open connections per address (64)\n"
           "  --connection-memory BYTES header memory per connection (64K)\n"
           "  --worker-stack BYTES      worker thread stack (8M)\n"
           "  --lease-ms MS             job variant lease (30000)\n"
           "  --retention S             keep finished jobs (604800)\n"
           "  --max-attempts N          claims of a variant before it fails\n"
           "                            (3)\n"
           "  --drain-timeout-ms MS     SIGTERM: wait for work (30000)\n"
           "  --cors-origins LIST       comma-separated allowed origins\n"
           "                            (* = any)\n"
           "  --log-format text|json    log line format (text)\n"
           "  --log-requests on|off     one log line per request (on)\n"
           "  --tokens FILE             bearer tokens (lines of SHA256HEX\n"
           "                            PRINCIPAL SCOPES; see `cfacsd token\n"
           "                            new`); reread on SIGHUP. Without it\n"
           "                            there is no authentication, allowed\n"
           "                            only on a loopback --listen\n"
           "  --insecure-no-auth        allow a non-loopback --listen\n"
           "                            without --tokens\n"
           "  --allowed-hosts LIST      Host names served besides the listen\n"
           "                            address (and localhost on loopback)\n"
           "  --tls-cert FILE           PEM certificate chain: serve HTTPS\n"
           "  --tls-key FILE            its PEM private key (both reread on\n"
           "                            SIGHUP)\n"
           "  --allow-root              run even as root (uid 0)\n"
           "\n"
           "       cfacsd token new NAME --scopes LIST\n"
           "  prints a new token and the line for the --tokens file; scopes:\n"
           "  smooth, jobs:submit, jobs:read, metrics, admin\n";
}
