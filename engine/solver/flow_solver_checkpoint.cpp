// FlowSolver::save_state / restore_state: the solver's part of a checkpoint
// (io/checkpoint.hpp). A restart builds the solver from the same case and configuration,
// then overwrites its state with the checkpoint's, so that every later step computes
// exactly what the uninterrupted run computes: same fields in the same particle order,
// same neighbour grids (cell ranges and rebuild reference), same time step.
//
// Extending it: a per-particle array registered as a Particles field (FluidFields, or
// add_real_field, e.g. an implicit solver's warm-start vector) is saved with no change
// here. State that lives elsewhere in the solver (a counter, a vector outside Particles)
// is written at the end of save_state and read at the end of restore_state, in the same
// order.
#include <array>

#include <fmt/format.h>

#include "io/checkpoint.hpp"
#include "solver/flow_solver.hpp"
#include "solver/viscous_statistics_io.hpp"

namespace ecc {

namespace {

// Every per-particle array of `particles` (Particles or BoundaryParticles), in
// for_each_field order, each with its element size and count.
template <class Sortable>
void save_fields(CheckpointWriter& out, const Sortable& particles) {
    // for_each_field is non-const only because it also serves writers; this only reads.
    auto& all = const_cast<Sortable&>(particles);
    std::uint32_t arrays = 0;
    all.for_each_field([&](auto&) { ++arrays; });
    out.value(arrays);
    all.for_each_field([&](const auto& values) { out.array(values); });
}

template <class Sortable>
void restore_fields(CheckpointReader& in, Sortable& particles, std::string_view what) {
    std::uint32_t arrays = 0;
    particles.for_each_field([&](auto&) { ++arrays; });
    if (in.value<std::uint32_t>() != arrays) {
        in.mismatch(fmt::format("the {} carry another set of fields (it does not match this "
                                "case and configuration)",
                                what));
    }
    const std::size_t n = particles.size();
    particles.for_each_field([&](auto& values) { in.array_of_size(values, n); });
}

// The grid's positions of its last build. Restoring them rebuilds the grid from those
// positions: the particles are in the order that build sorted them into, so the stable
// sort keeps it (checked) and the cell ranges and the rebuild reference come back as
// they were.
template <int D>
void save_grid(CheckpointWriter& out, const CellGrid<D>& grid) {
    for (int d = 0; d < D; ++d) {
        out.array(grid.build_positions(d));
    }
}

template <int D, class Sortable>
void restore_grid(CheckpointReader& in, CellGrid<D>& grid, Sortable& particles) {
    std::array<AlignedVector<Real>, D> current;
    for (int d = 0; d < D; ++d) {
        current[d] = particles.x[d];
        in.array_of_size(particles.x[d], particles.size());
    }
    grid.build(particles);
    const auto order = grid.last_order();
    for (std::size_t i = 0; i < order.size(); ++i) {
        if (order[i] != i) {
            in.mismatch("its particles are not in the order of their grid (corrupted state)");
        }
    }
    for (int d = 0; d < D; ++d) {
        particles.x[d] = std::move(current[d]);
    }
}

} // namespace

template <int D>
void FlowSolver<D>::save_state(CheckpointWriter& out) const {
    out.section("solver");
    out.value(time_);
    out.value(dt_);
    out.value(previous_dt_);
    out.value(steps_);
    out.value(static_cast<std::int32_t>(limited_by_));
    out.value(rebuilds_);
    save_statistics(out, viscous_stats_);
    save_statistics(out, pressure_stats_);
    for (std::size_t k = 0; k < phase_count; ++k) {
        out.value(phase_times_.seconds(static_cast<Phase>(k)));
    }

    out.section("fluid");
    save_fields(out, scene_.fluid);
    out.value(static_cast<std::uint64_t>(scene_.fluid.links.size()));
    for (const FibreLink& link : scene_.fluid.links.all()) {
        out.value(link.i);
        out.value(link.j);
        out.value(link.rest_length);
    }
    out.section("walls");
    save_fields(out, scene_.walls);
    out.section("grids");
    save_grid(out, grid_);
    save_grid(out, wall_grid_);
}

template <int D>
void FlowSolver<D>::restore_state(CheckpointReader& in) {
    in.section("solver");
    time_ = in.value<Real>();
    dt_ = in.value<Real>();
    previous_dt_ = in.value<Real>();
    steps_ = in.value<std::uint64_t>();
    limited_by_ = static_cast<TimeStepCriterion>(in.value<std::int32_t>());
    rebuilds_ = in.value<std::uint64_t>();
    viscous_stats_ = restore_statistics(in);
    pressure_stats_ = restore_pressure_statistics(in);
    phase_times_ = PhaseTimes{};
    for (std::size_t k = 0; k < phase_count; ++k) {
        phase_times_.add(static_cast<Phase>(k), in.value<double>());
    }

    in.section("fluid");
    restore_fields(in, scene_.fluid, "fluid particles");
    const auto links = in.value<std::uint64_t>();
    if (links != scene_.fluid.links.size()) {
        in.mismatch(
            fmt::format("{} fibre links where this case has {}", links, scene_.fluid.links.size()));
    }
    scene_.fluid.links.clear();
    for (std::uint64_t k = 0; k < links; ++k) {
        const auto i = in.value<ParticleIndex>();
        const auto j = in.value<ParticleIndex>();
        const auto rest_length = in.value<Real>();
        if (i >= scene_.fluid.size() || j >= scene_.fluid.size()) {
            in.mismatch("a fibre link names a particle that does not exist (corrupted state)");
        }
        scene_.fluid.links.add(i, j, rest_length);
    }
    in.section("walls");
    restore_fields(in, scene_.walls, "boundary particles");
    in.section("grids");
    restore_grid(in, grid_, scene_.fluid);
    restore_grid(in, wall_grid_, scene_.walls);
    build_neighbour_lists();
}

template void FlowSolver<2>::save_state(CheckpointWriter&) const;
template void FlowSolver<3>::save_state(CheckpointWriter&) const;
template void FlowSolver<2>::restore_state(CheckpointReader&);
template void FlowSolver<3>::restore_state(CheckpointReader&);

} // namespace ecc
