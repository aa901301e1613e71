//! The DAVE-ML document -> [`DaveModel`].

use super::mathml::{Expr, Parser};
use super::spline::Kind;
use super::table::{self, Axis, Extrap, Interp, Table};
use super::xml::{self, err};
use super::{DaveModel, Producer, VarDef};
use crate::{Error, Result};
use roxmltree::{Document, Node};

#[path = "read_check.rs"]
mod read_check;

/// Most variables of one model.
pub const MAX_VARS: usize = 100_000;

/// A table definition before it is bound to a function's inputs.
#[derive(Clone)]
enum RawTable<'a, 'i> {
    /// breakpoint IDs and the data
    Gridded(Node<'a, 'i>, Vec<String>, Vec<f64>),
    /// the `dataPoint` rows
    Ungridded(Node<'a, 'i>, Vec<Vec<f64>>),
}

struct Reader<'a, 'i> {
    doc: &'a Document<'i>,
    vars: Vec<VarDef>,
    bps: Vec<(String, Vec<f64>)>,
    gridded: Vec<(String, RawTable<'a, 'i>)>,
    ungridded: Vec<(String, RawTable<'a, 'i>)>,
    tables: Vec<Table>,
    notes: Vec<String>,
    uncertainty_seen: bool,
    scatter_note: bool,
    simplex_note: bool,
}

pub fn parse(text: &str) -> Result<DaveModel> {
    let doc = xml::parse(text)?;
    let root = doc.root_element();
    if xml::name(root) != "DAVEfunc" {
        return Err(err(
            &doc,
            root,
            format!(
                "the root element is <{}>, not <DAVEfunc>: not a DAVE-ML file",
                xml::name(root)
            ),
        ));
    }
    let mut r = Reader {
        doc: &doc,
        vars: Vec::new(),
        bps: Vec::new(),
        gridded: Vec::new(),
        ungridded: Vec::new(),
        tables: Vec::new(),
        notes: Vec::new(),
        uncertainty_seen: false,
        scatter_note: false,
        simplex_note: false,
    };
    let title = xml::elements(root)
        .find(|c| xml::name(*c) == "fileHeader")
        .and_then(|h| h.attribute("name"))
        .unwrap_or("")
        .trim()
        .to_string();
    xml::stray_text(&doc, root)?;
    // pass 1: declarations that later elements refer to
    for c in xml::elements(root) {
        match xml::name(c) {
            "variableDef" => r.declare_var(c)?,
            "breakpointDef" => r.breakpoint_def(c)?,
            "griddedTableDef" => {
                let (id, t) = r.gridded_def(c)?;
                r.push_gridded(c, id, t)?;
            }
            "ungriddedTableDef" => {
                let (id, t) = r.ungridded_def(c)?;
                r.push_ungridded(c, id, t)?;
            }
            "fileHeader" | "function" | "checkData" => {}
            other => {
                return Err(err(
                    &doc,
                    c,
                    format!("unsupported DAVE-ML element `{other}`"),
                ))
            }
        }
    }
    // pass 2: calculations and functions, which refer to variables and tables
    let mut shots = Vec::new();
    let mut var_i = 0;
    for c in xml::elements(root) {
        match xml::name(c) {
            "variableDef" => {
                r.var_body(c, var_i)?;
                var_i += 1;
            }
            "function" => r.function(c)?,
            "checkData" => shots.extend(r.check_data(c)?),
            _ => {}
        }
    }
    if r.uncertainty_seen {
        r.notes.push(
            "uncertainty descriptions (<uncertainty>, <confidenceBound>) were read past: \
             the model is evaluated at its nominal values"
                .into(),
        );
    }
    if r.scatter_note {
        r.notes.push(
            "ungridded tables off a grid are interpolated linearly on the Delaunay triangulation \
             of their points (in the file's units; a point on a circumcircle counts as inside); \
             inputs are held at the points' range where the function does not extrapolate, and \
             outside the points' hull the value at the nearest hull point is used, continued \
             along the nearest boundary triangle's gradient where it extrapolates"
                .into(),
        );
    }
    if r.simplex_note {
        r.notes.push(
            "ungridded tables in three or more inputs off a grid are interpolated linearly on a \
             Delaunay decomposition of their points into simplices (each input scaled to the \
             points' range; ties \
             between cospherical points broken by a deterministic perturbation of at most 1e-7 \
             of the point spacing); inputs are held at the points' range where the function does \
             not extrapolate, and outside the points' hull the value at the nearest hull point is \
             used, continued along the nearest boundary simplex's gradient where it extrapolates"
                .into(),
        );
    }
    let order = r.order()?;
    Ok(DaveModel {
        title,
        vars: r.vars,
        tables: r.tables,
        order,
        shots,
        notes: r.notes,
    })
}

