"""Tables 3-5: our figures from run directories, the paper's beside them."""

import dataclasses
import re
import subprocess

import numpy as np
import pytest
import yaml

from conftest import ROOT, RUN_LPD_ONLY, RUNS_PRUNED
from lrwalk_analysis import tables
from lrwalk_analysis.layout import INPUTS, NETWORKS, is_fixed, parse_mask
from lrwalk_analysis.paper import load_paper_results
from lrwalk_analysis.rundir import find_runs, load_run

PAPER = load_paper_results()


def test_project_copy_of_the_paper_values_is_the_shared_one():
    shared = ROOT.parent / "shared" / "paper" / "paper-results.yaml"
    if not shared.is_file():
        pytest.skip("no ../shared/paper/paper-results.yaml beside the project")
    assert yaml.safe_load(shared.read_text()) == yaml.safe_load((ROOT / "docs" / "paper-results.yaml").read_text())


def test_paper_table3_values_as_printed():
    f = PAPER.table3
    cell = lambda inp, net: f[INPUTS.index(inp), NETWORKS.index(net)]
    # Section 3.2: phi_k_sw 22% for Net 1, 80% for Net 2; dphi_k_sw 84% and 12%
    assert cell("phi_k_sw", "upper_body") == 0.22 and cell("phi_k_sw", "inter_leg") == 0.80
    assert cell("dphi_k_sw", "upper_body") == 0.84 and cell("dphi_k_sw", "inter_leg") == 0.12
    assert cell("DS", "swing_ankle") == 0.0 and cell("dphi_t_st", "stance_ankle") == 0.96
    # Section 3.2: networks 1, 2, 5 keep 61%, 51%, 66% of their non-local connections on average
    means = tables._nonlocal_means(f)
    assert [round(100 * means[j]) for j in (0, 1, 4)] == [61, 51, 66]


def test_table3_markdown_carries_the_paper_values():
    t3, why = tables.table3(find_runs([RUNS_PRUNED]), PAPER)
    assert why is None and t3.runs == ["seed_1", "seed_11"]
    md = t3.markdown()
    row = next(l for l in md.splitlines() if l.startswith("| `phi_k_sw`"))
    assert "(0.22)" in row and "(0.80)" in row
    assert "**1.00 (1.00)**" in next(l for l in md.splitlines() if l.startswith("| `bias`"))


def test_table3_agreement_with_the_paper():
    t3, _ = tables.table3(find_runs([RUNS_PRUNED]), PAPER)
    same = dataclasses.replace(t3, frequency=t3.paper.copy())
    kept, pruned, rho = same.agreement()
    assert rho == pytest.approx(1.0) and kept > 0.5 > pruned
    # the paper's table turned upside down on the removable connections: perfectly anti-ranked
    flipped = t3.paper.copy()
    for i, inp in enumerate(INPUTS):
        for j, net in enumerate(NETWORKS):
            if not is_fixed(net, inp):
                flipped[i, j] = 1.0 - flipped[i, j]
    kept, pruned, rho = dataclasses.replace(t3, frequency=flipped).agreement()
    assert rho == pytest.approx(-1.0) and kept < pruned
    assert "rank correlation of the two tables" in t3.markdown()


def test_table3_counts_the_post_pruning_winners_connections():
    runs = find_runs([RUNS_PRUNED])
    t3, _ = tables.table3(runs, PAPER)
    for j, net in enumerate(NETWORKS):
        for i, inp in enumerate(INPUTS):
            kept = [inp in (yaml.safe_load((r.path / "best_post_prune.yaml").read_text())["walk"][net] or {})
                    for r in runs]
            assert t3.frequency[i, j] == pytest.approx(np.mean(kept))
            if is_fixed(net, inp):
                assert t3.frequency[i, j] == 1.0


