#!/usr/bin/env bash
# Writes a C file holding every file of the dashboard's built folder
# (web/dist: index.html and its assets) as byte arrays, with a table of
# name, bytes and ETag that server/static_files.c serves at / and
# /assets/{name}. The daemon thus carries its dashboard and never reads
# the source tree at run time. Names must be [A-Za-z0-9._-] and a file at
# most 4 MiB (the limit is checked here, at build time).
# usage: embed-web.sh DIR OUTPUT.c
set -euo pipefail
dir=$1 out=$2
max=$((4 * 1024 * 1024))
files=()
for f in "$dir"/*; do
    [ -f "$f" ] || continue
    name=$(basename "$f")
    if ! [[ $name =~ ^[A-Za-z0-9._-]{1,64}$ ]]; then
        echo "embed-web: $f: name not [A-Za-z0-9._-]{1,64}" >&2
        exit 1
    fi
    size=$(stat -c %s "$f")
    if [ "$size" -gt "$max" ]; then
        echo "embed-web: $f: $size bytes, above the $max limit" >&2
        exit 1
    fi
    files+=("$f")
done
[ "${#files[@]}" -gt 0 ] || { echo "embed-web: no files in $dir" >&2; exit 1; }
{
    echo "/* generated from $dir by scripts/embed-web.sh: do not edit */"
    echo "#include \"server/static_files.h\""
    k=0
    for f in "${files[@]}"; do
        echo "static const char asset_${k}[] = {"
        od -An -v -tx1 "$f" | sed -E 's/ +/ /g; s/^ //; s/ $//; /^$/d; s/([0-9a-f]{2})/0x\1,/g'
        echo "0x00};"
        k=$((k + 1))
    done
    echo "const struct static_asset static_assets[] = {"
    k=0
    for f in "${files[@]}"; do
        tag=$(sha256sum "$f" | cut -c1-24)
        echo "    {\"$(basename "$f")\", asset_${k}, sizeof asset_${k} - 1, \"\\\"${tag}\\\"\"},"
        k=$((k + 1))
    done
    echo "};"
    echo "const size_t static_assets_count = ${#files[@]};"
} > "$out.tmp"
mv "$out.tmp" "$out"
