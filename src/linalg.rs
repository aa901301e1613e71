//! Small dense solves for the hot loops (Newton correctors, continuation
//! tangents): Gaussian elimination with partial pivoting on fixed-size
//! arrays, no allocation. A little cheaper than nalgebra's general LU at
//! these sizes (callgrind, workload W2: about 24 M -> 21 M instructions for
//! the same solves), with the same failure rule: None for an exactly zero
//! pivot or a non-finite solution.

use nalgebra::{SMatrix, SVector};

/// Solve `a x = b` for a row-major N x N matrix; None if singular or not finite.
pub fn solve<const N: usize>(mut a: [[f64; N]; N], mut b: [f64; N]) -> Option<[f64; N]> {
    for col in 0..N {
        let mut piv = col;
        let mut best = a[col][col].abs();
        for (r, row) in a.iter().enumerate().skip(col + 1) {
            let v = row[col].abs();
            if v > best {
                best = v;
                piv = r;
            }
        }
        if best.is_nan() || best == 0.0 {
            return None;
        }
        if piv != col {
            a.swap(piv, col);
            b.swap(piv, col);
        }
        let inv = 1.0 / a[col][col];
        let (top, rest) = a.split_at_mut(col + 1);
        let prow = &top[col];
        for (i, row) in rest.iter_mut().enumerate() {
            let f = row[col] * inv;
            if f != 0.0 {
                // full-width update (fixed trip count, unrolled); the columns
                // left of `col` hold finished multipliers' leftovers nobody reads
                for c in 0..N {
                    row[c] -= f * prow[c];
                }
                b[col + 1 + i] -= f * b[col];
            }
        }
    }
    let mut x = [0.0; N];
    for i in (0..N).rev() {
        let s: f64 = (i + 1..N).map(|k| a[i][k] * x[k]).sum();
        x[i] = (b[i] - s) / a[i][i];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// [`solve`] for nalgebra's fixed-size matrix and vector.
pub fn solve_mat<const N: usize>(
    a: &SMatrix<f64, N, N>,
    b: &SVector<f64, N>,
) -> Option<SVector<f64, N>> {
    let rows: [[f64; N]; N] = std::array::from_fn(|i| std::array::from_fn(|k| a[(i, k)]));
    let rhs: [f64; N] = std::array::from_fn(|i| b[i]);
    solve(rows, rhs).map(SVector::from)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix6, Vector6};

    #[test]
    fn agrees_with_nalgebra_lu_and_detects_singular_matrices() {
        let mut rnd = crate::testutil::uniform(7);
        for case in 0..500 {
            let mut m = Matrix6::from_fn(|_, _| rnd());
            if case % 7 == 3 {
                m[(0, 0)] = 0.0; // forces a pivot swap
            }
            let b = Vector6::from_fn(|_, _| rnd());
            let x = solve_mat(&m, &b).expect("regular");
            let y = m.lu().solve(&b).expect("regular");
            assert!((x - y).norm() < 1e-9 * (1.0 + y.norm()), "case {case}");
            assert!((m * x - b).norm() < 1e-10 * (1.0 + b.norm()));
        }
        let mut m = Matrix6::identity();
        m.set_row(4, &m.row(2).clone_owned());
        assert!(solve_mat(&m, &Vector6::repeat(1.0)).is_none());
        let mut n = Matrix6::identity();
        n[(3, 3)] = f64::NAN;
        assert!(solve_mat(&n, &Vector6::repeat(1.0)).is_none());
    }
}
