"""The 3D gait viewer: one self-contained HTML file (inline script and style, no network, no
libraries) that plays a 3D trial of ``lrwalk eval --kinematics`` (the Flame walker, detected by its
body-pose columns): every body drawn as its box (:mod:`.geometry3d`) in a perspective projection
on a canvas, the camera following the pelvis from the right rear (drag to orbit, wheel to zoom),
the heightfield within a few metres of the walker as a shaded mesh, feet coloured while they touch
the ground (contact points marked, the stance sole outlined), play/pause, speed, a time scrubber
and a readout of time, hip position, torso roll/pitch/yaw, speed, torque cost and the stance leg.

The browser computes the box corners from the embedded body poses with the sizes of the trial's
model (geometry3d.Geometry3d from K.config.yaml beside the CSV; flame.yaml's without one); :func:`screen_position` mirrors the page's camera for the browser test and
the GIF (:mod:`.animation3d`). URL options: ``gait3d.html?t=1.2&paused=1&speed=0.5&az=-125&el=18&dist=2.6``
(camera azimuth and elevation in degrees, distance in m)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from . import style
from .geometry3d import BODIES, body_poses, geometry_of
from .viewer_common import (
    SPEED_WINDOW_S,
    common_data,
    frame_at,
    moving_average,
    sample_frames,
    trailing_speed,
    write_page,
)

__all__ = ["BODY_COLOURS", "CAMERA", "LIGHT", "SPEED_WINDOW_S", "camera", "frame_at", "frame_data3d",
           "project", "screen_position", "terrain_window", "write_html3d"]

#: Default camera: azimuth of the eye around the target (0 = in front, -90 = on the walker's
#: right), elevation, distance to the target and vertical field of view; the target sits
#: TARGET_BELOW_HIP_M below the (smoothed) pelvis centre and at TARGET_SCREEN_Y of the height.
CAMERA = {"az_deg": -125.0, "el_deg": 18.0, "dist_m": 2.6, "fov_deg": 40.0}
TARGET_BELOW_HIP_M = 0.3
TARGET_SCREEN_Y = 0.45
#: Heightfield drawn around the target: this far behind, ahead and to each side, m.
TERRAIN_BEHIND_M, TERRAIN_AHEAD_M, TERRAIN_SIDE_M = 2.5, 4.0, 2.0
#: Window of the moving average that steadies the camera's lateral and vertical position, s.
CAMERA_SMOOTHING_S = 1.0
#: Light direction (towards the light, world frame) of the face shading.
LIGHT = (-0.35, -0.55, 0.76)

BODY_COLOURS = {"torso": style.WALKER, "hiplink_l": style.WALKER, "hiplink_r": style.WALKER,
                "thigh_l": style.LEFT_LEG, "shank_l": style.LEFT_LEG, "foot_l": style.LEFT_LEG,
                "thigh_r": style.RIGHT_LEG, "shank_r": style.RIGHT_LEG, "foot_r": style.RIGHT_LEG}
LEGEND = [("walker", "torso, pelvis"), ("left", "left leg"), ("right", "right leg"),
          ("contact", "foot in contact"), ("stance", "stance sole")]


def frame_data3d(kin: pd.DataFrame, heightfield, rate_hz=100.0) -> dict:
    """The page's data: frames at about rate_hz (every n-th kinematics row)."""
    geometry = geometry_of(kin)  # the trial's model (K.config.yaml), else flame.yaml's
    sizes, body_points = geometry.box_size_m(), geometry.points_in_body_m()
    k, t, dt = sample_frames(kin, rate_hz)
    hip = k[["hip_x", "hip_y", "hip_z"]].to_numpy(float)
    pos, quat = body_poses(k)
    target = np.stack([hip[:, 0], moving_average(hip[:, 1], CAMERA_SMOOTHING_S, dt),
                       moving_average(hip[:, 2], CAMERA_SMOOTHING_S, dt) - TARGET_BELOW_HIP_M], -1)
    deg = lambda c: np.round(np.degrees(k[c].to_numpy(float)), 2).tolist()  # noqa: E731
    data = {
        **common_data(k, t, dt, trailing_speed(t, hip[:, 0])),
        "bodies": list(BODIES),
        "half": [[0.5 * s for s in sizes[b]] for b in BODIES],
        "body_colour": [BODY_COLOURS[b] for b in BODIES],
        "points": {n: [BODIES.index(b), list(p)] for n, (b, p) in body_points.items()},
        "pos": np.round(pos.reshape(-1), 5).tolist(),
        "quat": np.round(quat.reshape(-1), 5).tolist(),
        "hip": np.round(hip.reshape(-1), 4).tolist(),
        "target": np.round(target.reshape(-1), 4).tolist(),
        "roll": deg("torso_roll"), "pitch": deg("torso_pitch"), "yaw": deg("torso_yaw"),
        "terrain": None,
        "view": {**CAMERA, "target_y": TARGET_SCREEN_Y, "behind_m": TERRAIN_BEHIND_M,
                 "ahead_m": TERRAIN_AHEAD_M, "side_m": TERRAIN_SIDE_M, "light": list(LIGHT)},
    }
    if heightfield is not None:
        data["terrain"] = terrain_window(heightfield, hip[:, 0].min() - TERRAIN_BEHIND_M - 1.0,
                                         hip[:, 0].max() + TERRAIN_AHEAD_M + 1.0)
    return data


