// The drawn directions against their laws (model.md section 5), by a one-sample
// Kolmogorov-Smirnov test at the 1 % level on 20000 fibres in an empty 10 m box (the walls
// reject about 0.1 % of the draws, too few to bias the laws at this sample size).
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "fibre_test_support.hpp"

namespace {

using ecc::Particles;
using ecc::Real;
using ecc::testing::fibre_parameters;

// D_n = sup |F_n(x) - F(x)| for the sample mapped through F (values in [0, 1]).
Real kolmogorov_smirnov_statistic(std::vector<Real> cdf_values) {
    std::sort(cdf_values.begin(), cdf_values.end());
    const Real n = static_cast<Real>(cdf_values.size());
    Real largest = 0;
    for (std::size_t i = 0; i < cdf_values.size(); ++i) {
        const Real below = static_cast<Real>(i) / n;
        const Real above = static_cast<Real>(i + 1) / n;
        largest = std::max({largest, above - cdf_values[i], cdf_values[i] - below});
    }
    return largest;
}

// The asymptotic critical value of D_n at the 1 % level.
Real critical_value_1_percent(std::size_t n) {
    return 1.628 / std::sqrt(static_cast<Real>(n));
}

constexpr std::size_t sample_size = 20000;

template <int D>
Particles fibres_in_empty_box(const ecc::FibreParameters& parameters) {
    Particles p(D);
    ecc::FibreFill<D> fill;
    fill.region.upper.fill(10.0);
    fill.dx = 0.004;
    fill.reference_density = 2065;
    fill.density = [](Real) { return 2065.0; };
    fill.seed = 2024;
    ecc::add_fibres<D>(p, parameters, fill);
    return p;
}

// The direction of each fibre, last particle minus first, as f(direction components).
template <int D>
std::vector<Real> per_fibre(const Particles& p, int particles_per_fibre,
                            const std::function<Real(const std::array<Real, D>&)>& f) {
    std::vector<Real> values;
    for (std::size_t first = 0; first < p.size(); first += particles_per_fibre) {
        const std::size_t last = first + particles_per_fibre - 1;
        std::array<Real, D> direction;
        Real length2 = 0;
        for (int d = 0; d < D; ++d) {
            direction[d] = p.x[d][last] - p.x[d][first];
            length2 += direction[d] * direction[d];
        }
        for (Real& c : direction) {
            c /= std::sqrt(length2);
        }
        values.push_back(f(direction));
    }
    return values;
}

TEST(KolmogorovSmirnov, RejectsANonUniformSample) {
    std::mt19937_64 random(1);
    std::vector<Real> squared(sample_size);
    for (Real& u : squared) {
        const Real x = ecc::unit_uniform(random);
        u = x * x;
    }
    EXPECT_GT(kolmogorov_smirnov_statistic(squared), critical_value_1_percent(sample_size));
}

TEST(FibreOrientation, ThreeDimensionalInclinationIsUniformUpTo90Degrees) {
    const ecc::FibreParameters parameters =
        fibre_parameters(3, {"fibre_count=20000", "fibre_volume_fraction=0"});
    const Particles p = fibres_in_empty_box<3>(parameters);
    ASSERT_EQ(p.size(), sample_size * 7);
    const Real psi_max = parameters.max_inclination;
    const auto inclination_cdf =
        per_fibre<3>(p, 7, [&](const std::array<Real, 3>& e) { return std::asin(e[2]) / psi_max; });
    EXPECT_LT(kolmogorov_smirnov_statistic(inclination_cdf), critical_value_1_percent(sample_size));
    const auto azimuth_cdf = per_fibre<3>(p, 7, [](const std::array<Real, 3>& e) {
        const Real phi = std::atan2(e[1], e[0]);
        return (phi < 0 ? phi + 2 * std::numbers::pi : phi) / (2 * std::numbers::pi);
    });
    EXPECT_LT(kolmogorov_smirnov_statistic(azimuth_cdf), critical_value_1_percent(sample_size));
}

TEST(FibreOrientation, ThreeDimensionalInclinationIsUniformUpToASmallerLimit) {
    const ecc::FibreParameters parameters =
        fibre_parameters(3, {"fibre_count=20000", "fibre_max_inclination=20"});
    const Particles p = fibres_in_empty_box<3>(parameters);
    const Real psi_max = parameters.max_inclination;
    const auto inclination_cdf =
        per_fibre<3>(p, 7, [&](const std::array<Real, 3>& e) { return std::asin(e[2]) / psi_max; });
    EXPECT_LT(kolmogorov_smirnov_statistic(inclination_cdf), critical_value_1_percent(sample_size));
}

TEST(FibreOrientation, TwoDimensionalAngleIsUniformWithin30Degrees) {
    const ecc::FibreParameters parameters = fibre_parameters(2, {"fibre_count=20000"});
    const Particles p = fibres_in_empty_box<2>(parameters);
    const Real psi_max = parameters.max_inclination;
    const auto angle_cdf = per_fibre<2>(p, 7, [&](const std::array<Real, 2>& e) {
        return (std::atan2(e[1], e[0]) + psi_max) / (2 * psi_max);
    });
    EXPECT_LT(kolmogorov_smirnov_statistic(angle_cdf), critical_value_1_percent(sample_size));
}

} // namespace
