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

from motionsynth.errors import SkeletonError

#: The body parts every skeleton must name, so that part masks work on all of them.
BODY_PARTS = ("left_arm", "right_arm", "left_leg", "right_leg", "torso", "head", "upper_body", "lower_body")
#: Default limits of the readers of skeletons from files (`motionsynth.formats.bvh.read_bvh`, ``read_arrays``): far
#: beyond real rigs (CMU's files have 31 joints, game rigs with fingers and faces some hundreds, nested a few dozen
#: deep), low enough that an absurd file is refused at once.
MAX_JOINTS = 4096
MAX_DEPTH = 2048  # levels: a lone root is 1, a chain of n joints n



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
        who = f"skeleton {self.name!r}"
        if isinstance(self.joint_names, (str, bytes)) or not _iterable(self.joint_names):
            raise SkeletonError(f"{who}: joint_names must be a list of names, got {_kind(self.joint_names)}")
        if isinstance(self.parents, (str, bytes)) or not _iterable(self.parents):
            raise SkeletonError(f"{who}: parents must be a list of joint indices, got {_kind(self.parents)}")
        names = tuple(self.joint_names)
        bad = next((n for n in names if not isinstance(n, str)), _NONE)
        if bad is not _NONE:
            raise SkeletonError(f"{who}: joint names must be strings, got {_kind(bad)}")
        object.__setattr__(self, "joint_names", tuple(str(n) for n in names))
        object.__setattr__(self, "parents", tuple(_joint_index(p, f"{who}: parent of joint {j}")
                                                  for j, p in enumerate(self.parents)))
        try:
            with np.errstate(over="ignore"):  # values beyond float32 become inf, refused below
                offsets = np.asarray(self.offsets, dtype=np.float32)
        except (TypeError, ValueError, OverflowError):
            raise SkeletonError(f"{who}: offsets must be a (J, 3) table of numbers") from None
        object.__setattr__(self, "offsets", offsets)
        try:
            parts = dict(self.parts)
        except (TypeError, ValueError):
            raise SkeletonError(f"{who}: parts must map part names to joint indices, got {_kind(self.parts)}") \
                from None
        checked = {}
        for k, v in parts.items():
            if not isinstance(k, str):
                raise SkeletonError(f"{who}: part names must be strings, got {_kind(k)}")
            if isinstance(v, (str, bytes)) or not _iterable(v):
                raise SkeletonError(f"{who}: part {k!r} must list joint indices, got {_kind(v)}")
            checked[k] = tuple(_joint_index(i, f"{who}: part {k!r}") for i in v)
        object.__setattr__(self, "parts", checked)
        J = len(self.joint_names)
        check_tree(self.joint_names, self.parents, who)
        if offsets.shape != (J, 3):
            raise SkeletonError(f"{who}: offsets have shape {offsets.shape}, expected ({J}, 3)")
        if not np.isfinite(offsets).all():
            j = int(np.argwhere(~np.isfinite(offsets))[0, 0])
            raise SkeletonError(f"{who}: the offset of joint {j} ({self.joint_names[j]}) holds NaN or infinite "
                                "values")
        for part, idx in self.parts.items():
            bad_idx = [i for i in idx if not 0 <= i < J]
            if bad_idx:
                raise SkeletonError(f"{who}: part {part!r} names joints {bad_idx[:10]} outside 0..{J - 1}")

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

    def mirror_joints(self) -> tuple[int, ...]:
        """(J,) the joint on the other side of the body for each joint (itself on the midline), matched by name
        (`mirrored_name`). Raises `SkeletonError` unless the pairing swaps parents with parents (a mirrored pose
        must be a pose of the same skeleton)."""
        index = {n: j for j, n in enumerate(self.joint_names)}
        perm = tuple(index[mirrored_name(n, index)] for n in self.joint_names)
        for j, m in enumerate(perm):
            p, q = self.parents[j], self.parents[m]
            if perm[m] != j or (p >= 0) != (q >= 0) or (p >= 0 and perm[p] != q):
                raise SkeletonError(f"skeleton {self.name!r}: no left/right mirror pairs {self.joint_names[j]!r} "
                                    f"with {self.joint_names[m]!r} (their parents do not pair up)")
        return perm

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
        """A skeleton from its record (:meth:`to_dict`, JSON types): every field is checked for its type before
        anything is built from it. Raises `SkeletonError` naming the field."""
        if not isinstance(d, Mapping):
            raise SkeletonError(f"a skeleton record must be an object with name, joint_names, parents and offsets, "
                                f"got {_kind(d)}")
        missing = {"name", "joint_names", "parents", "offsets"} - set(d)
        if missing:
            raise SkeletonError(f"skeleton record lacks {sorted(missing)}")
        if not isinstance(d["name"], str):
            raise SkeletonError(f"skeleton record: name must be a string, got {_kind(d['name'])}")
        for key in ("joint_names", "parents", "offsets"):
            if not isinstance(d[key], (list, tuple)):
                raise SkeletonError(f"skeleton record: {key} must be a list, got {_kind(d[key])}")
        for j, row in enumerate(d["offsets"]):
            if not (isinstance(row, (list, tuple)) and len(row) == 3 and all(_is_number(v) for v in row)):
                raise SkeletonError(f"skeleton record: offsets[{j}] must be 3 numbers, got {_short(row)}")
        parts = d.get("parts", {})
        if parts is None:
            parts = {}
        if not isinstance(parts, Mapping):
            raise SkeletonError(f"skeleton record: parts must be an object of part name -> joint indices, got "
                                f"{_kind(parts)}")
        offsets = np.asarray(d["offsets"], np.float64).reshape(-1, 3) if d["offsets"] else np.zeros((0, 3))
        with np.errstate(over="ignore"):  # beyond float32: inf, refused as non-finite
            offsets = offsets.astype(np.float32)
        return cls(d["name"], d["joint_names"], d["parents"], offsets, parts)


