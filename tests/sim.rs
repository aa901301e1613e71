//! Time histories: the integrator on problems with known solutions, the
//! simulation against the PSS linearisation, trims, schedules, and the
//! paper's runs with the default (reconstructed) paper fighter.
//!
//! The paper-run expectations were measured with this code (see
//! docs/simulate.md) on two versions of the reconstructed preset (v1, the
//! shared data set, and v2, its refit) and agree with
//! /work/shared/data/paper_fighter/README.md target 3e (constant g: no jump at
//! 20, jump at 22; varying g: no jump at 22, jump at 24) and target 4. The
//! bounds are wide enough for both versions (fold near 20.8 / 20.0 deg,
//! post-jump PSS p = 3.3 / 3.05 rad/s, alpha 5 / 7.5 deg) but not for a wrong
//! model (wrong branch, no jump, jump in the wrong order).

use jumpcalc::model::equations::{jacobian, JacobianKind};
use jumpcalc::model::{Controls, Gravity, ModelOptions, DEG};
use jumpcalc::pss::stability::eigenvalues;
use jumpcalc::pss::{PssOptions, Stability};
use jumpcalc::sim::dopri::{integrate, DopriOptions, DopriStatus, StepControl};
use jumpcalc::sim::verify::{verify, Outcome, Verification, VerifyOptions};
use jumpcalc::sim::{
    simulate, Initial, Scenario, Schedule, SimOptions, SimResult, SimStatus, Theta0,
};
use jumpcalc::Aircraft;

fn fighter() -> Aircraft {
    jumpcalc::parse_aircraft(jumpcalc::presets::preset("paper-fighter").unwrap()).unwrap()
}

fn po(ac: &Aircraft) -> PssOptions {
    PssOptions {
        alpha_range_deg: ac.alpha_range_deg,
        ..Default::default()
    }
}

fn mopts(ac: &Aircraft, g: Gravity) -> ModelOptions {
    ModelOptions {
        gravity: g,
        ..ac.defaults
    }
}

fn run(
    ac: &Aircraft,
    de: f64,
    sched: &str,
    g: Gravity,
    t_end: f64,
    so: SimOptions,
) -> (SimResult, Verification) {
    let sc = Scenario {
        base: Controls::from_deg(de, 0.0, 0.0),
        schedule: Schedule::parse(sched).unwrap(),
        initial: Initial::Trim(Theta0::Level),
    };
    let so = SimOptions { t_end, ..so };
    let res = simulate(ac, &mopts(ac, g), &sc, &po(ac), &so).unwrap();
    let v = verify(ac, &po(ac), &res, &VerifyOptions::default()).unwrap();
    (res, v)
}

fn paper_run(de: f64, sched: &str, g: Gravity, t_end: f64) -> (SimResult, Verification) {
    run(&fighter(), de, sched, g, t_end, SimOptions::default())
}

// ---------------------------------------------------------------- integrator

#[test]
fn dopri_fixed_step_is_fifth_order_and_adaptive_error_follows_tolerance() {
    let osc = |_t: f64, y: &[f64; 2]| [y[1], -y[0]];
    let fixed = |h: f64| {
        let o = DopriOptions {
            rtol: 0.5,
            atol: 1e6,
            h_init: Some(h),
            h_max: h,
            h_min: 0.5 * h,
            ..Default::default()
        };
        let s = integrate(osc, 0.0, [1.0, 0.0], 4.0, 0.0, o);
        assert_eq!(s.status, DopriStatus::Finished);
        let y = *s.y.last().unwrap();
        (y[0] - 4f64.cos()).abs().max((y[1] + 4f64.sin()).abs())
    };
    let order = (fixed(0.2) / fixed(0.1)).log2();
    assert!((order - 5.0).abs() < 0.35, "order {order}");
    // adaptive: y' = -y, error proportional to the tolerance
    for control in [StepControl::Pi, StepControl::Standard] {
        let mut errs = Vec::new();
        for tol in [1e-5, 1e-7, 1e-9] {
            let o = DopriOptions {
                rtol: tol,
                atol: tol * 1e-2,
                control,
                ..Default::default()
            };
            let s = integrate(|_t, y: &[f64; 1]| [-y[0]], 0.0, [1.0], 10.0, 0.1, o);
            let e =
                s.t.iter()
                    .zip(&s.y)
                    .map(|(t, y)| ((y[0] - (-t).exp()) / (-t).exp()).abs())
                    .fold(0.0, f64::max);
            assert!(e < 50.0 * tol, "{control:?} tol {tol}: rel err {e}");
            errs.push(e);
        }
        assert!(errs[0] > 10.0 * errs[2], "{control:?}: {errs:?}");
    }
}

