"""ruff and mypy over the project's Python code (configured in pyproject.toml)."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(sys.executable).parent
PATHS = ["python", "scripts/lrwalk_analysis", "examples/python", "tests/python"]


def tool(name):
    path = BIN / name
    if not path.is_file():
        found = shutil.which(name)
        if found is None:
            pytest.skip(f"{name} is not installed (scripts/setup.sh installs it)")
        return found
    return str(path)


def test_ruff():
    out = subprocess.run([tool("ruff"), "check", *PATHS], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr


def test_mypy():
    out = subprocess.run([tool("mypy")], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