impl<'a, 'i> Reader<'a, 'i> {
    fn lookup(&self, id: &str) -> Option<usize> {
        self.vars.iter().position(|v| v.id == id.trim())
    }

    fn declare_var(&mut self, n: Node) -> Result<()> {
        let d = self.doc;
        let id = xml::req_attr(d, n, "varID")?.to_string();
        if id.is_empty() {
            return Err(err(d, n, "empty varID"));
        }
        if self.lookup(&id).is_some() {
            return Err(err(d, n, format!("varID `{id}` defined twice")));
        }
        if self.vars.len() >= MAX_VARS {
            return Err(Error::LimitExceeded {
                what: "variableDefs in one DAVE-ML file",
                limit: MAX_VARS,
                requested: self.vars.len() + 1,
            });
        }
        for a in n.attributes() {
            let ok = matches!(
                a.name(),
                "name"
                    | "varID"
                    | "units"
                    | "axisSystem"
                    | "sign"
                    | "alias"
                    | "symbol"
                    | "initialValue"
                    | "minValue"
                    | "maxValue"
            );
            if !ok {
                return Err(err(
                    d,
                    n,
                    format!("unsupported attribute `{}` of <variableDef>", a.name()),
                ));
            }
        }
        self.vars.push(VarDef {
            name: n.attribute("name").unwrap_or("").trim().to_string(),
            units: n.attribute("units").unwrap_or("").trim().to_string(),
            sign: n.attribute("sign").map(|s| s.trim().to_string()),
            initial: xml::num_attr(d, n, "initialValue")?,
            min: xml::num_attr(d, n, "minValue")?,
            max: xml::num_attr(d, n, "maxValue")?,
            is_input: false,
            is_output: false,
            producer: Producer::Free,
            line: xml::line(d, n),
            id,
        });
        Ok(())
    }

    fn var_body(&mut self, n: Node, i: usize) -> Result<()> {
        let d = self.doc;
        xml::stray_text(d, n)?;
        let mut calc: Option<Expr> = None;
        for c in xml::elements(n) {
            match xml::name(c) {
                "isInput" => self.set_flag(i, true),
                "isOutput" => self.set_flag(i, false),
                "isState" | "isStateDeriv" => {}
                "uncertainty" => self.uncertainty_seen = true,
                "calculation" => {
                    let maths: Vec<Node> = xml::elements(c).collect();
                    let [m] = maths.as_slice() else {
                        return Err(err(d, c, "<calculation> must hold one <math>"));
                    };
                    if xml::name(*m) != "math" {
                        return Err(err(d, *m, "expected <math>"));
                    }
                    let p = Parser {
                        doc: d,
                        lookup: |s: &str| self.lookup(s),
                    };
                    calc = Some(p.math(*m)?);
                }
                t if xml::is_documentation(t) => {}
                other => {
                    return Err(err(
                        d,
                        c,
                        format!("unsupported element `{other}` in <variableDef>"),
                    ))
                }
            }
        }
        if let (Some(e), Some(v)) = (calc, self.vars.get_mut(i)) {
            v.producer = Producer::Calc(e);
        }
        Ok(())
    }

    fn set_flag(&mut self, i: usize, input: bool) {
        if let Some(v) = self.vars.get_mut(i) {
            if input {
                v.is_input = true;
            } else {
                v.is_output = true;
            }
        }
    }