// ---------------------------------------------------------------- linearisation

/// Small perturbation of the negative-g trim (a stable PSS, gravity
/// constant so it is an equilibrium of the integrated model): decay rate and
/// frequency of the least-damped mode equal those of the PSS eigenvalues.
#[test]
fn small_perturbation_of_a_stable_pss_matches_its_dominant_eigenvalue() {
    let ac = fighter();
    let mo = mopts(&ac, Gravity::Constant);
    let t = jumpcalc::sim::trim(&ac.model, &mo, 4.0 * DEG, &po(&ac), Theta0::Level).unwrap();
    let mo = ModelOptions {
        theta0_deg: t.theta0_deg,
        ..mo
    };
    let u = Controls::from_deg(4.0, 0.0, 0.0);
    let ev = eigenvalues(&ac.model, &mo, &t.state, &u, &Default::default()).unwrap();
    let (sigma, omega) = (ev[0].0, ev[0].1.abs());
    assert!(sigma < 0.0 && omega > 0.5, "{ev:?}");
    let x = t.state;
    let eps = 1e-6;
    let start = [
        x.r,
        x.q,
        x.alpha,
        x.beta + eps,
        x.p,
        0.0,
        t.theta0_deg * DEG,
    ];
    let sc = Scenario {
        base: u,
        schedule: Schedule::default(),
        initial: Initial::State(start),
    };
    let so = SimOptions {
        t_end: 45.0,
        dt: 0.01,
        integrator: DopriOptions {
            rtol: 1e-10,
            atol: 1e-15,
            ..Default::default()
        },
        ..Default::default()
    };
    let res = simulate(&ac, &mo, &sc, &po(&ac), &so).unwrap();
    assert_eq!(res.status, SimStatus::Finished);
    let s = &res.samples;
    // deviation of beta after the faster modes have died out (t > 15 s)
    let e: Vec<(f64, f64)> = (0..s.len())
        .filter(|&i| s.t_s[i] >= 15.0)
        .map(|i| (s.t_s[i], s.beta_deg[i] * DEG - x.beta))
        .collect();
    let mut zeros = Vec::new();
    let mut peaks = Vec::new();
    for w in e.windows(3) {
        let ((t0, a), (t1, b), (_, c)) = (w[0], w[1], w[2]);
        if a * b < 0.0 {
            zeros.push(t0 + (t1 - t0) * a / (a - b));
        }
        if b.abs() >= a.abs() && b.abs() > c.abs() {
            // parabola through the three samples
            let (ya, yb, yc) = (a.abs(), b.abs(), c.abs());
            let d = 0.5 * (ya - yc) / (ya - 2.0 * yb + yc);
            peaks.push((t1 + d * (t1 - t0), yb - 0.25 * (ya - yc) * d));
        }
    }
    assert!(zeros.len() > 10 && peaks.len() > 10);
    let n = zeros.len() - 1;
    let omega_sim = std::f64::consts::PI * n as f64 / (zeros[n] - zeros[0]);
    let (p0, p1) = (peaks[0], peaks[peaks.len() - 1]);
    let sigma_sim = (p1.1 / p0.1).ln() / (p1.0 - p0.0);
    assert!(
        (omega_sim - omega).abs() < 2e-3 * omega,
        "omega {omega_sim} vs {omega}"
    );
    assert!(
        (sigma_sim - sigma).abs() < 3e-3,
        "sigma {sigma_sim} vs {sigma}"
    );
}

