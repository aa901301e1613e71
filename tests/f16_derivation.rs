//! F-16 (NASA TP-1538 as reduced by Stevens & Lewis) preset: the derivation of
//! `presets/f16.json` from the shipped tables in `data/f16_stevens_lewis_lowspeed/`,
//! and its checks.
//!
//! 1. The full Stevens & Lewis / DAVE-ML coefficient build-up is implemented from
//!    the CSVs and checked against the 17 NASA check cases (tolerance 1e-6).
//! 2. The PSS-model coefficients (jumpcalc-aircraft/1, form 1, per degree) are
//!    derived from that same build-up at a documented flight condition.
//! 3. The generated preset is compared with the committed `presets/f16.json`
//!    (numbers to 1e-9 relative). `JUMPCALC_REGENERATE=1 cargo test --test
//!    f16_derivation` rewrites the preset instead.
//!
//! Every step and choice is documented in
//! `data/f16_stevens_lewis_lowspeed/DERIVATION.md`.

use serde_json::Value;
use std::fs;
use std::path::{Path, PathBuf};

// ---------------------------------------------------------------------------
// Files
// ---------------------------------------------------------------------------

fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("data/f16_stevens_lewis_lowspeed")
}

fn preset_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("presets/f16.json")
}

/// A CSV file as header + rows of raw fields. The shipped files have no quoted
/// commas except `variants_between_copies.csv`, which is not read here.
struct Csv {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

fn read_csv(name: &str) -> Csv {
    let path = data_dir().join(name);
    let text = fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let header: Vec<String> = lines
        .next()
        .unwrap_or_else(|| panic!("{name}: empty"))
        .split(',')
        .map(|s| s.trim().to_string())
        .collect();
    let rows: Vec<Vec<String>> = lines
        .map(|l| l.split(',').map(|s| s.trim().to_string()).collect())
        .collect();
    for (i, r) in rows.iter().enumerate() {
        assert!(
            r.len() >= header.len(),
            "{name}: row {} has {} fields",
            i + 2,
            r.len()
        );
    }
    Csv { header, rows }
}

fn num(s: &str, what: &str) -> f64 {
    s.parse::<f64>()
        .unwrap_or_else(|e| panic!("{what}: cannot parse {s:?}: {e}"))
}

impl Csv {
    fn col(&self, name: &str) -> usize {
        self.header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no column {name:?} in {:?}", self.header))
    }
    fn column(&self, name: &str) -> Vec<f64> {
        let j = self.col(name);
        self.rows.iter().map(|r| num(&r[j], name)).collect()
    }
}

/// Breakpoint value encoded in a column name's last `_` field: `m24` = -24,
/// `p5` = +5, `0` = 0 (e.g. `Cm_de_deg_m24`, `Cl_beta_deg_p5`).
fn axis_value(col_name: &str) -> f64 {
    let s = col_name.rsplit('_').next().unwrap_or("");
    match s.as_bytes().first() {
        Some(b'm') => -num(&s[1..], col_name),
        Some(b'p') => num(&s[1..], col_name),
        _ => num(s, col_name),
    }
}

// ---------------------------------------------------------------------------
// Tables, linear interpolation, clamped at the ends (DAVE-ML extrapolate="neither")
// ---------------------------------------------------------------------------

/// Segment index k and fraction t in [0, 1] for x on the strictly increasing axis xs,
/// clamped to the axis ends.
fn locate(xs: &[f64], x: f64) -> (usize, f64) {
    let n = xs.len();
    assert!(n >= 2);
    let x = x.clamp(xs[0], xs[n - 1]);
    let k = xs[..n - 1].iter().rposition(|&b| b <= x).unwrap_or(0);
    (k, (x - xs[k]) / (xs[k + 1] - xs[k]))
}

#[derive(Clone)]
struct Table1 {
    x: Vec<f64>,
    y: Vec<f64>,
}

impl Table1 {
    fn eval(&self, x: f64) -> f64 {
        let (k, t) = locate(&self.x, x);
        self.y[k] + t * (self.y[k + 1] - self.y[k])
    }
}

/// z[i][j] at (alpha x[i], second variable y[j]).
struct Table2 {
    x: Vec<f64>,
    y: Vec<f64>,
    z: Vec<Vec<f64>>,
}

impl Table2 {
    fn load(file: &str) -> Table2 {
        let csv = read_csv(file);
        assert_eq!(csv.header[0], "alpha_deg", "{file}");
        let y: Vec<f64> = csv.header[1..].iter().map(|h| axis_value(h)).collect();
        assert!(
            y.windows(2).all(|w| w[0] < w[1]),
            "{file}: second axis not increasing"
        );
        let x = csv.column("alpha_deg");
        let z = csv
            .rows
            .iter()
            .map(|r| {
                r[1..csv.header.len()]
                    .iter()
                    .map(|s| num(s, file))
                    .collect()
            })
            .collect();
        Table2 { x, y, z }
    }
    fn eval(&self, x: f64, y: f64) -> f64 {
        let (i, s) = locate(&self.x, x);
        let (j, t) = locate(&self.y, y);
        let z = &self.z;
        let lo = z[i][j] + t * (z[i][j + 1] - z[i][j]);
        let hi = z[i + 1][j] + t * (z[i + 1][j + 1] - z[i + 1][j]);
        lo + s * (hi - lo)
    }
}

// ---------------------------------------------------------------------------
// The Stevens & Lewis / DAVE-ML build-up
// ---------------------------------------------------------------------------

struct Damping {
    cxq: Table1,
    cyr: Table1,
    cyp: Table1,
    czq: Table1,
    clr: Table1,
    clp: Table1,
    cmq: Table1,
    cnr: Table1,
    cnp: Table1,
}

/// Everything in `data/f16_stevens_lewis_lowspeed/` that the model needs.
struct F16 {
    cx: Table2,
    cz0: Table1,
    cm: Table2,
    cl: Table2,
    cn: Table2,
    dlda: Table2,
    dldr: Table2,
    dnda: Table2,
    dndr: Table2,
    damp: Damping,
    // constants.csv
    s: f64,
    b: f64,
    cbar: f64,
    xcg_ref: f64,
    xcg_nominal: f64,
    weight: f64,
    g: f64,
    ixx: f64,
    iyy: f64,
    izz: f64,
    ixz: f64,
    h_engine: f64,
    de_norm: f64,
    da_norm: f64,
    dr_norm: f64,
    cy_beta: f64,
    cy_da_full: f64,
    cy_dr_full: f64,
    cz_de_full: f64,
}

/// Inputs of the build-up: V ft/s; alpha, beta, controls deg; rates rad/s; xcg in cbar.
#[derive(Clone, Copy, Debug)]
struct Input {
    v: f64,
    alpha: f64,
    beta: f64,
    p: f64,
    q: f64,
    r: f64,
    de: f64,
    da: f64,
    dr: f64,
    xcg: f64,
}

/// Body-axis totals about the cg at xcg.
#[derive(Clone, Copy, Debug, Default)]
struct Coeffs {
    cx: f64,
    cy: f64,
    cz: f64,
    cl: f64,
    cm: f64,
    cn: f64,
}

impl F16 {
    fn load() -> F16 {
        let one = |file: &str, col: &str| {
            let csv = read_csv(file);
            Table1 {
                x: csv.column("alpha_deg"),
                y: csv.column(col),
            }
        };
        let d = read_csv("damping_alpha.csv");
        let dcol = |c: &str| Table1 {
            x: d.column("alpha_deg"),
            y: d.column(c),
        };
        let consts = read_csv("constants.csv");
        let k = |name: &str| {
            let row = consts
                .rows
                .iter()
                .find(|r| r[0] == name)
                .unwrap_or_else(|| panic!("constants.csv: no {name}"));
            num(&row[1], name)
        };
        F16 {
            cx: Table2::load("CX_alpha_de.csv"),
            cz0: one("CZ0_alpha.csv", "CZ0"),
            cm: Table2::load("Cm_alpha_de.csv"),
            cl: Table2::load("Cl_alpha_beta.csv"),
            cn: Table2::load("Cn_alpha_beta.csv"),
            dlda: Table2::load("DLDA_alpha_beta.csv"),
            dldr: Table2::load("DLDR_alpha_beta.csv"),
            dnda: Table2::load("DNDA_alpha_beta.csv"),
            dndr: Table2::load("DNDR_alpha_beta.csv"),
            damp: Damping {
                cxq: dcol("CXq_per_rad"),
                cyr: dcol("CYr_per_rad"),
                cyp: dcol("CYp_per_rad"),
                czq: dcol("CZq_per_rad"),
                clr: dcol("Clr_per_rad"),
                clp: dcol("Clp_per_rad"),
                cmq: dcol("Cmq_per_rad"),
                cnr: dcol("Cnr_per_rad"),
                cnp: dcol("Cnp_per_rad"),
            },
            s: k("S_ref"),
            b: k("b_span"),
            cbar: k("cbar"),
            xcg_ref: k("xcg_ref_MRC"),
            xcg_nominal: k("xcg_nominal"),
            weight: k("weight"),
            g: k("g"),
            ixx: k("Ixx"),
            iyy: k("Iyy"),
            izz: k("Izz"),
            ixz: k("Ixz"),
            h_engine: k("h_engine"),
            de_norm: k("de_norm"),
            da_norm: k("da_norm"),
            dr_norm: k("dr_norm"),
            cy_beta: k("CY_beta"),
            cy_da_full: k("CY_da_full"),
            cy_dr_full: k("CY_dr_full"),
            cz_de_full: k("CZ_de_full"),
        }
    }

