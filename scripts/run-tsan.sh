#!/usr/bin/env bash
# The ThreadSanitizer stage (make tsan): runs the server and HTTP test
# programs of BUILD (a -fsanitize=thread build: the tests' own threads and
# the cfacsd they start are both instrumented), then test_http_mixed's
# mixed load for SECONDS. ThreadSanitizer writes its reports to each
# process's stderr: the daemon's end up in its log, which the tests
# search for "WARNING: ThreadSanitizer"; a test program's own reports make
# it exit 66. Ends with "total: N passed, N failed".
set -u
build=${1:-build-tsan}
secs=${2:-60}
cd "$(dirname "$0")/.." || exit 2
export CFACS_BUILD="$build"
export TSAN_OPTIONS="halt_on_error=0 exitcode=66 second_deadlock_stack=1 suppressions=$PWD/scripts/tsan.supp"
passed=0
failed=0
run_one() {
    local out rc line
    out=$("$@" 2>&1)
    rc=$?
    printf '%s\n' "$out"
    line=$(printf '%s\n' "$out" | grep -E '[0-9]+ passed, [0-9]+ failed' | tail -n 1)
    if [ -n "$line" ]; then
        passed=$((passed + $(sed -E 's/.*\b([0-9]+) passed.*/\1/' <<<"$line")))
        failed=$((failed + $(sed -E 's/.*\b([0-9]+) failed.*/\1/' <<<"$line")))
    fi
    if [ "$rc" -ne 0 ] && { [ -z "$line" ] || [ "$rc" -gt 1 ]; }; then
        echo "run-tsan: $1 exited with status $rc" >&2
        failed=$((failed + 1))
    fi
}
# test_http_hostile is left out: its 24-step request takes 30 s and more
# under ThreadSanitizer, too slow for its checks of what happens while it
# runs; the paths it drives (deadline, expiry, hang-ups) are in the mixed
# load, which runs last.
for t in $(find "$build/tests/server" "$build/tests/http" -type f -perm -u+x -name 'test_*' ! -name test_http_hostile | sort); do
    run_one "$t"
done
CFACS_MIXED_SECONDS=$secs run_one "$build/tests/http/test_http_mixed"
echo
echo "total: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
