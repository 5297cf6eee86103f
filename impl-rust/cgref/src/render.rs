//! Rendering the lecture's pictures: spec/render.md, one function per section.
//!
//! Frames, patterns, perturbed normals, texels and mappings are the functions of
//! [`crate::bump`], [`crate::texture`] and [`crate::uv`]; this module adds the light
//! model, the pixel grid and the nearest-hit rule.

use crate::bump::{self, Edge, FrameParams, Param, Pattern, Surface};
use crate::clip::{Point2, Window};
use crate::errors::{CgError, ErrorCode, Result};
use crate::image::Image;
use crate::texture::{self, CheckColor, Mode, StripeColor};
use crate::uv::{self, SphereVariant, TriangleResult};
use crate::vec3::{dot, Vec3};

pub const MAX_SIDE: i64 = 4096;

pub type Colour = [f64; 3];
pub type Pixel = [i64; 3];

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TextureKind {
    Stripes,
    Checks,
    Tile,
    Stretch,
    Sphere,
    Triangle,
}

impl TextureKind {
    pub const ALL: [TextureKind; 6] = [
        TextureKind::Stripes,
        TextureKind::Checks,
        TextureKind::Tile,
        TextureKind::Stretch,
        TextureKind::Sphere,
        TextureKind::Triangle,
    ];

    pub fn as_str(self) -> &'static str {
        match self {
            TextureKind::Stripes => "stripes",
            TextureKind::Checks => "checks",
            TextureKind::Tile => "tile",
            TextureKind::Stretch => "stretch",
            TextureKind::Sphere => "sphere",
            TextureKind::Triangle => "triangle",
        }
    }

    pub fn from_name(name: &str) -> Result<TextureKind> {
        TextureKind::ALL
            .into_iter()
            .find(|k| k.as_str() == name)
            .ok_or_else(|| CgError::invalid(format!("unknown texture kind {name:?}")))
    }

    fn has_image(self) -> bool {
        !matches!(self, TextureKind::Stripes | TextureKind::Checks)
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Texture {
    pub kind: TextureKind,
    pub mode: Mode,
    pub image: Image,
    pub region: Window,
    pub variant: SphereVariant,
    pub corners: [Vec3; 3],
    pub coords: [Point2; 3],
}

/// A gray image as a height map (spec/bump.md#image-gradient) at floor(uu), floor(vv).
#[derive(Clone, Debug, PartialEq)]
pub struct BumpImage {
    pub image: Image,
    pub scale: f64,
    pub edge: Edge,
}

#[derive(Clone, Debug, PartialEq)]
pub struct SceneObject {
    pub surface: Surface,
    pub params: FrameParams,
    pub offset: Vec3,
    pub extent: Option<Window>,
    pub color: Colour,
    pub pattern: Option<Pattern>,
    pub texture: Option<Texture>,
    pub bump_image: Option<BumpImage>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub width: i64,
    pub height: i64,
    pub view: Window,
    pub background: Colour,
    pub ambient: f64,
    pub light: Vec3,
    pub objects: Vec<SceneObject>,
}

const RED: Colour = [1.0, 0.0, 0.0];
const BLUE: Colour = [0.0, 0.0, 1.0];
const CYAN: Colour = [0.0, 1.0, 1.0];
const MAGENTA: Colour = [1.0, 0.0, 1.0];
const UNIT_SQUARE: Window = Window { xmin: 0.0, ymin: 0.0, xmax: 1.0, ymax: 1.0 };
const ORIGIN: Vec3 = Vec3::new(0.0, 0.0, 0.0);

/// spec/render.md#quantise: floor(clamp(c) * 255 + 0.5).
pub fn quantise(c: f64) -> i64 {
    let q = if c < 0.0 {
        0.0
    } else if c > 1.0 {
        1.0
    } else {
        c
    };
    (q * 255.0 + 0.5).floor() as i64 // in [0.5, 255.5]: the cast is exact
}

fn require_finite(v: &[f64], name: &str) -> Result<()> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(CgError::invalid(format!("{name} must be finite")))
    }
}

fn check_ambient(ambient: f64) -> Result<()> {
    if ambient.is_finite() && (0.0..=1.0).contains(&ambient) {
        Ok(())
    } else {
        Err(CgError::invalid("ambient must be a finite number in [0, 1]"))
    }
}

