"""``scripts/compare_optimizers --out DIR``: CMA-ES (pycma) beside the paper's evolution strategy
on the FIL weights, from the same start, on the same evaluation budget and terrain streams.

Both optimisers start from a shipped LPD winner on the FIL mask (the bootstrap of Section 2.7.4):
- ours: ``lrwalk evolve`` with one FIL stage bootstrapped from the winner (population P, G
  generations, the paper's operators, mutation sigma 0.005);
- CMA-ES: pycma on the connected W_walk and W_init weights (t_init and the learning rates stay the
  winner's), started at the winner with sigma0 = the bootstrap sigma, population P, G
  generations; ``--sep`` for the diagonal (sep-)CMA.
Candidate i of generation g walks the terrain of stream (seed, g, i, evolution) in both, with the
FIL torque budget. Each optimiser's winner is picked by the engine's tournament (the distinct
elites of the last generations on the same new terrains, best mean fitness), and both winners are
then measured on the same fresh terrains (C_mt, fall %, distance).

Writes DIR/curves.csv (method, seed, generation, evaluations, best and mean fitness),
DIR/winners.csv, DIR/compare_fitness.png/.svg (best and mean fitness against evaluations, mean
and min-max band over seeds), DIR/compare_winners.png/.svg and DIR/summary.md.
"""

from __future__ import annotations

import argparse
import csv
import os
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
DEFAULT_START = ROOT / "docs" / "results" / "paper_lpd_winner_seed1.yaml"
KINDS = ["walk", "init"]  # the genes CMA-ES optimises
EVOLUTION, TOURNAMENT = 0, 1  # parallel::TerrainKind


@dataclass
class Settings:
    start: Path
    seeds: list[int]
    population: int
    generations: int
    torque_budget_Nms: float
    sigma0: float
    es_sigma: float
    sep: bool
    elites: int
    tournament_terrains: int
    fresh_terrains: int
    fresh_seed: int
    threads: int
    out: Path
    trial_yaml: str = field(default="terrain: {preset: paper2d}\ntime_cap: 120\n")


@dataclass
class Curve:
    evaluations: list[int] = field(default_factory=list)
    best: list[float] = field(default_factory=list)
    mean: list[float] = field(default_factory=list)


def lrwalk_command() -> list[str]:
    """The lrwalk binary of the build (LRWALK_BUILD_DIR or build/), else scripts/lrwalk."""
    build = os.environ.get("LRWALK_BUILD_DIR")
    binary = Path(build) / "lrwalk" if build else ROOT / "build" / "lrwalk"
    return [str(binary)] if binary.is_file() else [str(ROOT / "scripts" / "lrwalk")]


def es_config(s: Settings, seed: int) -> str:
    """A one-stage experiment: FIL bootstrapped from the start genotype."""
    trial = "".join(f"  {line}\n" for line in s.trial_yaml.splitlines())
    return (
        f"seed: {seed}\nruns: 1\nthreads: {s.threads}\ntrial:\n{trial}"
        "stages:\n"
        "  - name: fil\n    mask: fil\n    init: bootstrap\n"
        f"    bootstrap_from: {s.start}\n    bootstrap_sigma: {s.sigma0}\n"
        f"    generations: {s.generations}\n    torque_budget: {s.torque_budget_Nms}\n"
        f"    strategy: {{population: {s.population}, sigma: {s.es_sigma}}}\n"
        f"    tournament: {{elites: {s.elites}, terrains: {s.tournament_terrains}, final_terrains: 0}}\n"
    )


def run_es(s: Settings, seed: int, lrwalk):
    """Our ES through lrwalk evolve: its curve and tournament winner."""
    run = s.out / "es" / f"seed_{seed}"
    run.parent.mkdir(parents=True, exist_ok=True)
    cfg = s.out / "es" / f"seed_{seed}.yaml"
    cfg.write_text(es_config(s, seed))
    subprocess.run([*lrwalk_command(), "evolve", str(cfg), "--out", str(run)], check=True,
                   stdout=subprocess.DEVNULL)
    curve = Curve()
    with open(run / "generations.csv") as f:
        for row in csv.DictReader(f):
            curve.evaluations.append(int(row["evaluations"]))
            curve.best.append(float(row["max_fitness"]))
            curve.mean.append(float(row["mean_fitness"]))
    return curve, lrwalk.Genotype.load(run / "best_fil.yaml")


