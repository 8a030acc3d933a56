"""The 3D gait viewer: body-pose geometry, the self-contained page checked in headless Chromium,
the GIF, and scripts/view choosing the 2D or the 3D page from the CSV header."""

import json
import re
import subprocess

import numpy as np
import pandas as pd
import pytest
from PIL import Image

from conftest import ROOT, WALK
from lrwalk_analysis import geometry3d as g3
from lrwalk_analysis import style, view, viewer3d
from lrwalk_analysis.kinematics import kinematics_is_3d, load_heightfield, load_kinematics3d
from test_viewer import CHROMIUM, screenshot, walker_pixels


def _ry(theta):
    """Quaternion (w, x, y, z) and matrix of a rotation by theta about +y."""
    c, s = np.cos(theta), np.sin(theta)
    q = np.stack([np.cos(theta / 2), np.zeros_like(theta), np.sin(theta / 2), np.zeros_like(theta)], -1)
    m = np.zeros(theta.shape + (3, 3))
    m[..., 0, 0], m[..., 0, 2], m[..., 1, 1], m[..., 2, 0], m[..., 2, 2] = c, s, 1, -s, c
    return q, m


def synthetic_flame(seconds=1.2, dt=0.01):
    """A sagittal Flame gait built link by link from the zero pose (docs/MODEL3D.md: sagittal
    angles are rotations about -y; thigh = pitch + hip, shank = thigh + knee, foot = shank +
    ankle), with the columns of a 3D ``lrwalk eval --kinematics`` file."""
    t = np.arange(0.0, seconds, dt)
    w = 2 * np.pi / 1.0
    hip = np.stack([0.8 * t, 0.03 * np.sin(w * t), 0.62 + 0.01 * np.cos(2 * w * t)], -1)
    pitch = -0.2 + 0.03 * np.sin(2 * w * t)
    ang = {"hip_l": 0.35 * np.sin(w * t), "hip_r": -0.35 * np.sin(w * t),
           "knee_l": -0.3 * (1 + np.sin(w * t)), "knee_r": -0.3 * (1 - np.sin(w * t)),
           "ankle_l": 0.1 * np.cos(w * t), "ankle_r": -0.1 * np.cos(w * t)}
    cols = {"t": t, "hip_x": hip[:, 0], "hip_y": hip[:, 1], "hip_z": hip[:, 2],
            "com_x": hip[:, 0], "com_y": hip[:, 1], "com_z": hip[:, 2] + 0.1,
            "torso_pitch": pitch, "torso_roll": 0 * t, "torso_yaw": 0 * t, "hip_add": 0 * t}
    for s in "lr":
        cols.update({f"hip_{s}": ang[f"hip_{s}"], f"knee_{s}": ang[f"knee_{s}"],
                     f"ankle_{s}": ang[f"ankle_{s}"], f"ankle_roll_{s}": 0 * t})
    left_down = np.sin(w * t) < 0.3
    right_down = np.sin(w * t) > -0.3
    cols.update({"heel_l": left_down.astype(int), "toe_l": left_down.astype(int),
                 "heel_r": right_down.astype(int), "toe_r": right_down.astype(int),
                 "stance": np.where(left_down & ~right_down, 0, 1),
                 "double_stance": (left_down & right_down).astype(int)})
    for a in ("hip_add", "hip_l", "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r"):
        cols[f"tau_{a}"] = 0 * t
    cols["torque_cost"] = 10.0 * t
    poses = {}
    q, m = _ry(-pitch)
    poses["torso"] = (hip + m @ [0, 0, g3.TORSO_COM_M], q)
    for s, y in (("l", 0.5), ("r", -0.5)):
        poses[f"hiplink_{s}"] = (hip + m @ [0, 0.5 * y * g3.PELVIS_WIDTH_M, 0], q)
        hip_joint = hip + m @ [0, y * g3.PELVIS_WIDTH_M, 0]
        a = pitch + ang[f"hip_{s}"]
        qt, mt = _ry(-a)
        poses[f"thigh_{s}"] = (hip_joint - mt @ [0, 0, g3.THIGH_COM_M], qt)
        knee = hip_joint - mt @ [0, 0, g3.THIGH_LENGTH_M]
        a = a + ang[f"knee_{s}"]
        qs, ms = _ry(-a)
        poses[f"shank_{s}"] = (knee - ms @ [0, 0, g3.SHANK_COM_M], qs)
        ankle = knee - ms @ [0, 0, g3.SHANK_LENGTH_M]
        qf, mf = _ry(-(a + ang[f"ankle_{s}"]))
        poses[f"foot_{s}"] = (ankle + mf @ [0.5 * g3.FOOT_LENGTH_M - g3.HEEL_TO_ANKLE_M, 0,
                                            -g3.ANKLE_HEIGHT_M + 0.5 * g3.FOOT_THICKNESS_M], qf)
    for b in g3.BODIES:
        p, qq = poses[b]
        for k, c in enumerate("xyz"):
            cols[f"{b}_{c}"] = p[:, k]
        for k, c in enumerate(("qw", "qx", "qy", "qz")):
            cols[f"{b}_{c}"] = qq[:, k]
    return pd.DataFrame(cols)


