//! PPM images: spec/ppm.md.
//!
//! Decodes netpbm P6, P3 (3 channels) and P5, P2 (1 channel) files, one function per
//! spec section, reading the bytes left to right exactly as the pseudo-code does, so the
//! first failing check decides the `malformed` detail (spec/ppm.md#precedence).
//!
//! Safety: no `unsafe`; every byte access goes through `get` or follows a length check;
//! numbers saturate at [`CAP`] instead of overflowing; nothing is allocated for the
//! pixels before the size check (width * height <= 2^24) and, for a raw raster, before
//! the raster's length check.

use crate::{CgError, Result};

/// width * height may not exceed 2^24 pixels.
pub const LIMIT: u32 = 1 << 24;
/// Numbers saturate here: every check compares against a bound <= LIMIT.
pub const CAP: u32 = LIMIT + 1;
/// The largest maxval.
pub const MAX_MAXVAL: u32 = 65535;

const CR: u8 = 0x0D;
const LF: u8 = 0x0A;
const HASH: u8 = b'#';

/// The image object of spec/numerics.md: pixels flat, row-major, row 0 at the top,
/// width * height * channels samples, each 0 ..= maxval.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    pub channels: u32,
    pub maxval: u32,
    pub pixels: Vec<u16>,
}

fn malformed(detail: &str, message: impl Into<String>) -> CgError {
    CgError::malformed(detail, message)
}

/// spec/ppm.md#whitespace: exactly SP, TAB, LF, VT, FF, CR
/// (`u8::is_ascii_whitespace` leaves out VT, so it is not used).
pub fn is_ws(b: u8) -> bool {
    matches!(b, 0x20 | 0x09 | 0x0A | 0x0B | 0x0C | 0x0D)
}

/// spec/ppm.md#comments: `Some((byte, next))` for the byte at or after `pos` once
/// comments are removed, `None` at the end of the data (possibly inside a comment).
pub fn text_byte(data: &[u8], mut pos: usize) -> Option<(u8, usize)> {
    while data.get(pos) == Some(&HASH) {
        pos += 1;
        while matches!(data.get(pos), Some(&b) if b != CR && b != LF) {
            pos += 1;
        }
        data.get(pos)?; // a comment running to the end of the data
        pos += 1; // its CR or LF belongs to the comment
    }
    data.get(pos).map(|&b| (b, pos + 1))
}

/// spec/ppm.md#magic: the magic's second byte (`b'2'`, `b'3'`, `b'5'` or `b'6'`).
pub fn read_magic(data: &[u8]) -> Result<u8> {
    match data.first() {
        None => return Err(malformed("truncated", "the data is empty")),
        Some(&b'P') => {}
        Some(_) => return Err(malformed("bad_magic", "the first byte is not 'P'")),
    }
    match data.get(1) {
        None => Err(malformed("truncated", "the data ends inside the magic number")),
        Some(&m) if matches!(m, b'2' | b'3' | b'5' | b'6') => Ok(m),
        Some(_) => {
            Err(malformed("bad_magic", "unsupported magic number (P2, P3, P5, P6 are read)"))
        }
    }
}

/// spec/ppm.md#numbers: zero or more whitespace bytes, comments removed.
pub fn skip_whitespace(data: &[u8], mut pos: usize) -> usize {
    while let Some((b, next)) = text_byte(data, pos) {
        if !is_ws(b) {
            break;
        }
        pos = next;
    }
    pos
}

