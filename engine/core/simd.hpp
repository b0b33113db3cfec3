#pragma once
// The SIMD vocabulary of the hot loops: one batch type (xsimd, widest the target
// supports) and the few helpers that let one function template serve both a scalar
// Real and a batch (xsimd 8.1 has no scalar select).
// GCC 12 reports a false -Wuninitialized inside its own avx512fintrin.h when xsimd's
// AVX-512 code is inlined (the _mm512_undefined_* idiom); silence it for that header only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <xsimd/xsimd.hpp>
#pragma GCC diagnostic pop

#include <cstddef>
#include <cstdint>

#include "core/real.hpp"

namespace ecc::simd {

using RealBatch = xsimd::batch<Real>;
inline constexpr std::size_t lanes = RealBatch::size;

inline Real select(bool condition, Real if_true, Real if_false) {
    return condition ? if_true : if_false;
}
template <class T, class A>
xsimd::batch<T, A> select(const xsimd::batch_bool<T, A>& condition,
                          const xsimd::batch<T, A>& if_true, const xsimd::batch<T, A>& if_false) {
    return xsimd::select(condition, if_true, if_false);
}

// base[index[0]], ..., base[index[lanes - 1]]: one hardware gather with 32-bit indices
// (xsimd 8.1's own gather falls back to lane-by-lane inserts for this index type).
inline RealBatch gather(const Real* base, const std::uint32_t* index) {
#if defined(__AVX512F__)
    static_assert(lanes == 8);
    const __m256i i = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(index));
    // (the masked form: the plain one starts from an undefined register, which GCC 12
    // reports as maybe-uninitialized)
    return RealBatch(_mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xFF, i, base, sizeof(Real)));
#elif defined(__AVX2__)
    static_assert(lanes == 4);
    const __m128i i = _mm_loadu_si128(reinterpret_cast<const __m128i*>(index));
    const __m256d all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
    return RealBatch(_mm256_mask_i32gather_pd(_mm256_setzero_pd(), base, i, all, sizeof(Real)));
#else
    alignas(64) Real values[lanes];
    for (std::size_t l = 0; l < lanes; ++l) {
        values[l] = base[index[l]];
    }
    return RealBatch::load_aligned(values);
#endif
}

} // namespace ecc::simd
