//! `cargo test` with every clip.outcode vector as its own trial (harness = false), for the
//! reference's outcode: all must pass. Run one: cargo test -p cgspec-vectors --test harness -- oracle-0001
mod common;

fn main() {
    cgspec_vectors::main(&[("clip.outcode", &common::outcode_right)]);
}
