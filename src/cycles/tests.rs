//! The cycle continuation on systems whose limit cycles are known exactly:
//! the Hopf normal form in polar coordinates embedded in five states (three
//! decaying states, one driven by the squared radius), rotated by a
//! Householder reflection and shifted so that no coordinate is special.

use super::*;

type Mat5 = [[f64; 5]; 5];

#[derive(Clone, Copy, PartialEq)]
enum Kind {
    /// r' = mu r - r^3: cycle r^2 = mu for mu > 0, stable.
    Super,
    /// r' = mu r + r^3 - r^5: cycles r^2 = (1 +- sqrt(1 + 4 mu)) / 2, fold at mu = -1/4.
    Sub,
    /// Super with mu = lambda (1 - lambda): Hopf points at 0 and 1, one family joining them.
    TwoHopf,
}

struct NormalForm {
    kind: Kind,
    omega: f64,
    /// Frequency growth with r^2: theta' = omega + b r^2.
    b: f64,
    c: [f64; 5],
    q: Mat5,
}

fn householder() -> Mat5 {
    let v = [1.0, 2.0, -1.0, 0.5, 3.0];
    let n2: f64 = v.iter().map(|x| x * x).sum();
    std::array::from_fn(|i| {
        std::array::from_fn(|j| f64::from(u8::from(i == j)) - 2.0 * v[i] * v[j] / n2)
    })
}

impl NormalForm {
    fn new(kind: Kind) -> Self {
        NormalForm {
            kind,
            omega: 1.3,
            b: 0.4,
            c: [0.1, -0.2, 0.3, 0.05, 0.7],
            q: householder(),
        }
    }
    fn mu(&self, l: f64) -> (f64, f64) {
        match self.kind {
            Kind::TwoHopf => (l * (1.0 - l), 1.0 - 2.0 * l),
            _ => (l, 1.0),
        }
    }
    /// Radial growth g(rho) in r' = r g(r^2) and its rho-derivative.
    fn g(&self, mu: f64, rho: f64) -> (f64, f64) {
        match self.kind {
            Kind::Sub => (mu + rho - rho * rho, 1.0 - 2.0 * rho),
            _ => (mu - rho, -1.0),
        }
    }
    fn to_u(&self, x: &[f64; 5]) -> [f64; 5] {
        // Q is symmetric and orthogonal
        std::array::from_fn(|i| (0..5).map(|k| self.q[i][k] * (x[k] - self.c[k])).sum())
    }
    fn rho_of(&self, x: &[f64; 5]) -> f64 {
        let u = self.to_u(x);
        u[0] * u[0] + u[1] * u[1]
    }
    fn qv(&self, v: &[f64; 5]) -> [f64; 5] {
        std::array::from_fn(|i| (0..5).map(|k| self.q[i][k] * v[k]).sum())
    }
}

impl Field for NormalForm {
    fn rhs(&self, x: &[f64; 5], l: f64) -> [f64; 5] {
        let u = self.to_u(x);
        let rho = u[0] * u[0] + u[1] * u[1];
        let (g, _) = self.g(self.mu(l).0, rho);
        let w = self.omega + self.b * rho;
        self.qv(&[
            g * u[0] - w * u[1],
            w * u[0] + g * u[1],
            -u[2] + rho,
            -2.0 * u[3],
            -0.5 * u[4] + 0.3 * u[2],
        ])
    }
    fn jac(&self, x: &[f64; 5], l: f64) -> Mat5 {
        let u = self.to_u(x);
        let rho = u[0] * u[0] + u[1] * u[1];
        let (g, gr) = self.g(self.mu(l).0, rho);
        let w = self.omega + self.b * rho;
        let (u0, u1) = (u[0], u[1]);
        let mut ju = [[0.0; 5]; 5];
        ju[0][0] = g + 2.0 * gr * u0 * u0 - 2.0 * self.b * u0 * u1;
        ju[0][1] = 2.0 * gr * u0 * u1 - w - 2.0 * self.b * u1 * u1;
        ju[1][0] = w + 2.0 * self.b * u0 * u0 + 2.0 * gr * u0 * u1;
        ju[1][1] = 2.0 * self.b * u0 * u1 + g + 2.0 * gr * u1 * u1;
        ju[2][0] = 2.0 * u0;
        ju[2][1] = 2.0 * u1;
        ju[2][2] = -1.0;
        ju[3][3] = -2.0;
        ju[4][2] = 0.3;
        ju[4][4] = -0.5;
        // J_x = Q J_u Q
        let t: Mat5 = std::array::from_fn(|i| {
            std::array::from_fn(|j| (0..5).map(|k| ju[i][k] * self.q[k][j]).sum())
        });
        std::array::from_fn(|i| {
            std::array::from_fn(|j| (0..5).map(|k| self.q[i][k] * t[k][j]).sum())
        })
    }
    fn d_lambda(&self, x: &[f64; 5], l: f64) -> [f64; 5] {
        let u = self.to_u(x);
        let dmu = self.mu(l).1;
        self.qv(&[dmu * u[0], dmu * u[1], 0.0, 0.0, 0.0])
    }
}

fn fine() -> CycleOptions {
    CycleOptions {
        h_max_s: 0.004,
        ds_max: 0.05,
        ..Default::default()
    }
}

/// Non-trivial multipliers sorted descending (all real here).
fn nontrivial(o: &Orbit) -> Vec<f64> {
    let mut v: Vec<f64> = o.floquet.nontrivial().map(|m| m.0).collect();
    v.sort_by(|a, b| b.total_cmp(a));
    v
}

