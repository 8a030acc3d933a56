"""Evaluate a genotype on N fresh terrains, as `lrwalk eval` does, and print the paper's metrics.

    .venv/bin/python examples/python/evaluate_genotype.py docs/results/paper_lpd_winner_seed1.yaml --terrains 100
"""

import argparse

import numpy as np

import lrwalk


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("genotype")
    p.add_argument("--terrains", type=int, default=100)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--config", help="trial config (default: the built-in defaults of the model)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")
    a = p.parse_args(argv)

    g = lrwalk.Genotype.load(a.genotype)
    r = lrwalk.evaluate(g, seeds=a.seed, terrains=a.terrains, config=a.config, overrides=a.overrides)[0, 0]
    walking = r[~r["fell"]]
    print(f"{a.genotype}: {len(r)} trials (seed {a.seed}), {len(g.gene_names())} genes")
    print(f"  fitness        {r['fitness_m'].mean():.3f} m (sd {r['fitness_m'].std(ddof=1) if len(r) > 1 else 0:.3f})")
    print(f"  falls          {100 * r['fell'].mean():.1f} %")
    if len(walking):
        print(f"  C_mt           {np.nanmean(walking['cmt']):.4f} (trials without a fall)")
        print(f"  speed          {np.nanmean(walking['speed_mps']):.3f} m/s")
        print(f"  step length    {np.nanmean(walking['step_length_m']):.3f} m")
    reasons, counts = np.unique(r["end_reason"], return_counts=True)
    print("  end reasons    " + ", ".join(f"{n} {c}" for n, c in zip(reasons, counts)))


if __name__ == "__main__":
    main()
