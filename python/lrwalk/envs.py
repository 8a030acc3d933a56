"""Gymnasium environments of the 2D walker: ``lrwalk/Planar7-v0`` and its vectorised variant.

``import lrwalk.envs`` registers them; then ``gymnasium.make("lrwalk/Planar7-v0")`` or
``gymnasium.make_vec("lrwalk/Planar7-v0", num_envs=8)`` (which steps all walkers in C++, on
OpenMP threads with the GIL released).

The walker is the trial of ``lrwalk eval`` (configs/trial/*.yaml, trial/stepper.hpp) with the
controller replaced by the action:

- observation: the controller's 15 normalised sensor channels (Eq. 7 with the default
  normalisation of the 2D layout; OBSERVATION_NAMES, docs/CONTROL.md): body, stance thigh,
  inter-leg, stance/swing knee and ankle angles, their rates, and the double-stance flag, with the
  stance/swing roles of Section 2.4;
- action: the six joint torques in N m, (left hip, knee, ankle, right hip, knee, ankle), clipped
  to +-max_torque_Nm, held for frame_skip integrator steps (default 10 x 0.2 ms = 2 ms);
- reward: the hip's forward progress in the step (m) minus torque_cost_weight times the joint
  torque cost C_tau spent in it (Eq. 4, N m s): with the default 1e-3 m per N m s the paper's LPD
  budget of 3000 N m s costs 3 m of progress;
- terminated: a fall by the paper's rules (flight, hip low, torso angle, body contact, diverged);
- truncated: the torque budget spent, the time cap reached, or no progress (stall rule);
- info: hip_x_m, torque_cost_Nms, t_s, end_reason, stance (0 left, 1 right: which leg the
  stance channels describe);
- reset(seed=...): the terrain is drawn from the environment's seeded generator; options
  ``{"terrain_seed": s, "trial": i}`` give lrwalk eval's trial i of seed s instead.
"""

from __future__ import annotations

import os
from typing import Any, SupportsFloat

import gymnasium
import numpy as np
from gymnasium import spaces
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from . import END_REASONS, FALL_REASONS, _core

OBSERVATION_NAMES: tuple[str, ...] = tuple(_core.planar7_observation_names())
JOINT_NAMES = ("hip_l", "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r")
_SEED_RANGE = 2**63


def _spaces(max_torque_Nm: float) -> tuple[spaces.Box, spaces.Box]:
    obs = spaces.Box(-np.inf, np.inf, shape=(len(OBSERVATION_NAMES),), dtype=np.float64)
    act = spaces.Box(-max_torque_Nm, max_torque_Nm, shape=(len(JOINT_NAMES),), dtype=np.float64)
    return obs, act


def _config(config: str | os.PathLike[str] | None) -> str:
    return "" if config is None else os.fspath(config)


def _end(code: int) -> tuple[str, bool, bool]:
    """(reason, terminated, truncated) of an end reason code."""
    reason = END_REASONS[code]
    fell = reason in FALL_REASONS
    return reason, fell, reason != "none" and not fell


