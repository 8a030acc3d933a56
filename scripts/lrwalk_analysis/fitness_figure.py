"""Figure 4: fitness against generation over all stages, mean and maximum with +-sd bands across
runs (Section 3.1). As in the paper, LPD fitness is scaled by 1/3 (LPD walkers had three times the
torque budget) and each run's pruning phase, whose length the stop rule sets, is rescaled to the
mean length before averaging; a run whose pruning phase did not finish (stopped by hand, or still
running) while others' did is left out from the pruning phase on, since its length is not the stop
rule's. Runs with different stage sequences (e.g. the RSIL runs of Figure 4b beside the FIL runs)
are drawn as separate groups."""

from __future__ import annotations

import dataclasses

import numpy as np

from .rundir import Run
from .style import plt, save

#: Section 3.1: "fitness values for the LPD phase were scaled by a third".
LPD_SCALE = 1.0 / 3.0


@dataclasses.dataclass
class StageSpan:
    name: str
    start: int               # first x (generation on the common axis)
    length: int              # generations on the common axis
    rescaled: bool           # True if runs were resampled to the mean length
    lengths: list[int]       # each drawn run's own length of the stage
    left_out: list[str] = dataclasses.field(default_factory=list)  # runs not drawn from here on


@dataclasses.dataclass
class CurveGroup:
    """Runs sharing one stage sequence, on one common generation axis."""
    stage_names: tuple[str, ...]
    runs: list[str]
    spans: list[StageSpan]
    max_fitness: np.ndarray      # (n_runs, n_generations), NaN where a run has no data
    mean_fitness: np.ndarray

    @property
    def generation(self):
        return np.arange(self.max_fitness.shape[1])

    @staticmethod
    def _stats(a):
        n = np.sum(np.isfinite(a), axis=0)
        with np.errstate(invalid="ignore"):
            mean = np.nanmean(np.where(n > 0, a, 0.0), axis=0) if a.size else a
            sd = np.nanstd(a, axis=0, ddof=1) if a.shape[0] > 1 else np.full(a.shape[1], np.nan)
        mean = np.where(n > 0, mean, np.nan)
        sd = np.where(n > 1, sd, np.nan)
        return mean, sd

    def max_stats(self):
        return self._stats(self.max_fitness)

    def mean_stats(self):
        return self._stats(self.mean_fitness)


def _resample(y: np.ndarray, n: int) -> np.ndarray:
    if len(y) == n:
        return y
    if len(y) == 1:
        return np.full(n, y[0])
    return np.interp(np.linspace(0.0, 1.0, n), np.linspace(0.0, 1.0, len(y)), y)


def last_attempt(stage_rows):
    """A stage's generations in run order, from its last start: a stage that restarted
    (stages[].restart, docs/CONFIG.md) begins again at stage generation 0, and its result is the
    last attempt's."""
    g = stage_rows.sort_values("generation")
    starts = np.flatnonzero(g["stage_generation"].to_numpy(int) == 0)
    return g.iloc[starts[-1]:] if len(starts) else g


