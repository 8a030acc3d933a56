"""Heel strikes, strides and the role-based sensor angles of a kinematics trajectory (Figure 6,
Table 5; Section 3.4).

A heel strike is a foot touching down (heel or toe) after at least MIN_AIRBORNE_S in the air, the
rule of lrwalk's ``trial::GaitAccounting``: a shorter lift-off is a bounce of the penalty contact,
not a step. A stride runs from a heel strike to the next heel strike of the other foot; the foot
that struck at its start is the stride's stance foot. A foot striking twice in a row replaces its
own earlier strike (as the step-length count does)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd

from .geometry import stick_points
from .geometry3d import is_3d

#: A swing shorter than this is a bounce, s (trial::GaitAccounting::kMinAirborne_s).
MIN_AIRBORNE_S = 0.05

LEFT, RIGHT = 0, 1

#: The seven angles of Figure 6, in its order.
ROLE_ANGLES = ("phi_b", "phi_t_st", "phi_il", "phi_k_st", "phi_k_sw", "phi_a_st", "phi_a_sw")

#: Figure 8's angles (the 3D walker): Figure 6's seven, then the hip adduction and the torso roll
#: on the stance side (Section 4.2's sign flip, as the 3D controller senses them).
ROLE_ANGLES_3D = ROLE_ANGLES + ("phi_add", "phi_roll")


@dataclasses.dataclass(frozen=True)
class HeelStrike:
    index: int      # sample index of the touch-down
    t_s: float
    leg: int        # LEFT or RIGHT


@dataclasses.dataclass(frozen=True)
class Stride:
    start: int      # sample index of the heel strike that opens it
    end: int        # sample index of the next strike of the other foot (exclusive)
    stance: int     # the foot that struck at `start`
    t0_s: float
    t1_s: float

    @property
    def duration_s(self) -> float:
        return self.t1_s - self.t0_s


def foot_contacts(kin: pd.DataFrame):
    """(left, right) boolean arrays: a foot is down when its heel or its toe touches."""
    left = (kin["heel_l"].to_numpy() > 0) | (kin["toe_l"].to_numpy() > 0)
    right = (kin["heel_r"].to_numpy() > 0) | (kin["toe_r"].to_numpy() > 0)
    return left, right


def heel_strikes(t_s, left_down, right_down, min_airborne_s=MIN_AIRBORNE_S) -> list[HeelStrike]:
    """Touch-downs after a real swing. Both feet count as down before the first sample (a trial
    starts standing), as in trial::GaitAccounting::add_step."""
    t_s = np.asarray(t_s, dtype=float)
    found = []
    for leg, d in ((LEFT, np.asarray(left_down, bool)), (RIGHT, np.asarray(right_down, bool))):
        was = np.concatenate([[True], d[:-1]])
        lifts = np.flatnonzero(was & ~d)       # lift-offs and touch-downs alternate, lift first
        touches = np.flatnonzero(~was & d)
        airborne = t_s[touches] - t_s[lifts[:len(touches)]]
        found += [(int(i), leg) for i in touches[airborne >= min_airborne_s]]
    found.sort()                               # by sample, the left foot first (as lrwalk)
    return [HeelStrike(index=i, t_s=float(t_s[i]), leg=leg) for i, leg in found]


def strides(strikes: list[HeelStrike]) -> list[Stride]:
    """Strides between consecutive strikes of alternating feet."""
    out = []
    last = None
    for s in strikes:
        if last is not None and s.leg != last.leg:
            out.append(Stride(start=last.index, end=s.index, stance=last.leg, t0_s=last.t_s,
                              t1_s=s.t_s))
        last = s
    return out


def kinematics_heel_strikes(kin: pd.DataFrame) -> list[HeelStrike]:
    """The heel strikes of a 2D or 3D trial's kinematics."""
    return heel_strikes(kin["t"].to_numpy(), *foot_contacts(kin))


def kinematics_strides(kin: pd.DataFrame) -> list[Stride]:
    return strides(kinematics_heel_strikes(kin))


def role_angles(kin: pd.DataFrame, stance) -> pd.DataFrame:
    """Figure 6's sensor angles, rad, with ``stance`` (per sample: LEFT or RIGHT) naming the stance
    leg: phi_b = q_torso, phi_t_st = q_torso + q_hip_st (stance thigh, absolute), phi_il =
    q_hip_sw - q_hip_st, and the stance and swing knees and ankles."""
    st_right = np.asarray(stance) == RIGHT

    def by_role(joint):
        l, r = kin[f"q_{joint}_l"].to_numpy(), kin[f"q_{joint}_r"].to_numpy()
        return np.where(st_right, r, l), np.where(st_right, l, r)

    hip_st, hip_sw = by_role("hip")
    knee_st, knee_sw = by_role("knee")
    ankle_st, ankle_sw = by_role("ankle")
    torso = kin["q_torso"].to_numpy()
    return pd.DataFrame({"phi_b": torso, "phi_t_st": torso + hip_st, "phi_il": hip_sw - hip_st,
                         "phi_k_st": knee_st, "phi_k_sw": knee_sw,
                         "phi_a_st": ankle_st, "phi_a_sw": ankle_sw})


