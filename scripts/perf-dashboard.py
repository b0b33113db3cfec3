#!/usr/bin/env python3
"""Draws the benchmark dashboard: one static HTML page from the records under perf/.

    scripts/perf-dashboard.py [--records perf] [--out perf/dashboard/index.html]

The page is self-contained (inline SVG and CSS, no script, nothing fetched), so it opens
from a local file without a network. It shows
  - the anchors: one force evaluation of dambreak-3d on 2 threads against DualSPHysics 5.4
    CPU (700 ms), and the serial 2D throughput against SPHYSICS (5e5 particle-steps/s);
  - instructions per particle-step of the regression check, with its baseline and limit;
  - the throughput of every benchmark over commits;
  - the scaling curve (time per particle-step against particles, bench_solver's
    BM_ParticleStep sweep of the latest record);
  - the phase breakdown of the latest run summary of each case.
Every plotted number is also in the page as text: a `data-value` attribute on its SVG
mark and on its table cell, written with Python's repr (it reads back as the same double).

Records (perf/README.md): bench/<program>-<commit>.json (Google Benchmark JSON),
runs/<case>-<commit>.json, instructions/instructions-<commit>.json, and
baseline/instructions.json. Records are ordered by their commit's date, else by the date
they were taken. A Google Benchmark entry's figure is the median of its repetitions (the
`median` aggregate, or the median of the iterations when there are no aggregates);
throughput is its items_per_second when it reports one, else iterations per second
(1 / real time per iteration).
"""
import argparse
import datetime
import html
import json
import math
import pathlib
import re
import statistics

DUALSPHYSICS_MS = 700.0  # DualSPHysics 5.4 CPU: one force evaluation of dambreak-3d, 2 threads
SPHYSICS_PARTICLE_STEPS_PER_S = 5e5  # SPHYSICS 2D, serial
REGRESSION_LIMIT = 0.05  # tests/perf/check_instructions.py fails above this growth
ANCHOR_BENCHMARK = ("bench_solver", "BM_ForceEvaluation/threads:2")
SCALING_BENCHMARK = ("bench_solver", "BM_ParticleStep/")
COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf"]
REFERENCE_COLOUR = "#777777"
UNIT_SECONDS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


# ---------------------------------------------------------------- records


def order_key(context):
    """Records sort by their commit's date, then by when they were taken."""
    return (context.get("commit_date") or context.get("date") or "", context.get("date") or "")


def load_bench(records):
    """[{program, commit, key, name -> {real_time_ms, throughput, unit, counters}}]"""
    loaded = []
    for path in sorted((records / "bench").glob("*.json")):
        data = json.loads(path.read_text())
        context = data.get("context", {})
        match = re.fullmatch(r"(bench_\w+)-([0-9a-f]+(?:-dirty)?|unknown)", path.stem)
        program = match.group(1) if match else pathlib.Path(context.get("executable", path.stem)).name
        commit = context.get("commit") or (match.group(2) if match else "unrecorded")
        loaded.append({"program": program, "commit": commit, "key": order_key(context),
                       "context": context, "benchmarks": bench_figures(data["benchmarks"])})
    return sorted(loaded, key=lambda r: r["key"])


def bench_figures(entries):
    """One figure per benchmark name: the median of its repetitions."""
    medians, iterations = {}, {}
    for e in entries:
        if e.get("run_type") == "aggregate":
            if e.get("aggregate_name") == "median":
                medians[e["run_name"]] = e
        else:
            iterations.setdefault(e["run_name"], []).append(e)
    figures = {}
    for name in list(medians) + [n for n in iterations if n not in medians]:
        chosen = [medians[name]] if name in medians else iterations[name]
        real_s = statistics.median(e["real_time"] * UNIT_SECONDS[e["time_unit"]] for e in chosen)
        counters = {k: statistics.median(e[k] for e in chosen)
                    for k, v in chosen[0].items()
                    if isinstance(v, float) and k not in ("real_time", "cpu_time")}
        if "items_per_second" in counters:
            throughput, unit = counters["items_per_second"], "items/s"
        else:
            throughput, unit = 1.0 / real_s, "iterations/s"
        figures[name] = {"real_time_ms": real_s * 1e3, "throughput": throughput, "unit": unit,
                         "counters": counters}
    return figures


def load_runs(records):
    runs = []
    for path in sorted((records / "runs").glob("*.json")):
        data = json.loads(path.read_text())
        runs.append({**data, "key": order_key(data["context"])})
    return sorted(runs, key=lambda r: r["key"])


