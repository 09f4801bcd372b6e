"""scripts/ship_checkpoint.py: the training command a shipped record states."""

import sys
from pathlib import Path

from motionsynth.config import preset, set_option

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))
from ship_checkpoint import training_command  # noqa: E402


def record(*assignments: str, steps: int = 6000, **extra) -> dict:
    cfg = preset("cpu")
    cfg.train.steps = steps
    cfg.model.num_joints, cfg.model.num_actions = 38, 7  # from the data: never flags
    for a in assignments:
        set_option(cfg, a)
    return {"config": cfg.to_dict(), **extra}


def test_the_preset_alone_needs_no_flags():
    assert training_command(record()) == "motionsynth train --data cmu --preset cpu --steps 6000 --out RUN_DIR"


def test_changed_fields_become_flags_or_sets():
    cmd = training_command(record("train.two_branch=false", "train.lr=0.0005", "train.w_speed=300",
                                  "train.betas=(0.5,0.9)", "train.val_every=100"))
    assert cmd == ("motionsynth train --data cmu --preset cpu --steps 6000 --lr 0.0005 --set train.betas=0.5,0.9 "
                   "--one-branch --set train.w_speed=300.0 --out RUN_DIR")  # in the order of the fields


def test_a_fine_tuned_run_states_the_run_it_started_from():
    first = record(steps=6000)
    tuned = record("train.w_speed=300", steps=8000,
                   initialised_from={"checkpoint": "/runs/a/step-0005000", "step": 5000, "config": first["config"]})
    assert training_command(tuned) == (
        "motionsynth train --data cmu --preset cpu --steps 6000 --out RUN_DIR_5000 (stopped at step 5000), then "
        "motionsynth train --data cmu --preset cpu --steps 8000 --set train.w_speed=300.0 "
        "--init-from RUN_DIR_5000/step-0005000 --out RUN_DIR")
