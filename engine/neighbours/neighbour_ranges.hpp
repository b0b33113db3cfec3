#pragma once
// Contiguous particle index ranges: what a neighbour query hands to the pair loop.
#include <array>
#include <cstddef>

#include "particles/fibre_links.hpp"

namespace ecc {

// Particles begin .. end - 1.
struct IndexRange {
    ParticleIndex begin;
    ParticleIndex end;
    ParticleIndex size() const { return end - begin; }
    bool empty() const { return begin == end; }
};

// At most one range per neighbour cell (9 in 2D, 27 in 3D); usually far fewer, since
// cells consecutive in Morton order and empty cells in between merge into one range.
template <int Dim>
class NeighbourRanges {
public:
    static constexpr std::size_t capacity = Dim == 2 ? 9 : 27;

    void push_back(IndexRange r) { ranges_[size_++] = r; }
    std::size_t size() const { return size_; }
    const IndexRange& operator[](std::size_t k) const { return ranges_[k]; }
    const IndexRange* begin() const { return ranges_.data(); }
    const IndexRange* end() const { return ranges_.data() + size_; }

private:
    std::array<IndexRange, capacity> ranges_{};
    std::size_t size_ = 0;
};

} // namespace ecc
