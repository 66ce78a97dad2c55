/*
 * store_z.h - compact storage of result documents in the job store: a
 * document is kept deflated (zlib, RFC 1950) with its length, because
 * the documents of one study repeat the same structure, names and many
 * digits. Shared by the store backends; no state, reentrant.
 */
#ifndef CFACS_SERVER_STORE_Z_H
#define CFACS_SERVER_STORE_Z_H

#include "core/status.h"

#include <stddef.h>

/* Deflates text[0..len) into a malloc'd buffer *out of *out_len bytes.
 * CF_ENOMEM; CF_EINVAL when len is too large for zlib. */
enum cf_status store_z_pack(const char *text, size_t len, unsigned char **out,
                            size_t *out_len,
                            struct cf_error *err) CF_WARN_UNUSED;

/* Inflates z[0..z_len) that store_z_pack made from a text of exactly
 * text_len bytes into a malloc'd NUL-terminated *out. CF_EIO when the
 * data is damaged or its length is not text_len; CF_ENOMEM. */
enum cf_status store_z_unpack(const unsigned char *z, size_t z_len,
                              size_t text_len, char **out,
                              struct cf_error *err) CF_WARN_UNUSED;

#endif /* CFACS_SERVER_STORE_Z_H */
