//! Limit cycles of a real aircraft checked against brute-force time
//! integration with the project's Dormand-Prince integrator: the paper
//! fighter at de = -6 deg (qr term kept) has a Hopf point on the basic curve
//! near da = 25 deg; its orbit family is continued and each checked orbit must be
//! periodic under DOPRI5, a stable orbit must attract a nearby start, and an
//! unstable one must repel it at the rate its largest multiplier predicts.

use jumpcalc::branch::{sweep, StabilityChangeKind, SweepOptions, Swept};
use jumpcalc::cycles::aircraft::{field_of_sweep, sweep_cycles};
use jumpcalc::cycles::{family, CycleOptions, Field, Orbit};
use jumpcalc::model::{Controls, ModelOptions, DEG};
use jumpcalc::sim::dopri::{integrate, DopriOptions};

fn setup() -> (jumpcalc::Aircraft, ModelOptions, Controls, SweepOptions) {
    let ac = jumpcalc::parse_aircraft(jumpcalc::presets::preset("paper-fighter").expect("preset"))
        .expect("parses");
    // with the qr term the PSS are the equilibria of the integrated rates and the
    // sweep's stability matrix is their Jacobian, so both place the Hopf point alike
    let mo = ModelOptions {
        qr_term: true,
        ..Default::default()
    };
    let base = Controls::from_deg(-6.0, 0.0, 0.0);
    let so = SweepOptions {
        swept: Swept::Aileron,
        from_deg: 0.0,
        to_deg: 30.0,
        step_deg: 0.5,
        ..Default::default()
    };
    (ac, mo, base, so)
}

fn dopri() -> DopriOptions {
    DopriOptions {
        rtol: 1e-11,
        atol: 1e-13,
        ..Default::default()
    }
}

fn flow(f: &impl Field, x0: [f64; 5], lambda: f64, t: f64) -> [f64; 5] {
    let sol = integrate(|_, x| f.rhs(x, lambda), 0.0, x0, t, 0.0, dopri());
    assert_eq!(sol.status.name(), "finished");
    *sol.y.last().unwrap()
}

fn dist(a: &[f64; 5], b: &[f64; 5]) -> f64 {
    (0..5).map(|i| (a[i] - b[i]).powi(2)).sum::<f64>().sqrt()
}

#[test]
fn hopf_family_of_the_paper_fighter_agrees_with_time_integration() {
    let (ac, mo, base, so) = setup();
    let r = sweep(&ac.model, &mo, &base, &so).unwrap();
    let hopf = r
        .critical
        .stability_changes
        .iter()
        .find(|s| s.kind == StabilityChangeKind::Hopf && s.curve == 1)
        .unwrap_or_else(|| {
            panic!(
                "no Hopf point on curve 1: {:?}",
                r.critical.stability_changes
            )
        });
    assert!(
        (hopf.control_deg - 25.0).abs() < 1.0,
        "{}",
        hopf.control_deg
    );
    let field = field_of_sweep(&ac.model, &mo, &base, &so);
    let co = CycleOptions {
        lambda_min: so.from_deg * DEG,
        lambda_max: so.to_deg * DEG,
        max_orbits: 60,
        ..Default::default()
    };
    let s = &hopf.state.state;
    let x = [s.r, s.q, s.alpha, s.beta, s.p];
    let fam = family(&field, &x, hopf.control_deg * DEG, &co).unwrap();
    eprintln!(
        "Hopf {:.5} deg w {:.4}: {:?}, {} orbits, end {:?}, events {:?}",
        fam.hopf.lambda / DEG,
        fam.hopf.omega,
        fam.criticality,
        fam.orbits.len(),
        fam.end,
        fam.events
    );
    assert!((fam.hopf.lambda / DEG - hopf.control_deg).abs() < 1e-3);
    assert!(fam.orbits.len() >= 5);
    // near the Hopf point the period is 2 pi / omega of the critical pair
    let first = &fam.orbits[0];
    let t0 = 2.0 * std::f64::consts::PI / fam.hopf.omega;
    assert!(
        (first.period_s - t0).abs() < 0.02 * t0,
        "{} vs {t0}",
        first.period_s
    );
    for (k, o) in fam.orbits.iter().enumerate() {
        eprintln!(
            "  o{k} da {:.4} T {:.4} amp {:.4} p {:.3}..{:.3} stable {} it {} triv {:.1e} mu {:?}",
            o.lambda / DEG,
            o.period_s,
            o.amplitude(),
            o.min[4],
            o.max[4],
            o.stable(),
            o.newton_iterations,
            o.floquet.trivial_error,
            o.floquet.multipliers
        );
    }
    for (k, o) in fam.orbits.iter().enumerate() {
        assert!(
            o.floquet.trivial_error < 3e-3,
            "orbit {k}: {}",
            o.floquet.trivial_error
        );
    }
    // every fifth orbit: periodic under DOPRI5, and attracting or repelling as predicted
    for (k, o) in fam.orbits.iter().enumerate().step_by(5) {
        check_orbit(&field, o, k);
    }
}

