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
#include <type_traits>

#include "core/real.hpp"

namespace ecc::simd {

using RealBatch = xsimd::batch<Real>;
inline constexpr std::size_t lanes = RealBatch::size;

// N = 2 or 4 Reals as one vector value (GCC's vector extension, lowered to the registers
// the target has): the components of one particle, for one load and one multiply-add.
typedef Real Real2 __attribute__((vector_size(2 * sizeof(Real))));
typedef Real Real4 __attribute__((vector_size(4 * sizeof(Real))));
template <int N>
using RealVector = std::conditional_t<N == 4, Real4, std::conditional_t<N == 2, Real2, void>>;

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
[[gnu::always_inline]] inline RealBatch gather(const Real* base, const std::uint32_t* index) {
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

// (GCC 12's false -Wuninitialized of the _mm512_undefined_* idiom again, here for the
// shuffles inlined below.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// The rows rows[8 index[l] .. 8 index[l] + 7] (64-byte aligned, one cache line each) of
// the lanes l, transposed: columns[k] lane l = rows[8 index[l] + k]. One load per lane and
// a register transpose instead of eight gathers.
[[gnu::always_inline]] inline void load_transposed(const Real* rows, const std::uint32_t* index,
                                                   RealBatch (&columns)[8]) {
#if defined(__AVX512F__)
    __m512d r[8];
    for (int l = 0; l < 8; ++l) {
        r[l] = _mm512_load_pd(rows + 8 * std::size_t{index[l]});
    }
    __m512d t[8], u[8];
    for (int k = 0; k < 4; ++k) { // pairs of rows interleaved: r0[0] r1[0] r0[2] r1[2] ...
        t[2 * k] = _mm512_unpacklo_pd(r[2 * k], r[2 * k + 1]);
        t[2 * k + 1] = _mm512_unpackhi_pd(r[2 * k], r[2 * k + 1]);
    }
    for (int k = 0; k < 2; ++k) { // 128-bit lanes 0, 2 and 1, 3 of four rows
        u[4 * k + 0] = _mm512_shuffle_f64x2(t[4 * k], t[4 * k + 2], 0x88);
        u[4 * k + 1] = _mm512_shuffle_f64x2(t[4 * k], t[4 * k + 2], 0xDD);
        u[4 * k + 2] = _mm512_shuffle_f64x2(t[4 * k + 1], t[4 * k + 3], 0x88);
        u[4 * k + 3] = _mm512_shuffle_f64x2(t[4 * k + 1], t[4 * k + 3], 0xDD);
    }
    // u[0]: columns 0 | 4 of rows 0-3, u[1]: 2 | 6, u[2]: 1 | 5, u[3]: 3 | 7 (u[4..7]: rows 4-7)
    constexpr int low_column[4] = {0, 2, 1, 3};
    for (int k = 0; k < 4; ++k) {
        columns[low_column[k]] = RealBatch(_mm512_shuffle_f64x2(u[k], u[k + 4], 0x88));
        columns[low_column[k] + 4] = RealBatch(_mm512_shuffle_f64x2(u[k], u[k + 4], 0xDD));
    }
#elif defined(__AVX2__)
    for (int half = 0; half < 2; ++half) { // columns 0-3, then 4-7
        __m256d r[4];
        for (int l = 0; l < 4; ++l) {
            r[l] = _mm256_load_pd(rows + 8 * std::size_t{index[l]} + 4 * half);
        }
        const __m256d t0 = _mm256_unpacklo_pd(r[0], r[1]), t1 = _mm256_unpackhi_pd(r[0], r[1]);
        const __m256d t2 = _mm256_unpacklo_pd(r[2], r[3]), t3 = _mm256_unpackhi_pd(r[2], r[3]);
        columns[4 * half + 0] = RealBatch(_mm256_permute2f128_pd(t0, t2, 0x20));
        columns[4 * half + 1] = RealBatch(_mm256_permute2f128_pd(t1, t3, 0x20));
        columns[4 * half + 2] = RealBatch(_mm256_permute2f128_pd(t0, t2, 0x31));
        columns[4 * half + 3] = RealBatch(_mm256_permute2f128_pd(t1, t3, 0x31));
    }
#else
    for (int k = 0; k < 8; ++k) {
        alignas(64) Real values[lanes];
        for (std::size_t l = 0; l < lanes; ++l) {
            values[l] = rows[8 * std::size_t{index[l]} + k];
        }
        columns[k] = RealBatch::load_aligned(values);
    }
#endif
}
#pragma GCC diagnostic pop

} // namespace ecc::simd
