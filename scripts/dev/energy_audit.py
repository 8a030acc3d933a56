#!/usr/bin/env python3
"""Energy audit of one 2D trial from its kinematics CSV (`lrwalk eval ... --kinematics K.csv
--kinematics-every 1`): per joint and role (stance/swing), the actuators' positive work, the net
work of the soft joint limits (Table 2 law, docs/MODEL2D.md), the C_mt, and how far and how often
the knees go past their hyperextension limit (docs/REPRODUCTION.md).

    scripts/dev/energy_audit.py K.csv [--config RESOLVED_TRIAL_CONFIG.yaml]

The limit gains come from the resolved trial config (`model.hip_limit` etc.; default Table 2).
"""
import argparse

import numpy as np
import yaml

TABLE2 = {"hip": (-np.pi / 3, np.pi / 3, 100.0, 5.0), "knee": (-np.pi / 2, 0.0, 300.0, 15.0),
          "ankle": (-np.pi / 4, np.pi / 4, 5.0, 0.25)}
MASS_KG = 70.06  # Table 1


def limit_torque(phi, phid, lo, hi, kp, kd):
    t = np.zeros_like(phi)
    up, dn = phi > hi, phi < lo
    t[up] = np.minimum(0, -kp * (phi[up] - hi) - kd * phid[up])
    t[dn] = np.maximum(0, -kp * (phi[dn] - lo) - kd * phid[dn])
    return t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("kinematics")
    ap.add_argument("--config", help="resolved trial config (for the joint-limit gains)")
    a = ap.parse_args()
    limits = dict(TABLE2)
    if a.config:
        m = (yaml.safe_load(open(a.config)) or {}).get("model", {})
        for j in limits:
            c = m.get(f"{j}_limit", {})
            lo, hi, kp, kd = limits[j]
            limits[j] = (c.get("min", lo), c.get("max", hi), c.get("kp", kp), c.get("kd", kd))
    d = np.genfromtxt(a.kinematics, delimiter=",", names=True)
    dt = float(np.diff(d["t"]).mean())
    dist = d["q_x"][-1] - d["q_x"][0]
    stance = d["stance"]
    print(f"{a.kinematics}: {dist:.2f} m in {d['t'][-1]:.2f} s (sample interval {dt * 1e3:.2f} ms)")
    total = 0.0
    for j in ("hip", "knee", "ankle"):
        for role in ("stance", "swing"):
            act = lim = 0.0
            for k, s in enumerate("lr"):
                mine = (stance == k) if role == "stance" else (stance != k)
                phi, phid = d[f"q_{j}_{s}"], d[f"qd_{j}_{s}"]
                p = d[f"tau_{j}_{s}"] * phid
                act += float(np.sum(np.maximum(p, 0)[mine]) * dt)
                lim += float(np.sum((limit_torque(phi, phid, *limits[j]) * phid)[mine]) * dt)
            total += act
            print(f"  {j:5s} {role:6s}  actuator positive work {act:8.1f} J   limit net work {lim:8.1f} J")
    print(f"  C_mt (sampled) {total / (MASS_KG * 9.81 * dist):.3f}")
    for k, s in enumerate("lr"):
        over = np.degrees(d[f"q_knee_{s}"])
        print(f"  knee {s}: past 0 by > 1 deg {100 * np.mean(over > 1):.0f} % and > 2 deg "
              f"{100 * np.mean(over > 2):.0f} % of samples, max {over.max():.1f} deg; "
              f"hip {np.degrees(d[f'q_hip_{s}'].min()):.0f}..{np.degrees(d[f'q_hip_{s}'].max()):.0f} deg")


if __name__ == "__main__":
    main()
