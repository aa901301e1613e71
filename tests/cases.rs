//! `jumpcalc::cases`: the paper's three cases (Young, Schy & Johnson 1978, Figs. 3-9) and their
//! verdicts.
//!
//! On the default aircraft (the RECONSTRUCTED paper fighter) every verdict is pinned to what
//! tests/paper.rs and tests/sim.rs establish: the statements they assert are "agrees", the
//! ones their notes say are not met are "close" or "disagrees" (data/paper_fighter/README.md,
//! targets 2a, 3a, 3d). On the F-16 preset the evaluation completes and its JSON holds no NaN
//! (or null); a modified aircraft flips a verdict, so the checks can fail.
//!
//! `cargo test --release --test cases -- --nocapture` prints the verdict table.

use jumpcalc::cases::{self, CaseReport, CasesReport, Verdict};
use jumpcalc::Aircraft;
use std::sync::OnceLock;

fn preset(name: &str) -> Aircraft {
    jumpcalc::parse_aircraft(jumpcalc::presets::preset(name).unwrap()).unwrap()
}

/// All three cases on the default aircraft, computed once for the whole file.
fn default_report() -> &'static CasesReport {
    static R: OnceLock<CasesReport> = OnceLock::new();
    R.get_or_init(|| cases::evaluate_all(&preset("paper-fighter")).unwrap())
}

fn case<'a>(r: &'a CasesReport, id: &str) -> &'a CaseReport {
    r.cases.iter().find(|c| c.id == id).unwrap()
}

use Verdict::{Agrees as A, Close as C, Disagrees as D};

/// (case, statement, verdict on the default aircraft, why).
const EXPECTED: &[(&str, &str, Verdict, &str)] = &[
    ("one-g", "trim", A, "paper.rs: the three trims are exact"),
    (
        "one-g",
        "five-pss",
        C,
        "paper.rs: 7 PSS below da 7.45, 5 above (target 2a, not met)",
    ),
    (
        "one-g",
        "only-basic-stable",
        A,
        "paper.rs: one stable at every aileron",
    ),
    (
        "one-g",
        "no-jump",
        A,
        "paper.rs: no jump, basic stable to 30",
    ),
    ("one-g", "far-apart", A, "paper.rs: closest approach > 0.5"),
    ("one-g", "fig6-da15", A, "sim.rs: settles on the basic"),
    ("one-g", "fig6-da30", A, "sim.rs: settles on the basic"),
    (
        "one-g",
        "all-ailerons",
        A,
        "sim.rs: da 15, 30 settle (here also 5..30)",
    ),
    ("negative-g", "trim", A, "paper.rs"),
    (
        "negative-g",
        "counts",
        D,
        "paper.rs: 7 from 0 to the fold (target 3a, not met)",
    ),
    (
        "negative-g",
        "only-basic-stable",
        C,
        "paper.rs: second stable from 13.6, 6.4 deg before the fold (target 3d)",
    ),
    ("negative-g", "fold", A, "paper.rs: fold within 1.5 of 20"),
    (
        "negative-g",
        "destination",
        A,
        "paper.rs: a stable destination",
    ),
    (
        "negative-g",
        "one-stable-beyond",
        A,
        "paper.rs: one stable at positive alpha beyond",
    ),
    ("negative-g", "fig7-at-5s", A, "on the basic at 5 s"),
    (
        "negative-g",
        "fig7-jump-time",
        A,
        "sim.rs: jump after 5 s (here 11.45 s)",
    ),
    (
        "negative-g",
        "fig7-destination",
        A,
        "sim.rs: near the stable PSS within 0.4",
    ),
    ("negative-g", "fig8", A, "like sim.rs's da = 24 run"),
    (
        "negative-g",
        "threshold-constant",
        C,
        "sim.rs: no jump at 20, jump at 22 (here 21: one scan step late is close)",
    ),
    (
        "negative-g",
        "threshold-varying",
        C,
        "sim.rs: no jump at 22, jump at 24 (here 23: one scan step late)",
    ),
    ("negative-g", "threshold-order", A, "sim.rs: varying later"),
    ("positive-g", "trim", A, "paper.rs"),
    (
        "positive-g",
        "roll-reversal",
        A,
        "paper.rs: p < 0 for da > 0.25",
    ),
    ("positive-g", "fold", A, "paper.rs: fold within 1.5 of 4"),
    (
        "positive-g",
        "nothing-stable-beyond",
        A,
        "paper.rs: no stable beyond",
    ),
    (
        "positive-g",
        "fig9-da3",
        A,
        "sim.rs: da 3 follows the basic, p < 0",
    ),
    (
        "positive-g",
        "fig9-da6",
        A,
        "sim.rs: da 6 jumps, nothing stable",
    ),
    (
        "positive-g",
        "fig9-da15",
        A,
        "sim.rs: da 15 jumps, nothing stable",
    ),
    (
        "positive-g",
        "threshold-constant",
        C,
        "jump from 5 (paper about 4: one scan step late)",
    ),
    (
        "positive-g",
        "threshold-varying",
        C,
        "jump from 7 (paper about 6: one scan step late)",
    ),
    ("positive-g", "threshold-order", A, "varying later"),
    ("positive-g", "slower-varying", A, "varying jumps later"),
];

