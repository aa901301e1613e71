#!/usr/bin/env bash
# One set-up for everything: installs what the build (and, with --test, the
# tests) need and is missing, says what it installs and about how long it takes,
# and does nothing when all is there. serve.sh, test.sh, build-offline.sh and
# .ci/run call it; it is safe to run again.
#
#   scripts/setup.sh          the build: wasm32 target, pinned wasm-bindgen CLI, npm packages
#   scripts/setup.sh --test   the build and the tests: also Chromium (Debian's package) and
#                             JSBSim 1.3.3 from PyPI in target/jsbsim-venv (the peer engine
#                             tests/jsbsim.rs checks the JSBSim reader against)
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

want_test=0
for arg in "$@"; do
  case $arg in
  --test) want_test=1 ;;
  *)
    echo "setup: unknown option $arg (use --test)" >&2
    exit 2
    ;;
  esac
done

say() { echo "setup: $*"; }
die() {
  echo "setup: $*" >&2
  exit 1
}

command -v cargo >/dev/null || die "cargo not found: install Rust with rustup (https://rustup.rs), then run this again"
command -v rustup >/dev/null || die "rustup not found: the wasm32 target is added with rustup (https://rustup.rs)"
command -v node >/dev/null || die "node not found: install Node.js 20 or newer (your system's package, e.g. apt-get install nodejs npm)"
command -v npm >/dev/null || die "npm not found: install npm (e.g. apt-get install npm)"
command -v python3 >/dev/null || die "python3 not found: it serves the page and builds the offline file"

# 1. The wasm32 target of the installed toolchain.
if rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  :
else
  say "adding the Rust target wasm32-unknown-unknown (a few seconds)"
  rustup target add wasm32-unknown-unknown
fi

# 2. The wasm-bindgen CLI, pinned to the version in Cargo.lock. The wrapper crate in
#    tools/wasm-bindgen-cli has its own Cargo.lock, so it installs with --locked.
want=$(awk '/^name = "wasm-bindgen"$/{getline; gsub(/version = |"/, ""); print; exit}' Cargo.lock)
[[ -n "$want" ]] || die "no wasm-bindgen in Cargo.lock"
grep -q "wasm-bindgen-cli = { version = \"=$want\"" tools/wasm-bindgen-cli/Cargo.toml ||
  die "tools/wasm-bindgen-cli/Cargo.toml does not pin wasm-bindgen-cli =$want (the version in Cargo.lock)"
have=$(wasm-bindgen --version 2>/dev/null | awk '{print $2}' || true)
if [[ "$have" != "$want" ]]; then
  say "installing the wasm-bindgen CLI $want (found: ${have:-none}); it compiles from source, about 2-4 minutes"
  cargo install --quiet --locked --force --path tools/wasm-bindgen-cli
  have=$(wasm-bindgen --version | awk '{print $2}')
  [[ "$have" == "$want" ]] || die "wasm-bindgen CLI is $have after the install, Cargo.lock has $want"
fi

# 3. npm packages (binaryen's wasm-opt for the build, playwright-core for the browser tests).
#    node_modules/.setup-stamp holds the lock file's hash of the last install.
lock_hash=$(sha256sum package-lock.json | awk '{print $1}')
if [[ "$(cat node_modules/.setup-stamp 2>/dev/null || true)" != "$lock_hash" ]]; then
  say "installing npm packages from package-lock.json (binaryen, playwright-core; about 10-30 s)"
  npm ci --no-audit --no-fund --loglevel=error
  echo "$lock_hash" >node_modules/.setup-stamp
fi

# 4. Chromium for the browser tests: Debian's package (never a browser download).
if [[ $want_test == 1 && ! -x /usr/bin/chromium ]]; then
  if [[ $(id -u) == 0 ]] && command -v apt-get >/dev/null; then
    say "installing Debian's chromium for the browser tests (about 30-60 s)"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null
  else
    die "the browser tests need /usr/bin/chromium; install it once with: sudo apt-get install -y chromium"
  fi
fi
# 5. JSBSim itself, pinned, for the peer-engine tests; its aircraft files are read where pip
#    installs them and are never copied into the repository.
venv=${JUMPCALC_JSBSIM_VENV:-target/jsbsim-venv}
if [[ $want_test == 1 ]] && ! "$venv/bin/python" -c "import jsbsim, sys; sys.exit(jsbsim.__version__ != '1.3.3')" 2>/dev/null; then
  say "installing JSBSim 1.3.3 from PyPI into $venv for the peer-engine tests (about 20-60 s)"
  python3 -m venv "$venv" || die "python3 -m venv failed: install the venv module once with: apt-get install -y python3-venv"
  "$venv/bin/pip" install --quiet --disable-pip-version-check "jsbsim==1.3.3"
fi
say "ready"
