#include "bridging/angle_density.hpp"

#include <algorithm>
#include <cmath>

namespace ecc::bridging {

double angle_density(AngleDensity density, AngleRange range, double theta) {
    if (theta < range.min || theta > range.max) {
        return 0.0;
    }
    if (density == AngleDensity::uniform) {
        return 1.0 / (range.max - range.min);
    }
    return std::sin(theta) / (std::cos(range.min) - std::cos(range.max));
}

double angle_probability(AngleDensity density, AngleRange range, double lo, double hi) {
    lo = std::max(lo, range.min);
    hi = std::min(hi, range.max);
    if (hi <= lo) {
        return 0.0;
    }
    if (density == AngleDensity::uniform) {
        return (hi - lo) / (range.max - range.min);
    }
    return (std::cos(lo) - std::cos(hi)) / (std::cos(range.min) - std::cos(range.max));
}

} // namespace ecc::bridging
