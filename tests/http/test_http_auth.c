/*
 * test_http_auth.c - access control of a running build/cfacsd (issue 16,
 * docs/http-api.md "Access control"): bearer tokens minted by `cfacsd
 * token new` into a --tokens file, 401 / 403 answers, the open routes,
 * jobs owned by their principal (another principal's job is 404 on every
 * job route), idempotency keys per principal, a principal removed from
 * the file and SIGHUP, tokens absent from the log, the Host check against
 * DNS rebinding, and the start-up refusals (non-loopback without tokens,
 * root without --allow-root). All on 127.0.0.1.
 */
#include "../check.h"
#include "tests/http/harness.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

static struct hdaemon *D;
static char dir[128];    /* folder of the token file */
static char tokens[160]; /* the token file */
static char why[512];    /* h_problem's explanation */

enum { ALICE, BOB, CAROL, OPS, PROM, N_USERS };
static const char *const names[N_USERS] = {"alice", "bob", "carol", "ops",
                                           "prom"};
static const char *const scopes[N_USERS] = {"smooth,jobs:submit,jobs:read",
                                            "jobs:submit,jobs:read",
                                            "jobs:read", "admin", "metrics"};
static char tok[N_USERS][128];  /* the tokens */
static char line[N_USERS][256]; /* their token file lines */

static const char small_af[] =
    "{\"upper\":[[0,0],[0.25,0.05],[0.5,0.06],[0.75,0.04],[1,0.001]],"
    "\"lower\":[[0,0],[0.25,-0.04],[0.5,-0.05],[0.75,-0.03],[1,-0.001]]}";

/* Runs cmd through the shell; its output (stdout and stderr) into out,
 * the exit status returned (-1 when it did not run). */