    /// The alpha grid shared by every table (deg).
    fn alpha_grid(&self) -> Vec<f64> {
        let a = self.cz0.x.clone();
        for t in [&self.cx, &self.cm, &self.cl, &self.cn] {
            assert_eq!(t.x, a);
        }
        for t in [&self.dlda, &self.dldr, &self.dnda, &self.dndr] {
            assert_eq!(t.x, a);
        }
        assert_eq!(self.damp.cmq.x, a);
        a
    }

    /// Stevens & Lewis / DAVE-ML `F16_aero.dml` build-up (README "Model build-up").
    fn aero(&self, i: &Input) -> Coeffs {
        let a = i.alpha;
        let d = &self.damp;
        let cq = self.cbar / (2.0 * i.v);
        let bv = self.b / (2.0 * i.v);
        let dail = i.da / self.da_norm;
        let drdr = i.dr / self.dr_norm;
        // Cl and Cn tables hold |beta| >= 0; antisymmetric in beta.
        let sgn = if i.beta < 0.0 { -1.0 } else { 1.0 };
        let ab = i.beta.abs();
        let dx = self.xcg_ref - i.xcg;

        let cx = self.cx.eval(a, i.de) + cq * i.q * d.cxq.eval(a);
        let cy = self.cy_beta * i.beta
            + self.cy_da_full * dail
            + self.cy_dr_full * drdr
            + bv * (d.cyr.eval(a) * i.r + d.cyp.eval(a) * i.p);
        let cz = self.cz0.eval(a) * (1.0 - i.beta.to_radians().powi(2))
            + self.cz_de_full * (i.de / self.de_norm)
            + cq * i.q * d.czq.eval(a);
        let cl = sgn * self.cl.eval(a, ab)
            + self.dlda.eval(a, i.beta) * dail
            + self.dldr.eval(a, i.beta) * drdr
            + bv * (d.clr.eval(a) * i.r + d.clp.eval(a) * i.p);
        let cm = self.cm.eval(a, i.de) + cq * i.q * d.cmq.eval(a) + cz * dx;
        let cn = sgn * self.cn.eval(a, ab)
            + self.dnda.eval(a, i.beta) * dail
            + self.dndr.eval(a, i.beta) * drdr
            + bv * (d.cnr.eval(a) * i.r + d.cnp.eval(a) * i.p)
            - cy * dx * self.cbar / self.b;
        Coeffs {
            cx,
            cy,
            cz,
            cl,
            cm,
            cn,
        }
    }
}

// ---------------------------------------------------------------------------
// Flight condition: 1976 standard atmosphere, 1-g level trim
// ---------------------------------------------------------------------------

/// Air density (slug/ft^3) of the U.S. Standard Atmosphere 1976 at geometric
/// altitude `h_ft` (troposphere and the isothermal layer, up to 20 km).
fn std_atmosphere_density(h_ft: f64) -> f64 {
    const R0: f64 = 6_356_766.0; // m, earth radius used for geopotential altitude
    const G0: f64 = 9.806_65; // m/s^2
    const R: f64 = 287.052_87; // J/(kg K)
    const T0: f64 = 288.15; // K
    const P0: f64 = 101_325.0; // Pa
    const L: f64 = -0.0065; // K/m
    const KG_M3_PER_SLUG_FT3: f64 = 515.378_818;
    let z = h_ft * 0.3048;
    let h = R0 * z / (R0 + z); // geopotential, m
    assert!(
        (0.0..=20_000.0).contains(&h),
        "altitude outside 0..20 km (geopotential)"
    );
    let (t, p) = if h <= 11_000.0 {
        let t = T0 + L * h;
        (t, P0 * (t / T0).powf(-G0 / (L * R)))
    } else {
        let t11 = T0 + L * 11_000.0;
        let p11 = P0 * (t11 / T0).powf(-G0 / (L * R));
        (t11, p11 * (-G0 * (h - 11_000.0) / (R * t11)).exp())
    };
    p / (R * t) / KG_M3_PER_SLUG_FT3
}

#[derive(Clone, Copy, Debug)]
enum Air {
    /// Geometric altitude (ft); rho from the 1976 standard atmosphere.
    AltitudeFt(f64),
    /// Dynamic pressure given directly (psf); the altitude is then not stated.
    QbarPsf(f64),
}

/// The parameters of the generator. Change `preset_condition()` and re-run
/// `JUMPCALC_REGENERATE=1 cargo test --test f16_derivation` to re-derive.
#[derive(Clone, Copy, Debug)]
struct Condition {
    air: Air,
    v_fps: f64,
    /// Elevator (deg) about which Cm(alpha, de) is linearised and CX(alpha, de)
    /// is evaluated; None = the 1-g level-flight trim elevator.
    de0_deg: Option<f64>,
    /// Centre of gravity (fraction of cbar). 0.35 = xcg_ref: the cg terms vanish.
    xcg: f64,
}

/// The flight condition of the committed preset (see DERIVATION.md, "Flight condition").
fn preset_condition() -> Condition {
    Condition {
        air: Air::AltitudeFt(10_000.0),
        v_fps: 500.0,
        de0_deg: None,
        xcg: 0.35,
    }
}

impl Condition {
    fn qbar(&self) -> f64 {
        match self.air {
            Air::AltitudeFt(h) => 0.5 * std_atmosphere_density(h) * self.v_fps * self.v_fps,
            Air::QbarPsf(q) => q,
        }
    }
}

fn bisect(mut lo: f64, mut hi: f64, f: impl Fn(f64) -> f64) -> f64 {
    let mut flo = f(lo);
    assert!(flo * f(hi) <= 0.0, "bisect: no sign change on [{lo}, {hi}]");
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        let fm = f(mid);
        if fm == 0.0 {
            return mid;
        }
        if flo * fm < 0.0 {
            hi = mid;
        } else {
            lo = mid;
            flo = fm;
        }
        if hi - lo < 1e-13 {
            break;
        }
    }
    0.5 * (lo + hi)
}

