// Hand-worked cases of spec/bump.md. The working is in the comments; every double is
// compared bit for bit (so a wrong zero sign fails), except the libm-derived uu, vv of
// the sphere, which are exact here because acos/atan are exact at these arguments.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "cgref/bump.h"
#include "cgref/errors.h"
#include "testing.h"

using namespace cgref;
using namespace cgref::bump;

using namespace cgtest;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

#define EXPECT_BITS(got, want)                                                             \
    EXPECT_TRUE(same_bits((got), (want))) << "got " << (got) << ", want " << (want)

#define EXPECT_BUMP(r, B, BU, BV)                                                          \
    do {                                                                                   \
        const auto r_ = (r);                                                               \
        EXPECT_TRUE(same_bits(r_.b, (B)) && same_bits(r_.bu, (BU)) && same_bits(r_.bv, (BV))) \
            << "got {" << r_.b << ", " << r_.bu << ", " << r_.bv << "}, want {" << (B)     \
            << ", " << (BU) << ", " << (BV) << "}";                                        \
    } while (0)

const Vec3 X{1, 0, 0}, Y{0, 1, 0}, Z{0, 0, 1};

// spec/bump.md#conventions: the constants by their bits.
TEST(Bump, Constants) {
    EXPECT_EQ(bits(PI), 0x400921FB54442D18u);
    EXPECT_EQ(bits(H), 0x3FF921FB54442D18u);
    EXPECT_EQ(bits(K), 0x3F81DF46A2529D39u);
    EXPECT_EQ(bits(SIZE_LO), 0x3C30000000000000u);
    EXPECT_EQ(bits(SIZE_HI), 0x43B0000000000000u);
}

// pu = (1,0,0), pv = (0,1,0), bu = 0.5, bv = 0.25:
//   n = (0*0 - 0*1, 0*0 - 1*0, 1*1 - 0*0) = (0, 0, 1), |n| = 1
//   a = n x pv = (0*0 - 1*1, 1*0 - 0*0, 0*1 - 0*0) = (-1, 0, 0)
//   b = n x pu = (0*0 - 1*0, 1*1 - 0*0, 0*0 - 0*1) = (0, 1, 0)
//   d = (0.5*-1 - 0.25*0, 0.5*0 - 0.25*1, 0.5*0 - 0.25*0) = (-0.5, -0.25, 0)
//   n' = (0 + -0.5, 0 + -0.25, 1 + 0); |n| = 1, so the unit form is the same.
TEST(Bump, BlinnNormalPlane) {
    for (BlinnForm form : {BlinnForm::Lecture, BlinnForm::Unit}) {
        BlinnNormal r = blinn_normal(X, Y, 0.5, 0.25, form);
        EXPECT_VEC3(r.n, 0.0, 0.0, 1.0);
        EXPECT_VEC3(r.a, -1.0, 0.0, 0.0);
        EXPECT_VEC3(r.b, 0.0, 1.0, 0.0);
        EXPECT_VEC3(r.d, -0.5, -0.25, 0.0);
        EXPECT_VEC3(r.n_prime, -0.5, -0.25, 1.0);
        EXPECT_BITS(r.n_len, 1.0);
    }
}

// pu = (2,0,0), pv = (0,3,0), bu = 1, bv = 0 (erratum 3: the lecture form is |N| = 6
// times too steep):
//   n = (0, 0, 6); a = n x pv = (0*0 - 6*3, 6*0 - 0*0, 0*3 - 0*0) = (-18, 0, 0)
//   b = n x pu = (0*0 - 6*0, 6*2 - 0*0, 0*0 - 0*2) = (0, 12, 0)
//   d = (1*-18 - 0*0, 1*0 - 0*12, 1*0 - 0*0) = (-18, 0, 0): lecture n' = (-18, 0, 6)
//   unit: d / 6 = (-3, 0, 0), n' = (-3, 0, 6).
TEST(Bump, BlinnNormalScaledPlane) {
    BlinnNormal lec = blinn_normal({2, 0, 0}, {0, 3, 0}, 1.0, 0.0, BlinnForm::Lecture);
    EXPECT_VEC3(lec.a, -18.0, 0.0, 0.0);
    EXPECT_VEC3(lec.b, 0.0, 12.0, 0.0);
    EXPECT_VEC3(lec.n_prime, -18.0, 0.0, 6.0);
    EXPECT_BITS(lec.n_len, 6.0);
    BlinnNormal uni = blinn_normal({2, 0, 0}, {0, 3, 0}, 1.0, 0.0, BlinnForm::Unit);
    EXPECT_VEC3(uni.d, -3.0, 0.0, 0.0);
    EXPECT_VEC3(uni.n_prime, -3.0, 0.0, 6.0);
}

