//! A short, deterministic smoke run of every cargo-fuzz target on stable Rust,
//! without cargo-fuzz or libFuzzer: each target's body (the same file the
//! libFuzzer target includes, `fuzz/fuzz_targets/bodies/`) gets its committed
//! seeds and a few thousand mutations of them (bit flips, interesting bytes,
//! truncations, deletions, duplications, splices, dictionary tokens) from a
//! fixed xorshift generator. A panic fails the test; the input is printed and
//! written to `target/tmp/fuzz-smoke/`. Not coverage-guided: it catches
//! regressions near the seeds, while `scripts/fuzz.sh` does the real search.
//!
//! `FUZZ_SMOKE_SCALE=N` multiplies the number of mutations (default 1).

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
use std::time::Instant;

use jumpcalc::workspace::Workspace;

#[path = "../fuzz/fuzz_targets/bodies/aircraft_json.rs"]
mod aircraft_json;
#[path = "../fuzz/fuzz_targets/bodies/common.rs"]
mod common;
#[path = "../fuzz/fuzz_targets/bodies/csv_import.rs"]
mod csv_import;
#[path = "../fuzz/fuzz_targets/bodies/daveml.rs"]
mod daveml;
#[path = "../fuzz/fuzz_targets/bodies/pss_const_model.rs"]
mod pss_const_model;
#[path = "../fuzz/fuzz_targets/bodies/pss_preset.rs"]
mod pss_preset;
#[path = "../fuzz/fuzz_targets/bodies/schedule.rs"]
mod schedule;
#[path = "../fuzz/fuzz_targets/bodies/workspace.rs"]
mod workspace;

/// xorshift64 (Marsaglia): tiny, deterministic, good enough to pick mutations.
struct Rng(u64);

impl Rng {
    fn new(name: &str) -> Rng {
        // FNV-1a of the target name: a different, fixed stream per target.
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for b in name.bytes() {
            h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
        }
        Rng(h | 1)
    }
    fn next(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        self.0 = x;
        x
    }
    /// Uniform-ish in 0..n (n > 0).
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// Bytes that often break parsers and decoders.
const INTERESTING: &[u8] = &[
    0, 1, 0x7f, 0x80, 0xff, b'"', b'\\', b'{', b'}', b'[', b']', b':', b',', b';', b'=', b'&',
    b'%', b'-', b'.', b'e', b'0', b'9', b'\n', b' ',
];

/// Inputs above this are cut (the targets' own limits are far larger; long
/// inputs only cost time here).
const MAX_LEN: usize = 64 * 1024;

fn mutate(rng: &mut Rng, base: &[u8], pool: &[Vec<u8>], dict: &[&[u8]]) -> Vec<u8> {
    let mut v = base.to_vec();
    for _ in 0..1 + rng.below(4) {
        let n = v.len();
        match rng.below(8) {
            0 if n > 0 => {
                let i = rng.below(n);
                v[i] ^= 1 << rng.below(8);
            }
            1 if n > 0 => {
                let i = rng.below(n);
                v[i] = INTERESTING[rng.below(INTERESTING.len())];
            }
            2 => v.truncate(rng.below(n + 1)),
            3 if n > 0 => {
                let i = rng.below(n);
                let j = (i + 1 + rng.below(16)).min(n);
                v.drain(i..j);
            }
            4 if n > 0 => {
                let i = rng.below(n);
                let j = (i + 1 + rng.below(64)).min(n);
                let chunk = v[i..j].to_vec();
                let at = rng.below(n + 1);
                v.splice(at..at, chunk);
            }
            5 if !pool.is_empty() => {
                let other = &pool[rng.below(pool.len())];
                let i = rng.below(n + 1);
                let j = rng.below(other.len() + 1);
                v.truncate(i);
                v.extend_from_slice(&other[j..]);
            }
            6 if !dict.is_empty() => {
                let t = dict[rng.below(dict.len())];
                let at = rng.below(n + 1);
                v.splice(at..at, t.iter().copied());
            }
            _ => {
                let at = rng.below(n + 1);
                let k = 1 + rng.below(8);
                let bytes: Vec<u8> = (0..k).map(|_| rng.next() as u8).collect();
                v.splice(at..at, bytes);
            }
        }
    }
    v.truncate(MAX_LEN);
    v
}

/// Committed seeds of a target (empty when it has none).
fn seeds(target: &str) -> Vec<Vec<u8>> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/seeds")
        .join(target);
    let mut out: Vec<(String, Vec<u8>)> = match std::fs::read_dir(&dir) {
        Ok(rd) => rd
            .filter_map(|e| e.ok())
            .filter(|e| e.path().is_file())
            .filter_map(|e| {
                let name = e.file_name().to_string_lossy().into_owned();
                std::fs::read(e.path()).ok().map(|b| (name, b))
            })
            .collect(),
        Err(_) => Vec::new(),
    };
    out.sort(); // read_dir order is not deterministic
    out.into_iter().map(|(_, b)| b).collect()
}

