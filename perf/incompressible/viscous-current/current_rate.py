#!/usr/bin/python3
"""The viscous gravity current's records against Huppert's late-time law (1982).

For each run directory given (its monitors.csv and summary.json): the rate of x_N^5
(x_N = spread / 2) fitted over t = 5-10 s, as a fraction of 1.411^5 g A^3 / (3 nu), A the
fill's area each side (mortar particles x dx^2 / 2). Draws each run's x_N(t) and the
law's point release at t = 0 (the last run's A) into current.png.

  current_rate.py RUN_DIR... (each holds config.toml, monitors.csv and summary.json)
"""
import json
import sys
import tomllib
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "scripts"))
from plot_support import plt, read_columns  # noqa: E402

G = 9.81

fig, ax = plt.subplots(figsize=(7, 4.5))
print("| run | dx | step | rate / law | x_N at 10 s |")
print("|---|---|---|---|---|")
for run in sys.argv[1:]:
    config = tomllib.load(open(f"{run}/config.toml", "rb"))
    dx, mu, rho = config["dx"], config["mu_B"], config["rho0"]
    step = config["pressure_solver"]
    if step == "implicit":
        step += " " + config["pressure_splitting"]
    area = json.load(open(f"{run}/summary.json"))["particles"]["mortar"] * dx * dx / 2
    law = 1.411**5 * G * area**3 / (3 * mu / rho)
    monitors = read_columns(f"{run}/monitors.csv")
    t = np.array(monitors["time_s"])
    x = np.array(monitors["spread_m"]) / 2
    late = t >= 5 - 1e-6
    rate, _ = np.polyfit(t[late], x[late] ** 5, 1)
    name = run.rstrip("/").split("/")[-1]
    print(f"| `{name}` | {dx * 1000:g} mm | {step} | {rate / law:.3f} | {x[-1] * 100:.2f} cm |")
    ax.plot(t, x * 100, label=f"{name} ({rate / law:.2f})")
tt = np.linspace(0.01, 10, 200)
ax.plot(tt, 100 * 1.411 * (G * area**3 * tt / (3 * mu / rho)) ** 0.2, "k--",
        label="Huppert, point release (last run's A)")
ax.set_xlabel("t [s]")
ax.set_ylabel("front x_N [cm]")
ax.set_title("Viscous current, mu = 200 Pa s: x_N (rate of x_N^5 over the law's)")
ax.legend(fontsize=7)
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig("current.png", dpi=110)
