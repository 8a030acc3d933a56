#!/usr/bin/env bash
# ctest Install.EvalRunsFromThePrefix: `cmake --install BUILD --prefix P` gives P/bin/lrwalk and
# P/share/lrwalk/, and the installed binary evaluates a shipped genotype on a shipped terrain
# preset from there, with the data found relative to the executable (no source path compiled
# in); LRWALK_DATA_DIR overrides where it looks.
#   tests/install_test.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
fail() { echo "install_test: $*" >&2; exit 1; }
[ -x "$prefix/bin/lrwalk" ] || fail "no $prefix/bin/lrwalk"
for f in terrain/paper2d.yaml configs/masks configs/genotypes/stand_lpd.yaml configs/trial/paper2d_lpd.yaml; do
  [ -e "$prefix/share/lrwalk/$f" ] || fail "not installed: share/lrwalk/$f"
done
# the source tree's data directories are not compiled into the binary
src=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
for d in "$src/terrain" "$src/configs"; do
  if grep -qF "$d" "$prefix/bin/lrwalk"; then fail "the installed binary names $d"; fi
done

# run from an unrelated directory with no lrwalk variables set: a shipped genotype on a preset
# (terrain/) with a shipped trial config
mkdir -p "$work/run"
cd "$work/run"
unset LRWALK_DATA_DIR LRWALK_TERRAIN_DIR LRWALK_MASK_DIR
share="$prefix/share/lrwalk"
"$prefix/bin/lrwalk" eval "$share/configs/genotypes/stand_lpd.yaml" -c "$share/configs/trial/paper2d_lpd.yaml" \
  --terrains 2 --seed 1 --threads 1 --out trials.csv > eval.log 2>&1 || { cat eval.log; fail "eval failed"; }
[ "$(wc -l < trials.csv)" -eq 3 ] || fail "trials.csv has not 2 trials"
# the same run, byte for byte, as the build tree's binary
"$build/lrwalk" eval "$share/configs/genotypes/stand_lpd.yaml" -c "$share/configs/trial/paper2d_lpd.yaml" \
  --terrains 2 --seed 1 --threads 1 --out build_trials.csv > /dev/null 2>&1 || fail "build-tree eval failed"
cmp -s trials.csv build_trials.csv || fail "the installed binary's trials differ from the build tree's"
# LRWALK_DATA_DIR overrides the data directory: an empty one has no presets (exit 2, input error)
mkdir -p empty
rc=0
LRWALK_DATA_DIR="$work/run/empty" "$prefix/bin/lrwalk" eval "$share/configs/genotypes/stand_lpd.yaml" \
  --terrains 1 --seed 1 --out none.csv > override.log 2>&1 || rc=$?
[ "$rc" -eq 2 ] || { cat override.log; fail "with an empty LRWALK_DATA_DIR: exit $rc, expected 2"; }
grep -q "$work/run/empty" override.log || { cat override.log; fail "the error does not name the data directory searched"; }
echo "install_test: ok ($prefix)"
