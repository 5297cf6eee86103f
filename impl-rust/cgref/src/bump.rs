//! Blinn bump mapping (spec/bump.md): one function per section, in the spec's operation
//! order, one IEEE binary64 operation at a time, no `mul_add`.
//!
//! The convention (spec/bump.md#convention): B is a height along the OUTWARD unit
//! normal, bu = ∂B/∂uu and bv = ∂B/∂vv, and a frame's du, dv are the partials ∂P/∂uu,
//! ∂P/∂vv themselves (not normalised, not negated). Zero signs are results: the code
//! writes `-x` where the spec negates and `0.0 - x` where it subtracts.

use crate::errors::{CgError, Result};
use crate::image::Image;
use crate::numerics::{c_rem, clamp, floor_mod, trunc_int32, INT32_MAX, INT32_MIN};
use crate::texture::check_image;
use crate::vec3::{cross, dot, is_finite, Vec3};

/// The double nearest π, `0x400921FB54442D18` (spec/bump.md#conventions).
pub const PI: f64 = std::f64::consts::PI;
/// `PI / 2.0`, exact: the lecture's `pi/2`.
pub const H: f64 = PI / 2.0;
/// `PI / 360.0`, one rounding: dθ/duu = dφ/dvv of the lecture's sphere.
pub const K: f64 = PI / 360.0;

/// 2^60, the largest size parameter (spec/bump.md#frame-params).
pub const SIZE_MAX: f64 = (1u64 << 60) as f64;
/// 2^-60, the smallest radius or wavelength: inside [SIZE_MIN, SIZE_MAX] no pinned
/// intermediate of a frame overflows and r·r is a normal double.
pub const SIZE_MIN: f64 = 1.0 / SIZE_MAX;

// spec/bump.md#overflow, spec/bump.md#vectors

/// `fin(v)`: an intermediate that is ±∞ or NaN is `out_of_range` (spec/bump.md#overflow).
pub fn fin(v: Vec3, what: &str) -> Result<Vec3> {
    if !is_finite(v) {
        return Err(CgError::out_of_range(format!("{what} overflows binary64")));
    }
    Ok(v)
}

/// `fin` of a scalar intermediate (spec/bump.md#overflow).
pub fn fin1(x: f64, what: &str) -> Result<f64> {
    if !x.is_finite() {
        return Err(CgError::out_of_range(format!("{what} overflows binary64")));
    }
    Ok(x)
}

/// `sqrt(dot(v, v))` of a finite v (spec/bump.md#vectors): `out_of_range` if the square
/// overflows, `degenerate` if the length is 0 (also a non-zero v whose square underflows).
pub fn length(v: Vec3, what: &str) -> Result<f64> {
    let l2 = dot(v, v);
    if l2 == f64::INFINITY {
        return Err(CgError::out_of_range(format!("|{what}|^2 overflows binary64")));
    }
    let l = l2.sqrt();
    if l == 0.0 {
        return Err(CgError::degenerate(format!("{what} has zero length")));
    }
    Ok(l)
}

/// `v / |v|` (spec/bump.md#vectors): three divisions, never `v * (1 / |v|)`.
pub fn unit(v: Vec3, what: &str) -> Result<Vec3> {
    let l = length(v, what)?;
    Ok(Vec3::new(v.x / l, v.y / l, v.z / l))
}

/// A vec3 argument: three finite numbers, else `invalid_argument` (spec/bump.md#overflow).
fn check_vec(v: Vec3, name: &str) -> Result<()> {
    if !is_finite(v) {
        return Err(CgError::invalid(format!("{name} has a non-finite component")));
    }
    Ok(())
}

/// A real argument: finite, else `invalid_argument` (spec/bump.md#overflow).
fn check_num(x: f64, name: &str) -> Result<()> {
    if !x.is_finite() {
        return Err(CgError::invalid(format!("{name} must be finite")));
    }
    Ok(())
}

// spec/bump.md#blinn-normal

/// Which of Blinn's formulas `bump.blinn_normal` evaluates (spec/bump.md#derivation).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Form {
    /// The slides': D added as is (displacement along the unnormalised N).
    Lecture,
    /// [Blinn78]'s: D / |N| (displacement along the unit normal).
    Unit,
}

impl Form {
    pub const ALL: [Form; 2] = [Form::Lecture, Form::Unit];

    pub fn as_str(self) -> &'static str {
        match self {
            Form::Lecture => "lecture",
            Form::Unit => "unit",
        }
    }

    /// The form spelled `name`; anything else is `invalid_argument`.
    pub fn from_name(name: &str) -> Result<Form> {
        Form::ALL
            .into_iter()
            .find(|x| x.as_str() == name)
            .ok_or_else(|| CgError::invalid("form must be lecture or unit"))
    }
}

/// `{n, a, b, d, n_prime, n_len}` (spec/bump.md#blinn-normal): the intermediates too, so
/// that a grader sees which step went wrong.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlinnNormal {
    pub n: Vec3,
    pub a: Vec3,
    pub b: Vec3,
    pub d: Vec3,
    pub n_prime: Vec3,
    pub n_len: f64,
}

/// Blinn's perturbed normal N′ = N + D, N = Pu × Pv, D = Bu·A − Bv·B with A = N × Pv,
/// B = N × Pu; the unit form divides D by |N| (spec/bump.md#blinn-normal). N′ is not
/// normalised.
pub fn blinn_normal(pu: Vec3, pv: Vec3, bu: f64, bv: f64, form: Form) -> Result<BlinnNormal> {
    check_vec(pu, "pu")?;
    check_vec(pv, "pv")?;
    check_num(bu, "bu")?;
    check_num(bv, "bv")?;
    let n = fin(cross(pu, pv), "N")?;
    // Both forms: the same domain as exact_normal, although the lecture form ignores it.
    let n_len = length(n, "N = Pu x Pv")?;
    let a = fin(cross(n, pv), "A")?;
    let b = fin(cross(n, pu), "B")?;
    let mut d = fin(Vec3::new(bu * a.x - bv * b.x, bu * a.y - bv * b.y, bu * a.z - bv * b.z), "D")?;
    if form == Form::Unit {
        // Blinn 1978 displaces along N/|N|, which divides the difference vector by |N|.
        d = Vec3::new(d.x / n_len, d.y / n_len, d.z / n_len);
    }
    let n_prime = fin(Vec3::new(n.x + d.x, n.y + d.y, n.z + d.z), "N'")?;
    Ok(BlinnNormal { n, a, b, d, n_prime, n_len })
}

// spec/bump.md#exact-normal

/// `{n, pu_prime, pv_prime, n_prime}` (spec/bump.md#exact-normal).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExactNormal {
    pub n: Vec3,
    pub pu_prime: Vec3,
    pub pv_prime: Vec3,
    pub n_prime: Vec3,
}

/// P′u × P′v of P′ = P + B·N with all nine terms kept: P′u = (Pu + Bu·N) + B·Nu,
/// P′v = (Pv + Bv·N) + B·Nv (spec/bump.md#exact-normal).
pub fn exact_normal(
    pu: Vec3,
    pv: Vec3,
    nu: Vec3,
    nv: Vec3,
    b: f64,
    bu: f64,
    bv: f64,
) -> Result<ExactNormal> {
    check_vec(pu, "pu")?;
    check_vec(pv, "pv")?;
    check_vec(nu, "nu")?;
    check_vec(nv, "nv")?;
    check_num(b, "b")?;
    check_num(bu, "bu")?;
    check_num(bv, "bv")?;
    let n = fin(cross(pu, pv), "N")?;
    length(n, "N = Pu x Pv")?; // blinn_normal's check: the same domain; the value is unused
    let pu_prime = fin(
        Vec3::new(
            (pu.x + bu * n.x) + b * nu.x,
            (pu.y + bu * n.y) + b * nu.y,
            (pu.z + bu * n.z) + b * nu.z,
        ),
        "P'u",
    )?;
    let pv_prime = fin(
        Vec3::new(
            (pv.x + bv * n.x) + b * nv.x,
            (pv.y + bv * n.y) + b * nv.y,
            (pv.z + bv * n.z) + b * nv.z,
        ),
        "P'v",
    )?;
    let n_prime = fin(cross(pu_prime, pv_prime), "N'")?;
    Ok(ExactNormal { n, pu_prime, pv_prime, n_prime })
}

