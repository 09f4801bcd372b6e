"""Any humanoid rig: a joint map from a user's skeleton onto a model's, and the moves between the two.

A model is trained on one skeleton (``bandai21``, ``cmu38``). A clip on another humanoid rig (a Mixamo character,
an Unreal mannequin, a Blender rig, the same dataset's skeleton with End Sites turned into named joints) is
completed through a `JointMap`: ``{"user joint": "model joint", ...}``.

- **Automatic** (`auto_joint_map`): names are normalised (case, separators, namespaces such as ``mixamorig:``,
  prefixes such as ``joint_``, ``Bip01``, ``DEF-``), their side read (``Left``/``Right``, ``L``/``R``, ``_l``,
  ``.L``, ``l_``, CMU's ``lknee``) and their part recognised from common synonyms (``Hips``/``pelvis``/``root``,
  ``Spine``/``Chest``/``UpperChest``/``thorax``, ``Neck``, ``Head``, ``Shoulder``/``Clavicle``/``Collar``,
  ``UpperArm``/``Arm``, ``ForeArm``/``LowerArm``/``Elbow``, ``Hand``/``Wrist``, ``UpLeg``/``Thigh``/``UpperLeg``,
  ``Leg``/``Shin``/``Calf``/``Knee``/``LowerLeg``, ``Foot``/``Ankle``, ``Toe``/``ToeBase``/``Ball``, ...). Names
  whose meaning depends on the rest of the rig are read in its context: ``Shoulder`` is the clavicle where the
  rig has an upper-arm joint on that side (Mixamo, Bandai) and the upper arm otherwise (CMU, SMPL); ``Hand``
  after a ``Wrist``, ``Foot`` after an ``Ankle`` are the palm and the ball of the foot. Spine and neck chains are
  paired by their order from the hips (first with first, last with last: the joint the arms hang from with the
  model's). Every pair must keep the tree's order (a joint's nearest mapped ancestor maps to an ancestor of its
  model joint), else it is dropped. A rig with too few matches (not the model's root, or under 3/4 of the
  model's core joints: pelvis, head, arms, legs) is refused, naming what is missing.
- **A map file** (`load_joint_map_file`): a JSON object ``{"user joint": "model joint" | null, ...}``; joints it
  leaves out (or maps to ``null``) are extra joints. `JointMap.save` writes one (``motionsynth joint-map``
  writes the automatic one for editing).

With a map (`JointMap.fit`, then `RigFit`):

- model joints with a user joint get its positions, scaled by one global factor (the model skeleton's bone
  lengths over the rig's, summed over the mapped bones, the rig's measured on its given frames) about the root's
  ground point; model joints at zero length from a mapped parent (CMU's ``*_dup``) take its position; every
  other model joint is missing in the mask, so the model fills it in. The model sees the user's proportions at
  its own size; bones of missing model joints between two mapped ones are stretched to the rig's span
  (`RigFit.rest_lengths`), the others keep the model's lengths.
- the result comes back on the rig (`RigFit.to_user`): the scale undone, given entries of the user's joints
  copied back unchanged, and every extra joint (not mapped) carried rigidly by its nearest mapped ancestor (else
  the nearest mapped joint below it): its offset from that joint, turned by the rotation that best carries the
  joint's mapped neighbours from a reference frame onto the result (least squares), measured per frame on the
  nearest frame where the extra joint and those neighbours are given, else on the rig's rest pose.
"""

from __future__ import annotations

import difflib
import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from motionsynth.errors import RigError
from motionsynth.formats.records import loads_record
from motionsynth.geometry import best_rotation
from motionsynth.skeleton import Skeleton, ancestors, children_of, levels_of, topological_order

#: What ``joint_map=`` accepts besides a `JointMap`: ``"auto"``, a path to a JSON map file, or a dict.
AUTO = "auto"
#: Share of the model's core joints (pelvis, head, upper arms, forearms, hands, thighs, shins, feet) that an
#: automatic map must match.
CORE_SHARE = 0.75
CORE_PARTS = ("pelvis", "head", "upperarm", "forearm", "hand", "thigh", "shin", "foot")
#: A rest bone shorter than this (metres) is a zero-length joint that sits on its parent (CMU's ``*_dup``).
ZERO_BONE = 1e-6

# ---------------------------------------------------------------------------------------------- names
_NAMESPACE = re.compile(r"^.*[:|]")  # mixamorig:Hips, Armature|Hips
_PREFIXES = ("mixamorig", "joint", "jnt", "bip001", "bip01", "bip", "def", "org", "mch", "bone", "b", "j",
             "character1", "cc", "base", "rig", "sk", "valvebiped", "ik", "fk")
_SUFFIXES = ("jnt", "joint", "bone", "bind", "def", "skin")
_SIDE_WORDS = {"left": "left", "right": "right", "l": "left", "r": "right", "lft": "left", "rgt": "right"}

