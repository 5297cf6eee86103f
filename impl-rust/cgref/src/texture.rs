//! Procedural and image textures (spec/texture.md): stripes, checks, tile, stretch and
//! sample, one function per section, in the spec's operation order. The uv mappings
//! (plane, triangle, sphere) are in [`crate::uv`].

use crate::clip::{validate_window, Window};
use crate::errors::{CgError, Result};
use crate::image::Image;
use crate::numerics::{c_rem, floor_mod, trunc_int32, INT32_MAX, INT32_MIN};

/// The stripe and check period (spec/texture.md#conventions).
pub const PERIOD: i64 = 50;
/// Half the period: where red turns blue, cyan magenta.
pub const HALF: i64 = 25;

/// `lecture` (the slide's `(int)x % n`) or `periodic` (the seamless fix).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Mode {
    Lecture,
    Periodic,
}

impl Mode {
    pub const ALL: [Mode; 2] = [Mode::Lecture, Mode::Periodic];

    pub fn as_str(self) -> &'static str {
        match self {
            Mode::Lecture => "lecture",
            Mode::Periodic => "periodic",
        }
    }

    /// The mode spelled `name`; anything else is `invalid_argument`.
    pub fn from_name(name: &str) -> Result<Mode> {
        Mode::ALL
            .into_iter()
            .find(|m| m.as_str() == name)
            .ok_or_else(|| CgError::invalid("mode must be lecture or periodic"))
    }
}

/// The result of [`stripes`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StripeColor {
    Red,
    Blue,
}

impl StripeColor {
    pub fn as_str(self) -> &'static str {
        match self {
            StripeColor::Red => "red",
            StripeColor::Blue => "blue",
        }
    }
}

/// The result of [`checks`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CheckColor {
    Cyan,
    Magenta,
}

impl CheckColor {
    pub fn as_str(self) -> &'static str {
        match self {
            CheckColor::Cyan => "cyan",
            CheckColor::Magenta => "magenta",
        }
    }
}

// spec/texture.md#conventions

/// `floor(x)` as an int32 (spec/texture.md#floor-int32), the floor counterpart of
/// `trunc_int32`: NaN is `invalid_argument`, a floor outside int32 — infinities
/// included — `out_of_range`.
pub fn floor_int32(x: f64) -> Result<i32> {
    if x.is_nan() {
        return Err(CgError::invalid("NaN where an int is needed"));
    }
    let f = x.floor();
    // Range first: `as i32` saturates instead of failing.
    if f < INT32_MIN as f64 || f > INT32_MAX as f64 {
        return Err(CgError::out_of_range(format!("floor({x:?}) is outside int32")));
    }
    Ok(f as i32)
}

/// `dim(n)` (spec/texture.md#conventions): a width or height in [1, 2^31 - 1], else
/// `invalid_argument`. A dimension is an int token, never cast from a double.
pub fn check_dim(n: i64, name: &str) -> Result<()> {
    if !(1..=INT32_MAX).contains(&n) {
        return Err(CgError::invalid(format!("{name} must be an integer in [1, 2147483647]")));
    }
    Ok(())
}

/// NaN is `invalid_argument`; an infinity is left to the conversion, which calls it
/// `out_of_range`.
fn check_not_nan(x: f64, name: &str) -> Result<()> {
    if x.is_nan() {
        return Err(CgError::invalid(format!("{name} is NaN")));
    }
    Ok(())
}

/// The lecture's `(int)x % n` (truncating cast, C remainder), or its seamless fix (floor,
/// floor modulus). `n` is in [1, 2^31 - 1], so the result is in (-n, n).
fn cell_index(x: f64, n: i64, mode: Mode) -> Result<i64> {
    Ok(match mode {
        Mode::Lecture => c_rem(trunc_int32(x)?.into(), n),
        Mode::Periodic => floor_mod(floor_int32(x)?.into(), n),
    })
}

// spec/texture.md#stripes

