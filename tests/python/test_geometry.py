"""Stick-figure geometry (docs/MODEL2D.md conventions)."""

import numpy as np
import pytest

from conftest import ROOT, WALK
from lrwalk_analysis.geometry import Geometry2d, stick_points
from lrwalk_analysis.kinematics import config_path_for, load_kinematics, load_terrain, terrain_path_for

ZERO = {f"q_{c}": 0.0 for c in ("torso", "hip_l", "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r")}


def test_upright_pose_with_level_feet():
    p = stick_points({**ZERO, "q_x": 1.0, "q_y": 0.928})
    assert p["knee_l"] == pytest.approx([1.0, 0.498])
    assert p["ankle_r"] == pytest.approx([1.0, 0.068])
    assert p["heel_l"] == pytest.approx([1.0 - 0.052, 0.0])
    assert p["toe_r"] == pytest.approx([1.0 + 0.158, 0.0])
    assert p["torso_top"] == pytest.approx([1.0, 1.528])


def test_angles_are_relative_and_counter_clockwise():
    # thigh forward by 0.3 rad, knee flexed by -0.3: the shank hangs vertical again
    p = stick_points({**ZERO, "q_x": 0.0, "q_y": 1.0, "q_hip_l": 0.3, "q_knee_l": -0.3})
    assert p["knee_l"] == pytest.approx([0.43 * np.sin(0.3), 1.0 - 0.43 * np.cos(0.3)])
    assert p["ankle_l"][0] == pytest.approx(p["knee_l"][0])
    # a torso angle > 0 leans the upper body back (to -x)
    assert stick_points({**ZERO, "q_x": 0.0, "q_y": 1.0, "q_torso": 0.2})["torso_top"][0] < 0


def test_feet_touch_the_terrain_where_contacts_say_so():
    kin = load_kinematics(WALK)
    ter = load_terrain(terrain_path_for(WALK))
    p = stick_points(kin)
    for point in ("heel_l", "toe_l", "heel_r", "toe_r"):
        down = kin[point].to_numpy() > 0
        ground = np.interp(p[point][down, 0], ter["x"], ter["y"])
        assert np.all(np.abs(p[point][down, 1] - ground) < 0.02), point   # penalty contact sinks mm


def _link_lengths(p):
    """Hip-knee, knee-ankle, ankle-heel and ankle-toe distances of stick_points output."""
    d = lambda a, b: np.linalg.norm(p[a] - p[b], axis=-1)
    return d("hip", "knee_l"), d("knee_l", "ankle_l"), d("ankle_l", "heel_l"), d("ankle_l", "toe_l")


def test_the_geometry_is_the_resolved_trial_config_beside_the_kinematics(tmp_path):
    import shutil

    from lrwalk_analysis.viewer import frame_data

    kin_path = tmp_path / "k.csv"
    shutil.copy(WALK, kin_path)
    # no config beside it: Table 1's geometry
    default = load_kinematics(kin_path)
    assert "geometry" not in default.attrs
    thigh, shank, heel, toe = _link_lengths(stick_points(default))
    assert thigh == pytest.approx(0.43) and shank == pytest.approx(0.43)
    # an overridden model: the drawing follows it, also through the viewer's frame sampling
    (tmp_path / "k.config.yaml").write_text(
        "# resolved trial config\nmodel:\n  thigh: {mass: 7, length: 0.5, com: 0.2, inertia: 0.1}\n"
        "  shank: {mass: 3, length: 0.4, com: 0.2, inertia: 0.05}\n"
        "  foot: {mass: 1, length: 0.25, heel_to_instep: 0.06, ankle_height: 0.07, inertia: 0.005}\n")
    kin = load_kinematics(kin_path)
    assert kin.attrs["geometry"] == Geometry2d(thigh_length_m=0.5, shank_length_m=0.4,
                                               heel_in_foot_m=(-0.06, -0.07), toe_in_foot_m=(0.19, -0.07))
    thigh, shank, heel, toe = _link_lengths(stick_points(kin))
    assert thigh == pytest.approx(0.5) and shank == pytest.approx(0.4)
    assert heel == pytest.approx(np.hypot(0.06, 0.07)) and toe == pytest.approx(np.hypot(0.19, 0.07))
    pts = np.asarray(frame_data(kin, None)["p"]).reshape(-1, 10, 2)
    assert np.linalg.norm(pts[:, 0] - pts[:, 2], axis=-1) == pytest.approx(0.5, abs=2e-4)  # hip-knee_l
    # a file that is not a resolved trial config is an error naming it
    (tmp_path / "k.config.yaml").write_text("seed: 1\n")
    with pytest.raises(ValueError, match="k.config.yaml"):
        load_kinematics(kin_path)


def test_lrwalk_eval_writes_the_config_beside_the_kinematics_with_table_1s_geometry(lrwalk_binary, tmp_path):
    import subprocess

    kin_path = tmp_path / "k.csv"
    subprocess.run([str(lrwalk_binary), "eval", str(ROOT / "configs/genotypes/step_lpd.yaml"), "-n", "1",
                    "--seed", "1", "--set", "time_cap=1", "-o", str(tmp_path / "t.csv"), "--kinematics",
                    str(kin_path)], check=True, capture_output=True)
    assert config_path_for(kin_path).read_text() == (tmp_path / "t.csv.config.yaml").read_text()
    assert load_kinematics(kin_path).attrs["geometry"] == Geometry2d()
