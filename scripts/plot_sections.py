#!/usr/bin/env python3
"""Plot the sections analysis of `ecc_engine analyse` (bridging.md sections 1 and 3).

Reads the CSVs of analysis/sections_report.hpp from ANALYSIS_DIR and writes there:
  section_curves.png     sigma_i(delta) of a few sections
  sections_along_x.png   orientation factor theta_i and peak stress along x
  section_counts.png     simulated crossings n_i against the theoretical n_f,i along x
  layers.png             fibre ratio of each horizontal layer against depth
  angle_histograms.png   crossing-angle histograms of the same few sections
The few sections: --sections I,J,... (indices of sections.csv), else five spread along x
plus the weakest, among the sections some fibre crosses. Counts are of real fibres: the
simulated n_i times N_rep (summary.json) against n_f,i. The engine runs this after writing
the CSVs; the CSVs are the record.

Usage: plot_sections.py ANALYSIS_DIR [--sections I,J,...]
"""
import argparse
import json
import sys
from pathlib import Path

from plot_support import plt, read_columns, save_png


def chosen_sections(sections, requested):
    count = len(sections["section"])
    if requested:
        chosen = [int(i) for i in requested.split(",")]
        bad = [i for i in chosen if not 0 <= i < count]
        if bad:
            sys.exit(f"plot_sections.py: --sections: {bad} not in 0..{count - 1}")
        return chosen
    crossed = [i for i in range(count) if sections["crossings"][i] > 0] or list(range(count))
    spread = sorted({crossed[round(k * (len(crossed) - 1) / 4)] for k in range(5)})
    weakest = min(crossed, key=lambda i: sections["peak_stress_Pa"][i])
    return spread + ([weakest] if weakest not in spread else [])


def label(sections, i):
    return f"section {i} (x = {sections['x_m'][i] * 1e3:.4g} mm)"


def plot_curves(out, sections, curves, chosen):
    fig, ax = plt.subplots(figsize=(6.4, 4.2), layout="constrained")
    delta_mm = [d * 1e3 for d in curves["delta_m"]]
    for i in chosen:
        ax.plot(delta_mm, [s / 1e6 for s in curves[f"section_{i}_sigma_Pa"]],
                label=label(sections, i))
    ax.set_xlabel("crack opening delta (mm)")
    ax.set_ylabel("bridging stress sigma_i (MPa)")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    save_png(fig, out / "section_curves.png", dpi=120)


def plot_along_x(out, sections):
    x_mm = [x * 1e3 for x in sections["x_m"]]
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(6.4, 5.6),
                                      layout="constrained")
    top.plot(x_mm, sections["orientation_factor"], ".-", color="tab:blue")
    top.set_ylabel("orientation factor theta_i")
    top.set_ylim(0, 1)
    top.grid(alpha=0.3)
    bottom.plot(x_mm, [p / 1e6 for p in sections["peak_stress_Pa"]], ".-", color="tab:red")
    bottom.set_ylabel("peak bridging stress (MPa)")
    bottom.set_xlabel("section position x (mm)")
    bottom.set_ylim(bottom=0)
    bottom.grid(alpha=0.3)
    save_png(fig, out / "sections_along_x.png", dpi=120)


def plot_counts(out, sections, fibres_per_crossing):
    x_mm = [x * 1e3 for x in sections["x_m"]]
    fig, ax = plt.subplots(figsize=(6.4, 4.2), layout="constrained")
    ax.plot(x_mm, [n * fibres_per_crossing for n in sections["crossings"]], ".-",
            label=f"simulated n_i x N_rep (N_rep = {fibres_per_crossing:.4g})")
    ax.plot(x_mm, sections["theoretical_crossings"], ".-",
            label="theory n_f,i = R_f theta_i (A/A_f) V_f")
    ax.set_xlabel("section position x (mm)")
    ax.set_ylabel("real fibres crossing the section")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend()
    save_png(fig, out / "section_counts.png", dpi=120)


def plot_layers(out, layers):
    fig, ax = plt.subplots(figsize=(4.8, 4.8), layout="constrained")
    mid_mm = [(lo + hi) / 2 * 1e3 for lo, hi in zip(layers["z_lo_m"], layers["z_hi_m"])]
    thickness_mm = [(hi - lo) * 1e3 for lo, hi in zip(layers["z_lo_m"], layers["z_hi_m"])]
    ax.barh(mid_mm, layers["fibre_ratio"], height=thickness_mm, edgecolor="black")
    ax.set_xlabel("fibre ratio of the layer")
    ax.set_ylabel("height z (mm)")
    ax.grid(alpha=0.3)
    save_png(fig, out / "layers.png", dpi=120)


def plot_histograms(out, sections, histograms, chosen):
    lo, hi = histograms["bin_lo_deg"], histograms["bin_hi_deg"]
    fig, axes = plt.subplots(len(chosen), 1, sharex=True, squeeze=False,
                             figsize=(6.4, 1.6 + 1.4 * len(chosen)), layout="constrained")
    for ax, i in zip(axes[:, 0], chosen):
        ax.bar(lo, histograms[f"section_{i}_count"], width=[h - l for l, h in zip(lo, hi)],
               align="edge", edgecolor="black")
        ax.set_ylabel("fibres")
        ax.set_ylim(bottom=0)
        ax.set_title(label(sections, i), fontsize="small")
    axes[-1, 0].set_xlabel("angle to the load axis alpha (deg)")
    axes[-1, 0].set_xlim(0, 90)
    save_png(fig, out / "angle_histograms.png", dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("analysis_dir", type=Path)
    parser.add_argument("--sections", help="indices of the sections to draw, e.g. 0,10,20")
    args = parser.parse_args()
    out = args.analysis_dir
    sections = read_columns(out / "sections.csv")
    if not sections["section"]:
        sys.exit("plot_sections.py: sections.csv has no section")
    chosen = chosen_sections(sections, args.sections)
    plot_curves(out, sections, read_columns(out / "section_curves.csv"), chosen)
    plot_along_x(out, sections)
    summary = json.loads((out / "summary.json").read_text())
    plot_counts(out, sections, summary["fibres_per_crossing"])
    plot_layers(out, read_columns(out / "layers.csv"))
    plot_histograms(out, sections, read_columns(out / "angle_histograms.csv"), chosen)


if __name__ == "__main__":
    main()
