"""Shared helpers of the Python-module tests: the module (tests skip when it is not built)."""

import importlib
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
GENOTYPES = ROOT / "configs" / "genotypes"
LPD_WINNER = ROOT / "docs" / "results" / "paper_lpd_winner_seed1.yaml"
FLAME = GENOTYPES / "flame_lpd.yaml"
TRIAL_3D = ROOT / "configs" / "trial" / "paper3d.yaml"


def import_lrwalk():
    """The lrwalk module of the build the .venv points at. Outside CI a test skips when it is not
    built; in CI (CI=true, which builds it) a missing module fails."""
    if os.environ.get("CI") == "true":
        return importlib.import_module("lrwalk")
    return pytest.importorskip("lrwalk", reason="the Python module lrwalk is not built")


def cli_eval(binary, genotype, seed, terrains, out, config=None, overrides=()):
    """`lrwalk eval`'s trials CSV for a genotype (binary: conftest's lrwalk_binary), as a dict of
    columns of text (the CSV's shortest round-trip numbers: float() gives the exact doubles)."""
    cmd = [str(binary), "eval", str(genotype), "--terrains", str(terrains), "--seed", str(seed),
           "--out", str(out)]
    if config is not None:
        cmd += ["--config", str(config)]
    for o in overrides:
        cmd += ["--set", o]
    subprocess.run(cmd, check=True, capture_output=True)
    lines = Path(out).read_text().splitlines()
    header = lines[0].split(",")
    rows = [line.split(",") for line in lines[1:]]
    return {name: [row[i] for row in rows] for i, name in enumerate(header)}


def same_bits(a, b):
    """Equal float64 arrays bit for bit (NaN equals NaN)."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and a.tobytes() == b.tobytes()