fn check_orbit(field: &impl Field, o: &Orbit, k: usize) {
    let scale = o.amplitude().max(1e-6);
    let back = flow(field, o.start, o.lambda, o.period_s);
    let miss = dist(&back, &o.start);
    eprintln!(
        "orbit {k}: da {:.4} T {:.4} amp {scale:.3e} stable {} |mu|max {:.4} DOPRI return miss {miss:.2e}",
        o.lambda / DEG,
        o.period_s,
        o.stable(),
        o.floquet.multipliers[0].0.hypot(o.floquet.multipliers[0].1)
    );
    assert!(
        miss < 1e-5 * (1.0 + scale),
        "orbit {k}: returns {miss:.3e} away"
    );
    // a point on the orbit stays on it for many periods (stable) ...
    let eps = 1e-3 * scale;
    let mut y = o.start;
    y[4] += eps;
    let d0 = eps;
    if o.stable() {
        let mut x = o.start;
        let mut yy = y;
        for _ in 0..10 {
            x = flow(field, x, o.lambda, o.period_s);
            yy = flow(field, yy, o.lambda, o.period_s);
        }
        assert!(
            dist(&x, &o.start) < 1e-4 * (1.0 + scale),
            "orbit {k} drifts"
        );
        // the nearby start is attracted (its stroboscopic distance shrinks)
        let d10 = dist(&yy, &o.start);
        let mu2 = o
            .floquet
            .nontrivial()
            .map(|m| m.0.hypot(m.1))
            .fold(0.0, f64::max);
        eprintln!("  perturbation {d0:.2e} -> {d10:.2e} in 10 periods, mu2 {mu2:.4}");
        assert!(
            d10 < d0 * (mu2.powi(10) * 3.0 + 1e-3) + 1e-6 * scale,
            "not attracted"
        );
    } else {
        // unstable: the growth per period follows the largest multiplier
        let mu = o.floquet.multipliers[0].0.hypot(o.floquet.multipliers[0].1);
        let n = ((10.0f64).ln() / mu.ln()).clamp(1.0, 8.0).round() as i32;
        let mut yy = y;
        for _ in 0..n {
            yy = flow(field, yy, o.lambda, o.period_s);
        }
        let dn = dist(&yy, &o.start);
        let rate = (dn / d0).powf(1.0 / f64::from(n));
        eprintln!("  perturbation {d0:.2e} -> {dn:.2e} in {n} periods: {rate:.4} per period vs mu {mu:.4}");
        assert!(
            rate > 1.0 && (rate / mu - 1.0).abs() < 0.25,
            "rate {rate} vs {mu}"
        );
    }
}

