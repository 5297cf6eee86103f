//! The cgspec vectors as cargo tests: one [libtest-mimic] trial per vector, named by op and
//! id, calling your own function with the vector's `args` (JSON) and judging its answer with
//! the catalogue's comparators, as the runner does.
//!
//! [libtest-mimic]: https://docs.rs/libtest-mimic

#![forbid(unsafe_code)]

pub mod compare;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use libtest_mimic::{Arguments, Failed, Trial};
pub use serde_json::Value as Json;

/// An error the spec defines: `code` is invalid_argument, out_of_range, degenerate or
/// malformed (with `detail` for malformed PPM data).
#[derive(Debug, Clone, PartialEq)]
pub struct SpecError {
    pub code: String,
    pub message: String,
    pub detail: Option<String>,
}

impl SpecError {
    pub fn new(code: &str, message: &str) -> Self {
        SpecError { code: code.into(), message: message.into(), detail: None }
    }
}

/// Your function: the vector's `args` in, a JSON result or a spec error out.
pub type Op<'a> = &'a (dyn Fn(&Json) -> Result<Json, SpecError> + Sync);

/// A JSON number, or one of "NaN", "Infinity", "-Infinity", as a double; else invalid_argument.
pub fn number(v: &Json) -> Result<f64, SpecError> {
    compare::as_double(v)
        .ok_or_else(|| SpecError::new("invalid_argument", &format!("expected a number, got {v}")))
}

/// A double as JSON: non-finite values as those strings, -0.0 kept.
pub fn number_json(d: f64) -> Json {
    if d.is_nan() {
        "NaN".into()
    } else if d.is_infinite() {
        (if d > 0.0 { "Infinity" } else { "-Infinity" }).into()
    } else {
        serde_json::Number::from_f64(d).map(Json::Number).unwrap_or(Json::Null)
    }
}

/// One vector of a vector file (spec/cases.md).
#[derive(Debug, Clone)]
pub struct Vector {
    pub op: String,
    pub id: String,
    pub file: String,
    pub spec: String,
    pub data: Json,
}

/// `$CGSPEC_DATA`, else the checkout this crate is in (a folder with spec/ and cases/).
pub fn data_dir() -> PathBuf {
    std::env::var_os("CGSPEC_DATA").map(PathBuf::from).unwrap_or_else(|| {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        root.canonicalize().unwrap_or(root)
    })
}

fn read_json(path: &Path) -> Result<Json, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// Every `*.json` file under `path` (or `path` itself), in a stable order.
pub fn json_files(path: &Path, out: &mut Vec<PathBuf>) {
    if path.is_file() {
        out.push(path.to_path_buf());
        return;
    }
    let Ok(entries) = std::fs::read_dir(path) else { return };
    let mut entries: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            json_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "json") {
            out.push(p);
        }
    }
}

/// The catalogue: every op's result type node, and the default comparator per level.
pub struct Catalogue {
    pub results: BTreeMap<String, Json>,
    pub defaults: BTreeMap<String, String>,
}

pub fn load_catalogue(data: &Path) -> Result<Catalogue, String> {
    let root = read_json(&data.join("spec/ops.json"))?;
    let defaults = root["defaults"]["compare"]
        .as_object()
        .ok_or("spec/ops.json: no defaults.compare")?
        .iter()
        .map(|(k, v)| (k.clone(), v.as_str().unwrap_or("exact").to_owned()))
        .collect();
    let mut files = Vec::new();
    json_files(&data.join("spec/ops"), &mut files);
    let mut results = BTreeMap::new();
    for f in files {
        let area = read_json(&f)?;
        for (name, op) in area["ops"].as_object().into_iter().flatten() {
            results.insert(name.clone(), op["result"].clone());
        }
    }
    Ok(Catalogue { results, defaults })
}

/// Every vector of `op`, in file order.
pub fn load_vectors(data: &Path, op: &str) -> Result<Vec<Vector>, String> {
    let mut files = Vec::new();
    json_files(&data.join("cases"), &mut files);
    let mut out = Vec::new();
    for f in files {
        let doc = read_json(&f)?;
        if doc["op"].as_str() != Some(op) {
            continue;
        }
        let rel = f.strip_prefix(data).unwrap_or(&f).display().to_string();
        for c in doc["cases"].as_array().into_iter().flatten() {
            out.push(Vector {
                op: op.to_owned(),
                id: c["id"].as_str().unwrap_or("?").to_owned(),
                file: rel.clone(),
                spec: doc["spec"].as_str().unwrap_or("").to_owned(),
                data: c.clone(),
            });
        }
    }
    if out.is_empty() {
        return Err(format!("no vectors for op {op} under {}", data.join("cases").display()));
    }
    Ok(out)
}

