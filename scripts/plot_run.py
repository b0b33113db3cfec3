#!/usr/bin/env python3
"""The plots a flow run draws when it ends (docs/user-guide.md, "Outputs"): monitors.png
(plot_monitors.py) and final.png (plot_snapshot.py), in one interpreter, so that a run pays
for one start of Python and matplotlib. Each is tried whether or not the other succeeds.

Usage: plot_run.py RUN_DIR
"""
import sys
from pathlib import Path

from plot_monitors import plot_monitors
from plot_snapshot import plot_snapshots


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_run.py RUN_DIR")
    run = Path(sys.argv[1])
    failures = []
    for plot in (plot_monitors, plot_snapshots):
        try:
            plot(run)
        except (Exception, SystemExit) as error:  # reported in one line, then the next plot
            failures.append(f"{plot.__name__}: {error}")
    if failures:
        sys.exit("; ".join(failures))  # the engine logs this last line in its warning


if __name__ == "__main__":
    main()
