"""Training the two-branch CVAE: data, one step, validation, checkpoints that resume exactly, and DDP.

Reads top to bottom: ``prepare_data`` -> ``Trainer`` (networks, optimisers, random streams, ``train_step``, whose
losses are `losses.objective`) -> ``validate`` -> the latent bank -> checkpoints (``save`` / ``resume``) ->
``train`` (the loop). Under ``torchrun`` every rank builds the same global batch from the same random stream and
keeps its own slice of it, so N processes with batch B/N reproduce one process with batch B; gradients are
averaged by DistributedDataParallel, and rank 0 alone writes checkpoints and logs.
"""

from __future__ import annotations

import copy
import json
import os
import time
import warnings
from contextlib import contextmanager, nullcontext
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
import torch.distributed as dist
from torch.nn.parallel import DistributedDataParallel as DDP

from motionsynth import checkpoint as ckpt
from motionsynth import losses as L
from motionsynth.config import Config
from motionsynth.datasets import DATASET_FPS, WindowDataset, collect_labels, dataset_name, load_clips
from motionsynth.hardware import cpu_has_bf16_units, cpu_name
from motionsynth.masks import MaskSampler
from motionsynth.model import CVAE, ActionClassifier, Discriminator, LatentBank
from motionsynth.representation import Representation

# Validation tasks: (name, mask spec, frames scored (None = every missing entry), simple baseline). Every task
# is also scored for `baselines.mean_offset`, the residual decoder's own base, so that a model that returns its
# base shows it. Frame counts are for the model's window; "predict" scores the 25 frames after 10 given ones.
VALIDATION_TASKS = (
    ("predict 10->25", "predict:10", slice(10, 35), "zero_velocity"),
    ("inbetween gap 30", "inbetween:10:30", None, "linear_interpolation"),
    ("keyframes every 8", "keyframes:8", None, "linear_interpolation"),
    ("left_arm missing", "joints:left_arm", None, "linear_interpolation"),
    ("random 50%", "random:0.5:seed=0", None, "linear_interpolation"),
)

# The latent bank every checkpoint carries (`latent_bank`): codes per (action, style) pair, the pool of
# training windows they are found in, and that pool's random seed.
LATENT_BANK = {"per_label": 32, "pool": 2048, "seed": 0}


# ------------------------------------------------------------------------------------------------ data
@dataclass
class Data:
    train: WindowDataset
    test: WindowDataset
    representation: Representation
    labels: dict[str, list[str]]


def prepare_data(cfg: Config, data_root: str | Path | None = None, verbose: bool = True) -> Data:
    """Load both splits at the model's frame rate and fit the normalisation on (rotated) training windows."""
    t0 = time.time()
    train_clips = load_clips(cfg.data, "train", data_root)
    test_clips = load_clips(cfg.data, "test", data_root)
    labels = collect_labels(train_clips)
    train = WindowDataset(train_clips, cfg.fps, cfg.model.window, labels)
    test = WindowDataset(test_clips, cfg.fps, cfg.model.window, labels, root=train.root)
    windows, _ = train.sample(4096, np.random.default_rng(12345), rotate=cfg.train.rotate)
    representation = Representation.fit(windows, train.skeleton, train.root, cfg.train.canonical_heading,
                                        cfg.train.attached_limbs, cfg.train.velocity_damping)
    if verbose:
        print(f"data {cfg.data}: {len(train)} train clips ({train.num_windows} windows), {len(test)} test clips "
              f"({test.num_windows} windows) at {cfg.fps:g} fps, window {cfg.model.window}; labels "
              f"{ {k: len(v) for k, v in labels.items()} }; skipped as too short: "
              f"{len(train.skipped)} train, {len(test.skipped)} test ({time.time() - t0:.1f} s)")
    return Data(train, test, representation, labels)


def resolve_fps(cfg: Config) -> Config:
    """A copy of ``cfg`` at the frame rate its dataset is used at (`datasets.DATASET_FPS`; others keep theirs)."""
    cfg = copy.deepcopy(cfg)
    cfg.fps = DATASET_FPS.get(dataset_name(cfg.data), cfg.fps)
    return cfg


