"""lrwalk.evaluate / evaluate_keys / simulate: bit-identical to `lrwalk eval` (2D and 3D), the
same bits on any thread count, many genotypes x seeds x terrains in one call, the GIL released."""

import threading
import time

import numpy as np
import pytest

from pyapi import FLAME, GENOTYPES, LPD_WINNER, TRIAL_3D, cli_eval, import_lrwalk, same_bits

STAND = GENOTYPES / "stand_lpd.yaml"

lrwalk = import_lrwalk()

# short trials: a small torque budget (and for 3D a short time cap) keep the tests fast
SHORT_2D = ["torque_budget=400"]
SHORT_3D = ["time_cap=1.5"]
FLOAT_COLUMNS = ["fitness_m", "cmt", "step_length_m", "double_stance_pct", "torque_cost_Nms",
                 "sim_time_s", "cmt_net_power", "cmt_joint_net", "cmt_net"]


def check_same_as_cli(cli, res):
    """res (one genotype, one seed) against the CLI's trials CSV, column by column."""
    assert res.shape == (len(cli["trial"]),)
    for name in FLOAT_COLUMNS:
        assert same_bits(res[name], [float(x) for x in cli[name]]), name
    assert same_bits(res["speed_mps"], [float(x) for x in cli["speed_mps"]])
    assert res["fell"].tolist() == [x == "1" for x in cli["fell"]]
    assert res["end_reason"].tolist() == cli["end_reason"]
    assert res["heel_strikes"].tolist() == [int(x) for x in cli["heel_strikes"]]
    assert res["fall_cause"].tolist() == cli["fall_cause"]
    for name in ("stance_phases", "stance_breaks", "swing_scuffs"):
        assert res[name].tolist() == [int(x) for x in cli[name]], name
    # the cause says whether the trial fell: none exactly when it did not
    assert [c == "none" for c in res["fall_cause"]] == [not f for f in res["fell"]]


def test_2d_is_bit_identical_to_lrwalk_eval(tmp_path, lrwalk_binary):
    cli = cli_eval(lrwalk_binary, LPD_WINNER, 7, 4, tmp_path / "t.csv", overrides=SHORT_2D)
    g = lrwalk.Genotype.load(LPD_WINNER)
    res = lrwalk.evaluate([g], seeds=[7], terrains=4, overrides=SHORT_2D)
    assert res.shape == (1, 1, 4) and res.dtype == lrwalk.OUTCOME_DTYPE
    check_same_as_cli(cli, res[0, 0])
    assert res["sim_time_s"].min() > 0.01  # real trials: not a trivially equal pair of zeros


def test_3d_is_bit_identical_to_lrwalk_eval(tmp_path, lrwalk_binary):
    cli = cli_eval(lrwalk_binary, FLAME, 3, 2, tmp_path / "t.csv", config=TRIAL_3D, overrides=SHORT_3D)
    g = lrwalk.Genotype.load(FLAME)
    res = lrwalk.evaluate(g, seeds=3, terrains=2, config=TRIAL_3D, overrides=SHORT_3D)
    check_same_as_cli(cli, res[0, 0])
    assert res["fitness_m"].max() > 0


def test_batches_threads_and_keys_agree():
    g = lrwalk.Genotype.load(LPD_WINNER)
    # a second genotype: the winner with one weight changed
    v = g.to_vector()
    v[0] += 0.3
    h = g.with_vector(v)
    batch = lrwalk.evaluate([g, h], seeds=[1, 2], terrains=2, overrides=SHORT_2D, threads=2)
    assert batch.shape == (2, 2, 2)
    serial = lrwalk.evaluate([h], seeds=[2], terrains=2, overrides=SHORT_2D, threads=1)
    assert batch[1, 1].tobytes() == serial[0, 0].tobytes()
    assert batch[0].tobytes() != batch[1].tobytes()  # the genotypes differ
    # evaluate_keys with eval's keys {seed, trial} and key_size 2 are the same trials
    keys = np.array([[2, 0, 0, 0], [2, 1, 0, 0], [1, 1, 0, 0]], dtype=np.uint64)
    by_key = lrwalk.evaluate_keys([g, h], keys, genotype_index=[1, 1, 0], key_size=2,
                                  overrides=SHORT_2D)
    assert by_key[:2].tobytes() == batch[1, 1].tobytes()
    assert by_key[2].tobytes() == batch[0, 0, 1].tobytes()


def test_simulate_records_the_evaluated_trial():
    g = lrwalk.Genotype.load(LPD_WINNER)
    outcome, kin = lrwalk.simulate(g, seed=7, trial=2, overrides=SHORT_2D, every=5)
    res = lrwalk.evaluate(g, seeds=7, terrains=3, overrides=SHORT_2D)
    assert outcome.tobytes() == res[0, 0, 2].tobytes()
    n = len(kin["t_s"])
    assert kin["q"].shape == (n, 9) and kin["torque_Nm"].shape == (n, 6)
    assert np.all(np.diff(kin["t_s"]) > 0)
    assert kin["t_s"][-1] <= outcome["sim_time_s"] < kin["t_s"][-1] + 5 * 2e-4 + 1e-12
    assert np.all(np.diff(kin["torque_cost_Nms"]) >= 0)
    # the hip moved as far as the outcome says, to within the last unrecorded steps
    assert kin["q"][-1, 0] - kin["q"][0, 0] == pytest.approx(outcome["distance_m"], abs=0.01)


def test_simulate_3d_bodies():
    g = lrwalk.Genotype.load(FLAME)
    outcome, kin = lrwalk.simulate(g, seed=3, config=TRIAL_3D, overrides=SHORT_3D, every=10)
    n = len(kin["t_s"])
    assert kin["body_position_m"].shape == (n, 9, 3)
    assert np.allclose(np.linalg.norm(kin["body_quaternion"], axis=2), 1.0)
    assert outcome.tobytes() == lrwalk.evaluate(g, 3, 1, config=TRIAL_3D,
                                                overrides=SHORT_3D)[0, 0].tobytes()


def test_the_gil_is_released_while_trials_run():
    # the PD standing controller on flat ground for 1 s each: trials of a known length
    g = lrwalk.Genotype.load(STAND)
    standing = ["terrain.preset=flat", "stall.window=0", "time_cap=1"]
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=tick)
    t.start()
    try:
        start = time.perf_counter()
        res = lrwalk.evaluate(g, seeds=1, terrains=20, overrides=standing, threads=1)
        end = time.perf_counter()
    finally:
        stop.set()
        t.join()
    assert (res["end_reason"] == "time_cap").all()
    during = [x for x in ticks if start < x < end]
    # with the GIL held by the call, the other thread could not run at all while it lasted
    assert len(during) >= 5, f"{len(during)} ticks in {end - start:.3f} s"


def test_errors():
    g = lrwalk.Genotype.load(LPD_WINNER)
    with pytest.raises(lrwalk.InputError, match="torque_budget"):
        lrwalk.evaluate(g, 1, overrides=["torque_budget=-1"])
    with pytest.raises(ValueError, match="different models"):
        lrwalk.evaluate([g, lrwalk.Genotype.load(FLAME)], 1)
    with pytest.raises(ValueError, match="shape"):
        lrwalk.evaluate_keys(g, np.zeros((2, 3)))
