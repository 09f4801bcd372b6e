"""``action-generation``: the ACTOR protocol end to end with a briefly trained recogniser."""

import pytest

from motionsynth import evaluation as ev


@pytest.mark.slow
def test_action_generation_runs_with_a_recogniser_trained_for_it(cli_json, data_root, bandai_ckpt, tmp_path):
    rec_dir = tmp_path / "rec"
    ev.train_recognizer(rec_dir, data_root, steps=3, batch=8, progress=False)
    out = cli_json("--protocol", "action-generation", "--checkpoint", bandai_ckpt, "--data-root", str(data_root),
                   "--max-windows", "20", "--samples", "2", "--recognizer", str(rec_dir), "--temperatures", "0,1")
    methods = out["data"]["methods"]
    assert set(methods) >= {"real test windows (ceiling)", "model (temperature 0)", "model (temperature 1)",
                            "model, conditional prior (temperature 1)"}  # the checkpoint has a latent bank
    assert methods["model (temperature 1)"] != methods["model, conditional prior (temperature 1)"]
    assert out["data"]["pairs"] == 70 and out["data"]["test_windows"] == 20
    assert methods["real test windows (ceiling)"]["FID_test"] == 0.0
