"""Training and test data: which clips, at which frame rate, cut into windows, in the model's representation.

The model sees a window of T frames as root-relative joint positions with the root's own channels replaced by
its trajectory (relative to an anchor frame, height kept), normalised per channel so that values sit inside
(-1, 1), the range of the decoder's tanh outputs. :func:`to_features` and :func:`from_features` are exact
inverses given the anchor.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

from motionsynth.motion import Motion
from motionsynth.paths import DataRootError, dataset_dir
from motionsynth.skeleton import Skeleton, ancestors, topological_order

#: Frame rate each named dataset is used at by the model: CMU takes every 2nd frame of its 120 Hz files as the
#: published loaders do; Bandai-Namco is used at its native 30 fps; Human3.6M at 50 Hz / 5 = 10 Hz as the paper.
DATASET_FPS = {"cmu": 60.0, "bandai": 30.0, "h36m": 10.0}
#: Published Human3.6M split of the prediction benchmarks (Martinez et al.): S5 is the test subject.
H36M_TRAIN_SUBJECTS = ("S1", "S6", "S7", "S8", "S9", "S11")
H36M_TEST_SUBJECTS = ("S5",)
#: Fixed Bandai-Namco split: clips 001-006 of every (content, style) pair train, 007-008 test.
BANDAI_TEST_IDS = (7, 8)


class DatasetError(ValueError):
    """A dataset name, split or folder is not usable."""


# --------------------------------------------------------------------------------------------- clip loading
def dataset_name(spec: str) -> str:
    """``cmu``, ``bandai``, ``h36m``, ``bvh:DIR`` or ``npz:DIR`` -> the short name used for rates and records."""
    return spec.split(":", 1)[0]


def load_clips(spec: str, split: str = "train", data_root: str | Path | None = None) -> list[Motion]:
    """Every clip of a dataset split, read into canonical motions at the file's own frame rate.

    Args:
        spec: ``cmu`` | ``bandai`` | ``h36m`` (folders of the data root) or ``bvh:DIR`` | ``npz:DIR`` (a user's
            own folder; files whose name contains ``test`` form the test split, or a ``test/`` sub-folder).
        split: ``train`` or ``test``.
        data_root: the folder holding ``cmu_mocap/``, ``bandai_namco_2/``, ``h36m/`` (default $MOTIONSYNTH_DATA).
    """
    if split not in ("train", "test"):
        raise DatasetError(f"split must be 'train' or 'test', got {split!r}")
    kind, _, folder = spec.partition(":")
    if kind == "cmu":
        from motionsynth.formats.expmap import read_cmu_expmap

        files = sorted((dataset_dir("cmu_mocap", data_root) / split).glob("*/*.txt"))
        if not files:
            raise DataRootError(f"no CMU-Mocap files under {dataset_dir('cmu_mocap', data_root) / split}")
        clips = [read_cmu_expmap(f)[1:] for f in files]  # frame 0 of every file is a rest (T) pose
        for clip in clips:  # walking_extra holds more walking: one action label, the folder kept as "subset"
            if clip.labels.get("action") == "walking_extra":
                clip.labels.update(action="walking", subset="walking_extra")
        return clips
    if kind == "bandai":
        from motionsynth.formats.bvh import read_bvh

        files = sorted((dataset_dir("bandai_namco_2", data_root) / "data").glob("*.bvh"))
        if not files:
            raise DataRootError(f"no BVH files under {dataset_dir('bandai_namco_2', data_root) / 'data'}")
        keep = [f for f in files if (_clip_id(f) in BANDAI_TEST_IDS) == (split == "test")]
        return [read_bvh(f) for f in keep]
    if kind == "h36m":
        from motionsynth.formats.h36m import read_h36m_dir

        subjects = H36M_TRAIN_SUBJECTS if split == "train" else H36M_TEST_SUBJECTS
        return read_h36m_dir(dataset_dir("h36m", data_root), subjects=subjects)
    if kind in ("bvh", "npz"):
        if not folder:
            raise DatasetError(f"{kind}: needs a folder, e.g. --data {kind}:/path/to/clips")
        from motionsynth.formats import load_directory

        report = load_directory(Path(folder).expanduser())
        if report.skipped:
            for path, why in report.skipped:
                print(f"skipped {path}: {why}")
        motions = [m for m in report.motions if _is_test_file(m.source) == (split == "test")]
        if not motions:
            raise DatasetError(f"{spec}: no {split} clips (test clips have 'test' in their path)")
        return motions
    raise DatasetError(f"unknown dataset {spec!r}: use cmu, bandai, h36m, bvh:DIR or npz:DIR")


def _clip_id(path: Path) -> int:
    m = re.search(r"_(\d+)$", path.stem)
    if not m:
        raise DatasetError(f"{path}: Bandai-Namco file names end in _NNN (the clip id)")
    return int(m.group(1))


def _is_test_file(source: str | None) -> bool:
    return bool(source) and "test" in Path(source).as_posix().lower()


# --------------------------------------------------------------------------------------------- representation
def anchor_frame(mask: np.ndarray, root: int) -> int:
    """The frame whose root position anchors the trajectory: the first frame where the root is given, else 0."""
    given = np.flatnonzero(mask[:, root])
    return int(given[0]) if len(given) else 0


def to_features(positions: np.ndarray, root: int, anchor: int | np.ndarray) -> np.ndarray:
    """Model features from joint positions.

    Args:
        positions: (..., T, J, 3) metres.
        root: root joint index.
        anchor: frame (or (...,) frames) whose root x/z become the trajectory's origin.
    Returns:
        (..., T, J, 3): joints relative to the root, except the root's own entry, which holds the root position
        relative to the anchor's ground point (x, z shifted; height y kept).
    """
    positions = np.asarray(positions, dtype=np.float32)
    feats = positions - positions[..., root : root + 1, :]
    origin = ground_origin(positions, root, anchor)
    feats[..., root, :] = positions[..., root, :] - origin[..., None, :]
    return feats


def ground_origin(positions: np.ndarray, root: int, anchor: int | np.ndarray) -> np.ndarray:
    """(..., 3) the root's ground point (x, 0, z) at the anchor frame(s) of (..., T, J, 3) positions."""
    traj = np.asarray(positions)[..., :, root, :]
    index = np.broadcast_to(np.asarray(anchor, np.int64), traj.shape[:-2])[..., None, None]
    origin = np.take_along_axis(traj, index, axis=-2)[..., 0, :].copy()
    origin[..., 1] = 0.0
    return origin


