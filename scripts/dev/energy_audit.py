#!/usr/bin/env python3
"""Energy audit of 2D trials from their kinematics CSVs (`lrwalk eval ... --kinematics K.csv
--kinematics-trial N --kinematics-every 1`; the resolved config `trials.csv.config.yaml` or
`K.config.yaml` gives the model):

- per joint and role (stance/swing): the actuators' positive and negative work and the net work
  of the soft joint limits (the law of docs/MODEL2D.md), and the C_mt (per-joint positive work,
  the reading lrwalk reports, and the net-positive-power reading, docs/REPRODUCTION.md reading 10);
- `--by-phase`: the positive work split into single and double stance (E11: when the push-off
  comes);
- `--balance`: the mechanical energy balance E = KE + PE of the seven bodies (Table 1): what the
  contacts dissipate is dE - actuator work - limit work, shown in total, in the 30 ms after each
  heel or toe touchdown, and elsewhere (E13: where the energy goes), with the COM's speed and
  heading before and after each heel strike;
- `--pushoff`: per step, the trailing ankle's positive work before and after the leading heel
  strikes, when its heel lifts and when its toe leaves the ground.

`--from-s T` audits only t >= T (the steady gait, without the gait initiation); the work before T
is printed too.

    scripts/dev/energy_audit.py K.csv [K2.csv ...] [--config C.yaml] [--from-s 3]
        [--by-phase] [--balance] [--pushoff]
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import yaml
from cmt_readings import readings_of_power  # beside this script

GRAVITY_MPS2 = 9.81
JOINTS = ("hip", "knee", "ankle")
STRIKE_WINDOW_S = 0.03
# Table 1 and Table 2 (model2d/params.hpp), for a config that lacks a key
TABLE1 = {"torso": {"mass": 47.5, "com": 0.316, "inertia": 2.966},
          "thigh": {"mass": 7.0, "length": 0.43, "com": 0.186, "inertia": 0.134},
          "shank": {"mass": 3.26, "length": 0.43, "com": 0.186, "inertia": 0.055},
          "foot": {"mass": 1.02, "length": 0.21, "heel_to_instep": 0.052, "ankle_height": 0.068,
                   "inertia": 0.005}}
TABLE2 = {"hip": {"min": -np.pi / 3, "max": np.pi / 3, "kp": 100.0, "kd": 5.0},
          "knee": {"min": -np.pi / 2, "max": 0.0, "kp": 300.0, "kd": 15.0},
          "ankle": {"min": -np.pi / 4, "max": np.pi / 4, "kp": 5.0, "kd": 0.25}}


def load_model(kinematics: str, config: str | None) -> dict:
    """The model section of the resolved config beside the CSV (or --config), over Tables 1-2."""
    candidates = [config] if config else [str(Path(kinematics).with_suffix(".config.yaml")),
                                          str(Path(kinematics).parent / "trials.csv.config.yaml")]
    model: dict = {}
    for c in candidates:
        if c and Path(c).is_file():
            model = (yaml.safe_load(open(c)) or {}).get("model", {}) or {}
            break
    out = {k: {**v, **(model.get(k) or {})} for k, v in TABLE1.items()}
    out.update({f"{j}_limit": {**TABLE2[j], **(model.get(f"{j}_limit") or {})} for j in JOINTS})
    return out


def limit_torque(phi, phid, lim):
    """The soft limit's torque (PD beyond [min, max], only pushing back)."""
    t = np.zeros_like(phi)
    up, dn = phi > lim["max"], phi < lim["min"]
    t[up] = np.minimum(0, -lim["kp"] * (phi[up] - lim["max"]) - lim["kd"] * phid[up])
    t[dn] = np.maximum(0, -lim["kp"] * (phi[dn] - lim["min"]) - lim["kd"] * phid[dn])
    return t


def _u(a):
    """Unit vector along a leg link at absolute angle a (geometry.py's convention)."""
    return np.stack([np.sin(a), -np.cos(a)], axis=-1)


def bodies(d, m) -> list[tuple[np.ndarray, np.ndarray, float, float]]:
    """(COM position, absolute angle, mass, inertia) of the seven bodies, per sample."""
    hip = np.stack([d["q_x"], d["q_y"]], axis=-1)
    out = [(hip - m["torso"]["com"] * _u(d["q_torso"]), d["q_torso"], m["torso"]["mass"],
            m["torso"]["inertia"])]
    f = m["foot"]  # centroid of the heel-toe-ankle triangle, in the foot frame
    cx = (-f["heel_to_instep"] + f["length"] - f["heel_to_instep"]) / 3
    cy = -2 * f["ankle_height"] / 3
    for s in "lr":
        thigh = d["q_torso"] + d[f"q_hip_{s}"]
        shank = thigh + d[f"q_knee_{s}"]
        foot = shank + d[f"q_ankle_{s}"]
        knee = hip + m["thigh"]["length"] * _u(thigh)
        ankle = knee + m["shank"]["length"] * _u(shank)
        c, sn = np.cos(foot), np.sin(foot)
        out += [(hip + m["thigh"]["com"] * _u(thigh), thigh, m["thigh"]["mass"], m["thigh"]["inertia"]),
                (knee + m["shank"]["com"] * _u(shank), shank, m["shank"]["mass"], m["shank"]["inertia"]),
                (ankle + np.stack([c * cx - sn * cy, sn * cx + c * cy], axis=-1), foot,
                 f["mass"], f["inertia"])]
    return out


