"""Every hyper-parameter in plain dataclasses, with the two presets of the project: ``paper`` and ``cpu``."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields, replace
from typing import Any

from motionsynth.errors import ConfigError


#: The networks the encoder and decoder can be (`ModelConfig.backbone`).
BACKBONES = ("conv", "transformer")


@dataclass
class ModelConfig:
    """Network sizes (see docs/design.md, "The model"). ``num_joints`` and label counts come from the data."""

    window: int = 128  # T, frames per window; divisible by 8
    num_joints: int = 38
    widths: tuple[int, int] = (128, 256)  # C1 at T, C2 at T/2 .. T/8 (the paper's 128 -> 256 -> 256)
    latent_channels: int = 256  # z has latent_channels x T/8 entries
    num_actions: int = 0
    num_styles: int = 0
    time_channels: int = 16  # sinusoidal time encoding fed to the modulation
    attention_heads: int = 4
    use_aam: bool = True  # ablation switch: Action-Adaptive Modulation (plain instance norm when off)
    use_attention: bool = True  # ablation switch: self- and cross-attention at T/8, T/4, T/2
    disc_width: int = 128  # discriminators and action classifier
    # Not in the paper: fill missing entries with the linear interpolation of the given ones (instead of zeros)
    # and let the decoder predict residuals from it; a small model then starts at the baseline's quality.
    residual: bool = False
    # Spectral normalisation in the encoder and decoder (the discriminators and classifier always have it).
    # The paper has it everywhere; off in the cpu preset, where it kept a small model from learning in the
    # few thousand steps a CPU affords (docs/training.md, "Presets").
    generator_spectral_norm: bool = True
    # Not in the paper: the encoder and decoder as transformers over frames (one token a frame; AAM as adaptive
    # layer norm) instead of 1D convolutions (motionsynth.transformer). widths[1] is their token width.
    backbone: str = "conv"
    layers: int = 4  # transformer layers in the encoder and in the decoder
    # Not in the paper: the residual decoder's output scaled per entry by a learnt function of how far the nearest
    # given entry of its joint lies and whether the joint is given at all, 0 on given entries
    # (layers.where_it_stands); the transformer also reads those features. Without `residual` only the latter.
    residual_gate: bool = False

    def __post_init__(self) -> None:
        self.widths = tuple(self.widths)
        if self.window % 8:
            raise ValueError(f"window must be divisible by 8 (three halvings), got {self.window}")
        if self.backbone not in BACKBONES:
            raise ValueError(f"backbone must be one of {', '.join(BACKBONES)}, got {self.backbone!r}")


@dataclass
class TrainConfig:
    """Optimisation and loss weights (the paper's values in the ``paper`` preset)."""

    batch_size: int = 128
    steps: int = 100_000
    lr: float = 1e-4
    betas: tuple[float, float] = (0.0, 0.999)
    two_branch: bool = True  # ablation switch: False = one-branch CVAE (z from the posterior only)
    w_appearance: float = 20.0
    # Not in the paper: the appearance L1 on joint positions in units of this many metres (see
    # losses.series_to_positions); 0 keeps the paper's L1 on the normalised features.
    appearance_unit_m: float = 0.0
    # Not in the paper: an L1 on frame-to-frame differences (same space and paths as the appearance loss).
    w_velocity: float = 0.0
    # Not in the paper: the generative path's mean joint speed on the missing entries held to the data's
    # (losses.speed_loss), so that windows chained into long motions do not run down.
    w_speed: float = 0.0
    w_kl: float = 20.0 * 4  # times the number of output scales, as in the authors' code
    w_adversarial: float = 1.0  # 0 switches the discriminators off entirely
    w_feature_matching: float = 1.0
    w_classifier: float = 1.0
    label_dropout: float = 0.1  # share of windows trained without labels, so generation works unlabelled too
    rotate: bool = True  # random rotation about the vertical axis
    # Not in the paper: turn every window to face one way where its heading is first given
    # (representation.Representation.facing).
    canonical_heading: bool = False
    # Not in the paper: a joint given at no frame starts from its mean offset to its parent, chained down from
    # the nearest given ancestor, rather than from its mean offset to the root (representation.Representation).
    attached_limbs: bool = False
    # Not in the paper: past a joint's given frames the base moves on at its last velocity, damped by this factor
    # a frame, instead of holding the last pose (representation.velocity_continuation); 0 holds.
    velocity_damping: float = 0.0
    # Not in the paper: this share of the training windows mirrored left to right (joints and left/right labels
    # swapped; datasets.WindowDataset.mirrored): twice the poses from the same clips.
    mirror: float = 0.0
    seed: int = 0
    log_every: int = 10
    val_every: int = 500
    checkpoint_every: int = 500
    keep_checkpoints: int = 2
    val_windows: int = 256
    grad_clip: float = 10.0
    # The last lr_decay_steps steps of the run (up to ``steps``) lower the learning rates linearly to a tenth.
    # The schedule follows ``steps``: a run resumed with a larger --steps goes back to the full rate until the
    # new last stretch.
    lr_decay_steps: int = 0
    # bf16 mixed precision (autocast). None = auto: on where the hardware multiplies bf16 natively (a CUDA GPU
    # with bf16, a CPU with AVX-512 BF16 or AMX), float32 elsewhere: an AVX2-only CPU emulates bf16 at a
    # small fraction of its float32 speed. `train.resolve_bf16` decides; an explicit true/false wins.
    bf16: bool | None = False

    def __post_init__(self) -> None:
        self.betas = tuple(self.betas)
        if self.w_speed and not self.appearance_unit_m:
            raise ValueError("w_speed measures joint speeds on positions: it needs appearance_unit_m > 0")
        if not 0.0 <= self.velocity_damping < 1.0:
            raise ValueError(f"velocity_damping must be in [0, 1), got {self.velocity_damping}")
        if not 0.0 <= self.mirror <= 1.0:
            raise ValueError(f"mirror must be a share in [0, 1], got {self.mirror}")


@dataclass
class Config:
    model: ModelConfig = field(default_factory=ModelConfig)
    train: TrainConfig = field(default_factory=TrainConfig)
    data: str = "cmu"
    fps: float = 60.0
    preset: str = "paper"

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "Config":
        known_m = {f.name for f in fields(ModelConfig)}
        known_t = {f.name for f in fields(TrainConfig)}
        return cls(
            model=ModelConfig(**{k: v for k, v in d.get("model", {}).items() if k in known_m}),
            train=TrainConfig(**{k: v for k, v in d.get("train", {}).items() if k in known_t}),
            data=d.get("data", "cmu"),
            fps=float(d.get("fps", 60.0)),
            preset=d.get("preset", "paper"),
        )


def preset(name: str) -> Config:
    """``paper``: the published sizes (T=128, widths 128/256, latent 256, batch 128, Adam 1e-4, betas (0, 0.999)).
    ``cpu``: a model that learns something real in an hour on one CPU core (T=64, widths 64/128, latent 32,
    batch 128 with bf16 autocast where the CPU has bf16 units and float32 elsewhere (``bf16=None``, see
    `train.resolve_bf16`), Adam 1e-3 betas (0.9, 0.999), residual decoder without spectral norm, appearance on
    positions, canonical heading, lighter KL/adversarial weights; each choice measured in docs/training.md,
    "Presets", the speeds in docs/speed.md). The shipped checkpoints were trained at batch 32 in float32: their
    records' ``training_command`` say so."""
    if name == "paper":
        return Config(preset="paper")
    if name == "cpu":
        return Config(
            model=ModelConfig(window=64, widths=(64, 128), latent_channels=32, disc_width=48, attention_heads=4,
                              residual=True, generator_spectral_norm=False),
            train=TrainConfig(batch_size=128, bf16=None, lr=1e-3, betas=(0.9, 0.999), w_kl=5.0, w_adversarial=0.1,
                              w_feature_matching=0.5, w_classifier=0.1, appearance_unit_m=0.1,
                              canonical_heading=True, val_every=500, checkpoint_every=250, val_windows=128),
            preset="cpu",
        )
    raise ValueError(f"unknown preset {name!r}: use 'paper' or 'cpu'")


def with_overrides(cfg: Config, **train_overrides: Any) -> Config:
    return replace(cfg, train=replace(cfg.train, **{k: v for k, v in train_overrides.items() if v is not None}))


#: Fields that follow from the data, not from a command's settings.
DATA_FIELDS = ("num_joints", "num_actions", "num_styles")


def differences(cfg: Config, reference: Config, ignore: tuple[str, ...] = DATA_FIELDS) -> list[tuple[str, str, Any]]:
    """``(section, field, value)`` for every model / train field where ``cfg`` differs from ``reference``, fields
    named in ``ignore`` left out."""
    out = []
    for section in ("model", "train"):
        mine, theirs = getattr(cfg, section), getattr(reference, section)
        for f in fields(mine):
            value = getattr(mine, f.name)
            if f.name not in ignore and value != getattr(theirs, f.name):
                out.append((section, f.name, value))
    return out


def as_option(value: Any) -> str:
    """A value as `set_option` reads it back (no spaces, so that a ``--set`` line pastes into a shell); None is
    ``auto``, the value of an optional switch left to the machine (``train.bf16``)."""
    if value is None:
        return "auto"
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, (tuple, list)):
        return ",".join(as_option(v) for v in value)
    return str(value)