    fn breakpoint_def(&mut self, n: Node) -> Result<()> {
        let d = self.doc;
        let id = xml::req_attr(d, n, "bpID")?.to_string();
        if self.bps.iter().any(|(b, _)| *b == id) {
            return Err(err(d, n, format!("bpID `{id}` defined twice")));
        }
        let mut vals = None;
        for c in xml::elements(n) {
            match xml::name(c) {
                "bpVals" => vals = Some(xml::number_list(d, c, table::MAX_POINTS)?),
                t if xml::is_documentation(t) => {}
                other => {
                    return Err(err(
                        d,
                        c,
                        format!("unsupported element `{other}` in <breakpointDef>"),
                    ))
                }
            }
        }
        let vals = vals.ok_or_else(|| err(d, n, "missing <bpVals>"))?;
        table::check_breakpoints(&vals).map_err(|m| err(d, n, format!("`{id}`: {m}")))?;
        self.bps.push((id, vals));
        Ok(())
    }

    /// `griddedTableDef` or the pre-2.0 `griddedTable`.
    fn gridded_def(&mut self, n: Node<'a, 'i>) -> Result<(String, RawTable<'a, 'i>)> {
        let d = self.doc;
        let id = n
            .attribute("gtID")
            .or(n.attribute("name"))
            .unwrap_or("")
            .trim()
            .to_string();
        let mut refs = None;
        let mut data = None;
        for c in xml::elements(n) {
            match xml::name(c) {
                "breakpointRefs" => {
                    let mut ids = Vec::new();
                    for b in xml::elements(c) {
                        if xml::name(b) != "bpRef" {
                            return Err(err(d, b, "expected <bpRef>"));
                        }
                        ids.push(xml::req_attr(d, b, "bpID")?.to_string());
                    }
                    refs = Some(ids);
                }
                "dataTable" => data = Some(xml::number_list(d, c, table::MAX_POINTS)?),
                "uncertainty" | "confidenceBound" => self.uncertainty_seen = true,
                t if xml::is_documentation(t) => {}
                other => {
                    return Err(err(
                        d,
                        c,
                        format!("unsupported element `{other}` in <{}>", xml::name(n)),
                    ))
                }
            }
        }
        let refs = refs.ok_or_else(|| err(d, n, "missing <breakpointRefs>"))?;
        let data = data.ok_or_else(|| err(d, n, "missing <dataTable>"))?;
        Ok((id, RawTable::Gridded(n, refs, data)))
    }

    fn ungridded_def(&mut self, n: Node<'a, 'i>) -> Result<(String, RawTable<'a, 'i>)> {
        let d = self.doc;
        let id = n
            .attribute("utID")
            .or(n.attribute("name"))
            .unwrap_or("")
            .trim()
            .to_string();
        let mut pts = Vec::new();
        for c in xml::elements(n) {
            match xml::name(c) {
                "dataPoint" => {
                    if pts.len() >= table::MAX_POINTS {
                        return Err(Error::LimitExceeded {
                            what: "points of a DAVE-ML table",
                            limit: table::MAX_POINTS,
                            requested: pts.len() + 1,
                        });
                    }
                    pts.push(xml::number_list(d, c, table::MAX_DIMS + 1)?);
                }
                "uncertainty" | "confidenceBound" => self.uncertainty_seen = true,
                t if xml::is_documentation(t) => {}
                other => {
                    return Err(err(
                        d,
                        c,
                        format!("unsupported element `{other}` in <ungriddedTableDef>"),
                    ))
                }
            }
        }
        Ok((id, RawTable::Ungridded(n, pts)))
    }

    fn push_gridded(&mut self, n: Node, id: String, t: RawTable<'a, 'i>) -> Result<()> {
        if id.is_empty() || self.gridded.iter().any(|(g, _)| *g == id) {
            return Err(err(self.doc, n, format!("missing or repeated gtID `{id}`")));
        }
        self.gridded.push((id, t));
        Ok(())
    }

    fn push_ungridded(&mut self, n: Node, id: String, t: RawTable<'a, 'i>) -> Result<()> {
        if id.is_empty() || self.ungridded.iter().any(|(g, _)| *g == id) {
            return Err(err(self.doc, n, format!("missing or repeated utID `{id}`")));
        }
        self.ungridded.push((id, t));
        Ok(())
    }

