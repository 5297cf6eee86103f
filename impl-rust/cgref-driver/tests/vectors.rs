//! The shared vectors (spec/cases.md), run in-process through the wire layer and compared
//! at the strict level with the comparators the catalogue declares
//! (spec/numerics.md#comparators). The comparators are this language's own copy of the
//! runner's `runner/cgspec/compare.py` (as `impl-cpp/tests/compare.cpp` is C++'s), since
//! the vectors are checked in-process; all three pass the shared comparator vectors of
//! `spec/comparators.json`.
//!
//! Every `*.json` under the repo's `cases/` is loaded, or under `$CGSPEC_CASES` (a folder
//! or one file) when set. Cases of ops this implementation does not have are skipped and
//! counted.

use cgref_driver::wire::{self, OpTable};
use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};
use std::io::Write;
use std::panic::{self, AssertUnwindSafe};
use std::path::{Path, PathBuf};

const LEVEL: &str = "strict";

fn repo_root() -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    root.canonicalize().unwrap_or(root)
}

fn read_json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Every `*.json` file under `path` (or `path` itself), in a stable order.
fn json_files(path: &Path, out: &mut Vec<PathBuf>) {
    if path.is_file() {
        out.push(path.to_path_buf());
        return;
    }
    let Ok(entries) = std::fs::read_dir(path) else { return };
    let mut entries: Vec<PathBuf> = entries.map(|e| e.unwrap().path()).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            json_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "json") {
            out.push(p);
        }
    }
}

/// The catalogue: op name -> result type node, and the default strict comparator.
struct Catalogue {
    results: BTreeMap<String, Value>,
    default: String,
}

fn load_catalogue() -> Catalogue {
    let spec = repo_root().join("spec");
    let root = read_json(&spec.join("ops.json"));
    let default =
        root["defaults"]["compare"][LEVEL].as_str().expect("defaults.compare.strict").to_owned();
    let mut files = Vec::new();
    json_files(&spec.join("ops"), &mut files);
    let mut results = BTreeMap::new();
    for f in files {
        let area = read_json(&f);
        for (name, op) in area["ops"].as_object().expect("ops") {
            results.insert(name.clone(), op["result"].clone());
        }
    }
    Catalogue { results, default }
}

// ---- comparators (spec/numerics.md#comparators) ----

