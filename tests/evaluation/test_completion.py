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
