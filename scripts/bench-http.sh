#!/usr/bin/env bash
# bench-http.sh [BUILD] - `make bench-http`: the HTTP overhead of cfacsd.
#
# wrk (Debian package, installed here when missing) POSTs one request body
# (tests/data/airfoils/sc20714.dat as {"airfoil":{"text":...}} with the
# cleanup preset, written by build/bench-inproc --body-out) to /v1/smooth
# of a real build/cfacsd with 2 workers, at 1, 4 and 32 connections (wrk
# threads = min(connections, 2)); the daemon is stopped with SIGTERM and
# the same body's work runs in-process (build/bench-inproc, 1 and 2
# threads), and last, for reference, a loop of `cfacs smooth` processes.
#
# Printed: one machine-readable line per measurement
#   bench-http-round round=1 mode=http workers=2 conns=4 rps=... p50_ms=...
#   bench-http-round round=1 mode=inproc threads=2 rps=... p50_ms=...
# then (medians over the rounds; with one round the same numbers)
#   bench-http mode=http workers=2 conns=4 rps=... p50_ms=... p99_ms=...
#   bench-http mode=inproc threads=2 rps=... p50_ms=... p99_ms=...
#   bench-http target=throughput conns=4 ratio=... want=0.80 met=yes|no
#       cpu_ratio=... quiet_rounds=N quiet_ratio=...
#   bench-http target=tail conns=4 ratio=... want=3 met=yes|no ...
# and a table of the same. ratio and met come from the medians over all
# rounds; quiet_ratio is the median of the per-round ratios of the rounds
# in which other processes used at most 10% of the CPUs.
#
# Targets (the issue): the daemon at 4 and at 32 connections reaches >= 80%
# of the requests/s of 2 in-process threads, and p99 <= 3 x p50 at 4
# connections.
#
# Fairness. wrk runs on the same machine and takes CPU from the daemon;
# other processes may too. For every run the CPU time of the daemon (all
# threads), of wrk and of everything else on the machine is read from
# /proc, and printed per request (cpu_ms/req, wrk_cpu_ms) and as the
# share of all CPUs that other processes used (other_cpu%). cpu_ms/req of
# the daemon next to that of the in-process work is the HTTP overhead
# that wrk does not distort; other_cpu% above a few percent means the
# machine was not quiet and the req/s figures are low by about that much
# (a neighbour on the host is not seen: it shows only as a higher CPU
# time per request, of the in-process work too). No CPU pinning: on a
# 2-CPU machine any taskset split would leave the daemon fewer CPUs than
# the in-process run has.
#
# Settings (environment): BENCH_SECONDS (each wrk run, 10),
# BENCH_INPROC_SECONDS (each in-process setting, 5), BENCH_ROUNDS (3:
# rounds alternate the order http/in-process, and the summary takes the
# medians; about 45 s a round), BENCH_CONNECTIONS ("1 4 32"),
# BENCH_WORKERS (2), BENCH_IO_THREADS (the daemon's default when unset),
# BENCH_AIRFOIL, BENCH_PRESET (cleanup), BENCH_PROCESS_LOOP (1: also time
# `cfacs smooth` processes; 0: skip).
set -eu

