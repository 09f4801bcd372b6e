"""BVH fitting: the layout a motion is written on (`OutJoint`: the hierarchy it was read with, or one JOINT per
skeleton joint), the joint rotations fitted to its positions (Kabsch and swing, `motionsynth.geometry`), their
channel values, and how far the file's forward kinematics lands from the positions (`fit_residual`)."""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from typing import Sequence

import numpy as np
from scipy.spatial.transform import Rotation

from motionsynth.formats.bvh_read import BVHHierarchy, BVHJoint, local_transforms, world_transforms
from motionsynth.geometry import kabsch, swing
from motionsynth.motion import Motion
from motionsynth.skeleton import Skeleton, children_of


# ============================================================================================== the layout
@dataclass
class OutJoint:
    """One ROOT, JOINT or End Site of the file to write, and how its channels are filled."""

    name: str
    parent: int  # index into the layout
    skel: int | None  # skeleton joint it writes, None for a zero End Site or a static root
    channels: tuple[str, ...]
    rest: np.ndarray  # (3,) rest offset, metres, Y up
    end_site: bool = False
    fixed: tuple[np.ndarray, np.ndarray] | None = None  # constant (position, rotation) of a static root
    free: bool = False  # its bone stretches or it is the root: its translation is written, not fitted
    observed: bool = False  # its position channels carry where it is (else its rest offset)

    @property
    def has_position(self) -> bool:
        return any(c.endswith("position") for c in self.channels)


def stretching_joints(motion: Motion, lengths: np.ndarray) -> np.ndarray:
    """(J,) True for joints whose bone length varies by more than half its median (or 5 cm): not bones."""
    all_lengths = motion.skeleton.bone_lengths(motion.positions.astype(np.float64))
    stretch = all_lengths.max(axis=0) - all_lengths.min(axis=0)
    return stretch > np.maximum(0.05, 0.5 * lengths)


def fit_residual(layout: list["OutJoint"], table: np.ndarray, scale: float, precision: int, pos: np.ndarray,
              skeleton: Skeleton) -> tuple[float, float, str, int, float]:
    """(max, mean, worst joint, worst frame, bone mismatch) of the written file against ``pos`` (T, J, 3), in
    the file's axes: forward kinematics of the values as written (rounded to ``precision``)."""
    joints = [BVHJoint(j.name, j.parent, tuple(np.round(j.rest / scale, precision)), j.channels, j.end_site)
              for j in layout]
    local_t, local_r = local_transforms(joints, np.round(table, precision))
    world, _ = world_transforms(joints, local_t, local_r)
    where = {j.skel: k for k, j in enumerate(layout) if j.skel is not None}
    skel, ks = list(where), list(where.values())
    err = np.linalg.norm(world[:, ks] * scale - pos[:, skel], axis=-1)  # (T, n)
    t, i = np.unravel_index(int(np.argmax(err)), err.shape)
    # the file's rest bones against the motion's bones, where the file holds the bone rigid (its OFFSET)
    moving = skeleton.bone_lengths(pos)
    mismatch = 0.0
    for s, k in where.items():
        p = layout[k].parent
        hangs = p >= 0 and layout[p].skel is not None and layout[p].skel == skeleton.parents[s]
        if hangs and not layout[k].observed:
            mismatch = max(mismatch, float(np.abs(moving[:, s] - np.linalg.norm(layout[k].rest)).max()))
    return float(err.max()), float(err.mean()), skeleton.joint_names[skel[i]], int(t), mismatch


def rest_offset(direction: np.ndarray, length: float, fallback: np.ndarray) -> np.ndarray:
    """A rest offset along ``direction`` (else along frame 0's bone) with the given length."""
    if length < 1e-9:
        return np.zeros(3)
    d = np.asarray(direction, np.float64)
    if np.linalg.norm(d) < 1e-9:
        d = fallback
    n = np.linalg.norm(d)
    return d / n * length if n > 1e-9 else np.array([0.0, length, 0.0])


def default_layout(skeleton: Skeleton, order: str, free: np.ndarray) -> list[OutJoint]:
    """One JOINT per skeleton joint (parents first); a zero End Site under every leaf; position channels on the
    root and on the joints ``free`` marks."""
    rot = tuple(f"{a}rotation" for a in order)
    position = ("Xposition", "Yposition", "Zposition")
    out: list[OutJoint] = []
    where: dict[int, int] = {}
    children = children_of(skeleton.parents)
    for j in _preorder(skeleton):
        p = skeleton.parents[j]
        chans = position + rot if free[j] or p < 0 else rot
        rest = np.zeros(3) if p < 0 else skeleton.offsets[j].astype(np.float64)
        where[j] = len(out)
        out.append(OutJoint(skeleton.joint_names[j], where[p] if p >= 0 else -1, j, chans, rest,
                             free=bool(free[j]) or p < 0))
        if not children[j]:
            out.append(OutJoint(f"{skeleton.joint_names[j]}_end", where[j], None, (), np.zeros(3), True))
    return out


