//! `<metrics>` and `<mass_balance>` (with the tanks' contents of
//! `<propulsion>`), combined as JSBSim's `FGMassBalance::Run` does: the cg is
//! the weighted mean of the empty cg, the point masses and the tanks, and the
//! inertia is the file's (about the empty cg) plus every mass's parallel-axis
//! term about the resulting cg.

use super::props::Geometry;
use super::xml::{child, child_value, elements, err_at, location, Quantity};
use crate::Result;
use roxmltree::Node;

/// Reference geometry and the aerodynamic reference point.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Metrics {
    pub geometry: Geometry,
    /// AERORP in the structural frame (inches, x aft, y right, z up).
    pub aerorp_in: [f64; 3],
}

/// One mass at a structural location.
#[derive(Debug, Clone, PartialEq)]
pub struct PointMass {
    pub name: String,
    pub weight_lbs: f64,
    pub loc_in: [f64; 3],
    /// The mass's own inertia about its centre (diagonal, slug ft^2): a
    /// pointmass `<form>` or a tank's radius, as JSBSim computes them.
    pub own_inertia: [f64; 3],
}

/// Mass properties as loaded.
#[derive(Debug, Clone, PartialEq)]
pub struct MassBalance {
    pub empty_weight_lbs: f64,
    pub empty_cg_in: [f64; 3],
    /// Base inertia tensor (body axes, slug ft^2) as JSBSim builds it.
    pub base_j: [[f64; 3]; 3],
    pub negated_crossproduct: bool,
    pub point_masses: Vec<PointMass>,
    pub tanks: Vec<PointMass>,
}

/// Total weight, cg and inertia tensor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassState {
    pub weight_lbs: f64,
    pub cg_in: [f64; 3],
    /// Inertia tensor in body axes (slug ft^2): `j[0][0]` = Ixx, `j[0][2]` = -Ixz.
    pub j: [[f64; 3]; 3],
}

impl MassState {
    /// Product of inertia Ixz = integral of x z dm (body axes), the one the
    /// equations of motion (Ix p' - Ixz r' = L) use.
    pub fn ixz(&self) -> f64 {
        -self.j[0][2]
    }
}

const LBTOSLUG: f64 = 1.0 / 32.174_049;

pub fn parse_metrics(node: Node) -> Result<Metrics> {
    let need = |name: &str, q| -> Result<f64> {
        child_value(node, name, q)?
            .ok_or_else(|| err_at(&node, format!("<metrics> needs <{name}>")))
    };
    let opt = |name: &str, q| -> Result<f64> { Ok(child_value(node, name, q)?.unwrap_or(0.0)) };
    let geometry = Geometry {
        s_ft2: need("wingarea", Quantity::Area)?,
        b_ft: need("wingspan", Quantity::Length)?,
        cbar_ft: need("chord", Quantity::Length)?,
        incidence_rad: opt("wing_incidence", Quantity::Angle)?,
        sh_ft2: opt("htailarea", Quantity::Area)?,
        lh_ft: opt("htailarm", Quantity::Length)?,
        sv_ft2: opt("vtailarea", Quantity::Area)?,
        lv_ft: opt("vtailarm", Quantity::Length)?,
    };
    let mut aerorp = None;
    for l in elements(node).filter(|c| c.tag_name().name() == "location") {
        if l.attribute("name") == Some("AERORP") {
            aerorp = Some(location(l)?);
        }
    }
    let aerorp_in =
        aerorp.ok_or_else(|| err_at(&node, "<metrics> needs <location name=\"AERORP\">"))?;
    Ok(Metrics {
        geometry,
        aerorp_in,
    })
}

fn point_mass(node: Node, weight_tag: &str) -> Result<PointMass> {
    let weight_lbs = child_value(node, weight_tag, Quantity::Weight)?.unwrap_or(0.0);
    let loc = child(node, "location").ok_or_else(|| err_at(&node, "needs a <location>"))?;
    Ok(PointMass {
        name: node.attribute("name").unwrap_or("").to_string(),
        weight_lbs,
        loc_in: location(loc)?,
        own_inertia: [0.0; 3],
    })
}

/// `FGMassBalance::PointMass::CalculateShapeInertia`.
fn shape_inertia(node: Node, weight_lbs: f64) -> Result<[f64; 3]> {
    let Some(form) = child(node, "form") else {
        return Ok([0.0; 3]);
    };
    let r = child_value(form, "radius", Quantity::Length)?.unwrap_or(0.0);
    let l = child_value(form, "length", Quantity::Length)?.unwrap_or(0.0);
    let m = weight_lbs * LBTOSLUG;
    Ok(match form.attribute("shape").unwrap_or("") {
        "tube" => {
            let t = m / 12.0 * (6.0 * r * r + l * l);
            [m * r * r, t, t]
        }
        "cylinder" => {
            let t = m / 12.0 * (3.0 * r * r + l * l);
            [m / 2.0 * r * r, t, t]
        }
        "sphere" => [m / 3.0 * r * r * 2.0; 3],
        "ball" => [m / 5.0 * r * r * 2.0; 3],
        other => {
            return Err(err_at(
                &form,
                format!("pointmass shape \"{other}\" is not tube, cylinder, sphere or ball"),
            ))
        }
    })
}

