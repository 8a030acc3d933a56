"""The gait viewer: one self-contained HTML file (inline script and style, no network) that plays
a kinematics trajectory of ``lrwalk eval --kinematics``: the walker over its terrain, play/pause,
speed, a time scrubber, the camera following the hip, the stance foot and contact points marked,
and a live readout of time, distance, speed and torque cost.

The page's points come from :mod:`.geometry` (computed here, not in the browser), so the HTML and
the figures draw the same walker. URL options: ``gait.html?t=2.5&paused=1&speed=0.5``.

3D trials (the Flame walker: kinematics with body poses) have their own page, :mod:`.viewer3d`;
``scripts/view`` picks it from the CSV header."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from .geometry import POINTS, stick_points_array
from .viewer_common import (
    SPEED_WINDOW_S,
    common_data,
    frame_at,
    moving_average,
    sample_frames,
    trailing_speed,
    write_page,
)

__all__ = ["SPEED_WINDOW_S", "frame_at", "frame_data", "hip_screen_position", "write_html"]

#: Height of the world shown by the canvas, m, and where the hip sits (fraction of the height
#: from the top). hip_screen_position() mirrors the page's mapping for the browser test.
VIEW_HEIGHT_M = 2.6
HIP_SCREEN_Y = 0.48
LEGEND = [("walker", "upper body"), ("left", "left leg"), ("right", "right leg"),
          ("stance", "stance foot"), ("contact", "contact")]


def frame_data(kin: pd.DataFrame, terrain, rate_hz=100.0) -> dict:
    """The page's data: frames at about rate_hz (every n-th kinematics row)."""
    k, t, dt = sample_frames(kin, rate_hz)
    pts = stick_points_array(k)                       # (n, 10, 2)
    hip_x, hip_y = pts[:, 0, 0], pts[:, 0, 1]
    # camera height: the hip's height averaged over a second, so that the view does not bob
    cam_y = moving_average(hip_y, SPEED_WINDOW_S, dt)
    data = {
        **common_data(k, t, dt, trailing_speed(t, hip_x)),
        "points": list(POINTS),
        "p": np.round(pts.reshape(-1), 4).tolist(),
        "dist": np.round(hip_x - hip_x[0], 3).tolist(),
        "camy": np.round(cam_y, 4).tolist(),
        "terrain": None,
        "view": {"height_m": VIEW_HEIGHT_M, "hip_y": HIP_SCREEN_Y},
    }
    if terrain is not None:
        lo, hi = hip_x.min() - 4.0, hip_x.max() + 4.0
        ter = terrain[(terrain["x"] >= lo) & (terrain["x"] <= hi)]
        data["terrain"] = {"x": np.round(ter["x"].to_numpy(float), 4).tolist(),
                           "y": np.round(ter["y"].to_numpy(float), 4).tolist()}
    return data


def hip_screen_position(data: dict, frame: int, width: int, height: int):
    """Where the page draws the hip of a frame, in CSS pixels (the page's own mapping)."""
    s = height / data["view"]["height_m"]
    hip_y = data["p"][frame * len(data["points"]) * 2 + 1]
    return width / 2.0, height * data["view"]["hip_y"] - (hip_y - data["camy"][frame]) * s


def write_html(kin: pd.DataFrame, terrain, out, title="lrwalk gait", rate_hz=100.0) -> Path:
    return write_page(frame_data(kin, terrain, rate_hz), out, title, _SCRIPT, LEGEND)


