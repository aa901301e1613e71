//! Fast evaluation of all coefficient curves at one alpha.
//!
//! [`Model::coeffs_with_slopes`] evaluates 25 curves, each with its own
//! interval search and extrapolation checks. Wind-tunnel data usually share one
//! set of alpha breakpoints and are linear in between, so once the breakpoints
//! of all linear tables are merged, every linear table (and every constant) is
//! a fixed `y0 + s (alpha - x0)` on each open interval between merged
//! breakpoints. [`FastCoeffs`] precomputes those pieces (with exactly the
//! operands `Table::eval` uses, so the results are the same floating-point
//! numbers) and evaluates a whole [`Coeffs`] with one search. Polynomials and
//! PCHIP tables are evaluated as curves; an alpha exactly on a merged breakpoint
//! (or not finite) falls back to the model's own evaluation.

use super::curve::{Curve, Extrapolation, Interpolation, Table};
use super::{Coeffs, Model, NSLOTS};

/// One piece of a curve on an interval: value `y0 + s (alpha - x0)`, slope `s`.
#[derive(Debug, Clone, Copy, Default)]
struct Piece {
    x0: f64,
    y0: f64,
    s: f64,
}

/// Precomputed piecewise-linear form of a model's coefficient curves.
#[derive(Debug, Clone)]
pub struct FastCoeffs {
    /// The model (for curves that are not piecewise linear and for alphas on a breakpoint).
    model: Model,
    /// Merged breakpoints of all linear tables, sorted, distinct.
    knots: Vec<f64>,
    /// For region r (alpha in (knots[r-1], knots[r]), with the ends open), the
    /// piece of every slot; `knots.len() + 1` rows.
    pieces: Vec<[Piece; NSLOTS]>,
    /// Slots evaluated as curves (polynomials, PCHIP tables).
    curve_slots: Vec<usize>,
    /// [`Model::breakpoints`], computed once (continuation asks for them often).
    breakpoints: Vec<f64>,
}

/// How a slot is evaluated.
enum Kind<'a> {
    Flat(f64),
    Linear(&'a Table),
    Curve,
}

fn kind_of(c: &Curve) -> Kind<'_> {
    match c {
        Curve::Const(v) => Kind::Flat(*v),
        Curve::Table(t) if t.interpolation() == Interpolation::Linear => Kind::Linear(t),
        _ => Kind::Curve,
    }
}

/// The piece `Table::eval` uses for alpha strictly inside a region that
/// contains no node of the table (same operands as in `Table::eval`).
fn linear_piece(t: &Table, a: f64) -> Piece {
    let (x, v) = (t.alpha(), t.values());
    let n = x.len();
    let (a0, an) = (x[0], x[n - 1]);
    if a < a0 || a > an {
        let last = a > an;
        let (ae, ve) = if last { (an, v[n - 1]) } else { (a0, v[0]) };
        return match t.extrapolation() {
            Extrapolation::Linear => {
                let (i, j) = if last { (n - 2, n - 1) } else { (0, 1) };
                Piece {
                    x0: ae,
                    y0: ve,
                    s: (v[j] - v[i]) / (x[j] - x[i]),
                }
            }
            Extrapolation::Clamp | Extrapolation::Error => Piece {
                x0: 0.0,
                y0: ve,
                s: 0.0,
            },
        };
    }
    let i = x.partition_point(|k| *k <= a).clamp(1, n - 1) - 1;
    Piece {
        x0: x[i],
        y0: v[i],
        s: (v[i + 1] - v[i]) / (x[i + 1] - x[i]),
    }
}

impl FastCoeffs {
    pub fn new(model: &Model) -> FastCoeffs {
        let curves = model.slot_curves();
        let mut knots: Vec<f64> = curves
            .iter()
            .filter_map(|c| match kind_of(c) {
                Kind::Linear(t) => Some(t.alpha()),
                _ => None,
            })
            .flatten()
            .copied()
            .collect();
        knots.sort_by(f64::total_cmp);
        knots.dedup();
        let curve_slots: Vec<usize> = (0..NSLOTS)
            .filter(|&k| matches!(kind_of(curves[k]), Kind::Curve))
            .collect();
        let m = knots.len();
        let pieces = (0..=m)
            .map(|r| {
                // a point strictly inside region r
                let a = match (r, m) {
                    (_, 0) => 0.0,
                    (0, _) => knots[0] - 1.0,
                    (r, m) if r == m => knots[m - 1] + 1.0,
                    (r, _) => 0.5 * (knots[r - 1] + knots[r]),
                };
                std::array::from_fn(|k| match kind_of(curves[k]) {
                    Kind::Flat(v) => Piece {
                        x0: 0.0,
                        y0: v,
                        s: 0.0,
                    },
                    Kind::Linear(t) => linear_piece(t, a),
                    Kind::Curve => Piece::default(),
                })
            })
            .collect();
        FastCoeffs {
            model: model.clone(),
            knots,
            pieces,
            curve_slots,
            breakpoints: model.breakpoints(),
        }
    }

    /// [`Model::breakpoints`] of the model.
    pub fn breakpoints(&self) -> &[f64] {
        &self.breakpoints
    }

    /// Values and alpha-slopes of every derivative: the same numbers as
    /// [`Model::coeffs_with_slopes`].
    #[inline]
    pub fn coeffs_with_slopes(&self, alpha: f64) -> (Coeffs, Coeffs) {
        let Some(row) = self.row(alpha) else {
            return self.model.coeffs_with_slopes(alpha);
        };
        let mut v = Self::values(row, alpha);
        let mut d: [f64; NSLOTS] = std::array::from_fn(|k| row[k].s);
        if !self.curve_slots.is_empty() {
            let curves = self.model.slot_curves();
            for &k in &self.curve_slots {
                (v[k], d[k]) = curves[k].eval(alpha);
            }
        }
        Model::assemble(&v, &d, alpha)
    }

