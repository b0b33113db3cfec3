#!/usr/bin/python3
"""The V-funnel's discharge on dummy walls against the repulsive wall's.

Prints, for each run directory (config.toml, monitors.csv), its wall law, the discharged
fraction at 0.5, 1, 2 and 3 s, the times at which half and 99 % of the fill are out (if
the run got there), and the mean discharge rate over 1-3 s; draws discharge.png: the
discharged fraction against time.

  discharge.py RUN_DIR...
"""
import sys
import tomllib
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "scripts"))
from plot_support import plt, read_columns  # noqa: E402

TIMES = (0.5, 1, 2, 3)


def time_to(fraction_out, t, fraction):
    reached = np.nonzero(fraction >= fraction_out)[0]
    return f"{t[reached[0]]:.2f} s" if len(reached) else ""


def wall_law(config):
    if config.get("wall_model", "repulsive") == "repulsive":
        return f"repulsive, nu_w = {config['wall_viscosity']:g}"
    if config["wall_slip"] == "none":
        return "dummy, no slip"
    return (f"dummy, tau_0i = {config['wall_yield_stress']:g} Pa, "
            f"eta_i = {config['wall_slip_coefficient']:g} Pa s/m")


figure, axes = plt.subplots(figsize=(6, 4), layout="constrained")
print("| run | walls | step | " + " | ".join(f"at {t:g} s" for t in TIMES)
      + " | half out | 99 % out | rate 1-3 s |")
print("|---|---|---|" + "---|" * (len(TIMES) + 3))
for run in sys.argv[1:]:
    config = tomllib.load(open(f"{run}/config.toml", "rb"))
    m = read_columns(f"{run}/monitors.csv")
    t, fraction = np.array(m["time_s"]), np.array(m["discharged_fraction"])
    at = [f"{np.interp(x, t, fraction):.3f}" if x <= t[-1] else "" for x in TIMES]
    rate = ""
    if t[-1] >= 3:
        rate = f"{(np.interp(3, t, fraction) - np.interp(1, t, fraction)) / 2:.3f} /s"
    step = config.get("pressure_solver", "weakly_compressible")
    if step == "implicit":
        step += f", {config['pressure_splitting']}"
    print(f"| `{Path(run).name}` | {wall_law(config)} | {step} | " + " | ".join(at)
          + f" | {time_to(0.5, t, fraction)} | {time_to(0.99, t, fraction)} | {rate} |")
    axes.plot(t, fraction, label=wall_law(config))
axes.set_xlabel("t [s]")
axes.set_ylabel("discharged fraction")
axes.legend(fontsize=8)
figure.savefig(Path(__file__).with_name("discharge.png"), dpi=110)