/// spec/ppm.md#numbers: an ASCII decimal number (saturated at CAP) and the position just
/// after the one whitespace byte that ends it.
pub fn read_number(data: &[u8], mut pos: usize) -> Result<(u32, usize)> {
    let mut r = text_byte(data, pos);
    match r {
        None => return Err(malformed("truncated", "the data ends where a number is needed")),
        Some((b, _)) if !b.is_ascii_digit() => {
            return Err(malformed(
                "bad_header",
                format!("byte {b:#04x} where a decimal number is needed"),
            ))
        }
        _ => {}
    }
    let mut v: u32 = 0;
    while let Some((b, next)) = r {
        if !b.is_ascii_digit() {
            break;
        }
        v = v * 10 + u32::from(b - b'0'); // v <= CAP before: at most 167772179
        if v > LIMIT {
            v = CAP;
        }
        pos = next;
        r = text_byte(data, pos);
    }
    match r {
        None => Err(malformed("truncated", "the data ends right after a number")),
        Some((b, _)) if !is_ws(b) => Err(malformed(
            "bad_header",
            format!("a number is followed by byte {b:#04x}, not whitespace"),
        )),
        Some((_, next)) => Ok((v, next)),
    }
}

/// spec/ppm.md#header: (width, height, maxval, position of the raster).
pub fn read_header(data: &[u8], pos: usize) -> Result<(u32, u32, u32, usize)> {
    match text_byte(data, pos) {
        None => return Err(malformed("truncated", "the data ends after the magic number")),
        Some((b, _)) if !is_ws(b) => {
            return Err(malformed("bad_header", "no whitespace after the magic number"))
        }
        _ => {}
    }
    let (width, pos) = read_number(data, skip_whitespace(data, pos))?;
    if width == 0 {
        return Err(malformed("bad_header", "the width is zero"));
    }
    if width > LIMIT {
        return Err(malformed("too_large", "the width exceeds 2^24"));
    }
    let (height, pos) = read_number(data, skip_whitespace(data, pos))?;
    if height == 0 {
        return Err(malformed("bad_header", "the height is zero"));
    }
    if height > LIMIT {
        return Err(malformed("too_large", "the height exceeds 2^24"));
    }
    // Both <= 2^24: the 64-bit product is below 2^48.
    if u64::from(width) * u64::from(height) > u64::from(LIMIT) {
        return Err(malformed("too_large", format!("{width} x {height} exceeds 2^24 pixels")));
    }
    let (maxval, pos) = read_number(data, skip_whitespace(data, pos))?;
    if !(1..=MAX_MAXVAL).contains(&maxval) {
        return Err(malformed("maxval_out_of_range", "maxval must be 1 ... 65535"));
    }
    Ok((width, height, maxval, pos))
}

/// spec/ppm.md#raw-raster
pub fn read_raw_raster(data: &[u8], pos: usize, n: usize, maxval: u32) -> Result<Vec<u16>> {
    let size = if maxval < 256 { 1 } else { 2 };
    let raster = data
        .get(pos..)
        .and_then(|rest| rest.get(..n * size))
        .ok_or_else(|| malformed("truncated", format!("the raster needs {} bytes", n * size)))?;
    let mut pixels = Vec::with_capacity(n); // only now: the data holds at least n bytes
    for (i, chunk) in raster.chunks_exact(size).enumerate() {
        let s = if size == 1 {
            u32::from(chunk[0])
        } else {
            u32::from(chunk[0]) << 8 | u32::from(chunk[1])
        };
        if s > maxval {
            return Err(malformed(
                "sample_exceeds_maxval",
                format!("sample {i} is {s}, above maxval {maxval}"),
            ));
        }
        pixels.push(s as u16); // s <= maxval <= 65535
    }
    Ok(pixels)
}

/// spec/ppm.md#plain-raster
pub fn read_plain_raster(data: &[u8], mut pos: usize, n: usize, maxval: u32) -> Result<Vec<u16>> {
    // Each sample takes at least a digit and a whitespace byte.
    let mut pixels = Vec::with_capacity(n.min(data.len().saturating_sub(pos) / 2 + 1));
    for i in 0..n {
        let (s, next) = read_number(data, skip_whitespace(data, pos))?;
        if s > maxval {
            return Err(malformed(
                "sample_exceeds_maxval",
                format!("sample {i} is above maxval {maxval}"),
            ));
        }
        pixels.push(s as u16); // s <= maxval <= 65535
        pos = next;
    }
    Ok(pixels)
}

