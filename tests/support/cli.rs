//! Running the `jumpcalc` binary from the integration tests.

/// Run `jumpcalc ARGS`: (exit code, stdout, stderr).
pub fn jumpcalc(args: &[&str]) -> (i32, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_jumpcalc"))
        .args(args)
        .output()
        .expect("run jumpcalc");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}
