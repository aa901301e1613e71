use super::*;

fn spec() -> PlotSpec {
    let mut s = PlotSpec::new("Roll rate vs aileron", "aileron (deg)", "p (deg/s)");
    s.series.push(Series {
        name: "stable branch".into(),
        points: (0..20).map(|i| (i as f64, (i as f64).sin())).collect(),
        style: LineStyle::Solid,
        colour: None,
        label: Some("C1".into()),
        marker: None,
    });
    s.series.push(Series {
        name: "unstable branch".into(),
        points: vec![
            (0.0, 2.0),
            (5.0, 3.0),
            (f64::NAN, f64::NAN),
            (8.0, 1.0),
            (12.0, -1.0),
        ],
        style: LineStyle::Dashed,
        colour: Some(1),
        label: None,
        marker: None,
    });
    s.series.push(Series {
        name: "dotted".into(),
        points: vec![(0.0, -2.0), (19.0, -2.5)],
        style: LineStyle::Dotted,
        colour: None,
        label: None,
        marker: None,
    });
    s.ref_lines.push(RefLine {
        y: 0.0,
        label: Some("zero".into()),
    });
    s
}

#[test]
fn svg_contains_title_labels_and_series() {
    let svg = line_plot_svg(&spec()).expect("plot");
    assert!(svg.starts_with("<svg"), "{}", &svg[..svg.len().min(80)]);
    for text in [
        "Roll rate vs aileron",
        "aileron (deg)",
        "p (deg/s)",
        "stable branch",
        "unstable branch",
        "dotted",
        "zero",
        ">C1</text>",
    ] {
        assert!(svg.contains(text), "missing {text:?}");
    }
    assert!(svg.contains("#0072B2"), "palette colour of series 0");
    assert!(svg.contains("#D55E00"), "palette colour of series 1");
    // Dotted series are one line of round dots.
    assert!(svg.contains("stroke-linecap=\"round\" stroke-dasharray=\"0 6\""));
    assert!(!svg.contains("<circle"));
    // The curve label is in its series' colour; all text is in the text layer.
    let label = svg
        .lines()
        .find(|l| l.ends_with(">C1</text>"))
        .expect("label");
    assert!(label.contains("fill=\"#0072B2\""), "{label}");
    let layer = svg.find("<g class=\"text\">").expect("text layer");
    assert!(!svg[..layer].contains("<text"), "plotters drew text itself");
    assert!(svg.trim_end().ends_with("</svg>"));
    // Tick labels of the x axis (0..19 with a 4 % margin).
    for t in [">0</text>", ">5</text>", ">10</text>", ">15</text>"] {
        assert!(svg.contains(t), "missing tick {t}");
    }
}

#[test]
fn long_titles_are_shortened_and_legend_avoids_data() {
    let mut s = PlotSpec::new(&"very long title ".repeat(20), "x", "y");
    s.width = 300;
    s.legend = LegendPlace::Inside;
    s.series.push(Series {
        name: "upper right data".into(),
        points: (0..=40).map(|i| (10.0 + i as f64 * 0.25, 10.0)).collect(),
        style: LineStyle::Solid,
        colour: None,
        label: None,
        marker: None,
    });
    s.series.push(Series {
        name: String::new(),
        points: vec![(0.0, 0.0)],
        style: LineStyle::Solid,
        colour: None,
        label: None,
        marker: None,
    });
    let svg = line_plot_svg(&s).expect("plot");
    assert!(svg.contains('\u{2026}'), "title shortened");
    let legend = svg
        .lines()
        .find(|l| l.ends_with(">upper right data</text>"))
        .expect("legend text");
    // Data fill the top and the bottom-left corner: the legend goes bottom right.
    let y: i32 = legend
        .split(" y=\"")
        .nth(1)
        .and_then(|r| r.split('"').next())
        .and_then(|v| v.parse().ok())
        .expect("y");
    assert!(y > 250, "{legend}");
}

#[test]
fn ticks_are_nice() {
    let (t, step) = nice_ticks(-0.3, 10.2, 5);
    assert_eq!(step, 2.0);
    assert_eq!(t, vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0]);
    let (t, step) = nice_ticks(0.0, 1.0, 4);
    assert_eq!(step, 0.25);
    assert_eq!(tick_label(t[1], step), "0.25");
    assert_eq!(tick_label(-0.0000001, 0.5), "-0.0");
    assert_eq!(tick_label(3.0, 1.0), "3");
    assert_eq!(tick_label(2.5e7, 1e7), "2.50e7");
    assert!(nice_ticks(1.0, 1.0, 5).0.is_empty());
    assert!(nice_ticks(f64::NAN, 1.0, 5).0.is_empty());
    let (t, _) = nice_ticks(-1e15, 1e15, 10);
    assert!(t.len() <= 44);
}

#[test]
fn curves_are_clipped_to_fixed_ranges() {
    let xr = (0.0, 1.0);
    let yr = (0.0, 1.0);
    assert_eq!(
        clip_segment((-1.0, 0.5), (2.0, 0.5), xr, yr),
        Some(((0.0, 0.5), (1.0, 0.5)))
    );
    assert_eq!(clip_segment((-1.0, 2.0), (-0.5, 3.0), xr, yr), None);
    let p = clip_piece(&[(0.5, 0.5), (0.5, 2.0), (0.6, 2.0), (0.6, 0.5)], xr, yr);
    assert_eq!(
        p,
        vec![vec![(0.5, 0.5), (0.5, 1.0)], vec![(0.6, 1.0), (0.6, 0.5)]]
    );
}

