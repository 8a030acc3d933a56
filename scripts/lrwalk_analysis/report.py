"""``scripts/report RUN_DIR [RUN_DIR ...] --out REPORT_DIR``: the paper's figures and tables from
lrwalk run directories (2D runs: Figures 4-6, Tables 3-5; 3D runs: Figures 7-8), PNG + SVG,
embedded in REPORT_DIR/report.md with the paper's values beside ours. An item whose inputs are
missing is left out with a line saying why; the report itself never fails for that."""

from __future__ import annotations

import argparse
import dataclasses
import shlex
import shutil
import sys
from pathlib import Path

import pandas as pd

from . import density_figure, filmstrip_figure, fitness_figure, survival_figure, tables
from .kinematics import (
    EvalTrial,
    config_path_for,
    default_lrwalk_binary,
    kinematics_is_3d,
    load_kinematics,
    load_kinematics3d,
    load_terrain,
    run_trials,
    terrain_path_for,
    trial3d_config_for,
    trial_config_for,
    write_trial_config,
)
from .paper import DEFAULT_PATH as PAPER_PATH
from .paper import load_paper_results
from .rundir import Run, RunDirError, find_runs
from .strides import gait_metrics, kinematics_heel_strikes


def parse_args(argv):
    p = argparse.ArgumentParser(prog="scripts/report", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("runs", nargs="+", metavar="RUN_DIR",
                   help="lrwalk evolve run directories (or folders of seed_* runs)")
    p.add_argument("--out", required=True, metavar="REPORT_DIR", help="where report.md and the figures go")
    p.add_argument("--kinematics", nargs="+", metavar="K.csv",
                   help="kinematics of lrwalk eval to use for Figures 5 and 6 (the first for Figure 5), "
                        "or, 3D trials', for Figure 8, instead of running lrwalk eval")
    p.add_argument("--stage", help="stage whose winner walks for Figures 5-6 (default: fil, as in the "
                                   "paper, else the first stage whose winner has gait initiation) and for "
                                   "Figure 8 (default: a 3D run's last stage, the curriculum in the paper)")
    p.add_argument("--strides-trials", type=int, default=20, metavar="N",
                   help="trials (fresh terrains) of kinematics for Figures 6 and 8 (default 20; the paper: "
                        "5000 and 1000)")
    p.add_argument("--eval-seed", type=int, default=1000, metavar="S",
                   help="terrain seed of the first of those trials; trial i uses S+i (default 1000)")
    p.add_argument("--kinematics-every", type=int, default=None, metavar="N",
                   help="record every N-th simulation step (default: 10 of the 2D walker's 0.2 ms, "
                        "500 Hz; 2 of the 3D walker's 1 ms, 500 Hz)")
    p.add_argument("--roles", choices=("stride", "controller"), default="stride",
                   help="Figure 6's stance foot: the foot whose heel strike opens the stride (default) "
                        "or the controller's stance column")
    p.add_argument("--lrwalk", type=Path, default=None, help="the lrwalk binary (default build/lrwalk)")
    p.add_argument("--paper", type=Path, default=PAPER_PATH, help="the paper's values (docs/paper-results.yaml)")
    p.add_argument("--keep-kinematics", action="store_true",
                   help="keep every trial's kinematics in REPORT_DIR/kinematics/ (default: only Figure 5's)")
    p.add_argument("--gif", action="store_true", help="also write gait.gif of Figure 5's trial")
    return p.parse_args(argv)


@dataclasses.dataclass
class TrialData:
    """One trial for Figures 5 and 6."""
    kinematics: pd.DataFrame
    terrain: pd.DataFrame | None
    fell: bool
    path: Path              # its kinematics CSV
    label: str              # how to name it in the report
    command: str = ""       # the lrwalk eval command that made it


class TrialPool:
    """What Figures 5 and 6 keep of the trials, which are read one at a time: every trial's
    resampled strides, and one whole trial for the filmstrip (the first without a fall, else the
    longest)."""

    def __init__(self, roles):
        self.roles = roles
        self.ok, self.fell = [], []          # per trial: strides (n, points, 7)
        self.n = self.n_ok = self.max_strikes = 0
        self.film: TrialData | None = None
        self.first_command = ""               # the lrwalk eval command of the first trial

    def add(self, td: TrialData) -> bool:
        """Adds a trial; True if it became the filmstrip's trial."""
        self.n += 1
        self.n_ok += not td.fell
        self.first_command = self.first_command or td.command
        self.max_strikes = max(self.max_strikes, len(kinematics_heel_strikes(td.kinematics)))
        (self.fell if td.fell else self.ok).append(density_figure.trial_strides(td.kinematics, td.fell, self.roles))
        better = (self.film is None or (self.film.fell and not td.fell) or
                  (self.film.fell and td.fell and td.kinematics["t"].iloc[-1] > self.film.kinematics["t"].iloc[-1]))
        if better:
            self.film = td
        return better

    def stride_set(self):
        """Strides of the trials without a fall; if every trial fell, of all (minus each fall)."""
        if self.ok:
            return density_figure.stride_set(self.ok, self.roles), f"{self.n_ok} trial(s) without a fall"
        return (density_figure.stride_set(self.fell, self.roles),
                f"{self.n} trial(s), every one of which fell (the last two strides before each fall left out)")


@dataclasses.dataclass
class Section:
    title: str
    body: str


def _img(paths, alt):
    png, svg = [Path(p).name for p in paths]
    return f"![{alt}]({png})\n\n[SVG]({svg})"


def choose_stage(runs: list[Run], wanted: str | None):
    """(run, stage, note) whose winner walks for Figures 5 and 6: the stage asked for; else the
    FIL winner, as in the paper, else the first stage whose winner starts with gait initiation,
    else the last finished stage (with a note). (None, None, reason) if there is none."""
    finished = [(r, s) for r in runs for s in r.stages if s.complete]
    if wanted:
        pick = next(((r, s) for r, s in finished if s.name == wanted), None)
        return (*pick, "") if pick else (None, None, f"no run has a finished stage '{wanted}'")
    with_init = [(r, s) for r, s in finished if (s.winner or {}).get("gait_initiation")]
    pick = next(((r, s) for r, s in with_init if s.name == "fil"), None) or next(iter(with_init), None)
    if pick:
        return (*pick, "")
    if finished:
        return (*finished[-1], " Its winner has no gait initiation: the trial starts from the standing pose.")
    return None, None, "no run has a finished stage (no best_<stage>.yaml)"


def fitness_section(runs, out):
    """Figure 4 of the 2D runs, or Figure 7 when every run is a 3D one."""
    figure = 7 if runs and all(r.is_3d for r in runs) else 4
    title = f"Figure {figure}: fitness over generations"
    groups = fitness_figure.curve_groups(runs)
    if not groups:
        return Section(title, "*Left out: no run has a generations.csv with any generation.*")
    paths = fitness_figure.plot_fitness(groups, out, figure)
    lines = [_img(paths, f"Figure {figure}"), ""]
    for g in groups:
        spans = ", ".join(f"{s.name} {s.length}" + (f" (rescaled from {min(s.lengths)}–{max(s.lengths)})"
                                                    if s.rescaled else "") for s in g.spans)
        lines.append(f"- {len(g.runs)} run(s) {', '.join(g.runs)}: generations per stage {spans}.")
        cut = next((s for s in g.spans if s.left_out), None)
        if cut is not None:
            lines.append(f"- left out from stage {cut.name} on (its pruning did not finish by the stop "
                         f"rule while the others' did): {', '.join(cut.left_out)}.")
    lines.append(("- LPD fitness is scaled by 1/3 (three times the torque budget, Section 3.1); "
                  if figure == 4 else "- ") +
                 "bands: ±1 sd across runs of the generation's maximum and mean fitness.")
    return Section(title, "\n".join(lines))


def _trial_row(t: EvalTrial, m):
    o = t.outcome
    return {"seed": t.seed, "fell": int(o["fell"]), "end_reason": o["end_reason"],
            "fitness_m": o["fitness_m"], "lrwalk_heel_strikes": int(o["heel_strikes"]),
            "our_heel_strikes": m.heel_strikes, "lrwalk_step_length_m": o["step_length_m"],
            "our_step_length_m": m.step_length_m, "lrwalk_double_stance_pct": o["double_stance_pct"],
            "our_double_stance_pct": m.double_stance_pct, "lrwalk_speed_mps": o["speed_mps"],
            "our_speed_mps": m.speed_mps}


def main(argv=None) -> int:
    args = parse_args(sys.argv[1:] if argv is None else argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    try:
        runs = find_runs(args.runs)
    except RunDirError as e:
        print(f"scripts/report: {e}", file=sys.stderr)
        return 2
    paper = load_paper_results(args.paper)
    sections: list[Section] = []
    notes: list[str] = []

    # ---- Figure 4 (2D) or 7 (3D)
    sections.append(fitness_section(runs, out))

    given = [Path(k) for k in args.kinematics or []]
    given3d = [k for k in given if kinematics_is_3d(k)]
    given2d = [k for k in given if k not in given3d]
    runs2d = [r for r in runs if not r.is_3d]
    runs3d = [r for r in runs if r.is_3d]
    if runs3d or given3d:
        sections.append(figure8_section(runs3d, given3d, args, out))
    if not (runs2d or given2d):
        return _write_report(out, runs, sections, argv)

    # ---- the trials for Figures 5 and 6, read one at a time
    pool = TrialPool(args.roles)
    kdir = out / "kinematics"
    kin_why = None
    walker, walker_note = None, ""
    if given2d:
        for k in given2d:
            pool.add(TrialData(load_kinematics(k), load_terrain(terrain_path_for(k)), False, k, f"`{k}`"))
        walker = f"the given kinematics ({pool.n} file(s))"
    else:
        run, stage, why = choose_stage(runs2d, args.stage)
        binary = args.lrwalk or default_lrwalk_binary()
        if run is None:
            kin_why = why
        elif not binary.is_file():
            kin_why = _not_built(binary)
        else:
            genotype = run.path / f"best_{stage.name}.yaml"
            seeds = _eval_seeds(args)
            cfg = write_trial_config(trial_config_for(run, stage), out / f"trial_config_{stage.name}.yaml")
            check = []
            for t in run_trials(binary, genotype, cfg, seeds, kdir, every=args.kinematics_every or 10):
                kin = load_kinematics(t.kinematics)
                check.append(_trial_row(t, gait_metrics(kin)))
                td = TrialData(kin, load_terrain(t.terrain), bool(t.outcome["fell"]), t.kinematics,
                               f"terrain seed {t.seed}", t.command)
                if pool.add(td):   # Figure 5's trial so far: keep its files beside the report
                    shutil.copy(t.kinematics, out / "gait_kinematics.csv")
                    if t.terrain.is_file():
                        shutil.copy(t.terrain, out / "gait_kinematics.terrain.csv")
                    if config_path_for(t.kinematics).is_file():  # its geometry, for scripts/view
                        shutil.copy(config_path_for(t.kinematics), out / "gait_kinematics.config.yaml")
                    td.path = out / "gait_kinematics.csv"
                if not args.keep_kinematics:
                    t.remove_files()
            _drop_kinematics_dir(kdir, args)
            check_df = pd.DataFrame(check)
            check_df.to_csv(out / "stride_check.csv", index=False)
            walker = (f"the winner of stage `{stage.name}` of run `{run.label}` (`{genotype}`), "
                      f"{pool.n} trial(s) on terrain seeds {seeds.start}–{seeds.stop - 1} with the "
                      f"stage's trial settings (`{cfg.name}`)")
            walker_note = why
            notes.append(_stride_check_text(check_df))

    # ---- Figure 5
    fig5 = "Figure 5: filmstrip from gait initiation"
    if pool.film is None:
        sections.append(Section(fig5, f"*Left out: {kin_why}.*"))
    else:
        film = pool.film
        paths = filmstrip_figure.plot_filmstrip(film.kinematics, film.terrain, out, max_frames=12)
        body = [_img(paths, "Figure 5"), "",
                f"Walker: {walker}.{walker_note} Shown: the trial on {film.label}"
                f"{' (every trial fell: the longest)' if film.fell else ' (the first without a fall)'}."]
        if film.command:
            body.append(f"\nIt was made with `{film.command}`.")
        if film.terrain is None:
            body.append("(no terrain file beside the kinematics: drawn without terrain)")
        from . import viewer
        viewer.write_html(film.kinematics, film.terrain, out / "gait.html", title=f"lrwalk: {film.path.name}")
        body.append(f"\nWatch it: [gait.html](gait.html) (self-contained; the same page as "
                    f"`scripts/view {film.path} --out gait.html`).")
        if args.gif:
            from . import animation
            animation.write_gif(film.kinematics, film.terrain, out / "gait.gif")
            body.append("\nAnimated: ![gait](gait.gif)")
        sections.append(Section(fig5, "\n".join(body)))

    # ---- Figure 6
    fig6 = "Figure 6: kinematics density over strides"
    if pool.n == 0:
        sections.append(Section(fig6, f"*Left out: {kin_why}.*"))
    else:
        ss, note = pool.stride_set()
        if ss.strides == 0:
            sections.append(Section(fig6, f"*Left out: no walking stride after gait initiation in the {pool.n} "
                                          f"trial(s) ({pool.n_ok} without a fall; at most {pool.max_strikes} "
                                          "heel strikes in a trial).*"))
        else:
            paths = density_figure.plot_density(ss, out)
            sections.append(Section(fig6, _img(paths, "Figure 6") + "\n\n" +
                                    f"{ss.strides} strides from {note} (the paper: thousands of strides "
                                    "from 5000 successful trials; more with `--strides-trials N`). "
                                    "The first stride of every trial (gait initiation) is left out; every "
                                    "stride is resampled to 100 points, so each weighs the same. "
                                    + ("Stance foot: the foot whose heel strike opens the stride."
                                       if args.roles == "stride" else
                                       "Stance foot: the controller's `stance` column.")))
    if notes:
        sections.append(Section("Stride segmentation check", "\n".join(notes)))

    # ---- Table 3
    t3, why = tables.table3(runs, paper)
    if t3 is None:
        sections.append(Section("Table 3: connections surviving pruning", f"*Left out: {why}.*"))
    else:
        paths = survival_figure.plot_survival(t3, out)
        t3.to_frame().to_csv(out / "table3.csv", index=False)
        sections.append(Section("Table 3: connections surviving pruning",
                                f"Share of the {len(t3.runs)} pruned run(s) ({', '.join(t3.runs)}) whose "
                                "post-pruning winner kept each connection; the paper's value (50 runs) in "
                                "brackets. Bold: local connections and bias (never pruned).\n\n"
                                + t3.markdown() + "\n\n" + _img(paths, "Table 3")))

    # ---- Tables 4 and 5
    figs = tables.winner_figures(runs)
    t4 = tables.table4(figs, paper)
    t5 = tables.table5(figs, paper)
    pd.DataFrame([dataclasses.asdict(f) for f in figs]).to_csv(out / "winners.csv", index=False)
    frameworks = "LPD = stage `lpd`, FIL = `fil`, SIL = `post_prune`, RSIL = `rsil`"
    if not t4:
        sections.append(Section("Table 4: performance benchmarks",
                                f"*Left out: no finished stage with a final_<stage>.csv ({frameworks}).*"))
    else:
        sections.append(Section("Table 4: performance benchmarks",
                                "Each stage winner on its final terrains (`final_<stage>.csv`; the paper: "
                                f"1000). Mean ± sd over winners / best winner. {frameworks}.\n\n"
                                + tables.table4_markdown(t4)))
    if not t5:
        sections.append(Section("Table 5: walking metrics",
                                "*Left out: no stage winner has a trial without a fall.*"))
    else:
        sections.append(Section("Table 5: walking metrics",
                                "Each winner's mean over its final trials without a fall (the paper: 100 "
                                "successful trials per winner), then mean ± sd over winners.\n\n"
                                + tables.table5_markdown(t5)))

    return _write_report(out, runs, sections, argv)


def _write_report(out: Path, runs: list[Run], sections: list[Section], argv) -> int:
    write_markdown(out / "report.md", runs, sections, argv if argv is not None else sys.argv[1:])
    print(f"scripts/report: wrote {out / 'report.md'}")
    return 0


def _not_built(binary: Path) -> str:
    return f"the lrwalk binary {binary} is not built (scripts/build.sh), or pass --kinematics"


def _eval_seeds(args) -> range:
    """The terrain seeds of the report's own trials (--eval-seed, --strides-trials)."""
    return range(args.eval_seed, args.eval_seed + max(1, args.strides_trials))


def _drop_kinematics_dir(kdir: Path, args):
    """Removes the trials' kinematics folder once emptied (unless --keep-kinematics)."""
    if not args.keep_kinematics and kdir.is_dir() and not any(kdir.iterdir()):
        kdir.rmdir()


def choose_stage3d(runs3d: list[Run], wanted: str | None):
    """(run, stage, note) whose winner walks for Figure 8: the stage asked for, else the last
    finished stage of the first 3D run that has one (the curriculum's, as in the paper's Section
    3.5.2). (None, None, reason) if there is none."""
    finished = [(r, s) for r in runs3d for s in r.stages if s.complete]
    if wanted:
        pick = next(((r, s) for r, s in finished if s.name == wanted), None)
        return (*pick, "") if pick else (None, None, f"no 3D run has a finished stage '{wanted}'")
    for r in runs3d:
        done = [s for s in r.stages if s.complete]
        if done:
            return r, done[-1], ""
    return None, None, "no 3D run has a finished stage (no best_<stage>.yaml)"


def figure8_section(runs3d: list[Run], given3d: list[Path], args, out: Path) -> Section:
    """Figure 8: the 3D walker's kinematics density over strides, from the given 3D kinematics or
    from the winner of a 3D run's stage on --strides-trials fresh terrains (lrwalk eval)."""
    title = "Figure 8: 3D kinematics density over strides"
    pool = TrialPool(args.roles)
    if given3d:
        for k in given3d:
            pool.add(TrialData(load_kinematics3d(k), None, False, k, f"`{k}`"))
        walker = f"the given 3D kinematics ({pool.n} file(s))"
    else:
        run, stage, why = choose_stage3d(runs3d, args.stage)
        binary = args.lrwalk or default_lrwalk_binary()
        if run is None:
            return Section(title, f"*Left out: {why}.*")
        if not binary.is_file():
            return Section(title, f"*Left out: {_not_built(binary)}.*")
        genotype = run.path / f"best_{stage.name}.yaml"
        seeds = _eval_seeds(args)
        trial = trial3d_config_for(run, stage)
        cfg = write_trial_config(trial, out / f"trial_config_{stage.name}.yaml")
        kdir = out / "kinematics3d"
        for t in run_trials(binary, genotype, cfg, seeds, kdir, every=args.kinematics_every or 2):
            pool.add(TrialData(load_kinematics3d(t.kinematics), None, bool(t.outcome["fell"]), t.kinematics,
                               f"terrain seed {t.seed}", t.command))
            if not args.keep_kinematics:
                t.remove_files()
        _drop_kinematics_dir(kdir, args)
        terrain = (trial.get("terrain") or {}).get("preset", "")
        walker = (f"the winner of stage `{stage.name}` of run `{run.label}` (`{genotype}`), {pool.n} "
                  f"trial(s) on fresh `{terrain}` terrains, seeds {seeds.start}–{seeds.stop - 1} "
                  f"(`{cfg.name}`; the first: `{pool.first_command}`)")
    ss, note = pool.stride_set()
    if ss.strides == 0:
        return Section(title, f"*Left out: no walking stride after the first in the {pool.n} trial(s) of "
                              f"{walker} ({pool.n_ok} without a fall; at most {pool.max_strikes} heel strikes "
                              "in a trial).*")
    paths = density_figure.plot_density(ss, out)
    return Section(title, _img(paths, "Figure 8") + "\n\n" +
                   f"Walker: {walker}. {ss.strides} strides from {note} (the paper: one typical "
                   "controller on 1000 rough terrains, no falls included; more with `--strides-trials N`). "
                   "The first stride of every trial is left out; every stride is resampled to 100 points. "
                   "φ_t,st and φ_il are the thigh pitches as the 3D controller senses them (Eqs. 1–2); "
                   "φ_add and φ_roll are signed to the stance side (Section 4.2). "
                   + ("Stance foot: the foot whose heel strike opens the stride." if args.roles == "stride"
                      else "Stance foot: the controller's `stance` column."))


def _stride_check_text(df: pd.DataFrame) -> str:
    same = int((df["our_heel_strikes"] == df["lrwalk_heel_strikes"]).sum())
    dl = (df["our_step_length_m"] - df["lrwalk_step_length_m"]).abs().max()
    dd = (df["our_double_stance_pct"] - df["lrwalk_double_stance_pct"]).abs().max()
    return (f"Heel strikes found in the kinematics by the segmentation of Figure 6 against lrwalk's own "
            f"count: equal in {same} of {len(df)} trials; largest difference in step length "
            f"{dl:.4f} m, in double stance {dd:.2f} percentage points "
            "(the kinematics are sampled, lrwalk counts every 0.2 ms step). Per trial: `stride_check.csv`.")


def write_markdown(path: Path, runs: list[Run], sections: list[Section], argv):
    lines = ["# lrwalk report: the paper's figures and tables", "",
             f"Made with `scripts/report {shlex.join(map(str, argv))}`. Paper values: "
             "Solomon, Locascio & Hartmann (2012), from `docs/paper-results.yaml`.", "",
             "| run | stages (finished ✓) | generations |", "|---|---|---|"]
    for r in runs:
        st = " → ".join(s.name + (" ✓" if s.complete else "") for s in r.stages)
        n = len(r.generations) if r.generations is not None else 0
        lines.append(f"| `{r.path}` | {st} | {n} |")
    for s in sections:
        lines += ["", f"## {s.title}", "", s.body]
    path.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    sys.exit(main())
