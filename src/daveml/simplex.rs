//! Ungridded tables with three or more inputs whose points do not fill a grid:
//! linear interpolation on a Delaunay simplicial decomposition of the points
//! with each input scaled to the points' range (inputs in units as different
//! as degrees and Mach number make a Delaunay decomposition in the file's
//! units ill-conditioned), built as the lower convex hull of the points
//! lifted to the paraboloid y = (x, |x|^2) one dimension up (incremental
//! beneath-beyond hull).
//!
//! Regular grids (partial ones, since a full grid is read as a gridded
//! table) are degenerate for Delaunay: cospherical points, and hull faces
//! holding many coplanar points. Before lifting, each coordinate is moved by
//! a deterministic pseudo-random amount of at most 1e-7 of the smallest
//! point spacing (in the scaled inputs), which picks one of the
//! Delaunay triangulations of the unperturbed points wherever several exist,
//! and only selects which simplices are made: the simplices are then taken
//! with the points' own coordinates, and those of (near) zero volume there
//! are dropped. The interpolant is continuous and piecewise linear, and
//! returns the file's value exactly at each data point. The construction is
//! checked: the lower and upper hulls must project to the same volume, and
//! the simplices kept must fill it; a set that fails is refused with the
//! reason.
//!
//! The evaluation is the same for the two-input Bowyer-Watson triangles of
//! [`super::scatter`] ([`Simplices::from_simplices`]). Inputs are first held
//! at the points' range per input where the function does not extrapolate
//! (`extrapolate`, as for gridded tables). Inside the points' convex hull the
//! simplex holding the input gives the value. Outside it, the value is the
//! one at the nearest point of the hull (in the file's units; continuous),
//! and where an input lies beyond the points' range on a side that
//! extrapolates, it is continued along the gradient of the simplex owning
//! the nearest boundary face.

use super::table::Extrap;
use std::collections::HashMap;

/// Most points of one scattered table in three or more inputs.
pub const MAX_SIMPLEX_POINTS: usize = 2000;
/// Most hull facets while building (the work is points x facets).
pub const MAX_FACETS: usize = 100_000;
/// Most inputs of one scattered table (a point outside the hull is projected
/// onto every subset of each boundary face's vertices: 2^dim per face).
pub const MAX_SIMPLEX_DIMS: usize = 6;

#[derive(Debug, Clone, PartialEq)]
pub struct Simplices {
    pub dim: usize,
    /// n x dim, file units
    pts: Vec<f64>,
    vals: Vec<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    /// k x (dim + 1) point indices
    pub simplices: Vec<usize>,
    /// k x dim x dim: barycentric coordinates 1..=dim of x are inv (x - p0)
    inv: Vec<f64>,
    /// f x dim: the faces of one simplex only (the hull's boundary)
    faces: Vec<usize>,
    /// the simplex of each boundary face
    face_owner: Vec<usize>,
}

struct Facet {
    v: Vec<usize>,
    /// outward unit normal in the lifted space
    n: Vec<f64>,
}

fn splitmix(mut z: u64) -> f64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Orthonormalise `v` against `basis` (modified Gram-Schmidt); its remaining norm.
fn reject(v: &mut [f64], basis: &[Vec<f64>]) -> f64 {
    for b in basis {
        let c = dot(v, b);
        for (x, y) in v.iter_mut().zip(b) {
            *x -= c * y;
        }
    }
    dot(v, v).sqrt()
}