// spec/bump.md#frame

/// A gallery surface, seen along z from +z (spec/bump.md#frame).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Surface {
    Plane,
    Sphere,
    Parabola,
    Cone,
    Wave,
}

impl Surface {
    pub const ALL: [Surface; 5] =
        [Surface::Plane, Surface::Sphere, Surface::Parabola, Surface::Cone, Surface::Wave];

    pub fn as_str(self) -> &'static str {
        match self {
            Surface::Plane => "plane",
            Surface::Sphere => "sphere",
            Surface::Parabola => "parabola",
            Surface::Cone => "cone",
            Surface::Wave => "wave",
        }
    }

    /// The surface spelled `name`; anything else is `invalid_argument`.
    pub fn from_name(name: &str) -> Result<Surface> {
        Surface::ALL
            .into_iter()
            .find(|x| x.as_str() == name)
            .ok_or_else(|| CgError::invalid(format!("unknown surface {name:?}")))
    }

    /// The parameters the surface reads, in the table's order, with their defaults
    /// (spec/bump.md#frame-params).
    pub fn params(self) -> &'static [(Param, f64)] {
        match self {
            Surface::Plane => &[],
            Surface::Sphere => &[(Param::Radius, 280.0)],
            Surface::Parabola => &[(Param::Radius, 280.0), (Param::Height, 140.0)],
            Surface::Cone => &[(Param::Radius, 280.0), (Param::Height, 280.0)],
            Surface::Wave => &[(Param::Amplitude, 20.0), (Param::Wavelength, 128.0)],
        }
    }
}

/// A key of `bump.frame`'s `params` (spec/bump.md#frame-params).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Param {
    Radius,
    Height,
    Amplitude,
    Wavelength,
}

impl Param {
    pub fn as_str(self) -> &'static str {
        match self {
            Param::Radius => "radius",
            Param::Height => "height",
            Param::Amplitude => "amplitude",
            Param::Wavelength => "wavelength",
        }
    }

    /// A size in [2^-60, 2^60]; the others (heights, amplitude) lie in [−2^60, 2^60].
    fn is_size(self) -> bool {
        matches!(self, Param::Radius | Param::Wavelength)
    }
}

/// The parameters a call gives; an absent one takes its surface's default.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameParams {
    pub radius: Option<f64>,
    pub height: Option<f64>,
    pub amplitude: Option<f64>,
    pub wavelength: Option<f64>,
}

impl FrameParams {
    pub fn get(&self, p: Param) -> Option<f64> {
        match p {
            Param::Radius => self.radius,
            Param::Height => self.height,
            Param::Amplitude => self.amplitude,
            Param::Wavelength => self.wavelength,
        }
    }

    pub fn set(&mut self, p: Param, value: f64) {
        match p {
            Param::Radius => self.radius = Some(value),
            Param::Height => self.height = Some(value),
            Param::Amplitude => self.amplitude = Some(value),
            Param::Wavelength => self.wavelength = Some(value),
        }
    }
}

/// The frame at a hit (spec/bump.md#frame); a miss is `None`, every field null on the
/// wire.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    pub point: Vec3,
    /// The outward unit normal, toward the viewer.
    pub n: Vec3,
    /// ∂P/∂uu, ∂P/∂vv with their lengths.
    pub du: Vec3,
    pub dv: Vec3,
    /// The pattern coordinates of `point`, as `bump.pattern` takes them.
    pub uu: f64,
    pub vv: f64,
    /// The lecture's literal Du, Dv: `None` on the height fields and at the poles.
    pub lecture_du: Option<Vec3>,
    pub lecture_dv: Option<Vec3>,
}

/// The surface's parameters with defaults filled in, in the table's order: every
/// `invalid_argument` check before the first range check (spec/bump.md#frame-params).
fn surface_params(surface: Surface, params: &FrameParams) -> Result<[f64; 2]> {
    let reads = surface.params();
    let mut out = [0.0; 2];
    for (o, &(p, default)) in out.iter_mut().zip(reads) {
        *o = params.get(p).unwrap_or(default);
        if !o.is_finite() {
            return Err(CgError::invalid(format!("params.{} must be finite", p.as_str())));
        }
    }
    for (&v, &(p, _)) in out.iter().zip(reads) {
        let lo = if p.is_size() { SIZE_MIN } else { -SIZE_MAX };
        if !(lo <= v && v <= SIZE_MAX) {
            let range = if p.is_size() { "[2^-60, 2^60]" } else { "[-2^60, 2^60]" };
            return Err(CgError::out_of_range(format!("params.{} must be in {range}", p.as_str())));
        }
    }
    Ok(out)
}

/// The frame of `surface` at the pixel (x, y), x to the right, y up; `None` where the
/// pixel misses (spec/bump.md#frame).
pub fn frame(surface: Surface, x: f64, y: f64, params: &FrameParams) -> Result<Option<Frame>> {
    check_num(x, "x")?;
    check_num(y, "y")?;
    let [p0, p1] = surface_params(surface, params)?;
    match surface {
        Surface::Plane => Ok(Some(plane_frame(x, y))),
        Surface::Sphere => sphere_frame(x, y, p0),
        Surface::Parabola => parabola_frame(x, y, p0, p1),
        Surface::Cone => cone_frame(x, y, p0, p1),
        Surface::Wave => wave_frame(x, y, p0, p1).map(Some),
    }
}

/// Slide "Bump Map - Plane": P(uu, vv) = (uu, vv, 0), uu = x, vv = y bit for bit
/// (spec/bump.md#plane). The lecture's Du = (−1, 0, 0) is −∂P/∂uu (erratum 4).
pub fn plane_frame(x: f64, y: f64) -> Frame {
    Frame {
        point: Vec3::new(x, y, 0.0),
        n: Vec3::new(0.0, 0.0, 1.0),
        du: Vec3::new(1.0, 0.0, 0.0),
        dv: Vec3::new(0.0, 1.0, 0.0),
        uu: x,
        vv: y,
        lecture_du: Some(Vec3::new(-1.0, 0.0, 0.0)),
        lecture_dv: Some(Vec3::new(0.0, 1.0, 0.0)),
    }
}

/// The lecture's `-1*Norm(w)` (spec/bump.md#sphere):
/// `None` where w has zero length (the poles), where `Norm` would divide 0 by 0.
pub fn lecture_tangent(w: Vec3) -> Option<Vec3> {
    let l = dot(w, w).sqrt();
    if l == 0.0 {
        return None;
    }
    // -1 * v is negation bit for bit, so the zeros flip sign.
    Some(Vec3::new(-(w.x / l), -(w.y / l), -(w.z / l)))
}

/// Slide "Bump Map Code — Big Sphere": the front hemisphere of radius r, its left-handed
/// (uu, vv) frame, uu and vv through `atan` and `acos` (spec/bump.md#sphere).
pub fn sphere_frame(x: f64, y: f64, r: f64) -> Result<Option<Frame>> {
    let d = (r * r - y * y) - x * x; // radius*radius - y*y - x*x, left to right
    if d < 0.0 {
        return Ok(None); // also the squares that overflow: d = -inf
    }
    let z = d.sqrt(); // d is never -0.0, so z is +0.0 on the rim
    let point = Vec3::new(x, y, z);
    let n = unit(point, "(x, y, z)")?;
    // du = (π/360)·(z, 0, −x), dv = (π/360)·(xy/s, −s, yz/s).
    let du = Vec3::new(z * K, 0.0, (-x) * K);
    let s = (x * x + z * z).sqrt();
    let dv = if s == 0.0 {
        Vec3::new(0.0, 0.0, y * K) // a pole: the θ = 0 limit
    } else {
        Vec3::new(((x * y) / s) * K, (-s) * K, ((y * z) / s) * K)
    };
    // A guard only: |y/r| <= 1 on every hit (spec/bump.md#sphere, the proof).
    let c = clamp(y / r, -1.0, 1.0);
    let vv = (c.acos() * 360.0) / PI;
    // The rim (z == 0): x/z would be ±inf, or 0/0 at a pole, so no division there.
    let theta = if z == 0.0 {
        if x > 0.0 {
            H
        } else if x < 0.0 {
            -H
        } else {
            0.0
        }
    } else {
        (x / z).atan()
    };
    let uu = ((H + theta) * 360.0) / PI;
    let lecture_du = lecture_tangent(Vec3::new(z, 0.0, -x));
    let lecture_dv = lecture_tangent(Vec3::new(-(x * y), x * x + z * z, -(y * z)));
    Ok(Some(Frame { point, n, du, dv, uu, vv, lecture_du, lecture_dv }))
}

