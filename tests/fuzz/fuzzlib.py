"""Shared pieces of the fuzz suite: the oracle every case goes through, the tally, and generators of valid inputs
(skeletons, motions, BVH text, a tiny checkpoint) that the tests then break.

The oracle (`outcome`): a case is either read correctly, or refused with the project's error (a
`MotionsynthError`) whose message names the file (and, where asked, the line or field). Any other exception is an
uncaught one; a case built to be broken that reads is a silent accept; a case built to be valid that is refused is a
valid input refused. Cases whose validity the generator cannot tell (random byte flips) pass ``valid=None``: either
outcome is fine, but only those two.
"""

from __future__ import annotations

import itertools
import json
import os
import re
from collections import defaultdict
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np
from hypothesis import settings
from hypothesis import strategies as st

from motionsynth.errors import MotionsynthError

PROFILE = os.environ.get("HYPOTHESIS_PROFILE", "ci")
if PROFILE not in ("ci", "long"):
    raise RuntimeError(f"HYPOTHESIS_PROFILE={PROFILE!r}: the fuzz suite has the profiles ci and long")
BASE_EXAMPLES = 40
LONG_SCALE = 20
_COUNTS = ("cases", "read", "refused", "uncaught", "silent_accepts", "valid_refused")
TALLY: dict[str, dict[str, int]] = defaultdict(lambda: dict.fromkeys(_COUNTS, 0))
_serial = itertools.count()


def cases(n: int) -> settings:
    """Hypothesis settings for a test of ``n`` examples in the ci profile (``LONG_SCALE`` times more in long), with
    no per-example deadline: what an example may cost is a benchmark's business, and a shared machine's load made
    Hypothesis's default 200 ms fail examples that pass alone."""
    return settings(max_examples=n if PROFILE == "ci" else n * LONG_SCALE, deadline=None)


def totals() -> dict[str, int]:
    return {k: sum(t[k] for t in TALLY.values()) for k in _COUNTS}


def fresh(folder: Path, name: str) -> Path:
    """A path in ``folder`` no other case used: ``folder/<n>-<name>``."""
    return Path(folder) / f"{next(_serial)}-{name}"


class SilentAccept(AssertionError):
    pass


class ValidRefused(AssertionError):
    pass


def outcome(target: str, fn: Callable[[], Any], *, valid: bool | None, where: Sequence[str] | str = (),
            line: bool = False, errors: tuple[type[BaseException], ...] = (MotionsynthError,)) -> Any:
    """Run one case: ``fn()``'s result, or None when it was refused with one of ``errors``.

    Args:
        target: the tally line it counts under (``bvh``, ``npz``, ...).
        valid: True for an input built valid (it must read), False for one built broken (it must be refused),
            None when the generator cannot tell.
        where: strings a refusal's message must contain (the file's path, a field name); one of them suffices.
        line: the message must also name a line (``line N``).
    """
    t = TALLY[target]
    t["cases"] += 1
    where = [where] if isinstance(where, str) else list(where)
    try:
        result = fn()
    except errors as e:
        message = str(e)
        if valid:
            t["valid_refused"] += 1
            raise ValidRefused(f"a valid input was refused: {type(e).__name__}: {message}") from e
        assert message.strip() and "\n" not in message.strip(), f"not one line: {message!r}"
        if where:
            assert any(w in message for w in where), f"the message names none of {where}: {message}"
        if line:
            assert re.search(r"\blines? \d+", message), f"the message names no line: {message}"
        t["refused"] += 1
        return None
    except AssertionError:
        raise
    except BaseException:
        t["uncaught"] += 1
        raise
    if valid is False:
        t["silent_accepts"] += 1
        raise SilentAccept(f"a broken input was accepted: {result!r}")
    t["read"] += 1
    return result


def count(target: str, kind: str) -> None:
    """Tally a case judged outside `outcome` (the CLI's exit codes, the web's status codes)."""
    TALLY[target]["cases"] += 1
    TALLY[target][kind] += 1


# ---------------------------------------------------------------------------------------------- skeletons, motions
NAME_CHARS = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.:-"
LIMB_WORDS = ("Hips", "Spine", "Head", "Neck", "LeftArm", "RightArm", "LeftUpLeg", "RightUpLeg", "LeftFoot",
              "RightFoot", "Hand_L", "Hand_R", "lfemur", "rtibia", "Chest", "joint")


