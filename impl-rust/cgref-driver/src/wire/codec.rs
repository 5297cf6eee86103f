//! Decoding of argument values and encoding of results (spec/numerics.md#numbers-in-json).

use cgref::clip::{Point2, Window};
use cgref::image::Image;
use cgref::vec3::Vec3;
use cgref::{CgError, Result};
use serde_json::{Map, Number, Value};

/// The strings that stand for non-finite doubles.
pub const NONFINITE: [(&str, f64); 3] =
    [("NaN", f64::NAN), ("Infinity", f64::INFINITY), ("-Infinity", f64::NEG_INFINITY)];

/// The argument `name` of a call's `args` object; missing (or `args` not an object) is
/// `invalid_argument`.
pub fn arg<'a>(args: &'a Value, name: &str) -> Result<&'a Value> {
    args.as_object()
        .and_then(|a| a.get(name))
        .ok_or_else(|| CgError::invalid(format!("missing argument {name:?}")))
}

/// A number token with no fraction and no exponent.
fn is_integer_token(text: &str) -> bool {
    !text.contains(['.', 'e', 'E'])
}

/// A real: a JSON number, or `"NaN"`, `"Infinity"`, `"-Infinity"`.
///
/// The token text is parsed correctly rounded by `str::parse`. An integer token is the
/// integer it spells converted to the nearest double, so `-0` is `0.0` (only `-0.0`
/// is negative zero). A token beyond binary64 reads as an infinity, which every op
/// that needs a finite value then rejects.
pub fn as_number(v: &Value, what: &str) -> Result<f64> {
    match v {
        Value::Number(n) => {
            let text = n.as_str();
            let x: f64 = text
                .parse()
                .map_err(|_| CgError::invalid(format!("{what}: unreadable number {text}")))?;
            Ok(if x == 0.0 && is_integer_token(text) { 0.0 } else { x })
        }
        Value::String(s) => NONFINITE
            .iter()
            .find(|(name, _)| name == s)
            .map(|&(_, x)| x)
            .ok_or_else(|| CgError::invalid(format!("{what} must be a number, not {s:?}"))),
        _ => Err(CgError::invalid(format!("{what} must be a number"))),
    }
}

/// An `int`: a JSON integer token (no fraction, no exponent) in the range of i64.
pub fn as_int(v: &Value, what: &str) -> Result<i64> {
    match v {
        Value::Number(n) if is_integer_token(n.as_str()) => n
            .as_str()
            .parse()
            .map_err(|_| CgError::invalid(format!("{what} is outside the 64-bit integers"))),
        _ => Err(CgError::invalid(format!("{what} must be an integer"))),
    }
}

/// An array of exactly `N` numbers.
pub fn as_vector<const N: usize>(v: &Value, what: &str) -> Result<[f64; N]> {
    match v.as_array() {
        Some(items) if items.len() == N => {
            let mut out = [0.0; N];
            for (o, item) in out.iter_mut().zip(items) {
                *o = as_number(item, what)?;
            }
            Ok(out)
        }
        _ => Err(CgError::invalid(format!("{what} must be an array of {N} numbers"))),
    }
}

/// One of the strings in `allowed`.
pub fn as_enum<'a>(v: &Value, allowed: &[&'a str], what: &str) -> Result<&'a str> {
    v.as_str()
        .and_then(|s| allowed.iter().copied().find(|a| *a == s))
        .ok_or_else(|| CgError::invalid(format!("{what} must be one of {}", allowed.join(", "))))
}

/// `{"xmin", "ymin", "xmax", "ymax"}`; other keys are ignored.
pub fn as_window(v: &Value, what: &str) -> Result<Window> {
    if !v.is_object() {
        return Err(CgError::invalid(format!(
            "{what} must be an object with xmin, ymin, xmax, ymax"
        )));
    }
    let bound = |k: &str| as_number(arg(v, k)?, &format!("{what}.{k}"));
    Ok(Window::new(bound("xmin")?, bound("ymin")?, bound("xmax")?, bound("ymax")?))
}