def from_features(features: np.ndarray, root: int, origin: np.ndarray | None = None) -> np.ndarray:
    """Joint positions (..., T, J, 3) from features; ``origin`` (..., 3) is the anchor's ground point (x, 0, z)."""
    features = np.asarray(features, dtype=np.float32)
    root_pos = features[..., root : root + 1, :]
    if origin is not None:
        root_pos = root_pos + np.asarray(origin, np.float32)[..., None, None, :]
    out = features + root_pos
    out[..., root : root + 1, :] = root_pos
    return out


@dataclass
class Normalizer:
    """Per-channel affine normalisation ``(x - mean) / scale`` of (J, 3) features, fitted on training windows."""

    mean: np.ndarray  # (J, 3)
    scale: np.ndarray  # (J, 3)

    def normalize(self, feats: np.ndarray) -> np.ndarray:
        return ((feats - self.mean) / self.scale).astype(np.float32)

    def denormalize(self, x: np.ndarray) -> np.ndarray:
        return (x * self.scale + self.mean).astype(np.float32)

    @classmethod
    def fit(cls, windows: np.ndarray, root: int, margin: float = 1.25) -> "Normalizer":
        """Fit on (N, T, J, 3) position windows anchored at their first frame.

        The scale is the largest deviation from the mean seen in training times ``margin``, so training data maps
        inside (-1/margin, 1/margin) and test data has headroom before the tanh saturates.
        """
        feats = to_features(windows, root, 0).reshape(-1, windows.shape[-2], 3)
        mean = feats.mean(axis=0)
        scale = np.abs(feats - mean).max(axis=0) * margin
        # Joints that never move relative to the root (zero-offset duplicates) get a floor of 5 cm, so a small
        # error there (the base at a frame whose root is missing) stays a small number.
        scale = np.maximum(scale, 0.05)
        return cls(mean.astype(np.float32), scale.astype(np.float32))

    def to_dict(self) -> dict:
        return {"mean": self.mean.round(6).tolist(), "scale": self.scale.round(6).tolist()}

    @classmethod
    def from_dict(cls, d: dict) -> "Normalizer":
        return cls(np.asarray(d["mean"], np.float32), np.asarray(d["scale"], np.float32))


