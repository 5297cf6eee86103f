//! The image value of spec/numerics.md, shared by ppm.decode, texture.sample and
//! bump.image_gradient: pixels flat, row-major, row 0 at the top, samples as stored (not
//! rescaled). The fields are wide enough to hold anything the wire can decode, so each
//! op's own checks (spec/texture.md#sample) decide what is valid.

#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Image {
    pub width: i64,
    pub height: i64,
    pub channels: i64,
    pub maxval: i64,
    pub pixels: Vec<i64>,
}
