#!/usr/bin/python3
"""The pressure at the plate against the hydrostatic one, along the current.

At the snapshot nearest T: for columns 3 dx wide starting at each x, the mean pressure of
the particles deeper than 6 dx below the column's top (its highest particle + dx / 2),
over the mean of rho0 g (top - z).

  pressure_at_depth.py RUN_DIR T X...
"""
import sys
import tomllib
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "scripts"))
from vtu_snapshot import nearest_snapshot  # noqa: E402

run, t = sys.argv[1], float(sys.argv[2])
config = tomllib.load(open(f"{run}/config.toml", "rb"))
dx, rho0 = config["dx"], config["rho0"]
time, snap = nearest_snapshot(run, t)
fluid = snap.point_data["type"] == 0
x, z = np.abs(snap.points[fluid][:, 0]), snap.points[fluid][:, 1]
p = snap.point_data["pressure"][fluid]
cells = []
for x0 in map(float, sys.argv[3:]):
    column = (x >= x0) & (x < x0 + 3 * dx)
    top = z[column].max() + dx / 2
    deep = column & (top - z >= 6 * dx)
    cells.append(f"x {x0:.2f}: {p[deep].mean() / (rho0 * 9.81 * (top - z[deep])).mean():.3f}")
print(f"{run} at {time:.2f} s: " + ", ".join(cells))
