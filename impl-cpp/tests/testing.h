#pragma once
// Helpers shared by the unit tests: bit-exact double comparison (the spec's `exact`
// comparator: -0.0 != 0.0) and the error code a call throws.

#include <cstdint>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "cgref/errors.h"

namespace cgtest {

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline uint64_t bits(double d) {
    uint64_t u;
    std::memcpy(&u, &d, sizeof u);
    return u;
}

// The code of the CgError f throws, or "none".
template <typename F>
std::string error_code(F f) {
    try {
        f();
    } catch (const cgref::CgError &e) {
        return e.code;
    }
    return "none";
}

}  // namespace cgtest

// Both evaluate their first argument once, so it may be a call.
#define EXPECT_POINT(p, X, Y)                                                              \
    do {                                                                                   \
        const auto p_ = (p);                                                               \
        EXPECT_TRUE(cgtest::same_bits(p_.x, (X)) && cgtest::same_bits(p_.y, (Y)))          \
            << "got (" << p_.x << ", " << p_.y << "), want (" << (X) << ", " << (Y) << ")"; \
    } while (0)

#define EXPECT_VEC3(a, X, Y, Z)                                                            \
    do {                                                                                   \
        const auto a_ = (a);                                                               \
        EXPECT_TRUE(cgtest::same_bits(a_.x, (X)) && cgtest::same_bits(a_.y, (Y)) &&        \
                    cgtest::same_bits(a_.z, (Z)))                                          \
            << "got (" << a_.x << ", " << a_.y << ", " << a_.z << "), want (" << (X)       \
            << ", " << (Y) << ", " << (Z) << ")";                                          \
    } while (0)