def _preorder(skeleton: Skeleton) -> list[int]:
    """Depth-first order, children in index order: the order BVH nests joints in."""
    children = children_of(skeleton.parents)
    order, stack = [], [skeleton.root]
    while stack:
        j = stack.pop()
        order.append(j)
        stack.extend(reversed(children[j]))
    return order


def layout_from_hierarchy(h: BVHHierarchy, order: str | None, forced: np.ndarray) -> list[OutJoint]:
    """The hierarchy's joints, channels and End Sites, with rest offsets in metres in the file's axes; position
    channels added to the skeleton joints ``forced`` marks that have none."""
    skel_of = {hi: k for k, hi in enumerate(h.skeleton_joints)}
    position = ("Xposition", "Yposition", "Zposition")
    out: list[OutJoint] = []
    for hi, joint in enumerate(h.joints):
        chans = joint.channels
        if order is not None and joint.rotation_order:
            if len(joint.rotation_order) != 3:
                raise ValueError(f"joint {joint.name!r} has {len(joint.rotation_order)} rotation channels; "
                                 "the writer needs 0 or 3")
            chans = tuple(c for c in chans if c.endswith("position")) + tuple(f"{a}rotation" for a in order)
        elif len(joint.rotation_order) not in (0, 3):
            raise ValueError(f"joint {joint.name!r} has {len(joint.rotation_order)} rotation channels; "
                             "the writer needs 0 or 3")
        k = skel_of.get(hi)
        if k is not None and forced[k] and not joint.has_position and not joint.end_site:
            chans = position + chans
        rest = np.asarray(joint.offset, np.float64) * h.scale
        fixed = None
        if hi in h.fixed_channels:  # a static root: constant transform from its recorded channel values
            vals = np.asarray(h.fixed_channels[hi], np.float64)[None, :]
            t, r = local_transforms([BVHJoint(joint.name, -1, joint.offset, joint.channels)], vals)
            fixed = (t[0, 0] * h.scale, r[0, 0])
        out.append(OutJoint(joint.name, joint.parent, skel_of.get(hi), chans, rest, joint.end_site, fixed,
                             free=fixed is not None))
    return out


# ============================================================================================== the fit
def fit_channels(layout: list[OutJoint], pos: np.ndarray, scale: float) -> list[np.ndarray]:
    """Channel values per layout joint, (T, len(channels)) in file units / degrees."""
    T = pos.shape[0]
    world_p = [np.zeros((T, 3))] * len(layout)  # where each joint should be: observed (or constant)
    placed = [np.zeros((T, 3))] * len(layout)  # where the file's forward kinematics puts it
    world_r = [np.broadcast_to(np.eye(3), (T, 3, 3))] * len(layout)
    children: dict[int, list[int]] = {k: [] for k in range(len(layout))}
    for k, j in enumerate(layout):
        if j.parent >= 0:
            children[j.parent].append(k)
    for k, j in enumerate(layout):  # observed positions (or constant ones) of every joint that has them
        if j.fixed is not None:
            world_p[k] = np.broadcast_to(j.fixed[0], (T, 3))
        elif j.skel is not None:
            world_p[k] = pos[:, j.skel]

    def rigid_children(k: int) -> list[int]:
        return [c for c in children[k] if layout[c].skel is not None and not layout[c].free]

    def beyond(c: int) -> list[int]:
        """The first joints with a bone below a zero-length joint c (through chains of zero-length ones), depth
        first in child order; a loop over a stack, so that long chains need no deep recursion."""
        out, stack = [], list(reversed(rigid_children(c)))
        while stack:
            g = stack.pop()
            if np.linalg.norm(layout[g].rest) > 1e-9:
                out.append(g)
            elif not layout[g].end_site:
                stack.extend(reversed(rigid_children(g)))
        return out

    def targets(k: int) -> tuple[list[int], list[int]]:
        """Joints that pin down joint k's rotation: its children with a bone (direct), and the joints beyond
        its zero-length children (indirect: those children rotate on their own, so they only hint)."""
        direct, indirect = [], []
        for c in rigid_children(k):
            if np.linalg.norm(layout[c].rest) > 1e-9:
                direct.append(c)
            elif not layout[c].end_site:
                indirect.extend(beyond(c))
        return direct, indirect

    # Joints in file order, parents first. Each joint's translation comes first (where it is, for the root and
    # joints whose position channels carry it; else its rest offset), which places it; then its rotation, fitted
    # to turn its rest child bones onto the observed children as seen from where it was placed, so that an
    # error does not carry on down the chain.
    values = []
    for k, j in enumerate(layout):
        p = j.parent
        parent_r = world_r[p] if p >= 0 else np.broadcast_to(np.eye(3), (T, 3, 3))
        parent_p = placed[p] if p >= 0 else np.zeros((T, 3))
        if j.fixed is not None or (j.observed and j.skel is not None and j.has_position):
            translation = np.einsum("tji,tj->ti", parent_r, world_p[k] - parent_p) / scale
            placed[k] = world_p[k]
        else:
            translation = np.broadcast_to(j.rest / scale, (T, 3))
            placed[k] = parent_p + np.einsum("tij,j->ti", parent_r, j.rest)
            if j.skel is None:
                world_p[k] = placed[k]
        if j.end_site:
            values.append(np.zeros((T, 0)))
            continue
        if j.fixed is not None:
            local = np.broadcast_to(j.fixed[1], (T, 3, 3))
        elif not any(c.endswith("rotation") for c in j.channels):
            local = np.broadcast_to(np.eye(3), (T, 3, 3))
        else:
            direct, indirect = targets(k)

            def vectors(js: list[int]) -> tuple[np.ndarray, np.ndarray]:
                rest = np.array([layout[c].rest for c in js]).reshape(-1, 3)
                seen = np.stack([world_p[c] - placed[k] for c in js], axis=1) if js else np.zeros((T, 0, 3))
                return rest, np.einsum("tji,tkj->tki", parent_r, seen)  # into the parent's frame

            local = _fit_rotation(*vectors(direct), *vectors(indirect))
        world_r[k] = parent_r @ local
        values.append(_channel_values(j.channels, translation, local))
    return values


