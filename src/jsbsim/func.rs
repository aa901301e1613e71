//! JSBSim `<function>` bodies as expression trees, evaluated as `FGFunction`
//! does (same operations, same order of arithmetic).

#[cfg(test)]
use super::props::Props;
use super::table::{parse_table, Key, Table};
use super::xml::{elements, err_at, number_of, text_of};
use crate::Result;
use roxmltree::Node;

/// One operation of a function body.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Op {
    Sum,
    Difference,
    Product,
    Quotient,
    Pow,
    Sqrt,
    Abs,
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Atan2,
    Exp,
    Ln,
    Log2,
    Log10,
    Sign,
    Floor,
    Ceil,
    Integer,
    Fraction,
    Mod,
    ToRadians,
    ToDegrees,
    Min,
    Max,
    Avg,
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Nq,
    And,
    Or,
    Not,
    IfThen,
}

impl Op {
    fn from_tag(tag: &str) -> Option<(Op, usize, usize)> {
        // (op, fewest arguments, most arguments)
        const ANY: usize = usize::MAX;
        Some(match tag {
            "sum" => (Op::Sum, 1, ANY),
            "difference" => (Op::Difference, 1, ANY),
            "product" => (Op::Product, 1, ANY),
            "quotient" => (Op::Quotient, 2, 2),
            "pow" => (Op::Pow, 2, 2),
            "sqrt" => (Op::Sqrt, 1, 1),
            "abs" => (Op::Abs, 1, 1),
            "sin" => (Op::Sin, 1, 1),
            "cos" => (Op::Cos, 1, 1),
            "tan" => (Op::Tan, 1, 1),
            "asin" => (Op::Asin, 1, 1),
            "acos" => (Op::Acos, 1, 1),
            "atan" => (Op::Atan, 1, 1),
            "atan2" => (Op::Atan2, 2, 2),
            "exp" => (Op::Exp, 1, 1),
            "ln" => (Op::Ln, 1, 1),
            "log2" => (Op::Log2, 1, 1),
            "log10" => (Op::Log10, 1, 1),
            "sign" => (Op::Sign, 1, 1),
            "floor" => (Op::Floor, 1, 1),
            "ceil" => (Op::Ceil, 1, 1),
            "integer" => (Op::Integer, 1, 1),
            "fraction" => (Op::Fraction, 1, 1),
            "mod" => (Op::Mod, 2, 2),
            "toradians" => (Op::ToRadians, 1, 1),
            "todegrees" => (Op::ToDegrees, 1, 1),
            "min" => (Op::Min, 1, ANY),
            "max" => (Op::Max, 1, ANY),
            "avg" => (Op::Avg, 1, ANY),
            "lt" => (Op::Lt, 2, 2),
            "le" => (Op::Le, 2, 2),
            "gt" => (Op::Gt, 2, 2),
            "ge" => (Op::Ge, 2, 2),
            "eq" => (Op::Eq, 2, 2),
            "nq" => (Op::Nq, 2, 2),
            "and" => (Op::And, 1, ANY),
            "or" => (Op::Or, 1, ANY),
            "not" => (Op::Not, 1, 1),
            "ifthen" => (Op::IfThen, 3, 3),
            _ => return None,
        })
    }
}

/// Marks a table key that is a function's value, not a leaf property (bit 30: above any
/// index a document within the node limit can make, and inside a 32-bit usize in wasm).
pub const FUNC_KEY: usize = 1 << 30;

/// A function body.
#[derive(Debug, Clone, PartialEq)]
pub enum Expr {
    Value(f64),
    /// A property (input or derived), with the sign of a leading `-`.
    Prop {
        idx: usize,
        sign: f64,
    },
    /// The value of another named function (by index, evaluated before).
    Func {
        idx: usize,
        sign: f64,
    },
    Table(Box<Table>),
    Op(Op, Vec<Expr>),
}