def thigh_pitch(kin: pd.DataFrame, side: str) -> np.ndarray:
    """A 3D trial's thigh pitch to gravity (side "l" or "r"), rad, from the body's pose
    quaternion as lrwalk's readout takes it (model3d::euler_of: asin of the rotation's (2, 0)
    element)."""
    w, x, y, z = (kin[f"thigh_{side}_q{c}"].to_numpy() for c in "wxyz")
    return np.arcsin(np.clip(2.0 * (x * z - w * y), -1.0, 1.0))


def role_angles3d(kin: pd.DataFrame, stance) -> pd.DataFrame:
    """Figure 8's angles of a 3D trial, rad, under the 3D controller's sensing
    (trial3d::sense): phi_b = torso pitch, phi_t_st = the stance thigh's pitch (Eq. 1), phi_il =
    swing minus stance thigh pitch (Eq. 2), the knees and ankle pitches by role, and the hip
    adduction and torso roll times -1 when the left foot is the stance foot."""
    st_right = np.asarray(stance) == RIGHT

    def by_role(left, right):
        return np.where(st_right, right, left), np.where(st_right, left, right)

    thigh_st, thigh_sw = by_role(thigh_pitch(kin, "l"), thigh_pitch(kin, "r"))
    knee_st, knee_sw = by_role(kin["knee_l"].to_numpy(), kin["knee_r"].to_numpy())
    ankle_st, ankle_sw = by_role(kin["ankle_l"].to_numpy(), kin["ankle_r"].to_numpy())
    side = np.where(st_right, 1.0, -1.0)
    return pd.DataFrame({"phi_b": kin["torso_pitch"].to_numpy(), "phi_t_st": thigh_st,
                         "phi_il": thigh_sw - thigh_st, "phi_k_st": knee_st, "phi_k_sw": knee_sw,
                         "phi_a_st": ankle_st, "phi_a_sw": ankle_sw,
                         "phi_add": side * kin["hip_add"].to_numpy(),
                         "phi_roll": side * kin["torso_roll"].to_numpy()})


def _role_angles_of(kin: pd.DataFrame):
    """(function, names) of this trial's role angles: the 2D or the 3D walker's."""
    return (role_angles3d, ROLE_ANGLES_3D) if is_3d(kin.columns) else (role_angles, ROLE_ANGLES)


def angle_names(kin: pd.DataFrame) -> tuple[str, ...]:
    """The role angles :func:`stride_curves` gives for this trial: ROLE_ANGLES (2D) or
    ROLE_ANGLES_3D."""
    return _role_angles_of(kin)[1]


def stride_curves(kin: pd.DataFrame, stride_list: list[Stride], points=100,
                  roles="stride") -> np.ndarray:
    """Each stride's role angles (:func:`angle_names` order, rad: Figure 6's seven, Figure 8's
    nine for a 3D trial) resampled at ``points`` phases (k + 0.5) / points of the stride: an array
    (strides, points, angles), every stride weighing the same. ``roles="stride"``: the foot that
    struck at the stride's start is the stance foot for the whole stride; ``roles="controller"``:
    the controller's ``stance`` column, which hands the role over only when the trailing foot
    lifts off, a little after the stride began."""
    angles, names = _role_angles_of(kin)
    out = np.empty((len(stride_list), points, len(names)))
    if not stride_list:
        return out
    t = kin["t"].to_numpy()
    frac = (np.arange(points) + 0.5) / points
    for k, s in enumerate(stride_list):
        rows = kin.iloc[s.start:s.end + 1]
        stance = (rows["stance"].to_numpy() if roles == "controller"
                  else np.full(len(rows), s.stance))
        ang = angles(rows, stance).to_numpy()
        tq = s.t0_s + frac * s.duration_s
        tt = t[s.start:s.end + 1]
        for j in range(len(names)):
            out[k, :, j] = np.interp(tq, tt, ang[:, j])
    return out


@dataclasses.dataclass
class GaitMetrics:
    """Table 5's metrics of one trial, from its kinematics (cross-check of lrwalk's own)."""
    heel_strikes: int
    strides: int
    step_length_m: float       # mean ankle-x distance between alternating strikes
    double_stance_pct: float   # % of samples after the first strike with both feet down
    speed_mps: float           # hip distance / time


def gait_metrics(kin: pd.DataFrame) -> GaitMetrics:
    t = kin["t"].to_numpy()
    left, right = foot_contacts(kin)
    hs = heel_strikes(t, left, right)
    pts = stick_points(kin)
    ankle_x = np.stack([pts["ankle_l"][:, 0], pts["ankle_r"][:, 0]], axis=1)
    lengths = []
    last = None
    for s in hs:
        if last is not None and s.leg != last.leg:
            lengths.append(abs(ankle_x[s.index, s.leg] - ankle_x[last.index, last.leg]))
        last = s
    ds = float("nan")
    if hs:
        both = (left & right)[hs[0].index:]
        ds = 100.0 * float(np.mean(both)) if len(both) else float("nan")
    hip_x = kin["hip_x"].to_numpy() if "hip_x" in kin else kin["q_x"].to_numpy()
    duration = t[-1] - t[0] if len(t) > 1 else float("nan")
    return GaitMetrics(heel_strikes=len(hs), strides=len(strides(hs)),
                       step_length_m=float(np.mean(lengths)) if lengths else float("nan"),
                       double_stance_pct=ds,
                       speed_mps=float((hip_x[-1] - hip_x[0]) / duration) if duration else float("nan"))
