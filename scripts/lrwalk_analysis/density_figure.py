"""Figure 6: kinematics density over strides (Section 3.4), and its 3D twin, Figure 8 (Section
3.5.2). For each role-based angle (Figure 6's seven; Figure 8 adds the hip adduction and the torso
roll), a 2D histogram of angle against % of stride over all strides, each time slice normalised
to its most frequent state (white = most frequent), as in the paper's figures."""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd

from .strides import ROLE_ANGLES, ROLE_ANGLES_3D, kinematics_strides, stride_curves
from .style import plt, save

TITLES = {"phi_b": r"$\phi_b$ (upper body)", "phi_t_st": r"$\phi_{t,st}$ (stance thigh)",
          "phi_il": r"$\phi_{il}$ (inter-leg)", "phi_k_st": r"$\phi_{k,st}$ (stance knee)",
          "phi_k_sw": r"$\phi_{k,sw}$ (swing knee)", "phi_a_st": r"$\phi_{a,st}$ (stance ankle)",
          "phi_a_sw": r"$\phi_{a,sw}$ (swing ankle)",
          "phi_add": r"$\phi_{add}$ (hip adduction)", "phi_roll": r"$\phi_{roll}$ (upper-body roll)"}

#: Strides shorter or longer than this are not walking (a stumble, a shuffle), s.
STRIDE_RANGE_S = (0.2, 2.0)


POINTS_PER_STRIDE = 100


@dataclasses.dataclass
class StrideSet:
    """Many strides' role angles, each resampled at POINTS_PER_STRIDE phases."""
    curves: np.ndarray        # (strides, POINTS_PER_STRIDE, angles), rad
    trials: int
    roles: str
    names: tuple[str, ...] = ROLE_ANGLES   # the angles, in the curves' last axis

    @property
    def is_3d(self) -> bool:
        return self.names == ROLE_ANGLES_3D

    @property
    def strides(self) -> int:
        return len(self.curves)

    @property
    def phase(self) -> np.ndarray:
        """% of stride of every point of every stride, flat."""
        p = 100.0 * (np.arange(POINTS_PER_STRIDE) + 0.5) / POINTS_PER_STRIDE
        return np.tile(p, self.strides)

    def angle(self, name) -> np.ndarray:
        return self.curves[:, :, self.names.index(name)].reshape(-1)


def trial_strides(kin: pd.DataFrame, fell=False, roles="stride", skip_first=1) -> np.ndarray:
    """The walking strides of one trial, resampled (strides.stride_curves). The first
    ``skip_first`` strides (gait initiation) are left out, so are strides shorter or longer than
    STRIDE_RANGE_S (stumbles, shuffles) and, in a trial that fell, the last two (the fall)."""
    st = [s for s in kinematics_strides(kin)
          if STRIDE_RANGE_S[0] <= s.duration_s <= STRIDE_RANGE_S[1]][skip_first:]
    if fell:
        st = st[:-2]
    return stride_curves(kin, st, POINTS_PER_STRIDE, roles)


def stride_set(per_trial: list[np.ndarray], roles="stride") -> StrideSet:
    """The strides of several trials (each an array of trial_strides), 2D or 3D by their angles."""
    n_angles = per_trial[0].shape[-1] if per_trial else len(ROLE_ANGLES)
    names = ROLE_ANGLES_3D if n_angles == len(ROLE_ANGLES_3D) else ROLE_ANGLES
    curves = [c for c in per_trial if len(c)]
    empty = np.zeros((0, POINTS_PER_STRIDE, len(names)))
    return StrideSet(np.concatenate(curves) if curves else empty, len(per_trial), roles, names)


def collect_strides(trials: list[pd.DataFrame], fell: list[bool] | None = None, roles="stride",
                    skip_first=1) -> StrideSet:
    """The StrideSet of several trajectories (see trial_strides)."""
    fell = fell or [False] * len(trials)
    return stride_set([trial_strides(k, f, roles, skip_first) for k, f in zip(trials, fell)], roles)


def slice_normalised_histogram(phase, values, phase_bins=50, value_bins=60, value_range=None):
    """2D histogram (value_bins, phase_bins) with every phase column divided by its maximum."""
    if value_range is None:
        lo, hi = np.percentile(values, [0.5, 99.5])
        pad = 0.08 * (hi - lo) + 1e-3
        value_range = (lo - pad, hi + pad)
    h, xe, ye = np.histogram2d(phase, values, bins=[phase_bins, value_bins],
                               range=[[0.0, 100.0], value_range])
    col_max = h.max(axis=1, keepdims=True)
    h = np.divide(h, col_max, out=np.zeros_like(h), where=col_max > 0)
    return h.T, xe, ye


def plot_density(ss: StrideSet, out_dir, stem=None, subtitle=""):
    """Figure 6 (figure6_density.png/.svg) or, for a 3D trial's strides, Figure 8
    (figure8_density)."""
    stem = stem or ("figure8_density" if ss.is_3d else "figure6_density")
    cols = (len(ss.names) + 2) // 2            # one panel more for the legend
    fig, axes = plt.subplots(2, cols, figsize=(2.75 * cols, 5.2))
    for ax, name in zip(axes.flat, ss.names):
        deg = np.degrees(ss.angle(name))
        h, xe, ye = slice_normalised_histogram(ss.phase, deg)
        ax.imshow(h, origin="lower", aspect="auto", cmap="gray", vmin=0, vmax=1,
                  extent=(xe[0], xe[-1], ye[0], ye[-1]), interpolation="nearest")
        ax.set_title(TITLES[name], fontsize=9)
        ax.set_xlabel("% of stride", fontsize=8)
        ax.set_ylabel("deg", fontsize=8)
        ax.tick_params(labelsize=7)
    info = axes.flat[-1]
    info.axis("off")
    info.text(0.0, 0.9, f"{ss.strides} strides\nfrom {ss.trials} trials\n\n"
              "white: most frequent state\nof each time slice\n\n"
              + ("stance foot: the foot whose\nheel strike opens the stride" if ss.roles == "stride"
                 else "stance foot: the controller's\nstance column") + subtitle,
              va="top", fontsize=8, transform=info.transAxes)
    fig.suptitle(f"Figure {8 if ss.is_3d else 6}: {'3D ' if ss.is_3d else ''}kinematics over strides "
                 "(stride = heel strike to the other foot's heel strike)", fontsize=10)
    fig.tight_layout()
    return save(fig, out_dir, stem)