class Planar7Env(gymnasium.Env[np.ndarray, np.ndarray]):
    """The planar seven-link walker driven by its six joint torques (module docstring)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 50}

    def __init__(
        self,
        render_mode: str | None = None,
        config: str | os.PathLike[str] | None = None,
        overrides: list[str] | None = None,
        frame_skip: int = 10,
        max_torque_Nm: float = 200.0,
        torque_cost_weight: float = 1e-3,
    ) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']}")
        self.render_mode = render_mode
        self._sim = _core.Planar7Batch(
            _config(config), list(overrides or []), 1, frame_skip, max_torque_Nm, 1
        )
        self.observation_space, self.action_space = _spaces(max_torque_Nm)
        self.torque_cost_weight = torque_cost_weight
        self.dt = self._sim.dt
        self.metadata = {**self.metadata, "render_fps": round(1.0 / self.dt)}
        self._on = np.ones(1, dtype=np.uint8)
        self._x = 0.0
        self._cost = 0.0

    def _observe(self) -> tuple[np.ndarray, dict[str, Any]]:
        st = self._sim.state()
        reason, _, _ = _end(int(st["end_reason"][0]))
        info = {
            "hip_x_m": float(st["hip_x_m"][0]),
            "torque_cost_Nms": float(st["torque_cost_Nms"][0]),
            "t_s": float(st["t_s"][0]),
            "end_reason": reason,
            "stance": int(st["stance"][0]),
        }
        return np.array(st["obs"][0]), info

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        options = options or {}
        if "terrain_seed" in options:
            terrain_seed = int(options["terrain_seed"])
        else:
            terrain_seed = int(self.np_random.integers(_SEED_RANGE))
        self._sim.reset(0, terrain_seed, int(options.get("trial", 0)))
        obs, info = self._observe()
        self._x, self._cost = info["hip_x_m"], info["torque_cost_Nms"]
        return obs, info

    def step(
        self, action: np.ndarray
    ) -> tuple[np.ndarray, SupportsFloat, bool, bool, dict[str, Any]]:
        a = np.ascontiguousarray(np.asarray(action, dtype=np.float64).reshape(1, -1))
        self._sim.step(a, self._on)
        obs, info = self._observe()
        reward = (info["hip_x_m"] - self._x) - self.torque_cost_weight * (
            info["torque_cost_Nms"] - self._cost
        )
        self._x, self._cost = info["hip_x_m"], info["torque_cost_Nms"]
        _, terminated, truncated = _end(int(self._sim.state()["end_reason"][0]))
        return obs, float(reward), terminated, truncated, info

    def outcome(self) -> np.void:
        """The episode's trial outcome so far (lrwalk.OUTCOME_DTYPE): distance, C_mt, ..."""
        from . import _outcomes

        return _outcomes(self._sim.outcome(0), (1,))[0]

    def terrain(self) -> tuple[np.ndarray, np.ndarray]:
        """The episode's ground: x (m) and height (m) of the profile's points."""
        x0, dx, heights = self._sim.terrain(0)
        return x0 + dx * np.arange(len(heights)), np.array(heights)

    def render(self) -> np.ndarray | None:
        if self.render_mode != "rgb_array":
            return None
        return render_walker(self._sim, 0)


