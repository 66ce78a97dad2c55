/*
 * spec.h - openapi.yaml as compiled into the daemon (build/gen/
 * openapi_spec.c, made by scripts/embed.sh), served at GET /openapi.yaml.
 */
#ifndef CFACS_SERVER_SPEC_H
#define CFACS_SERVER_SPEC_H

#include <stddef.h>

extern const char server_openapi_yaml[];  /* the file's bytes + NUL */
extern const size_t server_openapi_yaml_len; /* bytes without the NUL */

#endif /* CFACS_SERVER_SPEC_H */