#: Normalised part word (side removed, separators removed, trailing digits removed) -> part.
_SYNONYMS = {
    # torso
    "hips": "pelvis", "hip": "pelvis", "pelvis": "pelvis", "root": "pelvis", "cog": "pelvis", "hipscenter": "pelvis",
    "spine": "spine", "chest": "spine", "upperchest": "spine", "thorax": "spine", "lowerback": "spine",
    "upperback": "spine", "abdomen": "spine", "abdomenupper": "spine", "abdomenlower": "spine", "torso": "spine",
    "back": "spine", "waist": "spine", "spinelower": "spine", "spineupper": "spine", "chestupper": "spine",
    "neck": "neck", "lowerneck": "neck", "neckbase": "neck", "neckupper": "neck", "necklower": "neck",
    "head": "head", "upperneck": "head", "skull": "head",
    "headtop": "head_end", "headend": "head_end", "headtopend": "head_end", "headsite": "head_end",
    "headtip": "head_end", "headnub": "head_end", "top": "head_end", "crown": "head_end",
    # arms
    "shoulder": "shoulder?", "clavicle": "clavicle", "collar": "clavicle", "clav": "clavicle",
    "collarbone": "clavicle", "scapula": "clavicle",
    "arm": "upperarm", "upperarm": "upperarm", "uparm": "upperarm", "humerus": "upperarm", "armupper": "upperarm",
    "forearm": "forearm", "lowerarm": "forearm", "lowarm": "forearm", "elbow": "forearm", "radius": "forearm",
    "armlower": "forearm", "forarm": "forearm",
    "hand": "hand?", "wrist": "hand", "palm": "palm",
    # legs
    "upleg": "thigh", "thigh": "thigh", "upperleg": "thigh", "femur": "thigh", "legupper": "thigh",
    "hipjoint": "thigh?",
    "leg": "shin", "shin": "shin", "calf": "shin", "knee": "shin", "lowerleg": "shin", "lowleg": "shin",
    "tibia": "shin", "leglower": "shin", "crus": "shin",
    "foot": "foot?", "ankle": "foot", "heel": "heel",
    "toe": "toe", "toes": "toe", "toebase": "toe", "ball": "toe", "football": "toe", "toesbase": "toe",
    "toeend": "toe_end", "toesend": "toe_end", "toesite": "toe_end", "toetip": "toe_end", "toenub": "toe_end",
    "toessite": "toe_end", "footend": "toe_end", "toetop": "toe_end", "ballend": "toe_end",
}
_END_WORDS = ("end", "site", "tip", "nub", "top")
#: Parts whose joints form a chain matched by order (first with first, last with last).
_CHAINS = ("spine", "neck")
_CMU_WORDS = {"hipjoint", "femur", "tibia", "foot", "toes", "toe", "clavicle", "humerus", "radius", "wrist",
              "hand", "fingers", "thumb", "hip", "knee", "ankle", "shoulder", "elbow", "arm", "leg"}


def _words(name: str) -> list[str]:
    """``mixamorig:LeftUpLeg`` -> ``["left", "up", "leg"]``; ``Bip01 L Thigh`` -> ``["l", "thigh"]``."""
    name = _NAMESPACE.sub("", name)
    spaced = re.sub(r"(?<=[a-z0-9])(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])", " ", name)
    words = [w for w in re.split(r"[^A-Za-z0-9]+", spaced.lower()) if w]
    while len(words) > 1 and words[0] in _PREFIXES:
        words = words[1:]
    while len(words) > 1 and words[-1] in _SUFFIXES:
        words = words[:-1]
    return words


def normalise(name: str) -> str:
    """The form two names are compared in: namespace, common prefixes, case and separators dropped
    (``mixamorig:Left_Up_Leg`` -> ``leftupleg``)."""
    return "".join(_words(name))


def _side_and_rest(name: str) -> tuple[str | None, list[str]]:
    words = _words(name)
    side = None
    rest = []
    for w in words:
        if side is None and w in _SIDE_WORDS:
            side = _SIDE_WORDS[w]
            continue
        if side is None and w.startswith(("left", "right")) and len(w) > 5:  # "leftarm" written as one word
            side = "left" if w.startswith("left") else "right"
            w = w[4:] if side == "left" else w[5:]
        rest.append(w)
    if side is None and rest and len(rest[0]) > 1 and rest[0][0] in "lr":
        word = re.sub(r"\d+$", "", rest[0][1:])
        if word in _CMU_WORDS or word in _SYNONYMS:  # CMU / ASF style: lhumerus, rknee, lfoot
            side = "left" if rest[0][0] == "l" else "right"
            rest = [rest[0][1:]] + rest[1:]
    return side, rest


