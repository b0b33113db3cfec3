#pragma once
// The weakly compressible SPH solver of model.md sections 2-6: two passes per evaluation
// (solver/gradient_pass.hpp, solver/force_pass.hpp) plus the fibre link forces
// (fibres/link_forces.hpp), the predictor-corrector
// of Monaghan (1989) with two evaluations a step, the adaptive time step, moving
// boundaries, the Shepard density filter, and the stability checks.
//
// The kernel, the kernel correction and the viscous term are chosen once, at construction,
// by instantiating the passes for them; the rheology law is visited once per evaluation.
// With `implicit_viscosity` the pair-form viscous term and the wall friction are
// integrated by backward Euler (the scheme: flow_solver.cpp, step()); with
// `implicit_fibre_links` (the default) the link tension too, fibre by fibre
// (fibres/implicit_links.hpp), after the velocity update of each half step. On dummy
// walls every step ends by holding the fibre particles off the solids
// (boundary/fibre_wall_contact.hpp).
#include <array>
#include <functional>
#include <optional>
#include <variant>

#include "boundary/dummy_walls.hpp"
#include "boundary/packed_walls.hpp"
#include "core/phase_times.hpp"
#include "neighbours/cell_grid.hpp"
#include "neighbours/neighbour_list.hpp"
#include "solver/conjugate_gradient.hpp"
#include "solver/flow_scene.hpp"
#include "solver/fluid_fields.hpp"
#include "solver/force_pass.hpp"
#include "solver/force_terms.hpp"
#include "solver/incompressible_pressure.hpp"
#include "solver/solver_settings.hpp"
#include "solver/stability_check.hpp"
#include "solver/viscous_system.hpp"
#include "sph/density_diffusion.hpp"
#include "sph/kernels.hpp"
#include "sph/rheology.hpp"
#include "time/time_step.hpp"

namespace ecc {

// The implicit viscous solves of a run so far (two a step: predictor and corrector).
struct ViscousSolveStatistics {
    std::uint64_t solves = 0;
    std::uint64_t iterations = 0;    // CG iterations over all solves
    std::uint64_t failures = 0;      // solves that did not reach the tolerance in the cap
    int max_iterations = 0;          // the most iterations of one solve
    Real max_relative_residual = 0;  // the largest final relative residual of one solve
    int step_iterations = 0;         // the last step: its two solves' iterations, summed
    Real step_relative_residual = 0; // the last step: the larger of its two final residuals
};

// The implicit pressure solves of a run so far (one a step).
struct PressureSolveStatistics {
    std::uint64_t solves = 0;
    std::uint64_t iterations = 0;
    std::uint64_t failures = 0; // solves that did not reach pressure_tolerance in the cap
    int max_iterations = 0;
    Real max_density_error = 0; // the largest rms relative density error a solve ended with
    int step_iterations = 0;    // the last step's
};

class CheckpointWriter;
class CheckpointReader;

template <int D>
class FlowSolver {
public:
    FlowSolver(FlowScene<D> scene, const SolverSettings& settings);
    FlowSolver(const FlowSolver&) = delete; // the fields refer into the scene
    FlowSolver& operator=(const FlowSolver&) = delete;

    // One step: the predictor-corrector of model.md section 6 with the weakly compressible
    // pressure, the implicit incompressible step of incompressible.md with the implicit one.
    void step();
    // Evaluates the rates at the current state without stepping (pass 1 and pass 2): the
    // verification tests inspect what the passes compute.
    void evaluate();

    Real time() const { return time_; }
    Real dt() const { return dt_; }
    std::uint64_t steps() const { return steps_; }
    TimeStepCriterion limited_by() const { return limited_by_; }
    std::uint64_t neighbour_rebuilds() const { return rebuilds_; }
    // Wall time of the solver's phases so far.
    const PhaseTimes& phase_times() const { return phase_times_; }
    // The implicit viscous solves so far (all zero with the explicit viscous term).
    const ViscousSolveStatistics& viscous_solve_statistics() const { return viscous_stats_; }
    // The implicit pressure solves so far (all zero with the weakly compressible pressure).
    const PressureSolveStatistics& pressure_solve_statistics() const { return pressure_stats_; }

    const FlowScene<D>& scene() const { return scene_; }
    const Particles& fluid() const { return scene_.fluid; }
    const FluidFields<D>& fields() const { return fields_; }
    const SolverSettings& settings() const { return settings_; }
    const TaitEquationOfState& equation_of_state() const { return models_.eos; }
    // The grid the fluid particles are sorted into.
    const CellGrid<D>& fluid_grid() const { return grid_; }
    // The fluid's neighbour list (pairs within support + skin at the last build).
    const NeighbourList<D>& fluid_neighbours() const { return neighbours_; }
    // The fluid's boundary neighbours (within the wall force's reach + skin; empty with
    // dummy walls).
    const NeighbourList<D>& wall_neighbours() const { return wall_neighbours_; }
    // With dummy walls: the fluid's dummies, and each dummy's fluid neighbours (within
    // support + skin; both empty with repulsive walls); the dummies' extrapolated state.
    const NeighbourList<D>& dummy_neighbours() const { return dummy_neighbours_; }
    const NeighbourList<D>& dummy_sources() const { return dummy_sources_; }
    const DummyWalls<D>& dummy_walls() const { return dummy_walls_; }
    // With the implicit viscous step: its coefficients from the last evaluation's pass 2.
    const ViscousCoefficients<D>& viscous_coefficients() const { return viscous_coefficients_; }
    const PackedForceTerms<D>& force_terms() const { return force_terms_; }