# --------------------------------------------------------------------------------------------- windows
class WindowDataset:
    """Clips resampled to one frame rate, from which fixed-length windows are drawn.

    Random windows (training) pick a clip with probability proportional to its number of windows, a random
    start, and a random rotation about the vertical axis (global orientation is part of the representation, so
    the model should see every heading). Clips shorter than the window are skipped and reported.
    """

    def __init__(self, clips: Sequence[Motion], fps: float, window: int, labels: dict[str, list[str]] | None = None,
                 root: int | None = None):
        if not clips:
            raise DatasetError("no clips to build windows from")
        self.fps, self.window = float(fps), int(window)
        self.skeleton: Skeleton = clips[0].skeleton
        self.root = trajectory_joint(clips) if root is None else root
        resampled, self.skipped = [], []
        for clip in clips:
            if not clip.skeleton.same_structure(self.skeleton):
                raise DatasetError(f"{clip.source}: skeleton {clip.skeleton.name!r} differs from "
                                   f"{self.skeleton.name!r} of the first clip")
            r = clip.resample(fps) if abs(clip.fps - fps) > 1e-6 else clip
            (resampled if r.num_frames >= window else self.skipped).append(r)
        if not resampled:
            raise DatasetError(f"every clip is shorter than the window of {window} frames at {fps:g} fps")
        self.clips = resampled
        self.labels = labels if labels is not None else collect_labels(self.clips)
        self._counts = np.array([c.num_frames - window + 1 for c in self.clips])
        self._p = self._counts / self._counts.sum()

    def __len__(self) -> int:
        return len(self.clips)

    @property
    def num_windows(self) -> int:
        return int(self._counts.sum())

    def label_indices(self, clip: Motion) -> dict[str, int]:
        """Label name -> index (``-1`` when the clip lacks a label or it is unknown to the dataset)."""
        return {k: (names.index(clip.labels[k]) if clip.labels.get(k) in names else -1)
                for k, names in self.labels.items()}

    def sample(self, batch: int, rng: np.random.Generator, rotate: bool = True) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        """(B, T, J, 3) random windows and their label indices {"action": (B,), "style": (B,)}."""
        clip_idx = rng.choice(len(self.clips), size=batch, p=self._p)
        starts = (rng.random(batch) * self._counts[clip_idx]).astype(np.int64)
        yaw = rng.uniform(-np.pi, np.pi, size=batch) if rotate else np.zeros(batch)
        out = np.empty((batch, self.window, self.skeleton.num_joints, 3), np.float32)
        labels = {k: np.empty(batch, np.int64) for k in self.labels}
        for b, (c, s) in enumerate(zip(clip_idx, starts)):
            out[b] = rotate_about_y(self.clips[c].positions[s : s + self.window], yaw[b], self.root)
            for k, v in self.label_indices(self.clips[c]).items():
                labels[k][b] = v
        return out, labels

    def sliding_windows(self, stride: int) -> tuple[np.ndarray, list[tuple[int, int]]]:
        """Every window at the given stride: (N, T, J, 3) and the (clip index, start frame) of each."""
        wins, where = [], []
        for ci, clip in enumerate(self.clips):
            for s in range(0, clip.num_frames - self.window + 1, stride):
                wins.append(clip.positions[s : s + self.window])
                where.append((ci, s))
        return np.stack(wins), where


def trajectory_joint(clips: Sequence[Motion]) -> int:
    """The joint whose path is the character's trajectory: the skeleton's root, unless the root never moves
    (BVH files such as Bandai-Namco's keep a static ``joint_Root`` above the hips), then its only child."""
    skeleton = clips[0].skeleton
    root = skeleton.root
    still = all(np.ptp(c.positions[:, root], axis=0).max() < 1e-6 for c in clips)
    children = skeleton.children(root)
    return children[0] if still and len(children) == 1 else root


def rotate_about_y(positions: np.ndarray, angle: float, root: int) -> np.ndarray:
    """Rotate (T, J, 3) positions about the vertical axis through the first frame's root."""
    c, s = np.cos(angle), np.sin(angle)
    rot = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]], np.float32)
    pivot = positions[0, root].copy()
    pivot[1] = 0.0
    return ((positions - pivot) @ rot.T + pivot).astype(np.float32)


def collect_labels(clips: Sequence[Motion]) -> dict[str, list[str]]:
    """Sorted label names per label kind (``action``, ``style``) over clips."""
    kinds: dict[str, set[str]] = {}
    for c in clips:
        for k, v in c.labels.items():
            if k in ("action", "style"):
                kinds.setdefault(k, set()).add(v)
    return {k: sorted(v) for k, v in sorted(kinds.items())}


