"""``cmu-stochastic``: the protocol end to end on a few windows, and its nearest-neighbour baseline's search."""

import numpy as np
import pytest

from motionsynth import baselines
from motionsynth import evaluation as ev


def test_k_nearest_window_indices_are_the_k_smallest_distances_nearest_first():
    rng = np.random.default_rng(0)
    pool = rng.normal(size=(40, 6, 5, 3))
    x = pool[[3, 17]] + rng.normal(scale=0.01, size=(2, 6, 5, 3))
    idx = baselines.k_nearest_window_indices(x, pool, 5)
    d = ((x.reshape(2, 1, -1) - pool.reshape(1, 40, -1)) ** 2).sum(-1)
    np.testing.assert_array_equal(idx, np.argsort(d, axis=1)[:, :5])
    assert idx[:, 0].tolist() == [3, 17]
    assert baselines.k_nearest_window_indices(x, pool[:3], 5).shape == (2, 3)  # at most the pool


@pytest.mark.slow
def test_cmu_stochastic_runs_on_a_few_windows(cli_json, finite, data_root, cmu_ckpt):
    out = cli_json("--protocol", "cmu-stochastic", "--checkpoint", cmu_ckpt, "--data-root", str(data_root),
                   "--max-windows", "2", "--samples", "3")
    assert out["protocol"] == "cmu-stochastic" and out["windows"] and out["tables"]
    assert all(finite(t) for t in out["tables"])
    assert any("partial" in n.lower() for n in out["notes"])
    stoch = ev.cmu_stochastic(cmu_ckpt, data_root, max_windows=2, samples=4, progress=False)
    avg = stoch.data["average"]
    assert avg["zero-velocity"]["APD"] == 0.0 and avg["model (4 samples)"]["APD"] > 0.0
    assert avg["nearest-neighbour (4 training futures)"]["APD"] > 0.0
    # one sample: best-of-K is that sample, so the zero-velocity FDE is its plain final-pose error
    assert avg["zero-velocity"]["FDE"] > 0.0
