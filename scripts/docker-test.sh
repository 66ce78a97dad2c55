#!/usr/bin/env bash
# docker-test.sh [BUILD] - `make docker-test`: builds the images of
# docker/Dockerfile, runs docker/compose.yaml (3 daemons on one store,
# nginx in front), sends a trade study through nginx and checks that it
# succeeds with one row per variant, then tears everything down.
#
# Needs root (dockerd). No registry is used: dockerd runs from a folder
# of its own (BUILD/docker-test: state, socket, pid file) with no bridge
# and no iptables, so every container is on the host network; the base
# image debian-local:bookworm is made once with debootstrap from the
# Debian mirror that this machine's apt sources name, and imported (kept
# in BUILD/docker-test/data for the next run). Docker is called by full
# path (/usr/bin/docker, Debian's 20.10 client) with BuildKit off.
# Prints "total: N passed, N failed".
set -eu

build=${1:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
W="$root/$build/docker-test"
mkdir -p "$W"
docker=/usr/bin/docker
compose=(docker-compose -f docker/compose.yaml -p cfacs-test)
export DOCKER_HOST="unix://$W/docker.sock" DOCKER_BUILDKIT=0
passed=0
failed=0
check() {
    if eval "$1"; then passed=$((passed + 1)); else
        failed=$((failed + 1)); echo "FAIL docker-test: $2"; fi
}

[ "$(id -u)" -eq 0 ] || { echo "docker-test: needs root (dockerd)" >&2; exit 1; }

stop_dockerd() {
    if [ -f "$W/dockerd.pid" ]; then
        local pid
        pid=$(cat "$W/dockerd.pid")
        kill "$pid" 2>/dev/null || true
        for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    fi
    if mountpoint -q "$W/exec/netns/default" 2>/dev/null; then
        umount "$W/exec/netns/default" || true
    fi
}
teardown() {
    "${compose[@]}" down -v --remove-orphans >/dev/null 2>&1 || true
    stop_dockerd
}
trap teardown EXIT

echo "docker-test: starting dockerd in $W"
dockerd --iptables=false --ip6tables=false --bridge=none \
    --data-root="$W/data" --exec-root="$W/exec" --pidfile="$W/dockerd.pid" \
    --host="$DOCKER_HOST" >"$W/dockerd.log" 2>&1 &
for _ in $(seq 100); do $docker info >/dev/null 2>&1 && break; sleep 0.2; done
$docker info >/dev/null

if ! $docker image inspect debian-local:bookworm >/dev/null 2>&1; then
    mirror=$(sed -n 's/^URIs: *\(http[^ ]*debian\)\/*$/\1/p' /etc/apt/sources.list.d/*.sources 2>/dev/null | head -n 1)
    [ -n "$mirror" ] || mirror=$(sed -n 's/^deb \(http[^ ]*debian\)\/* bookworm .*/\1/p' /etc/apt/sources.list 2>/dev/null | head -n 1)
    [ -n "$mirror" ] || { echo "docker-test: no Debian mirror in the apt sources" >&2; exit 1; }
    echo "docker-test: debootstrap bookworm from $mirror"
    rm -rf "$W/rootfs"
    debootstrap --variant=minbase bookworm "$W/rootfs" "$mirror" >"$W/debootstrap.log" 2>&1
    cat >"$W/rootfs/etc/apt/sources.list" <<SRC
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb ${mirror%/debian}/debian-security bookworm-security main
SRC
    rm -rf "$W/rootfs/var/cache/apt/archives/"*.deb "$W/rootfs/var/lib/apt/lists/"*
    tar --numeric-owner -C "$W/rootfs" -c . | $docker import - debian-local:bookworm >/dev/null
    rm -rf "$W/rootfs"
fi

t0=$(date +%s)
echo "docker-test: building the images"
$docker build -q --network=host -f docker/Dockerfile --target runtime -t cfacs:local . >/dev/null
$docker build -q --network=host -f docker/Dockerfile --target lb -t cfacs-lb:local . >/dev/null
echo "docker-test: images built in $(($(date +%s) - t0)) s"
size=$($docker image inspect cfacs:local --format '{{.Size}}')
echo "docker-test: cfacs:local is $((size / 1000000)) MB"
user=$($docker image inspect cfacs:local --format '{{.Config.User}}')
check '[ "$user" = cfacs ]' "the image runs as cfacs, not root ($user)"

"${compose[@]}" up -d --no-build >"$W/compose.log" 2>&1
url=http://127.0.0.1:18080
ok=0
for _ in $(seq 100); do
    if [ "$(curl -s -o /dev/null -w '%{http_code}' $url/readyz)" = 200 ]; then ok=1; break; fi
    sleep 0.2
done
check '[ $ok = 1 ]' "nginx answers /readyz with 200"

airfoil=$(python3 -c 'import json,sys; print(json.dumps({"text": open(sys.argv[1]).read()}))' tests/data/airfoils/sc20714.dat)
body="{\"airfoil\":$airfoil,\"recipe\":{\"steps\":[{\"surface\":\"upper\",\"epsilon\":0.01,\"segment\":[0.04,0.6]}]},\"sweep\":{\"/steps/0/epsilon\":[0.005,0.01,0.02,0.04],\"/steps/0/segment\":[[0.04,0.6],[0.1,0.6],[0.2,0.6]]}}"
resp=$(curl -s -X POST -H 'Content-Type: application/json' --data-binary "$body" $url/v1/jobs)
id=$(sed -n 's/.*"id":"\(j-[0-9a-f]*\)".*/\1/p' <<<"$resp")
check '[ -n "$id" ]' "POST /v1/jobs through nginx: $resp"
state=
for _ in $(seq 300); do
    state=$(curl -s $url/v1/jobs/"$id" | sed -n 's/.*"state":"\([a-z]*\)".*/\1/p')
    case $state in succeeded | failed | cancelled) break ;; esac
    sleep 0.2
done
check '[ "$state" = succeeded ]' "the study ends succeeded ($state)"
rows=$(curl -s $url/v1/jobs/"$id"/result | grep -o '"variant":' | wc -l)
check '[ "$rows" = 12 ]' "12 result rows ($rows)"
healthy=0
for _ in $(seq 50); do
    healthy=$($docker ps --filter health=healthy --format '{{.Names}}' | grep -c cfacsd || true)
    [ "$healthy" -lt 3 ] || break
    sleep 0.5
done
check '[ "$healthy" = 3 ]' "3 daemons report healthy (/livez)"
"${compose[@]}" logs --no-color >"$W/stack.log" 2>&1 || true
by=$(grep -o 'cfacsd[123][^|]*| .* variant job=' "$W/stack.log" | sed 's/[_ ].*//' | sort | uniq -c | tr '\n' ' ')
echo "docker-test: variants run by: $by"
echo "docker-test: $(($(date +%s) - t0)) s from build to the checked study"
echo "total: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
