"""`motionsynth.evaluation.common`: window selection, and the checkpoint loader's refusals."""

import numpy as np
import pytest

from motionsynth import evaluation as ev
from motionsynth.evaluation.common import load_synthesizer


def test_even_subsample_is_deterministic_and_spans_the_set():
    idx = ev.even_subsample(100, 7)
    assert idx.tolist() == ev.even_subsample(100, 7).tolist()
    assert idx[0] == 0 and idx[-1] == 99 and len(idx) == 7 and (np.diff(idx) > 0).all()
    assert ev.even_subsample(5, None).tolist() == [0, 1, 2, 3, 4]
    assert ev.even_subsample(5, 50).tolist() == [0, 1, 2, 3, 4]


def test_load_synthesizer_passes_a_synthesizer_through_and_names_a_missing_checkpoint(tmp_path, cmu_ckpt):
    synth = load_synthesizer(cmu_ckpt, "cmu")
    assert load_synthesizer(synth, "cmu") is synth
    with pytest.raises(ev.EvaluationError, match=f"cannot load checkpoint {tmp_path / 'nowhere'}: .*does not exist"):
        load_synthesizer(str(tmp_path / "nowhere"), "cmu")


def test_a_bare_name_is_looked_up_in_the_packaged_checkpoints():
    """`motionsynth.synthesize.load` (which evaluation and the CLI share) resolves a bare name to the package's
    checkpoints folder: the recogniser is found there, and refused for not being a synthesis model."""
    if not ev.RECOGNIZER_DIR.is_dir():
        pytest.skip("no shipped recogniser")
    with pytest.raises(ev.EvaluationError, match="cannot load checkpoint recognizer_bandai: .*checkpoints"):
        load_synthesizer("recognizer_bandai", "cmu")
