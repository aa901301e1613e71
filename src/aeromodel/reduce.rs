//! The one reduction of an [`AeroModel`] to the aircraft-file contract's
//! form 1 (`docs/aircraft-format.md`), shared by every importer.
//!
//! At each alpha of the grid (the model's own alpha breakpoints) the model is
//! evaluated at beta = 0, zero rates, zero aileron and rudder and the
//! elevator `de0`; the derivatives are central differences about that state.
//! The paper's model (Young, Schy & Johnson 1978, Eqs. (A1)-(A7)) is linear
//! in beta, the rates and the controls, with alpha-dependent coefficients:
//! what the central differences measure. Everything the reduction assumes is
//! written into the file's `notes` and the aircraft's notes.

use super::{AeroModel, AeroState, BodyCoeffs, MassGeometry, ModelInfo};
use crate::model::DEG;
use crate::{Aircraft, Error, Result};
use serde_json::{json, Map, Value};

/// Most alpha rows of a reduced aircraft.
pub const MAX_GRID: usize = 2000;

/// The flight condition: speed, and density through altitude or qbar.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Condition {
    pub v_fps: f64,
    /// Altitude (ft) for the standard atmosphere (density, speed of sound).
    pub h_ft: Option<f64>,
    /// Dynamic pressure (lb/ft^2); overrides the density from `h_ft`.
    pub qbar_psf: Option<f64>,
    /// Mach number; default V / a(h), or 0 without an altitude (noted).
    pub mach: Option<f64>,
}

/// Central-difference half steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Steps {
    /// beta (rad).
    pub beta_rad: f64,
    /// elevator, aileron, rudder (rad).
    pub control_rad: f64,
    /// nondimensional rates p b/2V, q cbar/2V, r b/2V, alphadot cbar/2V.
    pub rate_hat: f64,
}

impl Default for Steps {
    fn default() -> Self {
        Steps {
            beta_rad: 0.1 * DEG,
            control_rad: 0.1 * DEG,
            rate_hat: 1e-3,
        }
    }
}

/// Where the elevator sits while CZ, CX, Cm and their slopes are taken.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Elevator {
    /// A given deflection (deg, positive trailing edge down).
    Deg(f64),
    /// The 1-g wings-level trim at the condition (theta = alpha, thrust along
    /// body x), which also sets `theta0_deg`.
    Trim,
}

/// Everything the user gives the reduction.
#[derive(Debug, Clone, PartialEq)]
pub struct ReduceOptions {
    pub condition: Condition,
    /// Geometry and mass; each given field overrides the model file's.
    pub mass: MassGeometry,
    pub elevator: Elevator,
    /// Alpha rows (deg); default the model's breakpoints.
    pub alpha_grid_deg: Option<Vec<f64>>,
    /// Pitch attitude frozen in the PSS g/V term (deg).
    pub theta0_deg: Option<f64>,
    /// Name of the reduced aircraft; default from the model.
    pub name: Option<String>,
    pub steps: Steps,
}

impl Default for ReduceOptions {
    fn default() -> Self {
        ReduceOptions {
            condition: Condition::default(),
            mass: MassGeometry::default(),
            elevator: Elevator::Deg(0.0),
            alpha_grid_deg: None,
            theta0_deg: None,
            name: None,
            steps: Steps::default(),
        }
    }
}

/// The reduced aircraft: the aircraft file (form 1) and the loaded aircraft.
#[derive(Debug, Clone, PartialEq)]
pub struct Reduced {
    /// The `jumpcalc-aircraft/1` document.
    pub file: Value,
    /// `file` loaded by the aircraft loader (its notes first list the reduction's).
    pub aircraft: Aircraft,
    /// Warnings the user must see (from the model reader).
    pub warnings: Vec<String>,
    /// Trim found with [`Elevator::Trim`]: (alpha_deg, de_deg).
    pub trim_deg: Option<(f64, f64)>,
}

impl Reduced {
    /// The aircraft file as pretty JSON text.
    pub fn file_text(&self) -> String {
        serde_json::to_string_pretty(&self.file).unwrap_or_default() + "\n"
    }
}

fn need(v: Option<f64>, field: &str, what: &str) -> Result<f64> {
    match v {
        Some(x) if x.is_finite() && x > 0.0 => Ok(x),
        Some(x) => Err(Error::invalid(
            field,
            Some(x),
            format!("{what} must be positive"),
        )),
        None => Err(Error::MissingField {
            field: format!(
                "{field} ({what}: the model file does not give it; CLI --{})",
                cli_name(field)
            ),
        }),
    }
}

