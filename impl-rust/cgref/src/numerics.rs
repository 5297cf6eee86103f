//! Pinned numeric helpers (spec/numerics.md, spec/clip.md conventions).
//!
//! Every comparison is written out: `f64::min`, `f64::max` and `f64::clamp` are not used
//! because which zero they return for `-0.0` vs `0.0` is not what the spec pins, and
//! `f64::clamp` panics on bounds the spec allows in either order.

use crate::errors::{CgError, Result};

pub const INT32_MIN: i64 = i32::MIN as i64;
pub const INT32_MAX: i64 = i32::MAX as i64;

/// `lo if v < lo else (hi if v > hi else v)` (spec/clip.md, conventions).
///
/// For `v` equal to a bound, `v` itself is returned, so its sign of zero survives.
#[inline]
pub fn clamp(v: f64, lo: f64, hi: f64) -> f64 {
    if v < lo {
        lo
    } else if v > hi {
        hi
    } else {
        v
    }
}

/// `clamp(v, a, b) if a <= b else clamp(v, b, a)`: clamp into the interval spanned by
/// `a` and `b`, given in either order (spec/clip.md, conventions).
#[inline]
pub fn clamp_between(v: f64, a: f64, b: f64) -> f64 {
    if a <= b {
        clamp(v, a, b)
    } else {
        clamp(v, b, a)
    }
}

/// C's `(int)x` (spec/numerics.md#integer-semantics): rounds toward zero; NaN is
/// `invalid_argument` (checked first), anything whose truncation is outside int32 —
/// infinities included — is `out_of_range`.
pub fn trunc_int32(x: f64) -> Result<i32> {
    if x.is_nan() {
        return Err(CgError::invalid("NaN where the lecture casts to int"));
    }
    let t = x.trunc();
    // Range first: `as i32` saturates instead of failing.
    if t < INT32_MIN as f64 || t > INT32_MAX as f64 {
        return Err(CgError::out_of_range(format!("{x:?} is outside int32")));
    }
    Ok(t as i32)
}

/// C's `%` (C99 §6.5.5, spec/numerics.md#integer-semantics): the quotient truncates
/// toward zero, so the remainder has the sign of the dividend. `b != 0`.
#[inline]
pub fn c_rem(a: i64, b: i64) -> i64 {
    // Rust's `%` truncates like C; `wrapping_` only spares `i64::MIN % -1` its overflow
    // panic (the remainder is 0 either way).
    a.wrapping_rem(b)
}

/// The "periodic" modulus (spec/numerics.md#integer-semantics): the `r` with
/// `0 <= r < b` and `a - r` a multiple of `b`. `b > 0`.
#[inline]
pub fn floor_mod(a: i64, b: i64) -> i64 {
    assert!(b > 0, "floor_mod needs b > 0, got {b}");
    a.rem_euclid(b)
}

/// Division rounding toward −∞ (spec/numerics.md#integer-semantics). `b > 0`.
#[inline]
pub fn floor_div(a: i64, b: i64) -> i64 {
    assert!(b > 0, "floor_div needs b > 0, got {b}");
    // For b > 0 the Euclidean quotient is the floor quotient.
    a.div_euclid(b)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::errors::ErrorCode;

    fn code(r: Result<i32>) -> ErrorCode {
        r.unwrap_err().code
    }

    #[test]
    fn clamp_keeps_the_pinned_zero() {
        // v equal to a bound is returned as is: clamp(-0.0, 0.0, 1.0) is -0.0.
        assert_eq!(clamp(-0.0, 0.0, 1.0).to_bits(), (-0.0f64).to_bits());
        assert_eq!(clamp(0.0, -0.0, 1.0).to_bits(), 0.0f64.to_bits());
        assert_eq!(clamp(-1.0, 0.0, 1.0), 0.0);
        assert_eq!(clamp(2.0, 0.0, 1.0), 1.0);
        assert_eq!(clamp(0.5, 0.0, 1.0), 0.5);
        // Either bound order: 7 into the span of 10 and 5 is 7; 12 is 10; 1 is 5.
        assert_eq!(clamp_between(7.0, 10.0, 5.0), 7.0);
        assert_eq!(clamp_between(12.0, 10.0, 5.0), 10.0);
        assert_eq!(clamp_between(1.0, 10.0, 5.0), 5.0);
        assert_eq!(clamp_between(3.0, 5.0, 5.0), 5.0);
    }

    #[test]
    fn trunc_int32_rounds_toward_zero() {
        assert_eq!(trunc_int32(-0.5), Ok(0));
        assert_eq!(trunc_int32(-1.5), Ok(-1));
        assert_eq!(trunc_int32(1.9999), Ok(1));
        assert_eq!(trunc_int32(-0.0), Ok(0));
        assert_eq!(trunc_int32(5e-324), Ok(0));
    }

    #[test]
    fn trunc_int32_at_the_int32_boundaries() {
        assert_eq!(trunc_int32(2147483647.0), Ok(i32::MAX));
        assert_eq!(trunc_int32(2147483647.9), Ok(i32::MAX)); // truncates to 2^31 - 1
        assert_eq!(code(trunc_int32(2147483648.0)), ErrorCode::OutOfRange);
        assert_eq!(trunc_int32(-2147483648.0), Ok(i32::MIN));
        assert_eq!(trunc_int32(-2147483648.9), Ok(i32::MIN)); // truncates to -2^31
        assert_eq!(code(trunc_int32(-2147483649.0)), ErrorCode::OutOfRange);
        assert_eq!(code(trunc_int32(1e300)), ErrorCode::OutOfRange);
        assert_eq!(code(trunc_int32(f64::INFINITY)), ErrorCode::OutOfRange);
        assert_eq!(code(trunc_int32(f64::NEG_INFINITY)), ErrorCode::OutOfRange);
        assert_eq!(code(trunc_int32(f64::NAN)), ErrorCode::InvalidArgument);
    }

    #[test]
    fn c_rem_has_the_sign_of_the_dividend() {
        assert_eq!(c_rem(-7, 30), -7);
        assert_eq!(c_rem(7, -30), 7);
        assert_eq!(c_rem(-37, 30), -7);
        assert_eq!(c_rem(37, 30), 7);
        assert_eq!(c_rem(-30, 30), 0);
        assert_eq!(c_rem(i64::MIN, -1), 0);
        assert_eq!(c_rem(i32::MIN as i64, 30), -8); // -2147483648 = -71582788*30 - 8
    }

    #[test]
    fn floor_mod_and_floor_div_round_down() {
        assert_eq!(floor_mod(-7, 30), 23);
        assert_eq!(floor_mod(7, 30), 7);
        assert_eq!(floor_mod(-30, 30), 0);
        assert_eq!(floor_mod(-31, 30), 29);
        assert_eq!(floor_mod(i32::MIN as i64, 30), 22);
        assert_eq!(floor_div(-7, 30), -1);
        assert_eq!(floor_div(7, 30), 0);
        assert_eq!(floor_div(-30, 30), -1);
        assert_eq!(floor_div(-31, 30), -2);
    }
}
