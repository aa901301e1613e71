//! XML plumbing of the JSBSim reader: parsing with limits, errors that name
//! the element and its line, numbers, and JSBSim's unit conversions.

use crate::{Error, Result};
use roxmltree::{Document, Node, ParsingOptions};

/// Largest XML text accepted (bytes). The biggest aircraft file of the
/// jsbsim 1.3.3 package is well under 1 MB.
pub const MAX_TEXT_BYTES: usize = 16 << 20;
/// Most XML nodes (elements, texts, comments) in one document.
pub const MAX_NODES: u32 = 2_000_000;
/// Deepest element nesting accepted (the package's files nest about 12 deep).
pub const MAX_DEPTH: usize = 64;

/// Parse `text` with DTDs refused and the node count bounded, then check the
/// nesting depth (iteratively, so a hostile depth cannot overflow a stack).
pub fn parse_document<'a>(text: &'a str, file: &str) -> Result<Document<'a>> {
    if text.len() > MAX_TEXT_BYTES {
        return Err(Error::LimitExceeded {
            what: "JSBSim XML text (bytes)",
            limit: MAX_TEXT_BYTES,
            requested: text.len(),
        });
    }
    let opts = ParsingOptions {
        allow_dtd: false,
        nodes_limit: MAX_NODES,
        entity_resolver: None,
    };
    let doc = Document::parse_with_options(text, opts).map_err(|e| {
        let pos = e.pos();
        let mut message = e.to_string();
        if matches!(e, roxmltree::Error::DtdDetected) {
            message = "DTDs and entity declarations are not accepted in JSBSim files".into();
        }
        Error::Xml {
            file_kind: "JSBSim",
            element: file.to_string(),
            line: pos.row as usize,
            message,
        }
    })?;
    // Depth check without recursion: a stack of (node, depth).
    let mut stack = vec![(doc.root_element(), 1usize)];
    while let Some((node, depth)) = stack.pop() {
        if depth > MAX_DEPTH {
            return Err(err_at(
                &node,
                format!("elements nest deeper than {MAX_DEPTH} levels"),
            ));
        }
        stack.extend(
            node.children()
                .filter(|c| c.is_element())
                .map(|c| (c, depth + 1)),
        );
    }
    Ok(doc)
}

/// 1-based line of a node.
pub fn line_of(node: &Node) -> usize {
    node.document().text_pos_at(node.range().start).row as usize
}

/// An [`Error::Xml`] at `node`.
pub fn err_at(node: &Node, message: impl Into<String>) -> Error {
    Error::Xml {
        file_kind: "JSBSim",
        element: node.tag_name().name().to_string(),
        line: line_of(node),
        message: message.into(),
    }
}

/// Child elements (skipping text and comments).
pub fn elements<'a, 'i>(node: Node<'a, 'i>) -> impl Iterator<Item = Node<'a, 'i>> {
    node.children().filter(|c| c.is_element())
}

/// The first child element named `name`.
pub fn child<'a, 'i>(node: Node<'a, 'i>, name: &str) -> Option<Node<'a, 'i>> {
    elements(node).find(|c| c.tag_name().name() == name)
}

/// All text directly inside `node` (comments between text pieces skipped).
pub fn text_of(node: &Node) -> String {
    let mut s = String::new();
    for c in node.children() {
        if c.is_text() {
            s.push_str(c.text().unwrap_or(""));
        }
    }
    s
}

/// One number written as JSBSim does (C `atof` syntax, no trailing junk).
pub fn number(node: &Node, token: &str) -> Result<f64> {
    let t = token.trim();
    let v: f64 = t
        .parse()
        .map_err(|_| err_at(node, format!("`{t}` is not a number")))?;
    if !v.is_finite() {
        return Err(err_at(node, format!("`{t}` is not a finite number")));
    }
    Ok(v)
}

/// The element's text as one number.
pub fn number_of(node: &Node) -> Result<f64> {
    number(node, &text_of(node))
}

/// Quantities whose units the reader converts, with JSBSim's factors
/// (`FGJSBBase`/`FGXMLElement`: 1 m = 3.2808399 ft, 1 lb = 0.45359237 kg,
/// 1 slug ft^2 = 1.35594 kg m^2).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// feet
    Length,
    /// inches (locations)
    Location,
    /// square feet
    Area,
    /// pounds
    Weight,
    /// slug ft^2
    Inertia,
    /// radians
    Angle,
}

const M_TO_FT: f64 = 3.2808399;

/// Factor from `unit` to the reader's unit of `q`; the default unit of each
/// quantity (no `unit` attribute) is the one JSBSim assumes.
pub fn unit_factor(node: &Node, q: Quantity) -> Result<f64> {
    let unit = node.attribute("unit").map(str::trim).unwrap_or("");
    let f = match (q, unit) {
        (Quantity::Length, "" | "FT") => Some(1.0),
        (Quantity::Length, "IN") => Some(1.0 / 12.0),
        (Quantity::Length, "M") => Some(M_TO_FT),
        (Quantity::Length, "KM") => Some(1000.0 * M_TO_FT),
        (Quantity::Location, "" | "IN") => Some(1.0),
        (Quantity::Location, "FT") => Some(12.0),
        (Quantity::Location, "M") => Some(M_TO_FT * 12.0),
        (Quantity::Area, "" | "FT2") => Some(1.0),
        (Quantity::Area, "M2") => Some(M_TO_FT * M_TO_FT),
        (Quantity::Area, "IN2") => Some(1.0 / 144.0),
        (Quantity::Weight, "" | "LBS") => Some(1.0),
        (Quantity::Weight, "KG") => Some(1.0 / 0.45359237),
        (Quantity::Weight, "SLUG") => Some(14.59390 / 0.45359237),
        (Quantity::Inertia, "" | "SLUG*FT2") => Some(1.0),
        (Quantity::Inertia, "KG*M2") => Some(1.0 / 1.35594),
        (Quantity::Angle, "" | "RAD") => Some(1.0),
        (Quantity::Angle, "DEG") => Some(std::f64::consts::PI / 180.0),
        _ => None,
    };
    f.ok_or_else(|| {
        err_at(
            node,
            format!("unit `{unit}` is not understood here ({q:?})"),
        )
    })
}

/// The element's number converted to the reader's unit of `q`.
pub fn value_in(node: &Node, q: Quantity) -> Result<f64> {
    Ok(number_of(node)? * unit_factor(node, q)?)
}

/// The child's number in the reader's unit, if the child exists.
pub fn child_value(node: Node, name: &str, q: Quantity) -> Result<Option<f64>> {
    match child(node, name) {
        Some(c) => Ok(Some(value_in(&c, q)?)),
        None => Ok(None),
    }
}

/// A `<location>` element (x, y, z in inches; absent coordinates are 0).
pub fn location(node: Node) -> Result<[f64; 3]> {
    let f = unit_factor(&node, Quantity::Location)?;
    let mut out = [0.0; 3];
    for (i, axis) in ["x", "y", "z"].iter().enumerate() {
        if let Some(c) = child(node, axis) {
            out[i] = number_of(&c)? * f;
        }
    }
    Ok(out)
}
