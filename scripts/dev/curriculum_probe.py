#!/usr/bin/env python3
"""Follow a roughness curriculum while it runs: every EVERY generations, evaluate the stage's
newest elite (`lrwalk elite`) on held-out terrains, at the roughness the stage has reached and on
the tournament's terrain, and append a row to a CSV (docs/REPRODUCTION.md, the 3D curriculum).
The run's own files are only read. Stops when the stage is over (or with Ctrl-C); started again
it goes on after the last generation in the CSV.

    scripts/dev/curriculum_probe.py docs/results/paper3d/seed1 --out docs/results/paper3d/seed1_probe.csv

Each probe costs 2 x TERRAINS trials on one thread (20 terrains: ~1 % of a population-150
generation's trials every 25 generations).
"""
import argparse
import csv
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import time

import yaml

ROOT = pathlib.Path(__file__).resolve().parents[2]
LRWALK = os.environ.get("LRWALK", str(ROOT / "build" / "lrwalk"))
FIELDS = ["generation", "stage_generation", "elite_fitness_m", "scale", "terrain", "trials",
          "falls_pct", "mean_fitness_m", "cmt_walking", "speed_walking_mps", "trips", "flights", "scuffs_per_stance"]


def summarise(csv_path: pathlib.Path) -> dict:
    rows = list(csv.DictReader(open(csv_path)))
    walking = [r for r in rows if r["fell"] == "0"]
    mean = lambda xs: sum(xs) / len(xs) if xs else float("nan")  # noqa: E731
    return {
        "trials": len(rows),
        "falls_pct": 100.0 * (len(rows) - len(walking)) / len(rows),
        "mean_fitness_m": mean([float(r["fitness_m"]) for r in rows]),
        "cmt_walking": mean([float(r["cmt"]) for r in walking]),
        "speed_walking_mps": mean([float(r["speed_mps"]) for r in walking]),
        "trips": sum(r["fall_cause"] == "trip" for r in rows),
        "flights": sum(r["fall_cause"] in ("flight", "running_flight", "rebound") for r in rows),
        "scuffs_per_stance": sum(int(r["swing_scuffs"]) for r in rows)
        / max(1, sum(int(r["stance_phases"]) for r in rows)),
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
    done = set()
    if a.out.exists():
        done = {int(r["generation"]) for r in csv.DictReader(open(a.out))}
    else:
        with open(a.out, "w", newline="") as f:
            csv.writer(f).writerow(FIELDS)
    base_preset = (ROOT / "terrain" / (cfg["trial3d"]["terrain"]["preset"] + ".yaml")).read_text()
    work = pathlib.Path(tempfile.mkdtemp(prefix="probe_"))
    last = max(done) if done else None
    stage_name = None
    while True:
        g = work / "elite.yaml"
        r = subprocess.run([LRWALK, "elite", str(a.run), "--out", str(g)], capture_output=True, text=True)
        m = re.search(r"generation (\d+) \(stage '(\w+)', generation (\d+) of the stage\), fitness ([\d.]+)",
                      r.stdout)
        if r.returncode != 0 or not m:
            print(r.stdout + r.stderr, file=sys.stderr)
            return
        gen, stage, sgen, fit = int(m[1]), m[2], int(m[3]), float(m[4])
        if stage_name is None:
            stage_name = stage
        elif stage != stage_name:
            return
        st = next(s for s in cfg["stages"] if s["name"] == stage)
        rough = st.get("roughness") or {"from": 1, "to": 1}
        G = st["generations"]
        scale = rough["from"] + (rough["to"] - rough["from"]) * sgen / (G - 1)
        if last is None or gen >= last + a.every:
            preset = work / "current.yaml"
            preset.write_text(re.sub(r"^scale: .*$", f"scale: {scale!r}", base_preset, flags=re.M))
            tour = st.get("tournament", {}).get("terrain") or ""
            probes = [("current", str(preset), scale)] + ([(tour, tour, "")] if tour else [])
            for name, terrain, s in probes:
                out = work / f"{name}.csv"
                subprocess.run([LRWALK, "eval", str(g), "-c", a.trial_config, "--terrains", str(a.terrains),
                                "--seed", str(a.seed), "--set", f"terrain.preset={terrain}", "-j", "1",
                                "-o", str(out)], check=True, capture_output=True)
                row = {"generation": gen, "stage_generation": sgen, "elite_fitness_m": fit,
                       "scale": s, "terrain": name, **summarise(out)}
                with open(a.out, "a", newline="") as f:
                    csv.DictWriter(f, FIELDS).writerow(row)
                print(row, flush=True)
            last = gen
        time.sleep(a.poll)


if __name__ == "__main__":
    main()