/// A rolling stable PSS (1 g, da = 15, qr kept so it is an exact equilibrium
/// of the time history): the nonlinear deviation follows the linear system
/// e' = A e with A the exact Jacobian, to O(eps).
#[test]
fn small_perturbation_of_a_rolling_pss_follows_the_exact_jacobian() {
    let ac = fighter();
    let mo = ModelOptions {
        qr_term: true,
        ..mopts(&ac, Gravity::Constant)
    };
    let u = Controls::from_deg(-2.8, 15.0, 0.0);
    let set = jumpcalc::pss::find_all(&ac.model, &mo, &u, &po(&ac)).unwrap();
    let basic = set
        .states
        .iter()
        .find(|p| p.stability == Stability::Stable && p.state.p > 0.5)
        .unwrap();
    let x = basic.state;
    let a = jacobian(&ac.model, &mo, &x, &u, JacobianKind::Exact);
    let eps = 1e-6;
    let d0 = [0.3 * eps, -0.2 * eps, 0.5 * eps, eps, -0.7 * eps];
    let sc = Scenario {
        base: u,
        schedule: Schedule::default(),
        initial: Initial::State([
            x.r + d0[0],
            x.q + d0[1],
            x.alpha + d0[2],
            x.beta + d0[3],
            x.p + d0[4],
            0.0,
            0.0,
        ]),
    };
    let io = DopriOptions {
        rtol: 1e-11,
        atol: 1e-16,
        ..Default::default()
    };
    let so = SimOptions {
        t_end: 8.0,
        dt: 0.5,
        integrator: io,
        ..Default::default()
    };
    let res = simulate(&ac, &mo, &sc, &po(&ac), &so).unwrap();
    let lin = integrate(
        |_t, e: &[f64; 5]| std::array::from_fn(|i| (0..5).map(|j| a[i][j] * e[j]).sum()),
        0.0,
        d0,
        8.0,
        0.5,
        io,
    );
    assert_eq!(lin.t.len(), res.samples.len());
    let s = &res.samples;
    for (k, e) in lin.y.iter().enumerate() {
        let dev = [
            s.r_radps[k] - x.r,
            s.q_radps[k] - x.q,
            s.alpha_deg[k] * DEG - x.alpha,
            s.beta_deg[k] * DEG - x.beta,
            s.p_radps[k] - x.p,
        ];
        let scale = e.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for i in 0..5 {
            assert!(
                (dev[i] - e[i]).abs() < 2e-3 * scale + 1e-12,
                "t {} state {i}: nonlinear {} linear {}",
                s.t_s[k],
                dev[i],
                e[i]
            );
        }
    }
}

// ---------------------------------------------------------------- trims, schedules, tolerances

#[test]
fn trim_stays_a_trim_with_constant_gravity() {
    let ac = fighter();
    for de in [-2.8, 4.0, -10.8] {
        let (res, v) = run(&ac, de, "", Gravity::Constant, 30.0, SimOptions::default());
        assert_eq!(res.status, SimStatus::Finished);
        let s = &res.samples;
        let x0 = res.initial;
        let drift = (0..s.len())
            .map(|i| {
                [
                    (s.r_radps[i] - x0[0]).abs(),
                    (s.q_radps[i] - x0[1]).abs(),
                    (s.alpha_deg[i] * DEG - x0[2]).abs(),
                    (s.beta_deg[i] * DEG - x0[3]).abs(),
                    (s.p_radps[i] - x0[4]).abs(),
                ]
                .into_iter()
                .fold(0.0, f64::max)
            })
            .fold(0.0, f64::max);
        assert!(drift < 1e-9, "de {de}: drift {drift:e}");
        // level flight: theta0 = alpha0
        let t = res.trim.unwrap();
        assert!((t.theta0_deg - t.state.alpha / DEG).abs() < 1e-9 && t.stable);
        assert_eq!(v.outcome, Outcome::NearPss);
        assert!(v.settled_on_starting_branch && !v.jumped());
    }
    // the trims are the paper's
    let t = jumpcalc::sim::trim(
        &ac.model,
        &ac.defaults,
        4.0 * DEG,
        &po(&ac),
        Theta0::Deg(0.0),
    )
    .unwrap();
    assert!(
        (t.state.alpha / DEG + 5.1).abs() < 0.01,
        "{}",
        t.state.alpha / DEG
    );
}

