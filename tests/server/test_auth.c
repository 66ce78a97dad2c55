/*
 * test_auth.c - tests for the token table (server/auth.h): SHA-256 against
 * the FIPS 180-2 examples, the constant-time comparison (every byte
 * position decides, and every lookup compares with every entry whatever
 * matches: the code path, not the clock), token files good and bad,
 * Bearer parsing, scopes, reload, and `token new` output. Token files are
 * written to a fresh folder under /tmp and removed at the end.
 */
#include "server/auth.h"
#include "tests/check.h"

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char tmpdir[64];
static char file[128];

static void
write_text(const char *text)
{
    FILE *f = fopen(file, "w");
    CHECK(f != NULL, "create %s", file);
    if (!f)
        return;
    fputs(text, f);
    fclose(f);
}

static void
hex_of(const uint8_t *d, char *out)
{
    for (int k = 0; k < AUTH_DIGEST_SIZE; k++)
        snprintf(out + 2 * k, 3, "%02x", d[k]);
}

static void
test_sha256(void)
{
    uint8_t d[AUTH_DIGEST_SIZE];
    char hex[2 * AUTH_DIGEST_SIZE + 1];
    CHECK(auth_sha256("abc", 3, d) == CF_OK, "hash abc");
    hex_of(d, hex);
    CHECK(!strcmp(hex, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb41"
                       "0ff61f20015ad"),
          "SHA-256(abc) = %s", hex);
    CHECK(auth_sha256("", 0, d) == CF_OK, "hash empty");
    hex_of(d, hex);
    CHECK(!strcmp(hex, "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca49"
                       "5991b7852b855"),
          "SHA-256() = %s", hex);
    static const char two[] =
        "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
    CHECK(auth_sha256(two, sizeof two - 1, d) == CF_OK, "hash 448 bits");
    hex_of(d, hex);
    CHECK(!strcmp(hex, "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6e"
                       "cedd419db06c1"),
          "SHA-256(abcdbcde...) = %s", hex);
}

static void
test_equal_ct(void)
{
    uint8_t a[AUTH_DIGEST_SIZE], b[AUTH_DIGEST_SIZE];
    for (int k = 0; k < AUTH_DIGEST_SIZE; k++)
        a[k] = b[k] = (uint8_t)(37 * k + 11);
    CHECK(auth_is_equal_ct(a, b, sizeof a), "equal");
    CHECK(auth_is_equal_ct(a, b, 0), "zero bytes are equal");
    int missed = 0;
    for (int k = 0; k < AUTH_DIGEST_SIZE; k++)
        for (int bit = 0; bit < 8; bit++) {
            b[k] ^= (uint8_t)(1u << bit);
            if (auth_is_equal_ct(a, b, sizeof a))
                missed++;
            b[k] ^= (uint8_t)(1u << bit);
        }
    CHECK(missed == 0, "%d one-bit differences went unseen", missed);
    for (size_t n = 1; n < 20; n++) /* lengths off the 8-byte words */
        for (size_t k = 0; k < n; k++) {
            b[k] ^= 0x10;
            if (auth_is_equal_ct(a, b, n) || !auth_is_equal_ct(a, b, k))
                missed++;
            b[k] ^= 0x10;
        }
    CHECK(missed == 0, "%d differences in short lengths went unseen", missed);
    b[AUTH_DIGEST_SIZE - 1] ^= 0x80;
    CHECK(!auth_is_equal_ct(a, b, sizeof a), "last byte decides");
    CHECK(auth_is_equal_ct(a, b, sizeof a - 1), "only n bytes compared");
}

/* A token file of n generated tokens ("p0".."p<n-1>", given scopes);
 * the tokens into tok[k]. */