/// Where the names a function body refers to resolve.
pub trait Resolver {
    /// A property name (without sign) -> a leaf property or a function.
    fn resolve(&mut self, name: &str) -> Ref;
}

/// A resolved name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ref {
    Prop(usize),
    Func(usize),
}

/// Split a leading `-` (JSBSim's negated property reference).
fn signed_name(raw: &str) -> (f64, &str) {
    let t = raw.trim();
    match t.strip_prefix('-') {
        Some(rest) => (-1.0, rest.trim()),
        None => (1.0, t),
    }
}

fn reference(node: &Node, res: &mut dyn Resolver) -> Result<Expr> {
    let text = text_of(node);
    let (sign, name) = signed_name(&text);
    if name.is_empty() || name.contains(char::is_whitespace) {
        return Err(err_at(
            node,
            format!("`{}` is not a property name", text.trim()),
        ));
    }
    Ok(match res.resolve(name) {
        Ref::Prop(idx) => Expr::Prop { idx, sign },
        Ref::Func(idx) => Expr::Func { idx, sign },
    })
}

/// The one body element of a `<function>` (ignoring `<description>`).
pub fn parse_function_body(func: &Node, res: &mut dyn Resolver) -> Result<Expr> {
    let body: Vec<Node> = elements(*func)
        .filter(|c| !matches!(c.tag_name().name(), "description" | "documentation"))
        .collect();
    match body.as_slice() {
        [one] => parse_expr(one, res),
        [] => Err(err_at(func, "the function has no body")),
        [_, second, ..] => Err(err_at(
            second,
            "a function has exactly one body element; this is a second one",
        )),
    }
}

/// One element of a function body.
pub fn parse_expr(node: &Node, res: &mut dyn Resolver) -> Result<Expr> {
    let tag = node.tag_name().name();
    match tag {
        "value" | "v" => Ok(Expr::Value(number_of(node)?)),
        "property" | "p" => reference(node, res),
        "table" => Ok(Expr::Table(Box::new(table(node, res)?))),
        _ => {
            let (op, lo, hi) = Op::from_tag(tag).ok_or_else(|| {
                err_at(
                    node,
                    format!("the function operation <{tag}> is not supported by this reader"),
                )
            })?;
            let mut args = Vec::new();
            for c in elements(*node) {
                if matches!(c.tag_name().name(), "description" | "documentation") {
                    continue;
                }
                args.push(parse_expr(&c, res)?);
            }
            if args.len() < lo || args.len() > hi {
                let want = if lo == hi {
                    format!("{lo}")
                } else if hi == usize::MAX {
                    format!("at least {lo}")
                } else {
                    format!("{lo} to {hi}")
                };
                return Err(err_at(
                    node,
                    format!("<{tag}> has {} arguments, it takes {want}", args.len()),
                ));
            }
            Ok(Expr::Op(op, args))
        }
    }
}

fn table(node: &Node, res: &mut dyn Resolver) -> Result<Table> {
    let (mut row, mut col, mut tab) = (None, None, None);
    for v in elements(*node).filter(|c| c.tag_name().name() == "independentVar") {
        let text = text_of(&v);
        let (sign, name) = signed_name(&text);
        // A lookup on a function reads its value (marked by FUNC_KEY).
        let prop = match res.resolve(name) {
            Ref::Prop(i) => i,
            Ref::Func(j) => j | FUNC_KEY,
        };
        let key = Key { prop, sign };
        let slot = match v.attribute("lookup").map(str::trim).unwrap_or("row") {
            "row" => &mut row,
            "column" => &mut col,
            "table" => &mut tab,
            other => {
                return Err(err_at(
                    &v,
                    format!("lookup=\"{other}\" is not row, column or table"),
                ))
            }
        };
        if slot.is_some() {
            return Err(err_at(&v, "two independentVars for the same lookup"));
        }
        *slot = Some(key);
    }
    let row = row.ok_or_else(|| err_at(node, "a table needs a row independentVar"))?;
    if tab.is_some() && col.is_none() {
        return Err(err_at(node, "a 3-D table needs a column independentVar"));
    }
    for c in elements(*node) {
        if !matches!(
            c.tag_name().name(),
            "independentVar" | "tableData" | "description" | "documentation"
        ) {
            return Err(err_at(&c, "unexpected element inside <table>"));
        }
    }
    parse_table(node, row, col, tab)
}