/// Greedy choice of `count` affinely independent rows of `y` (each `dim` long),
/// each farthest from the span of the ones before; None if the best is nearer than `tol`.
fn spread(y: &[f64], dim: usize, count: usize, tol: f64) -> Option<Vec<usize>> {
    let n = y.len() / dim;
    let row = |i: usize| &y[i * dim..(i + 1) * dim];
    let mut chosen = vec![0usize];
    let mut basis: Vec<Vec<f64>> = Vec::new();
    while chosen.len() < count {
        let mut best = (0.0, usize::MAX, Vec::new());
        for i in 0..n {
            let mut v: Vec<f64> = row(i)
                .iter()
                .zip(row(chosen[0]))
                .map(|(a, b)| a - b)
                .collect();
            let r = reject(&mut v, &basis);
            if r > best.0 {
                best = (r, i, v);
            }
        }
        if best.0 <= tol || best.1 == usize::MAX {
            return None;
        }
        let (r, i, mut v) = best;
        v.iter_mut().for_each(|x| *x /= r);
        basis.push(v);
        chosen.push(i);
    }
    Some(chosen)
}

/// Determinant by Gaussian elimination with partial pivoting (m is d x d, consumed).
fn det(mut m: Vec<f64>, d: usize) -> f64 {
    let mut s = 1.0;
    for c in 0..d {
        let p = (c..d)
            .max_by(|&a, &b| m[a * d + c].abs().total_cmp(&m[b * d + c].abs()))
            .unwrap_or(c);
        if m[p * d + c] == 0.0 {
            return 0.0;
        }
        if p != c {
            for k in 0..d {
                m.swap(p * d + k, c * d + k);
            }
            s = -s;
        }
        s *= m[c * d + c];
        for r in c + 1..d {
            let f = m[r * d + c] / m[c * d + c];
            for k in c..d {
                m[r * d + k] -= f * m[c * d + k];
            }
        }
    }
    s
}

/// Inverse of a d x d matrix (Gauss-Jordan, partial pivoting), None if singular.
fn inverse(m: &[f64], d: usize) -> Option<Vec<f64>> {
    let mut a = m.to_vec();
    let mut b = vec![0.0; d * d];
    for i in 0..d {
        b[i * d + i] = 1.0;
    }
    for c in 0..d {
        let p = (c..d).max_by(|&x, &y| a[x * d + c].abs().total_cmp(&a[y * d + c].abs()))?;
        if a[p * d + c] == 0.0 {
            return None;
        }
        for k in 0..d {
            a.swap(p * d + k, c * d + k);
            b.swap(p * d + k, c * d + k);
        }
        let piv = a[c * d + c];
        for k in 0..d {
            a[c * d + k] /= piv;
            b[c * d + k] /= piv;
        }
        for r in 0..d {
            if r != c {
                let f = a[r * d + c];
                if f != 0.0 {
                    for k in 0..d {
                        a[r * d + k] -= f * a[c * d + k];
                        b[r * d + k] -= f * b[c * d + k];
                    }
                }
            }
        }
    }
    b.iter().all(|x| x.is_finite()).then_some(b)
}

/// Projected (first `d` coordinates) volume times d! of the simplex `v` of rows of `y` (stride `s`).
fn vol(y: &[f64], s: usize, d: usize, v: &[usize]) -> f64 {
    let mut m = Vec::with_capacity(d * d);
    for &j in &v[1..] {
        for k in 0..d {
            m.push(y[j * s + k] - y[v[0] * s + k]);
        }
    }
    det(m, d)
}

struct Hull<'a> {
    y: &'a [f64],
    dd: usize,
    centre: Vec<f64>,
    facets: Vec<Facet>,
}