    /// Values only: the values of [`FastCoeffs::coeffs_with_slopes`] without
    /// computing the slopes (the scan's refinement needs no more).
    #[inline]
    pub fn coeffs(&self, alpha: f64) -> Coeffs {
        let Some(row) = self.row(alpha) else {
            return self.model.coeffs(alpha);
        };
        let mut v = Self::values(row, alpha);
        if !self.curve_slots.is_empty() {
            let curves = self.model.slot_curves();
            for &k in &self.curve_slots {
                v[k] = curves[k].eval(alpha).0;
            }
        }
        Model::assemble_values(&v, alpha)
    }

    /// The pieces of alpha's region; None off the table (not finite) or on a
    /// knot, where the curves themselves are evaluated.
    #[inline]
    fn row(&self, alpha: f64) -> Option<&[Piece; NSLOTS]> {
        let r = self.knots.partition_point(|k| *k < alpha);
        (alpha.is_finite() && self.knots.get(r) != Some(&alpha)).then(|| &self.pieces[r])
    }

    /// Every slot's piecewise-linear value at alpha.
    #[inline]
    fn values(row: &[Piece; NSLOTS], alpha: f64) -> [f64; NSLOTS] {
        std::array::from_fn(|k| {
            let p = row[k];
            if p.s == 0.0 {
                p.y0
            } else {
                p.y0 + p.s * (alpha - p.x0)
            }
        })
    }
}

/// Where coefficients come from: the model's curves, or their precomputed
/// piecewise-linear form (same values, faster).
#[derive(Debug, Clone, Copy)]
pub struct CoeffSource<'a> {
    pub model: &'a Model,
    pub fast: Option<&'a FastCoeffs>,
}

impl<'a> CoeffSource<'a> {
    pub fn plain(model: &'a Model) -> Self {
        CoeffSource { model, fast: None }
    }

    pub fn new(model: &'a Model, fast: &'a FastCoeffs) -> Self {
        CoeffSource {
            model,
            fast: Some(fast),
        }
    }

    #[inline]
    pub fn coeffs_with_slopes(&self, alpha: f64) -> (Coeffs, Coeffs) {
        match self.fast {
            Some(f) => f.coeffs_with_slopes(alpha),
            None => self.model.coeffs_with_slopes(alpha),
        }
    }

    #[inline]
    pub fn coeffs(&self, alpha: f64) -> Coeffs {
        match self.fast {
            Some(f) => f.coeffs(alpha),
            None => self.model.coeffs(alpha),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::equations::tests::wiggly_model;

    fn same(a: &Coeffs, b: &Coeffs) -> bool {
        // equal as numbers (a constant -0.0 may come out as +0.0)
        a == b
    }

    fn check(m: &Model) {
        let f = FastCoeffs::new(m);
        let mut alphas: Vec<f64> = (0..=4000).map(|k| -1.7 + 3.4 * k as f64 / 4000.0).collect();
        for b in m.breakpoints() {
            alphas.extend([b, b + 1e-9, b - 1e-9, b + 1e-15, b - 1e-15]);
            // the neighbouring floats (to_bits() +- 1 is wrong at 0 and for negative b)
            alphas.extend([b.next_up(), b.next_down()]);
        }
        alphas.extend([f64::NAN, f64::INFINITY, 0.0, -0.0]);
        for a in alphas {
            let (v0, d0) = m.coeffs_with_slopes(a);
            let (v1, d1) = f.coeffs_with_slopes(a);
            if !a.is_finite() {
                continue; // the model's own evaluation (NaN compares unequal)
            }
            assert!(same(&v0, &v1) && same(&d0, &d1), "alpha {a}: {v0:?} {v1:?}");
            // the values-only path gives the same values
            assert!(same(&f.coeffs(a), &v1), "alpha {a}: values only");
        }
    }

    #[test]
    fn fast_coefficients_equal_the_curves_on_the_presets_and_other_models() {
        for name in ["paper-fighter", "f16"] {
            let ac = crate::parse_aircraft(crate::presets::preset(name).unwrap()).unwrap();
            check(&ac.model);
        }
        check(&wiggly_model());
        // mixed: linear tables on different grids, clamped, a PCHIP table, a polynomial
        let mut m = wiggly_model();
        let t = |x: &[f64], v: &[f64], i, e| {
            Curve::Table(Table::new(x.to_vec(), v.to_vec(), i, e).unwrap())
        };
        use Extrapolation as E;
        use Interpolation as I;
        m.roll.beta = t(
            &[-0.3, 0.0, 0.2, 0.7],
            &[1.0, -2.0, 0.5, 3.0],
            I::Linear,
            E::Linear,
        );
        m.roll.p = t(&[-0.25, 0.1, 0.45], &[0.3, 0.1, -0.4], I::Linear, E::Clamp);
        m.yaw.r = t(
            &[-0.2, 0.05, 0.3, 0.6],
            &[0.2, 0.1, 0.4, -0.1],
            I::Pchip,
            E::Linear,
        );
        m.pitch.constant = t(&[-0.1, 0.4], &[0.05, -0.02], I::Linear, E::Error);
        m.beta.da = Curve::Const(-0.0);
        check(&m);
    }
}
