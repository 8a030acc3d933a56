"""Stick-figure geometry (docs/MODEL2D.md conventions)."""

import numpy as np
import pytest

from conftest import WALK
from lrwalk_analysis.geometry import stick_points
from lrwalk_analysis.kinematics import load_kinematics, load_terrain, terrain_path_for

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
