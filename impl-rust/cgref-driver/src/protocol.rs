//! Protocol v1 (spec/protocol.md): JSON Lines on stdin/stdout, one reply per call, in
//! request order, flushed at once so that a pipelining runner never waits.

use crate::wire::{self, OpTable};
use serde_json::{json, Value};
use std::io::{self, BufRead, Write};

pub const PROTOCOL: u64 = 1;
pub const NAME: &str = "cgref-rust";
pub const LANGUAGE: &str = "rust";
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// The reply to the runner's `hello`: who we are and every op we answer, sorted.
pub fn hello(table: &OpTable) -> Value {
    let ops: Vec<&str> = table.keys().copied().collect();
    json!({"type": "hello", "protocol": PROTOCOL, "name": NAME, "language": LANGUAGE,
           "version": VERSION, "ops": ops})
}

/// The reply to one `call`: `result`, `error` or `unsupported`, echoing its `id`.
pub fn answer(table: &OpTable, msg: &Value) -> Value {
    let id = msg.get("id").cloned().unwrap_or(Value::Null);
    let op = msg.get("op").and_then(Value::as_str).unwrap_or("");
    let args = msg.get("args").unwrap_or(&Value::Null);
    match wire::call(table, op, args) {
        None => json!({"type": "unsupported", "id": id}),
        Some(Ok(value)) => json!({"type": "result", "id": id, "value": value}),
        Some(Err(e)) => {
            let mut reply = json!({"type": "error", "id": id, "code": e.code.as_str(),
                                   "message": e.message});
            if let Some(detail) = e.detail {
                reply["detail"] = Value::from(detail);
            }
            reply
        }
    }
}

/// Answer `input` line by line until `bye` or end of input. Blank lines and messages of
/// other types are skipped; a line that is not JSON ends the session with an error.
/// Panics are bugs and are not caught: the runner reports the crash.
pub fn serve(input: impl BufRead, mut output: impl Write, table: &OpTable) -> io::Result<()> {
    for line in input.lines() {
        let line = line?;
        if line.trim().is_empty() {
            continue;
        }
        let msg: Value = serde_json::from_str(&line)
            .map_err(|e| io::Error::new(io::ErrorKind::InvalidData, format!("not JSON: {e}")))?;
        let reply = match msg.get("type").and_then(Value::as_str) {
            Some("hello") => hello(table),
            Some("call") => answer(table, &msg),
            Some("bye") => break,
            _ => continue,
        };
        serde_json::to_writer(&mut output, &reply)?;
        output.write_all(b"\n")?;
        output.flush()?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wire::op_table;

    fn session(input: &str) -> Vec<Value> {
        let mut out = Vec::new();
        serve(input.as_bytes(), &mut out, &op_table()).unwrap();
        String::from_utf8(out).unwrap().lines().map(|l| serde_json::from_str(l).unwrap()).collect()
    }

    #[test]
    fn hello_lists_the_sorted_ops() {
        let replies = session("{\"type\":\"hello\",\"protocol\":1}\n");
        let ops: Vec<&str> =
            replies[0]["ops"].as_array().unwrap().iter().map(|v| v.as_str().unwrap()).collect();
        let mut sorted = ops.clone();
        sorted.sort();
        assert_eq!(ops, sorted);
        assert!(ops.contains(&"clip.liang_barsky") && ops.len() == op_table().len());
        assert_eq!(replies[0]["name"], "cgref-rust");
        assert_eq!(replies[0]["version"], "0.1.0");
    }

    #[test]
    fn one_reply_per_call_in_order() {
        let input = concat!(
            "{\"type\":\"hello\",\"protocol\":1}\n",
            "\n",
            "{\"type\":\"call\",\"id\":1,\"op\":\"clip.outcode\",\"args\":{\"point\":[-1,11],\"window\":{\"xmin\":0,\"ymin\":0,\"xmax\":10,\"ymax\":10}}}\n",
            "{\"type\":\"call\",\"id\":2,\"op\":\"clip.nope\",\"args\":{}}\n",
            "{\"type\":\"call\",\"id\":3,\"op\":\"clip.lb_rule\",\"args\":{\"p\":\"NaN\",\"q\":1}}\n",
            "{\"type\":\"call\",\"id\":4,\"op\":\"clip.lb_rule\"}\n",
            "{\"type\":\"call\",\"id\":5,\"op\":\"clip.lb_rule\",\"args\":{\"p\":-1,\"q\":0}}\n",
            "{\"type\":\"bye\"}\n",
            "{\"type\":\"call\",\"id\":6,\"op\":\"clip.lb_rule\",\"args\":{\"p\":1,\"q\":0}}\n",
        );
        let r = session(input);
        assert_eq!(r.len(), 6);
        assert_eq!(r[1], json!({"type": "result", "id": 1, "value": 9}));
        assert_eq!(r[2], json!({"type": "unsupported", "id": 2}));
        assert_eq!(
            (r[3]["type"].as_str(), r[3]["code"].as_str()),
            (Some("error"), Some("invalid_argument"))
        );
        assert_eq!(r[4]["code"], "invalid_argument");
        // t = 0/-1 = -0.0 keeps its sign on the wire.
        assert_eq!(r[5]["value"]["t"].to_string(), "-0.0");
    }
}
