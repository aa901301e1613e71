use super::bracket::*;
use super::*;

/// A zero with a close pair of zeros beside it, all in one interval whose
/// ends have opposite signs: the interval's cubic shows one sign change,
/// and only the deflated check (`refine_beside`) finds the pair.
#[test]
fn a_close_pair_beside_a_zero_in_one_interval_is_found() {
    let f = |x: f64| (x - 0.7) * ((x - 0.6).powi(2) - 1e-6);
    let df = |x: f64| ((x - 0.6).powi(2) - 1e-6) + 2.0 * (x - 0.7) * (x - 0.6);
    let grid = [0.5, 1.0];
    let (v, g) = (grid.map(f), grid.map(df));
    let iv = Interval {
        a: grid[0],
        b: grid[1],
        fa: v[0],
        fb: v[1],
        ga: g[0],
        gb: g[1],
    };
    assert!(v[0] * v[1] < 0.0);
    assert_eq!(hermite_check(&iv).0, 1, "the cubic shows one sign change");
    let mut evals = 0;
    let mut counted = |x: f64| {
        evals += 1;
        f(x)
    };
    let roots = scan(&mut counted, &grid, &v, &g, &g);
    assert_eq!(roots.len(), 3, "{roots:?}");
    for (r, want) in roots.iter().zip([0.599, 0.601, 0.7]) {
        assert!((r - want).abs() < 1e-9, "{r} vs {want} in {roots:?}");
    }
    assert!(evals < 300, "{evals} evaluations");
}

/// A sweep's interpolated scan-function samples find the same PSS as the
/// direct search at every setting, for each swept control, with and
/// without the qr term; and they equal direct evaluations of the same function.
#[test]
fn presampled_sweep_finds_the_same_pss_as_direct_searches() {
    let ac = crate::parse_aircraft(crate::presets::preset("paper-fighter").unwrap()).unwrap();
    // and with no yaw due to aileron: the spurious factor then does not
    // depend on the aileron, and an aileron sweep interpolates R~ itself
    let mut no_yaw_da = ac.model.clone();
    no_yaw_da.yaw.da = Curve::Const(0.0);
    let (u0, u1) = (
        Controls::from_deg(4.0, 0.0, 0.0),
        Controls::from_deg(4.0, 30.0, 0.0),
    );
    let degree = |m: &Model| {
        let c = m.coeffs(0.2);
        SpuriousAlongSweep::new(m, &ModelOptions::default(), &c, &u0, &u1).degree()
    };
    assert_eq!((degree(&ac.model), degree(&no_yaw_da)), (2, 0));
    for m in [&ac.model, &no_yaw_da] {
        presampled_matches_direct(m, ac.alpha_range_deg);
    }
}

fn presampled_matches_direct(m: &Model, alpha_range_deg: (f64, f64)) {
    let po = PssOptions {
        alpha_range_deg,
        ..Default::default()
    };
    let sc = AlphaScan::new(m, &po).unwrap();
    let cases: [(usize, Controls, f64, f64, f64); 5] = [
        (1, Controls::from_deg(4.0, 0.0, 0.0), 0.0, 30.0, 0.5),
        (1, Controls::from_deg(-10.8, 0.0, 2.0), 0.0, 30.0, 0.5),
        (0, Controls::from_deg(0.0, 12.0, 0.0), -12.0, 6.0, 0.4),
        (2, Controls::from_deg(-2.8, 10.0, 0.0), -10.0, 10.0, 0.5),
        (1, Controls::from_deg(-2.8, 0.0, 0.0), -30.0, 30.0, 1.0),
    ];
    let mut compared = 0;
    for qr in [false, true] {
        let mo = ModelOptions {
            qr_term: qr,
            ..Default::default()
        };
        for (which, base, from, to, step) in cases {
            let at = |l: f64| {
                let mut u = base;
                match which {
                    0 => u.de_rad = l,
                    1 => u.da_rad = l,
                    _ => u.dr_rad = l,
                }
                u
            };
            let n = ((to - from) / step).round() as usize;
            let lam: Vec<f64> = (0..=n).map(|k| (from + step * k as f64) * DEG).collect();
            let pre = presample_sweep(&sc, m, &mo, &lam, &at);
            assert!(pre.iter().filter(|p| p.is_some()).count() + 1 >= lam.len() - 1);
            for (&l, p) in lam.iter().zip(pre) {
                let u = at(l);
                let direct = find_all_in(&sc, m, &mo, &u, &po).unwrap();
                if let Some(p) = &p {
                    // the samples times the spurious factor equal direct
                    // evaluations of the scaled resultant
                    let src = sc.coeff_source(m);
                    let pair = |a: f64, u: &Controls| {
                        eliminate_pair(m, &mo, &src.coeffs(a), a, a.sin_cos(), u)
                    };
                    let undivided: Vec<f64> = (sc.grid.iter().zip(&p.v))
                        .map(|(&a, v)| v * pair(a, &u).spurious[0])
                        .collect();
                    let scale = undivided.iter().fold(0.0f64, |s, x| s.max(x.abs()));
                    for i in (0..sc.grid.len()).step_by(7) {
                        let a = sc.grid[i];
                        let want = pair(a, &u).resultant_scaled(pair(a, &p.u_ref).norm_factors());
                        assert!(
                            (want - undivided[i]).abs() <= 1e-11 * scale,
                            "qr {qr} case {which} lambda {l} alpha {a}: {want} vs {}",
                            undivided[i]
                        );
                    }
                }
                let got = find_all_presampled(&sc, m, &mo, &u, &po, p, &[]).unwrap();
                assert_eq!(
                    got.states.len(),
                    direct.states.len(),
                    "qr {qr} case {which} lambda {l}"
                );
                for (x, y) in got.states.iter().zip(&direct.states) {
                    assert!(
                        same_state(&x.state, &y.state),
                        "{:?} {:?}",
                        x.state,
                        y.state
                    );
                    assert_eq!(x.stability, y.stability);
                }
                compared += got.states.len();
            }
        }
    }
    assert!(compared > 500, "{compared}");
}

#[test]
fn an_all_zero_model_is_refused_quickly() {
    let m = Model {
        jx: 0.7,
        jy: 0.9,
        jz: 0.7,
        g_over_v: 0.03,
        roll: Default::default(),
        pitch: Default::default(),
        yaw: Default::default(),
        alpha: Default::default(),
        beta: Default::default(),
    };
    let e = find_all(
        &m,
        &ModelOptions::default(),
        &Controls::from_deg(1.0, 5.0, 0.0),
        &PssOptions::default(),
    )
    .unwrap_err();
    assert_eq!(e.kind(), "InvalidValue");
    assert!(e.to_string().contains("not isolated"), "{e}");
}
