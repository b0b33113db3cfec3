#!/usr/bin/env python3
"""Browser test of the benchmark dashboard (scripts/perf-dashboard.py).

Draws the page from the fixed records under tests/perf/fixtures/, loads it from a local
file in headless Chromium, and checks that
  - the screenshot is not blank: enough non-white pixels, and the colours of the data
    series, the phase bars and the reference lines are all on screen;
  - the numbers in the page (the DOM as Chromium dumps it) equal the ones in the JSON
    records, figure by figure, read here from the records independently of the script;
  - the page fetches nothing (no src or href attribute).

    test_dashboard.py [--keep DIR]    (--keep: leave the page and the screenshot in DIR)
"""
import argparse
import html.parser
import json
import math
import pathlib
import re
import shutil
import statistics
import struct
import subprocess
import sys
import tempfile
import zlib

HERE = pathlib.Path(__file__).resolve().parent
FIXTURES = HERE / "fixtures"
DASHBOARD = HERE.parents[1] / "scripts" / "perf-dashboard.py"
BROWSER_TIMEOUT_S = 60
WINDOW = (1280, 2400)
UNIT_SECONDS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def same(a, b):
    return math.isclose(a, b, rel_tol=1e-12, abs_tol=0.0)


# ---------------------------------------------------------------- the browser


def chromium(*args):
    exe = shutil.which("chromium")
    if exe is None:
        sys.exit("test_dashboard: chromium not found (scripts/setup.sh installs it)")
    command = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
               "--no-first-run", f"--window-size={WINDOW[0]},{WINDOW[1]}", *args]
    done = subprocess.run(command, capture_output=True, text=True, timeout=BROWSER_TIMEOUT_S)
    if done.returncode != 0:
        sys.exit(f"test_dashboard: chromium failed ({done.returncode}):\n{done.stderr[-2000:]}")
    return done.stdout


def png_pixels(path):
    """(width, height, [(r, g, b)]) of an 8-bit RGB or RGBA, non-interlaced PNG."""
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", chunk)
        elif kind == b"IDAT":
            idat += chunk
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    assert depth == 8 and colour in (2, 6) and interlace == 0, f"unsupported PNG {header}"
    channels = 3 if colour == 2 else 4
    raw, stride = zlib.decompress(idat), width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 0xFF
            elif kind == 2:
                line[i] = (line[i] + b) & 0xFF
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 0xFF
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 0xFF
        rows.append(line)
        previous = line
    pixels = [tuple(row[i:i + 3]) for row in rows for i in range(0, stride, channels)]
    return width, height, pixels


def hex_colour(text):
    return tuple(int(text[i:i + 2], 16) for i in (1, 3, 5))


# ---------------------------------------------------------------- the DOM


class Marks(html.parser.HTMLParser):
    """Every element with a data-value, as its attribute dict (tag under "tag")."""

    def __init__(self):
        super().__init__()
        self.marks, self.fetches = [], []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "data-value" in a:
            self.marks.append({**a, "tag": tag})
        self.fetches += [f"<{tag} {k}={v}>" for k, v in attrs if k in ("src", "href")]


def values(marks, **where):
    return [float(m["data-value"]) for m in marks
            if all(m.get(k.replace("_", "-")) == v for k, v in where.items())]


# ---------------------------------------------------------------- expected figures


def medians(entries):
    """name -> the entries its figure is the median of (as the dashboard documents)."""
    agg = {e["run_name"]: [e] for e in entries
           if e.get("run_type") == "aggregate" and e.get("aggregate_name") == "median"}
    runs = {}
    for e in entries:
        if e.get("run_type") != "aggregate":
            runs.setdefault(e["run_name"], []).append(e)
    return {**runs, **agg}


def bench_records():
    """(program, commit, record): the program from <program>-<commit>.json, else (an early
    record, named otherwise and without a commit) from the executable's name."""
    for path in sorted((FIXTURES / "bench").glob("*.json")):
        data = json.loads(path.read_text())
        named = re.match(r"(bench_[a-z_]+)-", path.name)
        program = named.group(1) if named else pathlib.Path(data["context"]["executable"]).name
        yield program, data["context"].get("commit", "unrecorded"), data


def check_benchmarks(marks):
    checked = 0
    for program, commit, data in bench_records():
        for name, chosen in medians(data["benchmarks"]).items():
            real_s = statistics.median(e["real_time"] * UNIT_SECONDS[e["time_unit"]] for e in chosen)
            if "items_per_second" in chosen[0]:
                throughput = statistics.median(e["items_per_second"] for e in chosen)
            else:
                throughput = 1.0 / real_s
            shown = values(marks, tag="circle", data_benchmark=f"{program} {name}",
                           data_commit=commit)
            check(len(shown) == 1 and same(shown[0], throughput),
                  f"{program} {name} at {commit}: page {shown}, records {throughput!r}")
            check(any(same(v, real_s * 1e3) for v in values(marks, tag="td")),
                  f"{program} {name} at {commit}: no table cell with {real_s * 1e3!r} ms")
            if program == "bench_solver" and name.startswith("BM_ForceEvaluation/threads:2"):
                anchor = [float(m["data-value"]) for m in marks if m["tag"] == "circle"
                          and m.get("data-series") == "ms" and m.get("data-commit") == commit]
                check(len(anchor) == 1 and same(anchor[0], real_s * 1e3),
                      f"anchor chart at {commit}: page {anchor}, records {real_s * 1e3!r} ms")
            checked += 1
    return checked


