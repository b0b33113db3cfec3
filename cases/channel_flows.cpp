// poiseuille-2d, bingham-poiseuille-2d, couette-2d: flows between two plates, periodic
// along x (verification of the viscous term, the rheology, the strain-rate pass and the
// wall friction; model.md sections 2-4). Each runs to its steady state and compares the
// row-averaged velocity profile u(z) with the exact one, the plates at z = 0 and z = H:
//   poiseuille-2d          Newtonian, driven by a body force g_x:
//                            u = g_x/(2 nu) z (H - z)
//   bingham-poiseuille-2d  Cross model, mu_0 = 1000 mu_B (model.md section 2), against the
//                          Bingham solution: with y = |z - H/2|, y0 = tau_B/(rho g_x) the plug
//                          half-width, u = rho g_x/(2 mu_B) (H^2/4 - y^2) - tau_B/mu_B (H/2 - y)
//                          for y >= y0, and u(y0) in the plug
//   couette-2d             Newtonian, the top plate sliding at U: u = U z / H, shear rate U/H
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
// Indices: profile_error_l2 (|| u - u_exact || / || u_exact || over the rows), and
// poiseuille: u_max_m_s, u_max_exact_m_s, and the least-squares fit u = slip + b z (H - z)
// over the particles: curvature_error |b - g_x/(2 nu)| / (g_x/(2 nu)) (the bulk viscous
// term) and wall_slip_m_s (the wall model); bingham: plug_half_width_m (where the rows'
// shear rate crosses the Cross law's yield shear rate tau_B / sqrt(mu_0 mu_B), at which
// its stress equals tau_B), plug_half_width_exact_m, plug_half_width_error; couette:
// shear_rate_1_s (mean over the rows more than 2h from the plates), shear_rate_error.
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>

#include "app/case_registry.hpp"
#include "measure/channel_profile.hpp"
#include "scene/periodic_channel.hpp"
#include "solver/flow_run.hpp"

namespace ecc {
namespace {

enum class Channel { poiseuille, bingham, couette };

ParameterSchema channel_parameters(Channel kind) {
    SolverDefaults d = default_solver_settings(2);
    d.dx = 0.001;
    d.h_over_dx = 1.3;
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
    const Real height = 0.02;
    d.t_end = 8 * height * height / (std::numbers::pi * std::numbers::pi * d.mu_b / d.rho0);
    ParameterSchema s;
    add_solver_parameters(s, d);
    s.real("channel_height", height, "m", "H: gap between the plates", 1e-4, 10.0)
        .real("channel_length", 0.016, "m", "L: the period along x (at least 3 (2h + skin))", 1e-4,
              10.0);
    if (kind == Channel::couette) {
        s.real("plate_speed", 0.05, "m/s", "U: velocity of the top plate along x", 1e-6, 100.0);
    } else {
        s.real("driving_acceleration", 1.0, "m/s^2", "g_x: body force driving the flow along x",
               1e-6, 1000.0);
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

// The exact steady profile u(z) (the header's formulas).
std::function<Real(Real)> exact_profile(Channel kind, const ChannelCase& ch,
                                        const SolverSettings& s) {
    const Real rho = s.material.density, mu = s.material.plastic_viscosity, H = ch.height;
    switch (kind) {
    case Channel::poiseuille:
        return [=](Real z) { return ch.acceleration * rho / (2 * mu) * z * (H - z); };
    case Channel::couette:
        return [=](Real z) { return ch.speed * z / H; };
    case Channel::bingham: {
        const Real tau = s.material.yield_stress, g = ch.acceleration;
        const Real y0 = std::min(tau / (rho * g), H / 2);
        return [=](Real z) {
            const Real y = std::max(std::abs(z - H / 2), y0);
            return rho * g / (2 * mu) * (H * H / 4 - y * y) - tau / mu * (H / 2 - y);
        };
    }
    }
    return {};
}

// The height where the rows' shear rate first rises above `yield_rate`, going from the
// centre towards the bottom plate (linear interpolation between rows); nullopt if never.
std::optional<Real> yield_height(const ChannelProfile& profile, Real centre, Real yield_rate) {
    std::optional<Real> found;
    for (std::size_t j = 1; j < profile.z.size(); ++j) {
        const Real lo = profile.shear_rate[j - 1], hi = profile.shear_rate[j];
        if (profile.z[j] <= centre && lo >= yield_rate && hi < yield_rate) {
            found = profile.z[j - 1] +
                    (profile.z[j] - profile.z[j - 1]) * (lo - yield_rate) / (lo - hi);
        }
    }
    return found;
}

void run_channel(RunContext& context, Channel kind) {
    const Config& config = context.config;
    const SolverSettings s = read_solver_settings(config, 2);
    const ChannelCase ch = read_channel(config, kind);
    ChannelGeometry geometry;
    geometry.length = config.real("channel_length");
    geometry.height = ch.height;
    geometry.dx = s.dx;
    geometry.top_speed = ch.speed;
    const auto eos =
        TaitEquationOfState::from_fill_height(s.material.density, s.coef_c, s.gravity, ch.height);
    FlowScene<2> scene = periodic_channel_2d(geometry, eos, s.h);
    scene.body_force = {ch.acceleration, 0};

    const auto exact = exact_profile(kind, ch, s);
    const auto profile_of = [=](const FlowSolver<2>& solver) {
        return channel_profile(solver.fluid(), solver.fields().shear_rate, s.dx, ch.height);
    };
    FlowMeasurements<2> m;
    m.columns = {"profile_error_l2", "u_centre_m_s"};
    m.sample = [=](const FlowSolver<2>& solver) {
        const ChannelProfile p = profile_of(solver);
        return std::vector<Real>{relative_l2_error(p, exact), p.u[p.u.size() / 2]};
    };
    m.finish = [=](const FlowSolver<2>& solver, RunSummary& summary) {
        const ChannelProfile p = profile_of(solver);
        summary.indices["profile_error_l2"] = relative_l2_error(p, exact);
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
            const auto edge = yield_height(p, ch.height / 2, yield_rate);
            const Real half_width = edge ? ch.height / 2 - *edge : 0;
            summary.indices["plug_half_width_m"] = half_width;
            summary.indices["plug_half_width_exact_m"] = y0;
            summary.indices["plug_half_width_error"] = std::abs(half_width - y0) / y0;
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
    run_flow<2>(context, std::move(scene), s, m);
}

const RegisterCase poiseuille{{
    .name = "poiseuille-2d",
    .description = "Verification: Newtonian flow between plates, driven by a body force",
    .parameters = [] { return channel_parameters(Channel::poiseuille); },
    .run = [](RunContext& c) { run_channel(c, Channel::poiseuille); },
}};

const RegisterCase bingham_poiseuille{{
    .name = "bingham-poiseuille-2d",
    .description = "Verification: Cross-model (mu_0 = 1000 mu_B) flow between plates",
    .parameters = [] { return channel_parameters(Channel::bingham); },
    .run = [](RunContext& c) { run_channel(c, Channel::bingham); },
}};

const RegisterCase couette{{
    .name = "couette-2d",
    .description = "Verification: simple shear between a fixed and a sliding plate",
    .parameters = [] { return channel_parameters(Channel::couette); },
    .run = [](RunContext& c) { run_channel(c, Channel::couette); },
}};

} // namespace
} // namespace ecc