/// P(uu, vv) = (uu, vv, h(uu, vv)) with uu = x, vv = y: right-handed, n = unit(−hx, −hy, 1)
/// (spec/bump.md#height-fields).
pub fn height_field_frame(x: f64, y: f64, z: f64, hx: f64, hy: f64) -> Result<Frame> {
    let n = unit(Vec3::new(-hx, -hy, 1.0), "(-hx, -hy, 1)")?;
    Ok(Frame {
        point: Vec3::new(x, y, z),
        n,
        du: Vec3::new(1.0, 0.0, hx),
        dv: Vec3::new(0.0, 1.0, hy),
        uu: x,
        vv: y,
        lecture_du: None,
        lecture_dv: None,
    })
}

/// A paraboloid cap h = H·(1 − (x² + y²)/R²) over the disc of radius R
/// (spec/bump.md#height-fields).
#[allow(clippy::neg_cmp_op_on_partial_ord)] // `!(d2 <= rr)`: the NaN-safe miss test
pub fn parabola_frame(x: f64, y: f64, radius: f64, height: f64) -> Result<Option<Frame>> {
    let rr = radius * radius;
    let d2 = x * x + y * y;
    if !(d2 <= rr) {
        return Ok(None); // NaN-safe: a d2 that overflowed to +inf misses too
    }
    let z = height * (1.0 - d2 / rr);
    let c = (2.0 * height) / rr;
    height_field_frame(x, y, z, -(c * x), -(c * y)).map(Some)
}

/// A cone h = H − (H/R)·ρ over the same disc, the apex taking the axis
/// (spec/bump.md#height-fields).
#[allow(clippy::neg_cmp_op_on_partial_ord)] // `!(d2 <= rr)`: the NaN-safe miss test
pub fn cone_frame(x: f64, y: f64, radius: f64, height: f64) -> Result<Option<Frame>> {
    let rr = radius * radius;
    let d2 = x * x + y * y;
    if !(d2 <= rr) {
        return Ok(None);
    }
    let rho = d2.sqrt();
    let m = height / radius;
    let z = height - m * rho;
    if rho == 0.0 {
        // The apex has no tangent plane (also d2 underflowing to 0).
        return height_field_frame(x, y, z, 0.0, 0.0).map(Some);
    }
    height_field_frame(x, y, z, -((m * x) / rho), -((m * y) / rho)).map(Some)
}

/// A wavy sheet h = (A/2)·W(x·32/L), crests along y; every pixel hits
/// (spec/bump.md#height-fields).
pub fn wave_frame(x: f64, y: f64, amplitude: f64, wavelength: f64) -> Result<Frame> {
    let k = 32.0 / wavelength;
    let a = fin1(x * k, "x * k")?;
    let (w, g) = wave(a);
    let z = (amplitude * w) / 2.0;
    let hx = ((amplitude * g) * k) / 2.0;
    height_field_frame(x, y, z, hx, 0.0)
}

// spec/bump.md#pattern

/// A bump pattern of the gallery (spec/bump.md#pattern).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Pattern {
    Dimples,
    Spheres,
    HorizontalWave,
    VerticalWave,
    Ripple,
    Ripples,
    Mesh,
    Waffle,
    Squares,
    DotsAndDimples,
}

impl Pattern {
    pub const ALL: [Pattern; 10] = [
        Pattern::Dimples,
        Pattern::Spheres,
        Pattern::HorizontalWave,
        Pattern::VerticalWave,
        Pattern::Ripple,
        Pattern::Ripples,
        Pattern::Mesh,
        Pattern::Waffle,
        Pattern::Squares,
        Pattern::DotsAndDimples,
    ];

    pub fn as_str(self) -> &'static str {
        match self {
            Pattern::Dimples => "dimples",
            Pattern::Spheres => "spheres",
            Pattern::HorizontalWave => "horizontal_wave",
            Pattern::VerticalWave => "vertical_wave",
            Pattern::Ripple => "ripple",
            Pattern::Ripples => "ripples",
            Pattern::Mesh => "mesh",
            Pattern::Waffle => "waffle",
            Pattern::Squares => "squares",
            Pattern::DotsAndDimples => "dots_and_dimples",
        }
    }

    /// The pattern spelled `name`; anything else is `invalid_argument`.
    pub fn from_name(name: &str) -> Result<Pattern> {
        Pattern::ALL
            .into_iter()
            .find(|x| x.as_str() == name)
            .ok_or_else(|| CgError::invalid(format!("unknown pattern {name:?}")))
    }
}

/// `{b, bu, bv}`: the height B and its gradient (∂B/∂uu, ∂B/∂vv).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bump {
    pub b: f64,
    pub bu: f64,
    pub bv: f64,
}

/// No bump: `{0.0, 0.0, 0.0}`, all +0.
pub const FLAT: Bump = Bump { b: 0.0, bu: 0.0, bv: 0.0 };

/// `(m, odd)` with w = 32·k + m, 0 <= m < 32, odd = k mod 2 (spec/bump.md#cell).
pub fn cell(w: f64) -> (f64, bool) {
    let mut m2 = w % 64.0; // fmod: exact, the sign of w, |m2| < 64
    if m2 < 0.0 {
        m2 += 64.0; // one rounding; may land on 64.0
    }
    if m2 == 64.0 {
        m2 = 0.0; // w a hair below a multiple of 64
    }
    if m2 >= 32.0 {
        return (m2 - 32.0, true); // exact (Sterbenz)
    }
    if m2 == 0.0 {
        m2 = 0.0; // -0.0 (w = -0.0 or -64k) becomes +0.0
    }
    (m2, false)
}

/// The parabolic sine: `(W(x), W′(x))`, period 32, amplitude 2, C¹, no libm
/// (spec/bump.md#wave).
pub fn wave(x: f64) -> (f64, f64) {
    let (m, _) = cell(x);
    if m < 16.0 {
        return ((m * (16.0 - m)) / 32.0, (8.0 - m) / 16.0);
    }
    let n = m - 16.0; // exact
    (0.0 - (n * (16.0 - n)) / 32.0, (n - 8.0) / 16.0) // 0.0 - …: W(16) is +0
}

/// A spherical cap of radius 15, 5 high, its rim where 225 − s² − t² = 100
/// (spec/bump.md#patterns).
pub fn cap(s: f64, t: f64) -> Bump {
    let q = (225.0 - s * s) - t * t;
    if q > 100.0 {
        let r = q.sqrt();
        return Bump { b: r - 10.0, bu: (-s) / r, bv: (-t) / r };
    }
    FLAT
}

/// The cap upside down: a dimple 5 deep with continuous coordinates
/// (spec/bump.md#patterns).
pub fn cup(s: f64, t: f64) -> Bump {
    let q = (225.0 - s * s) - t * t;
    if q > 100.0 {
        let r = q.sqrt();
        return Bump { b: 10.0 - r, bu: s / r, bv: t / r };
    }
    FLAT
}

/// The gradient `(g·s/ρ, g·t/ρ)` of a radial height, `(0, 0)` at the centre
/// (spec/bump.md#patterns).
pub fn ring_gradient(g: f64, s: f64, t: f64, rho: f64) -> (f64, f64) {
    if rho == 0.0 {
        return (0.0, 0.0); // also rho underflowing to 0: no direction
    }
    ((g * s) / rho, (g * t) / rho)
}

/// A rounded ridge 2 high and 8 wide along the cell border |s| = 16: `(height, slope)`
/// (spec/bump.md#patterns).
pub fn ridge(s: f64) -> (f64, f64) {
    let d = 16.0 - s.abs(); // exact where it matters (|s| >= 8)
    if d < 4.0 {
        let g = if s > 0.0 { d / 4.0 } else { (0.0 - d) / 4.0 };
        return ((16.0 - d * d) / 8.0, g);
    }
    (0.0, 0.0)
}

