//! Plots: `PlotSpec` objects in, SVG strings (and the plot frame) out.

use js_sys::{Array, Float64Array, Object, Reflect};
use serde::Serialize;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use super::{check_array_keys, check_keys, from_js, js_error, to_js};
use crate::plot::{line_plot, Frame, PlotSpec};
use crate::Error;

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
        &["name", "points", "style", "colour", "label", "marker"],
    )?;
    check_array_keys(&spec, "plot", "ref_lines", &["y", "label"])?;
    check_array_keys(&spec, "plot", "cells", &["x", "y", "w", "h", "shade"])?;
    check_array_keys(&spec, "plot", "shade_names", &["shade", "name"])?;
    let (rest, typed) = take_typed_points(&spec)?;
    let mut decoded: PlotSpec = from_js("plot", rest)?;
    for (s, pts) in decoded.series.iter_mut().zip(typed) {
        if let Some(pts) = pts {
            s.points = pts;
        }
    }
    Ok(decoded)
}

type Points = Vec<(f64, f64)>;

/// Series whose `points` are a Float64Array of x, y pairs: their points,
/// read with one copy each, and the spec with those arrays left empty for
/// serde, which reads an array of `[x, y]` arrays one JS call per number
/// (most of a live branch diagram's plot calls went into that).
fn take_typed_points(spec: &JsValue) -> Result<(JsValue, Vec<Option<Points>>), JsValue> {
    let key = |k: &str| JsValue::from_str(k);
    let series = Reflect::get(spec, &key("series")).unwrap_or(JsValue::UNDEFINED);
    if !Array::is_array(&series) {
        return Ok((spec.clone(), Vec::new()));
    }
    let copies = Array::new();
    let mut typed = Vec::new();
    for (i, s) in Array::from(&series).iter().enumerate() {
        let points = Reflect::get(&s, &key("points")).unwrap_or(JsValue::UNDEFINED);
        let Some(xy) = points.dyn_ref::<Float64Array>() else {
            typed.push(None);
            copies.push(&s);
            continue;
        };
        let flat = xy.to_vec();
        if flat.len() % 2 != 0 {
            return Err(js_error(&Error::option(
                format!("plot.series[{i}].points"),
                format!(
                    "a Float64Array of x, y pairs needs an even length, not {}",
                    flat.len()
                ),
            )));
        }
        typed.push(Some(flat.chunks_exact(2).map(|c| (c[0], c[1])).collect()));
        let copy = Object::assign(&Object::new(), s.unchecked_ref());
        Reflect::set(&copy, &key("points"), &Array::new())?;
        copies.push(&copy);
    }
    if typed.iter().all(Option::is_none) {
        return Ok((spec.clone(), typed));
    }
    let rest = Object::assign(&Object::new(), spec.unchecked_ref());
    Reflect::set(&rest, &key("series"), &copies)?;
    Ok((rest.into(), typed))
}

/// Draw a line plot (a `PlotSpec` object: title, x_label, y_label, width,
/// height, series [{name, points: [[x, y], ...] or a Float64Array
/// [x0, y0, x1, y1, ...], style, colour, label, marker ("filled" or "open")}],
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