_SIDES = (("Left", "Right"), ("left", "right"), ("_L", "_R"), (".L", ".R"), ("L_", "R_"))


def mirrored_name(name: str, names: Mapping[str, Any] | Sequence[str]) -> str:
    """The name of the joint (or label) on the other side, if ``names`` holds it, else ``name`` itself: the first
    of ``Left``/``Right``, ``left``/``right``, ``_L``/``_R``, ``.L``/``.R``, ``L_``/``R_`` that it holds, then a
    leading ``l``/``r`` (CMU's ``lhip``)."""
    for a, b in _SIDES:
        for x, y in ((a, b), (b, a)):
            if x in name and name.replace(x, y) in names:
                return name.replace(x, y)
    if name[:1] in ("l", "r") and ("r" if name[0] == "l" else "l") + name[1:] in names:
        return ("r" if name[0] == "l" else "l") + name[1:]
    return name


def side_swapped(name: str) -> str:
    """``name`` with its first side word swapped (``walk-turn-left`` -> ``walk-turn-right``), whether or not
    such a name exists; ``name`` itself when it has none (`mirrored_name` looks up the result)."""
    for a, b in _SIDES:
        for x, y in ((a, b), (b, a)):
            if x in name:
                return name.replace(x, y)
    return name


def topological_order(parents: Sequence[int]) -> list[int]:
    """Indices of a parent list (-1 = a root) ordered so that every parent comes before its children: breadth
    first from the roots, children in index order."""
    children: dict[int, list[int]] = {}
    for c, p in enumerate(parents):
        children.setdefault(p, []).append(c)
    order = [j for j, p in enumerate(parents) if p < 0]
    for j in order:  # the list grows while it is walked
        order.extend(children.get(j, ()))
    return order


def levels_of(parents: Sequence[int]) -> list[int]:
    """Every joint's level in its tree (a root: 1, its children: 2, ...), in linear time."""
    level = [0] * len(parents)
    for j in topological_order(parents):
        level[j] = 1 if parents[j] < 0 else level[parents[j]] + 1
    return level


