//! Protocol bindings of the bump ops (spec/ops/bump.json).
//!
//! Every argument is decoded before the library runs, so a mistyped argument is always
//! `invalid_argument`, ahead of any `out_of_range` or `degenerate` the op raises.

use super::codec::{
    arg, as_number, enum_arg, image, integer, number, object, optional_enumeration, vec3, ToJson,
};
use super::OpTable;
use cgref::bump::{
    self, BlinnNormal, Bump, Edge, ExactNormal, Form, Frame, FrameParams, ImageGradient, Pattern,
    Surface,
};
use cgref::{CgError, Result};
use serde_json::Value;

pub fn register(table: &mut OpTable) {
    table.insert("bump.blinn_normal", |a| {
        let (pu, pv, bu, bv) = (vec3(a, "pu")?, vec3(a, "pv")?, number(a, "bu")?, number(a, "bv")?);
        let form = enum_arg!(a, "form", Form)?;
        Ok(bump::blinn_normal(pu, pv, bu, bv, form)?.to_json())
    });
    table.insert("bump.exact_normal", |a| {
        let (pu, pv, nu, nv) = (vec3(a, "pu")?, vec3(a, "pv")?, vec3(a, "nu")?, vec3(a, "nv")?);
        let (b, bu, bv) = (number(a, "b")?, number(a, "bu")?, number(a, "bv")?);
        Ok(bump::exact_normal(pu, pv, nu, nv, b, bu, bv)?.to_json())
    });
    table.insert("bump.frame", |a| {
        let (surface, params) = frame_params(a)?;
        let (x, y) = (number(a, "x")?, number(a, "y")?);
        Ok(frame_to_json(bump::frame(surface, x, y, &params)?))
    });
    table.insert("bump.pattern", |a| {
        let name = enum_arg!(a, "name", Pattern)?;
        Ok(bump::pattern(name, number(a, "uu")?, number(a, "vv")?)?.to_json())
    });
    table.insert("bump.apply", |a| {
        let (n, du, dv) = (vec3(a, "n")?, vec3(a, "du")?, vec3(a, "dv")?);
        let (bu, bv) = (number(a, "bu")?, number(a, "bv")?);
        // `form` is optional (spec/bump.md#apply-lecture): absent means "spec".
        match optional_enumeration(a, "form", &["spec", "lecture"], "spec")? {
            "lecture" => Ok(bump::apply_lecture(n, du, dv, bu, bv)?.to_json()),
            _ => Ok(bump::apply(n, du, dv, bu, bv)?.to_json()),
        }
    });
    table.insert("bump.image_gradient", |a| {
        let img = image(a, "image")?;
        let (u, v, scale) = (integer(a, "u")?, integer(a, "v")?, number(a, "scale")?);
        let edge = enum_arg!(a, "edge", Edge)?;
        Ok(bump::image_gradient(&img, u, v, scale, edge)?.to_json())
    });
}

/// `surface` and the `params` it reads (spec/bump.md#frame-params): `params` must be an
/// object; a key the surface does not read is ignored whatever its value.
fn frame_params(a: &Value) -> Result<(Surface, FrameParams)> {
    let surface = enum_arg!(a, "surface", Surface)?;
    let p = arg(a, "params")?
        .as_object()
        .ok_or_else(|| CgError::invalid("params must be an object"))?;
    let mut params = FrameParams::default();
    for &(key, _) in surface.params() {
        if let Some(value) = p.get(key.as_str()) {
            params.set(key, as_number(value, &format!("params.{}", key.as_str()))?);
        }
    }
    Ok((surface, params))
}

/// `{hit, point, n, du, dv, uu, vv, lecture_du, lecture_dv}`; a miss has every field but
/// `hit` null (not absent).
fn frame_to_json(f: Option<Frame>) -> Value {
    object([
        ("hit", f.is_some().to_json()),
        ("point", f.map(|f| f.point).to_json()),
        ("n", f.map(|f| f.n).to_json()),
        ("du", f.map(|f| f.du).to_json()),
        ("dv", f.map(|f| f.dv).to_json()),
        ("uu", f.map(|f| f.uu).to_json()),
        ("vv", f.map(|f| f.vv).to_json()),
        ("lecture_du", f.and_then(|f| f.lecture_du).to_json()),
        ("lecture_dv", f.and_then(|f| f.lecture_dv).to_json()),
    ])
}

