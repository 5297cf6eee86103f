// Hand-worked cases of spec/texture.md: the texture.* and uv.* ops, floor_int32, the
// 3-vector sequences, and their wire bindings (image decoding, int64 tokens).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cgref/errors.h"
#include "cgref/numerics.h"
#include "cgref/texture.h"
#include "cgref/uv.h"
#include "cgref/vec3.h"
#include "wire.h"
#include "testing.h"

using namespace cgref;

using namespace cgtest;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr auto L = TextureMode::Lecture;
constexpr auto P = TextureMode::Periodic;

#define EXPECT_TEXEL(t, H, V)                                                              \
    do {                                                                                   \
        Texel t_ = (t);                                                                    \
        EXPECT_EQ(t_.h, (H));                                                              \
        EXPECT_EQ(t_.v, (V));                                                              \
    } while (0)

// spec/texture.md#conventions: the constants are the doubles the spec names by bits.
TEST(Texture, Constants) {
    EXPECT_EQ(bits(PI), 0x400921FB54442D18u);
    EXPECT_EQ(bits(PI_2), 0x3FF921FB54442D18u);
    EXPECT_EQ(bits(TWO_PI), 0x401921FB54442D18u);
    EXPECT_EQ(bits(SIN2_MIN), 0x3D719799812DEA11u);
    EXPECT_EQ(bits(ORTHO_TOL), 0x3E112E0BE826D695u);
    EXPECT_EQ(bits(SPHERE_TOL), 0x3E112E0BE826D695u);
    EXPECT_EQ(bits(MIN_NORMAL), 0x0010000000000000u);
}

// spec/texture.md#vec3: dot is (x + y) + z, so the zero sign follows that order:
// (-0*1 + -0*1) + 0*1 = (-0 + -0) + 0 = -0 + 0 = +0.
TEST(Texture, Vec3PinnedOrder) {
    EXPECT_TRUE(same_bits(dot({-0.0, -0.0, 0.0}, {1, 1, 1}), 0.0));
    EXPECT_TRUE(same_bits(dot({-0.0, -0.0, -0.0}, {1, 1, 1}), -0.0));
    // (1e308 + 1e308) + -1e308 overflows in the first sum; another order would not.
    EXPECT_EQ(dot({1e308, 1e308, -1e308}, {1, 1, 1}), kInf);
    // (1 + 1e16) + -1e16 = 1e16 + -1e16 = 0 (the 1 is absorbed first).
    EXPECT_EQ(dot({1, 1e16, -1e16}, {1, 1, 1}), 0.0);
    EXPECT_VEC3(cross({1, 0, 0}, {0, 1, 0}), 0.0, 0.0, 1.0);
    // Three divisions, never a * (1/s): 5 / 3 = 1.6666666666666667 but
    // 5 * (1/3) = 1.6666666666666665; 7 / 10 = 0.7 but 7 * 0.1 = 0.7000000000000001.
    Vec3 q = div({5, 7, 0}, 3);
    EXPECT_TRUE(same_bits(q.x, 5.0 / 3) && same_bits(q.y, 7.0 / 3));
    EXPECT_FALSE(same_bits(5.0 / 3, 5.0 * (1 / 3.0)));
    EXPECT_TRUE(same_bits(div({7, 0, 0}, 10).x, 0.7));
    EXPECT_FALSE(same_bits(7.0 * (1 / 10.0), 0.7));
    EXPECT_TRUE(same_bits(norm({3, 4, 0}), 5.0));
}

// spec/texture.md#floor-int32: floor toward -infinity, checked before the cast.
TEST(Texture, FloorInt32) {
    EXPECT_EQ(floor_int32(-0.5), -1);
    EXPECT_EQ(floor_int32(-0.0), 0);  // floor(-0.0) = -0.0, which converts to 0
    EXPECT_EQ(floor_int32(1.9), 1);
    EXPECT_EQ(floor_int32(2147483647.5), INT32_MAX);   // floor -> 2147483647
    EXPECT_EQ(floor_int32(-2147483648.0), INT32_MIN);
    // floor(-2147483648.5) = -2147483649 < INT32_MIN, though trunc_int32 accepts it.
    EXPECT_EQ(error_code([] { floor_int32(-2147483648.5); }), "out_of_range");
    EXPECT_EQ(trunc_int32(-2147483648.5), INT32_MIN);
    EXPECT_EQ(error_code([] { floor_int32(2147483648.0); }), "out_of_range");
    EXPECT_EQ(error_code([] { floor_int32(1e300); }), "out_of_range");
    EXPECT_EQ(error_code([] { floor_int32(kNaN); }), "invalid_argument");
    EXPECT_EQ(error_code([] { floor_int32(kInf); }), "out_of_range");
    EXPECT_EQ(error_code([] { floor_int32(-kInf); }), "out_of_range");
}