static void
make_file(int n, const char *scopes, char tok[][AUTH_TOKEN_LEN + 1])
{
    FILE *f = fopen(file, "w");
    CHECK(f != NULL, "create %s", file);
    if (!f)
        return;
    fputs("# tokens of test_auth\n\n", f);
    for (int k = 0; k < n; k++) {
        char name[16], line[256];
        snprintf(name, sizeof name, "p%d", k);
        CHECK(auth_token_new(name, scopes, tok[k], line, sizeof line, NULL) ==
                  CF_OK,
              "token %d", k);
        fprintf(f, "%s\n", line);
    }
    fclose(f);
}

static enum auth_result
check_token(auth *a, const char *token, unsigned need, struct auth_identity *id)
{
    char h[200];
    snprintf(h, sizeof h, "Bearer %s", token);
    return auth_check(a, h, need, id);
}

/* Every lookup compares with every entry: a hit on the first line, on
 * the last and a miss do the same comparisons. */
static void
test_compare_path(void)
{
    char tok[5][AUTH_TOKEN_LEN + 1];
    make_file(5, "jobs:read", tok);
    struct cf_error err;
    cf_error_init(&err);
    auth *a = auth_create(file, &err);
    CHECK(a != NULL, "load: %s", err.msg);
    if (!a)
        return;
    CHECK(auth_count(a) == 5, "5 entries");
    struct auth_identity id;
    long before = auth_compares(a);
    CHECK(check_token(a, tok[0], SCOPE_JOBS_READ, &id) == AUTH_OK &&
              !strcmp(id.principal, "p0"),
          "first entry");
    CHECK(auth_compares(a) - before == 5, "first entry: %ld comparisons",
          auth_compares(a) - before);
    before = auth_compares(a);
    CHECK(check_token(a, tok[4], SCOPE_JOBS_READ, &id) == AUTH_OK &&
              !strcmp(id.principal, "p4"),
          "last entry");
    CHECK(auth_compares(a) - before == 5, "last entry: %ld comparisons",
          auth_compares(a) - before);
    before = auth_compares(a);
    char wrong[AUTH_TOKEN_LEN + 1];
    memcpy(wrong, tok[2], sizeof wrong);
    wrong[AUTH_TOKEN_LEN - 1] = wrong[AUTH_TOKEN_LEN - 1] == '0' ? '1' : '0';
    CHECK(check_token(a, wrong, SCOPE_JOBS_READ, &id) == AUTH_INVALID &&
              id.principal[0] == '\0',
          "one character off is invalid");
    CHECK(auth_compares(a) - before == 5, "miss: %ld comparisons",
          auth_compares(a) - before);
    auth_destroy(a);
}

