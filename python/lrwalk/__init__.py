"""lrwalk from Python: genotypes, batch evaluation and single trials of the C++ core.

Every function here calls the C++ library that the ``lrwalk`` command line calls (the same trial
runner and evaluator), so a genotype, trial config and seed give the bits ``lrwalk eval`` gives.

>>> import lrwalk
>>> g = lrwalk.Genotype.load("docs/results/paper_lpd_winner_seed1.yaml")
>>> r = lrwalk.evaluate([g], seeds=[1], terrains=10)   # shape (1, 1, 10), structured
>>> r["fitness_m"].mean(), r["fell"].mean()

See docs/PYTHON.md for the whole API.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Sequence
from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt

# a wheel (pip install .) carries the terrain presets and mask files; a build of the project
# links its source tree's there (python/CMakeLists.txt)
_DATA = os.path.join(os.path.dirname(__file__), "data")
if os.path.isdir(_DATA):
    os.environ.setdefault("LRWALK_TERRAIN_DIR", os.path.join(_DATA, "terrain"))
    os.environ.setdefault("LRWALK_MASK_DIR", os.path.join(_DATA, "masks"))

from . import _core  # noqa: E402
from ._core import Genotype, InputError  # noqa: E402

__all__ = [
    "Genotype",
    "InputError",
    "OUTCOME_DTYPE",
    "END_REASONS",
    "FALL_CAUSES",
    "FALL_REASONS",
    "Elite",
    "current_elites",
    "evaluate",
    "evaluate_keys",
    "simulate",
]

#: The names of ``end_reason`` values, in the C++ enum's order (trial::EndReason).
END_REASONS: tuple[str, ...] = tuple(_core.end_reason_names())
#: The end reasons that are falls (the others are normal ends: budget, time_cap, stalled, terrain_end).
FALL_REASONS: frozenset[str] = frozenset(
    {"flight", "hip_low", "torso_angle", "body_contact", "diverged", "torso_roll"}
)
#: The names of ``fall_cause`` values, in the C++ enum's order (trial::FallCause): how a trial
#: fell (docs/MODEL3D.md and docs/MODEL2D.md "Fall causes"); a trial that did not fall ``none``.
FALL_CAUSES: tuple[str, ...] = tuple(_core.fall_cause_names())

#: One trial's outcome (the columns of ``lrwalk eval``'s trials CSV, and two more). Metrics that
#: are undefined for a trial are NaN (C_mt when the hip did not move forward, step length with
#: fewer than two alternating heel strikes, double stance before the first heel strike).
OUTCOME_DTYPE = np.dtype(
    [
        ("fitness_m", np.float64),  # distance travelled by the hip in x (Section 2.7.2), m
        ("fell", np.bool_),
        ("end_reason", "U12"),  # one of END_REASONS
        ("cmt", np.float64),  # specific mechanical cost of transport C_mt (Section 3.3), 1
        ("speed_mps", np.float64),  # mean speed, m/s
        ("step_length_m", np.float64),  # mean step length, m
        ("double_stance_pct", np.float64),  # % of time in double stance after the first strike
        ("heel_strikes", np.int32),
        ("torque_cost_Nms", np.float64),  # C_tau spent (Eq. 4), N m s
        ("sim_time_s", np.float64),  # simulated time at the end, s
        ("distance_m", np.float64),  # hip x at the end minus at the start, m
        ("positive_work_J", np.float64),  # positive work of the actuators, J
        ("fall_cause", "U14"),  # one of FALL_CAUSES
        ("stance_phases", np.int32),  # stance phases begun (touch-downs after >= 50 ms in the air)
        ("stance_breaks", np.int32),  # stance phases whose foot lost all contact briefly
        ("swing_scuffs", np.int32),  # swing-foot scuffs of the ground
        # the lenient readings of C_mt (docs/REPRODUCTION.md "The definition of C_mt"), 1:
        ("cmt_net_power", np.float64),  # int max(0, sum_j tau_j phi'_j) dt / (M g distance)
        ("cmt_joint_net", np.float64),  # sum_j max(0, int tau_j phi'_j dt) / (M g distance)
        ("cmt_net", np.float64),  # int sum_j tau_j phi'_j dt / (M g distance)
    ]
)

PathLike = str | os.PathLike[str]


def _config_path(config: PathLike | None) -> str:
    return "" if config is None else os.fspath(config)


def _overrides(overrides: Iterable[str] | dict[str, Any] | None) -> list[str]:
    if overrides is None:
        return []
    if isinstance(overrides, dict):
        return [f"{k}={v}" for k, v in overrides.items()]
    return [str(o) for o in overrides]


def _genotypes(genotypes: Genotype | Sequence[Genotype]) -> list[Genotype]:
    if isinstance(genotypes, Genotype):
        return [genotypes]
    out = list(genotypes)
    if not out:
        raise ValueError("evaluate: no genotypes")
    return out


def _outcomes(columns: dict[str, np.ndarray], shape: tuple[int, ...]) -> np.ndarray:
    out = np.empty(int(np.prod(shape)), dtype=OUTCOME_DTYPE)
    names = {"end_reason": np.asarray(END_REASONS), "fall_cause": np.asarray(FALL_CAUSES)}
    for name in OUTCOME_DTYPE.names or ():
        values = columns[name]
        out[name] = names[name][values] if name in names else values
    return out.reshape(shape)


def evaluate(
    genotypes: Genotype | Sequence[Genotype],
    seeds: int | Sequence[int] | npt.ArrayLike,
    terrains: int = 1,
    *,
    config: PathLike | None = None,
    overrides: Iterable[str] | dict[str, Any] | None = None,
    threads: int = 0,
) -> np.ndarray:
    """Evaluates every genotype on trials ``0 .. terrains-1`` of every seed, in one call.

    Trial ``i`` of seed ``s`` walks the terrain of stream ``{s, i}``: exactly the trials of
    ``lrwalk eval G --seed s --terrains N --config C --set K=V``, with the same bits.

    Args:
        genotypes: one Genotype or a sequence of them, all of one model ('2d' or '3d').
        seeds: run seed(s).
        terrains: trials per seed.
        config: a trial config file of the genotypes' model (None: the built-in defaults, as
            ``lrwalk eval`` without ``--config``), e.g. configs/trial/paper2d_fil.yaml.
        overrides: ``key=value`` strings (or a dict) as ``--set``, e.g. ``["torque_budget=1000"]``.
        threads: OpenMP threads (0: all cores or OMP_NUM_THREADS); results do not depend on it.
            The GIL is released while the trials run.

    Returns:
        A structured array of OUTCOME_DTYPE with shape (genotypes, seeds, terrains).

    Raises:
        InputError: a bad config file or override (names file, line and key).
        ValueError: genotypes of different models, or no genotypes.
    """
    gs = _genotypes(genotypes)
    seed_array = np.atleast_1d(np.asarray(seeds, dtype=np.uint64))
    if seed_array.ndim != 1:
        raise ValueError("evaluate: seeds must be an int or a 1-D sequence")
    columns = _core.evaluate(
        gs, seed_array, int(terrains), _config_path(config), _overrides(overrides), int(threads)
    )
    return _outcomes(columns, (len(gs), len(seed_array), int(terrains)))


def evaluate_keys(
    genotypes: Genotype | Sequence[Genotype],
    keys: npt.ArrayLike,
    *,
    genotype_index: npt.ArrayLike | None = None,
    key_size: int = 4,
    torque_budget_Nms: float | None = None,
    config: PathLike | None = None,
    overrides: Iterable[str] | dict[str, Any] | None = None,
    threads: int = 0,
) -> np.ndarray:
    """Evaluates tasks given by terrain stream keys, as the evolution engine does.

    Task ``t`` runs ``genotypes[genotype_index[t]]`` on the terrain of stream
    ``keys[t, :key_size]`` (parallel::EvalTask: an evolution's keys are (run seed, generation,
    individual, kind), ``lrwalk eval``'s are (seed, trial) with key_size 2).

    Args:
        genotypes: the genotypes the tasks index.
        keys: (tasks, 4) unsigned integers (unused trailing elements are ignored).
        genotype_index: which genotype each task runs (default: task t runs genotype t).
        key_size: how many key elements make the stream key, 1 to 4.
        torque_budget_Nms: C_tau of every task (default: the config's).
        config, overrides, threads: as evaluate().

    Returns:
        A 1-D structured array of OUTCOME_DTYPE, one element per task.
    """
    gs = _genotypes(genotypes)
    key_array = np.ascontiguousarray(np.asarray(keys, dtype=np.uint64))
    if key_array.ndim != 2 or key_array.shape[1] != 4:
        raise ValueError(f"evaluate_keys: keys must have shape (tasks, 4), got {key_array.shape}")
    if genotype_index is None:
        index = np.arange(len(key_array), dtype=np.int64)
    else:
        index = np.ascontiguousarray(np.asarray(genotype_index, dtype=np.int64))
    columns = _core.evaluate_keys(
        gs,
        index,
        key_array,
        int(key_size),
        torque_budget_Nms,
        _config_path(config),
        _overrides(overrides),
        int(threads),
    )
    return _outcomes(columns, (len(key_array),))


def simulate(
    genotype: Genotype,
    seed: int,
    trial: int = 0,
    *,
    config: PathLike | None = None,
    overrides: Iterable[str] | dict[str, Any] | None = None,
    every: int = 1,
) -> tuple[np.void, dict[str, np.ndarray]]:
    """Runs one trial and returns its outcome and kinematics as numpy arrays.

    The trial is trial ``trial`` of ``seed`` (what ``lrwalk eval --seed seed
    --kinematics-trial trial --kinematics-every every`` records); its outcome equals
    ``evaluate(genotype, seed, trial + 1)[0, 0, trial]``.

    Returns:
        (outcome, kinematics): outcome is one OUTCOME_DTYPE record; kinematics maps names to
        arrays with one row per recorded step (the state at the start of the step and what
        acted during it). 2D: t_s (n,), q and qd (n, 9) in the order hip x, hip y, torso, then
        left hip, knee, ankle and right hip, knee, ankle (m, rad; docs/MODEL2D.md), touching
        (n, 4) heel_l, toe_l, heel_r, toe_r, stance (0 left, 1 right), double_stance,
        torque_Nm (n, 6), torque_cost_Nms (spent before the step). 3D: t_s, hip_position_m and
        com_m (n, 3), torso_pitch_roll_yaw_rad (n, 3), touching, stance, double_stance,
        torque_Nm (n, 7), torque_cost_Nms, body_position_m (n, 9, 3), body_quaternion
        (n, 9, 4: w, x, y, z).
    """
    columns, kinematics = _core.simulate(
        genotype, int(seed), int(trial), _config_path(config), _overrides(overrides), int(every)
    )
    return _outcomes(columns, (1,))[0], dict(kinematics)


class Elite(NamedTuple):
    """One generation's elite of the stage a run is in (see current_elites)."""

    generation: int  #: over the whole run, as in generations.csv
    stage: str
    stage_generation: int
    fitness_m: float  #: its fitness in that generation, m
    roughness: float  #: the terrain-height multiplier of that generation (a curriculum's ramp; else 1)
    genotype: Genotype


def current_elites(run_dir: PathLike) -> list[Elite]:
    """The elites a running (or stopped) ``lrwalk evolve`` run's checkpoint keeps.

    Those of the current stage's last ``tournament.elites`` generations, oldest first: what
    ``lrwalk elite RUN_DIR --generation G`` writes, read by the same C++ code (the checkpoint is
    checked as for ``--resume``, and may be read while the run goes on). A finished stage's winner
    is ``best_<stage>.yaml`` (``Genotype.load``).

    Raises:
        InputError: no checkpoint, a complete run, a stage without elites yet, or a checkpoint
            that does not belong to the run's config.
    """
    stage, rows = _core.current_elites(os.fspath(run_dir))
    return [Elite(int(g), stage, int(sg), float(f), float(r), genotype) for g, sg, f, r, genotype in rows]
