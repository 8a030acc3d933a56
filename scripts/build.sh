#!/usr/bin/env bash
# Configures (once) and builds lrwalk in build/ (Release). Used by scripts/lrwalk, test.sh, bench.sh.
#   LRWALK_BUILD_DIR  build directory (default: build/ in the project)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${LRWALK_BUILD_DIR:-$here/build}
"$here/scripts/setup.sh" --check >/dev/null 2>&1 || "$here/scripts/setup.sh"
if [ ! -f "$build/build.ninja" ]; then
  echo "lrwalk: configuring and building in $build (first use: a few minutes on 2 cores)" >&2
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
fi
# quiet unless something goes wrong
if ! out=$(ninja -C "$build" 2>&1); then
  echo "$out" >&2
  exit 1
fi
