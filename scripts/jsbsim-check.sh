#!/usr/bin/env bash
# Check jumpcalc's JSBSim reader against JSBSim itself.
#
# Installs the pinned `jsbsim==1.3.3` from PyPI into a virtual environment
# (target/jsbsim-venv, or $JUMPCALC_JSBSIM_VENV) once, then runs
# tests/jsbsim.rs, which drives JSBSim's engine at random states for every
# aircraft of the package and compares forces, moments and mass properties.
# The agreement table is written to target/tmp/jsbsim-agreement.md.
# The package's aircraft files are read where pip installed them; nothing is
# copied into the repository.
set -euo pipefail
cd "$(dirname "$0")/.."
venv="${JUMPCALC_JSBSIM_VENV:-target/jsbsim-venv}"
if ! "$venv/bin/python" -c "import jsbsim; assert jsbsim.__version__ == '1.3.3'" 2>/dev/null; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet "jsbsim==1.3.3"
fi
export JUMPCALC_JSBSIM_PYTHON="$PWD/$venv/bin/python"
export CARGO_BUILD_JOBS="${CARGO_BUILD_JOBS:-1}"
cargo test --test jsbsim -- --nocapture
