// Blinn bump mapping: spec/bump.md, one function per spec section, in the spec's
// operation order. B is a height along the outward unit normal; bu = dB/duu and
// bv = dB/dvv; a frame's du, dv are dP/duu, dP/dvv themselves (spec/bump.md#convention).
//
// The area has its own namespace, like the Python module cgref.bump: its names (PI,
// frame, cell, wave, unit, length) are too generic to share cgref:: with uv.h's PI and
// whatever vec3.h grows.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cgref/image.h"
#include "cgref/vec3.h"

namespace cgref::bump {

// spec/bump.md#conventions: the constants, by their bits.
constexpr double PI = 3.141592653589793;  // 0x400921FB54442D18, the double nearest pi
constexpr double H = PI / 2.0;            // 0x3FF921FB54442D18: exact, the lecture's pi/2
constexpr double K = PI / 360.0;          // 0x3F81DF46A2529D39: one rounding
// The range of the surface size parameters: the spec's SIZE_MIN, SIZE_MAX (both names
// are <cstdint> macros).
constexpr double SIZE_LO = 0x1p-60;  // 0x3C30000000000000
constexpr double SIZE_HI = 0x1p60;   // 0x43B0000000000000

enum class BlinnForm { Lecture, Unit };
const char *to_string(BlinnForm f);

enum class Surface { Plane, Sphere, Parabola, Cone, Wave };
const char *to_string(Surface s);

enum class Pattern {
    Dimples,
    Spheres,
    HorizontalWave,
    VerticalWave,
    Ripple,
    Ripples,
    Mesh,
    Waffle,
    Squares,
    DotsAndDimples
};
const char *to_string(Pattern p);

enum class Edge { Clamp, Wrap };
const char *to_string(Edge e);

// --- spec/bump.md#vectors and #overflow ---

// fin(v): an intermediate that is +-inf or NaN is out_of_range; returns v.
const Vec3 &fin(const Vec3 &v, const char *what);
double fin(double x, const char *what);

// spec/bump.md#vectors: sqrt(dot(v, v)) of a finite v; out_of_range if the square
// overflows, degenerate if the length is 0 (also when a non-zero v's square underflows).
double length(const Vec3 &v, const char *what);

// spec/bump.md#vectors: v / length(v), three divisions.
Vec3 unit(const Vec3 &v, const char *what);

// --- spec/bump.md#blinn-normal ---

struct BlinnNormal {
    Vec3 n, a, b, d, n_prime;  // N = Pu x Pv, A = N x Pv, B = N x Pu, D (or D/|N|), N + D
    double n_len;              // |N|, in both forms
};

BlinnNormal blinn_normal(const Vec3 &pu, const Vec3 &pv, double bu, double bv, BlinnForm form);

// --- spec/bump.md#exact-normal ---

struct ExactNormal {
    Vec3 n, pu_prime, pv_prime, n_prime;
};

ExactNormal exact_normal(const Vec3 &pu, const Vec3 &pv, const Vec3 &nu, const Vec3 &nv,
                         double b, double bu, double bv);

// --- spec/bump.md#frame ---

// hit false: every other field is empty (JSON null).
struct Frame {
    bool hit = false;
    std::optional<Vec3> point, n, du, dv;
    std::optional<double> uu, vv;
    std::optional<Vec3> lecture_du, lecture_dv;  // empty off the plane and sphere, and at poles
};

// The parameters a call passed (the keys the surface reads, each a decoded number, not
// yet validated); a missing key takes its default.
using FrameParams = std::map<std::string, double>;

// spec/bump.md#frame-params: the keys `surface` reads, with their defaults, in the
// table's order (the order of the invalid_argument and then the range checks).
const std::vector<std::pair<const char *, double>> &param_defaults(Surface surface);

Frame frame(Surface surface, double x, double y, const FrameParams &params);

// spec/bump.md#plane
Frame plane_frame(double x, double y);

// spec/bump.md#sphere: the lecture's -1*Norm(w); empty where w has zero length.
std::optional<Vec3> lecture_tangent(const Vec3 &w);
Frame sphere_frame(double x, double y, double r);

// spec/bump.md#height-fields
Frame height_field_frame(double x, double y, double z, double hx, double hy);
Frame parabola_frame(double x, double y, double radius, double height);
Frame cone_frame(double x, double y, double radius, double height);
Frame wave_frame(double x, double y, double amplitude, double wavelength);

// --- spec/bump.md#pattern ---

struct Bump {
    double b, bu, bv;
};

// spec/bump.md#cell: w = 32 k + m, 0 <= m < 32 (never -0.0); odd = k mod 2.
struct Cell {
    double m;
    int odd;
};
Cell cell(double w);

// A height (or W) and its slope along one axis.
struct Profile {
    double h, g;
};

// spec/bump.md#wave: the parabolic sine W(x), period 32, amplitude 2, and W'(x).
Profile wave(double x);

// spec/bump.md#dimples: the lecture's code, C's (int) cast and %.
Bump dimples(double uu, double vv);

// spec/bump.md#patterns: the cell-centred shapes of the nine other patterns.
Bump cap(double s, double t);
Bump cup(double s, double t);
Profile ridge(double s);
Bump waffle(double s, double t);
Bump squares(double s, double t);

Bump pattern(Pattern name, double uu, double vv);

// --- spec/bump.md#apply ---

Vec3 apply(const Vec3 &n, const Vec3 &du, const Vec3 &dv, double bu, double bv);

// --- spec/bump.md#apply-lecture ---

// The slides' own N' = N + Bu Du - Bv Dv on the vectors as given, not normalised.
// The form argument of bump.apply (spec/bump.md#apply-lecture).
enum class ApplyForm { Spec, Lecture };
const char *to_string(ApplyForm f);
Vec3 apply_lecture(const Vec3 &n, const Vec3 &du, const Vec3 &dv, double bu, double bv);

// --- spec/bump.md#image-gradient ---

struct ImageGradient {
    double b, bu, bv;
};

// u, v are the int64 values the wire decoded; the op checks the int32 range.
ImageGradient image_gradient(const Image &image, int64_t u, int64_t v, double scale, Edge edge);

// image_gradient after its checks, for a caller that validated the image, scale and edge
// once and passes int32 u, v (spec/render.md#pixel).
ImageGradient sample_gradient(const Image &image, int64_t u, int64_t v, double scale, Edge edge);

}  // namespace cgref::bump
