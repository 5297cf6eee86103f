//! The spec's value types (spec/numerics.md) and the two ways an op says no. Do not edit.
#![allow(dead_code)]

pub use serde_json::{json, Value};

/// [x, y]
pub type Point = [f64; 2];
/// [x, y, z]
pub type Vec3 = [f64; 3];

/// A window or viewport {"xmin", "ymin", "xmax", "ymax"} (y up: top is ymax).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Window {
    pub xmin: f64,
    pub ymin: f64,
    pub xmax: f64,
    pub ymax: f64,
}

/// {"width", "height", "channels", "maxval", "pixels"}: pixels flat, row-major, row 0 at the top.
#[derive(Debug, Clone, PartialEq)]
pub struct Image {
    pub width: i64,
    pub height: i64,
    pub channels: i64,
    pub maxval: i64,
    pub pixels: Vec<i64>,
}

/// What an op answers instead of a result.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// Not implemented yet (the stubs return this): the runner reports `unsupported`.
    Unsupported(String),
    /// An error the spec defines: code is invalid_argument, out_of_range, degenerate or
    /// malformed (with a detail such as bad_magic).
    Spec { code: String, message: String, detail: Option<String> },
}

impl Error {
    pub fn unsupported(op: &str) -> Error {
        Error::Unsupported(op.to_string())
    }
    pub fn spec(code: &str, message: &str) -> Error {
        Error::Spec { code: code.to_string(), message: message.to_string(), detail: None }
    }
    pub fn malformed(detail: &str, message: &str) -> Error {
        Error::Spec { code: "malformed".into(), message: message.to_string(), detail: Some(detail.to_string()) }
    }
}

/// A double as JSON: non-finite values become "NaN", "Infinity", "-Infinity" (serde_json
/// would write null); -0.0 keeps its sign.
pub fn num(x: f64) -> Value {
    if x.is_nan() {
        json!("NaN")
    } else if x.is_infinite() {
        json!(if x > 0.0 { "Infinity" } else { "-Infinity" })
    } else {
        json!(x)
    }
}

pub fn point(p: Point) -> Value {
    json!([num(p[0]), num(p[1])])
}

pub fn vec3(v: Vec3) -> Value {
    json!([num(v[0]), num(v[1]), num(v[2])])
}