build=${1:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

airfoil=${BENCH_AIRFOIL:-tests/data/airfoils/sc20714.dat}
preset=${BENCH_PRESET:-cleanup}
seconds=${BENCH_SECONDS:-10}
inproc_seconds=${BENCH_INPROC_SECONDS:-5}
rounds=${BENCH_ROUNDS:-3}
connections=${BENCH_CONNECTIONS:-"1 4 32"}
workers=${BENCH_WORKERS:-2}
io_threads=${BENCH_IO_THREADS:-}
process_loop=${BENCH_PROCESS_LOOP:-1}
lua="$root/bench/http/smooth.lua"

for bin in cfacsd cfacs bench-inproc; do
    if [ ! -x "$build/$bin" ]; then
        echo "bench-http: $build/$bin missing (run make all)" >&2
        exit 2
    fi
done

# wrk from Debian, as scripts/deps.sh installs the build packages.
if ! command -v wrk >/dev/null 2>&1; then
    sudo_cmd=""
    if [ "$(id -u)" -ne 0 ]; then
        sudo_cmd="sudo"
    fi
    echo "bench-http: installing wrk" >&2
    export DEBIAN_FRONTEND=noninteractive
    $sudo_cmd apt-get update -qq
    $sudo_cmd apt-get install -y -qq --no-install-recommends wrk >/dev/null
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/cfacs-bench-http.XXXXXX")
daemon_pid=""
cleanup() {
    if [ -n "$daemon_pid" ] && kill -0 "$daemon_pid" 2>/dev/null; then
        kill -TERM "$daemon_pid" 2>/dev/null || true
        wait "$daemon_pid" 2>/dev/null || true
    fi
    rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# Private copies of the programs, so that a `make` running meanwhile
# cannot replace them in the middle of the runs.
mkdir "$tmp/bin"
for bin in cfacsd cfacs bench-inproc; do
    cp "$build/$bin" "$tmp/bin/$bin"
done
build="$tmp/bin"

ncpu=$(getconf _NPROCESSORS_ONLN)
clk_tck=$(getconf CLK_TCK)
TIMEFORMAT='%R %U %S'

# --- helpers -------------------------------------------------------------

# kv LINE KEY: the value of KEY=value in a "k=v k=v" line.
kv() {
    printf '%s\n' "$1" | tr ' ' '\n' | sed -n "s/^$2=//p" | head -n 1
}

# calc EXPR [FMT]: floating-point arithmetic (awk), 3 decimals by default.
calc() {
    awk "BEGIN { v = $1; printf \"${2:-%.3f}\", v }"
}

# pct EXPR: a CPU share in percent, whole, at least 0 (the ticks of /proc
# are 10 ms, so a share near 0 can come out slightly negative).
pct() {
    awk "BEGIN { v = $1; printf \"%.0f\", v < 0.5 ? 0 : v }"
}

# yesno EXPR: "yes" when the awk condition holds.
yesno() {
    awk "BEGIN { print ($1) ? \"yes\" : \"no\" }"
}

# proc_cpu PID: user+system CPU of the process (all threads), in ticks.
proc_cpu() {
    # after the ")" closing the command name, utime and stime are the
    # 12th and 13th fields (fields 14 and 15 of proc(5))
    sed 's/^.*) //' "/proc/$1/stat" | awk '{ print $12 + $13 }'
}

# sys_busy: ticks the whole machine (every CPU) spent in processes (user,
# nice, system), then in interrupts (irq, softirq: mostly the loopback
# network work, not charged to a process when it runs on an idle CPU).
sys_busy() {
    awk '/^cpu / { print $2 + $3 + $4, $7 + $8; exit }' /proc/stat
}

# http_raw PORT REQUEST_FILE OUT: sends the bytes of REQUEST_FILE on one
# connection and stores all the daemon answers until it closes (30 s at
# most).
http_raw() {
    exec 3<>"/dev/tcp/127.0.0.1/$1"
    cat "$2" >&3
    timeout 30 cat <&3 >"$3" || true
    exec 3<&-
}

# request_head CONNECTION: the request line and headers of the POST.
request_head() {
    printf 'POST /v1/smooth HTTP/1.1\r\nHost: 127.0.0.1\r\n'
    printf 'Content-Type: application/json\r\nContent-Length: %s\r\n' \
        "$body_len"
    printf 'Connection: %s\r\n\r\n' "$1"
}

# normalize_doc FILE: the document with the run times (elapsed_ms, which
# differ from run to run) zeroed, to compare two runs' documents.
normalize_doc() {
    sed -E 's/"elapsed_ms":[-+0-9.eE]+/"elapsed_ms":0/g' "$1" | tr -d '\n'
}

# --- the body ------------------------------------------------------------

body="$tmp/body.json"
"$build/bench-inproc" --body-out "$body" --preset "$preset" "$airfoil"
body_len=$(wc -c <"$body" | tr -d ' ')
"$build/bench-inproc" --body "$body" --threads none --seconds 1 \
    --doc-out "$tmp/inproc-doc.json" >/dev/null

# rows: one line per measurement,
#   round kind setting rps p50 p99 cpu_ms wrk_cpu_ms other_cpu_pct irq_pct
rows="$tmp/rows"
: >"$rows"

# --- the daemon ----------------------------------------------------------

start_daemon() {
    local args=(--listen 127.0.0.1:0 --workers "$workers" --db "$tmp/b.db"
                --log-requests off)
    if [ -n "$io_threads" ]; then
        args+=(--io-threads "$io_threads")
    fi
    # cfacsd refuses uid 0 without --allow-root (CI machines run as root)
    if [ "$(id -u)" -eq 0 ]; then
        args+=(--allow-root)
    fi
    rm -f "$tmp/b.db" "$tmp/b.db-wal" "$tmp/b.db-shm"
    "$build/cfacsd" "${args[@]}" >"$tmp/daemon.out" 2>"$tmp/daemon.err" &
    daemon_pid=$!
    port=""
    for _ in $(seq 1 100); do
        port=$(sed -n \
            's|^listening http://127\.0\.0\.1:\([0-9][0-9]*\)$|\1|p' \
            "$tmp/daemon.out")
        if [ -n "$port" ] || ! kill -0 "$daemon_pid" 2>/dev/null; then
            break
        fi
        sleep 0.1
    done
    if [ -z "$port" ]; then
        echo "bench-http: cfacsd did not start:" >&2
        cat "$tmp/daemon.err" >&2
        exit 3
    fi
}

stop_daemon() {
    kill -TERM "$daemon_pid"
    wait "$daemon_pid" || true
    daemon_pid=""
    if grep -Eq ' (warn|error) ' "$tmp/daemon.err"; then
        echo "bench-http: the daemon logged warnings:" >&2
        grep -E ' (warn|error) ' "$tmp/daemon.err" >&2 || true
    fi
}

# One request must answer 200 with the document the in-process work
# writes (run times aside) and a Content-Length; two requests on one
# connection show whether keep-alive holds.
check_daemon() {
    { request_head close; cat "$body"; } >"$tmp/req1"
    http_raw "$port" "$tmp/req1" "$tmp/resp1"
    local status
    status=$(head -n 1 "$tmp/resp1" | tr -d '\r')
    case "$status" in
    "HTTP/1.1 200"*) ;;
    *)
        echo "bench-http: the check request answered: $status" >&2
        head -c 2000 "$tmp/resp1" >&2
        exit 3
        ;;
    esac
    awk 'found { print } /^\r$/ { found = 1 }' "$tmp/resp1" \
        >"$tmp/http-doc.json"
    local same=NO
    if [ "$(normalize_doc "$tmp/http-doc.json")" = \
         "$(normalize_doc "$tmp/inproc-doc.json")" ]; then
        same=yes
    fi
    local cl
    cl=$(sed -n 's/^[Cc]ontent-[Ll]ength: *\([0-9]*\).*/\1/p' \
        "$tmp/resp1" | head -n 1)
    { request_head keep-alive; cat "$body"; request_head close
      cat "$body"; } >"$tmp/req2"
    http_raw "$port" "$tmp/req2" "$tmp/resp2"
    local ka
    ka=$(grep -o 'HTTP/1\.1 200 ' "$tmp/resp2" | wc -l | tr -d ' ')
    echo "bench-http: cfacsd --workers $workers" \
         "${io_threads:+--io-threads $io_threads }on $ncpu CPUs; body" \
         "$body_len bytes; answer 200 with Content-Length ${cl:-none};" \
         "same document as in-process: $same; keep-alive: $ka of 2" \
         "answered on one connection"
    if [ "$same" != yes ] || [ "$ka" != 2 ]; then
        echo "bench-http: the daemon's answer is not what it should be" >&2
        exit 3
    fi
}

