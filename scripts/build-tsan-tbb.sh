#!/usr/bin/env bash
# Builds Debian's own oneTBB (the source package of the installed libtbb-dev, with the
# Debian patches) with -fsanitize=thread into build/tbb-tsan/install, for the tsan
# presets (docs/user-guide.md, "Building and testing"). Debian's libtbb.so is not instrumented, so
# TSan cannot see the synchronisation inside it and reports a race in every parallel_for.
# Only libtbb is built (no tests, no tbbmalloc, no tbbbind). Idempotent: does nothing
# once the prefix holds a finished build; the first run needs root or sudo (it adds a
# deb-src entry and installs dpkg-dev if missing) and the network. Prints its wall time.
set -euo pipefail
cd "$(dirname "$0")/.."

start=$SECONDS
root=$PWD/build/tbb-tsan
prefix=$root/install
stamp=$prefix/.built-with-tsan

version=$(dpkg-query -W -f='${Version}' libtbb-dev)
if [[ -f $stamp && $(cat "$stamp") == "$version" ]]; then
    echo "build-tsan-tbb: oneTBB $version with TSan already in $prefix" >&2
    exit 0
fi

sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
    sudo_cmd=(sudo)
fi

# `apt-get source` unpacks with dpkg-source and applies the Debian patches.
if ! dpkg-query -W -f='${Status}' dpkg-dev 2>/dev/null | grep -q "install ok installed"; then
    echo "build-tsan-tbb: installing dpkg-dev" >&2
    "${sudo_cmd[@]}" apt-get update -qq
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends dpkg-dev
fi

# The source entries: the system's Debian entries with Types: deb-src.
src_list=/etc/apt/sources.list.d/ecc-engine-deb-src.sources
if ! apt-cache showsrc "onetbb=$version" 2>/dev/null | grep -q '^Package: onetbb'; then
    if [[ ! -f $src_list ]]; then
        sed 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources |
            "${sudo_cmd[@]}" tee "$src_list" >/dev/null
    fi
    "${sudo_cmd[@]}" apt-get update -qq
fi

rm -rf "$root/src" "$root/build" "$prefix"
mkdir -p "$root/src"
(cd "$root/src" && apt-get source -qq "onetbb=$version")
source_dir=$(find "$root/src" -mindepth 1 -maxdepth 1 -type d -name 'onetbb-*')

# TBB_SANITIZE=thread is oneTBB's own switch (adds -fsanitize=thread, turns off LTO);
# -O1 -g as TSan's documentation advises. Release keeps the name libtbb.so (Debug would
# build libtbb_debug.so with TBB_USE_DEBUG). -Wno-tsan: GCC warns at each
# atomic_thread_fence in TBB's headers that TSan does not model fences.
nice cmake -S "$source_dir" -B "$root/build" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release -DTBB_SANITIZE=thread \
    -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g -DNDEBUG -Wno-tsan" \
    -DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=thread \
    -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_INSTALL_LIBDIR=lib \
    -DTBB_TEST=OFF -DTBB_EXAMPLES=OFF -DTBB_STRICT=OFF \
    -DTBBMALLOC_BUILD=OFF -DTBBMALLOC_PROXY_BUILD=OFF \
    -DTBB_DISABLE_HWLOC_AUTOMATIC_SEARCH=ON >/dev/null
nice cmake --build "$root/build" -j2
cmake --install "$root/build" >/dev/null
echo "$version" >"$stamp"
echo "build-tsan-tbb: built oneTBB $version with TSan into $prefix in $((SECONDS - start)) s" >&2