// The errors of blinn_normal, in spec order.
TEST(Bump, BlinnNormalErrors) {
    // pu || pv: n = 0.
    EXPECT_EQ(error_code([] { blinn_normal(X, {2, 0, 0}, 0, 0, BlinnForm::Lecture); }),
              "degenerate");
    // n = (0, 0, 1e-320) is not zero, but n.n = 1e-640 underflows to 0: degenerate in
    // both forms, although the lecture form never divides by |N|.
    EXPECT_EQ(error_code([] {
                  blinn_normal({1e-160, 0, 0}, {0, 1e-160, 0}, 0, 0, BlinnForm::Lecture);
              }),
              "degenerate");
    // n.z = 1e200 * 1e200 = inf: fin(n).
    EXPECT_EQ(error_code([] { blinn_normal({1e200, 0, 0}, {0, 1e200, 0}, 0, 0, BlinnForm::Unit); }),
              "out_of_range");
    // n = (0, 0, 1e154) is finite, n.n = 1e308 is too; 1e200 * 1e154 (a) overflows.
    EXPECT_EQ(error_code([] { blinn_normal({1e154, 0, 0}, {0, 1, 0}, 1e200, 0, BlinnForm::Unit); }),
              "out_of_range");
    // invalid_argument before the degenerate of the same call.
    EXPECT_EQ(error_code([] { blinn_normal(X, X, kNaN, 0, BlinnForm::Unit); }), "invalid_argument");
    EXPECT_EQ(error_code([] { blinn_normal({kInf, 0, 0}, Y, 0, 0, BlinnForm::Unit); }),
              "invalid_argument");
}

// b = 0, nu = nv = 0 on the plane, bu = 0.5, bv = 0:
//   n = (0, 0, 1); pu' = ((1 + 0.5*0) + 0*0, (0 + 0.5*0) + 0*0, (0 + 0.5*1) + 0*0) = (1, 0, 0.5)
//   pv' = (0, 1, 0); n' = (0*0 - 0.5*1, 0.5*0 - 1*0, 1*1 - 0*0) = (-0.5, 0, 1),
//   the lecture form's n' = (0 + -0.5, 0 + 0, 1 + 0).
TEST(Bump, ExactNormalBZeroIsLecture) {
    const Vec3 zero{0, 0, 0};
    ExactNormal r = exact_normal(X, Y, zero, zero, 0.0, 0.5, 0.0);
    EXPECT_VEC3(r.n, 0.0, 0.0, 1.0);
    EXPECT_VEC3(r.pu_prime, 1.0, 0.0, 0.5);
    EXPECT_VEC3(r.pv_prime, 0.0, 1.0, 0.0);
    EXPECT_VEC3(r.n_prime, -0.5, 0.0, 1.0);
    EXPECT_VEC3(blinn_normal(X, Y, 0.5, 0.0, BlinnForm::Lecture).n_prime, -0.5, 0.0, 1.0);
    // nu = (2, 0, 0), b = 0.25: pu' = ((1 + 0) + 0.5, 0, 0.5) = (1.5, 0, 0.5);
    // n' = (0*0 - 0.5*1, 0.5*0 - 1.5*0, 1.5*1 - 0*0) = (-0.5, 0, 1.5).
    ExactNormal s = exact_normal(X, Y, {2, 0, 0}, zero, 0.25, 0.5, 0.0);
    EXPECT_VEC3(s.pu_prime, 1.5, 0.0, 0.5);
    EXPECT_VEC3(s.n_prime, -0.5, 0.0, 1.5);
    EXPECT_EQ(error_code([] { exact_normal(X, X, Z, Z, 0, 0, 0); }), "degenerate");
    EXPECT_EQ(error_code([] { exact_normal(X, Y, Z, Z, kInf, 0, 0); }), "invalid_argument");
}

