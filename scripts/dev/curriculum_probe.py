#!/usr/bin/env python3
"""Follow a roughness curriculum while it runs: every EVERY generations, evaluate the stage's
newest elite (`lrwalk.current_elites`, what `lrwalk elite` writes) on held-out terrains, at the
roughness the stage has reached and on the tournament's terrain, and append a row to a CSV
(docs/RESULTS.md, the 3D curriculum). The run's own files are only read. Stops when the stage is
over (or with Ctrl-C); started again it goes on after the last generation in the CSV.

    .venv/bin/python scripts/dev/curriculum_probe.py docs/results/paper3d/seed1 \\
        --out docs/results/paper3d/seed1_probe.csv

Each probe costs 2 x TERRAINS trials on one thread (20 terrains: ~1 % of a population-150
generation's trials every 25 generations).
"""
import argparse
import csv
import pathlib
import re
import tempfile
import time

import numpy as np
import yaml

import lrwalk

ROOT = pathlib.Path(__file__).resolve().parents[2]
FIELDS = ["generation", "stage_generation", "elite_fitness_m", "scale", "terrain", "trials",
          "falls_pct", "mean_fitness_m", "cmt_walking", "speed_walking_mps", "trips", "flights",
          "scuffs_per_stance"]


def summarise(r: np.ndarray) -> dict:
    walking = r[~r["fell"]]
    mean = lambda xs: float(np.mean(xs)) if len(xs) else float("nan")  # noqa: E731
    return {
        "trials": len(r),
        "falls_pct": 100.0 * float(np.mean(r["fell"])),
        "mean_fitness_m": mean(r["fitness_m"]),
        "cmt_walking": mean(walking["cmt"]),
        "speed_walking_mps": mean(walking["speed_mps"]),
        "trips": int(np.sum(r["fall_cause"] == "trip")),
        "flights": int(np.sum(np.isin(r["fall_cause"], ["flight", "running_flight", "rebound"]))),
        "scuffs_per_stance": float(np.sum(r["swing_scuffs"])) / max(1, int(np.sum(r["stance_phases"]))),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", type=pathlib.Path)
    ap.add_argument("--out", type=pathlib.Path, required=True)
    ap.add_argument("--every", type=int, default=25)
    ap.add_argument("--terrains", type=int, default=20)
    ap.add_argument("--seed", type=int, default=21, help="terrain seed of the probes")
    ap.add_argument("--trial-config", default=str(ROOT / "configs/trial/paper3d.yaml"))
    ap.add_argument("--poll", type=float, default=60.0, help="seconds between looks at the checkpoint")
    a = ap.parse_args()

    cfg = yaml.safe_load(open(a.run / "config.yaml"))
    last = None
    if a.out.exists():
        last = max((int(r["generation"]) for r in csv.DictReader(open(a.out))), default=None)
    else:
        with open(a.out, "w", newline="") as f:
            csv.writer(f).writerow(FIELDS)
    base_preset = (ROOT / "terrain" / (cfg["trial3d"]["terrain"]["preset"] + ".yaml")).read_text()
    preset = pathlib.Path(tempfile.mkdtemp(prefix="probe_")) / "current.yaml"
    stage = None
    while True:
        e = lrwalk.current_elites(a.run)[-1]
        if stage is None:
            stage = e.stage
        elif e.stage != stage:
            return
        if last is None or e.generation >= last + a.every:
            st = next(s for s in cfg["stages"] if s["name"] == e.stage)
            # the ramp's roughness as the preset's own height multiplier
            preset.write_text(re.sub(r"^scale: .*$", f"scale: {e.roughness!r}", base_preset, flags=re.M))
            tour = (st.get("tournament") or {}).get("terrain") or ""
            probes = [("current", str(preset), e.roughness)] + ([(tour, tour, "")] if tour else [])
            for name, terrain, s in probes:
                r = lrwalk.evaluate(e.genotype, seeds=[a.seed], terrains=a.terrains, config=a.trial_config,
                                    overrides=[f"terrain.preset={terrain}"], threads=1)[0, 0]
                row = {"generation": e.generation, "stage_generation": e.stage_generation,
                       "elite_fitness_m": e.fitness_m, "scale": s, "terrain": name, **summarise(r)}
                with open(a.out, "a", newline="") as f:
                    csv.DictWriter(f, FIELDS).writerow(row)
                print(row, flush=True)
            last = e.generation
        time.sleep(a.poll)


if __name__ == "__main__":
    main()
