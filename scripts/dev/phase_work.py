#!/usr/bin/env python3
"""Positive actuator work per joint and role (stance/swing), split into single and double stance,
of 2D trials' kinematics CSVs (`lrwalk eval ... --kinematics K.csv --kinematics-every 1`), and the
C_mt of each trial. docs/REPRODUCTION.md (E11) uses it to see when the push-off comes.

    scripts/dev/phase_work.py K1.csv [K2.csv ...]
"""
import argparse

import numpy as np

MASS_KG = 70.06  # Table 1
GRAVITY_MPS2 = 9.81


def phase_work(path: str) -> None:
    d = np.genfromtxt(path, delimiter=",", names=True)
    left_stance = d["stance"].astype(int) == 0  # stance: 0 left, 1 right (docs/CONFIG.md)
    double = d["double_stance"].astype(bool)
    dt_s = np.diff(d["t"], prepend=d["t"][0])
    total_J = 0.0
    rows = []
    for joint in ("hip", "knee", "ankle"):
        for role in ("stance", "swing"):
            use_left = left_stance if role == "stance" else ~left_stance
            tau = np.where(use_left, d[f"tau_{joint}_l"], d[f"tau_{joint}_r"])
            rate = np.where(use_left, d[f"qd_{joint}_l"], d[f"qd_{joint}_r"])
            work = np.clip(tau * rate, 0, None) * dt_s
            rows.append((f"{joint}, {role}", work[~double].sum(), work[double].sum()))
            total_J += work.sum()
    distance_m = d["hip_x"][-1] - d["hip_x"][0]
    print(f"{path}: {d['t'][-1]:.1f} s, {distance_m:.1f} m, positive work {total_J:.0f} J, "
          f"C_mt {total_J / (MASS_KG * GRAVITY_MPS2 * distance_m):.3f}, "
          f"double stance {100 * double.mean():.1f} % of the time")
    for name, single_J, double_J in rows:
        print(f"  {name:14s} single stance {single_J:6.0f} J  double stance {double_J:6.0f} J")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("kinematics", nargs="+")
    for path in ap.parse_args().kinematics:
        phase_work(path)


if __name__ == "__main__":
    main()
