//! Tests of the eigenvalues: against the EISPACK port (`eispack_ref`) and
//! nalgebra's Schur decomposition on random, hard and PSS stability matrices.

#![allow(clippy::needless_range_loop)] // matrix index loops

use super::eispack_ref::hqr5_eispack;
use super::*;

/// [`eig5`]'s QR iteration alone (no Newton polish), unsorted, and its sweeps.
pub(crate) fn hqr5(a0: &Mat5, amax: f64) -> Option<([(f64, f64); 5], usize)> {
    if amax == 0.0 {
        return Some(([(0.0, 0.0); 5], 0));
    }
    let (h, _, inv) = scaled_hessenberg(a0, amax);
    let (mut ev, sweeps) = qr_hess(h, 0.0)?;
    for z in ev.iter_mut() {
        *z = (z.0 * inv, z.1 * inv);
    }
    Some((ev, sweeps))
}

/// Newton's method of [`eig5_near`] from `near` alone (None: it falls back).
pub(crate) fn newton5(a0: &Mat5, amax: f64, near: &[(f64, f64)]) -> Option<[(f64, f64); 5]> {
    let (h, s, _) = scaled_hessenberg(a0, amax);
    newton_hess(&h, near, s)
}

/// Whether [`eig5`] takes the Newton route (rough QR, then Newton) for `a`.
pub(crate) fn rough_then_newton(a: &Mat5, amax: f64) -> Option<[(f64, f64); 5]> {
    let (h, _, _) = scaled_hessenberg(a, amax);
    let (rough, _) = qr_hess(h, LOOSE)?;
    newton_hess(&h, &rough, 1.0)
}

pub(crate) fn amax_of(a: &Mat5) -> f64 {
    a.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()))
}

#[test]
fn hqr_eigenvalues_equal_the_schur_decomposition() {
    // deterministic pseudo-random matrices of several kinds
    let mut rnd = crate::testutil::uniform(12345);
    for case in 0..3000 {
        let mut a = [[0.0; 5]; 5];
        for row in a.iter_mut() {
            for v in row.iter_mut() {
                *v = rnd() * if case % 3 == 0 { 100.0 } else { 1.0 };
            }
        }
        if case % 4 == 1 {
            // block structure and exact zeros, as in the stability matrices
            a[2][0] = 0.0;
            a[1][3] = 0.0;
            a[2][1] = 1.0;
        }
        if case % 5 == 2 {
            a[4] = [0.0; 5];
        }
        let h = hqr5(&a, amax_of(&a)).expect("converges").0;
        let mut h = h.to_vec();
        h.sort_by(|x, y| y.0.total_cmp(&x.0).then(y.1.total_cmp(&x.1)));
        let s = eig5_schur(&a).unwrap();
        let scale = a.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
        for (x, y) in h.iter().zip(&s) {
            assert!(
                (x.0 - y.0).abs() + (x.1 - y.1).abs() < 1e-8 * scale,
                "case {case}: {h:?} {s:?}"
            );
        }
    }
    // the PSS stability matrices of a sweep
    let ac = crate::parse_aircraft(crate::presets::preset("paper-fighter").unwrap()).unwrap();
    let po = crate::pss::PssOptions {
        alpha_range_deg: ac.alpha_range_deg,
        ..Default::default()
    };
    let mo = crate::model::ModelOptions::default();
    let mut n = 0;
    for k in 0..=30 {
        let u = Controls::from_deg(4.0, k as f64, 0.0);
        for p in crate::pss::find_all(&ac.model, &mo, &u, &po)
            .unwrap()
            .states
        {
            let j = crate::model::equations::jacobian(
                &ac.model,
                &mo,
                &p.state,
                &u,
                JacobianKind::Exact,
            );
            let s = eig5_schur(&j).unwrap();
            let so = StabilityOptions::default();
            assert_eq!(classify(&p.eigenvalues, &so), classify(&s, &so));
            for (x, y) in p.eigenvalues.iter().zip(&s) {
                assert!((x.0 - y.0).abs() + (x.1 - y.1).abs() < 1e-9 * (1.0 + y.0.abs()));
            }
            n += 1;
        }
    }
    assert!(n > 100);
}