@st.composite
def trees(draw, min_joints: int = 1, max_joints: int = 7) -> tuple[list[str], list[int]]:
    """Unique joint names and a parent list in which every parent precedes its child (root 0)."""
    n = draw(st.integers(min_joints, max_joints))
    parents = [-1] + [draw(st.integers(0, j - 1)) for j in range(1, n)]
    words = st.sampled_from(LIMB_WORDS) | st.text(NAME_CHARS, min_size=1, max_size=8)
    names = draw(st.lists(words, min_size=n, max_size=n, unique=True))
    return names, parents


finite = st.floats(-5.0, 5.0, allow_nan=False, allow_infinity=False, width=32)


@st.composite
def skeletons(draw, max_joints: int = 7):
    from motionsynth.skeleton import Skeleton, derive_parts

    names, parents = draw(trees(max_joints=max_joints))
    offsets = draw(st.lists(st.tuples(finite, finite, finite), min_size=len(names), max_size=len(names)))
    name = draw(st.text(NAME_CHARS, min_size=1, max_size=10))
    return Skeleton(name, names, parents, np.array(offsets, np.float32), derive_parts(names, parents))


@st.composite
def motions(draw, max_frames: int = 8, max_joints: int = 7):
    from motionsynth.motion import Motion

    sk = draw(skeletons(max_joints=max_joints))
    T = draw(st.integers(1, max_frames))
    values = draw(st.lists(finite, min_size=T * sk.num_joints * 3, max_size=T * sk.num_joints * 3))
    fps = draw(st.sampled_from([24.0, 25.0, 30.0, 50.0, 60.0, 120.0]) | st.floats(0.5, 1000.0))
    labels = draw(st.dictionaries(st.sampled_from(["action", "style", "subject", "take"]),
                                  st.text(max_size=8), max_size=3))
    return Motion(np.array(values, np.float32).reshape(T, sk.num_joints, 3), sk, fps, labels=labels)


# ---------------------------------------------------------------------------------------------- BVH text
@st.composite
def bvh_documents(draw, max_joints: int = 6, max_frames: int = 5) -> dict:
    """A valid BVH file as text, with what it should read as: ``{"text", "frames", "joints", "channels",
    "frame_time", "fps"}``. Layouts vary: channel orders, 3 or 6 channels, End Sites (zero or not), indentation,
    braces on the name's line, keyword case, CRLF, a byte-order mark, blank lines."""
    names, parents = draw(trees(max_joints=max_joints))
    n = len(names)
    children = [[c for c in range(n) if parents[c] == j] for j in range(n)]
    rot = ["Xrotation", "Yrotation", "Zrotation"]
    pos = ["Xposition", "Yposition", "Zposition"]
    chans = []
    for j in range(n):
        r = draw(st.permutations(rot))
        kind = draw(st.sampled_from(["6", "6mixed"] if j == 0 else ["3", "3", "6"]))
        if kind == "3":
            chans.append(list(r))
        elif kind == "6":
            chans.append(list(draw(st.permutations(pos))) + list(r))
        else:
            chans.append(list(draw(st.permutations(pos + rot))))
    num = st.floats(-60, 60, allow_nan=False).map(lambda v: round(v, 4))
    offsets = [draw(st.tuples(num, num, num)) for _ in range(n)]
    end_sites = {j: draw(st.sampled_from([(0.0, 0.0, 0.0), (0.0, 5.0, 0.0), (1.5, -2.0, 3.25)]))
                 for j in range(n) if not children[j]}  # every leaf ends in an End Site, as BVH writers do
    indent = draw(st.sampled_from(["  ", "\t", "", "    "]))
    same_line_brace = draw(st.booleans())
    kw = draw(st.sampled_from([str.upper, str.lower, str.title]))

    def key(word: str) -> str:
        return kw(word) if word != "End Site" else draw(st.sampled_from(["End Site", "END SITE", "end site"]))

    out = [kw("HIERARCHY")]
    stack = [(0, 0, False)]  # iterative, as the reader: depth first, closing braces
    while stack:
        j, depth, closing = stack.pop()
        pad = indent * depth
        if closing:
            out.append(f"{pad}}}")
            continue
        head = f"{pad}{key('ROOT') if j == 0 else key('JOINT')} {names[j]}"
        out += [head + " {"] if same_line_brace else [head, f"{pad}{{"]
        out.append(f"{pad}{indent}{key('OFFSET')} " + " ".join(f"{v:g}" for v in offsets[j]))
        out.append(f"{pad}{indent}{key('CHANNELS')} {len(chans[j])} " + " ".join(chans[j]))
        stack.append((j, depth, True))
        if j in end_sites:
            es = end_sites[j]
            inner = pad + indent
            out += [f"{inner}{key('End Site')}", f"{inner}{{", f"{inner}{indent}{key('OFFSET')} "
                    + " ".join(f"{v:g}" for v in es), f"{inner}}}"]
        stack.extend((c, depth + 1, False) for c in reversed(children[j]))
    T = draw(st.integers(1, max_frames))
    C = sum(len(c) for c in chans)
    value = st.floats(-180, 180, allow_nan=False).map(lambda v: round(v, 3))
    rows = [" ".join(f"{v:g}" for v in draw(st.lists(value, min_size=C, max_size=C))) for _ in range(T)]
    frame_time = draw(st.sampled_from([0.0333333, 0.008333, 0.04, 0.0166667, 1 / 30, 0.3])
                      | st.floats(2e-4, 50.0).map(lambda v: float(f"{v:.6g}")))
    out += [kw("MOTION"), f"Frames: {T}", f"Frame Time: {frame_time:.6g}"] + rows
    nl = draw(st.sampled_from(["\n", "\r\n"]))
    text = nl.join(out) + draw(st.sampled_from([nl, nl + nl, ""]))
    if draw(st.booleans()):
        text = "\ufeff" + text
    joints = n + sum(1 for es in end_sites.values() if any(es))
    return {"text": text, "frames": T, "joints": joints, "channels": C, "frame_time": float(f"{frame_time:.6g}"),
            "names": names}


