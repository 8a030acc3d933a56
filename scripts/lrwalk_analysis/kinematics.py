"""Kinematics trajectories of ``lrwalk eval --kinematics K.csv`` (one row per recorded step: t,
q_*, qd_*, heel/toe contact flags, stance, double_stance, tau_*, torque_cost, hip_x; the terrain
profile beside it in K.terrain.csv, the resolved trial config in K.config.yaml), and running
``lrwalk eval`` to make them. A 2D trial's DataFrame carries the model's segment geometry, read
from that config, in ``kin.attrs["geometry"]`` (:class:`.geometry.Geometry2d`; Table 1's when
there is no config), which :func:`.geometry.stick_points` draws with.

A 3D trial (the Flame walker) writes other columns (hip_x/y/z, torso_pitch/roll/yaw, joint angles,
the same contact flags, then each body's pose ``<body>_x.._qz``) and a heightfield ``x,y,z`` beside
it: :func:`load_kinematics3d` and :func:`load_heightfield` read those; its DataFrame carries the
body geometry of the same K.config.yaml (:class:`.geometry3d.Geometry3d`; flame.yaml's when there
is no config), which :mod:`.geometry3d` and the 3D viewer draw with."""

from __future__ import annotations

import concurrent.futures
import dataclasses
import os
import shlex
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from .geometry import Geometry2d
from .rundir import Run, Stage

#: The lrwalk binary of this checkout (LRWALK_BUILD_DIR as scripts/build.sh uses it).
PROJECT_ROOT = Path(__file__).resolve().parents[2]

REQUIRED_COLUMNS = ("t", "q_x", "q_y", "q_torso", "q_hip_l", "q_knee_l", "q_ankle_l", "q_hip_r",
                    "q_knee_r", "q_ankle_r", "heel_l", "toe_l", "heel_r", "toe_r", "stance")


#: Columns of a 3D trial's kinematics the viewer needs (plus the body poses of geometry3d.BODIES).
REQUIRED_COLUMNS_3D = ("t", "hip_x", "hip_y", "hip_z", "torso_pitch", "torso_roll", "torso_yaw",
                       "heel_l", "toe_l", "heel_r", "toe_r", "stance")


def default_lrwalk_binary() -> Path:
    build = os.environ.get("LRWALK_BUILD_DIR")
    return Path(build) / "lrwalk" if build else PROJECT_ROOT / "build" / "lrwalk"


def _path_beside(kinematics_path, suffix: str) -> Path:
    p = Path(kinematics_path)
    return p.with_name(p.stem + suffix) if p.suffix == ".csv" else Path(str(p) + suffix)


def terrain_path_for(kinematics_path) -> Path:
    """Where ``lrwalk eval`` writes the terrain beside K.csv: K.terrain.csv."""
    return _path_beside(kinematics_path, ".terrain.csv")


def config_path_for(kinematics_path) -> Path:
    """Where ``lrwalk eval`` writes the resolved trial config beside K.csv: K.config.yaml."""
    return _path_beside(kinematics_path, ".config.yaml")


def _model_section(config_path, walker: str) -> dict:
    """The ``model:`` section of a resolved trial config (ValueError naming the file if none)."""
    try:
        doc = yaml.safe_load(Path(config_path).read_text())
    except yaml.YAMLError as e:
        raise ValueError(f"{config_path}: not a YAML trial config ({e})") from e
    if not isinstance(doc, dict) or not isinstance(doc.get("model"), dict):
        raise ValueError(f"{config_path}: not a resolved {walker} trial config (no model: section)")
    return doc["model"]


def load_geometry2d(config_path) -> Geometry2d:
    """The segment geometry of a resolved 2D trial config (its ``model:`` section)."""
    return Geometry2d.from_model(_model_section(config_path, "2D"))


def load_geometry3d(config_path):
    """The body geometry (:class:`.geometry3d.Geometry3d`) of a resolved 3D trial config."""
    from .geometry3d import Geometry3d
    return Geometry3d.from_model(_model_section(config_path, "3D"))


def load_kinematics(path, config=None) -> pd.DataFrame:
    """A 2D trial's kinematics, with the geometry of ``config`` (default: K.config.yaml beside it,
    when there is one) in ``attrs["geometry"]``."""
    kin = pd.read_csv(path)
    missing = [c for c in REQUIRED_COLUMNS if c not in kin.columns]
    if missing:
        raise ValueError(f"{path}: not an lrwalk kinematics CSV (missing columns {', '.join(missing)})")
    if kin.empty:
        raise ValueError(f"{path}: no rows")
    config_path = Path(config) if config is not None else config_path_for(path)
    if config is not None or config_path.exists():
        kin.attrs["geometry"] = load_geometry2d(config_path)
    return kin


