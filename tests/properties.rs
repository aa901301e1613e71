//! Property tests of the PSS search (`jumpcalc::pss::find_all`) on random,
//! physically plausible aircraft: constant or smooth (quadratic in alpha)
//! plain dimensional derivatives with the usual signs and magnitudes (ranges
//! of the two presets: roll.p < 0, yaw.r < 0, pitch.q < 0, pitch.alpha < 0,
//! beta.beta < 0, roll.beta < 0, yaw.beta > 0, J factors in (0, 1)).
//!
//! Properties:
//! - every reported PSS satisfies the five PSS equations: its reported
//!   scaled residual and one recomputed here from `pss_residual_with_scale`
//!   are below 1e-9;
//! - with no lateral control (and no pitch-rate lateral moments) the set is
//!   invariant under (p, r, beta) -> (-p, -r, -beta);
//! - the set does not depend on the alpha grid (the default step, 0.25 deg,
//!   vs 0.1 deg: same count, same states to 1e-7);
//! - arbitrary finite controls within +-90 deg: no panic, `Ok`, and no NaN or
//!   infinity anywhere in the output.
//!
//! Run: `cargo test --test properties` (28 cases per property; a few seconds
//! in debug); `cargo test --release --test properties` runs 1000 per
//! property. On failure proptest prints the minimal input and records the
//! seed in `tests/properties.proptest-regressions`. Any count:
//! `PROPTEST_CASES=N cargo test --release --test properties`.

use jumpcalc::model::equations::pss_residual_with_scale;
use jumpcalc::model::{
    AlphaDerivs, BetaDerivs, Controls, Curve, Model, ModelOptions, PitchDerivs, RollDerivs, State5,
    YawDerivs, DEG,
};
use jumpcalc::pss::{find_all, PssOptions, PssSet};
use proptest::prelude::*;

/// Cases per property unless PROPTEST_CASES says otherwise: 28 in a debug
/// build (the quick run of `cargo test`), 1000 in release, where the manual
/// large runs found the solver misses recorded in
/// `tests/properties.proptest-regressions` (issue 24 item 6).
const CASES: u32 = if cfg!(debug_assertions) { 28 } else { 1000 };

fn config() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(CASES);
    ProptestConfig {
        cases,
        max_shrink_iters: 200,
        ..ProptestConfig::default()
    }
}

/// Plausible value ranges (plain dimensional derivatives, 1/s or 1/s^2 per
/// rad), in the order of `build`.
const RANGES: [(f64, f64); 29] = [
    (0.6, 0.9),     // jx = (Iz - Iy) / Ix
    (0.8, 0.98),    // jy = (Iz - Ix) / Iy
    (0.5, 0.8),     // jz = (Iy - Ix) / Iz
    (0.03, 0.07),   // g/V
    (-30.0, -5.0),  // roll.beta
    (-3.0, -0.4),   // roll.p
    (-0.1, 0.1),    // roll.q
    (0.0, 1.5),     // roll.r
    (2.0, 30.0),    // roll.da
    (0.0, 5.0),     // roll.dr
    (-0.3, 0.3),    // pitch.constant
    (-8.0, -2.0),   // pitch.alpha
    (-1.0, -0.3),   // pitch.q
    (-0.2, 0.0),    // pitch.alphadot
    (-9.0, -6.0),   // pitch.de
    (0.5, 7.0),     // yaw.beta
    (-0.05, 0.05),  // yaw.p
    (-0.05, 0.05),  // yaw.q
    (-0.6, -0.1),   // yaw.r
    (-0.3, 0.8),    // yaw.da
    (-3.0, -1.5),   // yaw.dr
    (-0.03, 0.03),  // alpha.constant
    (-0.8, -0.3),   // alpha.alpha
    (-0.08, -0.02), // alpha.de
    (-0.2, -0.05),  // beta.beta
    (-0.01, 0.01),  // beta.p
    (0.0, 0.01),    // beta.r
    (0.0, 0.01),    // beta.da
    (0.0, 0.03),    // beta.dr
];

/// One random aircraft: for each derivative a value in its range at alpha =
/// 0 and (when `smooth`) alpha and alpha^2 terms small enough that the
/// derivative keeps its sign over the search range |alpha| <= 1.05 rad.
#[derive(Debug, Clone)]
struct Plane {
    base: [f64; 29],
    /// (c1, c2) as fractions of the half-width of the range, in [-0.4, 0.4].
    shape: Vec<(f64, f64)>,
    smooth: bool,
}

