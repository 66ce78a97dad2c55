#!/usr/bin/env bash
# Installs the Debian packages cfacs needs to build, test and run.
# Called by `make deps` (and so by every make target that builds) and by
# .ci/run. It only calls apt-get when a package is missing, so a second run
# costs a dpkg query and nothing else.
set -eu

packages=(
    build-essential pkg-config
    liblapack-dev libblas-dev
    libcjson-dev
    libmicrohttpd-dev
    libsqlite3-dev
    libcurl4-openssl-dev
    clang-format
)

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done

# Node.js and npm run the OpenAPI checks (scripts/check-openapi.sh). They
# are looked up as commands, not as packages, so that a Node.js installed
# another way (NodeSource's nodejs package carries npm) counts as present.
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)

if [ "${#missing[@]}" -eq 0 ]; then
    exit 0
fi

sudo_cmd=""
if [ "$(id -u)" -ne 0 ]; then
    sudo_cmd="sudo"
fi
echo "deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$sudo_cmd apt-get update -qq
$sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