def touchdowns(d, point: str, side: str, start: int) -> np.ndarray:
    on = np.flatnonzero(np.diff(d[f"{point}_{side}"]) > 0) + 1
    return on[on >= start]


def audit(path: str, a) -> None:
    d = np.genfromtxt(path, delimiter=",", names=True)
    m = load_model(path, a.config)
    t = d["t"]
    dt = float(np.diff(t).mean())
    i0 = int(np.searchsorted(t, a.from_s))
    sel = slice(i0, None)
    mass = sum(m[k]["mass"] * (1 if k == "torso" else 2) for k in ("torso", "thigh", "shank", "foot"))
    dist = d["q_x"][-1] - d["q_x"][i0]
    left = d["stance"].astype(int) == 0  # stance: 0 left, 1 right (docs/CONFIG.md)
    double = d["double_stance"].astype(bool)
    power = {(j, s): d[f"tau_{j}_{s}"] * d[f"qd_{j}_{s}"] for j in JOINTS for s in "lr"}
    positive = sum(np.maximum(p, 0) for p in power.values())
    net_power = sum(power.values())
    limit = {(j, s): limit_torque(d[f"q_{j}_{s}"], d[f"qd_{j}_{s}"], m[f"{j}_limit"]) * d[f"qd_{j}_{s}"]
             for j in JOINTS for s in "lr"}
    limit_power = sum(limit.values())
    steady = np.arange(len(t)) >= i0
    weight_dist = mass * GRAVITY_MPS2 * dist
    print(f"{path}: {t[i0]:.2f}-{t[-1]:.2f} s, {dist:.2f} m (sample interval {dt * 1e3:.2f} ms)")
    if i0 > 0:
        print(f"  before {t[i0]:.2f} s: positive work {positive[:i0].sum() * dt:.0f} J over "
              f"{d['q_x'][i0] - d['q_x'][0]:.2f} m")
    for j in JOINTS:
        for role in ("stance", "swing"):
            pos = neg = lim = single = dbl = 0.0
            for s in "lr":
                stance = left if s == "l" else ~left
                mine = (stance if role == "stance" else ~stance) & steady
                p = power[(j, s)]
                pos += float(np.maximum(p, 0)[mine].sum() * dt)
                neg += float(np.minimum(p, 0)[mine].sum() * dt)
                single += float(np.maximum(p, 0)[mine & ~double].sum() * dt)
                dbl += float(np.maximum(p, 0)[mine & double].sum() * dt)
                lim += float(limit[(j, s)][mine].sum() * dt)
            phase = f"   (single {single:6.0f} J, double {dbl:6.0f} J)" if a.by_phase else ""
            print(f"  {j:5s} {role:6s}  actuator +{pos:7.0f} J {neg:7.0f} J   limits {lim:7.0f} J{phase}")
    r = readings_of_power(np.array([p[sel] for p in power.values()]), dt, weight_dist)
    print(f"  C_mt {r['cmt']:.3f} (per-joint positive work); other readings (docs/REPRODUCTION.md): "
          f"net positive power {r['cmt_net_power']:.3f}, each joint's net work if positive "
          f"{r['cmt_joint_net']:.3f}, net work {r['cmt_net']:.3f}; "
          f"double stance {100 * double[sel].mean():.1f} % of the time")
    for s in "lr":
        over = np.degrees(d[f"q_knee_{s}"][sel])
        print(f"  knee {s}: past 0 by > 1 deg {100 * np.mean(over > 1):.0f} % and > 2 deg "
              f"{100 * np.mean(over > 2):.0f} % of samples, max {over.max():.1f} deg; hip "
              f"{np.degrees(d[f'q_hip_{s}'][sel].min()):.0f}..{np.degrees(d[f'q_hip_{s}'][sel].max()):.0f} deg")
    if a.balance:
        balance(d, m, dt, i0, dist, net_power, limit_power, positive)
    if a.pushoff:
        pushoff(d, dt, i0)


