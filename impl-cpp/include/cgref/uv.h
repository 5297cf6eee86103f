// Texture-coordinate mappings: the sections plane-basis, plane-coords, triangle and
// sphere of spec/texture.md, one function each, in the spec's operation order.
#pragma once

#include <array>
#include <cstdint>

#include "cgref/clip.h"  // Point2: the spec's point type (spec/numerics.md)
#include "cgref/texture.h"
#include "cgref/vec3.h"

namespace cgref {

// spec/texture.md#conventions. Doubles are the ones named by their bits in the spec.
constexpr double PI = 3.141592653589793;       // 0x400921FB54442D18, C's M_PI
constexpr double PI_2 = PI / 2;                // exact: halving only moves the exponent
constexpr double TWO_PI = 2 * PI;              // exact
constexpr double SIN2_MIN = 1e-12;             // below this squared sine an angle is zero
constexpr double ORTHO_TOL = 1e-9;             // how far a basis may be from orthonormal
constexpr double SPHERE_TOL = 1e-9;            // how far a point may be off the sphere, / R
constexpr double MIN_NORMAL = 2.2250738585072014e-308;  // 2^-1022

// spec/texture.md#plane-basis: right-handed, u x v = n.
struct PlaneBasis {
    Vec3 u, v, n;
};

// spec/texture.md#plane-basis
PlaneBasis plane_basis(const Vec3 &n, const Vec3 &p0, const Vec3 &p1);

// spec/texture.md#plane-coords: [a, b] with P = P0 + a u + b v, for an orthonormal u, v.
Point2 plane_coords(const Vec3 &p, const Vec3 &p0, const Vec3 &u, const Vec3 &v);

// spec/texture.md#triangle
struct TriangleUV {
    std::array<double, 3> bary;  // alpha, beta, gamma: the weights of A, B, C
    Point2 uv;                   // [s, t]
    bool inside;                 // closed triangle
};

// ta, tb, tc are the texture coordinates [s, t] at A, B, C.
TriangleUV triangle(const Vec3 &a, const Vec3 &b, const Vec3 &c, const Vec3 &p,
                    const Point2 &ta, const Point2 &tb, const Point2 &tc);

// spec/texture.md#sphere: `lecture` is the slide's atan(x/z) (its z = 0 bug fixed,
// erratum 3); `atan2` maps the whole sphere once.
enum class SphereVariant { Lecture, Atan2 };
const char *to_string(SphereVariant v);

// spec/texture.md#sphere: the pixel [h, v] of a width x height image. Calls the
// platform's acos, atan, atan2 (spec/texture.md#libm).
Texel sphere(const Vec3 &center, double radius, const Vec3 &point, int64_t width,
             int64_t height, SphereVariant variant);

}  // namespace cgref
