#include "app/scene_size.hpp"

#include <cmath>
#include <variant>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/machine_memory.hpp"

namespace ecc {

namespace {

// A scene's particles at spacing probe_dx (its fill, fibre and boundary particles), built
// and counted by the case in check mode; nothing when the case refuses that spacing
// before counting.
struct ProbeCount {
    int dimension = 0;
    double fill = 0, fibre = 0, boundary = 0;
};

ProbeCount probe_scene(const CaseDefinition& definition, const Config& config, double probe_dx,
                       int threads) {
    Config probe = config;
    RunSummary summary;
    try {
        probe.apply_assignment(fmt::format("dx={:.6g}", probe_dx));
        RunContext context{probe, {}, threads, summary};
        context.check_only = true;
        definition.run(context);
    } catch (const InputError&) { // the counts, set before the scene's checks, may be there
    }
    return {summary.dimension, static_cast<double>(summary.particles.mortar),
            static_cast<double>(summary.particles.fibre),
            static_cast<double>(summary.particles.boundary)};
}

// Scaled from probe_dx to dx: fill particles as dx^-D, fibre particles (a fibre's chain)
// as dx^-1, boundary particles (sampled on surfaces) as dx^-(D-1).
double scaled_particles(const ProbeCount& c, double probe_dx, double dx) {
    const double r = probe_dx / dx;
    return c.fill * std::pow(r, c.dimension) + c.fibre * r +
           c.boundary * std::pow(r, c.dimension - 1);
}

} // namespace

void check_scene_size(const CaseDefinition& definition, const Config& config, int threads) {
    const ParameterSpec* spec = config.schema().find("dx");
    if (spec == nullptr || spec->type != ValueType::real) {
        return;
    }
    const double dx = config.real("dx"), default_dx = std::get<double>(spec->default_value);
    const double machine = physical_memory_bytes();
    const auto needed = [](const ProbeCount& c, double particles) {
        return particles * bytes_per_particle(c.dimension);
    };
    const double coarse_dx = 4 * default_dx, fine_dx = 2 * default_dx;
    if (!(dx < fine_dx)) {
        return;
    }
    const ProbeCount coarse = probe_scene(definition, config, coarse_dx, threads);
    if (coarse.dimension == 0 ||
        needed(coarse, scaled_particles(coarse, coarse_dx, dx)) <= machine) {
        return;
    }
    const ProbeCount fine = probe_scene(definition, config, fine_dx, threads);
    const double particles = scaled_particles(fine, fine_dx, dx);
    if (fine.fill + fine.fibre + fine.boundary > coarse.fill + coarse.fibre + coarse.boundary &&
        needed(fine, particles) > machine) {
        throw InputError(fmt::format(
            "dx = {}: the scene would be about {:.3g} particles (scaled "
            "from its build at dx = {:.4g}), needing about {}; this machine "
            "has {} (raise dx)",
            dx, particles, fine_dx, format_bytes(needed(fine, particles)), format_bytes(machine)));
    }
}

} // namespace ecc
