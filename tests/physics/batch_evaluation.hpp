#pragma once
// Evaluates a batch function on simd::lanes consecutive inputs, so that tests can compare
// the batch path lane by lane with the scalar path.
#include <array>
#include <cstddef>
#include <vector>

#include "core/real.hpp"
#include "core/simd.hpp"

namespace ecc::test {

// f(batch_1, ..., batch_k) with batch_i loaded from inputs_i[first, first + lanes).
template <class F, class... Inputs>
std::array<Real, simd::lanes> evaluate_batch(F&& f, std::size_t first, const Inputs&... inputs) {
    alignas(64) std::array<Real, simd::lanes> lanes{};
    const simd::RealBatch result = f(simd::RealBatch::load_unaligned(&inputs[first])...);
    result.store_aligned(lanes.data());
    return lanes;
}

} // namespace ecc::test