/// Slide "Bump Map Code — Dimples", with C's `(int)` and `%` (spec/bump.md#dimples).
/// Quantised to unit squares; no dimples at negative coordinates (erratum 11).
pub fn dimples(uu: f64, vv: f64) -> Result<Bump> {
    let iu = c_rem(trunc_int32(uu)? as i64, 30) - 15;
    let iv = c_rem(trunc_int32(vv)? as i64, 30) - 15;
    let (fu, fv) = (iu as f64, iv as f64); // exact: |iu|, |iv| < 45
    let r2 = (225.0 - fu * fu) - fv * fv;
    if r2 > 100.0 {
        let root = r2.sqrt();
        // The lecture's Bu = iu/sqrt(r2) is the gradient of b = 10 - sqrt(r2): a depression.
        return Ok(Bump { b: 10.0 - root, bu: fu / root, bv: fv / root });
    }
    Ok(FLAT)
}

/// `name`'s height and gradient at (uu, vv) (spec/bump.md#pattern). NaN is
/// `invalid_argument` for every pattern, checked on both coordinates first; an infinite
/// coordinate is `out_of_range` for dimples (the int cast), `invalid_argument` otherwise.
pub fn pattern(name: Pattern, uu: f64, vv: f64) -> Result<Bump> {
    if uu.is_nan() || vv.is_nan() {
        return Err(CgError::invalid("uu and vv must not be NaN"));
    }
    if name == Pattern::Dimples {
        return dimples(uu, vv);
    }
    check_num(uu, "uu")?;
    check_num(vv, "vv")?;
    match name {
        Pattern::HorizontalWave => {
            let (w, g) = wave(vv);
            return Ok(Bump { b: w, bu: 0.0, bv: g });
        }
        Pattern::VerticalWave => {
            let (w, g) = wave(uu);
            return Ok(Bump { b: w, bu: g, bv: 0.0 });
        }
        Pattern::Ripple => {
            let r2 = fin1(uu * uu + vv * vv, "uu^2 + vv^2")?;
            let rho = r2.sqrt();
            let (w, g) = wave(rho + 8.0); // a crest at the centre: smooth there
            let (bu, bv) = ring_gradient(g, uu, vv, rho);
            return Ok(Bump { b: w, bu, bv });
        }
        _ => {}
    }
    let (mu, odd_u) = cell(uu);
    let (mv, odd_v) = cell(vv);
    let s = mu - 16.0;
    let t = mv - 16.0;
    Ok(match name {
        Pattern::Spheres => cap(s, t),
        Pattern::DotsAndDimples if odd_u == odd_v => cap(s, t),
        Pattern::DotsAndDimples => cup(s, t),
        Pattern::Ripples => {
            let rho = (s * s + t * t).sqrt();
            let (w, g) = wave(4.0 * rho + 8.0);
            let (bu, bv) = ring_gradient(g, s, t, rho);
            Bump { b: w / 4.0, bu, bv }
        }
        Pattern::Mesh => {
            let (hs, gs) = ridge(s);
            let (ht, gt) = ridge(t);
            Bump { b: hs + ht, bu: gs, bv: gt }
        }
        Pattern::Waffle => waffle(s, t),
        Pattern::Squares => squares(s, t),
        Pattern::Dimples | Pattern::HorizontalWave | Pattern::VerticalWave | Pattern::Ripple => {
            unreachable!("handled above")
        }
    })
}

/// `(c, along_u, side)`: c = max(|s|, |t|), a tie going to u, side the signed coordinate
/// of the dominant axis (spec/bump.md#patterns).
pub fn dominant(s: f64, t: f64) -> (f64, bool, f64) {
    let (a_s, a_t) = (s.abs(), t.abs()); // abs clears the sign bit
    if a_s >= a_t {
        (a_s, true, s)
    } else {
        (a_t, false, t)
    }
}

/// The bevel slope `g` along the dominant axis, `0.0` along the other
/// (spec/bump.md#patterns).
fn axis(along_u: bool, g: f64) -> (f64, f64) {
    if along_u {
        (g, 0.0)
    } else {
        (0.0, g)
    }
}

/// Square pockets 2 deep: floor c < 8, bevel 8 <= c < 12 (slope +0.5 outward), flat
/// grid c >= 12 (spec/bump.md#patterns).
pub fn waffle(s: f64, t: f64) -> Bump {
    let (c, along_u, side) = dominant(s, t);
    if c < 8.0 {
        return Bump { b: -2.0, bu: 0.0, bv: 0.0 };
    }
    if c < 12.0 {
        let (bu, bv) = axis(along_u, if side > 0.0 { 0.5 } else { -0.5 });
        return Bump { b: (c - 12.0) / 2.0, bu, bv };
    }
    FLAT
}

/// Raised square tiles 2 high: top c < 10, bevel 10 <= c < 14 (slope −0.5 outward),
/// grout c >= 14 (spec/bump.md#patterns).
pub fn squares(s: f64, t: f64) -> Bump {
    let (c, along_u, side) = dominant(s, t);
    if c < 10.0 {
        return Bump { b: 2.0, bu: 0.0, bv: 0.0 };
    }
    if c < 14.0 {
        let (bu, bv) = axis(along_u, if side > 0.0 { -0.5 } else { 0.5 });
        return Bump { b: (14.0 - c) / 2.0, bu, bv };
    }
    FLAT
}

// spec/bump.md#apply

/// The perturbed unit normal unit(m + (bu·(m × dv) − bv·(m × du)) / t), m = unit(n),
/// t = m·(du × dv): Blinn's unit form, oriented by n on either handedness
/// (spec/bump.md#apply).
pub fn apply(n: Vec3, du: Vec3, dv: Vec3, bu: f64, bv: f64) -> Result<Vec3> {
    check_vec(n, "n")?;
    check_vec(du, "du")?;
    check_vec(dv, "dv")?;
    check_num(bu, "bu")?;
    check_num(bv, "bv")?;
    let m = unit(n, "n")?;
    let c = fin(cross(du, dv), "du x dv")?;
    let t = fin1(dot(m, c), "n . (du x dv)")?; // the signed area ±|du x dv|
    if t == 0.0 {
        return Err(CgError::degenerate("du, dv and n span no volume"));
    }
    let a = fin(cross(m, dv), "n x dv")?;
    let b = fin(cross(m, du), "n x du")?;
    // The signed t turns the tangential part around on a left-handed frame (the sphere),
    // so that B stays a height along n.
    let d = fin(
        Vec3::new((bu * a.x - bv * b.x) / t, (bu * a.y - bv * b.y) / t, (bu * a.z - bv * b.z) / t),
        "D",
    )?;
    let p = fin(Vec3::new(m.x + d.x, m.y + d.y, m.z + d.z), "n + D")?;
    unit(p, "n + D")
}

// spec/bump.md#apply-lecture

/// The slides' own N' = N + Bu·Du − Bv·Dv on the vectors as given, not normalised
/// (spec/bump.md#apply-lecture).
pub fn apply_lecture(n: Vec3, du: Vec3, dv: Vec3, bu: f64, bv: f64) -> Result<Vec3> {
    check_vec(n, "n")?;
    check_vec(du, "du")?;
    check_vec(dv, "dv")?;
    check_num(bu, "bu")?;
    check_num(bv, "bv")?;
    let d =
        fin(Vec3::new(bu * du.x - bv * dv.x, bu * du.y - bv * dv.y, bu * du.z - bv * dv.z), "D")?;
    fin(Vec3::new(n.x + d.x, n.y + d.y, n.z + d.z), "N + D")
}

// spec/bump.md#image-gradient

/// How `bump.image_gradient` extends the image past its border.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Edge {
    /// Repeat the border pixels outward.
    Clamp,
    /// Tile the image.
    Wrap,
}

impl Edge {
    pub const ALL: [Edge; 2] = [Edge::Clamp, Edge::Wrap];

    pub fn as_str(self) -> &'static str {
        match self {
            Edge::Clamp => "clamp",
            Edge::Wrap => "wrap",
        }
    }

    /// The edge spelled `name`; anything else is `invalid_argument`.
    pub fn from_name(name: &str) -> Result<Edge> {
        Edge::ALL
            .into_iter()
            .find(|x| x.as_str() == name)
            .ok_or_else(|| CgError::invalid("edge must be clamp or wrap"))
    }
}

