//! The cgspec protocol driver (spec/protocol.md). Do not edit: your code goes in ops.rs.
//!
//! Reads one JSON message per line on stdin and answers on stdout, one line each, flushed.
//! Arguments are decoded into the spec's types here (a missing or mistyped argument, or an
//! unknown enum value, is answered invalid_argument before your function is called). Print
//! debugging output with eprintln!: stdout is the protocol. A panic ends the program; the
//! runner reports it as a crash of that vector.
//!
//! While an op's function still returns Error::Unsupported (the stub), the arguments the driver
//! would reject are answered unsupported too, so an op you have not written scores nothing: the
//! driver finds out by calling the function once with placeholder arguments.

mod cgtypes;
mod ops;

use cgtypes::{json, Error, Image, Value, Window};
use std::collections::HashMap;
use std::io::{self, BufRead, Write};

type Bad = String;

fn number(v: &Value, where_: &str) -> Result<f64, Bad> {
    match v {
        Value::Number(n) => n.as_f64().ok_or_else(|| format!("{where_}: expected a number")),
        Value::String(s) if s == "NaN" => Ok(f64::NAN),
        Value::String(s) if s == "Infinity" => Ok(f64::INFINITY),
        Value::String(s) if s == "-Infinity" => Ok(f64::NEG_INFINITY),
        _ => Err(format!("{where_}: expected a number")),
    }
}

fn integer(v: &Value, where_: &str) -> Result<i64, Bad> {
    match v {
        Value::Number(n) if n.is_i64() => Ok(n.as_i64().unwrap()),
        _ => Err(format!("{where_}: expected an integer")),
    }
}

fn arg<'a>(a: &'a Value, name: &str) -> Result<&'a Value, Bad> {
    a.get(name).ok_or_else(|| format!("missing argument {name}"))
}

fn as_number(a: &Value, n: &str) -> Result<f64, Bad> {
    number(arg(a, n)?, n)
}
fn as_int(a: &Value, n: &str) -> Result<i64, Bad> {
    integer(arg(a, n)?, n)
}
#[allow(dead_code)]
fn as_bool(a: &Value, n: &str) -> Result<bool, Bad> {
    arg(a, n)?.as_bool().ok_or_else(|| format!("{n}: expected true or false"))
}
#[allow(dead_code)]
fn as_string(a: &Value, n: &str, allowed: &[&str]) -> Result<String, Bad> {
    let s = arg(a, n)?.as_str().ok_or_else(|| format!("{n}: expected a string"))?;
    if !allowed.is_empty() && !allowed.contains(&s) {
        return Err(format!("{n}: unknown value {s}"));
    }
    Ok(s.to_string())
}
fn as_numbers<const N: usize>(a: &Value, n: &str) -> Result<[f64; N], Bad> {
    let v = arg(a, n)?.as_array().filter(|v| v.len() == N).ok_or_else(|| format!("{n}: expected {N} numbers"))?;
    let mut out = [0.0; N];
    for i in 0..N {
        out[i] = number(&v[i], &format!("{n}[{i}]"))?;
    }
    Ok(out)
}
#[allow(dead_code)]
fn as_point(a: &Value, n: &str) -> Result<[f64; 2], Bad> {
    as_numbers::<2>(a, n)
}
#[allow(dead_code)]
fn as_vec3(a: &Value, n: &str) -> Result<[f64; 3], Bad> {
    as_numbers::<3>(a, n)
}
#[allow(dead_code)]
fn as_window(a: &Value, n: &str) -> Result<Window, Bad> {
    let v = arg(a, n)?;
    if !v.is_object() {
        return Err(format!("{n}: expected an object xmin, ymin, xmax, ymax"));
    }
    Ok(Window { xmin: as_number(v, "xmin")?, ymin: as_number(v, "ymin")?, xmax: as_number(v, "xmax")?,
                ymax: as_number(v, "ymax")? })
}
#[allow(dead_code)]
fn as_image(a: &Value, n: &str) -> Result<Image, Bad> {
    let v = arg(a, n)?;
    if !v.is_object() {
        return Err(format!("{n}: expected an image object"));
    }
    let px = arg(v, "pixels")?.as_array().ok_or_else(|| format!("{n}.pixels: expected an array of integers"))?;
    let mut pixels = Vec::with_capacity(px.len());
    for p in px {
        pixels.push(integer(p, &format!("{n}.pixels"))?);
    }
    Ok(Image { width: as_int(v, "width")?, height: as_int(v, "height")?, channels: as_int(v, "channels")?,
               maxval: as_int(v, "maxval")?, pixels })
}
#[allow(dead_code)]
fn as_object(a: &Value, n: &str) -> Result<Value, Bad> {
    let v = arg(a, n)?;
    if !v.is_object() {
        return Err(format!("{n}: expected an object"));
    }
    Ok(v.clone())
}
#[allow(dead_code)]
fn as_json(a: &Value, n: &str) -> Result<Value, Bad> {
    Ok(arg(a, n)?.clone())
}

