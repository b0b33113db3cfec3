"""What the plot scripts (monitors, sections, bridging, sweep, calibration) share:
matplotlib without a display, a CSV read as columns, a grid of panels, a PNG written whole."""
import csv
import math
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit(f"{os.path.basename(sys.argv[0])}: matplotlib is not installed for {sys.executable}")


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


def panel_grid(count, panel_height, across=3):
    """A figure of `count` panels, `across` a row: (fig, axes, lowest) with the panels in
    order, the unused ones hidden, and lowest(i) telling whether panel i is the lowest of
    its column (the one to carry the x label)."""
    down = max(1, math.ceil(count / across))
    fig, grid = plt.subplots(down, across, figsize=(4.2 * across, panel_height * down),
                             layout="constrained", squeeze=False)
    for ax in grid.flat[count:]:
        ax.set_visible(False)
    return fig, list(grid.flat[:count]), lambda i: i + across >= count


def save_png(fig, path, dpi):
    """Writes fig to path as a PNG under a temporary name, renamed once complete (as the
    engine writes its own files), so that a reader never sees half of it; closes fig."""
    partial = path.with_name(path.name + ".partial")
    try:
        fig.savefig(partial, dpi=dpi, format="png")
        os.replace(partial, path)
    finally:  # interrupted, or a write that failed
        partial.unlink(missing_ok=True)
        plt.close(fig)