def depth_of(parents: Sequence[int]) -> int:
    """The levels of a tree given by its parent list (a lone root: 1; a chain of n joints: n), in linear time."""
    return max(levels_of(parents), default=0)


def children_of(parents: Sequence[int]) -> list[list[int]]:
    """The children of every joint of a parent list, in index order."""
    out: list[list[int]] = [[] for _ in parents]
    for j, p in enumerate(parents):
        if p >= 0:
            out[p].append(j)
    return out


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
    check_tree(joint_names, parents)  # before anything is derived from them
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
    order = [root]
    for j in order:  # breadth first; the list grows while it is walked
        order.extend(children[j])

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


def check_tree(joint_names: Sequence[str], parents: Sequence[int], who: str = "skeleton") -> None:
    """Raise `SkeletonError` (starting with ``who``) unless the names are unique and the parents form one tree:
    as many parents as names, each -1 (exactly one root) or the index of another joint, and no cycle."""
    J = len(joint_names)
    if J == 0:
        raise SkeletonError(f"{who} has no joints")
    if len(set(joint_names)) != J:
        seen: set[str] = set()
        dup = sorted({n for n in joint_names if n in seen or seen.add(n)})  # type: ignore[func-returns-value]
        raise SkeletonError(f"{who}: duplicate joint names {dup[:10]}")
    if len(parents) != J:
        raise SkeletonError(f"{who}: {len(parents)} parents for {J} joints")
    roots = [j for j, p in enumerate(parents) if p == -1]
    if len(roots) != 1:
        raise SkeletonError(f"{who}: expected exactly one root (parent -1), found {roots[:10]}")
    for j, p in enumerate(parents):
        if p != -1 and not 0 <= p < J:
            raise SkeletonError(f"{who}: joint {j} ({joint_names[j]}) has missing parent index {p}")
    reaches_root = [False] * J  # walk up from every joint, marking the chains that end at the root: O(J)
    for j in range(J):
        chain, on_chain, k = [], set(), j
        while k != -1 and not reaches_root[k]:
            if k in on_chain:
                raise SkeletonError(f"{who}: cyclic parents through joint {j} ({joint_names[j]})")
            chain.append(k)
            on_chain.add(k)
            k = parents[k]
        for c in chain:
            reaches_root[c] = True


# ---------------------------------------------------------------------------------------------- validation helpers
_NONE = object()


def _iterable(x: object) -> bool:
    try:
        iter(x)  # type: ignore[call-overload]
    except TypeError:
        return False
    return True


def _is_number(x: object) -> bool:
    """A real number that fits a float (JSON's integers have no bound; 10**400 is no coordinate)."""
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, (int, float, np.integer, np.floating)):
        return False
    return not isinstance(x, int) or abs(x) < 2**1023


def _joint_index(x: object, where: str) -> int:
    """A joint index (-1 allowed) from an int, or from a float that is a whole number; else `SkeletonError`."""
    if isinstance(x, (int, np.integer)) and not isinstance(x, (bool, np.bool_)):
        return int(x)
    if isinstance(x, (float, np.floating)) and np.isfinite(x) and float(x).is_integer():
        return int(x)
    raise SkeletonError(f"{where}: joint indices must be whole numbers, got {_kind(x)}")


def _kind(x: object) -> str:
    """What a JSON value is, for messages: ``null``, ``a list``, ``the string 'x'``, ``the number 3``."""
    if x is None:
        return "null"
    if isinstance(x, str):
        return f"the string {_short(x)}"
    if isinstance(x, (bool, np.bool_)):
        return f"the boolean {str(bool(x)).lower()}"
    if _is_number(x):
        return f"the number {_short(x)}"
    if isinstance(x, (list, tuple)):
        return f"a list ({len(x)} items)"
    if isinstance(x, Mapping):
        return "an object"
    return f"a {type(x).__name__}"


def _short(x: object, n: int = 40) -> str:
    text = repr(x)
    return text if len(text) <= n else text[: n - 3] + "..."