#[test]
fn step_times_are_hit_exactly_and_controls_are_right_continuous() {
    let ac = fighter();
    let so = SimOptions {
        raw: true,
        dt: 0.05,
        ..Default::default()
    };
    let (res, _) = run(
        &ac,
        4.0,
        "0:da=18;2.37:da=24,dr=1;3:da=10..20@1.3",
        Gravity::Varying,
        5.0,
        so,
    );
    assert_eq!(res.restarts, vec![2.37, 3.0, 4.3]);
    let raw = res.raw.as_ref().unwrap();
    for tb in [2.37, 3.0, 4.3, 5.0] {
        assert!(raw.t_s.contains(&tb), "no step ends at {tb}");
    }
    let s = &res.samples;
    let at = |t: f64| s.t_s.iter().position(|&x| (x - t).abs() < 1e-9).unwrap();
    assert_eq!(s.da_deg[at(0.0)], 18.0);
    assert_eq!(s.da_deg[at(2.35)], 18.0);
    assert_eq!(s.da_deg[at(2.4)], 24.0);
    assert_eq!(s.dr_deg[at(2.4)], 1.0);
    assert_eq!(s.da_deg[at(3.0)], 10.0);
    assert!((s.da_deg[at(3.65)] - 15.0).abs() < 1e-9);
    assert!((s.da_deg[at(5.0)] - 20.0).abs() < 1e-12);
    assert_eq!(s.de_deg[at(1.0)], 4.0);
    // samples on the regular grid, ending at t_end
    assert_eq!(s.len(), 101);
    assert!((s.t_s[100] - 5.0).abs() < 1e-12);
    // the raw step grid restarts at 2.37: the step before it ends there
    let i = raw.t_s.iter().position(|&t| t == 2.37).unwrap();
    assert!(raw.t_s[i - 1] < 2.37 && raw.t_s[i + 1] > 2.37);
}

#[test]
fn sample_load_factors_are_those_of_the_model_at_the_sample() {
    // the samples take n_z from the run's precomputed coefficient pieces
    let ac = fighter();
    let (res, _) = run(
        &ac,
        4.0,
        "0:da=18;2:da=24,de=-2;3:da=10..20@1.3",
        Gravity::Varying,
        5.0,
        SimOptions::default(),
    );
    let s = &res.samples;
    assert!(s.len() > 50);
    for i in 0..s.len() {
        // -(Z + Zde de) / (g/V) from the model's own curves
        let c = ac.model.coeffs(s.alpha_deg[i] * DEG);
        let want = -(c.z0 + c.z_de * s.de_deg[i] * DEG) / ac.model.g_over_v;
        assert!(
            (s.nz_g[i] - want).abs() <= 1e-12 * (1.0 + want.abs()),
            "sample {i} at t = {}: n_z {} against {want}",
            s.t_s[i],
            s.nz_g[i]
        );
    }
}

