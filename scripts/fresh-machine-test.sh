#!/usr/bin/env bash
# The first ten minutes of a new user, replayed: builds a bare Debian root
# with debootstrap (--variant=minbase; the mirror and suites are those of
# this machine's own apt sources), runs README.md's set-up line in it,
# clones this repository (its HEAD) with the root's git, and runs the
# README's two commands exactly as written there, `make run` in the
# background (it stays in the foreground) and `make test` beside it, as a
# user with two shells would. Then it runs the README's curl examples
# against that daemon and its command-line examples, and checks that
# scripts/deps.sh, as a non-root user without sudo, stops with the
# apt-get line to run. Prints the time of each stage and a summary.
#
# Usage (as root, by hand; not in CI): scripts/fresh-machine-test.sh [--keep]
#   --keep  leave the root (and its logs) in /var/tmp/cfacs-fresh.*
# Everything mounted is mounted in a private mount namespace (unshare), so
# nothing stays mounted when the script ends, however it ends; the root is
# removed afterwards unless --keep. Needs debootstrap (installed with
# apt-get when missing), network to the Debian mirror and to the npm
# registry, and 127.0.0.1:8080 free (the README's daemon listens there).
# Exit status 0 when every stage passed.
set -u

if [ "${1-}" = --inside ]; then
    inside=true
    shift
else
    inside=false
fi

say() { printf 'fresh: %s\n' "$*"; }
die() {
    say "$*" >&2
    exit 1
}

# ------------------------------------------------------------ outside

if ! $inside; then
    keep=false
    [ "${1-}" = --keep ] && keep=true
    [ "$(id -u)" -eq 0 ] || die "run as root (debootstrap, chroot, mount)"
    repo=$(cd "$(dirname "$0")/.." && pwd)
    git -C "$repo" rev-parse --verify -q HEAD >/dev/null ||
        die "$repo is not a git checkout"
    if ! command -v debootstrap >/dev/null; then
        say "installing debootstrap"
        DEBIAN_FRONTEND=noninteractive apt-get install -y -q \
            --no-install-recommends debootstrap >/dev/null ||
            die "apt-get install debootstrap failed"
    fi
    codename=$(. /etc/os-release && echo "${VERSION_CODENAME-}")
    [ -n "$codename" ] || die "no VERSION_CODENAME in /etc/os-release"
    # "URI SUITE COMPONENTS" for each Debian suite of this release in the
    # machine's apt sources (one-line and deb822 forms)
    sources=$(
        {
            cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null |
                awk '$1 == "deb" { o = ($2 ~ /^\[/) ? 1 : 0;
                       uri = $(2 + o); suite = $(3 + o); comps = "";
                       for (i = 4 + o; i <= NF; i++) comps = comps " " $i;
                       print uri, suite comps }'
            for f in /etc/apt/sources.list.d/*.sources; do
                [ -f "$f" ] || continue
                awk 'function flush() { if (types ~ /(^| )deb( |$)/)
                         for (u in uris) for (s in suites)
                             print u, s, comps;
                         delete uris; delete suites; types = comps = "" }
                     /^[[:space:]]*#/ { next }
                     /^[[:space:]]*$/ { flush(); next }
                     { key = tolower($1); sub(/:$/, "", key) }
                     key == "types" { types = $0; sub(/^[^:]*:[[:space:]]*/, "", types) }
                     key == "uris" { for (i = 2; i <= NF; i++) uris[$i] = 1 }
                     key == "suites" { for (i = 2; i <= NF; i++) suites[$i] = 1 }
                     key == "components" { comps = $0; sub(/^[^:]*:[[:space:]]*/, "", comps) }
                     END { flush() }' "$f"
            done
        } | awk -v c="$codename" '$2 == c || index($2, c "-") == 1' | sort -u
    )
    mirror=$(awk -v c="$codename" '$2 == c { print $1; exit }' <<<"$sources")
    [ -n "$mirror" ] || die "no '$codename' suite in the apt sources"
    if curl -s -o /dev/null --max-time 2 http://127.0.0.1:8080/ 2>/dev/null ||
        (exec 3<>/dev/tcp/127.0.0.1/8080) 2>/dev/null; then
        die "127.0.0.1:8080 is in use; the README's make run listens there"
    fi
    work=$(mktemp -d /var/tmp/cfacs-fresh.XXXXXX) || die "mktemp failed"
    mkdir -p "$work/root" "$work/logs"
    say "root $work/root, Debian $codename from $mirror"
    say "apt sources of the root:"
    sed 's/^/    /' <<<"$sources"
    unshare --mount --propagation private \
        bash "$0" --inside "$work" "$repo" "$codename" "$mirror" "$sources"
    rc=$?
    # the namespace is gone, and its mounts with it; make sure before rm
    if grep -q " $work/" /proc/self/mountinfo; then
        say "something is still mounted under $work; not removing it" >&2
        exit 1
    fi
    if $keep; then
        say "kept $work"
    else
        rm -rf "$work"
        say "removed $work"
    fi
    exit "$rc"