/// A JSON number (or non-finite string) as a double.
fn as_double(v: &Value) -> Option<f64> {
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
fn as_integer(v: &Value) -> Option<i128> {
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

fn ulp_distance(a: f64, b: f64) -> u64 {
    (ordinal(a) as i128 - ordinal(b) as i128).unsigned_abs() as u64
}

/// `Ok` if `got` passes `comparator` against `want`, else why not.
fn check_double(want: f64, got: f64, comparator: &str) -> Result<(), String> {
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
    level: &'a str,
    diffs: Vec<String>,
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

/// The differences of `got` from `want` under the comparators of `level`; `default` is
/// the comparator of a field that declares none.
fn compare(want: &Value, got: &Value, result: &Value, level: &str, default: &str) -> Vec<String> {
    let mut w = Walker { level, diffs: Vec::new() };
    w.node(want, got, result, default, "");
    w.diffs
}

// ---- running the vectors ----

#[derive(Default)]
struct Tally {
    files: usize,
    checked: usize,
    skipped: BTreeMap<String, usize>,
    failures: Vec<String>,
}

/// One case: `None` if it passes, else what went wrong.
fn run_case(table: &OpTable, cat: &Catalogue, op: &str, case: &Value) -> Option<String> {
    let args = &case["args"];
    let outcome = panic::catch_unwind(AssertUnwindSafe(|| wire::call(table, op, args).unwrap()));
    let outcome = match outcome {
        Ok(o) => o,
        Err(_) => return Some("panicked".into()),
    };
    // Through text and back, as the driver's replies travel.
    let outcome = outcome
        .map(|v| serde_json::from_str::<Value>(&serde_json::to_string(&v).unwrap()).unwrap());
    if let Some(code) = case.get("expect_error") {
        let code = code.as_str().unwrap_or("?");
        return match outcome {
            Ok(v) => Some(format!("expected error {code}, got result {v}")),
            Err(e) if e.code.as_str() != code => {
                Some(format!("expected error {code}, got {} ({})", e.code, e.message))
            }
            Err(e) => match case.get("expect_detail") {
                Some(d) if e.detail.as_deref() != d.as_str() => {
                    Some(format!("expected detail {d}, got {:?}", e.detail))
                }
                _ => None,
            },
        };
    }
    let Some(want) = case.get("expect") else {
        return Some("case has neither expect nor expect_error".into());
    };
    match outcome {
        Err(e) => Some(format!("expected {want}, got error {} ({})", e.code, e.message)),
        Ok(got) => {
            let null = Value::Null;
            let result = cat.results.get(op).unwrap_or(&null);
            let diffs = compare(want, &got, result, LEVEL, &cat.default);
            (!diffs.is_empty()).then(|| {
                format!("expected {want}\n    got      {got}\n    {}", diffs.join("\n    "))
            })
        }
    }
}

fn run_file(path: &Path, table: &OpTable, cat: &Catalogue, tally: &mut Tally) {
    let file = read_json(path);
    let op = file["op"].as_str().unwrap_or_else(|| panic!("{}: no op", path.display()));
    let cases = file["cases"].as_array().unwrap_or_else(|| panic!("{}: no cases", path.display()));
    tally.files += 1;
    if !table.contains_key(op) {
        *tally.skipped.entry(op.to_owned()).or_default() += cases.len();
        return;
    }
    for case in cases {
        tally.checked += 1;
        if let Some(why) = run_case(table, cat, op, case) {
            let id = case["id"].as_str().unwrap_or("?");
            tally.failures.push(format!("{id} ({op}, {}): {why}", path.display()));
        }
    }
}

#[test]
fn shared_vectors_pass_at_the_strict_level() {
    let cases =
        std::env::var_os("CGSPEC_CASES").map_or_else(|| repo_root().join("cases"), PathBuf::from);
    let (table, cat) = (wire::op_table(), load_catalogue());
    let mut files = Vec::new();
    json_files(&cases, &mut files);
    assert!(
        !files.is_empty(),
        "no vector files under {} (set CGSPEC_CASES to choose)",
        cases.display()
    );

    let mut tally = Tally::default();
    for f in &files {
        run_file(f, &table, &cat, &mut tally);
    }
    let skipped: usize = tally.skipped.values().sum();
    // Straight to stderr, past the test harness's capture, so the counts always show.
    let mut err = std::io::stderr();
    writeln!(
        err,
        "vectors: {} files under {}, {} cases checked, {} failed, {} skipped{}",
        tally.files,
        cases.display(),
        tally.checked,
        tally.failures.len(),
        skipped,
        if skipped == 0 {
            String::new()
        } else {
            let ops: Vec<String> =
                tally.skipped.iter().map(|(op, n)| format!("{op} {n}")).collect();
            format!(" (ops not implemented: {})", ops.join(", "))
        },
    )
    .unwrap();
    for f in &tally.failures {
        writeln!(err, "FAIL {f}").unwrap();
    }
    assert!(
        tally.failures.is_empty(),
        "{} of {} cases failed (listed above)",
        tally.failures.len(),
        tally.checked
    );
}

#[test]
fn every_op_is_in_the_catalogue() {
    let cat = load_catalogue();
    let missing: BTreeSet<_> =
        wire::op_table().keys().filter(|op| !cat.results.contains_key(**op)).copied().collect();
    assert!(missing.is_empty(), "ops not in spec/ops/*.json: {missing:?}");
}

/// spec/comparators.json: the runner's compare.py and the C++ copy pass the same file.
#[test]
fn shared_comparator_vectors() {
    let doc = read_json(&repo_root().join("spec").join("comparators.json"));
    let cases = doc["cases"].as_array().expect("cases");
    let mut wrong = Vec::new();
    for c in cases {
        let level = c["level"].as_str().expect("level");
        let default = doc["defaults"][level].as_str().expect("defaults");
        let diffs = compare(&c["want"], &c["got"], &c["type"], level, default);
        if diffs.is_empty() != c["pass"].as_bool().expect("pass") {
            wrong.push(format!("{}: {} {diffs:?}", c["id"], c["description"]));
        }
    }
    assert!(cases.len() > 50, "only {} comparator vectors", cases.len());
    assert!(wrong.is_empty(), "comparator vectors this copy gets wrong:\n{}", wrong.join("\n"));
}