#[test]
fn every_verdict_on_the_default_aircraft_matches_what_the_paper_tests_establish() {
    let r = default_report();
    for c in &r.cases {
        println!("== {} ({:?})", c.id, c.tally);
        for s in &c.statements {
            println!("{:<10} {:<22} {}", s.verdict.name(), s.id, s.computed);
        }
        assert!(c.errors.is_empty(), "{}: {:?}", c.id, c.errors);
    }
    let mut n = 0;
    for c in &r.cases {
        for s in &c.statements {
            let e = EXPECTED
                .iter()
                .find(|e| e.0 == c.id && e.1 == s.id)
                .unwrap_or_else(|| panic!("statement {}/{} has no expected verdict", c.id, s.id));
            assert_eq!(
                s.verdict, e.2,
                "{}/{}: {} (expected because {}); {}",
                c.id, s.id, s.computed, e.3, s.detail
            );
            n += 1;
        }
    }
    assert_eq!(n, EXPECTED.len(), "an expected statement is missing");
    assert_eq!(r.tally.agrees + r.tally.close + r.tally.disagrees, n);
}

/// The key numbers behind the verdicts, with the bounds of tests/paper.rs and tests/sim.rs.
#[test]
fn key_numbers_on_the_default_aircraft() {
    let r = default_report();
    let one = case(r, "one-g");
    let w = one.sweep.as_ref().unwrap();
    assert!(w.fold_da_deg.is_none() && w.jumps == 0);
    let end = w.basic_end.as_ref().unwrap();
    assert!((end.da_deg - 30.0).abs() < 1e-9 && end.p_radps > 1.0 && end.p_radps < 2.0);
    assert!(w.closest_approach_distance.unwrap() > 0.5);
    assert!((w.basic_start.as_ref().unwrap().alpha_deg - 5.4).abs() < 1e-3);

    let neg = case(r, "negative-g");
    let w = neg.sweep.as_ref().unwrap();
    let fold = w.fold_da_deg.unwrap();
    assert!((fold - 20.0).abs() < 1.5, "{fold}");
    let d = w.destination.as_ref().unwrap();
    assert_eq!(d.stability, jumpcalc::pss::Stability::Stable);
    assert!(
        d.alpha_deg > 0.0 && d.p_radps > 2.8 && d.p_radps < 3.6,
        "{d:?}"
    );
    let second = w.first_other_stable_da_deg.unwrap();
    assert!(second > fold - 7.0 && second < fold - 1.5, "{second}");
    let fig7 = neg.scenarios.iter().find(|s| s.id == "fig7").unwrap();
    let tj = fig7.jump_time_s.unwrap();
    assert!(tj > 5.0 && tj < 20.0, "{tj}");
    assert!((fig7.branch_lost_da_deg.unwrap() - fold).abs() < 0.1);
    let th = |c: &CaseReport, id: &str| {
        c.scans
            .iter()
            .find(|s| s.id == id)
            .unwrap()
            .threshold_da_deg
            .unwrap()
    };
    // tests/sim.rs: constant g no jump at 20, jump at 22; varying g no jump at 22, jump at 24
    let (tc, tv) = (th(neg, "constant-gravity"), th(neg, "varying-gravity"));
    assert!(tc > 20.0 && tc <= 22.0, "{tc}");
    assert!(tv > 22.0 && tv <= 24.0, "{tv}");

    let pos = case(r, "positive-g");
    let w = pos.sweep.as_ref().unwrap();
    assert!((w.fold_da_deg.unwrap() - 4.0).abs() < 1.5);
    assert!(w.first_other_stable_da_deg.is_none());
    let (tc, tv) = (th(pos, "constant-gravity"), th(pos, "varying-gravity"));
    assert!(tc < tv, "{tc} {tv}");
    let da3 = pos.scenarios.iter().find(|s| s.id == "fig9-da3").unwrap();
    assert!(!da3.jumped && da3.window_mean.as_ref().unwrap().p_radps < 0.0);
}

