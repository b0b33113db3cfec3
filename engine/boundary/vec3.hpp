#pragma once
// The small 3-vector the boundary builders work in. 2D geometry uses components 0 and 1
// (x and the vertical z) and leaves component 2 at zero.
#include <array>
#include <cmath>

#include "core/real.hpp"

namespace ecc {

using Vec3 = std::array<Real, 3>;

constexpr Vec3 operator+(const Vec3& a, const Vec3& b) {
    return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
constexpr Vec3 operator-(const Vec3& a, const Vec3& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
constexpr Vec3 operator*(Real s, const Vec3& a) {
    return {s * a[0], s * a[1], s * a[2]};
}
constexpr Real dot(const Vec3& a, const Vec3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline Real norm(const Vec3& a) {
    return std::sqrt(dot(a, a));
}

} // namespace ecc