http_round() { # ROUND
    start_daemon
    if [ "$1" = 1 ]; then
        check_daemon
    fi
    local c t d0 d1 s0 s1 i0 i1 line wall wu ws n rps p50 p99 bad dcpu wcpu
    local other irq
    for c in $connections; do
        t=$((c < 2 ? c : 2))
        d0=$(proc_cpu "$daemon_pid")
        read -r s0 i0 < <(sys_busy)
        { time wrk -t "$t" -c "$c" -d "${seconds}s" --timeout 10s --latency \
            -s "$lua" "http://127.0.0.1:$port/v1/smooth" -- "$body" \
            >"$tmp/wrk.txt" 2>&1; } 2>"$tmp/time.txt"
        d1=$(proc_cpu "$daemon_pid")
        read -r s1 i1 < <(sys_busy)
        line=$(grep '^wrk-result ' "$tmp/wrk.txt" || true)
        if [ -z "$line" ]; then
            echo "bench-http: wrk at $c connections printed no result:" >&2
            cat "$tmp/wrk.txt" >&2
            exit 3
        fi
        read -r wall wu ws <"$tmp/time.txt"
        n=$(kv "$line" requests)
        rps=$(kv "$line" rps)
        p50=$(kv "$line" p50_ms)
        p99=$(kv "$line" p99_ms)
        bad=$(($(kv "$line" errors_status) + $(kv "$line" errors_connect) +
               $(kv "$line" errors_read) + $(kv "$line" errors_write) +
               $(kv "$line" errors_timeout)))
        [ "$n" -gt 0 ] || n=1
        dcpu=$(calc "($d1 - $d0) * 1000 / $clk_tck / $n")
        wcpu=$(calc "($wu + $ws) * 1000 / $n")
        other=$(pct "(($s1 - $s0 - $d1 + $d0) / $clk_tck - $wu - $ws) \
            * 100 / ($wall * $ncpu)")
        irq=$(pct "($i1 - $i0) / $clk_tck * 100 / ($wall * $ncpu)")
        echo "$1 http conns=$c $rps $p50 $p99 $dcpu $wcpu $other $irq" \
            >>"$rows"
        echo "bench-http-round round=$1 mode=http workers=$workers conns=$c" \
             "threads=$t requests=$n rps=$rps p50_ms=$p50 p99_ms=$p99" \
             "p90_ms=$(kv "$line" p90_ms) max_ms=$(kv "$line" max_ms)" \
             "daemon_cpu_ms_per_req=$dcpu wrk_cpu_ms_per_req=$wcpu" \
             "other_cpu_pct=$other irq_pct=$irq errors=$bad"
        if [ "$bad" -ne 0 ]; then
            echo "bench-http: $bad requests at $c connections failed (not" \
                 "2xx, or socket errors):" >&2
            cat "$tmp/wrk.txt" >&2
        fi
    done
    stop_daemon
}

