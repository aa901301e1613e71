//! Tests of the N-D scattered-data decomposition (`simplex.rs`).
use super::*;

const HOLD: Extrap = Extrap {
    below: false,
    above: false,
};
const BOTH: Extrap = Extrap {
    below: true,
    above: true,
};

fn rng(seed: u64) -> impl FnMut() -> f64 {
    let mut k = seed;
    move || {
        k += 1;
        splitmix(k * 7919)
    }
}

fn affine(x: &[f64]) -> f64 {
    1.0 + x
        .iter()
        .enumerate()
        .map(|(k, v)| (k as f64 + 2.0) * v)
        .sum::<f64>()
}

/// Points of a regular grid (n per axis, spacing 1) in `dim` inputs, minus
/// those for which `drop` is true, valued by f.
fn grid(
    dim: usize,
    n: usize,
    mut drop: impl FnMut(&[f64]) -> bool,
    f: impl Fn(&[f64]) -> f64,
) -> Vec<(Vec<f64>, f64)> {
    let mut out = Vec::new();
    for k in 0..n.pow(dim as u32) {
        let x: Vec<f64> = (0..dim)
            .map(|d| ((k / n.pow(d as u32)) % n) as f64)
            .collect();
        if !drop(&x) {
            let v = f(&x);
            out.push((x, v));
        }
    }
    out
}

/// Interior points of the box [0, m]^dim reproduce an affine function; the
/// data points are returned exactly.
fn reproduces_affine(s: &Simplices, pts: &[(Vec<f64>, f64)], m: f64, seed: u64) {
    let mut r = rng(seed);
    for _ in 0..300 {
        let x: Vec<f64> = (0..s.dim).map(|_| m * r()).collect();
        let v = s.eval(&x, &vec![HOLD; s.dim]);
        assert!(
            (v - affine(&x)).abs() < 1e-11 * (1.0 + v.abs()),
            "{x:?}: {v} vs {}",
            affine(&x)
        );
    }
    for (x, v) in pts {
        assert_eq!(s.eval(x, &vec![HOLD; s.dim]), *v);
    }
}

#[test]
fn regular_grids_full_and_partial_decompose_and_reproduce_affine_data() {
    // full grids: every cell cospherical, every hull face full of coplanar points
    for (dim, n) in [(2, 6), (3, 4), (4, 3)] {
        let pts = grid(dim, n, |_| false, affine);
        let s = Simplices::new(&pts, dim).unwrap_or_else(|e| panic!("{dim}-D: {e}"));
        reproduces_affine(&s, &pts, (n - 1) as f64, dim as u64);
    }
    // a partial 3-D grid (interior and edge points missing, corners kept)
    let drop = |x: &[f64]| {
        let s: f64 = x.iter().sum();
        (s as usize % 5 == 2) && !x.iter().all(|&v| v == 0.0 || v == 4.0)
    };
    let pts = grid(3, 5, drop, affine);
    assert!(pts.len() < 125 && pts.len() > 90, "{}", pts.len());
    let s = Simplices::new(&pts, 3).unwrap();
    reproduces_affine(&s, &pts, 4.0, 7);
}

#[test]
fn the_interpolant_is_continuous_on_a_partial_grid_and_scattered_points() {
    let f = |x: &[f64]| x[0] * x[1] - 0.5 * x[2] * x[2] + x[1];
    let drop =
        |x: &[f64]| (x[0] + 2.0 * x[1] + 3.0 * x[2]) as usize % 7 == 3 && x[0] > 0.0 && x[0] < 4.0;
    let mut r = rng(99);
    let scattered: Vec<(Vec<f64>, f64)> = (0..300)
        .map(|_| {
            let x = vec![4.0 * r(), 4.0 * r(), 4.0 * r()];
            let v = f(&x);
            (x, v)
        })
        .collect();
    for pts in [grid(3, 5, drop, f), scattered] {
        let s = Simplices::new(&pts, 3).unwrap();
        // along straight lines through the box: a jump would show as a step
        // far above the gradient bound times the step
        for line in 0..8 {
            let a: Vec<f64> = (0..3).map(|_| 4.0 * r()).collect();
            let b: Vec<f64> = (0..3).map(|_| 4.0 * r()).collect();
            let steps = 1000;
            let at =
                |t: f64| -> Vec<f64> { a.iter().zip(&b).map(|(p, q)| p + t * (q - p)).collect() };
            let mut prev = s.eval(&at(0.0), &[HOLD; 3]);
            for i in 1..=steps {
                let t = i as f64 / steps as f64;
                let v = s.eval(&at(t), &[HOLD; 3]);
                assert!(v.is_finite());
                // |grad| of the data is below 20 on the box and a step is
                // below 0.007: a step of 0.5 is a jump
                if (v - prev).abs() >= 0.5 {
                    let x = at(t);
                    let mut l = vec![0.0; 4];
                    let mut best = -1e9;
                    let mut hits = Vec::new();
                    for k in 0..s.len() {
                        s.bary(k, &x, &mut l);
                        let m = l.iter().copied().fold(f64::INFINITY, f64::min);
                        best = f64::max(best, m);
                        if m >= -1e-12 {
                            hits.push((k, l.clone()));
                        }
                    }
                    panic!(
                        "n {} line {line} step {i}: {prev} -> {v} at {x:?}: {hits:?} best {best}",
                        pts.len()
                    );
                }
                prev = v;
            }
        }
        for (x, v) in &pts {
            assert_eq!(s.eval(x, &[HOLD; 3]), *v);
        }
    }
}

