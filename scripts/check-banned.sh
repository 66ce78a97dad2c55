#!/usr/bin/env bash
# Calls of functions this project does not use (docs/style.md rule 12):
# unbounded string writes (strcpy, strcat, sprintf, vsprintf, gets),
# number parsing without an end pointer (atoi, atol, atoll, atof),
# strtok (hidden state), setlocale (numbers are always in the C locale)
# and cJSON_GetErrorPtr (a process-wide "last error"); and printing in
# core/ or api/ (they report through struct cf_error). Comments are not
# searched; the tests and benchmarks are held to the same rules. Prints
# each call found with file and line, and a
# "total: N passed, N failed" line (one check per rule).
set -uo pipefail
cd "$(dirname "$0")/.."

dirs="core api cli server fuzz tests bench"
files=$(cd . && find $dirs -name '*.[ch]' -not -path '*/node_modules/*' 2>/dev/null | sort)

# code without comments: /* ... */ blocks and // lines blanked, line
# numbers kept
strip_comments() {
    awk '
    {
        line = $0; out = ""
        while (length(line) > 0) {
            if (in_c) {
                e = index(line, "*/")
                if (e == 0) { line = ""; break }
                line = substr(line, e + 2); in_c = 0; continue
            }
            s = index(line, "/*"); d = index(line, "//")
            if (d > 0 && (s == 0 || d < s)) { out = out substr(line, 1, d - 1); line = ""; break }
            if (s == 0) { out = out line; line = ""; break }
            out = out substr(line, 1, s - 1); line = substr(line, s + 2); in_c = 1
        }
        print out
    }' "$1"
}

# every file once, comments blanked, into a mirror tree
mirror=$(mktemp -d)
trap 'rm -rf "$mirror"' EXIT
for f in $files; do
    mkdir -p "$mirror/$(dirname "$f")"
    strip_comments "$f" >"$mirror/$f"
done

passed=0
failed=0
# rule NAME REGEX DIRS: calls matching REGEX in the files under DIRS
rule() {
    local name=$1 re=$2
    shift 2
    local hits
    hits=$(cd "$mirror" && grep -rnE "$re" "$@" 2>/dev/null | sed "s|^\./||")
    if [ -n "$hits" ]; then
        printf 'check-banned: %s:\n%s\n' "$name" "$hits"
        failed=$((failed + 1))
    else
        passed=$((passed + 1))
    fi
}

all=.
rule "unbounded string writes" '(^|[^A-Za-z0-9_])(strcpy|strcat|sprintf|vsprintf|gets)[[:space:]]*\(' $all
rule "parsing without an end pointer" '(^|[^A-Za-z0-9_])(atoi|atol|atoll|atof)[[:space:]]*\(' $all
rule "strtok" '(^|[^A-Za-z0-9_])strtok[[:space:]]*\(' $all
rule "setlocale" '(^|[^A-Za-z0-9_])setlocale[[:space:]]*\(' $all
rule "cJSON_GetErrorPtr" 'cJSON_GetErrorPtr[[:space:]]*\(' $all
rule "printing in core/ or api/" '(^|[^A-Za-z0-9_])(printf|fprintf|puts|fputs|perror)[[:space:]]*\(' core api

echo "check-banned: total: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
