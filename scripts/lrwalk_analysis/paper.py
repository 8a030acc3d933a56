"""The paper's own figures and tables (Solomon, Locascio & Hartmann 2012), as the project keeps
them in docs/paper-results.yaml, for the side-by-side columns of Tables 3-5."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import yaml

from .layout import INPUTS, NETWORKS

#: docs/paper-results.yaml of this checkout (scripts/lrwalk_analysis/ -> project root).
DEFAULT_PATH = Path(__file__).resolve().parents[2] / "docs" / "paper-results.yaml"


@dataclasses.dataclass
class PaperResults:
    table3: np.ndarray               # survival frequency, shape (16 inputs, 6 networks)
    table4: dict                     # framework -> cmt_mean, cmt_sd, cmt_best, fall_mean, ...
    table5: dict                     # framework -> {speed_mps: [mean, sd], step_length_m, ...}
    pruning_phase_generations: dict  # min, max, mean
    source: Path


def load_paper_results(path=DEFAULT_PATH) -> PaperResults:
    path = Path(path)
    with open(path) as f:
        doc = yaml.safe_load(f)
    t3 = doc["table3_survival"]
    if list(t3["inputs"]) != list(INPUTS) or list(t3["networks"]) != list(NETWORKS):
        raise ValueError(f"{path}: table3_survival inputs/networks are not in the layout's order")
    freq = np.array([t3["frequency"][inp] for inp in INPUTS], dtype=float)
    m2d = doc["model_2d"]
    return PaperResults(table3=freq, table4=m2d["table4_benchmarks"], table5=m2d["table5_gait"],
                        pruning_phase_generations=m2d["pruning_phase_generations"], source=path)
