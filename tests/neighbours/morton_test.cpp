#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "neighbours/morton.hpp"

namespace {

// Bit k of axis a goes to bit k * axes + a, one bit at a time.
std::uint64_t naive_morton(const std::uint32_t* c, int axes, int bits) {
    std::uint64_t code = 0;
    for (int k = 0; k < bits; ++k) {
        for (int a = 0; a < axes; ++a) {
            code |= std::uint64_t{(c[a] >> k) & 1u} << (k * axes + a);
        }
    }
    return code;
}

TEST(Morton, Encode2dMatchesBitLoop) {
    std::mt19937_64 random(7);
    for (int i = 0; i < 20000; ++i) {
        const std::uint32_t c[2] = {static_cast<std::uint32_t>(random()),
                                    static_cast<std::uint32_t>(random())};
        EXPECT_EQ(ecc::morton_encode_2d(c[0], c[1]), naive_morton(c, 2, ecc::morton_bits_2d));
    }
    EXPECT_EQ(ecc::morton_encode_2d(0xFFFFFFFFu, 0xFFFFFFFFu), ~std::uint64_t{0});
    EXPECT_EQ(ecc::morton_encode_2d(1, 0), 1u);
    EXPECT_EQ(ecc::morton_encode_2d(0, 1), 2u);
}

TEST(Morton, Encode3dMatchesBitLoop) {
    std::mt19937_64 random(11);
    for (int i = 0; i < 20000; ++i) {
        const std::uint32_t c[3] = {static_cast<std::uint32_t>(random() & 0x1FFFFF),
                                    static_cast<std::uint32_t>(random() & 0x1FFFFF),
                                    static_cast<std::uint32_t>(random() & 0x1FFFFF)};
        EXPECT_EQ(ecc::morton_encode_3d(c[0], c[1], c[2]), naive_morton(c, 3, ecc::morton_bits_3d));
    }
    EXPECT_EQ(ecc::morton_encode_3d(0x1FFFFF, 0x1FFFFF, 0x1FFFFF), (std::uint64_t{1} << 63) - 1);
    EXPECT_EQ(ecc::morton_encode_3d(0, 0, 1), 4u);
}

TEST(Morton, Encode3dIgnoresBitsAbove21) {
    EXPECT_EQ(ecc::morton_encode_3d(0xFFE00001u, 0, 0), 1u);
}

} // namespace
