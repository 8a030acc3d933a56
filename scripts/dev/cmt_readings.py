#!/usr/bin/env python3
"""C_mt of a genotype under four readings of "positive mechanical work" (docs/REPRODUCTION.md,
"The definition of C_mt is not the gap"), over the trials of `lrwalk eval` that did not fall:

  cmt             sum over joints of int max(0, tau phi') dt   (lrwalk's C_mt; Collins et al. 2005)
  cmt_net_power   int max(0, sum over joints of tau phi') dt    (joints may offset each other)
  cmt_joint_net   sum over joints of max(0, int tau phi' dt)    (a joint's negative work offsets its own)
  cmt_net         int sum over joints of tau phi' dt            (net work)

`lrwalk eval` writes all four per trial (its CSV's last columns) and prints their means; this script
runs it and prints mean and sd over the non-falling trials. Any other arguments go to it:

    scripts/dev/cmt_readings.py configs/genotypes/paper2d/fil_best.yaml -n 30 --seed 1 --set torque_budget=1000

readings() computes the same four from a kinematics CSV written every step (tests/python check the
two against each other; scripts/dev/energy_audit.py uses readings_of_power on part of a trial).
"""

from __future__ import annotations

import argparse
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

JOINTS = ("hip_l", "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r")
READINGS = ("cmt", "cmt_net_power", "cmt_joint_net", "cmt_net")
ROOT = Path(__file__).resolve().parents[2]


def readings_of_power(p: np.ndarray, dt, weight_distance_J: float) -> dict:
    """The four readings of joint powers p (joints x samples, W) over samples dt (s) apart."""
    wd = weight_distance_J
    return {"cmt": (np.maximum(p, 0) * dt).sum() / wd,
            "cmt_net_power": (np.maximum(p.sum(0), 0) * dt).sum() / wd,
            "cmt_joint_net": np.maximum((p * dt).sum(1), 0).sum() / wd,
            "cmt_net": (p.sum(0) * dt).sum() / wd}


def readings(kin: pd.DataFrame, weight_N: float, distance_m: float) -> dict:
    """The four readings of a whole 2D trial from its kinematics (every step), with each step's
    mean joint rate (as lrwalk counts)."""
    dt = np.diff(kin["t"].to_numpy())
    p = np.array([kin[f"tau_{j}"].to_numpy()[:-1] * np.diff(kin[f"q_{j}"].to_numpy()) / dt for j in JOINTS])
    return readings_of_power(p, dt, weight_N * distance_m)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("genotype")
    ap.add_argument("--lrwalk", default=str(ROOT / "build" / "lrwalk"))
    a, eval_args = ap.parse_known_args()   # the rest goes to lrwalk eval
    with tempfile.TemporaryDirectory() as tmp:
        t_csv = Path(tmp) / "t.csv"
        subprocess.run([a.lrwalk, "eval", a.genotype, "-o", str(t_csv), *eval_args], check=True,
                       capture_output=True)
        trials = pd.read_csv(t_csv)
    walking = trials[trials.fell == 0]
    print(f"{len(walking)} of {len(trials)} trials did not fall")
    if len(walking):
        print(walking[list(READINGS)].agg(["mean", "std"]).round(3).to_string())


if __name__ == "__main__":
    main()