def synthetic_heightfield():
    x = np.round(np.arange(-1.0, 4.01, 0.1), 2)
    y = np.round(np.arange(-2.0, 2.01, 0.1), 2)
    X, Y = np.meshgrid(x, y)
    z = 0.01 * np.sin(3 * X) * np.cos(2 * Y)
    return pd.DataFrame({"x": X.ravel(), "y": Y.ravel(), "z": np.round(z.ravel(), 5)})


@pytest.fixture(scope="module")
def k3d(tmp_path_factory):
    d = tmp_path_factory.mktemp("viewer3d")
    kin = d / "k3d.csv"
    synthetic_flame().to_csv(kin, index=False)
    synthetic_heightfield().to_csv(d / "k3d.terrain.csv", index=False)
    return kin


@pytest.fixture(scope="module")
def page(k3d):
    out = k3d.with_name("gait3d.html")
    assert view.main([str(k3d), "--out", str(out)]) == 0
    return out


def embedded_data(page):
    text = page.read_text()
    return json.loads(re.search(r'<script type="application/json" id="data">(.*?)</script>', text, re.S).group(1))


def test_poses_hold_together_at_the_joints():
    kin = synthetic_flame()
    p = g3.points(kin)
    assert np.allclose(p["pelvis"], kin[["hip_x", "hip_y", "hip_z"]].to_numpy(), atol=1e-12)
    for s in "lr":
        assert np.allclose(p[f"knee_{s}"], p[f"knee_{s}_shank"], atol=1e-12)
        assert np.allclose(p[f"ankle_{s}"], p[f"ankle_{s}_foot"], atol=1e-12)
    # every box keeps its size
    c = g3.box_corners(kin)
    for b, name in enumerate(g3.BODIES):
        assert np.linalg.norm(c[:, b, 7] - c[:, b, 0], axis=-1) == pytest.approx(np.linalg.norm(g3.BOX_SIZE_M[name]))


def test_real_3d_trial_holds_together(lrwalk_binary, tmp_path):
    kin_csv = tmp_path / "k.csv"
    subprocess.run([str(lrwalk_binary), "eval", str(ROOT / "configs/genotypes/flame_lpd.yaml"), "-c",
                    str(ROOT / "configs/trial/paper3d.yaml"), "-n", "2", "--seed", "1", "--threads", "1",
                    "-o", str(tmp_path / "f.csv"), "--kinematics", str(kin_csv), "--kinematics-trial", "1"],
                   check=True, capture_output=True, timeout=60)
    assert kinematics_is_3d(kin_csv)
    kin = load_kinematics3d(kin_csv)
    p = g3.points(kin)
    # the pelvis centre from the torso pose is the hip readout; each joint seen from both of
    # its bodies agrees to within ODE's joint drift (a wrong box offset would be centimetres)
    assert np.abs(p["pelvis"] - kin[["hip_x", "hip_y", "hip_z"]].to_numpy()).max() < 1e-6
    for s in "lr":
        assert np.abs(p[f"knee_{s}"] - p[f"knee_{s}_shank"]).max() < 2e-3
        assert np.abs(p[f"ankle_{s}"] - p[f"ankle_{s}_foot"]).max() < 2e-3
    hf = load_heightfield(kin_csv.with_name("k.terrain.csv"))
    assert hf.z.shape == (len(hf.y), len(hf.x)) and hf.x[1] - hf.x[0] == pytest.approx(0.1)
    # soles in contact are at the ground
    for n in ("heel_l", "toe_l", "heel_r", "toe_r"):
        down = kin[n].to_numpy() > 0
        gap = p[n][down, 2] - hf.height(p[n][down, 0], p[n][down, 1])
        assert np.abs(gap).max() < 0.03


