"""The readers' limits on a skeleton's size (joints, nesting depth, channels): a file past one is refused at once,
with a `SizeLimitError` naming the file, the line and the limit; one within them reads; the limits are keyword
arguments of `read_bvh` and `read_arrays`."""

from __future__ import annotations

import re

import numpy as np
import pytest

from motionsynth import formats
from motionsynth.errors import FormatError, SizeLimitError
from motionsynth.formats.arrays import read_arrays, write_npz
from motionsynth.formats.bvh import MAX_CHANNELS, read_bvh
from motionsynth.motion import Motion
from motionsynth.skeleton import MAX_DEPTH, MAX_JOINTS, Skeleton, depth_of, derive_parts

ROOT = ["HIERARCHY", "ROOT j0", "{", "OFFSET 0 0 0", "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
        "Yrotation"]


def _with_motion(parts: list[str], channels: int, frames: int = 2) -> str:
    return "\n".join(parts + ["MOTION", f"Frames: {frames}", "Frame Time: 0.0333333"]
                     + [" ".join(["0"] * channels)] * frames) + "\n"


def chain_bvh(depth: int) -> str:
    """One chain of ``depth`` joints (and an End Site)."""
    parts = list(ROOT)
    for i in range(1, depth):
        parts += [f"JOINT j{i}", "{", "OFFSET 0 1 0", "CHANNELS 3 Zrotation Xrotation Yrotation"]
    parts += ["End Site", "{", "OFFSET 0 1 0", "}"] + ["}"] * depth
    return _with_motion(parts, 6 + 3 * (depth - 1))


def wide_bvh(joints: int, channels_each: int = 3) -> str:
    """A root with ``joints - 1`` children, each ending in an End Site."""
    names = " ".join(["Zrotation", "Xrotation", "Yrotation", "Xposition", "Yposition", "Zposition"][:channels_each])
    parts = list(ROOT)
    for i in range(1, joints):
        parts += [f"JOINT j{i}", "{", "OFFSET 0 1 0", f"CHANNELS {channels_each} {names}", "End Site", "{",
                  "OFFSET 0 1 0", "}", "}"]
    return _with_motion(parts + ["}"], 6 + channels_each * (joints - 1))


def refused_fast(path, limit: str, **kw) -> SizeLimitError:
    """The reader refuses ``path`` naming ``limit``, at the line where the limit is crossed: the work it does is
    bounded by the limit, not by the file (how long that takes: benchmarks/bench_limits.py)."""
    with pytest.raises(SizeLimitError) as caught:
        read_bvh(path, **kw)
    message = str(caught.value)
    stopped_at = int(re.search(r"line (\d+)", message).group(1))
    lines = path.read_text().count("\n")
    assert lines < 5000 or stopped_at < 0.6 * lines, f"{path.name}: refused at line {stopped_at} of {lines}"
    assert message.startswith(str(path)) and f"the limit is {limit}=" in message and "line " in message, message
    assert isinstance(caught.value, FormatError) and caught.value.limit == limit
    return caught.value


def test_a_5000_deep_chain_is_refused_where_it_crosses_max_depth(tmp_path):
    path = tmp_path / "deep.bvh"
    path.write_text(chain_bvh(5000))
    e = refused_fast(path, "max_depth")
    assert e.value == MAX_DEPTH and f"nests deeper than {MAX_DEPTH} levels" in str(e)


def test_a_100000_joint_skeleton_is_refused_where_it_crosses_max_joints(tmp_path):
    path = tmp_path / "wide.bvh"
    path.write_text(wide_bvh(100_000))
    e = refused_fast(path, "max_joints")
    assert e.value == MAX_JOINTS and f"over {MAX_JOINTS} joints" in str(e)


def test_the_limits_are_keyword_arguments(tmp_path):
    deep, wide = tmp_path / "deep.bvh", tmp_path / "wide.bvh"
    deep.write_text(chain_bvh(40))  # 40 joints and an End Site: 41 levels
    wide.write_text(wide_bvh(30, channels_each=6))  # 30 joints, 29 End Sites, 180 channels
    assert read_bvh(deep).num_joints == 41 and read_bvh(wide).num_joints == 59  # the defaults take them
    assert read_bvh(deep, max_depth=41).num_joints == 41
    assert refused_fast(deep, "max_depth", max_depth=40).value == 40
    assert read_bvh(wide, max_joints=59, max_channels=180).num_frames == 2
    assert "line " in str(refused_fast(wide, "max_joints", max_joints=58))
    assert "over 179 channels" in str(refused_fast(wide, "max_channels", max_channels=179))
    assert formats.load(deep, max_depth=41).num_joints == 41  # through formats.load too
    with pytest.raises(ValueError, match="max_depth must be a positive whole number"):
        read_bvh(deep, max_depth=0)
    assert MAX_CHANNELS == 6 * MAX_JOINTS


def test_the_array_reader_has_the_same_joint_and_depth_limits(tmp_path):
    J = 60
    names, parents = [f"j{i}" for i in range(J)], [-1] + list(range(J - 1))
    sk = Skeleton("chain60", names, parents, np.zeros((J, 3), np.float32), derive_parts(names, parents))
    path = write_npz(Motion(np.zeros((3, J, 3), np.float32), sk, 30.0), tmp_path / "chain.npz")
    assert depth_of(parents) == J and read_arrays(path).num_joints == J
    with pytest.raises(SizeLimitError, match=r"chain\.npz: the stored skeleton has 60 joints; the limit is "
                                             r"max_joints=59"):
        read_arrays(path, max_joints=59)  # refused before the stored record is built into a skeleton
    with pytest.raises(SizeLimitError, match="nests 60 levels deep; the limit is max_depth=10"):
        formats.load(path, max_depth=10)