/// spec/render.md#shade
pub fn shade(n: Vec3, light: Vec3, color: Colour, ambient: f64) -> Result<Pixel> {
    require_finite(&n.to_array(), "n")?;
    require_finite(&light.to_array(), "light")?;
    require_finite(&color, "color")?;
    check_ambient(ambient)?;
    let m = bump::unit(n, "n")?;
    let l = bump::unit(light, "light")?;
    let mut c = dot(m, l);
    if !(c > 0.0) {
        c = 0.0;
    }
    let k = ambient + (1.0 - ambient) * c;
    Ok([quantise(color[0] * k), quantise(color[1] * k), quantise(color[2] * k)])
}

fn check_window(w: &Window, name: &str, strict: bool) -> Result<()> {
    require_finite(&[w.xmin, w.ymin, w.xmax, w.ymax], name)?;
    let ok = if strict {
        w.xmin < w.xmax && w.ymin < w.ymax
    } else {
        w.xmin <= w.xmax && w.ymin <= w.ymax
    };
    if ok {
        Ok(())
    } else {
        Err(CgError::invalid(format!("{name} is inverted or empty")))
    }
}

fn check_texture(t: &Texture, surface: Surface, name: &str) -> Result<()> {
    if t.kind.has_image() {
        texture::check_image(&t.image)?;
        if t.image.width == 0 || t.image.height == 0 {
            return Err(CgError::invalid(format!("{name}.image is empty")));
        }
    }
    if t.kind == TextureKind::Stretch {
        check_window(&t.region, &format!("{name}.region"), false)?;
    }
    if t.kind == TextureKind::Sphere && surface != Surface::Sphere {
        return Err(CgError::invalid(format!(
            "{name}: the sphere mapping needs the sphere surface"
        )));
    }
    if t.kind == TextureKind::Triangle {
        for c in &t.corners {
            require_finite(&c.to_array(), &format!("{name}: a corner"))?;
        }
        for p in &t.coords {
            require_finite(&[p.x, p.y], &format!("{name}: a texture coordinate"))?;
        }
    }
    Ok(())
}

/// spec/render.md#validation: the value rules, in the spec's order.
pub fn check_scene(s: &Scene) -> Result<()> {
    if !((1..=MAX_SIDE).contains(&s.width) && (1..=MAX_SIDE).contains(&s.height)) {
        return Err(CgError::invalid("width and height must be in [1, 4096]"));
    }
    check_window(&s.view, "view", true)?;
    require_finite(&s.background, "background")?;
    check_ambient(s.ambient)?;
    require_finite(&s.light.to_array(), "light")?;
    for (i, o) in s.objects.iter().enumerate() {
        let name = format!("objects[{i}]");
        for &(p, _) in o.surface.params() {
            if let Some(v) = o.params.get(p) {
                require_finite(&[v], &format!("{name}.params.{}", p.as_str()))?;
            }
        }
        require_finite(&o.offset.to_array(), &format!("{name}.offset"))?;
        if let Some(e) = &o.extent {
            check_window(e, &format!("{name}.extent"), false)?;
        }
        require_finite(&o.color, &format!("{name}.color"))?;
        if let Some(bi) = &o.bump_image {
            texture::check_image(&bi.image)?;
            if bi.image.width == 0 || bi.image.height == 0 {
                return Err(CgError::invalid(format!("{name}.bump.image is empty")));
            }
            require_finite(&[bi.scale], &format!("{name}.bump.scale"))?;
        }
        if let Some(t) = &o.texture {
            check_texture(t, o.surface, &format!("{name}.texture"))?;
        }
    }
    // The parameter ranges (spec/bump.md#frame-params), by the frame's own checks.
    for o in &s.objects {
        bump::frame(o.surface, 0.0, 0.0, &o.params)?;
    }
    bump::unit(s.light, "light")?;
    Ok(())
}

/// spec/render.md#camera: the world size of one pixel.
pub fn pixel_steps(s: &Scene) -> Result<(f64, f64)> {
    let sx = bump::fin1((s.view.xmax - s.view.xmin) / s.width as f64, "view width")?;
    let sy = bump::fin1((s.view.ymax - s.view.ymin) / s.height as f64, "view height")?;
    Ok((sx, sy))
}

/// spec/render.md#camera: the world point of pixel (col, row), row 0 at the top.
pub fn pixel(s: &Scene, steps: (f64, f64), col: i64, row: i64) -> (f64, f64) {
    let v = (s.height - 1) - row;
    (s.view.xmin + col as f64 * steps.0, s.view.ymin + v as f64 * steps.1)
}

