#!/usr/bin/env python3
"""Instruction-count regression check: instructions per particle-step of a fixed workload.

Runs bench/instructions_per_step (a fixed number of steps of the dambreak-3d geometry at a
coarse spacing, one thread) under valgrind's callgrind, counting only the instructions
executed inside its measured_steps(), and divides by fluid particles times steps.
Instruction counts do not depend on the machine's load, unlike wall time.

    check_instructions.py --program EXE --baseline FILE             compare; exit 1 above +5 %
    check_instructions.py --program EXE --baseline FILE --update    write FILE from a new count
    check_instructions.py ... --record DIR    also keep the count as DIR/instructions-<commit>.json

The workload (dx, steps) is read from the baseline, so a count is always compared with
one of the same workload.
"""
import argparse
import json
import pathlib
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))
import perf_context  # noqa: E402

TOLERANCE = 0.05  # relative growth that fails the check
DEFAULT_WORKLOAD = {"dx": 0.04, "steps": 3}
COUNTED_FUNCTION = "*measured_steps*"


def count(program, workload, valgrind):
    """Runs the workload under callgrind: (instructions counted, what the program ran)."""
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp) / "callgrind.out"
        command = [
            valgrind, "--tool=callgrind", "--collect-atstart=no",
            f"--toggle-collect={COUNTED_FUNCTION}", f"--callgrind-out-file={out}",
            program, "--dx", str(workload["dx"]), "--steps", str(workload["steps"]),
        ]  # fmt: skip
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode != 0:
            sys.exit(f"check_instructions: the workload failed under valgrind "
                     f"(status {done.returncode}):\n{done.stderr[-3000:]}")
        ran = json.loads(done.stdout)
        totals = [line for line in out.read_text().splitlines() if line.startswith("totals:")]
        if len(totals) != 1:
            sys.exit(f"check_instructions: no 'totals:' line in {out}")
        return int(totals[0].split()[1]), ran


def valgrind_version(valgrind):
    done = subprocess.run([valgrind, "--version"], capture_output=True, text=True)
    return done.stdout.strip()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--program", required=True, help="the instructions_per_step executable")
    parser.add_argument("--baseline", required=True, type=pathlib.Path)
    parser.add_argument("--update", action="store_true", help="write the baseline")
    parser.add_argument("--record", type=pathlib.Path, help="directory to keep the count in")
    parser.add_argument("--build", help="build directory (names the compiler in records)")
    args = parser.parse_args()

    valgrind = shutil.which("valgrind")
    if valgrind is None:
        sys.exit("check_instructions: valgrind not found (scripts/setup.sh installs it)")
    baseline = None
    if args.baseline.is_file():
        baseline = json.loads(args.baseline.read_text())
    elif not args.update:
        sys.exit(f"check_instructions: no baseline {args.baseline}; "
                 "create it with scripts/update-perf-baseline.sh")
    workload = baseline["workload"] if baseline else DEFAULT_WORKLOAD

    instructions, ran = count(args.program, workload, valgrind)
    particle_steps = ran["fluid_particles"] * ran["steps"]
    per = instructions / particle_steps
    record = {
        **perf_context.context(args.build),
        "valgrind": valgrind_version(valgrind),
        "build_flags": "-O3 -march=x86-64-v3 (tests/perf/CMakeLists.txt)",
        "workload": workload,
        "ran": ran,
        "instructions": instructions,
        "instructions_per_particle_step": per,
    }
    print(f"workload: dambreak-3d, dx = {workload['dx']} m, {ran['steps']} steps, "
          f"{ran['fluid_particles']} fluid + {ran['boundary_particles']} boundary particles, "
          f"1 thread: {instructions} instructions")
    if args.record:
        args.record.mkdir(parents=True, exist_ok=True)
        path = args.record / f"instructions-{record['commit']}.json"
        path.write_text(json.dumps(record, indent=2) + "\n")
        print(f"record: {path}")
    if args.update:
        args.baseline.parent.mkdir(parents=True, exist_ok=True)
        args.baseline.write_text(json.dumps(record, indent=2) + "\n")
        print(f"instructions per particle-step: {per:.1f}, written to {args.baseline}")
        return 0

    reference = baseline["instructions_per_particle_step"]
    growth = per / reference - 1
    print(f"instructions per particle-step: measured {per:.1f}, baseline {reference:.1f} "
          f"(commit {baseline['commit']}), change {100 * growth:+.2f} % "
          f"(fails above {100 * TOLERANCE:+.0f} %)")
    if baseline.get("compiler") != record["compiler"]:
        print(f"note: baseline compiler '{baseline.get('compiler')}', "
              f"this build '{record['compiler']}'")
    if growth > TOLERANCE:
        print("FAIL: instructions per particle-step grew by more than "
              f"{100 * TOLERANCE:.0f} %. If the growth is intended, update the baseline with "
              "scripts/update-perf-baseline.sh and say why in the commit message.")
        return 1
    if growth < -TOLERANCE:
        print("note: more than 5 % below the baseline; lock the gain in with "
              "scripts/update-perf-baseline.sh")
    return 0


if __name__ == "__main__":
    sys.exit(main())