@st.composite
def big_skeleton_documents(draw, max_size: int = 6000) -> dict:
    """A valid BVH file whose skeleton is deep (a chain up to ``max_size`` long, with a few short side branches)
    or wide (a root with up to ``max_size`` children), around the readers' limits, with its sizes as the limits
    count them: ``{"text", "shape", "entries", "depth", "channels"}`` (entries: ROOT, JOINT and End Site blocks;
    depth: levels, the ROOT being 1).

    The layout is built from a few drawn numbers and a seeded generator, not drawn joint by joint, so that a
    skeleton of thousands of joints stays within hypothesis's budget for one example.
    """
    shape = draw(st.sampled_from(["deep", "wide"]))
    size = draw(st.integers(1, 64) | st.integers(64, max_size) | st.sampled_from([255, 256, 257, 1023, 1024, 1025,
                                                                                   2047, 2048, 2049]))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    if shape == "deep":
        parents = [-1] + list(range(size - 1))
        for _ in range(int(rng.integers(0, 4)) if size > 1 else 0):  # short side branches off the chain
            parents.append(int(rng.integers(0, size)))
    else:
        parents = [-1] + [0] * (size - 1)
    n = len(parents)
    six = rng.random(n) < 0.2  # a few joints carry position channels too, as the Bandai-Namco files do
    six[0] = True
    ends = [j for j in range(n) if j not in set(parents[1:])]  # every leaf ends in an End Site
    children: list[list[int]] = [[] for _ in range(n)]
    for j, p in enumerate(parents[1:], start=1):
        children[p].append(j)
    out, level, depth, stack = ["HIERARCHY"], [0] * n, 0, [(0, False)]
    while stack:  # iterative, depth first, as the reader
        j, closing = stack.pop()
        if closing:
            out.append("}")
            continue
        level[j] = 1 if parents[j] < 0 else level[parents[j]] + 1
        chans = ("Xposition Yposition Zposition " if six[j] else "") + "Zrotation Xrotation Yrotation"
        out += [f"{'ROOT' if j == 0 else 'JOINT'} j{j}", "{", f"OFFSET 0 {0 if j == 0 else 1} 0",
                f"CHANNELS {6 if six[j] else 3} {chans}"]
        if j in ends:
            out += ["End Site", "{", "OFFSET 0 1 0", "}"]
            depth = max(depth, level[j] + 1)
        stack.append((j, True))
        stack.extend((c, False) for c in reversed(children[j]))
    channels = int(3 * n + 3 * six.sum())
    out += ["MOTION", "Frames: 2", "Frame Time: 0.0333333"] + [" ".join(["0"] * channels)] * 2
    return {"text": "\n".join(out) + "\n", "shape": shape, "entries": n + len(ends), "depth": depth,
            "channels": channels}