/// The command-line option of a form-1 field (`Ix_slugft2` -> `ixx-slugft2`).
pub fn cli_name(field: &str) -> String {
    match field {
        "Ix_slugft2" => "ixx-slugft2".into(),
        "Iy_slugft2" => "iyy-slugft2".into(),
        "Iz_slugft2" => "izz-slugft2".into(),
        "Ixz_slugft2" => "ixz-slugft2".into(),
        "h_ft or qbar_psf" => "h-ft or --qbar-psf".into(),
        f => f.to_ascii_lowercase().replace('_', "-"),
    }
}

struct Ctx<'a> {
    model: &'a dyn AeroModel,
    base: AeroState,
    v: f64,
    b: f64,
    c: f64,
    steps: Steps,
    kinks: Vec<(String, f64)>,
}

#[derive(Clone, Copy)]
enum Var {
    Beta,
    P,
    Q,
    R,
    AlphaDot,
    De,
    Da,
    Dr,
}

impl Ctx<'_> {
    fn at(&self, alpha: f64, var: Option<(Var, f64)>) -> Result<BodyCoeffs> {
        let mut s = self.base;
        s.alpha_rad = alpha;
        if let Some((v, x)) = var {
            match v {
                Var::Beta => s.beta_rad += x,
                Var::P => s.p_radps += x,
                Var::Q => s.q_radps += x,
                Var::R => s.r_radps += x,
                Var::AlphaDot => s.alphadot_radps += x,
                Var::De => s.de_rad += x,
                Var::Da => s.da_rad += x,
                Var::Dr => s.dr_rad += x,
            }
        }
        let c = self.model.coeffs(&s)?;
        let all = [c.cx, c.cy, c.cz, c.cl, c.cm, c.cn];
        if all.iter().any(|x| !x.is_finite()) {
            return Err(Error::invalid(
                "model",
                Some(alpha / DEG),
                format!(
                    "the model gives a non-finite coefficient at alpha {:.4} deg ({s:?})",
                    alpha / DEG
                ),
            ));
        }
        Ok(c)
    }

    /// Central difference of all six coefficients with respect to `var`, per
    /// unit of the nondimensional variable (`scale` = physical step per unit).
    fn slope(&mut self, alpha: f64, c0: &BodyCoeffs, var: Var, name: &str) -> Result<[f64; 6]> {
        let (h_unit, scale) = match var {
            Var::Beta => (self.steps.beta_rad, 1.0),
            Var::De | Var::Da | Var::Dr => (self.steps.control_rad, 1.0),
            Var::P | Var::R => (self.steps.rate_hat, 2.0 * self.v / self.b),
            Var::Q | Var::AlphaDot => (self.steps.rate_hat, 2.0 * self.v / self.c),
        };
        let h = h_unit * scale;
        let up = arr(&self.at(alpha, Some((var, h)))?);
        let dn = arr(&self.at(alpha, Some((var, -h)))?);
        let mid = arr(c0);
        let mut out = [0.0; 6];
        // the coefficients form 1 takes from each slope
        let used: [bool; 6] = match var {
            Var::De => [false, false, true, false, true, false],
            Var::Q => [false, false, false, true, true, true],
            Var::AlphaDot => [false, false, false, false, true, false],
            _ => [false, true, false, true, false, true],
        };
        for k in 0..6 {
            out[k] = (up[k] - dn[k]) / (2.0 * h_unit);
            if !used[k] {
                continue;
            }
            let fwd = (up[k] - mid[k]) / h_unit;
            let bwd = (mid[k] - dn[k]) / h_unit;
            if (fwd - bwd).abs() > 1e-9 + 1e-3 * out[k].abs().max(fwd.abs()).max(bwd.abs()) {
                self.kinks
                    .push((format!("{}{name}", COEF_PREFIX[k]), alpha / DEG));
            }
        }
        Ok(out)
    }
}

const COEF_PREFIX: [&str; 6] = ["CX", "CY", "CZ", "Cl", "Cm", "Cn"];

fn arr(c: &BodyCoeffs) -> [f64; 6] {
    [c.cx, c.cy, c.cz, c.cl, c.cm, c.cn]
}

