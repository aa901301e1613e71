//! MathML-2 content markup of DAVE-ML `calculation`s: parsed once into an
//! expression tree, evaluated many times.
//!
//! Supported: `cn` (real, integer, e-notation), `ci`, the constants `pi`,
//! `exponentiale`, `true`, `false`, `piecewise` (also written inside an
//! `apply`, as the F-16 file does), and `apply` of the operators in [`Op`],
//! plus `csymbol` atan2. Anything else is an error naming the element and
//! line. Logical and relational results are 1 (true) or 0 (false); a
//! condition is true when it is not 0.

use super::xml::{self, err};
use crate::{Error, Result};
use roxmltree::{Document, Node};

/// Deepest expression nesting accepted (the evaluator recurses on it).
pub const MAX_EXPR_DEPTH: usize = 64;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Op {
    Plus,
    Minus,
    Times,
    Divide,
    /// MathML 2 (4.4.3.3): the integer q with a = q b + r, |r| < |b|, a r >= 0:
    /// the quotient truncated towards zero.
    Quotient,
    Rem,
    Power,
    Root,
    Abs,
    Min,
    Max,
    Floor,
    Ceiling,
    Exp,
    Ln,
    Log,
    Sin,
    Cos,
    Tan,
    Sec,
    Csc,
    Cot,
    Arcsin,
    Arccos,
    Arctan,
    Sinh,
    Cosh,
    Tanh,
    Atan2,
    Lt,
    Gt,
    Leq,
    Geq,
    Eq,
    Neq,
    And,
    Or,
    Xor,
    Not,
}

impl Op {
    fn from_tag(tag: &str) -> Option<Op> {
        Some(match tag {
            "plus" => Op::Plus,
            "minus" => Op::Minus,
            "times" => Op::Times,
            "divide" => Op::Divide,
            "quotient" => Op::Quotient,
            "rem" => Op::Rem,
            "power" => Op::Power,
            "root" => Op::Root,
            "abs" => Op::Abs,
            "min" => Op::Min,
            "max" => Op::Max,
            "floor" => Op::Floor,
            "ceiling" => Op::Ceiling,
            "exp" => Op::Exp,
            "ln" => Op::Ln,
            "log" => Op::Log,
            "sin" => Op::Sin,
            "cos" => Op::Cos,
            "tan" => Op::Tan,
            "sec" => Op::Sec,
            "csc" => Op::Csc,
            "cot" => Op::Cot,
            "arcsin" => Op::Arcsin,
            "arccos" => Op::Arccos,
            "arctan" => Op::Arctan,
            "sinh" => Op::Sinh,
            "cosh" => Op::Cosh,
            "tanh" => Op::Tanh,
            "lt" => Op::Lt,
            "gt" => Op::Gt,
            "leq" => Op::Leq,
            "geq" => Op::Geq,
            "eq" => Op::Eq,
            "neq" => Op::Neq,
            "and" => Op::And,
            "or" => Op::Or,
            "xor" => Op::Xor,
            "not" => Op::Not,
            _ => return None,
        })
    }

    /// Allowed argument counts (min, max).
    fn arity(self) -> (usize, usize) {
        use Op::*;
        match self {
            Plus | Times | Min | Max | And | Or | Xor => (1, usize::MAX),
            Minus => (1, 2),
            Divide | Quotient | Rem | Power | Atan2 | Lt | Gt | Leq | Geq | Neq => (2, 2),
            Eq => (2, usize::MAX),
            Root | Log => (1, 1),
            _ => (1, 1),
        }
    }
}

/// A parsed expression; variables are indices into the model's value array.
#[derive(Debug, Clone, PartialEq)]
pub enum Expr {
    Num(f64),
    Var(usize),
    Apply(Op, Vec<Expr>),
    /// `root` with a `degree` / `log` with a `logbase`: (op, qualifier, argument).
    Qualified(Op, Box<Expr>, Box<Expr>),
    Piecewise(Vec<(Expr, Expr)>, Option<Box<Expr>>),
}

fn b(x: bool) -> f64 {
    if x {
        1.0
    } else {
        0.0
    }
}