    fn function(&mut self, n: Node<'a, 'i>) -> Result<()> {
        let d = self.doc;
        xml::stray_text(d, n)?;
        let fname = n.attribute("name").unwrap_or("").trim().to_string();
        let mut axes: Vec<Axis> = Vec::new();
        let mut dep: Option<usize> = None;
        let mut simple_pts: Option<(usize, Node, Vec<f64>, Extrap)> = None;
        let mut simple_dep: Option<Vec<f64>> = None;
        let mut defn: Option<Node<'a, 'i>> = None;
        for c in xml::elements(n) {
            match xml::name(c) {
                "independentVarRef" => axes.push(self.axis(c)?),
                "dependentVarRef" => dep = Some(self.var_ref(c)?),
                "independentVarPts" => {
                    let var = self.var_ref(c)?;
                    let pts = xml::number_list(d, c, table::MAX_POINTS)?;
                    let ex = self.extrap(c)?;
                    simple_pts = Some((var, c, pts, ex));
                }
                "dependentVarPts" => {
                    dep = Some(self.var_ref(c)?);
                    simple_dep = Some(xml::number_list(d, c, table::MAX_POINTS)?);
                }
                "functionDefn" => defn = Some(c),
                t if xml::is_documentation(t) => {}
                other => {
                    return Err(err(
                        d,
                        c,
                        format!("unsupported element `{other}` in <function>"),
                    ))
                }
            }
        }
        let dep = dep.ok_or_else(|| {
            err(
                d,
                n,
                format!("function `{fname}` has no dependent variable"),
            )
        })?;
        let t = match (simple_pts, simple_dep, defn) {
            (Some((var, pn, bp, extrap)), Some(data), None) if axes.is_empty() => {
                table::check_breakpoints(&bp).map_err(|m| err(d, pn, m))?;
                if bp.len() != data.len() {
                    return Err(err(
                        d,
                        n,
                        format!(
                            "{} independent and {} dependent points",
                            bp.len(),
                            data.len()
                        ),
                    ));
                }
                let interp = self.interp(pn)?;
                Table {
                    axes: vec![Axis {
                        var,
                        bp,
                        interp,
                        extrap,
                        min: None,
                        max: None,
                    }],
                    data,
                    simplices: None,
                }
            }
            (None, None, Some(fd)) if !axes.is_empty() => self.function_defn(fd, axes)?,
            _ => {
                return Err(err(
                    d,
                    n,
                    format!(
                        "function `{fname}`: expected independentVarRef(s) and a functionDefn, \
                         or independentVarPts and dependentVarPts"
                    ),
                ))
            }
        };
        let Some(v) = self.vars.get_mut(dep) else {
            return Err(err(d, n, "bad dependent variable"));
        };
        if !matches!(v.producer, Producer::Free) {
            return Err(err(
                d,
                n,
                format!(
                    "variable `{}` is computed twice (calculation or another function)",
                    v.id
                ),
            ));
        }
        v.producer = Producer::Table(self.tables.len());
        self.tables.push(t);
        Ok(())
    }

