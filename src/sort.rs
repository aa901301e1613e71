//! One small stable sort for the crate's short lists (PSS sets, eigenvalues, folds,
//! stability changes, sensitivity entries, ...).
//!
//! `slice::sort_by` instantiates the standard library's driftsort (several kB of wasm at
//! opt-level 3) once per element type and comparator; a dozen call sites made up about a
//! tenth of the browser module. This binary insertion sort is a few hundred bytes per
//! instantiation. It is stable, so for the same comparator it gives exactly the order
//! `sort_by` gives. Comparisons are O(n log n), moves O(n^2) element moves: meant for
//! the lists of at most a few hundred entries the crate sorts (the f64 sorts with
//! `f64::total_cmp` share one `sort_by` instantiation and stay as they are).

use std::cmp::Ordering;

/// Stable sort of `v` by `cmp` (same result as `v.sort_by(cmp)`).
pub(crate) fn sort_by<T>(v: &mut [T], mut cmp: impl FnMut(&T, &T) -> Ordering) {
    for i in 1..v.len() {
        // first position in the sorted prefix whose element is greater than v[i]:
        // v[i] goes after all elements equal to it (stability)
        let (mut lo, mut hi) = (0, i);
        while lo < hi {
            let mid = lo + (hi - lo) / 2;
            if cmp(&v[i], &v[mid]) == Ordering::Less {
                hi = mid;
            } else {
                lo = mid + 1;
            }
        }
        v[lo..=i].rotate_right(1);
    }
}

#[cfg(test)]
mod tests {
    use super::sort_by;

    #[test]
    #[allow(clippy::unnecessary_sort_by)] // sort_by on purpose: the reference
    fn same_order_as_std_stable_sort() {
        // keys with many ties, tagged by their original position
        let mut seed = 12345u64;
        for n in [0usize, 1, 2, 3, 5, 8, 17, 64, 300] {
            let v: Vec<(i32, usize)> = (0..n)
                .map(|i| {
                    seed = seed
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    (((seed >> 33) % 7) as i32, i)
                })
                .collect();
            let mut a = v.clone();
            let mut b = v.clone();
            a.sort_by(|x, y| x.0.cmp(&y.0));
            sort_by(&mut b, |x, y| x.0.cmp(&y.0));
            assert_eq!(a, b, "n = {n}");
            // and with f64 keys including NaN and signed zeros
            let f: Vec<(f64, usize)> = v
                .iter()
                .map(|&(k, i)| {
                    (
                        [f64::NAN, -0.0, 0.0, 1.5, -2.0, f64::INFINITY, 1.5][k as usize],
                        i,
                    )
                })
                .collect();
            let mut a = f.clone();
            let mut b = f.clone();
            a.sort_by(|x, y| y.0.total_cmp(&x.0));
            sort_by(&mut b, |x, y| y.0.total_cmp(&x.0));
            assert!(
                a.iter()
                    .zip(&b)
                    .all(|(x, y)| x.0.to_bits() == y.0.to_bits() && x.1 == y.1),
                "n = {n}"
            );
        }
    }
}