#: The page's drawing code (viewer_common's skeleton supplies the controls and playback).
_SCRIPT = r"""
const NP = D.points.length;
const PI = {}; D.points.forEach((n, k) => PI[n] = k);
function pt(i, name) { const k = (i * NP + PI[name]) * 2; return [D.p[k], D.p[k + 1]]; }

function terrainY(x) {            // linear interpolation of the profile
  const T = D.terrain; if (!T || T.x.length < 2) return 0;
  let lo = 0, hi = T.x.length - 1;
  if (x <= T.x[lo]) return T.y[lo]; if (x >= T.x[hi]) return T.y[hi];
  while (hi - lo > 1) { const m = (lo + hi) >> 1; if (T.x[m] <= x) lo = m; else hi = m; }
  const f = (x - T.x[lo]) / (T.x[hi] - T.x[lo]); return T.y[lo] + f * (T.y[hi] - T.y[lo]);
}

function draw() {
  const i = frameAt(tSim);
  const s = H / D.view.height_m, hx = pt(i, "hip")[0], cy = D.camy[i];
  const X = x => W / 2 + (x - hx) * s, Y = y => H * D.view.hip_y - (y - cy) * s;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = C.background; ctx.fillRect(0, 0, W, H);
  const x0 = hx - W / 2 / s - 0.5, x1 = hx + W / 2 / s + 0.5;
  // terrain
  if (D.terrain) {
    const T = D.terrain; ctx.beginPath(); let first = true;
    for (let k = 0; k < T.x.length; k++) {
      if (T.x[k] < x0 - 0.2 || T.x[k] > x1 + 0.2) continue;
      if (first) { ctx.moveTo(X(T.x[k]), Y(T.y[k])); first = false; } else ctx.lineTo(X(T.x[k]), Y(T.y[k]));
    }
    ctx.lineTo(X(x1 + 0.2), H); ctx.lineTo(X(x0 - 0.2), H); ctx.closePath();
    ctx.fillStyle = C.terrain_fill; ctx.fill();
    ctx.beginPath(); first = true;
    for (let k = 0; k < T.x.length; k++) {
      if (T.x[k] < x0 - 0.2 || T.x[k] > x1 + 0.2) continue;
      if (first) { ctx.moveTo(X(T.x[k]), Y(T.y[k])); first = false; } else ctx.lineTo(X(T.x[k]), Y(T.y[k]));
    }
    ctx.strokeStyle = C.terrain_edge; ctx.lineWidth = 2; ctx.stroke();
  }
  // a tick every metre
  ctx.fillStyle = "#6b5a43"; ctx.strokeStyle = "#6b5a43"; ctx.lineWidth = 1;
  ctx.font = "11px system-ui, sans-serif"; ctx.textAlign = "center";
  for (let m = Math.ceil(x0); m <= x1; m++) {
    const gy = Y(terrainY(m)); ctx.beginPath(); ctx.moveTo(X(m), gy); ctx.lineTo(X(m), gy + 10); ctx.stroke();
    ctx.fillText(m + " m", X(m), gy + 24);
  }
  // the hip's path over the last two seconds
  ctx.beginPath();
  for (let k = Math.max(0, i - Math.round(2 / D.dt)); k <= i; k++) {
    const h = pt(k, "hip"); if (k === Math.max(0, i - Math.round(2 / D.dt))) ctx.moveTo(X(h[0]), Y(h[1])); else ctx.lineTo(X(h[0]), Y(h[1]));
  }
  ctx.strokeStyle = "rgba(228,87,46,0.25)"; ctx.lineWidth = 2; ctx.stroke();
  // the walker: far (right) leg, upper body, near (left) leg
  const contact = D.contact[i], stance = D.stance[i];
  const line = (a, b, colour, w) => { ctx.beginPath(); ctx.moveTo(X(a[0]), Y(a[1])); ctx.lineTo(X(b[0]), Y(b[1]));
    ctx.strokeStyle = colour; ctx.lineWidth = w; ctx.lineCap = "round"; ctx.stroke(); };
  function leg(side, colour) {
    const hip = pt(i, "hip"), knee = pt(i, "knee_" + side), ankle = pt(i, "ankle_" + side);
    const heel = pt(i, "heel_" + side), toe = pt(i, "toe_" + side);
    line(hip, knee, colour, 7); line(knee, ankle, colour, 6);
    ctx.beginPath(); ctx.moveTo(X(ankle[0]), Y(ankle[1])); ctx.lineTo(X(heel[0]), Y(heel[1]));
    ctx.lineTo(X(toe[0]), Y(toe[1])); ctx.closePath(); ctx.fillStyle = colour; ctx.fill();
    if (stance === (side === "r" ? 1 : 0)) { ctx.strokeStyle = C.stance; ctx.lineWidth = 3; ctx.lineJoin = "round"; ctx.stroke(); }
    const bits = side === "l" ? [1, 2] : [4, 8];
    [[heel, bits[0]], [toe, bits[1]]].forEach(([p, b]) => { if (contact & b) {
      ctx.beginPath(); ctx.arc(X(p[0]), Y(p[1]), 5, 0, 2 * Math.PI); ctx.fillStyle = C.contact; ctx.fill(); } });
  }
  leg("r", C.right);
  line(pt(i, "hip"), pt(i, "torso_top"), C.walker, 12);
  leg("l", C.left);
  const h = pt(i, "hip");
  ctx.beginPath(); ctx.arc(X(h[0]), Y(h[1]), 9, 0, 2 * Math.PI); ctx.fillStyle = C.walker; ctx.fill();
  showFrame(i, [["distance", `${D.dist[i].toFixed(2)} m`]]);
}
"""