    // The first problem in the current state, if any (stability_check.hpp); with the
    // implicit viscous step also cg_max_failures solves that did not converge, with the
    // implicit pressure pressure_max_failures.
    std::optional<Instability> check_stability() const;

    // The complete state into a checkpoint and back (flow_solver_checkpoint.cpp): every
    // registered particle field, the fibre links, the boundary particles, the grids' build
    // positions, time, dt, step and the counters. restore_state() expects a solver built
    // from the same case and configuration; it throws InputError on a mismatch.
    void save_state(CheckpointWriter& out) const;
    void restore_state(CheckpointReader& in);

private:
    using KernelVariant = std::variant<CubicSplineKernel<D>, WendlandC2Kernel<D>>;
    void rebuild_neighbours_if_needed();
    void build_neighbour_lists();     // from the grids' last builds
    void build_wall_neighbour_list(); // from the grids' last builds
    void move_walls_to_time(Real t);
    TimeStep evaluation_time_step() const;
    Real towards_end(Real dt) const;
    void update_pressure();
    void step_weakly_compressible();
    void step_incompressible();
    // v = v_start + interval * rates, with the implicit viscous step if chosen, then the
    // fibre links' implicit step if chosen (flow_solver.cpp, step()).
    void update_velocities(Real interval, const char* stage);
    // Backward Euler for the viscous term over `interval` from v_start with the explicit
    // rates dv (viscous_system.hpp), at the state of the last evaluation; p.v holds the
    // initial guess and gets the solution. `stage` names the solve in a warning.
    void solve_viscous_step(Real interval, const char* stage);
    // With fibre_link_solver = implicit: the links' backward-Euler step over `interval`
    // (fibres/implicit_links.hpp), on the velocities, at the evaluation's positions.
    void solve_fibre_links(Real interval);
    // Dummy walls with fibres: the fibre particles behind a solid's surface back onto it,
    // their velocity into the wall removed (boundary/fibre_wall_contact.hpp), at the end of
    // a step (timed as integration).
    void hold_fibres_off_walls();

    FlowScene<D> scene_;
    SolverSettings settings_;
    FluidFields<D> fields_;
    KernelVariant kernel_;
    Rheology rheology_;
    ForceModels<D> models_;
    CellGrid<D> grid_;
    CellGrid<D> wall_grid_;
    Real wall_reach_;                   // WallForceModel::reach of the walls
    NeighbourList<D> neighbours_;       // fluid-fluid pairs within support + skin
    NeighbourList<D> wall_neighbours_;  // fluid-wall pairs within wall_reach_ + skin
    PackedWalls<D> packed_walls_;       // the walls' fields for the wall loops, per evaluation
    NeighbourList<D> dummy_neighbours_; // fluid-dummy pairs within support + skin
    NeighbourList<D> dummy_sources_;    // dummy-fluid pairs within support + skin
    DummyWalls<D> dummy_walls_;         // the dummies' p, rho, v*, per evaluation
    Real dummy_mass_;                   // rho0 dx^D
    DensityDiffusionTerm diffusion_;
    pair_loop::PackedNeighbours<D> packed_; // the passes' neighbour fields, per evaluation
    PackedForceTerms<D> force_terms_;       // pass 1's results for pass 2, per evaluation
    std::function<void()> passes_;          // the instantiation for the run's kernel and correction
    ViscousCoefficients<D> viscous_coefficients_; // pass 2's, with the implicit viscous step
    ViscousSystem<D> viscous_system_;
    ConjugateGradient<D> conjugate_gradient_;
    std::array<AlignedVector<Real>, D> viscous_rhs_;
    ViscousSolveStatistics viscous_stats_;
    // The lattice's kernel and Laplacian sums and surface offset (PressureSolveSettings).
    std::array<Real, 3> lattice_sums_;
    WallCompression wall_compression_; // the implicit pressure's, of this kernel and dx
    IncompressiblePressure<D> incompressible_pressure_;
    std::array<AlignedVector<Real>, D> pressure_predictor_; // a_p of p^n, step_incompressible
    PressureSolveStatistics pressure_stats_;
    Real previous_dt_ = 0;
    std::optional<FibreLinkTimeStep> link_time_step_;
    AlignedVector<Real> pair_rate_;
    AlignedVector<Real> scratch_;
    Real time_ = 0;
    Real dt_ = 0;
    TimeStepCriterion limited_by_ = TimeStepCriterion::acoustic;
    std::uint64_t steps_ = 0;
    std::uint64_t rebuilds_ = 0;
    PhaseTimes phase_times_;
};

extern template class FlowSolver<2>;
extern template class FlowSolver<3>;

} // namespace ecc
