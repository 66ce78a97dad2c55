/*
 * tls.c - certificate and key loading for the HTTPS listener (tls.h).
 *
 * A generation is one load of the two files: the chain as GnuTLS pcerts
 * and the key as an abstract privkey. Generations form a list, newest
 * first; the callback returns the newest. The one file-scope pointer
 * (served) exists because gnutls_certificate_retrieve_function2 carries
 * no user data; it is set before the listener starts and cleared after
 * it stops, so it is never written while a handshake runs.
 */
#include "server/tls.h"

#include <gnutls/abstract.h>
#include <gnutls/gnutls.h>
#include <pthread.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#define TLS_MAX_CHAIN 16 /* certificates in a chain, at most */

struct generation {
    gnutls_pcert_st certs[TLS_MAX_CHAIN]; /* the chain, leaf first */
    unsigned n;                           /* certificates in it */
    gnutls_privkey_t key;                 /* the leaf's key */
    struct generation *older;             /* the one it replaced */
};

struct tls {
    char cert_path[1024]; /* --tls-cert */
    char key_path[1024];  /* --tls-key */
    /* Guards current (the list head). Leaf lock. */
    pthread_mutex_t lock;
    struct generation *current; /* newest generation */
};

static tls *served; /* the object the callback serves (see above) */

static void
generation_free(struct generation *g)
{
    while (g) {
        struct generation *older = g->older;
        for (unsigned k = 0; k < g->n; k++)
            gnutls_pcert_deinit(&g->certs[k]);
        gnutls_privkey_deinit(g->key);
        free(g);
        g = older;
    }
}

/* Whether key's public half is the leaf's public key. */
static bool
is_key_of(gnutls_privkey_t key, const gnutls_pcert_st *leaf)
{
    gnutls_pubkey_t pub = NULL;
    unsigned char a[64], b[64];
    size_t na = sizeof a, nb = sizeof b;
    bool same =
        gnutls_pubkey_init(&pub) >= 0 &&
        gnutls_pubkey_import_privkey(pub, key, 0, 0) >= 0 &&
        gnutls_pubkey_get_key_id(pub, GNUTLS_KEYID_USE_SHA256, a, &na) >= 0 &&
        gnutls_pubkey_get_key_id(leaf->pubkey, GNUTLS_KEYID_USE_SHA256, b,
                                 &nb) >= 0 &&
        na == nb && !memcmp(a, b, na);
    gnutls_pubkey_deinit(pub);
    return same;
}

static enum cf_status
load_chain(struct generation *g, const char *path, struct cf_error *err)
{
    gnutls_datum_t d = {NULL, 0};
    int rc = gnutls_load_file(path, &d);
    if (rc < 0)
        return CF_ERROR(err, CF_EIO, "--tls-cert %s: %s", path,
                        gnutls_strerror(rc));
    g->n = TLS_MAX_CHAIN;
    rc = gnutls_pcert_list_import_x509_raw(g->certs, &g->n, &d,
                                           GNUTLS_X509_FMT_PEM, 0);
    gnutls_free(d.data);
    if (rc < 0 || g->n == 0) {
        g->n = 0;
        return CF_ERROR(err, CF_EIO, "--tls-cert %s: %s", path,
                        rc < 0 ? gnutls_strerror(rc) : "no certificate");
    }
    return CF_OK;
}

static enum cf_status
load_key(struct generation *g, const char *path, struct cf_error *err)
{
    gnutls_datum_t d = {NULL, 0};
    int rc = gnutls_load_file(path, &d);
    if (rc < 0)
        return CF_ERROR(err, CF_EIO, "--tls-key %s: %s", path,
                        gnutls_strerror(rc));
    rc = gnutls_privkey_init(&g->key);
    if (rc >= 0)
        rc = gnutls_privkey_import_x509_raw(g->key, &d, GNUTLS_X509_FMT_PEM,
                                            NULL, 0);
    gnutls_memset(d.data, 0, d.size);
    gnutls_free(d.data);
    if (rc < 0)
        return CF_ERROR(err, CF_EIO, "--tls-key %s: %s", path,
                        gnutls_strerror(rc));
    return CF_OK;
}

static struct generation *
generation_load(const tls *t, struct cf_error *err)
{
    struct generation *g = calloc(1, sizeof *g);
    if (!g) {
        CF_ERROR(err, CF_ENOMEM, "TLS credentials");
        return NULL;
    }
    enum cf_status st = load_chain(g, t->cert_path, err);
    if (st == CF_OK)
        st = load_key(g, t->key_path, err);
    if (st == CF_OK && !is_key_of(g->key, &g->certs[0]))
        st = CF_ERROR(err, CF_EIO,
                      "--tls-key %s is not the key of the "
                      "first certificate in %s",
                      t->key_path, t->cert_path);
    if (st != CF_OK) {
        generation_free(g);
        return NULL;
    }
    return g;
}

tls *
tls_create(const char *cert_path, const char *key_path, struct cf_error *err)
{
    tls *t = calloc(1, sizeof *t);
    if (!t) {
        CF_ERROR(err, CF_ENOMEM, "TLS state");
        return NULL;
    }
    if (strlen(cert_path) >= sizeof t->cert_path ||
        strlen(key_path) >= sizeof t->key_path ||
        pthread_mutex_init(&t->lock, NULL) != 0) {
        free(t);
        CF_ERROR(err, CF_EINVAL, "TLS paths too long");
        return NULL;
    }
    memcpy(t->cert_path, cert_path, strlen(cert_path) + 1);
    memcpy(t->key_path, key_path, strlen(key_path) + 1);
    t->current = generation_load(t, err);
    if (!t->current) {
        tls_destroy(t);
        return NULL;
    }
    served = t;
    return t;
}

enum cf_status
tls_reload(tls *t, struct cf_error *err)
{
    struct generation *g = generation_load(t, err);
    if (!g)
        return CF_EIO;
    pthread_mutex_lock(&t->lock);
    g->older = t->current;
    t->current = g;
    pthread_mutex_unlock(&t->lock);
    return CF_OK;
}

static int
retrieve(gnutls_session_t session, const gnutls_datum_t *req_ca_rdn, int nreqs,
         const gnutls_pk_algorithm_t *pk_algos, int pk_algos_length,
         gnutls_pcert_st **pcert, unsigned int *pcert_length,
         gnutls_privkey_t *privkey)
{
    (void)session;
    (void)req_ca_rdn;
    (void)nreqs;
    (void)pk_algos;
    (void)pk_algos_length;
    tls *t = served;
    if (!t)
        return -1;
    pthread_mutex_lock(&t->lock);
    *pcert = t->current->certs;
    *pcert_length = t->current->n;
    *privkey = t->current->key;
    pthread_mutex_unlock(&t->lock);
    return 0;
}

gnutls_certificate_retrieve_function2 *
tls_cert_callback(void)
{
    return retrieve;
}

void
tls_destroy(tls *t)
{
    if (!t)
        return;
    if (served == t)
        served = NULL;
    generation_free(t->current);
    pthread_mutex_destroy(&t->lock);
    free(t);
}
