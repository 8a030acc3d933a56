"""E13 (docs/REPRODUCTION.md): is a linear reactive FIL controller with C_mt <= 0.06 at the paper's
speed there to be found in our model at all?  CMA-ES (pycma) minimises C_mt directly.

Each candidate walks a fixed set of terrains (common random numbers: trials 0..K-1 of --seed) for
--time-cap seconds with no budget; its cost is the mean over the terrains of

    C_mt of the trial                                  if it did not fall,
    1 + (1 - t_fall / time_cap)                        if it fell (always worse than walking),

plus --speed-weight * (max(0, --min-speed - speed) + max(0, speed - --max-speed)), so the search
may not buy efficiency by walking slowly, and, with --step-target S, --step-weight * |step - S|
(step length in m), to ask for a gait of the paper's shape (FIL: 0.966 m at 1.44 m/s).  The best candidate seen (by that cost) is written as a genotype every --every generations
and at the end, with curves.csv (generation, best, median, sigma) beside it.

  PYTHONPATH=build/python .venv/bin/python scripts/dev/cma_cmt.py START.yaml --out DIR \
      [--flat] [--terrains 8] [--generations 300] [--population 24] [--sigma0 0.02]
"""

from __future__ import annotations

import argparse
import csv
import time
from pathlib import Path

import cma
import numpy as np

import lrwalk


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("start", type=Path)
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--mask", default="fil")
    p.add_argument("--flat", action="store_true", help="terrain scale 0 (level ground)")
    p.add_argument("--terrains", type=int, default=8)
    p.add_argument("--seed", type=int, default=101, help="terrain seed of the fixed set")
    p.add_argument("--cma-seed", type=int, default=1)
    p.add_argument("--time-cap", type=float, default=10.0)
    p.add_argument("--min-speed", type=float, default=1.3)
    p.add_argument("--max-speed", type=float, default=float("inf"))
    p.add_argument("--speed-weight", type=float, default=1.0)
    p.add_argument("--step-target", type=float, default=0.0, help="m; 0: no step-length term")
    p.add_argument("--step-weight", type=float, default=1.0, help="cost per m of step-length error")
    p.add_argument("--generations", type=int, default=300)
    p.add_argument("--population", type=int, default=24)
    p.add_argument("--sigma0", type=float, default=0.02)
    p.add_argument("--every", type=int, default=25)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--kinds", default="walk,init", help="gene kinds CMA-ES moves (gene_names kinds)")
    p.add_argument("--networks", default="", help="comma list: only these networks' genes move")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="trial config override, as lrwalk eval --set (repeatable)")
    a = p.parse_args()

    a.out.mkdir(parents=True, exist_ok=True)
    start = lrwalk.Genotype.load(a.start).with_mask(a.mask)
    overrides = ["torque_budget=1e12", f"time_cap={a.time_cap}"]
    if a.flat:
        overrides.append("terrain.preset=flat")
    overrides += a.set

    def costs(genotypes):
        r = lrwalk.evaluate(genotypes, seeds=[a.seed], terrains=a.terrains, overrides=overrides,
                            threads=a.threads)[:, 0]
        fell = r["fell"].astype(bool)
        per = np.where(fell, 1.0 + (1.0 - r["sim_time_s"] / a.time_cap), r["cmt"])
        speed = r["speed_mps"]
        off = a.speed_weight * (np.maximum(0.0, a.min_speed - speed) + np.maximum(0.0, speed - a.max_speed))
        if a.step_target > 0:
            off = off + a.step_weight * np.abs(r["step_length_m"] - a.step_target)
        c = per.mean(axis=1) + np.where(fell, 0.0, off).mean(axis=1)
        return c, r

    kinds = a.kinds.split(",")
    names = start.gene_names(kinds)
    nets = [n for n in a.networks.split(",") if n]
    free = np.array([i for i, n in enumerate(names) if not nets or n.split(".")[1] in nets])
    full0 = start.to_vector(kinds)

    def genotype(x):
        full = full0.copy()
        full[free] = x
        return start.with_vector(full, kinds)

    print(f"{len(free)} genes move", flush=True)
    x0 = full0[free]
    es = cma.CMAEvolutionStrategy(x0, a.sigma0, {"popsize": a.population, "seed": a.cma_seed,
                                                  "verbose": -9, "maxiter": a.generations})
    c0, r0 = costs([start])
    best = (float(c0[0]), start, r0[0])
    t0 = time.time()
    with open(a.out / "curves.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["generation", "best_cost", "median_cost", "best_so_far", "cmt_best_so_far",
                    "speed_best_so_far", "falls_best_so_far", "sigma", "wall_s"])
        for gen in range(a.generations):
            xs = es.ask()
            gs = [genotype(np.asarray(x, dtype=np.float64)) for x in xs]
            c, r = costs(gs)
            es.tell(xs, list(c))
            i = int(np.argmin(c))
            if c[i] < best[0]:
                best = (float(c[i]), gs[i], r[i])
            br = best[2]
            walking = ~br["fell"].astype(bool)
            cmt = float(br["cmt"][walking].mean()) if walking.any() else float("nan")
            spd = float(br["speed_mps"][walking].mean()) if walking.any() else float("nan")
            w.writerow([gen, c[i], float(np.median(c)), best[0], cmt, spd,
                        int((~walking).sum()), es.sigma, round(time.time() - t0, 1)])
            f.flush()
            if gen % a.every == 0 or gen == a.generations - 1:
                best[1].save(a.out / "best.yaml")
                print(f"gen {gen}: best {c[i]:.4f} median {np.median(c):.4f} so far {best[0]:.4f} "
                      f"(C_mt {cmt:.3f}, {spd:.2f} m/s, falls {int((~walking).sum())}) "
                      f"sigma {es.sigma:.4f}", flush=True)


if __name__ == "__main__":
    main()
