#!/usr/bin/env bash
# Installs the Debian packages ecc_engine needs to build and test, and only the
# ones that are missing (so a second run touches no network). Needs root or sudo.
set -euo pipefail

packages=(
    g++ cmake ninja-build python3 python3-matplotlib
    libeigen3-dev libxsimd-dev libtbb-dev
    libtomlplusplus-dev libcli11-dev libfmt-dev libspdlog-dev nlohmann-json3-dev zlib1g-dev
    libgtest-dev libgmock-dev libbenchmark-dev
    libopenmpi-dev openmpi-bin
    valgrind chromium
)

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done

if ((${#missing[@]} == 0)); then
    exit 0
fi

sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
    sudo_cmd=(sudo)
fi
echo "setup: installing ${missing[*]}" >&2
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
