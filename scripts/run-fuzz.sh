#!/usr/bin/env bash
# Runs every libFuzzer harness of BUILD (build-fuzz) for SECONDS each
# (make fuzz: 120, make fuzz-smoke: 20): a fresh working corpus in
# BUILD/corpus/<name>, seeded from fuzz/seeds/<name> (and, for the file
# reader, tests/data/airfoils), with fuzz/dict/<name>.dict. A harness
# passes when libFuzzer ends by its time limit: any crash, leak, sanitizer
# report, or input slower than 1 s (-timeout=1) fails it, and the
# reproducer is left in BUILD/findings/. Ends with "total: N passed, N
# failed".
set -u
build=${1:-build-fuzz}
secs=${2:-20}
cd "$(dirname "$0")/.." || exit 2
passed=0
failed=0
mkdir -p "$build/findings"
for bin in "$build"/fuzz_*; do
    [ -x "$bin" ] || continue
    name=$(basename "$bin")
    short=${name#fuzz_}
    corpus="$build/corpus/$short"
    rm -rf "$corpus"
    mkdir -p "$corpus"
    seeds=()
    [ -d "fuzz/seeds/$short" ] && seeds+=("fuzz/seeds/$short")
    [ "$short" = airfoil_io ] && seeds+=(tests/data/airfoils)
    dict=()
    [ -f "fuzz/dict/$short.dict" ] && dict=(-dict="fuzz/dict/$short.dict")
    echo "run-fuzz: $name for $secs s"
    if ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
        "$bin" -max_total_time="$secs" -timeout=1 -rss_limit_mb=2048 \
        -max_len=65536 -print_final_stats=1 "${dict[@]}" \
        -artifact_prefix="$build/findings/$name-" \
        "$corpus" "${seeds[@]}" > "$build/$name.log" 2>&1; then
        echo "run-fuzz: $name: ok ($(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$build/$name.log" | grep -o '[0-9]*$') runs)"
        passed=$((passed + 1))
    else
        echo "run-fuzz: $name: FAILED (see $build/$name.log and $build/findings/)"
        grep -E 'ERROR|SUMMARY|Test unit written' "$build/$name.log" | head -n 5
        failed=$((failed + 1))
    fi
done
echo
echo "total: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
