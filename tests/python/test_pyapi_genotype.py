"""lrwalk.Genotype: YAML load/save round trips and the flat gene vector."""

import copy

import numpy as np
import pytest

from pyapi import FLAME, LPD_WINNER, import_lrwalk

lrwalk = import_lrwalk()


def test_yaml_round_trip_is_exact(tmp_path):
    g = lrwalk.Genotype.load(LPD_WINNER)
    text = g.to_yaml()
    assert lrwalk.Genotype.from_yaml(text).to_yaml() == text
    g.save(tmp_path / "g.yaml")
    again = lrwalk.Genotype.load(tmp_path / "g.yaml")
    assert again.to_yaml() == text
    np.testing.assert_array_equal(again.to_vector(), g.to_vector())


def test_vector_round_trip_and_names():
    g = lrwalk.Genotype.load(LPD_WINNER)
    names = g.gene_names()
    v = g.to_vector()
    assert v.dtype == np.float64 and v.shape == (len(names),)
    assert len(set(names)) == len(names)
    # the declared order: walk weights, init weights, t_init, learning rates
    kinds = [n.split(".")[0] for n in names]
    first = {k: kinds.index(k) for k in ("walk", "init", "t_init", "alpha")}
    assert first["walk"] < first["init"] < first["t_init"] < first["alpha"]
    assert names[first["t_init"]] == "t_init"
    assert v[first["t_init"]] == pytest.approx(0.01976618587790943, rel=0, abs=0)
    # the same vector gives the same genotype, bit for bit
    assert g.with_vector(v).to_yaml() == g.to_yaml()
    # a changed gene lands where its name says
    i = names.index("walk.upper_body.phi_b")
    w = v.copy()
    w[i] = 0.25
    h = g.with_vector(w)
    assert h.to_vector()[i] == 0.25
    assert "upper_body: {phi_b: 0.25," in h.to_yaml()
    assert g.to_vector()[i] != 0.25  # a copy, the original is unchanged


def test_kinds_select_a_subset_in_order():
    g = lrwalk.Genotype.load(LPD_WINNER)
    walk = g.gene_names(["walk"])
    assert walk and all(n.startswith("walk.") for n in walk)
    assert walk == [n for n in g.gene_names() if n.startswith("walk.")]
    v = g.to_vector(["walk"])
    assert np.array_equal(v, g.to_vector()[: len(walk)])
    assert g.with_vector(v * 2, ["walk"]).to_vector(["init"]).tolist() == g.to_vector(["init"]).tolist()
    with pytest.raises(ValueError, match="unknown gene kind"):
        g.gene_names(["wings"])


def test_with_mask_keeps_shared_weights_and_zeroes_new_ones():
    g = lrwalk.Genotype.load(LPD_WINNER)
    fil = g.with_mask("fil")
    assert fil.mask_name == "fil" and g.mask_name == "lpd"
    assert fil.connections > g.connections
    old = dict(zip(g.gene_names(["walk"]), g.to_vector(["walk"]), strict=True))
    new = dict(zip(fil.gene_names(["walk"]), fil.to_vector(["walk"]), strict=True))
    assert set(old) < set(new)
    for name, value in new.items():
        assert value == old.get(name, 0.0)


def test_bad_inputs_raise_clear_errors(tmp_path):
    g = lrwalk.Genotype.load(LPD_WINNER)
    with pytest.raises(ValueError, match="expected .* genes, got 3"):
        g.with_vector(np.zeros(3))
    v = g.to_vector()
    v[g.gene_names().index("t_init")] = 5.0  # outside [0, 2]
    with pytest.raises(ValueError, match="t_init"):
        g.with_vector(v)
    bad = tmp_path / "bad.yaml"
    bad.write_text(g.to_yaml().replace("output: torque", "output: pressure"))
    with pytest.raises(lrwalk.InputError, match="bad.yaml") as e:
        lrwalk.Genotype.load(bad)
    assert "output" in str(e.value)


def test_3d_genotype_and_copies():
    g = lrwalk.Genotype.load(FLAME)
    assert g.model == "3d"
    assert len(g.network_names) == len(g.gene_names(["kp"])) > 0
    c = copy.deepcopy(g)
    assert c.to_yaml() == g.to_yaml() and c is not g