// spec/bump.md#plane: x and y bit for bit (x = -0.0 survives); the lecture's Du = -dP/duu.
TEST(Bump, PlaneFrame) {
    Frame f = frame(Surface::Plane, -0.0, 3.5, {});
    ASSERT_TRUE(f.hit);
    EXPECT_VEC3(*f.point, -0.0, 3.5, 0.0);
    EXPECT_VEC3(*f.n, 0.0, 0.0, 1.0);
    EXPECT_VEC3(*f.du, 1.0, 0.0, 0.0);
    EXPECT_VEC3(*f.dv, 0.0, 1.0, 0.0);
    EXPECT_BITS(*f.uu, -0.0);
    EXPECT_BITS(*f.vv, 3.5);
    EXPECT_VEC3(*f.lecture_du, -1.0, 0.0, 0.0);
    EXPECT_VEC3(*f.lecture_dv, 0.0, 1.0, 0.0);
    // The plane reads no parameter: a bad one is ignored.
    EXPECT_TRUE(frame(Surface::Plane, 0, 0, {{"radius", kNaN}}).hit);
}

// The sphere's centre pixel, r = 280 (the default): d = (78400 - 0) - 0 = 78400, z = 280,
// n = (0/280, 0/280, 280/280) = (0, 0, 1). du = (280 K, 0, (-0) K) = (280 K, 0, -0).
// s = sqrt(0 + 78400) = 280: dv = (((0*0)/280) K, (-280) K, ((0*280)/280) K) = (0, -280 K, 0).
// c = 0: vv = (acos(0) 360)/PI = (H 360)/PI = 180; theta = atan(0/280) = 0: uu = 180.
// lecture_du = -Norm((280, 0, -0)) = (-1, -0, 0); lecture_dv = -Norm((-0, 78400, -0)) = (0, -1, 0).
TEST(Bump, SphereEquator) {
    Frame f = frame(Surface::Sphere, 0.0, 0.0, {});
    ASSERT_TRUE(f.hit);
    const double k280 = 280.0 * K;
    EXPECT_VEC3(*f.point, 0.0, 0.0, 280.0);
    EXPECT_VEC3(*f.n, 0.0, 0.0, 1.0);
    EXPECT_VEC3(*f.du, k280, 0.0, -0.0);
    EXPECT_VEC3(*f.dv, 0.0, -k280, 0.0);
    EXPECT_BITS(*f.uu, 180.0);
    EXPECT_BITS(*f.vv, 180.0);
    EXPECT_VEC3(*f.lecture_du, -1.0, -0.0, 0.0);
    EXPECT_VEC3(*f.lecture_dv, 0.0, -1.0, 0.0);
    // x = -0.0: n.x = -0/280 = -0; du.z = (-(-0)) K = +0; dv.x = ((-0*0)/280) K = -0;
    // lecture_du = -Norm((280, 0, +0)) = (-1, -0, -0); uu: atan(-0/280) = -0, H + -0 = H.
    Frame g = sphere_frame(-0.0, 0.0, 280.0);
    EXPECT_VEC3(*g.n, -0.0, 0.0, 1.0);
    EXPECT_VEC3(*g.du, k280, 0.0, 0.0);
    EXPECT_VEC3(*g.dv, -0.0, -k280, 0.0);
    EXPECT_VEC3(*g.lecture_du, -1.0, -0.0, -0.0);
    EXPECT_BITS(*g.uu, 180.0);
}

// The north pole (0, 280): d = (78400 - 78400) - 0 = +0, z = +0; n = (0, 1, 0).
// du = (0 K, 0, (-0) K) = (0, 0, -0). s = sqrt(0 + 0) = 0: the pole branch, dv = (0, 0, 280 K).
// c = 1: vv = acos(1) = +0 -> 0. z == 0 and x == 0: theta = 0, uu = 180.
// The lecture's w's are (0, 0, -0) and (-0, 0, -0): zero length, null.
// The south pole: c = -1, vv = (PI 360)/PI = 360, dv = (0, 0, -280 K).
TEST(Bump, SpherePoles) {
    Frame n = sphere_frame(0.0, 280.0, 280.0);
    ASSERT_TRUE(n.hit);
    EXPECT_VEC3(*n.point, 0.0, 280.0, 0.0);
    EXPECT_VEC3(*n.n, 0.0, 1.0, 0.0);
    EXPECT_VEC3(*n.du, 0.0, 0.0, -0.0);
    EXPECT_VEC3(*n.dv, 0.0, 0.0, 280.0 * K);
    EXPECT_BITS(*n.vv, 0.0);
    EXPECT_BITS(*n.uu, 180.0);
    EXPECT_FALSE(n.lecture_du.has_value());
    EXPECT_FALSE(n.lecture_dv.has_value());
    Frame s = sphere_frame(0.0, -280.0, 280.0);
    EXPECT_VEC3(*s.dv, 0.0, 0.0, -280.0 * K);
    EXPECT_BITS(*s.vv, 360.0);
    EXPECT_BITS(*s.uu, 180.0);
    // apply on a pole frame: du = 0, so t = 0: degenerate.
    EXPECT_EQ(error_code([&] { apply(*n.n, *n.du, *n.dv, 0, 0); }), "degenerate");
}

