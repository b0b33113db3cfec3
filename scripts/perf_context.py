#!/usr/bin/env python3
"""What every performance record names: the commit, the date, the machine, the compiler.

Used by scripts/run-benchmarks.sh (through the command line), by the instruction-count
check (tests/perf/check_instructions.py) and by scripts/perf-dashboard.py.

    perf_context.py [--build DIR]    prints the context as one JSON object
    perf_context.py --commit         prints only the commit id (12 hex digits, -dirty if the
                                     tracked files differ from it)
"""
import argparse
import datetime
import json
import os
import pathlib
import platform
import subprocess

REPO = pathlib.Path(__file__).resolve().parent.parent


def _run(command):
    try:
        done = subprocess.run(command, cwd=REPO, capture_output=True, text=True, check=True)
    except (OSError, subprocess.CalledProcessError):
        return None
    return done.stdout.strip()


def commit():
    head = _run(["git", "rev-parse", "--short=12", "HEAD"])
    if head is None:
        return "unknown"
    if _run(["git", "status", "--porcelain", "--untracked-files=no"]):
        head += "-dirty"
    return head


def commit_date():
    """The committer date of HEAD (ISO 8601), None outside a repository."""
    return _run(["git", "log", "-1", "--format=%cI", "HEAD"])


def machine():
    model, flags = None, set()
    try:
        with open("/proc/cpuinfo") as cpuinfo:
            for line in cpuinfo:
                key, _, value = line.partition(":")
                if key.strip() == "model name" and model is None:
                    model = value.strip()
                elif key.strip() == "flags":
                    flags = set(value.split())
    except OSError:
        pass
    simd = next((s for s in ("avx512f", "avx2", "sse2") if s in flags), "unknown")
    return {
        "cpu_model": model or platform.processor() or "unknown",
        "cores": os.cpu_count(),
        "simd": simd,
        "kernel": platform.release(),
    }


def compiler(build_dir=None):
    """The C++ compiler of a CMake build directory (its cache), else the default c++."""
    exe = "c++"
    if build_dir is not None:
        cache = pathlib.Path(build_dir) / "CMakeCache.txt"
        if cache.is_file():
            for line in cache.read_text().splitlines():
                if line.startswith("CMAKE_CXX_COMPILER:"):
                    exe = line.split("=", 1)[1]
    version = _run([exe, "--version"])
    return version.splitlines()[0] if version else exe


def context(build_dir=None):
    return {
        "commit": commit(),
        "commit_date": commit_date(),
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "machine": machine(),
        "compiler": compiler(build_dir),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", help="CMake build directory whose compiler to name")
    parser.add_argument("--commit", action="store_true", help="print only the commit id")
    args = parser.parse_args()
    if args.commit:
        print(commit())
    else:
        print(json.dumps(context(args.build)))


if __name__ == "__main__":
    main()
