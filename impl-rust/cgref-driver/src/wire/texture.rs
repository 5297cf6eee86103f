//! Protocol bindings of the texture and uv ops (spec/ops/texture.json).
//!
//! Every argument is decoded before the library runs (Rust evaluates call arguments left
//! to right), so a mistyped argument is always `invalid_argument`, ahead of any
//! `out_of_range` or `degenerate` the op itself raises.

use super::codec::{
    enumeration, image, integer, number, object, optional_enumeration, point, vec3, window, ToJson,
};
use super::OpTable;
use cgref::texture::{self, CheckColor, Mode, StripeColor};
use cgref::uv::{self, PlaneBasisResult, SphereVariant, TriangleResult};
use cgref::vec3::Vec3;
use cgref::Result;
use serde_json::Value;

pub fn register(table: &mut OpTable) {
    table.insert("texture.stripes", |a| Ok(texture::stripes(number(a, "x")?, mode(a)?)?.to_json()));
    table.insert("texture.checks", |a| {
        Ok(texture::checks(number(a, "x")?, number(a, "y")?, mode(a)?)?.to_json())
    });
    table.insert("texture.tile", |a| {
        let (x, y) = (number(a, "x")?, number(a, "y")?);
        let (w, h) = (integer(a, "width")?, integer(a, "height")?);
        Ok(texture::tile(x, y, w, h, mode(a)?)?.to_json())
    });
    table.insert("texture.stretch", |a| {
        let (x, y, region) = (number(a, "x")?, number(a, "y")?, window(a, "region")?);
        let (w, h) = (integer(a, "width")?, integer(a, "height")?);
        // `orientation` is optional, checked last.
        let o = match optional_enumeration(a, "orientation", &["upright", "tile"], "upright")? {
            "tile" => texture::Orientation::Tile,
            _ => texture::Orientation::Upright,
        };
        Ok(texture::stretch_oriented(x, y, region, w, h, o)?.to_json())
    });
    table.insert("texture.sample", |a| {
        let img = image(a, "image")?;
        let (h, v, f) = (integer(a, "h")?, integer(a, "v")?, number(a, "full_factor")?);
        Ok(texture::sample(&img, h, v, f)?.to_json())
    });
    table.insert("uv.plane_basis", |a| {
        Ok(uv::plane_basis(v3(a, "n")?, v3(a, "p0")?, v3(a, "p1")?)?.to_json())
    });
    table.insert("uv.plane_coords", |a| {
        Ok(uv::plane_coords(v3(a, "p")?, v3(a, "p0")?, v3(a, "u")?, v3(a, "v")?)?.to_json())
    });
    table.insert("uv.triangle", |a| {
        let (va, vb, vc, p) = (v3(a, "a")?, v3(a, "b")?, v3(a, "c")?, v3(a, "p")?);
        let (ta, tb, tc) = (point(a, "ta")?, point(a, "tb")?, point(a, "tc")?);
        Ok(uv::triangle(va, vb, vc, p, ta, tb, tc)?.to_json())
    });
    table.insert("uv.sphere", |a| {
        let (center, radius, p) = (v3(a, "center")?, number(a, "radius")?, v3(a, "point")?);
        let (w, h) = (integer(a, "width")?, integer(a, "height")?);
        let names = SphereVariant::ALL.map(SphereVariant::as_str);
        let variant = SphereVariant::from_name(enumeration(a, "variant", &names)?)?;
        Ok(uv::sphere(center, radius, p, w, h, variant)?.to_json())
    });
}

/// The `mode` argument: `"lecture"` or `"periodic"`.
fn mode(a: &Value) -> Result<Mode> {
    let names = Mode::ALL.map(Mode::as_str);
    Mode::from_name(enumeration(a, "mode", &names)?)
}

/// A `vec3` argument as the library's [`Vec3`].
fn v3(a: &Value, name: &str) -> Result<Vec3> {
    vec3(a, name).map(Vec3::from)
}

macro_rules! enum_to_json {
    ($($t:ty),*) => {$(
        impl ToJson for $t {
            fn to_json(&self) -> Value {
                Value::from(self.as_str())
            }
        }
    )*};
}
enum_to_json!(StripeColor, CheckColor);

impl ToJson for PlaneBasisResult {
    fn to_json(&self) -> Value {
        object([("u", self.u.to_json()), ("v", self.v.to_json()), ("n", self.n.to_json())])
    }
}

impl ToJson for TriangleResult {
    fn to_json(&self) -> Value {
        object([
            ("bary", self.bary.to_json()),
            ("uv", self.uv.to_json()),
            ("inside", self.inside.to_json()),
        ])
    }
}