def _raw_part(name: str) -> tuple[str | None, str | None, bool]:
    """(side, part, ends a chain) of one name, before the rig's context resolves ``shoulder?``, ``hand?``, ...;
    part None when no synonym fits."""
    side, rest = _side_and_rest(name)
    end = bool(rest) and rest[-1] in _END_WORDS and len(rest) > 1
    core = rest[:-1] if end else rest
    core = [w for w in core if w not in ("dup",)]
    if not core:
        return side, None, end
    joined = re.sub(r"\d+$", "", "".join(core))
    part = _SYNONYMS.get(joined)
    if part is None:
        # a finger: Index1, HandIndex1, lthumb, fingers: kept by its own word, matched only to the same word
        finger = re.fullmatch(r"(?:hand)?(thumb|index|middle|ring|pinky|little|finger|fingers)(\d*)", "".join(core))
        if finger:
            return side, f"finger:{finger[1]}{finger[2]}{'_end' if end else ''}", False
        if joined.startswith("spine") or joined.startswith("chest"):
            part = "spine"
        elif joined.startswith("neck"):
            part = "neck"
        else:
            return side, None, end
    if end and not part.endswith("_end"):
        part = {"head": "head_end", "toe": "toe_end", "foot?": "toe_end", "hand?": "hand_end"}.get(part, part + "_end")
    return side, part, end


def joint_parts(skeleton: Skeleton) -> list[tuple[str | None, str | None]]:
    """(side, part) of every joint of a rig, its names read in the rig's context (see the module docstring);
    part None for joints no synonym fits (they stay unmapped unless their normalised names are equal)."""
    raw = [(s, "thigh" if p == "pelvis" and s is not None else p)  # LeftHip: the top of the thigh
           for s, p, _ in (_raw_part(n) for n in skeleton.joint_names)]
    present = set(raw)
    out = []
    for side, part in raw:
        if part == "shoulder?":
            part = "clavicle" if (side, "upperarm") in present else "upperarm"
        elif part == "hand?":
            part = "palm" if (side, "hand") in present else "hand"
        elif part == "foot?":
            part = "toe" if (side, "foot") in present else "foot"
        elif part == "thigh?":  # CMU's lhipjoint: the thigh unless the rig has another
            part = "hip_joint" if (side, "thigh") in present or (side, "pelvis") in present else "thigh"
        out.append((side, part))
    return out