// generated from the op catalogue @@CATALOGUE_VERSION@@
const OPS: &[&str] = &[
@@OPS_LIST@@
];

enum Outcome {
    Bad(Bad),
    Done(Result<Value, Error>),
}

fn dispatch(op: &str, a: &Value) -> Outcome {
    let run = || -> Result<Result<Value, Error>, Bad> {
        Ok(match op {
@@DISPATCH@@
            _ => Err(Error::unsupported(op)),
        })
    };
    match run() {
        Ok(r) => Outcome::Done(r),
        Err(b) => Outcome::Bad(b),
    }
}

fn probe(op: &str) -> Result<Value, Error> {
    match op {
@@PROBE@@
        _ => Err(Error::unsupported(op)),
    }
}

fn is_stub(op: &str, known: &mut HashMap<String, bool>) -> bool {
    if let Some(&s) = known.get(op) {
        return s;
    }
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let stub = matches!(std::panic::catch_unwind(|| probe(op)), Ok(Err(Error::Unsupported(_))));
    std::panic::set_hook(hook);
    known.insert(op.to_string(), stub);
    stub
}

fn main() {
    let mut known: HashMap<String, bool> = HashMap::new();
    let stdin = io::stdin();
    let stdout = io::stdout();
    let mut out = stdout.lock();
    for line in stdin.lock().lines() {
        let line = line.expect("stdin");
        let msg: Value = serde_json::from_str(&line).expect("a JSON message");
        let reply = match msg.get("type").and_then(Value::as_str) {
            Some("hello") => json!({"type": "hello", "protocol": 1, "name": "student", "language": "rust",
                                    "version": "0.1.0", "ops": OPS}),
            Some("call") => {
                let id = msg["id"].clone();
                let op = msg["op"].as_str().unwrap_or("");
                let args = &msg["args"];
                if !args.is_object() {
                    json!({"type": "error", "id": id, "code": "invalid_argument", "message": "args is not an object"})
                } else {
                    match dispatch(op, args) {
                        Outcome::Bad(_) if is_stub(op, &mut known) => json!({"type": "unsupported", "id": id}),
                        Outcome::Bad(why) => json!({"type": "error", "id": id, "code": "invalid_argument", "message": why}),
                        Outcome::Done(Ok(value)) => json!({"type": "result", "id": id, "value": value}),
                        Outcome::Done(Err(Error::Unsupported(_))) => json!({"type": "unsupported", "id": id}),
                        Outcome::Done(Err(Error::Spec { code, message, detail })) => {
                            let mut r = json!({"type": "error", "id": id, "code": code, "message": message});
                            if let Some(d) = detail {
                                r["detail"] = json!(d);
                            }
                            r
                        }
                    }
                }
            }
            Some("bye") => return,
            _ => continue,
        };
        writeln!(out, "{}", reply).expect("stdout");
        out.flush().expect("stdout");
    }
}
