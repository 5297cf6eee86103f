//! Protocol bindings of the ppm ops (spec/ops/ppm.json): canonical base64 in, the image
//! object out.

use super::codec::{arg, enumeration, image};
use super::OpTable;
use base64::engine::general_purpose::STANDARD;
use base64::Engine as _;
use cgref::ppm::{self, Image};
use cgref::{CgError, Result};
use serde_json::{json, Value};

pub fn register(table: &mut OpTable) {
    table.insert("ppm.decode", |a| {
        let data = as_base64(arg(a, "data")?, "data")?;
        Ok(to_json(&ppm::decode_ppm(&data)?))
    });
    table.insert("ppm.encode", |a| {
        let img = image(a, "image")?;
        let format = match enumeration(a, "format", &["P6", "P3"])? {
            "P6" => ppm::Format::P6,
            _ => ppm::Format::P3,
        };
        Ok(Value::String(STANDARD.encode(ppm::encode_ppm(&img, format)?)))
    });
}

/// spec/ppm.md#base64: the STANDARD engine requires canonical padding and rejects
/// non-zero unused bits (`QR==`), whitespace and the URL-safe alphabet.
pub fn as_base64(v: &Value, what: &str) -> Result<Vec<u8>> {
    let s =
        v.as_str().ok_or_else(|| CgError::invalid(format!("{what} must be a base64 string")))?;
    STANDARD
        .decode(s)
        .map_err(|e| CgError::invalid(format!("{what} is not canonical standard base64: {e}")))
}

fn to_json(img: &Image) -> Value {
    json!({
        "width": img.width,
        "height": img.height,
        "channels": img.channels,
        "maxval": img.maxval,
        "pixels": img.pixels,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_is_strict() {
        assert_eq!(as_base64(&json!(""), "d").unwrap(), b"");
        assert_eq!(as_base64(&json!("QQ=="), "d").unwrap(), b"A");
        assert_eq!(as_base64(&json!("QUI="), "d").unwrap(), b"AB");
        for bad in [
            "QR==", "QUJ=", "QUJ", "QQ=", "Q===", "=QQQ", "QQ==QQ==", " QQ=", "QQ=A", "-_8=",
            "QQ\n=",
        ] {
            let e = as_base64(&json!(bad), "d").unwrap_err();
            assert_eq!(e.code, cgref::ErrorCode::InvalidArgument, "{bad}");
        }
        assert!(as_base64(&json!(5), "d").is_err());
        assert!(as_base64(&Value::Null, "d").is_err());
    }

    #[test]
    fn decodes_through_the_table() {
        let table = super::super::op_table();
        let f = table["ppm.decode"];
        let img = f(&json!({"data": "UDUgMSAxIDI1NQoH"})).unwrap();
        assert_eq!(
            img,
            json!({"width": 1, "height": 1, "channels": 1, "maxval": 255, "pixels": [7]})
        );
        let e = f(&json!({"data": ""})).unwrap_err();
        assert_eq!(e.detail.as_deref(), Some("truncated"));
        assert_eq!(f(&json!({})).unwrap_err().code, cgref::ErrorCode::InvalidArgument);
    }
}
