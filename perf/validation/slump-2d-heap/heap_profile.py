#!/usr/bin/python3
"""A slump's last state against the shallow plastic heap (Nye 1951), the yardstick of
engine/measure/bingham_heap.hpp: h(x)^2 = 2 tau_B (R - x) / (rho0 g), R fixed by the
fill's area A (mortar particles x dx^2).

Prints, for each run directory, the spread at its end and the depth h(x) of the folded
fill in 4 cm bins (from the particles' volume), then the heap's h(x) for the last run's
tau_B and A. Draws heap.png: the spreads against time, and the last depths.

  heap_profile.py RUN_DIR...
"""
import json
import sys
import tomllib
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "scripts"))
from plot_support import plt, read_columns  # noqa: E402
from vtu_snapshot import nearest_snapshot  # noqa: E402

G = 9.81
figure, (in_time, in_x) = plt.subplots(1, 2, figsize=(10, 4))
edges = np.arange(0, 0.48, 0.04)
print("| run | t | spread | h(x) [cm], x = 0-4, 4-8, ... cm |")
print("|---|---|---|---|")
for run in sys.argv[1:]:
    config = tomllib.load(open(f"{run}/config.toml", "rb"))
    dx, tau, rho0 = config["dx"], config["tau_B"], config["rho0"]
    summary = json.load(open(f"{run}/summary.json"))
    area = summary["particles"]["mortar"] * dx * dx
    time, snap = nearest_snapshot(run, 1e9)
    x = np.abs(snap.points[snap.point_data["type"] == 0][:, 0])
    count, _ = np.histogram(x, edges)
    depth = count * dx * dx / (2 * (edges[1] - edges[0]))
    spread = summary["indices"]["spread_m"]
    cells = " ".join(f"{100 * h:.1f}" for h in depth)
    print(f"| `{Path(run).name}` | {time:.1f} s | {100 * spread:.1f} cm | {cells} |")
    monitors = read_columns(f"{run}/monitors.csv")
    line = in_time.plot(monitors["time_s"], 100 * np.array(monitors["spread_m"]),
                        label=Path(run).name)[0]
    in_x.step(100 * edges[:-1], 100 * depth, where="post", color=line.get_color())
radius = (3 * area / (4 * np.sqrt(2 * tau / (rho0 * G)))) ** (2 / 3)
centres = 0.5 * (edges[1:] + edges[:-1])
nye = np.sqrt(np.maximum(0, 2 * tau / (rho0 * G) * (radius - centres)))
print(f"| Nye heap, tau_B {tau:g} Pa | | {200 * radius:.1f} cm | "
      + " ".join(f"{100 * h:.1f}" for h in nye) + " |")
in_time.axhline(200 * radius, color="k", ls="--", label="Nye heap")
in_x.plot(100 * centres, 100 * nye, "k--")
in_time.set(xlabel="t [s]", ylabel="spread [cm]", title="slump-2d, no fibres")
in_x.set(xlabel="x [cm]", ylabel="depth at the end [cm]", title="folded about the axis")
in_time.legend(fontsize=7)
for axes in (in_time, in_x):
    axes.grid(alpha=0.3)
figure.tight_layout()
figure.savefig("heap.png", dpi=110)
