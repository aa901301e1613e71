//! The `jumpcalc` command line: the only place (with `main.rs`) that reads
//! files and writes to the terminal. Every subcommand returns its output as
//! text so that tests can call it without a process.

pub mod args;
mod cases;
mod common;
mod cycles_text;
mod envelope;
mod import;
mod pss_cmd;
mod simulate;

use jumpcalc::{Error, Result};

pub const USAGE: &str = "\
jumpcalc: pseudosteady-state prediction of roll-coupling jumps (Young, Schy & Johnson 1978)

USAGE:
  jumpcalc pss      --aircraft A --de DEG --da DEG [--dr DEG] [--qr] [--json]
  jumpcalc sweep    --aircraft A --de DEG --da FROM:TO:STEP [--dr DEG] [--qr] [--json]
                    [--cycles]  (limit-cycle families from every Hopf point, Floquet multipliers)
  jumpcalc simulate --aircraft A --de DEG --schedule \"0:da=18;5:da=24\" [--t-end S] [--dt S]
                    [--gravity varying|constant|none] [--qr] [--theta0 DEG] [--csv|--json]
  jumpcalc envelope --aircraft A --da FROM:TO:STEP --de FROM:TO:STEP [--dr DEG] [--no-grid] [--json]
                    (any two of --da/--de/--dr as ranges: da-de, da-dr, de-dr maps)
  jumpcalc sensitivity --aircraft A --de DEG [--da FROM:TO:STEP] [--json]
  jumpcalc compare  --aircraft A (--aircraft2 B | --scale yaw.beta=1.2) --de DEG [--da FROM:TO:STEP] [--json]
  jumpcalc check    --aircraft A
  jumpcalc cases    [--aircraft A] [--case one-g|negative-g|positive-g] [--json]
                    (the paper's three cases: each statement, the computed result, a verdict)
  jumpcalc presets
  jumpcalc import MODEL.dml|MODEL.xml (--v-fps V | --mach M) (--h-ft H | --alt-ft H | --qbar-psf Q) [mass, geometry]
                  [--de0-deg DEG|trim] [--out aircraft.json] [--json]
  Model files (DAVE-ML .dml; .xml by its root element) work as --aircraft on every command
  with the same options: --v-fps --h-ft --qbar-psf --mach, --weight-lb | --mass-slug, --g-fps2,
  --ixx-slugft2 --iyy-slugft2 --izz-slugft2 [--ixz-slugft2], --s-ft2 --b-ft --cbar-ft (what the
  file lacks), --de0-deg DEG|trim (elevator of the linearisation, default trim),
  --theta0 DEG, --alpha-grid-deg FROM:TO:STEP, --name TEXT,
  --map ROLE=VAR[,ROLE=-VAR] (roles alpha beta p q r alphadot de da dr v mach h cx cy cz cl cm cn),
  --set VAR=VALUE[,VAR=VALUE] (model inputs such as the F-16's xcg).
  JSBSim .xml: mass, inertia and geometry from the file; --set PROP=VALUE holds input
  properties (flaps, gear ..., listed in the notes), --map elevator=PROP,aileron=PROP,rudder=PROP.

A is a file path or a preset name (paper-fighter, f16). Angles and controls in degrees,
rates in rad/s. Common options: --alpha-min DEG --alpha-max DEG --alpha-step DEG
--p-max RADPS --kinematics exact|small_angle --gravity varying|constant|none --theta0 DEG
--paper-matrix --slight-growth PER_S.
Each command is one request of src/api (the page sends the same ones): a bad value is
reported with the request's field name, e.g. `de_deg` = 100 for --de 100.
";

/// Run a command line (without the program name); returns stdout text.
pub fn run(argv: &[String]) -> Result<String> {
    let Some((cmd, rest)) = argv.split_first() else {
        return Err(Error::option("command", format!("missing\n\n{USAGE}")));
    };
    match cmd.as_str() {
        "pss" => pss_cmd::pss(rest),
        "sweep" => pss_cmd::sweep(rest),
        "check" => pss_cmd::check(rest),
        "cases" => cases::run(rest),
        "simulate" => simulate::run(rest),
        "envelope" => envelope::run(rest),
        "sensitivity" => envelope::sensitivity(rest),
        "compare" => envelope::compare(rest),
        "import" => import::run(rest),
        "presets" => Ok(jumpcalc::presets::preset_names().join("\n") + "\n"),
        "help" | "--help" | "-h" => Ok(USAGE.to_string()),
        other => Err(Error::option(
            "command",
            format!("unknown command `{other}`\n\n{USAGE}"),
        )),
    }
}
