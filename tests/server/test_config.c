/*
 * test_config.c - daemon settings: defaults, flags in both spellings,
 * environment variables with flags winning, size suffixes, and a clear
 * refusal (naming the flag) of every bad value.
 */
#include "server/config.h"

#include "tests/check.h"

#include <stdlib.h>
#include <string.h>

static enum cf_status
parse(struct config *c, int argc, const char **argv, struct cf_error *err)
{
    bool help = false;
    config_default(c);
    return config_parse(c, argc, (char **)(void *)argv, &help, err);
}

static void
test_defaults_and_flags(void)
{
    struct config c;
    struct cf_error err;
    cf_error_init(&err);
    const char *argv[] = {"cfacsd", "--listen", "127.0.0.1:0",
                          "--workers=3", "--queue-max", "5",
                          "--body-max", "2M", "--cors-origins",
                          "http://a.example, http://b.example",
                          "--log-format", "json", "--db", "/tmp/x/y.db"};
    CHECK(parse(&c, 14, argv, &err) == CF_OK, "parse: %s", err.msg);
    CHECK(!strcmp(c.host, "127.0.0.1") && c.port == 0, "listen %s:%d",
          c.host, c.port);
    CHECK(c.workers == 3 && c.queue_max == 5, "workers %d queue %d",
          c.workers, c.queue_max);
    CHECK(c.body_max == (size_t)2 << 20, "body_max %zu", c.body_max);
    CHECK(c.n_origins == 2 && !strcmp(c.origins[1], "http://b.example"),
          "origins %d", c.n_origins);
    CHECK(config_is_origin_allowed(&c, "http://a.example") &&
              !config_is_origin_allowed(&c, "http://c.example"),
          "origin list");
    CHECK(c.log_format == CONFIG_LOG_JSON && !strcmp(c.db, "/tmp/x/y.db"),
          "log format, db");
    config_default(&c);
    CHECK(c.port == 8080 && c.connection_timeout_s > 0 &&
              c.max_connections > 0 && c.per_ip_connections > 0 &&
              c.body_max > 0 && c.worker_stack >= (size_t)1 << 20,
          "every limit has an explicit default");
    const char *v6[] = {"cfacsd", "--listen", "[::1]:9000"};
    CHECK(parse(&c, 3, v6, &err) == CF_OK && !strcmp(c.host, "::1") &&
              c.port == 9000,
          "IPv6 listen %s", c.host);
}

static void
test_environment(void)
{
    struct config c;
    struct cf_error err;
    cf_error_init(&err);
    setenv("CFACSD_WORKERS", "7", 1);
    setenv("CFACSD_QUEUE_MAX", "9", 1);
    const char *argv[] = {"cfacsd", "--workers", "2"};
    CHECK(parse(&c, 3, argv, &err) == CF_OK, "parse: %s", err.msg);
    CHECK(c.workers == 2, "flag wins over environment (%d)", c.workers);
    CHECK(c.queue_max == 9, "environment applies (%d)", c.queue_max);
    setenv("CFACSD_WORKERS", "lots", 1);
    CHECK(parse(&c, 1, argv, &err) == CF_EINVAL &&
              strstr(err.msg, "CFACSD_WORKERS"),
          "bad environment value named: %s", err.msg);
    unsetenv("CFACSD_WORKERS");
    unsetenv("CFACSD_QUEUE_MAX");
}

static void
test_bad_values(void)
{
    static const char *const bad[][3] = {
        {"cfacsd", "--workers", "0"},
        {"cfacsd", "--workers", "2x"},
        {"cfacsd", "--listen", "localhost"},
        {"cfacsd", "--listen", "127.0.0.1:70000"},
        {"cfacsd", "--body-max", "5Q"},
        {"cfacsd", "--log-format", "xml"},
        {"cfacsd", "--no-such-flag", "1"},
        {"cfacsd", "--connection-timeout", "0"},
        {"cfacsd", "--job-workers", "99"},
    };
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        struct config c;
        struct cf_error err;
        cf_error_init(&err);
        const char *argv[3] = {bad[k][0], bad[k][1], bad[k][2]};
        enum cf_status st = parse(&c, 3, argv, &err);
        CHECK(st == CF_EINVAL && strstr(err.msg, bad[k][1] + 2),
              "%s %s: status %d, message names the flag: %s", bad[k][1],
              bad[k][2], st, err.msg);
    }
    struct config c;
    struct cf_error err;
    const char *missing[] = {"cfacsd", "--workers"};
    CHECK(parse(&c, 2, missing, &err) == CF_EINVAL, "missing value");
}

