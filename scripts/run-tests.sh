#!/usr/bin/env bash
# Runs every test program under BUILD/tests, the reference check, the
# OpenAPI check and the dashboard's checks (scripts/test-web.sh: the
# committed bundle, the browser tests), prints each one's output, and ends
# with the summed "N passed, N failed".
# Exit status is non-zero when any check failed or any program crashed.
set -u
build=${1:-build}
cd "$(dirname "$0")/.." || exit 2
export CFACS_BUILD="$build" # the command-line tests run $build/cfacs
# The HTTP tests record every response here; check-openapi validates them
# against openapi.yaml at the end.
export CFACS_RECORD_DIR="$PWD/$build/http-records"
rm -rf "$CFACS_RECORD_DIR"
mkdir -p "$CFACS_RECORD_DIR"
passed=0
failed=0
skipped=0
status=0
run_one() {
    local name=$1; shift
    local out rc
    out=$("$@" 2>&1)
    rc=$?
    printf '%s\n' "$out"
    local line
    line=$(printf '%s\n' "$out" | grep -E '[0-9]+ passed, [0-9]+ failed' | tail -n 1)
    if [ -n "$line" ]; then
        local p f
        p=$(printf '%s' "$line" | sed -E 's/.*\b([0-9]+) passed.*/\1/')
        f=$(printf '%s' "$line" | sed -E 's/.*\b([0-9]+) failed.*/\1/')
        passed=$((passed + p))
        failed=$((failed + f))
        if printf '%s' "$line" | grep -qE '[0-9]+ skipped'; then
            skipped=$((skipped + $(printf '%s' "$line" | sed -E 's/.*\b([0-9]+) skipped.*/\1/')))
        fi
    fi
    if [ "$rc" -ne 0 ]; then
        status=1
        if [ -z "$line" ] || [ "$rc" -gt 1 ]; then
            echo "run-tests: $name exited with status $rc" >&2
            failed=$((failed + 1))
        fi
    fi
}
for t in $(find "$build/tests" -type f -perm -u+x -name 'test_*' | sort); do
    run_one "$t" "$t"
done
run_one cfacs-check "$build/cfacs-check" tests/data/reference/cases.json
run_one check-openapi bash scripts/check-openapi.sh --require-coverage "$CFACS_RECORD_DIR"
run_one test-web bash scripts/test-web.sh "$build"
run_one check-xreq bash scripts/check-xreq.sh
run_one check-banned bash scripts/check-banned.sh
echo
echo "total: $passed passed, $failed failed, $skipped skipped"
[ "$failed" -eq 0 ] || status=1
exit "$status"
