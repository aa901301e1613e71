//! The paper's statements (Young, Schy & Johnson 1978, "Results and Discussion") checked on the
//! default aircraft, the RECONSTRUCTED paper fighter (`presets/paper-fighter.json`, made from
//! `data/paper_fighter/coefficients.csv`). The paper's coefficient figures are lost, so the
//! reconstruction meets some statements exactly and others only roughly; every tolerance below
//! says how close it is (targets table in `data/paper_fighter/README.md`).
//!
//! `cargo test --test paper -- --nocapture` prints the numbers behind that table.

use jumpcalc::branch::{sweep, SweepOptions, SweepResult};
use jumpcalc::model::{Controls, ModelOptions, DEG};
use jumpcalc::pss::{find_all, PssOptions, PssSet, Stability};
use jumpcalc::Aircraft;

/// Elevators of the paper's three examples (deg) and their trim alpha (deg) and load factor.
const ONE_G: (f64, f64) = (-2.8, 5.4);
const NEG_G: (f64, f64) = (4.0, -5.1);
const POS_G: (f64, f64) = (-10.8, 16.6);

fn paper() -> Aircraft {
    jumpcalc::parse_aircraft(jumpcalc::presets::preset("paper-fighter").unwrap()).unwrap()
}

fn pss_opts(ac: &Aircraft) -> PssOptions {
    PssOptions {
        alpha_range_deg: ac.alpha_range_deg,
        ..Default::default()
    }
}

fn all(ac: &Aircraft, de: f64, da: f64) -> PssSet {
    find_all(
        &ac.model,
        &ModelOptions::default(),
        &Controls::from_deg(de, da, 0.0),
        &pss_opts(ac),
    )
    .unwrap()
}

/// Aileron 0..30 deg step 0.5 (the paper's range), the whole PSS search range.
fn run(ac: &Aircraft, de: f64) -> SweepResult {
    let so = SweepOptions {
        pss: pss_opts(ac),
        ..Default::default()
    };
    sweep(
        &ac.model,
        &ModelOptions::default(),
        &Controls::from_deg(de, 0.0, 0.0),
        &so,
    )
    .unwrap()
}

/// (da, number of PSS, number stable) at every seed aileron, counted on the traced curves
/// (a curve counts where its aileron range covers da, with the stability of its point nearest
/// to da). Unlike the seed sets of `find_all` this does not depend on the solver finding every
/// PSS at every aileron (`find_all` has known misses, see the ignored tests in tests/pss.rs).
/// The counting is `jumpcalc::cases::curve_counts`, shared with the case verdicts.
fn curve_counts(r: &SweepResult) -> Vec<(f64, usize, usize)> {
    jumpcalc::cases::curve_counts(r)
        .iter()
        .map(|c| (c.da_deg, c.count, c.stable_count))
        .collect()
}

fn print_counts(label: &str, r: &SweepResult) -> Vec<(f64, usize, usize)> {
    let cc = curve_counts(r);
    let c: Vec<String> = cc
        .iter()
        .zip(&r.seeds)
        .map(|(c, s)| format!("{:.1}:{}/{} ({})", c.0, c.1, c.2, s.count))
        .collect();
    println!(
        "{label} da:count/stable on the traced curves (find_all's count) {}",
        c.join(" ")
    );
    cc
}

#[test]
fn the_three_trims_are_exact_stable_p_zero_states() {
    let ac = paper();
    for (de, alpha) in [ONE_G, NEG_G, POS_G] {
        let set = all(&ac, de, 0.0);
        let trim = set
            .states
            .iter()
            .find(|s| s.state.p.abs() < 1e-9)
            .unwrap_or_else(|| panic!("no p = 0 PSS at de {de}"));
        assert!(
            (trim.state.alpha / DEG - alpha).abs() < 1e-3,
            "de {de}: trim alpha {}",
            trim.state.alpha / DEG
        );
        assert_eq!(trim.stability, Stability::Stable, "de {de}");
    }
}

/// Paper, Fig. 3: "there are five PSS solutions at each aileron input. The basic solution
/// (curve 1 ...) represents the only stable condition"; the basic solution "remains stable
/// for all aileron deflections" (no jump).
#[test]
fn one_g_five_pss_and_only_the_basic_stable() {
    let ac = paper();
    let r = run(&ac, ONE_G.0);
    let cc = print_counts("1 g", &r);
    assert!(r.critical.jumps.is_empty(), "{:?}", r.critical.jumps);
    let basic = r.branches.iter().find(|b| b.basic).unwrap();
    let last = basic.points.last().unwrap();
    println!(
        "1 g: basic at da {:.1}: p {:.3} rad/s, alpha {:.2} deg, beta {:.2} deg",
        last.control_deg,
        last.state.p,
        last.state.alpha / DEG,
        last.state.beta / DEG
    );
    assert!((last.control_deg - 30.0).abs() < 1e-9);
    assert!(basic
        .points
        .iter()
        .all(|p| p.stability == Stability::Stable));
    for &(da, _, stable) in &cc {
        assert_eq!(stable, 1, "da {da}: {stable} stable PSS");
    }
    // Counts, not met exactly (README target 2). On the traced curves the reconstruction has
    // five PSS from delta_a = 7.5 to 30 deg and seven below: an extra pair (p about +1.8 and
    // +2.1 rad/s, alpha 14 and 22 deg, both unstable) that meets at the alpha = 20 deg table
    // breakpoint at delta_a = 7.4 deg. (Version 1 of the data: seven up to 1 deg.) Five of
    // them, at every aileron, are the basic, the two negative-p curves at alpha 12-32 deg and a
    // pair at alpha 51-56 deg that comes from the linear extrapolation of the tables beyond 40.
    for &(da, n, _) in &cc {
        let want = if da > 7.45 { 5 } else { 7 };
        assert_eq!(n, want, "da {da}: {n} PSS on the traced curves");
    }
    // basic alpha stays far from every other curve's (the paper: "the alpha solutions are
    // still far apart at delta_a = 30 deg")
    let ca = r.critical.closest_approach.as_ref().unwrap();
    assert!(ca.distance > 0.5, "{ca:?}");
}

