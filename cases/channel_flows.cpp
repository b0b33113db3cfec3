// poiseuille-2d, poiseuille-3d, bingham-poiseuille-2d, couette-2d: flows between two plates,
// periodic along x (3D: and y), verification of the viscous term, the rheology, the
// strain-rate pass and the walls (model.md sections 2-4, walls.md). Each runs to its steady
// state and compares the row-averaged velocity profile u(z) with the exact one, the plates
// at z = 0 and z = H:
//   poiseuille-2d          Newtonian, driven by a body force g_x:
//                            u = g_x/(2 nu) z (H - z)
//   bingham-poiseuille-2d  Cross model, mu_0 = 1000 mu_B (model.md section 2), against the
//                          Bingham solution: with y = |z - H/2|, y0 = tau_B/(rho g_x) the plug
//                          half-width, u = rho g_x/(2 mu_B) (H^2/4 - y^2) - tau_B/mu_B (H/2 - y)
//                          for y >= y0, and u(y0) in the plug
//   couette-2d             Newtonian, the top plate sliding at U: u = U z / H, shear rate U/H
//
// With wall_slip = interface (dummy walls, walls.md section 2) each exact profile slips at
// the plates: the body-force channels by u_s = max(0, tau_w - tau_0i) / eta_i with
// tau_w = rho g_x H / 2 (the force balance), added to the whole profile; Couette by
// u_s = max(0, mu U / H - tau_0i) / (eta_i + 2 mu / H) at each plate, the profile
// u_s + (U - 2 u_s) z / H.
//
// The problems are scale-free; the defaults are chosen for speed (H = 20 dx, a few
// thousand steps): a viscous liquid (nu = 1e-3 m^2/s), Reynolds number ~1, no
// artificial viscosity (it would add alpha h c / 8 ~ 3 % to nu in shear), the gradient
// kernel correction (exact velocity gradients of linear fields), the plain depth factor
// (there is no gravity across the channel), and the wall friction nu_w = 2 mu / rho: the
// value at which one wall particle drags like a fluid particle of the same viscosity in
// the Morris (1997) pair form, 2 nu (r . grad W)/(r^2 + 0.01 h^2) v_ab V_b, which the
// friction term of model.md section 4 has with nu_w in place of 2 nu. t_end is eight times the
// slowest decay time H^2/(pi^2 nu) of the start-up, so the transient has decayed to e^-8 ~ 3e-4.
//
// bingham-poiseuille-2d departs from these defaults in three keys, each found necessary:
// - wall_viscosity = 2 mu_w / rho with mu_w the Cross law's viscosity at the wall, where the
//   shear stress is rho g_x H / 2 by the force balance (mu_w = 2.0 mu_B at the defaults):
//   the same rule as above with the viscosity the fluid has at the wall. The friction is a
//   linear drag and the stress it must carry is fixed, so with 2 mu_B / rho the first row
//   runs at the Newtonian wall speed (6.3e-3 against the Cross law's 2.6e-3 m/s).
// - coef_c = 20: the repulsive wall's strength A = 0.01 c^2/(beta^2 h) = g H_ref / h does
//   not depend on coef_c and nothing presses the fluid onto the plates, so the fluid
//   compresses until its pressure holds the wall force, by ~1/coef_c^2: at coef_c = 4 by
//   5-6 %, the first row standing 1.0 mm off the plate instead of 0.5 mm (twice the
//   Bingham velocities); at 20 by 0.4 %, the rows where they started.
// - density_filter_interval = 0: the Shepard filter runs every so many steps, so the
//   explicit viscous step (25-100 times more steps, its limit set by the plug's viscosity)
//   filters that much more often per second than the implicit one, and with it the two
//   steady profiles differ by 30 % (L2) at H = 10 dx; it also walks the second row of
//   particles off its lattice height (1.5 -> 1.68 mm at t_end). Without it they agree to
//   1e-5 and the rows stay put.
// Its profile is not quite steady at t_end: as the rows slide past each other the lattice
// neighbourhoods cycle (a row offset of dx every ~0.5 s), and the profile with them
// (profile_error_l2 between 0.107 and 0.146 over t = 0.3-1 s at H = 20 dx).
//
// Indices: profile_error_l2 (|| u - u_exact || / || u_exact || over the rows),
// wall_slip_exact_m_s (u_s of the exact profile, 0 without slip), and
// poiseuille: u_max_m_s, u_max_exact_m_s, and the least-squares fit u = slip + b z (H - z)
// over the particles: curvature_error |b - g_x/(2 nu)| / (g_x/(2 nu)) (the bulk viscous
// term) and wall_slip_m_s (the wall model); bingham: plug_half_width_m (where the shear
// rate between neighbouring rows crosses the Cross law's yield shear rate
// tau_B / sqrt(mu_0 mu_B), at which its stress equals tau_B: measure/channel_profile.hpp),
// plug_half_width_exact_m, plug_half_width_error, u_centre_m_s, u_centre_exact_m_s and
// profile_error_l2_cross (against the Cross law's own exact profile,
// measure/cross_channel_solution.hpp); couette: shear_rate_1_s (mean over the rows more
// than 2h from the plates), shear_rate_error. Every channel case writes its final profile
// to profile.csv (z_m, u_m_s, u_exact_m_s, shear_rate_1_s: the rows of the indices).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>

