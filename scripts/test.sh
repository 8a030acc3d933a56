#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (ctest; and the Python tests once they exist).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${LRWALK_BUILD_DIR:-$here/build}
# the tests' own dependencies first (GoogleTest, Google Benchmark, the .venv with nanobind,
# Chromium): scripts/lrwalk installs only what the binary needs, so a build it configured is
# configured again here to find them
"$here/scripts/setup.sh" --tests
if [ -f "$build/build.ninja" ]; then cmake "$build" > /dev/null; fi
"$here/scripts/build.sh"
cd "$build"
ctest --output-on-failure -j "$(nproc)" --timeout 600

# In CI also the build without MPI (-DLRWALK_MPI=OFF, docs/CLUSTER.md): it must keep compiling and
# passing (its MPI tests skip).
if [ "${CI:-}" = "true" ]; then
  nompi="$build-nompi"
  cmake -S "$here" -B "$nompi" -G Ninja -DLRWALK_MPI=OFF -DLRWALK_BUILD_BENCHMARKS=OFF \
    -DLRWALK_PYTHON=OFF > /dev/null
  ninja -C "$nompi" > /dev/null
  echo "test.sh: the build without MPI ($nompi):"
  (cd "$nompi" && ctest --output-on-failure --progress -j "$(nproc)" --timeout 600)
fi

# Python analysis tests (scripts/lrwalk_analysis, tests/python) in the project's .venv, which
# setup.sh --tests made from scripts/requirements.txt (with Chromium for the viewer's browser
# test). pytest's exit code 5 (no test collected) counts as a failure.
rc=0
"$here/.venv/bin/python" -m pytest -p no:cacheprovider -q "$here/tests/python" || rc=$?
if [ "$rc" -eq 5 ]; then
  echo "test.sh: pytest collected no test in tests/python" >&2
  exit 1
fi
exit "$rc"