fn assert_no_null_or_nan(v: &serde_json::Value, path: &str) {
    match v {
        serde_json::Value::Null => panic!("null (a NaN or an absent value) at {path}"),
        serde_json::Value::Number(n) => {
            assert!(n.as_f64().is_some_and(f64::is_finite), "{path}: {n}")
        }
        serde_json::Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                assert_no_null_or_nan(x, &format!("{path}[{i}]"));
            }
        }
        serde_json::Value::Object(o) => {
            for (k, x) in o {
                assert_no_null_or_nan(x, &format!("{path}.{k}"));
            }
        }
        _ => {}
    }
}

#[test]
fn default_report_json_has_units_in_names_and_no_nan() {
    let v = serde_json::to_value(default_report()).unwrap();
    assert_no_null_or_nan(&v, "");
    let c = &v["cases"][1];
    assert_eq!(c["id"], "negative-g");
    assert!(c["sweep"]["fold_da_deg"].as_f64().is_some());
    assert!(c["sweep"]["destination"]["p_radps"].as_f64().is_some());
    assert!(c["scenarios"][0]["jump_time_s"].as_f64().is_some());
    let st = &c["statements"][0];
    for k in ["id", "figure", "paper", "computed", "verdict", "detail"] {
        assert!(st.get(k).is_some(), "statement field {k}");
    }
    assert_eq!(st["verdict"], "agrees");
}

/// Another aircraft: the evaluation completes (no trim at two of the elevators is an answer,
/// not an error) and the statements mostly disagree.
#[test]
fn f16_evaluates_without_nan_and_mostly_disagrees() {
    let r = cases::evaluate_all(&preset("f16")).unwrap();
    let v = serde_json::to_value(&r).unwrap();
    assert_no_null_or_nan(&v, "");
    assert_eq!(r.cases.len(), 3);
    assert!(
        r.tally.disagrees > r.tally.agrees + r.tally.close,
        "{:?}",
        r.tally
    );
    for c in &r.cases {
        assert_eq!(
            c.statements.len(),
            cases::by_id(c.id).unwrap().statements.len()
        );
    }
}

/// The checks can fail: 20 % less aileron power moves the -0.65-g fold from 20.0 to about
/// 24.4 deg, outside the 1.5-deg tolerance.
#[test]
fn a_weaker_aileron_moves_the_negative_g_fold_and_flips_its_verdict() {
    let mut ac = preset("paper-fighter");
    ac.model = jumpcalc::envelope::scale_parameter(&ac.model, "roll.da", 0.8).unwrap();
    let c = cases::evaluate(&cases::negative_g(), &ac).unwrap();
    let fold = c.sweep.as_ref().unwrap().fold_da_deg.unwrap();
    assert!(fold > 22.0, "{fold}");
    let st = c.statements.iter().find(|s| s.id == "fold").unwrap();
    assert_eq!(st.verdict, Verdict::Close, "{}", st.computed);
    let base = case(default_report(), "negative-g");
    assert_ne!(base.tally, c.tally);
}