def tournament(lrwalk, elites, s: Settings, seed: int, trial_config: Path):
    """The engine's tournament (evolve/experiment.cpp): distinct elites, each on the same
    tournament terrains (seed, stage 0, j, tournament), the best mean fitness wins."""
    distinct, texts = [], set()
    for g in elites:
        t = g.to_yaml()
        if t not in texts:
            texts.add(t)
            distinct.append(g)
    nt = s.tournament_terrains
    keys = np.array([[seed, 0, j, TOURNAMENT] for _ in distinct for j in range(nt)], dtype=np.uint64)
    index = np.repeat(np.arange(len(distinct)), nt)
    r = lrwalk.evaluate_keys(distinct, keys, genotype_index=index,
                             torque_budget_Nms=s.torque_budget_Nms, config=trial_config,
                             threads=s.threads)
    means = r["fitness_m"].reshape(len(distinct), nt).mean(axis=1)
    return distinct[int(np.argmax(means))]


def run_cma(s: Settings, seed: int, lrwalk, trial_config: Path):
    """pycma on the FIL weights, each generation evaluated through lrwalk.evaluate_keys."""
    import cma

    start = lrwalk.Genotype.load(s.start).with_mask("fil")
    x0 = start.to_vector(KINDS)
    opts = {"popsize": s.population, "seed": seed, "verbose": -9, "CMA_diagonal": s.sep,
            "maxiter": s.generations}
    es = cma.CMAEvolutionStrategy(x0, s.sigma0, opts)
    curve, elites = Curve(), []
    evaluations = 0
    for gen in range(s.generations):
        xs = es.ask()
        genotypes = [start.with_vector(np.asarray(x, dtype=np.float64), KINDS) for x in xs]
        keys = np.array([[seed, gen, i, EVOLUTION] for i in range(len(xs))], dtype=np.uint64)
        r = lrwalk.evaluate_keys(genotypes, keys, torque_budget_Nms=s.torque_budget_Nms,
                                 config=trial_config, threads=s.threads)
        fitness = r["fitness_m"]
        es.tell(xs, list(-fitness))  # pycma minimises
        evaluations += len(xs)
        curve.evaluations.append(evaluations)
        curve.best.append(float(fitness.max()))
        curve.mean.append(float(fitness.mean()))
        elites.append(genotypes[int(np.argmax(fitness))])
    return curve, tournament(lrwalk, elites[-s.elites:], s, seed, trial_config)


def fresh(lrwalk, winner, s: Settings, trial_config: Path) -> dict:
    """The winner on the fresh terrains (trials 0.. of fresh_seed, as lrwalk eval)."""
    r = lrwalk.evaluate(winner, seeds=[s.fresh_seed], terrains=s.fresh_terrains,
                        config=trial_config, overrides=[f"torque_budget={s.torque_budget_Nms}"],
                        threads=s.threads)[0, 0]
    walking = r[~r["fell"]]
    return {
        "mean_fitness_m": float(r["fitness_m"].mean()),
        "fall_pct": 100.0 * float(r["fell"].mean()),
        "cmt_walking": float(np.nanmean(walking["cmt"])) if len(walking) else float("nan"),
        "speed_walking_mps": float(np.nanmean(walking["speed_mps"])) if len(walking) else float("nan"),
    }


def plot(curves: dict, winners: list[dict], out: Path) -> None:
    from . import style

    plt = style.plt
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.4), sharey=True)
    colours = {"es": "#1d3557", "cma": "#e4572e"}
    labels = {"es": "paper ES", "cma": "CMA-ES"}
    for ax, what in zip(axes, ("best", "mean")):
        for method, runs in curves.items():
            evals = np.asarray(runs[0].evaluations)
            values = np.array([getattr(c, what) for c in runs])
            ax.plot(evals, values.mean(axis=0), color=colours[method], label=labels[method])
            ax.fill_between(evals, values.min(axis=0), values.max(axis=0), color=colours[method],
                            alpha=0.2, lw=0)
        ax.set_xlabel("evaluations")
        ax.set_title(f"{what} fitness of a generation")
    axes[0].set_ylabel("fitness (m)")
    axes[0].legend(frameon=False)
    fig.tight_layout()
    style.save(fig, out, "compare_fitness")

    fig, axes = plt.subplots(1, 2, figsize=(7, 3))
    for ax, key, title in ((axes[0], "cmt_walking", "C_mt of walking trials"),
                           (axes[1], "fall_pct", "falls (%)")):
        for k, method in enumerate(("es", "cma")):
            vals = [w[key] for w in winners if w["method"] == method]
            ax.bar(k, np.nanmean(vals), color=colours[method], alpha=0.5)
            ax.plot([k] * len(vals), vals, "o", color=colours[method])
        ax.set_xticks([0, 1], [labels["es"], labels["cma"]])
        ax.set_title(title)
    fig.tight_layout()
    style.save(fig, out, "compare_winners")