fn texel_colour(o: &SceneObject, f: &bump::Frame, tri: Option<&TriangleResult>) -> Result<Colour> {
    let Some(t) = &o.texture else { return Ok(o.color) };
    let p = f.point;
    let img = &t.image;
    let [i, j] = match t.kind {
        TextureKind::Stripes => {
            return Ok(if texture::stripes(p.x, t.mode)? == StripeColor::Red { RED } else { BLUE });
        }
        TextureKind::Checks => {
            return Ok(if texture::checks(p.x, p.y, t.mode)? == CheckColor::Cyan {
                CYAN
            } else {
                MAGENTA
            });
        }
        TextureKind::Tile => texture::tile(p.x, p.y, img.width, img.height, t.mode)?,
        TextureKind::Stretch => texture::stretch(p.x, p.y, t.region, img.width, img.height)?,
        TextureKind::Sphere => {
            let radius = o.params.get(Param::Radius).unwrap_or(280.0);
            uv::sphere(ORIGIN, radius, p, img.width, img.height, t.variant)?
        }
        TextureKind::Triangle => {
            let uv = tri.expect("a triangle hit carries its coordinates").uv;
            texture::stretch(uv.x, uv.y, UNIT_SQUARE, img.width, img.height)?
        }
    };
    texture::texel(img, i, j, 1.0)
}

/// spec/render.md#pixel
pub fn render_pixel(s: &Scene, steps: (f64, f64), col: i64, row: i64) -> Result<Pixel> {
    let (x, y) = pixel(s, steps, col, row);
    let mut best: Option<(&SceneObject, bump::Frame, Option<TriangleResult>, f64)> = None;
    for o in &s.objects {
        let (xo, yo) = (x - o.offset.x, y - o.offset.y);
        if let Some(e) = &o.extent {
            if !(e.xmin <= xo && xo <= e.xmax && e.ymin <= yo && yo <= e.ymax) {
                continue;
            }
        }
        let Some(f) = bump::frame(o.surface, xo, yo, &o.params)? else { continue };
        let mut tri = None;
        if let Some(t) = o.texture.as_ref().filter(|t| t.kind == TextureKind::Triangle) {
            let [a, b, c] = t.corners;
            let [ta, tb, tc] = t.coords;
            let r = uv::triangle(a, b, c, f.point, ta, tb, tc)?;
            if !r.inside {
                continue;
            }
            tri = Some(r);
        }
        let z = f.point.z + o.offset.z;
        if best.as_ref().map_or(true, |b| z > b.3) {
            best = Some((o, f, tri, z));
        }
    }
    let Some((o, f, tri, _)) = best else {
        return Ok(s.background.map(quantise));
    };
    let mut normal = f.n;
    let gradient = if let Some(p) = o.pattern {
        let b = bump::pattern(p, f.uu, f.vv)?;
        Some((b.bu, b.bv))
    } else if let Some(bi) = &o.bump_image {
        let (u, v) = (texture::floor_int32(f.uu)?, texture::floor_int32(f.vv)?);
        let g = bump::sample_gradient(&bi.image, i64::from(u), i64::from(v), bi.scale, bi.edge);
        Some((g.bu, g.bv))
    } else {
        None
    };
    if let Some((bu, bv)) = gradient {
        match bump::apply(f.n, f.du, f.dv, bu, bv) {
            Ok(n) => normal = n,
            Err(e) if e.code == ErrorCode::Degenerate => {} // the sphere's poles: unperturbed
            Err(e) => return Err(e),
        }
    }
    shade(normal, s.light, texel_colour(o, &f, tri.as_ref())?, s.ambient)
}

/// spec/render.md#scene: width x height x 3 samples, maxval 255, row 0 at the top.
pub fn scene(s: &Scene) -> Result<Image> {
    check_scene(s)?;
    let steps = pixel_steps(s)?;
    let mut pixels = Vec::with_capacity((s.width * s.height * 3) as usize);
    for row in 0..s.height {
        for col in 0..s.width {
            pixels.extend(render_pixel(s, steps, col, row)?);
        }
    }
    Ok(Image { width: s.width, height: s.height, channels: 3, maxval: 255, pixels })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantise_rounds_half_up_and_clamps() {
        assert_eq!(quantise(0.3), 77); // 76.5 + 0.5
        assert_eq!(quantise(0.5), 128);
        assert_eq!(quantise(-0.0), 0);
        assert_eq!(quantise(2.0), 255);
    }

    #[test]
    fn shade_faces_away() {
        let n = Vec3::new(0.0, 0.0, 1.0);
        assert_eq!(shade(n, Vec3::new(0.0, 0.0, -1.0), [1.0; 3], 0.2), Ok([51, 51, 51]));
        assert_eq!(shade(n, ORIGIN, [1.0; 3], 0.2).unwrap_err().code, ErrorCode::Degenerate);
    }
}
