#!/usr/bin/env python3
"""Every tournament candidate of a stage on the same fresh terrains: falls against C_mt
(docs/REPRODUCTION.md, E23). A stage's tournament ranks its last generations' elites by mean
fitness on a few terrains; this evaluates each of them (`elites_<stage>.yaml`) on N terrains with
`lrwalk eval` and prints, per run, the spread of falls and C_mt, their correlation, and how many
elites meet both of issue 11's LPD targets; with the fall causes of the eval CSV, the swing-foot
scuffs per stance phase and the share of falls that are trips, and their correlations (E31).

    scripts/dev/elites_front.py docs/results/paper2d/seed2 docs/results/lpd_k3/seed2 \
        --stage lpd --terrains 200 --seed 77 --work /work/exp/e23

Each elite's trials go to <work>/<run name>/g<generation>.csv (kept, so a second call only
summarises); the per-elite table to <work>/elites_front.csv.
"""
import argparse
import pathlib
import subprocess

import pandas as pd
import yaml

ROOT = pathlib.Path(__file__).resolve().parents[2]


def run_name(run: pathlib.Path) -> str:
    return f"{run.parent.name}_{run.name}"


def evaluate(run: pathlib.Path, stage: str, out: pathlib.Path, terrains: int, seed: int, lrwalk: str) -> None:
    out.mkdir(parents=True, exist_ok=True)
    for elite in yaml.safe_load((run / f"elites_{stage}.yaml").read_text()):
        csv = out / f"g{elite['generation']}.csv"
        if csv.exists():
            continue
        genotype = out / f"g{elite['generation']}.yaml"
        genotype.write_text(elite["genotype"])
        subprocess.run([lrwalk, "eval", str(genotype), "-n", str(terrains), "--seed", str(seed),
                        "-j", "1", "-o", str(csv)], check=True, stdout=subprocess.DEVNULL)


def summarise(name: str, out: pathlib.Path) -> pd.DataFrame:
    rows = []
    for csv in sorted(out.glob("g*.csv")):
        t = pd.read_csv(csv)
        walked = t[t.fell == 0]
        row = dict(run=name, generation=int(csv.stem[1:]), falls_pct=100 * t.fell.mean(),
                   fitness_m=t.fitness_m.mean(), cmt_all=t.cmt.mean(), cmt=walked.cmt.mean(),
                   speed_mps=walked.speed_mps.mean(), step_m=walked.step_length_m.mean())
        if "swing_scuffs" in t:  # how they fall (docs/MODEL2D.md "Fall causes"; E31)
            row["scuffs_per_stance"] = t.swing_scuffs.sum() / max(1, t.stance_phases.sum())
            row["trip_pct_of_falls"] = 100 * (t.fall_cause == "trip").sum() / max(1, t.fell.sum())
        rows.append(row)
    return pd.DataFrame(rows)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", type=pathlib.Path)
    ap.add_argument("--stage", default="lpd")
    ap.add_argument("--terrains", type=int, default=200)
    ap.add_argument("--seed", type=int, default=77)
    ap.add_argument("--work", type=pathlib.Path, required=True)
    ap.add_argument("--max-falls", type=float, default=30.0, help="falls target, %% (issue 11: 30)")
    ap.add_argument("--max-cmt", type=float, default=0.25, help="C_mt target (issue 11, LPD: 0.25)")
    ap.add_argument("--lrwalk", default=str(ROOT / "build" / "lrwalk"))
    a = ap.parse_args()
    tables = []
    for run in a.runs:
        out = a.work / run_name(run)
        evaluate(run, a.stage, out, a.terrains, a.seed, a.lrwalk)
        tables.append(summarise(run_name(run), out))
    table = pd.concat(tables)
    table.to_csv(a.work / "elites_front.csv", index=False)
    print(f"{'run':24s} {'elites':>6s} {'falls %':>11s} {'C_mt':>11s} {'corr':>5s} "
          f"{'5 least falling: falls, C_mt':>29s} {'both':>4s}")
    for name, g in table.groupby("run", sort=False):
        safest = g.nsmallest(5, "falls_pct")
        both = int(((g.falls_pct <= a.max_falls) & (g.cmt <= a.max_cmt)).sum())
        print(f"{name:24s} {len(g):6d} {g.falls_pct.min():5.1f}-{g.falls_pct.max():4.1f} "
              f"{g.cmt.min():.3f}-{g.cmt.max():.3f} {g.falls_pct.corr(g.cmt):5.2f} "
              f"{safest.falls_pct.mean():20.1f} %, {safest.cmt.mean():.3f} {both:4d}")
    if "scuffs_per_stance" in table:
        print(f"\n{'run':24s} {'scuffs per stance':>17s} {'trips % of falls':>16s} "
              f"{'corr(falls, scuffs)':>19s} {'corr(scuffs, C_mt)':>18s}")
        for name, g in table.groupby("run", sort=False):
            print(f"{name:24s} {g.scuffs_per_stance.min():8.3f}-{g.scuffs_per_stance.max():.3f} "
                  f"{g.trip_pct_of_falls.median():16.0f} {g.falls_pct.corr(g.scuffs_per_stance):19.2f} "
                  f"{g.scuffs_per_stance.corr(g.cmt):18.2f}")


if __name__ == "__main__":
    main()
