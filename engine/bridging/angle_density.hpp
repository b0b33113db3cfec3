#pragma once
// Densities of the fibre angle theta to the crack normal for a random population
// (bridging.md section 3), restricted to a range [theta_min, theta_max] within [0, pi/2].
#include <numbers>

namespace ecc::bridging {

enum class AngleDensity {
    uniform, // the source study's plain average over angle groups (2D random: 2/pi on 0-90 deg)
    sine,    // 3D random: sin theta
};

struct AngleRange {
    double min = 0.0;                  // rad
    double max = std::numbers::pi / 2; // rad
};

// Probability density of theta on the range (0 outside it); integrates to 1 over the range.
double angle_density(AngleDensity density, AngleRange range, double theta);

// Probability that theta lies in [lo, hi] (the density integrated exactly).
double angle_probability(AngleDensity density, AngleRange range, double lo, double hi);

} // namespace ecc::bridging
