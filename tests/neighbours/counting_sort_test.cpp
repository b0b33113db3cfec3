#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "neighbours/counting_sort.hpp"

namespace {

using ecc::ParticleIndex;

struct Sorted {
    std::vector<ParticleIndex> order;
    std::vector<ParticleIndex> key_start;
};

Sorted sort_with_threads(const std::vector<std::uint32_t>& keys, std::uint32_t key_count,
                         int threads) {
    Sorted s{std::vector<ParticleIndex>(keys.size()), std::vector<ParticleIndex>(key_count + 1)};
    tbb::task_arena arena(threads);
    arena.execute([&] {
        ecc::CountingSort sort;
        sort.sort(keys, key_count, s.order, s.key_start);
    });
    return s;
}

std::vector<std::uint32_t> random_keys(std::size_t n, std::uint32_t key_count, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_int_distribution<std::uint32_t> key(0, key_count - 1);
    std::vector<std::uint32_t> keys(n);
    for (auto& k : keys) {
        k = key(random);
    }
    return keys;
}

// Sizes spanning one and several sort blocks, few keys (many ties) and many.
class CountingSortCase : public testing::TestWithParam<std::pair<std::size_t, std::uint32_t>> {};

TEST_P(CountingSortCase, IsAStableSortWithKeyStarts) {
    const auto [n, key_count] = GetParam();
    const auto keys = random_keys(n, key_count, 3);
    const Sorted s = sort_with_threads(keys, key_count, 2);

    std::vector<bool> seen(n, false);
    for (std::size_t i = 0; i < n; ++i) {
        ASSERT_LT(s.order[i], n);
        ASSERT_FALSE(seen[s.order[i]]);
        seen[s.order[i]] = true;
        if (i > 0) {
            const auto previous = keys[s.order[i - 1]], current = keys[s.order[i]];
            ASSERT_LE(previous, current);
            if (previous == current) {
                ASSERT_LT(s.order[i - 1], s.order[i]) << "not stable at " << i;
            }
        }
    }
    ASSERT_EQ(s.key_start.front(), 0u);
    ASSERT_EQ(s.key_start.back(), n);
    for (std::uint32_t k = 0; k < key_count; ++k) {
        for (ParticleIndex i = s.key_start[k]; i < s.key_start[k + 1]; ++i) {
            ASSERT_EQ(keys[s.order[i]], k);
        }
    }
}

TEST_P(CountingSortCase, SamePermutationWithOneAndTwoThreads) {
    const auto [n, key_count] = GetParam();
    const auto keys = random_keys(n, key_count, 5);
    const Sorted one = sort_with_threads(keys, key_count, 1);
    const Sorted two = sort_with_threads(keys, key_count, 2);
    EXPECT_EQ(one.order, two.order);
    EXPECT_EQ(one.key_start, two.key_start);
}

INSTANTIATE_TEST_SUITE_P(Sizes, CountingSortCase,
                         testing::Values(std::pair<std::size_t, std::uint32_t>{1, 1},
                                         std::pair{1000, 7},
                                         std::pair{ecc::counting_sort_min_block, 5000},
                                         std::pair{5 * ecc::counting_sort_min_block + 17, 3},
                                         std::pair{3 * ecc::counting_sort_min_block + 1, 20000},
                                         // beyond max_blocks minimal blocks: larger blocks
                                         std::pair{33 * ecc::counting_sort_min_block + 5, 1000}));

TEST(CountingSort, EmptyInput) {
    const Sorted s = sort_with_threads({}, 4, 2);
    EXPECT_TRUE(s.order.empty());
    EXPECT_EQ(s.key_start, (std::vector<ParticleIndex>{0, 0, 0, 0, 0}));
}

TEST(CountingSort, RejectsWrongOutputSizes) {
    ecc::CountingSort sort;
    const std::vector<std::uint32_t> keys{0, 1};
    std::vector<ParticleIndex> order(1), key_start(3);
    EXPECT_THROW(sort.sort(keys, 2, order, key_start), std::invalid_argument);
}

} // namespace
