//! cgref: the Rust reference implementation of the cgspec algorithms.
//!
//! Pure functions, no I/O, one module per chapter of `spec/`, each function named like
//! the spec section it implements and evaluated in the spec's operation order, one IEEE
//! binary64 operation at a time (spec/numerics.md#bit-exactness): no `mul_add`, no
//! `f64::min`/`max`/`clamp`.

#![forbid(unsafe_code)]

pub mod bump;
pub mod clip;
pub mod errors;
pub mod image;
pub mod numerics;
pub mod ppm;
pub mod render;
pub mod texture;
pub mod uv;
pub mod vec3;

pub use errors::{CgError, ErrorCode, Result};