fi

# ------------------------------------------------------------- inside
# (a private mount namespace: arguments WORK REPO CODENAME MIRROR SOURCES)

work=$1
repo=$2
codename=$3
mirror=$4
sources=$5
root=$work/root
logs=$work/logs
src=/root/cfacs # the clone, inside the root
failures=0
summary=()

elapsed() { awk -v a="$1" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }
note() { summary+=("$(printf '%-34s %s' "$1" "$2")"); say "$1: $2"; }
bad() {
    failures=$((failures + 1))
    note "$1" "FAIL $2"
}
# A clean environment, as a login would give. NODE_EXTRA_CA_CERTS makes
# Node.js (npm) trust the system bundle too, which on a normal machine it
# already does; behind a TLS-intercepting proxy the bundle holds its CA.
root_env=(/usr/bin/env -i HOME=/root TERM=dumb LANG=C.UTF-8
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin
    NODE_EXTRA_CA_CERTS=/etc/ssl/certs/ca-certificates.crt)
in_root() { chroot "$root" "${root_env[@]}" /bin/bash -c "$1"; }
packages() { chroot "$root" dpkg-query -W -f='${Status}\n' 2>/dev/null |
    grep -c "install ok installed"; }

daemon_pid=""
cleanup() {
    if [ -n "$daemon_pid" ]; then
        kill -TERM -- "-$daemon_pid" 2>/dev/null
        sleep 2
        kill -KILL -- "-$daemon_pid" 2>/dev/null
    fi
    for m in dev/pts dev sys proc; do
        mountpoint -q "$root/$m" 2>/dev/null && umount -R "$root/$m" 2>/dev/null
        mountpoint -q "$root/$m" 2>/dev/null && umount -R -l "$root/$m"
    done
}
trap cleanup EXIT

# stage NAME LOGFILE COMMAND (in the root): runs it, timed; on failure the
# end of its log is shown.
stage() {
    local name=$1 log=$2 cmd=$3 t0
    say "$name: $cmd"
    t0=$(date +%s.%N)
    in_root "$cmd" >"$logs/$log" 2>&1
    local rc=$?
    local secs
    secs=$(elapsed "$t0")
    if [ "$rc" -eq 0 ]; then
        note "$name" "$secs s"
    else
        tail -n 25 "$logs/$log" | sed 's/^/    | /'
        bad "$name" "status $rc after $secs s"
    fi
    return "$rc"
}

# 1. the bare root
t0=$(date +%s.%N)
say "debootstrap --variant=minbase $codename (log: $logs/debootstrap.log)"
if ! debootstrap --variant=minbase "$codename" "$root" "$mirror" \
    >"$logs/debootstrap.log" 2>&1; then
    tail -n 20 "$logs/debootstrap.log" | sed 's/^/    | /'
    die "debootstrap failed"
fi
note "debootstrap (minbase)" "$(elapsed "$t0") s, $(packages) packages"
awk '{ print "deb", $0 }' <<<"$sources" >"$root/etc/apt/sources.list"
cp /etc/resolv.conf "$root/etc/resolv.conf"
# This machine may reach the network through a TLS-intercepting proxy
# whose CA only its own bundle holds; the root trusts that bundle too
# (ca-certificates, once installed, adds /usr/local/share/ca-certificates).
if [ -s /etc/ssl/certs/ca-certificates.crt ]; then
    mkdir -p "$root/usr/local/share/ca-certificates"
    cp /etc/ssl/certs/ca-certificates.crt \
        "$root/usr/local/share/ca-certificates/host-bundle.crt"
fi
mount -t proc proc "$root/proc"
mount --rbind /sys "$root/sys"
mount --rbind /dev "$root/dev"

