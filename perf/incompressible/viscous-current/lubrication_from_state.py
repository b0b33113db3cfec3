#!/usr/bin/python3
"""Lubrication theory started from a run's own state: how far its front should advance.

Reads the run's snapshot nearest t_start (snapshots.pvd, the VTU files), folds the fill
about x = 0, takes its depth h(x) from the particles' volume (dx^2 each), then integrates
h_t = g / (3 nu) (h^3 h_x)_x (Huppert 1982; a 1e-5 m precursor film carries the front)
to t_end, and prints the front's advance beside the run's (x_N = spread / 2).

  lubrication_from_state.py RUN_DIR T_START T_END
"""
import sys
import tomllib
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "scripts"))
from plot_support import read_columns  # noqa: E402
from vtu_snapshot import nearest_snapshot  # noqa: E402

G = 9.81

run, t_start, t_end = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
config = tomllib.load(open(f"{run}/config.toml", "rb"))
dx, nu = config["dx"], config["mu_B"] / config["rho0"]
t0, snap = nearest_snapshot(run, t_start)
x = np.abs(snap.points[snap.point_data["type"] == 0][:, 0])

cells, length = 600, 0.6
width = length / cells
xc = (np.arange(cells) + 0.5) * width
edges = np.arange(0, length + dx, dx)
count, _ = np.histogram(x, edges)
film = 1e-5
h = np.interp(xc, 0.5 * (edges[1:] + edges[:-1]), count * dx / 2, right=0)
h[xc > x.max() + dx / 2] = 0
h = np.maximum(h, film)


def front(h):
    wet = np.where(h > 10 * film)[0]
    return xc[wet[-1]] + width / 2


monitors = read_columns(f"{run}/monitors.csv")


def run_front(t):
    row = int(np.argmin(np.abs(np.array(monitors["time_s"]) - t)))
    return monitors["spread_m"][row] / 2


start_lub, start_run = front(h), run_front(t0)
k, t = G / (3 * nu), t0
while t < t_end - 1e-12:
    dt = min(0.2 * width**2 / (k * h.max() ** 3), t_end - t)
    face = 0.5 * (h[1:] + h[:-1])
    flux = k * face**3 * (h[1:] - h[:-1]) / width
    change = np.zeros_like(h)
    change[:-1] += flux
    change[1:] -= flux
    h += dt * change / width
    t += dt
print(f"{run}: {t0:.2f} -> {t_end:.2f} s, front advance: run {100 * (run_front(t_end) - start_run):.2f} cm,"
      f" lubrication {100 * (front(h) - start_lub):.2f} cm")
