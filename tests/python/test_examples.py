"""The examples in examples/python run (tiny budgets) and print what they promise."""

import subprocess
import sys

import pytest

from pyapi import LPD_WINNER, ROOT, import_lrwalk

import_lrwalk()
EXAMPLES = ROOT / "examples" / "python"


def run(script, *args):
    out = subprocess.run([sys.executable, str(EXAMPLES / script), *map(str, args)],
                         capture_output=True, text=True, check=True, timeout=300)
    return out.stdout


def test_evaluate_genotype():
    out = run("evaluate_genotype.py", LPD_WINNER, "--terrains", 2, "--set", "torque_budget=300")
    assert "2 trials (seed 1)" in out and "falls" in out


def test_cma_fil(tmp_path):
    pytest.importorskip("cma")
    best = tmp_path / "best.yaml"
    out = run("cma_fil.py", "--generations", 2, "--population", 4, "--torque-budget", 100,
              "--out", best)
    assert out.count("generation") == 2 and best.is_file()


def test_gym_rollout(tmp_path):
    pytest.importorskip("gymnasium")
    frame = tmp_path / "frame.png"
    out = run("gym_rollout.py", "--steps", 50, "--frame", frame)
    assert "return" in out and frame.stat().st_size > 1000
