//! Texture-coordinate mappings (spec/texture.md): plane basis and coordinates, triangle
//! (barycentric) and sphere, one function per section, in the spec's operation order.

use crate::clip::Point2;
use crate::errors::{CgError, Result};
use crate::numerics::{clamp, trunc_int32};
use crate::texture::check_dim;
use crate::vec3::{self, cross, div, dot, sub, Vec3};

/// C's `M_PI`, the double nearest π, 3.141592653589793 (`0x400921FB54442D18`).
pub const PI: f64 = std::f64::consts::PI;
/// `PI / 2`, exact: halving only moves the exponent.
pub const PI_2: f64 = PI / 2.0;
/// `2 * PI`, exact.
pub const TWO_PI: f64 = 2.0 * PI;
/// Below this squared sine an angle counts as zero.
pub const SIN2_MIN: f64 = 1e-12;
/// How far a plane basis may be from orthonormal.
pub const ORTHO_TOL: f64 = 1e-9;
/// How far a point may be from the sphere, relative to the radius.
pub const SPHERE_TOL: f64 = 1e-9;
/// 2^-1022: below it a square has too few significant bits to normalise or test.
pub const MIN_NORMAL: f64 = f64::MIN_POSITIVE;

/// `lecture` (the slide's `atan(x/z)`, its z = 0 bug fixed) or `atan2` (once around).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SphereVariant {
    Lecture,
    Atan2,
}

impl SphereVariant {
    pub const ALL: [SphereVariant; 2] = [SphereVariant::Lecture, SphereVariant::Atan2];

    pub fn as_str(self) -> &'static str {
        match self {
            SphereVariant::Lecture => "lecture",
            SphereVariant::Atan2 => "atan2",
        }
    }

    /// The variant spelled `name`; anything else is `invalid_argument`.
    pub fn from_name(name: &str) -> Result<SphereVariant> {
        SphereVariant::ALL
            .into_iter()
            .find(|v| v.as_str() == name)
            .ok_or_else(|| CgError::invalid("variant must be lecture or atan2"))
    }
}

fn all_finite(values: &[f64]) -> bool {
    values.iter().all(|v| v.is_finite())
}

fn require_finite(name: &str, values: &[f64]) -> Result<()> {
    if !all_finite(values) {
        return Err(CgError::invalid(format!("{name} has a non-finite component")));
    }
    Ok(())
}

fn require_finite3(name: &str, a: Vec3) -> Result<()> {
    require_finite(name, &a.to_array())
}

// spec/texture.md#plane-basis

/// `{u, v, n}`: a right-handed orthonormal basis, n the normalised N.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlaneBasisResult {
    pub u: Vec3,
    pub v: Vec3,
    pub n: Vec3,
}

/// `w - k * N`, componentwise: a product, then a subtraction (never an FMA).
#[inline]
fn reject_along(w: Vec3, k: f64, n: Vec3) -> Vec3 {
    Vec3::new(w.x - k * n.x, w.y - k * n.y, w.z - k * n.z)
}

/// A plane basis from a normal and two points (spec/texture.md#plane-basis): N
/// normalised, u from P1 − P0 projected onto the plane (twice), v = N × u.
pub fn plane_basis(n: Vec3, p0: Vec3, p1: Vec3) -> Result<PlaneBasisResult> {
    require_finite3("n", n)?;
    require_finite3("p0", p0)?;
    require_finite3("p1", p1)?;
    let nn = dot(n, n);
    let d = sub(p1, p0);
    let dd = dot(d, d);
    if !(nn.is_finite() && vec3::is_finite(d) && dd.is_finite()) {
        return Err(CgError::out_of_range("|n|^2, p1 - p0 or |p1 - p0|^2 overflows binary64"));
    }
    // Also the zero tests: 0 < MIN_NORMAL.
    if nn < MIN_NORMAL {
        return Err(CgError::degenerate("zero (or shorter than 1.5e-154) normal"));
    }
    if dd < MIN_NORMAL {
        return Err(CgError::degenerate("p1 = p0 (or closer than 1.5e-154)"));
    }
    let big_n = div(n, nn.sqrt());
    // Gram-Schmidt against N so u is perpendicular to N even when the points are off
    // the plane; the second pass removes what the first one's rounding left along N.
    let k = dot(d, big_n);
    let w = reject_along(d, k, big_n);
    let k2 = dot(w, big_n);
    let w = reject_along(w, k2, big_n);
    let ww = dot(w, w);
    // The squared sine of the angle between d and N, ww / dd, without the division.
    if ww <= SIN2_MIN * dd || ww < MIN_NORMAL {
        return Err(CgError::degenerate("p1 - p0 is parallel to the normal"));
    }
    let u = div(w, ww.sqrt());
    let v = cross(big_n, u); // unit to rounding already: not renormalised
    Ok(PlaneBasisResult { u, v, n: big_n })
}

