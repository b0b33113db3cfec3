#pragma once
// Stable parallel counting sort of particle indices by a small integer key (the Morton
// rank of a particle's cell).
//
// The particles are cut into blocks whose size depends on the particle count only
// (counting_sort_block_size), never on the thread count:
//   (a) each block counts its keys into its own histogram row (parallel over blocks);
//   (b) an exclusive scan over the rows, key-major then block order, turns the counts
//       into each block's first output slot for each key (parallel over key chunks);
//   (c) each block walks its particles in index order and drops each into the next
//       slot of its key (parallel over blocks).
// Within one key, block b's particles come before block b+1's and each block keeps
// index order, so the sort is stable and the result is the same for any thread count.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "particles/fibre_links.hpp"

namespace ecc {

inline constexpr std::size_t counting_sort_min_block = std::size_t{1} << 16;
// Caps the histograms (blocks x keys) for large particle counts; still ample parallel
// slack for the thread counts the engine meets.
inline constexpr std::size_t counting_sort_max_blocks = 32;

constexpr std::size_t counting_sort_block_size(std::size_t n) {
    const std::size_t even_share = (n + counting_sort_max_blocks - 1) / counting_sort_max_blocks;
    return even_share > counting_sort_min_block ? even_share : counting_sort_min_block;
}

class CountingSort {
public:
    // keys[i] < key_count for every particle i. Writes order (size keys.size()) with
    // order[new] = old, and key_start (size key_count + 1): the particles with key k are
    // order[key_start[k]] .. order[key_start[k + 1] - 1], in increasing old index.
    void sort(std::span<const std::uint32_t> keys, std::uint32_t key_count,
              std::span<ParticleIndex> order, std::span<ParticleIndex> key_start);

private:
    // histogram_[b * key_count + k]: block b's count of key k, then its first slot.
    std::vector<ParticleIndex> histogram_;
};

} // namespace ecc
