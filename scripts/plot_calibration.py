#!/usr/bin/env python3
"""Plot a calibration (calibration.md, "ecc_engine calibrate": DIR/calibration.json).

Writes DIR/calibration.png: one panel per measurement and parameter, the measurement's
index at every evaluation of the last resolution level against that parameter, the
measured value with its uncertainty as a band, the fitted value as a vertical line.

Usage: plot_calibration.py CALIBRATION_DIR
"""
import json
import sys
from pathlib import Path

from plot_support import plt, save_png


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_calibration.py CALIBRATION_DIR")
    out = Path(sys.argv[1])
    fit = json.loads((out / "calibration.json").read_text())
    last = len(fit["levels"]) - 1
    parameters = fit["parameters"]
    measurements = fit["measurements"]
    fig, axes = plt.subplots(len(measurements), len(parameters),
                             figsize=(4.6 * len(parameters), 3.0 * len(measurements)),
                             layout="constrained", squeeze=False)
    for m, measurement in enumerate(measurements):
        runs = [e for e in fit["evaluations"]
                if e["level"] == last and e["measurement"] == m and e["index"] is not None]
        for k, parameter in enumerate(parameters):
            ax = axes[m][k]
            key = parameter["key"]
            points = sorted((e["parameters"][key], e["index"]) for e in runs)
            ax.plot([p for p, _ in points], [i for _, i in points], "o", color="tab:blue",
                    label="runs")
            value, sigma = measurement["value"], measurement["uncertainty"]
            ax.axhspan(value - sigma, value + sigma, color="tab:orange", alpha=0.25)
            ax.axhline(value, color="tab:orange", label="measured")
            if parameter["value"] is not None:
                ax.axvline(parameter["value"], color="tab:green", linestyle="--", label="fit")
            ax.set_xlabel(key)
            ax.set_ylabel(f'{measurement["case"]}: {measurement["index"]}')
            ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize="small")
    fig.suptitle(f'{out.resolve().name}: {fit["method"]}, {fit["status"]}')
    save_png(fig, out / "calibration.png", dpi=100)


if __name__ == "__main__":
    main()