#[test]
fn user_text_is_escaped() {
    let mut s = PlotSpec::new("<script>alert(1)</script>", "a & b", "\"q\"");
    s.series.push(Series {
        name: "<img src=x>".into(),
        points: vec![(0.0, 0.0), (1.0, 1.0)],
        style: LineStyle::Solid,
        colour: None,
        label: Some("</text>".into()),
        marker: None,
    });
    let svg = line_plot_svg(&s).expect("plot");
    assert!(!svg.contains("<script") && !svg.contains("<img") && !svg.contains("</text></text>"));
    assert!(svg.contains("&lt;script&gt;") && svg.contains("a &amp; b"));
}

#[test]
fn line_styles_differ() {
    let mut s = PlotSpec::new("t", "x", "y");
    let pts: Vec<(f64, f64)> = (0..50).map(|i| (i as f64, i as f64)).collect();
    let mut out = Vec::new();
    for style in [LineStyle::Solid, LineStyle::Dashed, LineStyle::Dotted] {
        s.series = vec![Series {
            name: String::new(),
            points: pts.clone(),
            style,
            colour: None,
            label: None,
            marker: None,
        }];
        let svg = line_plot_svg(&s).expect("plot");
        out.push((
            svg.matches("stroke=\"#0072B2\"").count(),
            svg.matches("stroke-dasharray=\"8 5\"").count(),
            svg.matches("stroke-dasharray=\"0 6\"").count(),
        ));
    }
    // Each style is one polyline, with its own dash pattern.
    assert_eq!(out, [(1, 0, 0), (1, 1, 0), (1, 0, 1)]);
}

#[test]
fn degenerate_input_does_not_panic() {
    let mut s = PlotSpec::new("", "", "");
    assert!(line_plot_svg(&s).is_ok());
    s.series.push(Series {
        name: "nan".into(),
        points: vec![
            (f64::NAN, 1.0),
            (f64::INFINITY, f64::NEG_INFINITY),
            (1.0, 1.0),
        ],
        style: LineStyle::Dotted,
        colour: Some(usize::MAX),
        label: Some("x".into()),
        marker: None,
    });
    s.ref_lines.push(RefLine {
        y: f64::NAN,
        label: None,
    });
    assert!(line_plot_svg(&s).is_ok());
    s.series[0].points = vec![(1e308, -1e308), (-1e308, 1e308), (0.0, 1.0)];
    assert!(line_plot_svg(&s).is_ok());
    s.series[0].points = vec![(1e14, -1e14), (-1e14, 1e14)];
    assert!(line_plot_svg(&s).is_ok());
    s.series[0].points = vec![(1.0, 1e-300), (1.0 + 1e-15, 2e-300)];
    assert!(line_plot_svg(&s).is_ok());
    s.series[0].points = vec![(5e14, 3.0), (5e14 + 1.0, 3.0)];
    assert!(line_plot_svg(&s).is_ok());
}

#[test]
fn bad_sizes_and_ranges_are_errors() {
    let mut s = PlotSpec::new("t", "x", "y");
    s.width = 10;
    assert_eq!(
        line_plot_svg(&s).map_err(|e| e.kind()),
        Err("InvalidOption")
    );
    s.width = 600;
    s.x_range = Some((1.0, 1.0));
    assert_eq!(
        line_plot_svg(&s).map_err(|e| e.kind()),
        Err("InvalidOption")
    );
    s.x_range = None;
    s.series = (0..=MAX_SERIES)
        .map(|_| Series {
            name: String::new(),
            points: vec![],
            style: LineStyle::Solid,
            colour: None,
            label: None,
            marker: None,
        })
        .collect();
    assert_eq!(
        line_plot_svg(&s).map_err(|e| e.kind()),
        Err("LimitExceeded")
    );
}

#[test]
fn spec_deserialises_from_json() {
    let s: PlotSpec = serde_json::from_str(
        r#"{"title":"t","x_label":"x (s)","y_label":"y","series":[{"name":"a","points":[[0,1],[1,2]],"style":"dashed"}],"ref_lines":[{"y":0}]}"#,
    )
    .expect("json");
    assert_eq!(s.width, 640);
    assert_eq!(s.series[0].style, LineStyle::Dashed);
}

#[test]
fn frame_maps_data_to_pixels_and_cells_are_filled() {
    let mut s = PlotSpec::new("map", "da (deg)", "de (deg)");
    s.x_range = Some((0.0, 10.0));
    s.y_range = Some((-5.0, 5.0));
    s.cells.push(Cell {
        x: 2.0,
        y: 0.0,
        w: 1.0,
        h: 1.0,
        shade: 1,
    });
    s.shade_names.push(ShadeName {
        shade: 1,
        name: "basic exists".into(),
    });
    let (svg, f) = line_plot(&s).expect("plot");
    assert!(f.left < f.right && f.top < f.bottom, "{f:?}");
    assert_eq!((f.x_min, f.x_max, f.y_min, f.y_max), (0.0, 10.0, -5.0, 5.0));
    assert!(f.right <= s.width as i32 && f.bottom <= s.height as i32);
    assert!(svg.to_uppercase().contains("#B9D3EA"), "no cell fill");
    assert!(svg.contains("basic exists"));
    // a cell outside the range is clipped away entirely
    s.cells[0].x = 50.0;
    let (svg, _) = line_plot(&s).expect("plot");
    let fills = svg.to_uppercase().matches("#B9D3EA").count();
    assert_eq!(fills, 1, "only the legend swatch remains");
}