fn scale() -> usize {
    std::env::var("FUZZ_SMOKE_SCALE")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1)
}

/// Feed `run` the seeds, `extra` base inputs, then `mutations` mutants; panic
/// (failing the test) with the input on the first panic of the body.
/// `accepts` tells whether the parser under test took an input: the count is
/// printed and must not be zero (else the code after parsing never ran).
fn smoke(
    target: &str,
    run: fn(&[u8]),
    accepts: Option<fn(&[u8]) -> bool>,
    extra: &[Vec<u8>],
    dict: &[&[u8]],
    mutations: usize,
) {
    let mut pool = seeds(target);
    pool.extend(extra.iter().cloned());
    pool.push(Vec::new());
    let mut rng = Rng::new(target);
    let start = Instant::now();
    let total = pool.len() + mutations * scale();
    let mut accepted = 0usize;
    for k in 0..total {
        let input = if k < pool.len() {
            pool[k].clone()
        } else {
            let base = &pool[rng.below(pool.len())];
            mutate(&mut rng, base, &pool, dict)
        };
        if catch_unwind(AssertUnwindSafe(|| run(&input))).is_err() {
            let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("fuzz-smoke");
            let file = dir.join(format!("{target}-{k}"));
            let saved = std::fs::create_dir_all(&dir)
                .and_then(|_| std::fs::write(&file, &input))
                .map(|_| file.display().to_string())
                .unwrap_or_else(|e| format!("(not saved: {e})"));
            let shown = String::from_utf8_lossy(&input[..input.len().min(2000)]).into_owned();
            panic!(
                "{target}: input {k} of {total} panicked ({} bytes, saved to {saved}; \
                 reproduce with `cargo fuzz run {target} {saved}` in fuzz/):\n{shown:?}",
                input.len()
            );
        }
        if accepts.is_some_and(|f| f(&input)) {
            accepted += 1;
        }
    }
    let took = start.elapsed().as_secs_f64();
    match accepts {
        Some(_) => {
            eprintln!(
                "fuzz smoke {target}: {total} executions ({} seeds), {accepted} accepted, {took:.2} s",
                pool.len()
            );
            assert!(accepted > 0, "{target}: no input was accepted");
        }
        None => eprintln!(
            "fuzz smoke {target}: {total} executions ({} seeds), {took:.2} s",
            pool.len()
        ),
    }
}

fn text(data: &[u8]) -> std::borrow::Cow<'_, str> {
    String::from_utf8_lossy(data)
}

/// Random byte strings for the targets that decode bytes into numbers.
fn random_inputs(name: &str, count: usize, len: usize) -> Vec<Vec<u8>> {
    let mut rng = Rng::new(name);
    (0..count)
        .map(|_| (0..len).map(|_| rng.next() as u8).collect())
        .collect()
}

/// f64 bit patterns (little-endian) that the decoders must survive.
const F64_TOKENS: &[&[u8]] = &[
    &[0, 0, 0, 0, 0, 0, 0xf8, 0x7f], // NaN
    &[0, 0, 0, 0, 0, 0, 0xf0, 0x7f], // +inf
    &[0, 0, 0, 0, 0, 0, 0, 0x80],    // -0.0
    &[1, 0, 0, 0, 0, 0, 0, 0],       // smallest subnormal
    &[0xff; 8],
    &[0; 8],
];

#[test]
fn aircraft_json() {
    let dict: &[&[u8]] = &[
        b"\"alpha_deg\"",
        b"\"table\"",
        b"\"pchip\"",
        b"\"constant\"",
        b"1e308",
        b"-0",
        b"1e-320",
        b"NaN",
        b"null",
        b"true",
        b"[]",
        b"{}",
        b"\\u0000",
        b"\"\":",
    ];
    smoke(
        "aircraft_json",
        aircraft_json::run,
        Some(|d| jumpcalc::parse_aircraft(&text(d)).is_ok()),
        &[],
        dict,
        5000,
    );
}