#[cfg(test)]
mod tests {
    use crate::wire::{call, op_table};
    use cgref::ErrorCode;
    use serde_json::{json, Value};

    fn run(op: &str, args: Value) -> Result<String, ErrorCode> {
        let out = call(&op_table(), op, &args).expect("op registered");
        out.map(|v| v.to_string()).map_err(|e| e.code)
    }

    fn parse(s: &str) -> Value {
        serde_json::from_str(s).unwrap()
    }

    const INV: Result<String, ErrorCode> = Err(ErrorCode::InvalidArgument);

    #[test]
    fn enums_and_dimensions_on_the_wire() {
        assert_eq!(
            run("texture.stripes", json!({"x": -0.5, "mode": "periodic"})),
            Ok("\"blue\"".into())
        );
        assert_eq!(run("texture.stripes", json!({"x": 1, "mode": "Lecture"})), INV);
        assert_eq!(run("texture.stripes", json!({"x": 1, "mode": 1})), INV);
        assert_eq!(
            run("texture.stripes", json!({"x": "Infinity", "mode": "lecture"})),
            Err(ErrorCode::OutOfRange)
        );
        // A mistyped mode wins over an out-of-range x: all arguments are decoded first.
        assert_eq!(run("texture.stripes", json!({"x": "Infinity", "mode": "x"})), INV);
        let tile = |w: &str| {
            run(
                "texture.tile",
                parse(&format!(
                    r#"{{"x": -7, "y": 0, "width": {w}, "height": 30, "mode": "lecture"}}"#
                )),
            )
        };
        assert_eq!(tile("30"), Ok("[-7,0]".into()));
        for bad in ["0", "-3", "5.0", "2147483648", "true", "9223372036854775808", "3e1"] {
            assert_eq!(tile(bad), INV, "{bad}");
        }
        let sphere = json!({"center": [0, 0, 0], "radius": 1, "point": [0, 0, -1], "width": 101, "height": 51, "variant": "atan2"});
        assert_eq!(run("uv.sphere", sphere), Ok("[0,25]".into()));
    }

    #[test]
    fn sample_indices_are_int64_tokens() {
        let img = r#"{"width": 1, "height": 1, "channels": 1, "maxval": 255, "pixels": [51]}"#;
        let sample = |h: &str| {
            run(
                "texture.sample",
                parse(&format!(r#"{{"image": {img}, "h": {h}, "v": 0, "full_factor": 1}}"#)),
            )
        };
        assert_eq!(sample("0"), Ok("[0.2,0.2,0.2]".into()));
        assert_eq!(sample("-0"), Ok("[0.2,0.2,0.2]".into()));
        assert_eq!(sample("9223372036854775807"), Err(ErrorCode::OutOfRange));
        assert_eq!(sample("-9223372036854775808"), Err(ErrorCode::OutOfRange));
        // Beyond int64: not wrapped, not read as a double.
        for bad in ["9223372036854775808", "-9223372036854775809", "0.0", "1e0", "\"0\""] {
            assert_eq!(sample(bad), INV, "{bad}");
        }
    }

    #[test]
    fn results_keep_their_shape_and_zero_signs() {
        let b = json!({"n": [0, 0, 1], "p0": [0, 0, 0], "p1": [3, 4, -0.0]});
        assert_eq!(
            run("uv.plane_basis", b),
            Ok(r#"{"u":[0.6,0.8,-0.0],"v":[-0.8,0.6,0.0],"n":[0.0,0.0,1.0]}"#.into())
        );
        let t = json!({"a": [0, 0, 0], "b": [4, 0, 0], "c": [0, 4, 0], "p": [2, 2, 0],
                       "ta": [0, 0], "tb": [1, 0], "tc": [0, 1]});
        assert_eq!(
            run("uv.triangle", t),
            Ok(r#"{"bary":[0.0,0.5,0.5],"uv":[0.5,0.5],"inside":true}"#.into())
        );
        let c = json!({"p": [-0.0, -0.0, -0.0], "p0": [0, 0, 0], "u": [1, 0, 0], "v": [0, 1, 0]});
        assert_eq!(run("uv.plane_coords", c), Ok("[-0.0,-0.0]".into()));
        // A vec3 of two numbers is a mistyped argument.
        assert_eq!(
            run(
                "uv.plane_coords",
                json!({"p": [0, 0], "p0": [0, 0, 0], "u": [1, 0, 0], "v": [0, 1, 0]})
            ),
            INV
        );
    }
}
