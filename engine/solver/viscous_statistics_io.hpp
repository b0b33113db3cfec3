#pragma once
// ViscousSolveStatistics and PressureSolveStatistics in a checkpoint (the solver's own and the run
// loop's copy).
#include "io/checkpoint.hpp"
#include "solver/flow_solver.hpp"

namespace ecc {

inline void save_statistics(CheckpointWriter& out, const ViscousSolveStatistics& s) {
    out.value(s.solves);
    out.value(s.iterations);
    out.value(s.failures);
    out.value(s.max_iterations);
    out.value(s.max_relative_residual);
    out.value(s.step_iterations);
    out.value(s.step_relative_residual);
}

inline ViscousSolveStatistics restore_statistics(CheckpointReader& in) {
    ViscousSolveStatistics s;
    s.solves = in.value<std::uint64_t>();
    s.iterations = in.value<std::uint64_t>();
    s.failures = in.value<std::uint64_t>();
    s.max_iterations = in.value<int>();
    s.max_relative_residual = in.value<Real>();
    s.step_iterations = in.value<int>();
    s.step_relative_residual = in.value<Real>();
    return s;
}

inline void save_statistics(CheckpointWriter& out, const PressureSolveStatistics& s) {
    out.value(s.solves);
    out.value(s.iterations);
    out.value(s.failures);
    out.value(s.max_iterations);
    out.value(s.max_density_error);
    out.value(s.step_iterations);
}

inline PressureSolveStatistics restore_pressure_statistics(CheckpointReader& in) {
    PressureSolveStatistics s;
    s.solves = in.value<std::uint64_t>();
    s.iterations = in.value<std::uint64_t>();
    s.failures = in.value<std::uint64_t>();
    s.max_iterations = in.value<int>();
    s.max_density_error = in.value<Real>();
    s.step_iterations = in.value<int>();
    return s;
}

} // namespace ecc
