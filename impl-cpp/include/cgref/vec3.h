// 3-vectors with a pinned evaluation order: spec/texture.md#vec3, shared with
// spec/bump.md. Each function is one fixed sequence of binary64 operations (no
// contraction: -ffp-contract=off), so a port that follows the same order gets the
// same bits.
#pragma once

#include <cmath>

namespace cgref {

struct Vec3 {
    double x, y, z;
};

// spec/texture.md#vec3: (a.x - b.x, a.y - b.y, a.z - b.z).
inline Vec3 sub(const Vec3 &a, const Vec3 &b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

// spec/texture.md#vec3: (a.x*b.x + a.y*b.y) + a.z*b.z, each product rounded first.
inline double dot(const Vec3 &a, const Vec3 &b) { return (a.x * b.x + a.y * b.y) + a.z * b.z; }

// spec/texture.md#vec3
inline Vec3 cross(const Vec3 &a, const Vec3 &b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// spec/texture.md#vec3: three divisions, never a * (1/s), which rounds twice.
inline Vec3 div(const Vec3 &a, double s) { return {a.x / s, a.y / s, a.z / s}; }

// spec/texture.md#vec3: sqrt(dot(a, a)); IEEE sqrt is correctly rounded.
inline double norm(const Vec3 &a) { return std::sqrt(dot(a, a)); }

// div(a, norm(a)); the caller checks for a zero or overflowing length first.
inline Vec3 normalize(const Vec3 &a) { return div(a, norm(a)); }

inline bool finite(const Vec3 &a) {
    return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

}  // namespace cgref
