"""``completion``: the shifted nearest-neighbour baseline, and the protocol end to end on a few windows."""

import numpy as np
import pytest

from motionsynth import baselines


def test_nearest_neighbour_shifted_finds_a_window_moved_on_the_ground():
    rng = np.random.default_rng(0)
    pool = rng.normal(size=(20, 8, 4, 3)).astype(np.float32)
    x = pool[[13]] + np.array([2.0, 0.0, -1.5], np.float32)
    mask = rng.random((1, 8, 4)) < 0.6
    out = baselines.nearest_neighbour_shifted(x, mask, pool)
    np.testing.assert_allclose(out, x, atol=1e-5)


@pytest.mark.slow
def test_completion_runs_on_a_few_cmu_windows(cli_json, finite, data_root, cmu_ckpt):
    out = cli_json("--protocol", "completion", "--checkpoint", cmu_ckpt, "--data-root", str(data_root),
                   "--max-windows", "2", "--samples", "3")
    assert out["protocol"] == "completion" and out["windows"] and out["tables"]
    assert all(finite(t) for t in out["tables"])
    assert any("partial" in n.lower() for n in out["notes"])


@pytest.mark.slow
def test_completion_runs_on_a_few_bandai_windows(cli_json, data_root, bandai_ckpt):
    out = cli_json("--protocol", "completion", "--checkpoint", bandai_ckpt, "--data-root", str(data_root),
                   "--max-windows", "2", "--samples", "2")
    assert "bandai" in out["data"] and out["data"]["bandai"]["windows"] == 2
    physical = out["data"]["bandai"]["physical"]
    assert physical and all(v["bone deviation max mm"] >= v["bone deviation median mm"] >= 0 for v in physical.values())
    assert all(v["foot skating real m/s"] >= 0 for v in physical.values())


def test_bone_deviation_is_measured_against_the_real_windows_own_bones():
    from motionsynth.evaluation.completion import bone_deviation_mm

    parents = [-1, 0, 1]
    truth = np.zeros((1, 4, 3, 3), np.float32)
    truth[:, :, 1, 1] = 1.0  # bones of 1 m and 0.5 m
    truth[:, :, 2, 1] = 1.5
    sample = truth.copy()
    sample[0, 2, 2, 1] = 1.6  # frame 2: the second bone stretched by 100 mm
    mask = np.ones((1, 4, 3), bool)
    assert bone_deviation_mm(sample, truth, mask, parents) == (0.0, 0.0)  # nothing synthesised: nothing scored
    mask[0, 1:3, 2] = False  # joint 2 synthesised at frames 1 and 2
    median, worst = bone_deviation_mm(sample, truth, mask, parents)
    assert worst == pytest.approx(100.0, abs=1e-3) and median == pytest.approx(50.0, abs=1e-3)


def test_foot_joints_are_each_legs_end_and_its_parent():
    import motionsynth
    from motionsynth.evaluation.completion import foot_joints

    for name, expected in (("cmu", {"lfoot", "ltoe_site", "rfoot", "rtoe_site"}),
                           ("bandai", {"Foot_L", "Toes_L", "Foot_R", "Toes_R"})):
        sk = motionsynth.load(name).skeleton
        assert {sk.joint_names[j] for j in foot_joints(sk)} == expected
