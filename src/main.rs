//! `jumpcalc` binary: see `cli::USAGE`. Exit code 0 on success, 2 on bad
//! input (one message on stderr), never a panic.

mod cli;

fn main() {
    let argv: Vec<String> = std::env::args().skip(1).collect();
    match cli::run(&argv) {
        Ok(out) => {
            use std::io::Write;
            let mut so = std::io::stdout().lock();
            let _ = so.write_all(out.as_bytes());
        }
        Err(e) => {
            eprintln!("jumpcalc: {}: {e}", e.kind());
            std::process::exit(2);
        }
    }
}
