"""A synthetic walking trajectory with heel strikes at known times, for the stride tests."""

import numpy as np
import pandas as pd

COLUMNS = ["t", "q_x", "q_y", "q_torso", "q_hip_l", "q_knee_l", "q_ankle_l", "q_hip_r", "q_knee_r",
           "q_ankle_r", "heel_l", "toe_l", "heel_r", "toe_r", "stance", "double_stance",
           "torque_cost", "hip_x"]


def synthetic_walk(steps=8, dt=0.002, t_stand=0.3, step_s=0.5, ds_s=0.08, bounces=(), restrike=None):
    """Standing for t_stand, then `steps` steps: in step k the right (k even) or left foot swings
    for step_s - ds_s and lands, then both feet are down for ds_s. A foot lands on its heel and
    lifts off its toe (heel-only for 30 ms after landing, toe-only for 40 ms before lift-off).

    bounces: step indices after whose landing the foot lifts for 20 ms (a bounce, not a step).
    restrike: a step index whose landing foot lifts again for 100 ms 150 ms later and lands once
    more (a second, real strike of the same foot).
    Returns (DataFrame, landing times as (t, leg))."""
    t_end = t_stand + steps * step_s + 0.3
    t = np.arange(0.0, t_end, dt)
    down = np.ones((len(t), 2), bool)
    heel_only = np.zeros((len(t), 2), bool)
    toe_only = np.zeros((len(t), 2), bool)
    landings = []

    def lift(leg, a, b):
        m = (t >= a) & (t < b)
        down[m, leg] = False
        heel_only[(t >= b) & (t < b + 0.03), leg] = True
        toe_only[(t >= a - 0.04) & (t < a), leg] = True

    for k in range(steps):
        leg = 1 if k % 2 == 0 else 0
        a = t_stand + k * step_s
        b = a + step_s - ds_s
        lift(leg, a, b)
        landings.append((b, leg))
        if k in bounces:
            down[(t >= b + 0.01) & (t < b + 0.03), leg] = False
        if restrike == k:
            lift(leg, b + 0.15, b + 0.25)
            landings.append((b + 0.25, leg))
    heel = down & ~toe_only
    toe = down & ~heel_only
    # joint angles: a smooth gait, values only need to be finite and role-dependent
    w = 2 * np.pi / (2 * step_s)
    q = {"q_x": 1.2 * t, "q_y": 0.9 + 0.01 * np.sin(2 * w * t), "q_torso": 0.05 * np.sin(2 * w * t),
         "q_hip_l": 0.4 * np.sin(w * t), "q_hip_r": -0.4 * np.sin(w * t),
         "q_knee_l": -0.5 * (1 + np.sin(w * t)) / 2, "q_knee_r": -0.5 * (1 - np.sin(w * t)) / 2,
         "q_ankle_l": 0.1 * np.cos(w * t), "q_ankle_r": -0.1 * np.cos(w * t)}
    df = pd.DataFrame({"t": t, **q,
                       "heel_l": heel[:, 0].astype(int), "toe_l": toe[:, 0].astype(int),
                       "heel_r": heel[:, 1].astype(int), "toe_r": toe[:, 1].astype(int),
                       "stance": np.where(down[:, 0] & ~down[:, 1], 0, 1),
                       "double_stance": (down[:, 0] & down[:, 1]).astype(int),
                       "torque_cost": 100.0 * t, "hip_x": 1.2 * t})
    return df[COLUMNS], sorted(landings)
