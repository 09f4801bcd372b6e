"""The shipped checkpoints give the samples pinned in tests/data (scripts/pin_samples.py): to 1e-5 m where the
request is one window, to 2 mm where windows chain.

A refactor must pass this unchanged; new weights are pinned again in the commit that ships them."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest
import torch

from motionsynth.synthesize import SHIPPED

REPO = Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("pin_samples", REPO / "scripts" / "pin_samples.py")
pin = importlib.util.module_from_spec(spec)
spec.loader.exec_module(pin)


@pytest.fixture
def one_thread():
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)


#: Where the last bits in which CPUs' float arithmetic differs are amplified, a bound measured between the AMX
#: machine that pinned the samples and an AVX2-only AMD EPYC (other kernels, other summation orders):
#: - requests longer than a window (each window conditioned on the last one's frames): up to 0.27 mm (cmu
#:   long_generate) and 0.081 mm (bandai long_predict). The bound still catches any change to the hand-over: a
#:   linear cross-fade instead of the smoothstep moves them by 13.8-74.8 mm;
#: - the evaluation's batched path (8 rows a forward pass, where oneDNN picks other kernels than for 2): up to
#:   0.043 mm (bandai, its prediction window extrapolating 54 frames).
#: Every one-window request through `complete` (the other keys) stays exact, to 1e-5 m, on both kinds.
TOLERANCE_M = {"complete/long_predict": 2e-3, "complete/long_generate": 2e-3, "batch": 2.5e-4}
EXACT_M = 1e-5


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(SHIPPED))
def test_shipped_samples_are_the_pinned_ones(name, data_root, one_thread):
    pinned = np.load(REPO / "tests" / "data" / f"pinned_{name}.npz")
    assert str(pinned["weights_sha256"]) == pin.weights_sha(SHIPPED[name]), (
        f"the shipped {name!r} weights changed: run scripts/pin_samples.py in the commit that ships them")
    now = pin.compute(name, data_root)
    for key in pinned.files:
        if key in ("weights_sha256", "train_log_names", "train_logs"):
            continue
        assert now[key].shape == pinned[key].shape, key
        worst = float(np.abs(now[key] - pinned[key]).max())
        bound = TOLERANCE_M.get(key, EXACT_M)
        assert worst <= bound, f"{name} {key}: samples moved by up to {worst * 1000:.4f} mm (bound {bound * 1000:g} mm)"
    assert list(now["train_log_names"]) == list(pinned["train_log_names"])
    # The first step's losses are one step's arithmetic (batch, networks, every loss term): exact. The next ones
    # follow Adam's first update, which from fresh moments is lr * sign(gradient) on every weight, so gradients
    # at rounding level decide whole steps: 2 % (bandai) to 39 % (cmu app_gen) apart between the two CPU kinds.
    np.testing.assert_allclose(now["train_logs"][0], pinned["train_logs"][0], rtol=1e-5, atol=1e-6,
                               err_msg=f"{name}: the first training step's losses changed")
    assert np.isfinite(now["train_logs"]).all() and now["train_logs"].shape == pinned["train_logs"].shape
