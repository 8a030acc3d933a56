#!/usr/bin/env bash
# Builds and runs the benchmarks (Google Benchmark) and prints their table.
#   scripts/bench.sh [--benchmark_filter=REGEX] [other Google Benchmark flags]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${LRWALK_BUILD_DIR:-$here/build}
"$here/scripts/build.sh"
exec "$build/lrwalk_bench" --benchmark_min_time=0.5 "$@"