def load_instructions(records):
    found = [json.loads(p.read_text()) for p in sorted((records / "instructions").glob("*.json"))]
    baseline = records / "baseline" / "instructions.json"
    return (sorted(found, key=order_key),
            json.loads(baseline.read_text()) if baseline.is_file() else None)


# ---------------------------------------------------------------- SVG


def fmt(value):
    """A short human figure (the exact one is in data-value)."""
    if value == 0:
        return "0"
    magnitude = abs(value)
    if magnitude >= 1e5 or magnitude < 1e-2:
        return f"{value:.3g}"
    return f"{value:.4g}"


def short_commit(commit):
    """12 hex digits to 8, a trailing * for a dirty tree."""
    return commit[:8] + ("*" if commit.endswith("-dirty") else "")


def display_name(name):
    """A benchmark's name without Google Benchmark's run options (real_time, min_time...)."""
    return re.sub(r"/(real_time|min_time:[0-9.]+|iterations:\d+)", "", name)


def nice_ticks(top, count=4):
    raw = top / count
    step = 10 ** math.floor(math.log10(raw))
    for m in (1, 2, 2.5, 5, 10):
        if m * step >= raw:
            step *= m
            break
    return [i * step for i in range(int(top / step) + 1)]


def chart(title, series, x_labels=None, references=(), y_label="", log_x=False,
          width=400, height=220):
    """A line chart. series: [(name, [(x, y, attributes)])]; with x_labels the x are the
    indices of the labels (commits), with log_x they are positive numbers on a log axis.
    references: [(label, y)] drawn as dashed horizontal lines."""
    left, right, top, bottom = 62, 12, 30, 46
    plot_w, plot_h = width - left - right, height - top - bottom
    ys = [p[1] for _, points in series for p in points] + [r[1] for r in references]
    y_top = max(ys) * 1.12 if ys and max(ys) > 0 else 1.0
    ticks = nice_ticks(y_top)
    y_top = max(y_top, ticks[-1])
    xs = [p[0] for _, points in series for p in points]
    if log_x:
        lo, hi = math.floor(math.log10(min(xs))), math.ceil(math.log10(max(xs)))
        hi = max(hi, lo + 1)

        def x_pos(x):
            return left + plot_w * (math.log10(x) - lo) / (hi - lo)
    else:
        n = max(len(x_labels or []), 1)

        def x_pos(x):
            return left + plot_w * (x + 0.5) / n

    def y_pos(y):
        return top + plot_h * (1 - y / y_top)

    out = [f'<svg class="chart" width="{width}" height="{height}" viewBox="0 0 {width} {height}" '
           f'xmlns="http://www.w3.org/2000/svg" role="img" aria-label="{html.escape(title)}">',
           f'<text x="{left}" y="16" class="title">{html.escape(title)}</text>',
           f'<rect x="{left}" y="{top}" width="{plot_w}" height="{plot_h}" class="frame"/>']
    for t in ticks:
        y = y_pos(t)
        out.append(f'<line x1="{left}" x2="{left + plot_w}" y1="{y:.1f}" y2="{y:.1f}" class="grid"/>'
                   f'<text x="{left - 4}" y="{y + 4:.1f}" class="tick" text-anchor="end">{fmt(t)}</text>')
    if log_x:
        for d in range(lo, hi + 1):
            x = x_pos(10.0 ** d)
            out.append(f'<text x="{x:.1f}" y="{top + plot_h + 16}" class="tick" '
                       f'text-anchor="middle">1e{d}</text>')
    else:
        for i, label in enumerate(x_labels or []):
            x = x_pos(i)
            out.append(f'<text x="{x:.1f}" y="{top + plot_h + 14}" class="tick" text-anchor="end" '
                       f'transform="rotate(-30 {x:.1f} {top + plot_h + 14})">'
                       f'{html.escape(short_commit(label))}</text>')
    out.append(f'<text x="12" y="{top + plot_h / 2:.0f}" class="tick" text-anchor="middle" '
               f'transform="rotate(-90 12 {top + plot_h / 2:.0f})">{html.escape(y_label)}</text>')
    for index, (label, value) in enumerate(references):
        y = y_pos(value)
        # Labels alternate between the right and the left end, so close lines stay legible.
        x, anchor = (left + plot_w - 4, "end") if index % 2 == 0 else (left + 4, "start")
        out.append(f'<line x1="{left}" x2="{left + plot_w}" y1="{y:.1f}" y2="{y:.1f}" '
                   f'class="reference" data-reference="{html.escape(label)}" data-value="{value!r}"/>'
                   f'<text x="{x}" y="{y - 4:.1f}" class="reference-label" '
                   f'text-anchor="{anchor}">{html.escape(label)}</text>')
    for index, (name, points) in enumerate(series):
        colour = COLOURS[index % len(COLOURS)]
        coords = " ".join(f"{x_pos(x):.1f},{y_pos(y):.1f}" for x, y, _ in points)
        out.append(f'<polyline points="{coords}" fill="none" stroke="{colour}" stroke-width="2"/>')
        for x, y, attributes in points:
            extra = "".join(f' data-{k}="{html.escape(str(v))}"' for k, v in attributes.items())
            out.append(f'<circle cx="{x_pos(x):.1f}" cy="{y_pos(y):.1f}" r="4" fill="{colour}" '
                       f'class="point" data-series="{html.escape(name)}" data-value="{y!r}"{extra}/>')
        if len(series) > 1:
            out.append(f'<text x="{left + 6}" y="{top + 14 + 13 * index}" class="tick" '
                       f'fill="{colour}">{html.escape(name)}</text>')
    out.append("</svg>")
    return "\n".join(out)