impl ToJson for BlinnNormal {
    fn to_json(&self) -> Value {
        object([
            ("n", self.n.to_json()),
            ("a", self.a.to_json()),
            ("b", self.b.to_json()),
            ("d", self.d.to_json()),
            ("n_prime", self.n_prime.to_json()),
            ("n_len", self.n_len.to_json()),
        ])
    }
}

impl ToJson for ExactNormal {
    fn to_json(&self) -> Value {
        object([
            ("n", self.n.to_json()),
            ("pu_prime", self.pu_prime.to_json()),
            ("pv_prime", self.pv_prime.to_json()),
            ("n_prime", self.n_prime.to_json()),
        ])
    }
}

impl ToJson for Bump {
    fn to_json(&self) -> Value {
        object([("b", self.b.to_json()), ("bu", self.bu.to_json()), ("bv", self.bv.to_json())])
    }
}

impl ToJson for ImageGradient {
    fn to_json(&self) -> Value {
        object([("b", self.b.to_json()), ("bu", self.bu.to_json()), ("bv", self.bv.to_json())])
    }
}

#[cfg(test)]
mod tests {
    use crate::wire::testing::{run, INV};
    use cgref::ErrorCode;
    use serde_json::{json, Value};

    #[test]
    fn frame_params_and_misses_on_the_wire() {
        // A miss: every field null, none absent.
        let miss = run("bump.frame", json!({"surface": "sphere", "x": 300, "y": 0, "params": {}}));
        assert_eq!(
            miss,
            Ok(r#"{"hit":false,"point":null,"n":null,"du":null,"dv":null,"uu":null,"vv":null,"lecture_du":null,"lecture_dv":null}"#.into())
        );
        // A key the surface does not read is ignored, whatever its value.
        let plane = json!({"surface": "plane", "x": -0.0, "y": 2, "params": {"radius": "x"}});
        assert_eq!(
            run("bump.frame", plane),
            Ok(r#"{"hit":true,"point":[-0.0,2.0,0.0],"n":[0.0,0.0,1.0],"du":[1.0,0.0,0.0],"dv":[0.0,1.0,0.0],"uu":-0.0,"vv":2.0,"lecture_du":[-1.0,0.0,0.0],"lecture_dv":[0.0,1.0,0.0]}"#.into())
        );
        // ... but one it reads must be a number; a mistyped one wins over x = NaN's range.
        let typo = json!({"surface": "sphere", "x": 0, "y": 0, "params": {"radius": "280"}});
        assert_eq!(run("bump.frame", typo), INV);
        assert_eq!(
            run("bump.frame", json!({"surface": "sphere", "x": 0, "y": 0, "params": []})),
            INV
        );
        assert_eq!(run("bump.frame", json!({"surface": "plane", "x": 0, "y": 0})), INV);
        let range = json!({"surface": "wave", "x": 0, "y": 0, "params": {"wavelength": 0}});
        assert_eq!(run("bump.frame", range), Err(ErrorCode::OutOfRange));
    }

    #[test]
    fn patterns_apply_and_images_on_the_wire() {
        assert_eq!(
            run("bump.pattern", json!({"name": "spheres", "uu": 16, "vv": 16})),
            Ok(r#"{"b":5.0,"bu":-0.0,"bv":-0.0}"#.into())
        );
        assert_eq!(run("bump.pattern", json!({"name": "Spheres", "uu": 16, "vv": 16})), INV);
        assert_eq!(
            run("bump.pattern", json!({"name": "dimples", "uu": "Infinity", "vv": 0})),
            Err(ErrorCode::OutOfRange)
        );
        let apply = json!({"n": [0, 0, 1], "du": [1, 0, 0], "dv": [0, 1, 0], "bu": 0, "bv": 0});
        assert_eq!(run("bump.apply", apply), Ok("[0.0,0.0,1.0]".into()));
        let img = json!({"width": 1, "height": 1, "channels": 1, "maxval": 255, "pixels": [51]});
        let grad = |u: Value| {
            run(
                "bump.image_gradient",
                json!({"image": img, "u": u, "v": 0, "scale": -1, "edge": "wrap"}),
            )
        };
        assert_eq!(grad(json!(7)), Ok(r#"{"b":-0.2,"bu":-0.0,"bv":-0.0}"#.into()));
        assert_eq!(grad(json!(2147483648i64)), Err(ErrorCode::OutOfRange));
        assert_eq!(grad(json!(1.0)), INV);
        let blinn = json!({"pu": [1, 0, 0], "pv": [0, 1, 0], "bu": 0, "bv": 0, "form": "Unit"});
        assert_eq!(run("bump.blinn_normal", blinn), INV);
    }
}