/// `{"width", "height", "channels", "maxval", "pixels"}`, four int tokens and an array
/// of int tokens; other keys are ignored. Only the JSON shape is checked here: the value
/// rules (channels 1 or 3, maxval range, pixel count, samples <= maxval) are the op's
/// (`cgref::texture::check_image`).
pub fn as_image(v: &Value, what: &str) -> Result<Image> {
    if !v.is_object() {
        return Err(CgError::invalid(format!("{what} must be an image object")));
    }
    let field = |k: &str| as_int(arg(v, k)?, &format!("{what}.{k}"));
    let (width, height, channels, maxval) =
        (field("width")?, field("height")?, field("channels")?, field("maxval")?);
    let pixels = arg(v, "pixels")?
        .as_array()
        .ok_or_else(|| CgError::invalid(format!("{what}.pixels must be an array of integers")))?
        .iter()
        .map(|s| as_int(s, &format!("{what}.pixels[]")))
        .collect::<Result<Vec<i64>>>()?;
    Ok(Image { width, height, channels, maxval, pixels })
}

// The argument `name` of `args`, decoded as one type: missing or mistyped is
// `invalid_argument` (spec/numerics.md#numbers-in-json).

/// A `number` argument.
pub fn number(args: &Value, name: &str) -> Result<f64> {
    as_number(arg(args, name)?, name)
}

/// An `int` argument.
pub fn integer(args: &Value, name: &str) -> Result<i64> {
    as_int(arg(args, name)?, name)
}

/// A `point` argument: `[x, y]`.
pub fn point(args: &Value, name: &str) -> Result<Point2> {
    let [x, y] = as_vector(arg(args, name)?, name)?;
    Ok(Point2::new(x, y))
}

/// A `vec3` argument, `[x, y, z]`, as the library's [`Vec3`].
pub fn vec3(args: &Value, name: &str) -> Result<Vec3> {
    as_vector(arg(args, name)?, name).map(Vec3::from)
}

/// An `image` argument.
pub fn image(args: &Value, name: &str) -> Result<Image> {
    as_image(arg(args, name)?, name)
}

/// A `window` (or viewport) argument.
pub fn window(args: &Value, name: &str) -> Result<Window> {
    as_window(arg(args, name)?, name)
}

/// An enum argument: one of `allowed`.
pub fn enumeration<'a>(args: &Value, name: &str, allowed: &[&'a str]) -> Result<&'a str> {
    as_enum(arg(args, name)?, allowed, name)
}

/// An optional enum argument: absent means `default` (spec/numerics.md#numbers-in-json).
pub fn optional_enumeration<'a>(
    args: &Value,
    name: &str,
    allowed: &[&'a str],
    default: &'a str,
) -> Result<&'a str> {
    match args.as_object() {
        Some(o) if !o.contains_key(name) => Ok(default),
        _ => enumeration(args, name, allowed),
    }
}

/// A double as JSON: a number in its shortest round-trip form (`-0.0` stays `-0.0`),
/// a non-finite value as its string. `Value::from(f64)` would turn those into `null`.
pub fn real(x: f64) -> Value {
    match Number::from_f64(x) {
        Some(n) => Value::Number(n),
        None if x.is_nan() => Value::from("NaN"),
        None if x > 0.0 => Value::from("Infinity"),
        None => Value::from("-Infinity"),
    }
}

/// Library value -> JSON value. Each area implements it for its own result types.
pub trait ToJson {
    fn to_json(&self) -> Value;
}

impl ToJson for f64 {
    fn to_json(&self) -> Value {
        real(*self)
    }
}

/// An enum argument, decoded the one way every enum is: one of the library type's
/// spellings (its `ALL` through `as_str`), else `invalid_argument`; a `Result` of the type.
macro_rules! enum_arg {
    ($args:expr, $name:expr, $t:ident) => {
        $crate::wire::codec::enumeration($args, $name, &$t::ALL.map($t::as_str))
            .and_then($t::from_name)
    };
}
pub(crate) use enum_arg;

