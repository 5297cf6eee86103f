// Pinned numeric helpers: spec/numerics.md and the conventions of spec/clip.md.
#pragma once

#include <cfloat>
#include <cstdint>
#include <string>

// Bit-exactness needs binary64 evaluated one IEEE operation at a time
// (spec/numerics.md#bit-exactness): refuse builds that would break it.
#if defined(__FAST_MATH__)
#error "cgref must not be built with -ffast-math"
#endif
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0
#error "cgref needs FLT_EVAL_METHOD == 0 (SSE2, no x87 extended precision)"
#endif

namespace cgref {

// spec/clip.md (conventions): `lo if v < lo else (hi if v > hi else v)`.
// Written out, never std::clamp/std::min/std::max, so which zero survives is pinned.
double clamp(double v, double lo, double hi);

// spec/clip.md (conventions): clamp v into the interval spanned by a and b, either order.
double clamp_between(double v, double a, double b);

// spec/numerics.md#integer-semantics: C's `(int)x`, rounding toward zero.
// NaN is invalid_argument (checked first); infinite or outside int32, out_of_range.
int32_t trunc_int32(double x);

// spec/numerics.md#integer-semantics: C's `%`, the remainder has the sign of a.
// b == 0 has no answer in the spec; it throws std::domain_error (a caller's bug).
int64_t c_rem(int64_t a, int64_t b);

// spec/numerics.md#integer-semantics: the periodic modulus, 0 <= r < b; needs b > 0
// (else std::domain_error, a caller's bug).
int64_t floor_mod(int64_t a, int64_t b);

// spec/numerics.md#integer-semantics: the quotient rounded toward -infinity; needs
// b != 0 and not (INT64_MIN, -1) (else std::domain_error, a caller's bug).
int64_t floor_div(int64_t a, int64_t b);

// `x` with 17 significant digits, for error messages (never compared).
std::string format_double(double x);

}  // namespace cgref
