#include "solver/solver_settings.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace ecc {

SolverDefaults default_solver_settings(int dimension) {
    SolverDefaults d;
    d.dx = dimension == 2 ? 0.002 : 0.004;
    d.h_over_dx = dimension == 2 ? 1.3 : 1.5;
    d.wall_viscosity = dimension == 2 ? 0.55 : 0.2;
    return d;
}

void add_solver_parameters(ParameterSchema& s, const SolverDefaults& d) {
    s.real("dx", d.dx, "m", "initial particle spacing", 1e-5, 1.0)
        .real("h_over_dx", d.h_over_dx, "", "smoothing length over particle spacing", 1.0, 3.0)
        .real("t_end", d.t_end, "s", "simulated time to run", 0.0, 1e4)
        .real("output_interval", d.output_interval, "s", "simulated time between snapshots", 1e-6,
              1e4)
        .choice("kernel", d.kernel, {"cubic_spline", "wendland_c2"}, "smoothing kernel")
        .choice("kernel_correction", d.kernel_correction, {"shepard", "gradient", "none"},
                "kernel correction (model.md section 3)")
        .real("coef_c", d.coef_c, "", "speed of sound coefficient: c0 = coef_c sqrt(g H_ref)", 1.0,
              100.0)
        .real("gravity", 9.81, "m/s^2", "magnitude of gravity (downward)", 0.0, 100.0)
        .real("artificial_viscosity", d.artificial_viscosity, "", "Monaghan alpha", 0.0, 10.0)
        .boolean("tensile_correction", true, "Monaghan tensile-instability correction")
        .real("xsph_epsilon", 0.5, "", "XSPH position smoothing (0: off)", 0.0, 1.0)
        .integer("density_filter_interval", d.density_filter_interval,
                 "steps between Shepard density filters (0: off)", 0, 100000)
        .real("cfl", 0.2, "", "Courant number C_cfl", 0.01, 1.0)
        .real("viscous_dt_coefficient", 0.1, "", "alpha_2 of the viscous time-step limit", 1e-3,
              10.0)
        .real("neighbour_skin", default_skin_fraction, "",
              "cell-list skin as a fraction of the support 2h", 0.0, 1.0)
        .choice("rheology", d.rheology,
                {"cross", "bingham_papanastasiou", "herschel_bulkley", "newtonian"},
                "rheology model (model.md section 2)")
        .real("rho0", d.rho0, "kg/m^3", "reference density", 1.0, 1e5)
        .real("mu_B", d.mu_b, "Pa s", "Bingham plastic viscosity (Newtonian: the viscosity)", 0.0,
              1e6)
        .real("tau_B", d.tau_b, "Pa", "Bingham yield stress", 1e-9, 1e6)
        .real("mu0_over_muB", 1000.0, "", "Cross/Papanastasiou rest viscosity over mu_B", 1.0, 1e7)
        .real("hb_consistency", d.mu_b, "Pa s^n", "Herschel-Bulkley consistency K", 0.0, 1e6)
        .real("hb_index", 1.0, "", "Herschel-Bulkley flow index n", 0.05, 3.0)
        .real("wall_viscosity", d.wall_viscosity, "", "wall friction coefficient nu_w", 0.0, 100.0)
        .real("wall_velocity_gain", 20.0, "", "K of the wall force's eps_u", 0.0, 1000.0)
        .choice("depth_ramp", d.depth_ramp, {"sphysics", "uniform"},
                "wall force depth factor eps_z")
        .choice("viscosity_solver", d.viscosity_solver, {"explicit", "implicit"},
                "viscous term and wall friction: explicit, or backward Euler solved by CG")
        .choice(
            "viscous_form", d.viscous_form, {"stress_divergence", "pair"},
            "viscous term: two-pass stress divergence, or the Morris pair form (implicit: pair)")
        .real("cg_tolerance", 1e-6, "", "implicit viscous solve: relative residual to reach", 1e-14,
              1e-1)
        .integer("cg_max_iterations", 500, "implicit viscous solve: iteration cap", 1, 1000000)
        .integer("cg_max_failures", 10,
                 "implicit viscous solve: the run stops after this many unconverged solves", 1,
                 1000000000)
        .choice("wall_model", d.wall_model, {"repulsive", "dummy"},
                "walls: repulsive boundary particles with friction (model.md section 4), or "
                "dummy particles in layers (walls.md section 1)")
        .choice("density_diffusion", d.density_diffusion, {"none", "molteni", "fourtakas"},
                "density diffusion in the continuity equation (walls.md section 3)")
        .real("density_diffusion_delta", 0.1, "", "density diffusion coefficient delta", 0.0, 1.0)
        .choice("wall_slip", "none", {"none", "interface"},
                "dummy walls: no slip, or the interface law (walls.md section 2)")
        .real("wall_yield_stress", 20.0, "Pa",
              "interface law: tau_0i, the wall shear stress below which the material does not "
              "slip (the default an order of magnitude only: measure it)",
              0.0, 1e6)
        .real("wall_slip_coefficient", 1000.0, "Pa s/m",
              "interface law: eta_i, the slip speed is (|tau_w| - tau_0i) / eta_i (the default "
              "an order of magnitude only: measure it)",
              0.0, 1e9)
        .choice("fibre_link_solver", "implicit", {"explicit", "implicit"},
                "fibre link tension: linearised backward Euler per fibre, or explicit with the "
                "fibre-link time-step limit")
        .choice("pressure_solver", d.pressure_solver, {"weakly_compressible", "implicit"},
                "pressure: the Tait equation of state at the acoustic dt (model.md section 6), "
                "or the implicit incompressible step at the velocity dt (incompressible.md)")
        .choice("pressure_splitting", d.pressure_splitting, {"plain", "incremental"},
                "implicit pressure: the viscous solve sees no pressure (plain, first-order "
                "splitting) or the previous step's (incremental)")
        .choice("pressure_gradient", d.pressure_gradient, {"symmetric", "corrected"},
                "implicit pressure: the symmetric gradient, or the corrected one with a quarter "
                "of its absolute-pressure term and a push-out at the walls (larger dt)")
        .real("velocity_cfl", 0.4, "", "implicit pressure: dt <= velocity_cfl h / max|v|", 0.01,
              1.0)
        .real("acceleration_cfl", d.acceleration_cfl, "",
              "implicit pressure: dt <= acceleration_cfl sqrt(h / max|a|)", 0.001, 1.0)
        .real("dt_max", 0.005, "s", "implicit pressure: the largest time step", 1e-7, 1.0)
        .real("pressure_tolerance", 1e-3, "",
              "implicit pressure: root mean square relative density error a solve leaves", 1e-7,
              0.1)
        .integer("pressure_max_iterations", 500, "implicit pressure: iteration cap of a solve", 1,
                 1000000)
        .integer("pressure_max_failures", 100,
                 "implicit pressure: the run stops after this many unconverged solves", 1,
                 1000000000)
        // The run loop's (run/flow_run.cpp), for every flow case.
        .real("checkpoint_interval_min", 10.0, "min",
              "wall-clock minutes between checkpoints (checkpoint.bin); 0: only at the end", 0.0,
              1e6);
}