/// `{b, bu, bv}` of an image read as a height map (spec/bump.md#image-gradient).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImageGradient {
    pub b: f64,
    pub bu: f64,
    pub bv: f64,
}

/// `X(i, size)`: the edge rule, which extends the image to every integer index
/// (spec/bump.md#image-gradient).
fn edge_index(i: i64, size: i64, edge: Edge) -> i64 {
    match edge {
        Edge::Wrap => floor_mod(i, size),
        Edge::Clamp if i < 0 => 0,
        Edge::Clamp if i > size - 1 => size - 1,
        Edge::Clamp => i,
    }
}

/// Slide "Image as a Bump Map": the gray image as a height map, lighter raised, its
/// central differences at column u, v rows up from the bottom (spec/bump.md#image-gradient).
/// Differences on integers, then one division by 2G, then one product with `scale`.
pub fn image_gradient(
    image: &Image,
    u: i64,
    v: i64,
    scale: f64,
    edge: Edge,
) -> Result<ImageGradient> {
    check_image(image)?;
    check_num(scale, "scale")?;
    for (val, name) in [(u, "u"), (v, "v")] {
        if !(INT32_MIN..=INT32_MAX).contains(&val) {
            return Err(CgError::out_of_range(format!("{name} is outside int32")));
        }
    }
    if image.width == 0 || image.height == 0 {
        return Err(CgError::degenerate("an empty image has no height to sample"));
    }
    Ok(sample_gradient(image, u, v, scale, edge))
}

