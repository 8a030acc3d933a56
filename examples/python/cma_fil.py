"""CMA-ES (pycma) on the FIL weights of a walker bootstrapped from an LPD winner.

Each generation's candidates walk fresh terrains of their own (stream (seed, generation,
candidate, 0), as `lrwalk evolve` keys them), evaluated in one threaded call.

    .venv/bin/python examples/python/cma_fil.py --generations 20 --population 30
"""

import argparse
from pathlib import Path

import cma
import numpy as np

import lrwalk

ROOT = Path(__file__).resolve().parents[2]


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--start", default=str(ROOT / "docs" / "results" / "paper_lpd_winner_seed1.yaml"))
    p.add_argument("--generations", type=int, default=20)
    p.add_argument("--population", type=int, default=30)
    p.add_argument("--sigma0", type=float, default=0.05)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--torque-budget", type=float, default=1000.0, help="C_tau, N m s")
    p.add_argument("--out", help="write the best genotype here")
    a = p.parse_args(argv)

    start = lrwalk.Genotype.load(a.start).with_mask("fil")
    kinds = ["walk", "init"]
    es = cma.CMAEvolutionStrategy(start.to_vector(kinds), a.sigma0,
                                  {"popsize": a.population, "seed": a.seed, "verbose": -9})
    best, best_fitness = start, -np.inf
    for gen in range(a.generations):
        xs = es.ask()
        genotypes = [start.with_vector(np.asarray(x), kinds) for x in xs]
        keys = [[a.seed, gen, i, 0] for i in range(len(xs))]
        fitness = lrwalk.evaluate_keys(genotypes, keys, torque_budget_Nms=a.torque_budget)["fitness_m"]
        es.tell(xs, list(-fitness))  # pycma minimises
        if fitness.max() > best_fitness:
            best, best_fitness = genotypes[int(np.argmax(fitness))], float(fitness.max())
        print(f"generation {gen}: best {fitness.max():.3f} m, mean {fitness.mean():.3f} m")
    if a.out:
        best.save(a.out)
        print(f"best genotype ({best_fitness:.3f} m on its terrain): {a.out}")


if __name__ == "__main__":
    main()