#[test]
fn case_data_is_consistent() {
    let all = cases::all();
    assert_eq!(
        all.iter().map(|c| c.id).collect::<Vec<_>>(),
        cases::CASE_IDS.to_vec()
    );
    for c in &all {
        let mut ids: Vec<&str> = c.statements.iter().map(|s| s.id).collect();
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(
            ids.len(),
            c.statements.len(),
            "{}: duplicate statement ids",
            c.id
        );
        for s in &c.scenarios {
            let sc = s.to_scenario(c.de_deg).unwrap();
            assert_eq!(sc.base.de_rad, c.de_deg * jumpcalc::model::DEG);
        }
        assert_eq!(c.sweep.da_to_deg, 30.0);
        assert!(!c.sweep.qr_term);
    }
    // the Fig. 7 schedule is the one tests/sim.rs and the README use
    let neg = cases::by_id("negative-g").unwrap();
    assert_eq!(neg.scenarios[0].schedule, "0:da=18;5:da=24");
    assert!(cases::by_id("no-such-case").is_err());
}

#[path = "support/cli.rs"]
mod cli_support;
use cli_support::jumpcalc as jumpcalc_cli;

#[test]
fn cli_cases_table_json_and_errors() {
    let (code, out, err) = jumpcalc_cli(&["cases", "--case", "positive-g"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("positive-g") && out.contains("roll-reversal"),
        "{out}"
    );
    assert!(out.contains("agrees") && out.contains("paper: \""), "{out}");
    let (code, out, err) = jumpcalc_cli(&["cases", "--case", "one-g", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["cases"].as_array().unwrap().len(), 1);
    assert_eq!(v["cases"][0]["id"], "one-g");
    assert_no_null_or_nan(&v, "");
    for bad in [
        vec!["cases", "--case", "two-g"],
        vec!["cases", "--aircraft", "no-such-file.json"],
        vec!["cases", "--bogus"],
    ] {
        let (code, out, err) = jumpcalc_cli(&bad);
        assert_eq!(code, 2, "{bad:?}: {out}");
        assert!(err.starts_with("jumpcalc: "), "{err}");
    }
}

/// Issue 24 item 3: every statement says whether the default aircraft was
/// fitted to it; the time histories, the 2.1-g thresholds and the Fig. 6-9
/// runs are out of sample, the sweep statements of version 2's objective are
/// fit targets.
#[test]
fn statements_say_whether_they_were_fit_targets() {
    use jumpcalc::cases::FitRole;
    let r = default_report();
    let role = |c: &str, s: &str| {
        case(r, c)
            .statements
            .iter()
            .find(|x| x.id == s)
            .unwrap_or_else(|| panic!("{c}/{s}"))
            .fit
    };
    assert_eq!(role("one-g", "trim"), FitRole::Constructed);
    assert_eq!(role("negative-g", "fold"), FitRole::FitTarget);
    assert_eq!(role("positive-g", "roll-reversal"), FitRole::FitTarget);
    assert_eq!(
        role("negative-g", "threshold-constant"),
        FitRole::Version1Target
    );
    for (c, s) in [
        ("one-g", "fig6-da15"),
        ("negative-g", "fig7-jump-time"),
        ("negative-g", "fig8"),
        ("positive-g", "fig9-da6"),
        ("positive-g", "threshold-varying"),
        ("positive-g", "slower-varying"),
    ] {
        assert_eq!(role(c, s), FitRole::OutOfSample, "{c}/{s}");
    }
    let mut out = (0, 0);
    for c in &r.cases {
        for s in c
            .statements
            .iter()
            .filter(|s| s.fit == FitRole::OutOfSample)
        {
            out.0 += 1;
            out.1 += usize::from(s.verdict == Verdict::Agrees);
        }
    }
    println!("out of sample: {} statements, {} agree", out.0, out.1);
    assert!(out.0 >= 12, "{out:?}");
}