// spec/texture.md#plane-coords

/// Plane coordinates `[a, b]` with P = P0 + a·u + b·v for an orthonormal u, v
/// (spec/texture.md#plane-coords); a point off the plane gets those of its projection.
pub fn plane_coords(p: Vec3, p0: Vec3, u: Vec3, v: Vec3) -> Result<Point2> {
    require_finite3("p", p)?;
    require_finite3("p0", p0)?;
    require_finite3("u", u)?;
    require_finite3("v", v)?;
    let d = sub(p, p0);
    if !vec3::is_finite(d) {
        return Err(CgError::out_of_range("p - p0 overflows binary64"));
    }
    let uu = dot(u, u);
    let vv = dot(v, v);
    let uv = dot(u, v);
    // Written as !(<=) so an overflowing uu (infinity) is a bad basis, not out_of_range.
    if !((uu - 1.0).abs() <= ORTHO_TOL && (vv - 1.0).abs() <= ORTHO_TOL && uv.abs() <= ORTHO_TOL) {
        return Err(CgError::degenerate("u, v are not an orthonormal basis"));
    }
    let a = dot(d, u);
    let b = dot(d, v);
    if !(a.is_finite() && b.is_finite()) {
        return Err(CgError::out_of_range("a plane coordinate overflows binary64"));
    }
    Ok(Point2::new(a, b))
}

// spec/texture.md#triangle

/// `{bary, uv, inside}`: bary the weights `[alpha, beta, gamma]` of A, B, C.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriangleResult {
    pub bary: [f64; 3],
    pub uv: Point2,
    pub inside: bool,
}

/// Barycentric coordinates of P in triangle ABC by [RTCD] §3.4's Cramer's rule, the
/// interpolated texture coordinates and the closed inside test (spec/texture.md#triangle).
pub fn triangle(
    a: Vec3,
    b: Vec3,
    c: Vec3,
    p: Vec3,
    ta: Point2,
    tb: Point2,
    tc: Point2,
) -> Result<TriangleResult> {
    require_finite3("a", a)?;
    require_finite3("b", b)?;
    require_finite3("c", c)?;
    require_finite3("p", p)?;
    require_finite("ta", &[ta.x, ta.y])?;
    require_finite("tb", &[tb.x, tb.y])?;
    require_finite("tc", &[tc.x, tc.y])?;
    let v0 = sub(b, a);
    let v1 = sub(c, a);
    let v2 = sub(p, a);
    let d00 = dot(v0, v0);
    let d01 = dot(v0, v1);
    let d11 = dot(v1, v1);
    let d20 = dot(v2, v0);
    let d21 = dot(v2, v1);
    let m = d00 * d11;
    let q = d01 * d01;
    let denom = m - q; // |v0 × v1|^2, by Lagrange's identity
    if !(vec3::is_finite(v0)
        && vec3::is_finite(v1)
        && vec3::is_finite(v2)
        && all_finite(&[d00, d01, d11, d20, d21, m, q, denom]))
    {
        return Err(CgError::out_of_range("a triangle intermediate overflows binary64"));
    }
    // The squared sine of the angle at A, denom / m, without the division.
    if denom <= SIN2_MIN * m || denom < MIN_NORMAL {
        return Err(CgError::degenerate("zero-area triangle"));
    }
    let beta = (d11 * d20 - d01 * d21) / denom;
    let gamma = (d00 * d21 - d01 * d20) / denom;
    let alpha = (1.0 - beta) - gamma; // last, so the three sum to 1 only to rounding
    let s = (alpha * ta.x + beta * tb.x) + gamma * tc.x;
    let t = (alpha * ta.y + beta * tb.y) + gamma * tc.y;
    if !all_finite(&[alpha, beta, gamma, s, t]) {
        return Err(CgError::out_of_range("a barycentric coordinate or uv overflows binary64"));
    }
    // Closed: a point on an edge is inside, and -0.0 >= 0.
    let inside = alpha >= 0.0 && beta >= 0.0 && gamma >= 0.0;
    Ok(TriangleResult { bary: [alpha, beta, gamma], uv: Point2::new(s, t), inside })
}