// spec/texture.md#cross-zero, lecture mode: (int)x truncates and C's % keeps the sign
// of the dividend, so every x < 25 is red.
TEST(Texture, StripesLectureCrossingZero) {
    EXPECT_EQ(stripes(0.0, L), StripeColor::Red);     // 0 % 50 = 0
    EXPECT_EQ(stripes(24.99, L), StripeColor::Red);   // 24
    EXPECT_EQ(stripes(25.0, L), StripeColor::Blue);   // 25, not < 25
    EXPECT_EQ(stripes(49.99, L), StripeColor::Blue);  // 49
    EXPECT_EQ(stripes(50.0, L), StripeColor::Red);    // 0
    EXPECT_EQ(stripes(-0.0, L), StripeColor::Red);    // (int)-0.0 = 0
    EXPECT_EQ(stripes(-0.99, L), StripeColor::Red);   // (int)-0.99 = 0: the 26-wide cell
    EXPECT_EQ(stripes(-26.0, L), StripeColor::Red);   // -26 % 50 = -26 < 25
    EXPECT_EQ(stripes(-49.0, L), StripeColor::Red);   // -49
    // trunc(-2147483648.99) = INT32_MIN, INT32_MIN % 50 = -48: red to the very end.
    EXPECT_EQ(stripes(-2147483648.99, L), StripeColor::Red);
    // 2147483647 % 50 = 2147483647 - 50 * 42949672 = 47: blue.
    EXPECT_EQ(stripes(2147483647.0, L), StripeColor::Blue);
    EXPECT_EQ(error_code([] { stripes(-2147483649.0, L); }), "out_of_range");
    EXPECT_EQ(error_code([] { stripes(kInf, L); }), "out_of_range");
    EXPECT_EQ(error_code([] { stripes(kNaN, L); }), "invalid_argument");
}

// Periodic mode: floor then floor_mod, red exactly on [50k, 50k + 25).
TEST(Texture, StripesPeriodic) {
    EXPECT_EQ(stripes(-0.5, P), StripeColor::Blue);   // floor -1, floor_mod 49
    EXPECT_EQ(stripes(-25.0, P), StripeColor::Blue);  // -25 % 50 = -25, + 50 = 25
    EXPECT_EQ(stripes(-25.5, P), StripeColor::Red);   // floor -26 -> 24
    EXPECT_EQ(stripes(-50.0, P), StripeColor::Red);   // 0
    EXPECT_EQ(stripes(-0.0, P), StripeColor::Red);    // floor(-0.0) -> 0
    // INT32_MIN % 50 = -48, + 50 = 2: red.
    EXPECT_EQ(stripes(-2147483648.0, P), StripeColor::Red);
    EXPECT_EQ(stripes(2147483647.5, P), StripeColor::Blue);  // floor -> ... 47
    EXPECT_EQ(error_code([] { stripes(-2147483648.5, P); }), "out_of_range");  // floor fails
    EXPECT_EQ(error_code([] { stripes(-kInf, P); }), "out_of_range");
}

// spec/texture.md#checks, erratum 1 (>= 25), and the four lecture-mode regions.
TEST(Texture, Checks) {
    EXPECT_EQ(checks(10, 10, L), CheckColor::Cyan);     // 10, 10: both < 25
    EXPECT_EQ(checks(30, 30, L), CheckColor::Cyan);     // both >= 25 (235 would fail)
    EXPECT_EQ(checks(30, 10, L), CheckColor::Magenta);  // 30 >= 25, 10 < 25
    EXPECT_EQ(checks(-30, 30, L), CheckColor::Magenta); // rx = -30 < 25, ry = 30
    EXPECT_EQ(checks(-30, 10, L), CheckColor::Cyan);    // x <= -1: horizontal stripes
    EXPECT_EQ(checks(-30, -30, L), CheckColor::Cyan);   // both <= -1: solid cyan
    EXPECT_EQ(checks(-30, 30, P), CheckColor::Magenta); // floor_mod 20, 30
    EXPECT_EQ(checks(-10, 30, P), CheckColor::Cyan);    // 40, 30: same side
    EXPECT_EQ(checks(-30, -30, P), CheckColor::Cyan);   // 20, 20
    EXPECT_EQ(error_code([] { checks(0, kNaN, L); }), "invalid_argument");
    // NaN y is invalid_argument even with an infinite x: validation comes first.
    EXPECT_EQ(error_code([] { checks(kInf, kNaN, L); }), "invalid_argument");
    EXPECT_EQ(error_code([] { checks(0, -kInf, P); }), "out_of_range");
}

// spec/texture.md#tile: lecture mode returns C's negative index.
TEST(Texture, Tile) {
    EXPECT_TEXEL(tile(-7, 0, 30, 30, L), -7, 0);     // -7 % 30 = -7
    EXPECT_TEXEL(tile(-7, 0, 30, 30, P), 23, 0);     // floor_mod(-7, 30) = 23
    EXPECT_TEXEL(tile(45.7, 25.2, 30, 20, L), 15, 5);  // trunc 45, 25
    EXPECT_TEXEL(tile(-0.5, -0.5, 30, 20, L), 0, 0);   // trunc -> 0
    EXPECT_TEXEL(tile(-0.5, -0.5, 30, 20, P), 29, 19); // floor -> -1
    // int32 extremes: INT32_MIN % INT32_MAX = -1 (C), floor_mod = INT32_MAX - 1;
    // INT32_MAX % INT32_MAX = 0.
    EXPECT_TEXEL(tile(-2147483648.0, 2147483647.0, 2147483647, 2147483647, L), -1, 0);
    EXPECT_TEXEL(tile(-2147483648.0, 2147483647.0, 2147483647, 2147483647, P), 2147483646, 0);
    EXPECT_TEXEL(tile(5, 5, 1, 1, L), 0, 0);
    for (int64_t bad : {int64_t{0}, int64_t{-3}, int64_t{2147483648}})
        EXPECT_EQ(error_code([&] { tile(0, 0, bad, 1, L); }), "invalid_argument") << bad;
    EXPECT_EQ(error_code([] { tile(0, 0, 1, INT64_MIN, L); }), "invalid_argument");
    // A bad dimension is invalid_argument even when x would be out of range.
    EXPECT_EQ(error_code([] { tile(kInf, 0, 0, 1, L); }), "invalid_argument");
    EXPECT_EQ(error_code([] { tile(kInf, 0, 1, 1, L); }), "out_of_range");
}

