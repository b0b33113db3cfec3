#!/usr/bin/env python3
"""Plot the random-population bridging law of `ecc_engine bridging` (bridging.md section 3).

Reads OUT_DIR/bridging_curve.csv (delta_m, sigma_Pa) and OUT_DIR/summary.json, writes
OUT_DIR/bridging_curve.png: sigma in MPa against the crack opening in mm, peak marked.
The engine runs this after writing the CSV; the CSV is the record, the PNG a convenience.

Usage: plot_bridging.py OUT_DIR
"""
import csv
import json
import sys
from pathlib import Path

from plot_support import plt, save_png


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_bridging.py OUT_DIR")
    out = Path(sys.argv[1])
    with open(out / "bridging_curve.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    delta_mm = [float(r["delta_m"]) * 1e3 for r in rows]
    sigma_mpa = [float(r["sigma_Pa"]) / 1e6 for r in rows]
    summary = json.loads((out / "summary.json").read_text())
    inputs = summary["inputs"]

    fig, ax = plt.subplots(figsize=(6.4, 4.2), layout="constrained")
    ax.plot(delta_mm, sigma_mpa, color="tab:blue")
    ax.plot(summary["delta_at_peak_m"] * 1e3, summary["peak_stress_Pa"] / 1e6, "o",
            color="tab:red", label=f"peak {summary['peak_stress_Pa'] / 1e6:.3g} MPa at "
                                   f"{summary['delta_at_peak_m'] * 1e3:.3g} mm")
    ax.set_xlabel("crack opening delta (mm)")
    ax.set_ylabel("bridging stress sigma (MPa)")
    ax.set_title(f"Random population: V_f = {inputs['vf'] * 100:g} %, theta "
                 f"{inputs['theta_min_deg']:g}-{inputs['theta_max_deg']:g} deg ({inputs['dist']})")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend()
    save_png(fig, out / "bridging_curve.png", dpi=120)


if __name__ == "__main__":
    main()