#[test]
fn csv_import() {
    let dict: &[&[u8]] = &[
        b",",
        b"\n",
        b"\r\n",
        b"#",
        b"NaN",
        b"1e999",
        b"-",
        b"\"\"",
        b"alpha_deg",
        b",,,",
    ];
    smoke(
        "csv_import",
        csv_import::run,
        Some(|d| {
            let meta = jumpcalc::aircraft::CsvMeta::from_json(include_str!(
                "fixtures/aircraft/paper-fighter.meta.json"
            ));
            meta.is_ok_and(|m| jumpcalc::aircraft::parse_coefficient_csv(&text(d), &m).is_ok())
        }),
        &[],
        dict,
        5000,
    );
}

#[test]
fn schedule() {
    let dict: &[&[u8]] = &[
        b";", b":", b"=", b"..", b"@", b",", b"da", b"de", b"dr", b"1e308", b"-1", b"nan", b"inf",
        b"0", b"90", b"1e-320",
    ];
    smoke(
        "schedule",
        schedule::run,
        Some(|d| jumpcalc::sim::Schedule::parse(&text(d)).is_ok()),
        &[],
        dict,
        20_000,
    );
}

#[test]
fn workspace() {
    let dict: &[&[u8]] = &[
        b"&",
        b"=",
        b"%",
        b"%zz",
        b"%C3%A9",
        b"%3D",
        b"+",
        b"?",
        b"sr=",
        b"acz=",
        b"acn=",
        b"ss=",
        b"e1=",
        b"embed=1",
        b"de=1e400",
        b"NaN",
        b":",
        b"\"kind\": \"packed\"",
        b"\"inline\"",
        b"\"version\": 2",
        b"1e-300",
        b"-0",
        b"null",
        b"{}",
        b"\"\\u0000\"",
        b",",
    ];
    smoke(
        "workspace",
        workspace::run,
        Some(|d| {
            let t = text(d);
            Workspace::from_json(&t).is_ok() || Workspace::from_query(&t).is_ok()
        }),
        &[],
        dict,
        10_000,
    );
}

#[test]
fn pss_preset() {
    // Each execution is a full PSS search (tens of ms in debug): few of them.
    let extra = random_inputs("pss_preset", 4, 48);
    smoke("pss_preset", pss_preset::run, None, &extra, F64_TOKENS, 100);
    solver_reached("pss_preset", &pss_preset::REACHED, 20);
}

/// The inputs that reached the solver and the PSS whose residuals were
/// checked, printed; at least `min` inputs must reach it (else the target
/// tests only the option decoders).
fn solver_reached(target: &str, reached: &std::sync::atomic::AtomicUsize, min: usize) {
    use std::sync::atomic::Ordering;
    let n = reached.load(Ordering::Relaxed);
    eprintln!(
        "fuzz smoke {target}: {n} inputs reached find_all; {} PSS residuals checked (all solver targets so far)",
        common::CHECKED.load(Ordering::Relaxed)
    );
    assert!(n >= min, "{target}: only {n} inputs reached find_all");
}

#[test]
fn pss_const_model() {
    let extra = random_inputs("pss_const_model", 4, 300);
    smoke(
        "pss_const_model",
        pss_const_model::run,
        None,
        &extra,
        F64_TOKENS,
        100,
    );
    solver_reached("pss_const_model", &pss_const_model::REACHED, 20);
}

#[test]
fn daveml() {
    let dict: &[&[u8]] = &[
        b"<apply>",
        b"</apply>",
        b"<ci>alpha</ci>",
        b"<cn>0</cn>",
        b"<piecewise>",
        b"<divide/>",
        b"<quotient/>",
        b"&lol;",
        b"<!DOCTYPE DAVEfunc [<!ENTITY lol \"x\">]>",
        b"<dataPoint>1 2 3</dataPoint>",
        b"extrapolate=\"both\"",
        b"interpolate=\"floor\"",
        b"interpolate=\"discrete\"",
        b"interpolate=\"cubicSpline\"",
        b"interpolate=\"quadraticSpline\"",
        b"<dataPoint>1 2 3 4</dataPoint>",
        b"<dataPoint>0 0 0 1</dataPoint>",
        b"<independentVarRef varID=\"x\"/>",
        b"1e308",
        b"NaN",
    ];
    smoke(
        "daveml",
        daveml::run,
        Some(|d| jumpcalc::daveml::DaveModel::parse(&text(d)).is_ok()),
        &[],
        dict,
        1500,
    );
}
