#!/usr/bin/env python3
"""Plot the monitors of a flow run (README "Outputs": monitors.csv).

Reads RUN_DIR/monitors.csv and writes RUN_DIR/monitors.png: one panel per monitor column
against the simulated time (`time_s`; `step` is left out, it is the time axis again). The
engine runs this when a flow run ends, whatever its status; the CSV is the record, the PNG
a convenience. The PNG is written under a temporary name and renamed, as the engine's own
files are, so that a reader never sees half of it.

Usage: plot_monitors.py RUN_DIR
"""
import csv
import math
import os
import sys
from pathlib import Path

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit(f"plot_monitors.py: matplotlib is not installed for {sys.executable}")

# dt_limit's codes (README: monitors.csv)
DT_LIMITS = {0: "acceleration", 1: "acoustic", 2: "viscous", 3: "fibre link"}


def read_columns(path):
    """The CSV as a dict of column name -> list of floats (NaN for an empty cell)."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        names = next(reader)
        columns = {name: [] for name in names}
        for row in reader:
            for name, value in zip(names, row):
                columns[name].append(float(value) if value else math.nan)
    return columns


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_monitors.py RUN_DIR")
    run = Path(sys.argv[1])
    columns = read_columns(run / "monitors.csv")
    time = columns.pop("time_s")
    columns.pop("step", None)
    names = list(columns)
    across = 3
    down = max(1, math.ceil(len(names) / across))
    fig, axes = plt.subplots(down, across, figsize=(4.2 * across, 2.6 * down),
                             layout="constrained", squeeze=False)
    for ax, name in zip(axes.flat, names):
        if name == "dt_limit":
            ax.step(time, columns[name], where="post", color="tab:blue")
            ax.set_yticks(list(DT_LIMITS), list(DT_LIMITS.values()))
        else:
            ax.plot(time, columns[name], color="tab:blue")
        ax.set_title(name, fontsize="medium")
        ax.grid(alpha=0.3)
    for ax in axes.flat[len(names):]:
        ax.set_visible(False)
    for k in range(across):  # the lowest panel of each column
        shown = [row for row in range(down) if row * across + k < len(names)]
        if shown:
            axes[shown[-1]][k].set_xlabel("simulated time (s)")
    fig.suptitle(f"{run.resolve().name}: monitors")
    partial = run / "monitors.png.partial"
    try:
        fig.savefig(partial, dpi=100, format="png")
        os.replace(partial, run / "monitors.png")
    finally:  # interrupted (the engine's second signal), or a write that failed
        partial.unlink(missing_ok=True)


if __name__ == "__main__":
    main()
