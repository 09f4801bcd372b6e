"""Synthesis for users: load a checkpoint, then complete any masked motion, with K alternatives, at any length.

>>> import motionsynth
>>> synth = motionsynth.load()                       # the shipped CMU-Mocap model
>>> clip = motionsynth.formats.load("walk.bvh")      # or a (T, J, 3) array on the model's skeleton
>>> futures = synth.predict(clip[:20], frames=60, samples=5, seed=0)
>>> filled = synth.complete(clip, "inbetween:10:30", samples=3)

Requests up to the model's window use one window; longer ones run window by window, each window conditioned on
the last frames of the one before and on every given frame that falls inside it (the seed's section 2), so a
60-second clip comes out as one continuous motion. A window's last few frames (``margin``) are redone by the next
window rather than conditioning it, and a clip whose ends are to be synthesised is padded so that they do not
fall on a window's edge (see `Synthesizer.seams`). Given entries come back unchanged.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Sequence

import numpy as np
import torch

from motionsynth import checkpoint as ckpt
from motionsynth.config import Config
from motionsynth.errors import CheckpointError, SynthesisError
from motionsynth.masks import MaskSpec, parse_mask, validate_mask
from motionsynth.model import CVAE, LatentBank
from motionsynth.motion import Motion
from motionsynth.representation import Representation, bone_lengths_of, hold_bone_lengths
from motionsynth.skeleton import Skeleton

#: The checkpoints shipped inside the package (trained by `motionsynth train`, copied by
#: scripts/ship_checkpoint.py; see the README): CMU-Mocap (free for all uses) and Bandai-Namco-Research-
#: Motiondataset-2 (CC BY-NC 4.0: the model is for non-commercial use only; its record's "licence" says so).
_CHECKPOINTS = Path(__file__).resolve().parent / "checkpoints"
SHIPPED = {"cmu": _CHECKPOINTS / "cmu", "bandai": _CHECKPOINTS / "bandai"}
DEFAULT = "cmu"


class Cancelled(Exception):
    """Raised inside a synthesis call when its ``cancel`` event is set."""


@dataclass
class Synthesizer:
    """A trained model with everything needed to turn requests into motions (see :func:`load`)."""

    model: CVAE
    representation: Representation
    skeleton: Skeleton
    fps: float
    labels: dict[str, list[str]]
    record: dict
    device: torch.device = torch.device("cpu")
    context: int = 16  # frames of the previous window that condition the next one
    # Frames at each end of a window that another window redoes: a convolutional decoder sees only one side
    # there, so they are its least certain and must not condition the next window, which cross-fades from them
    # to its own (a longer margin spreads the hand-over; README, "Training"). None = window // 4.
    margin: int | None = None
    # Posterior codes of training windows (see `LatentBank`): a window with nothing known (such as the first
    # window of a generation) draws z from them, not from the conditional prior. None (older checkpoints) = the
    # prior.
    latents: LatentBank | None = None
    # Synthesised joints moved along their bones to the bones' lengths (measured on the request's given frames,
    # else the skeleton's): the decoder predicts joints independently and lets bones stretch.
    keep_bones: bool = True

    # ------------------------------------------------------------------ facts
    @property
    def window(self) -> int:
        return self.model.cfg.window

    @property
    def actions(self) -> list[str]:
        return list(self.labels.get("action", []))

    @property
    def styles(self) -> list[str]:
        return list(self.labels.get("style", []))

    @property
    def licence(self) -> dict:
        """The terms the weights inherit from their training data (shipped checkpoints record them), e.g.
        ``{"name": "CC BY-NC 4.0", "commercial_use": False, ...}``; empty when the record does not say."""
        return dict(self.record.get("licence", {}))

    def check_motion(self, motion: Motion | np.ndarray) -> None:
        """Raise `SynthesisError` unless the motion is on the model's skeleton (a Motion) or has its shape (an
        array); the message names both skeletons."""
        self._positions(motion)

    def check_labels(self, action: str | None = None, style: str | None = None) -> None:
        """Raise `SynthesisError` (listing the known names) unless the labels are known or None."""
        self._label(action, "action")
        self._label(style, "style")

    def __repr__(self) -> str:
        return (f"Synthesizer({self.record.get('data')} model, skeleton {self.skeleton.name}, {self.fps:g} fps, "
                f"window {self.window}, step {self.record.get('step')}, actions {self.actions}, styles {self.styles})")

    # ------------------------------------------------------------------ the one entry point
    def complete(self, motion: Motion | np.ndarray, mask: np.ndarray | str | MaskSpec,
                 action: str | None = None, style: str | None = None, samples: int = 1, seed: int | None = None,
                 temperature: float = 1.0, progress: Callable[[int, int], None] | None = None,
                 cancel: threading.Event | None = None) -> list[Motion]:
        """Fill the missing entries of a motion.

        Args:
            motion: a `Motion` on the model's skeleton (resampled to the model's rate if needed) or a (T, J, 3)
                array in metres at the model's rate. Missing entries are never read (they may be NaN).
            mask: (T, J) or (T,) array, True = given, or a mask spec such as ``"inbetween:10:30"``.
            action, style: label names (see ``.actions`` / ``.styles``); None = unconditioned.
            samples: number of alternatives K.
            seed: makes the samples reproducible.
            temperature: scale of the prior's noise (0 = the prior's mean).
            progress: called as ``progress(windows_done, windows_total)``.
            cancel: an event; when set, the call stops between windows and raises `Cancelled`.
        Returns:
            K motions of the input's length at the model's frame rate, given entries equal to the input's.
        """
        positions, source_labels = self._positions(motion)
        T = positions.shape[0]
        if isinstance(mask, (str, MaskSpec)):
            mask = parse_mask(mask, T, self.skeleton, rng=seed)
        elif isinstance(motion, Motion) and motion.num_frames != T:
            mask = self._resample_mask(mask, motion, T)
        mask = validate_mask(mask, T, self.skeleton.num_joints)
        if not 1 <= int(samples) <= 1000:
            raise SynthesisError(f"samples must be between 1 and 1000, got {samples}")
        if seed is not None and not (isinstance(seed, (int, np.integer)) and not isinstance(seed, bool)
                                     and 0 <= seed < 2**63):
            raise SynthesisError(f"seed {seed!r}: expected a whole number from 0 to 2**63 - 1, or None")
        given = mask[..., None]
        if not np.isfinite(np.where(given, positions, 0.0)).all():
            t = int(np.argwhere(~np.isfinite(np.where(given, positions, 0.0)))[0, 0])
            raise SynthesisError(f"given entries hold NaN or infinite values (first at frame {t})")
        out = self._windowed(positions, mask, self._label(action, "action"), self._label(style, "style"),
                             int(samples), seed, temperature, progress, cancel)
        labels = {k: v for k, v in source_labels.items() if k not in ("action", "style")}
        if action:
            labels["action"] = action
        if style:
            labels["style"] = style
        return [Motion(o, self.skeleton, self.fps, labels=dict(labels), source=None, format="motionsynth",
                       extras={"mask": mask.copy(), "sample": k, "seed": seed}) for k, o in enumerate(out)]

    # ------------------------------------------------------------------ thin forms
    def predict(self, motion: Motion | np.ndarray, frames: int, samples: int = 1, seed: int | None = None,
                backward: bool = False, **kw) -> list[Motion]:
        """Continue a clip by ``frames`` frames (or precede it, with ``backward=True``)."""
        positions, _ = self._positions(motion)
        T = positions.shape[0]
        if isinstance(frames, bool) or not isinstance(frames, (int, np.integer)) or frames < 1:
            raise SynthesisError(f"frames={frames!r}: the number of frames to predict must be a whole number >= 1")
        pad = np.zeros((int(frames), *positions.shape[1:]), np.float32)
        full = np.concatenate([pad, positions] if backward else [positions, pad])
        mask = np.zeros(full.shape[:2], bool)
        given = slice(frames, None) if backward else slice(0, T)
        mask[given] = True
        return self.complete(full, mask, samples=samples, seed=seed, **kw)

    def inbetween(self, motion: Motion | np.ndarray, start: int, gap: int, samples: int = 1,
                  seed: int | None = None, **kw) -> list[Motion]:
        """Re-synthesise frames ``start .. start+gap-1`` of a clip from the frames around them."""
        positions, _ = self._positions(motion)
        mask = np.ones(positions.shape[:2], bool)
        if not (0 < start and start + gap <= positions.shape[0] and gap > 0):
            raise SynthesisError(f"gap {start}..{start + gap - 1} must lie inside the clip of {positions.shape[0]} "
                                 "frames with at least one given frame before it")
        mask[start:start + gap] = False
        return self.complete(motion, mask, samples=samples, seed=seed, **kw)

    def keyframes(self, motion: Motion | np.ndarray, every: int | None = None, frames: Sequence[int] | None = None,
                  samples: int = 1, seed: int | None = None, **kw) -> list[Motion]:
        """Keep only key frames (every k-th, or the frames listed) and synthesise the rest."""
        from motionsynth.masks import keyframe_mask

        positions, _ = self._positions(motion)
        mask = keyframe_mask(positions.shape[0], self.skeleton.num_joints, every=every, frames=frames)
        return self.complete(motion, mask, samples=samples, seed=seed, **kw)

    def repair_joints(self, motion: Motion | np.ndarray, joints: Sequence[str | int], frames: slice | None = None,
                      samples: int = 1, seed: int | None = None, **kw) -> list[Motion]:
        """Re-synthesise body parts or joints (names such as ``"left_arm"``) over a frame range (default all)."""
        from motionsynth.masks import joints_mask

        positions, _ = self._positions(motion)
        idx = sorted({j for name in joints for j in (self.skeleton.part(name) if isinstance(name, str) else [name])})
        mask = joints_mask(positions.shape[0], self.skeleton.num_joints, idx, frames)
        return self.complete(motion, mask, samples=samples, seed=seed, **kw)

    def generate(self, action: str | None = None, style: str | None = None, frames: int | None = None,
                 seconds: float | None = None, samples: int = 1, seed: int | None = None, **kw) -> list[Motion]:
        """Whole clips from nothing but the labels (default one window long)."""
        if frames is None:
            frames = int(round(seconds * self.fps)) if seconds is not None else self.window
        if frames < 1:
            raise SynthesisError(f"frames must be at least 1, got {frames}")
        empty = np.zeros((frames, self.skeleton.num_joints, 3), np.float32)
        return self.complete(empty, np.zeros((frames, self.skeleton.num_joints), bool), action=action,
                             style=style, samples=samples, seed=seed, **kw)

    # ------------------------------------------------------------------ many windows at once
    def complete_batch(self, positions: np.ndarray, mask: np.ndarray, samples: int = 1, seed: int = 0,
                       action: np.ndarray | int | None = None, style: np.ndarray | int | None = None,
                       temperature: float = 1.0) -> np.ndarray:
        """K samples for each of B windows in one network call: window b's sample k equals
        ``complete(positions[b], mask[b], samples=K, seed=seed)[k]`` (same noise, same padding, same latent-bank
        draws), so figures measured in batches are what a user of `complete` gets.

        Args:
            positions: (B, T, J, 3) metres at the model's rate, T <= ``window``; missing entries are not read.
            mask: (B, T, J) or (T, J) bool, True = given (a (T, J) mask applies to every window).
            samples: K.
            seed: the noise seed (every window uses the noise of ``complete(seed=seed)``).
            action, style: label indices (into ``actions`` / ``styles``), one per window ((B,) ints) or one for
                all; -1 or None = unlabelled.
            temperature: scale of the prior's noise.
        Returns:
            (B, K, T, J, 3) float32, given entries equal to ``positions``.
        Raises:
            SynthesisError: T is longer than the model's window.
        """
        positions = np.asarray(positions, np.float32)
        B, T, J, _ = positions.shape
        W, K = self.window, int(samples)
        if T > W:
            raise SynthesisError(f"complete_batch handles windows up to the model's {W} frames, got {T}")
        mask = np.broadcast_to(np.asarray(mask, bool), (B, T, J))
        pos = np.zeros((B, W, J, 3), np.float32)
        msk = np.zeros((B, W, J), bool)
        # Where `complete` pads a request (its first frame not wholly given), the request starts that far in.
        lead = np.array([self._plan(m)[0] for m in mask])
        for b in range(B):
            pos[b, lead[b]:lead[b] + T] = np.where(mask[b, ..., None], positions[b], 0.0)
            msk[b, lead[b]:lead[b] + T] = mask[b]
        series, base, model_mask = self.representation.encode(pos, msk)
        rep = lambda a: np.repeat(a, K, axis=0)  # window-major: row b*K + k is sample k of window b
        gen = torch.Generator(device="cpu").manual_seed(int(seed))
        noise = torch.randn((K, self.model.cfg.latent_channels, W // 8), generator=gen).repeat(B, 1, 1)

        def labels(x) -> torch.Tensor:
            v = np.full(B, -1 if x is None else x, np.int64) if np.ndim(x) == 0 else np.asarray(x, np.int64)
            return torch.from_numpy(np.repeat(v, K)).to(self.device)

        act, sty = labels(action), labels(style)
        args = [torch.from_numpy(rep(series)), torch.from_numpy(rep(model_mask)), act, sty, noise, temperature,
                torch.from_numpy(rep(base))]
        # Windows with nothing given draw z from the latent bank as `complete` does: the bank's indices come from
        # the generator's state after the noise.
        after_noise = gen.get_state()
        priors = [self._bank_prior(msk[b], K, int(act[b * K]), int(sty[b * K]),
                                   torch.Generator().set_state(after_noise)) for b in range(B)]
        banked = np.array([p is not None for p in priors])
        with torch.no_grad():
            out = np.empty((B * K,) + tuple(series.shape[1:]), np.float32)
            for use_bank in (False, True):
                rows = np.flatnonzero(np.repeat(banked == use_bank, K))
                if not len(rows):
                    continue
                drawn = [p for p in priors if p is not None]
                prior = tuple(torch.cat(parts) for parts in zip(*drawn)) if use_bank else None
                out[rows] = self._sample(*[a[rows] if torch.is_tensor(a) else a for a in args], prior)
        full = self.representation.decode(out, rep(pos), rep(msk)).reshape(B, K, W, J, 3)
        decoded = np.stack([full[b, :, lead[b]:lead[b] + T] for b in range(B)])
        decoded = np.where(mask[:, None, ..., None], positions[:, None], decoded).astype(np.float32)
        return self._keep_bones(decoded, positions, mask)

    # ------------------------------------------------------------------ internals
    def _positions(self, motion: Motion | np.ndarray) -> tuple[np.ndarray, dict[str, str]]:
        if isinstance(motion, Motion):
            if not motion.skeleton.same_structure(self.skeleton):
                raise SynthesisError(
                    f"this checkpoint wants skeleton {self.skeleton.name!r} ({self.skeleton.num_joints} joints: "
                    f"{', '.join(self.skeleton.joint_names[:6])}, ...), but the motion"
                    f"{' from ' + motion.source if motion.source else ''} is on {motion.skeleton.name!r} "
                    f"({motion.skeleton.num_joints} joints); use a checkpoint trained on that skeleton")
            if motion.num_frames < 1:
                raise SynthesisError(f"motion{' from ' + motion.source if motion.source else ''} has no frames")
            if abs(motion.fps - self.fps) > 1e-6:
                motion = motion.resample(self.fps)
            return motion.positions, dict(motion.labels)
        arr = np.asarray(motion, dtype=np.float32)
        if arr.ndim != 3 or arr.shape[1:] != (self.skeleton.num_joints, 3):
            raise SynthesisError(f"motion array must have shape (T, {self.skeleton.num_joints}, 3) for skeleton "
                                 f"{self.skeleton.name!r}, got {arr.shape}")
        if arr.shape[0] < 1:
            raise SynthesisError("motion has no frames")
        return arr, {}

    def _resample_mask(self, mask: np.ndarray, motion: Motion, T: int) -> np.ndarray:
        """A (T0, J) or (T0,) array mask given at the motion's own rate -> the model's T frames, each taking
        the mask of the source frame nearest in time (an integer rate ratio keeps every k-th row, as the
        positions do). A mask of any other length is passed on for `validate_mask` to refuse."""
        mask = np.asarray(mask)
        if mask.ndim not in (1, 2) or mask.shape[0] != motion.num_frames:
            return mask
        src = np.rint(np.arange(T) * motion.fps / self.fps).astype(np.int64)
        return mask[np.minimum(src, motion.num_frames - 1)]

    def _label(self, name: str | None, kind: str) -> int:
        if name is None or name == "":
            return -1
        names = self.labels.get(kind, [])
        if name not in names:
            known = ", ".join(names) if names else f"none (this model has no {kind} labels)"
            raise SynthesisError(f"unknown {kind} {name!r}; this checkpoint knows: {known}")
        return names.index(name)

    @property
    def margin_frames(self) -> int:
        """The frames each window hands over to the next (``margin`` resolved: window // 4 by default)."""
        W = self.window
        margin = self.window // 4 if self.margin is None else int(self.margin)
        return max(0, min(margin, (W - self.context) // 2 - 1))

    def _plan(self, mask: np.ndarray) -> tuple[int, int, list[int]]:
        """How a (T, J) request is cut into windows: frames padded before and after it, and the window starts
        in the padded clip.

        Where the first (last) frame is not wholly given, ``window // 8`` missing frames (at most ``margin``) are
        added before (after) the clip, so that the clip's own ends come from inside a window; they are cut off again. A
        request that fits in one window stays in one, padded only as far as the window has room. Windows
        overlap by ``context + margin`` frames: window i + 1 is conditioned on ``context`` frames of window i
        that lie at least ``margin`` frames before its end, and re-synthesises the ``margin`` frames after them,
        cross-fading from window i's draft of those frames to its own.
        """
        W, C, M = self.window, self.context, self.margin_frames
        T = mask.shape[0]
        edge = min(W // 8, M)
        lead = edge if not mask[0].all() else 0
        trail = edge if not mask[-1].all() else 0
        if T <= W:
            lead = min(lead, W - T)
            return lead, W - T - lead, [0]
        total = T + lead + trail
        starts, s = [0], 0
        while s + W < total:
            s = min(s + W - C - M, total - W)
            starts.append(s)
        return lead, trail, starts

    def seams(self, mask: np.ndarray | int) -> np.ndarray:
        """Frames of a request (``(T, J)`` mask, or T for generation) where a new window's synthesis takes over:
        frame ``b`` is the first that window i (i >= 1) changes, frame ``b - 1`` comes from window i - 1 (or from
        the given frames it was conditioned on), and frames ``b .. b + margin - 1`` cross-fade from the one to
        the other. Empty for requests that fit one window."""
        if isinstance(mask, (int, np.integer)):
            mask = np.zeros((int(mask), self.skeleton.num_joints), bool)
        lead, _, starts = self._plan(np.asarray(mask, bool))
        T = np.asarray(mask).shape[0]
        # Window i + 1 changes nothing before window i's margin (it may start earlier than s + W - C - M: the
        # last window is placed to end with the clip).
        b = np.array([s + self.window - self.margin_frames - lead for s in starts[:-1]], dtype=np.int64)
        return b[(b > 0) & (b < T)]

    @torch.no_grad()
    def _windowed(self, positions: np.ndarray, mask: np.ndarray, action: int, style: int, K: int,
                  seed: int | None, temperature: float, progress, cancel) -> np.ndarray:
        W, T, J, M = self.window, positions.shape[0], self.skeleton.num_joints, self.margin_frames
        lead, trail, starts = self._plan(mask)
        T_pad = lead + T + trail
        pos = np.zeros((T_pad, J, 3), np.float32)
        msk = np.zeros((T_pad, J), bool)
        pos[lead:lead + T] = np.where(mask[..., None], positions, 0.0)
        msk[lead:lead + T] = mask
        out = np.repeat(pos[None], K, axis=0)  # (K, T_pad, J, 3): grows as windows are synthesised
        done = np.repeat(msk[None], K, axis=0)  # entries known so far (given, or synthesised and kept)
        drafted = np.zeros(T_pad, bool)  # frames a window has synthesised (kept or not)
        gen = torch.Generator(device="cpu")
        gen.manual_seed(int(seed) if seed is not None else int(torch.randint(0, 2**31 - 1, (1,)).item()))
        act = torch.full((K,), action, dtype=torch.long, device=self.device)
        sty = torch.full((K,), style, dtype=torch.long, device=self.device)
        self.model.eval()
        for i, s in enumerate(starts):
            if cancel is not None and cancel.is_set():
                raise Cancelled("synthesis cancelled")
            win_pos, win_mask = out[:, s:s + W], done[:, s:s + W].copy()
            series, base, model_mask = self.representation.encode(win_pos, win_mask)
            eps_shape = (K, self.model.cfg.latent_channels, W // 8)
            noise = torch.randn(eps_shape, generator=gen)
            prior = self._bank_prior(win_mask, K, action, style, gen)
            result = self._sample(torch.from_numpy(series), torch.from_numpy(model_mask), act, sty, noise,
                                  temperature, torch.from_numpy(base), prior)
            synth = self.representation.decode(result, win_pos, win_mask)
            # The previous window's last `margin` frames (drafted, not kept) cross-fade into this window's
            # version of them, so that the hand-over spreads over `margin` frames instead of one.
            overlap = drafted[s:s + W] & ~done[0, s:s + W].all(axis=-1)
            w = np.ones(W, np.float32)
            if overlap.any():
                first = int(np.argmax(overlap))
                x = (np.arange(W) - first + 1.0) / (M + 1.0)  # 1/(M+1) .. M/(M+1) over the margin
                w[overlap] = (x * x * (3 - 2 * x))[overlap]  # smoothstep: no velocity kink where it starts or ends
            out[:, s:s + W] = w[None, :, None, None] * synth + (1 - w[None, :, None, None]) * out[:, s:s + W]
            drafted[s:s + W] = True
            # Keep all but the window's last `margin` frames; the next window redoes those.
            keep = W if i == len(starts) - 1 else W - M
            done[:, s:s + keep] = True
            if progress is not None:
                progress(i + 1, len(starts))
        out = out[:, lead:lead + T]
        return self._keep_bones(np.where(mask[None, ..., None], positions[None], out).astype(np.float32),
                                positions, mask)

    def _keep_bones(self, samples: np.ndarray, positions: np.ndarray, mask: np.ndarray) -> np.ndarray:
        """(K, T, J, 3) samples of one (T, J, 3) request, or (B, K, T, J, 3) of B (B, T, J, 3) requests, with
        their bones held (see ``keep_bones``); given entries kept."""
        if not self.keep_bones:
            return samples
        parents, rest = self.skeleton.parents, self.skeleton.rest_bone_lengths
        if positions.ndim == 3:
            return hold_bone_lengths(samples, mask, parents, bone_lengths_of(positions, mask, parents, rest))
        lengths = np.stack([bone_lengths_of(p, m, parents, rest) for p, m in zip(positions, mask)])  # (B, J)
        return hold_bone_lengths(samples, mask[:, None], parents, lengths)

    def _bank_prior(self, known: np.ndarray, K: int, action: int, style: int,
                    generator: torch.Generator) -> tuple[torch.Tensor, torch.Tensor] | None:
        """The (mu, logvar) that replace the conditional prior for K samples of a window whose known entries are
        ``known`` (any shape), or None to keep the conditional prior.

        A window with nothing known (the first of a generation; in a long backward prediction, the windows
        before the given frames) draws z from the posterior codes of real windows with the requested labels:
        the conditional prior of an empty window is one wide Gaussian whose samples decode to a slow, average
        pose (see `LatentBank`). Windows with known frames keep the conditional prior: drawn from the bank too,
        their motion would not follow on from those frames (README, "Training")."""
        if self.latents is None or known.any():
            return None
        return tuple(t.to(self.device) for t in self.latents.draw(K, action, style, generator=generator))

    def _sample(self, series, mask, action, style, noise, temperature, base, prior=None) -> np.ndarray:
        """One window for K samples: the prior path with explicit noise; (K, C, W) numpy."""
        dev = self.device
        out = self.model.sample(series.to(dev), mask.to(dev), action, style, temperature=temperature,
                                base=base.to(dev), noise=noise, prior=prior)
        return out.cpu().numpy()


def load(checkpoint: str | Path | None = None, device: str | torch.device = "cpu") -> Synthesizer:
    """A synthesiser from a checkpoint folder (or run folder, or ``model.safetensors``); default: the shipped
    CMU-Mocap model. Also accepts the name of a shipped model (``"cmu"``, ``"bandai"``) or of another folder in
    the package's ``checkpoints``."""
    name = DEFAULT if checkpoint is None else str(checkpoint)
    if name in SHIPPED:
        checkpoint = SHIPPED[name]
        if not (checkpoint / ckpt.MODEL_FILE).is_file():
            raise CheckpointError(f"the shipped {name!r} checkpoint is missing from {checkpoint}; "
                                       "reinstall motionsynth or pass --checkpoint")
    elif name and Path(name).name == name and (_CHECKPOINTS / name).is_dir():  # packaged, not in SHIPPED yet
        checkpoint = _CHECKPOINTS / name
    folder = ckpt.resolve(checkpoint)
    record = ckpt.load_record(folder)
    ckpt.validate_synthesis_record(record, folder)  # types, sizes and finite values, before anything is built
    try:
        cfg = Config.from_dict(record["config"])
        skeleton = Skeleton.from_dict(record["skeleton"])
        representation = Representation.from_dict(record["representation"])
    except (KeyError, TypeError, ValueError) as e:
        raise CheckpointError(f"{folder / ckpt.RECORD_FILE} lacks or garbles {e}") from None
    model = CVAE(cfg.model)
    tensors = ckpt.load_tensors(folder)
    ckpt.load_state(model, tensors, "model", str(folder))
    model.to(device).eval()
    try:
        latents = LatentBank.from_tensors(tensors)
    except ValueError as e:
        raise CheckpointError(f"{folder / ckpt.MODEL_FILE}: {e}") from None
    z_shape = (cfg.model.latent_channels, cfg.model.window // 8)
    if latents is not None and tuple(latents.mu.shape[1:]) != z_shape:
        raise CheckpointError(f"{folder / ckpt.MODEL_FILE}: latent bank codes of shape {tuple(latents.mu.shape[1:])}, "
                              f"but the model's z is {z_shape}")
    return Synthesizer(model, representation, skeleton, float(record["fps"]), record.get("labels", {}), record,
                       torch.device(device), latents=latents)