/// spec/ppm.md#decode
pub fn decode_ppm(data: &[u8]) -> Result<Image> {
    let magic = read_magic(data)?;
    let channels: u32 = if matches!(magic, b'6' | b'3') { 3 } else { 1 };
    let (width, height, maxval, pos) = read_header(data, 2)?;
    let n = width as usize * height as usize * channels as usize; // <= 3 * 2^24
    let pixels = if matches!(magic, b'6' | b'5') {
        read_raw_raster(data, pos, n, maxval)?
    } else {
        read_plain_raster(data, pos, n, maxval)?
    };
    Ok(Image { width, height, channels, maxval, pixels })
}

// spec/ppm.md#encode --------------------------------------------------------------------

/// The two formats `ppm.encode` writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    P6,
    P3,
}

/// ppm(5): no line longer than 70 characters.
const LINE_MAX: usize = 70;

/// The unique P6 or P3 file of a colour image (spec/ppm.md#encode); invalid_argument for
/// a bad, gray or empty image.
pub fn encode_ppm(img: &crate::image::Image, format: Format) -> Result<Vec<u8>> {
    crate::texture::check_image(img)?;
    if img.channels != 3 {
        return Err(CgError::invalid("ppm.encode writes colour images (channels 3)"));
    }
    if img.width < 1 || img.height < 1 || img.width * img.height > i64::from(LIMIT) {
        return Err(CgError::invalid(
            "width and height must be at least 1 and width * height at most 2^24",
        ));
    }
    let magic = if format == Format::P6 { "P6" } else { "P3" };
    let mut out = format!("{magic}\n{} {}\n{}\n", img.width, img.height, img.maxval).into_bytes();
    if format == Format::P6 {
        for &s in &img.pixels {
            if img.maxval >= 256 {
                out.push((s >> 8) as u8);
            }
            out.push((s & 0xFF) as u8);
        }
        return Ok(out);
    }
    let tokens: Vec<String> = img.pixels.iter().map(|s| s.to_string()).collect();
    let mut line = 0;
    for (i, tok) in tokens.iter().enumerate() {
        out.extend_from_slice(tok.as_bytes());
        line += tok.len();
        match tokens.get(i + 1) {
            Some(next) if line + 1 + next.len() <= LINE_MAX => {
                out.push(b' ');
                line += 1;
            }
            _ => {
                out.push(b'\n');
                line = 0;
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn detail(data: &[u8]) -> String {
        match decode_ppm(data) {
            Ok(_) => "ok".into(),
            Err(e) => e.detail.unwrap_or_default(),
        }
    }

    fn pixels(data: &[u8]) -> Vec<u16> {
        decode_ppm(data).expect("decodes").pixels
    }

    #[test]
    fn whitespace_is_six_bytes() {
        for b in 0..=255u8 {
            assert_eq!(is_ws(b), b" \t\n\x0b\x0c\r".contains(&b), "{b}");
        }
    }

    #[test]
    fn text_byte_removes_comments() {
        assert_eq!(text_byte(b"#x\nb", 0), Some((b'b', 4)));
        assert_eq!(text_byte(b"#x\r\nb", 0), Some((b'\n', 4)));
        assert_eq!(text_byte(b"#1\n#2\nz", 0), Some((b'z', 7)));
        assert_eq!(text_byte(b"#no end", 0), None);
        assert_eq!(text_byte(b"", 0), None);
        assert_eq!(text_byte(b"ab", 5), None);
    }

    #[test]
    fn numbers() {
        assert_eq!(read_number(b"2#c\n55\t", 0), Ok((255, 7)));
        assert_eq!(
            read_number(&[b'9'; 80].iter().chain(b" ").copied().collect::<Vec<_>>(), 0).unwrap().0,
            CAP
        );
        for (text, d) in [
            (&b""[..], "truncated"),
            (b"12", "truncated"),
            (b"+1 ", "bad_header"),
            (b"1x ", "bad_header"),
        ] {
            assert_eq!(read_number(text, 0).unwrap_err().detail.as_deref(), Some(d));
        }
    }

    #[test]
    fn well_formed() {
        let img = decode_ppm(b"P6\n2 1\n255\n\xff\x00\x00\x00\x00\xff").unwrap();
        assert_eq!(
            img,
            Image {
                width: 2,
                height: 1,
                channels: 3,
                maxval: 255,
                pixels: vec![255, 0, 0, 0, 0, 255]
            }
        );
        assert_eq!(pixels(b"P3 1 1 15\n15 0 7\n"), [15, 0, 7]);
        assert_eq!(pixels(b"P5 2 1 1000\n\x03\xe8\x00\x01"), [1000, 1]);
        assert_eq!(decode_ppm(b"P2 1 2 9\n9\n0\n").unwrap().channels, 1);
        assert_eq!(
            pixels(b"P6\n2 1\n65535\n\x00\x00\x01\x00\xff\xff\x12\x34\x00\x01\x80\x00"),
            [0, 256, 65535, 4660, 1, 32768]
        );
    }

    #[test]
    fn choices() {
        assert_eq!(pixels(b"P3\x0b1\x0c1\x0b255\x0c1 2 3\x0b"), [1, 2, 3]);
        assert_eq!(detail(b"P6 1 1 255#c\nABC"), "bad_header");
        assert_eq!(pixels(b"P6 1 1 255#c\n\nABC"), [65, 66, 67]);
        assert_eq!(decode_ppm(b"P3 1 1 25#c\n5 1 2 3\n").unwrap().maxval, 255);
        assert_eq!(detail(b"P6#c\n1 1 255\nABC"), "bad_header");
        assert_eq!(detail(b"P6 +1 1 255\nABC"), "bad_header");
        assert_eq!(decode_ppm(b"P6 01 001 0000000000000255\nABC").unwrap().maxval, 255);
        assert_eq!(detail(b"P3 1 1 255\n1 2 3"), "truncated");
        assert_eq!(pixels(b"P6 1 1 255\nABCP6 1 1 255\nDEF"), [65, 66, 67]);
        assert_eq!(pixels(b"P6\r\n1 1\r\n255\r\nAB"), [10, 65, 66]);
        assert_eq!(pixels(b"P6 1 1 255 #c\nABC"), [35, 99, 10]);
        assert_eq!(pixels(b"P3 1 1 255\n1#x\n2 3 4\n"), [12, 3, 4]);
        assert_eq!(detail(b"P6 0 1 255\n"), "bad_header");
        assert_eq!(detail(b"P6 1 1 60\n\x3c\x3d\x3c"), "sample_exceeds_maxval");
        assert_eq!(detail(b"P1 1 1\n1\n"), "bad_magic");
    }

    #[test]
    fn limits_and_precedence() {
        for (data, d) in [
            (&b""[..], "truncated"),
            (b"P", "truncated"),
            (b"X", "bad_magic"),
            (b"P6 4097 4096 255\n", "too_large"),
            (b"P6 4096 4096 255\n", "truncated"),
            (b"P6 65536 65536 255\n", "too_large"),
            (b"P6 5000 5000 0\n", "too_large"),
            (b"P6 0 0 0", "bad_header"),
            (b"P6 1 1 0", "truncated"),
            (b"P6 1 1 0\n", "maxval_out_of_range"),
            (b"P6 2 1 100\n\xff\xff\xff", "truncated"),
            (b"P3 2 1 255\n256 x\n", "sample_exceeds_maxval"),
            (b"P3 2 1 255\nx 256\n", "bad_header"),
        ] {
            assert_eq!(detail(data), d, "{:?}", String::from_utf8_lossy(data));
        }
    }
}