// The rims: x = +-280, y = 0: d = 78400 - 78400 = 0, z = 0; no division by z:
// theta = +H (uu = (PI 360)/PI = 360) or -H (uu = (0 360)/PI = 0).
// East: lecture_du = -Norm((0, 0, -280)) = (-0, -0, 1). One past the rim misses, and a
// miss carries nothing.
TEST(Bump, SphereRimAndMiss) {
    Frame e = sphere_frame(280.0, 0.0, 280.0);
    EXPECT_VEC3(*e.point, 280.0, 0.0, 0.0);
    EXPECT_BITS(*e.uu, 360.0);
    EXPECT_VEC3(*e.lecture_du, -0.0, -0.0, 1.0);
    Frame w = sphere_frame(-280.0, 0.0, 280.0);
    EXPECT_BITS(*w.uu, 0.0);
    Frame m = sphere_frame(std::nextafter(280.0, 300.0), 0.0, 280.0);
    EXPECT_FALSE(m.hit);
    EXPECT_FALSE(m.point || m.n || m.du || m.dv || m.uu || m.vv || m.lecture_du || m.lecture_dv);
    // y*y = inf: d = -inf, a miss (not an error).
    EXPECT_FALSE(sphere_frame(0.0, 1e200, 280.0).hit);
}

// spec/bump.md#height-fields, the zero signs at the centre:
//   parabola: c = 280/78400 > 0, hx = -(c*0) = -0, hy = -0: du = (1, 0, -0), n = unit((0, 0, 1)).
//   cone apex: rho = 0, hx = hy = +0: n = unit((-0, -0, 1)) = (-0, -0, 1).
//   wave at x = 0: k = 32/128 = 0.25, W(0) = 0, W'(0) = 0.5, z = (20*0)/2 = 0,
//   hx = ((20*0.5)*0.25)/2 = 1.25, hy = +0: n.y = -0/|.| = -0.
TEST(Bump, HeightFieldZeroSigns) {
    Frame p = frame(Surface::Parabola, 0.0, 0.0, {});
    EXPECT_VEC3(*p.point, 0.0, 0.0, 140.0);
    EXPECT_VEC3(*p.n, 0.0, 0.0, 1.0);
    EXPECT_VEC3(*p.du, 1.0, 0.0, -0.0);
    EXPECT_VEC3(*p.dv, 0.0, 1.0, -0.0);
    EXPECT_FALSE(p.lecture_du.has_value());
    Frame c = frame(Surface::Cone, 0.0, 0.0, {});
    EXPECT_VEC3(*c.n, -0.0, -0.0, 1.0);
    EXPECT_VEC3(*c.du, 1.0, 0.0, 0.0);
    Frame w = frame(Surface::Wave, 0.0, 0.0, {});
    EXPECT_VEC3(*w.du, 1.0, 0.0, 1.25);
    EXPECT_BITS(w.n->y, -0.0);
    // The parabola's rim d2 == rr hits (z = 140 (1 - 1) = 0); just past it misses.
    EXPECT_TRUE(frame(Surface::Parabola, 280.0, 0.0, {}).hit);
    EXPECT_FALSE(frame(Surface::Parabola, 0.0, std::nextafter(280.0, 300.0), {}).hit);
}