def facing_pairs(skeleton: Skeleton, root: int) -> list[tuple[int, int]]:
    """(left, right) joints across the body (the hips, then the shoulders) whose horizontal difference gives the
    heading: in each leg and arm the joint nearest the root in the hierarchy that sits at least 2 cm to the side
    of it in the rest pose (zero-offset duplicates are skipped)."""
    rest = skeleton.rest_positions()
    order = {j: i for i, j in enumerate(skeleton.topological_order())}

    def top(part: str) -> int | None:
        away = [j for j in skeleton.part(part) if np.linalg.norm((rest[j] - rest[root])[[0, 2]]) > 0.02]
        return min(away, key=order.__getitem__) if away else None

    pairs = [(top(f"left_{limb}"), top(f"right_{limb}")) for limb in ("leg", "arm")]
    return [(a, b) for a, b in pairs if a is not None and b is not None]


def across_vectors(positions: np.ndarray, mask: np.ndarray, pairs: Sequence[tuple[int, int]]
                   ) -> tuple[np.ndarray, np.ndarray]:
    """(B, T, 3) sum over ``pairs`` given at each frame of left minus right, and the (B, T) frames where its
    horizontal part is long enough to give a heading. Missing entries are never read (they may be NaN)."""
    across = np.zeros(positions.shape[:2] + (3,), np.float32)
    for left, right in pairs:
        both = (mask[..., left] & mask[..., right])[..., None]
        across += np.where(both, positions[..., left, :] - positions[..., right, :], 0.0)
    return across, np.hypot(across[..., 0], across[..., 2]) > 1e-6


def heading_angles(positions: np.ndarray, mask: np.ndarray, root: int, pairs: Sequence[tuple[int, int]]) -> np.ndarray:
    """(B,) yaw of each window: the angle of the horizontal left-minus-right vector of ``pairs`` at the first
    frame where the root and at least one pair are given (0 where there is none). Rotating by it with
    :func:`rotate_about_y` turns that vector to +x."""
    across, known = across_vectors(positions, mask, pairs)
    usable = known & mask[..., root]
    first = across[np.arange(len(across)), usable.argmax(axis=1)]
    return np.where(usable.any(axis=1), np.arctan2(first[:, 2], first[:, 0]), 0.0).astype(np.float32)


def rotate_windows(positions: np.ndarray, angles: np.ndarray, pivots: np.ndarray) -> np.ndarray:
    """Rotate (B, T, J, 3) positions about the vertical axes through (B, 3) ground pivots by (B,) angles (the
    convention of :func:`rotate_about_y`)."""
    c, s = np.cos(angles), np.sin(angles)
    rot = np.zeros((len(angles), 3, 3), np.float32)
    rot[:, 0, 0], rot[:, 0, 2], rot[:, 1, 1], rot[:, 2, 0], rot[:, 2, 2] = c, s, 1.0, -s, c
    p = pivots[:, None, None, :]
    return (np.einsum("btjc,bdc->btjd", positions - p, rot) + p).astype(np.float32)


