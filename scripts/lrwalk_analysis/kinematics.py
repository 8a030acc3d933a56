"""Kinematics trajectories of ``lrwalk eval --kinematics K.csv`` (one row per recorded step: t,
q_*, qd_*, heel/toe contact flags, stance, double_stance, tau_*, torque_cost, hip_x; the terrain
profile beside it in K.terrain.csv), and running ``lrwalk eval`` to make them."""

from __future__ import annotations

import concurrent.futures
import dataclasses
import os
import shlex
import subprocess
from pathlib import Path

import pandas as pd
import yaml

from .rundir import Run, Stage

#: The lrwalk binary of this checkout (LRWALK_BUILD_DIR as scripts/build.sh uses it).
PROJECT_ROOT = Path(__file__).resolve().parents[2]

REQUIRED_COLUMNS = ("t", "q_x", "q_y", "q_torso", "q_hip_l", "q_knee_l", "q_ankle_l", "q_hip_r",
                    "q_knee_r", "q_ankle_r", "heel_l", "toe_l", "heel_r", "toe_r", "stance")


def default_lrwalk_binary() -> Path:
    build = os.environ.get("LRWALK_BUILD_DIR")
    return Path(build) / "lrwalk" if build else PROJECT_ROOT / "build" / "lrwalk"


def terrain_path_for(kinematics_path) -> Path:
    """Where ``lrwalk eval`` writes the terrain beside K.csv: K.terrain.csv."""
    p = Path(kinematics_path)
    return p.with_name(p.stem + ".terrain.csv") if p.suffix == ".csv" else Path(str(p) + ".terrain.csv")


def load_kinematics(path) -> pd.DataFrame:
    kin = pd.read_csv(path)
    missing = [c for c in REQUIRED_COLUMNS if c not in kin.columns]
    if missing:
        raise ValueError(f"{path}: not an lrwalk kinematics CSV (missing columns {', '.join(missing)})")
    if kin.empty:
        raise ValueError(f"{path}: no rows")
    return kin


def load_terrain(path):
    """The terrain profile (x, y) beside a kinematics file, or None if it is not there."""
    path = Path(path)
    if not path.is_file():
        return None
    ter = pd.read_csv(path)
    if not {"x", "y"} <= set(ter.columns):
        raise ValueError(f"{path}: expected columns x,y")
    return ter


def trial_config_for(run: Run, stage: Stage) -> dict:
    """The trial config a stage's trials ran with: the run's resolved ``trial:`` section with the
    stage's torque budget (each stage sets its own C_tau, Section 2.7.2)."""
    trial = dict(run.config.get("trial") or {})
    if stage.torque_budget_Nms is not None:
        trial["torque_budget"] = stage.torque_budget_Nms
    return trial


@dataclasses.dataclass
class EvalTrial:
    """One trial run by :func:`run_trials`: its lrwalk outcome row and its kinematics files."""
    seed: int
    outcome: dict             # the row of lrwalk eval's trials CSV
    kinematics: Path
    terrain: Path
    command: str

    def remove_files(self):
        for p in (self.kinematics, self.terrain, self.kinematics.with_name(f"trials_seed{self.seed}.csv"),
                  self.kinematics.with_name(f"trials_seed{self.seed}.csv.config.yaml")):
            p.unlink(missing_ok=True)


def write_trial_config(trial_config: dict, path) -> Path:
    """Writes a trial config for ``lrwalk eval --config``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("# trial config of a stage: the run's resolved trial: section, the stage's "
                    "torque budget\n" + yaml.safe_dump(trial_config, sort_keys=False))
    return path


def run_trials(binary, genotype, trial_config_path, seeds, out_dir, every=10, workers=None):
    """Runs ``lrwalk eval GENOTYPE --terrains 1 --seed S --kinematics ...`` for every seed (each
    seed is a fresh terrain), up to ``workers`` at a time, one thread each, and yields an
    EvalTrial per seed in seed order, a few at a time, so that the caller can read and delete
    each trial's files before the next batch is written. ``trial_config_path`` None: lrwalk's
    built-in trial defaults."""
    binary, genotype, out_dir = Path(binary), Path(genotype), Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    config_args = ["--config", str(trial_config_path)] if trial_config_path else []

    def one(seed):
        kin = out_dir / f"kinematics_seed{seed}.csv"
        trials = out_dir / f"trials_seed{seed}.csv"
        cmd = [str(binary), "eval", str(genotype), *config_args, "--terrains", "1", "--seed",
               str(seed), "--threads", "1", "--out", str(trials), "--kinematics", str(kin),
               "--kinematics-every", str(every)]
        res = subprocess.run(cmd, capture_output=True, text=True)
        if res.returncode != 0:
            raise RuntimeError(f"{shlex.join(cmd)} failed ({res.returncode}): {res.stderr.strip()}")
        outcome = pd.read_csv(trials).iloc[0].to_dict()
        return EvalTrial(seed=seed, outcome=outcome, kinematics=kin, terrain=terrain_path_for(kin),
                         command=shlex.join(cmd))

    workers = workers or max(1, os.cpu_count() or 1)
    seeds = list(seeds)
    batch = 2 * workers
    with concurrent.futures.ThreadPoolExecutor(max_workers=workers) as pool:
        for i in range(0, len(seeds), batch):
            yield from pool.map(one, seeds[i:i + batch])
