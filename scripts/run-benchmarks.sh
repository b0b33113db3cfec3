#!/usr/bin/env bash
# Runs the benchmark programs of a Release build and keeps their Google Benchmark JSON
# under perf/bench/, one file per program per commit: <program>-<commit>.json.
#   scripts/run-benchmarks.sh [program ...]     (default: every bench_* program)
set -euo pipefail
cd "$(dirname "$0")/.."
build=build/release
commit=$(git rev-parse --short=12 HEAD 2>/dev/null || echo unknown)
[[ -n $(git status --porcelain --untracked-files=no 2>/dev/null) ]] && commit="${commit}-dirty"
mkdir -p perf/bench
programs=("$@")
if ((${#programs[@]} == 0)); then
    for p in "$build"/bench/bench_*; do programs+=("$(basename "$p")"); done
fi
for name in "${programs[@]}"; do
    out="perf/bench/${name}-${commit}.json"
    echo "benchmark: $name -> $out" >&2
    "$build/bench/$name" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
        --benchmark_out="$out" --benchmark_out_format=json \
        --benchmark_context=commit="$commit" --benchmark_context=compiler="$(c++ --version | head -1)"
done
