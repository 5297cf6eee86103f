//! The comparators of spec/numerics.md#comparators over JSON values, walking the catalogue's
//! result type tree (the runner's `runner/cgspec/compare.py` is the other implementation of
//! the same rules). Shared by the Rust reference's vector test and by [`crate::check`].

use serde_json::Value;

/// A JSON number (or non-finite string) as a double.
pub fn as_double(v: &Value) -> Option<f64> {
    match v {
        Value::Number(n) => n.as_str().parse().ok(),
        Value::String(s) => match s.as_str() {
            "NaN" => Some(f64::NAN),
            "Infinity" => Some(f64::INFINITY),
            "-Infinity" => Some(f64::NEG_INFINITY),
            _ => None,
        },
        _ => None,
    }
}

/// A JSON integer token (no fraction, no exponent) as an integer.
pub fn as_integer(v: &Value) -> Option<i128> {
    match v {
        Value::Number(n) if !n.as_str().contains(['.', 'e', 'E']) => n.as_str().parse().ok(),
        _ => None,
    }
}

fn is_float_token(v: &Value) -> bool {
    matches!(v, Value::Number(_)) && as_integer(v).is_none()
}

/// Doubles mapped to integers in order, `-0.0` and `0.0` both to 0.
fn ordinal(x: f64) -> i64 {
    let i = x.to_bits() as i64;
    if i < 0 {
        -(i & i64::MAX)
    } else {
        i
    }
}

pub fn ulp_distance(a: f64, b: f64) -> u64 {
    (ordinal(a) as i128 - ordinal(b) as i128).unsigned_abs() as u64
}

/// `Ok` if `got` passes `comparator` against `want`, else why not.
pub fn check_double(want: f64, got: f64, comparator: &str) -> Result<(), String> {
    if !got.is_finite() {
        return Err("non-finite result".into());
    }
    let (kind, params) = comparator.split_once(':').unwrap_or((comparator, ""));
    match kind {
        "exact" if want.to_bits() == got.to_bits() => Ok(()),
        "exact" => Err("bits differ".into()),
        "ulps" => {
            let n: u64 = params.parse().expect("ulps:N");
            let d = ulp_distance(want, got);
            if d <= n {
                Ok(())
            } else {
                Err(format!("{d} ulps apart, bound {n}"))
            }
        }
        "absrel" => {
            let (a, r) = params.split_once(':').expect("absrel:A:R");
            let bound = a.parse::<f64>().unwrap().max(r.parse::<f64>().unwrap() * want.abs());
            let err = (got - want).abs();
            if err <= bound {
                Ok(())
            } else {
                Err(format!("|error| {err:e} > {bound:e}"))
            }
        }
        _ => panic!("unknown comparator {comparator:?}"),
    }
}

fn field(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_owned()
    } else {
        format!("{path}.{key}")
    }
}

/// Walks the catalogue's result type tree alongside `want`, collecting differences.
struct Walker<'a> {
    diffs: Vec<String>,
    level: &'a str,
}