# ---------------------------------------------------------------------------------------------- the map
@dataclass(frozen=True, eq=False)
class JointMap:
    """User joints -> model joints.

    Attributes:
        user: the user's rig (the skeleton of the motion to complete).
        model: the model's skeleton.
        pairs: ``{user joint name: model joint name}`` for the mapped joints.
        source: ``"auto"``, the map file's path, or ``"dict"``.
        notes: what the automatic map dropped or could not decide, for the user to check.
    """

    user: Skeleton
    model: Skeleton
    pairs: Mapping[str, str]
    source: str = "dict"
    notes: tuple[str, ...] = ()
    # derived (see __post_init__)
    model_of_user: np.ndarray = field(init=False, repr=False)  # (Ju,) model index, -1 = extra
    user_of_model: np.ndarray = field(init=False, repr=False)  # (Jm,) user index, -1 = none
    derived: np.ndarray = field(init=False, repr=False)  # (Jm,) model joint whose position it takes, -1 = none
    anchor: np.ndarray = field(init=False, repr=False)  # (Ju,) mapped user joint carrying each joint (itself)

    def __post_init__(self) -> None:
        Ju, Jm = self.user.num_joints, self.model.num_joints
        mou, uom = np.full(Ju, -1, np.int64), np.full(Jm, -1, np.int64)
        for u, m in self.pairs.items():
            mou[self.user.index(u)] = self.model.index(m)
            uom[self.model.index(m)] = self.user.index(u)
        object.__setattr__(self, "model_of_user", mou)
        object.__setattr__(self, "user_of_model", uom)
        derived = np.full(Jm, -1, np.int64)
        lengths = self.model.rest_bone_lengths
        for j in topological_order(self.model.parents):
            p = self.model.parents[j]
            if uom[j] < 0 and p >= 0 and lengths[j] < ZERO_BONE and (uom[p] >= 0 or derived[p] >= 0):
                derived[j] = p if uom[p] >= 0 else derived[p]
        object.__setattr__(self, "derived", derived)
        mapped = mou >= 0
        above, below = _nearest_mapped(self.user.parents, mapped)
        anchor = np.where(mapped, np.arange(Ju), np.where(above >= 0, above, below))
        object.__setattr__(self, "anchor", anchor.astype(np.int64))

    # ------------------------------------------------------------------ facts
    @property
    def extra(self) -> list[str]:
        """User joints with no model joint: carried along by their nearest mapped joint."""
        return [n for j, n in enumerate(self.user.joint_names) if self.model_of_user[j] < 0]

    @property
    def missing(self) -> list[str]:
        """Model joints with no user joint (and not at zero length from one): the model fills them in."""
        return [n for j, n in enumerate(self.model.joint_names) if self.user_of_model[j] < 0 and self.derived[j] < 0]

    @property
    def available(self) -> np.ndarray:
        """(Jm,) model joints that get a position from the rig (mapped, or at zero length from a mapped one)."""
        return (self.user_of_model >= 0) | (self.derived >= 0)

    def to_dict(self, extras: bool = True) -> dict[str, str | None]:
        """The map file's content: every user joint in rig order, ``None`` for the extra ones (``extras``)."""
        out: dict[str, str | None] = {}
        for n in self.user.joint_names:
            if n in self.pairs:
                out[n] = self.pairs[n]
            elif extras:
                out[n] = None
        return out

    def save(self, path: str | Path) -> Path:
        """Write the map as JSON (``{"user joint": "model joint" | null}``, see `load_joint_map_file`)."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(self.to_dict(), indent=1) + "\n", encoding="utf-8")
        return path

    def summary(self) -> str:
        """One line: how many joints are mapped, which are extra and which missing."""
        extra, missing = self.extra, self.missing
        text = (f"joint map ({self.source}): {len(self.pairs)} of the rig's {self.user.num_joints} joints onto "
                f"{self.model.name!r} ({self.model.num_joints} joints)")
        text += f"; extra (carried): {_names(extra)}" if extra else "; no extra joints"
        text += f"; model joints missing (synthesised): {_names(missing)}" if missing else ""
        return text

    def user_joints_of(self, model_joints: Sequence[int]) -> list[int]:
        """User joints that follow the given model joints: their mapped joints and the extra joints those carry."""
        chosen = {int(self.user_of_model[m]) for m in model_joints if self.user_of_model[m] >= 0}
        return sorted(j for j in range(self.user.num_joints) if int(self.anchor[j]) in chosen)

    # ------------------------------------------------------------------ masks
    def user_mask(self, model_mask: np.ndarray) -> np.ndarray:
        """(T, Jm) model mask -> (T, Ju): a mapped joint as its model joint, an extra joint as the joint carrying
        it (a joint with none is given)."""
        model_mask = np.asarray(model_mask, bool)
        out = np.ones((model_mask.shape[0], self.user.num_joints), bool)
        for j in range(self.user.num_joints):
            a = self.anchor[j]
            if a >= 0:
                out[:, j] = model_mask[:, self.model_of_user[a]]
        return out

    def model_mask(self, user_mask: np.ndarray) -> np.ndarray:
        """(T, Ju) user mask -> (T, Jm): a model joint is given where its user joint is (or, at zero length, its
        parent's); model joints with neither are missing."""
        user_mask = np.asarray(user_mask, bool)
        out = np.zeros((user_mask.shape[0], self.model.num_joints), bool)
        for m in range(self.model.num_joints):
            u = self.user_of_model[m] if self.user_of_model[m] >= 0 else (
                self.user_of_model[self.derived[m]] if self.derived[m] >= 0 else -1)
            if u >= 0:
                out[:, m] = user_mask[:, u]
        return out

    # ------------------------------------------------------------------ geometry
    def fit(self, positions: np.ndarray, mask: np.ndarray) -> "RigFit":
        """The move between the rig and the model's skeleton for one request: the global scale (model bone
        lengths over the rig's, summed over mapped bones; the rig's measured as the median over the frames where
        both ends are given, else its rest offsets) and the pivot (the root's ground point on its first given
        frame)."""
        positions = np.asarray(positions, np.float64)
        mask = np.asarray(mask, bool)
        user_rest, model_rest = self.user.rest_positions(), self.model.rest_positions()
        mapped = self.model_of_user >= 0
        total_user = total_model = 0.0
        bones = []  # (user joint, its nearest mapped ancestor, user length, model length)
        for u in np.flatnonzero(mapped):
            a = next((k for k in ancestors(self.user.parents, int(u))[1:] if mapped[k]), None)
            if a is None:
                continue
            both = mask[:, u] & mask[:, a]
            if both.any():
                lu = float(np.median(np.linalg.norm(positions[both, u] - positions[both, a], axis=-1)))
            else:
                lu = float(np.linalg.norm(user_rest[u] - user_rest[a]))
            lm = float(np.linalg.norm(model_rest[self.model_of_user[u]] - model_rest[self.model_of_user[a]]))
            bones.append((int(u), int(a), lu, lm))
            total_user += lu
            total_model += lm
        scale = total_model / total_user if total_user > 1e-9 and total_model > 1e-9 else 1.0
        root_user = int(self.user_of_model[self.model.root])
        pivot = np.zeros(3)
        if root_user >= 0 and mask[:, root_user].any():
            pivot = positions[int(np.argmax(mask[:, root_user])), root_user].copy()
        elif mask.any():
            t, j = np.argwhere(mask)[0]
            pivot = positions[t, j].copy()
        pivot[1] = 0.0
        return RigFit(self, float(scale), pivot, tuple(bones))


@dataclass(frozen=True)
class RigFit:
    """The move between a rig and the model's skeleton for one request (see `JointMap.fit`): model positions
    are ``pivot + scale * (user positions - pivot)``."""

    map: JointMap
    scale: float
    pivot: np.ndarray
    bones: tuple[tuple[int, int, float, float], ...] = ()

    @property
    def proportions(self) -> np.ndarray:
        """(n,) model length over scaled rig length of every mapped bone (1 = the model's proportion)."""
        return np.array([lm / (self.scale * lu) if lu > 1e-9 else 1.0 for _, _, lu, lm in self.bones])

    def to_model(self, positions: np.ndarray, mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(T, Ju, 3) rig positions and (T, Ju) mask -> (T, Jm, 3) model positions (zero where missing) and
        (T, Jm) model mask."""
        jm = self.map
        positions = np.asarray(positions, np.float64)
        model_mask = jm.model_mask(mask)
        out = np.zeros((positions.shape[0], jm.model.num_joints, 3))
        for m in range(jm.model.num_joints):
            u = jm.user_of_model[m] if jm.user_of_model[m] >= 0 else (
                jm.user_of_model[jm.derived[m]] if jm.derived[m] >= 0 else -1)
            if u >= 0:
                out[:, m] = self.pivot + self.scale * (positions[:, u] - self.pivot)
        out = np.where(model_mask[..., None], out, 0.0)
        return out.astype(np.float32), model_mask

    def rest_lengths(self) -> np.ndarray:
        """(Jm,) the bone lengths to hold where no given frame measures a bone: the model's, except on a chain of
        missing model joints between two mapped ones, whose bones are stretched by the rig's span over the
        model's (scaled)."""
        jm = self.map
        lengths = jm.model.rest_bone_lengths.astype(np.float64).copy()
        rest = jm.model.rest_positions()
        # a missing joint on several such chains (Bandai's Chest, under Neck and both shoulders) takes the mean
        # of their stretches, once
        stretch, count = np.zeros_like(lengths), np.zeros_like(lengths)
        for u, a, lu, _ in self.bones:
            m, ma = int(jm.model_of_user[u]), int(jm.model_of_user[a])
            path = ancestors(jm.model.parents, m)
            if ma not in path:
                continue
            chain = path[:path.index(ma)]  # m, its parent, ... below ma
            if len(chain) < 2:
                continue
            span = float(np.linalg.norm(rest[m] - rest[ma]))
            if span > 1e-9:
                stretch[chain] += self.scale * lu / span
                count[chain] += 1
        lengths = np.where(count > 0, lengths * stretch / np.maximum(count, 1), lengths)
        return lengths.astype(np.float32)

    def to_user(self, samples: np.ndarray, positions: np.ndarray, mask: np.ndarray) -> np.ndarray:
        """(K, T, Jm, 3) model samples -> (K, T, Ju, 3) on the rig: scale undone, the given entries of
        ``positions`` / ``mask`` (the request on the rig) copied back, extra joints carried (module docstring)."""
        jm = self.map
        samples = np.asarray(samples, np.float64)
        positions = np.asarray(positions, np.float64)
        mask = np.asarray(mask, bool)
        K, T = samples.shape[:2]
        Ju = jm.user.num_joints
        out = np.zeros((K, T, Ju, 3))
        mapped = jm.model_of_user >= 0
        for u in np.flatnonzero(mapped):
            out[:, :, u] = self.pivot + (samples[:, :, jm.model_of_user[u]] - self.pivot) / self.scale
        out = np.where(mask[None, ..., None], positions[None], out)
        rest = jm.user.rest_positions().astype(np.float64)
        for e in np.flatnonzero(~mapped):
            a = int(jm.anchor[e])
            todo = ~mask[:, e]
            if not todo.any():
                continue
            if a < 0:  # nothing mapped near it: it keeps its rest offset from the root's place
                out[:, todo, e] = out[:, todo, jm.user.root] + (rest[e] - rest[jm.user.root])
                continue
            ring = _neighbours(jm, a)
            ok = mask[:, e] & mask[:, a] & (mask[:, ring].all(axis=1) if ring else True)
            ref_frames = np.flatnonzero(ok)
            if len(ref_frames):
                t = np.flatnonzero(todo)
                r = ref_frames[np.abs(ref_frames[None, :] - t[:, None]).argmin(axis=1)]
                ref_vec = positions[r][:, ring] - positions[r, a][:, None]  # (n, R, 3)
                ref_off = positions[r, e] - positions[r, a]  # (n, 3)
            else:
                t = np.flatnonzero(todo)
                ref_vec = np.broadcast_to(rest[ring] - rest[a], (len(t), len(ring), 3))
                ref_off = np.broadcast_to(rest[e] - rest[a], (len(t), 3))
            for k in range(K):
                cur = out[k, t][:, ring] - out[k, t, a][:, None]
                rot = best_rotation(ref_vec, cur)
                out[k, t, e] = out[k, t, a] + np.einsum("nij,nj->ni", rot, ref_off)
        return out.astype(np.float32)


def _neighbours(jm: JointMap, a: int) -> list[int]:
    """Mapped user joints that pin down the turn of mapped joint ``a``: the nearest mapped ones above and below
    it, and, when they are fewer than two, theirs."""
    def ring(j: int) -> list[int]:
        mapped = jm.model_of_user >= 0
        out = []
        up = next((k for k in ancestors(jm.user.parents, j)[1:] if mapped[k]), None)
        if up is not None:
            out.append(up)
        children = children_of(jm.user.parents)
        stack = list(children[j])
        while stack:
            k = stack.pop()
            if mapped[k]:
                out.append(k)
            else:
                stack.extend(children[k])
        return out

    first = ring(a)
    if len(first) >= 2:
        return first
    more = list(first)
    for n in first:
        more += [k for k in ring(n) if k != a and k not in more]
    return more


def _names(names: Sequence[str], n: int = 12) -> str:
    return ", ".join(names[:n]) + (f", ... ({len(names)} in all)" if len(names) > n else "")


# ---------------------------------------------------------------------------------------------- building maps
def auto_joint_map(user: Skeleton, model: Skeleton, where: str = "", strict: bool = True) -> JointMap:
    """The automatic map of a rig onto a model's skeleton, by names (module docstring). ``strict=False`` returns
    whatever matched, however little (to write out and edit), with a note instead of the error.

    Raises:
        RigError: the rig is too far from the model's (its root or too many core joints unmatched), naming the
            model joints left without a match and the rig's joints that matched nothing.
    """
    who = f" of {where}" if where else ""
    pairs: dict[int, int] = {}  # model -> user
    notes: list[str] = []
    # 1. equal normalised names
    user_norm = {}
    for j, n in enumerate(user.joint_names):
        user_norm.setdefault(normalise(n), j)
    for m, n in enumerate(model.joint_names):
        u = user_norm.get(normalise(n))
        if u is not None and u not in pairs.values():
            pairs[m] = u
    # 2. parts
    uparts, mparts = joint_parts(user), joint_parts(model)
    model_zero = model.rest_bone_lengths < ZERO_BONE
    model_zero[model.root] = False

    def by_part(parts, skeleton, skip):
        table: dict[tuple, list[int]] = {}
        depth = levels_of(skeleton.parents)  # len(ancestors(j)) for every joint, in one pass
        for j, (side, part) in enumerate(parts):
            if part is not None and not skip(j):
                table.setdefault((side, part), []).append(j)
        for k in table:  # a chain from the root; of several pelvis joints, Hips/pelvis before Root
            table[k].sort(key=lambda j: (normalise(skeleton.joint_names[j]) in ("root", "cog"), depth[j], j))
        return table

    taken_u = set(pairs.values())
    user_zero = user.rest_bone_lengths < ZERO_BONE  # joints on their parent (CMU's *_dup): matched by name only
    user_zero[user.root] = False
    mt = by_part(mparts, model, lambda m: m in pairs or model_zero[m])
    ut = by_part(uparts, user, lambda u: u in taken_u or user_zero[u])
    for key, ms in mt.items():
        us = ut.get(key, [])
        if not us:
            continue
        if key[1] in _CHAINS:
            for m, u in _pair_chain(ms, us):
                pairs[m] = u
        else:
            pairs[ms[0]] = us[0]
            if len(us) > 1:
                notes.append(f"{', '.join(user.joint_names[u] for u in us[1:])} also read as "
                             f"{'' if key[0] is None else key[0] + ' '}{key[1]}; {user.joint_names[us[0]]} is mapped")
    # 3. the tree's order: a joint's nearest mapped ancestor must map to an ancestor of its model joint
    pairs = _keep_tree_order(pairs, user, model, notes)
    jm = JointMap(user, model, {user.joint_names[u]: model.joint_names[m] for m, u in pairs.items()}, "auto",
                  tuple(notes))
    # 4. humanoid enough?
    core = [m for m, (side, part) in enumerate(mparts) if part in CORE_PARTS and not model_zero[m]]
    matched = [m for m in core if m in pairs]
    if (model.root not in pairs or len(matched) < CORE_SHARE * len(core)) and not strict:
        return JointMap(user, model, jm.pairs, "auto", jm.notes + (
            f"only {len(matched)} of the model's {len(core)} core joints matched"
            + ("" if model.root in pairs else f", not its root {model.joint_names[model.root]!r}")
            + ": too few for joint_map='auto'; edit the map and pass it as a file",))
    if model.root not in pairs or len(matched) < CORE_SHARE * len(core):
        lacking = [model.joint_names[m] for m in ([model.root] if model.root not in pairs else []) + core
                   if m not in pairs]
        unmatched = [n for j, n in enumerate(user.joint_names) if j not in pairs.values()]
        raise RigError(
            f"the rig{who} ({user.num_joints} joints) is too far from the model's skeleton {model.name!r} for an "
            f"automatic joint map: {len(matched)} of its {len(core)} core joints matched"
            f"{'' if model.root in pairs else ', not its root ' + repr(model.joint_names[model.root])}; model "
            f"joints without a match: {_names(lacking)}; rig joints that matched nothing: {_names(unmatched)}. "
            f"Write a map file (motionsynth joint-map INPUT --out map.json writes what matched, to edit) and pass "
            f"it as joint_map=PATH / --joint-map PATH")
    return jm


def _pair_chain(ms: list[int], us: list[int]) -> list[tuple[int, int]]:
    """Model and user joints of one chain (ordered from the root) paired: last with last, first with first,
    the ones between by their place along the chain."""
    if len(us) == 1 or len(ms) == 1:
        return [(ms[-1], us[-1])]
    out = [(ms[0], us[0]), (ms[-1], us[-1])]
    inner_m, inner_u = ms[1:-1], us[1:-1]
    if inner_m and inner_u:
        used = set()
        for i, m in enumerate(inner_m):
            k = int(round((i + 1) / (len(inner_m) + 1) * (len(inner_u) + 1))) - 1
            k = min(max(k, 0), len(inner_u) - 1)
            if k not in used:
                used.add(k)
                out.append((m, inner_u[k]))
    return out


def _keep_tree_order(pairs: dict[int, int], user: Skeleton, model: Skeleton, notes: list[str]) -> dict[int, int]:
    """Pairs whose user joint's nearest mapped ancestor maps to an ancestor of their model joint (parents first,
    so a dropped pair does not condemn its children)."""
    kept: dict[int, int] = {}
    by_user = {u: m for m, u in pairs.items()}
    for u in topological_order(user.parents):
        if u not in by_user:
            continue
        m = by_user[u]
        mapped_users = {uu for uu in kept.values()}
        up = next((k for k in ancestors(user.parents, u)[1:] if k in mapped_users), None)
        if up is not None:
            m_up = next(mm for mm, uu in kept.items() if uu == up)
            if m_up not in ancestors(model.parents, m)[1:]:
                notes.append(f"{user.joint_names[u]} -> {model.joint_names[m]} dropped: its rig ancestor "
                             f"{user.joint_names[up]} maps to {model.joint_names[m_up]}, not an ancestor of it")
                continue
        elif m != model.root and model.root in kept:
            notes.append(f"{user.joint_names[u]} -> {model.joint_names[m]} dropped: it is not below the rig's "
                         f"joint mapped to the root")
            continue
        kept[m] = u
    return kept


def joint_map_from_dict(mapping: Mapping, user: Skeleton, model: Skeleton, source: str = "dict") -> JointMap:
    """A map from ``{"user joint": "model joint" | None}``.

    Raises:
        RigError: naming the ``source`` and the joint: a user joint the rig lacks, a model joint the model lacks,
            two user joints on one model joint, a value that is not a name or null, no user joint on the model's
            root, or pairs that break the tree's order.
    """
    where = f"{source}: " if source not in ("dict", "") else "joint map: "
    if not isinstance(mapping, Mapping):
        raise RigError(f"{where}a joint map must be a JSON object {{\"user joint\": \"model joint\", ...}}, got "
                       f"{type(mapping).__name__}")
    pairs: dict[str, str] = {}
    seen: dict[str, str] = {}
    for u, m in mapping.items():
        if not isinstance(u, str):
            raise RigError(f"{where}joint names must be strings, got {u!r}")
        if u not in user.joint_names:
            close = difflib.get_close_matches(u, user.joint_names, n=3)
            raise RigError(f"{where}the rig has no joint {u!r}" + (f" (did you mean {', '.join(map(repr, close))}?)"
                                                                   if close else "")
                           + f"; its joints are {_names(user.joint_names, 40)}")
        if m is None:
            continue
        if not isinstance(m, str):
            raise RigError(f"{where}{u!r} maps to {m!r}: expected a model joint name or null")
        if m not in model.joint_names:
            close = difflib.get_close_matches(m, model.joint_names, n=3)
            raise RigError(f"{where}{u!r} maps to {m!r}, which the model's skeleton {model.name!r} does not have"
                           + (f" (did you mean {', '.join(map(repr, close))}?)" if close else "")
                           + f"; its joints are {_names(model.joint_names, 40)}")
        if m in seen:
            raise RigError(f"{where}{seen[m]!r} and {u!r} both map to model joint {m!r}; one model joint takes one "
                           "rig joint (map the other to null: it is carried along)")
        seen[m] = u
        pairs[u] = m
    root = model.joint_names[model.root]
    if root not in seen:
        raise RigError(f"{where}no rig joint maps to the model's root {root!r}; add \"<your hips joint>\": "
                       f"{json.dumps(root)}")
    by_model = {model.index(m): user.index(u) for u, m in pairs.items()}
    notes: list[str] = []
    kept = _keep_tree_order(by_model, user, model, notes)
    if len(kept) != len(by_model):
        raise RigError(f"{where}{notes[0]}")
    return JointMap(user, model, pairs, source)


def _nearest_mapped(parents: Sequence[int], mapped: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For every joint, the nearest mapped joint above it (its parent, else the parent's, ...) and the first mapped
    one found breadth first below it (-1: none), in two passes over the tree: linear in the joints, where a walk
    from every joint would cost joints x depth (an uploaded rig may be thousands deep)."""
    order = topological_order(parents)  # breadth first from the root, children in index order
    above = np.full(len(parents), -1, np.int64)
    for j in order:
        p = parents[j]
        if p >= 0:
            above[j] = p if mapped[p] else above[p]
    # Breadth first below j visits j's descendants in the tree's breadth-first order, so the first mapped one is
    # the mapped descendant that comes first in `order`.
    rank = np.empty(len(parents), np.int64)
    rank[order] = np.arange(len(order))
    first = np.full(len(parents), len(parents), np.int64)  # rank of the first mapped joint below (J: none)
    for j in reversed(order):
        p = parents[j]
        if p >= 0:
            first[p] = min(first[p], rank[j] if mapped[j] else first[j])
    below = np.asarray(order + [-1], np.int64)[first]  # rank J is the -1 after the last joint
    return above, below


def load_joint_map_file(path: str | Path) -> dict:
    """The JSON object of a map file. Raises `RigError` naming the file when it is missing or not JSON."""
    path = Path(path)
    if not path.is_file():
        raise RigError(f"{path}: no such joint map file (joint_map takes 'auto', a JSON file or a dict)")
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (ValueError, OSError) as e:  # ValueError: not UTF-8
        raise RigError(f"{path}: not a JSON joint map ({e}); expected {{\"user joint\": \"model joint\", ...}}") \
            from None
    record = loads_record(text, path, 'JSON joint map {"user joint": "model joint", ...}', error=RigError)
    if not isinstance(record, dict):
        raise RigError(f"{path}: a joint map must be a JSON object {{\"user joint\": \"model joint\", ...}}, got "
                       f"{type(record).__name__}")
    return record


def resolve_joint_map(spec: "JointMap | str | Path | Mapping", user: Skeleton, model: Skeleton,
                      where: str = "") -> JointMap:
    """A `JointMap` from what ``joint_map=`` takes: ``"auto"``, a path to a JSON map file, a dict, or a map
    (checked to be for these two skeletons)."""
    if isinstance(spec, JointMap):
        if not (spec.user.same_structure(user) and spec.model.same_structure(model)):
            raise RigError(f"the joint map given is for rig {spec.user.name!r} and model {spec.model.name!r}, not "
                           f"{user.name!r} and {model.name!r}")
        return spec
    if isinstance(spec, str) and spec.strip().lower() == AUTO:
        return auto_joint_map(user, model, where)
    if isinstance(spec, (str, Path)):
        return joint_map_from_dict(load_joint_map_file(spec), user, model, source=str(spec))
    if isinstance(spec, Mapping):
        return joint_map_from_dict(spec, user, model)
    raise RigError(f"joint_map={spec!r}: expected 'auto', the path of a JSON map file, or a dict "
                   "{user joint: model joint}")


def describe_mismatch(user: Skeleton, model: Skeleton) -> str:
    """Which joints of a rig the model's skeleton lacks and the other way round (for refusal messages)."""
    extra = [n for n in user.joint_names if n not in model.joint_names]
    lacking = [n for n in model.joint_names if n not in user.joint_names]
    parts = []
    if extra:
        parts.append(f"joints the model's skeleton lacks: {_names(extra, 8)}")
    if lacking:
        parts.append(f"model joints the motion lacks: {_names(lacking, 8)}")
    if not parts:
        parts.append("the same joint names, other parents")
    return "; ".join(parts)
