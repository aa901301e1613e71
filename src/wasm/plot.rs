//! Plots: `PlotSpec` objects in, SVG strings (and the plot frame) out.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::{check_array_keys, check_keys, from_js, js_error, to_js};
use crate::plot::{line_plot, Frame, PlotSpec};

fn decode(spec: JsValue) -> Result<PlotSpec, JsValue> {
    check_keys(
        &spec,
        "plot",
        &[
            "title",
            "x_label",
            "y_label",
            "width",
            "height",
            "series",
            "ref_lines",
            "x_range",
            "y_range",
            "cells",
            "shade_names",
        ],
    )?;
    check_array_keys(
        &spec,
        "plot",
        "series",
        &["name", "points", "style", "colour", "label"],
    )?;
    check_array_keys(&spec, "plot", "ref_lines", &["y", "label"])?;
    check_array_keys(&spec, "plot", "cells", &["x", "y", "w", "h", "shade"])?;
    check_array_keys(&spec, "plot", "shade_names", &["shade", "name"])?;
    from_js("plot", spec)
}

/// Draw a line plot (a `PlotSpec` object: title, x_label, y_label, width,
/// height, series [{name, points: [[x, y], ...], style, colour, label}],
/// ref_lines [{y, label}], x_range, y_range, cells [{x, y, w, h, shade}],
/// shade_names [{shade, name}]) as an SVG string.
#[wasm_bindgen(js_name = plotSvg)]
pub fn plot_svg(spec: JsValue) -> Result<String, JsValue> {
    let spec = decode(spec)?;
    line_plot(&spec)
        .map(|(svg, _)| svg)
        .map_err(|e| js_error(&e))
}

#[derive(Serialize)]
struct Drawn {
    svg: String,
    frame: Frame,
}

/// `plotSvg` plus the plot frame: `{ svg, frame: { width, height, left,
/// right, top, bottom, x_min, x_max, y_min, y_max } }` (pixels of the plot
/// area and the data range it shows), for mapping the pointer to data.
#[wasm_bindgen(js_name = plot)]
pub fn plot(spec: JsValue) -> Result<JsValue, JsValue> {
    let spec = decode(spec)?;
    let (svg, frame) = line_plot(&spec).map_err(|e| js_error(&e))?;
    to_js(&Drawn { svg, frame })
}