#[test]
fn supercritical_normal_form_reproduces_radius_period_and_multipliers() {
    let nf = NormalForm::new(Kind::Super);
    let o = CycleOptions {
        lambda_max: 0.6,
        ..fine()
    };
    let fam = family(&nf, &nf.c, 0.01, &o).unwrap();
    assert!(fam.hopf.lambda.abs() < 1e-12, "Hopf at {}", fam.hopf.lambda);
    assert!((fam.hopf.omega - nf.omega).abs() < 1e-12);
    assert_eq!(fam.criticality, Criticality::Supercritical);
    assert_eq!(fam.end, FamilyEnd::ControlLimit);
    assert!(fam.orbits.len() >= 10, "{} orbits", fam.orbits.len());
    assert!(fam.events.is_empty(), "{:?}", fam.events);
    for orb in &fam.orbits {
        let mu = orb.lambda;
        assert!(mu > 0.0);
        let rho = nf.rho_of(&orb.start);
        assert!((rho - mu).abs() < 1e-8, "r^2 {rho} vs mu {mu}");
        let t = 2.0 * std::f64::consts::PI / (nf.omega + nf.b * mu);
        assert!(
            (orb.period_s - t).abs() < 1e-8 * t,
            "T {} vs {t}",
            orb.period_s
        );
        assert!(
            orb.floquet.trivial_error < 1e-8,
            "{}",
            orb.floquet.trivial_error
        );
        assert!(orb.stable());
        // the radial multiplier exp(-2 mu T) and the three decaying states
        let mut want = vec![
            (-2.0 * mu * t).exp(),
            (-t).exp(),
            (-2.0 * t).exp(),
            (-0.5 * t).exp(),
        ];
        want.sort_by(|a, b| b.total_cmp(a));
        for (g, w) in nontrivial(orb).iter().zip(&want) {
            assert!((g - w).abs() < 1e-6 * w.max(1e-3), "multiplier {g} vs {w}");
        }
    }
    // near the Hopf point: period -> 2 pi / omega, amplitude ~ sqrt(mu)
    let first = &fam.orbits[0];
    assert!(first.lambda < 1e-3);
    assert!((first.period_s - 2.0 * std::f64::consts::PI / nf.omega).abs() < 1e-2);
}

#[test]
fn subcritical_normal_form_turns_at_the_fold_of_cycles_and_gains_stability() {
    let nf = NormalForm::new(Kind::Sub);
    let o = CycleOptions {
        lambda_max: 0.5,
        ..fine()
    };
    let fam = family(&nf, &nf.c, -0.01, &o).unwrap();
    assert_eq!(fam.criticality, Criticality::Subcritical);
    assert_eq!(fam.end, FamilyEnd::ControlLimit, "{:?}", fam.warnings);
    let folds: Vec<_> = fam
        .events
        .iter()
        .filter(|e| e.kind == EventKind::Fold)
        .collect();
    assert_eq!(folds.len(), 1, "{:?}", fam.events);
    assert_eq!(fam.events.len(), 1, "only the fold: {:?}", fam.events);
    assert!(
        (folds[0].lambda + 0.25).abs() < 1e-4,
        "fold at {}",
        folds[0].lambda
    );
    for orb in &fam.orbits {
        let rho = nf.rho_of(&orb.start);
        let d = (1.0 + 4.0 * orb.lambda).sqrt();
        let want = if rho < 0.5 {
            (1.0 - d) / 2.0
        } else {
            (1.0 + d) / 2.0
        };
        assert!(
            (rho - want).abs() < 1e-7,
            "r^2 {rho} vs {want} at {}",
            orb.lambda
        );
        if (rho - 0.5).abs() > 0.02 {
            assert_eq!(orb.stable(), rho > 0.5, "rho {rho}");
            let t = orb.period_s;
            let radial = (2.0 * rho * (1.0 - 2.0 * rho) * t).exp();
            let got = nontrivial(orb);
            assert!(
                got.iter()
                    .any(|g| (g - radial).abs() < 1e-5 * radial.max(1e-3)),
                "{got:?} lacks {radial}"
            );
        }
    }
}

#[test]
fn a_family_between_two_hopf_points_returns_to_the_second() {
    let nf = NormalForm::new(Kind::TwoHopf);
    let fam = family(&nf, &nf.c, 0.02, &fine()).unwrap();
    assert_eq!(
        fam.end,
        FamilyEnd::ReturnedToHopf,
        "{} orbits",
        fam.orbits.len()
    );
    let last = fam.orbits.last().unwrap();
    assert!((last.lambda - 1.0).abs() < 0.02, "ends at {}", last.lambda);
    for orb in &fam.orbits {
        let mu = orb.lambda * (1.0 - orb.lambda);
        assert!((nf.rho_of(&orb.start) - mu).abs() < 1e-8);
    }
}

#[test]
fn options_are_checked() {
    let nf = NormalForm::new(Kind::Super);
    let bad = CycleOptions {
        segments: 1,
        ..Default::default()
    };
    assert_eq!(
        family(&nf, &nf.c, 0.0, &bad).unwrap_err().kind(),
        "InvalidOption"
    );
    let bad = CycleOptions {
        h_max_s: f64::NAN,
        ..Default::default()
    };
    assert!(family(&nf, &nf.c, 0.0, &bad).is_err());
}