/// `mass_balance` and, if present, the `<propulsion>` tanks.
pub fn parse_mass(node: Node, propulsion: Option<Node>) -> Result<MassBalance> {
    let q = Quantity::Inertia;
    let get = |n: &str| -> Result<f64> { Ok(child_value(node, n, q)?.unwrap_or(0.0)) };
    let (ixx, iyy, izz) = (get("ixx")?, get("iyy")?, get("izz")?);
    let (ixy, ixz, iyz) = (get("ixy")?, get("ixz")?, get("iyz")?);
    let negated = node
        .attribute("negated_crossproduct_inertia")
        .map(str::trim)
        != Some("false");
    // FGMassBalance::Load (1.3): the tensor from the file's numbers.
    let base_j = if negated {
        [[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]]
    } else {
        [[ixx, -ixy, -ixz], [-ixy, iyy, -iyz], [-ixz, -iyz, izz]]
    };
    let empty_weight_lbs = child_value(node, "emptywt", Quantity::Weight)?
        .ok_or_else(|| err_at(&node, "<mass_balance> needs <emptywt>"))?;
    let mut empty_cg = None;
    let mut point_masses = Vec::new();
    for c in elements(node) {
        match c.tag_name().name() {
            "location" if c.attribute("name") == Some("CG") => empty_cg = Some(location(c)?),
            "pointmass" => {
                let mut pm = point_mass(c, "weight")?;
                pm.own_inertia = shape_inertia(c, pm.weight_lbs)?;
                point_masses.push(pm);
            }
            _ => {}
        }
    }
    let empty_cg_in =
        empty_cg.ok_or_else(|| err_at(&node, "<mass_balance> needs <location name=\"CG\">"))?;
    let mut tanks = Vec::new();
    if let Some(p) = propulsion {
        for t in elements(p).filter(|c| c.tag_name().name() == "tank") {
            let mut pm = point_mass(t, "contents")?;
            pm.name = format!("tank {}", tanks.len());
            if child(t, "grain_config").is_some() {
                return Err(err_at(
                    &t,
                    "solid-propellant tanks (<grain_config>) are not supported",
                ));
            }
            // FGTank::CalculateInertias, liquid: a sphere of the tank's radius (inches).
            let radius_in = child_value(t, "radius", Quantity::Location)?.unwrap_or(0.0);
            let factor = match child(t, "inertia_factor") {
                Some(f) => super::xml::number_of(&f)?,
                None => 1.0,
            };
            if radius_in > 0.0 {
                let i = pm.weight_lbs * LBTOSLUG * factor * 0.4 * radius_in * radius_in / 144.0;
                pm.own_inertia = [i; 3];
            }
            tanks.push(pm);
        }
    }
    Ok(MassBalance {
        empty_weight_lbs,
        empty_cg_in,
        base_j,
        negated_crossproduct: negated,
        point_masses,
        tanks,
    })
}

/// Body-axis position (ft) of a structural location relative to `cg`.
pub fn structural_to_body(cg: &[f64; 3], r: &[f64; 3]) -> [f64; 3] {
    let k = 1.0 / 12.0;
    [k * (cg[0] - r[0]), k * (r[1] - cg[1]), k * (cg[2] - r[2])]
}

fn parallel_axis(j: &mut [[f64; 3]; 3], mass: f64, v: [f64; 3]) {
    let sv = [mass * v[0], mass * v[1], mass * v[2]];
    let (xx, yy, zz) = (sv[0] * v[0], sv[1] * v[1], sv[2] * v[2]);
    let (xy, xz, yz) = (-sv[0] * v[1], -sv[0] * v[2], -sv[1] * v[2]);
    let add = [[yy + zz, xy, xz], [xy, xx + zz, yz], [xz, yz, xx + yy]];
    for i in 0..3 {
        for k in 0..3 {
            j[i][k] += add[i][k];
        }
    }
}

impl MassBalance {
    /// Weight, cg and inertia with every mass as loaded.
    pub fn total(&self) -> MassState {
        let all = || self.point_masses.iter().chain(self.tanks.iter());
        let weight = self.empty_weight_lbs + all().map(|m| m.weight_lbs).sum::<f64>();
        // (empty weight moment + point masses' + tanks') / weight, as FGMassBalance.
        let moment_of =
            |ms: &[PointMass], k: usize| ms.iter().fold(0.0, |a, m| a + m.weight_lbs * m.loc_in[k]);
        let moment: [f64; 3] = std::array::from_fn(|k| {
            self.empty_weight_lbs * self.empty_cg_in[k]
                + moment_of(&self.point_masses, k)
                + moment_of(&self.tanks, k)
        });
        let cg = if weight > 0.0 {
            [moment[0] / weight, moment[1] / weight, moment[2] / weight]
        } else {
            self.empty_cg_in
        };
        let mut j = self.base_j;
        parallel_axis(
            &mut j,
            LBTOSLUG * self.empty_weight_lbs,
            structural_to_body(&cg, &self.empty_cg_in),
        );
        for m in all() {
            parallel_axis(
                &mut j,
                LBTOSLUG * m.weight_lbs,
                structural_to_body(&cg, &m.loc_in),
            );
            for (k, row) in j.iter_mut().enumerate() {
                row[k] += m.own_inertia[k];
            }
        }
        MassState {
            weight_lbs: weight,
            cg_in: cg,
            j,
        }
    }
}