/* The access-control settings: bare boolean flags, the TLS pair, the
 * loopback test and the Host rule (the DNS-rebinding defence). */
static void
test_access_settings(void)
{
    struct config c;
    struct cf_error err;
    cf_error_init(&err);
    const char *argv[] = {"cfacsd", "--tokens", "/etc/cfacs/tokens",
                          "--insecure-no-auth", "--allow-root=off",
                          "--allowed-hosts", "api.example, Cfacs.Test"};
    CHECK(parse(&c, 7, argv, &err) == CF_OK, "parse: %s", err.msg);
    CHECK(!strcmp(c.tokens, "/etc/cfacs/tokens") && c.insecure_no_auth &&
              !c.allow_root && c.n_allowed_hosts == 2,
          "tokens %.100s insecure %d root %d hosts %d", c.tokens,
          c.insecure_no_auth, c.allow_root, c.n_allowed_hosts);
    CHECK(config_is_loopback(&c), "127.0.0.1 is loopback");
    CHECK(config_is_host_allowed(&c, "127.0.0.1:8080") &&
              config_is_host_allowed(&c, "127.0.0.1") &&
              config_is_host_allowed(&c, "LOCALHOST:8080") &&
              config_is_host_allowed(&c, "api.example") &&
              config_is_host_allowed(&c, "cfacs.test:443") &&
              config_is_host_allowed(&c, NULL),
          "own address, localhost, allowed names, no Host");
    CHECK(!config_is_host_allowed(&c, "evil.example") &&
              !config_is_host_allowed(&c, "evil.example:8080") &&
              !config_is_host_allowed(&c, "api.example.evil.example") &&
              !config_is_host_allowed(&c, "127.0.0.2") &&
              !config_is_host_allowed(&c, "") &&
              !config_is_host_allowed(&c, "[::1]:80") &&
              !config_is_host_allowed(&c, "a@127.0.0.1"),
          "foreign names and other addresses refused");
    const char *v6[] = {"cfacsd", "--listen", "[::1]:0"};
    CHECK(parse(&c, 3, v6, &err) == CF_OK && config_is_loopback(&c) &&
              config_is_host_allowed(&c, "[::1]:9") &&
              config_is_host_allowed(&c, "localhost") &&
              !config_is_host_allowed(&c, "[::1"),
          "IPv6 loopback");
    const char *any[] = {"cfacsd", "--listen", "0.0.0.0:80"};
    CHECK(parse(&c, 3, any, &err) == CF_OK && !config_is_loopback(&c) &&
              config_is_host_allowed(&c, "192.0.2.7:80") &&
              !config_is_host_allowed(&c, "localhost") &&
              !config_is_host_allowed(&c, "rebind.example"),
          "wildcard: any IP literal, no names");
    const char *star[] = {"cfacsd", "--listen", "192.0.2.1:80",
                          "--allowed-hosts", "*"};
    CHECK(parse(&c, 5, star, &err) == CF_OK && !config_is_loopback(&c) &&
              config_is_host_allowed(&c, "whatever.example"),
          "* allows every name");
    const char *half[] = {"cfacsd", "--tls-cert", "/x.pem"};
    CHECK(parse(&c, 3, half, &err) == CF_EINVAL &&
              strstr(err.msg, "--tls-key"),
          "cert without key: %s", err.msg);
    const char *badbool[] = {"cfacsd", "--allow-root=maybe"};
    CHECK(parse(&c, 2, badbool, &err) == CF_EINVAL &&
              strstr(err.msg, "allow-root"),
          "bad boolean: %s", err.msg);
    setenv("CFACSD_INSECURE_NO_AUTH", "on", 1);
    const char *none[] = {"cfacsd"};
    CHECK(parse(&c, 1, none, &err) == CF_OK && c.insecure_no_auth &&
              !c.tokens[0] && !c.tls_cert[0],
          "boolean from the environment; no tokens, no TLS by default");
    unsetenv("CFACSD_INSECURE_NO_AUTH");
}

int
main(void)
{
    test_defaults_and_flags();
    test_access_settings();
    test_environment();
    test_bad_values();
    return check_summary("test_config");
}