#[test]
fn tightening_tolerances_converges() {
    let ac = fighter();
    let end = |rtol: f64| {
        let so = SimOptions {
            integrator: DopriOptions {
                rtol,
                atol: rtol * 1e-2,
                ..Default::default()
            },
            ..Default::default()
        };
        let (res, _) = run(&ac, 4.0, "0:da=18;5:da=24", Gravity::Varying, 12.0, so);
        assert_eq!(res.status, SimStatus::Finished);
        let s = &res.samples;
        let i = s.len() - 1;
        (
            [
                s.p_radps[i],
                s.alpha_deg[i] * DEG,
                s.beta_deg[i] * DEG,
                s.phi_deg[i] * DEG,
            ],
            res.stats,
        )
    };
    let (a, sa) = end(1e-6);
    let (b, _) = end(1e-8);
    let (c, sc) = end(1e-10);
    let (d, _) = end(1e-12);
    let diff = |x: [f64; 4], y: [f64; 4]| (0..4).map(|i| (x[i] - y[i]).abs()).fold(0.0, f64::max);
    let (e1, e2, e3) = (diff(a, d), diff(b, d), diff(c, d));
    assert!(e1 > e2 && e2 > e3, "{e1:e} {e2:e} {e3:e}");
    assert!(e2 < 1e-5 && e3 < 1e-7, "{e1:e} {e2:e} {e3:e}");
    assert!(sc.steps > sa.steps && sc.fevals >= 6 * sc.steps);
}

#[test]
fn events_stop_with_a_status() {
    let ac = fighter();
    // 2.1 g and full aileron: no stable PSS; a tight beta limit trips
    let so = SimOptions {
        beta_limit_deg: 5.0,
        ..Default::default()
    };
    let (res, v) = run(&ac, -10.8, "0:da=15", Gravity::Constant, 30.0, so);
    assert_eq!(res.status, SimStatus::BetaLimit);
    assert!(res.t_stop < 30.0);
    let s = &res.samples;
    let last = s.len() - 1;
    assert!(
        (s.beta_deg[last].abs() - 5.0).abs() < 1e-6,
        "{}",
        s.beta_deg[last]
    );
    assert!((s.t_s[last] - res.t_stop).abs() < 1e-12);
    assert_eq!(v.outcome, Outcome::Diverging);
    assert_eq!(SimStatus::BetaLimit.name(), "beta_limit");
    // tables that may not be extrapolated: the run stops when alpha leaves them
    let mut ac2 = ac.clone();
    ac2.table_limits_deg = Some((-20.0, 10.0));
    let (res, _) = run(
        &ac2,
        -10.8,
        "0:da=15",
        Gravity::Constant,
        30.0,
        SimOptions::default(),
    );
    // the 2.1-g trim is at 16.6 deg, outside: stops at once
    assert_eq!(res.status, SimStatus::AlphaOutsideTable);
    assert_eq!(res.samples.len(), 1);
    // max steps
    let so = SimOptions {
        integrator: DopriOptions {
            max_steps: 20,
            ..Default::default()
        },
        ..Default::default()
    };
    let (res, _) = run(&ac, 4.0, "0:da=24", Gravity::Varying, 30.0, so);
    assert_eq!(res.status, SimStatus::MaxSteps);
    // invalid options are errors
    let sc = Scenario {
        base: Controls::from_deg(4.0, 0.0, 0.0),
        schedule: Schedule::default(),
        initial: Initial::Trim(Theta0::Level),
    };
    for so in [
        SimOptions {
            dt: 0.0,
            ..Default::default()
        },
        SimOptions {
            t_end: f64::NAN,
            ..Default::default()
        },
        SimOptions {
            t_end: 1e9,
            dt: 1e-6,
            ..Default::default()
        },
    ] {
        assert!(simulate(&ac, &ac.defaults, &sc, &po(&ac), &so).is_err());
    }
}

// ---------------------------------------------------------------- the paper's runs