#[test]
fn eigenvalues_of_a_known_matrix() {
    // block diag: [[-1, 2], [-2, -1]] (-1 +- 2i), 0.5, -3, -4
    let mut a = [[0.0; 5]; 5];
    a[0][0] = -1.0;
    a[0][1] = 2.0;
    a[1][0] = -2.0;
    a[1][1] = -1.0;
    a[2][2] = 0.5;
    a[3][3] = -3.0;
    a[4][4] = -4.0;
    let ev = eig5(&a).unwrap();
    assert!((ev[0].0 - 0.5).abs() < 1e-12 && ev[0].1.abs() < 1e-12);
    assert!((ev[1].0 + 1.0).abs() < 1e-12 && (ev[1].1.abs() - 2.0).abs() < 1e-12);
    let so = StabilityOptions::default();
    assert_eq!(classify(&ev, &so).0, Stability::Divergent);
    a[2][2] = -0.5;
    let ev = eig5(&a).unwrap();
    assert_eq!(classify(&ev, &so), (Stability::Stable, true));
    a[0][0] = 0.05;
    a[1][1] = 0.05;
    let ev = eig5(&a).unwrap();
    assert_eq!(classify(&ev, &so), (Stability::Oscillatory, true));
    a[0][0] = 0.5;
    a[1][1] = 0.5;
    let ev = eig5(&a).unwrap();
    assert_eq!(classify(&ev, &so), (Stability::Oscillatory, false));
    a[0][0] = f64::NAN;
    assert!(eig5(&a).is_none());
}

// ---- accuracy against the EISPACK port and nalgebra's Schur decomposition ----

fn fro(a: &Mat5) -> f64 {
    a.iter().flatten().map(|v| v * v).sum::<f64>().sqrt()
}

fn dist(x: (f64, f64), y: (f64, f64)) -> f64 {
    (x.0 - y.0).hypot(x.1 - y.1)
}

/// The permutation p minimising max_i |x[i] - y[p[i]]|.
fn best_match(x: &[(f64, f64)], y: &[(f64, f64)]) -> [usize; 5] {
    fn go(
        k: usize,
        p: &mut [usize; 5],
        x: &[(f64, f64)],
        y: &[(f64, f64)],
        best: &mut (f64, [usize; 5]),
    ) {
        if k == 5 {
            let e = (0..5).map(|i| dist(x[i], y[p[i]])).fold(0.0, f64::max);
            if e < best.0 {
                *best = (e, *p);
            }
            return;
        }
        for i in k..5 {
            p.swap(k, i);
            go(k + 1, p, x, y, best);
            p.swap(k, i);
        }
    }
    let mut best = (f64::INFINITY, [0, 1, 2, 3, 4]);
    go(0, &mut [0, 1, 2, 3, 4], x, y, &mut best);
    best.1
}

/// Backward error of an eigenvalue: the smallest singular value of A - z I over |A|_F.
pub(crate) fn backward_error(a: &Mat5, z: (f64, f64)) -> f64 {
    use nalgebra::Complex;
    let m = nalgebra::Matrix5::from_fn(|i, j| {
        Complex::new(
            a[i][j] - if i == j { z.0 } else { 0.0 },
            if i == j { -z.1 } else { 0.0 },
        )
    });
    let sv = m.singular_values();
    sv.iter().fold(f64::INFINITY, |m, v| m.min(*v)) / fro(a)
}