#[test]
fn sweep_cycles_reports_every_hopf_point_in_user_units() {
    let (ac, mo, base, so) = setup();
    let r = sweep(&ac.model, &mo, &base, &so).unwrap();
    let rep = sweep_cycles(&ac.model, &mo, &base, &so, &r, &CycleOptions::default()).unwrap();
    let n_hopf = r
        .critical
        .stability_changes
        .iter()
        .filter(|s| s.kind == StabilityChangeKind::Hopf)
        .count();
    assert_eq!(rep.families.len() + rep.warnings.len(), n_hopf);
    let f = &rep.families[0];
    assert!((f.hopf_control_deg - 25.0).abs() < 1.0);
    for o in &f.orbits {
        assert!(o.control_deg >= -1e-9 && o.control_deg <= 30.0 + 1e-9);
        assert!(o.p_min_radps <= o.p_max_radps && o.alpha_min_deg <= o.alpha_max_deg);
        assert_eq!(o.multipliers.len(), 5);
    }
    let t = std::time::Instant::now();
    let _ = sweep_cycles(&ac.model, &mo, &base, &so, &r, &CycleOptions::default()).unwrap();
    eprintln!("families of the sweep in {:?}", t.elapsed());
}

#[path = "support/cli.rs"]
mod cli_support;

#[test]
fn trim_of_the_paper_fighter_has_the_classical_modes() {
    let (ac, _, _, _) = setup();
    let mo = ModelOptions::default();
    let u = Controls::from_deg(0.0, 0.0, 0.0);
    let set = jumpcalc::pss::find_all(&ac.model, &mo, &u, &Default::default()).unwrap();
    let trim = set
        .states
        .iter()
        .min_by(|a, b| a.state.p.abs().total_cmp(&b.state.p.abs()))
        .unwrap();
    assert!(trim.state.p.abs() < 1e-9 && trim.state.beta.abs() < 1e-9);
    let m = jumpcalc::cycles::modes::pss_modes(&ac.model, &mo, &trim.state, &u);
    let count = |n: &str| m.iter().filter(|x| x.name == n).count();
    eprintln!("{m:?}");
    assert_eq!(count("short_period"), 2, "{m:?}");
    assert_eq!(count("dutch_roll"), 2, "{m:?}");
    assert_eq!(count("roll_subsidence"), 1, "{m:?}");
    let roll = m.iter().find(|x| x.name == "roll_subsidence").unwrap();
    assert!(roll.re_per_s < -0.5 && roll.dominant[0] == "p");
}

