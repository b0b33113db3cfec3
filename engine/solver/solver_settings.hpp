#pragma once
// The numerical and material settings of a flow run (model.md sections 1-4 and 6), read
// once from the case's configuration. Every flow case declares these keys (with its own
// defaults where the case needs them) through add_solver_parameters().
#include "config/config.hpp"
#include "config/parameter_schema.hpp"
#include "core/real.hpp"
#include "neighbours/cell_grid.hpp"
#include "sph/kernels.hpp"
#include "sph/rheology.hpp"

namespace ecc {

enum class KernelCorrection { shepard, gradient, none };

// The discrete viscous term (model.md sections 3 and 6): `stress_divergence` is the
// two-pass form sum_b m_b (tau_a/rho_a^2 + tau_b/rho_b^2) . grad W~; `pair` the single-pass
// SPH Laplacian of Morris et al. (1997) with the pair viscosity mu_ab (solver/pair_viscosity.hpp).
enum class ViscousForm { stress_divergence, pair };

// The wall (walls.md): model.md section 4's repulsive boundary particles with friction, or
// Adami et al. (2012)'s dummy particles in layers behind the wetted surface
// (boundary/dummy_walls.hpp).
enum class WallModel { repulsive, dummy };

// The density diffusion term of the continuity equation (walls.md section 3): none,
// Molteni & Colagrossi (2009), or Fourtakas et al. (2019) with its hydrostatic part.
enum class DensityDiffusion { none, molteni, fourtakas };

// The wall interface law (walls.md section 2, boundary/wall_slip.hpp): no slip, or slip
// past the interface yield stress tau_0i with the coefficient eta_i; dummy walls only.
enum class WallSlip { none, interface };

// The pressure (incompressible.md): model.md's Tait equation of state in the weakly
// compressible predictor-corrector at the acoustic dt, or the implicit incompressible step
// (solver/incompressible_pressure.hpp) at the velocity CFL dt.
enum class PressureSolver { weakly_compressible, implicit };

// The implicit step's pressure gradient (solver/incompressible_pressure.hpp): the symmetric,
// momentum-conserving one, or the corrected one with a quarter of its absolute-pressure
// term and a push-out at the walls, which lifts the dt bound near h / sqrt(g H).
enum class PressureGradient { symmetric, corrected };

// Defaults a case may change before the keys are declared (the verification cases use
// water, other rheologies, other coef_c).
struct SolverDefaults {
    Real dx = 0.004;
    Real h_over_dx = 1.5;
    Real t_end = 1.0;
    Real output_interval = 0.1;
    std::string kernel = "cubic_spline";
    std::string rheology = "cross";
    Real rho0 = 2065;
    Real mu_b = 17;
    Real tau_b = 165;
    Real coef_c = 10;
    int density_filter_interval = 0; // walls.md section 3: off with density diffusion
    Real artificial_viscosity = 0.5;
    Real wall_viscosity = 0.2;
    std::string depth_ramp = "sphysics";
    std::string kernel_correction = "shepard";
    std::string viscosity_solver = "explicit";           // or "implicit"
    std::string viscous_form = "stress_divergence";      // or "pair"
    std::string wall_model = "dummy";                    // or "repulsive" (model.md section 4)
    std::string density_diffusion = "fourtakas";         // or "molteni", "none"
    std::string pressure_solver = "weakly_compressible"; // or "implicit"
    std::string pressure_splitting = "plain";            // or "incremental"
    std::string pressure_gradient = "symmetric";         // or "corrected"
    Real acceleration_cfl = 0.03;
};

SolverDefaults default_solver_settings(int dimension);

// Declares the keys: dx, h_over_dx, t_end, output_interval, kernel, kernel_correction,
// coef_c, gravity, artificial_viscosity, tensile_correction, xsph_epsilon,
// density_filter_interval, cfl, viscous_dt_coefficient, neighbour_skin, rheology, rho0,
// mu_B, tau_B, mu0_over_muB, papanastasiou_m, hb_consistency, hb_index, wall_viscosity,
// wall_velocity_gain, depth_ramp, viscosity_solver, viscous_form, cg_tolerance,
// cg_max_iterations, cg_max_failures, fibre_link_solver, wall_model, density_diffusion,
// density_diffusion_delta, wall_slip, wall_yield_stress, wall_slip_coefficient,
// pressure_solver, pressure_splitting, pressure_gradient, velocity_cfl, acceleration_cfl, dt_max,
// pressure_tolerance, pressure_max_iterations, pressure_max_failures.
void add_solver_parameters(ParameterSchema& schema, const SolverDefaults& defaults);

struct SolverSettings {
    int dimension = 3;
    Real dx = 0;
    Real h = 0;
    Real t_end = 0;
    Real output_interval = 0;
    KernelType kernel = KernelType::cubic_spline;
    KernelCorrection correction = KernelCorrection::shepard;
    Real coef_c = 10;
    Real gravity = 9.81; // |g|, m/s^2
    Real artificial_viscosity = 0.5;
    bool tensile_correction = true;
    Real xsph_epsilon = 0.5;          // 0: no XSPH
    int density_filter_interval = 30; // 0: no Shepard density filter
    Real cfl = 0.2;
    Real viscous_dt_coefficient = 0.1;
    Real neighbour_skin = default_skin_fraction; // of the support 2h
    RheologyModel rheology = RheologyModel::cross;
    RheologyParameters material;
    Real wall_viscosity = 0.2;
    Real wall_velocity_gain = 20;
    bool sphysics_depth_ramp = true;
    WallModel wall_model = WallModel::repulsive;
    DensityDiffusion density_diffusion = DensityDiffusion::none;
    Real density_diffusion_delta = 0.1;
    WallSlip wall_slip = WallSlip::none;
    Real wall_yield_stress = 0;     // tau_0i, Pa
    Real wall_slip_coefficient = 0; // eta_i, Pa s/m
    ViscousForm viscous_form = ViscousForm::stress_divergence;
    // Backward Euler for the pair-form viscous term and the wall friction, solved by
    // preconditioned conjugate gradient (solver/viscous_system.hpp, conjugate_gradient.hpp);
    // needs the pair form.
    bool implicit_viscosity = false;
    // fibre_link_solver: fibres/implicit_links.hpp; false: explicit, with its dt limit.
    bool implicit_fibre_links = true;
    Real cg_tolerance = 1e-6;    // relative residual |b - A x| / |b| of a solve
    int cg_max_iterations = 500; // a solve that has not converged by then has failed
    int cg_max_failures = 10;    // the run stops at this many failed solves
    PressureSolver pressure_solver = PressureSolver::weakly_compressible;
    // pressure_splitting = incremental: the implicit step's viscous solve sees the pressure
    // acceleration of p^n (solver/flow_solver.cpp, step_incompressible).
    bool incremental_pressure = false;
    PressureGradient pressure_gradient = PressureGradient::symmetric;
    // With the implicit pressure: dt = min(velocity_cfl h / max|v|, acceleration_cfl
    // sqrt(h / max|a|), dt_max, the moving parts' limit) (incompressible.md, step 5;
    // time/time_step.hpp).
    Real velocity_cfl = 0.4;
    Real acceleration_cfl = 0.03;
    Real dt_max = 0.005;            // s
    Real pressure_tolerance = 1e-3; // root mean square relative density error of a solve
    int pressure_max_iterations = 500;
    int pressure_max_failures = 100; // the run stops at this many unconverged pressure solves
};

// Throws InputError if viscosity_solver = implicit with viscous_form = stress_divergence
// (the implicit operator is the pair form: model.md section 6, "Note for the implicit step"),
// or wall_slip = interface with wall_model = repulsive (the repulsive wall has its own
// friction law, model.md section 4), or pressure_solver = implicit with wall_model =
// repulsive (the implicit step's boundary is the dummy wall).
// With wall_model = dummy the repulsive wall's keys (wall_viscosity, wall_velocity_gain,
// depth_ramp) are read but not used.
SolverSettings read_solver_settings(const Config& config, int dimension);

} // namespace ecc