def write_text(path: Path, text: str) -> Path:
    path.write_bytes(text.encode("utf-8"))
    return path


# ---------------------------------------------------------------------------------------------- a tiny checkpoint
TINY_NAMES = ("Hips", "Spine", "Head", "LeftUpLeg", "LeftFoot", "RightUpLeg", "RightFoot")
TINY_PARENTS = (-1, 0, 1, 0, 3, 0, 5)
TINY_ACTIONS = ["walk", "run"]


def tiny_skeleton():
    from motionsynth.skeleton import Skeleton, derive_parts

    offsets = np.array([[0, 1, 0], [0, 0.3, 0], [0, 0.3, 0], [0.1, -0.1, 0], [0, -0.8, 0], [-0.1, -0.1, 0],
                        [0, -0.8, 0]], np.float32)
    return Skeleton("tiny7", TINY_NAMES, TINY_PARENTS, offsets, derive_parts(TINY_NAMES, TINY_PARENTS))


def tiny_motion(frames: int = 12):
    from motionsynth.motion import Motion

    sk = tiny_skeleton()
    rest = sk.rest_positions()
    t = np.arange(frames)[:, None, None] / 30.0
    pos = rest[None] + np.array([0.5, 0.0, 0.0], np.float32) * t + 0.02 * np.sin(7 * t + np.arange(7)[None, :, None])
    return Motion(pos.astype(np.float32), sk, 30.0, labels={"action": "walk"})


def tiny_checkpoint(folder: Path) -> Path:
    """A synthesis checkpoint of a tiny network (window 32, 7 joints, widths 8) written as training writes one:
    built here in milliseconds rather than copied from the shipped 9 MB ones."""
    import torch

    from motionsynth import checkpoint as ckpt
    from motionsynth.config import Config, ModelConfig
    from motionsynth.model import CVAE
    from motionsynth.representation import Representation

    sk = tiny_skeleton()
    cfg = Config(model=ModelConfig(window=32, num_joints=sk.num_joints, widths=(8, 8), latent_channels=4,
                                   num_actions=len(TINY_ACTIONS), num_styles=0, time_channels=4, attention_heads=2,
                                   disc_width=4, residual=True, generator_spectral_norm=False),
                 data="npz:tiny", fps=30.0, preset="cpu")
    torch.manual_seed(0)
    model = CVAE(cfg.model)
    rng = np.random.default_rng(0)
    windows = (sk.rest_positions()[None, None] + rng.normal(0, 0.05, (6, 32, sk.num_joints, 3))).astype(np.float32)
    rep = Representation.fit(windows, sk, root=0, canonical_heading=True, attached_limbs=True)
    record = {"config": cfg.to_dict(), "skeleton": sk.to_dict(), "representation": rep.to_dict(),
              "labels": {"action": list(TINY_ACTIONS)}, "fps": 30.0, "window": 32, "step": 0, "data": "npz:tiny",
              "code_revision": "fuzz"}
    json.dumps(record)  # plain JSON
    ckpt.save_checkpoint(folder, {f"model.{k}": v for k, v in model.state_dict().items()}, record)
    return folder


# ---------------------------------------------------------------------------------------------- JSON values
json_scalars = (st.none() | st.booleans() | st.integers(-10**6, 10**6) | st.sampled_from([2**63, -10**30, 10**400])
                | st.floats(allow_nan=True, allow_infinity=True) | st.text(max_size=12))
json_values = st.recursive(json_scalars, lambda inner: st.lists(inner, max_size=4)
                           | st.dictionaries(st.text(max_size=8), inner, max_size=4), max_leaves=12)
