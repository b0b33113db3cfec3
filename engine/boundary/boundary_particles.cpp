#include "boundary/boundary_particles.hpp"

#include <stdexcept>

namespace ecc {

BoundaryParticles::BoundaryParticles(int dimension) : dimension_(dimension) {
    if (dimension != 2 && dimension != 3) {
        throw std::invalid_argument("BoundaryParticles: dimension must be 2 or 3");
    }
}

void BoundaryParticles::reserve(std::size_t n) {
    for_each_field([n](auto& a) { a.reserve(n); });
}

void BoundaryParticles::add(std::span<const BoundarySample> samples, PartId part_id) {
    reserve(size() + samples.size());
    for (const BoundarySample& s : samples) {
        for (int d = 0; d < dimension_; ++d) {
            x[d].push_back(s.position[d]);
            x0[d].push_back(s.position[d]);
            v[d].push_back(0);
            normal[d].push_back(s.normal[d]);
            tangent1[d].push_back(s.tangent1[d]);
            if (dimension_ == 3) {
                tangent2[d].push_back(s.tangent2[d]);
            }
        }
        for (int slot = 0; slot < 2 * tangent_count(); ++slot) {
            spacing[slot].push_back(s.spacing[slot]);
        }
        depth.push_back(s.depth);
        part.push_back(part_id);
        acting.push_back(1);
    }
}

void BoundaryParticles::reorder(std::span<const ParticleIndex> order) {
    if (order.size() != size()) {
        throw std::invalid_argument("BoundaryParticles::reorder: permutation has the wrong length");
    }
    for_each_field([order](auto& field) {
        auto moved = field;
        for (std::size_t i = 0; i < order.size(); ++i) {
            moved[i] = field[order[i]];
        }
        field.swap(moved);
    });
}

void BoundaryParticles::append_to(Particles& out, Real density, Real particle_mass) const {
    if (out.dimension() != dimension_) {
        throw std::invalid_argument("BoundaryParticles::append_to: dimension mismatch");
    }
    out.reserve(out.size() + size());
    for (std::size_t k = 0; k < size(); ++k) {
        Real position[3];
        for (int d = 0; d < dimension_; ++d) {
            position[d] = x[d][k];
        }
        const ParticleIndex index = out.add(
            Kind::boundary, std::span<const Real>(position, dimension_), density, particle_mass);
        for (int d = 0; d < dimension_; ++d) {
            out.v[d][index] = v[d][k];
        }
    }
}

} // namespace ecc