/// Judge `f`'s answer to `v`: `Ok` if it passes, else the runner's failure text.
pub fn check(v: &Vector, f: Op, cat: &Catalogue, level: &str) -> Result<(), String> {
    let c = &v.data;
    let got = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| f(&c["args"])))
        .map_err(|_| format!("{} ({}): crash\nyour function panicked", v.id, v.op))?
        // through text and back, as a driver's reply travels
        .map(|j| serde_json::from_str::<Json>(&j.to_string()).unwrap_or(Json::Null));
    let mut diffs = Vec::new();
    let outcome = if let Some(want) = c.get("expect_error").and_then(Json::as_str) {
        match &got {
            Err(e)
                if e.code == want
                    && c.get("expect_detail")
                        .map_or(true, |d| e.detail.as_deref() == d.as_str()) =>
            {
                None
            }
            _ => Some("error-mismatch"),
        }
    } else {
        match &got {
            Err(_) => Some("error-mismatch"),
            Ok(value) => {
                let null = Json::Null;
                let node = cat.results.get(&v.op).unwrap_or(&null);
                let default = cat.defaults.get(level).map(String::as_str).unwrap_or("exact");
                diffs = compare::compare(&c["expect"], value, node, default, level);
                let alternative =
                    level == "tolerant"
                        && c["acceptable"].as_array().into_iter().flatten().any(|alt| {
                            compare::compare(alt, value, node, default, level).is_empty()
                        });
                (!diffs.is_empty() && !alternative).then_some("fail")
            }
        }
    };
    let Some(outcome) = outcome else { return Ok(()) };
    let mut s = format!("{} ({}): {outcome}\nspec: {}   file: {}\n", v.id, v.op, v.spec, v.file);
    if let Some(d) = c["description"].as_str() {
        s += &format!("description: {d}\n");
    }
    s += &format!("args: {}\n", c["args"]);
    match c.get("expect_error") {
        Some(e) => {
            s += &format!(
                "expected error: {}{}\n",
                e.as_str().unwrap_or("?"),
                c.get("expect_detail")
                    .map_or(String::new(), |d| format!(" ({})", d.as_str().unwrap_or("?")))
            )
        }
        None => s += &format!("expected: {}\n", c["expect"]),
    }
    match &got {
        Ok(value) => s += &format!("got: {value}\n"),
        Err(e) => {
            s += &format!(
                "got error {}{}: {}\n",
                e.code,
                e.detail.as_ref().map_or(String::new(), |d| format!(" ({d})")),
                e.message
            )
        }
    }
    for d in diffs {
        s += &format!("  {d}\n");
    }
    Err(s)
}

/// The trials for `ops` (op name, your function): one per vector, named `op::id`.
pub fn trials(ops: &[(&str, Op<'static>)]) -> Result<Vec<Trial>, String> {
    let data = data_dir();
    let cat = std::sync::Arc::new(load_catalogue(&data)?);
    let level = std::env::var("CGSPEC_LEVEL").unwrap_or_else(|_| "strict".into());
    let mut out = Vec::new();
    for &(op, f) in ops {
        for v in load_vectors(&data, op)? {
            let (cat, level) = (cat.clone(), level.clone());
            out.push(Trial::test(format!("{op}::{}", v.id), move || {
                check(&v, f, &cat, &level).map_err(Failed::from)
            }));
        }
    }
    Ok(out)
}

/// A `harness = false` test's main: the trials of `ops`, run by libtest-mimic (filters,
/// --list, --exact, --nocapture as with `cargo test`).
pub fn main(ops: &[(&str, Op<'static>)]) -> ! {
    let args = Arguments::from_args();
    match trials(ops) {
        Ok(t) => libtest_mimic::run(&args, t).exit(),
        Err(e) => {
            eprintln!("cgspec-vectors: {e}");
            std::process::exit(101)
        }
    }
}
