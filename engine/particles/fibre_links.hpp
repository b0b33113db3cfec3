#pragma once
// The fibre link array (model.md section 5): a sparse edge list of particle index
// pairs with their rest lengths. It lives beside the particle fields and is remapped
// by Particles::reorder, so its indices always name the same physical particles.
#include <cstdint>
#include <span>
#include <vector>

#include "core/real.hpp"

namespace ecc {

using ParticleIndex = std::uint32_t;

struct FibreLink {
    ParticleIndex i;
    ParticleIndex j;
    Real rest_length;
};

class FibreLinks {
public:
    void add(ParticleIndex i, ParticleIndex j, Real rest_length) {
        links_.push_back({i, j, rest_length});
    }
    std::size_t size() const { return links_.size(); }
    bool empty() const { return links_.empty(); }
    const FibreLink& operator[](std::size_t k) const { return links_[k]; }
    std::span<const FibreLink> all() const { return links_; }
    void clear() { links_.clear(); }

    // new_index[old] is the position the particle at `old` moved to.
    void remap(std::span<const ParticleIndex> new_index) {
        for (FibreLink& l : links_) {
            l.i = new_index[l.i];
            l.j = new_index[l.j];
        }
    }

private:
    std::vector<FibreLink> links_;
};

} // namespace ecc