def phase_bars(runs, width=820):
    """One horizontal bar per run, split by the phases' shares of the run's wall time."""
    # Every phase any run has, in order of first appearance (a weakly compressible run has
    # no pressure_solve); a run without one draws it at zero width.
    phases = list(dict.fromkeys(p for r in runs for p in r["summary"]["phases"]))
    left, bar_h, gap = 150, 26, 14
    height = 40 + len(runs) * (bar_h + gap) + 30
    out = [f'<svg class="chart" width="{width}" height="{height}" viewBox="0 0 {width} {height}" '
           f'xmlns="http://www.w3.org/2000/svg" role="img" aria-label="phase breakdown">']
    for i, run in enumerate(runs):
        y = 20 + i * (bar_h + gap)
        s = run["summary"]
        out.append(f'<text x="{left - 6}" y="{y + 17}" class="tick" text-anchor="end">'
                   f'{html.escape(s["case"])}, {s["threads"]} thr</text>')
        x = left
        for j, phase in enumerate(phases):
            if phase not in s["phases"]:
                continue
            share = s["phases"][phase]["share"]
            w = share * (width - left - 20)
            out.append(f'<rect x="{x:.1f}" y="{y}" width="{w:.1f}" height="{bar_h}" '
                       f'fill="{COLOURS[j % len(COLOURS)]}" class="phase" data-case="{s["case"]}" '
                       f'data-phase="{phase}" data-value="{s["phases"][phase]["seconds"]!r}" '
                       f'data-share="{share!r}"/>')
            x += w
    y = 20 + len(runs) * (bar_h + gap) + 8
    for j, phase in enumerate(phases):
        x = left + j * 110
        out.append(f'<rect x="{x}" y="{y}" width="12" height="12" '
                   f'fill="{COLOURS[j % len(COLOURS)]}"/><text x="{x + 16}" y="{y + 11}" '
                   f'class="tick">{phase}</text>')
    out.append("</svg>")
    return "\n".join(out)


