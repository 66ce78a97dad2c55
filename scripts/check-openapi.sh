#!/usr/bin/env bash
# Checks openapi.yaml and the daemon's answers against it:
#   1. installs tests/openapi's packages (npm ci) when node_modules is
#      missing or older than package-lock.json;
#   2. lints openapi.yaml with redocly (rules in redocly.yaml);
#   3. validates the responses recorded in DIR with tests/openapi/validate.mjs
#      (options such as --require-coverage are passed on to it).
# Usage: scripts/check-openapi.sh [--require-coverage] DIR
# Ends with "check-openapi: N passed, N failed" (the lint is one check, each
# record one more); exits non-zero on any failure.
set -u
caller=$(pwd)
cd "$(dirname "$0")/.." || exit 2
root=$(pwd)

if [ "$#" -lt 1 ]; then
    echo "usage: scripts/check-openapi.sh [--require-coverage] DIR" >&2
    exit 2
fi
# DIR relative to the caller's directory, not to the repository root
args=()
for a in "$@"; do
    case $a in
    -*) args+=("$a") ;;
    /*) args+=("$a") ;;
    *) args+=("$caller/$a") ;;
    esac
done

fail() {
    echo "check-openapi: $*" >&2
    echo "check-openapi: 0 passed, 1 failed"
    exit 1
}

command -v node >/dev/null && command -v npm >/dev/null ||
    fail "node and npm are needed (scripts/deps.sh installs them)"

# tests/openapi pins @redocly/cli 1.34, which supports Node.js 18.17 and
# later, so that Debian 12's own nodejs (18.20) runs it; an older Node.js
# is named here rather than failing obscurely. (Its packages also declare
# npm >= 9.5; Debian's npm 9.2 installs them all the same, and npm ci runs
# with --loglevel=error, so that mismatch prints nothing.)
node -e 'const [a, b] = process.versions.node.split(".").map(Number);
         process.exit(a > 18 || (a === 18 && b >= 17) ? 0 : 1)' ||
    echo "check-openapi: warning: Node.js $(node --version) is older than" \
         "18.17, which @redocly/cli 1.34 needs" >&2

# Redocly: no usage data sent, no update check.
export REDOCLY_TELEMETRY=off REDOCLY_SUPPRESS_UPDATE_NOTICE=true

pkg=tests/openapi
if [ ! -d "$pkg/node_modules" ] ||
    [ "$pkg/package-lock.json" -nt "$pkg/node_modules/.package-lock.json" ]; then
    echo "check-openapi: npm ci in $pkg" >&2
    (cd "$pkg" && npm ci --no-audit --no-fund --loglevel=error >&2) ||
        fail "npm ci failed in $pkg"
fi

passed=0
failed=0

# redocly writes everything to stderr; box-drawn banners it may add (a
# Node.js deprecation, an update notice) are dropped.
lint_out=$("$pkg/node_modules/.bin/redocly" lint --config redocly.yaml \
    --format stylish openapi.yaml 2>&1)
lint_rc=$?
printf '%s\n' "$lint_out" | grep -v '[║╔╚]' | sed '/^[[:space:]]*$/d'
if [ "$lint_rc" -eq 0 ]; then
    passed=$((passed + 1))
else
    echo "check-openapi: redocly lint failed (status $lint_rc)"
    failed=$((failed + 1))
fi

val_out=$(node "$pkg/validate.mjs" --spec "$root/openapi.yaml" "${args[@]}")
val_rc=$?
printf '%s\n' "$val_out"
line=$(printf '%s\n' "$val_out" | grep -E '^[0-9]+ passed, [0-9]+ failed$' | tail -n 1)
if [ -n "$line" ]; then
    passed=$((passed + $(printf '%s' "$line" | sed -E 's/^([0-9]+) passed.*/\1/')))
    failed=$((failed + $(printf '%s' "$line" | sed -E 's/.* ([0-9]+) failed$/\1/')))
fi
if [ "$val_rc" -ne 0 ] && { [ -z "$line" ] || [ "$val_rc" -gt 1 ]; }; then
    echo "check-openapi: validate.mjs exited with status $val_rc"
    failed=$((failed + 1))
fi

echo "check-openapi: $passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$lint_rc" -eq 0 ] && [ "$val_rc" -eq 0 ]
