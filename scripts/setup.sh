#!/usr/bin/env bash
# Installs lrwalk's dependencies (non-interactive, idempotent). By default only what building and
# running the lrwalk binary needs (scripts/lrwalk, scripts/build.sh): Debian packages. --python
# adds the Python environment (.venv) that sees the source tree's lrwalk_analysis and the build's
# Python module lrwalk (lrwalk_dev.pth, docs/PYTHON.md): scripts/report, scripts/view. --tests
# adds everything the tests need: GoogleTest, Google Benchmark, the .venv and headless Chromium
# (scripts/test.sh).
#   scripts/setup.sh [--python | --tests]            install what is missing
#   scripts/setup.sh --check [--python | --tests]    exit 1 if something is missing, install nothing
#   LRWALK_BUILD_DIR            the build whose Python module the .venv imports (default: build/)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

check=0 python=0 tests=0
for arg in "$@"; do
  case "$arg" in
    --check) check=1 ;;
    --python) python=1 ;;
    --tests) python=1 tests=1 ;;
    *) echo "setup.sh: unknown option '$arg' (expected --check, --python or --tests)" >&2; exit 2 ;;
  esac
done

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libyaml-cpp-dev libcli11-dev
  libode-dev
  libhwy-dev
  libopenmpi-dev openmpi-bin
)
if [ "$python" = 1 ]; then packages+=(python3-venv); fi
if [ "$tests" = 1 ]; then packages+=(libgtest-dev libgmock-dev libbenchmark-dev); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

req="$here/scripts/requirements.txt"
venv="$here/.venv"
stamp="$venv/.requirements.sha256"
build=${LRWALK_BUILD_DIR:-$here/build}
# the .pth line of the .venv: the analysis package from the source tree, lrwalk from the build
pth_lines=$(printf '%s\n%s\n' "$here/scripts" "$build/python")
pth_file() { "$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])' 2>/dev/null; }

if [ "$check" = 1 ]; then
  ok=1
  if [ ${#missing[@]} -gt 0 ]; then echo "missing packages: ${missing[*]}" >&2; ok=0; fi
  if [ "$python" = 1 ] && [ -f "$req" ]; then
    if [ "$(cat "$stamp" 2>/dev/null)" != "$(sha256sum "$req" | cut -d' ' -f1)" ] ||
       [ "$(cat "$(pth_file)/lrwalk_dev.pth" 2>/dev/null)" != "$pth_lines" ]; then
      echo "the Python environment .venv is missing or out of date" >&2; ok=0
    fi
  fi
  [ "$ok" -eq 1 ] && exit 0
  exit 1
fi

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The Python environment, pinned in scripts/requirements.txt (--python, --tests).
if [ "$python" = 1 ] && [ -f "$req" ]; then
  want=$(sha256sum "$req" | cut -d' ' -f1)
  if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
    echo "setup: creating Python environment in .venv" >&2
    python3 -m venv "$venv"
    "$venv/bin/pip" install -q --disable-pip-version-check -r "$req"
    echo "$want" > "$stamp"
  fi
  # what an editable install does, without building the C++ core a second time: the .venv
  # imports lrwalk_analysis from scripts/ and lrwalk from the build (python/CMakeLists.txt)
  echo "$pth_lines" > "$(pth_file)/lrwalk_dev.pth"
fi

# Headless Chromium for the gait viewer's browser test (tests/python/test_viewer.py, which skips
# without it); --tests only. Optional: a failed install leaves a warning, not a failed setup.
if [ "$tests" = 1 ] && ! dpkg-query -W -f='${Status}' chromium 2>/dev/null | grep -q "install ok installed"; then
  echo "setup: installing chromium (browser test of the gait viewer)" >&2
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  { $sudo apt-get update -qq && $sudo apt-get install -y -qq --no-install-recommends chromium >/dev/null; } ||
    echo "setup: could not install chromium; the viewer's browser test will be skipped" >&2
fi