/// Red and blue stripes of period 50 across x (spec/texture.md#stripes).
pub fn stripes(x: f64, mode: Mode) -> Result<StripeColor> {
    check_not_nan(x, "x")?;
    let r = cell_index(x, PERIOD, mode)?;
    // In lecture mode r <= 0 for every x <= -1, so the whole negative side is red
    // (spec/texture.md#cross-zero).
    Ok(if r < HALF { StripeColor::Red } else { StripeColor::Blue })
}

// spec/texture.md#checks

/// Cyan and magenta checks of period 50, the slide's `>= 235` read as `>= 25`
/// (spec/texture.md#checks).
pub fn checks(x: f64, y: f64, mode: Mode) -> Result<CheckColor> {
    // Both NaN tests before either conversion: x = Infinity, y = NaN is invalid.
    check_not_nan(x, "x")?;
    check_not_nan(y, "y")?;
    let rx = cell_index(x, PERIOD, mode)?;
    let ry = cell_index(y, PERIOD, mode)?;
    Ok(if (rx < HALF && ry < HALF) || (rx >= HALF && ry >= HALF) {
        CheckColor::Cyan
    } else {
        CheckColor::Magenta
    })
}

// spec/texture.md#tile

/// The texel `[column, row]` = `[x % width, y % height]` of a tiled image
/// (spec/texture.md#tile). Lecture mode returns C's negative index for x <= -1 on
/// purpose: [`sample`] is where the out-of-bounds access is rejected.
pub fn tile(x: f64, y: f64, width: i64, height: i64, mode: Mode) -> Result<[i64; 2]> {
    check_not_nan(x, "x")?;
    check_not_nan(y, "y")?;
    check_dim(width, "width")?;
    check_dim(height, "height")?;
    Ok([cell_index(x, width, mode)?, cell_index(y, height, mode)?])
}

// spec/texture.md#stretch

/// The texel of `t` along an axis of `n` texels: clamped on the double first, so the
/// conversion only ever sees 0 <= t < n, where floor and C's truncation agree.
fn cell(t: f64, n: i64) -> i64 {
    if t < 0.0 {
        0
    } else if t >= n as f64 {
        n - 1
    } else {
        t.floor() as i64
    }
}

/// Which way `stretch` lays the image's rows (spec/texture.md#stretch).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Orientation {
    /// Row 0 along ymax: the picture upright on a y-up plane (the default).
    Upright,
    /// Row 0 along ymin, rows growing with y: as `tile` lays them.
    Tile,
}

/// The nearest texel `[column, row]` of a width × height image stretched upright over
/// `region` (y up), clamped to the edge texels (spec/texture.md#stretch).
pub fn stretch(x: f64, y: f64, region: Window, width: i64, height: i64) -> Result<[i64; 2]> {
    stretch_oriented(x, y, region, width, height, Orientation::Upright)
}

/// `stretch` with its optional orientation (spec/texture.md#stretch).
pub fn stretch_oriented(
    x: f64,
    y: f64,
    region: Window,
    width: i64,
    height: i64,
    orientation: Orientation,
) -> Result<[i64; 2]> {
    if !(x.is_finite() && y.is_finite()) {
        return Err(CgError::invalid("x and y must be finite"));
    }
    validate_window(region, "region")?;
    check_dim(width, "width")?;
    check_dim(height, "height")?;
    let rw = region.xmax - region.xmin;
    let rh = region.ymax - region.ymin;
    if !(rw.is_finite() && rh.is_finite()) {
        return Err(CgError::out_of_range("the region's extent overflows binary64"));
    }
    if rw == 0.0 || rh == 0.0 {
        return Err(CgError::degenerate("zero-width or zero-height region"));
    }
    let ox = x - region.xmin;
    // rows go down from the top edge, or (tile) up from the bottom one
    let oy = match orientation {
        Orientation::Upright => region.ymax - y,
        Orientation::Tile => y - region.ymin,
    };
    // Divide, then scale: (ox * width) / rw differs in the last bit.
    let sx = ox / rw;
    let sy = oy / rh;
    let tx = sx * width as f64;
    let ty = sy * height as f64;
    if ![ox, oy, sx, sy, tx, ty].iter().all(|v| v.is_finite()) {
        return Err(CgError::out_of_range("a stretch intermediate overflows binary64"));
    }
    Ok([cell(tx, width), cell(ty, height)])
}