def kinematics_is_3d(path) -> bool:
    """Whether a kinematics CSV is a 3D trial's, from its header (body poses: torso_qw)."""
    from .geometry3d import is_3d
    with open(path) as f:
        return is_3d(f.readline().strip().split(","))


def load_kinematics3d(path, config=None) -> pd.DataFrame:
    """A 3D trial's kinematics, with the body geometry of ``config`` (default: K.config.yaml beside
    it, when there is one) in ``attrs["geometry"]`` (:class:`.geometry3d.Geometry3d`)."""
    from .geometry3d import BODIES
    kin = pd.read_csv(path)
    need = list(REQUIRED_COLUMNS_3D) + [f"{b}_{c}" for b in BODIES for c in ("x", "y", "z", "qw", "qx", "qy", "qz")]
    missing = [c for c in need if c not in kin.columns]
    if missing:
        raise ValueError(f"{path}: not an lrwalk 3D kinematics CSV (missing columns {', '.join(missing[:8])}"
                         f"{' ...' if len(missing) > 8 else ''})")
    if kin.empty:
        raise ValueError(f"{path}: no rows")
    config_path = Path(config) if config is not None else config_path_for(path)
    if config is not None or config_path.exists():
        kin.attrs["geometry"] = load_geometry3d(config_path)
    return kin


@dataclasses.dataclass
class Heightfield:
    """A 3D trial's terrain: z[j, i] is the height at (x[i], y[j]), m."""
    x: np.ndarray
    y: np.ndarray
    z: np.ndarray

    def height(self, px, py):
        """Bilinear height at points (px, py) (clamped to the grid), m."""
        px, py = np.asarray(px, float), np.asarray(py, float)
        fi = np.clip(np.interp(px, self.x, np.arange(len(self.x))), 0, len(self.x) - 1)
        fj = np.clip(np.interp(py, self.y, np.arange(len(self.y))), 0, len(self.y) - 1)
        i0 = np.minimum(fi.astype(int), len(self.x) - 2) if len(self.x) > 1 else np.zeros_like(fi, int)
        j0 = np.minimum(fj.astype(int), len(self.y) - 2) if len(self.y) > 1 else np.zeros_like(fj, int)
        i1, j1 = np.minimum(i0 + 1, len(self.x) - 1), np.minimum(j0 + 1, len(self.y) - 1)
        a, b = fi - i0, fj - j0
        z = self.z
        return ((1 - a) * (1 - b) * z[j0, i0] + a * (1 - b) * z[j0, i1]
                + (1 - a) * b * z[j1, i0] + a * b * z[j1, i1])


def load_heightfield(path):
    """The heightfield (long CSV x,y,z, one row per grid node) beside a 3D kinematics file, or
    None if it is not there."""
    path = Path(path)
    if not path.is_file():
        return None
    ter = pd.read_csv(path)
    if not {"x", "y", "z"} <= set(ter.columns):
        raise ValueError(f"{path}: expected columns x,y,z (a 3D heightfield)")
    grid = ter.pivot_table(index="y", columns="x", values="z", aggfunc="mean").sort_index().sort_index(axis=1)
    if grid.isna().to_numpy().any():
        raise ValueError(f"{path}: x,y,z rows do not form a full grid")
    return Heightfield(grid.columns.to_numpy(float), grid.index.to_numpy(float), grid.to_numpy(float))


def load_terrain(path):
    """The terrain profile (x, y) beside a kinematics file, or None if it is not there."""
    path = Path(path)
    if not path.is_file():
        return None
    ter = pd.read_csv(path)
    if not {"x", "y"} <= set(ter.columns):
        raise ValueError(f"{path}: expected columns x,y")
    return ter


def trial_config_for(run: Run, stage: Stage, section="trial") -> dict:
    """The trial config a stage's trials ran with: the run's resolved ``trial:`` section (or
    ``section``) with the stage's torque budget (each stage sets its own C_tau, Section 2.7.2)."""
    trial = dict(run.config.get(section) or {})
    if stage.torque_budget_Nms is not None:
        trial["torque_budget"] = stage.torque_budget_Nms
    return trial


def trial3d_config_for(run: Run, stage: Stage) -> dict:
    """The trial config a 3D stage's winner is judged with: the run's resolved ``trial3d:``
    section with the stage's torque budget, on the stage's tournament terrain (the paper's 2 %
    terrain for the curriculum, Section 3.5.2), else the stage's terrain, else the run's."""
    trial = trial_config_for(run, stage, "trial3d")
    terrain = (stage.config.get("tournament") or {}).get("terrain") or stage.config.get("terrain")
    if terrain:
        trial["terrain"] = {"preset": terrain}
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
        for p in (self.kinematics, self.terrain, config_path_for(self.kinematics),
                  self.kinematics.with_name(f"trials_seed{self.seed}.csv"),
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
