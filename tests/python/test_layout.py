"""The controller layout of the analysis is lrwalk's (names and order of inputs and networks)."""

import yaml

from conftest import RUN_LPD_ONLY, RUNS_PRUNED
from lrwalk_analysis.layout import INPUTS, LOCAL_INPUTS, NETWORKS, is_fixed, parse_mask


def test_inputs_and_networks_are_in_the_genotype_files_order():
    g = yaml.safe_load((RUNS_PRUNED / "seed_1" / "best_fil.yaml").read_text())
    assert tuple(g["normalisation"]) == INPUTS[:-1]          # every sensed input, bias last
    assert tuple(g["walk"]) == NETWORKS
    assert all(tuple(g["walk"][n]) == INPUTS for n in NETWORKS)   # FIL: all 16 connected


def test_lpd_connects_exactly_the_local_inputs_and_the_bias():
    g = yaml.safe_load((RUN_LPD_ONLY / "best_lpd.yaml").read_text())
    for net in NETWORKS:
        assert set(g["walk"][net]) == {*LOCAL_INPUTS[net], "bias"}
        assert all(is_fixed(net, i) for i in g["walk"][net])


def test_parse_mask_reads_bits_in_input_order():
    bits = ["0" * 16] * 6
    bits[1] = "1" + "0" * 14 + "1"                          # inter_leg: phi_b and bias
    m = parse_mask("|".join(bits))
    assert m["inter_leg"] == {"phi_b", "bias"} and m["upper_body"] == set()
