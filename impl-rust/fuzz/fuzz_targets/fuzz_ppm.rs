//! cargo-fuzz target for the PPM decoder (spec/ppm.md): `make fuzz-ppm`.
//!
//! On every input, besides "no panic" (overflow checks are on: cargo fuzz builds with
//! debug assertions):
//! 1. `decode_ppm` either fails with `malformed` and one of the six details, or returns an
//!    image with 1 <= width, height; width * height <= 2^24; channels as the magic says;
//!    1 <= maxval <= 65535; width * height * channels samples, each <= maxval, and no
//!    more samples than input bytes (no amplification);
//! 2. a decoded image written back in the plainest raw and plain layouts decodes to the
//!    same image (a differential check of the raw and the plain reader);
//! 3. the wire's base64 decoder: the input read as text is rejected or canonical
//!    (re-encoding gives it back), and the encoding of the input decodes to the input.
#![no_main]

use base64::engine::general_purpose::STANDARD;
use base64::Engine as _;
use cgref::ppm::{decode_ppm, Image, LIMIT};
use cgref::ErrorCode;
use cgref_driver::wire::ppm::as_base64;
use libfuzzer_sys::fuzz_target;
use serde_json::Value;

const DETAILS: [&str; 6] = [
    "bad_magic",
    "bad_header",
    "maxval_out_of_range",
    "sample_exceeds_maxval",
    "truncated",
    "too_large",
];

fn write_back(img: &Image, raw: bool) -> Vec<u8> {
    let magic = match (img.channels, raw) {
        (3, true) => "P6",
        (3, false) => "P3",
        (_, true) => "P5",
        (_, false) => "P2",
    };
    let mut out = format!("{magic}\n{} {}\n{}\n", img.width, img.height, img.maxval).into_bytes();
    for &s in &img.pixels {
        if raw {
            if img.maxval > 255 {
                out.push((s >> 8) as u8);
            }
            out.push((s & 0xFF) as u8);
        } else {
            out.extend_from_slice(format!("{s}\n").as_bytes());
        }
    }
    out
}

fn check_decode(data: &[u8]) {
    let img = match decode_ppm(data) {
        Ok(img) => img,
        Err(e) => {
            assert_eq!(e.code, ErrorCode::Malformed);
            assert!(DETAILS.contains(&e.detail.as_deref().unwrap_or("")), "{e}");
            return;
        }
    };
    assert!(data.len() >= 2 && data[0] == b'P');
    assert_eq!(img.channels, if matches!(data[1], b'6' | b'3') { 3 } else { 1 });
    assert!(img.width >= 1 && img.height >= 1);
    assert!(u64::from(img.width) * u64::from(img.height) <= u64::from(LIMIT));
    assert!((1..=65535).contains(&img.maxval));
    assert_eq!(img.pixels.len(), img.width as usize * img.height as usize * img.channels as usize);
    assert!(img.pixels.iter().all(|&s| u32::from(s) <= img.maxval));
    assert!(img.pixels.len() <= data.len());
    if img.pixels.len() <= 4096 {
        for raw in [true, false] {
            assert_eq!(decode_ppm(&write_back(&img, raw)).as_ref(), Ok(&img));
        }
    }
}

fn check_base64(data: &[u8]) {
    if let Ok(text) = std::str::from_utf8(data) {
        match as_base64(&Value::from(text), "data") {
            Ok(bytes) => assert_eq!(STANDARD.encode(&bytes), text),
            Err(e) => assert_eq!(e.code, ErrorCode::InvalidArgument),
        }
    }
    let back = as_base64(&Value::from(STANDARD.encode(data)), "data").expect("canonical");
    assert_eq!(back, data);
}

fuzz_target!(|data: &[u8]| {
    check_decode(data);
    check_base64(data);
});
