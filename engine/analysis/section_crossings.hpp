#pragma once
// Fibres crossing a vertical section x = x_i (bridging.md section 1).
#include <cstddef>
#include <span>
#include <vector>

#include "analysis/fibre_chain.hpp"

namespace ecc::analysis {

// Section planes: one in the middle of each s_x slice of [x_lo, x_hi], i.e.
// x_i = x_lo + (i + 1/2) s_x for the whole slices (170 planes for 340 mm at 2 mm).
std::vector<double> section_positions(double x_lo, double x_hi, double spacing);

// Angles alpha_ij = atan( sqrt(dy^2 + dz^2) / |dx| ) of the links (j, j+1) whose particles lie
// on opposite sides of x = x_i. A particle exactly on the plane counts on the +x side, so a
// fibre touching the plane at one particle is counted once.
std::vector<double> crossing_angles(std::span<const FibreChain> fibres, double x);

// theta_i = (1/n_i) sum_j cos alpha_ij; 0 for a section no fibre crosses.
double orientation_factor(std::span<const double> angles);

// Counts of angles in equal bins over [0, pi/2] (an angle of exactly pi/2 in the last bin).
std::vector<std::size_t> angle_histogram(std::span<const double> angles, int bins);

} // namespace ecc::analysis
