#!/usr/bin/env python3
"""Render a flow run's particles (docs/user-guide.md, "Outputs": final.png).

Writes RUN_DIR/final.png from the run's last snapshot: in 2D the particles coloured by
speed, the walls grey and each fibre drawn as a line; in 3D a side view (x-z, every mortar
and fibre particle, the nearest drawn last) beside a mid-section (the slab one spacing thick
through the middle of the material, walls included). The engine runs this when a flow run
ends, whatever its status (through plot_run.py); the snapshots are the record, the PNG a
convenience.

With --moments it also writes RUN_DIR/moments.png: the first snapshot, the one of the
largest kinetic energy and the last, in one frame and on one speed scale (3D: the side
views).

Usage: plot_snapshot.py RUN_DIR [--moments]
"""
import argparse
import json
from pathlib import Path

import numpy as np
from matplotlib.cm import ScalarMappable
from matplotlib.collections import LineCollection
from matplotlib.colors import Normalize

from plot_support import plt, read_columns, save_png
from vtu_snapshot import read_snapshot, snapshot_times

MORTAR, BOUNDARY = 0, 2  # particles/kind.hpp: Kind
WALL_GREY = "0.75"
FIBRE_COLOUR = "0.1"


def speed(snapshot):
    return np.linalg.norm(snapshot.point_data["velocity"], axis=1)


def marker_area(fig, ax, spacing):
    """Scatter marker area (points^2) of a disc one particle spacing across, for the axes'
    present limits (aspect equal)."""
    fig.canvas.draw()
    width_px = ax.get_window_extent().width
    points_per_metre = width_px * 72.0 / fig.dpi / np.ptp(ax.get_xlim())
    return max((spacing * points_per_metre) ** 2, 0.05)


def extent(xy, spacing):
    """(low, high) corners of the points, one spacing beyond them."""
    return xy.min(axis=0) - spacing, xy.max(axis=0) + spacing


def fit_limits(ax, limits):
    low, high = limits
    ax.set_xlim(low[0], high[0])
    ax.set_ylim(low[1], high[1])
    ax.set_aspect("equal")


def speed_scale(fig, axes, top_speed):
    """The speed colour bar, added before the particles so that their marker size is taken
    from the axes' final width."""
    scale = Normalize(0.0, top_speed)
    fig.colorbar(ScalarMappable(scale, "viridis"), ax=axes, label="speed (m/s)", shrink=0.8)
    return scale


def shown(snapshot, keep, walls):
    """The particles drawn: `keep` (all when None), without the walls unless `walls`."""
    kind = snapshot.point_data["type"]
    keep = np.ones(len(kind), bool) if keep is None else keep
    return keep if walls else keep & (kind != BOUNDARY)


def draw_particles(fig, ax, snapshot, axes, spacing, scale, keep=None, walls=True, limits=None):
    """Particles projected on `axes` (two coordinate indices), coloured by speed; `keep`
    selects a subset; walls grey; fibre polylines over them. `limits` (low, high) default
    to the drawn particles' extent."""
    kind = snapshot.point_data["type"]
    keep = shown(snapshot, keep, walls=True)
    xy = snapshot.points[:, axes]
    wall = keep & (kind == BOUNDARY)
    material = keep & (kind != BOUNDARY)
    fit_limits(ax, limits if limits is not None else extent(xy[shown(snapshot, keep, walls)],
                                                            spacing))
    area = marker_area(fig, ax, spacing)
    if walls:
        ax.scatter(*xy[wall].T, s=area, c=WALL_GREY, linewidths=0)
    order = np.flatnonzero(material)
    if is_three_dimensional(snapshot) and keep.all():
        depth = 3 - sum(axes)  # the coordinate looked along: the nearest (lowest) last
        order = order[np.argsort(-snapshot.points[order, depth], kind="stable")]
    ax.scatter(*xy[order].T, s=area, c=speed(snapshot)[order], cmap="viridis", norm=scale,
               linewidths=0)
    lines = [xy[line] for line in snapshot.polylines if keep[line].all()]
    if lines:
        ax.add_collection(LineCollection(lines, colors=FIBRE_COLOUR, linewidths=0.6))


def is_three_dimensional(snapshot):
    return np.ptp(snapshot.points[:, 2]) > 0.0


