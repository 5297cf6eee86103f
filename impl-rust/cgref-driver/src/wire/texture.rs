//! Protocol bindings of the texture ops (spec/ops/texture.json).
//!
//! Every argument is decoded before the library runs (Rust evaluates call arguments left
//! to right), so a mistyped argument is always `invalid_argument`, ahead of any
//! `out_of_range` or `degenerate` the op itself raises.

use super::codec::{
    enum_arg, enum_to_json, image, integer, number, optional_enumeration, window, ToJson,
};
use super::OpTable;
use cgref::texture::{self, CheckColor, Mode, StripeColor};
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
}

/// The `mode` argument: `"lecture"` or `"periodic"`.
fn mode(a: &Value) -> Result<Mode> {
    enum_arg!(a, "mode", Mode)
}

enum_to_json!(StripeColor, CheckColor);

#[cfg(test)]
mod tests {
    use crate::wire::testing::{run, INV};
    use cgref::ErrorCode;
    use serde_json::{json, Value};

    fn parse(s: &str) -> Value {
        serde_json::from_str(s).unwrap()
    }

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
}
