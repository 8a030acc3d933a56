#!/usr/bin/env bash
# Issue 12's pipeline target, scaled down: configs/paper2d/pipeline.yaml with fewer generations
# and shorter tournaments (tournament: {elites: 10, terrains: 10, final_terrains: 100} in every
# stage), run with --simd auto and --simd off on one thread, alternating, REPS times each. Prints
# each run's wall and CPU seconds and the ratios off / auto, then compares the run directories:
# every file byte for byte, generations.csv without its wall_s column (docs/RESULTS.md, "SIMD
# lanes"). Exit code 1 when the outputs differ.
#
# Usage: scripts/dev/simd_pipeline_ratio.sh [LRWALK [OUT_DIR]]
#   LRWALK   the binary (default build/lrwalk); OUT_DIR the run directories (default
#            /tmp/simd_pipeline_ratio, overwritten)
#   GENS="LPD FIL PRUNE POST_PRUNE" generations per stage (default "40 40 40 10"; prune's is its
#            cap), REPS=2 runs per mode
# Run it from the repository root, in the background (the defaults take ~10 min a pair here).
set -euo pipefail

lrwalk=${1:-build/lrwalk}
out=${2:-/tmp/simd_pipeline_ratio}
read -r g_lpd g_fil g_prune g_post <<<"${GENS:-40 40 40 10}"
reps=${REPS:-2}
config=configs/paper2d/pipeline.yaml
[[ -x $lrwalk ]] || { echo "simd_pipeline_ratio: no binary $lrwalk" >&2; exit 2; }
[[ -f $config ]] || { echo "simd_pipeline_ratio: run it from the repository root ($config)" >&2; exit 2; }

sets=(--set "stages[0].generations=$g_lpd" --set "stages[1].generations=$g_fil"
      --set "stages[2].generations=$g_prune" --set "stages[3].generations=$g_post")
for s in 0 1 2 3; do
  sets+=(--set "stages[$s].tournament.elites=10" --set "stages[$s].tournament.terrains=10"
         --set "stages[$s].tournament.final_terrains=100")
done

mkdir -p "$out"
TIMEFORMAT='%R %U %S'
declare -A wall cpu
for rep in $(seq 1 "$reps"); do
  for mode in auto off; do
    dir=$out/${mode}_$rep
    t=$({ time "$lrwalk" evolve "$config" "${sets[@]}" -j 1 --simd "$mode" -o "$dir" --force \
            >"$dir.log" 2>&1; } 2>&1)
    read -r w u s <<<"$t"
    wall[$mode,$rep]=$w
    cpu[$mode,$rep]=$(echo "$u + $s" | bc)
    echo "$mode run $rep: wall ${wall[$mode,$rep]} s, cpu ${cpu[$mode,$rep]} s"
  done
  echo "pair $rep: off / auto = $(echo "scale=2; ${wall[off,$rep]} / ${wall[auto,$rep]}" | bc)x wall," \
       "$(echo "scale=2; ${cpu[off,$rep]} / ${cpu[auto,$rep]}" | bc)x cpu"
done

# generations.csv without its column wall_s
no_wall() {
  local w
  w=$(head -1 "$1" | tr , '\n' | grep -n -x wall_s | cut -d: -f1)
  cut -d, --complement -f"$w" "$1"
}
same() {
  diff -r -x generations.csv "$1" "$2" >/dev/null &&
    diff <(no_wall "$1/generations.csv") <(no_wall "$2/generations.csv") >/dev/null
}
pairs=()
for rep in $(seq 1 "$reps"); do
  pairs+=("auto_$rep off_$rep")
  ((rep > 1)) && pairs+=("auto_1 auto_$rep")
done
status=0
for p in "${pairs[@]}"; do
  read -r a b <<<"$p"
  if same "$out/$a" "$out/$b"; then
    echo "$a against $b: identical (but generations.csv's wall_s)"
  else
    echo "$a against $b: OUTPUTS DIFFER" >&2
    status=1
  fi
done
exit $status
