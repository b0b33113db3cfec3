#include "solver/scene_check.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/machine_memory.hpp"
#include "neighbours/cell_grid.hpp"

namespace ecc {

namespace {

template <int D>
void check_particle_counts(const FlowScene<D>& scene, const SolverSettings& s) {
    std::size_t mortar = 0;
    for (std::size_t a = 0; a < scene.fluid.size(); ++a) {
        mortar += scene.fluid.kind[a] == Kind::mortar;
    }
    if (mortar < min_fluid_particles) {
        throw InputError(fmt::format("dx = {}: the fill holds {} mortar particles, fewer than the "
                                     "{} a run needs to measure anything (lower dx)",
                                     s.dx, mortar, min_fluid_particles));
    }
    std::vector<std::size_t> per_part(scene.parts.size(), 0);
    for (std::size_t i = 0; i < scene.walls.size(); ++i) {
        if (scene.walls.part[i] < per_part.size()) {
            ++per_part[scene.walls.part[i]];
        }
    }
    for (std::size_t k = 0; k < per_part.size(); ++k) {
        if (per_part[k] == 0) {
            throw InputError(fmt::format("dx = {}: part '{}' has no boundary particles at this "
                                         "spacing (lower dx)",
                                         s.dx, scene.parts[k].name));
        }
    }
}

// The solver's cell grids (solver/flow_solver.cpp): support 2h, skin neighbour_skin 2h.
template <int D>
void check_cell_grid(const FlowScene<D>& scene, const SolverSettings& s) {
    const Real support = 2 * s.h;
    const Real edge = support * (1 + s.neighbour_skin);
    for (int d = 0; d < D; ++d) {
        const Real period = scene.upper[d] - scene.lower[d];
        if (scene.periodic[d] && !(period >= 3 * edge)) {
            throw InputError(fmt::format(
                "dx = {}, h_over_dx = {}, neighbour_skin = {}: the periodic axis {} is {:.4g} m "
                "long, under the three cell edges 3 (2h + skin) = {:.4g} m the cell grid needs "
                "(lower dx or h_over_dx, or lengthen the period)",
                s.dx, s.h / s.dx, s.neighbour_skin, d, period, 3 * edge));
        }
    }
    try {
        const CellGrid<D> grid(scene.lower, scene.upper, support, s.neighbour_skin * support,
                               scene.periodic);
    } catch (const std::invalid_argument& e) {
        throw InputError(fmt::format("dx = {}, h_over_dx = {}: no cell grid for this domain ({}); "
                                     "raise dx",
                                     s.dx, s.h / s.dx, e.what()));
    }
}

template <int D>
void check_time_step_limit(const FlowScene<D>& scene, const SolverSettings& s) {
    const Real c0 = s.coef_c * std::sqrt(s.gravity * scene.fill_height);
    if (!(c0 > 0) || !std::isfinite(c0)) {
        throw InputError(fmt::format("gravity = {}, coef_c = {}: the sound speed c0 = coef_c "
                                     "sqrt(g H_ref) = {} m/s (H_ref = {} m) gives no time-step "
                                     "limit (set gravity > 0)",
                                     s.gravity, s.coef_c, c0, scene.fill_height));
    }
    if (!(s.h > 0) || !std::isfinite(s.h)) {
        throw InputError(fmt::format("dx = {}, h_over_dx = {}: the smoothing length h = {} m "
                                     "gives no time-step limit",
                                     s.dx, s.h / s.dx, s.h));
    }
}

// The particles and the cells of the domain (a part lifted far makes a tall domain).
template <int D>
void check_memory(const FlowScene<D>& scene, const SolverSettings& s) {
    const auto particles = static_cast<double>(scene.fluid.size() + scene.walls.size());
    double cells = 1;
    for (int d = 0; d < D; ++d) {
        cells *= std::ceil((scene.upper[d] - scene.lower[d]) / (2 * s.h * (1 + s.neighbour_skin)));
    }
    const double needed = particles * bytes_per_particle(D) + cells * bytes_per_cell;
    const double machine = physical_memory_bytes();
    if (needed > machine) {
        throw InputError(fmt::format("dx = {}: the run needs about {} for its {:.3g} particles "
                                     "and {:.3g} grid cells; this machine has {} (raise dx, or "
                                     "shrink the case's sizes)",
                                     s.dx, format_bytes(needed), particles, cells,
                                     format_bytes(machine)));
    }
}

} // namespace

template <int D>
void check_flow_scene(const FlowScene<D>& scene, const SolverSettings& settings) {
    check_particle_counts(scene, settings);
    check_time_step_limit(scene, settings);
    check_memory(scene, settings); // before the cell grid allocates its cells
    check_cell_grid(scene, settings);
}

template void check_flow_scene<2>(const FlowScene<2>&, const SolverSettings&);
template void check_flow_scene<3>(const FlowScene<3>&, const SolverSettings&);

} // namespace ecc
