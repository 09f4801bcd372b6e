"""The ACTOR protocol's recogniser: the shipped one recognises real test windows."""

import pytest

from motionsynth import evaluation as ev
from motionsynth import metrics
from motionsynth.datasets import load_clips


@pytest.mark.slow
def test_shipped_recognizer_recognises_real_test_windows(data_root):
    if not (ev.RECOGNIZER_DIR / "model.safetensors").is_file():
        pytest.skip("no shipped recogniser")
    rec = ev.load_recognizer()
    clips = load_clips("bandai", "test", data_root)
    x, a, s = ev.labelled_windows(clips, rec.window, rec.window // 2, rec.actions, rec.styles)
    _, la, ls = rec.features(x[::3])
    assert metrics.recognition_accuracy(la, a[::3]) > 0.5  # 10 actions: chance is 0.1
    assert metrics.recognition_accuracy(ls, s[::3]) > 0.3  # 7 styles: chance is 0.14


def test_a_missing_recognizer_says_how_to_train_one(tmp_path):
    with pytest.raises(ev.EvaluationError, match="no action recogniser at .*train one with: motionsynth evaluate"):
        ev.load_recognizer(tmp_path / "none")