# 2. what README.md says must be there first, and the clone
git clone -q --bare "$repo" "$work/cfacs.git" || die "git clone --bare failed"
readme=$work/README.md
git -C "$work/cfacs.git" show HEAD:README.md >"$readme"
prereq=$(grep -m1 -E '^apt-get (update|install)' "$readme")
[ -n "$prereq" ] || die "README.md has no apt-get line"
stage "README's set-up line" prereq.log "$prereq"
note "  packages after it" "$(packages)"
in_root 'update-ca-certificates' >/dev/null 2>&1 # the host's bundle, above
mkdir -p "$root/srv"
mv "$work/cfacs.git" "$root/srv/cfacs.git"
stage "git clone (in the root)" clone.log "git clone -q /srv/cfacs.git $src" ||
    die "no clone"
note "  commit" "$(git -C "$root/srv/cfacs.git" log -1 --format='%h %s' | cut -c1-60)"

# 3. deps.sh as a non-root user without sudo: a message, not a shell error
cp "$root$src/scripts/deps.sh" "$root/tmp/deps.sh"
chroot --userspec=65534:65534 "$root" /usr/bin/env -i PATH=/usr/bin:/bin \
    /bin/bash /tmp/deps.sh run >"$logs/nonroot.log" 2>&1
rc=$?
if [ "$rc" -ne 0 ] && grep -q "as root, run" "$logs/nonroot.log" &&
    ! grep -q "command not found" "$logs/nonroot.log"; then
    note "deps.sh as non-root, no sudo" "stops (status $rc) with the apt-get line"
    sed 's/^/    | /' "$logs/nonroot.log"
else
    sed 's/^/    | /' "$logs/nonroot.log"
    bad "deps.sh as non-root, no sudo" "status $rc"
fi