    fn function_defn(&mut self, fd: Node<'a, 'i>, mut axes: Vec<Axis>) -> Result<Table> {
        let d = self.doc;
        let kids: Vec<Node> = xml::elements(fd)
            .filter(|c| !xml::is_documentation(xml::name(*c)))
            .collect();
        let [t] = kids.as_slice() else {
            return Err(err(d, fd, "<functionDefn> must hold one table"));
        };
        let t = *t;
        let raw: RawTable = match xml::name(t) {
            "griddedTableDef" | "griddedTable" => self.gridded_def(t)?.1,
            "ungriddedTableDef" => self.ungridded_def(t)?.1,
            "griddedTableRef" => {
                let id = xml::req_attr(d, t, "gtID")?;
                if let Some((_, r)) = self.gridded.iter().find(|(g, _)| g == id) {
                    r.clone()
                } else if let Some((_, r)) = self.ungridded.iter().find(|(g, _)| g == id) {
                    let r = r.clone();
                    self.notes.push(format!(
                        "line {}: griddedTableRef gtID=\"{}\" names an ungriddedTableDef \
                         (ID compared without surrounding blanks); used as that ungridded table",
                        xml::line(d, t),
                        t.attribute("gtID").unwrap_or("")
                    ));
                    r
                } else {
                    return Err(err(d, t, format!("no griddedTableDef with gtID `{id}`")));
                }
            }
            "ungriddedTableRef" => {
                let id = xml::req_attr(d, t, "utID")?;
                match self.ungridded.iter().find(|(g, _)| g == id) {
                    Some((_, r)) => r.clone(),
                    None => {
                        return Err(err(d, t, format!("no ungriddedTableDef with utID `{id}`")))
                    }
                }
            }
            other => {
                return Err(err(
                    d,
                    t,
                    format!("unsupported table element `{other}` in <functionDefn>"),
                ))
            }
        };
        match raw {
            RawTable::Gridded(tn, refs, data) => {
                let tn = &tn;
                if refs.len() != axes.len() {
                    return Err(err(
                        d,
                        *tn,
                        format!(
                            "{} breakpoint sets for {} independent variables",
                            refs.len(),
                            axes.len()
                        ),
                    ));
                }
                for (ax, id) in axes.iter_mut().zip(&refs) {
                    let bp = self.bps.iter().find(|(b, _)| b == id.trim());
                    let Some((_, bp)) = bp else {
                        return Err(err(d, *tn, format!("undefined breakpoint set `{id}`")));
                    };
                    ax.bp = bp.clone();
                }
                let lens: Vec<usize> = axes.iter().map(|a| a.bp.len()).collect();
                let n = table::grid_size(&lens)?;
                if data.len() != n {
                    return Err(err(
                        d,
                        *tn,
                        format!(
                            "the table has {} values; its breakpoints make {n}",
                            data.len()
                        ),
                    ));
                }
                Ok(Table {
                    axes,
                    data,
                    simplices: None,
                })
            }
            RawTable::Ungridded(tn, pts) => {
                let tn = &tn;
                let nd = axes.len();
                let mut rows = Vec::with_capacity(pts.len());
                for (k, p) in pts.iter().enumerate() {
                    if p.len() != nd + 1 {
                        return Err(err(
                            d,
                            *tn,
                            format!(
                                "dataPoint {} has {} numbers, expected {}",
                                k + 1,
                                p.len(),
                                nd + 1
                            ),
                        ));
                    }
                    rows.push((p[..nd].to_vec(), p[nd]));
                }
                match table::grid_from_points(&rows, nd) {
                    Ok((bps, data)) => {
                        for (ax, bp) in axes.iter_mut().zip(bps) {
                            ax.bp = bp;
                        }
                        Ok(Table {
                            axes,
                            data,
                            simplices: None,
                        })
                    }
                    Err(m) if nd >= 2 && !m.contains("same inputs") => {
                        self.scattered(*tn, axes, &rows)
                    }
                    Err(m) => Err(err(d, *tn, format!("ungridded table: {m}"))),
                }
            }
        }
    }

    /// An ungridded table whose points fill no grid: a triangulation in two
    /// inputs, a simplicial decomposition in more.
    fn scattered(
        &mut self,
        tn: Node,
        mut axes: Vec<Axis>,
        rows: &[(Vec<f64>, f64)],
    ) -> Result<Table> {
        let d = self.doc;
        if let Some(ax) = axes.iter().find(|a| a.interp != Interp::Linear) {
            return Err(err(
                d,
                tn,
                format!(
                    "ungridded table off a grid: interpolate={:?} of input `{}` \
                     is only defined on a grid (scattered points are \
                     interpolated linearly)",
                    ax.interp, self.vars[ax.var].id
                ),
            ));
        }
        for (k, ax) in axes.iter_mut().enumerate() {
            let mut bp: Vec<f64> = rows.iter().map(|(c, _)| c[k]).collect();
            bp.sort_by(f64::total_cmp);
            bp.dedup();
            ax.bp = bp;
        }
        let nd = axes.len();
        if nd == 2 {
            let pts: Vec<([f64; 2], f64)> = rows.iter().map(|(c, v)| ([c[0], c[1]], *v)).collect();
            let s = super::scatter::Scatter::new(&pts)
                .map_err(|m| err(d, tn, format!("ungridded table: {m}")))?;
            let tris: Vec<Vec<usize>> = s.tris.iter().map(|t| t.to_vec()).collect();
            let s = super::simplex::Simplices::from_simplices(rows, 2, &tris)
                .map_err(|m| err(d, tn, format!("ungridded table: {m}")))?;
            self.scatter_note = true;
            return Ok(Table {
                axes,
                data: Vec::new(),
                simplices: Some(Box::new(s)),
            });
        }
        let s = super::simplex::Simplices::new(rows, nd)
            .map_err(|m| err(d, tn, format!("ungridded table in {nd} inputs: {m}")))?;
        self.simplex_note = true;
        Ok(Table {
            axes,
            data: Vec::new(),
            simplices: Some(Box::new(s)),
        })
    }

