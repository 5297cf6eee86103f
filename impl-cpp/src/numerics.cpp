#include "cgref/numerics.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "cgref/errors.h"

namespace cgref {

std::string format_double(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

double clamp(double v, double lo, double hi) {
    if (v < lo) return lo;
    if (v > hi) return hi;
    return v;
}

double clamp_between(double v, double a, double b) {
    return a <= b ? clamp(v, a, b) : clamp(v, b, a);
}

int32_t trunc_int32(double x) {
    if (std::isnan(x)) throw invalid("NaN where the lecture casts to int");
    if (std::isinf(x)) throw out_of_range("an infinite value cast to int");
    // Check the truncated value before converting: C++'s cast is undefined out of range.
    // Both bounds are exact doubles, so the comparison is exact.
    double t = std::trunc(x);
    if (t < -2147483648.0 || t > 2147483647.0)
        throw out_of_range(format_double(x) + " is outside int32");
    return static_cast<int32_t>(t);
}

int64_t c_rem(int64_t a, int64_t b) {
    if (b == 0) throw std::domain_error("c_rem: division by zero");
    // C++'s % truncates like C99's; only INT64_MIN % -1 would overflow, and it is 0.
    if (b == -1) return 0;
    return a % b;
}

int64_t floor_mod(int64_t a, int64_t b) {
    if (b <= 0) throw std::domain_error("floor_mod: the modulus must be positive");
    // The spec's ((a % b) + b) % b, without its overflow when b > INT64_MAX / 2.
    int64_t r = a % b;
    return r < 0 ? r + b : r;
}

int64_t floor_div(int64_t a, int64_t b) {
    if (b == 0) throw std::domain_error("floor_div: division by zero");
    if (a == std::numeric_limits<int64_t>::min() && b == -1)
        throw std::domain_error("floor_div: the quotient overflows int64");
    int64_t q = a / b;
    // Truncation rounded toward zero; step down when the exact quotient was negative.
    if (a % b != 0 && ((a < 0) != (b < 0))) --q;
    return q;
}

}  // namespace cgref