def terrain_window(hf, x_lo, x_hi) -> dict | None:
    """The heightfield between x_lo and x_hi as a regular grid: x0, dx, nx, y0, dy, ny and z row
    by row (y outer, x inner)."""
    i = np.flatnonzero((hf.x >= x_lo) & (hf.x <= x_hi))
    if len(i) < 2 or len(hf.y) < 2:
        return None
    xs = hf.x[i[0]:i[-1] + 1]
    z = hf.z[:, i[0]:i[-1] + 1]
    return {"x0": float(xs[0]), "dx": float(np.median(np.diff(xs))), "nx": len(xs),
            "y0": float(hf.y[0]), "dy": float(np.median(np.diff(hf.y))), "ny": len(hf.y),
            "z": np.round(z.reshape(-1), 4).tolist(), "zmin": float(z.min()), "zmax": float(z.max())}


def camera(data: dict, frame: int, height: int, view=None):
    """The page's camera of a frame: eye (3,), basis rows (right, up, forward) (3, 3) and the
    focal length in pixels for a canvas ``height`` CSS pixels high. ``view`` overrides data["view"]."""
    v = {**data["view"], **(view or {})}
    tgt = np.array(data["target"][3 * frame:3 * frame + 3])
    az, el = np.radians(v["az_deg"]), np.radians(v["el_deg"])
    eye = tgt + v["dist_m"] * np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
    fwd = (tgt - eye) / np.linalg.norm(tgt - eye)
    right = np.cross(fwd, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, fwd)
    focal = 0.5 * height / np.tan(0.5 * np.radians(v["fov_deg"]))
    return eye, np.stack([right, up, fwd]), focal


def project(eye, basis, focal, width, height, p, target_y=TARGET_SCREEN_Y):
    """Screen positions (..., 2) in CSS pixels and depths (...) of world points p (..., 3)."""
    c = (np.asarray(p, float) - eye) @ basis.T
    zc = np.maximum(c[..., 2], 1e-3)
    sx = 0.5 * width + focal * c[..., 0] / zc
    sy = target_y * height - focal * c[..., 1] / zc
    return np.stack([sx, sy], -1), c[..., 2]


def screen_position(data: dict, frame: int, p, width: int, height: int):
    """Where the page draws world point p in a frame, in CSS pixels (the page's own mapping)."""
    eye, basis, focal = camera(data, frame, height)
    xy, _ = project(eye, basis, focal, width, height, p, data["view"]["target_y"])
    return float(xy[0]), float(xy[1])


def write_html3d(kin: pd.DataFrame, heightfield, out, title="lrwalk 3D gait", rate_hz=100.0) -> Path:
    return write_page(frame_data3d(kin, heightfield, rate_hz), out, title, _SCRIPT, LEGEND, css=_CSS,
                      title_note="drag: orbit &middot; wheel: zoom &middot; R: reset camera")


#: The 3D page's additions to viewer_common's style (later rules win).
_CSS = """  canvas { cursor: grab; }
  #readout { min-width: 200px; }
  #readout b { width: 92px; }
  #title { text-align: right; }
"""

