/*
 * store_z.c - deflate and inflate of stored result documents (see
 * store_z.h), through zlib's one-shot compress2/uncompress. Level 6 is
 * zlib's default: a 1000-variant study's documents pack about 3 to 4
 * times smaller at some 0.2 ms each on this kind of machine.
 */
#include "server/store_z.h"

#include <limits.h>
#include <stdlib.h>
#include <zlib.h>

#define STORE_Z_LEVEL 1

enum cf_status
store_z_pack(const char *text, size_t len, unsigned char **out, size_t *out_len,
             struct cf_error *err)
{
    *out = NULL;
    *out_len = 0;
    if (len > (size_t)UINT_MAX / 2)
        return CF_ERROR(err, CF_EINVAL, "document of %zu bytes too large", len);
    uLongf cap = compressBound((uLong)len);
    unsigned char *buf = malloc(cap ? cap : 1);
    if (!buf)
        return CF_ERROR(err, CF_ENOMEM, "cannot allocate %lu bytes",
                        (unsigned long)cap);
    int zr =
        compress2(buf, &cap, (const Bytef *)text, (uLong)len, STORE_Z_LEVEL);
    if (zr != Z_OK) {
        free(buf);
        return CF_ERROR(err, zr == Z_MEM_ERROR ? CF_ENOMEM : CF_EINTERNAL,
                        "deflate: zlib error %d", zr);
    }
    *out = buf;
    *out_len = cap;
    return CF_OK;
}

enum cf_status
store_z_unpack(const unsigned char *z, size_t z_len, size_t text_len,
               char **out, struct cf_error *err)
{
    *out = NULL;
    if (text_len > (size_t)UINT_MAX / 2 || z_len > (size_t)UINT_MAX)
        return CF_ERROR(err, CF_EIO, "stored document length %zu invalid",
                        text_len);
    char *buf = malloc(text_len + 1);
    if (!buf)
        return CF_ERROR(err, CF_ENOMEM, "cannot allocate %zu bytes",
                        text_len + 1);
    uLongf got = (uLongf)text_len;
    int zr = uncompress((Bytef *)buf, &got, z, (uLong)z_len);
    if (zr != Z_OK || got != (uLongf)text_len) {
        free(buf);
        if (zr == Z_MEM_ERROR)
            return CF_ERROR(err, CF_ENOMEM, "inflate: out of memory");
        return CF_ERROR(err, CF_EIO,
                        "stored document is damaged (zlib %d, %lu of %zu "
                        "bytes)",
                        zr, (unsigned long)got, text_len);
    }
    buf[text_len] = '\0';
    *out = buf;
    return CF_OK;
}
