#!/usr/bin/env python3
"""C_mt of a 2D genotype under four readings of "positive mechanical work" (docs/REPRODUCTION.md,
"The definition of C_mt is not the gap"), over whole trials on fresh terrains, the trials that did
not fall:

  ours       sum over joints of int max(0, tau phi') dt   (lrwalk's cmt; Collins et al. 2005)
  netpower   int max(0, sum over joints of tau phi') dt    (joints may offset each other)
  jointnet   sum over joints of max(0, int tau phi' dt)    (a joint's negative work offsets its own)
  net        int sum over joints of tau phi' dt            (net work)

Each trial is one `lrwalk eval G --terrains 1 --seed S --kinematics K --kinematics-every 1`
(any other arguments go to it, e.g. --set torque_budget=1000); the column `lrwalk` is lrwalk's own
cmt of the trial, which `ours` must equal.

    scripts/dev/cmt_readings.py configs/genotypes/paper2d/fil_best.yaml -n 30 --set torque_budget=1000
"""

from __future__ import annotations

import argparse
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

JOINTS = ("hip_l", "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r")
ROOT = Path(__file__).resolve().parents[2]


def readings_of_power(p: np.ndarray, dt, weight_distance_J: float) -> dict:
    """The four readings of joint powers p (joints x samples, W) over samples dt (s) apart."""
    wd = weight_distance_J
    return {"ours": (np.maximum(p, 0) * dt).sum() / wd, "netpower": (np.maximum(p.sum(0), 0) * dt).sum() / wd,
            "jointnet": np.maximum((p * dt).sum(1), 0).sum() / wd, "net": (p.sum(0) * dt).sum() / wd}


def readings(kin: pd.DataFrame, weight_N: float, distance_m: float) -> dict:
    """The four readings of a whole trial, with each step's mean joint rate (as lrwalk counts)."""
    dt = np.diff(kin["t"].to_numpy())
    p = np.array([kin[f"tau_{j}"].to_numpy()[:-1] * np.diff(kin[f"q_{j}"].to_numpy()) / dt for j in JOINTS])
    return readings_of_power(p, dt, weight_N * distance_m)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("genotype")
    ap.add_argument("-n", type=int, default=30, help="trials (terrain seeds 1..n)")
    ap.add_argument("--lrwalk", default=str(ROOT / "build" / "lrwalk"))
    ap.add_argument("--mass", type=float, default=70.06, help="kg (Table 1)")
    a, eval_args = ap.parse_known_args()   # the rest goes to lrwalk eval
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        t_csv, k_csv = Path(tmp) / "t.csv", Path(tmp) / "k.csv"
        for s in range(1, a.n + 1):
            subprocess.run([a.lrwalk, "eval", a.genotype, "--terrains", "1", "--seed", str(s), "--threads", "1",
                            "-o", str(t_csv), "--kinematics", str(k_csv), "--kinematics-every", "1", *eval_args],
                           check=True, capture_output=True)
            o = pd.read_csv(t_csv).iloc[0]
            if not o.fell:
                rows.append({**readings(pd.read_csv(k_csv), a.mass * 9.81, o.fitness_m), "lrwalk": o.cmt})
    print(f"{len(rows)} of {a.n} trials did not fall")
    if rows:
        print(pd.DataFrame(rows).agg(["mean", "std"]).round(3).to_string())


if __name__ == "__main__":
    main()
