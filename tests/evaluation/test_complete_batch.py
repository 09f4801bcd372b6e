"""`Synthesizer.complete_batch`, the batched path every protocol scores the model through: it gives what
`Synthesizer.complete` gives, window by window."""

import numpy as np
import pytest

from motionsynth import evaluation as ev
from motionsynth.errors import SynthesisError
from motionsynth.synthesize import load


def test_complete_batch_equals_the_api(data_root, cmu_ckpt):
    synth = load(cmu_ckpt)
    seq = ev.read_cmu_protocol_file(data_root / "cmu_mocap/test/walking/walking_1.txt")
    windows = np.stack([seq.global_m[10:45], seq.global_m[60:95]])
    mask = np.zeros((35, 38), bool)
    mask[:10] = True
    batch = synth.complete_batch(windows, mask, samples=3, seed=7)
    assert batch.shape == (2, 3, 35, 38, 3)
    for b in range(2):
        api = synth.complete(windows[b], mask, samples=3, seed=7)
        for k in range(3):
            np.testing.assert_allclose(batch[b, k], api[k].positions, atol=1e-5)
    np.testing.assert_array_equal(batch[:, :, :10], np.repeat(windows[:, None, :10], 3, axis=1))
    assert not np.allclose(batch[0, 0, 10:], batch[0, 1, 10:])  # samples differ where nothing is given


def test_complete_batch_equals_the_api_where_nothing_is_given(data_root, cmu_ckpt):
    """Windows with nothing given draw z from the latent bank, in the batch as in `complete` (same draws), each
    with its own action; windows with given frames in the same batch use the conditional prior."""
    synth = load(cmu_ckpt)
    assert synth.latents is not None
    seq = ev.read_cmu_protocol_file(data_root / "cmu_mocap/test/walking/walking_1.txt")
    windows = np.stack([seq.global_m[10:45], np.zeros((35, 38, 3), np.float32), np.zeros((35, 38, 3), np.float32)])
    mask = np.zeros((3, 35, 38), bool)
    mask[0, :10] = True
    actions = [0, 2, 5]
    batch = synth.complete_batch(windows, mask, samples=2, seed=3, action=np.array(actions))
    for b in range(3):
        api = synth.complete(windows[b], mask[b], action=synth.actions[actions[b]], samples=2, seed=3)
        for k in range(2):
            np.testing.assert_allclose(batch[b, k], api[k].positions, atol=1e-5)
    assert not np.allclose(batch[1], batch[2], atol=1e-3)  # another action, other codes


def test_complete_batch_refuses_windows_longer_than_the_model(cmu_ckpt):
    synth = load(cmu_ckpt)
    W = synth.window
    with pytest.raises(SynthesisError, match=f"up to the model's {W} frames, got {W + 1}"):
        synth.complete_batch(np.zeros((1, W + 1, 38, 3), np.float32), np.ones((W + 1, 38), bool))
