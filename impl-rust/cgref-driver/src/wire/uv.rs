//! Protocol bindings of the uv ops (spec/ops/uv.json).
//!
//! Every argument is decoded before the library runs (Rust evaluates call arguments left
//! to right), so a mistyped argument is always `invalid_argument`, ahead of any
//! `out_of_range` or `degenerate` the op itself raises.

use super::codec::{enum_arg, integer, number, object, point, vec3, ToJson};
use super::OpTable;
use cgref::uv::{self, PlaneBasisResult, SphereVariant, TriangleResult};
use serde_json::Value;

pub fn register(table: &mut OpTable) {
    table.insert("uv.plane_basis", |a| {
        Ok(uv::plane_basis(vec3(a, "n")?, vec3(a, "p0")?, vec3(a, "p1")?)?.to_json())
    });
    table.insert("uv.plane_coords", |a| {
        Ok(uv::plane_coords(vec3(a, "p")?, vec3(a, "p0")?, vec3(a, "u")?, vec3(a, "v")?)?.to_json())
    });
    table.insert("uv.triangle", |a| {
        let (va, vb, vc, p) = (vec3(a, "a")?, vec3(a, "b")?, vec3(a, "c")?, vec3(a, "p")?);
        let (ta, tb, tc) = (point(a, "ta")?, point(a, "tb")?, point(a, "tc")?);
        Ok(uv::triangle(va, vb, vc, p, ta, tb, tc)?.to_json())
    });
    table.insert("uv.sphere", |a| {
        let (center, radius, p) = (vec3(a, "center")?, number(a, "radius")?, vec3(a, "point")?);
        let (w, h) = (integer(a, "width")?, integer(a, "height")?);
        let variant = enum_arg!(a, "variant", SphereVariant)?;
        Ok(uv::sphere(center, radius, p, w, h, variant)?.to_json())
    });
}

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
    use crate::wire::testing::{run, INV};
    use serde_json::json;

    #[test]
    fn sphere_variant_on_the_wire() {
        let sphere = json!({"center": [0, 0, 0], "radius": 1, "point": [0, 0, -1], "width": 101, "height": 51, "variant": "atan2"});
        assert_eq!(run("uv.sphere", sphere), Ok("[0,25]".into()));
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
