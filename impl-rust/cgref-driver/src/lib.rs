//! cgref-driver: the JSON wire layer ([`wire`]) and the protocol v1 loop ([`protocol`])
//! that put the `cgref` library behind the cgspec runner (spec/protocol.md).

#![forbid(unsafe_code)]

pub mod protocol;
pub mod wire;