#include "app/case_registry.hpp"
#include "boundary/dummy_sampling.hpp"
#include "core/error.hpp"
#include "io/csv_table.hpp"
#include "measure/channel_profile.hpp"
#include "measure/cross_channel_solution.hpp"
#include "run/flow_run.hpp"
#include "scene/periodic_channel.hpp"

namespace ecc {
namespace {

enum class Channel { poiseuille, bingham, couette };

// The Cross channel of the defaults `d`, with mu_0 = 1000 mu_B (the mu0_over_muB default of
// solver/solver_settings.cpp, which SolverDefaults does not carry).
CrossChannel cross_channel_defaults(const SolverDefaults& d, Real acceleration, Real height) {
    return {.density = d.rho0,
            .plastic_viscosity = d.mu_b,
            .yield_stress = d.tau_b,
            .zero_shear_viscosity = 1000 * d.mu_b,
            .acceleration = acceleration,
            .height = height};
}

ParameterSchema channel_parameters(Channel kind, int dimension) {
    SolverDefaults d = default_solver_settings(dimension);
    d.dx = 0.001;
    d.h_over_dx = dimension == 2 ? 1.3 : 1.5;
    d.output_interval = 0.02;
    d.rheology = kind == Channel::bingham ? "cross" : "newtonian";
    d.rho0 = 1000;
    d.mu_b = 1.0;
    d.tau_b = 5.0; // bingham: y0 = tau_B / (rho g_x) = H / 4
    d.wall_viscosity = 2 * d.mu_b / d.rho0;
    d.kernel_correction = "gradient";
    d.artificial_viscosity = 0;
    d.coef_c = 4;
    d.depth_ramp = "uniform";
    const Real height = 0.02, acceleration = 1.0;
    if (kind == Channel::bingham) {
        const CrossChannel cross = cross_channel_defaults(d, acceleration, height);
        const Real wall_stress = cross.density * acceleration * height / 2;
        const Real wall_viscosity = wall_stress / cross_shear_rate(cross, wall_stress);
        d.wall_viscosity = 2 * wall_viscosity / d.rho0;
        d.coef_c = 20;
        d.density_filter_interval = 0;
    }
    d.t_end = 8 * height * height / (std::numbers::pi * std::numbers::pi * d.mu_b / d.rho0);
    ParameterSchema s;
    add_solver_parameters(s, d);
    s.real("channel_height", height, "m", "H: gap between the plates", 1e-4, 10.0)
        .real("channel_length", 0.016, "m", "L: the period along x (at least 3 (2h + skin))", 1e-4,
              10.0);
    if (dimension == 3) {
        s.real("channel_width", 0.012, "m", "W: the period along y (at least 3 (2h + skin))", 1e-4,
               10.0);
    }
    if (kind == Channel::couette) {
        s.real("plate_speed", 0.05, "m/s", "U: velocity of the top plate along x", 1e-6, 100.0);
    } else {
        s.real("driving_acceleration", acceleration, "m/s^2",
               "g_x: body force driving the flow along x", 1e-6, 1000.0);
    }
    return s;
}

struct ChannelCase {
    Real height = 0;
    Real speed = 0;        // couette: U
    Real acceleration = 0; // poiseuille, bingham: g_x
};

ChannelCase read_channel(const Config& c, Channel kind) {
    ChannelCase ch;
    ch.height = c.real("channel_height");
    if (kind == Channel::couette) {
        ch.speed = c.real("plate_speed");
    } else {
        ch.acceleration = c.real("driving_acceleration");
    }
    return ch;
}

// The slip u_s of the exact profile at each plate (the header's formulas; 0 without slip).
Real exact_wall_slip(Channel kind, const ChannelCase& ch, const SolverSettings& s) {
    if (s.wall_slip != WallSlip::interface) {
        return 0;
    }
    const Real rho = s.material.density, mu = s.material.plastic_viscosity, H = ch.height;
    const Real tau0 = s.wall_yield_stress, eta = s.wall_slip_coefficient;
    if (kind == Channel::couette) {
        return std::max(Real(0), mu * ch.speed / H - tau0) / (eta + 2 * mu / H);
    }
    const Real wall_stress = rho * ch.acceleration * H / 2;
    if (wall_stress <= tau0) {
        return 0;
    }
    if (!(eta > 0)) {
        throw InputError("wall_slip_coefficient = 0 with wall_yield_stress below the wall "
                         "stress rho g_x H / 2: free slip, the channel has no steady state");
    }
    return (wall_stress - tau0) / eta;
}

// The exact steady profile u(z) (the header's formulas).
std::function<Real(Real)> exact_profile(Channel kind, const ChannelCase& ch,
                                        const SolverSettings& s) {
    const Real rho = s.material.density, mu = s.material.plastic_viscosity, H = ch.height;
    const Real u_s = exact_wall_slip(kind, ch, s);
    switch (kind) {
    case Channel::poiseuille:
        return [=](Real z) { return u_s + ch.acceleration * rho / (2 * mu) * z * (H - z); };
    case Channel::couette:
        return [=](Real z) { return u_s + (ch.speed - 2 * u_s) * z / H; };
    case Channel::bingham: {
        const Real tau = s.material.yield_stress, g = ch.acceleration;
        const Real y0 = std::min(tau / (rho * g), H / 2);
        return [=](Real z) {
            const Real y = std::max(std::abs(z - H / 2), y0);
            return u_s + rho * g / (2 * mu) * (H * H / 4 - y * y) - tau / mu * (H / 2 - y);
        };
    }
    }
    return {};
}

template <int D>
void run_channel(RunContext& context, Channel kind) {
    const Config& config = context.config;
    const SolverSettings s = read_solver_settings(config, D);
    const ChannelCase ch = read_channel(config, kind);
    ChannelGeometry geometry;
    geometry.length = config.real("channel_length");
    if constexpr (D == 3) {
        geometry.width = config.real("channel_width");
    }
    geometry.height = ch.height;
    geometry.dx = s.dx;
    geometry.top_speed = ch.speed;
    const auto eos =
        TaitEquationOfState::from_fill_height(s.material.density, s.coef_c, s.gravity, ch.height);
    const int layers = s.wall_model == WallModel::dummy ? dummy_layer_count(s.h, s.dx) : 0;
    FlowScene<D> scene = periodic_channel<D>(geometry, eos, s.h, layers);
    scene.body_force.fill(0);
    scene.body_force[0] = ch.acceleration;

    const auto exact = exact_profile(kind, ch, s);
    const auto profile_of = [=](const FlowSolver<D>& solver) {
        return channel_profile(solver.fluid(), solver.fields().shear_rate, s.dx, ch.height);
    };
    FlowMeasurements<D> m;
    m.columns = {"profile_error_l2", "u_centre_m_s"};
    m.sample = [=](const FlowSolver<D>& solver) {
        const ChannelProfile p = profile_of(solver);
        return std::vector<Real>{relative_l2_error(p, exact), p.u[p.u.size() / 2]};
    };
    const std::filesystem::path out_dir = context.out_dir;
    m.finish = [=](const FlowSolver<D>& solver, RunSummary& summary) {
        const ChannelProfile p = profile_of(solver);
        summary.indices["profile_error_l2"] = relative_l2_error(p, exact);
        summary.indices["wall_slip_exact_m_s"] = exact_wall_slip(kind, ch, s);
        CsvTable table({"z_m", "u_m_s", "u_exact_m_s", "shear_rate_1_s"});
        for (std::size_t j = 0; j < p.z.size(); ++j) {
            table.add_row({p.z[j], p.u[j], exact(p.z[j]), p.shear_rate[j]});
        }
        table.write(out_dir / "profile.csv");
        if (kind == Channel::poiseuille) {
            summary.indices["u_max_m_s"] = *std::max_element(p.u.begin(), p.u.end());
            summary.indices["u_max_exact_m_s"] = exact(ch.height / 2);
            const ParabolaFit fit = parabola_fit(solver.fluid(), ch.height);
            const Real curvature =
                ch.acceleration * s.material.density / (2 * s.material.plastic_viscosity);
            summary.indices["curvature_error"] = std::abs(fit.curvature - curvature) / curvature;
            summary.indices["wall_slip_m_s"] = fit.slip;
        } else if (kind == Channel::bingham) {
            const Real y0 = s.material.yield_stress / (s.material.density * ch.acceleration);
            const Real yield_rate =
                s.material.yield_stress /
                std::sqrt(s.material.zero_shear_viscosity * s.material.plastic_viscosity);
            const Real half_width = plug_half_width(p, ch.height, yield_rate).value_or(0);
            summary.indices["plug_half_width_m"] = half_width;
            summary.indices["plug_half_width_exact_m"] = y0;
            summary.indices["plug_half_width_error"] = std::abs(half_width - y0) / y0;
            summary.indices["u_centre_m_s"] = p.u[p.u.size() / 2];
            summary.indices["u_centre_exact_m_s"] = exact(ch.height / 2);
            const CrossChannel cross{.density = s.material.density,
                                     .plastic_viscosity = s.material.plastic_viscosity,
                                     .yield_stress = s.material.yield_stress,
                                     .zero_shear_viscosity = s.material.zero_shear_viscosity,
                                     .acceleration = ch.acceleration,
                                     .height = ch.height};
            summary.indices["profile_error_l2_cross"] =
                relative_l2_error(p, [&](Real z) { return cross_channel_velocity(cross, z); });
        } else {
            Real sum = 0;
            int rows = 0;
            for (std::size_t j = 0; j < p.z.size(); ++j) {
                if (p.z[j] > 2 * s.h && p.z[j] < ch.height - 2 * s.h) {
                    sum += p.shear_rate[j];
                    ++rows;
                }
            }
            const Real imposed = ch.speed / ch.height;
            const Real measured = rows > 0 ? sum / rows : 0;
            summary.indices["shear_rate_1_s"] = measured;
            summary.indices["shear_rate_error"] = std::abs(measured - imposed) / imposed;
        }
    };
    run_flow<D>(context, std::move(scene), s, m);
}

const RegisterCase poiseuille{{
    .name = "poiseuille-2d",
    .description = "Verification: Newtonian flow between plates, driven by a body force",
    .parameters = [] { return channel_parameters(Channel::poiseuille, 2); },
    .run = [](RunContext& c) { run_channel<2>(c, Channel::poiseuille); },
}};

const RegisterCase poiseuille_3d{{
    .name = "poiseuille-3d",
    .description = "Verification: Newtonian flow between plates, periodic in x and y",
    .parameters = [] { return channel_parameters(Channel::poiseuille, 3); },
    .run = [](RunContext& c) { run_channel<3>(c, Channel::poiseuille); },
}};

const RegisterCase bingham_poiseuille{{
    .name = "bingham-poiseuille-2d",
    .description = "Verification: Cross-model (mu_0 = 1000 mu_B) flow between plates",
    .parameters = [] { return channel_parameters(Channel::bingham, 2); },
    .run = [](RunContext& c) { run_channel<2>(c, Channel::bingham); },
}};

const RegisterCase couette{{
    .name = "couette-2d",
    .description = "Verification: simple shear between a fixed and a sliding plate",
    .parameters = [] { return channel_parameters(Channel::couette, 2); },
    .run = [](RunContext& c) { run_channel<2>(c, Channel::couette); },
}};

} // namespace
} // namespace ecc