    fn var_ref(&self, n: Node) -> Result<usize> {
        let id = xml::req_attr(self.doc, n, "varID")?;
        self.lookup(id)
            .ok_or_else(|| err(self.doc, n, format!("undefined variable `{id}`")))
    }

    fn interp(&self, n: Node) -> Result<Interp> {
        match n.attribute("interpolate").map(str::trim) {
            None | Some("linear") => Ok(Interp::Linear),
            Some("floor") => Ok(Interp::Floor),
            Some("ceiling") => Ok(Interp::Ceiling),
            Some("discrete") => Ok(Interp::Discrete),
            Some("quadraticSpline") => Ok(Interp::Spline(Kind::Quadratic)),
            Some("cubicSpline") => Ok(Interp::Spline(Kind::Cubic)),
            Some(other) => Err(err(
                self.doc,
                n,
                format!(
                    "unsupported interpolate=\"{other}\" (discrete, floor, ceiling, linear, \
                     quadraticSpline, cubicSpline)"
                ),
            )),
        }
    }

    fn extrap(&self, n: Node) -> Result<Extrap> {
        let (below, above) = match n.attribute("extrapolate").map(str::trim) {
            None | Some("neither") => (false, false),
            Some("min") => (true, false),
            Some("max") => (false, true),
            Some("both") => (true, true),
            Some(other) => {
                return Err(err(
                    self.doc,
                    n,
                    format!("unsupported extrapolate=\"{other}\" (neither, min, max, both)"),
                ))
            }
        };
        Ok(Extrap { below, above })
    }

    fn axis(&self, n: Node) -> Result<Axis> {
        let d = self.doc;
        for a in n.attributes() {
            if !matches!(
                a.name(),
                "varID" | "min" | "max" | "extrapolate" | "interpolate"
            ) {
                return Err(err(
                    d,
                    n,
                    format!(
                        "unsupported attribute `{}` of <independentVarRef>",
                        a.name()
                    ),
                ));
            }
        }
        Ok(Axis {
            var: self.var_ref(n)?,
            bp: Vec::new(),
            interp: self.interp(n)?,
            extrap: self.extrap(n)?,
            min: xml::num_attr(d, n, "min")?,
            max: xml::num_attr(d, n, "max")?,
        })
    }

    /// Evaluation order by depth-first search; a cycle is an error naming it.
    fn order(&self) -> Result<Vec<usize>> {
        let deps: Vec<Vec<usize>> = self
            .vars
            .iter()
            .map(|v| {
                let mut out = Vec::new();
                match &v.producer {
                    Producer::Free => {}
                    Producer::Calc(e) => e.vars(&mut out),
                    Producer::Table(t) => {
                        if let Some(t) = self.tables.get(*t) {
                            out.extend(t.axes.iter().map(|a| a.var));
                        }
                    }
                }
                out.sort_unstable();
                out.dedup();
                out
            })
            .collect();
        crate::aeromodel::order::dependency_order(&deps).map_err(|cycle| {
            let w = cycle.last().copied().unwrap_or(0);
            let names: Vec<&str> = cycle.iter().map(|x| self.vars[*x].id.as_str()).collect();
            Error::Xml {
                file_kind: xml::KIND,
                element: "variableDef".into(),
                line: self.vars[w].line,
                message: format!("dependency cycle: {}", names.join(" -> ")),
            }
        })
    }
}
