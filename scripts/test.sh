#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (ctest; and the Python tests once they exist).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${LRWALK_BUILD_DIR:-$here/build}
"$here/scripts/build.sh"
cd "$build"
ctest --output-on-failure -j "$(nproc)" --timeout 600
