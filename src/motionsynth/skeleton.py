"""Skeletons: joint names, parents, rest offsets and named body parts.

A `Skeleton` is the static half of a motion. It knows its kinematic tree (``parents[j]`` is the parent of
joint ``j``, ``-1`` for the root), the rest-pose offset of every joint from its parent in metres, and which
joints form each named body part, so that masks such as ``joints:left_arm`` work on every skeleton.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any, Mapping, Sequence

import numpy as np

#: The body parts every skeleton must name, so that part masks work on all of them.
BODY_PARTS = ("left_arm", "right_arm", "left_leg", "right_leg", "torso", "head", "upper_body", "lower_body")


class SkeletonError(ValueError):
    """A skeleton definition is inconsistent (cyclic or missing parent, wrong sizes, unknown part)."""


@dataclass(frozen=True, eq=False)
class Skeleton:
    """A kinematic tree.

    Attributes:
        name: short identifier, e.g. ``"cmu38"``; checkpoints compare skeletons by name, joints and parents.
        joint_names: one unique name per joint, length J.
        parents: parent index per joint, length J; exactly one ``-1`` (the root).
        offsets: (J, 3) float32 rest offsets from the parent, metres, Y up (root offset is its rest position).
        parts: body-part name -> joint indices.
    """

    name: str
    joint_names: tuple[str, ...]
    parents: tuple[int, ...]
    offsets: np.ndarray = field(repr=False)
    parts: Mapping[str, tuple[int, ...]] = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "joint_names", tuple(str(n) for n in self.joint_names))
        object.__setattr__(self, "parents", tuple(int(p) for p in self.parents))
        offsets = np.asarray(self.offsets, dtype=np.float32)
        object.__setattr__(self, "offsets", offsets)
        object.__setattr__(self, "parts", {k: tuple(int(i) for i in v) for k, v in dict(self.parts).items()})
        J = len(self.joint_names)
        if J == 0:
            raise SkeletonError(f"skeleton {self.name!r} has no joints")
        if len(set(self.joint_names)) != J:
            dup = sorted({n for n in self.joint_names if self.joint_names.count(n) > 1})
            raise SkeletonError(f"skeleton {self.name!r}: duplicate joint names {dup}")
        if len(self.parents) != J:
            raise SkeletonError(f"skeleton {self.name!r}: {len(self.parents)} parents for {J} joints")
        if offsets.shape != (J, 3):
            raise SkeletonError(f"skeleton {self.name!r}: offsets have shape {offsets.shape}, expected ({J}, 3)")
        roots = [j for j, p in enumerate(self.parents) if p == -1]
        if len(roots) != 1:
            raise SkeletonError(f"skeleton {self.name!r}: expected exactly one root (parent -1), found {roots}")
        for j, p in enumerate(self.parents):
            if p != -1 and not 0 <= p < J:
                raise SkeletonError(
                    f"skeleton {self.name!r}: joint {j} ({self.joint_names[j]}) has missing parent index {p}"
                )
        for j in range(J):  # walk up from every joint; more than J steps means a cycle
            k, steps = j, 0
            while k != -1:
                k, steps = self.parents[k], steps + 1
                if steps > J:
                    raise SkeletonError(
                        f"skeleton {self.name!r}: cyclic parents through joint {j} ({self.joint_names[j]})"
                    )
        for part, idx in self.parts.items():
            bad = [i for i in idx if not 0 <= i < J]
            if bad:
                raise SkeletonError(f"skeleton {self.name!r}: part {part!r} names joints {bad} outside 0..{J - 1}")

    # ------------------------------------------------------------------ structure
    @property
    def num_joints(self) -> int:
        return len(self.joint_names)

    @property
    def root(self) -> int:
        return self.parents.index(-1)

    def index(self, joint: str | int) -> int:
        """Index of a joint given by name or index."""
        if isinstance(joint, (int, np.integer)):
            if not 0 <= int(joint) < self.num_joints:
                raise SkeletonError(f"joint index {joint} outside 0..{self.num_joints - 1} of {self.name!r}")
            return int(joint)
        try:
            return self.joint_names.index(joint)
        except ValueError:
            raise SkeletonError(
                f"skeleton {self.name!r} has no joint {joint!r}; joints are {', '.join(self.joint_names)}"
            ) from None

    def children(self, j: int) -> list[int]:
        return [c for c, p in enumerate(self.parents) if p == j]

    def topological_order(self) -> list[int]:
        """Joints ordered so that every parent comes before its children."""
        return topological_order(self.parents)

    def part(self, name: str) -> tuple[int, ...]:
        """Joint indices of a named body part, or of a single joint given by name."""
        if name in self.parts:
            return self.parts[name]
        if name in self.joint_names:
            return (self.joint_names.index(name),)
        raise SkeletonError(
            f"skeleton {self.name!r} has no body part or joint {name!r}; parts are {', '.join(sorted(self.parts))}"
        )

    # ------------------------------------------------------------------ geometry
    @property
    def rest_bone_lengths(self) -> np.ndarray:
        """(J,) rest length of the bone from each joint's parent to it, metres (0 for the root)."""
        lengths = np.linalg.norm(self.offsets, axis=-1).astype(np.float32)
        lengths[self.root] = 0.0
        return lengths

    def bone_lengths(self, positions: np.ndarray) -> np.ndarray:
        """(..., J) distance from each joint to its parent in ``positions`` (..., J, 3); 0 for the root."""
        positions = np.asarray(positions)
        parents = np.array([p if p >= 0 else j for j, p in enumerate(self.parents)])
        return np.linalg.norm(positions - positions[..., parents, :], axis=-1)

    def rest_positions(self) -> np.ndarray:
        """(J, 3) joint positions of the rest pose (offsets accumulated down the tree)."""
        pos = np.zeros((self.num_joints, 3), dtype=np.float32)
        for j in self.topological_order():
            p = self.parents[j]
            pos[j] = self.offsets[j] + (pos[p] if p >= 0 else 0.0)
        return pos

    # ------------------------------------------------------------------ identity and serialisation
    def same_structure(self, other: "Skeleton") -> bool:
        return self.joint_names == other.joint_names and self.parents == other.parents

    def __eq__(self, other: object) -> bool:
        return (
            isinstance(other, Skeleton)
            and self.name == other.name
            and self.same_structure(other)
            and np.allclose(self.offsets, other.offsets, atol=1e-6)
        )

    def __hash__(self) -> int:
        return hash((self.name, self.joint_names, self.parents))

    def to_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "joint_names": list(self.joint_names),
            "parents": list(self.parents),
            "offsets": np.round(self.offsets.astype(np.float64), 7).tolist(),
            "parts": {k: list(v) for k, v in self.parts.items()},
        }

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Skeleton":
        missing = {"name", "joint_names", "parents", "offsets"} - set(d)
        if missing:
            raise SkeletonError(f"skeleton record lacks {sorted(missing)}")
        return cls(d["name"], d["joint_names"], d["parents"], np.asarray(d["offsets"], np.float32), d.get("parts", {}))