static void
test_check(void)
{
    char tok[3][AUTH_TOKEN_LEN + 1];
    FILE *f = fopen(file, "w");
    const char *names[3] = {"alice", "ops", "prom"};
    const char *scopes[3] = {"smooth,jobs:read", "admin", "metrics"};
    for (int k = 0; f && k < 3; k++) {
        char line[256];
        CHECK(auth_token_new(names[k], scopes[k], tok[k], line, sizeof line,
                             NULL) == CF_OK,
              "token %s", names[k]);
        fprintf(f, "  %s\r\n", line); /* leading blanks, CRLF */
    }
    if (f)
        fclose(f);
    auth *a = auth_create(file, NULL);
    CHECK(a != NULL, "load");
    if (!a)
        return;
    struct auth_identity id;
    CHECK(auth_check(a, NULL, AUTH_ANY, &id) == AUTH_MISSING, "no header");
    CHECK(auth_check(a, "Basic YWxpY2U6eA==", AUTH_ANY, &id) == AUTH_MISSING,
          "another scheme");
    CHECK(auth_check(a, "Bearer ", AUTH_ANY, &id) == AUTH_MISSING,
          "empty token");
    CHECK(auth_check(a, "Bearer cfacs_00", AUTH_ANY, &id) == AUTH_INVALID,
          "unknown token");
    char h[200];
    snprintf(h, sizeof h, "bearer   %s  ", tok[0]);
    CHECK(auth_check(a, h, SCOPE_SMOOTH, &id) == AUTH_OK &&
              !strcmp(id.principal, "alice") &&
              id.scopes == (SCOPE_SMOOTH | SCOPE_JOBS_READ),
          "scheme in any case, blanks around");
    CHECK(check_token(a, tok[0], SCOPE_JOBS_SUBMIT, &id) == AUTH_FORBIDDEN &&
              !strcmp(id.principal, "alice"),
          "missing scope: forbidden, principal known");
    CHECK(check_token(a, tok[0], SCOPE_SMOOTH | SCOPE_JOBS_READ, &id) ==
              AUTH_OK,
          "two scopes needed, both held");
    CHECK(check_token(a, tok[1], SCOPE_METRICS | SCOPE_JOBS_SUBMIT, &id) ==
                  AUTH_OK &&
              id.scopes == SCOPE_ALL,
          "admin holds every scope");
    CHECK(check_token(a, tok[2], SCOPE_METRICS, &id) == AUTH_OK, "metrics");
    CHECK(check_token(a, tok[2], AUTH_ANY, &id) == AUTH_OK, "any token");

    /* reload: ops removed, a new line for bob */
    char bob[AUTH_TOKEN_LEN + 1], line[256], l0[256], l2[256];
    CHECK(auth_token_new("bob", "jobs:submit", bob, line, sizeof line, NULL) ==
              CF_OK,
          "bob");
    f = fopen(file, "r");
    if (f) {
        CHECK(fgets(l0, sizeof l0, f) && fgets(l2, sizeof l2, f) &&
                  fgets(l2, sizeof l2, f),
              "read back");
        fclose(f);
    }
    f = fopen(file, "w");
    if (f) {
        fprintf(f, "%s%s%s\n", l0, l2, line);
        fclose(f);
    }
    int n = 0;
    CHECK(auth_reload(a, &n, NULL) == CF_OK && n == 3, "reload: %d", n);
    CHECK(check_token(a, tok[1], AUTH_ANY, &id) == AUTH_INVALID,
          "removed principal is invalid after reload");
    CHECK(check_token(a, bob, SCOPE_JOBS_SUBMIT, &id) == AUTH_OK,
          "added one is valid");
    write_text("not a token line\n");
    struct cf_error err;
    cf_error_init(&err);
    CHECK(auth_reload(a, &n, &err) == CF_EINVAL && n == 3,
          "bad file: error, %d entries kept", n);
    CHECK(strstr(err.msg, "line 1") != NULL, "message %s", err.msg);
    CHECK(check_token(a, bob, SCOPE_JOBS_SUBMIT, &id) == AUTH_OK,
          "old table still in use");
    auth_destroy(a);
}

/* auth_create on text fails with a message containing want. */
static void
bad_file(const char *text, const char *want)
{
    write_text(text);
    struct cf_error err;
    cf_error_init(&err);
    auth *a = auth_create(file, &err);
    CHECK(a == NULL, "accepted: %s", text);
    CHECK(strstr(err.msg, want) != NULL, "message '%s' lacks '%s'", err.msg,
          want);
    auth_destroy(a);
}

static void
test_bad_files(void)
{
    static const char h[] =
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";
    char text[512];
    bad_file("cfacs_abc alice smooth\n", "64 hex digits");
    snprintf(text, sizeof text, "%.63sg alice smooth\n", h);
    bad_file(text, "64 hex digits");
    snprintf(text, sizeof text, "# c\n%s alice\n", h);
    bad_file(text, "line 2: expected");
    snprintf(text, sizeof text, "%s al/ice smooth\n", h);
    bad_file(text, "principal");
    snprintf(text, sizeof text, "%s alice smooth,root\n", h);
    bad_file(text, "unknown scope 'root'");
    snprintf(text, sizeof text, "%s alice smooth extra\n", h);
    bad_file(text, "more than three");
    snprintf(text, sizeof text, "%s alice smooth\n%s bob admin\n", h, h);
    bad_file(text, "line 2: the same token hash");
    struct cf_error err;
    cf_error_init(&err);
    char missing[160];
    snprintf(missing, sizeof missing, "%s/none", tmpdir);
    CHECK(auth_create(missing, &err) == NULL && strstr(err.msg, missing),
          "missing file: %s", err.msg);
    write_text("");
    auth *a = auth_create(file, NULL);
    struct auth_identity id;
    CHECK(a && auth_count(a) == 0 &&
              auth_check(a, "Bearer x", AUTH_ANY, &id) == AUTH_INVALID,
          "an empty file lets no one in");
    auth_destroy(a);
}

