/*
 * test_http_tls.c - HTTPS of a running build/cfacsd (--tls-cert,
 * --tls-key; docs/http-api.md "TLS"): a test CA and server certificates
 * made here with Debian's openssl, protocol versions probed with
 * `openssl s_client` (TLS 1.0 and 1.1 refused, 1.2 and 1.3 accepted; an
 * `openssl s_server` that does speak TLS 1.0 shows the client can),
 * libcurl verifying against the test CA, HSTS on every answer, plain HTTP
 * to the TLS port answered with no data, certificate reload on SIGHUP,
 * and a key that is not the certificate's refused at start. All on
 * 127.0.0.1.
 */
#include "../check.h"
#include "tests/http/harness.h"

#include <curl/curl.h>
#include <netinet/in.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

static char dir[128]; /* certificates */
static char ca[200], cert[200], key[200], other_key[200];
static char out[8192]; /* output of the last command */

/* Runs cmd (through sh, output into out); the exit status, -1 if none. */
static int
run(const char *cmd)
{
    char full[4096];
    snprintf(full, sizeof full, "timeout 20 sh -c '%s' 2>&1 </dev/null", cmd);
    FILE *p = popen(full, "r");
    if (!p)
        return -1;
    size_t n = fread(out, 1, sizeof out - 1, p);
    out[n] = '\0';
    int st = pclose(p);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* A CA, and a server certificate for 127.0.0.1 and localhost signed by
 * it with subject CN=cn into cert/key; other_key is an unrelated key. */
static bool
make_certs(const char *cn)
{
    char cmd[3000];
    snprintf(cmd, sizeof cmd,
             "cd %s && "
             "{ [ -f ca.pem ] || openssl req -x509 -newkey ec -pkeyopt "
             "ec_paramgen_curve:P-256 -nodes -days 2 -subj /CN=cfacs-test-ca "
             "-keyout ca.key -out ca.pem; } && "
             "openssl req -newkey ec -pkeyopt ec_paramgen_curve:P-256 -nodes "
             "-subj /CN=%s -keyout srv.key -out srv.csr && "
             "printf \"subjectAltName=IP:127.0.0.1,DNS:localhost\\n\" > ext && "
             "openssl x509 -req -in srv.csr -CA ca.pem -CAkey ca.key "
             "-CAcreateserial -days 2 -extfile ext -out srv.pem && "
             "{ [ -f other.key ] || openssl genpkey -algorithm EC -pkeyopt "
             "ec_paramgen_curve:P-256 -out other.key; }",
             dir, cn);
    int rc = run(cmd);
    CHECK(rc == 0, "openssl made the certificates: %d %.300s", rc, out);
    return rc == 0;
}

/* s_client to port with version flag (-tls1 ...): whether a handshake
 * completed, and its protocol into proto. */
static bool
handshake(int port, const char *version, char *proto, size_t size)
{
    char cmd[600];
    snprintf(cmd, sizeof cmd,
             "openssl s_client -connect 127.0.0.1:%d %s "
             "-cipher DEFAULT@SECLEVEL=0 -CAfile %s",
             port, version, ca);
    int rc = run(cmd);
    const char *c = strstr(out, "Cipher is ");
    bool ok = rc == 0 && c && strncmp(c + 10, "(NONE)", 6) != 0;
    proto[0] = '\0';
    const char *p = strstr(out, "New, ");
    if (p)
        sscanf(p + 5, "%15[^,]", proto);
    (void)size;
    return ok;
}

/* A free loopback port (bound and released). */
static int
free_port(void)
{
    int fd = socket(AF_INET, SOCK_STREAM, 0);
    struct sockaddr_in a = {.sin_family = AF_INET,
                            .sin_addr.s_addr = htonl(INADDR_LOOPBACK)};
    socklen_t len = sizeof a;
    int port = -1;
    if (fd >= 0 && bind(fd, (struct sockaddr *)&a, sizeof a) == 0 &&
        getsockname(fd, (struct sockaddr *)&a, &len) == 0)
        port = ntohs(a.sin_port);
    if (fd >= 0)
        close(fd);
    return port;
}

/* The control: an openssl s_server that speaks TLS 1.0 only accepts our
 * client's TLS 1.0, so a refusal by cfacsd is the daemon's doing. */
static unsigned
scenario_control(void)
{
    unsigned f = 0;
    int port = free_port();
    char pstr[32];
    snprintf(pstr, sizeof pstr, "127.0.0.1:%d", port);
    pid_t pid = fork();
    if (pid == 0) {
        execlp("openssl", "openssl", "s_server", "-accept", pstr, "-cert", cert,
               "-key", key, "-tls1", "-cipher", "DEFAULT@SECLEVEL=0", "-www",
               "-quiet", (char *)NULL);
        _exit(127);
    }
    STEP(f, 0, pid > 0, "start openssl s_server");
    if (pid <= 0)
        return f;
    char proto[16];
    bool ok = false;
    for (int k = 0; k < 40 && !ok; k++) {
        h_sleep_ms(50);
        ok = handshake(port, "-tls1", proto, sizeof proto);
    }
    STEP(f, 1, ok && !strcmp(proto, "TLSv1.0"),
         "our s_client speaks TLS 1.0 to a server that does: %s", proto);
    kill(pid, SIGTERM);
    waitpid(pid, NULL, 0);
    return f;
}

/* Whether n bytes at buf hold needle. */
static bool
has_bytes(const char *buf, size_t n, const char *needle)
{
    size_t m = strlen(needle);
    for (size_t k = 0; k + m <= n; k++)
        if (!memcmp(buf + k, needle, m))
            return true;
    return false;
}

static size_t
sink(char *p, size_t size, size_t n, void *user)
{
    (void)p;
    (void)user;
    return size * n;
}

static size_t
header_cb(char *p, size_t size, size_t n, void *user)
{
    if (n * size > 26 && !strncasecmp(p, "Strict-Transport-Security:", 26))
        *(bool *)user = true;
    return size * n;
}

/* POST body to path over https with the test CA; the status and the
 * body's first bytes into got (size bytes). */
struct buf {
    char *p;     /* bytes */
    size_t n;    /* used */
    size_t size; /* capacity */
};

static size_t
keep(char *p, size_t size, size_t n, void *user)
{
    struct buf *b = user;
    size_t m = size * n;
    size_t c = m < b->size - 1 - b->n ? m : b->size - 1 - b->n;
    memcpy(b->p + b->n, p, c);
    b->n += c;
    b->p[b->n] = '\0';
    return m;
}

static long
https_post(int port, const char *path, const char *body, char *got, size_t size)
{
    CURL *c = curl_easy_init();
    char url[200];
    snprintf(url, sizeof url, "https://127.0.0.1:%d%s", port, path);
    struct curl_slist *h =
        curl_slist_append(NULL, "Content-Type: application/json");
    struct buf b = {got, 0, size};
    got[0] = '\0';
    curl_easy_setopt(c, CURLOPT_URL, url);
    curl_easy_setopt(c, CURLOPT_NOSIGNAL, 1L);
    curl_easy_setopt(c, CURLOPT_TIMEOUT, 30L);
    curl_easy_setopt(c, CURLOPT_CAINFO, ca);
    curl_easy_setopt(c, CURLOPT_HTTPHEADER, h);
    curl_easy_setopt(c, CURLOPT_POSTFIELDS, body);
    curl_easy_setopt(c, CURLOPT_WRITEFUNCTION, keep);
    curl_easy_setopt(c, CURLOPT_WRITEDATA, &b);
    long st = 0;
    if (curl_easy_perform(c) == CURLE_OK)
        curl_easy_getinfo(c, CURLINFO_RESPONSE_CODE, &st);
    curl_slist_free_all(h);
    curl_easy_cleanup(c);
    return st;
}

/* GET path over https with the test CA (cafile NULL: the system's); the
 * status (0: no answer), and whether HSTS came. */
static long
https_get(int port, const char *path, const char *cafile, bool *hsts,
          CURLcode *code)
{
    CURL *c = curl_easy_init();
    char url[200];
    snprintf(url, sizeof url, "https://127.0.0.1:%d%s", port, path);
    *hsts = false;
    curl_easy_setopt(c, CURLOPT_URL, url);
    curl_easy_setopt(c, CURLOPT_NOSIGNAL, 1L);
    curl_easy_setopt(c, CURLOPT_TIMEOUT, 20L);
    if (cafile)
        curl_easy_setopt(c, CURLOPT_CAINFO, cafile);
    curl_easy_setopt(c, CURLOPT_WRITEFUNCTION, sink);
    curl_easy_setopt(c, CURLOPT_HEADERFUNCTION, header_cb);
    curl_easy_setopt(c, CURLOPT_HEADERDATA, hsts);
    *code = curl_easy_perform(c);
    long st = 0;
    if (*code == CURLE_OK)
        curl_easy_getinfo(c, CURLINFO_RESPONSE_CODE, &st);
    curl_easy_cleanup(c);
    return st;
}

static unsigned
scenario_versions(struct hdaemon *d)
{
    unsigned f = 0;
    char proto[16];
    STEP(f, 0, !handshake(d->port, "-tls1", proto, sizeof proto),
         "TLS 1.0 refused");
    STEP(f, 0, !handshake(d->port, "-tls1_1", proto, sizeof proto),
         "TLS 1.1 refused");
    STEP(f, 1,
         handshake(d->port, "-tls1_2", proto, sizeof proto) &&
             !strcmp(proto, "TLSv1.2"),
         "TLS 1.2 accepted: %s", proto);
    STEP(f, 1, strstr(out, "GCM") || strstr(out, "CHACHA20"),
         "with an AEAD cipher");
    STEP(f, 1, strstr(out, "Verify return code: 0 (ok)") != NULL,
         "the chain verifies against the test CA");
    STEP(f, 2,
         handshake(d->port, "-tls1_3", proto, sizeof proto) &&
             !strcmp(proto, "TLSv1.3"),
         "TLS 1.3 accepted: %s", proto);
    return f;
}

/* R-TLS-001: the API over https with the test CA, HSTS on every answer
 * (errors included). */
static unsigned
scenario_https(struct hdaemon *d)
{
    unsigned f = 0;
    bool hsts = false;
    CURLcode code;
    long st = https_get(d->port, "/v1/presets", ca, &hsts, &code);
    STEP(f, 0, st == 200 && hsts, "curl with the test CA: %ld (%s), HSTS %d",
         st, curl_easy_strerror(code), hsts);
    st = https_get(d->port, "/no/such/path", ca, &hsts, &code);
    STEP(f, 0, st == 404 && hsts, "HSTS on errors too");
    /* a smoothing run: deferred to the pool, the TLS connection suspended
     * and resumed */
    char *text = h_airfoil_file("sc20714.dat");
    char *body = text ? h_body_text(text, NULL) : NULL;
    char got[256];
    st = body ? https_post(d->port, "/v1/smooth", body, got, sizeof got) : 0;
    STEP(f, 0, st == 200 && strstr(got, "\"airfoil\""),
         "POST /v1/smooth over TLS: %ld %.80s", st, got);
    free(body);
    free(text);
    st = https_get(d->port, "/livez", NULL, &hsts, &code);
    STEP(f, 1, st == 0 && code != CURLE_OK,
         "without the CA the certificate is not trusted: %s",
         curl_easy_strerror(code));
    /* plain HTTP to the TLS port: no HTTP answer, no data */
    int fd = raw_connect(d);
    static const char req[] =
        "GET /v1/presets HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
    STEP(f, 2, fd >= 0 && raw_send(fd, req, sizeof req - 1) == 0,
         "send plain HTTP");
    char buf[4096];
    bool closed = false;
    double secs = 0;
    size_t n =
        fd >= 0 ? raw_read(fd, buf, sizeof buf, 5000, &closed, &secs) : 0;
    if (fd >= 0)
        close(fd);
    STEP(f, 2, closed, "the daemon closed the connection (%.2f s)", secs);
    fprintf(stderr,
            "plain HTTP to the TLS port: %zu bytes back, closed after %.3f s\n",
            n, secs);
    STEP(f, 2,
         n < 16 && !has_bytes(buf, n, "HTTP/") &&
             !has_bytes(buf, n, "cleanup") && !has_bytes(buf, n, "{"),
         "no HTTP or JSON came back (%zu bytes)", n);
    STEP(f, 2, hd_alive(d), "the daemon lives on");
    return f;
}

/* Whether the log since the start has needle; waits up to 3 s. */
static bool
log_wait(struct hdaemon *d, const char *needle)
{
    for (int k = 0; k < 300; k++) {
        if (hd_log_contains(d, needle))
            return true;
        h_sleep_ms(10);
    }
    return false;
}

static unsigned
scenario_reload(struct hdaemon *d)
{
    unsigned f = 0;
    char cmd[600], proto[16];
    snprintf(cmd, sizeof cmd,
             "openssl s_client -connect 127.0.0.1:%d "
             "-CAfile %s",
             d->port, ca);
    run(cmd);
    STEP(f, 0, strstr(out, "CN = cfacs-test-1") != NULL,
         "the first certificate is served");
    STEP(f, 1, make_certs("cfacs-test-2"), "a second certificate");
    hd_signal(d, SIGHUP);
    STEP(f, 1, log_wait(d, "tls_reloaded"), "reload logged");
    run(cmd);
    STEP(f, 1, strstr(out, "CN = cfacs-test-2") != NULL,
         "new handshakes get the new certificate");
    STEP(f, 1, handshake(d->port, "-tls1_3", proto, sizeof proto),
         "and complete");
    /* a certificate file that does not load: the current one stays */
    FILE *fp = fopen(cert, "w");
    if (fp) {
        fputs("-----BEGIN CERTIFICATE-----\nbroken\n", fp);
        fclose(fp);
    }
    hd_signal(d, SIGHUP);
    STEP(f, 2, log_wait(d, "tls_reload_failed"), "failed reload logged");
    run(cmd);
    STEP(f, 2, strstr(out, "CN = cfacs-test-2") != NULL,
         "the second certificate is still served");
    STEP(f, 2, hd_alive(d), "the daemon lives on");
    return f;
}

static unsigned
scenario_bad_start(void)
{
    unsigned f = 0;
    STEP(f, 0, make_certs("cfacs-test-1"), "certificates again");
    char cmd[2000];
    snprintf(cmd, sizeof cmd,
             "%s/%s/cfacsd --listen 127.0.0.1:0 --db %s/b.db "
             "--allow-root --tls-cert %s --tls-key %s",
             harness_root(), harness_build(), dir, cert, other_key);
    int rc = run(cmd);
    STEP(f, 0, rc == 1 && strstr(out, "is not the key of"),
         "a key that is not the certificate's: exit %d, %.300s", rc, out);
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
    snprintf(dir, sizeof dir, "/tmp/cfacs-tls-XXXXXX");
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 2;
    }
    snprintf(ca, sizeof ca, "%s/ca.pem", dir);
    snprintf(cert, sizeof cert, "%s/srv.pem", dir);
    snprintf(key, sizeof key, "%s/srv.key", dir);
    snprintf(other_key, sizeof other_key, "%s/other.key", dir);
    if (make_certs("cfacs-test-1")) {
        report("control", scenario_control());
        const char *flags[] = {"--tls-cert", cert, "--tls-key", key, NULL};
        struct hdaemon *d = hd_start(flags);
        CHECK(d != NULL, "daemon with TLS");
        if (d) {
            report("versions", scenario_versions(d));
            report("https", scenario_https(d));
            report("reload", scenario_reload(d));
            int rc = hd_stop(d, SIGTERM, 10000);
            CHECK(rc == 0 && hd_sanitizer_reports(d) == 0,
                  "clean exit %d, no sanitizer report", rc);
        }
        hd_destroy(d);
        report("bad_start", scenario_bad_start());
    }
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
    return check_summary("test_http_tls");
}