#[test]
fn cli_sweep_cycles_and_pss_modes() {
    let (code, out, err) = cli_support::jumpcalc(&[
        "sweep",
        "--aircraft",
        "paper-fighter",
        "--de",
        "-6",
        "--da",
        "20:30:0.5",
        "--qr",
        "--cycles",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let fams = v["cycles"]["families"].as_array().unwrap();
    assert!(!fams.is_empty());
    let f = &fams[0];
    assert_eq!(f["criticality"], "supercritical");
    let o = &f["orbits"][0];
    for k in [
        "control_deg",
        "period_s",
        "p_min_radps",
        "alpha_max_deg",
        "beta_min_deg",
        "stable",
    ] {
        assert!(o.get(k).is_some(), "missing {k}");
    }
    assert_eq!(o["multipliers"].as_array().unwrap().len(), 5);
    assert!(v["sweep"]["curves"].as_array().is_some());
    let (code, text, _) = cli_support::jumpcalc(&[
        "sweep",
        "--aircraft",
        "paper-fighter",
        "--de",
        "-6",
        "--da",
        "20:30:0.5",
        "--qr",
        "--cycles",
    ]);
    assert_eq!(code, 0);
    assert!(
        text.contains("LIMIT CYCLES from the Hopf point on curve"),
        "{text}"
    );
    let (code, out, err) = cli_support::jumpcalc(&[
        "pss",
        "--aircraft",
        "paper-fighter",
        "--de",
        "0",
        "--da",
        "0",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let names: Vec<&str> = v["states"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|s| s["modes"].as_array().unwrap().iter())
        .filter_map(|m| m["name"].as_str())
        .collect();
    assert!(
        names.contains(&"dutch_roll") && names.contains(&"roll_subsidence"),
        "{names:?}"
    );
}

#[test]
fn field_jacobian_matches_finite_differences_on_the_preset() {
    let (ac, mo, base, so) = setup();
    let field = field_of_sweep(&ac.model, &mo, &base, &so);
    let mut worst = 0.0f64;
    for k in 0..200 {
        let t = f64::from(k) / 200.0;
        let x = [
            0.1 * t,
            -0.05 + 0.1 * t,
            (-10.0137 + 40.0 * t) * DEG,
            2.0 * DEG * t,
            1.0 + t,
        ];
        let l = 25.0 * DEG;
        let e = jumpcalc::cycles::derivative_error(&field, &x, l, 1e-7);
        if e > worst {
            worst = e;
            eprintln!(
                "alpha {:.3} deg: relative derivative error {e:.3e}",
                x[2] / DEG
            );
        }
    }
    assert!(worst < 1e-4, "worst relative Jacobian error {worst}");
}

#[test]
fn f16_subcritical_hopf_turns_at_a_fold_of_cycles_and_gains_stability() {
    let ac = jumpcalc::parse_aircraft(jumpcalc::presets::preset("f16").expect("preset")).unwrap();
    let mo = ModelOptions {
        qr_term: true,
        ..Default::default()
    };
    let base = Controls::from_deg(0.0, 0.0, 0.0);
    let so = SweepOptions {
        from_deg: 22.0,
        to_deg: 30.0,
        ..Default::default()
    };
    let r = sweep(&ac.model, &mo, &base, &so).unwrap();
    let rep = sweep_cycles(&ac.model, &mo, &base, &so, &r, &CycleOptions::default()).unwrap();
    let f = rep
        .families
        .iter()
        .find(|f| (f.hopf_control_deg - 24.01).abs() < 0.05)
        .unwrap_or_else(|| panic!("no family from the Hopf point near 24 deg: {rep:?}"));
    assert_eq!(f.criticality, jumpcalc::cycles::Criticality::Subcritical);
    let folds: Vec<_> = f
        .events
        .iter()
        .filter(|e| e.kind == jumpcalc::cycles::floquet::EventKind::Fold)
        .collect();
    assert_eq!(folds.len(), 1, "{:?}", f.events);
    assert!(folds[0].control_deg < f.hopf_control_deg);
    // unstable before the fold, stable after it; the trivial multiplier is 1
    assert!(!f.orbits[0].stable);
    assert!(f.orbits.last().unwrap().stable);
    for o in &f.orbits {
        assert!(
            o.trivial_multiplier_error < 1e-6,
            "{}",
            o.trivial_multiplier_error
        );
    }
}

/// The F-104 (JSBSim gallery, reduced; a preset) at de = +2 deg with the qr
/// term: the basic solution ends at a fold near da = 15.6 deg and the only PSS
/// beyond it is oscillatory, while the family of the Hopf point near 16.2 deg is
/// stable there: that cycle is named as the jump's destination.
#[test]
fn a_stable_cycle_is_named_as_the_destination_of_a_jump_to_an_oscillatory_pss() {
    let ac = jumpcalc::parse_aircraft(jumpcalc::presets::preset("f104-jsbsim").expect("preset"))
        .unwrap();
    let mo = ModelOptions {
        qr_term: true,
        ..Default::default()
    };
    let base = Controls::from_deg(2.0, 0.0, 0.0);
    let so = SweepOptions {
        from_deg: 0.0,
        to_deg: 20.0,
        ..Default::default()
    };
    let r = sweep(&ac.model, &mo, &base, &so).unwrap();
    let j = &r.critical.jumps[0];
    assert!((j.control_deg - 15.63).abs() < 0.05, "{}", j.control_deg);
    assert!(!j.destinations.is_empty());
    assert!(j
        .destinations
        .iter()
        .all(|d| d.1.stability != jumpcalc::pss::Stability::Stable));
    let rep = sweep_cycles(&ac.model, &mo, &base, &so, &r, &CycleOptions::default()).unwrap();
    eprintln!("{:?}", rep.jump_destinations);
    assert_eq!(rep.jump_destinations.len(), 1);
    let d = &rep.jump_destinations[0];
    assert_eq!(
        d.reason,
        jumpcalc::cycles::jumps::DestinationReason::PssUnstable
    );
    let f = &rep.families[d.family];
    assert!((f.hopf_control_deg - 16.25).abs() < 0.05);
    assert!((d.control_deg - j.probe_control_deg).abs() < 1e-12);
    // between two stable orbits of the family, interpolated
    let (a, b) = (&f.orbits[d.after_orbit], &f.orbits[d.after_orbit + 1]);
    assert!(a.stable && b.stable);
    let (lo, hi) = (a.period_s.min(b.period_s), a.period_s.max(b.period_s));
    assert!(d.period_s >= lo && d.period_s <= hi);
    assert!((d.period_s - 18.36).abs() < 0.1, "{}", d.period_s);
    assert!(d.p_amplitude_radps > 0.3 && d.p_max_radps > d.p_min_radps);
    // the CLI says so in its text output, and the JSON carries the list
    let args = [
        "sweep",
        "--aircraft",
        "f104-jsbsim",
        "--de",
        "2",
        "--da",
        "0:20:0.5",
        "--qr",
        "--cycles",
    ];
    let (code, text, err) = cli_support::jumpcalc(&args);
    assert_eq!(code, 0, "{err}");
    assert!(
        text.contains("can settle on the STABLE LIMIT CYCLE"),
        "{text}"
    );
    let mut json = args.to_vec();
    json.push("--json");
    let (code, out, _) = cli_support::jumpcalc(&json);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let jd = v["cycles"]["jump_destinations"].as_array().unwrap();
    assert_eq!(jd.len(), 1);
    assert_eq!(jd[0]["reason"], "pss_unstable");
}

fn sim_verify(
    name: &str,
    de: f64,
    sched: &str,
    g: jumpcalc::model::Gravity,
    t_end: f64,
) -> jumpcalc::sim::verify::Verification {
    use jumpcalc::sim::{simulate, Initial, Scenario, Schedule, SimOptions, Theta0};
    let ac = jumpcalc::parse_aircraft(jumpcalc::presets::preset(name).expect("preset")).unwrap();
    let po = jumpcalc::pss::PssOptions {
        alpha_range_deg: ac.alpha_range_deg,
        ..Default::default()
    };
    let mo = ModelOptions {
        gravity: g,
        ..ac.defaults
    };
    let sc = Scenario {
        base: Controls::from_deg(de, 0.0, 0.0),
        schedule: Schedule::parse(sched).unwrap(),
        initial: Initial::Trim(Theta0::Level),
    };
    let so = SimOptions {
        t_end,
        ..Default::default()
    };
    let res = simulate(&ac, &mo, &sc, &po, &so).unwrap();
    jumpcalc::sim::verify::verify(&ac, &po, &res, &Default::default()).unwrap()
}

/// The F-104 at de = +2 deg stepped to da = 16 deg (past the jump near 15.6
/// deg, gravity frozen as in the PSS): the run ends oscillating about the
/// oscillatory PSS, on the stable limit cycle of the Hopf family near 16.25
/// deg (period about 14.9 s); shooting from the end state finds it, and period
/// and amplitudes agree. A run that settles on a PSS reports no cycle.
#[test]
fn time_history_recognises_a_periodic_end_state_as_the_predicted_limit_cycle() {
    use jumpcalc::model::Gravity;
    let v = sim_verify("f104-jsbsim", 2.0, "1:da=16", Gravity::Constant, 200.0);
    let c = v.cycle.as_ref().expect("a periodic end state");
    eprintln!("{}", c.text());
    assert!(c.agrees, "{c:?}");
    let p = c.predicted.as_ref().unwrap();
    assert!(p.stable && p.max_multiplier < 1.0);
    assert!((p.period_s - 14.89).abs() < 0.05, "{}", p.period_s);
    assert!((c.simulated_period_s / p.period_s - 1.0).abs() < 0.02);
    assert!((c.simulated_p_amplitude_radps / p.p_amplitude_radps - 1.0).abs() < 0.1);
    assert!(p.trivial_multiplier_error < 1e-6);
    assert!(c.text().starts_with("settles on a limit cycle: period"));
    assert!(!c.gravity_frozen_in_prediction);
    // a run that settles on a stable PSS (the paper fighter's Fig. 7 case without
    // the second step): no cycle, the verdict as before
    let v = sim_verify("paper-fighter", 4.0, "0:da=18", Gravity::Varying, 30.0);
    assert_eq!(v.outcome, jumpcalc::sim::verify::Outcome::NearPss);
    assert!(v.cycle.is_none());
}
