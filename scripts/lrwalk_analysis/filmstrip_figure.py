"""Figure 5: a stick-figure filmstrip of one trial from gait initiation on, a frame every 0.5 s,
drawn where the walker was over its terrain (Section 3.4)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from . import style
from .geometry import stick_points
from .style import plt, save

FRAME_EVERY_S = 0.5


def frame_rows(kin: pd.DataFrame, every_s=FRAME_EVERY_S, max_frames=16) -> list[int]:
    """Row indices of the frames at t = 0, every_s, 2 every_s, ... (nearest sample)."""
    t = kin["t"].to_numpy()
    times = np.arange(t[0], t[-1] + 1e-9, every_s)[:max_frames]
    return [int(np.argmin(np.abs(t - ti))) for ti in times]


def draw_walker(ax, pts: dict, i: int, contacts=None, stance=None, lw=1.6, alpha=1.0):
    """One stick figure (sample i of stick_points output) on a matplotlib axis."""
    for side, colour in (("r", style.RIGHT_LEG), ("l", style.LEFT_LEG)):
        chain = [pts[n][i] for n in ("hip", f"knee_{side}", f"ankle_{side}")]
        ax.plot(*np.array(chain).T, color=colour, lw=lw, alpha=alpha, solid_capstyle="round")
        foot = np.array([pts[f"ankle_{side}"][i], pts[f"heel_{side}"][i], pts[f"toe_{side}"][i],
                         pts[f"ankle_{side}"][i]])
        is_stance = stance is not None and stance == (1 if side == "r" else 0)
        ax.fill(*foot.T, color=colour, alpha=alpha, lw=0)
        if is_stance:
            ax.plot(*foot.T, color=style.STANCE, lw=lw * 0.8, alpha=alpha)
    ax.plot(*np.array([pts["hip"][i], pts["torso_top"][i]]).T, color=style.WALKER, lw=lw * 1.8,
            alpha=alpha, solid_capstyle="round")
    ax.plot(*pts["hip"][i], "o", color=style.WALKER, ms=lw * 2.2, alpha=alpha)
    if contacts is not None:
        for name, down in contacts.items():
            if down:
                ax.plot(*pts[name][i], "o", color=style.CONTACT, ms=lw * 1.6, alpha=alpha)


def draw_terrain(ax, terrain, x0, x1, floor):
    ter = terrain[(terrain["x"] >= x0 - 0.2) & (terrain["x"] <= x1 + 0.2)]
    if ter.empty:
        return
    xs, ys = ter["x"].to_numpy(), ter["y"].to_numpy()
    ax.fill_between(xs, ys, floor, color=style.TERRAIN_FILL, lw=0)
    ax.plot(xs, ys, color=style.TERRAIN_EDGE, lw=1.0)


def plot_filmstrip(kin: pd.DataFrame, terrain, out_dir, stem="figure5_filmstrip", title=None,
                   every_s=FRAME_EVERY_S, columns=6, max_frames=18):
    """One panel per frame, each centred on the hip, all on the same scale: a filmstrip."""
    rows = frame_rows(kin, every_s, max_frames)
    pts = stick_points(kin)
    contact_cols = ("heel_l", "toe_l", "heel_r", "toe_r")
    n_rows = -(-len(rows) // columns)
    half_w, below, above = 0.8, 0.25, 1.75   # m around the hip's ground point
    fig, axes = plt.subplots(n_rows, columns, figsize=(1.75 * columns, 2.5 * n_rows),
                             squeeze=False, sharey=False)
    for k, ax in enumerate(axes.flat):
        if k >= len(rows):
            ax.axis("off")
            continue
        i = rows[k]
        x_hip = pts["hip"][i, 0]
        ground = min(pts[n][i, 1] for n in ("heel_l", "toe_l", "heel_r", "toe_r"))
        if terrain is not None:
            ground = float(np.interp(x_hip, terrain["x"], terrain["y"]))
            draw_terrain(ax, terrain, x_hip - half_w, x_hip + half_w, ground - below)
        contacts = {c: kin[c].iloc[i] > 0 for c in contact_cols}
        draw_walker(ax, pts, i, contacts=contacts, stance=int(kin["stance"].iloc[i]))
        ax.set_xlim(x_hip - half_w, x_hip + half_w)
        ax.set_ylim(ground - below, ground + above)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        for side in ("left", "top", "right", "bottom"):
            ax.spines[side].set_visible(False)
        ax.set_title(f"{kin['t'].iloc[i]:.1f} s   (hip x {x_hip:.1f} m)", fontsize=8, color="0.25")
    fig.suptitle(title or f"Figure 5: one frame every {every_s:g} s from gait initiation "
                 "(stance foot outlined, contacts green)", fontsize=10)
    fig.tight_layout()
    return save(fig, out_dir, stem)