impl Expr {
    /// Value with every variable read from `vals`.
    pub fn eval(&self, vals: &[f64]) -> f64 {
        match self {
            Expr::Num(v) => *v,
            Expr::Var(i) => vals.get(*i).copied().unwrap_or(f64::NAN),
            Expr::Piecewise(pieces, otherwise) => {
                for (value, cond) in pieces {
                    if cond.eval(vals) != 0.0 {
                        return value.eval(vals);
                    }
                }
                otherwise.as_ref().map_or(f64::NAN, |o| o.eval(vals))
            }
            Expr::Qualified(op, q, x) => {
                let (q, x) = (q.eval(vals), x.eval(vals));
                match op {
                    Op::Root => x.powf(1.0 / q),
                    _ => x.ln() / q.ln(),
                }
            }
            Expr::Apply(op, args) => apply(*op, args, vals),
        }
    }

    /// Every variable index the expression reads.
    pub fn vars(&self, out: &mut Vec<usize>) {
        match self {
            Expr::Num(_) => {}
            Expr::Var(i) => out.push(*i),
            Expr::Apply(_, a) => a.iter().for_each(|e| e.vars(out)),
            Expr::Qualified(_, q, x) => {
                q.vars(out);
                x.vars(out);
            }
            Expr::Piecewise(p, o) => {
                for (v, c) in p {
                    v.vars(out);
                    c.vars(out);
                }
                if let Some(o) = o {
                    o.vars(out);
                }
            }
        }
    }
}

fn apply(op: Op, args: &[Expr], vals: &[f64]) -> f64 {
    let x = |i: usize| args.get(i).map_or(f64::NAN, |e| e.eval(vals));
    let a = x(0);
    match op {
        Op::Plus => args.iter().map(|e| e.eval(vals)).sum(),
        Op::Times => args.iter().map(|e| e.eval(vals)).product(),
        Op::Minus => {
            if args.len() == 1 {
                -a
            } else {
                a - x(1)
            }
        }
        Op::Divide => a / x(1),
        Op::Quotient => (a / x(1)).trunc(),
        Op::Rem => a % x(1),
        Op::Power => a.powf(x(1)),
        Op::Root => a.sqrt(),
        Op::Abs => a.abs(),
        Op::Min => args
            .iter()
            .map(|e| e.eval(vals))
            .fold(f64::INFINITY, f64::min),
        Op::Max => args
            .iter()
            .map(|e| e.eval(vals))
            .fold(f64::NEG_INFINITY, f64::max),
        Op::Floor => a.floor(),
        Op::Ceiling => a.ceil(),
        Op::Exp => a.exp(),
        Op::Ln => a.ln(),
        Op::Log => a.log10(),
        Op::Sin => a.sin(),
        Op::Cos => a.cos(),
        Op::Tan => a.tan(),
        Op::Sec => 1.0 / a.cos(),
        Op::Csc => 1.0 / a.sin(),
        Op::Cot => 1.0 / a.tan(),
        Op::Arcsin => a.asin(),
        Op::Arccos => a.acos(),
        Op::Arctan => a.atan(),
        Op::Sinh => a.sinh(),
        Op::Cosh => a.cosh(),
        Op::Tanh => a.tanh(),
        Op::Atan2 => a.atan2(x(1)),
        Op::Lt => b(a < x(1)),
        Op::Gt => b(a > x(1)),
        Op::Leq => b(a <= x(1)),
        Op::Geq => b(a >= x(1)),
        Op::Neq => b(a != x(1)),
        Op::Eq => b(args.iter().skip(1).all(|e| e.eval(vals) == a)),
        Op::And => b(args.iter().all(|e| e.eval(vals) != 0.0)),
        Op::Or => b(args.iter().any(|e| e.eval(vals) != 0.0)),
        Op::Xor => b(args.iter().filter(|e| e.eval(vals) != 0.0).count() % 2 == 1),
        Op::Not => b(a == 0.0),
    }
}

/// Parses MathML with variable names resolved by `lookup` (varID -> index).
pub struct Parser<'d, 'i, F: Fn(&str) -> Option<usize>> {
    pub doc: &'d Document<'i>,
    pub lookup: F,
}

impl<'d, 'i, F: Fn(&str) -> Option<usize>> Parser<'d, 'i, F> {
    /// A `<math>` element: exactly one expression inside.
    pub fn math(&self, n: Node) -> Result<Expr> {
        xml::stray_text(self.doc, n)?;
        let mut it = xml::elements(n);
        let (Some(e), None) = (it.next(), it.next()) else {
            return Err(err(self.doc, n, "<math> must hold exactly one expression"));
        };
        self.expr(e, 0)
    }

