#!/usr/bin/env python3
"""How much a 2D walker leans on its soft joint limits (docs/REPRODUCTION.md E37): from the
kinematics of a few trials (after the first 3 s), the mean |torque| of the hip, knee and ankle
limits (both legs, recomputed from q and q' with the limits' PD law and the default gains of
include/lrwalk/model2d/params.hpp, reading 1), the six motors' mean |torque|, the swing hip's
peak per step (median) and the torso angle (median; negative leans forward).

    python3 scripts/dev/limit_use.py configs/genotypes/paper2d/lpd_seed2.yaml [MORE.yaml ...] \
        --trials 3 --seed 31 --set torque_budget=3000
"""
import argparse
import csv
import math
import pathlib
import statistics
import subprocess
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
# min, max (rad), kp (N m/rad), kd (N m s/rad): the defaults (10x Table 2's printed gains)
LIMITS = {
    "hip": (-math.pi / 3, math.pi / 3, 1000.0, 50.0),
    "knee": (-math.pi / 2, 0.0, 3000.0, 150.0),
    "ankle": (-math.pi / 4, math.pi / 4, 50.0, 2.5),
}


def limit_torque(q, qd, lo, hi, kp, kd):
    """The PD law beyond the limit, pushing back only (docs/MODEL2D.md)."""
    if q > hi:
        return min(0.0, -kp * (q - hi) - kd * qd)
    if q < lo:
        return max(0.0, -kp * (q - lo) - kd * qd)
    return 0.0


def limit_use(genotype, trials, seed, sets, after_s=3.0):
    limit = dict.fromkeys(LIMITS, 0.0)
    motors = time = 0.0
    peaks, torso = [], []
    with tempfile.TemporaryDirectory() as work:
        for i in range(trials):
            kin = pathlib.Path(work) / f"kin{i}.csv"
            cmd = [str(ROOT / "build/lrwalk"), "eval", genotype, "-n", "1", "--seed", str(seed + i),
                   "--kinematics", str(kin), "-o", str(pathlib.Path(work) / "trials.csv")]
            for s in sets:
                cmd += ["--set", s]
            subprocess.run(cmd, check=True, capture_output=True)
            rows = list(csv.DictReader(open(kin)))
            dt = float(rows[1]["t"]) - float(rows[0]["t"])
            peak, stance, trial_peaks = -math.inf, None, []
            for r in rows:
                if float(r["t"]) < after_s:
                    continue
                time += dt
                for side in "lr":
                    for j, law in LIMITS.items():
                        limit[j] += abs(limit_torque(float(r[f"q_{j}_{side}"]),
                                                     float(r[f"qd_{j}_{side}"]), *law)) * dt
                        motors += abs(float(r[f"tau_{j}_{side}"])) * dt
                if stance is not None and r["stance"] != stance:
                    trial_peaks.append(peak)
                    peak = -math.inf
                swing = "r" if r["stance"] == "0" else "l"
                peak = max(peak, float(r[f"q_hip_{swing}"]))
                stance = r["stance"]
                torso.append(float(r["q_torso"]))
            peaks += trial_peaks[1:]  # the first step is cut by after_s
    peak_deg = math.degrees(statistics.median(peaks)) if peaks else math.nan
    return ({j: v / time for j, v in limit.items()}, motors / time, peak_deg,
            math.degrees(statistics.median(torso)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("genotypes", nargs="+")
    ap.add_argument("--trials", type=int, default=3)
    ap.add_argument("--seed", type=int, default=31)
    ap.add_argument("--set", action="append", default=[], dest="sets", metavar="KEY=VALUE")
    a = ap.parse_args()
    for g in a.genotypes:
        limit, motors, peak, torso = limit_use(g, a.trials, a.seed, a.sets)
        print(f"{g}: limits |tau| hip {limit['hip']:.1f}, knee {limit['knee']:.1f}, "
              f"ankle {limit['ankle']:.2f} N m; motors {motors:.1f} N m; "
              f"swing-hip peak {peak:.0f} deg; torso {torso:.0f} deg")


if __name__ == "__main__":
    main()