// spec/texture.md#sample

/// The structural rules of a valid image (spec/texture.md#sample): width and height in
/// [0, 2^31 - 1], channels 1 or 3, maxval in [1, 65535], exactly
/// width · height · channels samples, each in [0, maxval]. Any failure is
/// `invalid_argument`.
pub fn check_image(img: &Image) -> Result<()> {
    if !((0..=INT32_MAX).contains(&img.width) && (0..=INT32_MAX).contains(&img.height)) {
        return Err(CgError::invalid("image width and height must be in [0, 2147483647]"));
    }
    if img.channels != 1 && img.channels != 3 {
        return Err(CgError::invalid("image.channels must be 1 or 3"));
    }
    if !(1..=65535).contains(&img.maxval) {
        return Err(CgError::invalid("image.maxval must be in [1, 65535]"));
    }
    // Up to 3 · (2^31 - 1)^2 ≈ 1.4e19: beyond i64, so the count is formed in i128.
    let count = i128::from(img.width) * i128::from(img.height) * i128::from(img.channels);
    if img.pixels.len() as i128 != count {
        return Err(CgError::invalid("image.pixels has the wrong length"));
    }
    if !img.pixels.iter().all(|s| (0..=img.maxval).contains(s)) {
        return Err(CgError::invalid("image sample is not an integer in [0, maxval]"));
    }
    Ok(())
}

/// The lecture's `clip()` (spec/texture.md#sample): `<= 0` becomes `+0.0` (never
/// `-0.0`), `> 1` becomes 1.0, the rest is kept.
#[inline]
#[allow(clippy::manual_clamp)] // `<=`, not `<`: -0.0 must become +0.0, which clamp keeps
pub fn clip_unit(r: f64) -> f64 {
    if r <= 0.0 {
        0.0
    } else if r > 1.0 {
        1.0
    } else {
        r
    }
}

/// `myImage[h][v]`: h the column, v the row from the top, scaled by `full_factor` and
/// clipped (spec/texture.md#sample).
pub fn sample(img: &Image, h: i64, v: i64, full_factor: f64) -> Result<[f64; 3]> {
    check_image(img)?;
    if !full_factor.is_finite() {
        return Err(CgError::invalid("full_factor must be finite"));
    }
    texel(img, h, v, full_factor)
}

