// spec/numerics.md#integer-semantics and the clamp conventions of spec/clip.md.
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "cgref/errors.h"
#include "cgref/numerics.h"

using namespace cgref;

namespace {

std::string error_code(double x) {
    try {
        trunc_int32(x);
    } catch (const CgError &e) {
        return e.code;
    }
    return "none";
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Numerics, TruncInt32RoundsTowardZero) {
    EXPECT_EQ(trunc_int32(-0.5), 0);
    EXPECT_EQ(trunc_int32(-1.5), -1);
    EXPECT_EQ(trunc_int32(1.9), 1);
    EXPECT_EQ(trunc_int32(-0.0), 0);
}

TEST(Numerics, TruncInt32Limits) {
    EXPECT_EQ(trunc_int32(2147483647.0), INT32_MAX);
    EXPECT_EQ(trunc_int32(2147483647.75), INT32_MAX);  // trunc -> 2147483647
    EXPECT_EQ(trunc_int32(-2147483648.0), INT32_MIN);
    EXPECT_EQ(trunc_int32(-2147483648.75), INT32_MIN);  // trunc -> -2147483648
    EXPECT_EQ(error_code(2147483648.0), "out_of_range");
    EXPECT_EQ(error_code(-2147483649.0), "out_of_range");
    EXPECT_EQ(error_code(1e300), "out_of_range");
}

TEST(Numerics, TruncInt32NonFinite) {
    EXPECT_EQ(error_code(kNaN), "invalid_argument");  // NaN is checked first
    EXPECT_EQ(error_code(kInf), "out_of_range");
    EXPECT_EQ(error_code(-kInf), "out_of_range");
}

TEST(Numerics, CRemHasTheSignOfTheDividend) {
    EXPECT_EQ(c_rem(-7, 30), -7);
    EXPECT_EQ(c_rem(7, -30), 7);
    EXPECT_EQ(c_rem(-7, -30), -7);
    EXPECT_EQ(c_rem(37, 30), 7);
    EXPECT_EQ(c_rem(-37, 30), -7);
    EXPECT_EQ(c_rem(INT64_MIN, -1), 0);
    EXPECT_THROW(c_rem(1, 0), std::domain_error);
}

TEST(Numerics, FloorModIsPeriodic) {
    EXPECT_EQ(floor_mod(-7, 30), 23);
    EXPECT_EQ(floor_mod(7, 30), 7);
    EXPECT_EQ(floor_mod(-30, 30), 0);
    EXPECT_EQ(floor_mod(-31, 30), 29);
    EXPECT_EQ(floor_mod(INT64_MIN, INT64_MAX), INT64_MAX - 1);  // no overflow
    EXPECT_THROW(floor_mod(1, 0), std::domain_error);
    EXPECT_THROW(floor_mod(1, -3), std::domain_error);
}

TEST(Numerics, FloorDivRoundsDown) {
    EXPECT_EQ(floor_div(-7, 30), -1);
    EXPECT_EQ(floor_div(7, 30), 0);
    EXPECT_EQ(floor_div(-7, -30), 0);
    EXPECT_EQ(floor_div(7, -30), -1);
    EXPECT_EQ(floor_div(-60, 30), -2);
    EXPECT_THROW(floor_div(INT64_MIN, -1), std::domain_error);
}

TEST(Numerics, ClampKeepsTheZeroGiven) {
    // -0.0 < 0.0 is false and -0.0 > 1.0 is false, so v itself (-0.0) is returned.
    EXPECT_TRUE(std::signbit(clamp(-0.0, 0.0, 1.0)));
    // 0.0 < -0.0 is false: v (0.0) is returned, not lo.
    EXPECT_FALSE(std::signbit(clamp(0.0, -0.0, 1.0)));
    EXPECT_EQ(clamp(-1.0, 0.0, 1.0), 0.0);
    EXPECT_EQ(clamp(2.0, 0.0, 1.0), 1.0);
}

TEST(Numerics, ClampBetweenEitherOrder) {
    EXPECT_EQ(clamp_between(5.0, 10.0, 0.0), 5.0);
    EXPECT_EQ(clamp_between(-1.0, 10.0, 0.0), 0.0);
    EXPECT_EQ(clamp_between(11.0, 10.0, 0.0), 10.0);
    EXPECT_EQ(clamp_between(11.0, 0.0, 10.0), 10.0);
}

}  // namespace
