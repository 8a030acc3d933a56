#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test: ctest, in CI the sanitizer build, pytest.
# Says how long each phase took (`test.sh: <phase>: N s (CPU ...)`).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${LRWALK_BUILD_DIR:-$here/build}
# phase NAME COMMAND...: runs the command and prints its wall and CPU time
phase() {
  local name=$1
  shift
  local TIMEFORMAT="test.sh: $name: %0R s (CPU %0U s user, %0S s system)"
  time "$@"
}
# the tests' own dependencies first (GoogleTest, Google Benchmark, the .venv with nanobind,
# Chromium): scripts/lrwalk installs only what the binary needs, so a build it configured is
# configured again here to find them
phase setup "$here/scripts/setup.sh" --tests
if [ -f "$build/build.ninja" ]; then cmake "$build" > /dev/null; fi
phase build "$here/scripts/build.sh"
cd "$build"
phase ctest ctest --output-on-failure -j "$(nproc)" --timeout 600

# In CI also the build under AddressSanitizer and UndefinedBehaviorSanitizer (-DLRWALK_SANITIZE=ON,
# -O1, the tests' own code -O0; a finding aborts its test), which is also the build without MPI
# (-DLRWALK_MPI=OFF, docs/CLUSTER.md) that must keep compiling and passing. Only a test binary is built, of the suites
# most exposed to bad input and to memory errors, and they run in one process per core (gtest
# shards: the suites' shared run directories are made once per shard, not once per test): the
# loaders and their property test (configs, genotypes, masks, models, terrain presets, the
# checkpoint), trials one at a time and batched on every SIMD target, the evolution's operators,
# checkpoint and resume, the MPI evaluator without MPI. Left out: the tests that run the lrwalk
# binary (not built here; they run on the main build) and the slow 3D trials and long evolutions
# the main build runs on the same code. The SIMD kernels are compiled there for AVX-512, AVX2 and
# SSE4, not SSSE3 (one target fewer per kernel file; the main build tests all four).
if [ "${CI:-}" = "true" ]; then
  san="$build-sanitize"
  files="loaders_property;config;shipped_configs;shipped_genotypes;genotype*;simulation;trial;trial3d"
  files+=";batch;batch_trial;strategy;population;pruning;experiment;checkpoint;run_directory"
  files+=";tournament;rsil;mpi;work_queue;mpi_liveness;terrain;terrain3d;model3d"
  cmake -S "$here" -B "$san" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
    -DLRWALK_SANITIZE=ON -DLRWALK_MPI=OFF -DLRWALK_BUILD_BENCHMARKS=OFF -DLRWALK_PYTHON=OFF \
    -DCMAKE_CXX_FLAGS="-DHWY_DISABLED_TARGETS=HWY_SSSE3" \
    -DLRWALK_TEST_FILES="$files" > /dev/null
  phase "sanitizer build" ninja -C "$san" lrwalk_tests > /dev/null
  only='LoadersProperty.*:Config.*:Shipped*:Genotype*:GeneLayout.*:Mask.*:MaskFile.*:Normalisation.*'
  only+=':GaitInitiation.*:AngleOutput.*:ModelFile.*:SimulationConfig.*:StaticStance.*:TrialConfig.*'
  only+=':Trial3dConfig.*:Trial3dLayout.*:Trial3dSensors.*:Trial3dMask.*:Model3dParams.*:Terrain*'
  only+=':Roles.*:TrialAccounting.*:GaitAccounting.*:TrialEnd.*:Controller.*:Evaluate.*:Summary.*'
  only+=':StepBatch.*:BatchTrial.*:Operators.*:PdPopulation.*:Bootstrap.*:Pruning.*:Rsil.*:Mpi*'
  only+=':WorkQueue.*'
  only+=':EvolveRun.FollowsTheStagedPipeline:EvolveRun.StopInThePruningStage*'
  only+=':EvolveRun.CrashBetweenCheckpoints*:EvolveRun.CorruptCheckpointIsRefused'
  only+=':EvolveRun.ACheckpointIsChecked*:EvolveRun.ResumeChecksTheRunDirectory*'
  only+=':EvolveRun.CheckpointOfADifferentConfigIsRefused:EvolveRun.TournamentWinner*'
  not='*Cli.*:*SimulateBadInput*:TerrainCommand.*:Terrain3dCommand.*:MpiRun.*'
  not+=':LoadersProperty.TheBinary*:BatchTrial.EvalCsv*'
  sanitized() {
    local shards i pids=() failed=0
    shards=$(nproc)
    for ((i = 0; i < shards; i++)); do
      GTEST_TOTAL_SHARDS=$shards GTEST_SHARD_INDEX=$i ASAN_OPTIONS=detect_leaks=1 \
        UBSAN_OPTIONS=print_stacktrace=1 "$san/lrwalk_tests" --gtest_filter="$only-$not" \
        > "$san/shard$i.log" 2>&1 &
      pids+=($!)
    done
    for ((i = 0; i < shards; i++)); do
      if wait "${pids[$i]}"; then
        grep -E '^\[  PASSED  \]' "$san/shard$i.log" | sed "s/^/test.sh: sanitizer shard $i: /"
      else
        failed=1
        echo "test.sh: sanitizer shard $i failed ($san/shard$i.log):" >&2
        grep -E -A40 'ERROR: AddressSanitizer|ERROR: LeakSanitizer|runtime error|^\[  FAILED  \]|Failure$' \
          "$san/shard$i.log" | head -200 >&2
      fi
    done
    return "$failed"
  }
  phase "sanitizer tests" sanitized
fi

# Python analysis tests (scripts/lrwalk_analysis, tests/python) in the project's .venv, which
# setup.sh --tests made from scripts/requirements.txt (with Chromium for the viewer's browser
# test). pytest's exit code 5 (no test collected) counts as a failure.
rc=0
phase pytest "$here/.venv/bin/python" -m pytest -p no:cacheprovider -q "$here/tests/python" || rc=$?
if [ "$rc" -eq 5 ]; then
  echo "test.sh: pytest collected no test in tests/python" >&2
  exit 1
fi
exit "$rc"