namespace {

template <class E>
E pick(const std::string& value, std::initializer_list<std::pair<const char*, E>> choices) {
    for (const auto& [name, e] : choices) {
        if (value == name) {
            return e;
        }
    }
    throw std::logic_error("unhandled choice " + value); // the schema admits only these
}

} // namespace

SolverSettings read_solver_settings(const Config& c, int dimension) {
    SolverSettings s;
    s.dimension = dimension;
    s.dx = c.real("dx");
    s.h = c.real("h_over_dx") * s.dx;
    s.t_end = c.real("t_end");
    s.output_interval = c.real("output_interval");
    s.kernel = pick<KernelType>(c.text("kernel"), {{"cubic_spline", KernelType::cubic_spline},
                                                   {"wendland_c2", KernelType::wendland_c2}});
    s.correction = pick<KernelCorrection>(c.text("kernel_correction"),
                                          {{"shepard", KernelCorrection::shepard},
                                           {"gradient", KernelCorrection::gradient},
                                           {"none", KernelCorrection::none}});
    s.coef_c = c.real("coef_c");
    s.gravity = c.real("gravity");
    s.artificial_viscosity = c.real("artificial_viscosity");
    s.tensile_correction = c.boolean("tensile_correction");
    s.xsph_epsilon = c.real("xsph_epsilon");
    s.density_filter_interval = static_cast<int>(c.integer("density_filter_interval"));
    s.cfl = c.real("cfl");
    s.viscous_dt_coefficient = c.real("viscous_dt_coefficient");
    s.neighbour_skin = c.real("neighbour_skin");
    s.rheology = pick<RheologyModel>(
        c.text("rheology"), {{"cross", RheologyModel::cross},
                             {"bingham_papanastasiou", RheologyModel::bingham_papanastasiou},
                             {"herschel_bulkley", RheologyModel::herschel_bulkley},
                             {"newtonian", RheologyModel::newtonian}});
    RheologyParameters& m = s.material;
    m.density = c.real("rho0");
    m.plastic_viscosity = c.real("mu_B");
    m.yield_stress = c.real("tau_B");
    m.zero_shear_viscosity = c.real("mu0_over_muB") * m.plastic_viscosity;
    m.papanastasiou_exponent = (m.zero_shear_viscosity - m.plastic_viscosity) / m.yield_stress;
    m.consistency = c.real("hb_consistency");
    m.flow_index = c.real("hb_index");
    m.power_law_cap = m.zero_shear_viscosity;
    s.wall_viscosity = c.real("wall_viscosity");
    s.wall_velocity_gain = c.real("wall_velocity_gain");
    s.sphysics_depth_ramp = c.text("depth_ramp") == "sphysics";
    s.viscous_form = pick<ViscousForm>(
        c.text("viscous_form"),
        {{"stress_divergence", ViscousForm::stress_divergence}, {"pair", ViscousForm::pair}});
    s.implicit_viscosity = c.text("viscosity_solver") == "implicit";
    if (s.implicit_viscosity && s.viscous_form != ViscousForm::pair) {
        throw InputError("viscosity_solver = implicit needs viscous_form = pair (the implicit "
                         "operator is the pair-form SPH Laplacian, model.md section 6)");
    }
    s.cg_tolerance = c.real("cg_tolerance");
    s.cg_max_iterations = static_cast<int>(c.integer("cg_max_iterations"));
    s.cg_max_failures = static_cast<int>(c.integer("cg_max_failures"));
    s.implicit_fibre_links = c.text("fibre_link_solver") == "implicit";
    s.wall_model = pick<WallModel>(
        c.text("wall_model"), {{"repulsive", WallModel::repulsive}, {"dummy", WallModel::dummy}});
    s.density_diffusion = pick<DensityDiffusion>(c.text("density_diffusion"),
                                                 {{"none", DensityDiffusion::none},
                                                  {"molteni", DensityDiffusion::molteni},
                                                  {"fourtakas", DensityDiffusion::fourtakas}});
    s.density_diffusion_delta = c.real("density_diffusion_delta");
    s.wall_slip = c.text("wall_slip") == "interface" ? WallSlip::interface : WallSlip::none;
    s.wall_yield_stress = c.real("wall_yield_stress");
    s.wall_slip_coefficient = c.real("wall_slip_coefficient");
    if (s.wall_slip == WallSlip::interface && s.wall_model != WallModel::dummy) {
        throw InputError("wall_slip = interface needs wall_model = dummy (the repulsive wall "
                         "has its own friction, wall_viscosity: model.md section 4)");
    }
    s.pressure_solver = pick<PressureSolver>(
        c.text("pressure_solver"), {{"weakly_compressible", PressureSolver::weakly_compressible},
                                    {"implicit", PressureSolver::implicit}});
    s.incremental_pressure = c.text("pressure_splitting") == "incremental";
    s.pressure_gradient = c.text("pressure_gradient") == "corrected" ? PressureGradient::corrected
                                                                     : PressureGradient::symmetric;
    s.velocity_cfl = c.real("velocity_cfl");
    s.acceleration_cfl = c.real("acceleration_cfl");
    s.dt_max = c.real("dt_max");
    s.pressure_tolerance = c.real("pressure_tolerance");
    s.pressure_max_iterations = static_cast<int>(c.integer("pressure_max_iterations"));
    s.pressure_max_failures = static_cast<int>(c.integer("pressure_max_failures"));
    if (s.pressure_solver == PressureSolver::implicit && s.wall_model != WallModel::dummy) {
        throw InputError("pressure_solver = implicit needs wall_model = dummy (the implicit "
                         "pressure's boundary is the dummy wall: incompressible.md); with "
                         "wall_model = repulsive set pressure_solver = weakly_compressible");
    }
    return s;
}

} // namespace ecc