def test_a_trial_of_an_overridden_model_is_drawn_with_its_resolved_config(lrwalk_binary, tmp_path):
    # longer thighs and a longer foot than flame.yaml's: the geometry comes from K.config.yaml
    kin_csv = tmp_path / "k.csv"
    subprocess.run([str(lrwalk_binary), "eval", str(ROOT / "configs/genotypes/flame_lpd.yaml"),
                    "-n", "1", "--seed", "1", "--threads", "1", "--set", "time_cap=0.3",
                    "--set", "model.thigh.length=0.36", "--set", "model.thigh.com=0.18",
                    "--set", "model.foot.length=0.24", "-o", str(tmp_path / "f.csv"),
                    "--kinematics", str(kin_csv), "--kinematics-every", "5"],
                   check=True, capture_output=True, timeout=60)
    kin = load_kinematics3d(kin_csv)
    geo = kin.attrs["geometry"]
    assert (geo.thigh_length_m, geo.thigh_com_m, geo.foot_length_m) == (0.36, 0.18, 0.24)
    assert geo.shank_length_m == g3.DEFAULT.shank_length_m
    assert g3.box_corners(kin)[0, g3.BODIES.index("foot_l"), 7, 0] - \
        g3.box_corners(kin)[0, g3.BODIES.index("foot_l"), 0, 0] == pytest.approx(0.24, abs=0.05)
    # the joints hold together with the trial's geometry, and not with flame.yaml's
    p, wrong = g3.points(kin), g3.points(kin, g3.DEFAULT)
    for s in "lr":
        assert np.abs(p[f"knee_{s}"] - p[f"knee_{s}_shank"]).max() < 2e-3
        assert np.abs(wrong[f"knee_{s}"] - wrong[f"knee_{s}_shank"]).max() > 2e-2
    # and the page embeds it
    out = tmp_path / "k.html"
    assert view.main([str(kin_csv), "--out", str(out)]) == 0
    d = embedded_data(out)
    assert d["half"][g3.BODIES.index("thigh_l")][2] == pytest.approx(0.18)
    assert d["points"]["hip_l"][1][2] == pytest.approx(0.18)


def test_the_default_geometry_is_the_built_in_flame_model(lrwalk_binary, tmp_path):
    # a resolved config of the built-in defaults gives exactly the module's defaults
    kin_csv = tmp_path / "k.csv"
    subprocess.run([str(lrwalk_binary), "eval", str(ROOT / "configs/genotypes/flame_lpd.yaml"),
                    "-n", "1", "--seed", "1", "--threads", "1", "--set", "time_cap=0.05",
                    "-o", str(tmp_path / "f.csv"), "--kinematics", str(kin_csv)],
                   check=True, capture_output=True, timeout=60)
    assert load_kinematics3d(kin_csv).attrs["geometry"] == g3.DEFAULT
    # a file that is not a resolved trial config is an error naming it
    kin_csv.with_name("k.config.yaml").write_text("seed: 1\n")
    with pytest.raises(ValueError, match="k.config.yaml"):
        load_kinematics3d(kin_csv)


def test_heightfield_reads_back_as_a_grid(k3d):
    hf = load_heightfield(k3d.with_name("k3d.terrain.csv"))
    assert hf.z.shape == (41, 51)
    assert hf.height(1.0, 0.5) == pytest.approx(0.01 * np.sin(3.0) * np.cos(1.0), abs=1e-5)


def test_page_is_self_contained_3d(page):
    text = page.read_text()
    assert not re.search(r"https?://|<script[^>]+src=|<link[^>]+href=|@import|url\(", text)
    d = embedded_data(page)
    n = len(d["t"])
    assert d["bodies"] == list(g3.BODIES) and len(d["pos"]) == n * 27 and len(d["quat"]) == n * 36
    assert d["terrain"]["nx"] * d["terrain"]["ny"] == len(d["terrain"]["z"])
    for control in ('id="play"', 'id="speed"', 'id="scrub"', 'id="readout"', "<canvas"):
        assert control in text


