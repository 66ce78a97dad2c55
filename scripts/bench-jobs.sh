#!/usr/bin/env bash
# bench-jobs.sh [BUILD] - `make bench-jobs`: the job path of cfacsd against
# synchronous requests on the same daemon.
#
# For each fsync delay in BENCH_FSYNC_DELAYS (default "0 5" ms), a fresh
# build/cfacsd (2 workers, SQLite store on disk under BUILD/bench-jobs-run/)
# is started, with build/libfsync-delay.so preloaded when the delay is
# not 0 (every fsync/fdatasync of the daemon then waits that long first,
# as on slow or networked storage). BENCH_ROUNDS rounds (default 3, the
# order job/sync alternating) run build/bench-jobs: the 1000-variant
# sc20714 study as one job, then as 1000 POST /v1/smooth from 2 client
# threads. The daemon stops with SIGTERM; the store's bytes per variant
# are read from the file (python3's sqlite3).
#
# Printed: the bench-jobs lines of every run, then per delay
#   bench-jobs-summary fsync_delay_ms=D job_variants_per_s=... (median)
#       sync_variants_per_s=... ratio=... want=0.80 met=yes|no
#       result_ms=... job_cpu_ms=... sync_cpu_ms=... syncs_per_variant=...
# (job_cpu_ms, sync_cpu_ms: CPU time of the daemon, all threads, per
# variant, read from /proc around each run; less disturbed by other load
# on the machine than the rates)
#   bench-jobs-storage bytes_per_variant_plain=... bytes_per_variant=...
#       file_bytes_per_variant=...
# (plain: the documents as text, what schema version 2 stored; stored:
# as they are now, deflated.)
set -eu

build=${1:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
delays=${BENCH_FSYNC_DELAYS:-"0 5"}
rounds=${BENCH_ROUNDS:-3}
airfoil=tests/data/airfoils/sc20714.dat
work="$build/bench-jobs-run"
rm -rf "$work"
mkdir -p "$work"
root_flag=()
[ "$(id -u)" -ne 0 ] || root_flag=(--allow-root)
pid=
cleanup() { [ -z "$pid" ] || kill "$pid" 2>/dev/null || true; }
trap cleanup EXIT

# CPU time (utime + stime, clock ticks) of a process, from /proc.
cpu_ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }
tck=$(getconf CLK_TCK)
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p"; }

for d in $delays; do
    db="$work/d$d.db"
    out="$work/d$d.out"
    : >"$out"
    env_pre=()
    [ "$d" = 0 ] || env_pre=(LD_PRELOAD="$root/$build/libfsync-delay.so")
    CFACS_FSYNC_DELAY_MS=$d CFACS_FSYNC_REPORT=1 env "${env_pre[@]}" \
        "$build/cfacsd" --listen 127.0.0.1:0 --workers 2 --db "$db" \
        "${root_flag[@]}" >"$work/d$d.stdout" 2>"$work/d$d.log" &
    pid=$!
    port=
    for _ in $(seq 100); do
        port=$(sed -n 's/^listening http:\/\/127.0.0.1:\([0-9]*\)$/\1/p' "$work/d$d.stdout")
        [ -z "$port" ] || break
        sleep 0.1
    done
    [ -n "$port" ] || { echo "bench-jobs: cfacsd did not start" >&2; cat "$work/d$d.log" >&2; exit 1; }
    url="http://127.0.0.1:$port"
    for r in $(seq "$rounds"); do
        if [ $((r % 2)) = 1 ]; then order="job sync"; else order="sync job"; fi
        for m in $order; do
            c0=$(cpu_ticks "$pid")
            line=$("$build/bench-jobs" "$url" "$airfoil" "$m" 2)
            c1=$(cpu_ticks "$pid")
            cpu=$(awk -v a="$c0" -v b="$c1" -v t="$tck" 'BEGIN {printf "%.2f", (b - a) * 1000 / t / 1000}')
            echo "$line daemon_cpu_ms_per_variant=$cpu" |
                sed "s/^bench-jobs /bench-jobs fsync_delay_ms=$d round=$r /" | tee -a "$out"
        done
    done
    kill -TERM "$pid"
    wait "$pid" || true
    pid=
    syncs=$(sed -n 's/^fsync_delay: \([0-9]*\) syncs$/\1/p' "$work/d$d.log")
    job=$(grep mode=job "$out" | field variants_per_s | median)
    sync=$(grep mode=sync "$out" | field variants_per_s | median)
    res=$(grep mode=job "$out" | field result_ms_median | median)
    jcpu=$(grep mode=job "$out" | field daemon_cpu_ms_per_variant | median)
    scpu=$(grep mode=sync "$out" | field daemon_cpu_ms_per_variant | median)
    ratio=$(awk -v a="$job" -v b="$sync" 'BEGIN {printf "%.2f", a / b}')
    met=$(awk -v r="$ratio" 'BEGIN {print (r >= 0.8) ? "yes" : "no"}')
    spv=
    [ -z "$syncs" ] || spv=$(awk -v s="$syncs" -v n="$rounds" 'BEGIN {printf "%.3f", s / (2000 * n)}')
    echo "bench-jobs-summary fsync_delay_ms=$d job_variants_per_s=$job" \
        "sync_variants_per_s=$sync ratio=$ratio want=0.80 met=$met" \
        "result_ms=$res job_cpu_ms=$jcpu sync_cpu_ms=$scpu" \
        "${spv:+ syncs_per_variant=$spv}"
    python3 - "$db" <<'PY'
import os, sqlite3, sys
path = sys.argv[1]
db = sqlite3.connect(path)
n, plain, stored = db.execute(
    "SELECT count(*),"
    " sum(coalesce(document_len, 0) + length(coalesce(summary, ''))"
    " + length(recipe) + length(parameters)),"
    " sum(coalesce(length(document_z), 0) + length(coalesce(summary, ''))"
    " + length(recipe) + length(parameters))"
    " FROM variants WHERE state = 2").fetchone()
db.execute("PRAGMA wal_checkpoint(TRUNCATE)")
db.close()
size = os.path.getsize(path)
if n:
    print("bench-jobs-storage variants=%d bytes_per_variant_plain=%d "
          "bytes_per_variant=%d file_bytes_per_variant=%d"
          % (n, plain / n, stored / n, size / n))
PY
done