// spec/texture.md#stretch, region [0, 100] x [0, 50] onto 10 x 5.
TEST(Texture, Stretch) {
    const Window R{0, 0, 100, 50};
    EXPECT_TEXEL(stretch(0, 50, R, 10, 5), 0, 0);   // top-left
    // x = xmax: tx = 1 * 10 = 10 >= 10 -> 9; y = ymin: ty = 5 >= 5 -> 4.
    EXPECT_TEXEL(stretch(100, 0, R, 10, 5), 9, 4);
    // (55, 20): sx = 55/100 = 0.55, tx = 5.5000000000000004 -> 5; oy = 30,
    // sy = 30/50 = 0.59999999999999998, ty = 0.59999999999999998 * 5 rounds to 3.0 -> 3.
    EXPECT_TEXEL(stretch(55, 20, R, 10, 5), 5, 3);
    EXPECT_TEXEL(stretch(-10, 60, R, 10, 5), 0, 0);   // outside: clamped, t < 0
    EXPECT_TEXEL(stretch(200, -10, R, 10, 5), 9, 4);  // t >= n
    // -0.0: ox = -0.0 - 0 = -0.0, tx = -0.0: not < 0, floor(-0.0) -> 0.
    EXPECT_TEXEL(stretch(-0.0, 50, R, 10, 5), 0, 0);
    // Divide first: x = 0.6 in [0, 3] onto 5 columns. sx = 0.6 / 3 = 0.19999999999999998,
    // tx = 0.9999999999999999 -> 0 (the exact t, 0.59999999999999997779.../3*5, is below
    // 1 too). Multiplying first gives (0.6 * 5) / 3 = 3 / 3 = 1 -> column 1.
    EXPECT_TEXEL(stretch(0.6, 0.5, {0, 0, 3, 1}, 5, 1), 0, 0);
    EXPECT_EQ((0.6 * 5) / 3, 1.0);
    EXPECT_EQ(error_code([] { stretch(5, 5, {0, 0, 0, 10}, 1, 1); }), "degenerate");
    EXPECT_EQ(error_code([] { stretch(5, 5, {0, 0, 10, 0}, 1, 1); }), "degenerate");
    EXPECT_EQ(error_code([] { stretch(5, 5, {10, 0, 0, 10}, 1, 1); }), "invalid_argument");
    EXPECT_EQ(error_code([&] { stretch(kInf, 5, R, 1, 1); }), "invalid_argument");  // finite()
    EXPECT_EQ(error_code([] { stretch(5, 5, {-kInf, 0, 0, 10}, 1, 1); }), "invalid_argument");
    EXPECT_EQ(error_code([&] { stretch(5, 5, R, 0, 1); }), "invalid_argument");
    // rw = 1e308 - -1e308 overflows: out_of_range before the degenerate test.
    EXPECT_EQ(error_code([] { stretch(1e308, 0, {-1e308, 0, 1e308, 0}, 1, 1); }),
              "out_of_range");
    // rw = 1e308 is finite, ox = 1e308 - -1e308 is not.
    EXPECT_EQ(error_code([] { stretch(1e308, 0, {-1e308, 0, 0, 1}, 1, 1); }), "out_of_range");
}

const Image kImage3x2{3, 2, 3, 255,
                      {255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30, 128, 64, 32, 255, 255, 255}};

