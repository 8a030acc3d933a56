"""Figure 4: stages end to end, LPD scaled by 1/3, pruning rescaled to its mean length."""

import numpy as np
import pandas as pd
import pytest

from conftest import RUN_LPD_ONLY, RUNS_PRUNED
from lrwalk_analysis import fitness_figure
from lrwalk_analysis.rundir import find_runs


def test_pruning_phases_are_rescaled_to_their_mean_length():
    runs = find_runs([RUNS_PRUNED])
    (g,) = fitness_figure.curve_groups(runs)
    spans = {s.name: s for s in g.spans}
    assert spans["prune"].lengths == [60, 80] and spans["prune"].length == 70 and spans["prune"].rescaled
    assert not spans["fil"].rescaled
    assert g.max_fitness.shape == (2, 8 + 8 + 70 + 6)
    # a rescaled run keeps its first and last pruning generation
    gen = runs[1].generations
    prune = gen[gen["stage"] == "prune"]["max_fitness"].to_numpy()
    s = spans["prune"]
    assert g.max_fitness[1, s.start] == pytest.approx(prune[0])
    assert g.max_fitness[1, s.start + s.length - 1] == pytest.approx(prune[-1])


def test_lpd_fitness_is_scaled_by_a_third_and_groups_follow_stage_sequences(tmp_path):
    runs = find_runs([RUNS_PRUNED, RUN_LPD_ONLY])
    groups = fitness_figure.curve_groups(runs)
    assert [g.stage_names for g in groups] == [("lpd", "fil", "prune", "post_prune"), ("lpd",)]
    lpd = runs[2].generations["max_fitness"].to_numpy()
    assert groups[1].max_fitness[0] == pytest.approx(lpd / 3)
    mean, sd = groups[0].max_stats()
    assert np.all(np.isfinite(sd)) and np.all(np.isfinite(mean))
    _, sd1 = groups[1].max_stats()
    assert np.all(np.isnan(sd1))                       # one run: no sd
    png, svg = fitness_figure.plot_fitness(groups, tmp_path)
    assert png.stat().st_size > 10_000 and svg.read_text().startswith("<?xml")


def test_a_restarted_stage_shows_its_last_attempt():
    rows = pd.DataFrame({"generation": [0, 1, 2, 3, 4, 5], "stage": ["lpd"] * 6,
                         "stage_generation": [0, 1, 0, 1, 2, 3],
                         "max_fitness": [1.0, 2.0, 5.0, 6.0, 7.0, 8.0]})
    last = fitness_figure.last_attempt(rows.iloc[::-1])
    assert last["max_fitness"].tolist() == [5.0, 6.0, 7.0, 8.0]
    assert fitness_figure.last_attempt(rows.iloc[2:])["generation"].tolist() == [2, 3, 4, 5]


def test_a_run_whose_pruning_did_not_finish_is_left_out_from_the_pruning_on(tmp_path):
    import shutil
    for name in ("seed_1", "seed_11"):
        shutil.copytree(RUNS_PRUNED / name, tmp_path / name)
    # a third run stopped by hand in its pruning phase: no pruning winner, no post-pruning
    stopped = tmp_path / "seed_99"
    shutil.copytree(RUNS_PRUNED / "seed_1", stopped)
    for f in ("best_prune.yaml", "best_post_prune.yaml", "final_prune.csv", "final_post_prune.csv",
              "tournament_prune.csv", "tournament_post_prune.csv"):
        (stopped / f).unlink()
    gen = pd.read_csv(stopped / "generations.csv")
    gen = gen[gen["stage"] != "post_prune"]
    gen.to_csv(stopped / "generations.csv", index=False)

    runs = find_runs([tmp_path])
    (g,) = fitness_figure.curve_groups(runs)
    spans = {s.name: s for s in g.spans}
    assert [s.left_out for s in g.spans] == [[], [], ["seed_99"], ["seed_99"]]
    # the two finished prunings are rescaled as without the third run
    assert spans["prune"].lengths == [60, 80] and spans["prune"].length == 70 and spans["prune"].rescaled
    i = [r.label for r in runs].index("seed_99")
    fil = spans["fil"]
    assert np.all(np.isfinite(g.max_fitness[i, :fil.start + fil.length]))
    assert np.all(np.isnan(g.max_fitness[i, spans["prune"].start:]))
