#!/usr/bin/env bash
# Enforces the layer rule by grepping #include lines:
#   core/ includes only libc/libm headers and core/ headers;
#   api/ includes core/ public headers, cJSON and libc, never server/,
#   libmicrohttpd, SQLite or sockets;
#   core/ and api/ never print (no printf/fprintf/puts to stdout or stderr).
# Only core/linalg.c may declare LAPACK symbols.
set -u
cd "$(dirname "$0")/.." || exit 2
fail=0
report() { echo "check-layers: $*" >&2; fail=1; }

allowed_sys='^(assert|complex|ctype|errno|fenv|float|inttypes|limits|math|stdalign|stdarg|stdatomic|stdbool|stddef|stdint|stdio|stdlib|string|time)\.h$'
for f in core/*.[ch]; do
    [ -e "$f" ] || continue
    while IFS= read -r inc; do
        case "$inc" in
            \"*) ;; # local core header
            \<*)
                h=${inc#<}; h=${h%>}
                [[ "$h" =~ $allowed_sys ]] || report "$f includes <$h> (core/ may use libc and libm only)"
                ;;
        esac
    done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*\([<"][^>"]*[>"]\).*/\1/p' "$f")
    if grep -nE '\b(printf|fprintf|puts|fputs|perror)\s*\(' "$f" | grep -v '^\s*[0-9]*:\s*\*' >/dev/null; then
        report "$f prints (core/ never writes to stdout or stderr)"
    fi
    if [ "$f" != core/linalg.c ] && grep -nE '\b(d[a-z]{4,5}_)\s*\(' "$f" >/dev/null; then
        report "$f calls a LAPACK routine directly (only core/linalg.c may)"
    fi
done
for f in api/*.[ch] api/*.cc; do
    [ -e "$f" ] || continue
    if grep -nE '#[[:space:]]*include[[:space:]]*[<"](microhttpd|sqlite3|libpq-fe|sys/socket|netinet/|arpa/|curl/|server/)' "$f" >/dev/null; then
        report "$f includes a server-layer header"
    fi
    if grep -nE '\b(printf|puts|perror)\s*\(|fprintf\s*\(\s*std(out|err)' "$f" >/dev/null; then
        report "$f prints to stdout/stderr (api/ returns errors, it never prints)"
    fi
done
[ "$fail" -eq 0 ] && echo "check-layers: ok"
exit "$fail"
