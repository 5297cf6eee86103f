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
use cgspec_vectors::json_files;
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

// ---- comparators (spec/numerics.md#comparators): the shared implementation, cgspec-vectors ----

/// The differences of `got` from `want` under the comparators of `level`; `default` is
/// the comparator of a field that declares none.
fn compare(want: &Value, got: &Value, result: &Value, level: &str, default: &str) -> Vec<String> {
    cgspec_vectors::compare::compare(want, got, result, default, level)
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