@pytest.mark.skipif(not CHROMIUM.exists(), reason="no /usr/bin/chromium (scripts/setup.sh installs it)")
def test_headless_chromium_draws_the_walker_at_its_pelvis(page, tmp_path):
    d = embedded_data(page)
    kin = synthetic_flame()
    t_s = 0.6
    i = viewer3d.frame_at(d, t_s)
    png = screenshot(page, f"t={t_s}&paused=1", tmp_path / "view3d.png")
    px, py = viewer3d.screen_position(d, i, g3.points(kin.iloc[[i]])["pelvis"][0], 900, 600)
    assert walker_pixels(png, (px - 6, py - 6, px + 6, py + 6)) >= 40       # the pelvis disc
    # the boxes: plenty of non-background, non-terrain pixels between torso top and feet
    img = np.asarray(Image.open(png).convert("RGB")).astype(int)
    top = viewer3d.screen_position(d, i, g3.points(kin.iloc[[i]])["torso_top"][0], 900, 600)
    x0, x1 = int(min(px, top[0])) - 40, int(max(px, top[0])) + 40
    patch = img[int(top[1]) - 5:int(py) + 200, max(0, x0):x1]
    legs = [np.array([int(c[k:k + 2], 16) for k in (1, 3, 5)]) for c in (style.LEFT_LEG, style.RIGHT_LEG)]
    blue = sum(np.sum(np.abs(patch - c * f).max(axis=-1) <= 40) for c in legs for f in (0.7, 0.9, 1.05))
    assert blue >= 200
    # nothing of the walker far from it (the top-left quarter, right of the readout)
    assert walker_pixels(png, (260, 0, 450, 120)) == 0


@pytest.mark.skipif(not CHROMIUM.exists(), reason="no /usr/bin/chromium (scripts/setup.sh installs it)")
def test_readout_shows_the_panel_values(page, tmp_path):
    user_dir = tmp_path / "chromium-dom"
    cmd = [str(CHROMIUM), "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
           "--disable-component-update", "--disable-sync", "--no-first-run", f"--user-data-dir={user_dir}",
           "--virtual-time-budget=500", "--dump-dom", f"{page.as_uri()}?t=0.5&paused=1"]
    dom = subprocess.run(cmd, check=True, capture_output=True, text=True, timeout=120).stdout
    kin = synthetic_flame()
    row = kin.iloc[50]
    assert re.search(r"<b>time</b>0\.50 s", dom)
    assert f"<b>hip x</b>{row.hip_x:.2f} m" in dom
    assert f"<b>torso pitch</b>{np.degrees(row.torso_pitch):.1f}" in dom
    assert "<b>torso roll</b>" in dom and "<b>stance</b>" in dom


def test_gif3d_has_one_frame_per_step_of_playback(k3d, tmp_path):
    out = tmp_path / "g3.gif"
    assert view.main([str(k3d), "--gif", str(out), "--gif-fps", "10", "--gif-seconds", "0.5"]) == 0
    img = Image.open(out)
    assert img.n_frames == 6 and img.size == (560, 380)
    img.seek(3)
    frame = np.asarray(img.convert("RGB")).astype(int)
    assert walker_pixels_array(frame) > 50           # the torso is in the picture


def walker_pixels_array(img):
    target = np.array([int(style.WALKER[k:k + 2], 16) for k in (1, 3, 5)])
    return int(np.sum(np.abs(img - target * 0.9).max(axis=-1) <= 50))


def test_view_picks_the_page_from_the_header(k3d, tmp_path, capsys):
    out2, out3 = tmp_path / "g2.html", tmp_path / "g3.html"
    assert view.main([str(WALK), "--out", str(out2)]) == 0
    assert view.main([str(k3d), "--out", str(out3)]) == 0
    d2, d3 = embedded_data(out2), embedded_data(out3)
    assert "bodies" not in d2 and "points" in d2 and d3["bodies"] == list(g3.BODIES)
    # a 3D header without the body poses is an error naming what is missing
    bad = tmp_path / "bad3d.csv"
    synthetic_flame().drop(columns=["foot_r_qz"]).to_csv(bad, index=False)
    assert view.main([str(bad)]) == 2
    assert "not an lrwalk 3D kinematics CSV" in capsys.readouterr().err