def topological_order(parents: Sequence[int]) -> list[int]:
    """Indices of a parent list (-1 = a root) ordered so that every parent comes before its children: breadth
    first from the roots, children in index order."""
    order = [j for j, p in enumerate(parents) if p < 0]
    for j in order:  # the list grows while it is walked
        order.extend(c for c, p in enumerate(parents) if p == j)
    return order


def ancestors(parents: Sequence[int], j: int) -> list[int]:
    """``j``, its parent, its parent's parent, ..., up to its root."""
    chain = [j]
    while parents[chain[-1]] >= 0:
        chain.append(parents[chain[-1]])
    return chain


def derive_parts(joint_names: Sequence[str], parents: Sequence[int]) -> dict[str, tuple[int, ...]]:
    """Guess the standard body parts from joint names (``Left``/``_L``/``l`` prefixes, ``Arm``/``Leg`` words).

    Used for skeletons that come without a hand-made part table (BVH files, users' arrays). Every joint lands
    in exactly one of left_arm, right_arm, left_leg, right_leg, head or torso. Joints below a limb or the head
    (end sites, fingers, toes) join their parent's part. lower_body is the legs plus the pelvis: the joints the
    legs hang from and everything above them up to the root (``Hips`` and a ``joint_Root`` above it);
    upper_body is every other joint.
    """
    J = len(joint_names)

    def tokens(name: str) -> list[str]:
        # "UpperArm_L" -> upper, arm, l; "LeftUpLeg" -> left, up, leg; "lhipjoint_dup" -> lhipjoint, dup
        spaced = re.sub(r"(?<=[a-z0-9])(?=[A-Z])", " ", name)
        return [t for t in re.split(r"[^A-Za-z0-9]+", spaced.lower()) if t]

    def side(name: str) -> str | None:
        n, toks = name.lower(), tokens(name)
        if "left" in n or "l" in toks:
            return "left"
        if "right" in n or "r" in toks:
            return "right"
        if n.startswith(("l_", "l.")) or n.endswith(("_l", ".l")):
            return "left"
        if n.startswith(("r_", "r.")) or n.endswith(("_r", ".r")):
            return "right"
        first = toks[0] if toks else ""
        if len(first) > 1 and first[0] in "lr" and first[1:] in _CMU_LIKE_WORDS:  # CMU's lfemur, rhipjoint
            return "left" if first[0] == "l" else "right"
        return None

    def limb(name: str) -> str | None:
        n = name.lower()
        if any(w in n for w in ("leg", "hip", "thigh", "knee", "shin", "foot", "toe", "ankle", "femur", "tibia")):
            return "leg"
        if any(w in n for w in ("arm", "shoulder", "clav", "elbow", "hand", "wrist", "finger", "thumb", "humerus",
                                 "radius", "collar")):
            return "arm"
        if any(w in n for w in ("head", "neck", "nose", "eye", "jaw")):
            return "head"
        return None

    children: dict[int, list[int]] = {j: [] for j in range(J)}
    for j, p in enumerate(parents):
        if p >= 0:
            children[p].append(j)
    root = list(parents).index(-1)
    order, frontier = [], [root]
    while frontier:
        j = frontier.pop(0)
        order.append(j)
        frontier.extend(children[j])

    label = ["torso"] * J
    for j in order:  # parents first, so chains below a limb inherit it all the way down
        s, kind = side(joint_names[j]), limb(joint_names[j])
        parent_label = label[parents[j]] if parents[j] >= 0 else "torso"
        if s and kind in ("leg", "arm"):
            label[j] = f"{s}_{kind}"
        elif parent_label != "torso":
            label[j] = parent_label
        elif kind == "head":
            label[j] = "head"
    parts = {p: tuple(j for j in range(J) if label[j] == p) for p in ("left_arm", "right_arm", "left_leg",
                                                                      "right_leg", "torso", "head")}
    # The pelvis: every joint that a leg hangs from, and its ancestors.
    legs = set(parts["left_leg"] + parts["right_leg"])
    pelvis = {root}
    for j in legs:
        k = parents[j]
        while k >= 0 and k not in legs:
            pelvis.add(k)
            k = parents[k]
    parts["lower_body"] = tuple(sorted(legs | pelvis))
    parts["upper_body"] = tuple(j for j in range(J) if j not in legs and j not in pelvis)
    return parts


_CMU_LIKE_WORDS = {"hipjoint", "femur", "tibia", "foot", "toes", "clavicle", "humerus", "radius", "wrist", "hand",
                   "fingers", "thumb", "hip", "knee", "ankle", "toe", "shoulder", "elbow"}