# ------------------------------------------------------------------------------------------------ distributed
@dataclass
class Dist:
    rank: int = 0
    world: int = 1
    local_rank: int = 0

    @property
    def main(self) -> bool:
        return self.rank == 0


def init_distributed() -> Dist:
    """Join the process group when launched by torchrun (NCCL on GPUs, gloo on CPUs)."""
    if "WORLD_SIZE" not in os.environ or int(os.environ["WORLD_SIZE"]) <= 1:
        return Dist()
    backend = "nccl" if torch.cuda.is_available() else "gloo"
    local_rank = int(os.environ.get("LOCAL_RANK", 0))
    if torch.cuda.is_available():
        torch.cuda.set_device(local_rank)  # before the group forms, so NCCL binds each rank to its own GPU
    dist.init_process_group(backend)
    return Dist(dist.get_rank(), dist.get_world_size(), local_rank)


# ------------------------------------------------------------------------------------------------ trainer
class Trainer:
    """Networks, optimisers and random streams of one training run, and its step."""

    def __init__(self, cfg: Config, data: Data, device: torch.device | str = "cpu", ddp: Dist | None = None):
        cfg = copy.deepcopy(cfg)  # the sizes the data decides are filled in below, never in the caller's config
        self.cfg, self.data, self.device = cfg, data, torch.device(device)
        self.ddp = ddp or Dist()
        if cfg.train.batch_size % self.ddp.world:
            raise ValueError(f"batch size {cfg.train.batch_size} does not split over {self.ddp.world} processes")
        mc, tc = cfg.model, cfg.train
        # The precision this run trains in; the config keeps what was asked (None = auto), so that a chain
        # continued with --init-from on another machine decides again there.
        self.bf16, self.precision_reason = resolve_bf16(tc.bf16, self.device)
        if tc.bf16 and self.device.type == "cpu" and not cpu_has_bf16_units():
            warnings.warn("bf16 autocast on a CPU without bf16 units (AVX-512 BF16 or AMX) runs slower than "
                          "float32 here: add --set train.bf16=auto (float32 on this CPU) or train.bf16=false",
                          stacklevel=2)
        mc.num_joints = data.train.skeleton.num_joints
        mc.num_actions = len(data.labels.get("action", []))
        mc.num_styles = len(data.labels.get("style", []))
        torch.manual_seed(tc.seed)  # identical initial weights on every rank
        self.model = CVAE(mc).to(self.device)
        self.adversarial = tc.w_adversarial > 0
        self.disc = Discriminator(mc).to(self.device) if self.adversarial else None
        self.disc_rec = Discriminator(mc).to(self.device) if self.adversarial else None
        self.classifier = (ActionClassifier(mc, mc.num_actions).to(self.device)
                           if mc.num_actions and self.adversarial else None)
        self.opt_g = torch.optim.Adam(self.model.parameters(), lr=tc.lr, betas=tc.betas)
        d_params = [p for m in self.critic_modules for p in m.parameters()]
        self.opt_d = torch.optim.Adam(d_params, lr=tc.lr, betas=tc.betas) if d_params else None
        self.step = 0
        self.rng = np.random.default_rng(tc.seed)  # windows, masks, label dropout: the data position
        self.noise = torch.Generator().manual_seed(tc.seed + 1)  # latent noise, global over ranks
        self.masks = MaskSampler(rng=self.rng)
        self.history: list[dict[str, float]] = []
        # The code this process runs: read now, since the working tree may move on (new commits) during a long run
        self.code_revision = ckpt.code_revision()
        self.lineage: dict[str, Any] | None = None  # the run this one was initialised from (`train`'s init_from)
        norm = data.representation.normalizer
        self._mean, self._scale = (torch.from_numpy(a).to(self.device) for a in (norm.mean, norm.scale))
        if self.ddp.world > 1:
            ids = [self.ddp.local_rank] if self.device.type == "cuda" else None
            self.model_ddp = DDP(self.model, device_ids=ids)
            wrapped = [DDP(m, device_ids=ids) for m in self.critic_modules]
        else:
            self.model_ddp, wrapped = self.model, list(self.critic_modules)
        # The generator's loss reads the critics themselves (D_rec's features are not a DDP forward); their own
        # step runs through DDP so that their gradients are averaged.
        self.critics = L.Critics(self.disc, self.disc_rec, self.classifier) if self.adversarial else None
        self.critics_ddp = L.Critics(*wrapped) if self.adversarial else None

    @property
    def critic_modules(self) -> list[torch.nn.Module]:
        return [m for m in (self.disc, self.disc_rec, self.classifier) if m is not None]

    # -------------------------------------------------------------------------------- batches
    def encode(self, positions: np.ndarray, mask: np.ndarray, keep_missing: bool = False
               ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """Series, base and model mask as tensors on the device (see `Representation.encode`)."""
        return _encode(self.data.representation, positions, mask, self.device, keep_missing)

    def next_batch(self) -> L.TrainingBatch:
        """This rank's slice of the next global batch (same stream on every rank)."""
        tc, B = self.cfg.train, self.cfg.train.batch_size
        positions, labels = self.data.train.sample(B, self.rng, rotate=tc.rotate, mirror=tc.mirror)
        mask, _tasks = self.masks.sample_batch(B, self.cfg.model.window, self.data.train.skeleton)
        drop = self.rng.random(B) < tc.label_dropout
        z_shape = (B, self.cfg.model.latent_channels, self.cfg.model.window // 8)
        eps = (torch.randn(z_shape, generator=self.noise), torch.randn(z_shape, generator=self.noise))
        per = B // self.ddp.world
        sl = slice(self.ddp.rank * per, (self.ddp.rank + 1) * per)

        def lab(k: str, dropped: bool) -> torch.Tensor | None:
            if k not in labels:
                return None
            v = labels[k][sl].copy()
            if dropped:
                v[drop[sl]] = -1
            return torch.from_numpy(v).to(self.device)

        series, base, model_mask = self.encode(positions[sl], mask[sl], keep_missing=True)
        return L.TrainingBatch(series, base, model_mask, action=lab("action", True), style=lab("style", True),
                               true_action=lab("action", False),
                               noise=(eps[0][sl].to(self.device), eps[1][sl].to(self.device)))

    # -------------------------------------------------------------------------------- one step
    def appearance_space(self, series: list[torch.Tensor]) -> list[torch.Tensor]:
        """The series in which the appearance loss is measured: positions in units of ``appearance_unit_m``
        metres, or the normalised features themselves (the paper) when that is 0."""
        unit = self.cfg.train.appearance_unit_m
        if not unit:
            return series
        root = self.data.representation.root
        return [L.series_to_positions(s, self._mean, self._scale, root) / unit for s in series]

    def share(self, local: list[torch.Tensor]) -> list[torch.Tensor] | None:
        """Under DDP, the global sums of per-rank counts divided by the world size (None in one process).

        Losses averaged over a data-dependent number of entries (given entries, known labels) divide by this
        instead of their rank's own count, so that DDP's average of the ranks' gradients is the gradient of the
        whole global batch's loss, as in one process."""
        if self.ddp.world == 1:
            return None
        sums = torch.stack([v.detach().float() for v in local])
        dist.all_reduce(sums)
        return list(sums / self.ddp.world)

    def train_step(self, batch: L.TrainingBatch) -> dict[str, float]:
        """One optimisation step of the generator, then of the critics; returns every loss term (and
        ``total``) averaged over the ranks."""
        tc = self.cfg.train
        self.model.train()
        autocast = torch.autocast(self.device.type, dtype=torch.bfloat16) if self.bf16 else nullcontext()
        # The generator's loss reads the critics but never trains them: their weights' gradients are not built
        with autocast, frozen(self.critic_modules):
            out = self.model_ddp(batch.series, batch.mask, batch.action, batch.style,
                                 two_branch=tc.two_branch, noise=batch.noise, base=batch.base)
            total, logs = L.objective(out, batch, tc, self.appearance_space, self.critics, self.share)
        self._set_learning_rate()
        self.opt_g.zero_grad(set_to_none=True)
        total.backward()
        torch.nn.utils.clip_grad_norm_(self.model.parameters(), tc.grad_clip)
        self.opt_g.step()
        if self.adversarial:
            with autocast:
                d_total, d_logs = L.critic_objective(out, batch, tc, self.critics_ddp, self.share)
            logs.update(d_logs)
            self.opt_d.zero_grad(set_to_none=True)
            d_total.backward()
            self.opt_d.step()
        self.step += 1
        logs["total"] = total
        values = torch.stack([v.detach().float() for v in logs.values()])
        if self.ddp.world > 1:
            dist.all_reduce(values)
            values /= self.ddp.world
        return {k: float(v) for k, v in zip(logs, values)}

    def _set_learning_rate(self) -> None:
        """Constant ``lr``, then over the last ``lr_decay_steps`` steps a linear fall to a tenth of it."""
        tc = self.cfg.train
        lr = tc.lr
        if tc.lr_decay_steps > 0:
            into = self.step + 1 - (tc.steps - tc.lr_decay_steps)
            lr = tc.lr * (1.0 - 0.9 * min(max(into / tc.lr_decay_steps, 0.0), 1.0))
        for opt in (self.opt_g, self.opt_d):
            if opt is not None:
                for group in opt.param_groups:
                    group["lr"] = lr

    # -------------------------------------------------------------------------------- state
    def state_tensors(self) -> dict[str, torch.Tensor]:
        """Everything of the run besides the synthesis network: critics, optimiser moments, random states."""
        t: dict[str, torch.Tensor] = {}
        for name, mod in (("disc", self.disc), ("disc_rec", self.disc_rec), ("classifier", self.classifier)):
            if mod is not None:
                t.update({f"{name}.{k}": v for k, v in mod.state_dict().items()})
        for name, opt in (("opt_g", self.opt_g), ("opt_d", self.opt_d)):
            if opt is None:
                continue
            for pid, state in opt.state_dict()["state"].items():
                for k, v in state.items():
                    t[f"{name}.{pid}.{k}"] = v if torch.is_tensor(v) else torch.tensor(v)
        t["rng.torch"] = torch.get_rng_state()
        t["rng.noise"] = self.noise.get_state()
        return t

    def load_state_tensors(self, tensors: dict[str, torch.Tensor], where: str) -> None:
        """The inverse of `state_tensors` (``where`` names the checkpoint in errors)."""
        for name, mod in (("disc", self.disc), ("disc_rec", self.disc_rec), ("classifier", self.classifier)):
            if mod is not None:
                ckpt.load_state(mod, tensors, name, where)
        for name, opt in (("opt_g", self.opt_g), ("opt_d", self.opt_d)):
            if opt is None:
                continue
            sd = opt.state_dict()
            state: dict[int, dict[str, torch.Tensor]] = {}
            for k, v in tensors.items():
                if k.startswith(name + "."):
                    _, pid, key = k.split(".", 2)
                    state.setdefault(int(pid), {})[key] = v
            sd["state"] = state
            opt.load_state_dict(sd)
        torch.set_rng_state(tensors["rng.torch"])
        self.noise.set_state(tensors["rng.noise"])


def resolve_bf16(requested: bool | None, device: torch.device | str) -> tuple[bool, str]:
    """Whether to train under bf16 autocast, and why: an explicit ``requested`` wins; None (auto) turns it on
    where the hardware multiplies bf16 natively (a CUDA GPU that supports it, a CPU with bf16 units) and leaves
    float32 elsewhere, where emulated bf16 is many times slower (an AVX2-only CPU: 17.8 s against well under a
    second a step of the cpu preset)."""
    device = torch.device(device)
    if requested is not None:
        return bool(requested), f"train.bf16={str(bool(requested)).lower()} as set"
    if device.type == "cuda":
        # Natively from compute capability 8 (Ampere) on; is_bf16_supported() also says yes where it is emulated
        native = bool(torch.version.hip) or torch.cuda.get_device_capability(device)[0] >= 8
        return native, f"auto: {torch.cuda.get_device_name(device)} {'has' if native else 'has no'} bf16 units"
    if device.type == "cpu":
        native = cpu_has_bf16_units()
        return native, (f"auto: {cpu_name()} {'has' if native else 'has no'} bf16 units (AVX-512 BF16 / AMX)")
    return False, f"auto: float32 on {device.type}"


@contextmanager
def frozen(modules: list[torch.nn.Module]):
    """Within the block the modules' parameters do not require gradients (graphs built there leave them out);
    restored afterwards."""
    params = [p for m in modules for p in m.parameters() if p.requires_grad]
    for p in params:
        p.requires_grad_(False)
    try:
        yield
    finally:
        for p in params:
            p.requires_grad_(True)


def _encode(representation: Representation, positions: np.ndarray, mask: np.ndarray, device: torch.device,
            keep_missing: bool = False) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    series, base, model_mask = representation.encode(positions, mask, keep_missing)
    return tuple(torch.from_numpy(a).to(device) for a in (series, base, model_mask))


# ------------------------------------------------------------------------------------------------ validation
@torch.no_grad()
def validate(model: CVAE, representation: Representation, test: WindowDataset, windows_cap: int,
             device: torch.device | str = "cpu") -> dict[str, dict[str, float]]:
    """MPJPE (mm) on the missing entries of fixed test windows, for every task of VALIDATION_TASKS, next to
    its baseline on the same windows and masks. ``model_mm`` scores one sample per window (seeded, as a user
    gets with ``samples=1, seed=0``), ``prior_mean_mm`` the synthesis at the prior's mean (temperature 0)."""
    from motionsynth import baselines
    from motionsynth.masks import parse_mask

    was_training = model.training
    model.eval()
    W = model.cfg.window
    windows = validation_windows(test, W, windows_cap)
    results = {}
    gen = torch.Generator(device=device).manual_seed(0)
    for name, spec, frames, baseline in VALIDATION_TASKS:
        mask = np.stack([parse_mask(spec, W, test.skeleton) for _ in windows])
        pred: dict[float, list[np.ndarray]] = {1.0: [], 0.0: []}
        for i in range(0, len(windows), 64):
            w, mk = windows[i : i + 64], mask[i : i + 64]
            series, base, model_mask = _encode(representation, w, mk, torch.device(device))
            eps = torch.randn((len(w), model.cfg.latent_channels, W // 8), generator=gen, device=device)
            for temperature, out in pred.items():
                y = model.sample(series, model_mask, base=base, temperature=temperature, noise=eps)
                out.append(representation.decode(y.cpu().numpy(), w, mk))
        simple = {baseline: getattr(baselines, baseline)(windows, mask),
                  "mean_offset": baselines.mean_offset(windows, mask, representation)}
        score = scored_entries(mask, frames)
        err = lambda p: float(np.linalg.norm(p - windows, axis=-1)[score].mean() * 1000.0)
        results[name] = {"model_mm": err(np.concatenate(pred[1.0])), "prior_mean_mm": err(np.concatenate(pred[0.0])),
                         **{f"{k}_mm": err(v) for k, v in simple.items()}, "windows": len(windows)}
    model.train(was_training)
    return results


def validation_windows(test: WindowDataset, window: int, cap: int) -> np.ndarray:
    """The (N, T, J, 3) windows `validate` scores: the test split's sliding windows every half window, ``cap`` of
    them evenly picked."""
    windows, _ = test.sliding_windows(stride=window // 2)
    pick = np.linspace(0, len(windows) - 1, min(cap, len(windows))).round().astype(int)
    return windows[pick]


def scored_entries(mask: np.ndarray, frames: slice | None) -> np.ndarray:
    """(B, T, J) the entries a validation task scores: the missing ones, within ``frames`` when given."""
    score = ~mask
    if frames is not None:
        keep = np.zeros_like(score)
        keep[:, frames] = True
        score = score & keep
    return score


def baseline_of(result: dict[str, float]) -> tuple[str, float] | None:
    """(name, mm) of the best (lowest) baseline in one task's validation result, e.g. ("zero_velocity", 202.1);
    None when it has none. Every other ``*_mm`` entry is the model's (``model_mm``, ``prior_mean_mm``)."""
    found = [(k[:-3], v) for k, v in result.items() if k.endswith("_mm") and k not in ("model_mm", "prior_mean_mm")]
    return min(found, key=lambda kv: kv[1]) if found else None


# ------------------------------------------------------------------------------------------------ latent bank
def bank_windows(train: WindowDataset, rotate: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The training windows a latent bank encodes: up to ``LATENT_BANK["per_label"]`` for every (action, style)
    pair found among ``LATENT_BANK["pool"]`` windows of their own random stream (the training stream is left
    alone), so the same at every checkpoint. (N, T, J, 3) positions, (N,) action and (N,) style indices."""
    pool = LATENT_BANK["pool"]
    rng = np.random.default_rng(LATENT_BANK["seed"])
    positions, labels = train.sample(pool, rng, rotate=rotate)
    action = labels.get("action", np.full(pool, -1))
    style = labels.get("style", np.full(pool, -1))
    keep: list[int] = []
    for a, st in sorted(set(zip(action.tolist(), style.tolist()))):
        keep += np.flatnonzero((action == a) & (style == st))[:LATENT_BANK["per_label"]].tolist()
    idx = np.array(sorted(keep))
    return positions[idx], action[idx], style[idx]


@torch.no_grad()
def latent_bank(model: CVAE, representation: Representation,
                windows: tuple[np.ndarray, np.ndarray, np.ndarray], device: torch.device | str = "cpu") -> LatentBank:
    """The posterior codes of `bank_windows`, each encoded with nothing given, as in the ``empty`` task
    (see `LatentBank`)."""
    positions, action, style = windows
    was_training = model.training
    model.eval()
    mus, logvars = [], []
    for i in range(0, len(positions), 256):
        chunk = positions[i : i + 256]
        series, _, model_mask = _encode(representation, chunk, np.zeros(chunk.shape[:3], bool),
                                        torch.device(device), keep_missing=True)
        mu, logvar = model.posterior(series, model_mask)
        mus.append(mu.cpu())
        logvars.append(logvar.cpu())
    model.train(was_training)
    return LatentBank(torch.cat(mus), torch.cat(logvars), torch.from_numpy(action), torch.from_numpy(style))


def latent_bank_record(bank: LatentBank) -> dict[str, Any]:
    """What a checkpoint's record says of its bank."""
    pairs = {(int(a), int(s)) for a, s in zip(bank.action.tolist(), bank.style.tolist())}
    return {"codes": len(bank), "label_pairs": len(pairs), **LATENT_BANK}


# ------------------------------------------------------------------------------------------------ checkpoints
def record(trainer: Trainer) -> dict[str, Any]:
    """The JSON side-record of a checkpoint of this run (see `motionsynth.checkpoint`)."""
    return {
        "config": trainer.cfg.to_dict(),
        "skeleton": trainer.data.train.skeleton.to_dict(),
        "representation": trainer.data.representation.to_dict(),
        "labels": trainer.data.labels,
        "fps": trainer.cfg.fps,
        "window": trainer.cfg.model.window,
        "step": trainer.step,
        "code_revision": trainer.code_revision,
        "data": trainer.cfg.data,
        "precision": {"bf16": trainer.bf16, "reason": trainer.precision_reason, "cpu": cpu_name()},
        **({"initialised_from": trainer.lineage} if trainer.lineage else {}),
    }


def save(trainer: Trainer, run_dir: str | Path, bank: LatentBank | None = None,
         extra: dict[str, Any] | None = None) -> Path:
    """Write ``run_dir/step-NNNNNNN`` (the synthesis network with its latent bank, the record, the training
    state), point ``latest`` at it and prune old ones. ``bank`` defaults to one computed now."""
    run_dir = Path(run_dir)
    if bank is None:
        bank = latent_bank(trainer.model, trainer.data.representation,
                           bank_windows(trainer.data.train, trainer.cfg.train.rotate), trainer.device)
    meta = record(trainer)
    meta["rng_numpy"] = trainer.rng.bit_generator.state
    meta["history_tail"] = trainer.history[-1:] if trainer.history else []
    meta.update(extra or {})
    meta["latent_bank"] = latent_bank_record(bank)
    name = f"step-{trainer.step:07d}"
    model_tensors = {f"model.{k}": v for k, v in trainer.model.state_dict().items()}
    model_tensors.update(bank.to_tensors())
    ckpt.save_checkpoint(run_dir / name, model_tensors, meta, trainer.state_tensors())
    ckpt.write_latest(run_dir, name)
    ckpt.prune(run_dir, trainer.cfg.train.keep_checkpoints)
    return run_dir / name


def resume(trainer: Trainer, path: str | Path, weights_only: bool = False) -> dict[str, Any]:
    """Restore every network, optimiser and random stream of ``trainer`` from a training checkpoint; returns
    its record. ``weights_only`` restores the synthesis network and the step alone (all a shipped one has)."""
    folder = ckpt.resolve(path)
    meta = ckpt.load_record(folder)
    saved = meta["skeleton"]
    skel = trainer.data.train.skeleton
    if saved["joint_names"] != list(skel.joint_names) or saved["parents"] != list(skel.parents):
        raise ckpt.CheckpointError(f"{folder} was trained on skeleton {saved['name']!r} "
                                   f"({len(saved['joint_names'])} joints), not on this data's {skel.name!r} "
                                   f"({skel.num_joints} joints)")
    ckpt.load_state(trainer.model, ckpt.load_tensors(folder), "model", str(folder))
    trainer.step = int(meta["step"])
    if weights_only:  # fresh critics, optimiser moments and random streams
        return meta
    trainer.load_state_tensors(ckpt.load_tensors(folder, ckpt.TRAIN_FILE), str(folder))
    trainer.rng.bit_generator.state = meta["rng_numpy"]
    trainer.lineage = meta.get("initialised_from")
    return meta


# ------------------------------------------------------------------------------------------------ the loop
def train(cfg: Config, run_dir: str | Path, data_root: str | Path | None = None, resume_run: bool = False,
          device: str | None = None, progress: bool = True, init_from: str | Path | None = None,
          budget_s: float | None = None) -> Trainer:
    """Train until ``cfg.train.steps``, or until ``budget_s`` seconds of training have passed; checkpoint every
    ``checkpoint_every`` steps and at the end (validated).

    ``resume_run`` continues the run in ``run_dir`` from its latest checkpoint. ``init_from`` (a checkpoint)
    starts a new run from its networks, optimiser moments, random streams and step count, under this ``cfg``:
    fine-tuning with changed losses or masks; a shipped checkpoint gives the synthesis network and step alone.
    The record keeps the chain of earlier runs (``initialised_from``)."""
    from tqdm import tqdm

    ddp = init_distributed()
    device = device or (f"cuda:{ddp.local_rank}" if torch.cuda.is_available() else "cpu")
    run_dir = Path(run_dir)
    cfg = resolve_fps(cfg)
    if resume_run and (run_dir / "latest").is_file():
        saved = ckpt.load_record(run_dir)
        steps = cfg.train.steps
        cfg = Config.from_dict(saved["config"])
        cfg.train.steps = steps  # --steps may extend a finished run
    data = prepare_data(cfg, data_root, verbose=ddp.main)
    trainer = Trainer(cfg, data, device, ddp)
    if resume_run and (run_dir / "latest").is_file():
        resume(trainer, run_dir)
        if ddp.main:
            print(f"resumed {run_dir} at step {trainer.step}")
    elif init_from is not None:
        init_from = ckpt.resolve(init_from)
        weights_only = not (init_from / ckpt.TRAIN_FILE).is_file()
        try:
            earlier = resume(trainer, init_from, weights_only=weights_only)
        except ckpt.CheckpointError as e:
            raise ckpt.CheckpointError(f"--init-from {init_from}: its networks do not fit the ones this command's "
                                       f"settings build ({e}); keep the model sizes and the adversarial switch "
                                       "of the run it comes from") from None
        if trainer.step >= cfg.train.steps:
            raise ckpt.CheckpointError(f"--init-from {init_from} is at step {trainer.step}; --steps counts from the "
                                       f"first run's step 0, so ask for more than {trainer.step} "
                                       f"(got {cfg.train.steps})")
        trainer.lineage = {"checkpoint": str(init_from), "step": trainer.step, "config": earlier["config"],
                           "code_revision": earlier.get("code_revision"),
                           "initialised_from": earlier.get("initialised_from")}
        trainer.lineage["weights_only"] = weights_only
        if ddp.main:
            print(f"initialised from {init_from} at step {trainer.step}"
                  + (" (weights only: fresh discriminators and optimiser moments)" if weights_only else ""))
    if resume_run and not (run_dir / "latest").is_file() and ddp.main:
        print(f"nothing to resume in {run_dir}; starting afresh")
    if ddp.main:
        print(f"precision: {'bf16 autocast' if trainer.bf16 else 'float32'} ({trainer.precision_reason}); "
              f"{torch.get_num_threads()} thread(s) on {trainer.device}")
    writer = None
    if ddp.main:
        run_dir.mkdir(parents=True, exist_ok=True)
        (run_dir / "config.json").write_text(json.dumps(trainer.cfg.to_dict(), indent=1))
        try:
            from torch.utils.tensorboard import SummaryWriter
        except ImportError:  # tensorboard is optional: log.jsonl has every figure too
            print("tensorboard is not installed: logging to log.jsonl only")
        else:
            writer = SummaryWriter(str(run_dir / "tb"))
    tc = trainer.cfg.train
    bank_source = bank_windows(data.train, tc.rotate) if ddp.main else None
    bar = tqdm(total=tc.steps, initial=trainer.step, disable=not (progress and ddp.main), dynamic_ncols=True)
    log_file = open(run_dir / "log.jsonl", "a") if ddp.main else None
    t_last, steps_last = time.time(), trainer.step
    started = time.time()
    try:
        while trainer.step < tc.steps:
            logs = trainer.train_step(trainer.next_batch())
            last = trainer.step == tc.steps or _out_of_time(started, budget_s, ddp, trainer.device)
            if ddp.main:
                bar.update(1)
                if trainer.step % tc.log_every == 0 or trainer.step == 1:
                    dt = (time.time() - t_last) / max(trainer.step - steps_last, 1)
                    t_last, steps_last = time.time(), trainer.step
                    entry = {"step": trainer.step, "time": time.time(), "sec_per_step": dt, **logs}
                    trainer.history.append(entry)
                    log_file.write(json.dumps(entry) + "\n")
                    log_file.flush()
                    for k, v in logs.items():
                        if writer:
                            writer.add_scalar(f"train/{k}", v, trainer.step)
                    bar.set_postfix(total=f"{logs['total']:.3f}", rec=f"{logs['app_rec']:.3f}",
                                    gen=f"{logs.get('app_gen', 0):.3f}", kl=f"{logs['kl_gen']:.3f}")
                val = None
                if trainer.step % tc.val_every == 0 or last:
                    val = validate(trainer.model, data.representation, data.test, tc.val_windows, trainer.device)
                    for task, r in val.items():
                        for k, v in r.items():
                            if k.endswith("_mm") and writer:
                                writer.add_scalar(f"val/{task}/{k}", v, trainer.step)
                    log_file.write(json.dumps({"step": trainer.step, "validation": val}) + "\n")
                    log_file.flush()
                    bar.write(f"step {trainer.step} validation (mm on missing entries): " + "; ".join(
                        f"{t}: model {r['model_mm']:.1f} (mean z {r['prior_mean_mm']:.1f}) vs {baseline_of(r)[1]:.1f}"
                        for t, r in val.items()))
                if trainer.step % tc.checkpoint_every == 0 or last:
                    bank = latent_bank(trainer.model, data.representation, bank_source, trainer.device)
                    save(trainer, run_dir, bank, {"validation": val} if val else None)
            if last and trainer.step < tc.steps:
                if ddp.main:
                    bar.write(f"time budget of {budget_s:g} s spent at step {trainer.step}; checkpoint written")
                break
    finally:
        bar.close()
        if log_file:
            log_file.close()
        if writer:
            writer.close()
        if ddp.world > 1:
            dist.destroy_process_group()
    return trainer


def _out_of_time(started: float, budget_s: float | None, ddp: Dist, device: torch.device) -> bool:
    """Whether the time budget is spent; under DDP every rank takes rank 0's clock, so all stop at one step."""
    if budget_s is None:
        return False
    spent = torch.tensor([float(time.time() - started >= budget_s)], device=device)
    if ddp.world > 1:
        dist.broadcast(spent, src=0)
    return bool(spent.item())