fn truth(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

impl Expr {
    /// Evaluate with leaf property values `props` and function values `funcs`
    /// (functions are evaluated in dependency order by the caller).
    pub fn eval(&self, props: &[f64], funcs: &[f64]) -> f64 {
        match self {
            Expr::Value(v) => *v,
            Expr::Prop { idx, sign } => sign * props.get(*idx).copied().unwrap_or(f64::NAN),
            Expr::Func { idx, sign } => sign * funcs.get(*idx).copied().unwrap_or(f64::NAN),
            Expr::Table(t) => t.value(&|i| {
                let v = if i & FUNC_KEY != 0 {
                    funcs.get(i & !FUNC_KEY)
                } else {
                    props.get(i)
                };
                v.copied().unwrap_or(f64::NAN)
            }),
            Expr::Op(op, a) => eval_op(*op, a, props, funcs),
        }
    }

    /// Every leaf property and function this expression reads.
    pub fn visit_refs(&self, f: &mut dyn FnMut(Ref)) {
        match self {
            Expr::Value(_) => {}
            Expr::Prop { idx, .. } => f(Ref::Prop(*idx)),
            Expr::Func { idx, .. } => f(Ref::Func(*idx)),
            Expr::Table(t) => {
                for k in [Some(t.row), t.col, t.tab].into_iter().flatten() {
                    if k.prop & FUNC_KEY != 0 {
                        f(Ref::Func(k.prop & !FUNC_KEY));
                    } else {
                        f(Ref::Prop(k.prop));
                    }
                }
            }
            Expr::Op(_, a) => a.iter().for_each(|e| e.visit_refs(f)),
        }
    }

    /// Every table in the expression.
    pub fn visit_tables<'a>(&'a self, f: &mut dyn FnMut(&'a Table)) {
        match self {
            Expr::Table(t) => f(t),
            Expr::Op(_, a) => a.iter().for_each(|e| e.visit_tables(f)),
            _ => {}
        }
    }
}

fn eval_op(op: Op, a: &[Expr], p: &[f64], fu: &[f64]) -> f64 {
    let v = |i: usize| a.get(i).map(|e| e.eval(p, fu)).unwrap_or(f64::NAN);
    let all = || a.iter().map(|e| e.eval(p, fu));
    match op {
        Op::Sum => all().fold(0.0, |s, x| s + x),
        Op::Difference => {
            let mut it = all();
            let first = it.next().unwrap_or(0.0);
            it.fold(first, |s, x| s - x)
        }
        Op::Product => all().fold(1.0, |s, x| s * x),
        Op::Quotient => {
            let d = v(1);
            if d != 0.0 {
                v(0) / d
            } else {
                f64::INFINITY
            }
        }
        Op::Pow => v(0).powf(v(1)),
        Op::Sqrt => v(0).sqrt(),
        Op::Abs => v(0).abs(),
        Op::Sin => v(0).sin(),
        Op::Cos => v(0).cos(),
        Op::Tan => v(0).tan(),
        Op::Asin => v(0).asin(),
        Op::Acos => v(0).acos(),
        Op::Atan => v(0).atan(),
        Op::Atan2 => v(0).atan2(v(1)),
        Op::Exp => v(0).exp(),
        Op::Ln => v(0).ln(),
        Op::Log2 => v(0).log2(),
        Op::Log10 => v(0).log10(),
        Op::Sign => {
            let x = v(0);
            if x < 0.0 {
                -1.0
            } else {
                1.0
            }
        }
        Op::Floor => v(0).floor(),
        Op::Ceil => v(0).ceil(),
        Op::Integer => v(0).trunc(),
        Op::Fraction => v(0).fract(),
        Op::Mod => v(0) % v(1),
        Op::ToRadians => v(0) * std::f64::consts::PI / 180.0,
        Op::ToDegrees => v(0) * 180.0 / std::f64::consts::PI,
        Op::Min => all().fold(f64::INFINITY, f64::min),
        Op::Max => all().fold(f64::NEG_INFINITY, f64::max),
        Op::Avg => all().fold(0.0, |s, x| s + x) / a.len().max(1) as f64,
        Op::Lt => truth(v(0) < v(1)),
        Op::Le => truth(v(0) <= v(1)),
        Op::Gt => truth(v(0) > v(1)),
        Op::Ge => truth(v(0) >= v(1)),
        Op::Eq => truth(v(0) == v(1)),
        Op::Nq => truth(v(0) != v(1)),
        Op::And => truth(all().all(|x| x != 0.0)),
        Op::Or => truth(all().any(|x| x != 0.0)),
        Op::Not => truth(v(0) == 0.0),
        Op::IfThen => {
            if v(0) != 0.0 {
                v(1)
            } else {
                v(2)
            }
        }
    }
}

/// Leaf-only resolver for tests: names become consecutive property indices.
#[cfg(test)]
pub struct TestResolver(pub Props);

#[cfg(test)]
impl Resolver for TestResolver {
    fn resolve(&mut self, name: &str) -> Ref {
        Ref::Prop(self.0.index(name))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval_xml(xml: &str, vals: &[(&str, f64)]) -> Result<f64> {
        let doc = roxmltree::Document::parse(xml).expect("test xml");
        let mut r = TestResolver(Props::default());
        let e = parse_function_body(&doc.root_element(), &mut r)?;
        let mut p = vec![0.0; r.0.len()];
        for (n, v) in vals {
            p[r.0.index(n)] = *v;
        }
        Ok(e.eval(&p, &[]))
    }

    #[test]
    fn products_tables_and_conditions() {
        let f = r#"<function name="x"><description>d</description><product>
            <property>aero/qbar-psf</property><value>2</value>
            <table><independentVar>aero/alpha-rad</independentVar>
              <tableData> -1 10
                           1 30 </tableData></table>
            <ifthen><lt><p>-a</p><v>0</v></lt><v>3</v><v>5</v></ifthen>
          </product></function>"#;
        // a = 1 -> -a < 0 -> 3; table at 0.5 -> 25; 10 * 2 * 25 * 3
        let v = eval_xml(
            f,
            &[("aero/qbar-psf", 10.0), ("aero/alpha-rad", 0.5), ("a", 1.0)],
        )
        .unwrap();
        assert!((v - 1500.0).abs() < 1e-12, "{v}");
        let v = eval_xml(
            f,
            &[
                ("aero/qbar-psf", 10.0),
                ("aero/alpha-rad", 9.0),
                ("a", -1.0),
            ],
        )
        .unwrap();
        assert!((v - 10.0 * 2.0 * 30.0 * 5.0).abs() < 1e-12, "{v}");
    }

    #[test]
    fn difference_quotient_and_refusals() {
        let f = "<function><difference><v>10</v><v>3</v><quotient><v>1</v><v>4</v></quotient></difference></function>";
        assert!((eval_xml(f, &[]).unwrap() - 6.75).abs() < 1e-15);
        let bad = "<function><integral><v>1</v></integral></function>";
        let e = eval_xml(bad, &[]).unwrap_err();
        assert_eq!(e.kind(), "XmlError");
        assert!(e.to_string().contains("integral"), "{e}");
        let bad = "<function><pow><v>1</v></pow></function>";
        assert!(eval_xml(bad, &[]).unwrap_err().to_string().contains("2"));
    }
}