/// Reduce `model` at the condition and mass of `opts` to a form-1 aircraft.
pub fn reduce(model: &dyn AeroModel, opts: &ReduceOptions) -> Result<Reduced> {
    let info: ModelInfo = model.info();
    let mg = opts.mass.or(&info.known);
    let s = need(mg.s_ft2, "S_ft2", "reference area")?;
    let b = need(mg.b_ft, "b_ft", "reference span")?;
    let c = need(mg.cbar_ft, "cbar_ft", "reference chord")?;
    let w = need(mg.weight_lb, "weight_lb", "weight")?;
    let ix = need(mg.ix_slugft2, "Ix_slugft2", "roll inertia")?;
    let iy = need(mg.iy_slugft2, "Iy_slugft2", "pitch inertia")?;
    let iz = need(mg.iz_slugft2, "Iz_slugft2", "yaw inertia")?;
    let g = mg.g_fps2.unwrap_or(crate::aircraft::G_DEFAULT);
    let cond = opts.condition;
    let v = need(Some(cond.v_fps), "V_fps", "true airspeed")?;
    let mut notes: Vec<String> = Vec::new();
    let (qbar, mach) = qbar_and_mach(&cond, v, &mut notes)?;
    let grid_deg = alpha_rows(model, opts, &mut notes)?;
    let mut ctx = Ctx {
        model,
        base: AeroState {
            v_fps: v,
            mach,
            altitude_ft: cond.h_ft.unwrap_or(0.0),
            ..AeroState::default()
        },
        v,
        b,
        c,
        steps: opts.steps,
        kinks: Vec::new(),
    };
    let mut theta0 = opts.theta0_deg;
    let mut trim_deg = None;
    let de0 = match opts.elevator {
        Elevator::Deg(d) => {
            notes.push(format!(
                "CZ, CX, Cm and all slopes taken at elevator de0 = {d} deg; CZ and Cm written as their tangent lines in de there (CZ(de0) - CZde de0, likewise Cm); CX at de0"
            ));
            d * DEG
        }
        Elevator::Trim => {
            let (a, d) = trim(
                &mut ctx,
                w / (qbar * s),
                grid_deg[0] * DEG,
                grid_deg[grid_deg.len() - 1] * DEG,
            )?;
            trim_deg = Some((a / DEG, d / DEG));
            notes.push(format!(
                "1-g wings-level trim (CZ qbar S = -W cos(alpha), Cm = 0, theta = alpha, thrust along body x, no thrust moment): alpha {:.4} deg, de {:.4} deg; CZ, CX, Cm and all slopes taken at that elevator, CZ and Cm written as their tangent lines in de there (CZ(de0) - CZde de0, likewise Cm), CX at de0",
                a / DEG,
                d / DEG
            ));
            if theta0.is_none() {
                theta0 = Some(a / DEG);
            }
            d
        }
    };
    ctx.base.de_rad = de0;
    let names = COEFFICIENTS;
    let (cols, asym) = coefficient_rows(&mut ctx, &grid_deg, de0)?;
    method_notes(&mut notes, &ctx, &cond, (qbar, mach), asym);
    notes.push(format!(
        "geometry and mass: S {s} ft^2, b {b} ft, cbar {c} ft, weight {w} lb, g {g} ft/s^2, Ix {ix}, Iy {iy}, Iz {iz}, Ixz {} slug ft^2 ({} from the model file, the rest given)",
        mg.ixz_slugft2.map_or("not given (0)".to_string(), |x| x.to_string()),
        known_list(&info.known, &opts.mass)
    ));
    let mut coefs = Map::new();
    for (n, col) in names.iter().zip(cols) {
        coefs.insert((*n).to_string(), json!(col));
    }
    let mut m = Map::new();
    m.insert("kind".into(), json!("nondimensional"));
    m.insert("S_ft2".into(), json!(s));
    m.insert("b_ft".into(), json!(b));
    m.insert("cbar_ft".into(), json!(c));
    m.insert("weight_lb".into(), json!(w));
    m.insert("g_fps2".into(), json!(g));
    m.insert("Ix_slugft2".into(), json!(ix));
    m.insert("Iy_slugft2".into(), json!(iy));
    m.insert("Iz_slugft2".into(), json!(iz));
    if let Some(ixz) = mg.ixz_slugft2 {
        m.insert("Ixz_slugft2".into(), json!(ixz));
    }
    m.insert("V_fps".into(), json!(v));
    m.insert("qbar_psf".into(), json!(qbar));
    m.insert("angle_unit".into(), json!("rad"));
    if let Some(t) = theta0 {
        m.insert("theta0_deg".into(), json!(t));
    }
    m.insert("alpha_deg".into(), json!(grid_deg));
    m.insert("coefficients".into(), Value::Object(coefs));
    let lo = grid_deg[0];
    let hi = grid_deg[grid_deg.len() - 1];
    notes.push(format!(
        "alpha range {lo}..{hi} deg (the rows); outside it the reduced tables hold their end values (extrapolation clamp)"
    ));
    let mut all_notes = info.notes.clone();
    all_notes.extend(notes);
    let name = opts.name.clone().unwrap_or_else(|| {
        if info.name.is_empty() {
            "imported model".to_string()
        } else {
            info.name.clone()
        }
    });
    let file = json!({
        "format": crate::aircraft::FORMAT_TAG,
        "name": name,
        "source": info.source,
        "notes": all_notes.join("\n"),
        "provenance": format!("jumpcalc {} import: the shared reduction (src/aeromodel/reduce.rs)", env!("CARGO_PKG_VERSION")),
        "aileron_sign": 1,
        "alpha_range_deg": [lo, hi],
        "interpolation": "linear",
        "extrapolation": "clamp",
        "model": Value::Object(m),
    });
    let text =
        serde_json::to_string(&file).map_err(|e| Error::invalid("file", None, e.to_string()))?;
    let mut aircraft = crate::parse_aircraft(&text)?;
    let mut n = info
        .warnings
        .iter()
        .map(|w| format!("WARNING: {w}"))
        .collect::<Vec<_>>();
    n.extend(all_notes);
    n.append(&mut aircraft.notes);
    aircraft.notes = n;
    Ok(Reduced {
        file,
        aircraft,
        warnings: info.warnings,
        trim_deg,
    })
}