def parse_args(argv) -> Settings:
    p = argparse.ArgumentParser(prog="scripts/compare_optimizers", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", required=True, type=Path, help="output directory")
    p.add_argument("--start", type=Path, default=DEFAULT_START, help="LPD genotype to start from")
    p.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    p.add_argument("--population", type=int, default=50)
    p.add_argument("--generations", type=int, default=40)
    p.add_argument("--torque-budget", type=float, default=1000.0, help="C_tau, N m s (FIL: 1000)")
    p.add_argument("--sigma0", type=float, default=0.05,
                   help="CMA-ES initial step size = the ES bootstrap sigma (default 0.05)")
    p.add_argument("--es-sigma", type=float, default=0.005, help="the ES mutation sigma (FIL: 0.005)")
    p.add_argument("--sep", action="store_true", help="diagonal sep-CMA-ES instead of full CMA-ES")
    p.add_argument("--elites", type=int, default=10, help="tournament: elites of the last N generations")
    p.add_argument("--tournament-terrains", type=int, default=20)
    p.add_argument("--fresh-terrains", type=int, default=1000)
    p.add_argument("--fresh-seed", type=int, default=777)
    p.add_argument("--threads", type=int, default=0)
    a = p.parse_args(argv)
    return Settings(a.start.resolve(), a.seeds, a.population, a.generations, a.torque_budget,
                    a.sigma0, a.es_sigma, a.sep, a.elites, a.tournament_terrains, a.fresh_terrains,
                    a.fresh_seed, a.threads, a.out)


def main(argv=None) -> int:
    import lrwalk

    s = parse_args(argv)
    s.out.mkdir(parents=True, exist_ok=True)
    trial_config = s.out / "trial.yaml"
    trial_config.write_text(s.trial_yaml)
    curves: dict[str, list[Curve]] = {"es": [], "cma": []}
    winners = []
    for seed in s.seeds:
        for method in ("es", "cma"):
            t0 = time.perf_counter()
            if method == "es":
                curve, winner = run_es(s, seed, lrwalk)
            else:
                curve, winner = run_cma(s, seed, lrwalk, trial_config)
            curves[method].append(curve)
            winner.save(s.out / f"winner_{method}_seed{seed}.yaml")
            w = {"method": method, "seed": seed, "wall_s": time.perf_counter() - t0,
                 "final_best_fitness_m": curve.best[-1], **fresh(lrwalk, winner, s, trial_config)}
            winners.append(w)
            print(f"{method} seed {seed}: " + ", ".join(
                f"{k} {v:.4g}" for k, v in w.items() if isinstance(v, float)), file=sys.stderr)

    with open(s.out / "curves.csv", "w", newline="") as f:
        out = csv.writer(f)
        out.writerow(["method", "seed", "generation", "evaluations", "best_fitness_m", "mean_fitness_m"])
        for method, runs in curves.items():
            for seed, c in zip(s.seeds, runs):
                for g, (e, b, m) in enumerate(zip(c.evaluations, c.best, c.mean)):
                    out.writerow([method, seed, g, e, b, m])
    with open(s.out / "winners.csv", "w", newline="") as f:
        table = csv.DictWriter(f, fieldnames=list(winners[0]))
        table.writeheader()
        table.writerows(winners)
    plot(curves, winners, s.out)

    lines = ["| method | seed | final best (m) | fresh mean fitness (m) | falls (%) | C_mt walking | wall (s) |",
             "|---|---|---|---|---|---|---|"]
    for w in winners:
        lines.append(f"| {w['method']} | {w['seed']} | {w['final_best_fitness_m']:.2f} | "
                     f"{w['mean_fitness_m']:.2f} | {w['fall_pct']:.1f} | {w['cmt_walking']:.4f} | "
                     f"{w['wall_s']:.0f} |")
    for method in ("es", "cma"):
        ws = [w for w in winners if w["method"] == method]
        lines.append(f"| **{method} mean** | | {np.mean([w['final_best_fitness_m'] for w in ws]):.2f} | "
                     f"{np.mean([w['mean_fitness_m'] for w in ws]):.2f} | "
                     f"{np.mean([w['fall_pct'] for w in ws]):.1f} | "
                     f"{np.nanmean([w['cmt_walking'] for w in ws]):.4f} | |")
    (s.out / "summary.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
