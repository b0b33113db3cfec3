#pragma once
// The engine's floating-point type.
//
// Double throughout: creeping ECC flows near flow-stop move particles by ~1e-9 m per
// step, below single precision's resolution (~3e-8 m) at a 0.3 m position, so float
// positions would freeze slow particles. One type for every field keeps the SIMD
// loops single-width (xsimd::batch<Real>: 4 lanes on AVX2).
namespace ecc {
using Real = double;
} // namespace ecc
