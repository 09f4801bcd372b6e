"""Config overrides (`motionsynth train --set`)."""

import pytest

from motionsynth.config import Config, as_option, preset, set_option
from motionsynth.errors import ConfigError, MotionsynthError


def test_set_option_parses_each_type():
    cfg = preset("cpu")
    set_option(cfg, "train.w_velocity=20")
    set_option(cfg, "train.attached_limbs=true")
    set_option(cfg, "model.use_attention=0")
    set_option(cfg, "train.betas=(0.5, 0.99)")
    set_option(cfg, "train.lr_decay_steps=3000")
    assert cfg.train.w_velocity == 20.0 and isinstance(cfg.train.w_velocity, float)
    assert cfg.train.attached_limbs is True and cfg.model.use_attention is False
    assert cfg.train.betas == (0.5, 0.99)
    assert cfg.train.lr_decay_steps == 3000 and isinstance(cfg.train.lr_decay_steps, int)


@pytest.mark.parametrize("assignment, words", [
    ("train.nope=1", "no field 'nope'; known: appearance_unit_m"),
    ("data.x=1", "expected model.FIELD=VALUE"),
    ("train.w_kl", "expected model.FIELD=VALUE"),
    ("train.use=1", "no field 'use'"),
    ("train.two_branch=maybe", "'maybe' is not a valid bool"),
    ("train.steps=1.5", "'1.5' is not a valid int"),
    ("model.window=60", "window must be divisible by 8"),  # the dataclass's own checks run
    ("train.w_speed=3", "needs appearance_unit_m"),
])
def test_set_option_errors_name_the_problem(assignment, words):
    cfg = preset("paper") if "w_speed" in assignment else preset("cpu")  # the paper preset: L1 on features
    with pytest.raises(ConfigError, match=words.replace("(", r"\(")) as caught:
        set_option(cfg, assignment)
    # The library's own error (the CLI prints it in one line), still a ValueError for callers that catch that.
    assert isinstance(caught.value, MotionsynthError) and isinstance(caught.value, ValueError)


def test_an_optional_switch_takes_auto_and_round_trips():
    """``train.bf16`` is true, false or auto (None: the machine decides); `as_option` writes what `set_option`
    reads back, and anything else is refused with the field named."""
    cfg = preset("paper")
    assert cfg.train.bf16 is False
    set_option(cfg, "train.bf16=auto")
    assert cfg.train.bf16 is None and as_option(cfg.train.bf16) == "auto"
    set_option(cfg, "train.bf16=true")
    assert cfg.train.bf16 is True
    set_option(cfg, f"train.bf16={as_option(None)}")
    assert cfg.train.bf16 is None
    with pytest.raises(ConfigError, match="train.bf16"):
        set_option(cfg, "train.bf16=maybe")
    assert Config.from_dict(cfg.to_dict()).train.bf16 is None
