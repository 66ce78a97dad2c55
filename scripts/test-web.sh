#!/usr/bin/env bash
# The dashboard's checks, run by scripts/run-tests.sh (make test, make
# asan) after the C test programs:
#   1. installs web/'s pinned packages (npm ci) when node_modules is
#      missing or older than package-lock.json;
#   2. web/build.mjs --check: the committed web/dist equals a fresh build
#      of web/src with the pinned esbuild and uPlot (one check);
#   3. web/test/unit.mjs: the page's number format and jump computation
#      (against BUILD's cfacs documents and known splines);
#   4. web/test/e2e.mjs: the page in headless Chromium against BUILD's
#      cfacsd, compared with BUILD's cfacs (its own count of checks);
#      screenshots in BUILD/web-e2e.
# Usage: scripts/test-web.sh [BUILD]   (default build)
# Ends with "test-web: N passed, N failed"; exits non-zero on any failure.
set -u
cd "$(dirname "$0")/.." || exit 2
build=${1:-build}
passed=0
failed=0

finish() {
    echo "test-web: $passed passed, $failed failed"
    [ "$failed" -eq 0 ]
    exit $?
}

if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
    echo "test-web: node and npm are needed (scripts/deps.sh test installs them)"
    failed=1
    finish
fi

pkg=web
if [ ! -d "$pkg/node_modules" ] ||
    [ "$pkg/package-lock.json" -nt "$pkg/node_modules/.package-lock.json" ]; then
    echo "test-web: npm ci in $pkg" >&2
    if ! (cd "$pkg" && npm ci --no-audit --no-fund --loglevel=error >&2); then
        echo "test-web: npm ci failed in $pkg"
        failed=1
        finish
    fi
fi

if node web/build.mjs --check; then
    passed=$((passed + 1))
else
    failed=$((failed + 1))
fi

# run_node NAME SCRIPT: runs web/test/SCRIPT and adds its
# "NAME: N passed, N failed" line; a crash counts as one failure.
run_node() {
    local name=$1 script=$2 out rc line
    out=$(node "web/test/$script" --build "$build" 2>&1)
    rc=$?
    printf '%s\n' "$out"
    line=$(printf '%s\n' "$out" | grep -E "^$name: [0-9]+ passed, [0-9]+ failed\$" | tail -n 1)
    if [ -n "$line" ]; then
        passed=$((passed + $(printf '%s' "$line" | sed -E 's/^[^:]+: ([0-9]+) passed.*/\1/')))
        failed=$((failed + $(printf '%s' "$line" | sed -E 's/.* ([0-9]+) failed$/\1/')))
    fi
    if [ "$rc" -ne 0 ] && { [ -z "$line" ] || [ "$rc" -gt 1 ]; }; then
        echo "test-web: $script exited with status $rc"
        failed=$((failed + 1))
    fi
}

run_node web-unit unit.mjs
run_node web-e2e e2e.mjs
finish