impl Hull<'_> {
    fn row(&self, i: usize) -> &[f64] {
        &self.y[i * self.dd..(i + 1) * self.dd]
    }

    /// The facet through `v` with its normal pointing away from the centre.
    fn facet(&self, v: Vec<usize>) -> Option<Facet> {
        let y0 = self.row(v[0]).to_vec();
        let mut basis: Vec<Vec<f64>> = Vec::with_capacity(self.dd);
        for &j in &v[1..] {
            let mut e: Vec<f64> = self.row(j).iter().zip(&y0).map(|(a, b)| a - b).collect();
            let r = reject(&mut e, &basis);
            let ok = r > 0.0;
            if !ok {
                return None;
            }
            e.iter_mut().for_each(|x| *x /= r);
            basis.push(e);
        }
        let mut n: Vec<f64> = y0.iter().zip(&self.centre).map(|(a, c)| a - c).collect();
        let r = reject(&mut n, &basis);
        let ok = r > 0.0;
        if !ok {
            return None;
        }
        n.iter_mut().for_each(|x| *x /= r);
        Some(Facet { v, n })
    }

    fn height(&self, f: &Facet, p: usize) -> f64 {
        let (a, b) = (self.row(p), self.row(f.v[0]));
        f.n.iter()
            .zip(a.iter().zip(b))
            .map(|(n, (x, y))| n * (x - y))
            .sum()
    }

    /// Add point p: replace the facets it sees by cones from their horizon.
    fn insert(&mut self, p: usize) -> Result<(), String> {
        let (seen, kept): (Vec<Facet>, Vec<Facet>) = std::mem::take(&mut self.facets)
            .into_iter()
            .partition(|f| self.height(f, p) > 0.0);
        self.facets = kept;
        if seen.is_empty() {
            return Err(format!(
                "point {} lies inside the others' lifted hull (too close to them)",
                p + 1
            ));
        }
        let mut ridges: HashMap<Vec<usize>, u32> = HashMap::new();
        for f in &seen {
            for skip in 0..f.v.len() {
                let mut r: Vec<usize> =
                    f.v.iter()
                        .enumerate()
                        .filter(|(k, _)| *k != skip)
                        .map(|(_, &i)| i)
                        .collect();
                r.sort_unstable();
                *ridges.entry(r).or_insert(0) += 1;
            }
        }
        let mut horizon: Vec<Vec<usize>> = ridges
            .into_iter()
            .filter(|(_, c)| *c == 1)
            .map(|(r, _)| r)
            .collect();
        horizon.sort_unstable();
        for mut r in horizon {
            r.push(p);
            let f = self.facet(r).ok_or_else(|| {
                format!(
                    "point {} is affinely dependent on a hull ridge (near-degenerate points)",
                    p + 1
                )
            })?;
            self.facets.push(f);
        }
        if self.facets.len() > MAX_FACETS {
            return Err(format!(
                "its triangulation needs more than {MAX_FACETS} hull facets (at point {})",
                p + 1
            ));
        }
        Ok(())
    }
}

/// The faces (dim vertices) that belong to one simplex only, with that simplex.
fn boundary(simplices: &[usize], dim: usize) -> (Vec<usize>, Vec<usize>) {
    let mut count: HashMap<Vec<usize>, (u32, usize)> = HashMap::new();
    for (s, v) in simplices.chunks(dim + 1).enumerate() {
        for skip in 0..=dim {
            let mut f: Vec<usize> = v
                .iter()
                .enumerate()
                .filter(|(k, _)| *k != skip)
                .map(|(_, &i)| i)
                .collect();
            f.sort_unstable();
            count.entry(f).or_insert((0, s)).0 += 1;
        }
    }
    let mut one: Vec<(Vec<usize>, usize)> = count
        .into_iter()
        .filter(|(_, (c, _))| *c == 1)
        .map(|(f, (_, s))| (f, s))
        .collect();
    one.sort_unstable();
    let owners = one.iter().map(|(_, s)| *s).collect();
    (one.into_iter().flat_map(|(f, _)| f).collect(), owners)
}