def set_option(cfg: Config, assignment: str) -> Config:
    """Apply one ``section.field=value`` assignment (e.g. ``train.w_velocity=20``, ``model.use_aam=false``),
    the value parsed as the field's type.

    Raises:
        ConfigError: (a ValueError) naming the assignment, and the known fields when the field is unknown.
    """
    key, sep, text = assignment.partition("=")
    section, _, name = key.strip().partition(".")
    target = {"model": cfg.model, "train": cfg.train}.get(section)
    if not sep or target is None or not name:
        raise ConfigError(f"--set {assignment!r}: expected model.FIELD=VALUE or train.FIELD=VALUE")
    known = {f.name: f for f in fields(target)}
    if name not in known:
        raise ConfigError(f"--set {assignment!r}: {section} has no field {name!r}; known: {', '.join(sorted(known))}")
    current = getattr(target, name)
    text = text.strip()
    optional = "None" in str(known[name].type)  # e.g. `bf16: bool | None`, where None means auto
    if optional and text.lower() in ("auto", "none"):
        setattr(cfg, section, replace(target, **{name: None}))
        return cfg
    if current is None:  # an optional switch now on auto: parse by the type it takes otherwise
        current = False if "bool" in str(known[name].type) else current
    try:
        if isinstance(current, bool):
            if text.lower() not in ("true", "false", "1", "0"):
                raise ValueError(text)  # caught below, reported as the field's type
            value: Any = text.lower() in ("true", "1")
        elif isinstance(current, tuple):
            value = tuple(type(current[0])(v) for v in text.strip("()").split(","))
        else:
            value = type(current)(text)
    except (ValueError, IndexError):
        kind = type(current).__name__ + (" or auto" if optional else "")
        raise ConfigError(f"--set {assignment!r}: {text!r} is not a valid {kind} (now "
                          f"{as_option(getattr(target, name))})") from None
    try:  # through the dataclass, so that its own checks run
        setattr(cfg, section, replace(target, **{name: value}))
    except ValueError as e:
        raise ConfigError(f"--set {assignment!r}: {e}") from None
    return cfg
