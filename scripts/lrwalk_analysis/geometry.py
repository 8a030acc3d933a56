"""Stick-figure points of the planar seven-link walker from its generalised coordinates
(docs/MODEL2D.md, "Conventions"): x forward, y up; the torso angle is absolute, joint angles are
relative (thigh = torso + hip, shank = thigh + knee, foot = shank + ankle); a leg link at absolute
angle a points along u(a) = (sin a, -cos a), the torso along -u(a)."""

from __future__ import annotations

import numpy as np

THIGH_LENGTH_M = 0.43
SHANK_LENGTH_M = 0.43
TORSO_DRAWN_M = 0.6        # drawn length of the upper body (its COM is 0.316 m above the hip)
HEEL_IN_FOOT_M = (-0.052, -0.068)   # heel relative to the ankle, sole level (Table 1)
TOE_IN_FOOT_M = (0.158, -0.068)

#: Point names, in the order of :func:`stick_points_array`'s second axis.
POINTS = ("hip", "torso_top", "knee_l", "ankle_l", "heel_l", "toe_l",
          "knee_r", "ankle_r", "heel_r", "toe_r")

COORDS = ("x", "y", "torso", "hip_l", "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r")


def _u(a):
    return np.stack([np.sin(a), -np.cos(a)], axis=-1)


def _rotate(a, p):
    c, s = np.cos(a), np.sin(a)
    return np.stack([c * p[0] - s * p[1], s * p[0] + c * p[1]], axis=-1)


def stick_points(q) -> dict:
    """Points of the walker for generalised coordinates ``q``: a mapping (e.g. a DataFrame) with
    columns q_x, q_y, q_torso, q_hip_l, ..., q_ankle_r, scalars or arrays. Returns
    {point name: array (..., 2)} for the names in POINTS."""
    g = {c: np.asarray(q[f"q_{c}"], dtype=float) for c in COORDS}
    hip = np.stack([g["x"], g["y"]], axis=-1)
    pts = {"hip": hip, "torso_top": hip - TORSO_DRAWN_M * _u(g["torso"])}
    for side in ("l", "r"):
        thigh = g["torso"] + g[f"hip_{side}"]
        shank = thigh + g[f"knee_{side}"]
        foot = shank + g[f"ankle_{side}"]
        knee = hip + THIGH_LENGTH_M * _u(thigh)
        ankle = knee + SHANK_LENGTH_M * _u(shank)
        pts[f"knee_{side}"] = knee
        pts[f"ankle_{side}"] = ankle
        pts[f"heel_{side}"] = ankle + _rotate(foot, HEEL_IN_FOOT_M)
        pts[f"toe_{side}"] = ankle + _rotate(foot, TOE_IN_FOOT_M)
    return pts


def stick_points_array(q) -> np.ndarray:
    """The points of :func:`stick_points` as one array (..., len(POINTS), 2)."""
    pts = stick_points(q)
    return np.stack([pts[n] for n in POINTS], axis=-2)