/// `ToJson` for library enums: their spec spelling (`as_str`) as a JSON string.
macro_rules! enum_to_json {
    ($($t:ty),*) => {$(
        impl $crate::wire::codec::ToJson for $t {
            fn to_json(&self) -> serde_json::Value {
                serde_json::Value::from(self.as_str())
            }
        }
    )*};
}
pub(crate) use enum_to_json;

macro_rules! plain_to_json {
    ($($t:ty),*) => {$(
        impl ToJson for $t {
            fn to_json(&self) -> Value {
                Value::from(*self)
            }
        }
    )*};
}
plain_to_json!(bool, i32, i64, u32, u64, &str);

impl ToJson for String {
    fn to_json(&self) -> Value {
        Value::from(self.as_str())
    }
}

impl<T: ToJson> ToJson for Option<T> {
    fn to_json(&self) -> Value {
        self.as_ref().map_or(Value::Null, T::to_json)
    }
}

impl<T: ToJson> ToJson for [T] {
    fn to_json(&self) -> Value {
        Value::Array(self.iter().map(T::to_json).collect())
    }
}

impl<T: ToJson> ToJson for Vec<T> {
    fn to_json(&self) -> Value {
        self.as_slice().to_json()
    }
}

impl<T: ToJson, const N: usize> ToJson for [T; N] {
    fn to_json(&self) -> Value {
        self.as_slice().to_json()
    }
}

impl ToJson for Point2 {
    fn to_json(&self) -> Value {
        [self.x, self.y].to_json()
    }
}

impl ToJson for Vec3 {
    fn to_json(&self) -> Value {
        self.to_array().to_json()
    }
}

/// An object from `(key, value)` pairs.
pub fn object<const N: usize>(fields: [(&str, Value); N]) -> Value {
    Value::Object(fields.into_iter().map(|(k, v)| (k.to_owned(), v)).collect::<Map<_, _>>())
}

#[cfg(test)]
mod tests {
    use super::*;
    use cgref::ErrorCode;

    fn parse(s: &str) -> Value {
        serde_json::from_str(s).unwrap()
    }

    fn num(s: &str) -> Result<f64> {
        as_number(&parse(s), "x")
    }

    #[test]
    fn doubles_round_trip_through_text() {
        for x in [0.1, 1e300, 5e-324, -0.0, 0.0, 1.7e308, -1.7976931348623157e308, 2.5, 1e-7, 1e16]
        {
            let text = serde_json::to_string(&real(x)).unwrap();
            let back = num(&text).unwrap();
            assert_eq!(back.to_bits(), x.to_bits(), "{x:?} -> {text}");
        }
        assert_eq!(serde_json::to_string(&real(-0.0)).unwrap(), "-0.0");
        assert_eq!(serde_json::to_string(&real(5.0)).unwrap(), "5.0");
    }