    fn expr(&self, n: Node, depth: usize) -> Result<Expr> {
        if depth > MAX_EXPR_DEPTH {
            return Err(err(
                self.doc,
                n,
                format!("MathML nested deeper than {MAX_EXPR_DEPTH} levels"),
            ));
        }
        match xml::name(n) {
            "cn" => self.cn(n),
            "ci" => {
                let id = xml::text_of(n);
                let id = id.trim();
                (self.lookup)(id)
                    .map(Expr::Var)
                    .ok_or_else(|| err(self.doc, n, format!("undefined variable `{id}`")))
            }
            "pi" => Ok(Expr::Num(std::f64::consts::PI)),
            "exponentiale" => Ok(Expr::Num(std::f64::consts::E)),
            "true" => Ok(Expr::Num(1.0)),
            "false" => Ok(Expr::Num(0.0)),
            "piecewise" => self.piecewise(n, depth),
            "apply" => self.apply(n, depth),
            other => Err(err(
                self.doc,
                n,
                format!("unsupported MathML element `{other}`"),
            )),
        }
    }

    fn cn(&self, n: Node) -> Result<Expr> {
        let ty = n.attribute("type").map(str::trim).unwrap_or("real");
        match ty {
            "real" | "integer" | "double" => {
                let t = xml::text_of(n);
                xml::number(self.doc, n, "MathML <cn>", &t).map(Expr::Num)
            }
            "e-notation" => {
                // <cn type="e-notation">1.5<sep/>3</cn> = 1.5e3
                let texts: Vec<&str> = n
                    .children()
                    .filter(|c| c.is_text())
                    .filter_map(|c| c.text())
                    .collect();
                let has_sep = xml::elements(n).any(|c| xml::name(c) == "sep");
                if texts.len() != 2 || !has_sep {
                    return Err(err(
                        self.doc,
                        n,
                        "e-notation <cn> needs mantissa <sep/> exponent",
                    ));
                }
                let m = xml::number(self.doc, n, "mantissa", texts[0])?;
                let e = xml::number(self.doc, n, "exponent", texts[1])?;
                Ok(Expr::Num(m * 10f64.powf(e)))
            }
            other => Err(err(
                self.doc,
                n,
                format!("unsupported <cn type=\"{other}\"> (real, integer, e-notation)"),
            )),
        }
    }

    fn piecewise(&self, n: Node, depth: usize) -> Result<Expr> {
        xml::stray_text(self.doc, n)?;
        let mut pieces = Vec::new();
        let mut otherwise = None;
        for c in xml::elements(n) {
            match xml::name(c) {
                "piece" => {
                    let parts: Vec<Node> = xml::elements(c).collect();
                    let [v, cond] = parts.as_slice() else {
                        return Err(err(self.doc, c, "<piece> needs a value and a condition"));
                    };
                    pieces.push((self.expr(*v, depth + 1)?, self.expr(*cond, depth + 1)?));
                }
                "otherwise" if otherwise.is_none() => {
                    let parts: Vec<Node> = xml::elements(c).collect();
                    let [v] = parts.as_slice() else {
                        return Err(err(self.doc, c, "<otherwise> needs one value"));
                    };
                    otherwise = Some(Box::new(self.expr(*v, depth + 1)?));
                }
                other => {
                    return Err(err(
                        self.doc,
                        c,
                        format!("unexpected `{other}` in <piecewise>"),
                    ))
                }
            }
        }
        if pieces.is_empty() && otherwise.is_none() {
            return Err(err(self.doc, n, "empty <piecewise>"));
        }
        Ok(Expr::Piecewise(pieces, otherwise))
    }

