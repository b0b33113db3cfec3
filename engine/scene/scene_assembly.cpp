#include "scene/scene_assembly.hpp"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include "boundary/dummy_sampling.hpp"
#include "core/error.hpp"
#include "fibres/mortar_displacement.hpp"
#include "scene/lattice_fill.hpp"

namespace ecc {

namespace {

// Where a part's particles are at the end of its motion, relative to where they start.
Vec3 final_offset(const MotionSchedule& motion) {
    return motion.end_time() == never ? Vec3{} : motion.offset(motion.end_time());
}

} // namespace

template <int D>
FlowScene<D> assemble_flow_scene(const SceneGeometry<D>& geometry, const SolverSettings& s,
                                 const std::optional<FibreParameters>& fibres, std::uint64_t seed) {
    FlowScene<D> scene;
    std::array<Real, D> lower = geometry.fill.lower, upper = geometry.fill.upper;
    const int layers = dummy_layer_count(s.h, s.dx);
    for (const PartSamples& part : geometry.parts) {
        const auto id = static_cast<PartId>(scene.parts.size());
        scene.parts.push_back({part.name, part.motion, part.seen_from_every_side});
        std::vector<BoundarySample> samples = part.samples;
        if (s.wall_model == WallModel::dummy) {
            samples =
                part.dummies ? part.dummies(layers) : dummy_layers(part.samples, s.dx, layers);
        }
        scene.walls.add(samples, id);
        const Vec3 moved = final_offset(part.motion);
        for (const BoundarySample& b : samples) {
            for (int d = 0; d < D; ++d) {
                const Real start = b.position[d], end = b.position[d] + moved[d];
                lower[d] = std::min({lower[d], start, end});
                upper[d] = std::max({upper[d], start, end});
            }
        }
    }
    const Real margin = 4 * s.h;
    for (int d = 0; d < D; ++d) {
        scene.lower[d] = lower[d] - margin;
        scene.upper[d] = upper[d] + margin;
    }
    scene.body_force.fill(0);
    scene.body_force[D - 1] = -s.gravity;
    scene.fill_bottom = geometry.fill_bottom;
    scene.fill_height = geometry.fill_top - geometry.fill_bottom;

    const auto eos = TaitEquationOfState::from_fill_height(s.material.density, s.coef_c, s.gravity,
                                                           scene.fill_height);
    for (int d = 0; d < D; ++d) { // a container narrower than a few spacings at this dx
        if (!(geometry.fill.upper[d] > geometry.fill.lower[d])) {
            throw InputError(fmt::format("dx = {}: the fill region holds no lattice cell at this "
                                         "spacing (lower dx)",
                                         s.dx));
        }
    }
    add_lattice_fill<D>(scene.fluid, geometry.fill.lower, geometry.fill.upper, s.dx,
                        geometry.fill_top, eos, s.gravity, geometry.fill.inside);
    if (fibres) {
        FibreFill<D> fill;
        fill.region = geometry.fill;
        fill.dx = s.dx;
        fill.reference_density = s.material.density;
        const Real top = geometry.fill_top, g = s.gravity;
        fill.density = [eos, top, g](Real z) { return eos.hydrostatic_density(top - z, g); };
        fill.seed = seed;
        const GeneratedFibres added = add_fibres<D>(scene.fluid, *fibres, fill);
        if (added.fibres > 0) {
            scene.fibres = *fibres;
        }
        if (fibres->mass == FibreMass::displaced_mortar) {
            displace_nearest_mortar<D>(scene.fluid, added.first_particle, s.dx);
        }
    }
    return scene;
}

template FlowScene<2> assemble_flow_scene<2>(const SceneGeometry<2>&, const SolverSettings&,
                                             const std::optional<FibreParameters>&, std::uint64_t);
template FlowScene<3> assemble_flow_scene<3>(const SceneGeometry<3>&, const SolverSettings&,
                                             const std::optional<FibreParameters>&, std::uint64_t);

} // namespace ecc
