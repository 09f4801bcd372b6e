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

A `Motion` at another frame rate than the model's (a 120 Hz CMU file, a 30 Hz BVH for a 60 fps model) is
synthesised at the model's rate and, by default (``rate="input"``), comes back at its own rate with its own frame
count and frame numbering: masks and frame arguments count the input's frames (see `Synthesizer.complete`).
``rate="model"`` returns the model-rate result instead. Arrays carry no rate and are taken at the model's.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass, field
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
from motionsynth.bones import bone_lengths_of, hold_bone_lengths
from motionsynth.representation import Representation
from motionsynth.rig import JointMap, describe_mismatch, resolve_joint_map
from motionsynth.skeleton import Skeleton

#: The checkpoints shipped inside the package (trained by `motionsynth train`, copied by
#: scripts/ship_checkpoint.py; see the README): CMU-Mocap (free for all uses) and Bandai-Namco-Research-
#: Motiondataset-2 (CC BY-NC 4.0: the model is for non-commercial use only; its record's "licence" says so).
_CHECKPOINTS = Path(__file__).resolve().parent / "checkpoints"
SHIPPED = {"cmu": _CHECKPOINTS / "cmu", "bandai": _CHECKPOINTS / "bandai"}
DEFAULT = "cmu"
#: The values of ``rate=``: results at the input motion's frame rate and numbering, or at the model's.
RATES = ("input", "model")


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
    # to its own (a longer margin spreads the hand-over; docs/api.md). None = window // 4.
    margin: int | None = None
    # Posterior codes of training windows (see `LatentBank`): a window with nothing known (such as the first
    # window of a generation) draws z from them, not from the conditional prior. None (older checkpoints) = the
    # prior.
    latents: LatentBank | None = None
    # Synthesised joints moved along their bones to the bones' lengths (measured on the request's given frames,
    # else the skeleton's): the decoder predicts joints independently and lets bones stretch.
    keep_bones: bool = True
    # The decoder's modulation per (action, style) label pair (see `Condition`): it depends on the weights and
    # labels only, so every window of every request with those labels reuses it.
    _conditions: dict = field(default_factory=dict, init=False, repr=False, compare=False)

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

    def check_motion(self, motion: Motion | np.ndarray, joint_map=None) -> JointMap | None:
        """Raise `SynthesisError` unless the motion is on the model's skeleton (a Motion) or has its shape (an
        array); the message names both skeletons. With ``joint_map`` (see `complete`), a Motion on another rig
        passes when the map can be made (`RigError` otherwise), and the map is returned (None on the model's
        own skeleton)."""
        self._positions(motion, resample=False, joint_map=joint_map)
        return self.joint_map_for(motion, joint_map)

    def joint_map_for(self, motion: Motion | np.ndarray, joint_map) -> JointMap | None:
        """The `JointMap` of a Motion on another rig than the model's skeleton (``joint_map``: ``"auto"``, a JSON
        map file, a dict or a map); None for the model's own skeleton or no ``joint_map``."""
        if joint_map is None or not isinstance(motion, Motion) or motion.skeleton.same_structure(self.skeleton):
            if joint_map is not None and not isinstance(motion, Motion):
                raise SynthesisError("joint_map needs a Motion (its skeleton names the rig's joints), not an array")
            return None
        return resolve_joint_map(joint_map, motion.skeleton, self.skeleton, where=motion.source or "")

    def check_rate(self, rate: str) -> str:
        """``rate`` if it is one of `RATES`, else a `SynthesisError` naming them."""
        if not isinstance(rate, str) or rate not in RATES:
            raise SynthesisError(f"rate={rate!r}: expected 'input' (results at the input motion's frame rate and "
                                 f"frame numbers) or 'model' (results at the model's {self.fps:g} fps)")
        return rate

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
                 cancel: threading.Event | None = None, rate: str = "input", joint_map=None) -> list[Motion]:
        """Fill the missing entries of a motion.

        Args:
            motion: a `Motion` on the model's skeleton, at any frame rate, or a (T, J, 3) array in metres at the
                model's rate. Missing entries are never read (an array's may be NaN).
            mask: (T, J) or (T,) array, True = given, or a mask spec such as ``"inbetween:10:30"``; both count
                the frames of the timeline ``rate`` names (for a spec, ``random`` terms draw at that length).
            action, style: label names (see ``.actions`` / ``.styles``); None = unconditioned.
            samples: number of alternatives K.
            seed: makes the samples reproducible.
            temperature: scale of the prior's noise (0 = the prior's mean).
            progress: called as ``progress(windows_done, windows_total)``; windows are the model's, at its rate.
            cancel: an event; when set, the call stops between windows and raises `Cancelled`.
            rate: for a `Motion` at another rate than the model's (nothing changes for one at the model's rate
                or for an array):

                - ``"input"`` (default): the mask is at the motion's own frames; it is mapped to the model's
                  frames (a model frame is given where the input frame nearest in time is given, and strictly
                  nearest: a model frame half-way between a given and a missing input frame is missing; its
                  value is interpolated in time between the two input frames around it, or taken from the
                  nearest one where the other is missing), synthesis runs at the model's rate, and each sample
                  is resampled back onto the input's timeline (linear interpolation in time between model frames;
                  input frames past the model's last frame hold it), then the input's given entries are copied
                  back bit for bit. Samples have the input's frame count and frame rate, and ``extras["mask"]``
                  is the mask at the input's frames.
                - ``"model"``: the motion is resampled to the model's rate first (`Motion.resample`: every k-th
                  frame for an integer ratio), a mask spec is built at that length, a mask array at the input's
                  frames is mapped by nearest frame, and the samples stay at the model's rate with its frame
                  count.
            joint_map: for a `Motion` on another humanoid rig than the model's skeleton (`motionsynth.rig`):
                ``"auto"`` (joints matched by name), the path of a JSON map file ``{"user joint": "model joint" |
                null}``, a dict of the same, or a `motionsynth.rig.JointMap`. The motion is moved onto the model's
                skeleton (scaled to its size; model joints without a user joint are missing), completed, and
                moved back: the samples are on the user's rig (its skeleton, and its BVH layout when it was read
                from BVH), the given entries of its joints unchanged, its extra joints carried by their nearest
                mapped joint. A mask array then has the rig's joints, (T, J_rig) or (T,); a mask spec is built on
                the model's skeleton (an extra joint follows the joint that carries it). ``extras["model_sample"]``
                holds each sample on the model's skeleton, ``extras["joint_map"]`` the map used.
        Returns:
            K motions of the input's length at the returned rate (see ``rate``), given entries equal to the input's.
            Samples of a motion read from BVH carry its layout (``extras["bvh_hierarchy"]``, at either rate), so
            that `formats.bvh.write_bvh` writes them on the input's own skeleton; their bones that no given
            frame measures take the file's lengths.
        Raises:
            SynthesisError: a motion on another skeleton (without ``joint_map``), labels the checkpoint does not
                know, a bad ``samples``, ``seed`` or ``rate``; `MaskError` for a mask that does not fit; `RigError`
                for a joint map that cannot be made or read.
        """
        self.check_rate(rate)
        jm = self.joint_map_for(motion, joint_map)
        if jm is not None:
            return self._complete_on_rig(jm, motion, mask, action, style, samples, seed, temperature, progress,
                                         cancel, rate)
        return self._complete(motion, mask, action, style, samples, seed, temperature, progress, cancel, rate)

    def _complete(self, motion: Motion | np.ndarray, mask, action, style, samples, seed, temperature, progress,
                  cancel, rate, rest: np.ndarray | None = None) -> list[Motion]:
        """`complete` on the model's skeleton; ``rest``: the bone lengths no given frame measures (default the
        input file's, else the skeleton's)."""
        positions, source_labels = self._positions(motion, resample=rate == "model")
        T = positions.shape[0]
        retime = _Retime.between(motion, self.fps) if rate == "input" and isinstance(motion, Motion) else None
        if isinstance(mask, (str, MaskSpec)):
            mask = parse_mask(mask, T, self.skeleton, rng=seed)
        elif retime is None and isinstance(motion, Motion) and motion.num_frames != T:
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
        act, sty = self._label(action, "action"), self._label(style, "style")
        hierarchy = _bvh_hierarchy(motion)
        # Bones no given frame measures take the input file's rest lengths (its OFFSETs, what a BVH of the sample
        # is written with), else the model skeleton's.
        if rest is None:
            rest = motion.skeleton.rest_bone_lengths if hierarchy is not None else None
        # ... and its rest arrangement (the directions of its OFFSETs), which the samples' sibling sets keep
        offsets = motion.skeleton.offsets if hierarchy is not None else None
        if retime is None:
            out = self._windowed(positions, mask, act, sty, int(samples), seed, temperature, progress, cancel,
                                 rest=rest, offsets=offsets)
            fps = self.fps
        else:
            model_positions, model_mask = retime.to_model(positions, mask)
            out = self._windowed(model_positions, model_mask, act, sty, int(samples), seed, temperature, progress,
                                 cancel, rest=rest, offsets=offsets)
            out = np.where(mask[None, ..., None], positions[None], retime.to_input(out)).astype(np.float32)
            out = self._rehold_partial_frames(out, positions, mask, rest, offsets, interpolated=retime.up[2] > 0)
            fps = motion.fps
        labels = {k: v for k, v in source_labels.items() if k not in ("action", "style")}
        if action:
            labels["action"] = action
        if style:
            labels["style"] = style
        extras = {"bvh_hierarchy": hierarchy} if hierarchy is not None else {}  # BVH out on the input's skeleton
        return [Motion(o, self.skeleton, fps, labels=dict(labels), source=None, format="motionsynth",
                       extras={"mask": mask.copy(), "sample": k, "seed": seed, **extras}) for k, o in enumerate(out)]

    def _complete_on_rig(self, jm: JointMap, motion: Motion, mask, action, style, samples, seed, temperature,
                         progress, cancel, rate) -> list[Motion]:
        """`complete` of a motion on another rig through a joint map (see ``joint_map`` there)."""
        if motion.num_frames < 1:
            raise SynthesisError(f"motion{' from ' + motion.source if motion.source else ''} has no frames")
        user = motion
        if rate == "model" and abs(motion.fps - self.fps) > 1e-6:  # then everything runs at the model's rate
            if not isinstance(mask, (str, MaskSpec)):
                mask = self._resample_mask(mask, motion, motion.resample(self.fps).num_frames)
            user = motion.resample(self.fps)
        T, Ju = user.num_frames, user.num_joints
        if isinstance(mask, (str, MaskSpec)):
            model_mask = parse_mask(mask, T, self.skeleton, rng=seed) & jm.available[None]
            user_mask = jm.user_mask(model_mask)
        else:
            user_mask = validate_mask(mask, T, Ju, name=f"mask (on the rig's {Ju} joints)")
        given = user_mask[..., None]
        if not np.isfinite(np.where(given, user.positions, 0.0)).all():
            t = int(np.argwhere(~np.isfinite(np.where(given, user.positions, 0.0)))[0, 0])
            raise SynthesisError(f"given entries hold NaN or infinite values (first at frame {t})")
        fit = jm.fit(user.positions, user_mask)
        model_positions, model_mask = fit.to_model(user.positions, user_mask)
        on_model = Motion(model_positions, self.skeleton, user.fps, labels=dict(user.labels), source=user.source)
        out = self._complete(on_model, model_mask, action, style, samples, seed, temperature, progress, cancel,
                             "input", rest=fit.rest_lengths())
        back = fit.to_user(np.stack([o.positions for o in out]), user.positions, user_mask)
        hierarchy = _bvh_hierarchy(user)
        extras = {"bvh_hierarchy": hierarchy} if hierarchy is not None else {}
        pairs = jm.to_dict(extras=False)
        return [Motion(b, user.skeleton, user.fps, labels=dict(o.labels), source=None, format="motionsynth",
                       extras={"mask": user_mask.copy(), "sample": o.extras["sample"], "seed": seed,
                               "joint_map": pairs, "rig_scale": fit.scale, "model_sample": o, **extras})
                for o, b in zip(out, back)]

    # ------------------------------------------------------------------ thin forms
    # Frame arguments (``frames``, ``start``, ``gap``, ``every``, ...) count the frames of the timeline that
    # ``rate`` (a keyword passed on to `complete`) names: the input motion's own by default, else the model's.
    def predict(self, motion: Motion | np.ndarray, frames: int, samples: int = 1, seed: int | None = None,
                backward: bool = False, **kw) -> list[Motion]:
        """Continue a clip by ``frames`` frames (or precede it, with ``backward=True``)."""
        positions, _ = self._positions(motion, resample=self._resamples(kw), joint_map=kw.get("joint_map"))
        T = positions.shape[0]
        if isinstance(frames, bool) or not isinstance(frames, (int, np.integer)) or frames < 1:
            raise SynthesisError(f"frames={frames!r}: the number of frames to predict must be a whole number >= 1")
        pad = np.zeros((int(frames), *positions.shape[1:]), np.float32)
        full = np.concatenate([pad, positions] if backward else [positions, pad])
        mask = np.zeros(full.shape[:2], bool)
        given = slice(frames, None) if backward else slice(0, T)
        mask[given] = True
        if isinstance(motion, Motion):  # keeps its rate (the model's, when resampled), labels and BVH layout
            hierarchy = _bvh_hierarchy(motion)
            full = Motion(full, motion.skeleton, self.fps if self._resamples(kw) else motion.fps,
                          labels=dict(motion.labels), extras={"bvh_hierarchy": hierarchy} if hierarchy else {})
        return self.complete(full, mask, samples=samples, seed=seed, **kw)

    def inbetween(self, motion: Motion | np.ndarray, start: int, gap: int, samples: int = 1,
                  seed: int | None = None, **kw) -> list[Motion]:
        """Re-synthesise frames ``start .. start+gap-1`` of a clip from the frames around them."""
        positions, _ = self._positions(motion, resample=self._resamples(kw), joint_map=kw.get("joint_map"))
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

        positions, _ = self._positions(motion, resample=self._resamples(kw), joint_map=kw.get("joint_map"))
        mask = keyframe_mask(positions.shape[0], positions.shape[1], every=every, frames=frames)
        return self.complete(motion, mask, samples=samples, seed=seed, **kw)

    def repair_joints(self, motion: Motion | np.ndarray, joints: Sequence[str | int], frames: slice | None = None,
                      samples: int = 1, seed: int | None = None, **kw) -> list[Motion]:
        """Re-synthesise body parts or joints (names such as ``"left_arm"``) over a frame range (default all)."""
        from motionsynth.masks import joints_mask

        positions, _ = self._positions(motion, resample=self._resamples(kw), joint_map=kw.get("joint_map"))
        jm = self.joint_map_for(motion, kw.get("joint_map"))
        if jm is None:
            idx = sorted({j for name in joints for j in (self.skeleton.part(name) if isinstance(name, str)
                                                          else [name])})
        else:  # body parts and model joints by the model's names (and what they carry), rig joints by the rig's
            idx = sorted({j for name in joints for j in
                          (jm.user_joints_of(self.skeleton.part(name)) if isinstance(name, str) and
                           (name in self.skeleton.parts or name in self.skeleton.joint_names)
                           else [motion.skeleton.index(name)])})
            if not idx:
                raise SynthesisError(f"repair_joints: the rig has no joint for {', '.join(map(str, joints))} "
                                     f"(the joint map leaves out {', '.join(jm.missing) or 'none of the model joints'}"
                                     "); name the rig's own joints instead")
            kw = {**kw, "joint_map": jm}  # resolved once: an automatic map is not worked out again
        mask = joints_mask(positions.shape[0], positions.shape[1], idx, frames)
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
    def _resamples(self, kw: dict) -> bool:
        """Whether a thin form's ``**kw`` asks for results at the model's rate (frame arguments at its frames)."""
        return self.check_rate(kw.get("rate", "input")) == "model"

    def _positions(self, motion: Motion | np.ndarray, resample: bool = True, joint_map=None
                   ) -> tuple[np.ndarray, dict[str, str]]:
        """A motion's positions (resampled to the model's rate if ``resample``) and labels, after checking its
        skeleton (or an array's shape; with ``joint_map``, a Motion on any rig passes: the map is checked where
        it is made)."""
        if isinstance(motion, Motion):
            if not motion.skeleton.same_structure(self.skeleton) and joint_map is None:
                raise SynthesisError(
                    f"this checkpoint wants skeleton {self.skeleton.name!r} ({self.skeleton.num_joints} joints: "
                    f"{', '.join(self.skeleton.joint_names[:6])}, ...), but the motion"
                    f"{' from ' + motion.source if motion.source else ''} is on {motion.skeleton.name!r} "
                    f"({motion.skeleton.num_joints} joints); {describe_mismatch(motion.skeleton, self.skeleton)}; "
                    "for a humanoid rig pass joint_map='auto' (command line: --joint-map auto) to map its joints "
                    "onto the model's by name, or a JSON map file {\"your joint\": \"model joint\"} "
                    "(motionsynth joint-map INPUT --out map.json writes the automatic one to edit); else use a "
                    "checkpoint trained on that skeleton")
            if motion.num_frames < 1:
                raise SynthesisError(f"motion{' from ' + motion.source if motion.source else ''} has no frames")
            if resample and abs(motion.fps - self.fps) > 1e-6:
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

        Raises:
            SynthesisError: the request needs more than one window but a window is no longer than ``context`` +
                ``margin``, so that the next window could not start later than the one before.
        """
        W, C, M = self.window, self.context, self.margin_frames
        T = mask.shape[0]
        edge = min(W // 8, M)
        lead = edge if not mask[0].all() else 0
        trail = edge if not mask[-1].all() else 0
        if T <= W:
            lead = min(lead, W - T)
            return lead, W - T - lead, [0]
        if W - C - M <= 0:  # each window starts W - C - M frames after the one before: it must advance
            raise SynthesisError(f"a request of {T} frames needs several windows, but the model's window of {W} "
                                 f"frames is no longer than its context ({C}) plus margin ({M}), so windows cannot "
                                 "advance; give the synthesizer a smaller context (or margin), or ask for at most "
                                 f"{W} frames")
        total = T + lead + trail
        starts, s = [0], 0
        while s + W < total:
            s = min(s + W - C - M, total - W)
            starts.append(s)
        return lead, trail, starts

    def seams(self, mask: np.ndarray | int, fps: float | None = None) -> np.ndarray:
        """Frames of a request (``(T, J)`` mask, or T for generation) where a new window's synthesis takes over:
        frame ``b`` is the first that window i (i >= 1) changes, frame ``b - 1`` comes from window i - 1 (or from
        the given frames it was conditioned on), and frames ``b .. b + margin - 1`` cross-fade from the one to
        the other (``margin`` model frames). Empty for requests that fit one window.

        ``fps``: the frame rate of the request's frames, for a motion at another rate completed with
        ``rate="input"`` (default: the model's). The mask (or T) then counts the input's frames, it is mapped to
        the model's frames as `complete` maps it, and the seams are returned as input frame numbers: the first
        input frame that window i's frames reach through the resampling back (it lies between the model frames
        ``b - 1`` and ``b``, or on ``b``)."""
        if isinstance(mask, (int, np.integer)):
            mask = np.zeros((int(mask), self.skeleton.num_joints), bool)
        mask = np.asarray(mask, bool)
        retime = None
        if fps is not None and abs(float(fps) - self.fps) > 1e-6:
            retime = _Retime(mask.shape[0], float(fps), self.fps)
            mask = retime.mask_to_model(mask)
        lead, _, starts = self._plan(mask)
        T = mask.shape[0]
        # Window i + 1 changes nothing before window i's margin (it may start earlier than s + W - C - M: the
        # last window is placed to end with the clip).
        b = np.array([s + self.window - self.margin_frames - lead for s in starts[:-1]], dtype=np.int64)
        b = b[(b > 0) & (b < T)]
        if retime is not None:
            b = retime.first_input_frame_after(b - 1)
        return b

    @torch.no_grad()
    def _windowed(self, positions: np.ndarray, mask: np.ndarray, action: int, style: int, K: int,
                  seed: int | None, temperature: float, progress, cancel, rest: np.ndarray | None = None,
                  offsets: np.ndarray | None = None) -> np.ndarray:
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
            if K > 1 and not drafted[s:s + W].any():  # nothing synthesised in it yet: the K rows are one
                series, base, model_mask = (np.repeat(a, K, axis=0) for a in
                                            self.representation.encode(win_pos[:1], win_mask[:1]))
            else:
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
                                positions, mask, rest, offsets)

    def _keep_bones(self, samples: np.ndarray, positions: np.ndarray, mask: np.ndarray,
                    rest: np.ndarray | None = None, offsets: np.ndarray | None = None) -> np.ndarray:
        """(K, T, J, 3) samples of one (T, J, 3) request, or (B, K, T, J, 3) of B (B, T, J, 3) requests, with
        their bones held (see ``keep_bones``); given entries kept. ``rest``: the (J,) lengths of bones that no
        given frame measures, ``offsets`` the (J, 3) rest offsets whose arrangement sibling sets keep (default
        the skeleton's)."""
        if not self.keep_bones:
            return samples
        parents = self.skeleton.parents
        rest = self.skeleton.rest_bone_lengths if rest is None else rest
        offsets = self.skeleton.offsets if offsets is None else offsets
        if positions.ndim == 3:
            return hold_bone_lengths(samples, mask, parents, bone_lengths_of(positions, mask, parents, rest),
                                     offsets=offsets)
        lengths = np.stack([bone_lengths_of(p, m, parents, rest) for p, m in zip(positions, mask)])  # (B, J)
        return hold_bone_lengths(samples, mask[:, None], parents, lengths, offsets=offsets)

    def _rehold_partial_frames(self, samples: np.ndarray, positions: np.ndarray, mask: np.ndarray,
                               rest: np.ndarray | None, offsets: np.ndarray | None,
                               interpolated: np.ndarray) -> np.ndarray:
        """Bones held again (see ``keep_bones``) on the input frames of a resampled request that are partly
        given: there the given joints are the input's own while their synthesised neighbours are interpolated
        between model frames that may not have seen them (at 120 Hz, a joint given on an odd frame only), so
        the bones between the two can be far from their length; and on wholly synthesised ones that lie between
        model frames (``interpolated``, (T,)): their bones shorten a little, and a BVH of the sample would miss
        them. Wholly given frames, and synthesised ones that are a model frame, are left as they are."""
        rows = np.flatnonzero(~mask.all(axis=1) & (mask.any(axis=1) | interpolated))
        if not self.keep_bones or not len(rows):
            return samples
        parents = self.skeleton.parents
        lengths = bone_lengths_of(positions, mask, parents, self.skeleton.rest_bone_lengths if rest is None else rest)
        samples = samples.copy()
        samples[:, rows] = hold_bone_lengths(samples[:, rows], mask[rows], parents, lengths,
                                             offsets=self.skeleton.offsets if offsets is None else offsets)
        return samples

    def _bank_prior(self, known: np.ndarray, K: int, action: int, style: int,
                    generator: torch.Generator) -> tuple[torch.Tensor, torch.Tensor] | None:
        """The (mu, logvar) that replace the conditional prior for K samples of a window whose known entries are
        ``known`` (any shape), or None to keep the conditional prior.

        A window with nothing known (the first of a generation; in a long backward prediction, the windows
        before the given frames) draws z from the posterior codes of real windows with the requested labels:
        the conditional prior of an empty window is one wide Gaussian whose samples decode to a slow, average
        pose (see `LatentBank`). Windows with known frames keep the conditional prior: drawn from the bank too,
        their motion would not follow on from those frames (docs/model.md, "Deviations from the paper")."""
        if self.latents is None or known.any():
            return None
        return tuple(t.to(self.device) for t in self.latents.draw(K, action, style, generator=generator))

    def _sample(self, series, mask, action, style, noise, temperature, base, prior=None) -> np.ndarray:
        """One window for K samples: the prior path with explicit noise; (K, C, W) numpy."""
        dev = self.device
        condition = None
        if len(action) and bool((action == action[0]).all() and (style == style[0]).all()):
            key = (int(action[0]), int(style[0]), series.shape[-1])
            if key not in self._conditions:
                with torch.no_grad():
                    self._conditions[key] = self.model.decoder.condition(action[:1], style[:1], 1, series.shape[-1], dev)
            condition = self._conditions[key]
        out = self.model.sample(series.to(dev), mask.to(dev), action, style, temperature=temperature,
                                base=base.to(dev), noise=noise, prior=prior, condition=condition)
        return out.cpu().numpy()


def _bvh_hierarchy(motion: Motion | np.ndarray):
    """The BVH layout a motion was read with (``extras["bvh_hierarchy"]``), if it is one of its skeleton's joints;
    samples carry it so that `formats.bvh.write_bvh` writes them on the input's own skeleton."""
    if not isinstance(motion, Motion):
        return None
    from motionsynth.formats.bvh import BVHHierarchy

    h = motion.extras.get("bvh_hierarchy")
    return h if isinstance(h, BVHHierarchy) and h.joint_names == motion.skeleton.joint_names else None


class _Retime:
    """The maps between a motion's own timeline (``T_in`` frames at ``fps_in``) and the model's (``T_model``
    frames at ``fps_model``, as many as `Motion.resample` gives), used by ``complete(rate="input")``.

    Model frame i lies at input-frame time ``u = i * fps_in / fps_model`` and is interpolated from the input
    frames ``floor(u)`` and ``floor(u) + 1`` (an integer ratio hits one frame exactly: 120 -> 60 Hz takes every
    2nd); input frame j lies at model-frame time ``v = j * fps_model / fps_in`` and is interpolated back from the
    model frames around it, holding the last model frame where the input runs past it.
    """

    EPS = 1e-9

    def __init__(self, num_frames: int, fps_in: float, fps_model: float):
        self.T_in, self.fps_in, self.fps_model = int(num_frames), float(fps_in), float(fps_model)
        self.T_model = int(np.floor((self.T_in - 1) * self.fps_model / self.fps_in + self.EPS)) + 1
        self.down = self._weights(np.arange(self.T_model) * self.fps_in / self.fps_model, self.T_in)
        self.up = self._weights(np.arange(self.T_in) * self.fps_model / self.fps_in, self.T_model)

    @classmethod
    def between(cls, motion: Motion, fps_model: float) -> "_Retime | None":
        """The maps for a motion at another rate than ``fps_model``; None at that rate."""
        if abs(motion.fps - fps_model) <= 1e-6:
            return None
        return cls(motion.num_frames, motion.fps, fps_model)

    @classmethod
    def _weights(cls, u: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(lo, hi, w): the frames around fractional frame numbers ``u`` of an ``n``-frame series and the weight
        of ``hi`` (0 where ``u`` is a whole frame or lies past the last one)."""
        lo = np.minimum(np.floor(u + cls.EPS).astype(np.int64), n - 1)
        hi = np.minimum(lo + 1, n - 1)
        w = np.clip(u - lo, 0.0, 1.0)
        w[(w < cls.EPS) | (hi == lo)] = 0.0
        return lo, hi, w

    def mask_to_model(self, mask: np.ndarray) -> np.ndarray:
        """(T_in, J) -> (T_model, J): given where the strictly nearest input frame is given (a tie between a
        given and a missing frame is missing)."""
        lo, hi, w = self.down
        w = w[:, None]
        return np.where(w < 0.5, mask[lo], np.where(w > 0.5, mask[hi], mask[lo] & mask[hi]))

    def to_model(self, positions: np.ndarray, mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The request on the model's frames: (T_model, J, 3) positions (zero where missing) and mask. A given
        model entry is the interpolation of the input frames around it where both are given, else the value of
        the nearest (given) one; missing input entries are never read."""
        lo, hi, w = self.down
        model_mask = self.mask_to_model(mask)
        a, b = np.where(mask[lo, :, None], positions[lo], 0.0), np.where(mask[hi, :, None], positions[hi], 0.0)
        both = (mask[lo] & mask[hi])[..., None]
        wa = w[:, None, None]
        nearest = np.where((w > 0.5)[:, None, None], b, a)
        out = np.where(both, (1.0 - wa) * a + wa * b, nearest)
        return np.where(model_mask[..., None], out, 0.0).astype(np.float32), model_mask

    def to_input(self, samples: np.ndarray) -> np.ndarray:
        """(K, T_model, J, 3) -> (K, T_in, J, 3), linear in time between model frames."""
        lo, hi, w = self.up
        wa = w[None, :, None, None].astype(np.float32)
        return (1.0 - wa) * samples[:, lo] + wa * samples[:, hi]

    def first_input_frame_after(self, model_frames: np.ndarray) -> np.ndarray:
        """For model frames f: the first input frame whose value depends on a model frame after f (its time is
        past f's)."""
        f = np.asarray(model_frames, np.float64)
        return (np.floor(f * self.fps_in / self.fps_model + self.EPS) + 1).astype(np.int64)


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
