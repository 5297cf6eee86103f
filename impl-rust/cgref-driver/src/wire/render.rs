//! Protocol bindings of the render ops (spec/ops/render.json): the scene JSON's shape.
//! Only shapes are checked here; the value rules and their order are
//! `render::check_scene`'s.

use super::codec::{arg, as_enum, as_image, as_int, as_number, as_vector, as_window, number};
use super::OpTable;
use cgref::bump::{Edge, FrameParams, Pattern, Surface};
use cgref::clip::{Point2, Window};
use cgref::image::Image;
use cgref::render::{self, BumpImage, Scene, SceneObject, Texture, TextureKind};
use cgref::texture::Mode;
use cgref::uv::SphereVariant;
use cgref::vec3::Vec3;
use cgref::{CgError, Result};
use serde_json::{json, Map, Value};

pub fn register(table: &mut OpTable) {
    table.insert("render.shade", |a| {
        let (n, light, color) = (
            v3(arg(a, "n")?, "n")?,
            v3(arg(a, "light")?, "light")?,
            as_vector(arg(a, "color")?, "color")?,
        );
        let p = render::shade(n, light, color, number(a, "ambient")?)?;
        Ok(json!(p))
    });
    table.insert("render.scene", |a| {
        let img = render::scene(&scene_arg(arg(a, "scene")?)?)?;
        Ok(image_json(&img))
    });
}

fn image_json(img: &Image) -> Value {
    json!({"width": img.width, "height": img.height, "channels": img.channels,
           "maxval": img.maxval, "pixels": img.pixels})
}

fn object<'a>(v: &'a Value, what: &str) -> Result<&'a Map<String, Value>> {
    v.as_object().ok_or_else(|| CgError::invalid(format!("{what} must be an object")))
}

/// A key left out and a key given as null are the same (spec/render.md#scene).
fn optional<'a>(o: &'a Map<String, Value>, key: &str) -> Option<&'a Value> {
    o.get(key).filter(|v| !v.is_null())
}

fn v3(v: &Value, what: &str) -> Result<Vec3> {
    let [x, y, z] = as_vector::<3>(v, what)?;
    Ok(Vec3::new(x, y, z))
}

fn p2(v: &Value, what: &str) -> Result<Point2> {
    let [x, y] = as_vector::<2>(v, what)?;
    Ok(Point2 { x, y })
}

fn pick<'a>(v: &Value, names: &[&'a str], what: &str) -> Result<&'a str> {
    as_enum(v, names, what)
}

fn texture_of(v: &Value, what: &str) -> Result<Texture> {
    let t = object(v, what)?;
    let tv = Value::Object(t.clone());
    let kind = TextureKind::from_name(pick(
        arg(&tv, "kind")?,
        &TextureKind::ALL.map(TextureKind::as_str),
        &format!("{what}.kind"),
    )?)?;
    let mut out = Texture {
        kind,
        mode: Mode::Periodic,
        image: Image::default(),
        region: Window { xmin: 0.0, ymin: 0.0, xmax: 0.0, ymax: 0.0 },
        variant: SphereVariant::Atan2,
        corners: [Vec3::new(0.0, 0.0, 0.0); 3],
        coords: [Point2 { x: 0.0, y: 0.0 }; 3],
    };
    if matches!(kind, TextureKind::Stripes | TextureKind::Checks | TextureKind::Tile) {
        out.mode = Mode::from_name(pick(
            arg(&tv, "mode")?,
            &Mode::ALL.map(Mode::as_str),
            &format!("{what}.mode"),
        )?)?;
    }
    if !matches!(kind, TextureKind::Stripes | TextureKind::Checks) {
        out.image = as_image(arg(&tv, "image")?, &format!("{what}.image"))?;
    }
    if kind == TextureKind::Stretch {
        out.region = as_window(arg(&tv, "region")?, &format!("{what}.region"))?;
    }
    if kind == TextureKind::Sphere {
        let names = SphereVariant::ALL.map(SphereVariant::as_str);
        out.variant = SphereVariant::from_name(pick(
            arg(&tv, "variant")?,
            &names,
            &format!("{what}.variant"),
        )?)?;
    }
    if kind == TextureKind::Triangle {
        for (i, k) in ["a", "b", "c"].into_iter().enumerate() {
            out.corners[i] = v3(arg(&tv, k)?, &format!("{what}.{k}"))?;
        }
        for (i, k) in ["ta", "tb", "tc"].into_iter().enumerate() {
            out.coords[i] = p2(arg(&tv, k)?, &format!("{what}.{k}"))?;
        }
    }
    Ok(out)
}

fn scene_object(v: &Value, what: &str) -> Result<SceneObject> {
    let o = object(v, what)?;
    let surface = Surface::from_name(pick(
        arg(v, "surface")?,
        &Surface::ALL.map(Surface::as_str),
        &format!("{what}.surface"),
    )?)?;
    let mut params = FrameParams::default();
    if let Some(p) = optional(o, "params") {
        let p = object(p, &format!("{what}.params"))?;
        for &(key, _) in surface.params() {
            if let Some(value) = p.get(key.as_str()) {
                params.set(key, as_number(value, &format!("{what}.params.{}", key.as_str()))?);
            }
        }
    }
    let offset = match optional(o, "offset") {
        Some(off) => v3(off, &format!("{what}.offset"))?,
        None => Vec3::new(0.0, 0.0, 0.0),
    };
    let extent =
        optional(o, "extent").map(|e| as_window(e, &format!("{what}.extent"))).transpose()?;
    let color = as_vector::<3>(arg(v, "color")?, &format!("{what}.color"))?;
    let (mut pattern, mut bump_image) = (None, None);
    if let Some(b) = optional(o, "bump") {
        let bo = object(b, &format!("{what}.bump"))?;
        if let Some(p) = bo.get("pattern") {
            let names = Pattern::ALL.map(Pattern::as_str);
            pattern = Some(Pattern::from_name(pick(p, &names, &format!("{what}.bump.pattern"))?)?);
        } else {
            let image = as_image(arg(b, "image")?, &format!("{what}.bump.image"))?;
            let scale = as_number(arg(b, "scale")?, &format!("{what}.bump.scale"))?;
            let names = Edge::ALL.map(Edge::as_str);
            let edge =
                Edge::from_name(pick(arg(b, "edge")?, &names, &format!("{what}.bump.edge"))?)?;
            bump_image = Some(BumpImage { image, scale, edge });
        }
    }
    let texture =
        optional(o, "texture").map(|t| texture_of(t, &format!("{what}.texture"))).transpose()?;
    Ok(SceneObject { surface, params, offset, extent, color, pattern, texture, bump_image })
}

fn scene_arg(v: &Value) -> Result<Scene> {
    object(v, "scene")?;
    let objects = arg(v, "objects")?
        .as_array()
        .ok_or_else(|| CgError::invalid("scene.objects must be an array"))?;
    Ok(Scene {
        width: as_int(arg(v, "width")?, "scene.width")?,
        height: as_int(arg(v, "height")?, "scene.height")?,
        view: as_window(arg(v, "view")?, "scene.view")?,
        background: as_vector::<3>(arg(v, "background")?, "scene.background")?,
        ambient: as_number(arg(v, "ambient")?, "scene.ambient")?,
        light: v3(arg(v, "light")?, "scene.light")?,
        objects: objects
            .iter()
            .enumerate()
            .map(|(i, o)| scene_object(o, &format!("scene.objects[{i}]")))
            .collect::<Result<Vec<_>>>()?,
    })
}
