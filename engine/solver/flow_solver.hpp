#pragma once
// The weakly compressible SPH solver of model.md sections 2-6: two passes per evaluation
// (solver/gradient_pass.hpp, solver/force_pass.hpp) plus the fibre link forces
// (fibres/link_forces.hpp), the predictor-corrector
// of Monaghan (1989) with two evaluations a step, the adaptive time step, moving
// boundaries, the Shepard density filter, and the stability checks.
//
// The kernel and the kernel correction are chosen once, at construction, by
// instantiating the passes for them; the rheology law is visited once per evaluation.
#include <array>
#include <functional>
#include <optional>
#include <variant>

#include "core/phase_times.hpp"
#include "neighbours/cell_grid.hpp"
#include "solver/flow_scene.hpp"
#include "solver/fluid_fields.hpp"
#include "solver/force_pass.hpp"
#include "solver/solver_settings.hpp"
#include "solver/stability_check.hpp"
#include "sph/kernels.hpp"
#include "sph/rheology.hpp"
#include "time/time_step.hpp"

namespace ecc {

template <int D>
class FlowSolver {
public:
    FlowSolver(FlowScene<D> scene, const SolverSettings& settings);
    FlowSolver(const FlowSolver&) = delete; // the fields refer into the scene
    FlowSolver& operator=(const FlowSolver&) = delete;

    // One predictor-corrector step of the current dt (model.md section 6).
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

    const FlowScene<D>& scene() const { return scene_; }
    const Particles& fluid() const { return scene_.fluid; }
    const FluidFields<D>& fields() const { return fields_; }
    const SolverSettings& settings() const { return settings_; }
    const TaitEquationOfState& equation_of_state() const { return models_.eos; }
    // The grids the fluid and boundary particles are sorted into.
    const CellGrid<D>& fluid_grid() const { return grid_; }
    const CellGrid<D>& wall_grid() const { return wall_grid_; }

    // The first problem in the current state, if any (stability_check.hpp).
    std::optional<Instability> check_stability() const;

private:
    using KernelVariant = std::variant<CubicSplineKernel<D>, WendlandC2Kernel<D>>;
    void rebuild_neighbours_if_needed();
    void move_walls_to_time(Real t);
    TimeStep evaluation_time_step() const;
    void update_pressure();

    FlowScene<D> scene_;
    SolverSettings settings_;
    FluidFields<D> fields_;
    KernelVariant kernel_;
    Rheology rheology_;
    ForceModels<D> models_;
    CellGrid<D> grid_;
    CellGrid<D> wall_grid_;
    std::function<void()> passes_; // the instantiation for the run's kernel and correction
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