/// Compare the eigenvalues `x` with the reference `y` of `a`: simple ones (no other
/// reference eigenvalue within 1e-3 |A|) to `tol` |A|, clusters of k by their mean
/// to `tol` |A| and each member to 10 eps^(1/k) |A| (a defective block of order k
/// moves by eps^(1/k) under rounding). Returns the largest error of a simple one / |A|.
fn compare(a: &Mat5, x: &[(f64, f64)], y: &[(f64, f64)], tol: f64, what: &str) -> f64 {
    let n = fro(a).max(f64::MIN_POSITIVE);
    let p = best_match(x, y);
    let mut inv = [0usize; 5];
    for (i, &pi) in p.iter().enumerate() {
        inv[pi] = i;
    }
    // clusters of the reference (single linkage)
    let mut cl = [0usize, 1, 2, 3, 4];
    for _ in 0..5 {
        for i in 0..5 {
            for j in 0..5 {
                if dist(y[i], y[j]) < 1e-3 * n {
                    let c = cl[i].min(cl[j]);
                    cl[i] = c;
                    cl[j] = c;
                }
            }
        }
    }
    let mut worst: f64 = 0.0;
    for c in 0..5 {
        let members: Vec<usize> = (0..5).filter(|&j| cl[j] == c).collect();
        let k = members.len();
        if k == 0 {
            continue;
        }
        let mean = |v: &dyn Fn(usize) -> (f64, f64)| {
            let s = members
                .iter()
                .fold((0.0, 0.0), |s, &j| (s.0 + v(j).0, s.1 + v(j).1));
            (s.0 / k as f64, s.1 / k as f64)
        };
        let my = mean(&|j| y[j]);
        let mx = mean(&|j| x[inv[j]]);
        let e = dist(mx, my) / n;
        assert!(
            e <= tol,
            "{what}: cluster {members:?} mean off by {e:e} |A|: {x:?} vs {y:?}"
        );
        if k == 1 {
            worst = worst.max(e);
        }
        for &j in &members {
            let e = dist(x[inv[j]], y[j]) / n;
            let bound = if k == 1 {
                tol
            } else {
                10.0 * f64::EPSILON.powf(1.0 / k as f64)
            };
            assert!(
                e <= bound,
                "{what}: eigenvalue {j} off by {e:e} |A|: {x:?} vs {y:?}"
            );
        }
    }
    worst
}

/// Statistics of [`check`]: matrices, largest error of a simple eigenvalue against the
/// EISPACK port and against Schur, largest backward error (all relative to |A|_F).
#[derive(Default, Debug)]
struct Stats {
    n: usize,
    vs_old: f64,
    vs_schur: f64,
    backward: f64,
}

/// eig5 against the EISPACK port and Schur on one matrix; sorted like eig5, conjugate
/// pairs exact, backward error of each eigenvalue below 1e-13 |A|.
/// Sorted by real part descending, and every complex eigenvalue comes
/// with its exact conjugate.
fn assert_sorted_with_conjugates(ev: &[(f64, f64)], what: &str) {
    for w in ev.windows(2) {
        assert!(w[0].0 >= w[1].0, "{what}: not sorted: {ev:?}");
    }
    for z in ev {
        assert!(
            z.1 == 0.0 || ev.iter().any(|w| w.0 == z.0 && w.1 == -z.1),
            "{what}: {ev:?}"
        );
    }
}

fn check(a: &Mat5, st: &mut Stats, what: &str) -> [(f64, f64); 5] {
    let new = eig5_array(a).expect("finite");
    assert_eq!(eig5(a).unwrap(), new.to_vec());
    let mut old = match hqr5_eispack(a) {
        Some(e) => e,
        None => schur5(a).unwrap(),
    };
    sort_desc(&mut old);
    let sch = eig5_schur(a).unwrap();
    assert_sorted_with_conjugates(&new, what);
    for z in &new {
        if fro(a) > 0.0 {
            st.backward = st.backward.max(backward_error(a, *z));
        }
    }
    assert!(
        st.backward <= 1e-13,
        "{what}: backward error {:e}: {new:?}",
        st.backward
    );
    st.vs_old = st.vs_old.max(compare(a, &new, &old, 1e-10, what));
    st.vs_schur = st.vs_schur.max(compare(a, &new, &sch, 1e-10, what));
    st.n += 1;
    new
}

fn random_matrix(rnd: &mut impl FnMut() -> f64, scale: f64) -> Mat5 {
    let mut a = [[0.0; 5]; 5];
    for v in a.iter_mut().flatten() {
        *v = rnd() * scale;
    }
    a
}

