#include "measure/bingham_heap.hpp"

#include <cmath>
#include <numbers>

namespace ecc {

double heap_spread_2d(double area, double tau_B, double rho, double g) {
    return 2 * std::pow(3 * area / (4 * std::sqrt(2 * tau_B / (rho * g))), 2.0 / 3.0);
}

double heap_yield_stress_2d(double area, double spread, double rho, double g) {
    const double root = 3 * area / (4 * std::pow(spread / 2, 1.5)); // sqrt(2 tau_B / (rho g))
    return rho * g / 2 * root * root;
}

double heap_spread_3d(double volume, double tau_B, double rho, double g) {
    constexpr double pi = std::numbers::pi;
    return 2 * std::pow(225 * rho * g * volume * volume / (128 * pi * pi * tau_B), 0.2);
}

double heap_yield_stress_3d(double volume, double spread, double rho, double g) {
    constexpr double pi = std::numbers::pi;
    return 225 * rho * g * volume * volume / (128 * pi * pi * std::pow(spread / 2, 5));
}

} // namespace ecc
