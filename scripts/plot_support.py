"""What the plot scripts (plot_monitors.py, plot_sections.py, plot_bridging.py) share:
matplotlib without a display, a CSV read as columns, a PNG written whole."""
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
