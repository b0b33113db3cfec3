#!/usr/bin/env python3
"""Plot the monitors of a flow run (docs/user-guide.md, "Outputs": monitors.csv).

Reads RUN_DIR/monitors.csv and writes RUN_DIR/monitors.png: one panel per monitor column
against the simulated time (`time_s`; `step` is left out, it is the time axis again). The
engine runs this when a flow run ends, whatever its status; the CSV is the record, the PNG
a convenience (it runs this through plot_run.py).

Usage: plot_monitors.py RUN_DIR
"""
import sys
from pathlib import Path

from plot_support import panel_grid, read_columns, save_png

# dt_limit's codes (docs/user-guide.md: monitors.csv)
DT_LIMITS = {0: "acceleration", 1: "acoustic", 2: "viscous", 3: "fibre link", 4: "velocity",
             5: "dt_max", 6: "moving part"}


def plot_monitors(run):
    """RUN_DIR/monitors.png from RUN_DIR/monitors.csv."""
    columns = read_columns(run / "monitors.csv")
    time = columns.pop("time_s")
    columns.pop("step", None)
    names = list(columns)
    fig, axes, lowest = panel_grid(len(names), 2.6)
    for i, (ax, name) in enumerate(zip(axes, names)):
        if name == "dt_limit":
            ax.step(time, columns[name], where="post", color="tab:blue")
            ax.set_yticks(list(DT_LIMITS), list(DT_LIMITS.values()))
        else:
            ax.plot(time, columns[name], color="tab:blue")
        ax.set_title(name, fontsize="medium")
        ax.grid(alpha=0.3)
        if lowest(i):
            ax.set_xlabel("simulated time (s)")
    fig.suptitle(f"{run.resolve().name}: monitors")
    save_png(fig, run / "monitors.png", dpi=100)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_monitors.py RUN_DIR")
    plot_monitors(Path(sys.argv[1]))


if __name__ == "__main__":
    main()