// spec/bump.md#frame-params: invalid_argument (any parameter) before out_of_range.
TEST(Bump, FrameParams) {
    EXPECT_EQ(error_code([] { frame(Surface::Sphere, 0, 0, {{"radius", 0.0}}); }), "out_of_range");
    EXPECT_EQ(error_code([] { frame(Surface::Sphere, 0, 0, {{"radius", 0x1p61}}); }),
              "out_of_range");
    EXPECT_EQ(error_code([] {
                  frame(Surface::Parabola, 0, 0, {{"radius", -1.0}, {"height", kNaN}});
              }),
              "invalid_argument");
    EXPECT_EQ(error_code([] { frame(Surface::Cone, kInf, 0, {}); }), "invalid_argument");
    // Heights may be negative, down to -2^60.
    EXPECT_TRUE(frame(Surface::Cone, 0, 0, {{"height", -0x1p60}}).hit);
    // k = 32 / 2^-60 = 2^65; x k = 1e300 * 2^65 overflows.
    EXPECT_EQ(error_code([] { frame(Surface::Wave, 1e300, 0, {{"wavelength", 0x1p-60}}); }),
              "out_of_range");
}

// spec/bump.md#cell: fmod, then + 64, then 64 -> 0, then -0 -> +0.
TEST(Bump, Cell) {
    auto expect_cell = [](double w, double m, int odd) {
        Cell c = cell(w);
        EXPECT_TRUE(same_bits(c.m, m) && c.odd == odd)
            << "cell(" << w << ") = (" << c.m << ", " << c.odd << ")";
    };
    expect_cell(-0.0, 0.0, 0);   // fmod(-0, 64) = -0 -> +0
    expect_cell(-64.0, 0.0, 0);  // fmod = -0 -> +0
    expect_cell(64.0, 0.0, 0);
    expect_cell(32.0, 0.0, 1);   // 32 >= 32: (32 - 32, 1)
    expect_cell(-32.0, 0.0, 1);  // fmod = -32, + 64 = 32: (0, 1)
    expect_cell(-1.0, 31.0, 1);  // -1 + 64 = 63: (31, 1)
    expect_cell(95.5, 31.5, 0);  // fmod(95.5, 64) = 31.5
    // -2^-1074 + 64 rounds to 64.0, which is mapped to 0.
    expect_cell(-std::numeric_limits<double>::denorm_min(), 0.0, 0);
    // Below 64 the doubles are 2^-47 apart: -2^-47 + 64 is exact, (32 - 2^-47, 1);
    // -2^-50 + 64 rounds to 64.0, then 0.
    expect_cell(-0x1p-47, 32.0 - 0x1p-47, 1);
    expect_cell(-0x1p-50, 0.0, 0);
}

// spec/bump.md#wave: W(0) = 0, W(8) = 2, W(16) = 0.0 - 0 = +0, W(24) = -2.
TEST(Bump, Wave) {
    Profile w0 = wave(0.0), w8 = wave(8.0), w16 = wave(16.0), w24 = wave(24.0);
    EXPECT_BITS(w0.h, 0.0);
    EXPECT_BITS(w0.g, 0.5);    // (8 - 0)/16
    EXPECT_BITS(w8.h, 2.0);    // (8*8)/32
    EXPECT_BITS(w8.g, 0.0);    // (8 - 8)/16 = +0
    EXPECT_BITS(w16.h, 0.0);   // n = 0: 0.0 - (0*16)/32 = +0, not -0
    EXPECT_BITS(w16.g, -0.5);  // (0 - 8)/16
    EXPECT_BITS(w24.h, -2.0);  // 0.0 - (8*8)/32
    // The vertical wave at uu = -8: cell(-8) = (24, 1): W = -2.
    EXPECT_BUMP(pattern(Pattern::VerticalWave, -8.0, 123.0), -2.0, 0.0, 0.0);
    EXPECT_BUMP(pattern(Pattern::HorizontalWave, 0.0, 16.0), 0.0, 0.0, -0.5);
}