def render_walker(sim: Any, i: int, width_px: int = 480, height_px: int = 320) -> np.ndarray:
    """An RGB image (height, width, 3) of walker i and the ground around it (matplotlib, the
    stick figure of the gait viewer: lrwalk_analysis.geometry)."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from lrwalk_analysis import geometry

    q, touching, stance = sim.pose(i)
    pts = geometry.stick_points({f"q_{c}": q[k] for k, c in enumerate(geometry.COORDS)})
    x0, dx, heights = sim.terrain(i)
    hip_x, hip_y = float(q[0]), float(q[1])
    fig = Figure(figsize=(width_px / 80, height_px / 80), dpi=80)
    canvas = FigureCanvasAgg(fig)
    ax = fig.add_axes((0, 0, 1, 1))
    xs = x0 + dx * np.arange(len(heights))
    near = (xs > hip_x - 2.0) & (xs < hip_x + 2.0)
    ground_y = hip_y - 1.0
    if near.any():
        ax.fill_between(xs[near], heights[near], ground_y - 1.0, color="0.8")
        ax.plot(xs[near], heights[near], color="0.3", lw=1)
    leg = {0: "tab:blue", 1: "tab:red"}
    for side, colour in (("l", leg[0]), ("r", leg[1])):
        chain = np.array([pts[n] for n in ("hip", f"knee_{side}", f"ankle_{side}", f"heel_{side}",
                                           f"toe_{side}", f"ankle_{side}")])
        width = 3.0 if (side == "r") == bool(stance) else 2.0
        ax.plot(chain[:, 0], chain[:, 1], color=colour, lw=width, solid_capstyle="round")
    torso = np.array([pts["hip"], pts["torso_top"]])
    ax.plot(torso[:, 0], torso[:, 1], color="k", lw=4, solid_capstyle="round")
    for k, name in enumerate(("heel_l", "toe_l", "heel_r", "toe_r")):
        if touching[k]:
            ax.plot(*pts[name], "o", color="tab:green", ms=4)
    ax.set_xlim(hip_x - 1.5, hip_x + 1.5)
    ax.set_ylim(hip_y - 1.2, hip_y + 0.8)
    ax.set_aspect("equal")
    ax.axis("off")
    canvas.draw()
    image = np.asarray(canvas.buffer_rgba())[:, :, :3]
    return np.array(image)


class Planar7VectorEnv(VectorEnv[np.ndarray, np.ndarray, np.ndarray]):
    """num_envs walkers of Planar7Env stepped together in C++ (GIL released), with Gymnasium's
    next-step autoreset: the step after an episode ended resets that walker.

    threads > 1 (0: all cores) steps the walkers on OpenMP threads; one step of a walker is only
    ~20 microseconds of work, so this pays only for many walkers on otherwise idle cores (on a
    loaded machine the threads' barrier every step costs more than it saves)."""

    metadata = {"render_modes": ["rgb_array"], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(
        self,
        num_envs: int = 4,
        render_mode: str | None = None,
        config: str | os.PathLike[str] | None = None,
        overrides: list[str] | None = None,
        frame_skip: int = 10,
        max_torque_Nm: float = 200.0,
        torque_cost_weight: float = 1e-3,
        threads: int = 1,
    ) -> None:
        self.num_envs = num_envs
        self.render_mode = render_mode
        self._sim = _core.Planar7Batch(
            _config(config), list(overrides or []), num_envs, frame_skip, max_torque_Nm, threads
        )
        self.single_observation_space, self.single_action_space = _spaces(max_torque_Nm)
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self.torque_cost_weight = torque_cost_weight
        self.dt = self._sim.dt
        self._autoreset = np.zeros(num_envs, dtype=bool)
        self._x = np.zeros(num_envs)
        self._cost = np.zeros(num_envs)

    def _reset_one(self, i: int, options: dict[str, Any]) -> None:
        if "terrain_seed" in options:
            terrain_seed = int(options["terrain_seed"])
        else:
            terrain_seed = int(self.np_random.integers(_SEED_RANGE))
        self._sim.reset(i, terrain_seed, int(options.get("trial", i)))

    def _info(self, st: dict[str, np.ndarray]) -> dict[str, Any]:
        return {
            "hip_x_m": st["hip_x_m"].copy(),
            "torque_cost_Nms": st["torque_cost_Nms"].copy(),
            "t_s": st["t_s"].copy(),
            "end_reason": np.asarray(END_REASONS)[st["end_reason"]],
            "stance": st["stance"].copy(),
        }

    def reset(
        self, *, seed: int | list[int | None] | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        if isinstance(seed, list):
            seed = seed[0]
        if seed is not None:
            self._np_random, self._np_random_seed = seeding.np_random(seed)
        options = options or {}
        for i in range(self.num_envs):
            self._reset_one(i, options)
        self._autoreset[:] = False
        st = self._sim.state()
        self._x, self._cost = st["hip_x_m"].copy(), st["torque_cost_Nms"].copy()
        return np.array(st["obs"]), self._info(st)

    def step(
        self, actions: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        a = np.ascontiguousarray(np.asarray(actions, dtype=np.float64).reshape(self.num_envs, -1))
        # walkers whose episode ended at the last step start anew instead of stepping
        for i in np.flatnonzero(self._autoreset):
            self._reset_one(int(i), {})
        self._sim.step(a, (~self._autoreset).astype(np.uint8))
        st = self._sim.state()
        reward = (st["hip_x_m"] - self._x) - self.torque_cost_weight * (
            st["torque_cost_Nms"] - self._cost
        )
        reward[self._autoreset] = 0.0
        ends = [_end(int(c)) for c in st["end_reason"]]
        terminated = np.array([e[1] for e in ends]) & ~self._autoreset
        truncated = np.array([e[2] for e in ends]) & ~self._autoreset
        self._x, self._cost = st["hip_x_m"].copy(), st["torque_cost_Nms"].copy()
        self._autoreset = terminated | truncated
        return np.array(st["obs"]), reward, terminated, truncated, self._info(st)

    def render(self) -> tuple[np.ndarray, ...] | None:
        if self.render_mode != "rgb_array":
            return None
        return tuple(render_walker(self._sim, i) for i in range(self.num_envs))


def register() -> None:
    """Registers lrwalk/Planar7-v0 with Gymnasium (idempotent; done on import)."""
    if "lrwalk/Planar7-v0" not in gymnasium.registry:
        gymnasium.register(
            id="lrwalk/Planar7-v0",
            entry_point="lrwalk.envs:Planar7Env",
            vector_entry_point="lrwalk.envs:Planar7VectorEnv",
        )


register()