# --- in-process ----------------------------------------------------------

inproc_run() { # ROUND THREADS|process
    local args=(--body "$body" --seconds "$inproc_seconds") mode=inproc
    if [ "$2" = process ]; then
        args+=(--threads none --process-loop "$build/cfacs"
               --airfoil "$airfoil" --preset "$preset")
        mode=process
    else
        args+=(--threads "$2")
    fi
    local s0 s1 i0 i1 out line n cpu secs other irq
    read -r s0 i0 < <(sys_busy)
    out=$("$build/bench-inproc" "${args[@]}")
    read -r s1 i1 < <(sys_busy)
    line=$(printf '%s\n' "$out" | grep "^bench-http mode=$mode ")
    n=$(kv "$line" calls)
    cpu=$(kv "$line" cpu_ms_per_call)
    secs=$(kv "$line" seconds)
    other=$(pct "(($s1 - $s0) / $clk_tck - $n * $cpu / 1000) * 100 / \
        ($secs * $ncpu)")
    irq=$(pct "($i1 - $i0) / $clk_tck * 100 / ($secs * $ncpu)")
    if [ "$mode" = process ]; then
        printf '%s process loop' "$1" >>"$rows"
    else
        printf '%s inproc threads=%s' "$1" "$2" >>"$rows"
    fi
    printf ' %s %s %s %s - %s %s\n' "$(kv "$line" rps)" \
        "$(kv "$line" p50_ms)" "$(kv "$line" p99_ms)" "$cpu" "$other" "$irq" \
        >>"$rows"
    echo "bench-http-round round=$1 ${line#bench-http }" \
         "other_cpu_pct=$other irq_pct=$irq"
}

inproc_round() { # ROUND
    inproc_run "$1" 1
    inproc_run "$1" 2
}

# --- the rounds ----------------------------------------------------------

