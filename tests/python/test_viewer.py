"""The gait viewer: a self-contained page, checked in headless Chromium; the GIF; scripts/view."""

import json
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from conftest import WALK
from lrwalk_analysis import style, view, viewer
from lrwalk_analysis.kinematics import load_kinematics, load_terrain, terrain_path_for

CHROMIUM = Path("/usr/bin/chromium")


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    out = tmp_path_factory.mktemp("viewer") / "gait.html"
    kin = load_kinematics(WALK)
    viewer.write_html(kin, load_terrain(terrain_path_for(WALK)), out, title="test walk")
    return out


def embedded_data(page):
    text = page.read_text()
    return json.loads(re.search(r'<script type="application/json" id="data">(.*?)</script>', text, re.S).group(1))


def test_page_is_self_contained(page):
    text = page.read_text()
    assert not re.search(r"https?://|<script[^>]+src=|<link[^>]+href=|@import|url\(", text)
    d = embedded_data(page)
    assert len(d["t"]) == len(d["camy"]) == len(d["stance"]) and d["terrain"]["x"]
    for control in ('id="play"', 'id="speed"', 'id="scrub"', 'id="readout"'):
        assert control in text


def test_data_follow_the_trajectory(page):
    d = embedded_data(page)
    kin = load_kinematics(WALK)
    i = viewer.frame_at(d, 4.0)
    assert d["t"][i] == pytest.approx(4.0, abs=0.006)
    row = kin.iloc[int(np.argmin(np.abs(kin["t"] - d["t"][i])))]
    assert d["dist"][i] == pytest.approx(row.q_x - kin.q_x.iloc[0], abs=1e-3)
    assert d["cost"][i] == pytest.approx(row.torque_cost, abs=0.1)
    assert 0.8 < d["speed"][i] < 2.5


def walker_pixels(png, box):
    img = np.asarray(Image.open(png).convert("RGB")).astype(int)
    x0, y0, x1, y1 = (int(v) for v in box)
    patch = img[max(0, y0):y1, max(0, x0):x1]
    target = np.array([int(style.WALKER[k:k + 2], 16) for k in (1, 3, 5)])
    return int(np.sum(np.all(np.abs(patch - target) <= 30, axis=-1)))


def screenshot(page, query, out, size=(900, 600)):
    user_dir = out.parent / f"chromium-{out.stem}"
    cmd = [str(CHROMIUM), "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
           "--disable-component-update", "--disable-sync", "--no-first-run", "--hide-scrollbars",
           f"--user-data-dir={user_dir}", f"--screenshot={out}", f"--window-size={size[0]},{size[1]}",
           f"{page.as_uri()}?{query}"]
    subprocess.run(cmd, check=True, capture_output=True, timeout=120)
    shutil.rmtree(user_dir, ignore_errors=True)
    assert Image.open(out).size == size
    return out


@pytest.mark.skipif(not CHROMIUM.exists(), reason="no /usr/bin/chromium (scripts/setup.sh installs it)")
@pytest.mark.parametrize("t_s", [0.0, 3.0, 6.5])
def test_headless_chromium_shows_the_walker_at_the_hip(page, tmp_path, t_s):
    d = embedded_data(page)
    png = screenshot(page, f"t={t_s}&paused=1", tmp_path / f"view_{t_s}.png")
    hx, hy = viewer.hip_screen_position(d, viewer.frame_at(d, t_s), 900, 600)
    assert walker_pixels(png, (hx - 8, hy - 8, hx + 8, hy + 8)) >= 60      # the hip disc
    # and not far from the walker (left third of the canvas, above the controls)
    assert walker_pixels(png, (0, 150, 300, 540)) == 0


def readout_time(page, query, tmp_path):
    """The time the page's readout shows after 2.5 s of (virtual) time in headless Chromium."""
    user_dir = tmp_path / "chromium-dom"
    cmd = [str(CHROMIUM), "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
           "--disable-component-update", "--disable-sync", "--no-first-run", f"--user-data-dir={user_dir}",
           "--virtual-time-budget=2500", "--dump-dom", f"{page.as_uri()}?{query}"]
    dom = subprocess.run(cmd, check=True, capture_output=True, text=True, timeout=120).stdout
    shutil.rmtree(user_dir, ignore_errors=True)
    return float(re.search(r'<div id="readout"><b>time</b>([0-9.]+) s', dom).group(1))


@pytest.mark.skipif(not CHROMIUM.exists(), reason="no /usr/bin/chromium (scripts/setup.sh installs it)")
def test_page_plays_and_pauses(page, tmp_path):
    assert readout_time(page, "paused=1&t=2.5", tmp_path) == pytest.approx(2.5, abs=0.011)
    # playing: time moves on. Headless Chromium's animation frames under virtual time can stall
    # on a loaded machine, so give it a few tries before calling the page broken.
    assert any(readout_time(page, "t=2.5", tmp_path) > 2.5 for _ in range(4))


def test_gif_has_one_frame_per_step_of_playback(tmp_path):
    kin = load_kinematics(WALK)
    out = tmp_path / "gait.gif"
    from lrwalk_analysis.animation import write_gif
    write_gif(kin, load_terrain(terrain_path_for(WALK)), out, fps=10, max_seconds=0.9)
    img = Image.open(out)
    assert img.n_frames == 10 and img.size == (512, 320)


def test_view_cli_writes_the_page_and_reports_a_bad_file(tmp_path, capsys):
    out = tmp_path / "g.html"
    assert view.main([str(WALK), "--out", str(out)]) == 0 and out.stat().st_size > 10_000
    bad = tmp_path / "bad.csv"
    bad.write_text("a,b\n1,2\n")
    assert view.main([str(bad)]) == 2
    assert "not an lrwalk kinematics CSV" in capsys.readouterr().err