fn mul(a: &Mat5, b: &Mat5) -> Mat5 {
    let mut c = [[0.0; 5]; 5];
    for i in 0..5 {
        for j in 0..5 {
            c[i][j] = (0..5).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

fn transpose(a: &Mat5) -> Mat5 {
    let mut t = [[0.0; 5]; 5];
    for i in 0..5 {
        for j in 0..5 {
            t[i][j] = a[j][i];
        }
    }
    t
}

/// A random orthogonal matrix (Gram-Schmidt on random columns).
fn random_orthogonal(rnd: &mut impl FnMut() -> f64) -> Mat5 {
    let mut q = random_matrix(rnd, 1.0);
    for j in 0..5 {
        for _ in 0..2 {
            for k in 0..j {
                let d: f64 = (0..5).map(|i| q[i][j] * q[i][k]).sum();
                for i in 0..5 {
                    q[i][j] -= d * q[i][k];
                }
            }
        }
        let n = (0..5).map(|i| q[i][j] * q[i][j]).sum::<f64>().sqrt();
        for row in q.iter_mut() {
            row[j] /= n;
        }
    }
    q
}

/// Q t Q^T for a random orthogonal Q.
fn rotated(rnd: &mut impl FnMut() -> f64, t: &Mat5) -> Mat5 {
    let q = random_orthogonal(rnd);
    mul(&mul(&q, t), &transpose(&q))
}

#[test]
fn eig5_agrees_with_the_eispack_port_and_schur_on_random_matrices() {
    let mut rnd = crate::testutil::uniform(2024);
    let mut st = Stats::default();
    for case in 0..3000 {
        let mut a = random_matrix(&mut rnd, if case % 3 == 0 { 100.0 } else { 1.0 });
        match case % 7 {
            1 => {
                // block structure and exact zeros, as in the stability matrices
                a[2][0] = 0.0;
                a[3][1] = 0.0;
                a[2][1] = 1.0;
            }
            2 => a[case % 5] = [0.0; 5],
            3 => {
                for row in a.iter_mut() {
                    row[case % 5] = 0.0;
                }
            }
            4 => {
                // already (upper) Hessenberg, or triangular
                for i in 0..5usize {
                    for j in 0..i.saturating_sub(case % 2) {
                        a[i][j] = 0.0;
                    }
                }
            }
            5 => {
                // graded
                for i in 0..5 {
                    for j in 0..5 {
                        a[i][j] *= 10f64.powi(i as i32 - j as i32);
                    }
                }
            }
            _ => {}
        }
        let ev = check(&a, &mut st, &format!("random case {case}"));
        // exact power-of-two scaling: the same eigenvalues, scaled exactly
        let k = [-700, -30, 1, 40, 600][case % 5];
        let f = 2f64.powi(k);
        let mut b = a;
        for v in b.iter_mut().flatten() {
            *v *= f;
        }
        let evb = eig5_array(&b).unwrap();
        for (x, y) in ev.iter().zip(&evb) {
            assert_eq!((x.0 * f, x.1 * f), *y, "case {case}, scale 2^{k}");
        }
    }
    let by_newton = (0..3000)
        .filter(|_| {
            let a = random_matrix(&mut rnd, 1.0);
            rough_then_newton(&a, amax_of(&a)).is_some()
        })
        .count();
    println!("random: {st:?}, {by_newton} of 3000 more by Newton");
    assert!(by_newton > 2000, "{by_newton}");
    assert!(st.vs_old <= 1e-12 && st.vs_schur <= 1e-12, "{st:?}");
}

#[test]
fn eig5_agrees_with_the_eispack_port_and_schur_on_hard_matrices() {
    let mut rnd = crate::testutil::uniform(77);
    let mut st = Stats::default();
    let diag = |d: [f64; 5]| {
        let mut t = [[0.0; 5]; 5];
        for i in 0..5 {
            t[i][i] = d[i];
        }
        t
    };
    // eigenvalue sets: repeated, near-repeated, zero, complex repeated
    let sets: [[f64; 5]; 7] = [
        [1.0, 1.0, 1.0, -2.0, 3.0],
        [2.0; 5],
        [0.0, 0.0, 0.0, 1.0, -1.0],
        [1.0, 1.0 + 1e-9, 1.0 - 1e-9, -0.5, -0.5 + 1e-12],
        [-24.0, -0.6, -0.6, 0.09, 0.09],
        [1e-12, -1e-12, 1.0, 2.0, 1e-300],
        [0.0; 5],
    ];
    for (s, d) in sets.iter().enumerate() {
        for rep in 0..20 {
            let a = rotated(&mut rnd, &diag(*d));
            check(&a, &mut st, &format!("set {s} rep {rep}"));
        }
    }
    let jordan = |blocks: &[(usize, f64)]| {
        let mut t = [[0.0; 5]; 5];
        let mut i = 0;
        for &(k, lam) in blocks {
            for j in 0..k {
                t[i + j][i + j] = lam;
                if j + 1 < k {
                    t[i + j][i + j + 1] = 1.0;
                }
            }
            i += k;
        }
        t
    };
    let pair = |re: f64, im: f64| [[re, im], [-im, re]];
    let blocks = [
        jordan(&[(2, 1.0), (3, -0.5)]),
        jordan(&[(5, 0.0)]),
        jordan(&[(2, 0.0), (2, 0.0), (1, 3.0)]),
        jordan(&[(3, 2.0), (1, 2.0), (1, -1.0)]),
        jordan(&[(4, -1.0), (1, 0.5)]),
    ];
    for (s, t) in blocks.iter().enumerate() {
        for rep in 0..20 {
            let a = if rep == 0 { *t } else { rotated(&mut rnd, t) };
            check(&a, &mut st, &format!("jordan {s} rep {rep}"));
        }
    }
    // repeated complex pairs, exactly and nearly, plus a real one
    for (re2, im2) in [
        (-1.0, 2.0),
        (-1.0 + 1e-9, 2.0),
        (-1.0, 2.0 + 1e-7),
        (0.0, 1e-6),
    ] {
        let mut t = [[0.0; 5]; 5];
        let (p, q) = (pair(-1.0, 2.0), pair(re2, im2));
        for i in 0..2 {
            for j in 0..2 {
                t[i][j] = p[i][j];
                t[2 + i][2 + j] = q[i][j];
            }
        }
        t[4][4] = -1.0;
        t[0][2] = 1.0; // coupling: defective where the pairs coincide
        for rep in 0..20 {
            let a = rotated(&mut rnd, &t);
            check(&a, &mut st, &format!("pairs ({re2}, {im2}) rep {rep}"));
        }
    }
    // companion matrices of polynomials with multiple roots: (x-1)^2 (x+2)^3, x^5 - 1e-10
    for c in [
        [-4.0, -2.0, 12.0, 16.0, -(-8.0)],
        [0.0, 0.0, 0.0, 0.0, 1e-10],
    ] {
        let mut a = [[0.0; 5]; 5];
        a[0] = c;
        for i in 1..5 {
            a[i][i - 1] = 1.0;
        }
        check(&a, &mut st, &format!("companion {c:?}"));
        check(&transpose(&a), &mut st, &format!("companion^T {c:?}"));
    }
    // rank one, zero rows and columns, a single nonzero entry
    for rep in 0..50 {
        let u = random_matrix(&mut rnd, 1.0)[0];
        let v = random_matrix(&mut rnd, 1.0)[0];
        let mut a = [[0.0; 5]; 5];
        for i in 0..5 {
            for j in 0..5 {
                a[i][j] = u[i] * v[j];
            }
        }
        check(&a, &mut st, &format!("rank one {rep}"));
        let mut b = [[0.0; 5]; 5];
        b[rep % 5][(rep / 5) % 5] = u[0];
        check(&b, &mut st, &format!("single entry {rep}"));
    }
    // huge and tiny scales (Schur's own scale handling is compared after unscaling)
    for rep in 0..50 {
        let a = random_matrix(&mut rnd, 1.0);
        let ev = eig5_array(&a).unwrap();
        for f in [1e300, 1e-300, 1e-310, f64::MAX / 4.0] {
            let mut b = a;
            for v in b.iter_mut().flatten() {
                *v *= f;
            }
            let evb = eig5_array(&b).unwrap();
            let unscaled: Vec<(f64, f64)> = evb.iter().map(|z| (z.0 / f, z.1 / f)).collect();
            // entries of 1e-310 are subnormal: they carry fewer digits
            let tol = if f < 1e-307 { 1e-3 } else { 1e-13 };
            compare(&a, &unscaled, &ev, tol, &format!("scale {f:e} rep {rep}"));
        }
    }
    println!("hard: {st:?}");
    // the exact-eigenvalue cases above are the QR iteration's: check that it
    // also takes those the rough pass would hand to Newton
    let mut rnd = crate::testutil::uniform(78);
    for rep in 0..200 {
        let a = rotated(&mut rnd, &diag([1.0, -1.0, 0.5, 2.0 + rep as f64, -3.0]));
        let (ev, _) = hqr5(&a, amax_of(&a)).unwrap();
        let mut ev = ev;
        sort_desc(&mut ev);
        compare(&a, &eig5_array(&a).unwrap(), &ev, 1e-13, "rotated diagonal");
    }
}

/// The stability matrices of every PSS found at a few controls of both preset aircraft.
fn pss_matrices() -> Vec<Mat5> {
    let mut out = Vec::new();
    for name in ["paper-fighter", "f16"] {
        let ac = crate::parse_aircraft(crate::presets::preset(name).unwrap()).unwrap();
        let po = crate::pss::PssOptions {
            alpha_range_deg: ac.alpha_range_deg,
            ..Default::default()
        };
        for qr in [false, true] {
            let mo = ModelOptions {
                qr_term: qr,
                ..Default::default()
            };
            for de in [-10.8, -2.8, 4.0] {
                for k in 0..=15 {
                    let u =
                        Controls::from_deg(de, 2.0 * k as f64, if k % 3 == 0 { 0.0 } else { 2.0 });
                    for p in crate::pss::find_all(&ac.model, &mo, &u, &po)
                        .unwrap()
                        .states
                    {
                        for kind in [JacobianKind::Exact, JacobianKind::Paper] {
                            out.push(crate::model::equations::jacobian(
                                &ac.model, &mo, &p.state, &u, kind,
                            ));
                        }
                    }
                }
            }
        }
    }
    out
}

#[test]
fn eig5_agrees_with_the_eispack_port_and_schur_on_pss_stability_matrices() {
    let so = StabilityOptions::default();
    let mut st = Stats::default();
    let mut by_newton = 0;
    for (k, a) in pss_matrices().iter().enumerate() {
        let ev = check(a, &mut st, &format!("PSS matrix {k}"));
        if rough_then_newton(a, amax_of(a)).is_some() {
            by_newton += 1;
        }
        let mut old = hqr5_eispack(a).unwrap();
        sort_desc(&mut old);
        assert_eq!(classify(&ev, &so), classify(&old, &so), "PSS matrix {k}");
        assert_eq!(
            classify(&ev, &so),
            classify(&eig5_schur(a).unwrap(), &so),
            "PSS matrix {k}"
        );
    }
    println!("PSS: {st:?}, {by_newton} by Newton");
    assert!(
        st.n > 1000 && by_newton as f64 > 0.95 * st.n as f64,
        "{st:?} {by_newton}"
    );
}

#[test]
fn eig5_of_non_finite_matrices_is_none() {
    let mut rnd = crate::testutil::uniform(5);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for k in 0..25 {
            let mut a = random_matrix(&mut rnd, 1.0);
            a[k / 5][k % 5] = bad;
            assert!(eig5(&a).is_none() && eig5_array(&a).is_none());
            assert!(eig5_schur(&a).is_none());
        }
    }
    // finite entries whose sum overflows are fine
    let mut a = [[0.0; 5]; 5];
    a[0] = [f64::MAX / 4.0; 5];
    let ev = eig5_array(&a).unwrap();
    assert_eq!(ev[0], (f64::MAX / 4.0, 0.0));
    assert!(
        ev[1..].iter().all(|z| z.0.abs() < 1e-300 && z.1 == 0.0),
        "{ev:?}"
    );
}

/// The stability matrices along the branches of the W2/W3-like sweeps of both
/// presets, each with the eigenvalues of the previous point of its branch.
fn path_matrices() -> Vec<(Mat5, Vec<(f64, f64)>)> {
    let mut out = Vec::new();
    for name in ["paper-fighter", "f16"] {
        let ac = crate::parse_aircraft(crate::presets::preset(name).unwrap()).unwrap();
        let po = crate::pss::PssOptions {
            alpha_range_deg: ac.alpha_range_deg,
            ..Default::default()
        };
        let so = crate::branch::SweepOptions {
            pss: po,
            ..Default::default()
        };
        for qr in [false, true] {
            let mo = ModelOptions {
                qr_term: qr,
                ..Default::default()
            };
            for de in [-2.8, 4.0, -10.8] {
                let u0 = Controls::from_deg(de, 0.0, 0.0);
                let r = crate::branch::sweep(&ac.model, &mo, &u0, &so).unwrap();
                for b in &r.branches {
                    for w in b.points.windows(2) {
                        let u = Controls::from_deg(de, w[1].control_deg, 0.0);
                        let a = crate::model::equations::jacobian(
                            &ac.model,
                            &mo,
                            &w[1].state,
                            &u,
                            JacobianKind::Exact,
                        );
                        out.push((a, w[0].eigenvalues.clone()));
                    }
                }
            }
        }
    }
    out
}

#[test]
fn eig5_near_agrees_with_eig5_along_sweep_paths() {
    let so = StabilityOptions::default();
    let (mut n, mut by_newton) = (0, 0);
    let mut worst: f64 = 0.0;
    for (k, (a, near)) in path_matrices().iter().enumerate() {
        let ev = eig5_near(a, near).unwrap();
        let reference = eig5_array(a).unwrap();
        let what = format!("path matrix {k}");
        worst = worst.max(compare(a, &ev, &reference, 1e-10, &what));
        compare(a, &ev, &eig5_schur(a).unwrap(), 1e-10, &what);
        assert_eq!(classify(&ev, &so), classify(&reference, &so), "{what}");
        for z in &ev {
            assert!(backward_error(a, *z) <= 1e-13, "{what}: {ev:?}");
        }
        if newton5(a, amax_of(a), near).is_some() {
            by_newton += 1;
        }
        n += 1;
    }
    println!("{n} path matrices, {by_newton} by Newton, worst simple eigenvalue {worst:e} |A|");
    assert!(
        n > 2000 && by_newton as f64 > 0.98 * n as f64,
        "{n} {by_newton}"
    );
    assert!(worst <= 1e-12);
}

#[test]
fn eig5_near_with_poor_or_bad_guesses_is_eig5() {
    let mut rnd = crate::testutil::uniform(99);
    let mut st = Stats::default();
    let mut by_newton = 0;
    let mut n = 0;
    let mut run = |a: &Mat5, near: &[(f64, f64)], st: &mut Stats, what: &str| {
        let ev = eig5_near(a, near).unwrap();
        let reference = check(a, st, what);
        compare(a, &ev, &reference, 1e-10, what);
        assert_sorted_with_conjugates(&ev, what);
        for z in &ev {
            if fro(a) > 0.0 {
                assert!(backward_error(a, *z) <= 1e-13, "{what}: {ev:?}");
            }
        }
        n += 1;
        if newton5(a, amax_of(a), near).is_some() {
            by_newton += 1;
        }
    };
    for case in 0..400 {
        let a = random_matrix(&mut rnd, if case % 2 == 0 { 1.0 } else { 30.0 });
        // guesses: the eigenvalues of a perturbed matrix
        for eps in [1e-8, 1e-4, 1e-2, 0.3, 3.0] {
            let mut b = a;
            for v in b.iter_mut().flatten() {
                *v += eps * rnd();
            }
            let near = eig5(&b).unwrap();
            run(&a, &near, &mut st, &format!("case {case} eps {eps}"));
        }
        // bad guesses
        let ev = eig5(&a).unwrap();
        let bad: [&[(f64, f64)]; 7] = [
            &[],
            &ev[..3],
            &[ev.as_slice(), ev.as_slice()].concat(),
            &[(0.0, 0.0); 5],
            &[(f64::NAN, 0.0); 5],
            &[
                (1e300, 1e300),
                (1e300, -1e300),
                (-1e300, 0.0),
                (0.0, 1e-300),
                (0.0, -1e-300),
            ],
            &[ev[0], ev[0], ev[0], ev[0], ev[0]],
        ];
        for (k, near) in bad.iter().enumerate() {
            run(&a, near, &mut st, &format!("case {case} bad guess {k}"));
        }
    }
    // hard matrices with their exact eigenvalues as guesses
    let mut t = [[0.0; 5]; 5];
    for i in 0..5 {
        t[i][i] = [1.0, 1.0, 1.0 + 1e-9, -2.0, 0.0][i];
    }
    t[0][1] = 1.0;
    for rep in 0..50 {
        let a = rotated(&mut rnd, &t);
        let near = [(1.0, 0.0), (1.0, 0.0), (1.0, 0.0), (0.0, 0.0), (-2.0, 0.0)];
        run(&a, &near, &mut st, &format!("defective {rep}"));
        let mut z = [[0.0; 5]; 5];
        z[rep % 5] = random_matrix(&mut rnd, 1.0)[0];
        run(&z, &near, &mut st, &format!("zero rows {rep}"));
    }
    let a = [[0.0; 5]; 5];
    assert_eq!(
        eig5_near(&a, &[(1.0, 0.0); 5]).unwrap(),
        vec![(0.0, 0.0); 5]
    );
    let mut a = random_matrix(&mut rnd, 1.0);
    a[1][2] = f64::NAN;
    assert!(eig5_near(&a, &[(1.0, 0.0); 5]).is_none());
    println!("{n} matrices, {by_newton} by Newton: {st:?}");
    assert!(by_newton > n / 3, "{n} {by_newton}");
}
