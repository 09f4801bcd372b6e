"""The shipped checkpoints give the samples pinned in tests/data (scripts/pin_samples.py), to 1e-5 m.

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
        assert worst <= 1e-5, f"{name} {key}: samples moved by up to {worst * 1000:.4f} mm"
    assert list(now["train_log_names"]) == list(pinned["train_log_names"])
    np.testing.assert_allclose(now["train_logs"], pinned["train_logs"], rtol=1e-5, atol=1e-6,
                               err_msg=f"{name}: the first three training steps' losses changed")