// spec/texture.md#sample: [h][v] is column h, row v, pixels[(v * width + h) * channels].
TEST(Texture, Sample) {
    RGB c = sample(kImage3x2, 2, 0, 1.0);  // base 6: (0, 0, 255)
    EXPECT_TRUE(same_bits(c.r, 0.0) && same_bits(c.g, 0.0) && same_bits(c.b, 1.0));
    // h = 0, v = 1: base (1 * 3 + 0) * 3 = 9: 10/255, 20/255, 30/255 (not row 0, col 1).
    c = sample(kImage3x2, 0, 1, 1.0);
    EXPECT_TRUE(same_bits(c.r, 10.0 / 255) && same_bits(c.g, 20.0 / 255) &&
                same_bits(c.b, 30.0 / 255));
    // 2 * (128/255) = 1.0039... > 1 -> 1.0; 2 * (64/255) = 0.50196...; a product of the
    // quotient, not (2 * 128) / 255.
    c = sample(kImage3x2, 1, 1, 2.0);
    EXPECT_EQ(c.r, 1.0);
    EXPECT_TRUE(same_bits(c.g, 2.0 * (64.0 / 255)));
    // A negative factor: -1 * 1 = -1 <= 0 -> +0.0, and -1 * 0 = -0.0 <= 0 -> +0.0.
    c = sample(kImage3x2, 0, 0, -1.0);
    EXPECT_TRUE(same_bits(c.r, 0.0) && same_bits(c.g, 0.0) && same_bits(c.b, 0.0));
    c = sample(kImage3x2, 2, 1, -0.0);  // -0.0 * 1 = -0.0 -> +0.0
    EXPECT_TRUE(same_bits(c.r, 0.0));
    // Gray, maxval 65535: one sample for all three; 65535 / 65535 = 1.
    Image gray{2, 1, 1, 65535, {65535, 32768}};
    c = sample(gray, 1, 0, 1.0);
    EXPECT_TRUE(same_bits(c.r, 32768.0 / 65535) && same_bits(c.g, c.r) && same_bits(c.b, c.r));
    EXPECT_EQ(sample(gray, 0, 0, 1.0).g, 1.0);
    EXPECT_EQ(clip_unit(1.0), 1.0);
    EXPECT_EQ(clip_unit(std::nextafter(1.0, 2.0)), 1.0);
    EXPECT_TRUE(same_bits(clip_unit(5e-324), 5e-324));
}

TEST(Texture, SampleErrors) {
    const int64_t bad[][2] = {{-1, 0}, {3, 0}, {0, 2}, {0, -1}, {INT64_MAX, 0}, {INT64_MIN, 0}};
    for (const auto &hv : bad)
        EXPECT_EQ(error_code([&] { sample(kImage3x2, hv[0], hv[1], 1.0); }), "out_of_range")
            << hv[0] << ", " << hv[1];
    // A 0 x 2 image is valid; every index into it is out of range.
    EXPECT_EQ(error_code([] { sample({0, 2, 3, 255, {}}, 0, 0, 1.0); }), "out_of_range");
    EXPECT_EQ(error_code([] { sample(kImage3x2, 0, 0, kNaN); }), "invalid_argument");
    EXPECT_EQ(error_code([] { sample(kImage3x2, 0, 0, kInf); }), "invalid_argument");
    // Invalid images are invalid_argument even with a bad index.
    EXPECT_EQ(error_code([] { sample({1, 1, 2, 255, {0, 0}}, 9, 9, 1.0); }), "invalid_argument");
    EXPECT_EQ(error_code([] { sample({1, 1, 1, 0, {0}}, 0, 0, 1.0); }), "invalid_argument");
    EXPECT_EQ(error_code([] { sample({1, 1, 1, 65536, {0}}, 0, 0, 1.0); }), "invalid_argument");
    EXPECT_EQ(error_code([] { sample({1, 1, 1, 255, {256}}, 0, 0, 1.0); }), "invalid_argument");
    EXPECT_EQ(error_code([] { sample({1, 1, 1, 255, {-1}}, 0, 0, 1.0); }), "invalid_argument");
    EXPECT_EQ(error_code([] { sample({2, 1, 1, 255, {0}}, 0, 0, 1.0); }), "invalid_argument");
    EXPECT_EQ(error_code([] { sample({-1, 1, 1, 255, {}}, 0, 0, 1.0); }), "invalid_argument");
    // (2^31 - 1)^2 * 3 does not fit int64: the length check must not overflow.
    EXPECT_EQ(error_code([] { sample({2147483647, 2147483647, 3, 255, {}}, 0, 0, 1.0); }),
              "invalid_argument");
}

// spec/texture.md#plane-basis. n = (0,0,2), P0 = (1,1,0), P1 = (4,5,0): nn = 4,
// N = (0/2, 0/2, 2/2) = (0, 0, 1); d = (3, 4, 0), dd = 25; k = (0 + 0) + 0 = 0;
// w = (3 - 0*0, 4 - 0*0, 0 - 0*1) = (3, 4, 0), k2 = 0, ww = 25, u = (3/5, 4/5, 0/5);
// v = N x u = (0*0 - 1*0.8, 1*0.6 - 0*0, 0*0.8 - 0*0.6) = (-0.8, 0.6, 0 - 0 = +0).
TEST(Uv, PlaneBasisAxis) {
    PlaneBasis b = plane_basis({0, 0, 2}, {1, 1, 0}, {4, 5, 0});
    EXPECT_VEC3(b.u, 0.6, 0.8, 0.0);
    EXPECT_VEC3(b.v, -0.8, 0.6, 0.0);
    EXPECT_VEC3(b.n, 0.0, 0.0, 1.0);
    // P1 off the plane: d = (3, 4, 12), k = 12, w = (3 - 12*0, 4 - 12*0, 12 - 12*1).
    b = plane_basis({0, 0, 1}, {0, 0, 0}, {3, 4, 12});
    EXPECT_VEC3(b.u, 0.6, 0.8, 0.0);
}