echo "bench-http: load average before: $(cut -d ' ' -f 1-3 /proc/loadavg)"
for r in $(seq 1 "$rounds"); do
    if [ $((r % 2)) = 1 ]; then
        http_round "$r"
        inproc_round "$r"
    else
        inproc_round "$r"
        http_round "$r"
    fi
done
if [ "$process_loop" = 1 ]; then
    inproc_run 1 process
fi
echo "bench-http: load average after: $(cut -d ' ' -f 1-3 /proc/loadavg)"

# --- summary: medians over the rounds -------------------------------------

# summary lines: kind setting rps p50 p99 cpu wcpu other irq rps_min
# rps_max n
awk '
function median(key, col,    n, i, j, v, t) {
    n = cnt[key]
    for (i = 1; i <= n; i++) v[i] = val[key, i, col]
    if (v[1] == "-") return "-"
    for (i = 2; i <= n; i++)          # insertion sort (mawk has no asort)
        for (j = i; j > 1 && v[j - 1] + 0 > v[j] + 0; j--) {
            t = v[j]; v[j] = v[j - 1]; v[j - 1] = t
        }
    if (n % 2) return v[(n + 1) / 2]
    return sprintf(col == 4 ? "%.1f" : col >= 9 ? "%.0f" : "%.3f",
                   (v[n / 2] + v[n / 2 + 1]) / 2)
}
{
    key = $2 " " $3
    if (!(key in cnt)) { order[++nkeys] = key; cnt[key] = 0 }
    n = ++cnt[key]
    for (c = 4; c <= 10; c++) val[key, n, c] = $c
    if (n == 1 || $4 + 0 < lo[key]) lo[key] = $4 + 0
    if (n == 1 || $4 + 0 > hi[key]) hi[key] = $4 + 0
}
END {
    for (k = 1; k <= nkeys; k++) {
        key = order[k]
        printf "%s", key
        for (c = 4; c <= 10; c++) printf " %s", median(key, c)
        printf " %s %s %d\n", lo[key], hi[key], cnt[key]
    }
}' "$rows" >"$tmp/summary"

echo
printf '%-20s %9s %9s %9s %11s %11s %10s %5s' setting req/s p50_ms p99_ms \
    cpu_ms/req wrk_cpu_ms other_cpu% irq%
if [ "$rounds" -gt 1 ]; then
    printf ' %17s' "req/s min-max"
fi
echo
while read -r kind setting rps p50 p99 cpu wcpu other irq lo hi n; do
    printf '%-20s %9s %9s %9s %11s %11s %10s %5s' "$kind $setting" "$rps" \
        "$p50" "$p99" "$cpu" "$wcpu" "$other" "$irq"
    if [ "$rounds" -gt 1 ]; then
        printf ' %17s' "$lo-$hi"
    fi
    echo
    case "$kind" in
    http) echo "bench-http mode=http workers=$workers $setting rps=$rps" \
               "p50_ms=$p50 p99_ms=$p99 daemon_cpu_ms_per_req=$cpu" \
               "wrk_cpu_ms_per_req=$wcpu other_cpu_pct=$other irq_pct=$irq" \
               "rounds=$n" \
               >>"$tmp/lines" ;;
    inproc) echo "bench-http mode=inproc $setting rps=$rps p50_ms=$p50" \
                 "p99_ms=$p99 cpu_ms_per_call=$cpu other_cpu_pct=$other" \
                 "irq_pct=$irq rounds=$n" >>"$tmp/lines" ;;
    process) echo "bench-http mode=process procs=1 rps=$rps p50_ms=$p50" \
                  "p99_ms=$p99 cpu_ms_per_call=$cpu other_cpu_pct=$other" \
                  "irq_pct=$irq" >>"$tmp/lines" ;;
    esac
done <"$tmp/summary"
echo "(medians over $rounds round(s). cpu_ms/req: CPU time of the daemon"
echo " (all threads) or of the in-process work, per request; wrk_cpu_ms:"
echo " wrk's own CPU per request; other_cpu%: share of all $ncpu CPUs that"
echo " other processes used during the run; irq%: share spent in interrupts"
echo " (mostly loopback networking on an otherwise idle CPU, charged to no"
echo " process); process loop: one \`cfacs smooth\` process after another,"
echo " exec and start-up included)"
echo
cat "$tmp/lines"

