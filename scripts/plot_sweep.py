#!/usr/bin/env python3
"""Plot a sweep's table (calibration.md, "ecc_engine sweep": DIR/sweep.csv).

Writes DIR/sweep.png: one panel per index of the case, against the first varied key, one
line per value of the second varied key (if there is one). Runs that did not end ok are
left out of the lines. The engine runs this when a sweep ends; the CSV is the record.

Usage: plot_sweep.py SWEEP_DIR
"""
import csv
import math
import sys
from pathlib import Path

from plot_support import panel_grid, save_png

FIXED = {"run", "status", "wall_time_s"}


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_sweep.py SWEEP_DIR")
    sweep = Path(sys.argv[1])
    with open(sweep / "sweep.csv", newline="") as f:
        reader = csv.DictReader(f)
        names = reader.fieldnames
        rows = [row for row in reader if row["status"] == "ok"]
    status_at = names.index("status")
    keys = names[1:status_at]
    indices = [n for n in names[status_at + 1:] if n not in FIXED]
    indices = [n for n in indices if any(not math.isnan(number(r[n])) for r in rows)]
    x_key = keys[0]
    line_key = keys[1] if len(keys) > 1 else None
    x_numeric = all(not math.isnan(number(r[x_key])) for r in rows)
    groups = {}
    for row in rows:
        groups.setdefault(row[line_key] if line_key else "", []).append(row)

    fig, axes, lowest = panel_grid(len(indices), 2.8)
    for i, (ax, name) in enumerate(zip(axes, indices)):
        for label, group in groups.items():
            group = sorted(group, key=lambda r: number(r[x_key]) if x_numeric else r[x_key])
            xs = [number(r[x_key]) if x_numeric else r[x_key] for r in group]
            ax.plot(xs, [number(r[name]) for r in group], marker="o",
                    label=f"{line_key} = {label}" if line_key else None)
        ax.set_title(name, fontsize="medium")
        ax.grid(alpha=0.3)
        if lowest(i):
            ax.set_xlabel(x_key)
    if line_key and axes:
        axes[0].legend(fontsize="small")
    fig.suptitle(f"{sweep.resolve().name}: {len(rows)} runs ok")
    save_png(fig, sweep / "sweep.png", dpi=100)


if __name__ == "__main__":
    main()