def latest(records):
    """The record of the newest commit (by its date, else by the date it was taken)."""
    return max(records, key=lambda r: (r["context"].get("commit_date") or r["context"]["date"],
                                       r["context"]["date"]))


def check_scaling(marks):
    data = latest([d for p, _, d in bench_records() if p == "bench_solver"])
    points = [e for e in data["benchmarks"] if e["run_name"].startswith("BM_ParticleStep/")
              and e.get("aggregate_name", "median") == "median"]
    shown = {m["data-particles"]: float(m["data-value"]) for m in marks
             if m.get("data-series") == "us"}
    check(len(shown) == len(points), f"scaling: {len(shown)} points shown, {len(points)} recorded")
    for e in points:
        us = e["seconds_per_particle_step"] * 1e6
        got = shown.get(repr(e["particles"]))
        check(got is not None and same(got, us),
              f"scaling at {e['particles']} particles: page {got}, records {us!r}")
    return len(points)


def check_runs(marks):
    runs = [json.loads(p.read_text()) for p in sorted((FIXTURES / "runs").glob("*.json"))]
    checked = 0
    for case in {r["summary"]["case"] for r in runs}:
        newest = latest([r for r in runs if r["summary"]["case"] == case])
        for phase, figure in newest["summary"]["phases"].items():
            shown = values(marks, tag="rect", data_case=case, data_phase=phase)
            check(len(shown) == 1 and same(shown[0], figure["seconds"]),
                  f"phase {phase} of {case}: page {shown}, records {figure['seconds']!r}")
            checked += 1
    for r in runs:
        s = r["summary"]
        if s["dimension"] == 2 and s["threads"] == 1:
            shown = values(marks, tag="circle", data_case=s["case"], data_commit=r["context"]["commit"])
            check(len(shown) == 1 and same(shown[0], s["particle_steps_per_s"]),
                  f"2D serial {s['case']}: page {shown}, records {s['particle_steps_per_s']!r}")
            checked += 1
    return checked


def check_instructions(marks):
    counts = [json.loads(p.read_text()) for p in (FIXTURES / "instructions").glob("*.json")]
    for c in counts:
        shown = values(marks, tag="circle", data_series="instructions", data_commit=c["commit"])
        check(len(shown) == 1 and same(shown[0], c["instructions_per_particle_step"]),
              f"instructions at {c['commit']}: page {shown}, "
              f"records {c['instructions_per_particle_step']!r}")
    baseline = json.loads((FIXTURES / "baseline" / "instructions.json").read_text())
    reference = [float(m["data-value"]) for m in marks
                 if m.get("data-reference", "").startswith("baseline")]
    check(len(reference) == 1 and same(reference[0], baseline["instructions_per_particle_step"]),
          f"instruction baseline: page {reference}, "
          f"records {baseline['instructions_per_particle_step']!r}")
    return len(counts) + 1


def check_anchors(marks):
    for prefix, value in (("DualSPHysics", 700.0), ("SPHYSICS", 5e5)):
        shown = [float(m["data-value"]) for m in marks
                 if m.get("data-reference", "").startswith(prefix)]
        check(shown == [value], f"anchor {prefix}: page {shown}, expected [{value!r}]")


def check_screenshot(path):
    width, height, pixels = png_pixels(path)
    check((width, height) == WINDOW, f"screenshot {width}x{height}, asked {WINDOW}")
    ink = sum(1 for p in pixels if min(p) < 235)
    check(ink > 0.02 * len(pixels), f"screenshot nearly blank: {ink} of {len(pixels)} pixels")
    # The colours the script draws with: the first data series, two phases, the references.
    for colour, least in (("#1f77b4", 400), ("#d62728", 400), ("#2ca02c", 400), ("#777777", 100)):
        rgb = hex_colour(colour)
        found = sum(1 for p in pixels if p == rgb)
        check(found >= least, f"colour {colour}: {found} pixels on screen, expected >= {least}")
    return ink, len(pixels)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--keep", type=pathlib.Path, help="directory to leave the output in")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out = args.keep or pathlib.Path(tmp)
        out.mkdir(parents=True, exist_ok=True)
        page = out / "index.html"
        subprocess.run([sys.executable, str(DASHBOARD), "--records", str(FIXTURES),
                        "--out", str(page)], check=True, timeout=60)
        shot = out / "screenshot.png"
        chromium(f"--screenshot={shot}", page.as_uri())
        dom = chromium("--dump-dom", page.as_uri())
        parsed = Marks()
        parsed.feed(dom)
        check(not parsed.fetches, f"the page fetches: {parsed.fetches}")
        figures = (check_benchmarks(parsed.marks) + check_scaling(parsed.marks)
                   + check_runs(parsed.marks) + check_instructions(parsed.marks))
        check_anchors(parsed.marks)
        ink, total = check_screenshot(shot)
    for f in failures:
        print("FAIL:", f)
    print(f"dashboard: {figures} figures compared with the records, {len(failures)} mismatches; "
          f"screenshot {ink} of {total} pixels drawn")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