@dataclass
class Representation:
    """Positions <-> the model's (B, K, T) normalised series, for one skeleton and dataset.

    ``encode`` also returns the *base*: the missing entries filled by linear interpolation in time of the given
    ones (the normalised mean offset for a joint given at no frame), which residual models build on, and the *model
    mask*: a joint's root-relative feature is only known where the root is given too, so at frames whose root is
    missing every joint is left to the model (its given position still reaches the model through the base, and
    comes back unchanged in :meth:`decode`).
    """

    normalizer: Normalizer
    root: int  # trajectory joint
    # (left, right) joints of `facing_pairs`: when given, each window is turned about the vertical so that the
    # body faces the same way at the first frame where the root and a pair are given (`heading_angles`), and the
    # model never has to learn every heading. Empty (as in checkpoints written before it existed) keeps windows
    # in their own heading.
    facing: tuple[tuple[int, int], ...] = ()
    # The skeleton's parent of each joint: a joint given at no frame starts from its mean offset to its parent
    # (`_place_never_given`). Empty (older checkpoints): from its mean offset to the root.
    parents: tuple[int, ...] = ()

    @classmethod
    def fit(cls, windows: np.ndarray, skeleton: Skeleton, root: int, canonical_heading: bool = True,
            attached_limbs: bool = False) -> "Representation":
        """Fit the normalisation on (N, T, J, 3) training windows (turned to the canonical heading first)."""
        facing = tuple(facing_pairs(skeleton, root)) if canonical_heading else ()
        parents = tuple(int(p) for p in skeleton.parents) if attached_limbs else ()
        rep = cls(Normalizer(np.zeros((skeleton.num_joints, 3), np.float32), np.ones((skeleton.num_joints, 3), np.float32)),
                  root, facing, parents)
        full = np.ones(windows.shape[:3], bool)
        rep.normalizer = Normalizer.fit(rep.canonical(windows, full)[0], root)
        return rep

    def canonical(self, positions: np.ndarray, mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(B, T, J, 3) positions turned to the canonical heading, and the (B,) angles; the heading and the pivot
        (the anchor's ground point) are read from the given entries. :meth:`decode` turns back."""
        angles = heading_angles(positions, mask, self.root, self.facing) if self.facing else np.zeros(len(positions), np.float32)
        if not angles.any():
            return positions, angles
        pivots = ground_origin(np.where(mask[..., None], positions, 0.0), self.root, self.anchors(mask))
        return rotate_windows(positions, angles, pivots), angles

    def anchors(self, mask: np.ndarray) -> np.ndarray:
        return np.array([anchor_frame(m, self.root) for m in mask])

    def model_mask(self, mask: np.ndarray) -> np.ndarray:
        """(B, T, J) position mask -> the mask of known features (joint and root given)."""
        return mask & mask[..., self.root : self.root + 1]

    def encode(self, positions: np.ndarray, mask: np.ndarray, keep_missing: bool = False
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(B, T, J, 3) positions and (B, T, J) mask -> series and base, both (B, K, T) float32, and the
        (B, T, J) model mask.

        ``keep_missing`` (training) encodes the missing entries too (the posterior needs them); otherwise they are
        never read, so they may hold anything, NaN included.
        """
        from motionsynth.baselines import linear_interpolation

        positions = np.asarray(positions, np.float32)
        mask = np.asarray(mask, bool)
        B, T, J, _ = positions.shape
        positions = self.canonical(positions, mask)[0]
        anchors = self.anchors(mask)
        has_any = mask.any(axis=(1, 2))
        filled = np.where(mask[..., None], positions, 0.0).astype(np.float32)
        if has_any.any():
            filled[has_any] = linear_interpolation(filled[has_any], mask[has_any]).astype(np.float32)
            self._extrapolate_with_the_root(filled, mask)
        # Clipped to the range the tanh outputs can reach back from: a base far outside it is a bad guess anyway.
        base = np.clip(self.normalizer.normalize(to_features(filled, self.root, anchors)), -1.5, 1.5)
        # A joint with no known feature in the window (given at no frame where the root is given too: limb
        # repair, generation, a missing root) starts from its mean offset (to its parent with `parents`, else to
        # the root), turned with the body (`_place_never_given`): a pose the decoder's bounded residual can move
        # from. Its given positions still come back unchanged in `decode`.
        model_mask = self.model_mask(mask)
        never = ~model_mask.any(axis=1)  # (B, J)
        base[np.broadcast_to(never[:, None, :], base.shape[:3])] = 0.0
        if self.facing or self.parents:
            self._place_never_given(base, positions, mask, never)
        source = positions if keep_missing else filled
        series = self.normalizer.normalize(to_features(source, self.root, anchors))
        flat = lambda a: np.ascontiguousarray(a.reshape(B, T, J * 3).transpose(0, 2, 1))
        return flat(series), flat(base), model_mask

    def _extrapolate_with_the_root(self, filled: np.ndarray, mask: np.ndarray) -> None:
        """In place on (B, T, J, 3) interpolated positions: before a joint's first given frame and after its
        last, hold its offset to the (interpolated) root rather than its position, so that a joint known only
        in some frames travels on with the body where the root is known longer. Without this a limb that is
        missing after the frames a window is conditioned on (a long limb repair, window by window) stays where
        it was last seen while the body walks away (measured: the repaired arm of a 2 s soccer clip 2 m from
        the body at its end). Added after the shipped models were trained: they never saw these bases in
        training, and score better with them (CMU random 50 %: 5.9 mm against 6.6 in the training log)."""
        B, T, J, _ = filled.shape
        t = np.arange(T)[None, :, None]
        first = mask.argmax(axis=1)[:, None, :]  # (B, 1, J)
        last = (T - 1 - mask[:, ::-1].argmax(axis=1))[:, None, :]
        outside = ((t < first) | (t > last)) & mask.any(axis=1)[:, None, :]
        outside[..., self.root] = False
        if not outside.any():
            return
        edge = np.where(t < first, first, last)[..., None]  # (B, T, J, 1): the given frame whose offset is held
        root = filled[:, :, self.root : self.root + 1]  # (B, T, 1, 3)
        at_edge = np.take_along_axis(filled, edge, axis=1) - np.take_along_axis(root, edge, axis=1)
        filled[outside] = (root + at_edge)[outside]

    def _place_never_given(self, base: np.ndarray, positions: np.ndarray, mask: np.ndarray, never: np.ndarray) -> None:
        """In place on the (B, T, J, 3) normalised base: each never-given joint at its mean offset from its parent,
        turned frame by frame with the heading of the given hips or shoulders (held from the nearest frame that
        has one), so that a missing limb follows a body that turns during the window. With ``parents`` the offsets
        chain down from the nearest known ancestor, so a missing arm hangs from the given shoulder of a body that
        bends; without them (older checkpoints) every offset is taken from the root. ``positions`` are canonical."""
        mean, scale = self.normalizer.mean, self.normalizer.scale
        B, T, J, _ = base.shape
        phi = np.zeros((B, T), np.float32)  # 0 at the canonical heading
        if self.facing:
            across, known = across_vectors(positions, mask, self._turn_pairs())
            frames = np.arange(T)
            for b in np.flatnonzero(never.any(axis=1) & known.any(axis=1)):
                seen = np.flatnonzero(known[b])
                nearest = seen[np.abs(frames[:, None] - seen[None]).argmin(axis=1)]
                phi[b] = np.arctan2(across[b, nearest, 2], across[b, nearest, 0])
        c, s_ = np.cos(phi)[..., None], np.sin(phi)[..., None]  # (B, T, 1)
        feats = base * scale + mean  # root-relative offsets (the root's own channel holds the trajectory)
        parents = self.parents or tuple(-1 if j == self.root else self.root for j in range(J))
        for j in topological_order(parents):
            p = parents[j]
            sel = never[:, j]
            if j == self.root or p < 0 or not sel.any():
                continue
            offset = mean[j] - (mean[p] if p != self.root else 0.0)
            turned = np.stack([c * offset[0] - s_ * offset[2], np.broadcast_to(offset[1], c.shape),
                               s_ * offset[0] + c * offset[2]], axis=-1)[:, :, 0]  # (B, T, 3)
            start = feats[:, :, p] if p != self.root else 0.0
            feats[sel, :, j] = (start + turned)[sel]
        placed = np.clip((feats - mean) / scale, -1.5, 1.5)
        base[:] = np.where(never[:, None, :, None], placed, base)

    def _turn_pairs(self) -> list[tuple[int, int]]:
        """The facing pairs, and with ``parents`` each pair's halves too: (left, c) and (c, right), c the two
        joints' nearest common ancestor. The heading that turns a missing limb is then also read where one
        joint of every pair is missing (a missing left arm and right leg: the left hip and the pelvis)."""
        pairs = list(self.facing)
        if not self.parents:
            return pairs
        for left, right in self.facing:
            up = ancestors(self.parents, right)
            common = next(j for j in ancestors(self.parents, left) if j in up)
            pairs += [(left, common), (common, right)]
        return pairs

    def decode(self, series: np.ndarray, positions: np.ndarray, mask: np.ndarray) -> np.ndarray:
        """(B, K, T) series -> (B, T, J, 3) positions, the anchor's ground point taken from the given positions,
        given entries copied back exactly."""
        B, K, T = series.shape
        positions = np.asarray(positions, np.float32)
        feats = self.normalizer.denormalize(np.asarray(series).transpose(0, 2, 1).reshape(B, T, K // 3, 3))
        origin = ground_origin(np.where(mask[..., None], positions, 0.0), self.root, self.anchors(mask))
        out = from_features(feats, self.root, origin)
        if self.facing:
            angles = heading_angles(positions, mask, self.root, self.facing)
            if angles.any():
                out = rotate_windows(out, -angles, origin)
        return np.where(mask[..., None], positions, out).astype(np.float32)

    def to_dict(self) -> dict:
        return {"normalizer": self.normalizer.to_dict(), "trajectory_joint": self.root,
                "facing": [list(p) for p in self.facing], "parents": list(self.parents)}

    @classmethod
    def from_dict(cls, d: dict) -> "Representation":
        return cls(Normalizer.from_dict(d["normalizer"]), int(d["trajectory_joint"]),
                   tuple(tuple(int(j) for j in p) for p in d.get("facing", ())),
                   tuple(int(p) for p in d.get("parents", ())))