/// [`image_gradient`] after its checks, for a caller that validated the image, scale and
/// edge once and passes int32 u, v (spec/render.md#pixel).
pub fn sample_gradient(image: &Image, u: i64, v: i64, scale: f64, edge: Edge) -> ImageGradient {
    let (w, h, ch) = (image.width, image.height, image.channels);
    // G, the gray value of white.
    let big_g = ch * image.maxval;
    // j counts rows up from the bottom (v up, like the plane's vv = y). All i64: u ± 1,
    // row * width and the flat index cannot overflow.
    let gray = |i: i64, j: i64| -> i64 {
        let col = edge_index(i, w, edge);
        let row = (h - 1) - edge_index(j, h, edge);
        let base = ((row * w + col) * ch) as usize;
        image.pixels[base..base + ch as usize].iter().sum()
    };
    let d_u = gray(u + 1, v) - gray(u - 1, v); // exact integers
    let d_v = gray(u, v + 1) - gray(u, v - 1);
    let b = (gray(u, v) as f64 / big_g as f64) * scale;
    let bu = (d_u as f64 / (2 * big_g) as f64) * scale;
    let bv = (d_v as f64 / (2 * big_g) as f64) * scale;
    ImageGradient { b, bu, bv }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::errors::ErrorCode;

    fn v(x: f64, y: f64, z: f64) -> Vec3 {
        Vec3::new(x, y, z)
    }

    fn bits(a: Vec3) -> [u64; 3] {
        a.to_array().map(f64::to_bits)
    }

    /// Bitwise equality, so that -0.0 != 0.0.
    fn assert_vec(got: Vec3, want: Vec3) {
        assert_eq!(bits(got), bits(want), "got {got:?}, want {want:?}");
    }

    fn assert_bump(got: Bump, (b, bu, bv): (f64, f64, f64)) {
        let want = Bump { b, bu, bv };
        let same = [got.b, got.bu, got.bv].map(f64::to_bits) == [b, bu, bv].map(f64::to_bits);
        assert!(same, "got {got:?}, want {want:?}");
    }

    fn code<T: std::fmt::Debug>(r: Result<T>) -> ErrorCode {
        r.unwrap_err().code
    }

    #[test]
    fn constants_have_the_pinned_bits() {
        assert_eq!(PI.to_bits(), 0x400921FB54442D18);
        assert_eq!(H.to_bits(), 0x3FF921FB54442D18);
        assert_eq!(K.to_bits(), 0x3F81DF46A2529D39);
        assert_eq!(SIZE_MIN.to_bits(), 0x3C30000000000000);
        assert_eq!(SIZE_MAX.to_bits(), 0x43B0000000000000);
    }

    #[test]
    fn blinn_normal_on_the_plane_frame() {
        // pu = x, pv = y: N = (0*0 - 0*1, 0*0 - 1*0, 1*1 - 0*0) = (0, 0, 1), |N| = 1.
        // A = N x pv = (0*0 - 1*1, 1*0 - 0*0, 0*1 - 0*0) = (-1, 0, 0);
        // B = N x pu = (0*0 - 1*0, 1*1 - 0*0, 0*0 - 0*1) = (0, 1, 0).
        // D = (0.5*-1 - (-0.25)*0, 0.5*0 - (-0.25)*1, 0.5*0 - (-0.25)*0)
        //   = (-0.5 - -0, 0 - -0.25, 0 - -0) = (-0.5, 0.25, +0). |N| = 1: both forms agree.
        for form in Form::ALL {
            let r = blinn_normal(v(1.0, 0.0, 0.0), v(0.0, 1.0, 0.0), 0.5, -0.25, form).unwrap();
            assert_vec(r.n, v(0.0, 0.0, 1.0));
            assert_vec(r.a, v(-1.0, 0.0, 0.0));
            assert_vec(r.b, v(0.0, 1.0, 0.0));
            assert_vec(r.d, v(-0.5, 0.25, 0.0));
            assert_vec(r.n_prime, v(-0.5, 0.25, 1.0));
            assert_eq!(r.n_len, 1.0);
        }
    }

    #[test]
    fn blinn_lecture_form_is_six_times_too_steep_on_a_scaled_plane() {
        // pu = (2,0,0), pv = (0,3,0): N = (0,0,6), |N| = 6; A = N x pv = (0*0 - 6*3, 6*0 - 0*0,
        // 0*3 - 0*0) = (-18, 0, 0); B = N x pu = (0, 12, 0). bu = 1, bv = 0:
        // D = (1*-18 - 0*0, 1*0 - 0*12, 1*0 - 0*0) = (-18, 0 - 0, 0) = (-18, 0, 0).
        let (pu, pv) = (v(2.0, 0.0, 0.0), v(0.0, 3.0, 0.0));
        let lecture = blinn_normal(pu, pv, 1.0, 0.0, Form::Lecture).unwrap();
        assert_vec(lecture.d, v(-18.0, 0.0, 0.0));
        // N' = (-18, 0, 6): slope 18/6 = 3.
        assert_vec(lecture.n_prime, v(-18.0, 0.0, 6.0));
        // The unit form divides by |N| = 6: (-3, 0/6, 0/6), N' = (-3, 0, 6), slope 0.5.
        let unit_form = blinn_normal(pu, pv, 1.0, 0.0, Form::Unit).unwrap();
        assert_vec(unit_form.d, v(-3.0, 0.0, 0.0));
        assert_vec(unit_form.n_prime, v(-3.0, 0.0, 6.0));
        assert_eq!(unit_form.n_len, 6.0);
    }

    #[test]
    fn blinn_errors_in_order() {
        let (x, y) = (v(1.0, 0.0, 0.0), v(0.0, 1.0, 0.0));
        let inv = ErrorCode::InvalidArgument;
        assert_eq!(code(blinn_normal(v(f64::NAN, 0.0, 0.0), y, 0.0, 0.0, Form::Unit)), inv);
        assert_eq!(code(blinn_normal(x, y, 0.0, f64::INFINITY, Form::Unit)), inv);
        // pu || pv: N = 0.
        let par = blinn_normal(x, v(2.0, 0.0, 0.0), 0.0, 0.0, Form::Lecture);
        assert_eq!(code(par), ErrorCode::Degenerate);
        // N = (0, 0, 1e-170) is not zero, but |N|^2 = 1e-340 underflows to 0: degenerate.
        let tiny = blinn_normal(v(1e-170, 0.0, 0.0), y, 0.0, 0.0, Form::Lecture);
        assert_eq!(code(tiny), ErrorCode::Degenerate);
        // N = (0, 0, 1e160) is finite, |N|^2 = 1e320 overflows: out_of_range.
        let big = blinn_normal(v(1e80, 0.0, 0.0), v(0.0, 1e80, 0.0), 0.0, 0.0, Form::Unit);
        assert_eq!(code(big), ErrorCode::OutOfRange);
        // N itself overflows: 1e200 * 1e200.
        let huge = blinn_normal(v(1e200, 0.0, 0.0), v(0.0, 1e200, 0.0), 0.0, 0.0, Form::Unit);
        assert_eq!(code(huge), ErrorCode::OutOfRange);
    }

    #[test]
    fn exact_normal_with_b_zero_is_the_lecture_form_here() {
        // N = (0,0,1). P'u = ((1 + 0.5*0) + 0*0, (0 + 0.5*0) + 0*0, (0 + 0.5*1) + 0*0)
        // = (1, 0, 0.5); P'v = ((0 + -0.25*0) + 0, (1 + -0.25*0) + 0, (0 + -0.25*1) + 0)
        // = (0 + -0 + 0, 1, -0.25) = (0, 1, -0.25).
        // N' = (0*-0.25 - 0.5*1, 0.5*0 - 1*-0.25, 1*1 - 0*0) = (-0 - 0.5, 0 - -0.25, 1)
        //    = (-0.5, 0.25, 1): every operation exact, so the same bits as blinn_normal.
        let z = v(0.0, 0.0, 0.0);
        let (x, y) = (v(1.0, 0.0, 0.0), v(0.0, 1.0, 0.0));
        let r = exact_normal(x, y, z, z, 0.0, 0.5, -0.25).unwrap();
        assert_vec(r.n, v(0.0, 0.0, 1.0));
        assert_vec(r.pu_prime, v(1.0, 0.0, 0.5));
        assert_vec(r.pv_prime, v(0.0, 1.0, -0.25));
        assert_vec(r.n_prime, v(-0.5, 0.25, 1.0));
        // The unit sphere at (0,0,1), P = (u, v, ..): pu = x, pv = y, N = (0,0,1), Nu = x,
        // Nv = y; b = 0.5 displaces by 0.5*N: P'u = (1 + 0.5*1, 0, 0) = (1.5, 0, 0),
        // P'v = (0, 1.5, 0), N' = (0, 0, 2.25) = 1.5^2 * N.
        let r = exact_normal(x, y, x, y, 0.5, 0.0, 0.0).unwrap();
        assert_vec(r.n_prime, v(0.0, 0.0, 2.25));
        assert_eq!(code(exact_normal(x, x, z, z, 0.0, 0.0, 0.0)), ErrorCode::Degenerate);
        assert_eq!(code(exact_normal(x, y, z, z, f64::NAN, 0.0, 0.0)), ErrorCode::InvalidArgument);
    }

    #[test]
    fn plane_frame_keeps_x_and_y_bit_for_bit() {
        let f = frame(Surface::Plane, -0.0, 3.5, &FrameParams::default()).unwrap().unwrap();
        assert_vec(f.point, v(-0.0, 3.5, 0.0));
        assert_eq!((f.uu.to_bits(), f.vv), ((-0.0f64).to_bits(), 3.5));
        assert_vec(f.n, v(0.0, 0.0, 1.0));
        assert_vec(f.du, v(1.0, 0.0, 0.0));
        assert_vec(f.dv, v(0.0, 1.0, 0.0));
        assert_vec(f.lecture_du.unwrap(), v(-1.0, 0.0, 0.0)); // -dP/duu, erratum 4
        assert_vec(f.lecture_dv.unwrap(), v(0.0, 1.0, 0.0));
    }

    #[test]
    fn sphere_frame_at_the_centre_of_the_equator() {
        // r = 280, (0, 0): d = (78400 - 0) - 0, z = 280, n = (0/280, 0/280, 280/280).
        // du = (280K, 0, (-0)K) = (280K, 0, -0); s = sqrt(0 + 78400) = 280,
        // dv = (((0*0)/280)K, (-280)K, ((0*280)/280)K) = (0, -280K, 0).
        // vv = (acos(0)*360)/PI = (H*360)/PI = 180; theta = atan(0/280) = 0, uu = 180.
        // lecture_du = -(280, 0, -0)/280 = (-1, -0, 0);
        // lecture_dv = -(-(0*0), 0 + 78400, -(0*280))/280 = -(-0, 1, -0) = (0, -1, 0).
        let f = sphere_frame(0.0, 0.0, 280.0).unwrap().unwrap();
        assert_vec(f.point, v(0.0, 0.0, 280.0));
        assert_vec(f.n, v(0.0, 0.0, 1.0));
        assert_vec(f.du, v(280.0 * K, 0.0, -0.0));
        assert_vec(f.dv, v(0.0, -280.0 * K, 0.0));
        assert_eq!((f.uu, f.vv), (180.0, 180.0));
        assert_vec(f.lecture_du.unwrap(), v(-1.0, -0.0, 0.0));
        assert_vec(f.lecture_dv.unwrap(), v(0.0, -1.0, 0.0));
    }

    #[test]
    fn sphere_frame_on_the_rim_and_at_the_poles() {
        // East rim (280, 0): d = (78400 - 0) - 78400 = +0, z = +0: no division,
        // theta = +H, uu = ((H + H)*360)/PI = (PI*360)/PI = 360. n = (1, 0, 0).
        let f = sphere_frame(280.0, 0.0, 280.0).unwrap().unwrap();
        assert_eq!((f.uu, f.vv), (360.0, 180.0));
        assert_vec(f.n, v(1.0, 0.0, 0.0));
        assert_vec(f.du, v(0.0, 0.0, -280.0 * K));
        // lecture_du = -(0, 0, -280)/280 = (-0, -0, 1).
        assert_vec(f.lecture_du.unwrap(), v(-0.0, -0.0, 1.0));
        // West rim: theta = -H, uu = (0*360)/PI = 0.
        assert_eq!(sphere_frame(-280.0, 0.0, 280.0).unwrap().unwrap().uu, 0.0);
        // North pole (0, 280): z = +0, x = 0: theta = 0, uu = 180; c = 1, vv = 0.
        // du = (0*K, 0, (-0)*K) = (0, 0, -0); s = sqrt(0 + 0) = 0: dv = (0, 0, 280K).
        // Both lecture vectors are zero: (0, 0, -0) and (-(0*280), 0 + 0, -(280*0)).
        let f = sphere_frame(0.0, 280.0, 280.0).unwrap().unwrap();
        assert_eq!((f.uu, f.vv), (180.0, 0.0));
        assert_vec(f.n, v(0.0, 1.0, 0.0));
        assert_vec(f.du, v(0.0, 0.0, -0.0));
        assert_vec(f.dv, v(0.0, 0.0, 280.0 * K));
        assert_eq!((f.lecture_du, f.lecture_dv), (None, None));
        // South pole: acos(-1) = PI, vv = (PI*360)/PI = 360; dv = (0, 0, -280K).
        let f = sphere_frame(0.0, -280.0, 280.0).unwrap().unwrap();
        assert_eq!((f.uu, f.vv), (180.0, 360.0));
        assert_vec(f.dv, v(0.0, 0.0, -280.0 * K));
        // A pole frame has du = 0: apply is degenerate there.
        assert_eq!(code(apply(f.n, f.du, f.dv, 0.0, 0.0)), ErrorCode::Degenerate);
        // (200, 200): d = 78400 - 40000 - 40000 = -1600 < 0: a miss. 1e200: y*y = inf, a miss.
        assert_eq!(sphere_frame(200.0, 200.0, 280.0), Ok(None));
        assert_eq!(sphere_frame(0.0, 1e200, 280.0), Ok(None));
    }

    #[test]
    fn height_fields_and_params() {
        let p = FrameParams::default();
        // Parabola apex (-0, 0): hx = -(c * -0) = -(-0) = +0 (c = 280/78400 > 0),
        // hy = -(c*0) = -0: n = unit(-(+0), -(-0), 1) = (-0, 0, 1), du = (1, 0, 0), z = 140.
        let f = frame(Surface::Parabola, -0.0, 0.0, &p).unwrap().unwrap();
        assert_vec(f.point, v(-0.0, 0.0, 140.0));
        assert_vec(f.du, v(1.0, 0.0, 0.0));
        assert_vec(f.dv, v(0.0, 1.0, -0.0));
        assert_vec(f.n, v(-0.0, 0.0, 1.0));
        // The rim d2 == rr hits (z = 140*(1 - 1) = 0), a hair beyond misses.
        assert_eq!(frame(Surface::Parabola, 280.0, 0.0, &p).unwrap().unwrap().point.z, 0.0);
        assert_eq!(frame(Surface::Parabola, 280.00000000000006, 0.0, &p), Ok(None));
        // Cone apex: the axis, n = unit(-0, -0, 1) = (-0, -0, 1).
        let f = frame(Surface::Cone, 0.0, 0.0, &p).unwrap().unwrap();
        assert_vec(f.n, v(-0.0, -0.0, 1.0));
        assert_eq!(f.point.z, 280.0);
        // Wave at x = 32 (a = 32*32/128 = 8, the crest): W = 2, W' = 0: z = 20*2/2 = 20,
        // hx = ((20*0)*0.25)/2 = 0, n = (-0, -0, 1): hy = +0, so n.y = -0.
        let f = frame(Surface::Wave, 32.0, 5.0, &p).unwrap().unwrap();
        assert_eq!(f.point.z, 20.0);
        assert_vec(f.n, v(-0.0, -0.0, 1.0));
        let params = |radius, height| FrameParams { radius, height, ..FrameParams::default() };
        let bad = frame(Surface::Parabola, 0.0, 0.0, &params(Some(0.0), Some(f64::NAN)));
        assert_eq!(code(bad), ErrorCode::InvalidArgument); // invalid before the range
        let small = frame(Surface::Sphere, 0.0, 0.0, &params(Some(SIZE_MIN / 2.0), None));
        assert_eq!(code(small), ErrorCode::OutOfRange);
        let neg = frame(Surface::Cone, 0.0, 0.0, &params(None, Some(-SIZE_MAX)));
        // A funnel: -2^60 is in range.
        assert!(neg.unwrap().is_some());
        // The plane reads no parameter: a NaN radius is ignored.
        assert!(frame(Surface::Plane, 0.0, 0.0, &params(Some(f64::NAN), None)).is_ok());
        let wave_params = FrameParams { wavelength: Some(1.0), ..FrameParams::default() };
        let overflow = frame(Surface::Wave, 1e308, 0.0, &wave_params);
        assert_eq!(code(overflow), ErrorCode::OutOfRange); // x*k = 3.2e309
    }

    #[test]
    fn cell_folds_into_0_32_with_parity() {
        // fmod(-0.0, 64) = -0.0, not < 0, mapped to +0.
        assert_eq!(cell(-0.0).0.to_bits(), 0.0f64.to_bits());
        // fmod(-64, 64) = -0 too.
        assert_eq!(cell(-64.0).0.to_bits(), 0.0f64.to_bits());
        // -1 -> 63 -> (31, odd); 32 -> (0, odd); -32 -> -32 + 64 = 32 -> (0, odd).
        assert_eq!(cell(-1.0), (31.0, true));
        assert_eq!(cell(32.0), (0.0, true));
        assert_eq!(cell(-32.0), (0.0, true));
        // fmod(100, 64) = 36 -> (4, odd); fmod(-96, 64) = -32 -> 32 -> (0, odd): -96 = 32*-3.
        assert_eq!(cell(100.0), (4.0, true));
        assert_eq!(cell(-96.0), (0.0, true));
        // -1e-20 + 64 rounds to 64, which is mapped to 0: the even cell.
        assert_eq!(cell(-1e-20), (0.0, false));
        // The largest double below 64 stays below 32 after the exact subtraction.
        let below = f64::from_bits(64.0f64.to_bits() - 1);
        assert_eq!(cell(below), (below - 32.0, true));
    }

    #[test]
    fn wave_samples() {
        // W(0) = 0*16/32 = 0, W'(0) = 8/16; W(8) = 64/32 = 2, W' = 0;
        // W(16): n = 0, 0.0 - 0/32 = +0, W' = -8/16; W(24): n = 8, 0 - 64/32 = -2.
        assert_eq!(wave(0.0), (0.0, 0.5));
        assert_eq!(wave(8.0), (2.0, 0.0));
        let (w16, g16) = wave(16.0);
        assert_eq!((w16.to_bits(), g16), (0.0f64.to_bits(), -0.5));
        assert_eq!(wave(24.0), (-2.0, 0.0));
        assert_eq!(wave(-8.0), (-2.0, 0.0)); // -8 -> 56 -> (24, odd)
    }

    #[test]
    fn dimples_at_a_cell_centre_and_on_the_rim() {
        // (15.5, 45): (int) 15 % 30 - 15 = 0, 45 % 30 - 15 = 0: r2 = 225, root 15,
        // b = 10 - 15 = -5, bu = 0/15 = +0, bv = +0 (the lecture's `if (iu == 0) Bu = 0`).
        assert_bump(pattern(Pattern::Dimples, 15.5, 45.0).unwrap(), (-5.0, 0.0, 0.0));
        // (26.9, 17): iu = 26 - 15 = 11, iv = 2: r2 = (225 - 121) - 4 = 100, not > 100: flat.
        assert_bump(dimples(26.9, 17.0).unwrap(), (0.0, 0.0, 0.0));
        // (25, 19): iu = 10, iv = 4: r2 = 109 > 100.
        let root = 109f64.sqrt();
        assert_bump(dimples(25.0, 19.0).unwrap(), (10.0 - root, 10.0 / root, 4.0 / root));
        // Negative coordinates: (int)-20.7 = -20, C's -20 % 30 = -20, iu = -35:
        // r2 = (225 - 1225) - 0 < 0, flat (Python's % would give iu = -5, a dimple).
        assert_bump(dimples(-20.7, 15.0).unwrap(), (0.0, 0.0, 0.0));
        // (int)-0.5 = 0: iu = -15, r2 = (225 - 225) - 0 = 0: flat.
        assert_bump(dimples(-0.5, 15.0).unwrap(), (0.0, 0.0, 0.0));
    }

    #[test]
    fn dimples_int32_limits_and_nan_order() {
        let oor = ErrorCode::OutOfRange;
        assert!(pattern(Pattern::Dimples, 2147483647.5, 15.0).is_ok()); // truncates to 2^31-1
        assert_eq!(code(pattern(Pattern::Dimples, 2147483648.0, 15.0)), oor);
        assert_eq!(code(pattern(Pattern::Dimples, -2147483649.0, 15.0)), oor);
        assert_eq!(code(pattern(Pattern::Dimples, 15.0, f64::INFINITY)), oor);
        // NaN on either coordinate before either cast: (-inf, NaN) is invalid.
        let nan = pattern(Pattern::Dimples, f64::NEG_INFINITY, f64::NAN);
        assert_eq!(code(nan), ErrorCode::InvalidArgument);
        // For the other patterns an infinity is invalid, not out of range.
        let inf = pattern(Pattern::VerticalWave, f64::INFINITY, 0.0);
        assert_eq!(code(inf), ErrorCode::InvalidArgument);
        assert_eq!(code(pattern(Pattern::Ripple, 1e200, 0.0)), oor); // uu*uu overflows
    }

    #[test]
    fn patterns_and_their_zero_signs() {
        // spheres at the cell centre (16, 16): s = t = 0, q = 225, r = 15, b = 15 - 10 = 5,
        // bu = (-0)/15 = -0, bv = -0. The cup there: +0/15 = +0.
        assert_bump(pattern(Pattern::Spheres, 16.0, 16.0).unwrap(), (5.0, -0.0, -0.0));
        assert_bump(cup(0.0, 0.0), (-5.0, 0.0, 0.0));
        // dots_and_dimples: (16,16) both cells even -> cap; (48,16): 48 -> (16, odd) -> cup.
        assert_bump(pattern(Pattern::DotsAndDimples, 16.0, 16.0).unwrap(), (5.0, -0.0, -0.0));
        assert_bump(pattern(Pattern::DotsAndDimples, 48.0, 16.0).unwrap(), (-5.0, 0.0, 0.0));
        // ripple at the origin: rho = 0, W(8) = 2 (a crest), ring gradient (0, 0).
        assert_bump(pattern(Pattern::Ripple, 0.0, 0.0).unwrap(), (2.0, 0.0, 0.0));
        // mesh at (0, 16): s = -16, d = 16 - 16 = 0, s > 0 no: g = (0.0 - 0)/4 = +0,
        // h = (16 - 0)/8 = 2; t = 0, d = 16: flat. At (2, 16): d = 2, g = (0 - 2)/4.
        assert_bump(pattern(Pattern::Mesh, 0.0, 16.0).unwrap(), (2.0, 0.0, 0.0));
        assert_bump(pattern(Pattern::Mesh, 2.0, 16.0).unwrap(), (1.5, -0.5, 0.0));
        // waffle, tie |s| = |t| = 10 at (26, 26) goes to u: b = (10 - 12)/2 = -1, +0.5 outward.
        assert_bump(pattern(Pattern::Waffle, 26.0, 26.0).unwrap(), (-1.0, 0.5, 0.0));
        // The pocket floor at the cell centre; -0.0 is the cell border: t = 0 - 16, c = 16, flat.
        assert_bump(pattern(Pattern::Waffle, 16.0, 16.0).unwrap(), (-2.0, 0.0, 0.0));
        assert_bump(pattern(Pattern::Waffle, 16.0, -0.0).unwrap(), (0.0, 0.0, 0.0));
        // squares at s = -12, t = 3 (uu = 4, vv = 19): c = 12, b = (14 - 12)/2 = 1, +0.5.
        assert_bump(pattern(Pattern::Squares, 4.0, 19.0).unwrap(), (1.0, 0.5, 0.0));
        // horizontal_wave at vv = 16: W = +0, W' = -0.5.
        assert_bump(pattern(Pattern::HorizontalWave, 3.0, 16.0).unwrap(), (0.0, 0.0, -0.5));
        // ripples at the cell centre: W(8)/4 = 0.5.
        assert_bump(pattern(Pattern::Ripples, -16.0, 16.0).unwrap(), (0.5, 0.0, 0.0));
    }

    #[test]
    fn apply_on_the_plane_and_a_left_handed_frame() {
        let (n, x, y) = (v(0.0, 0.0, 1.0), v(1.0, 0.0, 0.0), v(0.0, 1.0, 0.0));
        // m = n, c = x × y = (0,0,1), t = 1, A = m × y = (-1,0,0), B = m × x = (0,1,0),
        // D = ((0.5*-1 - -0.25*0)/1, (0.5*0 - -0.25*1)/1, (0.5*0 - -0.25*0)/1)
        //   = (-0.5, 0.25, +0); p = (-0.5, 0.25, 1), |p|^2 = (0.25 + 0.0625) + 1.
        let l = 1.3125f64.sqrt();
        assert_vec(apply(n, x, y, 0.5, -0.25).unwrap(), v(-0.5 / l, 0.25 / l, 1.0 / l));
        // No bump: D = ((0*-1 - 0*0)/1, ..) = (-0, +0, +0), p = (0 + -0, 0, 1) = (0, 0, 1).
        assert_vec(apply(n, x, y, 0.0, 0.0).unwrap(), v(0.0, 0.0, 1.0));
        // Left-handed (du = y, dv = x): c = (0, 0, -1), t = -1; A = m × x = (0,1,0),
        // B = m × y = (-1,0,0); bu = 0.5: D = ((0.5*0 - 0*-1)/-1, (0.5*1 - 0*0)/-1, (0 - 0)/-1)
        // = (+0/-1, -0.5, +0/-1) = (-0, -0.5, -0); p = (0 + -0, 0 + -0.5, 1 + -0)
        // = (+0, -0.5, 1): tilted away from +uu = +y, as on the right-handed frame.
        let l = 1.25f64.sqrt();
        assert_vec(apply(n, y, x, 0.5, 0.0).unwrap(), v(0.0 / l, -0.5 / l, 1.0 / l));
        // n is normalised first: (0,0,2) gives the same; zero n, du || dv are degenerate.
        assert_vec(apply(v(0.0, 0.0, 2.0), x, y, 0.0, 0.0).unwrap(), v(0.0, 0.0, 1.0));
        assert_eq!(code(apply(v(0.0, 0.0, 0.0), x, y, 0.0, 0.0)), ErrorCode::Degenerate);
        assert_eq!(code(apply(n, x, x, 0.0, 0.0)), ErrorCode::Degenerate);
        // n in the tangent plane: t = x · (x × y) = 0.
        assert_eq!(code(apply(x, x, y, 0.0, 0.0)), ErrorCode::Degenerate);
        assert_eq!(code(apply(n, x, y, f64::NAN, 0.0)), ErrorCode::InvalidArgument);
        assert_eq!(code(apply(n, x, y, 1e308, 1e308)), ErrorCode::OutOfRange); // D overflows
    }

    fn gray3x2() -> Image {
        // Row 0 (top): 0 10 20; row 1 (bottom, v = 0): 30 40 50.
        Image { width: 3, height: 2, channels: 1, maxval: 255, pixels: vec![0, 10, 20, 30, 40, 50] }
    }

    #[test]
    fn image_gradient_counts_v_up_from_the_bottom() {
        let img = gray3x2();
        // (1, 0) is the bottom row: g = 40, b = 40/255. bu = (g(2,0) - g(0,0))/510
        // = (50 - 30)/510. bv = (g(1,1) - g(1,-1))/510: v = 1 is the top row (10), v = -1
        // clamps to v = 0 (40): -30/510.
        let r = image_gradient(&img, 1, 0, 1.0, Edge::Clamp).unwrap();
        assert_eq!((r.b, r.bu, r.bv), (40.0 / 255.0, 20.0 / 510.0, -30.0 / 510.0));
        // wrap: v = -1 is floor_mod(-1, 2) = 1, the top row: 10 - 10 = 0.
        let r = image_gradient(&img, 1, 0, 1.0, Edge::Wrap).unwrap();
        assert_eq!((r.bu, r.bv.to_bits()), (20.0 / 510.0, 0.0f64.to_bits()));
        // scale 0: the zeros take the sign of the slope, (-30/510)*0 = -0.
        let r = image_gradient(&img, 1, 0, 0.0, Edge::Clamp).unwrap();
        assert_eq!([r.b, r.bu, r.bv].map(f64::to_bits), [0.0, 0.0, -0.0].map(f64::to_bits));
        // Far outside, clamped to the corner (2, 1) = top right (20): bu = (20 - 20)/510.
        let r = image_gradient(&img, i32::MAX as i64, i32::MAX as i64, 1.0, Edge::Clamp).unwrap();
        assert_eq!((r.b, r.bu, r.bv), (20.0 / 255.0, 0.0, 0.0));
        // RGB: the gray value is the sum of the channels over 3*maxval.
        let rgb = Image { width: 1, height: 1, channels: 3, maxval: 255, pixels: vec![255, 0, 51] };
        assert_eq!(image_gradient(&rgb, 0, 0, 2.0, Edge::Wrap).unwrap().b, (306.0 / 765.0) * 2.0);
    }

    #[test]
    fn image_gradient_errors_in_order() {
        let img = gray3x2();
        let oor = ErrorCode::OutOfRange;
        assert_eq!(code(image_gradient(&img, 1 << 31, 0, 1.0, Edge::Clamp)), oor);
        assert_eq!(code(image_gradient(&img, 0, -(1 << 31) - 1, 1.0, Edge::Clamp)), oor);
        assert_eq!(
            code(image_gradient(&img, 0, 0, f64::NAN, Edge::Clamp)),
            ErrorCode::InvalidArgument
        );
        // An empty image is degenerate, but out_of_range comes first.
        let empty = Image { width: 0, height: 3, channels: 1, maxval: 255, pixels: vec![] };
        assert_eq!(code(image_gradient(&empty, 0, 0, 1.0, Edge::Clamp)), ErrorCode::Degenerate);
        assert_eq!(code(image_gradient(&empty, 1 << 31, 0, 1.0, Edge::Clamp)), oor);
        // A bad image (maxval 0) is invalid before u's range.
        let bad = Image { maxval: 0, ..gray3x2() };
        let r = image_gradient(&bad, 1 << 31, 0, 1.0, Edge::Clamp);
        assert_eq!(code(r), ErrorCode::InvalidArgument);
        let over = Image { maxval: 40, ..gray3x2() }; // 50 > maxval
        assert_eq!(code(image_gradient(&over, 0, 0, 1.0, Edge::Clamp)), ErrorCode::InvalidArgument);
        let short = Image { pixels: vec![0; 5], ..gray3x2() };
        assert_eq!(
            code(image_gradient(&short, 0, 0, 1.0, Edge::Clamp)),
            ErrorCode::InvalidArgument
        );
    }
}
