#!/usr/bin/env bash
# Installs the Debian packages cfacs needs, by purpose:
#   run   the compiler and the seven libraries of the daemon and the command
#         line (LAPACK, BLAS, cJSON, libmicrohttpd, SQLite, zlib, GnuTLS for
#         token hashes and TLS)                              - make run
#   test  run's, plus libcurl for the HTTP tests, openssl (the TLS tests
#         make certificates and probe protocol versions with it),
#         Node.js with npm for the OpenAPI check and the dashboard's
#         build and browser tests, and Chromium for the latter
#         (scripts/test-web.sh)                             - make test
#   dev   the formatter (clang-format) and clang with libFuzzer for the
#         fuzz harnesses of fuzz/                           - make format,
#                                                             make fuzz
#   cluster  nginx and python3 for the multi-daemon test     - make cluster-test
#   docker   docker.io, docker-compose, debootstrap, curl     - make docker-test
#   all   every group                                       - .ci/run
# Usage: scripts/deps.sh [GROUP]... (default: all). Called by the make
# targets that need them and by .ci/run. It only calls apt-get when a
# package is missing, so a second run costs a dpkg query and nothing else.
# apt-get runs as root, or through sudo for another user; without either
# it stops and says what to run as root.
set -eu

run_packages=(
    gcc libc6-dev make pkg-config
    liblapack-dev libblas-dev
    libcjson-dev
    libmicrohttpd-dev
    libsqlite3-dev
    zlib1g-dev
    libgnutls28-dev
)
test_packages=(
    libcurl4-openssl-dev
    openssl
    chromium
)
dev_packages=(
    clang-format
    clang
)
cluster_packages=(
    nginx
    python3
)
docker_packages=(
    docker.io
    docker-compose
    debootstrap
    curl
    python3
)

want=()
node=false
[ "$#" -gt 0 ] || set -- all
for group in "$@"; do
    case $group in
    run) want+=("${run_packages[@]}") ;;
    test) want+=("${run_packages[@]}" "${test_packages[@]}"); node=true ;;
    dev) want+=("${dev_packages[@]}") ;;
    cluster) want+=("${run_packages[@]}" "${cluster_packages[@]}") ;;
    docker) want+=("${docker_packages[@]}") ;;
    all)
        want+=("${run_packages[@]}" "${test_packages[@]}" "${dev_packages[@]}"
            "${cluster_packages[@]}" "${docker_packages[@]}")
        node=true
        ;;
    *)
        echo "deps: unknown group '$group' (run, test, dev, cluster, docker or all)" >&2
        exit 2
        ;;
    esac
done

missing=()
for p in "${want[@]}"; do
    case " ${missing[*]-} " in *" $p "*) continue ;; esac
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null |
        grep -q "install ok installed"; then
        missing+=("$p")
    fi
done

# Node.js and npm run the OpenAPI checks and the dashboard's build and
# tests. They are looked up as commands, not as packages, so that a
# Node.js installed another way (NodeSource's nodejs package carries npm)
# counts as present.
if $node; then
    command -v node >/dev/null 2>&1 || missing+=(nodejs)
    command -v npm >/dev/null 2>&1 || missing+=(npm)
fi

if [ "${#missing[@]}" -eq 0 ]; then
    exit 0
fi

apt=(env DEBIAN_FRONTEND=noninteractive apt-get)
if [ "$(id -u)" -ne 0 ]; then
    if ! command -v sudo >/dev/null 2>&1; then
        {
            echo "deps: missing Debian packages: ${missing[*]}"
            echo "deps: this user is not root and sudo is not installed; as root, run"
            echo "    apt-get update && apt-get install -y --no-install-recommends ${missing[*]}"
            echo "deps: (or install sudo and give this user sudo rights), then run make again"
        } >&2
        exit 1
    fi
    apt=(sudo "${apt[@]}")
fi
echo "deps: installing ${#missing[@]} packages and what they need:" \
    "${missing[*]}" >&2
echo "deps: apt-get update" >&2
"${apt[@]}" -q update >&2
echo "deps: apt-get install" >&2
"${apt[@]}" -q -y --no-install-recommends -o Dpkg::Use-Pty=0 \
    install "${missing[@]}" >&2
echo "deps: done" >&2
