#!/usr/bin/env bash
# Carries a full-length validation run (tests/validation/test_full_length_runs.cpp: hours
# on 2 cores) across working sessions that are shorter than the run and may land on another
# machine. The state between sessions is committed under perf/validation/relay/CASE/:
#   checkpoint.bin, config.toml    the run's restart files (docs/user-guide.md: --restart)
#   commit                         the commit whose engine runs it
#   isa                            the instruction set every leg builds that commit for:
#                                  x86-64-v4 (AVX-512) when the first leg's machine has it,
#                                  else x86-64-v3 (AVX2 + FMA); so the relayed run is the
#                                  uninterrupted run's bit for bit (the checkpoint
#                                  restart's promise) on any machine that has that set
#   legs.csv                       one row a leg: its dates, commit, instruction set,
#                                  threads, simulated time and steps reached, status, wall
#                                  time so far (the summary's)
#   scripts/validation-relay.sh resume CASE [THREADS]   start (at HEAD, when CASE has no
#       relay record) or continue the run in runs/relay/CASE, in the background
#   scripts/validation-relay.sh save CASE               interrupt it (the engine writes a
#       checkpoint) and copy the restart files into perf/validation/relay/CASE/; once the
#       run has ended (status ok, or stopped: by a stability check), write its summary to
#       perf/validation/CASE.json (what the ctest validation run records, whatever the
#       status) and remove the relay record
#   scripts/validation-relay.sh status CASE             the run's last monitor row
# The run's command is the validation test's: --case CASE --set viscosity_solver=implicit
# --set viscous_form=pair. Commit what `save` leaves under perf/validation/.
set -euo pipefail
cd "$(dirname "$0")/.."

