"""`motionsynth validate`: the training validation of a saved checkpoint, with every task's simple baseline and
the mean-offset one (the residual decoder's own base) on the same windows."""

import json

import pytest

from motionsynth.cli import main
from motionsynth.train import VALIDATION_TASKS, baseline_of


@pytest.mark.slow
def test_validate_scores_the_model_beside_both_baselines(data_root, capsys):
    assert main(["validate", "cmu", "--data-root", str(data_root), "--max-windows", "8", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["step"] > 0 and result["fps"] == 60.0
    assert list(result["tasks"]) == [name for name, *_ in VALIDATION_TASKS]
    for (name, _spec, _frames, simple), task in zip(VALIDATION_TASKS, result["tasks"].values()):
        assert task["windows"] == 8
        assert {"model_mm", "prior_mean_mm", f"{simple}_mm", "mean_offset_mm"} <= set(task)
        assert baseline_of(task) == min(((simple, task[f"{simple}_mm"]), ("mean_offset", task["mean_offset_mm"])),
                                        key=lambda kv: kv[1])
    arm = result["tasks"]["left_arm missing"]
    # interpolation cannot place an arm given at no frame; the mean offset hangs it from the shoulder
    assert arm["mean_offset_mm"] < 0.6 * arm["linear_interpolation_mm"]


def test_baseline_of_picks_the_lowest_baseline():
    assert baseline_of({"model_mm": 1.0, "prior_mean_mm": 0.5, "zero_velocity_mm": 9.0, "mean_offset_mm": 4.0,
                        "windows": 3}) == ("mean_offset", 4.0)
    assert baseline_of({"model_mm": 1.0, "windows": 3}) is None