def test_table3_agrees_with_lrwalk_rsil_mask(lrwalk_binary):
    out = subprocess.run([str(lrwalk_binary), "rsil-mask", *map(str, sorted(RUNS_PRUNED.glob("seed_*")))],
                         check=True, capture_output=True, text=True).stdout
    t3, _ = tables.table3(find_runs([RUNS_PRUNED]), PAPER)
    rows = {l.split()[0]: [float(x) for x in l.split()[1:]] for l in out.splitlines()
            if l.split() and l.split()[0] in INPUTS}
    assert len(rows) == 16
    for i, inp in enumerate(INPUTS):
        assert t3.frequency[i] == pytest.approx(rows[inp], abs=0.005)


def test_pruning_csv_mask_parses_in_layout_order():
    run = load_run(RUNS_PRUNED / "seed_1")
    m = parse_mask(run.pruning["elite_mask"].iloc[0])
    assert all({"bias", *locals_} <= m[net] for net, locals_ in
               [(n, [i for i in INPUTS if is_fixed(n, i) and i != "bias"]) for n in NETWORKS])


def test_table3_without_pruned_runs_says_why():
    t3, why = tables.table3(find_runs([RUN_LPD_ONLY]), PAPER)
    assert t3 is None and "no pruning stage" in why


def test_table4_and_5_use_the_final_trials_and_carry_the_paper_values():
    runs = find_runs([RUNS_PRUNED, RUN_LPD_ONLY])
    figs = tables.winner_figures(runs)
    t4 = {r.framework: r for r in tables.table4(figs, PAPER)}
    assert set(t4) == {"LPD", "FIL", "SIL"}          # no rsil stage in these runs
    assert t4["LPD"].winners == 3 and t4["SIL"].winners == 2
    # a winner's own figures are those of lrwalk's summary.yaml
    summary = yaml.safe_load((RUN_LPD_ONLY / "summary.yaml").read_text())["stages"]["lpd"]
    lpd = next(f for f in figs if f.run == "lpd_only")
    assert lpd.cmt == pytest.approx(summary["cmt"]["mean"])
    assert lpd.fall_pct == pytest.approx(summary["fall_pct"])
    assert lpd.speed_mps == pytest.approx(summary["speed_mps"]["mean"])
    assert lpd.step_length_m == pytest.approx(summary["step_length_m"]["mean"])
    assert lpd.double_stance_pct == pytest.approx(summary["double_stance_pct"]["mean"])
    md4 = tables.table4_markdown(list(t4.values()))
    assert "0.218 ± 0.025 / 0.169" in md4 and "25.2 ± 7.9 / 7.3" in md4     # LPD, paper
    assert "0.044 ± 0.006 / 0.033" in md4 and "12.8 ± 7.7 / 2.0" in md4     # FIL
    assert "0.047 ± 0.009 / 0.028" in md4 and "19.7 ± 10.8 / 4.9" in md4    # SIL
    md5 = tables.table5_markdown(tables.table5(figs, PAPER))
    for paper_value in ("1.50 ± 0.14", "0.762 ± 0.045", "8.29 ± 1.46", "1.44 ± 0.08", "0.966 ± 0.031",
                        "5.59 ± 1.22", "1.42 ± 0.08", "0.941 ± 0.051", "5.38 ± 1.47"):
        assert paper_value in md5
    # our LPD row: mean and sd over the three LPD winners
    lpd_row = next(l for l in md5.splitlines() if l.startswith("| LPD"))
    speeds = [f.speed_mps for f in figs if f.framework == "LPD"]
    assert f"{np.mean(speeds):.2f} ± {np.std(speeds, ddof=1):.2f}" in lpd_row


def test_one_winner_gives_the_sd_over_its_trials_and_says_so():
    figs = tables.winner_figures(find_runs([RUN_LPD_ONLY]))
    rows = tables.table5(figs, PAPER)
    assert rows[0].sd_over == "trials"
    md = tables.table5_markdown(rows)
    assert "†" in md and re.search(r"sd over its trials", md)