// spec/bump.md#dimples at a cell centre and at the rim.
//   uu = vv = 15.5: trunc 15, 15 % 30 = 15, iu = iv = 0; r2 = 225; root = 15:
//   b = 10 - 15 = -5, bu = 0/15 = +0, bv = +0.
//   (iu, iv) = (11, 2): uu = 26.5 (26 % 30 - 15 = 11), vv = 17: r2 = (225 - 121) - 4 = 100,
//   not > 100: flat. (11, 1), vv = 16: r2 = 103 > 100: b = 10 - sqrt(103), bu = 11/sqrt(103).
//   uu = 24.9, vv = 15: iu = 9, r2 = 144, root 12: b = -2, bu = 0.75.
TEST(Bump, Dimples) {
    EXPECT_BUMP(pattern(Pattern::Dimples, 15.5, 15.5), -5.0, 0.0, 0.0);
    EXPECT_BUMP(pattern(Pattern::Dimples, 26.5, 17.0), 0.0, 0.0, 0.0);
    const double root = std::sqrt(103.0);
    EXPECT_BUMP(pattern(Pattern::Dimples, 26.5, 16.0), 10.0 - root, 11.0 / root, 1.0 / root);
    EXPECT_BUMP(pattern(Pattern::Dimples, 24.9, 15.0), -2.0, 0.75, 0.0);
    // The next cell: uu = 45.5 -> 45 % 30 = 15, iu = 0.
    EXPECT_BUMP(pattern(Pattern::Dimples, 45.5, 15.5), -5.0, 0.0, 0.0);
}

// Erratum 11: no dimples at negative coordinates. uu = -0.5 truncates to 0: iu = -15;
// with iv = 0 (vv = 15), r2 = (225 - 225) - 0 = 0: flat. uu = -15.5: trunc -15,
// c_rem(-15, 30) = -15 (Python's % would give 15, iu = 0: a dimple), iu = -30: flat.
TEST(Bump, DimplesNegativeAndLimits) {
    EXPECT_BUMP(pattern(Pattern::Dimples, -0.5, 15.0), 0.0, 0.0, 0.0);
    EXPECT_BUMP(pattern(Pattern::Dimples, -15.5, 15.5), 0.0, 0.0, 0.0);
    // INT32_MAX: 2147483647 % 30 = 7, iu = -8; with iv = 0: r2 = 225 - 64 = 161, root = sqrt(161).
    const double root = std::sqrt(161.0);
    EXPECT_BUMP(pattern(Pattern::Dimples, 2147483647.9, 15.0), 10.0 - root, -8.0 / root, 0.0);
    EXPECT_EQ(error_code([] { pattern(Pattern::Dimples, 2147483648.0, 15.0); }), "out_of_range");
    // trunc(-2147483648.9) = INT32_MIN is inside int32.
    EXPECT_EQ(error_code([] { pattern(Pattern::Dimples, -2147483648.9, 15.0); }), "none");
    EXPECT_EQ(error_code([] { pattern(Pattern::Dimples, 15.0, kInf); }), "out_of_range");
    // NaN of either coordinate before the other's cast.
    EXPECT_EQ(error_code([] { pattern(Pattern::Dimples, -kInf, kNaN); }), "invalid_argument");
    // Only dimples cast: an infinity is invalid_argument elsewhere.
    EXPECT_EQ(error_code([] { pattern(Pattern::Spheres, kInf, 0.0); }), "invalid_argument");
}

// spec/bump.md#patterns, signs of zero at a cell centre uu = vv = 16 (cell (16, 0), s = t = 0):
//   spheres: q = 225, r = 15: b = 15 - 10 = 5, bu = (-0)/15 = -0, bv = -0.
//   dots_and_dimples at (48, 16): cells (16, 1) and (16, 0) differ: the cup,
//   b = 10 - 15 = -5, bu = 0/15 = +0. At (16, 16) the parities agree: the cap.
//   ripple at (0, 0): r2 = 0, rho = 0: W(8) = 2, W'(8) = 0, rings at rho = 0: (+0, +0).
TEST(Bump, PatternZeroSigns) {
    EXPECT_BUMP(pattern(Pattern::Spheres, 16.0, 16.0), 5.0, -0.0, -0.0);
    EXPECT_BUMP(pattern(Pattern::DotsAndDimples, 48.0, 16.0), -5.0, 0.0, 0.0);
    EXPECT_BUMP(pattern(Pattern::DotsAndDimples, 16.0, 16.0), 5.0, -0.0, -0.0);
    EXPECT_BUMP(pattern(Pattern::Ripple, 0.0, 0.0), 2.0, 0.0, 0.0);
    // ripples at the cell centre: rho = 0, W(4*0 + 8) = 2, b = 2/4 = 0.5.
    EXPECT_BUMP(pattern(Pattern::Ripples, 16.0, 16.0), 0.5, 0.0, 0.0);
    // The spheres' rim: s = 11, t = 2 (uu = 27, vv = 18): q = (225 - 121) - 4 = 100, flat.
    EXPECT_BUMP(pattern(Pattern::Spheres, 27.0, 18.0), 0.0, 0.0, 0.0);
    EXPECT_EQ(error_code([] { pattern(Pattern::Ripple, 1e200, 0.0); }), "out_of_range");
}