static int
run(const char *cmd, char *out, size_t size)
{
    char full[2000];
    /* a daemon that wrongly started is stopped by timeout (exit 124) */
    snprintf(full, sizeof full, "timeout 20 %s", cmd);
    FILE *p = popen(full, "r");
    if (!p)
        return -1;
    size_t n = fread(out, 1, size - 1, p);
    out[n] = '\0';
    int st = pclose(p);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static const char *
cfacsd(void)
{
    static char path[1024];
    snprintf(path, sizeof path, "%s/%s/cfacsd", harness_root(),
             harness_build());
    return path;
}

/* `cfacsd token new` for every user: the token and the file line. */
static void
mint(void)
{
    for (int u = 0; u < N_USERS; u++) {
        char cmd[1400], out[1024];
        snprintf(cmd, sizeof cmd, "'%s' token new %s --scopes %s 2>/dev/null",
                 cfacsd(), names[u], scopes[u]);
        int rc = run(cmd, out, sizeof out);
        const char *t = strstr(out, "token: "), *l = strstr(out, "line:  ");
        CHECK(rc == 0 && t && l, "token new %s: %d %.200s", names[u], rc, out);
        if (!t || !l)
            continue;
        sscanf(t + 7, "%127s", tok[u]);
        const char *e = strchr(l + 7, '\n');
        snprintf(line[u], sizeof line[u], "%.*s",
                 (int)(e ? e - (l + 7) : (long)strlen(l + 7)), l + 7);
    }
    char out[512], cmd[1200];
    snprintf(cmd, sizeof cmd, "'%s' token new alice --scopes root 2>&1",
             cfacsd());
    CHECK(run(cmd, out, sizeof out) == 2 && strstr(out, "unknown scope"),
          "an unknown scope is refused: %.200s", out);
}

/* Writes the lines of the users whose bit is set in mask. */
static void
write_tokens(unsigned mask)
{
    FILE *f = fopen(tokens, "w");
    CHECK(f != NULL, "write %s", tokens);
    if (!f)
        return;
    fputs("# made by test_http_auth\n", f);
    for (int u = 0; u < N_USERS; u++)
        if (mask & (1u << u))
            fprintf(f, "%s\n", line[u]);
    fclose(f);
}

/* One request as user u (-1: no Authorization header; -2: a wrong
 * token), with an optional Idempotency-Key. */
static long
as(int u, const char *method, const char *path, const char *body,
   const char *key, struct hresp *r)
{
    char ah[200], kh[200];
    struct hreq rq = {.method = method, .path = path, .body = body};
    int h = 0;
    if (u >= 0) {
        snprintf(ah, sizeof ah, "Authorization: Bearer %s", tok[u]);
        rq.headers[h++] = ah;
    } else if (u == -2) {
        snprintf(ah, sizeof ah, "Authorization: Bearer cfacs_%064d", 7);
        rq.headers[h++] = ah;
    }
    if (key) {
        snprintf(kh, sizeof kh, "Idempotency-Key: %s", key);
        rq.headers[h++] = kh;
    }
    hc_do(D, &rq, r);
    return r->status;
}

/* Status only. */
static long
status_as(int u, const char *method, const char *path, const char *body)
{
    struct hresp r;
    long st = as(u, method, path, body, NULL, &r);
    hc_clear(&r);
    return st;
}

/* POST /v1/jobs as u; the id (64 bytes) and the status. */
static long
submit(int u, const char *name, const char *key, char *id, bool *replayed)
{
    char *body = h_fmt("{\"airfoil\":%s,\"recipe\":{\"preset\":\"cleanup\"},"
                       "\"name\":\"%s\"}",
                       small_af, name);
    struct hresp r;
    long st = as(u, NULL, "/v1/jobs", body, key, &r);
    cJSON *j = st == 202 || st == 200 ? hc_json(&r) : NULL;
    const char *s = hj_str(j, "id");
    snprintf(id, 64, "%s", s ? s : "");
    if (replayed)
        *replayed = h_header_is(&r, "Idempotent-Replayed", "true");
    cJSON_Delete(j);
    hc_clear(&r);
    free(body);
    return st;
}

/* R-AUTH-002: 401 with a Bearer challenge; R-AUTH-004: 403 with
 * insufficient_scope; the open routes. */
static unsigned
scenario_authentication(void)
{
    unsigned f = 0;
    struct hresp r;
    static const char *const closed[][2] = {
        {"GET", "/v1/jobs"},       {"POST", "/v1/smooth"},
        {"GET", "/metrics"},       {"GET", "/openapi.yaml"},
        {"GET", "/v1/presets"},    {"GET", "/v1/jobs/j-x/result"},
        {"DELETE", "/v1/jobs/j-x"}};
    for (size_t k = 0; k < sizeof closed / sizeof closed[0]; k++) {
        bool post = !strcmp(closed[k][0], "POST");
        as(-1, post ? NULL : closed[k][0], closed[k][1], post ? "{}" : NULL,
           NULL, &r);
        bool ok =
            h_problem(&r, 401, "unauthorized", closed[k][1], why, sizeof why);
        STEP(f, 0, ok, "%s %s without a token: %ld %s", closed[k][0],
             closed[k][1], r.status, why);
        const char *wa = hc_header(&r, "WWW-Authenticate");
        STEP(f, 0, wa && !strncmp(wa, "Bearer", 6), "WWW-Authenticate: %s",
             wa ? wa : "(none)");
        hc_clear(&r);
    }
    as(-2, NULL, "/v1/jobs", NULL, NULL, &r);
    const char *wa = hc_header(&r, "WWW-Authenticate");
    STEP(f, 1,
         h_problem(&r, 401, "unauthorized", "/v1/jobs", why, sizeof why) &&
             wa && strstr(wa, "invalid_token"),
         "a wrong token: %ld %s", r.status, wa ? wa : "");
    hc_clear(&r);

    /* a valid token without the route's scope */
    as(CAROL, NULL, "/v1/jobs", "{}", NULL, &r);
    wa = hc_header(&r, "WWW-Authenticate");
    STEP(f, 2,
         h_problem(&r, 403, "forbidden", "/v1/jobs", why, sizeof why) && wa &&
             strstr(wa, "insufficient_scope") && strstr(wa, "jobs:submit"),
         "carol (jobs:read) submits: %ld %s %s", r.status, why, wa ? wa : "");
    hc_clear(&r);
    STEP(f, 2, status_as(BOB, NULL, "/v1/smooth", "{}") == 403,
         "bob lacks smooth");
    STEP(f, 2, status_as(ALICE, "GET", "/metrics", NULL) == 403,
         "alice lacks metrics");
    STEP(f, 2, status_as(PROM, "GET", "/v1/jobs", NULL) == 403,
         "prom lacks jobs:read");
    STEP(f, 3, status_as(PROM, "GET", "/metrics", NULL) == 200,
         "prom reads /metrics");
    STEP(f, 3, status_as(OPS, "GET", "/metrics", NULL) == 200,
         "admin reads /metrics");
    STEP(f, 3,
         status_as(CAROL, "GET", "/openapi.yaml", NULL) == 200 &&
             status_as(PROM, "GET", "/v1/presets", NULL) == 200,
         "any valid token reads the spec and the presets");
    STEP(f, 3,
         status_as(-1, "GET", "/livez", NULL) == 200 &&
             status_as(-1, "GET", "/readyz", NULL) == 200 &&
             status_as(-2, "GET", "/livez", NULL) == 200,
         "health is open");
    STEP(f, 3, status_as(-1, "OPTIONS", "/v1/jobs", NULL) == 204,
         "CORS preflights are open");
    STEP(f, 3, status_as(-1, "GET", "/no/such/path", NULL) == 404,
         "an unknown path is 404 without a token");
    /* the synchronous route with its scope reaches the body checks */
    STEP(f, 3, status_as(ALICE, NULL, "/v1/smooth", "{") == 400,
         "alice's smooth passes authentication");
    return f;
}

/* R-AUTH-003: jobs of other principals do not exist for them. */
static unsigned
scenario_ownership(void)
{
    unsigned f = 0;
    char a[64], b[64];
    STEP(f, 0, submit(ALICE, "alice-job", NULL, a, NULL) == 202 && a[0],
         "alice submits");
    STEP(f, 0, submit(BOB, "bob-job", NULL, b, NULL) == 202 && b[0],
         "bob submits");
    cJSON *j = h_wait_job(D, a, 100); /* no token: NULL, checked below */
    STEP(f, 0, j == NULL, "polling without a token reads nothing");
    cJSON_Delete(j);
    char path[4][160];
    snprintf(path[0], sizeof path[0], "/v1/jobs/%s", a);
    snprintf(path[1], sizeof path[1], "/v1/jobs/%s/result", a);
    snprintf(path[2], sizeof path[2], "/v1/jobs/%s/variants/0", a);
    /* wait for alice's job to finish (so variant 0 exists as a result) */
    for (int k = 0; k < 300; k++) {
        struct hresp r;
        as(ALICE, "GET", path[0], NULL, NULL, &r);
        cJSON *doc = hc_json(&r);
        bool done = doc && h_job_finished(doc);
        cJSON_Delete(doc);
        hc_clear(&r);
        if (done)
            break;
        h_sleep_ms(30);
    }
    for (int k = 0; k < 3; k++) {
        struct hresp r;
        as(BOB, "GET", path[k], NULL, NULL, &r);
        STEP(f, 1, h_problem(&r, 404, "not-found", path[k], why, sizeof why),
             "bob reads %s: %ld %s", path[k], r.status, why);
        hc_clear(&r);
        STEP(f, 2, status_as(ALICE, "GET", path[k], NULL) == 200,
             "alice reads %s", path[k]);
        STEP(f, 2, status_as(OPS, "GET", path[k], NULL) == 200,
             "admin reads %s", path[k]);
    }
    struct hresp r;
    as(BOB, "DELETE", path[0], NULL, NULL, &r);
    STEP(f, 1, h_problem(&r, 404, "not-found", path[0], why, sizeof why),
         "bob cancels alice's job: %ld %s", r.status, why);
    hc_clear(&r);
    /* the same 404 as a job that never existed */
    as(BOB, "GET", "/v1/jobs/j-00000000000000000000000000000000", NULL, NULL,
       &r);
    STEP(f, 1, r.status == 404, "an unknown id is 404 too");
    hc_clear(&r);

    /* lists */
    as(BOB, "GET", "/v1/jobs?limit=200", NULL, NULL, &r);
    STEP(f, 3, r.status == 200 && strstr(r.body, b) && !strstr(r.body, a),
         "bob's list has his job and not alice's");
    hc_clear(&r);
    char cur[200];
    snprintf(cur, sizeof cur, "/v1/jobs?cursor=%s", a);
    as(BOB, "GET", cur, NULL, NULL, &r);
    STEP(f, 3, r.status == 400, "alice's job as bob's cursor: %ld", r.status);
    hc_clear(&r);
    as(ALICE, "GET", "/v1/jobs?limit=200", NULL, NULL, &r);
    STEP(f, 3, r.status == 200 && strstr(r.body, a) && !strstr(r.body, b),
         "alice's list has hers only");
    hc_clear(&r);
    as(OPS, "GET", "/v1/jobs?limit=200", NULL, NULL, &r);
    STEP(f, 3, r.status == 200 && strstr(r.body, a) && strstr(r.body, b),
         "admin lists both");
    hc_clear(&r);
    /* bob may cancel his own (409 once it has ended, 200 before) */
    char bp[160];
    snprintf(bp, sizeof bp, "/v1/jobs/%s", b);
    long st = status_as(BOB, "DELETE", bp, NULL);
    STEP(f, 4, st == 200 || st == 409, "bob cancels his own: %ld", st);
    STEP(f, 4, status_as(CAROL, "DELETE", bp, NULL) == 403,
         "carol (jobs:read) cannot cancel");
    return f;
}

/* R-AUTH-004, R-AUTH-005: idempotency keys are per principal. */
static unsigned
scenario_idempotency(void)
{
    unsigned f = 0;
    char key[64], a1[64], a2[64], b1[64], b2[64];
    bool rep = false;
    snprintf(key, sizeof key, "shared-%d", (int)getpid());
    STEP(f, 0, submit(ALICE, "one", key, a1, &rep) == 202 && !rep,
         "alice's first use of the key");
    STEP(f, 1,
         submit(BOB, "two", key, b1, &rep) == 202 && !rep &&
             strcmp(a1, b1) != 0,
         "bob, same key, another body: his own new job, not 422");
    STEP(f, 1, submit(BOB, "one", key, b2, NULL) == 422,
         "bob, his key with another body: 422 (his conflict)");
    STEP(f, 2,
         submit(ALICE, "one", key, a2, &rep) == 202 && rep && !strcmp(a1, a2),
         "alice replays her job");
    char c1[64];
    STEP(f, 2,
         submit(OPS, "one", key, c1, &rep) == 202 && !rep &&
             strcmp(c1, a1) != 0,
         "even admin's key is its own");
    return f;
}

/* Whether the log since the start has needle; waits up to 2 s. */
static bool
log_wait(const char *needle)
{
    for (int k = 0; k < 200; k++) {
        if (hd_log_contains(D, needle))
            return true;
        h_sleep_ms(10);
    }
    return false;
}

/* docs/http-api.md "Tokens": a principal removed from the file is out
 * after SIGHUP; a broken file keeps the table in use. */
static unsigned
scenario_reload(void)
{
    unsigned f = 0;
    STEP(f, 0, status_as(BOB, "GET", "/v1/jobs", NULL) == 200,
         "bob before the reload");
    write_tokens(~(1u << BOB) & ((1u << N_USERS) - 1));
    hd_signal(D, SIGHUP);
    STEP(f, 0, log_wait("tokens_reloaded tokens=4"), "reload logged");
    struct hresp r;
    as(BOB, "GET", "/v1/jobs", NULL, NULL, &r);
    STEP(f, 1, h_problem(&r, 401, "unauthorized", "/v1/jobs", why, sizeof why),
         "bob after the reload: %ld %s", r.status, why);
    hc_clear(&r);
    STEP(f, 1, status_as(ALICE, "GET", "/v1/jobs", NULL) == 200,
         "alice still in");
    FILE *fp = fopen(tokens, "w");
    if (fp) {
        fputs("this is not a token line\n", fp);
        fclose(fp);
    }
    hd_signal(D, SIGHUP);
    STEP(f, 2, log_wait("tokens_reload_failed"), "failed reload logged");
    STEP(f, 2,
         status_as(ALICE, "GET", "/v1/jobs", NULL) == 200 &&
             status_as(BOB, "GET", "/v1/jobs", NULL) == 401,
         "the previous table stays in use");
    STEP(f, 3, hd_alive(D), "the daemon lives on");
    write_tokens((1u << N_USERS) - 1);
    hd_signal(D, SIGHUP);
    STEP(f, 3, log_wait("tokens_reloaded tokens=5"), "all back");
    return f;
}

/* docs/http-api.md "Tokens": no token in the daemon's log; principals
 * are there. */
static unsigned
scenario_log(void)
{
    unsigned f = 0;
    size_t len = 0;
    char *log = h_read_file(D->log, &len);
    STEP(f, 0, log && len > 0, "read the log");
    if (!log)
        return f;
    for (int u = 0; u < N_USERS; u++) {
        /* the token, and also its random part alone */
        STEP(f, 1, !strstr(log, tok[u]) && !strstr(log, tok[u] + 6),
             "token of %s in the log", names[u]);
    }
    STEP(f, 1, !strstr(log, "cfacs_0000000000"), "the wrong token neither");
    STEP(f, 2, strstr(log, "principal=alice") && strstr(log, "principal=-"),
         "requests name the principal");
    free(log);
    return f;
}

/* R-HOST-001: Host names the daemon serves, and the rest. */
static unsigned
scenario_host(void)
{
    unsigned f = 0;
    const char *flags[] = {"--allowed-hosts", "cfacs.test", NULL};
    struct hdaemon *h = hd_start(flags);
    STEP(f, 0, h != NULL, "daemon with --allowed-hosts");
    if (!h)
        return f;
    char own[80];
    snprintf(own, sizeof own, "Host: 127.0.0.1:%d", h->port);
    const char *pass[] = {own, "Host: localhost", "Host: cfacs.test:8080",
                          "Host: CFACS.TEST"};
    for (size_t k = 0; k < 4; k++) {
        struct hreq rq = {
            .method = "GET", .path = "/livez", .headers = {pass[k]}};
        struct hresp r;
        hc_do(h, &rq, &r);
        STEP(f, 1, r.status == 200, "%s: %ld", pass[k], r.status);
        hc_clear(&r);
    }
    const char *fail[] = {"Host: evil.example", "Host: evil.example:8080",
                          "Host: cfacs.test.evil.example", "Host: 10.0.0.1"};
    const char *paths[] = {"/livez", "/v1/jobs", "/no/such", "/v1/presets"};
    for (size_t k = 0; k < 4; k++) {
        struct hreq rq = {
            .method = "GET", .path = paths[k], .headers = {fail[k]}};
        struct hresp r;
        hc_do(h, &rq, &r);
        STEP(f, 2,
             h_problem(&r, 421, "misdirected-request", paths[k], why,
                       sizeof why),
             "%s on %s: %ld %s", fail[k], paths[k], r.status, why);
        hc_clear(&r);
    }
    /* and the token daemon refuses a foreign Host before asking a token */
    struct hreq rq = {
        .method = "GET", .path = "/v1/jobs", .headers = {"Host: evil.example"}};
    struct hresp r;
    hc_do(D, &rq, &r);
    STEP(f, 3, r.status == 421, "foreign Host on the token daemon: %ld",
         r.status);
    hc_clear(&r);
    hd_destroy(h);
    return f;
}

/* docs/http-api.md "Trust model": the daemon refuses unsafe starts. */
static unsigned
scenario_startup(void)
{
    unsigned f = 0;
    char cmd[1400], out[2048];
    snprintf(cmd, sizeof cmd,
             "'%s' --listen 0.0.0.0:0 --db %s/n.db "
             "--allow-root 2>&1 </dev/null",
             cfacsd(), dir);
    int rc = run(cmd, out, sizeof out);
    STEP(f, 0,
         rc == 2 && strstr(out, "not a loopback address") &&
             strstr(out, "--tokens"),
         "0.0.0.0 without --tokens: exit %d: %s", rc, out);
    snprintf(cmd, sizeof cmd,
             "'%s' --listen 192.0.2.1:0 --db %s/n.db "
             "--allow-root 2>&1 </dev/null",
             cfacsd(), dir);
    rc = run(cmd, out, sizeof out);
    STEP(f, 0, rc == 2 && strstr(out, "not a loopback address"),
         "another address without --tokens: exit %d", rc);
    if (geteuid() == 0) {
        snprintf(cmd, sizeof cmd,
                 "'%s' --listen 127.0.0.1:0 --db %s/n.db "
                 "2>&1 </dev/null",
                 cfacsd(), dir);
        rc = run(cmd, out, sizeof out);
        STEP(f, 1,
             rc == 2 && strstr(out, "refusing to run as root") &&
                 strstr(out, "--allow-root"),
             "root without --allow-root: exit %d: %s", rc, out);
    }
    /* a loopback daemon without tokens says authentication is off */
    struct hdaemon *o = hd_start(NULL);
    STEP(f, 2, o && hd_log_contains(o, "auth_off"),
         "no --tokens on loopback: logged as off");
    hd_destroy(o);
    /* and a missing token file stops the start */
    snprintf(cmd, sizeof cmd,
             "'%s' --listen 127.0.0.1:0 --db %s/n.db "
             "--allow-root --tokens %s/none 2>&1 </dev/null",
             cfacsd(), dir, dir);
    rc = run(cmd, out, sizeof out);
    STEP(f, 3, rc != 0 && strstr(out, "tokens_failed"),
         "missing token file: exit %d", rc);
    return f;
}

/* openapi.yaml's operations with what they need, as `cfacsd
 * --route-scopes` prints them ("METHOD PATH NEED" lines into buf): an
 * operation without `security` is open, `bearerAuth: []` any token. */
static void
spec_needs(char *buf, size_t size)
{
    FILE *f = fopen("openapi.yaml", "r");
    CHECK(f != NULL, "read openapi.yaml");
    buf[0] = '\0';
    if (!f)
        return;
    char l[1024], path[128] = "", method[16] = "", need[128] = "";
    bool in_paths = false;
    size_t used = 0;
    for (bool more = true; more;) {
        more = fgets(l, sizeof l, f) != NULL;
        bool top = !more || (l[0] != ' ' && l[0] != '\n' && l[0] != '#');
        bool new_path = in_paths && !strncmp(l, "  /", 3);
        bool new_op = in_paths && !strncmp(l, "    ", 4) && l[4] != ' ' &&
                      strchr(l, ':') && l[strlen(l) - 2] == ':';
        if ((top || new_path || new_op) && method[0] && used < size) {
            int w = snprintf(buf + used, size - used, "%s %s %s\n", method,
                             path, need[0] ? need : "open");
            used += w > 0 ? (size_t)w : 0;
            method[0] = '\0';
        }
        if (top)
            in_paths = more && !strncmp(l, "paths:", 6);
        if (!more || !in_paths)
            continue;
        if (new_path)
            sscanf(l + 2, "%127[^:]", path);
        if (new_op && strcmp(l, "    parameters:\n") != 0) {
            sscanf(l + 4, "%15[a-z]", method);
            for (char *c = method; *c; c++)
                *c = (char)(*c - 'a' + 'A');
            need[0] = '\0';
        }
        const char *b = strstr(l, "- bearerAuth: [");
        if (method[0] && b) {
            size_t j = 0;
            for (const char *c = b + 15; *c && *c != ']' && j + 1 < sizeof need;
                 c++)
                if (*c != ' ')
                    need[j++] = *c;
            need[j] = '\0';
            if (j == 0)
                snprintf(need, sizeof need, "any");
        }
    }
    fclose(f);
}

/* R-AUTH-001: the scopes in openapi.yaml are the daemon's. */
static unsigned
scenario_spec(void)
{
    unsigned f = 0;
    char cmd[1200], daemon[8192], spec[8192];
    snprintf(cmd, sizeof cmd, "'%s' --route-scopes", cfacsd());
    STEP(f, 0, run(cmd, daemon, sizeof daemon) == 0 && daemon[0],
         "cfacsd --route-scopes");
    spec_needs(spec, sizeof spec);
    /* every line of one is a line of the other, both ways */
    int lines = 0;
    for (int pass = 0; pass < 2; pass++) {
        const char *a = pass ? spec : daemon, *b = pass ? daemon : spec;
        for (const char *p = a; *p;) {
            const char *e = strchr(p, '\n');
            size_t n = e ? (size_t)(e - p) + 1 : strlen(p);
            char one[256];
            snprintf(one, sizeof one, "%.*s", (int)n, p);
            STEP(f, 1, strstr(b, one) != NULL, "%s only in %s", one,
                 pass ? "openapi.yaml" : "the daemon");
            lines++;
            p += n;
        }
    }
    STEP(f, 2, lines >= 2 * 25, "%d operations compared", lines / 2);
    STEP(f, 2,
         strstr(daemon, "GET /livez open\n") &&
             strstr(daemon, "DELETE /v1/jobs/{id} jobs:submit\n"),
         "the table itself");
    return f;
}

static void
report(const char *name, unsigned fails)
{
    if (fails)
        fprintf(stderr, "scenario %s: failed steps 0x%x\n", name, fails);
}

int
main(int argc, char **argv)
{
    (void)argc;
    if (harness_init(argv[0]) != 0)
        return 2;
    snprintf(dir, sizeof dir, "/tmp/cfacs-auth-http-XXXXXX");
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 2;
    }
    snprintf(tokens, sizeof tokens, "%s/tokens", dir);
    mint();
    write_tokens((1u << N_USERS) - 1);
    const char *flags[] = {"--tokens", tokens, "--workers", "2", NULL};
    D = hd_start(flags);
    CHECK(D != NULL, "daemon with --tokens");
    if (D) {
        report("authentication", scenario_authentication());
        report("ownership", scenario_ownership());
        report("idempotency", scenario_idempotency());
        report("reload", scenario_reload());
        report("host", scenario_host());
        report("log", scenario_log());
        int rc = hd_stop(D, SIGTERM, 10000);
        CHECK(rc == 0 && hd_sanitizer_reports(D) == 0,
              "clean exit %d, no sanitizer report", rc);
    }
    report("startup", scenario_startup());
    report("spec", scenario_spec());
    hd_destroy(D);
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
    return check_summary("test_http_auth");
}
