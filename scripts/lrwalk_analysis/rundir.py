"""One ``lrwalk evolve`` run directory, read into plain data (docs/EVOLUTION.md, "Running,
checkpoints and resume"): the resolved ``config.yaml``, ``generations.csv``, ``pruning.csv`` and,
per stage, ``best_<stage>.yaml``, ``tournament_<stage>.csv``, ``final_<stage>.csv``.

A run may be incomplete (still running, or stopped): a stage without a winner file is reported as
not complete, and every reader returns None for a file that is not there rather than failing."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pandas as pd
import yaml

from .layout import INPUTS, NETWORKS, framework_of, parse_mask


class RunDirError(ValueError):
    """A path that is not an lrwalk run directory (or a folder of them)."""


@dataclasses.dataclass
class Stage:
    """One stage of a run: its resolved config entry and, when the stage finished, its files."""
    name: str
    index: int
    config: dict
    winner: dict | None = None            # best_<stage>.yaml (the tournament winner's genotype)
    tournament: pd.DataFrame | None = None
    final: pd.DataFrame | None = None     # final_<stage>.csv: the winner on the final terrains

    @property
    def framework(self):
        """LPD / FIL / SIL / RSIL, or None for stages the paper's tables do not list."""
        return framework_of(self.name)

    @property
    def complete(self) -> bool:
        return self.winner is not None

    @property
    def prunes(self) -> bool:
        """True for a pruning stage (its length is set by the stop rule, Section 2.7.5)."""
        return bool(self.config.get("prune"))

    @property
    def torque_budget_Nms(self):
        return self.config.get("torque_budget")

    def winner_mask(self):
        """{network: set of connected inputs} of the winner (its ``walk:`` map), or None."""
        if self.winner is None or "walk" not in self.winner:
            return None
        walk = self.winner["walk"] or {}
        return {net: set((walk.get(net) or {}).keys()) & set(INPUTS) for net in NETWORKS}


@dataclasses.dataclass
class Run:
    """A run directory of ``lrwalk evolve``."""
    path: Path
    config: dict
    stages: list[Stage]
    generations: pd.DataFrame | None
    pruning: pd.DataFrame | None
    summary: dict | None

    @property
    def label(self) -> str:
        return self.path.name

    @property
    def is_3d(self) -> bool:
        """A run of the 3D (Flame) walker: its config has a ``trial3d:`` section."""
        return bool(self.config.get("trial3d"))

    def stage(self, name: str):
        return next((s for s in self.stages if s.name == name), None)

    @property
    def stage_names(self) -> tuple[str, ...]:
        return tuple(s.name for s in self.stages)

    def pruned_mask(self):
        """The connections that survived pruning: the mask of the winner of the first stage after
        the pruning stage (post-pruning, whose masks do not change), else of the pruning stage's
        winner, else the best member's mask in the last row of pruning.csv. None for a run without
        a finished pruning stage. Returns (mask, where it came from)."""
        prune_idx = next((s.index for s in self.stages if s.prunes), None)
        if prune_idx is None:
            return None, "no pruning stage"
        for s in self.stages[prune_idx + 1:prune_idx + 2] + [self.stages[prune_idx]]:
            m = s.winner_mask()
            if m is not None:
                return m, f"best_{s.name}.yaml"
        if self.pruning is not None and len(self.pruning):
            return parse_mask(str(self.pruning["elite_mask"].iloc[-1])), "pruning.csv (last row)"
        return None, "pruning stage not finished"


def _read_csv(path: Path):
    if not path.is_file():
        return None
    df = pd.read_csv(path)
    return df


def _read_yaml(path: Path):
    if not path.is_file():
        return None
    with open(path) as f:
        return yaml.safe_load(f)


def load_run(path) -> Run:
    """Reads one run directory. Raises RunDirError if it has neither config.yaml nor
    generations.csv."""
    path = Path(path)
    if not path.is_dir():
        raise RunDirError(f"{path}: not a directory")
    config = _read_yaml(path / "config.yaml")
    generations = _read_csv(path / "generations.csv")
    if config is None and generations is None:
        raise RunDirError(f"{path}: not an lrwalk run directory (no config.yaml, no generations.csv)")
    config = config or {}
    stage_cfgs = list(config.get("stages") or [])
    if not stage_cfgs and generations is not None:
        # no config: the stages in the order generations.csv meets them
        stage_cfgs = [{"name": n} for n in dict.fromkeys(generations["stage"].astype(str))]
    stages = []
    for i, sc in enumerate(stage_cfgs):
        name = str(sc.get("name", f"stage{i}"))
        stages.append(Stage(name=name, index=i, config=dict(sc),
                            winner=_read_yaml(path / f"best_{name}.yaml"),
                            tournament=_read_csv(path / f"tournament_{name}.csv"),
                            final=_read_csv(path / f"final_{name}.csv")))
    pruning = _read_csv(path / "pruning.csv")
    if pruning is not None and pruning.empty:
        pruning = None
    return Run(path=path, config=config, stages=stages, generations=generations,
               pruning=pruning, summary=_read_yaml(path / "summary.yaml"))


def find_runs(paths) -> list[Run]:
    """Run directories from the command line: each path is a run directory, or a directory holding
    ``seed_<s>`` run directories (``lrwalk evolve`` with ``runs: N``)."""
    runs = []
    for p in map(Path, paths):
        if (p / "generations.csv").is_file() or (p / "config.yaml").is_file():
            runs.append(load_run(p))
            continue
        subs = sorted(d for d in p.glob("seed_*") if d.is_dir()) if p.is_dir() else []
        if not subs:
            raise RunDirError(f"{p}: not an lrwalk run directory nor a folder of seed_* runs")
        runs.extend(load_run(d) for d in subs)
    return runs