    fn apply(&self, n: Node, depth: usize) -> Result<Expr> {
        xml::stray_text(self.doc, n)?;
        let children: Vec<Node> = xml::elements(n).collect();
        let Some((head, rest)) = children.split_first() else {
            return Err(err(self.doc, n, "empty <apply>"));
        };
        let tag = xml::name(*head);
        if tag == "piecewise" && rest.is_empty() {
            // the F-16 file writes <apply><piecewise>...</piecewise></apply>
            return self.piecewise(*head, depth + 1);
        }
        let op = if tag == "csymbol" {
            let url = head.attribute("definitionURL").unwrap_or("");
            let text = xml::text_of(*head);
            if url.trim_end().ends_with("#atan2") || text.trim() == "atan2" {
                Op::Atan2
            } else {
                return Err(err(
                    self.doc,
                    *head,
                    format!(
                        "unsupported csymbol `{}` (definitionURL `{url}`); only atan2",
                        text.trim()
                    ),
                ));
            }
        } else {
            Op::from_tag(tag).ok_or_else(|| {
                err(
                    self.doc,
                    *head,
                    format!("unsupported MathML operator `{tag}`"),
                )
            })?
        };
        // qualifiers: <degree> of root, <logbase> of log
        let mut qualifier = None;
        let mut args = Vec::new();
        for c in rest {
            match (op, xml::name(*c)) {
                (Op::Root, "degree") | (Op::Log, "logbase") if qualifier.is_none() => {
                    let inner: Vec<Node> = xml::elements(*c).collect();
                    let [q] = inner.as_slice() else {
                        return Err(err(self.doc, *c, "needs one expression"));
                    };
                    qualifier = Some(self.expr(*q, depth + 1)?);
                }
                _ => args.push(self.expr(*c, depth + 1)?),
            }
        }
        let (lo, hi) = op.arity();
        if args.len() < lo || args.len() > hi {
            return Err(Error::Xml {
                file_kind: xml::KIND,
                element: tag.to_string(),
                line: xml::line(self.doc, *head),
                message: format!("`{tag}` takes {lo}..{hi} arguments, {} given", args.len()),
            });
        }
        match qualifier {
            Some(q) => {
                let x = args.pop().unwrap_or(Expr::Num(f64::NAN));
                Ok(Expr::Qualified(op, Box::new(q), Box::new(x)))
            }
            None => Ok(Expr::Apply(op, args)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(src: &str, vals: &[f64]) -> f64 {
        let text = format!("<math>{src}</math>");
        let doc = Document::parse(&text).unwrap();
        let p = Parser {
            doc: &doc,
            lookup: |s: &str| match s {
                "x" => Some(0),
                "y" => Some(1),
                _ => None,
            },
        };
        p.math(doc.root_element()).unwrap().eval(vals)
    }

    #[test]
    fn operators_follow_mathml() {
        let v = [-7.0, 2.0];
        assert_eq!(
            eval("<apply><quotient/><ci>x</ci><ci>y</ci></apply>", &v),
            -3.0
        );
        assert_eq!(eval("<apply><rem/><ci>x</ci><ci>y</ci></apply>", &v), -1.0);
        assert_eq!(eval("<apply><minus/><ci>x</ci></apply>", &v), 7.0);
        assert_eq!(
            eval("<apply><max/><ci>x</ci><ci>y</ci><cn>1</cn></apply>", &v),
            2.0
        );
        assert_eq!(eval("<cn type=\"e-notation\">1.5<sep/>2</cn>", &v), 150.0);
        let at = eval(
            "<apply><csymbol definitionURL=\"http://daveml.org/function_spaces.html#atan2\">atan2</csymbol><cn>1</cn><cn>-1</cn></apply>",
            &v,
        );
        assert!((at - 0.75 * std::f64::consts::PI).abs() < 1e-15);
        let pw = "<piecewise><piece><cn>1</cn><apply><lt/><ci>x</ci><cn>0</cn></apply></piece><otherwise><cn>2</cn></otherwise></piecewise>";
        assert_eq!(eval(pw, &v), 1.0);
        assert_eq!(eval(&format!("<apply>{pw}</apply>"), &[3.0, 0.0]), 2.0);
        assert_eq!(
            eval(
                "<apply><root/><degree><cn>3</cn></degree><cn>27</cn></apply>",
                &v
            ),
            3.0000000000000004_f64.min(27f64.powf(1.0 / 3.0))
        );
    }

    #[test]
    fn unknown_names_are_refused() {
        let doc = Document::parse("<math><apply><frobnicate/><cn>1</cn></apply></math>").unwrap();
        let p = Parser {
            doc: &doc,
            lookup: |_: &str| None,
        };
        let e = p.math(doc.root_element()).unwrap_err();
        assert_eq!(e.kind(), "XmlError");
        assert!(e.to_string().contains("frobnicate"), "{e}");
    }
}