fn plane(smooth: bool) -> impl Strategy<Value = Plane> {
    let base = RANGES.map(|(lo, hi)| lo..=hi);
    let shape = proptest::collection::vec((-0.4f64..=0.4, -0.4f64..=0.4), 29);
    (base, shape).prop_map(move |(base, shape)| Plane {
        base,
        shape,
        smooth,
    })
}

fn any_plane() -> impl Strategy<Value = Plane> {
    prop_oneof![plane(false), plane(true)]
}

impl Plane {
    /// The curve of derivative `i` (index 0-3 are the J factors and g/V).
    fn curve(&self, i: usize) -> Curve {
        let v = self.base[i];
        if !self.smooth {
            return Curve::Const(v);
        }
        // Keep the sign: over |alpha| <= 1.05 rad the alpha and alpha^2
        // terms change the value by at most 0.4 (1.05 + 1.1025) |v| / 2.2,
        // i.e. < 0.4 |v|. Mixed-sign ranges vary by up to 0.2 of the range.
        let (lo, hi) = RANGES[i];
        let room = if lo >= 0.0 || hi <= 0.0 {
            v.abs() / 2.2
        } else {
            (hi - lo) / 4.0
        };
        let (a, b) = self.shape[i];
        Curve::Poly(vec![v, a * room, b * room])
    }

    fn build(&self, mirror: bool) -> Model {
        let c = |i| self.curve(i);
        let zero = Curve::Const(0.0);
        Model {
            jx: self.base[0],
            jy: self.base[1],
            jz: self.base[2],
            g_over_v: self.base[3],
            roll: RollDerivs {
                beta: c(4),
                p: c(5),
                q: if mirror { zero.clone() } else { c(6) },
                r: c(7),
                da: c(8),
                dr: c(9),
            },
            pitch: PitchDerivs {
                constant: c(10),
                alpha: c(11),
                q: c(12),
                alphadot: c(13),
                de: c(14),
            },
            yaw: YawDerivs {
                beta: c(15),
                p: c(16),
                q: if mirror { zero } else { c(17) },
                r: c(18),
                da: c(19),
                dr: c(20),
            },
            alpha: AlphaDerivs {
                constant: c(21),
                alpha: c(22),
                de: c(23),
            },
            beta: BetaDerivs {
                beta: c(24),
                p: c(25),
                r: c(26),
                da: c(27),
                dr: c(28),
            },
        }
    }
}

fn model_options() -> impl Strategy<Value = ModelOptions> {
    any::<bool>().prop_map(|qr| ModelOptions {
        qr_term: qr,
        ..Default::default()
    })
}

/// The shipped default alpha step (what the page and the CLI use).
fn default_step() -> f64 {
    PssOptions::default().alpha_step_deg
}

fn options(step: f64) -> PssOptions {
    PssOptions {
        alpha_range_deg: (-30.0, 60.0),
        alpha_step_deg: step,
        ..Default::default()
    }
}

fn solve(m: &Model, o: &ModelOptions, u: &Controls, step: f64) -> PssSet {
    find_all(m, o, u, &options(step)).expect("find_all on valid options")
}

fn states(set: &PssSet) -> Vec<State5> {
    set.states.iter().map(|s| s.state).collect()
}

fn same(a: &State5, b: &State5, tol: f64) -> bool {
    a.to_array()
        .iter()
        .zip(b.to_array().iter())
        .all(|(x, y)| (x - y).abs() <= tol)
}

fn mirror(x: &State5) -> State5 {
    State5 {
        r: -x.r,
        q: x.q,
        alpha: x.alpha,
        beta: -x.beta,
        p: -x.p,
    }
}

fn fmt(x: &State5) -> String {
    format!(
        "alpha={:.12} deg p={:.15} q={:.15} r={:.15} beta={:.15}",
        x.alpha / DEG,
        x.p,
        x.q,
        x.r,
        x.beta
    )
}

/// Largest |equation| / (sum of |terms| + 1e-300) of the five PSS equations,
/// recomputed here with the model's `pss_residual_with_scale` (plain curve
/// evaluation, no floor). It checks the number the solver reports, not the
/// equations themselves: the solver's residual is built on the same function
/// (`pss::solve::residuals_at` calls `pss_residual_at`).
fn recomputed_residual(m: &Model, o: &ModelOptions, x: &State5, u: &Controls) -> f64 {
    let (f, s) = pss_residual_with_scale(m, o, x, u);
    (0..5)
        .map(|i| {
            if f[i] == 0.0 {
                0.0
            } else {
                f[i].abs() / s[i].max(1e-300)
            }
        })
        .fold(0.0, f64::max)
}