/// Target 2 / Fig. 6: from the 1-g trim, da = 15 and 30 settle near the basic PSS.
#[test]
fn one_g_rolls_settle_on_the_basic_solution() {
    for da in [15.0, 30.0] {
        let (res, v) = paper_run(-2.8, &format!("0:da={da}"), Gravity::Varying, 30.0);
        assert_eq!(res.status, SimStatus::Finished);
        assert_eq!(v.outcome, Outcome::NearPss, "da {da}: {:?}", v.window_mean);
        assert!(v.settled_on_starting_branch, "da {da}");
        assert!(!v.jumped(), "da {da}: {:?}", v.jump_time_s);
        let p = v.settled().unwrap();
        assert_eq!(p.stability, Stability::Stable);
        assert!(p.state.p > 0.8 && p.state.p < 2.0 && p.state.alpha / DEG < 9.0);
    }
}

/// After a negative-g jump: near the stable high-roll-rate PSS at positive alpha.
fn high_roll_rate_destination(v: &Verification, within: f64) {
    let p = v.nearest().unwrap();
    assert_eq!(p.stability, Stability::Stable);
    assert!((2.8..3.6).contains(&p.state.p), "p {}", p.state.p);
    assert!(
        (3.0..9.0).contains(&(p.state.alpha / DEG)),
        "alpha {}",
        p.state.alpha / DEG
    );
    assert!(
        v.nearest_distance.unwrap() < within,
        "{:?}",
        v.nearest_distance
    );
}

/// Target 3e: negative g (de = +4), constant gravity: no jump at 20, jump at 22.
#[test]
fn negative_g_constant_gravity_threshold_between_20_and_22() {
    // da = 20 is at (v2: just past) the fold: no jump within 30 s, the state
    // stays on (the ghost of) the basic branch at negative alpha
    let (_, v) = paper_run(4.0, "0:da=20", Gravity::Constant, 30.0);
    assert!(!v.jumped(), "jump at {:?}", v.jump_time_s);
    let (p, a, _) = v.window_mean;
    assert!(p > 1.3 && p < 2.2 && a < -5.0, "{:?}", v.window_mean);
    let (_, v) = paper_run(4.0, "0:da=22", Gravity::Constant, 30.0);
    assert!(v.jumped());
    let fold = v.branch_lost.unwrap().controls.da_rad / DEG;
    assert!((19.5..21.5).contains(&fold), "fold at {fold}");
    high_roll_rate_destination(&v, 0.3);
}

/// Target 3e: with varying gravity the jump needs more aileron (no jump at 22, jump at 24).
#[test]
fn negative_g_varying_gravity_threshold_is_later() {
    let (_, v) = paper_run(4.0, "0:da=22", Gravity::Varying, 30.0);
    assert!(!v.jumped(), "jumped at {:?}", v.jump_time_s);
    assert!(
        v.window_mean.0 < 2.3 && v.window_mean.1 < 0.0,
        "{:?}",
        v.window_mean
    );
    let (_, v) = paper_run(4.0, "0:da=24", Gravity::Varying, 30.0);
    assert!(v.jumped());
    high_roll_rate_destination(&v, 0.4);
}

/// Fig. 7: 18 deg for 5 s, then 24: jumps after the second step and ends near
/// the high-roll-rate stable PSS (still oscillating about it at 30 s).
#[test]
fn fig7_schedule_jumps_to_the_high_roll_rate_branch() {
    let (res, v) = paper_run(4.0, "0:da=18;5:da=24", Gravity::Varying, 30.0);
    assert_eq!(res.status, SimStatus::Finished);
    let tj = v.jump_time_s.unwrap();
    assert!(tj > 5.0 && tj < 20.0, "jump at {tj}");
    let lost = v.branch_lost.unwrap();
    assert!((lost.t_s - 5.0).abs() < 1e-9);
    high_roll_rate_destination(&v, 0.4);
}

