#!/usr/bin/env python3
"""Exact steady channel profile of the Cross law (model.md section 2) against Bingham's.

Body-force-driven flow between plates at z = 0 and z = H: the shear stress is
tau(y) = rho g_x y, y = |z - H/2| from the centreline. The Cross law's stress
tau = mu_eff(gdot) gdot with mu_eff = (mu_0 + K mu_B gdot)/(1 + K gdot), K = mu_0/tau_B,
is inverted for gdot (a quadratic: K mu_B gdot^2 + (mu_0 - K tau) gdot - tau = 0) and
integrated from the no-slip wall, u(y) = int_y^{H/2} gdot(s) ds. Prints the plug
half-width (where the Cross stress equals tau_B, gdot = tau_B/sqrt(mu_0 mu_B), the
definition the case uses), the centre speeds and the relative L2 distance of the two
profiles over the lattice rows z_j = (j + 1/2) dx.

Defaults: the bingham-poiseuille-2d case (rho 1000, mu_B 1, tau_B 5, mu_0 = 1000 mu_B,
g_x 1, H 0.02, dx 0.001).
"""
import argparse
import math


def cross_shear_rate(tau, mu0, mub, taub):
    k = mu0 / taub
    a, b, c = k * mub, mu0 - k * tau, -tau
    # positive root; the form 2c/(-b - sqrt(disc)) avoids cancellation for b > 0
    disc = math.sqrt(b * b - 4 * a * c)
    return (-b + disc) / (2 * a) if b < 0 else (2 * -c) / (b + disc)


def cross_profile(y, rho, g, mu0, mub, taub, half, steps=20000):
    """u(y) = int_y^half gdot(rho g s) ds, composite Simpson."""
    if y >= half:
        return 0.0
    n = steps + steps % 2
    hstep = (half - y) / n
    total = 0.0
    for i in range(n + 1):
        s = y + i * hstep
        wgt = 1 if i in (0, n) else (4 if i % 2 else 2)
        total += wgt * cross_shear_rate(rho * g * s, mu0, mub, taub)
    return total * hstep / 3


def bingham_profile(y, rho, g, mub, taub, half):
    y0 = min(taub / (rho * g), half)
    y = max(y, y0)
    return rho * g / (2 * mub) * (half * half - y * y) - taub / mub * (half - y)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rho", type=float, default=1000.0)
    ap.add_argument("--mu-b", type=float, default=1.0)
    ap.add_argument("--tau-b", type=float, default=5.0)
    ap.add_argument("--mu0-over-mub", type=float, default=1000.0)
    ap.add_argument("--g", type=float, default=1.0)
    ap.add_argument("--height", type=float, default=0.02)
    ap.add_argument("--dx", type=float, default=0.001)
    ap.add_argument("--profile", action="store_true", help="print z, u_cross, u_bingham rows")
    a = ap.parse_args()
    mu0 = a.mu0_over_mub * a.mu_b
    half = a.height / 2
    yield_rate = a.tau_b / math.sqrt(mu0 * a.mu_b)
    # Cross stress at the yield rate: tau_y = mu_eff(yield_rate) yield_rate -> y_plug = tau_y/(rho g)
    k = mu0 / a.tau_b
    mu_y = (mu0 + k * a.mu_b * yield_rate) / (1 + k * yield_rate)
    y_plug = mu_y * yield_rate / (a.rho * a.g)
    rows = int(round(a.height / a.dx))
    err = norm = 0.0
    lines = []
    for j in range(rows):
        z = (j + 0.5) * a.dx
        y = abs(z - half)
        uc = cross_profile(y, a.rho, a.g, mu0, a.mu_b, a.tau_b, half)
        ub = bingham_profile(y, a.rho, a.g, a.mu_b, a.tau_b, half)
        err += (uc - ub) ** 2
        norm += ub * ub
        lines.append(f"{z:.6f} {uc:.6e} {ub:.6e}")
    print(f"yield rate tau_B/sqrt(mu0 muB) = {yield_rate:.6g} 1/s, Cross stress there {mu_y*yield_rate:.6g} Pa")
    print(f"plug half-width: Cross {y_plug:.6g} m, Bingham {a.tau_b/(a.rho*a.g):.6g} m")
    print(f"u_centre: Cross {cross_profile(0, a.rho, a.g, mu0, a.mu_b, a.tau_b, half):.6g} m/s, "
          f"Bingham {bingham_profile(0, a.rho, a.g, a.mu_b, a.tau_b, half):.6g} m/s")
    print(f"relative L2 (Cross vs Bingham) over the rows: {math.sqrt(err/norm):.4g}")
    if a.profile:
        print("z_m u_cross_m_s u_bingham_m_s")
        print("\n".join(lines))


if __name__ == "__main__":
    main()