// The signs of zero go where IEEE puts them.
TEST(Uv, PlaneBasisSignsOfZero) {
    // d.z = -0.0 - 0.0 = -0.0; k = (3*0 + 4*0) + -0*1 = 0 + -0 = +0; w.z = -0 - 0*1 = -0
    // (twice), u.z = -0/5 = -0.0; v.z = 0*0.8 - 0*0.6 = +0; v.x = 0*-0 - 1*0.8 = -0.8.
    PlaneBasis b = plane_basis({0, 0, 1}, {0, 0, 0}, {3, 4, -0.0});
    EXPECT_VEC3(b.u, 0.6, 0.8, -0.0);
    EXPECT_VEC3(b.v, -0.8, 0.6, 0.0);
    // n.x = -0.0: N.x = -0/2 = -0.0 survives into the result; v.z = N.x*u.y - N.y*u.x =
    // -0*0.8 - 0*0.6 = -0 - 0 = -0.0.
    b = plane_basis({-0.0, 0, 2}, {1, 1, 0}, {4, 5, 0});
    EXPECT_VEC3(b.n, -0.0, 0.0, 1.0);
    EXPECT_VEC3(b.u, 0.6, 0.8, 0.0);
    EXPECT_VEC3(b.v, -0.8, 0.6, -0.0);
}

TEST(Uv, PlaneBasisErrors) {
    EXPECT_EQ(error_code([] { plane_basis({0, 0, 0}, {0, 0, 0}, {1, 0, 0}); }), "degenerate");
    EXPECT_EQ(error_code([] { plane_basis({0, 0, 1}, {1, 2, 3}, {1, 2, 3}); }), "degenerate");
    // P1 = P0 up to the sign of zero: d = (0 - -0, ...) = 0.
    EXPECT_EQ(error_code([] { plane_basis({0, 0, 1}, {-0.0, 0, 0}, {0, 0, 0}); }), "degenerate");
    EXPECT_EQ(error_code([] { plane_basis({0, 0, 1}, {0, 0, 0}, {0, 0, 5}); }), "degenerate");
    // nn = 1e-320 is subnormal: too few bits to normalise.
    EXPECT_EQ(error_code([] { plane_basis({1e-160, 0, 0}, {0, 0, 0}, {0, 1, 0}); }),
              "degenerate");
    // nn = 1e400 overflows; so does d = 1e308 - -1e308.
    EXPECT_EQ(error_code([] { plane_basis({1e200, 0, 0}, {0, 0, 0}, {0, 1, 0}); }),
              "out_of_range");
    EXPECT_EQ(error_code([] { plane_basis({0, 0, 1}, {-1e308, 0, 0}, {1e308, 0, 0}); }),
              "out_of_range");
    EXPECT_EQ(error_code([] { plane_basis({0, 0, kNaN}, {0, 0, 0}, {0, 1, 0}); }),
              "invalid_argument");
}