# 4. README's two commands, exactly as written: the block that starts
# with make run; each line a command, its comment dropped
mapfile -t cmds < <(awk '/^```sh$/ { inb = 1; n = 0; next }
    /^```$/ { if (inb && first) exit; inb = 0; next }
    inb { line = $0; sub(/[[:space:]]*#.*/, "", line);
          if (line == "") next;
          if (n++ == 0 && line !~ /^make run/) { inb = 0; next }
          first = 1; print line }' "$readme")
[ "${#cmds[@]}" -ge 2 ] || die "README.md has no block starting with make run"
say "README's commands: ${cmds[*]/%/;}"
before=$(packages)
t0=$(date +%s.%N)
say "${cmds[0]} (in the background: it stays in the foreground)"
setsid chroot "$root" "${root_env[@]}" \
    /bin/bash -c "cd $src && ${cmds[0]}" >"$logs/run.log" 2>&1 &
daemon_pid=$!
listening=false
for _ in $(seq 1800); do # 15 minutes at most
    if grep -q '^listening http://' "$logs/run.log"; then
        listening=true
        break
    fi
    kill -0 "$daemon_pid" 2>/dev/null || break
    sleep 0.5
done
secs=$(elapsed "$t0")
if $listening; then
    note "${cmds[0]}: listening after" "$secs s, $(($(packages) - before)) packages installed"
    say "  ${cmds[0]} printed $(grep -cE '^(deps:|Get:|Setting up)' \
        "$logs/run.log") progress lines (deps:, Get:, Setting up)"
else
    tail -n 25 "$logs/run.log" | sed 's/^/    | /'
    bad "${cmds[0]}" "not listening after $secs s"
    exit 1
fi

# 5. the curl examples of README.md against it: the block after "With the
# daemon running"; JOB_ID is the job the POST made, polled until it ends
mapfile -t examples < <(awk '/^With the daemon running/ { want = 1; next }
    want && /^```sh$/ { inb = 1; next }
    inb && /^```$/ { exit }
    inb { if ($0 ~ /^[[:space:]]*#/) next;
          if (sub(/\\$/, "")) { acc = acc $0; next }
          print acc $0; acc = "" }' "$readme")
job=""
n_ok=0
for c in "${examples[@]}"; do
    c=$(tr -s ' ' <<<"$c")
    if [[ $c == *JOB_ID* ]]; then
        [ -n "$job" ] || { bad "example: $c" "no job id"; continue; }
        if [[ $c == *'/v1/jobs/JOB_ID' ]]; then # "poll it"
            for _ in $(seq 600); do
                in_root "cd $src && ${c//JOB_ID/$job}" >"$logs/ex.out" 2>&1
                grep -qE '"state": ?"(succeeded|failed|cancelled)"' "$logs/ex.out" && break
                sleep 0.5
            done
        fi
        c=${c//JOB_ID/$job}
    fi
    in_root "cd $src && $c" >"$logs/ex.out" 2>"$logs/ex.err"
    rc=$?
    out=$logs/ex.out
    if [[ $c =~ \>\ *([^ ]+)$ ]]; then
        out=$root$src/${BASH_REMATCH[1]}
    fi
    short=$(cut -c1-90 <<<"$c")
    if [ "$rc" -ne 0 ] || [ ! -s "$out" ] ||
        grep -q 'urn:cfacs:problem' "$out" ||
        { [[ $c == *' -i '* ]] && ! head -n1 "$out" | grep -qE '^HTTP/1.1 2'; } ||
        { [[ $c == *'/v1/jobs/'* ]] && [[ $c != */result ]] && [[ $c != */variants/* ]] &&
            ! grep -qE '"state": ?"succeeded"' "$out"; }; then
        head -c 600 "$out" | sed 's/^/    | /'
        bad "example: $short" "status $rc"
        continue
    fi
    if [[ $c == *' -i '* ]]; then
        job=$(tr -d '\r' <"$out" | sed -nE 's|^[Ll]ocation: .*/v1/jobs/([^/ ]+)$|\1|p')
    fi
    n_ok=$((n_ok + 1))
    say "  ok: $short"
done
note "README curl examples" "$n_ok of ${#examples[@]} answered 2xx, no problem document"

# 6. the second command, beside the running daemon
for ((k = 1; k < ${#cmds[@]}; k++)); do
    before=$(packages)
    if stage "${cmds[k]} (beside make run)" "cmd$k.log" "cd $src && ${cmds[k]}"; then
        :
    fi
    total=$(grep -E '^total: ' "$logs/cmd$k.log" | tail -n 1)
    [ -n "$total" ] && note "  ${cmds[k]}: $total" "$(($(packages) - before)) packages installed"
    if grep -qi 'warning' "$logs/cmd$k.log"; then
        grep -i 'warning' "$logs/cmd$k.log" | head -n 5 | sed 's/^/    | /'
        note "  ${cmds[k]}: warnings" "$(grep -ci 'warning' "$logs/cmd$k.log") lines"
    fi
done
note "  node, npm" "$(in_root 'node --version; npm --version' | tr '\n' ' ')"

# 7. the command-line examples (inline `./build/cfacs ...` and blocks)
mapfile -t clis < <(awk '/^```/ { inb = !inb; next }
    inb && /^\.\/build\/cfacs / { acc = $0; while (sub(/\\$/, "", acc)) {
        getline nxt; acc = acc nxt }; print acc; next }
    !inb { while (match($0, /`\.\/build\/cfacs [^`]*`/)) {
        print substr($0, RSTART + 1, RLENGTH - 2); $0 = substr($0, RSTART + RLENGTH) } }' "$readme")
n_ok=0
for c in "${clis[@]}"; do
    c=$(tr -s ' ' <<<"$c")
    in_root "cd $src && $c" >"$logs/cli.out" 2>&1
    rc=$?
    if [ "$rc" -eq 0 ]; then
        n_ok=$((n_ok + 1))
        say "  ok: $(cut -c1-90 <<<"$c")"
    else
        tail -n 5 "$logs/cli.out" | sed 's/^/    | /'
        bad "cli: $(cut -c1-60 <<<"$c")" "status $rc"
    fi
done
note "README command-line examples" "$n_ok of ${#clis[@]} exit 0"

# 8. stop the daemon (Ctrl-C of the first shell)
kill -INT -- "-$daemon_pid" 2>/dev/null
for _ in $(seq 40); do
    kill -0 "$daemon_pid" 2>/dev/null || break
    sleep 0.25
done
if kill -0 "$daemon_pid" 2>/dev/null; then
    bad "make run: Ctrl-C" "still running after 10 s"
else
    daemon_pid=""
fi

echo
say "summary ($(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)):"
printf '    %s\n' "${summary[@]}"
say "$failures failed"
[ "$failures" -eq 0 ]
