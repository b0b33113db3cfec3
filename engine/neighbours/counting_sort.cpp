#include "neighbours/counting_sort.hpp"

#include <algorithm>
#include <cassert>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace ecc {

namespace {

// Keys per task in the scan: enough to amortise a task, small enough for local arrays.
constexpr std::size_t scan_chunk = 4096;

} // namespace

void CountingSort::sort(std::span<const std::uint32_t> keys, std::uint32_t key_count,
                        std::span<ParticleIndex> order, std::span<ParticleIndex> key_start) {
    const std::size_t n = keys.size();
    if (order.size() != n || key_start.size() != std::size_t{key_count} + 1) {
        throw std::invalid_argument("CountingSort: output spans have the wrong size");
    }
    const std::size_t block_size = counting_sort_block_size(n);
    const std::size_t blocks = (n + block_size - 1) / block_size;
    const std::size_t k_count = key_count;
    histogram_.resize(blocks * k_count);

    auto block_begin = [=](std::size_t b) { return std::min(n, b * block_size); };

    // (a) one histogram row per block.
    tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
        ParticleIndex* row = histogram_.data() + b * k_count;
        std::fill(row, row + k_count, ParticleIndex{0});
        for (std::size_t i = block_begin(b); i != block_begin(b + 1); ++i) {
            assert(keys[i] < key_count);
            ++row[keys[i]];
        }
    });

    // (b) exclusive scan, key-major then block: the total of each key (kept in key_start
    // for now) and of each chunk of keys ...
    const std::size_t chunks = (k_count + scan_chunk - 1) / scan_chunk;
    std::vector<ParticleIndex> chunk_first(chunks + 1, 0);
    tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
        const std::size_t k0 = c * scan_chunk;
        const std::size_t k1 = std::min(k_count, k0 + scan_chunk);
        std::fill(key_start.begin() + k0, key_start.begin() + k1, ParticleIndex{0});
        for (std::size_t b = 0; b != blocks; ++b) {
            const ParticleIndex* row = histogram_.data() + b * k_count;
            for (std::size_t k = k0; k != k1; ++k) {
                key_start[k] += row[k];
            }
        }
        ParticleIndex total = 0;
        for (std::size_t k = k0; k != k1; ++k) {
            total += key_start[k];
        }
        chunk_first[c + 1] = total;
    });
    for (std::size_t c = 0; c != chunks; ++c) {
        chunk_first[c + 1] += chunk_first[c];
    }
    // ... then, inside each chunk, the key starts and every block's first slot per key.
    tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
        const std::size_t k0 = c * scan_chunk;
        const std::size_t k1 = std::min(k_count, k0 + scan_chunk);
        ParticleIndex cursor[scan_chunk];
        ParticleIndex running = chunk_first[c];
        for (std::size_t k = k0; k != k1; ++k) {
            const ParticleIndex total = key_start[k];
            key_start[k] = running;
            cursor[k - k0] = running;
            running += total;
        }
        for (std::size_t b = 0; b != blocks; ++b) {
            ParticleIndex* row = histogram_.data() + b * k_count;
            for (std::size_t k = k0; k != k1; ++k) {
                const ParticleIndex count = row[k];
                row[k] = cursor[k - k0];
                cursor[k - k0] += count;
            }
        }
    });
    key_start[k_count] = static_cast<ParticleIndex>(n);

    // (c) scatter, each block in index order.
    tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
        ParticleIndex* slot = histogram_.data() + b * k_count;
        for (std::size_t i = block_begin(b); i != block_begin(b + 1); ++i) {
            order[slot[keys[i]]++] = static_cast<ParticleIndex>(i);
        }
    });
}

} // namespace ecc