// spec/texture.md#plane-coords: P = (4,6,3), P0 = (1,2,3), u = x, v = y: d = (3,4,0),
// a = (3*1 + 4*0) + 0*0 = 3, b = (3*0 + 4*1) + 0*0 = 4; off the plane, the same.
TEST(Uv, PlaneCoords) {
    Point2 c = plane_coords({4, 6, 3}, {1, 2, 3}, {1, 0, 0}, {0, 1, 0});
    EXPECT_TRUE(same_bits(c.x, 3.0) && same_bits(c.y, 4.0));
    c = plane_coords({4, 6, 100}, {1, 2, 3}, {1, 0, 0}, {0, 1, 0});
    EXPECT_TRUE(same_bits(c.x, 3.0) && same_bits(c.y, 4.0));
    // d = (-0.0 - 0, ...) = (-0, -0, -0): a = (-0*1 + -0*0) + -0*0 = -0.0.
    c = plane_coords({-0.0, -0.0, -0.0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    EXPECT_TRUE(same_bits(c.x, -0.0) && same_bits(c.y, -0.0));
    EXPECT_EQ(error_code([] { plane_coords({0, 0, 0}, {0, 0, 0}, {2, 0, 0}, {0, 1, 0}); }),
              "degenerate");  // |u| = 2
    EXPECT_EQ(error_code([] { plane_coords({0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {1, 0, 0}); }),
              "degenerate");  // u = v
    // uu = 1e400 overflows: the not(<=) makes it a bad basis, not out_of_range.
    EXPECT_EQ(error_code([] { plane_coords({0, 0, 0}, {0, 0, 0}, {1e200, 0, 0}, {0, 1, 0}); }),
              "degenerate");
    EXPECT_EQ(error_code([] { plane_coords({1e308, 0, 0}, {-1e308, 0, 0}, {1, 0, 0},
                                           {0, 1, 0}); }),
              "out_of_range");
}

// spec/texture.md#triangle: A = (0,0,0), B = (4,0,0), C = (0,4,0), texture (0,0), (1,0),
// (0,1): v0 = (4,0,0), v1 = (0,4,0), d00 = 16, d01 = 0, d11 = 16, denom = 256 - 0.
TEST(Uv, Triangle) {
    const Vec3 A{0, 0, 0}, B{4, 0, 0}, C{0, 4, 0};
    const Point2 ta{0, 0}, tb{1, 0}, tc{0, 1};
    // P = B: d20 = 16, d21 = 0; beta = (16*16 - 0*0)/256 = 1, gamma = (0 - 0)/256 = +0.
    TriangleUV r = triangle(A, B, C, B, ta, tb, tc);
    EXPECT_TRUE(same_bits(r.bary[0], 0.0) && same_bits(r.bary[1], 1.0) &&
                same_bits(r.bary[2], 0.0));
    EXPECT_TRUE(same_bits(r.uv.x, 1.0) && same_bits(r.uv.y, 0.0));
    EXPECT_TRUE(r.inside);
    // P = (2,0,0) on edge AB: d20 = 8, beta = 128/256 = 0.5, gamma = 0, alpha = 0.5:
    // the closed triangle keeps it.
    r = triangle(A, B, C, {2, 0, 0}, ta, tb, tc);
    EXPECT_EQ(r.bary[0], 0.5);
    EXPECT_EQ(r.bary[1], 0.5);
    EXPECT_TRUE(r.inside);
    // P = (4,4,0): d20 = d21 = 16, beta = gamma = 1, alpha = (1 - 1) - 1 = -1: outside;
    // uv extrapolated: s = (-1*0 + 1*1) + 1*0 = 1, t = (-1*0 + 1*0) + 1*1 = 1.
    r = triangle(A, B, C, {4, 4, 0}, ta, tb, tc);
    EXPECT_EQ(r.bary[0], -1.0);
    EXPECT_FALSE(r.inside);
    EXPECT_TRUE(same_bits(r.uv.x, 1.0) && same_bits(r.uv.y, 1.0));
    // P = A, texture coordinates with signs: s = (1*-0 + 0*-1) + 0*-1 = (-0 + -0) + -0.
    r = triangle(A, B, C, A, {-0.0, 0}, {-1, 0}, {-1, 0});
    EXPECT_TRUE(same_bits(r.uv.x, -0.0));
}

// A weight of -0.0 is inside (-0.0 >= 0). A = (2,2,0), B = (-2,-2,-0.0), C = (-2,1,0),
// P = (2,2,-1) = A moved along the normal: v0 = (-4,-4,-0.0), v1 = (-4,-1,0),
// v2 = (0,0,-1); d00 = 32, d01 = (16 + 4) + -0*0 = 20, d11 = 17;
// d20 = (0*-4 + 0*-4) + -1*-0 = (-0 + -0) + 0 = +0, d21 = (-0 + -0) + -1*0 = -0;
// denom = 544 - 400 = 144; beta = (17*0 - 20*-0)/144 = (0 - -0)/144 = +0;
// gamma = (32*-0 - 20*0)/144 = (-0 - 0)/144 = -0.0; alpha = (1 - 0) - -0 = 1.
TEST(Uv, TriangleNegativeZeroWeight) {
    TriangleUV r = triangle({2, 2, 0}, {-2, -2, -0.0}, {-2, 1, 0}, {2, 2, -1}, {0, 0}, {1, 0},
                            {0, 1});
    EXPECT_TRUE(same_bits(r.bary[0], 1.0));
    EXPECT_TRUE(same_bits(r.bary[1], 0.0));
    EXPECT_TRUE(same_bits(r.bary[2], -0.0));
    EXPECT_TRUE(r.inside);
}

TEST(Uv, TriangleErrors) {
    const Point2 t0{0, 0};
    // Coincident B = A: d00 = 0, m = 0, denom = 0 <= 0.
    EXPECT_EQ(error_code([&] { triangle({0, 0, 0}, {0, 0, 0}, {0, 4, 0}, {1, 1, 0}, t0, t0, t0); }),
              "degenerate");
    // Collinear: C = 2B, d01^2 = d00 * d11 exactly.
    EXPECT_EQ(error_code([&] { triangle({0, 0, 0}, {1, 1, 0}, {2, 2, 0}, {1, 1, 0}, t0, t0, t0); }),
              "degenerate");
    // d00 * d11 = 1e400 overflows.
    EXPECT_EQ(error_code([&] {
                  triangle({0, 0, 0}, {1e200, 0, 0}, {0, 1e200, 0}, {0, 0, 0}, t0, t0, t0);
              }),
              "out_of_range");
    EXPECT_EQ(error_code([&] {
                  triangle({0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {1, 1, 0}, t0, {kInf, 0}, t0);
              }),
              "invalid_argument");
}

// spec/texture.md#sphere: the unit sphere at the origin on a 101 x 51 image, so
// h = 100 - trunc(hr) and v = 50 - trunc(vr) after the clamps.
TEST(Uv, SpherePolesAndSeam) {
    const Vec3 O{0, 0, 0};
    constexpr auto LEC = SphereVariant::Lecture;
    constexpr auto A2 = SphereVariant::Atan2;
    // North pole: acos(1) = +0, vr = 0 -> v = 50; x = z = 0: theta = 0,
    // hr = (0 + pi/2) * 101 / pi = 50.5 (+- a rounding) -> 50 -> h = 50.
    EXPECT_TEXEL(sphere(O, 1, {0, 1, 0}, 101, 51, LEC), 50, 50);
    // South pole: vr = 51 or a hair below; either way v = 50 before the flip -> 0.
    EXPECT_TEXEL(sphere(O, 1, {0, -1, 0}, 101, 51, A2), 50, 0);
    // y/R = 1.000000000001 is within the tolerance; the clamp keeps acos off NaN.
    EXPECT_TEXEL(sphere(O, 1, {0, 1.000000000001, 0}, 101, 51, LEC), 50, 50);
    // atan2 seam: x = -0.0 becomes +0.0, atan2(+0, -1) = +pi, hr = 2pi*101/2pi = 101
    // -> clamp 100 -> h = 0. Without the rule atan2(-0, -1) = -pi gives h = 100.
    EXPECT_TEXEL(sphere(O, 1, {-0.0, 0, -1}, 101, 51, A2), 0, 25);
    EXPECT_TEXEL(sphere(O, 1, {-1e-300, 0, -1}, 101, 51, A2), 100, 25);  // just left of it
}

TEST(Uv, SphereLectureZEqualsZero) {
    const Vec3 O{0, 0, 0};
    constexpr auto LEC = SphereVariant::Lecture;
    // z = 0, x > 0 (erratum 3): theta = pi/2, hr = (pi * 101) / pi = 101 -> clamp 100
    // -> h = 0; phi is kept: acos(0.8) * 51 / pi = 10.446... -> v = 40.
    EXPECT_TEXEL(sphere(O, 1, {0.6, 0.8, 0}, 101, 51, LEC), 0, 40);
    EXPECT_TEXEL(sphere(O, 1, {1, 0, -0.0}, 101, 51, LEC), 0, 25);    // dz == 0 for -0.0
    EXPECT_TEXEL(sphere(O, 1, {-1, 0, 0}, 101, 51, LEC), 100, 25);    // theta = -pi/2
    // A subnormal z: 1 / 5e-324 = +Infinity, atan = pi/2: the same as z = 0; and the
    // mirror -5e-324 gives -pi/2.
    EXPECT_TEXEL(sphere(O, 1, {1, 0, 5e-324}, 101, 51, LEC), 0, 25);
    EXPECT_TEXEL(sphere(O, 1, {1, 0, -5e-324}, 101, 51, LEC), 100, 25);
    // The back hemisphere is the front turned half a turn: (x,y,z) ~ (-x,y,-z).
    EXPECT_TEXEL(sphere(O, 1, {0.6, 0, 0.8}, 101, 51, LEC), 29, 25);
    EXPECT_TEXEL(sphere(O, 1, {-0.6, 0, -0.8}, 101, 51, LEC), 29, 25);
    EXPECT_TEXEL(sphere(O, 1, {0.6, 0, -0.8}, 101, 51, LEC), 71, 25);
}

// int32 dimensions: hr = (pi/2 * 2147483647) / pi = 1073741823.5 -> 1073741823,
// h = 2147483646 - 1073741823; vr = 0 -> v = 2147483646. Every int stays in int32.
TEST(Uv, SphereInt32Dimensions) {
    EXPECT_TEXEL(sphere({0, 0, 0}, 1, {0, 1, 0}, 2147483647, 2147483647, SphereVariant::Lecture),
                 1073741823, 2147483646);
    EXPECT_TEXEL(sphere({0, 0, 0}, 1, {0, 1, 0}, 1, 1, SphereVariant::Atan2), 0, 0);
}

TEST(Uv, SphereErrors) {
    const Vec3 O{0, 0, 0};
    constexpr auto LEC = SphereVariant::Lecture;
    EXPECT_EQ(error_code([&] { sphere(O, 1, {0, 1.00001, 0}, 1, 1, LEC); }), "degenerate");
    EXPECT_EQ(error_code([&] { sphere(O, 1, O, 1, 1, LEC); }), "degenerate");  // s = 0
    EXPECT_EQ(error_code([&] { sphere(O, 0, O, 1, 1, LEC); }), "degenerate");
    EXPECT_EQ(error_code([&] { sphere(O, -1, {0, 1, 0}, 1, 1, LEC); }), "degenerate");
    EXPECT_EQ(error_code([&] { sphere(O, kNaN, {0, 1, 0}, 1, 1, LEC); }), "invalid_argument");
    EXPECT_EQ(error_code([&] { sphere(O, 1, {0, 1, 0}, 0, 1, LEC); }), "invalid_argument");
    // s = 1e400 overflows (out_of_range comes before the radius test).
    EXPECT_EQ(error_code([&] { sphere(O, -1, {1e200, 0, 0}, 1, 1, LEC); }), "out_of_range");
    EXPECT_EQ(error_code([&] { sphere({-1e308, 0, 0}, 1, {1e308, 0, 0}, 1, 1, LEC); }),
              "out_of_range");
    // s = 1e-320 is subnormal: degenerate, however small the radius.
    EXPECT_EQ(error_code([&] { sphere(O, 1e-160, {1e-160, 0, 0}, 1, 1, LEC); }), "degenerate");
}

TEST(TextureWire, OpTableHasTheNineOps) {
    std::vector<std::string> names;
    for (const auto &e : wire::op_table())
        if (e.first.rfind("texture.", 0) == 0 || e.first.rfind("uv.", 0) == 0)
            names.push_back(e.first);
    EXPECT_EQ(names, (std::vector<std::string>{"texture.checks", "texture.sample",
                                               "texture.stretch", "texture.stripes",
                                               "texture.tile", "uv.plane_basis",
                                               "uv.plane_coords", "uv.sphere", "uv.triangle"}));
}

// The wire bindings: int64 tokens, dimensions, image decoding.
TEST(TextureWire, IntegerTokens) {
    using wire::json;
    const auto &ops = wire::op_table();
    json img = {{"width", 1}, {"height", 1}, {"channels", 1}, {"maxval", 255}, {"pixels", {51}}};
    auto call = [&](const char *op, const std::string &args) {
        return error_code([&] { ops.at(op)(json::parse(args)); });
    };
    std::string base = R"({"image": )" + img.dump() + R"(, "full_factor": 1, )";
    EXPECT_EQ(ops.at("texture.sample")(json::parse(base + R"("h": 0, "v": -0})")).dump(),
              "[0.2,0.2,0.2]");  // 51/255 = 0.2; the token -0 is the integer 0
    // Beyond int64: not wrapped (to INT64_MIN) nor read as a double.
    EXPECT_EQ(call("texture.sample", base + R"("h": 9223372036854775808, "v": 0})"),
              "invalid_argument");
    EXPECT_EQ(call("texture.sample", base + R"("h": -9223372036854775809, "v": 0})"),
              "invalid_argument");
    EXPECT_EQ(call("texture.sample", base + R"("h": 18446744073709551616, "v": 0})"),
              "invalid_argument");
    EXPECT_EQ(call("texture.sample", base + R"("h": 9223372036854775807, "v": 0})"),
              "out_of_range");
    EXPECT_EQ(call("texture.sample", base + R"("h": -9223372036854775808, "v": 0})"),
              "out_of_range");
    EXPECT_EQ(call("texture.sample", base + R"("h": 0.0, "v": 0})"), "invalid_argument");
    EXPECT_EQ(call("texture.sample", base + R"("h": true, "v": 0})"), "invalid_argument");
    for (const char *w : {"0", "-3", "5.0", "2147483648", "true", "\"5\"", "1e3"})
        EXPECT_EQ(call("texture.tile", std::string(R"({"x": 0, "y": 0, "height": 1, )") +
                                           R"("mode": "lecture", "width": )" + w + "}"),
                  "invalid_argument")
            << w;
    EXPECT_EQ(ops.at("texture.tile")(json::parse(R"({"x": -7, "y": 0, "width": 2147483647,
                  "height": 30, "mode": "lecture"})")).dump(),
              "[-7,0]");
}

TEST(TextureWire, ImageDecoding) {
    using wire::json;
    Image img = wire::as_image(json::parse(R"({"width": 2, "height": 1, "channels": 1,
        "maxval": 9, "pixels": [3, 9], "comment": "ignored"})"),
                                     "image");
    EXPECT_EQ(img.width, 2);
    EXPECT_EQ(img.maxval, 9);
    EXPECT_EQ(img.pixels, (std::vector<int64_t>{3, 9}));
    for (const char *bad :
         {R"([1, 1, 1, 255, [0]])", R"({"width": 1, "height": 1, "channels": 1, "pixels": [0]})",
          R"({"width": 1, "height": 1, "channels": 1, "maxval": 255, "pixels": 0})",
          R"({"width": 1, "height": 1, "channels": 1, "maxval": 255, "pixels": [0.0]})",
          R"({"width": 1.0, "height": 1, "channels": 1, "maxval": 255, "pixels": [0]})",
          R"({"width": 1, "height": 1, "channels": 1, "maxval": 255, "pixels": [true]})"})
        EXPECT_EQ(error_code([&] { wire::as_image(json::parse(bad), "image"); }),
                  "invalid_argument")
            << bad;
}

TEST(TextureWire, ResultsEncodeAsTheCatalogueSays) {
    using wire::json;
    const auto &ops = wire::op_table();
    EXPECT_EQ(ops.at("texture.stripes")({{"x", -0.5}, {"mode", "periodic"}}).dump(), R"("blue")");
    EXPECT_EQ(ops.at("texture.checks")({{"x", 30}, {"y", 30}, {"mode", "lecture"}}).dump(),
              R"("cyan")");
    EXPECT_EQ(ops.at("uv.plane_basis")(json::parse(R"({"n": [0, 0, 1], "p0": [0, 0, 0],
                  "p1": [3, 4, -0.0]})")).dump(),
              R"({"n":[0.0,0.0,1.0],"u":[0.6,0.8,-0.0],"v":[-0.8,0.6,0.0]})");
    EXPECT_EQ(ops.at("uv.triangle")(json::parse(R"({"a": [0, 0, 0], "b": [4, 0, 0],
                  "c": [0, 4, 0], "p": [2, 0, 0], "ta": [0, 0], "tb": [1, 0], "tc": [0, 1]})"))
                  .dump(),
              R"({"bary":[0.5,0.5,0.0],"inside":true,"uv":[0.5,0.0]})");
    EXPECT_EQ(ops.at("uv.sphere")(json::parse(R"({"center": [0, 0, 0], "radius": 1,
                  "point": [0, 1, 0], "width": 101, "height": 51, "variant": "atan2"})")).dump(),
              "[50,50]");
    EXPECT_EQ(error_code([&] {
                  ops.at("uv.sphere")(json::parse(R"({"center": [0, 0, 0], "radius": 1,
                      "point": [0, 1, 0], "width": 101, "height": 51, "variant": "Atan2"})"));
              }),
              "invalid_argument");
}

}  // namespace
