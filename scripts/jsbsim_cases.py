#!/usr/bin/env python3
"""Drive JSBSim itself (the `jsbsim` PyPI package) at random states for every
aircraft of the package and write what its aerodynamics computed, for
`tests/jsbsim.rs` to compare with jumpcalc's reading of the same files.

Usage: jsbsim_cases.py OUT.json [CASES_PER_AIRCRAFT]

For each aircraft folder of the installed package: load the model, and per
case set a random initial condition (alpha, beta, p, q, r, Mach, altitude) and
random elevator/aileron/rudder commands, run_ic(), then record
  * every property the file's <aerodynamics> reads (its leaves), as JSBSim
    holds them after the run (control positions from its FCS, cl-squared ...),
  * the primary state (alpha, beta, V, qbar, rho, Mach, h, rates),
  * the aerodynamic body forces and moments about the cg
    (forces/fb[xyz]-aero-lbs, moments/[lmn]-aero-lbsft),
  * weight, cg and inertia.
Nothing is copied from the package: the test reads the XML from the
package's folder at test time.
"""
import json
import os
import random
import sys
import xml.etree.ElementTree as ET

import jsbsim

PRIMARY = {
    "alpha_rad": "aero/alpha-rad",
    "beta_rad": "aero/beta-rad",
    "vt_fps": "velocities/vt-fps",
    "qbar_psf": "aero/qbar-psf",
    "rho_slugft3": "atmosphere/rho-slugs_ft3",
    "mach": "velocities/mach",
    "h_sl_ft": "position/h-sl-ft",
    "p_radps": "velocities/p-aero-rad_sec",
    "q_radps": "velocities/q-aero-rad_sec",
    "r_radps": "velocities/r-aero-rad_sec",
    "alphadot_radps": "aero/alphadot-rad_sec",
    "betadot_radps": "aero/betadot-rad_sec",
    "weight_lbs": "inertia/weight-lbs",
}
OUTPUT = [
    "forces/fbx-aero-lbs", "forces/fby-aero-lbs", "forces/fbz-aero-lbs",
    "moments/l-aero-lbsft", "moments/m-aero-lbsft", "moments/n-aero-lbsft",
]
MASS = [
    "inertia/weight-lbs", "inertia/cg-x-in", "inertia/cg-y-in", "inertia/cg-z-in",
    "inertia/ixx-slugs_ft2", "inertia/iyy-slugs_ft2", "inertia/izz-slugs_ft2",
    "inertia/ixz-slugs_ft2",
]


def leaves(path):
    """Property names the <aerodynamics> section reads (sign stripped)."""
    root = ET.parse(path).getroot()
    aero = root.find("aerodynamics")
    out = set()
    if aero is None:
        return out
    for e in aero.iter():
        if e.tag in ("property", "p", "independentVar") and e.text:
            out.add(e.text.strip().lstrip("-").strip())
    return out


def run_ic(fdm, entry):
    """run_ic, creating (at 0) the FlightGear-side properties some files'
    systems read and a standalone JSBSim does not have; they are listed."""
    for _ in range(20):
        try:
            fdm.run_ic()
            return True
        except Exception as e:  # noqa: BLE001 - JSBSim raises plain exceptions
            msg = str(e)
            marker = "The property "
            if marker in msg and "does not exist" in msg:
                prop = msg.split(marker, 1)[1].split(" does not exist", 1)[0].strip()
                fdm[prop] = 0.0
                created = entry.setdefault("created_properties", [])
                if prop in created:
                    entry["jsbsim_error"] = "run_ic: %s" % msg
                    return False
                created.append(prop)
                continue
            entry["jsbsim_error"] = "run_ic: %s" % msg
            return False
    entry["jsbsim_error"] = "run_ic: too many missing properties"
    return False


def main():
    out_path = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 20
    root = jsbsim.get_default_root_dir()
    aircraft_dir = os.path.join(root, "aircraft")
    rng = random.Random(22)
    result = {"jsbsim_version": jsbsim.__version__, "root": root, "aircraft": []}
    for name in sorted(os.listdir(aircraft_dir)):
        path = os.path.join(aircraft_dir, name, name + ".xml")
        if not os.path.isfile(path):
            continue
        entry = {"name": name, "file": path, "cases": []}
        result["aircraft"].append(entry)
        try:
            props = sorted(leaves(path))
        except ET.ParseError as e:
            entry["jsbsim_error"] = "XML: %s" % e
            continue
        fdm = jsbsim.FGFDMExec(root)
        fdm.set_debug_level(0)
        try:
            ok = fdm.load_model(name)
        except Exception as e:  # noqa: BLE001 - JSBSim raises plain exceptions
            entry["jsbsim_error"] = str(e)
            continue
        if not ok:
            entry["jsbsim_error"] = "load_model returned false"
            continue
        for _ in range(n):
            fdm["ic/h-sl-ft"] = rng.uniform(2000.0, 40000.0)
            fdm["ic/mach"] = rng.uniform(0.15, 1.6)
            fdm["ic/alpha-rad"] = rng.uniform(-0.2, 0.7)
            fdm["ic/beta-rad"] = rng.uniform(-0.2, 0.2)
            fdm["ic/p-rad_sec"] = rng.uniform(-1.0, 1.0)
            fdm["ic/q-rad_sec"] = rng.uniform(-0.3, 0.3)
            fdm["ic/r-rad_sec"] = rng.uniform(-0.3, 0.3)
            for c in ("elevator", "aileron", "rudder"):
                fdm["fcs/%s-cmd-norm" % c] = rng.uniform(-1.0, 1.0)
            if not run_ic(fdm, entry):
                break
            case = {
                "props": {p: fdm[p] for p in props},
                "primary": {k: fdm[v] for k, v in PRIMARY.items()},
                "forces": [fdm[p] for p in OUTPUT[:3]],
                "moments": [fdm[p] for p in OUTPUT[3:]],
                "mass": {p: fdm[p] for p in MASS},
            }
            entry["cases"].append(case)
    with open(out_path, "w") as f:
        json.dump(result, f)


if __name__ == "__main__":
    main()