def balance(d, m, dt, i0, dist, net_power, limit_power, positive) -> None:
    """dE = actuator + limit + contact work; the contact work is the remainder."""
    energy = np.zeros(len(d["t"]))
    com = np.zeros((len(d["t"]), 2))
    parts = bodies(d, m)
    for p, angle, mass, inertia in parts:
        v = np.gradient(p, dt, axis=0)
        w = np.gradient(np.unwrap(angle), dt)
        energy += 0.5 * mass * (v ** 2).sum(axis=1) + 0.5 * inertia * w ** 2 + mass * GRAVITY_MPS2 * p[:, 1]
        com += mass * p
    mass = sum(b[2] for b in parts)
    com /= mass
    contact_power = np.gradient(energy, dt) - net_power - limit_power
    sel = slice(i0, None)
    actuator_J = net_power[sel].sum() * dt
    limit_J = limit_power[sel].sum() * dt
    dE = energy[-1] - energy[i0]
    print(f"  balance: dE {dE:.0f} J = actuators {actuator_J:.0f} J (positive {positive[sel].sum() * dt:.0f}) "
          f"+ limits {limit_J:.0f} J + contacts {dE - actuator_J - limit_J:.0f} J "
          f"({(actuator_J + limit_J - dE) / dist:.1f} J/m dissipated by the contacts)")
    window = int(round(STRIKE_WINDOW_S / dt))
    label = np.full(len(d["t"]), "elsewhere", dtype="U16")
    strikes = {}
    for point in ("toe", "heel"):  # heel last: a heel window wins over a toe one
        for s in "lr":
            on = touchdowns(d, point, s, i0)
            strikes[(point, s)] = on
            for i in on:
                label[i:i + window] = f"{point} touchdown"
    for lab in ("heel touchdown", "toe touchdown", "elsewhere"):
        mask = label[sel] == lab
        print(f"    {lab:15s} contacts {contact_power[sel][mask].sum() * dt:7.0f} J over "
              f"{mask.sum() * dt:5.2f} s; actuators' positive work there {positive[sel][mask].sum() * dt:6.0f} J")
    vc = np.gradient(com, dt, axis=0)
    speed, heading = np.hypot(vc[:, 0], vc[:, 1]), np.degrees(np.arctan2(vc[:, 1], vc[:, 0]))
    heel = np.sort(np.concatenate([strikes[("heel", "l")], strikes[("heel", "r")]]))
    heel = heel[heel + window < len(d["t"])]
    if len(heel):
        b, e = heel, heel + window
        print(f"    {len(heel)} heel strikes: COM {speed[b].mean():.2f} m/s at {heading[b].mean():+.0f} deg before, "
              f"{speed[e].mean():.2f} m/s at {heading[e].mean():+.0f} deg {STRIKE_WINDOW_S * 1e3:.0f} ms after; "
              f"COM kinetic energy lost {np.mean(0.5 * (speed[b] ** 2 - speed[e] ** 2)) * mass:.0f} J "
              f"per strike (mean COM speed {np.mean(speed[i0:]):.2f} m/s)")


def pushoff(d, dt, i0) -> None:
    """The trailing ankle around each heel strike of the leading foot."""
    rows = []
    for lead, trail in (("l", "r"), ("r", "l")):
        p = np.maximum(d[f"tau_ankle_{trail}"] * d[f"qd_ankle_{trail}"], 0)
        starts = touchdowns(d, "heel", trail, 0)
        for i in touchdowns(d, "heel", lead, i0):
            before = starts[starts < i]
            toe_off = np.flatnonzero(np.diff(d[f"toe_{trail}"][i:]) < 0)
            if not len(before) or not len(toe_off):
                continue
            s, end = before[-1], i + toe_off[0] + 1
            lifted = np.flatnonzero(d[f"heel_{trail}"][s:i] == 0)
            rows.append((p[s:i].sum() * dt, p[i:end].sum() * dt, (end - i) * dt,
                         lifted[0] / (i - s) if len(lifted) else np.nan))
    if rows:
        r = np.array(rows)
        print(f"  push-off over {len(r)} steps: trailing ankle +{r[:, 0].mean():.0f} J before the leading "
              f"heel strikes, +{r[:, 1].mean():.0f} J after it (until its toe leaves, "
              f"{1e3 * r[:, 2].mean():.0f} ms later); its heel lifts at {np.nanmean(r[:, 3]):.2f} of "
              f"its single stance")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("kinematics", nargs="+")
    ap.add_argument("--config", help="resolved trial config (default: beside the CSV)")
    ap.add_argument("--from-s", type=float, default=0.0, help="audit t >= this only (s)")
    ap.add_argument("--by-phase", action="store_true", help="split positive work by single/double stance")
    ap.add_argument("--balance", action="store_true", help="mechanical energy balance, contact losses")
    ap.add_argument("--pushoff", action="store_true", help="trailing-ankle work around heel strike")
    a = ap.parse_args()
    for path in a.kinematics:
        audit(path, a)


if __name__ == "__main__":
    main()