/// Dynamic pressure and Mach number of the flight condition: given, or
/// from the 1976 standard atmosphere at the altitude (Mach 0 without one).
fn qbar_and_mach(cond: &Condition, v: f64, notes: &mut Vec<String>) -> Result<(f64, f64)> {
    let atm = match cond.h_ft {
        Some(h) => Some(crate::atmosphere::standard(h)?),
        None => None,
    };
    let qbar = match (cond.qbar_psf, atm) {
        (Some(q), _) => need(Some(q), "qbar_psf", "dynamic pressure")?,
        (None, Some(atm)) => {
            let rho = atm.rho_slugft3;
            notes.push(format!(
                "qbar = 0.5 rho V^2 = {:.6} psf from the 1976 standard atmosphere at {} ft (rho {:.6e} slug/ft^3)",
                0.5 * rho * v * v,
                cond.h_ft.unwrap_or(0.0),
                rho
            ));
            0.5 * rho * v * v
        }
        (None, None) => {
            return Err(Error::MissingField {
                field: "h_ft or qbar_psf (flight condition: CLI --h-ft or --qbar-psf)".into(),
            })
        }
    };
    let mach = match (cond.mach, atm) {
        (Some(m), _) => m,
        (None, Some(atm)) => v / atm.sound_fps,
        (None, None) => {
            notes.push("Mach number taken as 0 (no altitude given)".into());
            0.0
        }
    };
    Ok((qbar, mach))
}

/// The alpha rows (deg): the user's, or the model's alpha breakpoints; at
/// least two, at most `MAX_GRID`.
fn alpha_rows(
    model: &dyn AeroModel,
    opts: &ReduceOptions,
    notes: &mut Vec<String>,
) -> Result<Vec<f64>> {
    let grid_deg: Vec<f64> = match &opts.alpha_grid_deg {
        Some(g) => {
            notes.push("alpha rows given by the user".into());
            g.clone()
        }
        None => {
            // degrees back from radians: snapped to 9 decimals when that is
            // within rounding (a file's 30 deg must stay 30, not 29.999999999999996)
            let mut g: Vec<f64> = model
                .alpha_breakpoints_rad()
                .iter()
                .map(|a| {
                    let d = a / DEG;
                    let r = (d * 1e9).round() / 1e9;
                    if (r - d).abs() <= 1e-12 * d.abs().max(1.0) {
                        r
                    } else {
                        d
                    }
                })
                .collect();
            g.sort_by(f64::total_cmp);
            g.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
            notes.push(format!(
                "alpha rows: the model's {} alpha breakpoints",
                g.len()
            ));
            g
        }
    };
    if grid_deg.len() < 2 {
        return Err(Error::invalid(
            "alpha_deg",
            None,
            "the model has fewer than two alpha breakpoints: give the alpha rows (CLI --alpha-grid-deg FROM:TO:STEP)",
        ));
    }
    if grid_deg.len() > MAX_GRID {
        return Err(Error::LimitExceeded {
            what: "alpha rows of a reduced aircraft",
            limit: MAX_GRID,
            requested: grid_deg.len(),
        });
    }
    Ok(grid_deg)
}