usage() {
    awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0" >&2
    exit 2
}
(($# >= 2)) || usage
action=$1 case=$2 threads=${3:-2}
record=perf/validation/relay/$case
run=runs/relay/$case
pid_file=runs/relay/$case.pid

running() { [[ -f $pid_file ]] && kill -0 "$(cat "$pid_file")" 2>/dev/null; }

# The instruction sets a relay builds for, with the CPU flags each needs.
declare -A isa_flags=([x86-64-v4]="avx512f avx512bw avx512cd avx512dq avx512vl"
    [x86-64-v3]="avx2 fma bmi2")
has_isa() {
    local flag
    for flag in ${isa_flags[$1]}; do
        grep -qw "$flag" /proc/cpuinfo || return 1
    done
}

# The engine of the given commit, built once into build/relay-<commit>-<isa> from a
# worktree, for the one instruction set of the run instead of -march=native, so that a leg
# on another machine runs the same code (the SIMD width sets the summation order).
engine_of() {
    local commit=$1 isa=$2 source=build/relay-src-$1 binary=build/relay-$1-$2
    if [[ ! -x $binary/ecc_engine ]]; then
        [[ -d $source ]] || git worktree add --detach "$source" "$commit" >&2
        cmake -S "$source" -B "$binary" -G Ninja -DCMAKE_BUILD_TYPE=Release \
            -DECC_NATIVE=OFF "-DCMAKE_CXX_FLAGS=-march=$isa" \
            -DECC_BUILD_TESTS=OFF -DECC_BUILD_BENCH=OFF > /dev/null
        cmake --build "$binary" --target ecc_engine > /dev/null
    fi
    echo "$binary/ecc_engine"
}

last_row() { # time_s,step of the last monitor row
    [[ -f $run/monitors.csv ]] && tail -n 1 "$run/monitors.csv" | cut -d, -f1,3 || echo none
}

case $action in
resume)
    running && { echo "validation-relay: $case is already running (pid $(cat "$pid_file"))" >&2; exit 1; }
    mkdir -p runs/relay
    if [[ -f $record/commit ]]; then
        commit=$(cat "$record/commit")
    else
        [[ -z $(git status --porcelain -- engine cases CMakeLists.txt) ]] ||
            { echo "validation-relay: engine sources differ from HEAD; commit first" >&2; exit 1; }
        commit=$(git rev-parse HEAD)
        has_isa x86-64-v4 && isa=x86-64-v4 || isa=x86-64-v3
        mkdir -p "$record" && echo "$commit" > "$record/commit" && echo "$isa" > "$record/isa"
        rm -rf "$run"
    fi
    [[ -f $record/isa ]] || { echo "validation-relay: $record/isa is missing (the run's instruction set)" >&2; exit 1; }
    isa=$(cat "$record/isa")
    [[ -n ${isa_flags[$isa]:-} ]] || { echo "validation-relay: $record/isa: unknown instruction set '$isa'" >&2; exit 1; }
    has_isa "$isa" || { echo "validation-relay: $case runs on $isa ($record/isa), which this machine lacks (needs: ${isa_flags[$isa]})" >&2; exit 1; }
    # A checkpoint in the run directory newer than the record's is a leg that ended
    # without `save` (the session stopped): go on from it; one equal to the record's is the
    # last `save` on this machine: go on in that directory, its snapshots kept; otherwise
    # from the record's alone (the engine's snapshots.pvd then lists the snapshots there).
    if [[ -f $record/checkpoint.bin && ! $run/checkpoint.bin -nt $record/checkpoint.bin ]] &&
        ! cmp -s "$record/checkpoint.bin" "$run/checkpoint.bin"; then
        rm -rf "$run" && mkdir -p "$run"
        cp "$record/checkpoint.bin" "$record/config.toml" "$run/"
    fi
    if [[ -f $run/checkpoint.bin ]]; then
        args=(--restart "$run")
    else # the first leg, or one stopped before its first checkpoint
        rm -rf "$run"
        args=(--case "$case" --set viscosity_solver=implicit --set viscous_form=pair --out "$run")
    fi
    engine=$(engine_of "$commit" "$isa")
    date -u +%FT%TZ > "runs/relay/$case.started"
    setsid nohup "$engine" "${args[@]}" --threads "$threads" > "runs/relay/$case.log" 2>&1 &
    echo $! > "$pid_file"
    echo "validation-relay: $case running (pid $!, engine of ${commit:0:12} for $isa, $threads threads)" >&2
    ;;
save)
    if running; then
        kill -TERM "$(cat "$pid_file")"
        while running; do sleep 1; done
    fi
    if [[ ! -f $run/summary.json ]]; then # killed: keep its last periodic checkpoint
        [[ -f $run/checkpoint.bin ]] || { echo "validation-relay: $run has no checkpoint" >&2; exit 1; }
        cp "$run/checkpoint.bin" "$run/config.toml" "$record/"
        echo "validation-relay: $case was killed; its last periodic checkpoint saved into $record" >&2
        exit 0
    fi
    if [[ ! $run/summary.json -nt $record/checkpoint.bin ]]; then
        echo "validation-relay: $case: nothing new since the last save" >&2
        exit 0
    fi
    summary() { python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$run/summary.json" "$1"; }
    status=$(summary status)
    [[ -f $record/legs.csv ]] || echo "started,saved,commit,isa,threads,simulated_time_s,steps,status,wall_time_s" > "$record/legs.csv"
    echo "$(cat "runs/relay/$case.started"),$(date -u +%FT%TZ),$(cat "$record/commit"),$(cat "$record/isa"),$(summary threads),$(summary simulated_time_s),$(summary steps),$status,$(summary wall_time_s)" >> "$record/legs.csv"
    case $status in
    interrupted)
        cp "$run/checkpoint.bin" "$run/config.toml" "$record/"
        echo "validation-relay: $case saved at t = $(summary simulated_time_s) s into $record; commit it" >&2
        ;;
    ok | stopped:*) # the run's end: its summary is the record, as the ctest run keeps it
        cp "$run/summary.json" "perf/validation/$case.json"
        mv "$record/legs.csv" "perf/validation/$case-legs.csv"
        rm -rf "$record"
        [[ $status == ok ]] || echo "validation-relay: $case ended with status '$status'" \
            "(see runs/relay/$case.log; its last snapshot is in $run)" >&2
        echo "validation-relay: $case finished: perf/validation/$case.json (check it:" \
            "ctest --preset validation -R RecordedRun); commit it" >&2
        ;;
    *)
        echo "validation-relay: $case ended with status '$status' (see runs/relay/$case.log)" >&2
        exit 1
        ;;
    esac
    ;;
status)
    running && state="running (pid $(cat "$pid_file"))" || state="not running"
    echo "$case: $state; last monitor row (time_s,step): $(last_row)"
    ;;
*) usage ;;
esac