// mesh, waffle, squares:
//   mesh at uu = 0 (cell (0, 0), s = -16), vv = 16 (t = 0): ridge(-16): d = 16 - 16 = 0 < 4,
//   s > 0 false: g = (0.0 - 0)/4 = +0, h = (16 - 0)/8 = 2; ridge(0): d = 16, flat. b = 2.
//   mesh at uu = 29 (s = 13): d = 3, g = 3/4, h = (16 - 9)/8 = 0.875.
//   waffle at s = t = 9 (uu = vv = 25): the tie goes to u; c = 9 in [8, 12):
//   b = (9 - 12)/2 = -1.5, bu = 0.5 (side 9 > 0), bv = 0.
//   squares at s = -11, t = 5 (uu = 5, vv = 21): c = 11 in [10, 14): b = (14 - 11)/2 = 1.5,
//   side -11 < 0: bu = 0.5.
TEST(Bump, MeshWaffleSquares) {
    EXPECT_BUMP(pattern(Pattern::Mesh, 0.0, 16.0), 2.0, 0.0, 0.0);
    EXPECT_BUMP(pattern(Pattern::Mesh, 29.0, 16.0), 0.875, 0.75, 0.0);
    EXPECT_BUMP(pattern(Pattern::Waffle, 25.0, 25.0), -1.5, 0.5, 0.0);
    // (16, 7): s = 0, t = -9 dominates: b = (9 - 12)/2 = -1.5, side < 0: bv = -0.5.
    EXPECT_BUMP(pattern(Pattern::Waffle, 16.0, 7.0), -1.5, 0.0, -0.5);
    // (16, 8): c = 8 is already bevel (c < 8 is strict): b = (8 - 12)/2 = -2 with the slope.
    EXPECT_BUMP(pattern(Pattern::Waffle, 16.0, 8.0), -2.0, 0.0, -0.5);
    EXPECT_BUMP(pattern(Pattern::Waffle, 16.0, 16.0), -2.0, 0.0, 0.0);
    EXPECT_BUMP(pattern(Pattern::Squares, 5.0, 21.0), 1.5, 0.5, 0.0);
    EXPECT_BUMP(pattern(Pattern::Squares, 0.0, 0.0), 0.0, 0.0, 0.0);  // c = 16: grout
}

// spec/bump.md#apply on the plane: m = (0,0,1), c = du x dv = (0,0,1), t = 1,
// a = m x dv = (-1, 0, 0), b = m x du = (0, 1, 0).
// bu = 0.75: d = ((0.75*-1 - 0*0)/1, (0.75*0 - 0*1)/1, (0.75*0 - 0*0)/1) = (-0.75, 0, 0),
// p = (-0.75, 0, 1), |p|^2 = 1.5625, |p| = 1.25: (-0.6, 0, 0.8).
// The left-handed frame du = (1,0,0), dv = (0,-1,0) (the sphere's handedness):
// c = (0*0 - 0*-1, 0*0 - 1*0, 1*-1 - 0*0) = (0, 0, -1), t = -1;
// a = m x dv = (0*0 - 1*-1, 1*0 - 0*0, 0*-1 - 0*0) = (1, 0, -0);
// d = ((0.75*1 - 0*0)/-1, (0.75*0 - 0*1)/-1, (0.75*-0 - 0*0)/-1) = (-0.75, -0, +0):
// p = (-0.75, 0 + -0, 1 + 0) = (-0.75, 0, 1): the same tilt, away from the bump.
TEST(Bump, Apply) {
    EXPECT_VEC3(apply(Z, X, Y, 0.75, 0.0), -0.6, 0.0, 0.8);
    EXPECT_VEC3(apply(Z, X, {0, -1, 0}, 0.75, 0.0), -0.6, 0.0, 0.8);
    // Any positive multiple of n: unit((0, 0, 5)) = (0, 0, 1).
    EXPECT_VEC3(apply({0, 0, 5}, X, Y, 0.75, 0.0), -0.6, 0.0, 0.8);
    // No bump: d = ((0*-1 - 0*0)/1, (0*0 - 0*1)/1, (0*0 - 0*0)/1) = (-0, 0, 0);
    // p = (0 + -0, 0 + 0, 1 + 0) = (0, 0, 1) = n.
    EXPECT_VEC3(apply(Z, X, Y, 0.0, 0.0), 0.0, 0.0, 1.0);
    EXPECT_EQ(error_code([] { apply({0, 0, 0}, X, Y, 0, 0); }), "degenerate");
    EXPECT_EQ(error_code([] { apply(X, X, Y, 0, 0); }), "degenerate");  // n in the tangent plane
    EXPECT_EQ(error_code([] { apply({1e200, 0, 0}, X, Y, 0, 0); }), "out_of_range");
    // p = (-1e308, 0, 1) is finite, |p|^2 is not.
    EXPECT_EQ(error_code([] { apply(Z, X, Y, 1e308, 0); }), "out_of_range");
}

