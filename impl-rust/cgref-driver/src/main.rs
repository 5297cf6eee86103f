//! `cgref-driver`: protocol v1 on stdin/stdout (spec/protocol.md).

use std::io;
use std::process::ExitCode;

fn main() -> ExitCode {
    let table = cgref_driver::wire::op_table();
    match cgref_driver::protocol::serve(io::stdin().lock(), io::stdout().lock(), &table) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cgref-driver: {e}");
            ExitCode::FAILURE
        }
    }
}