/// The longitudinal trim function T(alpha) of the symmetric PSS (p = r =
/// beta = 0): Eq. (2) with q from Eq. (3), q = -(z0 + z_de de + g/V cos theta0).
fn trim_function(m: &Model, o: &ModelOptions, u: &Controls, alpha: f64) -> f64 {
    let c = m.coeffs(alpha);
    let z0 = c.z0 + c.z_de * u.de_rad + o.pss_gravity(m);
    c.m0 + c.m_de * u.de_rad - c.m_q * z0
}

/// A regular-range control setting (deg).
fn controls() -> impl Strategy<Value = Controls> {
    (-10.0f64..=5.0, -30.0f64..=30.0, -5.0f64..=5.0)
        .prop_map(|(de, da, dr)| Controls::from_deg(de, da, dr))
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn every_pss_satisfies_the_five_equations(
        p in any_plane(),
        o in model_options(),
        u in controls(),
    ) {
        let m = p.build(false);
        let set = solve(&m, &o, &u, default_step());
        for s in &set.states {
            prop_assert!(s.residual < 1e-9, "reported residual {} at {}", s.residual, fmt(&s.state));
            let r = recomputed_residual(&m, &o, &s.state, &u);
            prop_assert!(r < 1e-9, "recomputed residual {} at {}", r, fmt(&s.state));
        }
    }

    #[test]
    fn mirror_symmetry_without_lateral_controls(
        p in any_plane(),
        o in model_options(),
        de in -10.0f64..=5.0,
    ) {
        let m = p.build(true);
        let u = Controls::from_deg(de, 0.0, 0.0);
        let xs = states(&solve(&m, &o, &u, default_step()));
        // Every sign change of T(alpha) (Eqs. (2)-(3)) between 1-deg samples of
        // the alpha range holds a symmetric trim, so there are at least as many;
        // some aircraft trim outside the range (the regression 7842...: T > 0
        // from -30 to 60 deg, no trim to find).
        let (lo, hi) = options(default_step()).alpha_range_deg;
        let t: Vec<f64> = (0..=(hi - lo) as usize)
            .map(|k| trim_function(&m, &o, &u, (lo + k as f64) * DEG))
            .collect();
        let changes = t.windows(2).filter(|w| w[0] * w[1] < 0.0).count();
        let trims = xs
            .iter()
            .filter(|x| x.p.abs() < 1e-12 && x.r.abs() < 1e-12 && x.beta.abs() < 1e-12)
            .count();
        prop_assert!(
            trims >= changes,
            "{trims} symmetric trims among {} states, but T changes sign {changes} times", xs.len()
        );
        for x in &xs {
            prop_assert!(
                xs.iter().any(|y| same(y, &mirror(x), 1e-9)),
                "no mirror image of {} in {} states", fmt(x), xs.len()
            );
        }
    }

    #[test]
    fn alpha_grid_density_does_not_change_the_set(
        p in any_plane(),
        o in model_options(),
        u in controls(),
    ) {
        let m = p.build(false);
        let coarse = states(&solve(&m, &o, &u, default_step()));
        let fine = states(&solve(&m, &o, &u, 0.1));
        for x in &fine {
            prop_assert!(
                coarse.iter().any(|y| same(x, y, 1e-7)),
                "step 0.1 finds {} that the default step does not ({} vs {} states)",
                fmt(x), fine.len(), coarse.len()
            );
        }
        for x in &coarse {
            prop_assert!(
                fine.iter().any(|y| same(x, y, 1e-7)),
                "the default step finds {} that step 0.1 does not ({} vs {} states)",
                fmt(x), coarse.len(), fine.len()
            );
        }
        prop_assert_eq!(coarse.len(), fine.len());
    }

    #[test]
    fn arbitrary_finite_controls_give_finite_output(
        p in any_plane(),
        o in model_options(),
        de in -90.0f64..=90.0,
        da in -90.0f64..=90.0,
        dr in -90.0f64..=90.0,
    ) {
        let m = p.build(false);
        let u = Controls::from_deg(de, da, dr);
        let set = find_all(&m, &o, &u, &options(default_step()));
        prop_assert!(set.is_ok(), "find_all failed: {:?}", set.err());
        let set = set.unwrap();
        for s in &set.states {
            let x = s.state.to_array();
            prop_assert!(x.iter().all(|v| v.is_finite()), "non-finite state {}", fmt(&s.state));
            prop_assert!(s.residual.is_finite());
            prop_assert!(s.max_real_part.is_finite(), "max_real_part {}", s.max_real_part);
            prop_assert!(
                s.eigenvalues.iter().all(|(re, im)| re.is_finite() && im.is_finite()),
                "eigenvalues {:?}", s.eigenvalues
            );
        }
    }
}
