"""Stride segmentation (Figure 6, Table 5): heel strikes, strides, role-based angles."""

import subprocess

import numpy as np
import pandas as pd
import pytest

from conftest import RUN_LPD_ONLY, WALK
from lrwalk_analysis import strides as S
from lrwalk_analysis.kinematics import load_kinematics
from synthetic import synthetic_walk


def strikes_of(df):
    left, right = S.foot_contacts(df)
    return S.heel_strikes(df["t"].to_numpy(), left, right)


def test_finds_every_heel_strike_of_a_synthetic_walk():
    df, landings = synthetic_walk(steps=8)
    hs = strikes_of(df)
    assert len(hs) == 8
    assert [h.leg for h in hs] == [leg for _, leg in landings]
    assert np.allclose([h.t_s for h in hs], [t for t, _ in landings], atol=0.0021)


def test_standing_start_is_not_a_strike_and_bounces_are_not_steps():
    df, _ = synthetic_walk(steps=6, bounces=(1, 2, 4))
    assert len(strikes_of(df)) == 6


def test_a_foot_that_lands_twice_makes_two_strikes_but_the_stride_starts_at_the_second():
    df, landings = synthetic_walk(steps=6, restrike=2)
    hs = strikes_of(df)
    assert len(hs) == 7
    st = S.strides(hs)
    assert len(st) == 5                               # alternating pairs only
    assert all(a.stance != b.stance for a, b in zip(st, st[1:]))
    restruck = landings[3][0]                         # the second landing of step 2
    assert any(abs(s.t0_s - restruck) < 0.0021 for s in st)


def test_strides_alternate_and_open_with_the_stance_foots_strike():
    df, landings = synthetic_walk(steps=8)
    st = S.kinematics_strides(df)
    assert len(st) == 7
    assert [s.stance for s in st] == [leg for _, leg in landings[:-1]]
    assert all(abs(s.duration_s - 0.5) < 0.0021 for s in st)
    curves = S.stride_curves(df, st, points=50)
    assert curves.shape == (7, 50, len(S.ROLE_ANGLES))
    # the middle point of stride 2 is the role angles half-way through it, with its stance foot
    s = st[2]
    i = int(np.argmin(np.abs(df["t"].to_numpy() - (s.t0_s + 0.51 * s.duration_s))))
    direct = S.role_angles(df.iloc[[i]], [s.stance]).iloc[0].to_numpy()
    assert curves[2, 25] == pytest.approx(direct, abs=0.01)


def test_role_angles_follow_the_stance_leg():
    df, _ = synthetic_walk(steps=2)
    row = df.iloc[[100, 100]].reset_index(drop=True)
    a = S.role_angles(row, [S.LEFT, S.RIGHT])
    r = row.iloc[0]
    assert a["phi_b"][0] == pytest.approx(r.q_torso)
    assert a["phi_t_st"][0] == pytest.approx(r.q_torso + r.q_hip_l)
    assert a["phi_t_st"][1] == pytest.approx(r.q_torso + r.q_hip_r)
    assert a["phi_il"][0] == pytest.approx(r.q_hip_r - r.q_hip_l)
    assert a["phi_il"][1] == pytest.approx(r.q_hip_l - r.q_hip_r)
    assert a["phi_k_st"][1] == pytest.approx(r.q_knee_r) and a["phi_k_sw"][1] == pytest.approx(r.q_knee_l)
    assert a["phi_a_st"][0] == pytest.approx(r.q_ankle_l) and a["phi_a_sw"][0] == pytest.approx(r.q_ankle_r)


def test_3d_role_angles_are_the_sensed_thigh_pitches_and_stance_signed_lateral_angles():
    """Figure 8's angles of a 3D trial: the thigh pitches come from the thighs' pose quaternions
    (a synthetic Flame gait built with thigh = torso pitch + hip), the hip adduction and the
    torso roll change sign with the stance foot (-1 on the left, as trial3d::side_sign)."""
    from test_viewer3d import synthetic_flame
    kin = synthetic_flame()
    kin["hip_add"], kin["torso_roll"] = 0.1, 0.05
    row = kin.iloc[[30, 30]].reset_index(drop=True)
    a = S.role_angles3d(row, [S.LEFT, S.RIGHT])
    r = row.iloc[0]
    assert a["phi_b"][0] == pytest.approx(r.torso_pitch)
    assert a["phi_t_st"][0] == pytest.approx(r.torso_pitch + r.hip_l, abs=1e-12)
    assert a["phi_t_st"][1] == pytest.approx(r.torso_pitch + r.hip_r, abs=1e-12)
    assert a["phi_il"][0] == pytest.approx(r.hip_r - r.hip_l, abs=1e-12)
    assert a["phi_k_st"][1] == pytest.approx(r.knee_r) and a["phi_a_sw"][1] == pytest.approx(r.ankle_l)
    assert list(a["phi_add"]) == [-0.1, 0.1] and list(a["phi_roll"]) == [-0.05, 0.05]
    curves = S.stride_curves(kin, S.kinematics_strides(kin))
    assert S.angle_names(kin) == S.ROLE_ANGLES_3D and curves.shape[-1] == 9 and len(curves) > 0


def test_real_trial_has_the_heel_strikes_lrwalk_counted():
    kin = load_kinematics(WALK)
    lrwalk = pd.read_csv(WALK.with_name("walk.trials.csv")).iloc[0]
    m = S.gait_metrics(kin)
    assert m.heel_strikes == lrwalk.heel_strikes == 14
    assert m.step_length_m == pytest.approx(lrwalk.step_length_m, abs=0.005)   # sampled at 100 Hz


def test_segmentation_agrees_with_lrwalk_step_by_step(lrwalk_binary, tmp_path):
    """Cross-check against trial::GaitAccounting on every 0.2 ms step of a real trial."""
    for seed in (1008, 1011):
        kin_csv, trials_csv = tmp_path / f"k{seed}.csv", tmp_path / f"t{seed}.csv"
        subprocess.run([str(lrwalk_binary), "eval", str(RUN_LPD_ONLY / "best_lpd.yaml"), "--terrains", "1",
                        "--seed", str(seed), "--set", "time_cap=6", "--threads", "1", "--out", str(trials_csv),
                        "--kinematics", str(kin_csv), "--kinematics-every", "1"],
                       check=True, capture_output=True)
        lrwalk = pd.read_csv(trials_csv).iloc[0]
        m = S.gait_metrics(load_kinematics(kin_csv))
        assert m.heel_strikes == lrwalk.heel_strikes
        if lrwalk.heel_strikes >= 2:
            assert m.step_length_m == pytest.approx(lrwalk.step_length_m, rel=1e-9)
            assert m.double_stance_pct == pytest.approx(lrwalk.double_stance_pct, abs=0.01)
