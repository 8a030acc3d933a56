#!/usr/bin/env python3
"""Where a 2D walker's step-to-step transition happens: at the heel strike or at the toe
touchdown that follows it (docs/REPRODUCTION.md, "A bound from the step-to-step transition").

For every touchdown of a foot after a swing (from --from-s on) it prints: whether the heel landed
first, the ankle angle then, the time until that foot's toe touches and until the trailing foot
lifts off, and how the hip's velocity changes across each of the two contacts: speed before and
after (--window-ms after) and the change of its heading (degrees, positive = turned upward).
The collision of the transition is where the heading turns and the speed drops.

    lrwalk eval G -n 4 --seed 11 --set torque_budget=1e9 --set time_cap=20 \\
        --kinematics K.csv --kinematics-trial 1 --kinematics-every 1
    scripts/dev/transitions.py K.csv
"""

from __future__ import annotations

import argparse

import numpy as np
import pandas as pd


def transitions(kin: pd.DataFrame, from_s=3.0, window_s=0.02) -> pd.DataFrame:
    t = kin["t"].to_numpy()
    dt = float(np.median(np.diff(t)))
    lag = max(1, int(round(window_s / dt)))
    before = max(1, int(round(0.002 / dt)))
    heel = {s: kin[f"heel_{s}"].to_numpy() > 0 for s in "lr"}
    toe = {s: kin[f"toe_{s}"].to_numpy() > 0 for s in "lr"}
    down = {s: heel[s] | toe[s] for s in "lr"}
    vx, vy = kin["qd_x"].to_numpy(), kin["qd_y"].to_numpy()

    def across(i):
        a, b = max(i - before, 0), min(i + lag, len(t) - 1)
        pre, post = np.hypot(vx[a], vy[a]), np.hypot(vx[b], vy[b])
        turn = np.degrees(np.arctan2(vy[b], vx[b]) - np.arctan2(vy[a], vx[a]))
        return pre, post, turn

    rows = []
    for s, other in (("l", "r"), ("r", "l")):
        was = np.concatenate([[True], down[s][:-1]])
        for i in np.flatnonzero(~was & down[s]):
            if t[i] < from_s or not toe[s][i:].any():
                continue
            j = i + int(np.argmax(toe[s][i:]))                      # its toe touches
            lifted = ~down[other][i:]
            k = i + int(np.argmax(lifted)) if lifted.any() else len(t) - 1  # the trailing foot lifts
            hs, td = across(i), across(j)
            rows.append({"t_s": t[i], "heel_first": bool(heel[s][i] and not toe[s][i]),
                         "ankle_deg": np.degrees(kin[f"q_ankle_{s}"].iloc[i]),
                         "toe_after_ms": 1e3 * (t[j] - t[i]), "trailing_lifts_ms": 1e3 * (t[k] - t[i]),
                         "heel_v_before": hs[0], "heel_v_after": hs[1], "heel_turn_deg": hs[2],
                         "toe_v_before": td[0], "toe_v_after": td[1], "toe_turn_deg": td[2]})
    return pd.DataFrame(rows).sort_values("t_s").reset_index(drop=True)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("kinematics")
    p.add_argument("--from-s", type=float, default=3.0, help="skip the start (gait initiation), s")
    p.add_argument("--window-ms", type=float, default=20.0, help="velocity after a contact, ms later")
    p.add_argument("--steps", action="store_true", help="print every step, not only the summary")
    a = p.parse_args()
    r = transitions(pd.read_csv(a.kinematics), a.from_s, a.window_ms / 1e3)
    if r.empty:
        raise SystemExit(f"{a.kinematics}: no touchdown after {a.from_s} s")
    if a.steps:
        print(r.round(3).to_string())
    print(f"{len(r)} touchdowns, heel first in {int(r.heel_first.sum())}; hip speed (m/s) and heading turn "
          f"(deg) across the heel strike and across the toe touchdown, {a.window_ms:g} ms after:")
    print(r.drop(columns=["t_s", "heel_first"]).describe().loc[["mean", "min", "max"]].round(2).to_string())


if __name__ == "__main__":
    main()