/// The largest lateral coefficient at beta = 0 and zero controls, and the
/// alpha (deg) where it occurs.
type Asymmetry = (f64, f64);

/// The columns of the reduced aircraft, in order.
const COEFFICIENTS: [&str; 24] = [
    "CZ", "CX", "Cm", "CZde", "Cmde", "Cmq", "Cmadot", "CYb", "CYp", "CYr", "CYda", "CYdr", "Clb",
    "Clp", "Clq", "Clr", "Clda", "Cldr", "Cnb", "Cnp", "Cnq", "Cnr", "Cnda", "Cndr",
];

/// One row of [`COEFFICIENTS`] per alpha row (central-difference slopes at
/// elevator `de0`), and the largest lateral coefficient at beta = 0 with
/// the alpha (deg) where it occurs.
fn coefficient_rows(
    ctx: &mut Ctx,
    grid_deg: &[f64],
    de0: f64,
) -> Result<(Vec<Vec<f64>>, Asymmetry)> {
    let names = COEFFICIENTS;
    let mut cols: Vec<Vec<f64>> = vec![Vec::with_capacity(grid_deg.len()); names.len()];
    let mut asym = (0.0f64, 0.0f64);
    for &ad in grid_deg {
        let a = ad * DEG;
        let c0 = ctx.at(a, None)?;
        let lat = c0.cy.abs().max(c0.cl.abs()).max(c0.cn.abs());
        if lat > asym.0 {
            asym = (lat, ad);
        }
        let [_, _, czde, _, cmde, _] = ctx.slope(a, &c0, Var::De, "de")?;
        let [_, _, _, clq, cmq, cnq] = ctx.slope(a, &c0, Var::Q, "q")?;
        let [_, _, _, _, cmad, _] = ctx.slope(a, &c0, Var::AlphaDot, "adot")?;
        let [_, cyb, _, clb, _, cnb] = ctx.slope(a, &c0, Var::Beta, "b")?;
        let [_, cyp, _, clp, _, cnp] = ctx.slope(a, &c0, Var::P, "p")?;
        let [_, cyr, _, clr, _, cnr] = ctx.slope(a, &c0, Var::R, "r")?;
        let [_, cyda, _, clda, _, cnda] = ctx.slope(a, &c0, Var::Da, "da")?;
        let [_, cydr, _, cldr, _, cndr] = ctx.slope(a, &c0, Var::Dr, "dr")?;
        // form 1 adds CZde de and Cmde de to CZ(alpha), Cm(alpha) with the
        // absolute elevator: the constant terms are the tangent lines at de0
        // continued to de = 0
        let row = [
            c0.cz - czde * de0,
            c0.cx,
            c0.cm - cmde * de0,
            czde,
            cmde,
            cmq,
            cmad,
            cyb,
            cyp,
            cyr,
            cyda,
            cydr,
            clb,
            clp,
            clq,
            clr,
            clda,
            cldr,
            cnb,
            cnp,
            cnq,
            cnr,
            cnda,
            cndr,
        ];
        for (col, x) in cols.iter_mut().zip(row) {
            col.push(x);
        }
    }
    Ok((cols, asym))
}

