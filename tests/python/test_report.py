"""scripts/report end to end: every item, or a line saying why it is left out, never a crash."""

import subprocess

from conftest import ROOT, RUN_3D, RUN_LPD_ONLY, RUNS_PRUNED, WALK
from lrwalk_analysis import report


def sections(md):
    out, title = {}, None
    for line in md.splitlines():
        if line.startswith("## "):
            title = line[3:]
            out[title] = []
        elif title:
            out[title].append(line)
    return {k: "\n".join(v) for k, v in out.items()}


def test_run_without_pruning_still_reports(tmp_path):
    assert report.main([str(RUN_LPD_ONLY), "--out", str(tmp_path), "--kinematics", str(WALK)]) == 0
    s = sections((tmp_path / "report.md").read_text())
    assert "Left out: no run has a finished pruning stage (lpd_only: no pruning stage)" in \
        s["Table 3: connections surviving pruning"]
    for fig in ("figure4_fitness", "figure5_filmstrip", "figure6_density"):
        assert (tmp_path / f"{fig}.png").stat().st_size > 10_000 and (tmp_path / f"{fig}.svg").is_file()
        assert f"]({fig}.png)" in (tmp_path / "report.md").read_text()
    assert not (tmp_path / "table3_survival.png").exists()
    assert "| LPD | 1 | 20 |" in s["Table 4: performance benchmarks"]
    assert "0.218 ± 0.025 / 0.169" in s["Table 4: performance benchmarks"]
    assert "1.50 ± 0.14" in s["Table 5: walking metrics"]
    assert (tmp_path / "gait.html").is_file()


def test_pruned_runs_give_table3_and_rescaled_figure4(tmp_path):
    assert report.main([str(RUNS_PRUNED), "--out", str(tmp_path), "--kinematics", str(WALK)]) == 0
    s = sections((tmp_path / "report.md").read_text())
    assert "prune 70 (rescaled from 60–80)" in s["Figure 4: fitness over generations"]
    assert "| `phi_k_sw` |" in s["Table 3: connections surviving pruning"]
    assert (tmp_path / "table3_survival.png").is_file() and (tmp_path / "table3.csv").is_file()
    assert "| SIL | 2 |" in s["Table 4: performance benchmarks"]


def test_without_the_binary_figures_5_and_6_are_left_out_with_the_reason(tmp_path):
    assert report.main([str(RUN_LPD_ONLY), "--out", str(tmp_path), "--lrwalk", str(tmp_path / "none")]) == 0
    s = sections((tmp_path / "report.md").read_text())
    for title in ("Figure 5: filmstrip from gait initiation", "Figure 6: kinematics density over strides"):
        assert "Left out: the lrwalk binary" in s[title]
    assert (tmp_path / "figure4_fitness.png").is_file()


def test_a_folder_that_is_no_run_is_an_error(tmp_path, capsys):
    assert report.main([str(tmp_path), "--out", str(tmp_path / "r")]) == 2
    assert "not an lrwalk run directory" in capsys.readouterr().err


def test_report_runs_lrwalk_eval_on_the_winner(lrwalk_binary, tmp_path):
    """The real path: the report evaluates the winner itself (3 fresh terrains) and checks its
    stride segmentation against lrwalk's own counts."""
    res = subprocess.run([str(ROOT / "scripts" / "report"), str(RUN_LPD_ONLY), "--out", str(tmp_path),
                          "--strides-trials", "3", "--eval-seed", "1008", "--lrwalk", str(lrwalk_binary)],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    s = sections((tmp_path / "report.md").read_text())
    assert "winner of stage `lpd` of run `lpd_only`" in s["Figure 5: filmstrip from gait initiation"]
    assert "equal in 3 of 3 trials" in s["Stride segmentation check"]
    assert (tmp_path / "gait_kinematics.csv").is_file() and not (tmp_path / "kinematics").exists()
    assert "torque_budget: 3000" in (tmp_path / "trial_config_lpd.yaml").read_text()


def test_figures_5_and_6_walk_the_fil_winner_as_in_the_paper():
    from lrwalk_analysis.rundir import find_runs
    run, stage, note = report.choose_stage(find_runs([RUNS_PRUNED]), None)
    assert (run.label, stage.name, note) == ("seed_1", "fil", "")
    run, stage, _ = report.choose_stage(find_runs([RUN_LPD_ONLY]), None)
    assert stage.name == "lpd"
    run, stage, why = report.choose_stage(find_runs([RUN_LPD_ONLY]), "rsil")
    assert run is None and "no run has a finished stage 'rsil'" in why


def test_a_3d_run_gives_figures_7_and_8(lrwalk_binary, tmp_path):
    """A 3D run: Figure 7 (fitness) and Figure 8 (kinematics density of the winner's strides on
    fresh terrains, run by the report), and none of the 2D items."""
    assert report.main([str(RUN_3D), "--out", str(tmp_path), "--strides-trials", "3", "--stage", "sil",
                        "--lrwalk", str(lrwalk_binary)]) == 0
    s = sections((tmp_path / "report.md").read_text())
    fig8 = "Figure 8: 3D kinematics density over strides"
    assert set(s) == {"Figure 7: fitness over generations", fig8}
    for fig in ("figure7_fitness", "figure8_density"):
        assert (tmp_path / f"{fig}.png").stat().st_size > 10_000 and (tmp_path / f"{fig}.svg").is_file()
    assert "winner of stage `sil` of run `flame3d`" in s[fig8] and "3 trial(s)" in s[fig8]
    assert "torque_budget: 1000" in (tmp_path / "trial_config_sil.yaml").read_text()
    assert not (tmp_path / "kinematics3d").exists()


def test_figure8_walks_a_3d_runs_last_stage_on_its_tournament_terrain(tmp_path):
    from lrwalk_analysis.kinematics import trial3d_config_for
    from lrwalk_analysis.rundir import find_runs
    run, stage, note = report.choose_stage3d(find_runs([RUN_3D]), None)
    assert (run.label, stage.name, note) == ("flame3d", "rough", "")
    assert trial3d_config_for(run, stage)["terrain"] == {"preset": "tournament_3d"}
    assert report.main([str(RUN_3D), "--out", str(tmp_path), "--lrwalk", str(tmp_path / "none")]) == 0
    s = sections((tmp_path / "report.md").read_text())
    assert "Left out: the lrwalk binary" in s["Figure 8: 3D kinematics density over strides"]