// spec/bump.md#image-gradient on the 3 x 2 gray image (maxval 255, G = 255)
//   row 0 (top)    0 10 20
//   row 1 (bottom) 30 40 50
// v counts rows up: v = 0 is row 1.
//   (1, 0) clamp: g = 40; g(2,0) - g(0,0) = 50 - 30 = 20; g(1,1) - g(1,-1 -> 0) = 10 - 40 = -30:
//   b = 40/255, bu = 20/510, bv = -30/510. With scale 0: bv = (-30/510)*0 = -0.
//   (-1, 0) wrap: col floor_mod(-1, 3) = 2, g = 50; u+1 = 0 -> 30, u-1 = -2 -> col 1 -> 40:
//   d_u = -10; v+1 = 1 -> row 0, 20; v-1 = -1 -> floor_mod 1 -> row 0, 20: d_v = 0.
TEST(Bump, ImageGradient) {
    Image img{3, 2, 1, 255, {0, 10, 20, 30, 40, 50}};
    EXPECT_BUMP(image_gradient(img, 1, 0, 1.0, Edge::Clamp), 40.0 / 255.0, 20.0 / 510.0,
                -30.0 / 510.0);
    EXPECT_BUMP(image_gradient(img, 1, 0, 0.0, Edge::Clamp), 0.0, 0.0, -0.0);
    EXPECT_BUMP(image_gradient(img, -1, 0, 2.0, Edge::Wrap), (50.0 / 255.0) * 2.0,
                (-10.0 / 510.0) * 2.0, 0.0);
    // Far outside with clamp: (INT32_MIN, INT32_MAX) is the top-left pixel, 0; neighbours
    // g(u+1) = 0 (still clamped to column 0), g(u-1) = 0 (u - 1 in int64): b = bu = 0;
    // bv: g(u, v+1) = 0, g(u, v-1) = 0.
    EXPECT_BUMP(image_gradient(img, INT32_MIN, INT32_MAX, 1.0, Edge::Clamp), 0.0, 0.0, 0.0);
    // 3 channels: G = 3*255; the sum of the channels, an exact integer.
    Image rgb{1, 1, 3, 255, {255, 255, 0}};
    EXPECT_BUMP(image_gradient(rgb, 0, 0, 3.0, Edge::Wrap), (510.0 / 765.0) * 3.0, 0.0, 0.0);
    EXPECT_EQ(error_code([&] { image_gradient(img, 2147483648LL, 0, 1.0, Edge::Clamp); }),
              "out_of_range");
    Image empty{0, 0, 1, 255, {}};
    EXPECT_EQ(error_code([&] { image_gradient(empty, 0, 0, 1.0, Edge::Clamp); }), "degenerate");
    // out_of_range before degenerate; invalid_argument before both.
    EXPECT_EQ(error_code([&] { image_gradient(empty, -2147483649LL, 0, 1.0, Edge::Clamp); }),
              "out_of_range");
    EXPECT_EQ(error_code([&] { image_gradient(empty, 0, 0, kNaN, Edge::Clamp); }),
              "invalid_argument");
    Image over{1, 1, 1, 15, {16}};
    EXPECT_EQ(error_code([&] { image_gradient(over, 0, 0, 1.0, Edge::Clamp); }),
              "invalid_argument");
}

}  // namespace
