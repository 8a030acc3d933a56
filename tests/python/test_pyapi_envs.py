"""lrwalk/Planar7-v0: Gymnasium's env checker, seeded terrains, the trial's rules and accounting
(the environment is the trial's stepper), rendering, and the vectorised variant."""

import numpy as np
import pytest

from pyapi import import_lrwalk

import_lrwalk()
gymnasium = pytest.importorskip("gymnasium")
from gymnasium.utils.env_checker import check_env  # noqa: E402

import lrwalk.envs  # noqa: E402


def test_passes_the_gymnasium_env_checker():
    env = gymnasium.make("lrwalk/Planar7-v0", render_mode="rgb_array")
    check_env(env.unwrapped, skip_render_check=False)


def test_reset_seed_gives_the_same_terrain_and_episode():
    env = lrwalk.envs.Planar7Env()
    actions = np.random.default_rng(0).uniform(-50, 50, size=(40, 6))

    def episode(seed):
        obs, _ = env.reset(seed=seed)
        out = [obs]
        for a in actions:
            obs, reward, term, trunc, _ = env.step(a)
            out.append(np.append(obs, reward))
            if term or trunc:
                break
        return np.concatenate([*out, env.terrain()[1]])

    a, b, c = episode(5), episode(5), episode(6)
    assert a.tobytes() == b.tobytes()
    assert a.tobytes() != c.tobytes()  # another terrain
    # lrwalk eval's trial i of seed s walks the same ground
    env.reset(options={"terrain_seed": 4, "trial": 2})
    x, h = env.terrain()
    env.reset(options={"terrain_seed": 4, "trial": 3})
    assert not np.array_equal(env.terrain()[1], h)


def test_episode_follows_the_trial_rules_and_accounting():
    env = lrwalk.envs.Planar7Env(overrides=["torque_budget=20"])
    env.reset(options={"terrain_seed": 1, "trial": 0})
    total, cost_weight = 0.0, env.torque_cost_weight
    while True:
        # constant torques: hips apart, knees and ankles stiff enough to stand a while
        obs, reward, terminated, truncated, info = env.step(np.array([30.0, 0, 0, -30.0, 0, 0]))
        total += reward
        if terminated or truncated:
            break
    outcome = env.outcome()
    assert outcome["fell"] == terminated and truncated != terminated
    assert info["end_reason"] == outcome["end_reason"]
    if truncated:
        assert outcome["end_reason"] in ("budget", "time_cap", "stalled")
    # the reward adds up to progress minus the weighted torque cost (Eq. 4)
    assert total == pytest.approx(outcome["distance_m"] - cost_weight * outcome["torque_cost_Nms"],
                                  abs=1e-9)
    # constant torques of 60 N m in all: the cost grows at 60 N m s per s
    assert outcome["torque_cost_Nms"] == pytest.approx(60.0 * outcome["sim_time_s"], rel=1e-9)
    # stepping an ended episode changes nothing
    before = env.outcome().tobytes()
    env.step(np.zeros(6))
    assert env.outcome().tobytes() == before


def test_actions_are_clipped_and_nan_is_no_torque():
    env = lrwalk.envs.Planar7Env(max_torque_Nm=10.0)
    env.reset(seed=1)
    env.step(np.full(6, 1e6))
    assert env.outcome()["torque_cost_Nms"] == pytest.approx(6 * 10.0 * env.dt, rel=1e-9)
    env.reset(seed=1)
    env.step(np.full(6, np.nan))
    assert env.outcome()["torque_cost_Nms"] == 0.0


def test_render_draws_the_walker():
    env = lrwalk.envs.Planar7Env(render_mode="rgb_array")
    env.reset(seed=2)
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    # the torso is drawn in black on a white background; the ground in grey
    assert (frame.sum(axis=2) < 60).sum() > 50
    assert (frame.sum(axis=2) > 700).sum() > frame.shape[0] * frame.shape[1] / 4


def test_vector_env_matches_single_envs_and_autoresets():
    n = 3
    venv = gymnasium.make_vec("lrwalk/Planar7-v0", num_envs=n, vectorization_mode="vector_entry_point",
                              overrides=["torque_budget=5"])
    obs, info = venv.reset(seed=3)
    assert obs.shape == (n, 15)
    singles = [lrwalk.envs.Planar7Env(overrides=["torque_budget=5"]) for _ in range(n)]
    # the same terrains: walker i of the vector env is trial i of the same terrain seed
    for i, env in enumerate(singles):
        env.reset(options={"terrain_seed": 11, "trial": i})
    vobs, _ = venv.reset(options={"terrain_seed": 11})
    for i, env in enumerate(singles):
        assert vobs[i].tobytes() == env.reset(options={"terrain_seed": 11, "trial": i})[0].tobytes()
    actions = np.tile(np.array([20.0, 0, 0, -20.0, 0, 0]), (n, 1))
    ended_at = None
    for k in range(400):
        vobs, vrew, vterm, vtrunc, _ = venv.step(actions)
        if ended_at is None:
            for i, env in enumerate(singles):
                sobs, srew, sterm, strunc, _ = env.step(actions[i])
                assert vobs[i].tobytes() == sobs.tobytes() and vrew[i] == srew
                assert vterm[i] == sterm and vtrunc[i] == strunc
            if (vterm | vtrunc).any():
                ended_at = k
        else:
            # next-step autoreset: the step after an end is a reset with reward 0
            assert k == ended_at + 1
            assert np.all(vrew[(vterm | vtrunc)] == 0)
            break
    assert ended_at is not None
    venv.close()