/// Notes on the reduction: the differences, the condition, what form 1
/// drops (a lateral asymmetry among it) and the slopes at kinks.
fn method_notes(
    notes: &mut Vec<String>,
    ctx: &Ctx,
    cond: &Condition,
    qbar_mach: (f64, f64),
    asym: Asymmetry,
) {
    let st = ctx.steps;
    let v = ctx.v;
    let (qbar, mach) = qbar_mach;
    notes.push(format!(
        "derivatives by central differences at beta = 0, p = q = r = 0, da = dr = 0 on each alpha row: half steps beta {:.4} deg, controls {:.4} deg, nondimensional rates {:e}; per radian (angle_unit rad); rate derivatives per p b/2V, q cbar/2V, r b/2V, alphadot cbar/2V",
        st.beta_rad / DEG,
        st.control_rad / DEG,
        st.rate_hat
    ));
    notes.push(format!(
        "condition: V {v} ft/s, qbar {qbar:.6} psf, Mach {mach:.4}, altitude {} ft",
        cond.h_ft.map_or("not given".to_string(), |h| h.to_string())
    ));
    notes.push("not in the PSS model, dropped: CX except for the Ixz rotation (constant speed), CZ and CX slopes other than CZde (CZq, CZalphadot, CXq, beta^2 terms), every nonlinearity in beta, rates and controls beyond the central-difference slopes".into());
    if asym.0 > 1e-9 {
        notes.push(format!(
            "the model has lateral coefficients at beta = 0 and zero controls (largest |CY|, |Cl|, |Cn| = {:.3e} at alpha {} deg): form 1 has no constant lateral term, dropped",
            asym.0, asym.1
        ));
    }
    if !ctx.kinks.is_empty() {
        let mut names_k: Vec<String> = ctx.kinks.iter().map(|(n, _)| n.clone()).collect();
        names_k.sort();
        names_k.dedup();
        notes.push(format!(
            "{} slopes have one-sided differences that disagree (a table breakpoint or kink at the evaluation point; the central difference averages the two sides): {}",
            ctx.kinks.len(),
            names_k.join(", ")
        ));
    }
}

fn known_list(known: &MassGeometry, user: &MassGeometry) -> String {
    let k = serde_json::to_value(known).unwrap_or(Value::Null);
    let u = serde_json::to_value(user).unwrap_or(Value::Null);
    let mut out = Vec::new();
    if let (Value::Object(k), Value::Object(u)) = (k, u) {
        for (name, v) in k {
            if !v.is_null() && u.get(&name).map_or(true, Value::is_null) {
                out.push(name);
            }
        }
    }
    if out.is_empty() {
        "none".into()
    } else {
        out.join(", ")
    }
}

/// 1-g level trim: CZ(alpha, de) = -k cos(alpha) with k = W / (qbar S), Cm = 0.
/// Newton with central-difference Jacobian, from alpha 5 deg, de 0, damped
/// and kept inside the alpha rows; bounded iterations.
fn trim(ctx: &mut Ctx, k: f64, a_lo: f64, a_hi: f64) -> Result<(f64, f64)> {
    let (mut a, mut d) = (5.0 * DEG, 0.0);
    a = a.clamp(a_lo, a_hi);
    let h = 1e-4;
    let f = |ctx: &mut Ctx, a: f64, d: f64| -> Result<[f64; 2]> {
        ctx.base.de_rad = d;
        let r = ctx.at(a, None)?;
        Ok([r.cz + k * a.cos(), r.cm])
    };
    let mut res = f64::INFINITY;
    for _ in 0..60 {
        let r0 = f(ctx, a, d)?;
        res = r0[0].abs().max(r0[1].abs());
        if res < 1e-12 {
            return Ok((a, d));
        }
        let ra = (f(ctx, a + h, d)?, f(ctx, a - h, d)?);
        let rd = (f(ctx, a, d + h)?, f(ctx, a, d - h)?);
        let j = [
            [
                (ra.0[0] - ra.1[0]) / (2.0 * h),
                (rd.0[0] - rd.1[0]) / (2.0 * h),
            ],
            [
                (ra.0[1] - ra.1[1]) / (2.0 * h),
                (rd.0[1] - rd.1[1]) / (2.0 * h),
            ],
        ];
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        if !det.is_finite() || det.abs() < 1e-14 {
            break;
        }
        let da = (r0[0] * j[1][1] - r0[1] * j[0][1]) / det;
        let dd = (j[0][0] * r0[1] - j[1][0] * r0[0]) / det;
        let lim = 5.0 * DEG;
        a = (a - da.clamp(-lim, lim)).clamp(a_lo, a_hi);
        d = (d - dd.clamp(-lim, lim)).clamp(-60.0 * DEG, 60.0 * DEG);
    }
    Err(Error::NoConvergence {
        what: "1-g trim of the imported model (give the elevator instead: CLI --de0-deg)",
        iterations: 60,
        residual: res,
        alpha_deg: Some(a / DEG),
    })
}
