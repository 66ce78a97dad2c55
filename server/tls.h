/*
 * tls.h - the daemon's TLS credentials (--tls-cert, --tls-key): a PEM
 * certificate chain and its private key, loaded at start and again on
 * SIGHUP, and handed to GnuTLS per handshake through libmicrohttpd's
 * certificate callback (MHD_OPTION_HTTPS_CERT_CALLBACK), which is what
 * lets a reload take effect without restarting the listener.
 *
 * Lifetime: GnuTLS keeps pointers to the credentials it was given for the
 * whole of a session, so a reload never frees the credentials it
 * replaces; every loaded generation stays until tls_destroy (a few KiB
 * per SIGHUP). Thread safety: the current generation is read and swapped
 * under the object's mutex (a leaf lock).
 */
#ifndef CFACS_SERVER_TLS_H
#define CFACS_SERVER_TLS_H

#include "core/status.h"

#include <gnutls/abstract.h>

/* TLS 1.2 and 1.3 only, AEAD ciphers with forward secrecy, the server's
 * preference first (docs/http-api.md, "TLS"). */
#define TLS_PRIORITIES                                                         \
    "NORMAL:-VERS-ALL:+VERS-TLS1.3:+VERS-TLS1.2:-CIPHER-ALL:+AES-256-GCM:"     \
    "+CHACHA20-POLY1305:+AES-128-GCM:-MAC-ALL:+AEAD:-KX-ALL:+ECDHE-ECDSA:"     \
    "+ECDHE-RSA:%SERVER_PRECEDENCE"

typedef struct tls tls;

/* Loads cert_path (PEM chain, leaf first) and key_path (PEM key) and
 * checks that the key belongs to the leaf. Allocates; free with
 * tls_destroy after the HTTP daemon has stopped. NULL with err (CF_EIO
 * naming the file and GnuTLS's reason) on failure. Makes t the one
 * object the certificate callback serves (the GnuTLS callback has no user
 * pointer). */
tls *tls_create(const char *cert_path, const char *key_path,
                struct cf_error *err);

/* Loads both files again; on success new handshakes use them, on failure
 * the current ones stay and err says why. */
enum cf_status tls_reload(tls *t, struct cf_error *err) CF_WARN_UNUSED;

/* The callback to pass with MHD_OPTION_HTTPS_CERT_CALLBACK: serves the
 * newest generation of the object tls_create made. */
gnutls_certificate_retrieve_function2 *tls_cert_callback(void);

/* Frees every generation. NULL-safe. */
void tls_destroy(tls *t);

#endif /* CFACS_SERVER_TLS_H */
