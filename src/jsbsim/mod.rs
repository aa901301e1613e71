//! JSBSim aircraft files (`<fdm_config>`): metrics, mass balance and the whole
//! `<aerodynamics>` section, evaluated as JSBSim's `FGAerodynamics::Run`
//! does (axis sums, wind/body/axial-normal force axes, moments moved from the
//! aerodynamic reference point to the cg). [`aero::JsbsimAero`] is the
//! [`crate::aeromodel::AeroModel`] at one flight condition.
//!
//! Anything this reader does not evaluate is refused with an
//! [`crate::Error::Xml`] naming the element and its line; nothing is dropped.

pub mod aero;
pub mod func;
pub mod mass;
pub mod props;
pub mod table;
pub mod xml;

use func::{parse_expr, parse_function_body, Expr, Ref, Resolver};
use mass::{MassBalance, Metrics};
use props::Props;
use roxmltree::Node;
use std::collections::HashMap;
use xml::{child, elements, err_at, line_of, parse_document};

use crate::Result;

/// Most functions in one aerodynamics section.
pub const MAX_FUNCTIONS: usize = 20_000;

/// How an axis set's three forces are written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ForceAxes {
    /// DRAG, SIDE, LIFT (wind axes, lift up, drag aft).
    Wind,
    /// X, Y, Z (body axes).
    Body,
    /// AXIAL, SIDE, NORMAL (body axes, axial aft, normal up).
    AxialNormal,
}

/// One named function of the aerodynamics section.
#[derive(Debug, Clone, PartialEq)]
pub struct Function {
    pub name: String,
    pub expr: Expr,
    pub line: usize,
}

/// A loaded JSBSim aircraft.
#[derive(Debug, Clone, PartialEq)]
pub struct JsbsimFile {
    pub name: String,
    pub metrics: Metrics,
    pub mass: MassBalance,
    /// Leaf properties the aerodynamics read.
    pub props: Props,
    /// Every function (pre-functions, axis functions, the reference-point shift).
    pub functions: Vec<Function>,
    /// Evaluation order (each function after the ones it reads).
    order: Vec<usize>,
    /// Function indices summed into each axis: 3 forces (in `force_axes`
    /// order), then ROLL, PITCH, YAW.
    pub axes: [Vec<usize>; 6],
    pub force_axes: ForceAxes,
    /// `aero_ref_pt_shift_x` (a function index), in units of the chord.
    pub rp_shift: Option<usize>,
    /// Elements accepted but not evaluated, and why (the loader notes).
    pub notes: Vec<String>,
    /// Properties the file declares (`<property value="...">`) with their values.
    pub declared: Vec<(usize, f64)>,
}

/// Forces and moments of one evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AeroForces {
    /// Body-axis force (lbf): x forward, y right, z down.
    pub force_lbs: [f64; 3],
    /// Body-axis moment about the cg (lbf ft).
    pub moment_lbsft: [f64; 3],
    /// Lift (lbf, wind axes, positive up), which `aero/cl-squared` follows.
    pub lift_lbs: f64,
}

struct NameMap<'a> {
    funcs: &'a HashMap<String, usize>,
    props: &'a mut Props,
}

impl Resolver for NameMap<'_> {
    fn resolve(&mut self, name: &str) -> Ref {
        match self.funcs.get(name) {
            Some(&i) => Ref::Func(i),
            None => Ref::Prop(self.props.index(name)),
        }
    }
}

fn axis_slot(name: &str) -> Option<(usize, Option<ForceAxes>)> {
    Some(match name {
        "DRAG" => (0, Some(ForceAxes::Wind)),
        "LIFT" => (2, Some(ForceAxes::Wind)),
        "X" => (0, Some(ForceAxes::Body)),
        "Y" => (1, Some(ForceAxes::Body)),
        "Z" => (2, Some(ForceAxes::Body)),
        "AXIAL" => (0, Some(ForceAxes::AxialNormal)),
        "NORMAL" => (2, Some(ForceAxes::AxialNormal)),
        "SIDE" => (1, None),
        "ROLL" => (3, None),
        "PITCH" => (4, None),
        "YAW" => (5, None),
        _ => return None,
    })
}

