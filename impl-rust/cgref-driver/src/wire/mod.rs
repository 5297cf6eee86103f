//! JSON <-> library types for protocol v1 (spec/numerics.md#numbers-in-json).
//!
//! [`op_table`] maps each op name to a function of the call's `args` object that returns
//! the JSON result. Each area registers its ops from its own module.

pub mod bump;
pub mod clip;
pub mod codec;
pub mod ppm;
pub mod render;
pub mod texture;
pub mod uv;

use cgref::Result;
use serde_json::Value;
use std::collections::BTreeMap;

/// One op: the call's `args` in, the JSON result (or a spec error) out.
pub type OpFn = fn(&Value) -> Result<Value>;

/// Op name -> op, in name order (the order of the hello reply's `ops`).
pub type OpTable = BTreeMap<&'static str, OpFn>;

/// Every op this implementation answers.
pub fn op_table() -> OpTable {
    let mut table = OpTable::new();
    bump::register(&mut table);
    clip::register(&mut table);
    texture::register(&mut table);
    uv::register(&mut table);
    ppm::register(&mut table);
    render::register(&mut table);
    table
}

/// Run `op` on `args`: `None` for an op not in the table.
pub fn call(table: &OpTable, op: &str, args: &Value) -> Option<Result<Value>> {
    table.get(op).map(|f| f(args))
}

/// What the area modules' tests share.
#[cfg(test)]
pub(crate) mod testing {
    use cgref::ErrorCode;
    use serde_json::Value;

    /// One op through the whole table: the result's JSON text, or the error's code.
    pub fn run(op: &str, args: Value) -> Result<String, ErrorCode> {
        let out = super::call(&super::op_table(), op, &args).expect("op registered");
        out.map(|v| v.to_string()).map_err(|e| e.code)
    }

    /// The error of a mistyped argument.
    pub const INV: Result<String, ErrorCode> = Err(ErrorCode::InvalidArgument);
}
