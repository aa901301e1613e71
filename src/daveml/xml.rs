//! The XML layer of the DAVE-ML reader: bounded parsing with roxmltree and
//! small helpers that turn every problem into an [`Error::Xml`] naming the
//! element and its line.

use crate::{Error, Result};
use roxmltree::{Document, Node, ParsingOptions};

/// Largest file the reader accepts (bytes).
pub const MAX_TEXT_BYTES: usize = 32 << 20;
/// Most XML nodes (elements, text, comments) in one file.
pub const MAX_NODES: u32 = 2_000_000;
/// Deepest element nesting the reader accepts.
pub const MAX_DEPTH: usize = 128;

pub const KIND: &str = "DAVE-ML";

/// Parse with the DTD's internal subset allowed (DAVE-ML files start with a
/// DOCTYPE) but nothing fetched: roxmltree never loads external entities, and
/// its loop detector bounds entity expansion (depth 10, 255 references per
/// reference: a "billion laughs" file is an error).
pub fn parse(text: &str) -> Result<Document<'_>> {
    if text.len() > MAX_TEXT_BYTES {
        return Err(Error::LimitExceeded {
            what: "DAVE-ML file size (bytes)",
            limit: MAX_TEXT_BYTES,
            requested: text.len(),
        });
    }
    let opt = ParsingOptions {
        allow_dtd: true,
        nodes_limit: MAX_NODES,
        ..ParsingOptions::default()
    };
    let doc = Document::parse_with_options(text, opt).map_err(|e| {
        let pos = e.pos();
        Error::Xml {
            file_kind: KIND,
            element: String::new(),
            line: pos.row as usize,
            message: format!("not well-formed XML: {e}"),
        }
    })?;
    check_depth(&doc)?;
    Ok(doc)
}

/// Nesting depth, computed without recursion (roxmltree itself parses iteratively).
fn check_depth(doc: &Document) -> Result<()> {
    for n in doc.descendants() {
        if !n.is_element() {
            continue;
        }
        // ancestors() walks parent links: O(depth), and it stops at the first excess.
        if n.ancestors().nth(MAX_DEPTH).is_some() {
            return Err(err(
                doc,
                n,
                format!("elements nested deeper than {MAX_DEPTH} levels"),
            ));
        }
    }
    Ok(())
}

/// 1-based line of a node.
pub fn line(doc: &Document, n: Node) -> usize {
    doc.text_pos_at(n.range().start).row as usize
}

/// An [`Error::Xml`] at node `n`.
pub fn err(doc: &Document, n: Node, message: impl Into<String>) -> Error {
    Error::Xml {
        file_kind: KIND,
        element: n.tag_name().name().to_string(),
        line: line(doc, n),
        message: message.into(),
    }
}

/// Local name of an element (namespaces are accepted but not required:
/// rev 400 of the F-16 declares none, Mod J declares DAVE-ML's and MathML's).
pub fn name<'a>(n: Node<'a, '_>) -> &'a str {
    n.tag_name().name()
}

/// Child elements (text and comments skipped).
pub fn elements<'a, 'i>(n: Node<'a, 'i>) -> impl Iterator<Item = Node<'a, 'i>> {
    n.children().filter(|c| c.is_element())
}

/// Non-blank text directly inside an element that should only hold elements.
pub fn stray_text(doc: &Document, n: Node) -> Result<()> {
    for c in n.children() {
        if c.is_text() && c.text().is_some_and(|t| !t.trim().is_empty()) {
            return Err(err(doc, n, "unexpected text inside this element"));
        }
    }
    Ok(())
}

/// A required attribute, trimmed.
pub fn req_attr<'a>(doc: &Document, n: Node<'a, '_>, attr: &str) -> Result<&'a str> {
    n.attribute(attr)
        .map(str::trim)
        .ok_or_else(|| err(doc, n, format!("missing attribute `{attr}`")))
}

/// All text inside an element (comments skipped), concatenated.
pub fn text_of(n: Node) -> String {
    let mut s = String::new();
    for d in n.descendants() {
        if d.is_text() {
            if let Some(t) = d.text() {
                s.push_str(t);
            }
        }
    }
    s
}

/// One finite number.
pub fn number(doc: &Document, n: Node, what: &str, s: &str) -> Result<f64> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(err(
            doc,
            n,
            format!("{what}: `{}` is not a finite number", s.trim()),
        )),
    }
}

/// An optional numeric attribute.
pub fn num_attr(doc: &Document, n: Node, attr: &str) -> Result<Option<f64>> {
    match n.attribute(attr) {
        None => Ok(None),
        Some(s) => number(doc, n, &format!("attribute `{attr}`"), s).map(Some),
    }
}

/// A list of numbers separated by commas and/or white space (`bpVals`, `dataTable`).
pub fn number_list(doc: &Document, n: Node, limit: usize) -> Result<Vec<f64>> {
    let t = text_of(n);
    let mut out = Vec::new();
    for tok in t.split(|c: char| c == ',' || c.is_whitespace()) {
        if tok.is_empty() {
            continue;
        }
        if out.len() >= limit {
            return Err(Error::LimitExceeded {
                what: "numbers in one DAVE-ML table",
                limit,
                requested: out.len() + 1,
            });
        }
        out.push(number(doc, n, "table value", tok)?);
    }
    Ok(out)
}

/// Documentation elements: read by people, not by the model. They may hold
/// anything (prose, references, authors); the reader accepts them without
/// looking inside.
pub fn is_documentation(tag: &str) -> bool {
    matches!(
        tag,
        "description"
            | "provenance"
            | "fileHeader"
            | "reference"
            | "documentRef"
            | "modificationRef"
            | "modificationRecord"
            | "author"
            | "address"
            | "contactInfo"
            | "creationDate"
            | "fileCreationDate"
            | "functionCreationDate"
            | "fileVersion"
            | "extraDocRef"
            | "extraDocRefs"
            | "isStdAIAA"
    )
}