#[derive(Clone, Copy, Debug)]
struct Trim {
    alpha_deg: f64,
    de_deg: f64,
}

impl F16 {
    fn sym_input(&self, c: &Condition, alpha: f64, de: f64) -> Input {
        Input {
            v: c.v_fps,
            alpha,
            beta: 0.0,
            p: 0.0,
            q: 0.0,
            r: 0.0,
            de,
            da: 0.0,
            dr: 0.0,
            xcg: c.xcg,
        }
    }

    /// Elevator (deg) with Cm(alpha, de) = 0 at the condition's cg (full tables).
    /// Cm decreases with de on [-24, 12] at every alpha of the table.
    fn trim_elevator(&self, c: &Condition, alpha: f64) -> Option<f64> {
        let f = |de: f64| self.aero(&self.sym_input(c, alpha, de)).cm;
        let (lo, hi) = (-24.0, 12.0);
        (f(lo) * f(hi) <= 0.0).then(|| bisect(lo, hi, f))
    }

    /// 1-g wings-level, unaccelerated trim from the full build-up: beta = p = q = r = 0,
    /// theta = alpha (gamma = 0), so the body-z force balance is
    /// qbar S CZ(alpha, de) + W cos(alpha) = 0, with Cm(alpha, de) = 0 (CX is balanced by
    /// thrust). Returns every solution in the table's alpha range, lowest alpha first.
    fn trims_1g(&self, c: &Condition) -> Vec<Trim> {
        let qs = c.qbar() * self.s;
        let resid = |a: f64| -> Option<f64> {
            let de = self.trim_elevator(c, a)?;
            Some(self.aero(&self.sym_input(c, a, de)).cz * qs + self.weight * a.to_radians().cos())
        };
        let grid = self.alpha_grid();
        let (a0, a1) = (grid[0], grid[grid.len() - 1]);
        let n = ((a1 - a0) / 0.05).round() as usize; // 0.05-deg scan
        let mut out = Vec::new();
        let mut prev: Option<(f64, f64)> = None;
        for k in 0..=n {
            let a = a0 + (a1 - a0) * k as f64 / n as f64;
            let Some(fa) = resid(a) else {
                prev = None;
                continue;
            };
            if let Some((ap, fp)) = prev {
                if fp * fa <= 0.0 && fp != 0.0 {
                    let alpha = bisect(ap, a, |x| resid(x).unwrap_or(f64::NAN));
                    let de = self.trim_elevator(c, alpha).unwrap();
                    out.push(Trim {
                        alpha_deg: alpha,
                        de_deg: de,
                    });
                }
            }
            prev = Some((a, fa));
        }
        out
    }
}

// ---------------------------------------------------------------------------
// PSS-model coefficients (form 1, angle_unit "deg") from the build-up
// ---------------------------------------------------------------------------

