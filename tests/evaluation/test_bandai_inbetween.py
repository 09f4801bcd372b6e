"""``bandai-inbetween``: LaFAN1's framing, and the protocol end to end on a few windows."""

import numpy as np
import pytest

from motionsynth.evaluation.bandai_inbetween import canonicalize


def test_lafan_framing_faces_the_hips_along_x_and_centres_the_root():
    rng = np.random.default_rng(0)
    w = rng.normal(size=(5, 12, 4, 3)).astype(np.float32)
    c = canonicalize(w, root=0, hips=(1, 2), frame=9)
    hip = c[:, 9, 1] - c[:, 9, 2]
    np.testing.assert_allclose(hip[:, 2], 0.0, atol=1e-5)  # left hip straight along +X of the right one
    assert (hip[:, 0] > 0).all()
    np.testing.assert_allclose(c[:, :, 0, [0, 2]].mean(axis=1), 0.0, atol=1e-5)
    dist = lambda x: np.linalg.norm(x[:, :, 1] - x[:, :, 3], axis=-1)
    np.testing.assert_allclose(dist(c), dist(w), atol=1e-5)  # a rigid motion
    moved = canonicalize(w + 1.0, 0, (1, 2), 9, reference=w)  # framed by another window: shifted by the same
    np.testing.assert_allclose(moved - c, np.broadcast_to(moved[:, :1, :1] - c[:, :1, :1], c.shape), atol=1e-5)


@pytest.mark.slow
def test_bandai_inbetween_runs_on_a_few_windows(cli_json, data_root, bandai_ckpt):
    out = cli_json("--protocol", "bandai-inbetween", "--checkpoint", bandai_ckpt, "--data-root", str(data_root),
                   "--max-windows", "4", "--samples", "2")
    l2p = out["data"]["methods"]
    # interpolation beats holding the last context pose once the gap is long
    assert l2p["interpolation"]["L2P"][-1] < l2p["zero-velocity"]["L2P"][-1]
    assert len(l2p["interpolation"]["L2P"]) == 3