def _fit_rotation(rest: np.ndarray, seen: np.ndarray, hint_rest: np.ndarray, hint_seen: np.ndarray) -> np.ndarray:
    """(T, 3, 3) rotations L with ``L @ rest[k] ~ seen[:, k]``.

    Two or more independent directions: least squares (Kabsch). One: the shortest swing onto it, then the twist
    about it that best aligns the hint vectors, if any (else no twist). None: the hints alone, likewise.

    Args:
        rest, hint_rest: (K, 3) rest vectors.
        seen, hint_seen: (T, K, 3) observed vectors in the same (parent) frame.
    """
    T = seen.shape[0]
    if len(rest) == 0:
        if len(hint_rest) == 0:
            return np.broadcast_to(np.eye(3), (T, 3, 3)).copy()
        rest, seen, hint_rest, hint_seen = hint_rest, hint_seen, np.zeros((0, 3)), np.zeros((T, 0, 3))
    if len(rest) > 1:
        unit = rest / np.linalg.norm(rest, axis=1, keepdims=True)
        if np.linalg.matrix_rank(unit, tol=1e-3) >= 2:
            return kabsch(rest, seen)
    longest = int(np.argmax(np.linalg.norm(rest, axis=1)))
    turn = swing(rest[longest], seen[:, longest], sequence=True)
    if len(hint_rest) == 0:
        return turn
    # Twist about the observed bone axis u that best turns the swung hint vectors onto the observed ones.
    u = np.einsum("tij,j->ti", turn, rest[longest] / np.linalg.norm(rest[longest]))
    turned = np.einsum("tij,kj->tki", turn, hint_rest)
    a = turned - np.einsum("tki,ti->tk", turned, u)[..., None] * u[:, None]
    b = hint_seen - np.einsum("tki,ti->tk", hint_seen, u)[..., None] * u[:, None]
    sin = np.einsum("ti,tki->t", u, np.cross(a, b))
    cos = np.einsum("tki,tki->t", a, b)
    angle = np.where(np.hypot(sin, cos) > 1e-12, np.arctan2(sin, cos), 0.0)
    return Rotation.from_rotvec(u * angle[:, None]).as_matrix() @ turn


def _channel_values(channels: Sequence[str], translation: np.ndarray, local: np.ndarray) -> np.ndarray:
    """(T, C) values of a joint's channels from its (T, 3) translation and (T, 3, 3) local rotation."""
    T = translation.shape[0]
    order = "".join(c[0] for c in channels if c.endswith("rotation"))
    angles = np.zeros((T, 0))
    if order:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # gimbal lock: scipy picks one of the equivalent solutions
            angles = Rotation.from_matrix(local).as_euler(order, degrees=True)
        angles = np.unwrap(angles, period=360.0, axis=0)
    out = np.zeros((T, len(channels)))
    r = 0
    for k, c in enumerate(channels):
        if c.endswith("position"):
            out[:, k] = translation[:, "XYZ".index(c[0])]
        else:
            out[:, k] = angles[:, r]
            r += 1
    return out