srow() { grep "^$1 " "$tmp/summary" | head -n 1; }
sfield() { srow "$1" | awk -v k="$2" '{ print $k }'; }

ip2=$(sfield "inproc threads=2" 3)
ip2cpu=$(sfield "inproc threads=2" 6)

# quiet_median RATIO...: the median of the given ratios ("-" for none).
quiet_median() {
    if [ "$#" -eq 0 ]; then
        echo -
        return
    fi
    printf '%s\n' "$@" | sort -g | awk '{ v[++n] = $1 } END {
        if (!n) print "-"
        else if (n % 2) print v[(n + 1) / 2]
        else printf "%.3f\n", (v[n / 2] + v[n / 2 + 1]) / 2 }'
}

# Throughput: ratio of the medians; with several rounds also each round's
# own ratio, marked * when other processes used more than 10% of the CPUs
# in either of its two runs, and the median over the other (quiet) rounds.
for c in 4 32; do
    if [ -z "$(srow "http conns=$c")" ]; then
        continue
    fi
    h=$(sfield "http conns=$c" 3)
    hcpu=$(sfield "http conns=$c" 6)
    ratio=$(calc "$h / $ip2")
    eff=$(calc "$ip2cpu / $hcpu")
    per_round=""
    quiet=()
    for r in $(seq 1 "$rounds"); do
        read -r a ao < <(awk -v r="$r" -v s="conns=$c" \
            '$1 == r && $2 == "http" && $3 == s { print $4, $9 }' "$rows")
        read -r b bo < <(awk -v r="$r" \
            '$1 == r && $3 == "threads=2" { print $4, $9 }' "$rows")
        q=$(calc "$a / $b" "%.3f")
        if [ "$(yesno "$ao > 10 || $bo > 10")" = yes ]; then
            per_round="$per_round $q*"
        else
            per_round="$per_round $q"
            quiet+=("$q")
        fi
    done
    qratio=$(quiet_median ${quiet[@]+"${quiet[@]}"})
    echo "bench-http target=throughput conns=$c ratio=$ratio want=0.80" \
         "met=$(yesno "$ratio >= 0.80") cpu_ratio=$eff" \
         "quiet_rounds=${#quiet[@]} quiet_ratio=$qratio"
    echo "  daemon at $c connections $h req/s / in-process 2 threads $ip2" \
         "req/s = $ratio (target >= 0.80); per round:$per_round" \
         "(* disturbed), quiet rounds' median $qratio; CPU per request," \
         "in-process / daemon = $eff"
done
if [ -n "$(srow "http conns=4")" ]; then
    p50=$(sfield "http conns=4" 4)
    p99=$(sfield "http conns=4" 5)
    ratio=$(calc "$p99 / $p50")
    per_round=""
    quiet=()
    for r in $(seq 1 "$rounds"); do
        read -r a b ao < <(awk -v r="$r" '$1 == r && $2 == "http" &&
            $3 == "conns=4" { print $5, $6, $9 }' "$rows")
        q=$(calc "$b / $a" "%.3f")
        if [ "$(yesno "$ao > 10")" = yes ]; then
            per_round="$per_round $q*"
        else
            per_round="$per_round $q"
            quiet+=("$q")
        fi
    done
    qratio=$(quiet_median ${quiet[@]+"${quiet[@]}"})
    echo "bench-http target=tail conns=4 ratio=$ratio want=3" \
         "met=$(yesno "$ratio <= 3") quiet_rounds=${#quiet[@]}" \
         "quiet_ratio=$qratio"
    echo "  daemon at 4 connections: p99 $p99 ms / p50 $p50 ms = $ratio" \
         "(target <= 3); per round:$per_round (* disturbed), quiet rounds'" \
         "median $qratio"
fi
noisy=$(awk '$9 != "-" && $9 + 0 > 10 { n++ } END { print n + 0 }' "$rows")
if [ "$noisy" -gt 0 ]; then
    echo "bench-http: warning: in $noisy measurement(s) other processes used" \
         "more than 10% of the CPUs; the req/s figures are disturbed (see" \
         "other_cpu%)"
fi