#[test]
fn outside_the_points_the_value_is_held_or_extrapolated_as_the_file_says() {
    let pts = grid(3, 3, |x| x == [1.0, 1.0, 1.0], affine);
    let s = Simplices::new(&pts, 3).unwrap();
    let x = [3.5, 1.0, -2.0];
    // held at the range per input: (2, 1, 0)
    assert!((s.eval(&x, &[HOLD; 3]) - affine(&[2.0, 1.0, 0.0])).abs() < 1e-12);
    // extrapolated linearly (exact for affine data)
    assert!((s.eval(&x, &[BOTH; 3]) - affine(&x)).abs() < 1e-12);
    // mixed: the first input extrapolates above, the third is held below
    let ex = [
        Extrap {
            below: false,
            above: true,
        },
        HOLD,
        HOLD,
    ];
    assert!((s.eval(&x, &ex) - affine(&[3.5, 1.0, 0.0])).abs() < 1e-12);
    assert!(s.eval(&[f64::NAN, 0.0, 0.0], &[HOLD; 3]).is_nan());
    // inside the range but outside the hull (an octahedron's corner region):
    // held near the hull, between the data's extremes
    let oct: Vec<(Vec<f64>, f64)> = [
        [1.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, -1.0],
    ]
    .iter()
    .map(|p| (p.to_vec(), affine(p)))
    .collect();
    let s = Simplices::new(&oct, 3).unwrap();
    let v = s.eval(&[0.9, 0.9, 0.9], &[HOLD; 3]);
    assert!(
        v.is_finite() && v <= affine(&[0.0, 0.0, 1.0]) + 1e-12 && v >= affine(&[-1.0, 0.0, 0.0])
    );
}

#[test]
fn flat_duplicate_and_too_many_points_are_refused() {
    let flat: Vec<(Vec<f64>, f64)> = (0..10)
        .map(|k| (vec![k as f64, (k * k % 7) as f64, 2.0], 1.0))
        .collect();
    assert!(Simplices::new(&flat, 3).unwrap_err().contains("hyperplane"));
    let mut dup = grid(3, 2, |_| false, affine);
    dup.push(dup[3].clone());
    assert!(Simplices::new(&dup, 3).unwrap_err().contains("same inputs"));
    let mut r = rng(5);
    let many: Vec<(Vec<f64>, f64)> = (0..=MAX_SIMPLEX_POINTS)
        .map(|_| (vec![r(), r(), r()], 0.0))
        .collect();
    assert!(Simplices::new(&many, 3).unwrap_err().contains("limit"));
    assert!(Simplices::new(&[(vec![0.0, 0.0, 0.0], 1.0)], 3).is_err());
    let inf = vec![(vec![0.0, 0.0, f64::INFINITY], 1.0); 5];
    assert!(Simplices::new(&inf, 3).is_err());
}

#[test]
fn partial_grids_with_random_holes_decompose() {
    // regular grids with a quarter of their points removed at random (corners
    // kept, so the hull is the box), in 2, 3 and 4 inputs, and anisotropic spacing
    for (dim, n, seeds) in [(2usize, 7usize, 20u64), (3, 5, 20), (4, 3, 12)] {
        for seed in 0..seeds {
            let mut r = rng(1000 + seed);
            let mask: Vec<bool> = (0..n.pow(dim as u32)).map(|_| r() < 0.25).collect();
            let corner = |x: &[f64]| x.iter().all(|&v| v == 0.0 || v == (n - 1) as f64);
            let mut k = 0;
            let pts = grid(
                dim,
                n,
                |x| {
                    k += 1;
                    mask[k - 1] && !corner(x)
                },
                affine,
            );
            let s = Simplices::new(&pts, dim)
                .unwrap_or_else(|e| panic!("{dim}-D seed {seed} ({} points): {e}", pts.len()));
            reproduces_affine(&s, &pts, (n - 1) as f64, seed);
            // the same grid with one input in other units (x 0.05 and x 20)
            let scale = |k: usize| [1.0, 0.05, 20.0, 3.0][k];
            let aniso: Vec<(Vec<f64>, f64)> = pts
                .iter()
                .map(|(x, _)| {
                    let y: Vec<f64> = x.iter().enumerate().map(|(k, v)| v * scale(k)).collect();
                    let v = affine(&y);
                    (y, v)
                })
                .collect();
            let s = Simplices::new(&aniso, dim)
                .unwrap_or_else(|e| panic!("{dim}-D seed {seed} scaled: {e}"));
            let mut r = rng(seed + 77);
            for _ in 0..100 {
                let x: Vec<f64> = (0..dim).map(|k| (n - 1) as f64 * scale(k) * r()).collect();
                let v = s.eval(&x, &vec![HOLD; dim]);
                assert!(
                    (v - affine(&x)).abs() < 1e-10 * (1.0 + v.abs()),
                    "{x:?}: {v}"
                );
            }
        }
    }
}