def table(header, rows):
    """rows: lists of cells; a cell is text, or (shown text, exact value) for a number."""
    out = ["<table><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in header) + "</tr>"]
    for row in rows:
        cells = []
        for cell in row:
            if isinstance(cell, tuple):
                cells.append(f'<td class="num" data-value="{cell[1]!r}">{html.escape(cell[0])}</td>')
            else:
                cells.append(f"<td>{html.escape(str(cell))}</td>")
        out.append("<tr>" + "".join(cells) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


def fmt_load(value):
    return f"{value:.2f}" if isinstance(value, (int, float)) else str(value)


def number(value):
    return (fmt(value), value)


# ---------------------------------------------------------------- sections


def commits_of(records):
    """The commits in record order, each once."""
    seen = []
    for r in records:
        c = r["commit"] if "commit" in r else r["context"]["commit"]
        if c not in seen:
            seen.append(c)
    return seen


def anchors_section(bench, runs):
    parts = ['<section id="anchors"><h2>Anchors</h2>']
    program, name = ANCHOR_BENCHMARK
    evaluations = [r for r in bench if r["program"] == program and
                   any(n.startswith(name) for n in r["benchmarks"])]
    commits = commits_of(evaluations)
    points = []
    for r in evaluations:
        for n, fig in r["benchmarks"].items():
            if n.startswith(name):
                points.append((commits.index(r["commit"]), fig["real_time_ms"],
                               {"commit": r["commit"], "source": f"{program} {n}"}))
    dualsph = f"DualSPHysics 5.4 CPU: {DUALSPHYSICS_MS:g} ms"
    parts.append(chart("dambreak-3d: one force evaluation, 2 threads", [("ms", points)],
                       commits, [(dualsph, DUALSPHYSICS_MS)], "ms per evaluation"))
    serial_2d = [r for r in runs if r["summary"]["dimension"] == 2 and r["summary"]["threads"] == 1]
    cases = sorted({r["summary"]["case"] for r in serial_2d})
    run_commits = commits_of(serial_2d)
    series = [(case, [(run_commits.index(r["context"]["commit"]),
                       r["summary"]["particle_steps_per_s"],
                       {"commit": r["context"]["commit"], "case": case})
                      for r in serial_2d if r["summary"]["case"] == case]) for case in cases]
    sphysics = f"SPHYSICS 2D serial: {SPHYSICS_PARTICLE_STEPS_PER_S:g}"
    parts.append(chart("2D runs on 1 thread: particle-steps per second", series, run_commits,
                       [(sphysics, SPHYSICS_PARTICLE_STEPS_PER_S)], "particle-steps/s"))
    rows = [["DualSPHysics 5.4 CPU", "ms per force evaluation of dambreak-3d, 2 threads",
             number(DUALSPHYSICS_MS), number(points[-1][1]) if points else "no record"],
            ["SPHYSICS 2D", "particle-steps/s, serial", number(SPHYSICS_PARTICLE_STEPS_PER_S),
             number(series[0][1][-1][1]) if series and series[0][1] else "no record"]]
    parts.append(table(["anchor", "figure", "anchor value", "ours (latest record)"], rows))
    parts.append("</section>")
    return "\n".join(parts)


def instructions_section(counts, baseline):
    parts = ['<section id="instructions"><h2>Instructions per particle-step</h2>',
             "<p>The regression check (ctest label <code>perf</code>): callgrind's count over "
             "a fixed dambreak-3d workload on one thread; it fails above the baseline + 5 %.</p>"]
    commits = commits_of([{"commit": c["commit"]} for c in counts])
    points = [(commits.index(c["commit"]), c["instructions_per_particle_step"],
               {"commit": c["commit"]}) for c in counts]
    references = []
    if baseline:
        b = baseline["instructions_per_particle_step"]
        references = [(f"baseline ({baseline['commit']})", b),
                      (f"limit (+{100 * REGRESSION_LIMIT:.0f} %)", b * (1 + REGRESSION_LIMIT))]
    parts.append(chart("instructions per particle-step", [("instructions", points)], commits,
                       references, "instructions"))
    rows = [[c["commit"], c["date"], c["compiler"], number(c["instructions_per_particle_step"])]
            for c in counts]
    if baseline:
        rows.append(["baseline: " + baseline["commit"], baseline["date"], baseline["compiler"],
                     number(baseline["instructions_per_particle_step"])])
    parts.append(table(["commit", "measured", "compiler", "instructions per particle-step"], rows))
    parts.append("</section>")
    return "\n".join(parts)


def throughput_section(bench):
    parts = ['<section id="throughput"><h2>Benchmark throughput over commits</h2>',
             "<p>Median of the repetitions; items (particles) per second where the benchmark "
             "reports items, else iterations per second. Wall clock on a shared machine: a "
             "record, not a check (the table gives each record's load average; on this "
             "project's 2-core machine a load well above 2 slows the figures several times)."
             "</p><div class=\"grid\">"]
    rows = []
    programs = sorted({r["program"] for r in bench})
    for program in programs:
        records = [r for r in bench if r["program"] == program]
        commits = commits_of(records)
        names = []
        for r in records:
            names += [n for n in r["benchmarks"] if n not in names]
        for name in names:
            points, unit = [], ""
            for r in records:
                fig = r["benchmarks"].get(name)
                if fig:
                    unit = fig["unit"]
                    points.append((commits.index(r["commit"]), fig["throughput"],
                                   {"commit": r["commit"], "benchmark": f"{program} {name}"}))
                    load = r["context"].get("load_avg") or ["?"]
                    rows.append([program, name, r["commit"], number(fig["real_time_ms"]),
                                 number(fig["throughput"]), fig["unit"], fmt_load(load[0])])
            parts.append(chart(f"{program}: {display_name(name)}", [(unit, points)], commits, (),
                               unit))
    parts.append("</div>")
    parts.append(table(["program", "benchmark", "commit", "real time (ms)", "throughput", "unit",
                        "load average (1 min)"], rows))
    parts.append("</section>")
    return "\n".join(parts)


def scaling_section(bench):
    program, prefix = SCALING_BENCHMARK
    records = [r for r in bench if r["program"] == program and
               any(n.startswith(prefix) for n in r["benchmarks"])]
    parts = ['<section id="scaling"><h2>Scaling: time per particle-step against particles</h2>']
    if not records:
        parts.append("<p>No bench_solver record with BM_ParticleStep.</p></section>")
        return "\n".join(parts)
    latest = records[-1]
    points = sorted((fig["counters"]["particles"], fig["counters"]["seconds_per_particle_step"] * 1e6,
                     {"commit": latest["commit"], "particles": repr(fig["counters"]["particles"])})
                    for n, fig in latest["benchmarks"].items() if n.startswith(prefix))
    parts.append(f"<p>bench_solver BM_ParticleStep, dambreak-3d geometry with dp scaled, 2 "
                 f"threads, commit {html.escape(latest['commit'])}.</p>")
    parts.append(chart("time per particle-step", [("us", points)], None, (),
                       "us per particle-step", log_x=True, width=520, height=260))
    parts.append(table(["fluid particles", "us per particle-step"],
                       [[number(x), number(y)] for x, y, _ in points]))
    parts.append("</section>")
    return "\n".join(parts)


def phases_section(runs):
    latest = {}
    for r in runs:
        latest[r["summary"]["case"]] = r
    chosen = [latest[c] for c in sorted(latest)]
    parts = ['<section id="phases"><h2>Phase breakdown of the latest run of each case</h2>']
    if not chosen:
        parts.append("<p>No run record.</p></section>")
        return "\n".join(parts)
    parts.append(phase_bars(chosen))
    rows = []
    for r in chosen:
        s = r["summary"]
        for phase, figure in s["phases"].items():
            rows.append([s["case"], r["context"]["commit"], phase, number(figure["seconds"]),
                         number(figure["share"])])
    parts.append(table(["case", "commit", "phase", "seconds", "share"], rows))
    parts.append("<p>" + "<br>".join(html.escape(f"{r['summary']['case']}: {r['command']}")
                                     for r in chosen) + "</p>")
    parts.append("</section>")
    return "\n".join(parts)


STYLE = """
body { font: 14px sans-serif; margin: 24px; color: #222; background: #fff; }
h2 { margin-top: 32px; border-bottom: 1px solid #ccc; }
.grid { display: flex; flex-wrap: wrap; gap: 12px; }
svg.chart { background: #fff; }
.title { font-size: 11px; font-weight: bold; }
.tick { font-size: 10px; fill: #333; }
.frame { fill: none; stroke: #999; }
.grid line, line.grid { stroke: #e4e4e4; }
.reference { stroke: #777777; stroke-width: 1.5; stroke-dasharray: 6 4; }
.reference-label { font-size: 10px; fill: #555; }
table { border-collapse: collapse; margin: 12px 0; font-size: 12px; }
td, th { border: 1px solid #ddd; padding: 2px 8px; text-align: left; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
"""


def page(records):
    bench, runs = load_bench(records), load_runs(records)
    counts, baseline = load_instructions(records)
    generated = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    machine = ""
    if runs:
        m = runs[-1]["context"]["machine"]
        machine = f"{m['cpu_model']}, {m['cores']} cores, {m['simd']}; {runs[-1]['context']['compiler']}"
    body = [anchors_section(bench, runs), instructions_section(counts, baseline),
            scaling_section(bench), phases_section(runs), throughput_section(bench)]
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>ecc_engine performance</title>
<style>{STYLE}</style></head>
<body><h1>ecc_engine performance</h1>
<p>Drawn by scripts/perf-dashboard.py at {generated} from {len(bench)} benchmark, {len(runs)}
run and {len(counts)} instruction-count records.
{html.escape(machine)}</p>
{chr(10).join(body)}
</body></html>
"""


def main():
    repo = pathlib.Path(__file__).resolve().parent.parent
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--records", type=pathlib.Path, default=repo / "perf")
    parser.add_argument("--out", type=pathlib.Path, default=repo / "perf" / "dashboard" / "index.html")
    args = parser.parse_args()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(page(args.records))
    print(args.out)


if __name__ == "__main__":
    main()