def mid_section(snapshot, spacing):
    """The slab one spacing thick (in y) centred on the mortar particle nearest the middle
    of the mortar: one layer of the initial lattice, however it sits (fibre particles are
    off the lattice)."""
    y = snapshot.points[:, 1]
    mortar = y[snapshot.point_data["type"] == MORTAR]
    middle = 0.5 * (mortar.min() + mortar.max())
    centre = mortar[np.argmin(np.abs(mortar - middle))]
    return np.abs(y - centre) < 0.5 * spacing


def label(ax, time_s, view):
    ax.set_title(f"t = {time_s:.2f} s{view}", fontsize="medium")
    ax.set_xlabel("x (m)")


def top_speed(snapshots):
    """The largest mortar or fibre speed of the snapshots (the colour scale's top)."""
    return max([float(speed(s)[s.point_data["type"] != BOUNDARY].max()) for s in snapshots]
               + [1e-6])


def render_final(run, spacing, time_s, path):
    snapshot = read_snapshot(path)
    if is_three_dimensional(snapshot):
        fig, (side, cut) = plt.subplots(1, 2, figsize=(12, 5), layout="constrained")
        scale = speed_scale(fig, [side, cut], top_speed([snapshot]))
        draw_particles(fig, side, snapshot, [0, 2], spacing, scale, walls=False)
        label(side, time_s, ": side view")
        draw_particles(fig, cut, snapshot, [0, 2], spacing, scale,
                       keep=mid_section(snapshot, spacing))
        label(cut, time_s, ": mid-section")
        side.set_ylabel("z (m)")
    else:
        fig, ax = plt.subplots(figsize=(9, 5), layout="constrained")
        scale = speed_scale(fig, [ax], top_speed([snapshot]))
        draw_particles(fig, ax, snapshot, [0, 1], spacing, scale)
        label(ax, time_s, "")
        ax.set_ylabel("y (m)")
    fig.suptitle(f"{run.resolve().name}: last snapshot")
    save_png(fig, run / "final.png", dpi=150)


def chosen_moments(run, times):
    """The start, the snapshot of the largest kinetic energy (monitors.csv: one row per
    snapshot) and the last: where the test begins, moves most and ends."""
    energy = read_columns(run / "monitors.csv")["kinetic_energy_J"]
    fastest = int(np.nanargmax(energy[: len(times)])) if energy else 0
    return [times[i] for i in sorted({0, fastest, len(times) - 1})]


def render_moments(run, spacing, times):
    snapshots = [(t, read_snapshot(p)) for t, p in chosen_moments(run, times)]
    fig, axes = plt.subplots(1, len(snapshots), figsize=(4.5 * len(snapshots), 4),
                             layout="constrained", squeeze=False)
    scale = speed_scale(fig, list(axes.flat), top_speed([s for _, s in snapshots]))
    vertical = 2 if is_three_dimensional(snapshots[0][1]) else 1  # 3D: the side views
    view = [0, vertical]
    corners = [extent(s.points[shown(s, None, vertical == 1)][:, view], spacing)
               for _, s in snapshots]  # one frame for all, to compare them
    limits = (np.min([c[0] for c in corners], axis=0), np.max([c[1] for c in corners], axis=0))
    for ax, (t, s) in zip(axes.flat, snapshots):
        draw_particles(fig, ax, s, view, spacing, scale, walls=vertical == 1, limits=limits)
        label(ax, t, "")
    fig.suptitle(f"{run.resolve().name}: start, fastest, end")
    save_png(fig, run / "moments.png", dpi=120)


def plot_snapshots(run, moments=False):
    """RUN_DIR/final.png, and with `moments` RUN_DIR/moments.png."""
    spacing = json.loads((run / "summary.json").read_text())["dx"]
    times = snapshot_times(run)
    if not times:
        raise SystemExit(f"{run}: snapshots.pvd lists no snapshot")
    render_final(run, spacing, *times[-1])
    if moments:
        render_moments(run, spacing, times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", type=Path)
    parser.add_argument("--moments", action="store_true",
                        help="also write moments.png: the start, the fastest, the end")
    args = parser.parse_args()
    plot_snapshots(args.run_dir, args.moments)


if __name__ == "__main__":
    main()
