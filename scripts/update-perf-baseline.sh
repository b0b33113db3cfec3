#!/usr/bin/env bash
# Re-measures the instruction-count baseline (perf/baseline/instructions.json) from the
# Release build: builds the workload, counts it under callgrind and writes the file.
# Commit the new file with the change that moved the count, and say why.
#   scripts/update-perf-baseline.sh          (build directory: $BUILD_DIR, default build/release)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build/release}
cmake --build "$build" --target instructions_per_step
python3 tests/perf/check_instructions.py --program "$build/tests/perf/instructions_per_step" \
    --baseline perf/baseline/instructions.json --build "$build" --update