/// Paper, Fig. 4: "for aileron levels greater than about 20 deg, the basic solution
/// disappears, and curve 4 becomes stable. ... Since curve 4 is the only stable PSS solution
/// at large aileron deflections ..."; below: "five PSS solutions exist with only the basic
/// solution (curve 1) being stable".
#[test]
fn negative_g_basic_folds_near_20_deg_then_a_positive_alpha_branch_is_the_only_stable_one() {
    let ac = paper();
    let r = run(&ac, NEG_G.0);
    let cc = print_counts("-0.65 g", &r);
    assert_eq!(r.critical.jumps.len(), 1, "{:?}", r.critical.jumps);
    let fold = r.critical.jumps[0].control_deg;
    println!("-0.65 g: basic fold at da {fold:.3}");
    assert!((fold - 20.0).abs() < 1.5, "fold at {fold}");

    // Counts, not met (README target 3a): the paper has five below about 15 deg and seven from
    // about 16 deg to the fold. The reconstruction has seven on the traced curves from 0 to
    // the fold (the pair that folds with the basic exists from delta_a = 0) and five beyond.
    for &(da, n, _) in &cc {
        let want = if da < fold { 7 } else { 5 };
        assert_eq!(n, want, "da {da}: {n} PSS on the traced curves");
    }

    // only the basic stable well below the fold
    let second_stable_from = r
        .branches
        .iter()
        .filter(|b| !b.basic)
        .flat_map(|b| b.points.iter())
        .filter(|p| p.stability == Stability::Stable && p.control_deg < fold)
        .map(|p| p.control_deg)
        .fold(f64::INFINITY, f64::min);
    println!("-0.65 g: a second stable PSS from da {second_stable_from:.2}");
    // Not met exactly: in the reconstruction the destination branch (the paper's curve 4)
    // turns stable at delta_a = 13.6 deg, 6.4 deg before the fold, not beyond it as in the
    // paper (README target 3d; version 1 of the data: from 5 deg).
    assert!(second_stable_from > fold - 7.0, "{second_stable_from}");
    for &(da, _, stable) in cc.iter().filter(|c| c.0 < fold - 7.0) {
        assert_eq!(stable, 1, "da {da}");
    }
    let basic = r.branches.iter().find(|b| b.basic).unwrap();
    assert!(basic
        .points
        .iter()
        .filter(|p| p.control_deg < fold - 0.5)
        .all(|p| p.stability == Stability::Stable));

    // beyond the fold: exactly one stable PSS, at positive alpha (the paper's curve 4)
    let mut da = fold.ceil() + 1.0;
    while da <= 30.0 {
        let set = all(&ac, NEG_G.0, da);
        let stable: Vec<_> = set
            .states
            .iter()
            .filter(|p| p.stability == Stability::Stable)
            .collect();
        assert_eq!(stable.len(), 1, "da {da}: {} stable", stable.len());
        assert!(
            stable[0].state.alpha > 0.0 && stable[0].state.p > 1.0,
            "da {da}"
        );
        da += 2.0;
    }
    let d = r.critical.jumps[0]
        .destinations
        .iter()
        .find(|d| d.1.stability == Stability::Stable)
        .expect("a stable destination");
    println!(
        "-0.65 g: destination p {:.2} rad/s, alpha {:.2} deg",
        d.1.state.p,
        d.1.state.alpha / DEG
    );
}

/// Paper, Fig. 5: "there is a roll reversal ... in the basic solution (curve 1) and ... the
/// solution disappears for ailerons greater than about 4 deg. Also, only divergent and
/// oscillatory unstable PSS solutions exist for delta_a > 4 deg."
#[test]
fn positive_g_roll_reversal_fold_near_4_deg_and_nothing_stable_beyond() {
    let ac = paper();
    let r = run(&ac, POS_G.0);
    let cc = print_counts("2.1 g", &r);
    let j = r.critical.jumps.first().expect("basic solution must end");
    let fold = j.control_deg;
    println!("2.1 g: basic fold at da {fold:.3}");
    assert!((fold - 4.0).abs() < 1.5, "fold at {fold}");
    let basic = r.branches.iter().find(|b| b.basic).unwrap();
    let reversed = basic
        .points
        .iter()
        .filter(|p| p.control_deg > 0.25 && p.control_deg < fold);
    for p in reversed {
        assert!(p.state.p < 0.0, "da {}: p {}", p.control_deg, p.state.p);
    }
    for &(da, _, stable) in cc.iter().filter(|c| c.0 > fold) {
        assert_eq!(stable, 0, "da {da}");
    }
    assert!(j
        .destinations
        .iter()
        .all(|d| d.1.stability != Stability::Stable));
}
