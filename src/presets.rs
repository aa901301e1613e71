//! Built-in aircraft files (JSON text in the `jumpcalc-aircraft/1` format),
//! compiled into the binary and the wasm module with `include_str!`.
//!
//! Load one with `crate::parse_aircraft(preset("paper-fighter").unwrap_or_default())`
//! or, better, handle the `None` of an unknown name.

/// Name of the default preset.
pub const DEFAULT_PRESET: &str = "paper-fighter";

const PRESETS: &[(&str, &str)] = &[
    (
        "paper-fighter",
        include_str!("../presets/paper-fighter.json"),
    ),
    ("f16", include_str!("../presets/f16.json")),
    // The JSBSim gallery (data/jsbsim_gallery/README.md: provenance, licence).
    (
        "f104-jsbsim",
        include_str!("../data/jsbsim_gallery/f104.json"),
    ),
    (
        "x15-jsbsim",
        include_str!("../data/jsbsim_gallery/x15.json"),
    ),
];

const NAMES: &[&str] = &["paper-fighter", "f16", "f104-jsbsim", "x15-jsbsim"];

/// The JSON text of a built-in aircraft, or `None` for an unknown name.
pub fn preset(name: &str) -> Option<&'static str> {
    PRESETS.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}

/// Names of all built-in aircraft, the default first.
pub fn preset_names() -> &'static [&'static str] {
    NAMES
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_loads_and_names_match() {
        assert_eq!(preset_names().len(), PRESETS.len());
        assert_eq!(preset_names().first(), Some(&DEFAULT_PRESET));
        for n in preset_names() {
            let text = preset(n).unwrap_or_default();
            let a = crate::aircraft::parse_aircraft(text);
            assert!(a.is_ok(), "{n}: {a:?}");
        }
        assert!(preset("no-such-aircraft").is_none());
    }
}