static void
test_scopes_and_tokens(void)
{
    unsigned s = 0;
    CHECK(auth_parse_scopes("jobs:read,smooth", &s, NULL) == CF_OK &&
              s == (SCOPE_JOBS_READ | SCOPE_SMOOTH),
          "two scopes");
    CHECK(auth_parse_scopes("", &s, NULL) == CF_EINVAL, "none");
    CHECK(auth_parse_scopes("smooth,,admin", &s, NULL) == CF_EINVAL,
          "empty item");
    CHECK(auth_parse_scopes("jobs", &s, NULL) == CF_EINVAL, "prefix only");
    char names[96];
    auth_scope_names(SCOPE_ALL, names, sizeof names);
    CHECK(!strcmp(names, "smooth,jobs:submit,jobs:read,metrics,admin"),
          "names %s", names);
    CHECK(auth_is_principal("ci.bot@team-1_x") && !auth_is_principal("") &&
              !auth_is_principal("a b") && !auth_is_principal("a:b"),
          "principal names");

    char t1[AUTH_TOKEN_LEN + 1], t2[AUTH_TOKEN_LEN + 1], line[256];
    CHECK(auth_token_new("alice", "jobs:read,smooth", t1, line, sizeof line,
                         NULL) == CF_OK,
          "new");
    CHECK(strlen(t1) == AUTH_TOKEN_LEN &&
              !strncmp(t1, AUTH_TOKEN_PREFIX, strlen(AUTH_TOKEN_PREFIX)) &&
              strspn(t1 + strlen(AUTH_TOKEN_PREFIX), "0123456789abcdef") == 64,
          "token %s", t1);
    uint8_t d[AUTH_DIGEST_SIZE];
    char hex[2 * AUTH_DIGEST_SIZE + 1], want[256];
    CHECK(auth_sha256(t1, strlen(t1), d) == CF_OK, "hash");
    hex_of(d, hex);
    snprintf(want, sizeof want, "%s alice smooth,jobs:read", hex);
    CHECK(!strcmp(line, want), "line %s", line);
    CHECK(strstr(line, t1 + strlen(AUTH_TOKEN_PREFIX)) == NULL,
          "the line does not hold the token");
    CHECK(auth_token_new("alice", "smooth", t2, line, sizeof line, NULL) ==
                  CF_OK &&
              strcmp(t1, t2) != 0,
          "two tokens differ");
    CHECK(auth_token_new("a b", "smooth", t2, line, sizeof line, NULL) ==
              CF_EINVAL,
          "bad name");
    CHECK(auth_token_new("bob", "everything", t2, line, sizeof line, NULL) ==
              CF_EINVAL,
          "bad scope");
}

int
main(void)
{
    snprintf(tmpdir, sizeof tmpdir, "/tmp/cfacs-auth-XXXXXX");
    if (!mkdtemp(tmpdir)) {
        perror("mkdtemp");
        return 2;
    }
    snprintf(file, sizeof file, "%s/tokens", tmpdir);
    test_sha256();
    test_equal_ct();
    test_compare_path();
    test_check();
    test_bad_files();
    test_scopes_and_tokens();
    unlink(file);
    rmdir(tmpdir);
    return check_summary("test_auth");
}