#: The page's drawing code and camera controls (viewer_common's skeleton supplies the controls
#: and playback).
_SCRIPT = r"""
const NB = D.bodies.length, V = D.view, T = D.terrain;
// faces of a box: corner indices (corner k has signs x: k&4, y: k&2, z: k&1), counter-clockwise from outside
const FACES = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]];
const FACE_N = [[-1, 0, 0], [1, 0, 0], [0, -1, 0], [0, 1, 0], [0, 0, -1], [0, 0, 1]];
const SIGNS = []; for (let k = 0; k < 8; k++) SIGNS.push([k & 4 ? 1 : -1, k & 2 ? 1 : -1, k & 1 ? 1 : -1]);
const LN = (() => { const l = V.light, n = Math.hypot(l[0], l[1], l[2]); return l.map(c => c / n); })();
let az = num("az", V.az_deg), elev = num("el", V.el_deg), dist = num("dist", V.dist_m);
const hexRgb = h => [1, 3, 5].map(k => parseInt(h.slice(k, k + 2), 16));
function shade(hex, f) { const c = hexRgb(hex).map(v => Math.max(0, Math.min(255, Math.round(v * f))));
  return `rgb(${c[0]},${c[1]},${c[2]})`; }
function mix(a, b, f) { const A = hexRgb(a), B = hexRgb(b); return A.map((v, k) => v + (B[k] - v) * f); }

function rotation(i, b) {           // body-to-world rotation matrix of body b in frame i (rows)
  const k = (i * NB + b) * 4; let w = D.quat[k], x = D.quat[k + 1], y = D.quat[k + 2], z = D.quat[k + 3];
  const n = Math.hypot(w, x, y, z); w /= n; x /= n; y /= n; z /= n;
  return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
          [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
          [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]];
}
function bodyPoint(i, b, R, l) {    // world position of body-frame point l
  const k = (i * NB + b) * 3;
  return [0, 1, 2].map(r => D.pos[k + r] + R[r][0] * l[0] + R[r][1] * l[1] + R[r][2] * l[2]);
}
function point(i, name) { const [b, l] = D.points[name]; return bodyPoint(i, b, rotation(i, b), l); }

function terrainZ(x, y) {           // bilinear height, clamped to the grid
  if (!T) return 0;
  const fi = Math.min(Math.max((x - T.x0) / T.dx, 0), T.nx - 1), fj = Math.min(Math.max((y - T.y0) / T.dy, 0), T.ny - 1);
  const i0 = Math.min(Math.floor(fi), T.nx - 2), j0 = Math.min(Math.floor(fj), T.ny - 2), a = fi - i0, b = fj - j0;
  const z = (i, j) => T.z[j * T.nx + i];
  return (1 - a) * (1 - b) * z(i0, j0) + a * (1 - b) * z(i0 + 1, j0) + (1 - a) * b * z(i0, j0 + 1) + a * b * z(i0 + 1, j0 + 1);
}

let cam = null;
function setCamera(i) {             // mirrors viewer3d.camera()
  const tg = [D.target[3 * i], D.target[3 * i + 1], D.target[3 * i + 2]];
  const a = az * Math.PI / 180, e = elev * Math.PI / 180;
  const eye = [tg[0] + dist * Math.cos(e) * Math.cos(a), tg[1] + dist * Math.cos(e) * Math.sin(a), tg[2] + dist * Math.sin(e)];
  let f = tg.map((v, k) => v - eye[k]); const fn = Math.hypot(...f); f = f.map(v => v / fn);
  let r = [f[1], -f[0], 0]; const rn = Math.hypot(...r); r = r.map(v => v / rn);      // f x z
  const u = [r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]];
  cam = { eye, r, u, f, tg, focal: 0.5 * H / Math.tan(0.5 * V.fov_deg * Math.PI / 180) };
}
function proj(p) {                  // [sx, sy, depth]; mirrors viewer3d.project()
  const d = [p[0] - cam.eye[0], p[1] - cam.eye[1], p[2] - cam.eye[2]];
  const xc = d[0] * cam.r[0] + d[1] * cam.r[1] + d[2] * cam.r[2];
  const yc = d[0] * cam.u[0] + d[1] * cam.u[1] + d[2] * cam.u[2];
  const zc = d[0] * cam.f[0] + d[1] * cam.f[1] + d[2] * cam.f[2], z = Math.max(zc, 1e-3);
  return [0.5 * W + cam.focal * xc / z, V.target_y * H - cam.focal * yc / z, zc];
}
function poly(ps) { ctx.beginPath(); ctx.moveTo(ps[0][0], ps[0][1]); for (let k = 1; k < ps.length; k++) ctx.lineTo(ps[k][0], ps[k][1]); ctx.closePath(); }

function drawTerrain() {
  const tg = cam.tg;
  const i0 = Math.max(0, Math.floor((tg[0] - V.behind_m - T.x0) / T.dx)), i1 = Math.min(T.nx - 1, Math.ceil((tg[0] + V.ahead_m - T.x0) / T.dx));
  const j0 = Math.max(0, Math.floor((tg[1] - V.side_m - T.y0) / T.dy)), j1 = Math.min(T.ny - 1, Math.ceil((tg[1] + V.side_m - T.y0) / T.dy));
  if (i1 <= i0 || j1 <= j0) return;
  const nx = i1 - i0 + 1, P = [];
  for (let j = j0; j <= j1; j++) for (let i = i0; i <= i1; i++)
    P.push(proj([T.x0 + i * T.dx, T.y0 + j * T.dy, T.z[j * T.nx + i]]));
  const zr = Math.max(T.zmax - T.zmin, 1e-6), cells = [];
  for (let j = j0; j < j1; j++) for (let i = i0; i < i1; i++) {
    const a = P[(j - j0) * nx + i - i0], b = P[(j - j0) * nx + i + 1 - i0], c = P[(j + 1 - j0) * nx + i + 1 - i0], d = P[(j + 1 - j0) * nx + i - i0];
    if (a[2] < 0.05 || b[2] < 0.05 || c[2] < 0.05 || d[2] < 0.05) continue;
    const z00 = T.z[j * T.nx + i], z10 = T.z[j * T.nx + i + 1], z01 = T.z[(j + 1) * T.nx + i], z11 = T.z[(j + 1) * T.nx + i + 1];
    // normal of the cell from its mean slopes, lambert shading, height tint, a 1 m checker
    const gx = 0.5 * (z10 - z00 + z11 - z01) / T.dx, gy = 0.5 * (z01 - z00 + z11 - z10) / T.dy, nn = Math.hypot(gx, gy, 1);
    const lam = Math.max(0, (-gx * LN[0] - gy * LN[1] + LN[2]) / nn);
    const zm = 0.25 * (z00 + z10 + z01 + z11), x = T.x0 + (i + 0.5) * T.dx, y = T.y0 + (j + 0.5) * T.dy;
    const checker = (Math.floor(x) + Math.floor(y)) & 1 ? 0.95 : 1.0;
    const base = mix(C.terrain_fill, C.terrain_edge, 0.35 * (zm - T.zmin) / zr);
    const f = (0.55 + 0.5 * lam) * checker;
    // fade out towards the edge of the drawn patch
    const fade = Math.min(1, 3 * Math.min(x - tg[0] + V.behind_m, tg[0] + V.ahead_m - x, y - tg[1] + V.side_m, tg[1] + V.side_m - y));
    cells.push([0.25 * (a[2] + b[2] + c[2] + d[2]), [a, b, c, d],
      `rgba(${Math.round(base[0] * f)},${Math.round(base[1] * f)},${Math.round(base[2] * f)},${Math.max(0, fade).toFixed(3)})`]);
  }
  cells.sort((p, r) => r[0] - p[0]);
  ctx.lineWidth = 0.6;
  for (const [, ps, col] of cells) { poly(ps); ctx.fillStyle = col; ctx.fill(); ctx.strokeStyle = col; ctx.stroke(); }
  // metre marks on the ground between the walker and the camera
  ctx.fillStyle = "#6b5a43"; ctx.font = "11px system-ui, sans-serif"; ctx.textAlign = "center";
  const ym = tg[1] - 0.8 * V.side_m;
  for (let m = Math.ceil(tg[0] - V.behind_m + 0.3); m <= tg[0] + V.ahead_m - 0.3; m++) {
    const p = proj([m, ym, terrainZ(m, ym)]); if (p[2] > 0.1) ctx.fillText(m + " m", p[0], p[1]);
  }
}

function draw() {
  const i = frameAt(tSim);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = C.background; ctx.fillRect(0, 0, W, H);
  setCamera(i);
  if (T) drawTerrain();
  // shadows: each link's axis dropped onto the ground
  const contact = D.contact[i], stance = D.stance[i];
  const P = {}; for (const n in D.points) P[n] = point(i, n);
  const sticks = [["pelvis", "torso_top", 0.15], ["hip_l", "hip_r", 0.05]];
  for (const s of ["l", "r"]) sticks.push(["hip_" + s, "knee_" + s, 0.05], ["knee_" + s, "ankle_" + s, 0.04], ["heel_" + s, "toe_" + s, 0.1]);
  ctx.strokeStyle = "rgba(40,30,20,0.16)"; ctx.lineCap = "round";
  for (const [a, b, w] of sticks) {
    const pa = proj([P[a][0], P[a][1], terrainZ(P[a][0], P[a][1]) + 0.002]), pb = proj([P[b][0], P[b][1], terrainZ(P[b][0], P[b][1]) + 0.002]);
    if (pa[2] < 0.05 || pb[2] < 0.05) continue;
    ctx.lineWidth = cam.focal * w / (0.5 * (pa[2] + pb[2])); ctx.beginPath(); ctx.moveTo(pa[0], pa[1]); ctx.lineTo(pb[0], pb[1]); ctx.stroke();
  }
  // the walker: every visible box face, far to near
  const faces = [];
  for (let b = 0; b < NB; b++) {
    const R = rotation(i, b), h = D.half[b];
    const S = SIGNS.map(s => proj(bodyPoint(i, b, R, [s[0] * h[0], s[1] * h[1], s[2] * h[2]])));
    const name = D.bodies[b], side = name.endsWith("_l") ? 0 : 1;
    const touching = name.startsWith("foot") && (contact & (side === 0 ? 3 : 12));
    const colour = touching ? C.contact : D.body_colour[b];
    FACES.forEach((fc, k) => {
      const ps = fc.map(c => S[c]);
      if (ps.some(p => p[2] < 0.05)) return;
      let area = 0; for (let m = 0; m < 4; m++) { const p = ps[m], r = ps[(m + 1) % 4]; area += p[0] * r[1] - r[0] * p[1]; }
      if (area >= 0) return;                              // facing away (screen y points down)
      const nl = FACE_N[k], nw = [0, 1, 2].map(r => R[r][0] * nl[0] + R[r][1] * nl[1] + R[r][2] * nl[2]);
      const lam = Math.max(0, nw[0] * LN[0] + nw[1] * LN[1] + nw[2] * LN[2]);
      faces.push([ps.reduce((s, p) => s + p[2], 0) / 4, ps, shade(colour, 0.62 + 0.45 * lam)]);
    });
  }
  faces.sort((p, r) => r[0] - p[0]);
  ctx.lineJoin = "round"; ctx.lineWidth = 0.8;
  for (const [, ps, col] of faces) { poly(ps); ctx.fillStyle = col; ctx.fill(); ctx.strokeStyle = "rgba(0,0,0,0.25)"; ctx.stroke(); }
  // the stance sole outlined, contact points and the pelvis marked
  const sb = D.bodies.indexOf(stance === 1 ? "foot_r" : "foot_l"), R = rotation(i, sb), h = D.half[sb];
  poly([[-1, -1], [1, -1], [1, 1], [-1, 1]].map(([sx, sy]) => proj(bodyPoint(i, sb, R, [sx * h[0], sy * h[1], -h[2]]))));
  ctx.strokeStyle = C.stance; ctx.lineWidth = 2.5; ctx.stroke();
  [["heel_l", 1], ["toe_l", 2], ["heel_r", 4], ["toe_r", 8]].forEach(([n, bit]) => { if (contact & bit) {
    const p = proj(P[n]); ctx.beginPath(); ctx.arc(p[0], p[1], 4, 0, 2 * Math.PI); ctx.fillStyle = C.contact; ctx.fill();
    ctx.strokeStyle = "#fff"; ctx.lineWidth = 1; ctx.stroke(); } });
  const pv = proj(P.pelvis); ctx.beginPath(); ctx.arc(pv[0], pv[1], 6, 0, 2 * Math.PI); ctx.fillStyle = C.walker; ctx.fill();
  // readout and controls
  const hp = [D.hip[3 * i], D.hip[3 * i + 1], D.hip[3 * i + 2]];
  showFrame(i, [["hip x", `${hp[0].toFixed(2)} m`], ["hip y, z", `${hp[1].toFixed(2)}, ${hp[2].toFixed(2)} m`],
    ["torso roll", `${D.roll[i].toFixed(1)}&deg;`], ["torso pitch", `${D.pitch[i].toFixed(1)}&deg;`],
    ["torso yaw", `${D.yaw[i].toFixed(1)}&deg;`]]);
}

let drag = null;
cv.addEventListener("pointerdown", e => { drag = [e.clientX, e.clientY, az, elev]; cv.setPointerCapture(e.pointerId); });
cv.addEventListener("pointermove", e => { if (!drag) return;
  az = drag[2] - (e.clientX - drag[0]) * 0.4; elev = Math.min(85, Math.max(-5, drag[3] + (e.clientY - drag[1]) * 0.3)); draw(); });
cv.addEventListener("pointerup", () => { drag = null; });
cv.addEventListener("wheel", e => { e.preventDefault(); dist = Math.min(12, Math.max(0.8, dist * Math.exp(e.deltaY * 0.001))); draw(); }, { passive: false });
onKey.r = onKey.R = () => { az = V.az_deg; elev = V.el_deg; dist = V.dist_m; draw(); };
"""
