"""The lenient C_mt readings of `lrwalk eval` (cmt_net_power, cmt_joint_net, cmt_net) equal the
same readings computed independently from the trial's kinematics (scripts/dev/cmt_readings.py)."""

import csv
import subprocess
import sys

import pandas as pd
import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "scripts" / "dev"))
from cmt_readings import READINGS, readings  # noqa: E402

FIL_BEST = ROOT / "configs" / "genotypes" / "paper2d" / "fil_best.yaml"


def test_the_eval_readings_are_those_of_the_kinematics(tmp_path, lrwalk_binary):
    t_csv, k_csv = tmp_path / "t.csv", tmp_path / "k.csv"
    subprocess.run([str(lrwalk_binary), "eval", str(FIL_BEST), "-n", "1", "--seed", "3", "-j", "1",
                    "--set", "torque_budget=150", "-o", str(t_csv), "--kinematics", str(k_csv),
                    "--kinematics-every", "1"], check=True, capture_output=True)
    trial = next(csv.DictReader(t_csv.open()))
    assert trial["fell"] == "0" and float(trial["fitness_m"]) > 1.0  # a walking trial
    weight_N = 70.06 * 9.81  # Table 1's mass
    mine = readings(pd.read_csv(k_csv), weight_N, float(trial["fitness_m"]))
    for name in READINGS:
        assert mine[name] == pytest.approx(float(trial[name]), rel=1e-3), name
    # the readings differ on a real gait, in the order the definitions imply
    r = [float(trial[n]) for n in READINGS]
    assert r[0] > r[1] > r[3] and r[0] > r[2] > r[3]