/// Coefficient arrays over the alpha grid, in the order they are written.
struct Derived {
    alpha: Vec<f64>,
    trim: Trim,
    de0: f64,
    /// Table breakpoints bounding de0: the elevator interval over which the
    /// linearised Cm equals the table exactly.
    de_seg: (f64, f64),
    coeffs: Vec<(&'static str, Vec<f64>)>,
}

impl Derived {
    fn get(&self, name: &str) -> &[f64] {
        &self
            .coeffs
            .iter()
            .find(|(n, _)| *n == name)
            .unwrap_or_else(|| panic!("no coefficient {name}"))
            .1
    }
}

/// Table breakpoints just below and just above de0; if de0 is itself a
/// breakpoint, its two neighbours (a central difference over both segments).
fn bracket(axis: &[f64], x: f64) -> (f64, f64) {
    let lo = axis.iter().rev().find(|&&b| b < x).copied();
    let hi = axis.iter().find(|&&b| b > x).copied();
    match (lo, hi) {
        (Some(l), Some(h)) => (l, h),
        (None, Some(_)) => (axis[0], axis[1]),
        (Some(_), None) => (axis[axis.len() - 2], axis[axis.len() - 1]),
        (None, None) => panic!("degenerate axis"),
    }
}

fn derive(f16: &F16, c: &Condition) -> Derived {
    let trims = f16.trims_1g(c);
    let trim = *trims
        .first()
        .expect("no 1-g trim in the alpha range at this condition");
    let de0 = c.de0_deg.unwrap_or(trim.de_deg);
    let de_seg = bracket(&f16.cm.y, de0);
    let alpha = f16.alpha_grid();
    let v = c.v_fps;
    // Rates giving a unit nondimensional rate: p b/2V = 1, q cbar/2V = 1, r b/2V = 1.
    let (p1, q1, r1) = (2.0 * v / f16.b, 2.0 * v / f16.cbar, 2.0 * v / f16.b);

    let names = [
        "CZ", "CZde", "CX", "Cm", "Cmde", "Cmq", "Cmadot", "CYb", "CYp", "CYr", "CYda", "CYdr",
        "Clb", "Clp", "Clr", "Clda", "Cldr", "Cnb", "Cnp", "Cnr", "Cnda", "Cndr",
    ];
    let mut cols: Vec<(&'static str, Vec<f64>)> = names.iter().map(|&n| (n, Vec::new())).collect();
    for &a in &alpha {
        let base = f16.sym_input(c, a, de0);
        let c0 = f16.aero(&base);
        let with = |f: &dyn Fn(&mut Input)| {
            let mut i = base;
            f(&mut i);
            f16.aero(&i)
        };
        // Symmetric: CZ and Cm are linear in de over the de0 segment (CZ everywhere).
        let cz_up = with(&|i| i.de = de0 + 1.0).cz;
        let czde = cz_up - c0.cz;
        let (lo, hi) = de_seg;
        let cmde = (with(&|i| i.de = hi).cm - with(&|i| i.de = lo).cm) / (hi - lo);
        let cmq = with(&|i| i.q = q1).cm - c0.cm;
        // Lateral-directional, all at beta = 0 except the beta secants.
        let b5 = with(&|i| i.beta = 5.0);
        let b1 = with(&|i| i.beta = 1.0);
        let pp = with(&|i| i.p = p1);
        let rr = with(&|i| i.r = r1);
        let da1 = with(&|i| i.da = 1.0);
        let dr1 = with(&|i| i.dr = 1.0);
        let row = [
            c0.cz - czde * de0,
            czde,
            c0.cx,
            c0.cm - cmde * de0,
            cmde,
            cmq,
            0.0,
            b1.cy - c0.cy,
            pp.cy - c0.cy,
            rr.cy - c0.cy,
            da1.cy - c0.cy,
            dr1.cy - c0.cy,
            (b5.cl - c0.cl) / 5.0,
            pp.cl - c0.cl,
            rr.cl - c0.cl,
            da1.cl - c0.cl,
            dr1.cl - c0.cl,
            (b5.cn - c0.cn) / 5.0,
            pp.cn - c0.cn,
            rr.cn - c0.cn,
            da1.cn - c0.cn,
            dr1.cn - c0.cn,
        ];
        for (col, x) in cols.iter_mut().zip(row) {
            col.1.push(x);
        }
    }
    Derived {
        alpha,
        trim,
        de0,
        de_seg,
        coeffs: cols,
    }
}

// ---------------------------------------------------------------------------
// JSON output with a fixed key order (serde_json's Map would sort the keys)
// ---------------------------------------------------------------------------

enum J {
    N(f64),
    S(String),
    B(bool),
    A(Vec<J>),
    O(Vec<(&'static str, J)>),
}

/// 12 significant digits: removes the 1e-17 noise of the build-up differences
/// (e.g. -0.19/25 = -0.007600000000000001) while staying far inside 1e-9.
/// Values below 1e-14 in magnitude are such noise around an exact zero.
fn round12(x: f64) -> f64 {
    let r: f64 = format!("{x:.11e}").parse().unwrap();
    if r.abs() < 1e-14 {
        0.0
    } else {
        r
    }
}

fn num_array(xs: &[f64]) -> J {
    J::A(xs.iter().map(|&x| J::N(round12(x))).collect())
}

/// A coefficient constant over alpha is written as a single number.
fn coeff_value(xs: &[f64]) -> J {
    let r: Vec<f64> = xs.iter().map(|&x| round12(x)).collect();
    if r.iter().all(|&x| x == r[0]) {
        J::N(r[0])
    } else {
        J::A(r.into_iter().map(J::N).collect())
    }
}

fn write_json(j: &J, indent: usize, out: &mut String) {
    let pad = |n: usize| "  ".repeat(n);
    match j {
        J::N(x) => {
            assert!(x.is_finite(), "non-finite number in preset");
            out.push_str(&format!("{x}"));
        }
        J::S(s) => out.push_str(&serde_json::to_string(s).unwrap()),
        J::B(b) => out.push_str(if *b { "true" } else { "false" }),
        J::A(items) => {
            // All arrays in the preset are short lists of numbers: one line.
            out.push('[');
            for (k, it) in items.iter().enumerate() {
                if k > 0 {
                    out.push_str(", ");
                }
                write_json(it, indent, out);
            }
            out.push(']');
        }
        J::O(fields) => {
            out.push_str("{\n");
            for (k, (key, val)) in fields.iter().enumerate() {
                out.push_str(&format!("{}\"{}\": ", pad(indent + 1), key));
                write_json(val, indent + 1, out);
                out.push_str(if k + 1 < fields.len() { ",\n" } else { "\n" });
            }
            out.push_str(&pad(indent));
            out.push('}');
        }
    }
}

/// 10000 -> "10,000" (whole feet).
fn thousands(x: f64) -> String {
    let digits = format!("{:.0}", x.abs());
    let mut out = String::new();
    for (k, ch) in digits.chars().enumerate() {
        if k > 0 && (digits.len() - k) % 3 == 0 {
            out.push(',');
        }
        out.push(ch);
    }
    if x < 0.0 {
        out.insert(0, '-');
    }
    out
}

fn describe_air(c: &Condition) -> String {
    match c.air {
        Air::AltitudeFt(h) => format!(
            "{} ft (1976 standard atmosphere, rho {:.6e} slug/ft^3)",
            thousands(h),
            std_atmosphere_density(h)
        ),
        Air::QbarPsf(q) => format!("qbar {q} psf given directly"),
    }
}

fn generate_preset(f16: &F16, c: &Condition) -> String {
    let d = derive(f16, c);
    let qbar = c.qbar();
    let mut coeffs: Vec<(&'static str, J)> = Vec::new();
    for (name, xs) in &d.coeffs {
        coeffs.push((name, coeff_value(xs)));
    }
    let alt = match c.air {
        Air::AltitudeFt(h) => format!("{} ft, ", thousands(h)),
        Air::QbarPsf(_) => String::new(),
    };
    let name = format!(
        "F-16 (NASA TP-1538 / Stevens & Lewis low-speed model), {alt}{:.0} ft/s, 1-g trim",
        c.v_fps
    );
    let source = format!(
        "NASA TP-1538 (Nguyen et al. 1979) wind-tunnel data as reduced by Stevens & Lewis, \
         Aircraft Control and Simulation, App. A; numbers from NASA's DAVE-ML F16_aero.dml \
         (E. B. Jackson, rev. 400, Morelli's version), shipped in data/f16_stevens_lewis_lowspeed/. \
         Derived by tests/f16_derivation.rs (steps in data/f16_stevens_lewis_lowspeed/DERIVATION.md; regenerate with \
         JUMPCALC_REGENERATE=1 cargo test --test f16_derivation). \
         Condition: {air}, V {v:.0} ft/s, qbar {qbar:.3} psf, xcg {xcg} cbar. \
         1-g level trim from the full tables (theta = alpha): alpha {ta:.3} deg, de {tde:.3} deg. \
         Cm and Cmde linearised in de about de0 = {de0:.3} deg (slope of the Cm(alpha, de) table \
         segment {lo:.0}..{hi:.0} deg, exact there); CX evaluated at de0. Beta and control \
         derivatives per deg: Clb, Cnb secants Cl(alpha, 5 deg)/5, Cn(alpha, 5 deg)/5; DLDA/20, \
         DLDR/30, DNDA/20, DNDR/30 at beta = 0. Positive aileron gives negative Cl in these data \
         (aileron_sign -1); positive de trailing edge down (Cm < 0); positive rudder trailing \
         edge left (Cn < 0). Dropped: CX dynamics (constant speed), CXq, CZq, the CZ beta^2 \
         factor and all beta dependence beyond the secants, engine angular momentum \
         ({he} slug ft^2/s), the cg term (xcg = xcg_ref). Body axes with Ixz: the loader rotates \
         to principal axes.",
        air = describe_air(c),
        v = c.v_fps,
        xcg = c.xcg,
        ta = d.trim.alpha_deg,
        tde = d.trim.de_deg,
        de0 = d.de0,
        lo = d.de_seg.0,
        hi = d.de_seg.1,
        he = f16.h_engine,
    );
    let a0 = d.alpha[0];
    let a1 = d.alpha[d.alpha.len() - 1];
    let model = J::O(vec![
        ("kind", J::S("nondimensional".into())),
        ("S_ft2", J::N(f16.s)),
        ("b_ft", J::N(f16.b)),
        ("cbar_ft", J::N(f16.cbar)),
        ("weight_lb", J::N(f16.weight)),
        ("g_fps2", J::N(f16.g)),
        ("Ix_slugft2", J::N(f16.ixx)),
        ("Iy_slugft2", J::N(f16.iyy)),
        ("Iz_slugft2", J::N(f16.izz)),
        ("Ixz_slugft2", J::N(f16.ixz)),
        ("V_fps", J::N(c.v_fps)),
        ("qbar_psf", J::N(round12(qbar))),
        ("angle_unit", J::S("deg".into())),
        ("qr_term", J::B(false)),
        ("theta0_deg", J::N(round12(d.trim.alpha_deg))),
        ("alpha_deg", num_array(&d.alpha)),
        ("coefficients", J::O(coeffs)),
    ]);
    let top = J::O(vec![
        ("format", J::S("jumpcalc-aircraft/1".into())),
        ("name", J::S(name)),
        ("source", J::S(source)),
        ("aileron_sign", J::N(-1.0)),
        ("alpha_range_deg", num_array(&[a0, a1])),
        ("interpolation", J::S("linear".into())),
        ("extrapolation", J::S("clamp".into())),
        ("model", model),
    ]);
    let mut out = String::new();
    write_json(&top, 0, &mut out);
    out.push('\n');
    out
}

// ---------------------------------------------------------------------------
// Comparison helpers
// ---------------------------------------------------------------------------

/// Structural equality with numbers to `rel` relative (absolute below 1e-12).
fn json_close(a: &Value, b: &Value, rel: f64, path: &str, diffs: &mut Vec<String>) {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            let scale = x.abs().max(y.abs());
            if (x - y).abs() > rel * scale && (x - y).abs() > 1e-12 {
                diffs.push(format!("{path}: {x} vs {y}"));
            }
        }
        (Value::Array(x), Value::Array(y)) => {
            if x.len() != y.len() {
                diffs.push(format!("{path}: length {} vs {}", x.len(), y.len()));
            } else {
                for (k, (u, w)) in x.iter().zip(y).enumerate() {
                    json_close(u, w, rel, &format!("{path}[{k}]"), diffs);
                }
            }
        }
        (Value::Object(x), Value::Object(y)) => {
            for (k, u) in x {
                match y.get(k) {
                    Some(w) => json_close(u, w, rel, &format!("{path}.{k}"), diffs),
                    None => diffs.push(format!("{path}.{k}: only in the first")),
                }
            }
            for k in y.keys().filter(|k| !x.contains_key(*k)) {
                diffs.push(format!("{path}.{k}: only in the second"));
            }
        }
        _ => {
            if a != b {
                diffs.push(format!("{path}: {a} vs {b}"));
            }
        }
    }
}

// ---------------------------------------------------------------------------
// Tests
// ---------------------------------------------------------------------------

/// 1. The tables are read and combined correctly: all 17 NASA check cases.
#[test]
fn daveml_check_cases() {
    let f16 = F16::load();
    let cc = read_csv("checkcases_daveml.csv");
    assert_eq!(cc.rows.len(), 17, "expected 17 NASA check cases");
    let g = |r: &Vec<String>, c: &str| num(&r[cc.col(c)], c);
    let mut worst = (0.0f64, String::new());
    for r in &cc.rows {
        let i = Input {
            v: g(r, "vt_ftps"),
            alpha: g(r, "alpha_deg"),
            beta: g(r, "beta_deg"),
            p: g(r, "p_radps"),
            q: g(r, "q_radps"),
            r: g(r, "r_radps"),
            de: g(r, "de_deg"),
            da: g(r, "da_deg"),
            dr: g(r, "dr_deg"),
            xcg: g(r, "xcg_fracMAC"),
        };
        let tol = g(r, "tol");
        let c = f16.aero(&i);
        for (name, got) in [
            ("CX", c.cx),
            ("CY", c.cy),
            ("CZ", c.cz),
            ("Cl", c.cl),
            ("Cm", c.cm),
            ("Cn", c.cn),
        ] {
            let want = g(r, name);
            let err = (got - want).abs();
            assert!(
                err <= tol,
                "check case {} ({}): {name} = {got}, NASA {want}, error {err:e} > {tol}",
                r[0],
                r[1]
            );
            if err > worst.0 {
                worst = (err, format!("case {} {name}", r[0]));
            }
        }
    }
    println!(
        "17 NASA check cases: worst error {:e} ({})",
        worst.0, worst.1
    );
}

/// Linear interpolation, clamping and the sign(beta) antisymmetry behave as documented.
#[test]
fn table_mechanics() {
    let f16 = F16::load();
    // Exact at breakpoints.
    assert_eq!(f16.cm.eval(15.0, -12.0), 0.141);
    assert_eq!(f16.dlda.eval(20.0, -20.0), -0.066);
    // Midpoints are averages.
    let m = f16.cl.eval(12.5, 7.5);
    let avg = (-0.016 - 0.03 - 0.022 - 0.041) / 4.0;
    assert!((m - avg).abs() < 1e-15);
    // Clamped outside the table (DAVE-ML extrapolate="neither").
    assert_eq!(f16.cz0.eval(60.0), f16.cz0.eval(45.0));
    assert_eq!(f16.cx.eval(-20.0, 30.0), f16.cx.eval(-10.0, 24.0));
    // Cl and Cn antisymmetric in beta (controls and rates zero).
    let c = preset_condition();
    for a in [-7.0, 3.0, 22.5, 41.0] {
        for b in [0.5, 5.0, 17.0] {
            let mut i = f16.sym_input(&c, a, 0.0);
            i.beta = b;
            let plus = f16.aero(&i);
            i.beta = -b;
            let minus = f16.aero(&i);
            assert!((plus.cl + minus.cl).abs() < 1e-15);
            assert!((plus.cn + minus.cn).abs() < 1e-15);
            assert!((plus.cz - minus.cz).abs() < 1e-15);
        }
    }
}

/// Check 2: the derived per-degree lateral derivatives agree with the file computed
/// independently in the shared data folder (rounded to 6 decimals there).
#[test]
fn derived_lateral_derivatives_cross_check() {
    let f16 = F16::load();
    let d = derive(&f16, &preset_condition());
    let x = read_csv("derived_lateral_derivatives_per_deg.csv");
    assert_eq!(x.column("alpha_deg"), d.alpha);
    let mut worst = 0.0f64;
    for (ours, theirs) in [
        ("Clb", "Cl_beta_per_deg_secant_0to5"),
        ("Cnb", "Cn_beta_per_deg_secant_0to5"),
        ("CYb", "CY_beta_per_deg"),
        ("Clda", "Cl_da_per_deg_at_beta0"),
        ("Cldr", "Cl_dr_per_deg_at_beta0"),
        ("Cnda", "Cn_da_per_deg_at_beta0"),
        ("Cndr", "Cn_dr_per_deg_at_beta0"),
        ("CYda", "CY_da_per_deg"),
        ("CYdr", "CY_dr_per_deg"),
    ] {
        for (k, (a, b)) in d.get(ours).iter().zip(x.column(theirs)).enumerate() {
            let err = (a - b).abs();
            worst = worst.max(err);
            assert!(
                err <= 5.0e-7 + 1e-12,
                "{ours} at alpha {}: derived {a}, file {b}",
                d.alpha[k]
            );
        }
    }
    println!(
        "derived lateral derivatives vs file: worst difference {worst:e} (file rounded to 1e-6)"
    );
}

/// The derivation by differencing the build-up equals the table columns it must
/// pick out (xcg = xcg_ref), and the linearised Cm is exact over the de0 segment.
#[test]
fn derived_values_match_tables() {
    let f16 = F16::load();
    let c = preset_condition();
    assert_eq!(c.xcg, f16.xcg_ref, "preset cg must be the moment reference");
    assert_eq!(c.xcg, f16.xcg_nominal);
    let d = derive(&f16, &c);
    let close = |name: &str, want: &[f64]| {
        for (k, (a, b)) in d.get(name).iter().zip(want).enumerate() {
            assert!(
                (a - b).abs() <= 1e-12,
                "{name} at alpha {}: {a} vs {b}",
                d.alpha[k]
            );
        }
    };
    let dm = &f16.damp;
    close("CZ", &f16.cz0.y);
    close("Cmq", &dm.cmq.y);
    close("CYp", &dm.cyp.y);
    close("CYr", &dm.cyr.y);
    close("Clp", &dm.clp.y);
    close("Clr", &dm.clr.y);
    close("Cnp", &dm.cnp.y);
    close("Cnr", &dm.cnr.y);
    close("Cmadot", &vec![0.0; d.alpha.len()]);
    close("CZde", &vec![-0.19 / 25.0; d.alpha.len()]);
    let cx: Vec<f64> = d.alpha.iter().map(|&a| f16.cx.eval(a, d.de0)).collect();
    close("CX", &cx);
    // Cm(alpha) + Cmde(alpha) de reproduces the table for de across the segment.
    let (lo, hi) = d.de_seg;
    assert!(lo <= d.de0 && d.de0 <= hi);
    for (k, &a) in d.alpha.iter().enumerate() {
        for s in 0..=8 {
            let de = lo + (hi - lo) * s as f64 / 8.0;
            let lin = d.get("Cm")[k] + d.get("Cmde")[k] * de;
            assert!(
                (lin - f16.cm.eval(a, de)).abs() < 1e-12,
                "Cm lin at {a}, {de}"
            );
        }
        assert!(d.get("Cmde")[k] < 0.0, "positive de must give negative Cm");
        assert!(
            d.get("Clda")[k] < 0.0,
            "F-16 data: positive aileron gives negative Cl"
        );
    }
}

/// The 1-g trim of the preset condition satisfies the force and moment balance.
#[test]
fn trim_of_preset_condition() {
    let f16 = F16::load();
    let c = preset_condition();
    let qbar = c.qbar();
    // U.S. Standard Atmosphere 1976 table values (slug/ft^3, 5 significant digits).
    for (h, want) in [
        (0.0, 2.3769e-3),
        (10_000.0, 1.7556e-3),
        (40_000.0, 5.8727e-4),
    ] {
        let rho = std_atmosphere_density(h);
        assert!(
            (rho / want - 1.0).abs() < 5e-5,
            "rho({h} ft) = {rho}, table {want}"
        );
    }
    let trims = f16.trims_1g(&c);
    assert_eq!(trims.len(), 1, "expected one 1-g trim, got {trims:?}");
    let t = trims[0];
    let co = f16.aero(&f16.sym_input(&c, t.alpha_deg, t.de_deg));
    let nz = -co.cz * qbar * f16.s / (f16.weight * t.alpha_deg.to_radians().cos());
    assert!((nz - 1.0).abs() < 1e-9 && co.cm.abs() < 1e-9);
    println!(
        "condition: qbar {qbar:.3} psf; 1-g trim alpha {:.4} deg, de {:.4} deg",
        t.alpha_deg, t.de_deg
    );
}

/// 3./4. The committed preset is what the derivation produces (or is rewritten
/// with JUMPCALC_REGENERATE=1).
#[test]
fn preset_matches_derivation() {
    let f16 = F16::load();
    let text = generate_preset(&f16, &preset_condition());
    let generated: Value = serde_json::from_str(&text).expect("generated preset is valid JSON");
    let path = preset_path();
    if std::env::var("JUMPCALC_REGENERATE").as_deref() == Ok("1") {
        fs::write(&path, &text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        println!("rewrote {}", path.display());
        return;
    }
    let committed = fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "{}: {e}; run JUMPCALC_REGENERATE=1 cargo test --test f16_derivation",
            path.display()
        )
    });
    let committed: Value =
        serde_json::from_str(&committed).expect("presets/f16.json is valid JSON");
    let mut diffs = Vec::new();
    json_close(&committed, &generated, 1e-9, "$", &mut diffs);
    assert!(
        diffs.is_empty(),
        "presets/f16.json differs from the derivation (regenerate with \
         JUMPCALC_REGENERATE=1 cargo test --test f16_derivation):\n{}",
        diffs.join("\n")
    );
}

/// Check 5: the committed preset uses only field names of the jumpcalc-aircraft/1
/// contract (shared spec aircraft-format.md, form 1, plus the optional CX).
#[test]
fn preset_uses_format_field_names() {
    let text = fs::read_to_string(preset_path()).expect("presets/f16.json");
    let v: Value = serde_json::from_str(&text).expect("valid JSON");
    assert_eq!(v["format"], "jumpcalc-aircraft/1");
    let keys =
        |x: &Value| -> Vec<String> { x.as_object().expect("object").keys().cloned().collect() };
    let subset = |what: &str, got: Vec<String>, allowed: &[&str], required: &[&str]| {
        for k in &got {
            assert!(allowed.contains(&k.as_str()), "{what}: unknown field {k:?}");
        }
        for k in required {
            assert!(got.iter().any(|g| g == k), "{what}: missing field {k:?}");
        }
    };
    let top = [
        "format",
        "name",
        "source",
        "aileron_sign",
        "alpha_range_deg",
        "interpolation",
        "extrapolation",
        "model",
    ];
    subset("top level", keys(&v), &top, &top);
    let model_allowed = [
        "kind",
        "S_ft2",
        "b_ft",
        "cbar_ft",
        "weight_lb",
        "g_fps2",
        "Ix_slugft2",
        "Iy_slugft2",
        "Iz_slugft2",
        "Ixz_slugft2",
        "V_fps",
        "qbar_psf",
        "angle_unit",
        "alpha_deg",
        "coefficients",
        "qr_term",
        "kinematics",
        "gravity",
        "theta0_deg",
    ];
    let m = &v["model"];
    // The first 15 are required for form 1 with Ixz; the options are optional.
    subset("model", keys(m), &model_allowed, &model_allowed[..15]);
    assert_eq!(m["kind"], "nondimensional");
    assert_eq!(m["angle_unit"], "deg");
    let f = |x: &Value| x.as_f64().expect("a number");
    assert_eq!(f(&m["Ixz_slugft2"]), 982.0);
    assert_eq!(m["qr_term"], false);
    assert_eq!(f(&v["aileron_sign"]), -1.0);
    assert_eq!(v["interpolation"], "linear");
    assert_eq!(v["extrapolation"], "clamp");
    let range: Vec<f64> = v["alpha_range_deg"]
        .as_array()
        .unwrap()
        .iter()
        .map(f)
        .collect();
    assert_eq!(range, [-10.0, 45.0]);
    let coeffs = [
        "CZ", "CZde", "Cm", "Cmde", "Cmq", "Cmadot", "CYb", "CYp", "CYr", "CYda", "CYdr", "Clb",
        "Clp", "Clr", "Clda", "Cldr", "Cnb", "Cnp", "Cnr", "Cnda", "Cndr",
    ];
    let mut allowed: Vec<&str> = coeffs.to_vec();
    allowed.push("CX");
    subset(
        "model.coefficients",
        keys(&m["coefficients"]),
        &allowed,
        &coeffs,
    );
    let n = m["alpha_deg"].as_array().unwrap().len();
    assert_eq!(n, 12);
    for (k, c) in m["coefficients"].as_object().unwrap() {
        match c {
            Value::Number(x) => assert!(x.as_f64().unwrap().is_finite()),
            Value::Array(xs) => {
                assert_eq!(xs.len(), n, "{k}: one value per alpha_deg");
                assert!(
                    xs.iter().all(|x| x.as_f64().is_some_and(f64::is_finite)),
                    "{k}"
                );
            }
            _ => panic!("{k}: must be a number or an array over alpha_deg"),
        }
    }
}

/// The project's loader reads the committed preset: the aileron sign is converted
/// to the paper's convention and the axes are rotated to principal axes by
/// eps = atan2(2 Ixz, Iz - Ix) / 2.
#[test]
fn project_loader_reads_preset() {
    let text = fs::read_to_string(preset_path()).expect("presets/f16.json");
    let a = jumpcalc::parse_aircraft(&text).unwrap_or_else(|e| panic!("presets/f16.json: {e}"));
    for n in &a.notes {
        println!("loader note: {n}");
    }
    let f16 = F16::load();
    let eps = a
        .principal_axis_rotation_deg
        .expect("Ixz given: rotation reported");
    let want = 0.5 * (2.0 * f16.ixz).atan2(f16.izz - f16.ixx).to_degrees();
    assert!(
        (eps - want).abs() < 1e-9,
        "rotation {eps} deg, expected {want}"
    );
    assert!(a.notes.iter().any(|n| n.contains("aileron_sign -1")));
    let m = &a.model;
    assert!((m.g_over_v - f16.g / 500.0).abs() < 1e-12);
    // Near 5 deg: paper's signs after conversion (positive aileron, positive roll
    // acceleration; positive elevator, nose down), and roll damping close to the
    // body-axis value qbar S b (b/2V) Clp / Ix (the 1-deg rotation mixes in little).
    let alpha = 5.0_f64.to_radians();
    let (c, _) = m.coeffs_with_slopes(alpha);
    assert!(c.l_da > 0.0, "l_da = {}", c.l_da);
    assert!(c.m_de < 0.0, "m_de = {}", c.m_de);
    let v = 500.0;
    let qbar = preset_condition().qbar();
    let clp = f16.damp.clp.eval(5.0 + eps);
    let l_p_body = qbar * f16.s * f16.b * (f16.b / (2.0 * v)) * clp / f16.ixx;
    assert!(
        (c.l_p / l_p_body - 1.0).abs() < 0.03,
        "l_p = {}, body-axis estimate {l_p_body}",
        c.l_p
    );
}

/// The generator's parameters (qbar or altitude, V, de0, xcg) work: at another
/// condition the derived coefficients still reproduce the full build-up, with the
/// cg terms CZ (xcg_ref - xcg) in Cm and -CY (xcg_ref - xcg) cbar/b in Cn.
#[test]
fn generator_parameters() {
    let f16 = F16::load();
    let c = Condition {
        air: Air::QbarPsf(300.0),
        v_fps: 600.0,
        de0_deg: Some(-3.0),
        xcg: 0.30,
    };
    let text = generate_preset(&f16, &c);
    let v: Value = serde_json::from_str(&text).expect("valid JSON");
    assert_eq!(v["model"]["qbar_psf"].as_f64(), Some(300.0));
    assert_eq!(v["model"]["V_fps"].as_f64(), Some(600.0));
    jumpcalc::parse_aircraft(&text).unwrap_or_else(|e| panic!("{e}"));
    let d = derive(&f16, &c);
    assert_eq!(d.de0, -3.0);
    assert_eq!(d.de_seg, (-12.0, 0.0));
    let dx = f16.xcg_ref - c.xcg;
    for (k, &a) in d.alpha.iter().enumerate() {
        let full = f16.aero(&f16.sym_input(&c, a, -7.0));
        let lin = d.get("Cm")[k] + d.get("Cmde")[k] * -7.0;
        assert!((lin - full.cm).abs() < 1e-12, "Cm at {a}");
        let cz = d.get("CZ")[k] + d.get("CZde")[k] * -7.0;
        assert!((cz - full.cz).abs() < 1e-12, "CZ at {a}");
        let dm = &f16.damp;
        let want_cmq = dm.cmq.eval(a) + dm.czq.eval(a) * dx;
        assert!((d.get("Cmq")[k] - want_cmq).abs() < 1e-12, "Cmq at {a}");
        let want_cnb = f16.cn.eval(a, 5.0) / 5.0 - f16.cy_beta * dx * f16.cbar / f16.b;
        assert!((d.get("Cnb")[k] - want_cnb).abs() < 1e-12, "Cnb at {a}");
        let want_cnr = dm.cnr.eval(a) - dm.cyr.eval(a) * dx * f16.cbar / f16.b;
        assert!((d.get("Cnr")[k] - want_cnr).abs() < 1e-12, "Cnr at {a}");
    }
    // The 1-g trim at this condition balances weight with the given qbar.
    let t = d.trim;
    let co = f16.aero(&f16.sym_input(&c, t.alpha_deg, t.de_deg));
    let lift = -co.cz * 300.0 * f16.s;
    assert!((lift - f16.weight * t.alpha_deg.to_radians().cos()).abs() < 1e-6);
    assert!(co.cm.abs() < 1e-9);
}

/// Symmetric (p = 0) PSS of the derived (linear-in-de) model at condition `c`,
/// body axes, theta0 = the 1-g trim alpha: from eqs. (2)-(3), q = -Z0 and
/// Cm(alpha) + Cmde de + Cmq (cbar/2V) q = 0. Returns (alpha deg, n = 1 + qV/g).
fn symmetric_pss(f16: &F16, c: &Condition, d: &Derived, de: f64) -> Vec<(f64, f64)> {
    let (v, qbar) = (c.v_fps, c.qbar());
    let mass = f16.weight / f16.g;
    let th0 = d.trim.alpha_deg.to_radians();
    let curve = |name: &str| Table1 {
        x: d.alpha.clone(),
        y: d.get(name).to_vec(),
    };
    let (cz, czde, cm, cmde, cmq) = (
        curve("CZ"),
        curve("CZde"),
        curve("Cm"),
        curve("Cmde"),
        curve("Cmq"),
    );
    let eq = |a: f64| {
        let z0 =
            qbar * f16.s / (mass * v) * (cz.eval(a) + czde.eval(a) * de) + f16.g / v * th0.cos();
        let q = -z0;
        let res = cm.eval(a) + cmde.eval(a) * de + cmq.eval(a) * f16.cbar / (2.0 * v) * q;
        (res, 1.0 + q * v / f16.g)
    };
    let (lo, hi) = (d.alpha[0], d.alpha[d.alpha.len() - 1]);
    let n = 5500;
    let mut out = Vec::new();
    for k in 0..n {
        let a0 = lo + (hi - lo) * k as f64 / n as f64;
        let a1 = lo + (hi - lo) * (k + 1) as f64 / n as f64;
        if eq(a0).0 * eq(a1).0 <= 0.0 && eq(a0).0 != 0.0 {
            let a = bisect(a0, a1, |x| eq(x).0);
            out.push((a, eq(a).1));
        }
    }
    out
}

/// The elevator values named in DERIVATION.md: at xcg = xcg_ref the airframe is
/// close to neutrally stable, so the 1-g trim elevator has several symmetric
/// equilibria and a few degrees of nose-up elevator leave none in the table range.
/// (Also prints the same at xcg = 0.30 for comparison; nothing is asserted there.)
#[test]
fn symmetric_equilibria_of_preset() {
    let f16 = F16::load();
    let c = preset_condition();
    let d = derive(&f16, &c);
    let show = |c: &Condition, d: &Derived, de: f64| {
        let s: Vec<String> = symmetric_pss(&f16, c, d, de)
            .iter()
            .map(|(a, n)| format!("alpha {a:.2} (n {n:.2})"))
            .collect();
        println!("xcg {} de {de:6.3}: {}", c.xcg, s.join(", "));
    };
    for de in [2.0, 0.0, d.de0, -1.0, -2.0, -4.0, -6.0, -12.0] {
        show(&c, &d, de);
    }
    let at_trim = symmetric_pss(&f16, &c, &d, d.de0);
    assert!(at_trim.len() > 1, "{at_trim:?}");
    assert!(
        at_trim
            .iter()
            .any(|(a, n)| (a - d.trim.alpha_deg).abs() < 1e-6 && (n - 1.0).abs() < 1e-6),
        "the 1-g trim must be a p = 0 PSS of the derived model: {at_trim:?}"
    );
    for de in [-6.0, -8.0, -12.0] {
        let s = symmetric_pss(&f16, &c, &d, de);
        assert!(s.is_empty(), "de {de}: {s:?}");
    }
    let c30 = Condition { xcg: 0.30, ..c };
    let d30 = derive(&f16, &c30);
    println!(
        "xcg 0.30: 1-g trim alpha {:.3}, de {:.3}",
        d30.trim.alpha_deg, d30.trim.de_deg
    );
    for de in [2.0, 0.0, d30.de0, -2.0, -4.0, -6.0, -8.0, -12.0] {
        show(&c30, &d30, de);
    }
}
