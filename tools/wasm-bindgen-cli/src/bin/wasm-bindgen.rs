//! `wasm-bindgen` CLI, pinned: forwards to the wasm-bindgen-cli library.
use std::{env, process};

fn main() {
    if let Err(e) = wasm_bindgen_cli::wasm_bindgen::run_cli_with_args(env::args_os()) {
        eprintln!("error: {e:?}");
        process::exit(1);
    }
}
