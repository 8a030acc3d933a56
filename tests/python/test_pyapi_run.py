"""lrwalk.current_elites: the elites of a run in progress, as `lrwalk elite` writes them."""

import csv
import subprocess

import pytest

from pyapi import ROOT, import_lrwalk

lrwalk = import_lrwalk()

# a committed run stopped in its pruning stage (a rule that never stopped; docs/REPRODUCTION.md E14)
IN_PROGRESS = ROOT / "docs" / "results" / "paper2d" / "seed2"
# a committed run whose only stage is done
COMPLETE = ROOT / "docs" / "results" / "lpd_k3" / "seed2"


def test_the_elites_are_the_checkpoints_and_match_generations_csv(lrwalk_binary):
    elites = lrwalk.current_elites(IN_PROGRESS)
    assert len(elites) == 50  # the stage's tournament.elites
    assert {e.stage for e in elites} == {"prune"}
    assert {e.roughness for e in elites} == {1.0}  # no roughness ramp in this stage
    gens = [e.generation for e in elites]
    assert gens == list(range(gens[0], gens[0] + len(gens)))
    assert all(e.generation - e.stage_generation == elites[0].generation - elites[0].stage_generation
               for e in elites)
    # each elite's fitness is its generation's best in generations.csv, to the bit
    rows = {int(r["generation"]): r for r in csv.DictReader(open(IN_PROGRESS / "generations.csv"))}
    for e in elites:
        assert rows[e.generation]["stage"] == "prune"
        assert float(rows[e.generation]["max_fitness"]) == e.fitness_m
    # the same genotypes, byte for byte, as `lrwalk elite` writes
    for e in (elites[0], elites[-1]):
        out = subprocess.run([str(lrwalk_binary), "elite", str(IN_PROGRESS), "--generation",
                              str(e.generation)], check=True, capture_output=True, text=True)
        assert out.stdout == e.genotype.to_yaml()
    assert isinstance(elites[-1].genotype, lrwalk.Genotype)


def test_a_complete_run_or_a_directory_without_a_checkpoint_is_an_input_error(tmp_path):
    with pytest.raises(lrwalk.InputError, match="best_lpd.yaml"):
        lrwalk.current_elites(COMPLETE)
    with pytest.raises(lrwalk.InputError, match="checkpoint.yaml"):
        lrwalk.current_elites(tmp_path)
