#!/usr/bin/env python3
"""Tabulate short diagnostic runs (docs/REPRODUCTION.md): one row per run directory, then the
mean over the runs of each cell. A cell is the run directory's name without its `_s<seed>` suffix.

    scripts/dev/cells.py /work/exp/e1_*        [--stage lpd]
"""
import argparse
import pathlib
import re
import statistics

import yaml


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("runs", nargs="+", type=pathlib.Path)
    ap.add_argument("--stage", default=None, help="stage name (default: the last in summary.yaml)")
    a = ap.parse_args()
    cells: dict[str, list[dict]] = {}
    print(f"{'run':34s} {'gens':>5s} {'best':>6s} {'fit':>6s} {'fall%':>6s} {'C_mt':>6s} {'m/s':>5s} {'step':>5s} {'DS%':>5s}")
    for d in sorted(a.runs):
        summ = d / "summary.yaml"
        gens = d / "generations.csv"
        ng, best = 0, float("nan")
        if gens.exists():
            rows = [r.split(",") for r in gens.read_text().splitlines()[1:] if r]
            ng = len(rows)
            hdr = gens.read_text().splitlines()[0].split(",")
            if rows and "max_fitness" in hdr:
                i = hdr.index("max_fitness")
                tail = rows[-20:]
                best = statistics.mean(float(r[i]) for r in tail)
        if not summ.exists():
            print(f"{d.name:34s} {ng:5d} {best:6.1f}   (running)")
            continue
        s = yaml.safe_load(summ.read_text())["stages"]
        st = s[a.stage] if a.stage else s[list(s)[-1]]
        row = dict(best=best, fit=st["fitness_m"]["mean"], fall=st["fall_pct"], cmt=st["cmt"]["mean"],
                   speed=st["speed_mps"]["mean"], step=st["step_length_m"]["mean"],
                   ds=st["double_stance_pct"]["mean"])
        print(f"{d.name:34s} {ng:5d} {best:6.1f} {row['fit']:6.1f} {row['fall']:6.1f} {row['cmt']:6.3f} "
              f"{row['speed'] or float('nan'):5.2f} {row['step'] or float('nan'):5.2f} {row['ds'] or float('nan'):5.1f}")
        cells.setdefault(re.sub(r"_s\d+$", "", d.name), []).append(row)
    print()
    for c, rs in cells.items():
        def ms(k):
            v = [r[k] for r in rs if r[k] is not None]
            return f"{statistics.mean(v):.3f}" + (f"±{statistics.stdev(v):.3f}" if len(v) > 1 else "")
        print(f"{c:30s} n={len(rs)}  fit {ms('fit')}  falls {ms('fall')}  C_mt {ms('cmt')}  "
              f"speed {ms('speed')}  step {ms('step')}  DS {ms('ds')}")


if __name__ == "__main__":
    main()