/// [`sample`]'s lookup after its validation, for a caller that checked the image once
/// (spec/render.md#textures); out_of_range outside the image, as `sample`.
pub fn texel(img: &Image, h: i64, v: i64, full_factor: f64) -> Result<[f64; 3]> {
    if !((0..img.width).contains(&h) && (0..img.height).contains(&v)) {
        return Err(CgError::out_of_range(format!(
            "texel ({h}, {v}) is outside the {} x {} image",
            img.width, img.height
        )));
    }
    // Row-major: [h][v] is pixels[(v * width + h) * channels], not row h. The index is
    // below width · height · channels = pixels.len(), so no i64 overflow.
    let base = ((v * img.width + h) * img.channels) as usize;
    let (sr, sg, sb) = if img.channels == 3 {
        (img.pixels[base], img.pixels[base + 1], img.pixels[base + 2])
    } else {
        (img.pixels[base], img.pixels[base], img.pixels[base]) // gray: one sample for all
    };
    // maxval, not the lecture's 255: the same division for 8-bit images. Samples and
    // maxval are below 2^16, so the conversions are exact.
    let m = img.maxval as f64;
    Ok([
        clip_unit(full_factor * (sr as f64 / m)),
        clip_unit(full_factor * (sg as f64 / m)),
        clip_unit(full_factor * (sb as f64 / m)),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::errors::ErrorCode;

    fn code<T: std::fmt::Debug>(r: Result<T>) -> ErrorCode {
        r.unwrap_err().code
    }

    const INV: ErrorCode = ErrorCode::InvalidArgument;
    const OOR: ErrorCode = ErrorCode::OutOfRange;

    #[test]
    fn floor_int32_rounds_down() {
        assert_eq!(floor_int32(-0.5), Ok(-1));
        assert_eq!(floor_int32(-0.0), Ok(0)); // floor(-0.0) = -0.0, cast to 0
        assert_eq!(floor_int32(-5e-324), Ok(-1));
        assert_eq!(floor_int32(2147483647.9), Ok(i32::MAX));
        assert_eq!(floor_int32(-2147483648.0), Ok(i32::MIN));
        // floor(-2147483648.5) = -2147483649 < INT32_MIN, though trunc gives INT32_MIN.
        assert_eq!(code(floor_int32(-2147483648.5)), OOR);
        assert_eq!(trunc_int32(-2147483648.5), Ok(i32::MIN));
        assert_eq!(code(floor_int32(2147483648.0)), OOR);
        assert_eq!(code(floor_int32(f64::INFINITY)), OOR);
        assert_eq!(code(floor_int32(f64::NEG_INFINITY)), OOR);
        assert_eq!(code(floor_int32(f64::NAN)), INV);
    }

    #[test]
    fn check_dim_limits() {
        assert_eq!(check_dim(1, "w"), Ok(()));
        assert_eq!(check_dim(2147483647, "w"), Ok(()));
        for bad in [0, -3, 2147483648, i64::MIN, i64::MAX] {
            assert_eq!(code(check_dim(bad, "w")), INV, "{bad}");
        }
    }

    #[test]
    fn lecture_stripes_stop_at_zero() {
        use StripeColor::*;
        // (int)24.999 = 24 < 25: red; (int)25 = 25: blue; 49 blue; 50 % 50 = 0 red.
        // x <= -1: (int)x % 50 is in [-49, 0], always < 25: red (spec/texture.md#cross-zero).
        // -0.5 and -0.0 truncate to 0: red.
        #[rustfmt::skip]
        let cases = [
            (24.999, Red), (25.0, Blue), (49.9, Blue), (50.0, Red), (-0.0, Red), (-0.5, Red),
            (-25.0, Red), (-30.0, Red), (-2147483648.9, Red), (2147483647.0, Blue),
        ];
        // The last two: (int)-2147483648.9 = INT32_MIN, % 50 = -48: red; 2147483647 =
        // 42949672 * 50 + 47: blue.
        for (x, want) in cases {
            assert_eq!(stripes(x, Mode::Lecture), Ok(want), "{x}");
        }
    }

    #[test]
    fn periodic_stripes_are_seamless() {
        use StripeColor::*;
        // floor(-0.5) = -1, -1 mod 50 = 49: blue. floor(-25) mod 50 = 25: blue.
        // floor(-25.5) = -26 mod 50 = 24: red. -50 mod 50 = 0: red. -0.0 -> 0: red.
        // INT32_MIN mod 50 = 2 (-2147483648 = -42949673 * 50 + 2): red.
        #[rustfmt::skip]
        let cases = [
            (-0.5, Blue), (-25.0, Blue), (-25.5, Red), (-50.0, Red), (-0.0, Red),
            (24.5, Red), (25.0, Blue), (-2147483648.0, Red),
        ];
        for (x, want) in cases {
            assert_eq!(stripes(x, Mode::Periodic), Ok(want), "{x}");
        }
    }

    #[test]
    fn stripes_and_checks_errors() {
        assert_eq!(code(stripes(f64::NAN, Mode::Lecture)), INV);
        assert_eq!(code(stripes(f64::INFINITY, Mode::Periodic)), OOR);
        assert_eq!(code(stripes(2147483648.0, Mode::Lecture)), OOR);
        // -2147483648.5: trunc is in int32 (red), floor is not.
        assert_eq!(stripes(-2147483648.5, Mode::Lecture), Ok(StripeColor::Red));
        assert_eq!(code(stripes(-2147483648.5, Mode::Periodic)), OOR);
        // Both NaN tests come before any conversion: (Infinity, NaN) is invalid.
        assert_eq!(code(checks(f64::INFINITY, f64::NAN, Mode::Lecture)), INV);
        assert_eq!(code(checks(1.0, f64::NEG_INFINITY, Mode::Lecture)), OOR);
        assert_eq!(code(Mode::from_name("Lecture")), INV);
        assert_eq!(Mode::from_name("periodic"), Ok(Mode::Periodic));
    }

    #[test]
    fn checks_quadrants() {
        use CheckColor::*;
        // Lecture: (-30, -30): rx = ry = -30 < 25: cyan (solid). (-10, 30): rx = -10 < 25,
        // ry = 30 >= 25: magenta. (-10, 60): ry = 10: cyan. (30, 30): both >= 25: cyan
        // (with the OCR's 235 it would be magenta).
        #[rustfmt::skip]
        let lecture = [
            ((-30.0, -30.0), Cyan), ((-10.0, 30.0), Magenta), ((-10.0, 60.0), Cyan),
            ((30.0, -10.0), Magenta), ((30.0, 30.0), Cyan), ((10.0, 10.0), Cyan),
        ];
        for ((x, y), want) in lecture {
            assert_eq!(checks(x, y, Mode::Lecture), Ok(want), "({x}, {y})");
        }
        // Periodic: floor(-0.5) mod 50 = 49 >= 25, floor(0.5) = 0 < 25; -30 mod 50 = 20 on
        // both axes: the same side, cyan.
        #[rustfmt::skip]
        let periodic = [
            ((-0.5, -0.5), Cyan), ((-0.5, 0.5), Magenta), ((0.5, -0.5), Magenta),
            ((-30.0, -30.0), Cyan), ((-30.0, 30.0), Magenta),
        ];
        for ((x, y), want) in periodic {
            assert_eq!(checks(x, y, Mode::Periodic), Ok(want), "({x}, {y})");
        }
    }

    #[test]
    fn tile_indices() {
        // Lecture: (int)-7 % 30 = -7 (C's sign of the dividend); periodic: -7 mod 30 = 23.
        assert_eq!(tile(-7.0, 0.0, 30, 30, Mode::Lecture), Ok([-7, 0]));
        assert_eq!(tile(-7.0, 0.0, 30, 30, Mode::Periodic), Ok([23, 0]));
        // -0.5: trunc 0 -> 0; floor -1 -> 29.
        assert_eq!(tile(-0.5, -0.5, 30, 30, Mode::Lecture), Ok([0, 0]));
        assert_eq!(tile(-0.5, -0.5, 30, 30, Mode::Periodic), Ok([29, 29]));
        // int32 limits: 2147483647 % 2147483647 = 0; -2147483648 % 2147483647 = -1 in C,
        // and floor_mod(-2147483648, 2147483647) = 2147483646.
        let big = 2147483647;
        assert_eq!(tile(2147483647.0, -2147483648.0, big, big, Mode::Lecture), Ok([0, -1]));
        assert_eq!(
            tile(2147483647.0, -2147483648.0, big, big, Mode::Periodic),
            Ok([0, 2147483646])
        );
        assert_eq!(code(tile(1.0, 1.0, 0, 5, Mode::Lecture)), INV);
        assert_eq!(code(tile(1.0, 1.0, 5, 2147483648, Mode::Lecture)), INV);
        assert_eq!(code(tile(1.0, f64::NAN, 5, 5, Mode::Lecture)), INV);
        assert_eq!(code(tile(1e10, 1.0, 5, 5, Mode::Periodic)), OOR);
    }

    #[test]
    fn stretch_edges_and_clamp() {
        let r = Window::new(0.0, 0.0, 100.0, 50.0);
        // (0, 50): ox = 0, oy = 50 - 50 = 0 -> t = 0, 0: [0, 0]. (100, 0): sx = 1, tx = 10
        // >= 10 -> 9; sy = 50/50 = 1, ty = 5 >= 5 -> 4: the right and bottom edges belong
        // to the last texels.
        assert_eq!(stretch(0.0, 50.0, r, 10, 5), Ok([0, 0]));
        assert_eq!(stretch(100.0, 0.0, r, 10, 5), Ok([9, 4]));
        // (55, 26): sx = 0.55, tx = 5.5 -> 5; oy = 24, sy = 0.48, ty = 2.4 -> 2.
        assert_eq!(stretch(55.0, 26.0, r, 10, 5), Ok([5, 2]));
        // Far outside: clamped, not an error. -0.0 is the cell of 0.0.
        assert_eq!(stretch(-1e6, 1e6, r, 10, 5), Ok([0, 0]));
        assert_eq!(stretch(-0.0, 50.0, r, 10, 5), Ok([0, 0]));
        // Divide first: 0.3 / 0.9 = 0.3333333333333333, * 3 = 1.0 -> column 1; multiplying
        // first, 0.3 * 3 = 0.8999999999999999, / 0.9 = 0.9999999999999999 -> column 0.
        let r = Window::new(0.0, 0.0, 0.9, 1.0);
        assert_eq!(stretch(0.3, 0.5, r, 3, 1), Ok([1, 0]));
        assert_eq!((0.3 * 3.0) / 0.9, 0.9999999999999999);
    }

    #[test]
    fn stretch_errors() {
        let deg = ErrorCode::Degenerate;
        assert_eq!(code(stretch(0.5, 0.5, Window::new(1.0, 0.0, 1.0, 1.0), 3, 3)), deg);
        assert_eq!(code(stretch(0.5, 0.5, Window::new(1.0, 0.0, 0.0, 1.0), 3, 3)), INV);
        assert_eq!(code(stretch(f64::NAN, 0.5, Window::new(0.0, 0.0, 1.0, 1.0), 3, 3)), INV);
        assert_eq!(code(stretch(0.5, 0.5, Window::new(0.0, 0.0, 1.0, 1.0), 3, 0)), INV);
        // rw = 1e308 - -1e308 overflows.
        assert_eq!(code(stretch(0.0, 0.5, Window::new(-1e308, 0.0, 1e308, 1.0), 3, 3)), OOR);
        // ox = 1.7e308 - -1 = 1.7e308, sx = ox / 2 = 8.5e307, tx = sx * 3 overflows: not
        // clamped to the last column.
        assert_eq!(code(stretch(1.7e308, 0.5, Window::new(-1.0, 0.0, 1.0, 1.0), 3, 3)), OOR);
        // 1e308: tx = 5e307 * 3 = 1.5e308 is finite, so clamped: column 2, row 1.
        assert_eq!(stretch(1e308, 0.5, Window::new(-1.0, 0.0, 1.0, 1.0), 3, 3), Ok([2, 1]));
    }

    fn img() -> Image {
        // 3 x 2, RGB: row 0 red, green, blue; row 1 (10,20,30), (128,64,32), white.
        #[rustfmt::skip]
        let pixels = vec![255, 0, 0,  0, 255, 0,  0, 0, 255,
                          10, 20, 30,  128, 64, 32,  255, 255, 255];
        Image { width: 3, height: 2, channels: 3, maxval: 255, pixels }
    }

    #[test]
    fn sample_indexes_column_then_row() {
        // h = 1, v = 0: base = (0*3 + 1)*3 = 3 -> (0, 255, 0).
        assert_eq!(sample(&img(), 1, 0, 1.0), Ok([0.0, 1.0, 0.0]));
        // h = 0, v = 1: base = (1*3 + 0)*3 = 9 -> (10, 20, 30) / 255.
        assert_eq!(sample(&img(), 0, 1, 1.0), Ok([10.0 / 255.0, 20.0 / 255.0, 30.0 / 255.0]));
        // [h][v] = [1][2] would be row 1 of a transposed array; here v = 2 >= height.
        assert_eq!(code(sample(&img(), 1, 2, 1.0)), OOR);
        assert_eq!(code(sample(&img(), -1, 0, 1.0)), OOR);
        assert_eq!(code(sample(&img(), i64::MAX, 0, 1.0)), OOR);
        assert_eq!(code(sample(&img(), 0, i64::MIN, 1.0)), OOR);
    }

    #[test]
    fn sample_clip_never_gives_negative_zero() {
        // -1 * (255/255) = -1 <= 0 -> +0.0; -1 * (0/255) = -0.0 <= 0 -> +0.0 too.
        let got = sample(&img(), 0, 0, -1.0).unwrap();
        assert!(got.iter().all(|c| c.to_bits() == 0));
        let got = sample(&img(), 0, 0, -0.0).unwrap();
        assert!(got.iter().all(|c| c.to_bits() == 0));
        // 2 * (128/255) = 1.0039... > 1 -> 1.0; 2 * (64/255) = 0.50196...; 2 * 32/255 kept.
        let got = sample(&img(), 1, 1, 2.0).unwrap();
        assert_eq!(got, [1.0, 2.0 * (64.0 / 255.0), 2.0 * (32.0 / 255.0)]);
        // 1.5 * (170/255): the division first, 170/255 = 0.6666666666666666.
        let gray = Image { width: 1, height: 1, channels: 1, maxval: 255, pixels: vec![170] };
        assert_eq!(sample(&gray, 0, 0, 1.5), Ok([1.5 * (170.0 / 255.0); 3]));
    }

    #[test]
    fn sample_maxval_and_gray() {
        // 65535 / 65535 = 1; 32768 / 65535; 0.
        let img16 = Image {
            width: 1,
            height: 1,
            channels: 3,
            maxval: 65535,
            pixels: vec![65535, 32768, 0],
        };
        assert_eq!(sample(&img16, 0, 0, 1.0), Ok([1.0, 32768.0 / 65535.0, 0.0]));
        // Gray: one sample for r, g and b; 51 / 255 = 0.2.
        let gray = Image { width: 2, height: 1, channels: 1, maxval: 255, pixels: vec![0, 51] };
        assert_eq!(sample(&gray, 1, 0, 1.0), Ok([0.2, 0.2, 0.2]));
        let one = Image { width: 1, height: 1, channels: 1, maxval: 1, pixels: vec![1] };
        assert_eq!(sample(&one, 0, 0, 0.25), Ok([0.25; 3]));
    }

    #[test]
    fn sample_bad_images_and_factors() {
        let rgb = |w, h, c, m, p: Vec<i64>| Image {
            width: w,
            height: h,
            channels: c,
            maxval: m,
            pixels: p,
        };
        assert_eq!(code(sample(&rgb(1, 1, 3, 255, vec![256, 0, 0]), 0, 0, 1.0)), INV);
        assert_eq!(code(sample(&rgb(1, 1, 3, 255, vec![-1, 0, 0]), 0, 0, 1.0)), INV);
        assert_eq!(code(sample(&rgb(1, 1, 2, 255, vec![0, 0]), 0, 0, 1.0)), INV);
        assert_eq!(code(sample(&rgb(1, 1, 3, 255, vec![0, 0]), 0, 0, 1.0)), INV);
        assert_eq!(code(sample(&rgb(1, 1, 3, 0, vec![0, 0, 0]), 0, 0, 1.0)), INV);
        assert_eq!(code(sample(&rgb(1, 1, 3, 65536, vec![0, 0, 0]), 0, 0, 1.0)), INV);
        assert_eq!(code(sample(&rgb(-1, 1, 3, 255, vec![]), 0, 0, 1.0)), INV);
        assert_eq!(code(sample(&rgb(1 << 31, 0, 3, 255, vec![]), 0, 0, 1.0)), INV);
        // The largest claimed size, 3 (2^31 - 1)^2, does not overflow the count.
        let max = INT32_MAX;
        assert_eq!(code(sample(&rgb(max, max, 3, 255, vec![]), 0, 0, 1.0)), INV);
        // A 0 x 0 image (or 0 x n) is valid; every index into it is out of range.
        assert_eq!(code(sample(&rgb(0, 0, 3, 255, vec![]), 0, 0, 1.0)), OOR);
        assert_eq!(code(sample(&rgb(0, 5, 1, 255, vec![]), 0, 0, 1.0)), OOR);
        assert_eq!(code(sample(&img(), 0, 0, f64::NAN)), INV);
        assert_eq!(code(sample(&img(), 0, 0, f64::INFINITY)), INV);
        // Validation before the index test: a bad factor with a bad index is invalid.
        assert_eq!(code(sample(&img(), -1, 0, f64::INFINITY)), INV);
    }
}
