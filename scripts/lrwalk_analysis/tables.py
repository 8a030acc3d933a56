"""Tables 3-5 of the paper from run directories, each with the paper's values beside ours.

- Table 3 (Section 3.2): how often each connection survived pruning, over the pruned runs, from
  the mask of each run's post-pruning winner (the connections left when pruning stopped).
- Table 4 (Section 3.3): C_mt and fall %, mean +- sd over the tournament winners (one per run) /
  the best winner, from each winner's final_<stage>.csv (the paper: 1000 fresh terrains).
- Table 5 (Section 3.4): speed, step length and % double stance, each winner's mean over its trials
  without a fall, then mean +- sd over winners (the paper: 100 successful trials per winner).

With one winner there is no sd over winners; Table 5 then gives the sd over that winner's trials
and marks it (the paper's sd is between winners)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pandas as pd

from .layout import FRAMEWORKS, INPUTS, NETWORK_TITLES, NETWORKS, is_fixed
from .paper import PaperResults
from .rundir import Run


def _fmt(x, digits):
    return "—" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{x:.{digits}f}"


def _sd(values):
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    return float(np.std(v, ddof=1)) if len(v) > 1 else float("nan")


# ---- Table 3 ------------------------------------------------------------------------------------

@dataclasses.dataclass
class Table3:
    frequency: np.ndarray      # (16 inputs, 6 networks), share of pruned runs keeping it
    runs: list[str]
    sources: list[str]         # where each run's mask came from
    paper: np.ndarray

    def nonlocal_mean(self):
        """Mean survival of each network's removable connections (Section 3.2's 61%, 51%, ...)."""
        return _nonlocal_means(self.frequency)

    def agreement(self):
        """How far our survival follows the paper's over the 78 removable connections: the paper's
        mean survival of those kept in at least half of our runs and of the others, and the rank
        correlation (Spearman's rho, ties ranked by their mean) of the two survival tables."""
        ours, paper = _removable(self.frequency), _removable(self.paper)
        kept = ours >= 0.5
        mean = lambda v: float(np.mean(v)) if len(v) else float("nan")
        ranks = [pd.Series(v).rank().to_numpy() for v in (ours, paper)]
        rho = float(np.corrcoef(*ranks)[0, 1]) if np.ptp(ours) > 0 else float("nan")
        return mean(paper[kept]), mean(paper[~kept]), rho

    def to_frame(self) -> pd.DataFrame:
        rows = []
        for i, inp in enumerate(INPUTS):
            row = {"input": inp}
            for j, net in enumerate(NETWORKS):
                row[f"{net}_ours"] = self.frequency[i, j]
                row[f"{net}_paper"] = self.paper[i, j]
            rows.append(row)
        return pd.DataFrame(rows)

    def markdown(self) -> str:
        head = "| input | " + " | ".join(NETWORK_TITLES[n] for n in NETWORKS) + " |"
        sep = "|---|" + "---|" * len(NETWORKS)
        lines = [head, sep]
        for i, inp in enumerate(INPUTS):
            cells = []
            for j, net in enumerate(NETWORKS):
                cell = f"{self.frequency[i, j]:.2f} ({self.paper[i, j]:.2f})"
                cells.append(f"**{cell}**" if is_fixed(net, inp) else cell)
            lines.append(f"| `{inp}` | " + " | ".join(cells) + " |")
        ours, paper = self.nonlocal_mean(), _nonlocal_means(self.paper)
        lines.append("| non-local kept | " + " | ".join(
            f"{o:.0%} ({p:.0%})" for o, p in zip(ours, paper)) + " |")
        kept, pruned, rho = self.agreement()
        lines += ["", f"Agreement with the paper over the 78 removable connections: those kept in at "
                  f"least half of our runs survived in {kept:.0%} of the paper's runs, the others in "
                  f"{pruned:.0%}; rank correlation of the two tables {rho:.2f}."]
        return "\n".join(lines)


def _removable(table, network=None):
    """A (16 inputs, 6 networks) table's entries at the removable (non-local) connections,
    input-major; only network `network`'s if given."""
    return np.asarray([table[i, j] for i, inp in enumerate(INPUTS) for j, net in enumerate(NETWORKS)
                       if network in (None, j) and not is_fixed(net, inp)])


def _nonlocal_means(table):
    """Each network's mean over its removable connections."""
    return [float(np.mean(_removable(table, j))) for j in range(len(NETWORKS))]


def table3(runs: list[Run], paper: PaperResults):
    """Table 3 over the runs that finished a pruning stage, or (None, reason)."""
    masks, labels, sources, skipped = [], [], [], []
    for r in runs:
        mask, source = r.pruned_mask()
        if mask is None:
            skipped.append(f"{r.label}: {source}")
            continue
        masks.append(mask)
        labels.append(r.label)
        sources.append(source)
    if not masks:
        why = "; ".join(skipped) if skipped else "no runs"
        return None, f"no run has a finished pruning stage ({why})"
    freq = np.array([[np.mean([inp in m[net] for m in masks]) for net in NETWORKS] for inp in INPUTS])
    return Table3(frequency=freq, runs=labels, sources=sources, paper=paper.table3), None


# ---- Tables 4 and 5 -----------------------------------------------------------------------------

@dataclasses.dataclass
class WinnerFigures:
    """One tournament winner's figures on its final terrains."""
    run: str
    stage: str
    framework: str
    trials: int
    cmt: float                 # mean over trials with a finite C_mt
    fall_pct: float
    ok_trials: int             # trials without a fall
    speed_mps: float           # means over the trials without a fall
    step_length_m: float
    double_stance_pct: float
    speed_sd: float            # sds over those trials
    step_length_sd: float
    double_stance_sd: float


def winner_figures(runs: list[Run]) -> list[WinnerFigures]:
    out = []
    for r in runs:
        for s in r.stages:
            if s.framework is None or s.final is None or s.final.empty:
                continue
            f = s.final
            fell = f["fell"].astype(bool)
            ok = f[~fell]

            def mean(col, df):
                v = pd.to_numeric(df[col], errors="coerce")
                v = v[np.isfinite(v)]
                return float(v.mean()) if len(v) else float("nan")

            out.append(WinnerFigures(
                run=r.label, stage=s.name, framework=s.framework, trials=len(f),
                cmt=mean("cmt", f), fall_pct=100.0 * float(fell.mean()), ok_trials=len(ok),
                speed_mps=mean("speed_mps", ok), step_length_m=mean("step_length_m", ok),
                double_stance_pct=mean("double_stance_pct", ok),
                speed_sd=_sd(ok["speed_mps"]), step_length_sd=_sd(ok["step_length_m"]),
                double_stance_sd=_sd(ok["double_stance_pct"])))
    return out


@dataclasses.dataclass
class Table4Row:
    framework: str
    winners: int
    trials: int                # final terrains per winner (mean)
    cmt_mean: float
    cmt_sd: float
    cmt_best: float
    fall_mean: float
    fall_sd: float
    fall_best: float
    paper: dict


def table4(figs: list[WinnerFigures], paper: PaperResults) -> list[Table4Row]:
    rows = []
    for fw in FRAMEWORKS:
        w = [f for f in figs if f.framework == fw]
        if not w:
            continue
        cmt = np.array([f.cmt for f in w])
        fall = np.array([f.fall_pct for f in w])
        rows.append(Table4Row(framework=fw, winners=len(w), trials=int(round(np.mean([f.trials for f in w]))),
                              cmt_mean=float(np.nanmean(cmt)), cmt_sd=_sd(cmt),
                              cmt_best=float(np.nanmin(cmt)), fall_mean=float(fall.mean()),
                              fall_sd=_sd(fall), fall_best=float(fall.min()),
                              paper=paper.table4.get(fw, {})))
    return rows


def table4_markdown(rows: list[Table4Row]) -> str:
    lines = ["| framework | winners | terrains each | C_mt ours (mean ± sd / best) | C_mt paper | "
             "fall % ours (mean ± sd / best) | fall % paper |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        p = r.paper
        paper_cmt = (f"{p['cmt_mean']:.3f} ± {p['cmt_sd']:.3f} / {p['cmt_best']:.3f}" if p else "—")
        paper_fall = (f"{p['fall_mean']:.1f} ± {p['fall_sd']:.1f} / {p['fall_best']:.1f}" if p else "—")
        lines.append(f"| {r.framework} | {r.winners} | {r.trials} | "
                     f"{_fmt(r.cmt_mean, 3)} ± {_fmt(r.cmt_sd, 3)} / {_fmt(r.cmt_best, 3)} | {paper_cmt} | "
                     f"{_fmt(r.fall_mean, 1)} ± {_fmt(r.fall_sd, 1)} / {_fmt(r.fall_best, 1)} | {paper_fall} |")
    return "\n".join(lines)


@dataclasses.dataclass
class Table5Row:
    framework: str
    winners: int
    ok_trials: int             # trials without a fall, summed over winners
    speed: tuple               # (mean, sd)
    step_length: tuple
    double_stance: tuple
    sd_over: str               # "winners" or "trials" (a single winner)
    paper: dict


def table5(figs: list[WinnerFigures], paper: PaperResults) -> list[Table5Row]:
    rows = []
    for fw in FRAMEWORKS:
        w = [f for f in figs if f.framework == fw and f.ok_trials > 0]
        if not w:
            continue
        if len(w) > 1:
            def ms(attr, _sd_attr):
                v = np.array([getattr(f, attr) for f in w])
                return float(np.nanmean(v)), _sd(v)
            sd_over = "winners"
        else:
            def ms(attr, sd_attr):
                return getattr(w[0], attr), getattr(w[0], sd_attr)
            sd_over = "trials"
        rows.append(Table5Row(framework=fw, winners=len(w), ok_trials=sum(f.ok_trials for f in w),
                              speed=ms("speed_mps", "speed_sd"),
                              step_length=ms("step_length_m", "step_length_sd"),
                              double_stance=ms("double_stance_pct", "double_stance_sd"),
                              sd_over=sd_over, paper=paper.table5.get(fw, {})))
    return rows


def table5_markdown(rows: list[Table5Row]) -> str:
    lines = ["| framework | winners | trials without a fall | speed m/s ours | paper | "
             "step length m ours | paper | double stance % ours | paper |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        mark = "" if r.sd_over == "winners" else " †"
        p = r.paper

        def pp(key, d):
            return f"{p[key][0]:.{d}f} ± {p[key][1]:.{d}f}" if p and key in p else "—"
        lines.append(f"| {r.framework} | {r.winners} | {r.ok_trials} | "
                     f"{_fmt(r.speed[0], 2)} ± {_fmt(r.speed[1], 2)}{mark} | {pp('speed_mps', 2)} | "
                     f"{_fmt(r.step_length[0], 3)} ± {_fmt(r.step_length[1], 3)}{mark} | {pp('step_length_m', 3)} | "
                     f"{_fmt(r.double_stance[0], 2)} ± {_fmt(r.double_stance[1], 2)}{mark} | {pp('double_stance_pct', 2)} |")
    if any(r.sd_over == "trials" for r in rows):
        lines.append("\n† one winner: sd over its trials without a fall (the paper's sd is between winners).")
    return "\n".join(lines)
