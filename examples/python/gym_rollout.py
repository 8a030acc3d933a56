"""A rollout of lrwalk/Planar7-v0 under a PD policy that holds the standing pose (or a random
policy with --random), with the episode's trial metrics and optionally a rendered frame.

    .venv/bin/python examples/python/gym_rollout.py --steps 500 --frame frame.png
"""

import argparse

import gymnasium
import numpy as np

import lrwalk.envs  # noqa: F401  (registers lrwalk/Planar7-v0)

# PD gains on the normalised channels (about [-1, 1] over each angle's range, Eq. 7), N m per unit
KP = {"knee": 60.0, "ankle": 60.0, "hip": 150.0}
KD = {"knee": 20.0, "ankle": 10.0, "hip": 20.0}


def pd_policy(obs: np.ndarray, stance: int, max_torque: float) -> np.ndarray:
    """Holds the standing pose: knees straight (normalised knee angle 1), ankles and the body
    upright (0), each joint's torque against its angle error and rate. The observation is by
    role (stance/swing); the action is by side (left, right): `stance` says which is which."""
    o = dict(zip(lrwalk.envs.OBSERVATION_NAMES, obs))
    tau = np.zeros(6)
    for role in ("st", "sw"):
        side = stance if role == "st" else 1 - stance  # 0 left, 1 right
        j = 3 * side
        tau[j + 1] = -KP["knee"] * (o[f"phi_k_{role}"] - 1.0) - KD["knee"] * o[f"dphi_k_{role}"]
        tau[j + 2] = -KP["ankle"] * o[f"phi_a_{role}"] - KD["ankle"] * o[f"dphi_a_{role}"]
    # the stance hip holds the body upright, the swing hip holds the legs together
    tau[3 * stance] = KP["hip"] * o["phi_b"] + KD["hip"] * o["dphi_b"]
    tau[3 * (1 - stance)] = -KP["hip"] * o["phi_il"] - KD["hip"] * o["dphi_il"]
    return np.clip(tau, -max_torque, max_torque)


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--steps", type=int, default=500)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--random", action="store_true", help="random actions instead of the PD policy")
    p.add_argument("--frame", help="write the last frame (rgb_array render) as a PNG here")
    a = p.parse_args(argv)

    env = gymnasium.make("lrwalk/Planar7-v0", render_mode="rgb_array" if a.frame else None)
    obs, info = env.reset(seed=a.seed)
    total, steps = 0.0, 0
    for _ in range(a.steps):
        if a.random:
            action = env.action_space.sample()
        else:
            action = pd_policy(obs, info["stance"], float(env.action_space.high[0]))
        obs, reward, terminated, truncated, info = env.step(action)
        total += float(reward)
        steps += 1
        if terminated or truncated:
            break
    outcome = env.unwrapped.outcome()
    print(f"{steps} steps ({info['t_s']:.2f} s): return {total:.3f}, hip x {info['hip_x_m']:.3f} m, "
          f"torque cost {info['torque_cost_Nms']:.1f} N m s, end {info['end_reason']}, "
          f"fell {bool(outcome['fell'])}")
    if a.frame:
        import matplotlib.pyplot as plt

        plt.imsave(a.frame, env.render())
        print(f"frame: {a.frame}")
    env.close()


if __name__ == "__main__":
    main()
