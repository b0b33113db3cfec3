// The scenes of the workability tests and castings (cases.md), built at their default
// resolution without running: their mortar and fibre counts against the source study's
// figures, their parts, and their walls' orientation (every normal points into the fill,
// so no particle starts on the wrong side of a wall).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "cases/case_scenes.hpp"
#include "config/config.hpp"
#include "io/run_summary.hpp"
#include "solver/solver_settings.hpp"

namespace ecc {
namespace {

Config default_config(const std::string& name) {
    const CaseDefinition* definition = CaseRegistry::instance().find(name);
    EXPECT_NE(definition, nullptr) << name;
    return Config(name, definition->parameters());
}

AnyFlowScene build(const Config& config) {
    const SceneBuilder* builder = find_case_scene(config.case_name());
    EXPECT_NE(builder, nullptr) << config.case_name();
    return (*builder)(config);
}

struct Counts {
    std::uint64_t mortar = 0, fibre_particles = 0, fibres = 0, boundary = 0;
    double mortar_volume = 0, fibre_volume = 0; // the sums of m / rho [m^D]
};

template <int D>
Counts counts_of(const FlowScene<D>& scene) {
    Counts c;
    for (std::size_t a = 0; a < scene.fluid.size(); ++a) {
        const double volume = scene.fluid.mass[a] / scene.fluid.rho[a];
        (scene.fluid.kind[a] == Kind::fibre ? c.fibre_volume : c.mortar_volume) += volume;
    }
    const ParticleCounts p = count_particles(scene.fluid);
    c.mortar = p.mortar;
    c.fibre_particles = p.fibre;
    c.fibres = p.fibres;
    c.boundary = scene.walls.size();
    return c;
}

// The source study's figures (cases.md); nullopt where it has none.
struct SourceFigures {
    std::optional<double> mortar, fibres, boundary;
};

// The slump cones beyond the source study: their mortar count is the volume their fill
// rule (scene/slump_cone.hpp) gives, the frustum with its radii dx/2 smaller, over dx^3;
// the fibres are round(V_f x mortar).
double cone_fill_count(double top, double bottom, double height, double dx) {
    const double r = top / 2 - dx / 2, R = bottom / 2 - dx / 2;
    return std::numbers::pi * height / 3 * (R * R + R * r + r * r) / (dx * dx * dx);
}

const std::map<std::string, SourceFigures>& source_figures() {
    static const std::map<std::string, SourceFigures> figures = {
        {"slump-mini-2d", {1.2e3, 30, {}}},
        {"slump-2d", {10.8e3, 210, {}}},
        {"slump-mini", {cone_fill_count(0.07, 0.1, 0.06, 0.002), {}, {}}},
        {"slump", {cone_fill_count(0.1, 0.2, 0.3, 0.004), {}, {}}},
        {"vfunnel", {16.3e3, 326, 12.2e3}},
        {"ubox", {64.8e3, 1296, 19.5e3}},
        {"ubox-nobars", {64.8e3, 1296, {}}},
        {"beam", {29.8e3, 596, {}}},
        {"beam-t30", {18.2e3, 364, {}}},
        {"beam-t50", {29.8e3, 596, {}}},
        {"beam-t100", {59.1e3, 1181, {}}},
        {"slab-2d", {48.1e3, 400, {}}},
    };
    return figures;
}

TEST(CaseScenes, EveryWorkabilityCaseHasAScene) {
    for (const auto& [name, figures] : source_figures()) {
        EXPECT_NE(find_case_scene(name), nullptr) << name;
    }
    EXPECT_EQ(case_scene_names().size(), source_figures().size());
}

TEST(CaseScenes, CountsAtDefaultResolutionMatchTheSource) {
    std::printf("%-14s %8s %8s %7s %7s %9s %9s %9s\n", "case", "mortar", "source", "fibres",
                "source", "fibre_pt", "boundary", "source");
    for (const auto& [name, source] : source_figures()) {
        const Config config = default_config(name);
        const Counts c =
            std::visit([](const auto& scene) { return counts_of(scene); }, build(config));
        std::printf("%-14s %8llu %8.0f %7llu %7.0f %9llu %9llu %9s\n", name.c_str(),
                    static_cast<unsigned long long>(c.mortar), source.mortar.value_or(0),
                    static_cast<unsigned long long>(c.fibres), source.fibres.value_or(0),
                    static_cast<unsigned long long>(c.fibre_particles),
                    static_cast<unsigned long long>(c.boundary),
                    source.boundary ? std::to_string(static_cast<int>(*source.boundary)).c_str()
                                    : "-");
        ASSERT_TRUE(source.mortar);
        EXPECT_NEAR(c.mortar, *source.mortar, 0.05 * *source.mortar) << name;
        // 7 particles per fibre (cases.md), and 3D counts round(V_f x mortar), V_f = 2 %.
        EXPECT_EQ(c.fibre_particles, 7 * c.fibres) << name;
        const double expected_fibres =
            source.fibres ? *source.fibres : std::round(0.02 * static_cast<double>(c.mortar));
        EXPECT_NEAR(c.fibres, expected_fibres, 0.05 * expected_fibres) << name;
        // The fill is the test's fill (issue 37 item 2): the fibre particles carry their
        // own volume (fibre_mass = own_volume), 0.3 % of the mortar's in 2D (a fibre's
        // area in the plane) and ~5e-6 in 3D, where at a mortar particle's mass they
        // would add 14-18 %.
        EXPECT_LT(c.fibre_volume, 0.01 * c.mortar_volume) << name;
    }
}

template <int D>
std::vector<std::string> part_names(const FlowScene<D>& scene) {
    std::vector<std::string> names;
    for (const BoundaryPart& p : scene.parts) {
        names.push_back(p.name);
    }
    return names;
}

template <int D>
const BoundaryPart& part(const FlowScene<D>& scene, const std::string& name) {
    for (const BoundaryPart& p : scene.parts) {
        if (p.name == name) {
            return p;
        }
    }
    throw std::out_of_range("no part " + name);
}

TEST(CaseScenes, PartsAreNamedAndMoveAsTheTestsDo) {
    using Names = std::vector<std::string>;
    const std::map<std::string, Names> expected = {
        {"slump-mini-2d", {"plate", "cone"}},
        {"slump", {"plate", "cone"}},
        {"vfunnel", {"funnel", "lid", "container"}},
        {"ubox", {"box", "partition", "gate", "bars"}},
        {"ubox-nobars", {"box", "partition", "gate"}},
        {"beam", {"mould", "funnel", "lid"}},
        {"slab-2d", {"mould", "funnel", "lid"}},
    };
    for (const auto& [name, parts] : expected) {
        std::visit(
            [&](const auto& scene) {
                EXPECT_EQ(part_names(scene), parts) << name;
                for (const BoundaryPart& p : scene.parts) {
                    if (p.name == "cone") { // lifted at 0.1 m/s from t = 0
                        const Vec3 v = p.motion.velocity(0);
                        EXPECT_DOUBLE_EQ(v[scene.walls.dimension() - 1], 0.1) << name;
                        EXPECT_TRUE(p.motion.active(0));
                    } else if (p.name == "lid" || p.name == "gate") { // removed at t = 0
                        EXPECT_FALSE(p.motion.active(0)) << name << " " << p.name;
                    } else {
                        EXPECT_TRUE(p.motion.active(1e3)) << name << " " << p.name;
                        EXPECT_EQ(p.motion.velocity(0), (Vec3{0, 0, 0})) << name;
                    }
                }
            },
            build(default_config(name)));
    }
}

TEST(CaseScenes, ALidOrGateGivenASpeedIsMovedAwayThenRemoved) {
    Config funnel = default_config("vfunnel");
    funnel.apply_assignment("lid_speed=0.5");
    const auto scene = std::get<FlowScene<3>>(build(funnel));
    const MotionSchedule& lid = part(scene, "lid").motion;
    EXPECT_TRUE(lid.active(0));
    EXPECT_LT(lid.velocity(0)[2], 0); // down, away from the fill
    EXPECT_FALSE(lid.active(1.0));

    Config ubox = default_config("ubox");
    ubox.apply_assignment("gate_speed=0.2");
    const auto gated = std::get<FlowScene<3>>(build(ubox));
    const MotionSchedule& gate = part(gated, "gate").motion;
    EXPECT_DOUBLE_EQ(gate.velocity(0)[2], 0.2);          // lifted
    EXPECT_NEAR(gate.removal_time(), 0.19 / 0.2, 1e-12); // by the opening's height
}

// The V-funnel's dummies fill the wedge behind both a face (y = +-depth / 2) and an
// outlet wall (x = +-width / 2), as a box's fill its corners: every point of the wedge
// within the layers' depth has a dummy within dx (measured: 0.45 dx at most). The faces'
// layers alone, extruded along y inside the funnel's outline, left it empty (a point of
// it 2.3 dx from the nearest dummy), and runs with the interface law stopped on particles
// pressed into it (perf/validation/vfunnel-dummy-walls).
TEST(CaseScenes, TheVFunnelsDummiesFillTheCornersBehindItsFacesAndWalls) {
    const Config config = default_config("vfunnel");
    const auto scene = std::get<FlowScene<3>>(build(config));
    const Real dx = config.real("dx");
    const Real wo = config.real("funnel_outlet_width") / 2, yd = config.real("funnel_depth") / 2;
    const Real z = config.real("container_height") + config.real("container_rim_gap") +
                   config.real("funnel_outlet_height") / 2;
    const BoundaryParticles& walls = scene.walls;
    Real farthest = 0; // over the wedge's points, the distance to their nearest dummy
    for (const Real sx : {-1.0, 1.0}) {
        for (const Real sy : {-1.0, 1.0}) {
            for (Real u = 0.25 * dx; u < 2.5 * dx; u += 0.5 * dx) {
                for (Real v = 0.25 * dx; v < 2.5 * dx; v += 0.5 * dx) {
                    const std::array<Real, 3> point{sx * (wo + u), sy * (yd + v), z};
                    Real nearest2 = std::numeric_limits<Real>::max();
                    for (std::size_t k = 0; k < walls.size(); ++k) {
                        Real r2 = 0;
                        for (int d = 0; d < 3; ++d) {
                            r2 += (walls.x[d][k] - point[d]) * (walls.x[d][k] - point[d]);
                        }
                        nearest2 = std::min(nearest2, r2);
                    }
                    farthest = std::max(farthest, std::sqrt(nearest2));
                }
            }
        }
    }
    EXPECT_LT(farthest, dx);
}

// Every fluid particle lies on the fluid side (psi > 0) of its nearest acting boundary
// particle within 2h (the solver's test of a particle through a wall): the normals point
// into the fill, and nothing starts beyond a wall. Every boundary particle lies inside the
// domain.
template <int D>
void expect_walls_face_the_fill(const FlowScene<D>& scene, const SolverSettings& s,
                                const std::string& name) {
    const Real support = 2 * s.h;
    const Particles& fluid = scene.fluid;
    const BoundaryParticles& walls = scene.walls;
    std::map<std::array<long, D>, std::vector<std::size_t>> cells; // buckets of edge 2h
    auto cell_of = [&](const auto& x) {
        std::array<long, D> c;
        for (int d = 0; d < D; ++d) {
            c[d] = static_cast<long>(std::floor(x[d] / support));
        }
        return c;
    };
    for (std::size_t k = 0; k < walls.size(); ++k) {
        std::array<Real, D> x;
        for (int d = 0; d < D; ++d) {
            x[d] = walls.x[d][k];
            ASSERT_GT(x[d], scene.lower[d]) << name;
            ASSERT_LT(x[d], scene.upper[d]) << name;
        }
        if (scene.parts[walls.part[k]].motion.active(0)) {
            cells[cell_of(x)].push_back(k);
        }
    }
    std::size_t near_walls = 0, wrong_side = 0;
    for (std::size_t a = 0; a < fluid.size(); ++a) {
        std::array<Real, D> x;
        for (int d = 0; d < D; ++d) {
            x[d] = fluid.x[d][a];
        }
        const auto centre = cell_of(x);
        Real nearest2 = support * support, nearest_psi = 0;
        bool any = false;
        constexpr int neighbours = D == 2 ? 9 : 27;
        for (int n = 0; n < neighbours; ++n) {
            auto c = centre;
            for (int d = 0, rest = n; d < D; ++d, rest /= 3) {
                c[d] += rest % 3 - 1;
            }
            const auto it = cells.find(c);
            if (it == cells.end()) {
                continue;
            }
            for (const std::size_t k : it->second) {
                Real r2 = 0, psi = 0;
                for (int d = 0; d < D; ++d) {
                    const Real r = x[d] - walls.x[d][k];
                    r2 += r * r;
                    psi += r * walls.normal[d][k];
                }
                if (r2 < nearest2) {
                    nearest2 = r2;
                    nearest_psi = psi;
                    any = true;
                }
            }
        }
        near_walls += any;
        wrong_side += any && !(nearest_psi > 0);
    }
    EXPECT_GT(near_walls, 0u) << name;
    EXPECT_EQ(wrong_side, 0u) << name << ": particles behind their nearest wall particle";
}

// The repulsive wall's single layer on the surface (model.md section 4): with dummy walls
// a particle's nearest dummy may be one of a thin solid's other face, whose layers reach
// through it (the face filter keeps them apart: boundary/dummy_sampling.hpp).
TEST(CaseScenes, WallNormalsPointIntoTheFill) {
    for (const auto& [name, figures] : source_figures()) {
        Config config = default_config(name);
        config.apply_assignment("wall_model=repulsive");
        config.apply_assignment("pressure_solver=weakly_compressible");
        std::visit(
            [&](const auto& scene) {
                const int dimension = scene.walls.dimension();
                expect_walls_face_the_fill(scene, read_solver_settings(config, dimension), name);
            },
            build(config));
    }
}

} // namespace
} // namespace ecc
