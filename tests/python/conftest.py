"""Shared fixtures of the Python tests: the fixture runs, the binary.

The packages (lrwalk_analysis, lrwalk) come from the project's .venv (scripts/setup.sh).
"""

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

FIXTURES = Path(__file__).resolve().parent / "fixtures"
RUN_LPD_ONLY = FIXTURES / "runs" / "lpd_only"
RUNS_PRUNED = FIXTURES / "runs" / "pruned"
RUN_3D = FIXTURES / "runs" / "flame3d"
WALK = FIXTURES / "kinematics" / "walk.csv"


@pytest.fixture
def lrwalk_binary():
    """build/lrwalk (or $LRWALK_BUILD_DIR/lrwalk); tests that run it skip when it is not built."""
    build = os.environ.get("LRWALK_BUILD_DIR")
    binary = Path(build) / "lrwalk" if build else ROOT / "build" / "lrwalk"
    if not binary.is_file():
        pytest.skip(f"{binary} not built")
    return binary
