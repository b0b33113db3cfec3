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

} // namespace ecc::simd
