//! Ungridded two-input tables whose points do not fill a grid: linear
//! interpolation on the Delaunay triangulation of the points (Bowyer-Watson,
//! in the file's own units). DAVE-ML leaves the method to the reader; this
//! one reproduces the published `twoD_ungridded.dml` check cases. A point on
//! a circumcircle counts as inside it, which decides ties between cocircular
//! points (that file has four) the way those check cases expect. The reader
//! evaluates these triangles with [`super::simplex::Simplices`] (inputs held
//! per input, the nearest hull point outside the hull, extrapolation);
//! [`Scatter::eval`] is the plain lookup (outside the hull the triangle with
//! the least negative barycentric coordinate, weights clamped), kept for the
//! tests here.

/// Most points of one scattered table (the triangulation is O(n^2)).
pub const MAX_SCATTER_POINTS: usize = 5000;

#[derive(Debug, Clone, PartialEq)]
pub struct Scatter {
    pub pts: Vec<[f64; 2]>,
    pub vals: Vec<f64>,
    pub tris: Vec<[usize; 3]>,
}

fn orient(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// > 0 when d is inside the circumcircle of the counter-clockwise a, b, c.
fn in_circle(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> f64 {
    let (adx, ady) = (a[0] - d[0], a[1] - d[1]);
    let (bdx, bdy) = (b[0] - d[0], b[1] - d[1]);
    let (cdx, cdy) = (c[0] - d[0], c[1] - d[1]);
    (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy)
        - (bdx * bdx + bdy * bdy) * (adx * cdy - cdx * ady)
        + (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady)
}

impl Scatter {
    /// Triangulate; Err with a reason for too many, duplicate or collinear points.
    pub fn new(points: &[([f64; 2], f64)]) -> std::result::Result<Scatter, String> {
        let n = points.len();
        if n > MAX_SCATTER_POINTS {
            return Err(format!(
                "{n} scattered points; the limit is {MAX_SCATTER_POINTS}"
            ));
        }
        let mut sorted: Vec<[f64; 2]> = points.iter().map(|p| p.0).collect();
        sorted.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
        if let Some(w) = sorted.windows(2).find(|w| w[0] == w[1]) {
            return Err(format!("two points at the same inputs {:?}", w[0]));
        }
        if points
            .iter()
            .any(|(p, v)| !(p[0].is_finite() && p[1].is_finite() && v.is_finite()))
        {
            return Err("a point is not finite".into());
        }
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for (p, _) in points {
            for d in 0..2 {
                lo[d] = lo[d].min(p[d]);
                hi[d] = hi[d].max(p[d]);
            }
        }
        let span = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-300);
        let (cx, cy) = ((lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0);
        let r = 20.0 * span;
        let mut v: Vec<[f64; 2]> = points.iter().map(|p| p.0).collect();
        v.extend([[cx - r, cy - r], [cx + r, cy - r], [cx, cy + r]]);
        let mut tris: Vec<[usize; 3]> = vec![[n, n + 1, n + 2]];
        for i in 0..n {
            let p = v[i];
            let (bad, keep): (Vec<[usize; 3]>, Vec<[usize; 3]>) = tris
                .into_iter()
                .partition(|t| in_circle(v[t[0]], v[t[1]], v[t[2]], p) >= 0.0);
            tris = keep;
            // boundary edges of the cavity: those of one bad triangle only
            let mut count: std::collections::HashMap<(usize, usize), u32> =
                std::collections::HashMap::with_capacity(3 * bad.len());
            for t in &bad {
                for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                    *count.entry((a.min(b), a.max(b))).or_insert(0) += 1;
                }
            }
            for t in &bad {
                for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                    if count.get(&(a.min(b), a.max(b))) == Some(&1) {
                        let t = if orient(v[a], v[b], p) >= 0.0 {
                            [a, b, i]
                        } else {
                            [b, a, i]
                        };
                        if orient(v[t[0]], v[t[1]], v[t[2]]) != 0.0 {
                            tris.push(t);
                        }
                    }
                }
            }
            // a planar triangulation of k points (here i + 1 and the 3 of the
            // super-triangle) has at most 2k - 5 triangles: more means the
            // cavity was not star-shaped (near-cocircular points in floating
            // point), and the work would grow without bound
            if tris.len() > 2 * (i + 4) {
                return Err(format!(
                    "its points are too nearly cocircular or collinear to triangulate (at point {})",
                    i + 1
                ));
            }
        }
        tris.retain(|t| t.iter().all(|&k| k < n));
        if tris.is_empty() {
            return Err("its points are collinear: no triangle to interpolate on".into());
        }
        Ok(Scatter {
            pts: v[..n].to_vec(),
            vals: points.iter().map(|p| p.1).collect(),
            tris,
        })
    }

    fn bary(&self, t: &[usize; 3], x: [f64; 2]) -> [f64; 3] {
        let [a, b, c] = [self.pts[t[0]], self.pts[t[1]], self.pts[t[2]]];
        let d = orient(a, b, c);
        let l0 = orient(x, b, c) / d;
        let l1 = orient(a, x, c) / d;
        [l0, l1, 1.0 - l0 - l1]
    }

    pub fn eval(&self, x: [f64; 2]) -> f64 {
        if !(x[0].is_finite() && x[1].is_finite()) {
            return f64::NAN;
        }
        let mut best: Option<(f64, usize, [f64; 3])> = None;
        for (k, t) in self.tris.iter().enumerate() {
            let l = self.bary(t, x);
            let m = l[0].min(l[1]).min(l[2]);
            if m >= -1e-12 {
                return l[0] * self.vals[t[0]] + l[1] * self.vals[t[1]] + l[2] * self.vals[t[2]];
            }
            if best.map_or(true, |(bm, _, _)| m > bm) {
                best = Some((m, k, l));
            }
        }
        let Some((_, k, l)) = best else {
            return f64::NAN;
        };
        let w = [l[0].max(0.0), l[1].max(0.0), l[2].max(0.0)];
        let s = w[0] + w[1] + w[2];
        let t = self.tris[k];
        (w[0] * self.vals[t[0]] + w[1] * self.vals[t[1]] + w[2] * self.vals[t[2]]) / s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_plane_is_reproduced_inside_and_held_outside() {
        let f = |x: f64, y: f64| 1.0 + 2.0 * x - 3.0 * y;
        let pts: Vec<([f64; 2], f64)> = [
            [0.0, 0.0],
            [1.0, 0.0],
            [0.0, 1.0],
            [1.0, 1.0],
            [0.4, 0.3],
            [2.0, 0.5],
        ]
        .iter()
        .map(|p| (*p, f(p[0], p[1])))
        .collect();
        let s = Scatter::new(&pts).unwrap();
        for &(x, y) in &[(0.1, 0.1), (0.9, 0.5), (1.5, 0.5), (0.5, 0.99)] {
            assert!((s.eval([x, y]) - f(x, y)).abs() < 1e-12, "{x} {y}");
        }
        let out = s.eval([-5.0, 0.5]);
        assert!(out.is_finite() && out <= f(0.0, 0.0).max(f(0.0, 1.0)) + 1e-12);
        assert!(Scatter::new(&[([0.0, 0.0], 1.0), ([1.0, 1.0], 2.0), ([2.0, 2.0], 3.0)]).is_err());
        assert!(Scatter::new(&[([0.0, 0.0], 1.0), ([0.0, 0.0], 2.0), ([2.0, 1.0], 3.0)]).is_err());
    }

    #[test]
    fn cocircular_points_at_the_limit_triangulate_quickly() {
        // every insertion invalidates every triangle: the worst case for Bowyer-Watson;
        // it must end (triangulated or refused) in bounded time
        let n = 600;
        let pts: Vec<([f64; 2], f64)> = (0..n)
            .map(|k| {
                let t = k as f64 * std::f64::consts::TAU / n as f64;
                ([t.cos(), t.sin()], t.sin())
            })
            .collect();
        let t0 = std::time::Instant::now();
        if let Ok(s) = Scatter::new(&pts) {
            assert!(s.eval([0.0, 0.0]).is_finite());
        }
        assert!(t0.elapsed().as_secs_f64() < 30.0, "{:?}", t0.elapsed());
        // scattered points in general position triangulate (Euler: n + h - 2 triangles
        // for h hull points)
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let pts: Vec<([f64; 2], f64)> = (0..2000).map(|_| ([rnd(), rnd()], 1.0)).collect();
        let s = Scatter::new(&pts).unwrap();
        assert!(
            s.tris.len() >= 2000 && s.tris.len() <= 2 * 2000,
            "{}",
            s.tris.len()
        );
        assert!((s.eval([0.5, 0.5]) - 1.0).abs() < 1e-12);
        let too_many: Vec<([f64; 2], f64)> = (0..=MAX_SCATTER_POINTS)
            .map(|k| ([k as f64, (k * k % 7) as f64], 0.0))
            .collect();
        assert!(Scatter::new(&too_many).is_err());
    }
}
