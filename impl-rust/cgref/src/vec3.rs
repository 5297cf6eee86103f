//! 3-vectors with a pinned evaluation order (spec/texture.md#vec3), shared by the texture
//! and bump areas. Each function is one fixed sequence of IEEE binary64 operations, so a
//! port that follows the same order gets the same bits: no `mul_add`, no reassociation.

/// A vector (or point) `[x, y, z]`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vec3 {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

impl Vec3 {
    pub const fn new(x: f64, y: f64, z: f64) -> Self {
        Vec3 { x, y, z }
    }

    pub const fn to_array(self) -> [f64; 3] {
        [self.x, self.y, self.z]
    }
}

impl From<[f64; 3]> for Vec3 {
    fn from([x, y, z]: [f64; 3]) -> Self {
        Vec3 { x, y, z }
    }
}

/// `(a.x - b.x, a.y - b.y, a.z - b.z)` (spec/texture.md#vec3).
#[inline]
pub fn sub(a: Vec3, b: Vec3) -> Vec3 {
    Vec3::new(a.x - b.x, a.y - b.y, a.z - b.z)
}

/// `(a.x * b.x + a.y * b.y) + a.z * b.z` (spec/texture.md#vec3): three rounded products,
/// summed left to right.
#[inline]
pub fn dot(a: Vec3, b: Vec3) -> f64 {
    (a.x * b.x + a.y * b.y) + a.z * b.z
}

/// `(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x)`
/// (spec/texture.md#vec3).
#[inline]
pub fn cross(a: Vec3, b: Vec3) -> Vec3 {
    Vec3::new(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x)
}

/// Each component divided by `s` (spec/texture.md#vec3): three divisions, never a
/// multiplication by `1 / s`, which rounds twice.
#[inline]
pub fn div(a: Vec3, s: f64) -> Vec3 {
    Vec3::new(a.x / s, a.y / s, a.z / s)
}

/// `sqrt(dot(a, a))`, IEEE `sqrt` (spec/texture.md#vec3).
#[inline]
pub fn norm(a: Vec3) -> f64 {
    dot(a, a).sqrt()
}

/// `div(a, norm(a))`; the caller checks for a zero or overflowing length first.
#[inline]
pub fn normalize(a: Vec3) -> Vec3 {
    div(a, norm(a))
}

/// Every component finite.
#[inline]
pub fn is_finite(a: Vec3) -> bool {
    a.x.is_finite() && a.y.is_finite() && a.z.is_finite()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64, z: f64) -> Vec3 {
        Vec3::new(x, y, z)
    }

    fn bits(a: Vec3) -> [u64; 3] {
        a.to_array().map(f64::to_bits)
    }

    #[test]
    fn dot_sums_left_to_right() {
        // (1e16 * 1 + 1 * 1) + -1e16 * 1: the ulp at 1e16 is 2, so 1e16 + 1 is a tie and
        // rounds to the even 1e16; minus 1e16 gives 0. The order (x + z) + y would give 1.
        let (a, b) = (v(1e16, 1.0, -1e16), v(1.0, 1.0, 1.0));
        assert_eq!(dot(a, b), 0.0);
        assert_eq!(dot(v(1.0, 2.0, 3.0), v(4.0, 5.0, 6.0)), 32.0); // 4 + 10 + 18
    }

    #[test]
    fn cross_is_right_handed_and_keeps_zero_signs() {
        // x × y = z: (0*0 - 0*1, 0*0 - 1*0, 1*1 - 0*0) = (0, 0, 1), all +0.0.
        assert_eq!(bits(cross(v(1.0, 0.0, 0.0), v(0.0, 1.0, 0.0))), bits(v(0.0, 0.0, 1.0)));
        // y × x = -z: (1*0 - 0*0, 0*0 - 0*0, 0*0 - 1*1) = (0, 0, -1).
        assert_eq!(bits(cross(v(0.0, 1.0, 0.0), v(1.0, 0.0, 0.0))), bits(v(0.0, 0.0, -1.0)));
        // (-1, 0, 0) × (0, 1, 0): z = -1*1 - 0*0 = -1; x = 0*0 - 0*1 = 0 - 0 = +0;
        // y = 0*0 - (-1)*0 = 0 - -0 = +0.
        assert_eq!(bits(cross(v(-1.0, 0.0, 0.0), v(0.0, 1.0, 0.0))), bits(v(0.0, 0.0, -1.0)));
        // (0, -1, 0) × 0: x = -1*0 - 0*0 = -0 - 0 = -0.0; z = 0*0 - (-1)*0 = 0 - -0 = +0.0.
        assert_eq!(bits(cross(v(0.0, -1.0, 0.0), Vec3::default())), bits(v(-0.0, 0.0, 0.0)));
    }

    #[test]
    fn sub_div_and_norm() {
        // -0.0 - 0.0 = -0.0; 0.0 - -0.0 = +0.0; 0.0 - 0.0 = +0.0.
        let d = sub(v(-0.0, 0.0, 0.0), v(0.0, -0.0, 0.0));
        assert_eq!(bits(d), bits(v(-0.0, 0.0, 0.0)));
        // 3-4-12 has length 13: 9 + 16 + 144 = 169, sqrt 13.
        assert_eq!(norm(v(3.0, 4.0, 12.0)), 13.0);
        // Three divisions, not products with 1/s: 0.1 / 7 = 0.014285714285714287, while
        // 0.1 * (1/7) = 0.014285714285714285 (1/7 is rounded first).
        assert_eq!(div(v(0.1, 1.0, -0.0), 7.0).x, 0.014285714285714287);
        assert_eq!(0.1 * (1.0 / 7.0), 0.014285714285714285);
        assert_eq!(bits(div(v(0.1, 1.0, -0.0), 7.0))[2], (-0.0f64).to_bits());
        assert_eq!(normalize(v(0.0, 0.0, -2.0)), v(0.0, 0.0, -1.0));
        assert!(is_finite(v(1.0, -0.0, 1e308)));
        assert!(!is_finite(v(1.0, f64::NAN, 0.0)) && !is_finite(v(0.0, 0.0, f64::INFINITY)));
    }
}