    #[test]
    fn non_finite_values_are_strings() {
        assert_eq!(real(f64::NAN), Value::from("NaN"));
        assert_eq!(real(f64::INFINITY), Value::from("Infinity"));
        assert_eq!(real(f64::NEG_INFINITY), Value::from("-Infinity"));
        assert!(num(r#""NaN""#).unwrap().is_nan());
        assert_eq!(num(r#""Infinity""#), Ok(f64::INFINITY));
        assert_eq!(num(r#""-Infinity""#), Ok(f64::NEG_INFINITY));
        for bad in [r#""nan""#, r#""inf""#, r#""5""#, "true", "null", "[1]", "{}"] {
            assert_eq!(num(bad).unwrap_err().code, ErrorCode::InvalidArgument, "{bad}");
        }
    }

    #[test]
    fn number_tokens() {
        // Integer tokens are converted to the nearest double; `-0` is the integer 0.
        assert_eq!(num("5"), Ok(5.0));
        assert_eq!(num("-0").unwrap().to_bits(), 0.0f64.to_bits());
        assert_eq!(num("-0.0").unwrap().to_bits(), (-0.0f64).to_bits());
        assert_eq!(num("-0e0").unwrap().to_bits(), (-0.0f64).to_bits());
        assert_eq!(num("9007199254740993"), Ok(9007199254740992.0)); // ties to even
        assert_eq!(num("18446744073709551616"), Ok(18446744073709551616.0));
        // Correctly rounded: the halfway point below 5e-324 rounds to it, 1e-400 to 0.
        assert_eq!(num("2.4703282292062328e-324"), Ok(5e-324));
        assert_eq!(num("-1e-400").unwrap().to_bits(), (-0.0f64).to_bits());
        assert_eq!(num("1e400"), Ok(f64::INFINITY));
    }

    #[test]
    fn int_tokens() {
        let int = |s: &str| as_int(&parse(s), "n");
        assert_eq!(int("5"), Ok(5));
        assert_eq!(int("-0"), Ok(0));
        assert_eq!(int("-9223372036854775808"), Ok(i64::MIN));
        for bad in ["5.0", "1e2", "9223372036854775808", r#""5""#, "true"] {
            assert_eq!(int(bad).unwrap_err().code, ErrorCode::InvalidArgument, "{bad}");
        }
    }

    #[test]
    fn compound_arguments() {
        let args = parse(
            r#"{"p": [1, -0.0], "q": [1, 2, 3], "w": {"xmin": 0, "ymin": 1, "xmax": 2, "ymax": "Infinity", "extra": "x"}}"#,
        );
        let p = point(&args, "p").unwrap();
        assert_eq!((p.x, p.y.to_bits()), (1.0, (-0.0f64).to_bits()));
        assert_eq!(point(&args, "q").unwrap_err().code, ErrorCode::InvalidArgument);
        assert_eq!(vec3(&args, "q"), Ok(Vec3::new(1.0, 2.0, 3.0)));
        let w = window(&args, "w").unwrap();
        assert_eq!((w.xmin, w.ymin, w.xmax, w.ymax), (0.0, 1.0, 2.0, f64::INFINITY));
        assert_eq!(window(&args, "p").unwrap_err().code, ErrorCode::InvalidArgument);
        assert_eq!(point(&args, "missing").unwrap_err().code, ErrorCode::InvalidArgument);
        assert_eq!(point(&Value::Null, "p").unwrap_err().code, ErrorCode::InvalidArgument);
        let no_ymax = parse(r#"{"w": {"xmin": 0, "ymin": 1, "xmax": 2}}"#);
        assert_eq!(window(&no_ymax, "w").unwrap_err().code, ErrorCode::InvalidArgument);
        let img = parse(
            r#"{"i": {"width": 2, "height": 1, "channels": 1, "maxval": 255, "pixels": [0, -0], "x": 1},
                "big": {"width": 9223372036854775808, "height": 1, "channels": 1, "maxval": 1, "pixels": []},
                "float": {"width": 1, "height": 1, "channels": 1, "maxval": 1, "pixels": [1.0]},
                "nopix": {"width": 0, "height": 0, "channels": 1, "maxval": 1}}"#,
        );
        let i = image(&img, "i").unwrap();
        assert_eq!((i.width, i.height, i.channels, i.maxval, i.pixels), (2, 1, 1, 255, vec![0, 0]));
        for bad in ["big", "float", "nopix", "missing"] {
            assert_eq!(image(&img, bad).unwrap_err().code, ErrorCode::InvalidArgument, "{bad}");
        }
        assert_eq!(image(&args, "p").unwrap_err().code, ErrorCode::InvalidArgument);
        let e = parse(r#"{"mode": "lecture", "bad": "Lecture"}"#);
        assert_eq!(enumeration(&e, "mode", &["lecture", "periodic"]), Ok("lecture"));
        assert!(enumeration(&e, "bad", &["lecture", "periodic"]).is_err());
    }
}