def curve_groups(runs: list[Run]) -> list[CurveGroup]:
    """Groups runs by stage sequence and lays every group's stages end to end."""
    by_seq: dict[tuple, list[Run]] = {}
    for r in runs:
        if r.generations is not None and len(r.generations):
            by_seq.setdefault(r.stage_names, []).append(r)
    groups = []
    for seq, members in by_seq.items():
        spans, cols_max, cols_mean = [], [], []
        start = 0
        left_out: set[int] = set()   # members not drawn from a stage on
        for si, name in enumerate(seq):
            per_run = []
            for r in members:
                assert r.generations is not None  # members have generations (above)
                g = last_attempt(r.generations[r.generations["stage"].astype(str) == name])
                scale = LPD_SCALE if r.stages[si].framework == "LPD" else 1.0
                per_run.append((scale * g["max_fitness"].to_numpy(float),
                                scale * g["mean_fitness"].to_numpy(float), r.stages[si]))
            # a pruning phase stopped before its rule fired has no length of its own to rescale:
            # where other runs' finished, that run is left out from here on
            finished = [i for i, p in enumerate(per_run) if p[2].complete and i not in left_out]
            if finished and all(p[2].prunes for p in per_run):
                left_out |= {i for i in range(len(per_run)) if i not in finished}
            drawn = [i for i in range(len(per_run)) if i not in left_out]
            lengths = [len(per_run[i][0]) for i in drawn]
            if max(lengths, default=0) == 0:
                continue
            # the paper rescales the pruning phase (its length varies run to run) to its mean
            rescale = (all(per_run[i][2].prunes and per_run[i][2].complete for i in drawn)
                       and len(set(lengths)) > 1 and min(lengths) > 0)
            length = int(round(np.mean(lengths))) if rescale else max(lengths)
            mx = np.full((len(members), length), np.nan)
            mn = np.full((len(members), length), np.nan)
            for i in drawn:
                ymax, ymean, _ = per_run[i]
                if rescale:
                    mx[i], mn[i] = _resample(ymax, length), _resample(ymean, length)
                else:
                    mx[i, :len(ymax)], mn[i, :len(ymean)] = ymax, ymean
            spans.append(StageSpan(name=name, start=start, length=length, rescaled=rescale,
                                   lengths=lengths,
                                   left_out=[members[i].label for i in sorted(left_out)]))
            cols_max.append(mx)
            cols_mean.append(mn)
            start += length
        if spans:
            groups.append(CurveGroup(stage_names=seq, runs=[r.label for r in members], spans=spans,
                                     max_fitness=np.concatenate(cols_max, axis=1),
                                     mean_fitness=np.concatenate(cols_mean, axis=1)))
    return groups


def plot_fitness(groups: list[CurveGroup], out_dir, figure=4):
    """Figure 4 (the 2D pipeline) or Figure 7 (a 3D run's stages): figure<N>_fitness.png/.svg."""
    fig, ax = plt.subplots(figsize=(8.0, 4.2))
    colours = [("#1d3557", "#e07a1f"), ("#2a9d3a", "#9b2226"), ("#6a4c93", "#8d6e53")]
    for gi, g in enumerate(groups):
        c_max, c_mean = colours[gi % len(colours)]
        lw = 2.2 if gi == 0 and len(groups) > 1 else 1.4
        tag = f" [{'→'.join(g.stage_names)}, {len(g.runs)} run{'s' if len(g.runs) != 1 else ''}]" \
            if len(groups) > 1 else ""
        x = g.generation
        for (mean, sd), colour, what in ((g.max_stats(), c_max, "max"), (g.mean_stats(), c_mean, "mean")):
            ax.plot(x, mean, color=colour, lw=lw, label=f"{what} fitness{tag}")
            if np.any(np.isfinite(sd)):
                ax.fill_between(x, mean - sd, mean + sd, color=colour, alpha=0.18, lw=0)
                ax.plot(x, mean - sd, color=colour, lw=0.5, alpha=0.7)
                ax.plot(x, mean + sd, color=colour, lw=0.5, alpha=0.7)
    # stage boundaries of the first group
    if groups:
        top = ax.get_xaxis_transform()  # x in data, y in axes fraction
        for s in groups[0].spans:
            if s.start > 0:
                ax.axvline(s.start, color="0.6", lw=0.8, ls="--")
            label = s.name + (" (×1/3)" if s.name == "lpd" else "")
            ax.text(s.start + s.length / 2, 1.0, label, transform=top, ha="center", va="bottom",
                    fontsize=8, color="0.3")
    n_runs = sum(len(g.runs) for g in groups)
    sd_note = "±1 sd across runs" if any(len(g.runs) > 1 for g in groups) else "one run: no sd band"
    rescaled = [s for g in groups for s in g.spans if s.rescaled]
    ax.set_xlabel("generation (pruning phase rescaled to its mean length: "
                  + "; ".join(f"{min(s.lengths)}–{max(s.lengths)} → {s.length}" for s in rescaled) + ")"
                  if rescaled else "generation")
    ax.set_ylabel("fitness (m walked; LPD ×1/3)" if figure == 4 else "fitness (m walked)")
    ax.set_title(f"Figure {figure}: fitness over generations ({n_runs} run{'s' if n_runs != 1 else ''}, "
                 f"{sd_note})", pad=22)
    ax.set_xlim(0, max(g.max_fitness.shape[1] for g in groups) - 1 if groups else 1)
    ax.legend(loc="best", fontsize=8, frameon=False)
    return save(fig, out_dir, f"figure{figure}_fitness")