/// Read a JSBSim aircraft file. `file` names it in errors.
pub fn parse(text: &str, file: &str) -> Result<JsbsimFile> {
    let doc = parse_document(text, file)?;
    let root = doc.root_element();
    if root.tag_name().name() != "fdm_config" {
        return Err(err_at(
            &root,
            "a JSBSim aircraft file has <fdm_config> as its root",
        ));
    }
    let name = root.attribute("name").unwrap_or("").to_string();
    if let Some(b) = child(root, "buoyant_forces") {
        return Err(err_at(
            &b,
            "lighter-than-air gas cells add mass, inertia and forces that this reader does not model",
        ));
    }
    let metrics = mass::parse_metrics(
        child(root, "metrics").ok_or_else(|| err_at(&root, "no <metrics> section"))?,
    )?;
    let mass = mass::parse_mass(
        child(root, "mass_balance").ok_or_else(|| err_at(&root, "no <mass_balance> section"))?,
        child(root, "propulsion"),
    )?;
    let aero =
        child(root, "aerodynamics").ok_or_else(|| err_at(&root, "no <aerodynamics> section"))?;
    if let Some(f) = aero.attribute("file") {
        return Err(err_at(
            &aero,
            format!("the aerodynamics are in another file (file=\"{f}\"), which this reader does not open"),
        ));
    }
    let mut notes = Vec::new();
    // Pass 1: every function's name and node, in JSBSim's order.
    let AeroNodes {
        nodes,
        shift_node,
        declared_nodes,
        force_axes,
    } = aero_nodes(aero, &mut notes)?;
    let force_axes = force_axes.unwrap_or(ForceAxes::Wind);
    if nodes.len() > MAX_FUNCTIONS {
        return Err(crate::Error::LimitExceeded {
            what: "JSBSim aerodynamic functions",
            limit: MAX_FUNCTIONS,
            requested: nodes.len(),
        });
    }
    let mut fmap = HashMap::new();
    let mut all: Vec<(Node, Option<usize>)> = nodes.clone();
    if let Some(s) = shift_node {
        all.push((s, None));
    }
    for (i, (n, _)) in all.iter().enumerate() {
        if let Some(fname) = n.attribute("name") {
            if fmap.insert(fname.trim().to_string(), i).is_some() {
                return Err(err_at(
                    n,
                    format!("a second function named `{}`", fname.trim()),
                ));
            }
        }
    }
    // Pass 2: bodies.
    let mut props = Props::default();
    let mut functions = Vec::with_capacity(all.len());
    let mut axes: [Vec<usize>; 6] = Default::default();
    for (i, (n, slot)) in all.iter().enumerate() {
        let mut res = NameMap {
            funcs: &fmap,
            props: &mut props,
        };
        let expr = parse_function_body(n, &mut res)?;
        functions.push(Function {
            name: n.attribute("name").unwrap_or("").trim().to_string(),
            expr,
            line: line_of(n),
        });
        if let Some(s) = slot {
            axes[*s].push(i);
        }
    }
    let rp_shift = shift_node.map(|_| all.len() - 1);
    let mut declared = Vec::new();
    for d in declared_nodes {
        let pname = xml::text_of(&d).trim().to_string();
        if pname.is_empty() || fmap.contains_key(&pname) {
            return Err(err_at(&d, format!("`{pname}` cannot be declared here")));
        }
        let v = match d.attribute("value") {
            Some(v) => xml::number(&d, v)?,
            None => 0.0,
        };
        declared.push((props.index(&pname), v));
    }
    let order = eval_order(&functions)?;
    Ok(JsbsimFile {
        name,
        metrics,
        mass,
        props,
        functions,
        order,
        axes,
        force_axes,
        rp_shift,
        notes,
        declared,
    })
}

/// The nodes of `<aerodynamics>`, unparsed.
struct AeroNodes<'a, 'input> {
    /// Every function node, in JSBSim's order, with its axis slot.
    nodes: Vec<(Node<'a, 'input>, Option<usize>)>,
    /// The function of `<aero_ref_pt_shift_x>`.
    shift_node: Option<Node<'a, 'input>>,
    /// The `<property>` declarations.
    declared_nodes: Vec<Node<'a, 'input>>,
    force_axes: Option<ForceAxes>,
}

/// Pass 1 of [`parse`]: the children of `<aerodynamics>` sorted into
/// functions (with their axes), the reference point shift and declared
/// properties; notes for what is read but not modelled.
fn aero_nodes<'a, 'input>(
    aero: Node<'a, 'input>,
    notes: &mut Vec<String>,
) -> Result<AeroNodes<'a, 'input>> {
    let mut nodes: Vec<(Node, Option<usize>)> = Vec::new(); // (function node, axis slot)
    let mut shift_node = None;
    let mut declared_nodes = Vec::new();
    let mut force_axes: Option<ForceAxes> = None;
    for c in elements(aero) {
        match c.tag_name().name() {
            "function" => nodes.push((c, None)),
            "axis" => axis_nodes(c, &mut nodes, &mut force_axes)?,
            "aero_ref_pt_shift_x" => {
                let f = child(c, "function").ok_or_else(|| err_at(&c, "needs a <function>"))?;
                shift_node = Some(f);
            }
            "alphalimits" | "hysteresis_limits" => notes.push(format!(
                "<{}> (line {}) only drives the stall-hysteresis state `aero/stall-hyst-norm`, an input here",
                c.tag_name().name(),
                line_of(&c)
            )),
            "property" => declared_nodes.push(c),
            "description" | "documentation" => {}
            other => return Err(err_at(&c, format!("<{other}> in <aerodynamics> is not supported"))),
        }
    }
    Ok(AeroNodes {
        nodes,
        shift_node,
        declared_nodes,
        force_axes,
    })
}

