"""Stick-figure points of the planar seven-link walker from its generalised coordinates
(docs/MODEL2D.md, "Conventions"): x forward, y up; the torso angle is absolute, joint angles are
relative (thigh = torso + hip, shank = thigh + knee, foot = shank + ankle); a leg link at absolute
angle a points along u(a) = (sin a, -cos a), the torso along -u(a). The segment lengths and the
foot come from the model a trial ran with (:meth:`Geometry2d.from_model`, the ``model:`` section of
its resolved config); the defaults are Table 1's."""

from __future__ import annotations

import dataclasses

import numpy as np

THIGH_LENGTH_M = 0.43
SHANK_LENGTH_M = 0.43
TORSO_DRAWN_M = 0.6        # drawn length of the upper body (its COM is 0.316 m above the hip)
HEEL_IN_FOOT_M = (-0.052, -0.068)   # heel relative to the ankle, sole level (Table 1)
TOE_IN_FOOT_M = (0.158, -0.068)


@dataclasses.dataclass(frozen=True)
class Geometry2d:
    """What the drawing needs of the 2D model: link lengths and the heel and toe relative to the
    ankle with the sole level (model2d/params.hpp: heel (-heel_to_instep, -ankle_height), toe
    (length - heel_to_instep, -ankle_height))."""
    thigh_length_m: float = THIGH_LENGTH_M
    shank_length_m: float = SHANK_LENGTH_M
    torso_drawn_m: float = TORSO_DRAWN_M
    heel_in_foot_m: tuple[float, float] = HEEL_IN_FOOT_M
    toe_in_foot_m: tuple[float, float] = TOE_IN_FOOT_M

    @classmethod
    def from_model(cls, model: dict | None) -> Geometry2d:
        """The geometry of a resolved ``model:`` section (lrwalk writes every key); keys it lacks
        keep Table 1's values."""
        model = model or {}
        default = cls()
        thigh = model.get("thigh") or {}
        shank = model.get("shank") or {}
        foot = model.get("foot") or {}
        instep = float(foot.get("heel_to_instep", -default.heel_in_foot_m[0]))
        height = float(foot.get("ankle_height", -default.heel_in_foot_m[1]))
        length = float(foot.get("length", default.toe_in_foot_m[0] - default.heel_in_foot_m[0]))
        return cls(thigh_length_m=float(thigh.get("length", default.thigh_length_m)),
                   shank_length_m=float(shank.get("length", default.shank_length_m)),
                   heel_in_foot_m=(-instep, -height), toe_in_foot_m=(length - instep, -height))


#: Point names, in the order of :func:`stick_points_array`'s second axis.
POINTS = ("hip", "torso_top", "knee_l", "ankle_l", "heel_l", "toe_l",
          "knee_r", "ankle_r", "heel_r", "toe_r")

COORDS = ("x", "y", "torso", "hip_l", "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r")


def _u(a):
    return np.stack([np.sin(a), -np.cos(a)], axis=-1)


def _rotate(a, p):
    c, s = np.cos(a), np.sin(a)
    return np.stack([c * p[0] - s * p[1], s * p[0] + c * p[1]], axis=-1)


def stick_points(q, geometry: Geometry2d | None = None) -> dict:
    """Points of the walker for generalised coordinates ``q``: a mapping (e.g. a DataFrame) with
    columns q_x, q_y, q_torso, q_hip_l, ..., q_ankle_r, scalars or arrays, drawn with
    ``geometry`` (None: the one a DataFrame of :func:`.kinematics.load_kinematics` carries in its
    ``attrs``, else Table 1's). Returns {point name: array (..., 2)} for the names in POINTS."""
    geo = geometry or getattr(q, "attrs", {}).get("geometry") or Geometry2d()
    g = {c: np.asarray(q[f"q_{c}"], dtype=float) for c in COORDS}
    hip = np.stack([g["x"], g["y"]], axis=-1)
    pts = {"hip": hip, "torso_top": hip - geo.torso_drawn_m * _u(g["torso"])}
    for side in ("l", "r"):
        thigh = g["torso"] + g[f"hip_{side}"]
        shank = thigh + g[f"knee_{side}"]
        foot = shank + g[f"ankle_{side}"]
        knee = hip + geo.thigh_length_m * _u(thigh)
        ankle = knee + geo.shank_length_m * _u(shank)
        pts[f"knee_{side}"] = knee
        pts[f"ankle_{side}"] = ankle
        pts[f"heel_{side}"] = ankle + _rotate(foot, geo.heel_in_foot_m)
        pts[f"toe_{side}"] = ankle + _rotate(foot, geo.toe_in_foot_m)
    return pts


def stick_points_array(q, geometry: Geometry2d | None = None) -> np.ndarray:
    """The points of :func:`stick_points` as one array (..., len(POINTS), 2)."""
    pts = stick_points(q, geometry)
    return np.stack([pts[n] for n in POINTS], axis=-2)
