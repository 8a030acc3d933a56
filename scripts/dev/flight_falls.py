#!/usr/bin/env python3
"""How do 2D walkers fall in flight? For each trial of `lrwalk eval G --seed S -n N` that ends in
flight, the touch-down of the last foot to land before the fall: the landing knee's angle, the
knee angle at the next role switch (the landing leg becoming the stance leg), the peak upward
hip speed after it and how long the foot had swung. Beside them, the same for every touch-down
of the trials that did not fall (docs/REPRODUCTION.md E31; the 2D thresholds of the fall causes,
docs/MODEL2D.md "Fall causes", come from these figures).

    .venv/bin/python scripts/dev/flight_falls.py GENOTYPE [--seed 31 -n 100 --set KEY=VALUE ...]
"""
import argparse
import math

import numpy as np

import lrwalk

KNEE = {0: 4, 1: 7}  # q index of the left/right knee
FEET = {0: (0, 1), 1: (2, 3)}  # touching columns (heel, toe) of the left/right foot


def touchdowns(kin):
    """(index, leg, swing s) of every touch-down: a foot with no point down that gets one, and
    how long it had been in the air (NaN for the first)."""
    down = kin["touching"].astype(bool)
    t = kin["t_s"]
    out = []
    for leg, (h, toe) in FEET.items():
        foot = down[:, h] | down[:, toe]
        offs = np.flatnonzero(foot[:-1] & ~foot[1:]) + 1
        for i in np.flatnonzero(~foot[:-1] & foot[1:]) + 1:
            before = offs[offs < i]
            out.append((int(i), leg, float(t[i] - t[before[-1]]) if len(before) else math.nan))
    return sorted(out)


def landing(kin, i, leg, swing_s):
    """The landing knee (deg) at touch-down i, the knee when the leg next becomes stance, the
    peak upward hip speed (m/s) within 0.3 s of that switch, and the swing's duration (s)."""
    q, qd, st = kin["q"], kin["qd"], kin["stance"]
    k_land = math.degrees(q[i, KNEE[leg]])
    later = np.flatnonzero(st[i:] == leg)
    if len(later) == 0:
        return k_land, math.nan, math.nan, swing_s
    j = i + int(later[0])
    k_switch = math.degrees(q[j, KNEE[leg]])
    n = int(round(0.3 / (kin["t_s"][1] - kin["t_s"][0])))
    vy = float(np.max(qd[j : j + n, 1]))
    return k_land, k_switch, vy, swing_s


def locked_before(kin, i, leg, _swing_s):
    """How long (s) the landing knee had been within 5 deg of straight before touch-down i (the
    paper's swing knee "remains locked out" for the last third of the stride)."""
    k = np.degrees(kin["q"][: i + 1, KNEE[leg]])
    bent = np.flatnonzero(k < -5.0)
    if len(bent) == 0:
        return math.nan
    return float(kin["t_s"][i] - kin["t_s"][bent[-1]])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("genotype")
    ap.add_argument("--seed", type=int, default=31)
    ap.add_argument("-n", type=int, default=100)
    ap.add_argument("--set", action="append", default=[], dest="overrides")
    a = ap.parse_args()
    g = lrwalk.Genotype.load(a.genotype)
    out = lrwalk.evaluate(g, seeds=[a.seed], terrains=a.n, overrides=a.overrides)[0, 0]
    fatal, normal, locked = [], [], []
    for trial in range(a.n):
        o = out[trial]
        if o["fell"] and o["end_reason"] != "flight":
            continue
        _, kin = lrwalk.simulate(g, a.seed, trial, overrides=a.overrides, every=5)
        tds = [td for td in touchdowns(kin) if kin["t_s"][td[0]] > 2.5]  # past the initiation
        if o["fell"]:
            if tds:
                fatal.append(landing(kin, *tds[-1]))
        else:
            normal.extend(landing(kin, *td) for td in tds)
            locked.extend(locked_before(kin, *td) for td in tds)
    fatal, normal = np.array(fatal), np.array(normal)
    print(f"{a.genotype}, seed {a.seed}, {a.n} trials: {len(fatal)} flight falls past 2.5 s, "
          f"{len(normal)} touch-downs of non-falling trials")
    for name, arr in (("last touch-down before a flight fall", fatal), ("touch-downs, no fall", normal)):
        if len(arr) == 0:
            continue
        k, ks, vy, sw = arr[:, 0], arr[:, 1], arr[:, 2], arr[:, 3]
        print(f"  {name}: landing knee median {np.nanmedian(k):+.0f} deg, bent < -15 deg in "
              f"{100 * np.mean(k < -15):.0f} %; knee at the role switch median {np.nanmedian(ks):+.0f}, "
              f"< -15 in {100 * np.nanmean(ks < -15):.0f} %; peak hip vy after it median "
              f"{np.nanmedian(vy):+.2f} m/s, > 0.5 in {100 * np.nanmean(vy > 0.5):.0f} %; swing "
              f"median {np.nanmedian(sw):.3f} s")
        bent = arr[k < -15]
        if len(bent) and name.startswith("touch"):
            print(f"    of them on a knee flexed beyond 15 deg: {len(bent)}, swing median "
                  f"{np.nanmedian(bent[:, 3]):.3f} s")
    lk = np.array(locked)
    print(f"  swing knee within 5 deg of straight before a touch-down (no fall): median "
          f"{1000 * np.nanmedian(lk):.0f} ms, quartiles {1000 * np.nanpercentile(lk, 25):.0f}-"
          f"{1000 * np.nanpercentile(lk, 75):.0f} ms")


if __name__ == "__main__":
    main()
