//! `check` judges like the runner: a right function passes every vector, a wrong one fails
//! exactly the vectors that need the swapped bits, with the runner's failure text.
mod common;

use cgspec_vectors::{
    check, data_dir, load_catalogue, load_vectors, number, number_json, Json, SpecError,
};

#[test]
fn right_passes_wrong_fails_with_a_diff() {
    let data = data_dir();
    let cat = load_catalogue(&data).unwrap();
    let vectors = load_vectors(&data, "clip.outcode").unwrap();
    for v in &vectors {
        assert_eq!(check(v, &common::outcode_right, &cat, "strict"), Ok(()), "{}", v.id);
    }
    let failures: Vec<String> = vectors
        .iter()
        .filter_map(|v| check(v, &common::outcode_wrong, &cat, "strict").err())
        .collect();
    assert!(!failures.is_empty() && failures.len() < vectors.len());
    let one = &failures[0];
    assert!(
        one.contains("(clip.outcode): fail") && one.contains("spec: spec/clip.md#outcode"),
        "{one}"
    );
    assert!(
        one.contains("expected: ") && one.contains("got: ") && one.contains("integers differ"),
        "{one}"
    );
}

#[test]
fn errors_compare_codes_and_a_panic_is_a_crash() {
    let data = data_dir();
    let cat = load_catalogue(&data).unwrap();
    let vectors = load_vectors(&data, "clip.outcode").unwrap();
    let err =
        vectors.iter().find(|v| v.data.get("expect_error").is_some()).expect("an error vector");
    let ok = vectors.iter().find(|v| v.data.get("expect").is_some()).unwrap();
    let degenerate =
        |_: &Json| -> Result<Json, SpecError> { Err(SpecError::new("degenerate", "no")) };
    let text = check(err, &degenerate, &cat, "strict").unwrap_err();
    assert!(text.contains("error-mismatch") && text.contains("got error degenerate"), "{text}");
    assert!(check(ok, &degenerate, &cat, "strict").is_err());
    let panics = |_: &Json| -> Result<Json, SpecError> { panic!("oops") };
    assert!(check(ok, &panics, &cat, "strict").unwrap_err().contains("crash"));
}

#[test]
fn no_vectors_for_an_unknown_op() {
    assert!(load_vectors(&data_dir(), "clip.nonexistent").is_err());
}

#[test]
fn numbers_both_ways() {
    assert!(number(&Json::from("NaN")).unwrap().is_nan());
    assert_eq!(number(&Json::from("-Infinity")).unwrap(), f64::NEG_INFINITY);
    assert!(number(&Json::from("x")).is_err());
    assert_eq!(number_json(f64::INFINITY), Json::from("Infinity"));
    assert_eq!(number_json(-0.0).to_string(), "-0.0");
}