impl Walker<'_> {
    fn diff(&mut self, path: &str, want: &Value, got: &Value, why: &str) {
        let at = if path.is_empty() { "result" } else { path };
        self.diffs.push(format!("{at}: want {want}, got {got} ({why})"));
    }

    fn node(&mut self, want: &Value, got: &Value, node: &Value, cmp: &str, path: &str) {
        // A node's comparator is inherited by everything below it.
        let cmp = node["compare"][self.level].as_str().unwrap_or(cmp);
        match (want, got) {
            (Value::Null, Value::Null) => return,
            (Value::Null, _) => return self.diff(path, want, got, "expected null"),
            (_, Value::Null) => return self.diff(path, want, got, "got null"),
            _ => {}
        }
        let number = serde_json::json!({"type": "number"});
        match node["type"].as_str() {
            Some("number") => self.number(want, got, cmp, path),
            Some("point") => self.sequence(want, got, &[&number; 2], cmp, path),
            Some("vec3") => self.sequence(want, got, &[&number; 3], cmp, path),
            Some("array") if want.is_array() => {
                let n = want.as_array().unwrap().len();
                let n = node["length"].as_u64().map_or(n, |declared| declared as usize);
                self.sequence(want, got, &vec![&node["items"]; n], cmp, path)
            }
            Some("object") if want.is_object() => {
                let Some(got) = got.as_object() else {
                    return self.diff(path, want, got, "expected an object");
                };
                // The subset rule: only the keys `want` gives.
                for (key, w) in want.as_object().unwrap() {
                    match got.get(key) {
                        None => self.diff(&field(path, key), w, &Value::Null, "missing field"),
                        Some(g) => self.node(w, g, &node["fields"][key], cmp, &field(path, key)),
                    }
                }
            }
            Some("int") => match (as_integer(want), as_integer(got)) {
                (Some(w), Some(g)) if w == g => {}
                (_, Some(_)) => self.diff(path, want, got, "integers differ"),
                _ => self.diff(path, want, got, "expected an integer"),
            },
            _ => self.plain(want, got, cmp, path),
        }
    }

    fn number(&mut self, want: &Value, got: &Value, cmp: &str, path: &str) {
        match (as_double(want), as_double(got)) {
            (Some(w), Some(g)) => {
                if let Err(why) = check_double(w, g, cmp) {
                    let ulps = if w.is_finite() && g.is_finite() {
                        format!(", {} ulps", ulp_distance(w, g))
                    } else {
                        String::new()
                    };
                    self.diff(path, want, got, &format!("{cmp}: {why}{ulps}"));
                }
            }
            _ => self.diff(path, want, got, "expected a number"),
        }
    }

    fn sequence(&mut self, want: &Value, got: &Value, items: &[&Value], cmp: &str, path: &str) {
        match (want.as_array(), got.as_array()) {
            (Some(w), Some(g)) if w.len() == g.len() && w.len() == items.len() => {
                for (i, ((w, g), item)) in w.iter().zip(g).zip(items).enumerate() {
                    self.node(w, g, item, cmp, &format!("{path}[{i}]"));
                }
            }
            _ => self.diff(path, want, got, "array lengths differ"),
        }
    }

    /// Values with no finer rule: JSON equality, doubles by the comparator.
    fn plain(&mut self, want: &Value, got: &Value, cmp: &str, path: &str) {
        match (want, got) {
            (Value::Object(w), Value::Object(g)) => {
                for (key, wv) in w {
                    match g.get(key) {
                        None => self.diff(&field(path, key), wv, &Value::Null, "missing field"),
                        Some(gv) => self.plain(wv, gv, cmp, &field(path, key)),
                    }
                }
            }
            (Value::Array(w), Value::Array(g)) => {
                if w.len() != g.len() {
                    return self.diff(path, want, got, "array lengths differ");
                }
                for (i, (wv, gv)) in w.iter().zip(g).enumerate() {
                    self.plain(wv, gv, cmp, &format!("{path}[{i}]"));
                }
            }
            _ if is_float_token(want) || is_float_token(got) => self.number(want, got, cmp, path),
            // Two integer tokens: equal as integers (`-0` is 0).
            (Value::Number(_), Value::Number(_)) if as_integer(want) != as_integer(got) => {
                self.diff(path, want, got, "values differ")
            }
            (Value::Number(_), Value::Number(_)) => {}
            _ if want != got => self.diff(path, want, got, "values differ"),
            _ => {}
        }
    }
}

/// The differences of `got` from `want` under the catalogue's comparators at `level`
/// ("strict" or "tolerant"); `default` is the catalogue's default comparator for that level.
pub fn compare(
    want: &Value,
    got: &Value,
    result: &Value,
    default: &str,
    level: &str,
) -> Vec<String> {
    let mut w = Walker { diffs: Vec::new(), level };
    w.node(want, got, result, default, "");
    w.diffs
}
