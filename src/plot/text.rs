//! Text drawn by this module rather than plotters: xml escaping, width estimates, fitting.

use super::*;

/// Escape text for SVG character data and attribute values.
pub(super) fn xml_escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '&' => out.push_str("&amp;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c if (c as u32) < 0x20 && c != '\t' => out.push(' '),
            c => out.push(c),
        }
    }
    out
}

/// Text drawn by this module (not by plotters: on wasm32 plotters measures
/// text through the DOM with inline styles, which traps outside a page and
/// breaks under a strict CSP). Widths are estimated; anchors do the aligning.
pub(super) struct TextItem {
    pub(super) x: i32,
    pub(super) y: i32,
    pub(super) text: String,
    pub(super) size: u32,
    pub(super) anchor: &'static str,
    pub(super) colour: RGBColor,
    pub(super) bold: bool,
    pub(super) rotate: bool,
    pub(super) halo: bool,
}

impl TextItem {
    pub(super) fn new(x: i32, y: i32, text: &str, size: u32, anchor: &'static str) -> Self {
        TextItem {
            x,
            y,
            text: text.to_string(),
            size,
            anchor,
            colour: RGBColor(0x22, 0x22, 0x22),
            bold: false,
            rotate: false,
            halo: false,
        }
    }

    pub(super) fn svg(&self) -> String {
        let mut s = format!(
            "<text x=\"{}\" y=\"{}\" font-family=\"sans-serif\" font-size=\"{}\" text-anchor=\"{}\" fill=\"{}\"",
            self.x,
            self.y,
            self.size,
            self.anchor,
            shape::hex(self.colour)
        );
        if self.bold {
            s.push_str(" font-weight=\"bold\"");
        }
        if self.rotate {
            s.push_str(&format!(
                " transform=\"rotate(-90, {}, {})\"",
                self.x, self.y
            ));
        }
        if self.halo {
            s.push_str(" stroke=\"#FFFFFF\" stroke-width=\"3\" paint-order=\"stroke\"");
        }
        s.push('>');
        s.push_str(&xml_escape(&self.text));
        s.push_str("</text>\n");
        s
    }
}

/// Rough width of `text` at `size` px in a sans-serif font.
pub(super) fn text_width(text: &str, size: u32) -> i32 {
    (text.chars().count() as f64 * size as f64 * 0.56).ceil() as i32
}

/// `text`, shortened with an ellipsis to about `max_w` px at `size`.
pub(super) fn fit(text: &str, size: u32, max_w: i32) -> String {
    if text_width(text, size) <= max_w {
        return text.to_string();
    }
    let keep = ((max_w as f64 / (size as f64 * 0.56)).floor() as usize).saturating_sub(1);
    let mut s: String = text.chars().take(keep).collect();
    s.push('\u{2026}');
    s
}
