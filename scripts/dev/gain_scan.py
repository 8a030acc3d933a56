#!/usr/bin/env python3
"""One network's walking gains scaled by f, the rest of the genotype kept: falls, fall causes and
C_mt of each scaled copy on the same fresh terrains (docs/REPRODUCTION.md E32). Scaling a
network's angle, velocity and bias weights together keeps its set point (Eq. 7's shift included)
and scales its PD gains. With --shift the values are set-point shifts in rad instead: the bias
moves, the gains stay (E33).

    .venv/bin/python scripts/dev/gain_scan.py configs/genotypes/paper2d/lpd_seed2.yaml \
        stance_knee 0.1 0.25 0.5 1 1.5 --seed 31 -n 200 --set torque_budget=3000 --work /work/exp/e32
    .venv/bin/python scripts/dev/gain_scan.py configs/genotypes/paper2d/lpd_seed2.yaml \
        upper_body -- -0.1 0 0.1 --shift --set torque_budget=3000 --work /work/exp/e33
"""
import argparse
import pathlib
import re
import subprocess

import pandas as pd

ROOT = pathlib.Path(__file__).resolve().parents[2]


# each 2D network's local angle (Section 2.5.1)
LOCAL_ANGLE = {"upper_body": "phi_b", "inter_leg": "phi_il", "stance_knee": "phi_k_st",
               "swing_knee": "phi_k_sw", "stance_ankle": "phi_a_st", "swing_ankle": "phi_a_sw"}
NUMBER = r"(-?[0-9.eE+-]+)"


def edited(text: str, network: str, edit) -> str:
    """The genotype text with the `walk:` row of `network` replaced by edit(row body)."""
    out, in_walk = [], False
    for line in text.splitlines():
        if line and not line.startswith(" "):
            in_walk = line.startswith("walk:")
        key, _, body = line.partition(":")
        if in_walk and key.strip() == network:
            line = f"{key}:{edit(body)}"
        out.append(line)
    return "\n".join(out) + "\n"


def scaled(text: str, network: str, f: float) -> str:
    """The genotype text with the `walk:` row of `network` multiplied by f."""
    return edited(text, network,
                  lambda body: re.sub(r"(\w+): " + NUMBER, lambda m: f"{m[1]}: {float(m[2]) * f!r}", body))


def shifted(text: str, network: str, d_rad: float) -> str:
    """The genotype text with the set point of `network` moved by d_rad: tau = S (w (s phi + h) +
    ... + b) is zero at a phi larger by d_rad when b drops by w s d_rad (Eq. 7)."""
    angle = LOCAL_ANGLE[network]
    scale = float(re.search(rf"\n  {angle}: {{scale: {NUMBER},", text)[1])

    def edit(body: str) -> str:
        w = float(re.search(rf"\b{angle}: {NUMBER}", body)[1])
        return re.sub(r"\bbias: " + NUMBER, lambda m: f"bias: {float(m[1]) - w * scale * d_rad!r}", body)
    return edited(text, network, edit)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("genotype", type=pathlib.Path)
    ap.add_argument("network")
    ap.add_argument("factors", nargs="+", type=float)
    ap.add_argument("--shift", action="store_true", help="the values are set-point shifts (rad)")
    ap.add_argument("--seed", type=int, default=31)
    ap.add_argument("-n", type=int, default=200)
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--work", type=pathlib.Path, required=True)
    ap.add_argument("--lrwalk", default=str(ROOT / "build" / "lrwalk"))
    a = ap.parse_args()
    a.work.mkdir(parents=True, exist_ok=True)
    text = a.genotype.read_text()
    if f"\n  {a.network}:" not in text.split("\nwalk:", 1)[-1]:
        raise SystemExit(f"{a.genotype}: no walk network '{a.network}'")
    sets = [x for s in a.set for x in ("--set", s)]
    print(f"{'shift' if a.shift else 'f':>5s} {'falls %':>7s} {'fitness m':>9s} {'C_mt':>6s} {'m/s':>5s} {'step m':>6s}  fall causes")
    for f in a.factors:
        stem = a.work / f"{a.genotype.stem}_{a.network}_{'shift' if a.shift else ''}{f:g}"
        stem.with_suffix(".yaml").write_text((shifted if a.shift else scaled)(text, a.network, f))
        csv = stem.with_suffix(".csv")
        subprocess.run([a.lrwalk, "eval", str(stem.with_suffix(".yaml")), "-n", str(a.n), "--seed",
                        str(a.seed), "-j", "1", "-o", str(csv), *sets], check=True, stdout=subprocess.DEVNULL)
        t = pd.read_csv(csv)
        w = t[t.fell == 0]
        causes = t[t.fell == 1].fall_cause.value_counts()
        print(f"{f:5g} {100 * t.fell.mean():7.1f} {t.fitness_m.mean():9.2f} {w.cmt.mean():6.3f} "
              f"{w.speed_mps.mean():5.2f} {w.step_length_m.mean():6.3f}  "
              + " ".join(f"{k} {v}" for k, v in causes.items()))


if __name__ == "__main__":
    main()
