"""Fuzzing skeleton JSON files (``--skeleton FILE`` for users' arrays) and skeleton records: valid trees read with
the structure they describe, every malformed one is refused naming the file (or the field) before anything, such
as body parts, is derived from it."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fuzzlib import cases, fresh, json_values, outcome, trees
from motionsynth.errors import SkeletonError
from motionsynth.formats.arrays import read_arrays, skeleton_from_json
from motionsynth.skeleton import Skeleton


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    return tmp_path_factory.mktemp("skeleton")


BREAKAGES = ["top-null", "top-list", "top-string", "parents-null", "parents-strings", "parent-range", "parent-float",
             "parent-bool", "names-shorter", "names-longer", "names-string", "name-null", "no-root", "two-roots",
             "cycle", "nan-offset", "inf-offset", "offset-short", "offsets-string", "parts-bad-index", "parts-string",
             "dup-names", "names-numbers", "missing-parents", "any-json"]


@st.composite
def skeleton_files(draw):
    """(JSON value, valid?, joint count): a valid record, one broken in a known way, or any JSON at all."""
    names, parents = draw(trees(max_joints=8))
    J = len(names)
    record: dict = {"joint_names": list(names), "parents": list(parents)}
    if draw(st.booleans()):
        record["name"] = draw(st.text(max_size=8))
    if draw(st.booleans()):
        coord = st.floats(-2, 2, allow_nan=False)
        record["offsets"] = [list(draw(st.tuples(coord, coord, coord))) for _ in range(J)]
    if draw(st.booleans()):
        record["parts"] = {"left_arm": [0], "torso": list(range(J))}
    broken = None if draw(st.booleans()) else draw(st.sampled_from(BREAKAGES))
    value: object = record
    if broken == "top-null":
        value = None
    elif broken == "top-list":
        value = [record]
    elif broken == "top-string":
        value = "skeleton"
    elif broken == "parents-null":
        record["parents"] = None
    elif broken == "parents-strings":
        record["parents"] = [str(p) for p in parents]
    elif broken == "parent-range":
        record["parents"][draw(st.integers(0, J - 1))] = draw(st.sampled_from([J, J + 5, -2, 10**9]))
    elif broken == "parent-float":
        if J < 2:
            record["parents"][0] = -0.5
        else:
            record["parents"][draw(st.integers(1, J - 1))] = 0.5
    elif broken == "parent-bool":
        record["parents"][draw(st.integers(0, J - 1))] = draw(st.booleans())
    elif broken == "names-shorter":
        record["joint_names"] = names[:-1]
    elif broken == "names-longer":
        record["joint_names"] = names + ["extra_joint_x"]
    elif broken == "names-string":
        record["joint_names"] = "".join(names)
    elif broken == "name-null":
        record["name"] = None
    elif broken == "no-root":
        record["parents"][0] = 0 if J == 1 else 1
    elif broken == "two-roots":
        if J == 1:
            record["parents"] = [-1, -1]
            record["joint_names"] = names + ["second_root_x"]
        else:
            record["parents"][draw(st.integers(1, J - 1))] = -1
    elif broken == "cycle":
        if J < 3:
            record["parents"][0] = 0
        else:
            record["parents"][1], record["parents"][2] = 2, 1
    elif broken in ("nan-offset", "inf-offset"):
        rows = record.setdefault("offsets", [[0.0, 0.0, 0.0] for _ in range(J)])
        rows[draw(st.integers(0, J - 1))][draw(st.integers(0, 2))] = float("nan" if broken[0] == "n" else "inf")
    elif broken == "offset-short":
        record["offsets"] = [[0.0, 0.0] for _ in range(J)]
    elif broken == "offsets-string":
        record["offsets"] = "0 0 0"
    elif broken == "parts-bad-index":
        record["parts"] = {"left_arm": [J + 3]}
    elif broken == "parts-string":
        record["parts"] = {"left_arm": "hand"}
    elif broken == "dup-names":
        if J == 1:
            record["joint_names"] = names * 2
            record["parents"] = [-1, 0]
        else:
            record["joint_names"][1] = names[0]
    elif broken == "names-numbers":
        record["joint_names"] = list(range(J))
    elif broken == "missing-parents":
        del record["parents"]
    elif broken == "any-json":
        value = draw(json_values)
    return value, broken is None, J


@cases(150)
@given(case=skeleton_files(), frames=st.integers(1, 4))
def test_skeleton_files_read_or_are_refused_naming_the_file(folder, case, frames):
    value, valid, J = case
    path = fresh(folder, "skeleton.json")
    path.write_text(json.dumps(value), encoding="utf-8")
    positions = np.linspace(-1, 1, frames * J * 3, dtype=np.float32).reshape(frames, J, 3)
    sk = outcome("skeleton", lambda: skeleton_from_json(path, positions), valid=valid, where=str(path))
    if sk is not None:
        assert sk.joint_names == tuple(value["joint_names"]) and sk.parents == tuple(value["parents"])
        assert np.isfinite(sk.offsets).all() and {"left_arm", "torso"} <= set(sk.parts)
        # and the array it describes reads with it
        arr = fresh(folder, "mine.npy")
        np.save(arr, positions)
        motion = outcome("skeleton", lambda: read_arrays(arr, skeleton=path, fps=30), valid=True)
        assert motion.skeleton.parents == sk.parents


@cases(40)
@given(raw=st.binary(max_size=80) | st.text(max_size=80).map(str.encode)
       | st.sampled_from([b"\xef\xbb\xbf{\"joint_names\": [\"a\"], \"parents\": [-1]}", b"[" * 5000, b"{" * 100]))
def test_skeleton_files_of_any_bytes(folder, raw):
    path = fresh(folder, "bytes.json")
    path.write_bytes(raw)
    valid = None if raw.startswith(b"\xef\xbb\xbf{") else False
    outcome("skeleton", lambda: skeleton_from_json(path), valid=valid, where=str(path))


@cases(80)
@given(value=json_values | st.fixed_dictionaries({"name": json_values, "joint_names": json_values,
                                                   "parents": json_values, "offsets": json_values},
                                                  optional={"parts": json_values}))
def test_skeleton_records_of_any_json(value):
    sk = outcome("skeleton", lambda: Skeleton.from_dict(value), valid=None, errors=(SkeletonError,))
    if sk is not None:
        assert len(sk.joint_names) == len(sk.parents) == len(sk.offsets) >= 1
        assert np.isfinite(sk.offsets).all()
