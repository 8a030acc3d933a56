"""An animated GIF of a kinematics trajectory for slides (matplotlib animation, Pillow writer):
the walker over its terrain, the camera following the hip, a readout of time, distance, speed and
torque cost."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.patches import Polygon

from . import style
from .geometry import stick_points
from .style import plt
from .viewer_common import CONTACT_COLUMNS, SPEED_WINDOW_S, gif_readout, gif_rows, save_gif


def write_gif(kin: pd.DataFrame, terrain, out, fps=25, playback=1.0, max_seconds=None,
              width_m=3.2, height_m=2.0, dpi=80) -> Path:
    """Writes the GIF: one frame every playback/fps s of simulated time (playback 0.5 = slow
    motion), up to max_seconds of the trial."""
    t = kin["t"].to_numpy(float)
    rows = gif_rows(t, fps, playback, max_seconds)
    pts = stick_points(kin)
    hip = pts["hip"]
    cost = kin["torque_cost"].to_numpy(float) if "torque_cost" in kin else np.zeros(len(t))
    cam_y = pd.Series(hip[:, 1]).rolling(max(1, int(SPEED_WINDOW_S / max(float(np.median(np.diff(t))), 1e-9))),
                                         center=True, min_periods=1).mean().to_numpy()

    fig, ax = plt.subplots(figsize=(width_m * 2.0, height_m * 2.0), dpi=dpi)
    fig.subplots_adjust(0, 0, 1, 1)
    fig.patch.set_facecolor(style.BACKGROUND)
    ax.set_facecolor(style.BACKGROUND)
    ax.set_aspect("equal")
    ax.axis("off")
    if terrain is not None:
        ter = terrain[(terrain["x"] >= hip[:, 0].min() - width_m) & (terrain["x"] <= hip[:, 0].max() + width_m)]
        floor = ter["y"].min() - height_m
        ax.fill_between(ter["x"], ter["y"], floor, color=style.TERRAIN_FILL, lw=0)
        ax.plot(ter["x"], ter["y"], color=style.TERRAIN_EDGE, lw=1.5)
    legs = {}
    for side, colour in (("r", style.RIGHT_LEG), ("l", style.LEFT_LEG)):
        legs[side] = (ax.plot([], [], color=colour, lw=4, solid_capstyle="round")[0],
                      ax.add_patch(Polygon(np.zeros((3, 2)), closed=True, color=colour)))
        if side == "r":
            torso = ax.plot([], [], color=style.WALKER, lw=7, solid_capstyle="round")[0]
    hip_dot = ax.plot([], [], "o", color=style.WALKER, ms=8)[0]
    contact_dots = ax.plot([], [], "o", color=style.CONTACT, ms=5, zorder=5)[0]
    text = gif_readout(ax)

    def update(k):
        i = rows[k]
        for side, (chain, foot) in legs.items():
            xy = np.array([pts[n][i] for n in ("hip", f"knee_{side}", f"ankle_{side}")])
            chain.set_data(xy[:, 0], xy[:, 1])
            foot.set_xy(np.array([pts[f"ankle_{side}"][i], pts[f"heel_{side}"][i], pts[f"toe_{side}"][i]]))
            stance = int(kin["stance"].iloc[i]) == (1 if side == "r" else 0)
            foot.set_edgecolor(style.STANCE if stance else foot.get_facecolor())
            foot.set_linewidth(2.0 if stance else 0.0)
        torso.set_data([hip[i, 0], pts["torso_top"][i, 0]], [hip[i, 1], pts["torso_top"][i, 1]])
        hip_dot.set_data([hip[i, 0]], [hip[i, 1]])
        down = [n for n in CONTACT_COLUMNS if kin[n].iloc[i] > 0]
        contact_dots.set_data([pts[n][i, 0] for n in down], [pts[n][i, 1] for n in down])
        j = np.searchsorted(t, t[i] - SPEED_WINDOW_S)
        speed = (hip[i, 0] - hip[j, 0]) / (t[i] - t[j]) if t[i] > t[j] else 0.0
        text.set_text(f"t {t[i]:6.2f} s\ndistance {hip[i, 0] - hip[0, 0]:5.2f} m\n"
                      f"speed {speed:5.2f} m/s\ntorque cost {cost[i]:5.0f} N m s")
        ax.set_xlim(hip[i, 0] - width_m / 2, hip[i, 0] + width_m / 2)
        ax.set_ylim(cam_y[i] - 0.6 * height_m, cam_y[i] + 0.4 * height_m)
        return []

    return save_gif(fig, update, len(rows), out, fps, dpi)