/// One `<axis>`: its functions go to `nodes` with the axis slot; a force
/// axis fixes the force axis system, which every force axis must share.
fn axis_nodes<'a, 'input>(
    c: Node<'a, 'input>,
    nodes: &mut Vec<(Node<'a, 'input>, Option<usize>)>,
    force_axes: &mut Option<ForceAxes>,
) -> Result<()> {
    let an = c.attribute("name").unwrap_or("");
    let (slot, sys) = axis_slot(an)
        .ok_or_else(|| err_at(&c, format!("axis name \"{an}\" is not a JSBSim axis")))?;
    for attr in c.attributes() {
        if attr.name() != "name" {
            return Err(err_at(
                &c,
                format!(
                    "the axis attribute {}=\"{}\" is not supported",
                    attr.name(),
                    attr.value()
                ),
            ));
        }
    }
    if let Some(s) = sys {
        match *force_axes {
            Some(prev) if prev != s => {
                return Err(err_at(
                    &c,
                    format!("axis {an} mixes force axis systems ({prev:?} and {s:?})"),
                ))
            }
            _ => *force_axes = Some(s),
        }
    }
    for f in elements(c) {
        match f.tag_name().name() {
            "function" => nodes.push((f, Some(slot))),
            "description" | "documentation" => {}
            other => {
                return Err(err_at(
                    &f,
                    format!("<{other}> inside <axis> is not supported"),
                ))
            }
        }
    }
    Ok(())
}

/// Depth-first topological order of the functions; a cycle is an error.
fn eval_order(funcs: &[Function]) -> Result<Vec<usize>> {
    let deps: Vec<Vec<usize>> = funcs
        .iter()
        .map(|f| {
            let mut d = Vec::new();
            f.expr.visit_refs(&mut |r| {
                if let Ref::Func(j) = r {
                    d.push(j)
                }
            });
            d
        })
        .collect();
    crate::aeromodel::order::dependency_order(&deps).map_err(|cycle| {
        // the cycle is w, ..., v, w: v needs w, which is on the path to v
        let w = cycle.last().copied().unwrap_or(0);
        let v = cycle.len().checked_sub(2).map_or(w, |i| cycle[i]);
        crate::Error::Xml {
            file_kind: "JSBSim",
            element: "function".into(),
            line: funcs[w].line,
            message: format!(
                "functions `{}` and `{}` depend on each other",
                funcs[v].name, funcs[w].name
            ),
        }
    })
}

/// Tw2b (wind to body) as FGAuxiliary builds it.
pub fn tw2b(alpha: f64, beta: f64) -> [[f64; 3]; 3] {
    let (ca, sa, cb, sb) = (alpha.cos(), alpha.sin(), beta.cos(), beta.sin());
    [
        [ca * cb, -ca * sb, -sa],
        [sb, cb, 0.0],
        [sa * cb, -sa * sb, ca],
    ]
}

fn mul(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    let r = |i: usize| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
    [r(0), r(1), r(2)]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

impl JsbsimFile {
    /// Evaluate every function and the axis sums. `props` holds a value per
    /// leaf property (`self.props`), `alpha`/`beta` turn wind axes into body
    /// axes, `cg_in` is the structural cg the moments are taken about.
    pub fn evaluate(&self, props: &[f64], alpha: f64, beta: f64, cg_in: &[f64; 3]) -> AeroForces {
        let mut fv = vec![0.0; self.functions.len()];
        for &i in &self.order {
            fv[i] = self.functions[i].expr.eval(props, &fv);
        }
        let sum = |s: usize| self.axes[s].iter().fold(0.0, |acc, &i| acc + fv[i]);
        let native = [sum(0), sum(1), sum(2)];
        let t = tw2b(alpha, beta);
        let force = match self.force_axes {
            ForceAxes::Wind => mul(&t, [-native[0], native[1], -native[2]]),
            ForceAxes::Body => native,
            ForceAxes::AxialNormal => [-native[0], native[1], -native[2]],
        };
        let mrc = [sum(3), sum(4), sum(5)];
        let mut r = mass::structural_to_body(cg_in, &self.metrics.aerorp_in);
        if let Some(s) = self.rp_shift {
            let dx = fv[s] * self.metrics.geometry.cbar_ft;
            r[0] -= dx;
        }
        let rf = cross(r, force);
        let moment = [mrc[0] + rf[0], mrc[1] + rf[1], mrc[2] + rf[2]];
        // Lift: minus the wind-axis z force (Tb2w = Tw2b transposed).
        let wz = t[0][2] * force[0] + t[1][2] * force[1] + t[2][2] * force[2];
        AeroForces {
            force_lbs: force,
            moment_lbsft: moment,
            lift_lbs: -wz,
        }
    }

    /// Breakpoints of every table looked up on property `prop`.
    pub fn breakpoints_of(&self, prop: usize) -> Vec<f64> {
        let mut out = Vec::new();
        for f in &self.functions {
            f.expr
                .visit_tables(&mut |t| out.extend(t.breakpoints_of(prop)));
        }
        out
    }
}

/// The `parse_expr` re-export for tests of single elements.
pub fn parse_single_expr(node: &Node, props: &mut Props) -> Result<Expr> {
    let funcs = HashMap::new();
    let mut r = NameMap {
        funcs: &funcs,
        props,
    };
    parse_expr(node, &mut r)
}
