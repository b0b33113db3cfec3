#pragma once
// Morton (z-order) codes of integer cell coordinates: the coordinate bits interleaved,
// x in the lowest bit. Cells close in space get close codes, so particles sorted by
// the code of their cell keep neighbouring cells near each other in memory, and the
// 9 (2D) or 27 (3D) cells around a cell fall into a few runs of consecutive codes.
//
// The bits are spread with the classic shift-and-mask sequence. BMI2's _pdep_u64 does
// the same in one instruction, but it is not worth a second path: measured under
// -march=native on this machine it runs at the same ~1.1 ns per 3D code (the loop is
// memory bound), it is microcoded and much slower on Zen 1/2, and CellGrid encodes each
// cell only once (its rank table), never per particle.
#include <cstdint>

namespace ecc {

inline constexpr int morton_bits_2d = 32; // bits per axis
inline constexpr int morton_bits_3d = 21;

// Moves bit k of the low 32 bits of v to bit 2k.
constexpr std::uint64_t morton_spread_2d(std::uint32_t v) {
    std::uint64_t x = v;
    x = (x | (x << 16)) & 0x0000FFFF0000FFFFull;
    x = (x | (x << 8)) & 0x00FF00FF00FF00FFull;
    x = (x | (x << 4)) & 0x0F0F0F0F0F0F0F0Full;
    x = (x | (x << 2)) & 0x3333333333333333ull;
    x = (x | (x << 1)) & 0x5555555555555555ull;
    return x;
}

// Moves bit k of the low 21 bits of v to bit 3k (higher bits of v are ignored).
constexpr std::uint64_t morton_spread_3d(std::uint32_t v) {
    std::uint64_t x = v & 0x1FFFFFu;
    x = (x | (x << 32)) & 0x001F00000000FFFFull;
    x = (x | (x << 16)) & 0x001F0000FF0000FFull;
    x = (x | (x << 8)) & 0x100F00F00F00F00Full;
    x = (x | (x << 4)) & 0x10C30C30C30C30C3ull;
    x = (x | (x << 2)) & 0x1249249249249249ull;
    return x;
}

constexpr std::uint64_t morton_encode_2d(std::uint32_t x, std::uint32_t y) {
    return morton_spread_2d(x) | (morton_spread_2d(y) << 1);
}

constexpr std::uint64_t morton_encode_3d(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
    return morton_spread_3d(x) | (morton_spread_3d(y) << 1) | (morton_spread_3d(z) << 2);
}

} // namespace ecc
