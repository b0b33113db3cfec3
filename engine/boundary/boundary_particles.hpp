#pragma once
// Boundary particles (model.md section 4): one layer of particles sampling the walls,
// cones, funnels, gates and bars, kept apart from the fluid `Particles` because their
// attributes (normal, tangents, spacings, part) would otherwise cost every fluid particle
// ~100 B.
//
// Per particle: position x and the position x0 at the part's reference time (motion.hpp
// moves x to x0 + offset(t)), velocity v, the unit normal n pointing into the fluid, the
// unit tangents (one in 2D: t1; two in 3D: t1, t2), the spacings to the neighbouring
// boundary particle on each side of each tangent, the part it belongs to, and `acting`
// (1 while its part acts on the fluid, 0 once the part is removed: a factor on the wall
// force, so the pair loop needs no branch). The depth factor eps_z is not stored: it is
// computed from the current vertical coordinate (wall_force.hpp), which moves with the part.
//
// Vector fields are stored one array per component, only for the case's dimension; the
// vertical axis is the last one (2D: x[1], 3D: x[2]).
#include <cstdint>
#include <span>

#include "boundary/vec3.hpp"
#include "core/aligned_vector.hpp"
#include "core/real.hpp"
#include "particles/particles.hpp"

namespace ecc {

using PartId = std::uint32_t;

// Spacing slots: spacing[2 * tangent + side], side 0 on the - side of the tangent
// (xi < 0), side 1 on the + side (xi > 0). 2D uses slots 0 and 1 (tangent t1 only).
constexpr int spacing_slot(int tangent, bool plus_side) {
    return 2 * tangent + (plus_side ? 1 : 0);
}

// One sampled boundary particle, as the wall builders (wall_sampling.hpp) produce it.
// In 2D only components 0 and 1 are meaningful and tangent2, spacing[2..3] are unused.
struct BoundarySample {
    Vec3 position{};
    Vec3 normal{};
    Vec3 tangent1{};
    Vec3 tangent2{};
    std::array<Real, 4> spacing{};
    Real depth = 0; // a dummy's distance behind its face (boundary/dummy_sampling.hpp), m
};

class BoundaryParticles {
public:
    explicit BoundaryParticles(int dimension);

    int dimension() const { return dimension_; }
    std::size_t size() const { return part.size(); }
    int tangent_count() const { return dimension_ - 1; }

    // Appends the samples as particles of `part_id`, at rest, acting; x0 = x.
    void add(std::span<const BoundarySample> samples, PartId part_id);
    void reserve(std::size_t n);

    // Moves every field so that the particle that was at index order[new] is afterwards
    // at index new (the same convention as Particles::reorder).
    void reorder(std::span<const ParticleIndex> order);

    // Appends every boundary particle to `out` as Kind::boundary with its current position
    // and velocity (for snapshots). `out` must have the same dimension.
    void append_to(Particles& out, Real density, Real particle_mass) const;

    // Calls f(array) for every per-particle array (every component of every field).
    template <class F>
    void for_each_field(F&& f) {
        for (int d = 0; d < dimension_; ++d) {
            f(x[d]);
            f(x0[d]);
            f(v[d]);
            f(normal[d]);
            f(tangent1[d]);
            if (dimension_ == 3) {
                f(tangent2[d]);
            }
        }
        for (int s = 0; s < 2 * tangent_count(); ++s) {
            f(spacing[s]);
        }
        f(depth);
        f(part);
        f(acting);
    }

    AlignedVector<Real> x[3];
    AlignedVector<Real> x0[3];
    AlignedVector<Real> v[3];
    AlignedVector<Real> normal[3];
    AlignedVector<Real> tangent1[3];
    AlignedVector<Real> tangent2[3]; // 3D only
    AlignedVector<Real> spacing[4];  // slots as spacing_slot(); 2D uses 0 and 1
    AlignedVector<Real> depth;       // dummies: the distance behind their face; surface: 0
    AlignedVector<PartId> part;
    AlignedVector<Real> acting; // 1 or 0, multiplies the wall force

private:
    int dimension_;
};

} // namespace ecc
