#!/usr/bin/env python3
"""The least positive work a rigid-legged walker pays per metre for its step-to-step transitions
(Kuo 2002; Donelan, Kram & Kuo 2002), as a C_mt, for gaits given by speed and step length.

The centre of mass vaults over a stiff stance leg of length L (an inverted pendulum). At the
transition an ideal push-off impulse along the trailing leg and the collision of the leading leg
share the redirection of the centre of mass's velocity; the push-off work is then
1/2 M v^2 tan^2(alpha) per step, with 2 alpha the angle between the legs and v the speed at the
END of single stance, the pendulum's fastest point (not the mean speed: the slower mid-stance
makes the transition faster than the mean). v follows from the mean speed: the pendulum's
energy, v(theta)^2 = v_end^2 - 2 g L (cos theta - cos alpha), integrated over the arc, must give
the measured mean speed. With feet, the pivots are the trailing toe and the leading heel: the arc
spans the step less the foot length, and the centre of pressure rolls the rest of the step (at
mid-stance speed, which is conservative).

    scripts/dev/kuo_bound.py                     # the gaits of docs/REPRODUCTION.md
    scripts/dev/kuo_bound.py --gait 1.44 0.966   # speed (m/s) and step length (m)
"""

from __future__ import annotations

import argparse

import numpy as np

G = 9.81
FOOT_M = 0.21          # Table 1: heel-to-toe length
GAITS = (("paper FIL mean", 1.44, 0.966, 0.044), ("paper LPD mean", 1.50, 0.762, 0.218),
         ("fil_best.yaml (E9)", 1.52, 1.065, 0.157), ("fil_seed2.yaml", 1.70, 1.19, 0.246),
         ("e13_wide_best.yaml", 1.37, 0.89, 0.104))


def _mean_speed(v_end, alpha, leg_m, roll_m, step_m):
    theta = np.linspace(-alpha, alpha, 20001)
    v2 = v_end ** 2 - 2 * G * leg_m * (np.cos(theta) - np.cos(alpha))
    t = np.trapezoid(leg_m / np.sqrt(v2), theta)
    if roll_m > 0:
        t += roll_m / np.sqrt(v_end ** 2 - 2 * G * leg_m * (1 - np.cos(alpha)))
    return step_m / t


def bound(speed_mps, step_m, leg_m, foot_m=0.0):
    """(alpha rad, transition speed m/s, C_mt bound) of a gait."""
    arc = step_m - foot_m
    alpha = np.arcsin(arc / (2 * leg_m))
    lo = np.sqrt(2 * G * leg_m * (1 - np.cos(alpha))) * (1 + 1e-9)   # the pendulum just clears the top
    hi = 10.0
    if _mean_speed(lo, alpha, leg_m, foot_m, step_m) > speed_mps:
        raise ValueError(f"{speed_mps} m/s is too slow for a {step_m} m step over a {leg_m} m leg")
    for _ in range(200):       # bisection on the transition speed
        mid = 0.5 * (lo + hi)
        if _mean_speed(mid, alpha, leg_m, foot_m, step_m) < speed_mps:
            lo = mid
        else:
            hi = mid
    v_end = 0.5 * (lo + hi)
    return alpha, v_end, 0.5 * v_end ** 2 * np.tan(alpha) ** 2 / (G * step_m)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--gait", nargs=2, type=float, metavar=("SPEED", "STEP"), help="one gait instead of the table")
    p.add_argument("--legs", nargs="+", type=float, default=[0.928, 1.0],
                   help="pendulum lengths, m (default: hip height 0.928 = thigh + shank + ankle height, "
                        "and 1.0, about the centre of mass's height)")
    a = p.parse_args()
    gaits = [("gait", a.gait[0], a.gait[1], float("nan"))] if a.gait else GAITS
    print("| gait (speed, step) | measured C_mt | " +
          " | ".join(f"point feet, L {L} m | heel-to-toe, L {L} m" for L in a.legs) + " |")
    print("|---|---|" + "---|---|" * len(a.legs))
    for name, v, d, cmt in gaits:
        cells = []
        for L in a.legs:
            for foot in (0.0, FOOT_M):
                _, v_end, c = bound(v, d, L, foot)
                cells.append(f"{c:.3f} (v {v_end:.2f})")
        print(f"| {name} ({v} m/s, {d} m) | {cmt} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