fn check_points(points: &[(Vec<f64>, f64)], dim: usize) -> Result<(), String> {
    let n = points.len();
    if !(2..=MAX_SIMPLEX_DIMS).contains(&dim) {
        return Err(format!(
            "scattered points in {dim} inputs; from 2 to {MAX_SIMPLEX_DIMS} are read"
        ));
    }
    if n > MAX_SIMPLEX_POINTS {
        return Err(format!(
            "{n} scattered points; the limit is {MAX_SIMPLEX_POINTS} in {dim} inputs"
        ));
    }
    if n < dim + 1 {
        return Err(format!("{n} scattered points cannot span {dim} inputs"));
    }
    if points
        .iter()
        .any(|(c, v)| c.len() != dim || !v.is_finite() || c.iter().any(|x| !x.is_finite()))
    {
        return Err("a point is not finite".into());
    }
    let mut sorted: Vec<&Vec<f64>> = points.iter().map(|p| &p.0).collect();
    sorted.sort_by(|a, b| {
        a.iter()
            .zip(b.iter())
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    if let Some(w) = sorted.windows(2).find(|w| w[0] == w[1]) {
        return Err(format!("two points at the same inputs {:?}", w[0]));
    }
    Ok(())
}

impl Simplices {
    /// Decompose; Err with a reason for too many, duplicate or flat points, or
    /// points too nearly degenerate to decompose reliably.
    pub fn new(points: &[(Vec<f64>, f64)], dim: usize) -> Result<Simplices, String> {
        check_points(points, dim)?;
        let n = points.len();
        let (mut lo, mut hi) = (vec![f64::INFINITY; dim], vec![f64::NEG_INFINITY; dim]);
        for (c, _) in points {
            for k in 0..dim {
                lo[k] = lo[k].min(c[k]);
                hi[k] = hi[k].max(c[k]);
            }
        }
        let span: Vec<f64> = (0..dim).map(|k| hi[k] - lo[k]).collect();
        if let Some(k) = span.iter().position(|s| !s.is_finite() || *s <= 0.0) {
            return Err(format!(
                "its points lie in a hyperplane of the {dim} inputs (input {} does not vary)",
                k + 1
            ));
        }
        // each input scaled to [-1/2, 1/2] (the decomposition is Delaunay there)
        let mut q = Vec::with_capacity(n * dim);
        for (c, _) in points {
            for k in 0..dim {
                q.push((c[k] - (lo[k] + hi[k]) / 2.0) / span[k]);
            }
        }
        if spread(&q, dim, dim + 1, 1e-9).is_none() {
            return Err(format!(
                "its points lie in a hyperplane of the {dim} inputs"
            ));
        }
        let mut smin = f64::INFINITY;
        for i in 0..n {
            for j in 0..i {
                let d2: f64 = (0..dim)
                    .map(|k| (q[i * dim + k] - q[j * dim + k]).powi(2))
                    .sum();
                smin = smin.min(d2);
            }
        }
        let dx = 1e-7 * smin.sqrt();
        let dd = dim + 1;
        let mut y = Vec::with_capacity(n * dd);
        for i in 0..n {
            let mut r2 = 0.0;
            for k in 0..dim {
                let u = splitmix((i * dim + k) as u64);
                let v = q[i * dim + k] + dx * (2.0 * u - 1.0);
                r2 += v * v;
                y.push(v);
            }
            y.push(r2);
        }
        let first = spread(&y, dd, dd + 1, 1e-300)
            .ok_or("its points are too nearly cospherical to decompose")?;
        let mut centre = vec![0.0; dd];
        for &i in &first {
            for k in 0..dd {
                centre[k] += y[i * dd + k] / (dd + 1) as f64;
            }
        }
        let mut hull = Hull {
            y: &y,
            dd,
            centre,
            facets: Vec::new(),
        };
        for skip in 0..first.len() {
            let v: Vec<usize> = first
                .iter()
                .enumerate()
                .filter(|(k, _)| *k != skip)
                .map(|(_, &i)| i)
                .collect();
            let f = hull.facet(v).ok_or("its first simplex is degenerate")?;
            hull.facets.push(f);
        }
        for p in 0..n {
            if !first.contains(&p) {
                hull.insert(p)?;
            }
        }
        let facets = std::mem::take(&mut hull.facets);
        Self::from_hull(points, dim, &y, &q, facets, lo, hi)
    }

    fn from_hull(
        points: &[(Vec<f64>, f64)],
        dim: usize,
        y: &[f64],
        q: &[f64],
        facets: Vec<Facet>,
        lo: Vec<f64>,
        hi: Vec<f64>,
    ) -> Result<Simplices, String> {
        let dd = dim + 1;
        let (mut lower, mut upper) = (0.0, 0.0);
        let mut kept: Vec<Vec<usize>> = Vec::new();
        for f in &facets {
            let v = vol(y, dd, dim, &f.v).abs();
            if f.n[dim] < 0.0 {
                lower += v;
                kept.push(f.v.clone());
            } else {
                upper += v;
            }
        }
        // slivers of the perturbation's size (dropped below) may be decided
        // either way; a real inconsistency is far larger
        let same = (lower - upper).abs() <= 1e-6 * upper.max(lower);
        if !same {
            return Err(format!(
                "its points are too nearly degenerate: the decomposition is inconsistent \
                 (lower and upper hulls cover {lower:e} and {upper:e})"
            ));
        }
        // the simplices with the points' own coordinates, (near) flat ones dropped
        let scale = lower / kept.len().max(1) as f64;
        let mut simplices = Vec::new();
        let mut inv = Vec::new();
        let mut used = vec![false; points.len()];
        let mut filled = 0.0;
        for v in kept {
            let w = vol(q, dim, dim, &v).abs();
            if w <= 1e-9 * scale {
                continue;
            }
            let mut m = vec![0.0; dim * dim];
            for (c, &j) in v[1..].iter().enumerate() {
                for r in 0..dim {
                    m[r * dim + c] = points[j].0[r] - points[v[0]].0[r];
                }
            }
            let Some(mi) = inverse(&m, dim) else { continue };
            filled += w;
            for &j in &v {
                used[j] = true;
            }
            simplices.extend_from_slice(&v);
            inv.extend(mi);
        }
        let full = (filled - lower).abs() <= 1e-5 * lower;
        if !full {
            return Err(format!(
                "its points are too nearly degenerate: the simplices fill {filled:e} of the hull's {lower:e}"
            ));
        }
        if let Some(i) = used.iter().position(|u| !u) {
            return Err(format!(
                "point {} is in no simplex (too close to the others)",
                i + 1
            ));
        }
        let (faces, face_owner) = boundary(&simplices, dim);
        Ok(Simplices {
            faces,
            face_owner,
            dim,
            pts: points.iter().flat_map(|p| p.0.iter().copied()).collect(),
            vals: points.iter().map(|p| p.1).collect(),
            lo,
            hi,
            simplices,
            inv,
        })
    }

    /// From a given decomposition (the two-input Bowyer-Watson triangulation of
    /// [`super::scatter`]): the same evaluation, hold and extrapolation rules.
    pub fn from_simplices(
        points: &[(Vec<f64>, f64)],
        dim: usize,
        given: &[Vec<usize>],
    ) -> Result<Simplices, String> {
        let n = points.len();
        if points.iter().any(|(c, _)| c.len() != dim) {
            return Err("a point has the wrong number of inputs".into());
        }
        let (mut lo, mut hi) = (vec![f64::INFINITY; dim], vec![f64::NEG_INFINITY; dim]);
        for (c, _) in points {
            for k in 0..dim {
                lo[k] = lo[k].min(c[k]);
                hi[k] = hi[k].max(c[k]);
            }
        }
        let mut simplices = Vec::new();
        let mut inv = Vec::new();
        for v in given {
            if v.len() != dim + 1 || v.iter().any(|&j| j >= n) {
                return Err("a simplex names a point that does not exist".into());
            }
            let mut m = vec![0.0; dim * dim];
            for (c, &j) in v[1..].iter().enumerate() {
                for r in 0..dim {
                    m[r * dim + c] = points[j].0[r] - points[v[0]].0[r];
                }
            }
            let Some(mi) = inverse(&m, dim) else { continue };
            simplices.extend_from_slice(v);
            inv.extend(mi);
        }
        if simplices.is_empty() {
            return Err("no simplex to interpolate on".into());
        }
        let (faces, face_owner) = boundary(&simplices, dim);
        Ok(Simplices {
            faces,
            face_owner,
            dim,
            pts: points.iter().flat_map(|p| p.0.iter().copied()).collect(),
            vals: points.iter().map(|p| p.1).collect(),
            lo,
            hi,
            simplices,
            inv,
        })
    }

    /// Number of simplices.
    pub fn len(&self) -> usize {
        self.simplices.len() / (self.dim + 1)
    }

    pub fn is_empty(&self) -> bool {
        self.simplices.is_empty()
    }

    /// Barycentric coordinates of x in simplex s (into `l`, dim + 1 long).
    fn bary(&self, s: usize, x: &[f64], l: &mut [f64]) {
        let d = self.dim;
        let v0 = self.simplices[s * (d + 1)];
        let p0 = &self.pts[v0 * d..(v0 + 1) * d];
        let m = &self.inv[s * d * d..(s + 1) * d * d];
        let mut sum = 0.0;
        for r in 0..d {
            let mut a = 0.0;
            for c in 0..d {
                a += m[r * d + c] * (x[c] - p0[c]);
            }
            l[r + 1] = a;
            sum += a;
        }
        l[0] = 1.0 - sum;
    }

    fn combine(&self, s: usize, l: &[f64]) -> f64 {
        let d = self.dim;
        let v = &self.simplices[s * (d + 1)..(s + 1) * (d + 1)];
        v.iter().zip(l).map(|(&j, w)| w * self.vals[j]).sum()
    }

    /// The interpolated value at x (one per input; `ex` per input).
    pub fn eval(&self, x: &[f64], ex: &[Extrap]) -> f64 {
        let d = self.dim;
        if x.len() != d || x.iter().any(|v| v.is_nan()) {
            return f64::NAN;
        }
        let mut xs = x.to_vec();
        let mut beyond = false;
        for (k, xk) in xs.iter_mut().enumerate() {
            let e = ex.get(k).copied().unwrap_or(Extrap {
                below: false,
                above: false,
            });
            if *xk < self.lo[k] {
                if e.below {
                    beyond = true;
                } else {
                    *xk = self.lo[k];
                }
            } else if *xk > self.hi[k] {
                if e.above {
                    beyond = true;
                } else {
                    *xk = self.hi[k];
                }
            }
        }
        if xs.iter().any(|v| !v.is_finite()) {
            return f64::NAN;
        }
        if let Some(i) = (0..self.vals.len()).find(|&i| self.pts[i * d..(i + 1) * d] == xs[..]) {
            return self.vals[i];
        }
        let mut l = vec![0.0; d + 1];
        let mut best: Option<(f64, usize, Vec<f64>)> = None;
        for s in 0..self.len() {
            self.bary(s, &xs, &mut l);
            let m = l.iter().copied().fold(f64::INFINITY, f64::min);
            if m >= -1e-12 {
                return self.combine(s, &l);
            }
            if best.as_ref().map_or(true, |b| m > b.0) {
                best = Some((m, s, l.clone()));
            }
        }
        let Some((m, s, mut l)) = best else {
            return f64::NAN;
        };
        if m >= -1e-7 {
            // in a gap left by a dropped flat simplex (or rounding at a face)
            l.iter_mut().for_each(|w| *w = w.max(0.0));
            let t: f64 = l.iter().sum();
            l.iter_mut().for_each(|w| *w /= t);
            return self.combine(s, &l);
        }
        self.outside(&xs, beyond)
    }

    /// Outside the hull: the value at the nearest point of the hull (continuous),
    /// plus, where an input extrapolates, the gradient of the simplex owning
    /// that boundary face times the distance vector.
    fn outside(&self, x: &[f64], beyond: bool) -> f64 {
        let d = self.dim;
        let mut best: Option<(f64, usize, Vec<f64>, Vec<f64>)> = None;
        for (f, face) in self.faces.chunks(d).enumerate() {
            let (dist, p, w) = nearest_on(&self.pts, d, face, x);
            if best.as_ref().map_or(true, |b| dist < b.0) {
                best = Some((dist, f, p, w));
            }
        }
        let Some((_, f, p, w)) = best else {
            return f64::NAN;
        };
        let face = &self.faces[f * d..(f + 1) * d];
        let mut v: f64 = face.iter().zip(&w).map(|(&j, w)| w * self.vals[j]).sum();
        if beyond {
            let s = self.face_owner[f];
            let vs = &self.simplices[s * (d + 1)..(s + 1) * (d + 1)];
            let m = &self.inv[s * d * d..(s + 1) * d * d];
            for c in 0..d {
                let g: f64 = (0..d)
                    .map(|r| (self.vals[vs[r + 1]] - self.vals[vs[0]]) * m[r * d + c])
                    .sum();
                v += g * (x[c] - p[c]);
            }
        }
        v
    }
}

/// The point of the simplex `face` (rows of `pts`, stride d) nearest x: its
/// squared distance, the point and its weights on the face's vertices. Every
/// subset of the vertices is tried (the face has d vertices).
fn nearest_on(pts: &[f64], d: usize, face: &[usize], x: &[f64]) -> (f64, Vec<f64>, Vec<f64>) {
    let m = face.len();
    let row = |j: usize| &pts[face[j] * d..(face[j] + 1) * d];
    let mut best = (f64::INFINITY, vec![f64::NAN; d], vec![0.0; m]);
    for mask in 1usize..(1 << m) {
        let sub: Vec<usize> = (0..m).filter(|k| mask >> k & 1 == 1).collect();
        let k = sub.len();
        let p0 = row(sub[0]);
        // normal equations of the projection onto the subset's affine hull
        let e: Vec<Vec<f64>> = sub[1..]
            .iter()
            .map(|&j| row(j).iter().zip(p0).map(|(a, b)| a - b).collect())
            .collect();
        let mut g = vec![0.0; (k - 1) * (k - 1)];
        let mut rhs = vec![0.0; k - 1];
        for a in 0..k - 1 {
            for b in 0..k - 1 {
                g[a * (k - 1) + b] = dot(&e[a], &e[b]);
            }
            let xp: Vec<f64> = x.iter().zip(p0).map(|(u, v)| u - v).collect();
            rhs[a] = dot(&e[a], &xp);
        }
        let lam: Vec<f64> = if k == 1 {
            Vec::new()
        } else {
            let Some(gi) = inverse(&g, k - 1) else {
                continue;
            };
            (0..k - 1)
                .map(|a| (0..k - 1).map(|b| gi[a * (k - 1) + b] * rhs[b]).sum())
                .collect()
        };
        let l0 = 1.0 - lam.iter().sum::<f64>();
        if l0 < -1e-12 || lam.iter().any(|&v| v < -1e-12) {
            continue;
        }
        let mut p = p0.to_vec();
        for (ea, la) in e.iter().zip(&lam) {
            for (pc, ec) in p.iter_mut().zip(ea) {
                *pc += la * ec;
            }
        }
        let dist: f64 = p.iter().zip(x).map(|(a, b)| (a - b) * (a - b)).sum();
        if dist < best.0 {
            let mut w = vec![0.0; m];
            w[sub[0]] = l0.max(0.0);
            for (j, la) in sub[1..].iter().zip(&lam) {
                w[*j] = la.max(0.0);
            }
            let t: f64 = w.iter().sum();
            w.iter_mut().for_each(|v| *v /= t);
            best = (dist, p, w);
        }
    }
    best
}

#[cfg(test)]
#[path = "simplex_tests.rs"]
mod tests;
