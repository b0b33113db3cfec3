#pragma once
// The exact yield-stress heaps that give a calibration its first guess (calibration.md,
// "First guesses from the exact solutions"). A Bingham material at rest on a rough plate:
// - 2D, the shallow plastic heap (Nye 1951): a heap of area A spreads to
//   d = 2 (3 A / (4 sqrt(2 tau_B / (rho g))))^(2/3);
// - 3D (Roussel & Coussot 2005): a heap of volume Omega to the radius
//   R = (225 rho g Omega^2 / (128 pi^2 tau_B))^(1/5).
// Each inverts for tau_B from a measured spread d (= 2 R). SI units.
namespace ecc {

double heap_spread_2d(double area, double tau_B, double rho, double g);
double heap_yield_stress_2d(double area, double spread, double rho, double g);
double heap_spread_3d(double volume, double tau_B, double rho, double g);
double heap_yield_stress_3d(double volume, double spread, double rho, double g);

} // namespace ecc