// spec/texture.md#sphere

/// The pixel `[h, v]` of a width × height image that the lecture's sphere code maps a
/// point on the sphere to (spec/texture.md#sphere). The only op with libm calls (acos,
/// atan, atan2); the vectors are chosen so its ints do not depend on their last bits
/// (spec/texture.md#libm).
// The spec's `not (a <= b)` forms are kept: they also fail for NaN.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
pub fn sphere(
    center: Vec3,
    radius: f64,
    point: Vec3,
    width: i64,
    height: i64,
    variant: SphereVariant,
) -> Result<[i64; 2]> {
    require_finite3("center", center)?;
    require_finite("radius", &[radius])?;
    require_finite3("point", point)?;
    check_dim(width, "width")?;
    check_dim(height, "height")?;
    let d = sub(point, center);
    let s = dot(d, d);
    let Vec3 { x: dx, y: dy, z: dz } = d;
    if !all_finite(&[dx, dy, dz, s]) {
        return Err(CgError::out_of_range("point - center or its square overflows binary64"));
    }
    if !(radius > 0.0) {
        return Err(CgError::degenerate("radius must be positive"));
    }
    if s < MIN_NORMAL {
        return Err(CgError::degenerate("point too close to the centre for the tolerance test"));
    }
    let dist = s.sqrt();
    if !((dist - radius).abs() <= SPHERE_TOL * radius) {
        return Err(CgError::degenerate("point is not on the sphere"));
    }
    // -0.0 becomes +0.0, so atan2's back-meridian seam belongs to +π
    // (spec/texture.md#sphere-zero).
    let dx = if dx == 0.0 { 0.0 } else { dx };
    // |y| may exceed R by the tolerance or a rounding, where acos is NaN.
    let ratio = clamp(dy / radius, -1.0, 1.0);
    let phi = ratio.acos(); // libm; +0 at the north pole
    let (vr, hr) = match variant {
        SphereVariant::Lecture => {
            let theta = if dz != 0.0 {
                (dx / dz).atan() // libm; a tiny dz gives ±Infinity and ±π/2
            } else if dx > 0.0 {
                PI_2 // z = 0: the limit from the front, not the slide's `phi = 0`
            } else if dx < 0.0 {
                -PI_2
            } else {
                0.0 // a pole: longitude undefined
            };
            ((phi * height as f64) / PI, ((theta + PI_2) * width as f64) / PI)
        }
        SphereVariant::Atan2 => {
            let theta = if dx == 0.0 && dz == 0.0 { 0.0 } else { dx.atan2(dz) }; // libm
            ((phi * height as f64) / PI, ((theta + PI) * width as f64) / TWO_PI)
        }
    };
    // C's assignment of a double to an int truncates; vr, hr are in [0, n + 1), so the
    // checked casts cannot fail, but they are still the conversion.
    let mut v = i64::from(trunc_int32(vr)?);
    let mut h = i64::from(trunc_int32(hr)?);
    if v < 0 {
        v = 0;
    } else if v >= height {
        v = height - 1;
    }
    v = height - v - 1;
    if h < 0 {
        h = 0;
    } else if h >= width {
        h = width - 1;
    }
    h = width - h - 1;
    Ok([h, v])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::errors::ErrorCode;

    fn v3(x: f64, y: f64, z: f64) -> Vec3 {
        Vec3::new(x, y, z)
    }

    fn bits(a: Vec3) -> [u64; 3] {
        a.to_array().map(f64::to_bits)
    }

    fn code<T: std::fmt::Debug>(r: Result<T>) -> ErrorCode {
        r.unwrap_err().code
    }

    const O: Vec3 = Vec3::new(0.0, 0.0, 0.0);
    const DEG: ErrorCode = ErrorCode::Degenerate;

    #[test]
    fn constants_have_the_pinned_bits() {
        assert_eq!(PI.to_bits(), 0x400921FB54442D18);
        assert_eq!(PI_2.to_bits(), 0x3FF921FB54442D18);
        assert_eq!(TWO_PI.to_bits(), 0x401921FB54442D18);
        assert_eq!(MIN_NORMAL.to_bits(), 0x0010000000000000);
        assert_eq!(SIN2_MIN.to_bits(), 0x3D719799812DEA11);
        assert_eq!(ORTHO_TOL.to_bits(), 0x3E112E0BE826D695);
    }

    #[test]
    fn plane_basis_axis_aligned() {
        // n = (0,0,2): nn = 4, N = (0,0,1). d = (3,4,0), dd = 25. k = 0 + 0 + 0*1 = 0,
        // w = d - 0*N = (3,4,0) bit for bit; k2 = 0. ww = 25, u = (0.6, 0.8, 0).
        // v = N × u = (0*0 - 1*0.8, 1*0.6 - 0*0, 0*0.8 - 0*0.6) = (-0.8, 0.6, 0).
        let b = plane_basis(v3(0.0, 0.0, 2.0), v3(1.0, 1.0, 5.0), v3(4.0, 5.0, 5.0)).unwrap();
        assert_eq!(bits(b.n), bits(v3(0.0, 0.0, 1.0)));
        assert_eq!(bits(b.u), bits(v3(0.6, 0.8, 0.0)));
        assert_eq!(bits(b.v), bits(v3(-0.8, 0.6, 0.0)));
    }

    #[test]
    fn plane_basis_projects_an_off_plane_point() {
        // d = (3,4,12), N = z: k = 12, w = (3 - 12*0, 4 - 12*0, 12 - 12*1) = (3,4,0).
        let b = plane_basis(v3(0.0, 0.0, 1.0), O, v3(3.0, 4.0, 12.0)).unwrap();
        assert_eq!(bits(b.u), bits(v3(0.6, 0.8, 0.0)));
        assert_eq!(bits(b.v), bits(v3(-0.8, 0.6, 0.0)));
    }

    #[test]
    fn plane_basis_signs_of_zero() {
        // n = (0,0,-1), d = (1,0,0): N = (-0/1, 0/1, -1) = (-0.0, 0, -1) (0/1 keeps signs:
        // n.x = 0.0 here, so N.x = +0). k = (1*0 + 0*0) + 0*-1 = 0 + -0 = +0. w = d.
        // u = (1, 0, 0). v = N × u = (0*0 - -1*0, -1*1 - 0*0, 0*0 - 0*1)
        //   = (0 - -0, -1, 0 - 0) = (+0, -1, +0).
        let b = plane_basis(v3(0.0, 0.0, -1.0), O, v3(1.0, 0.0, 0.0)).unwrap();
        assert_eq!(bits(b.n), bits(v3(0.0, 0.0, -1.0)));
        assert_eq!(bits(b.u), bits(v3(1.0, 0.0, 0.0)));
        assert_eq!(bits(b.v), bits(v3(0.0, -1.0, 0.0)));
        // n = (-0.0, 0, 1), d = (-1, 0, 0): N = (-0.0, 0, 1); k = (-1*-0 + 0*0) + 0*1 = +0;
        // w.x = -1 - 0*-0 = -1 - -0 = -1, w.y = 0 - 0*0 = 0, w.z = 0 - 0*1 = 0.
        // u = (-1, 0, 0); v = N × u = (0*0 - 1*0, 1*-1 - -0*0, -0*0 - 0*-1)
        //   = (0 - 0, -1 - -0, -0 - -0) = (+0, -1, +0).
        let b = plane_basis(v3(-0.0, 0.0, 1.0), O, v3(-1.0, 0.0, 0.0)).unwrap();
        assert_eq!(bits(b.n), bits(v3(-0.0, 0.0, 1.0)));
        assert_eq!(bits(b.u), bits(v3(-1.0, 0.0, 0.0)));
        assert_eq!(bits(b.v), bits(v3(0.0, -1.0, 0.0)));
    }

    #[test]
    fn plane_basis_errors() {
        // Zero normal; P1 = P0 (also -0.0 vs 0.0: d = 0); d parallel to N (w = 0).
        assert_eq!(code(plane_basis(O, O, v3(1.0, 0.0, 0.0))), DEG);
        assert_eq!(code(plane_basis(v3(0.0, 0.0, 1.0), v3(-0.0, 0.0, 0.0), O)), DEG);
        assert_eq!(code(plane_basis(v3(1.0, 1.0, 1.0), O, v3(2.0, 2.0, 2.0))), DEG);
        // nn = 1e-320 is subnormal: too short to normalise.
        assert_eq!(code(plane_basis(v3(1e-160, 0.0, 0.0), O, v3(0.0, 1.0, 0.0))), DEG);
        // d.x = 1e308 - -1e308 overflows: out_of_range before the zero normal.
        let (a, b) = (v3(-1e308, 0.0, 0.0), v3(1e308, 0.0, 0.0));
        assert_eq!(code(plane_basis(O, a, b)), ErrorCode::OutOfRange);
        // dd = 1e300^2 overflows although d is finite.
        assert_eq!(
            code(plane_basis(v3(0.0, 0.0, 1.0), O, v3(1e300, 0.0, 0.0))),
            ErrorCode::OutOfRange
        );
        let nan = v3(f64::NAN, 0.0, 0.0);
        assert_eq!(code(plane_basis(v3(0.0, 0.0, 1.0), nan, O)), ErrorCode::InvalidArgument);
    }

    #[test]
    fn plane_coords_drops_the_normal_component() {
        // d = (4,6,100) - (1,2,3) = (3,4,97); a = d·x = 3, b = d·y = 4.
        let (ux, uy) = (v3(1.0, 0.0, 0.0), v3(0.0, 1.0, 0.0));
        assert_eq!(
            plane_coords(v3(4.0, 6.0, 100.0), v3(1.0, 2.0, 3.0), ux, uy),
            Ok(Point2::new(3.0, 4.0))
        );
        // d = -0 - 0 = (-0, -0, -0): a = (-0*1 + -0*0) + -0*0 = (-0 + -0) + -0 = -0.0.
        let p = plane_coords(v3(-0.0, -0.0, -0.0), O, ux, uy).unwrap();
        assert_eq!((p.x.to_bits(), p.y.to_bits()), ((-0.0f64).to_bits(), (-0.0f64).to_bits()));
        // uu = 1e400 overflows to infinity: not orthonormal (degenerate), not out_of_range.
        assert_eq!(code(plane_coords(O, O, v3(1e200, 0.0, 0.0), uy)), DEG);
        // Not perpendicular: u·v = 0.6; zero v.
        assert_eq!(code(plane_coords(O, O, ux, v3(0.6, 0.8, 0.0))), DEG);
        assert_eq!(code(plane_coords(O, O, ux, O)), DEG);
        // d = 1e308 - -1e308 overflows.
        let far = v3(1e308, 0.0, 0.0);
        assert_eq!(code(plane_coords(far, v3(-1e308, 0.0, 0.0), ux, uy)), ErrorCode::OutOfRange);
    }

    fn unit_tex() -> (Point2, Point2, Point2) {
        (Point2::new(0.0, 0.0), Point2::new(1.0, 0.0), Point2::new(0.0, 1.0))
    }

    #[test]
    fn triangle_vertices_and_edges_are_exact() {
        // A = 0, B = 4x, C = 4y: d00 = 16, d01 = 0, d11 = 16, m = 256, q = 0, denom = 256.
        // P = (2,2,0): d20 = 8, d21 = 8; beta = (16*8 - 0*8)/256 = 0.5, gamma = 0.5,
        // alpha = (1 - 0.5) - 0.5 = 0: on the edge BC, inside.
        let (a, b, c) = (O, v3(4.0, 0.0, 0.0), v3(0.0, 4.0, 0.0));
        let (ta, tb, tc) = unit_tex();
        for (p, want) in [
            (O, [1.0, 0.0, 0.0]),
            (b, [0.0, 1.0, 0.0]),
            (c, [0.0, 0.0, 1.0]),
            (v3(2.0, 2.0, 0.0), [0.0, 0.5, 0.5]),
            (v3(1.0, 1.0, 0.0), [0.5, 0.25, 0.25]),
        ] {
            let r = triangle(a, b, c, p, ta, tb, tc).unwrap();
            assert_eq!(r.bary, want, "{p:?}");
            assert_eq!(r.uv, Point2::new(want[1], want[2]));
            assert!(r.inside);
        }
        // P = (5,0,0): d20 = 20, d21 = 0: beta = 320/256 = 1.25, gamma = 0, alpha = -0.25.
        let r = triangle(a, b, c, v3(5.0, 0.0, 0.0), ta, tb, tc).unwrap();
        assert_eq!((r.bary, r.inside), ([-0.25, 1.25, 0.0], false));
    }

    #[test]
    fn triangle_zero_signs() {
        // P = B: gamma's numerator is d00*d21 - d01*d20 = 16*0 - 0*16 = 0 - 0 = +0, /256 = +0.
        // P = A: v2 = 0, d20 = d21 = 0: beta = (0 - 0)/256 = +0, alpha = (1 - 0) - 0 = 1.
        // P = (2, -0.0, 0) on AB: v2 = (2, -0 - 0 = -0, 0); d21 = (2*0 + -0*4) + 0*0
        // = (0 + -0) + 0 = +0, so gamma = (16*0 - 0*8)/256 = +0 and inside.
        let (a, b, c) = (O, v3(4.0, 0.0, 0.0), v3(0.0, 4.0, 0.0));
        let (ta, tb, tc) = unit_tex();
        let r = triangle(a, b, c, b, ta, tb, tc).unwrap();
        assert_eq!(r.bary[2].to_bits(), 0);
        let r = triangle(a, b, c, v3(2.0, -0.0, 0.0), ta, tb, tc).unwrap();
        assert_eq!(r.bary.map(f64::to_bits), [0.5f64.to_bits(), 0.5f64.to_bits(), 0]);
        assert!(r.inside);
        // Texture coordinates of -0.0: s = (1*-0 + 0*1) + 0*0 = (-0 + 0) + 0 = +0.
        let neg = Point2::new(-0.0, -0.0);
        let r = triangle(a, b, c, O, neg, tb, tc).unwrap();
        assert_eq!((r.uv.x.to_bits(), r.uv.y.to_bits()), (0, 0));
    }

    #[test]
    fn triangle_errors() {
        let (ta, tb, tc) = unit_tex();
        // Collinear: v1 = 2 v0, denom = 3*12 - 6*6 = 0.
        let r = triangle(O, v3(1.0, 1.0, 1.0), v3(2.0, 2.0, 2.0), v3(0.5, 0.5, 0.5), ta, tb, tc);
        assert_eq!(code(r), DEG);
        // 1e-80 legs: m = 1e-320 * ... underflows to 0, denom = 0 < MIN_NORMAL.
        let r = triangle(O, v3(1e-80, 0.0, 0.0), v3(0.0, 1e-80, 0.0), O, ta, tb, tc);
        assert_eq!(code(r), DEG);
        // d00 = (1e200)^2 overflows.
        let r = triangle(O, v3(1e200, 0.0, 0.0), v3(0.0, 1.0, 0.0), O, ta, tb, tc);
        assert_eq!(code(r), ErrorCode::OutOfRange);
        let r = triangle(
            O,
            v3(1.0, 0.0, 0.0),
            v3(0.0, 1.0, 0.0),
            O,
            ta,
            Point2::new(f64::NAN, 0.0),
            tc,
        );
        assert_eq!(code(r), ErrorCode::InvalidArgument);
    }

    #[test]
    fn sphere_poles_and_seams() {
        use SphereVariant::*;
        // North pole (0,1,0): phi = acos(1) = +0, vr = 0, v = 0 -> 51 - 0 - 1 = 50; x = z = 0:
        // theta = 0, hr = (PI_2 * 101) / PI = 50.5 -> 50 -> 101 - 50 - 1 = 50.
        assert_eq!(sphere(O, 1.0, v3(0.0, 1.0, 0.0), 101, 51, Lecture), Ok([50, 50]));
        // South pole: phi = acos(-1) = PI, vr = 51 >= 51 -> 50 -> 0.
        assert_eq!(sphere(O, 1.0, v3(0.0, -1.0, 0.0), 101, 51, Lecture), Ok([50, 0]));
        // (1,0,0), z = 0: theta = PI_2 (no libm), hr = (PI * 101) / PI = 101 -> clamp 100
        // -> 0. phi = acos(0) = PI_2, vr = 25.5 -> 25 -> 25. z = -0.0 is z = 0 too.
        assert_eq!(sphere(O, 1.0, v3(1.0, 0.0, 0.0), 101, 51, Lecture), Ok([0, 25]));
        assert_eq!(sphere(O, 1.0, v3(1.0, 0.0, -0.0), 101, 51, Lecture), Ok([0, 25]));
        // (-1,0,0): theta = -PI_2, hr = 0 -> 0 -> 100.
        assert_eq!(sphere(O, 1.0, v3(-1.0, 0.0, 0.0), 101, 51, Lecture), Ok([100, 25]));
        // (0.6, 0.8, 0): phi = acos(0.8) = 0.6435, vr = 10.45 -> 10 -> 40 (the slide's
        // `phi = 0` would give the top row, 50).
        assert_eq!(sphere(O, 1.0, v3(0.6, 0.8, 0.0), 101, 51, Lecture), Ok([0, 40]));
        // atan2 seam (0,0,-1): atan2(+0, -1) = +PI, hr = (2PI * 101) / 2PI = 101 -> 100 -> 0.
        // With x = -0.0 atan2 would give -PI (hr = 0 -> 100); the spec makes it +0.0.
        assert_eq!(sphere(O, 1.0, v3(0.0, 0.0, -1.0), 101, 51, Atan2), Ok([0, 25]));
        assert_eq!(sphere(O, 1.0, v3(-0.0, 0.0, -1.0), 101, 51, Atan2), Ok([0, 25]));
        // atan2 front (0,0,1): theta = atan2(0, 1) = 0, hr = (PI * 101) / 2PI = 50.5 -> 50.
        assert_eq!(sphere(O, 1.0, v3(0.0, 0.0, 1.0), 101, 51, Atan2), Ok([50, 25]));
    }

    #[test]
    fn sphere_lecture_back_is_a_half_turn_copy() {
        // (x, y, z) and (-x, y, -z) give the same x/z, the same phi: the same pixel.
        let n = (0.3f64 * 0.3 + 0.4 * 0.4 + 0.5 * 0.5).sqrt();
        let p = v3(0.3 / n, 0.4 / n, 0.5 / n);
        let q = v3(-p.x, p.y, -p.z);
        let lec = SphereVariant::Lecture;
        assert_eq!(sphere(O, 1.0, p, 97, 61, lec), sphere(O, 1.0, q, 97, 61, lec));
    }

    #[test]
    fn sphere_errors() {
        use SphereVariant::*;
        // |P| = 1.00001: 1e-5 > 1e-9 * R off the sphere.
        assert_eq!(code(sphere(O, 1.0, v3(0.0, 1.00001, 0.0), 3, 3, Lecture)), DEG);
        assert_eq!(code(sphere(O, -1.0, v3(0.0, 1.0, 0.0), 3, 3, Lecture)), DEG);
        assert_eq!(code(sphere(O, 0.0, v3(0.0, 0.0, 0.0), 3, 3, Lecture)), DEG);
        // s = 1e-320 is subnormal.
        assert_eq!(code(sphere(O, 1e-160, v3(1e-160, 0.0, 0.0), 3, 3, Atan2)), DEG);
        // dx = 1e308 - -1e308 overflows, before the radius test.
        let r = sphere(v3(-1e308, 0.0, 0.0), -1.0, v3(1e308, 0.0, 0.0), 3, 3, Lecture);
        assert_eq!(code(r), ErrorCode::OutOfRange);
        assert_eq!(
            code(sphere(O, 1.0, v3(0.0, 1.0, 0.0), 0, 3, Lecture)),
            ErrorCode::InvalidArgument
        );
        assert_eq!(code(sphere(O, f64::INFINITY, O, 3, 3, Lecture)), ErrorCode::InvalidArgument);
        assert_eq!(code(SphereVariant::from_name("mercator")), ErrorCode::InvalidArgument);
        // int32 limits: width = height = 2^31 - 1 at the north pole: vr = 0 -> v = 2^31 - 2.
        let big = 2147483647;
        assert_eq!(sphere(O, 1.0, v3(0.0, 1.0, 0.0), big, big, Atan2), Ok([1073741823, big - 1]));
    }
}