/// Target 4 / Fig. 9: 2.1 g, constant gravity. da = 3 follows the basic
/// solution with roll reversal; da = 6 (v1: just past the fold at 5.8, slow
/// passage, so a 60 s run; v2: fold at 4.1) and 15 jump, with no stable PSS
/// to land on.
#[test]
fn positive_g_roll_reversal_and_jumps() {
    let (_, v) = paper_run(-10.8, "0:da=3", Gravity::Constant, 30.0);
    assert!(!v.jumped() && v.settled_on_starting_branch);
    assert!(v.settled().unwrap().state.p < 0.0 && v.window_mean.0 < -0.1);
    for (da, t_end) in [(6.0, 60.0), (15.0, 20.0)] {
        let (_, v) = paper_run(-10.8, &format!("0:da={da}"), Gravity::Constant, t_end);
        assert!(v.jumped(), "da {da}");
        let fold = v.branch_lost.unwrap().controls.da_rad / DEG;
        assert!((3.5..6.0).contains(&fold), "fold at {fold}");
        assert!(v
            .pss
            .states
            .iter()
            .all(|p| p.stability != Stability::Stable));
        assert_ne!(v.outcome, Outcome::NearPss);
    }
}

// ---------------------------------------------------------------- CLI

fn cli(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_jumpcalc"))
        .arg("simulate")
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn cli_csv_json_summary_and_errors() {
    let o = cli(&[
        "--de",
        "4",
        "--schedule",
        "0:da=18;5:da=24",
        "--t-end",
        "6",
        "--csv",
    ]);
    assert!(o.status.success());
    let out = String::from_utf8(o.stdout).unwrap();
    let mut lines = out.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t_s,p_radps,q_radps,r_radps,alpha_deg,beta_deg,phi_deg,theta_deg,da_deg,de_deg,dr_deg,nz_g"
    );
    assert_eq!(lines.count(), 121);

    let o = cli(&[
        "--de",
        "4",
        "--schedule",
        "0:da=22",
        "--t-end",
        "30",
        "--gravity",
        "constant",
        "--json",
    ]);
    assert!(o.status.success());
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(j["status"], "finished");
    assert_eq!(j["samples"]["t_s"].as_array().unwrap().len(), 601);
    for c in jumpcalc::sim::CSV_COLUMNS.split(',') {
        assert!(j["samples"][c].is_array(), "{c}");
    }
    assert!(j["statistics"]["steps"].as_u64().unwrap() > 10);
    assert!(j["verification"]["jumped"].as_bool().unwrap());
    assert!(j["verification"]["jump_time_s"].as_f64().unwrap() > 0.0);
    let v = &j["verification"];
    assert!(v["nearest_pss"]["p_radps"].as_f64().unwrap() > 2.8);
    assert!(v["branch_lost"]["da_deg"].as_f64().unwrap() < 22.0);
    assert!(v["final_pss"]["count"].as_u64().unwrap() >= 1);

    let o = cli(&["--de", "-2.8", "--schedule", "0:da=15", "--t-end", "10"]);
    assert!(o.status.success());
    let s = String::from_utf8(o.stdout).unwrap();
    assert!(
        s.contains("status: finished") && s.contains("no jump"),
        "{s}"
    );

    for bad in [
        vec!["--de", "4", "--schedule", "5:da=1;2:da=3"],
        vec!["--de", "4", "--schedule", "0:dx=1"],
        vec!["--de", "4", "--schedule", "0:da=100"],
        vec!["--schedule", "0:da=1"],
        vec!["--de", "4", "--dt", "0"],
        vec!["--de", "4", "--rtol", "-1"],
        vec!["--de", "4", "--gravity", "sideways"],
        vec!["--de", "4", "--bogus", "1"],
        vec!["--de", "4", "--csv", "--json"],
    ] {
        let o = cli(&bad);
        assert_eq!(o.status.code(), Some(2), "{bad:?}");
        let e = String::from_utf8(o.stderr).unwrap();
        assert_eq!(e.lines().count(), 1, "{bad:?}: {e}");
    }
    let o = cli(&["--help"]);
    assert!(o.status.success() && String::from_utf8(o.stdout).unwrap().contains("SCHEDULE"));
}
