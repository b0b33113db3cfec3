#!/usr/bin/env bash
# The CI sanitizer job (docs/user-guide.md, "Building and testing"), run after the Release suite:
# AddressSanitizer + UndefinedBehaviorSanitizer (presets asan, asan-ci) over the short tests
# of the engine's areas (solver, neighbours, sph, particles, fibres, io, config, implicit,
# app: the run loop, checkpoints and restarts through the real executable).
# Then ThreadSanitizer (presets tsan, tsan-ci) over the threaded loops: scripts/build-tsan-tbb.sh
# first builds Debian's oneTBB source with -fsanitize=thread (once; TSan cannot see the
# synchronisation inside the uninstrumented libtbb.so), then the tests of solver, neighbours,
# sph, particles, fibres, implicit and app run against it, less the one-thread runs and the
# long single-case ones (CMakePresets.json, test preset tsan-ci).
# Each build compiles only the test programs its tests need (and ecc_engine, which the app
# tests run). Tests labelled validation, verification or slow_under_sanitizers are left out
# (tests/CMakeLists.txt). Prints the wall time of every stage and of the whole job.
set -euo pipefail
cd "$(dirname "$0")/.."

job_start=$SECONDS
stage() {
    local start=$SECONDS
    "$@"
    echo "sanitizer-job: '$*' took $((SECONDS - start)) s" >&2
}

stage cmake --preset asan
stage cmake --build --preset asan-ci
stage ctest --preset asan-ci
stage scripts/build-tsan-tbb.sh
stage cmake --preset tsan
stage cmake --build --preset tsan-ci
stage ctest --preset tsan-ci
echo "sanitizer-job: passed in $((SECONDS - job_start)) s" >&2
