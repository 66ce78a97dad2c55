#!/usr/bin/env bash
# Writes a C file defining a byte array with the contents of a file, so the
# daemon carries its own openapi.yaml (GET /openapi.yaml) without reading
# the source tree at run time.
# usage: embed.sh INPUT SYMBOL OUTPUT.c
set -euo pipefail
in=$1 sym=$2 out=$3
{
    echo "/* generated from $in by scripts/embed.sh: do not edit */"
    echo "#include <stddef.h>"
    echo "const char ${sym}[] = {"
    od -An -v -tx1 "$in" | sed -E 's/ +/ /g; s/^ //; s/ $//; /^$/d; s/([0-9a-f]{2})/0x\1,/g'
    echo "0x00};"
    echo "const size_t ${sym}_len = sizeof ${sym} - 1;"
} > "$out.tmp"
mv "$out.tmp" "$out"
