"""The model's representation: joint positions <-> the (B, K, T) normalised series the network reads and writes.

A window of T frames becomes root-relative joint positions with the root's own channels replaced by its
trajectory (relative to an anchor frame's ground point, height kept), turned to a canonical heading, and
normalised per channel so that values sit inside (-1, 1), the range of the decoder's tanh outputs. The *base* is
the missing entries filled by interpolation in time (and never-given joints hung at their mean offsets), which the
residual decoder builds on. :func:`to_features` and :func:`from_features` are exact inverses given the anchor.

Everything here is inference code: datasets, synthesis, baselines and training import it, never the other way.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from motionsynth.geometry import across_vectors, heading_angles, rotate_windows
from motionsynth.skeleton import Skeleton, ancestors, topological_order


# --------------------------------------------------------------------------------------------- features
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


# ------------------------------------------------------------------- heading (its geometry: `geometry`)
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


# --------------------------------------------------------------------------------------------- base fill
def last_given_frame(mask: np.ndarray) -> np.ndarray:
    """(B, T, J) index of the last given frame <= t for each joint, -1 if none."""
    t = np.arange(mask.shape[1])[None, :, None]
    return np.maximum.accumulate(np.where(mask, t, -1), axis=1)


def next_given_frame(mask: np.ndarray) -> np.ndarray:
    """(B, T, J) index of the first given frame >= t for each joint, T if none."""
    T = mask.shape[1]
    t = np.arange(T)[None, :, None]
    return np.minimum.accumulate(np.where(mask, t, T)[:, ::-1], axis=1)[:, ::-1]


def gather_frames(x: np.ndarray, frames: np.ndarray) -> np.ndarray:
    """x[b, frames[b, t, j], j] for every (b, t, j): (B, T, J, 3); ``frames`` (1, T, J) serves every b. Out-of-range
    frames are clipped (callers mask)."""
    B, T, J = frames.shape
    idx = np.clip(frames, 0, x.shape[1] - 1)
    if B == 1 and len(x) > 1:
        return x[:, idx[0], np.arange(J)]
    rows = (np.arange(B)[:, None, None] * x.shape[1] + idx) * J + np.arange(J)  # flat indexing: no broadcast copies
    return np.ascontiguousarray(x).reshape(-1, x.shape[-1])[rows]


def interpolate_in_time(x: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """(B, T, J, 3) float64: each joint linearly interpolated in time between its given frames, the nearest given
    value held before the first and after the last. Entries of a joint given at no frame are meaningless (the
    caller fills them); given entries come out as they went in. ``mask`` is (B, T, J) bool, or (1, T, J) for
    every window."""
    xf = np.asarray(x, np.float64)
    T = mask.shape[1]
    t = np.arange(T)[None, :, None]
    a, b = last_given_frame(mask), next_given_frame(mask)
    both = (a >= 0) & (b < T)
    w = np.where(both & (b > a), (t - a) / np.maximum(b - a, 1), 0.0)[..., None]
    # Where one side is missing both ends are the other one (w is 0 there): one formula, no selection passes
    x_a = gather_frames(xf, np.where(a >= 0, a, b))
    x_b = gather_frames(xf, np.where(b < T, b, a))
    return x_a + w * (x_b - x_a)


def velocity_continuation(x: np.ndarray, mask: np.ndarray, damping: float) -> np.ndarray:
    """(B, T, J, 3) displacements that carry each joint on past its given frames at the velocity of its two
    last (first) given frames, damped by ``damping`` a frame: ``v (d + d^2 + ... + d^n)`` at n frames after its
    last given frame (before its first); 0 inside the given range and where the two edge frames are not both
    given. ``mask`` (B, T, J), or (1, T, J) for every window (the gains are then worked out once);
    0 <= damping < 1 (0: no continuation)."""
    B, T, J, _ = x.shape
    t = np.arange(T)[None, :, None]
    given = mask.any(axis=1)  # (M, J), M = B or 1
    first = mask.argmax(axis=1)  # (M, J)
    last = T - 1 - mask[:, ::-1].argmax(axis=1)
    m, j = np.meshgrid(np.arange(len(mask)), np.arange(J), indexing="ij")
    after_ok = given & (last >= 1) & mask[m, np.maximum(last - 1, 0), j]
    before_ok = given & (first <= T - 2) & mask[m, np.minimum(first + 1, T - 1), j]

    def at(frames: np.ndarray) -> np.ndarray:  # (M, J) frames -> (B, J, 3) positions
        return x[m, frames, j] if len(mask) == B else x[:, frames[0], np.arange(J)]

    v_after = np.where(after_ok[..., None], at(last) - at(np.maximum(last - 1, 0)), 0.0)  # (B, J, 3)
    v_before = np.where(before_ok[..., None], at(first) - at(np.minimum(first + 1, T - 1)), 0.0)
    n_after = np.maximum(t - last[:, None, :], 0)  # (M, T, J)
    n_before = np.maximum(first[:, None, :] - t, 0)
    gain = lambda n: damping * (1.0 - damping ** n) / (1.0 - damping) if damping else np.zeros(n.shape)
    return (gain(n_after)[..., None] * v_after[:, None] + gain(n_before)[..., None] * v_before[:, None]).astype(np.float32)


# --------------------------------------------------------------------------------------------- the representation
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
    # Past a joint's given frames the base moves on at its last velocity, damped by this factor a frame
    # (`velocity_continuation`: the root's own, then each joint's relative to the root); 0 (older checkpoints)
    # holds the last pose.
    velocity_damping: float = 0.0

    @classmethod
    def fit(cls, windows: np.ndarray, skeleton: Skeleton, root: int, canonical_heading: bool = True,
            attached_limbs: bool = False, velocity_damping: float = 0.0) -> "Representation":
        """Fit the normalisation on (N, T, J, 3) training windows (turned to the canonical heading first)."""
        facing = tuple(facing_pairs(skeleton, root)) if canonical_heading else ()
        parents = tuple(int(p) for p in skeleton.parents) if attached_limbs else ()
        rep = cls(Normalizer(np.zeros((skeleton.num_joints, 3), np.float32), np.ones((skeleton.num_joints, 3), np.float32)),
                  root, facing, parents, float(velocity_damping))
        full = np.ones(windows.shape[:3], bool)
        rep.normalizer = Normalizer.fit(rep.canonical(windows, full)[0], root)
        return rep

    def canonical(self, positions: np.ndarray, mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(B, T, J, 3) positions turned to the canonical heading, and the (B,) angles; the heading and the pivot
        (the anchor's ground point) are read from the given entries. :meth:`decode` turns back."""
        angles = heading_angles(positions, mask, self.root, self.facing) if self.facing else np.zeros(len(positions), np.float32)
        if not angles.any():
            return positions, angles
        pivots = self._anchor_points(positions, mask)
        return rotate_windows(positions, angles, pivots), angles

    def anchors(self, mask: np.ndarray) -> np.ndarray:
        """(B,) the frame whose root position anchors each window's trajectory: the first frame where the root is
        given, else 0."""
        given = mask[..., self.root]
        return np.where(given.any(axis=1), given.argmax(axis=1), 0)

    def _anchor_points(self, positions: np.ndarray, mask: np.ndarray) -> np.ndarray:
        """(B, 3) the anchor frames' ground points (`ground_origin`) of (B, T, J, 3) positions, read from given
        entries only (the root's column is all it needs)."""
        r = slice(self.root, self.root + 1)
        return ground_origin(np.where(mask[..., r, None], positions[..., r, :], 0.0), 0, self.anchors(mask))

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
        positions = np.asarray(positions, np.float32)
        mask = np.asarray(mask, bool)
        B, T, J, _ = positions.shape
        positions = self.canonical(positions, mask)[0]
        anchors = self.anchors(mask)
        has_any = mask.any(axis=(1, 2))
        filled = np.where(mask[..., None], positions, 0.0).astype(np.float32)
        # The K samples of a request share their mask: its frame indices are then worked out once
        shared = B > 1 and bool((mask == mask[:1]).all())
        one = mask[:1] if shared else mask  # the mask that every row's index work is done on
        if shared and has_any[0]:
            filled = interpolate_in_time(filled, one).astype(np.float32)
        elif has_any.any():
            filled[has_any] = interpolate_in_time(filled[has_any], mask[has_any])
        if has_any.any():
            r = slice(self.root, self.root + 1)
            if self.velocity_damping:
                filled[:, :, r] += velocity_continuation(filled[:, :, r], one[:, :, r], self.velocity_damping)
            self._extrapolate_with_the_root(filled, one)
            if self.velocity_damping:
                moving = np.ones(J, bool)
                moving[self.root] = False
                relative = filled - filled[:, :, r]
                filled[:, :, moving] += velocity_continuation(relative, one, self.velocity_damping)[:, :, moving]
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
        in some frames travels on with the body where the root is known longer (a limb repaired window by
        window would otherwise stay where it was last seen while the body walks away)."""
        B, T, J, _ = filled.shape
        t = np.arange(T)[None, :, None]
        first = mask.argmax(axis=1)[:, None, :]  # (B, 1, J), or (1, 1, J) for a mask shared by every window
        last = (T - 1 - mask[:, ::-1].argmax(axis=1))[:, None, :]
        outside = ((t < first) | (t > last)) & mask.any(axis=1)[:, None, :]
        outside[..., self.root] = False
        if not outside.any():
            return
        edge = np.where(t < first, first, last)  # (B, T, J): the given frame whose offset is held
        if len(mask) == 1 < B:  # one mask for every row: only the entries outside are touched
            tt, jj = np.nonzero(outside[0])
            e, root = edge[0, tt, jj], self.root
            filled[:, tt, jj] = filled[:, tt, root] + (filled[:, e, jj] - filled[:, e, root])
            return
        at_edge = gather_frames(filled, edge) - gather_frames(filled[:, :, [self.root] * J], edge)
        root = filled[:, :, self.root : self.root + 1]  # (B, T, 1, 3)
        filled[:] = np.where(outside[..., None], root + at_edge, filled)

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
            rows = never.any(axis=1) & known.any(axis=1)
            if rows.any():  # each frame takes the heading of the nearest frame that has one (the earlier on ties)
                seen = known[rows][..., None]
                before, after = last_given_frame(seen)[..., 0], next_given_frame(seen)[..., 0]
                t = np.arange(T)[None]
                nearest = np.where((before >= 0) & ((after >= T) | (t - before <= after - t)), before, after)
                heading = np.take_along_axis(across[rows], nearest[..., None], axis=1)
                phi[rows] = np.arctan2(heading[..., 2], heading[..., 0])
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
        origin = self._anchor_points(positions, mask)
        out = from_features(feats, self.root, origin)
        if self.facing:
            angles = heading_angles(positions, mask, self.root, self.facing)
            if angles.any():
                out = rotate_windows(out, -angles, origin)
        return np.where(mask[..., None], positions, out).astype(np.float32, copy=False)

    def to_dict(self) -> dict:
        return {"normalizer": self.normalizer.to_dict(), "trajectory_joint": self.root,
                "facing": [list(p) for p in self.facing], "parents": list(self.parents),
                "velocity_damping": self.velocity_damping}

    @classmethod
    def from_dict(cls, d: dict) -> "Representation":
        return cls(Normalizer.from_dict(d["normalizer"]), int(d["trajectory_joint"]),
                   tuple(tuple(int(j) for j in p) for p in d.get("facing", ())),
                   tuple(int(p) for p in d.get("parents", ())), float(d.get("velocity_damping", 0.0)))
