#!/bin/bash
# The table "The mode that bounds the step" (perf/incompressible/README.md): settled columns
# at forced dt, the step's gradient against the corrected one with gamma of the
# absolute-pressure term. Needs settle_column (settle_column.cpp) built against a tree with
# corrected-gradient-experiment.patch applied:  gradient_table.sh ./settle_column
# Prints: form | D dx rows t_end width dt | largest speed | layer error (medians over the
# second half of the run), or when it went unstable.
set -euo pipefail
settle=${1:?usage: gradient_table.sh SETTLE_COLUMN}
log=$(mktemp)
run() { # run LABEL [VAR=VALUE ...] -- ARGS
    local label=$1 envs=()
    shift
    while [[ $1 != -- ]]; do envs+=("$1"); shift; done
    shift
    env "${envs[@]}" "$settle" "$@" cubic incremental >"$log" || true
    if grep -q UNSTABLE "$log"; then
        echo "$label | $* | unstable at t = $(grep -v UNSTABLE "$log" | tail -n 1 | awk '{print $2}') s"
        return
    fi
    python3 - "$label" "$*" "$log" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[3]) if l.startswith("t ")]
half = [r for r in rows if float(r[1]) >= float(rows[-1][1]) / 2]
speed = statistics.median(float(r[7]) for r in half)
error = statistics.median(float(r[-1].rstrip("%")) for r in half)
print(f"{sys.argv[1]} | {sys.argv[2]} | {speed * 1000:.2f} mm/s | {error:.2f} %")
PY
}
for args in "2 0.004 25 2.0 0.1 0.0023" "2 0.004 25 2.0 0.1 0.005" "2 0.004 25 2.0 0.1 0.0085" \
    "2 0.004 25 2.0 0.1 0.01" "2 0.004 50 2.0 0.1 0.005" "2 0.002 50 2.0 0.1 0.005" \
    "3 0.008 12 1.5 0.08 0.01"; do
    # shellcheck disable=SC2086 # the arguments are words
    {
        run "the step's form" -- $args
        run "gamma 1" ECC_DIFF=1 ECC_NORM=1 ECC_GAMMA=1 -- $args
        run "gamma 0.25" ECC_DIFF=1 ECC_NORM=1 ECC_GAMMA=0.25 -- $args
        run "gamma 0" ECC_DIFF=1 ECC_NORM=1 ECC_GAMMA=0 -- $args
    }
done
rm -f "$log"
