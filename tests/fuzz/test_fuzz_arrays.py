"""Fuzzing the .npz / .npy reader: motionsynth archives and users' arrays read back exactly; truncated archives,
flipped bytes, object arrays and bad entries (fps, skeleton, labels, mask, positions) are refused with a
FormatError naming the file (and the entry); nothing is ever unpickled."""

from __future__ import annotations

import io
import json

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fuzzlib import cases, fresh, json_values, motions, outcome, tiny_motion
from motionsynth.formats import load
from motionsynth.formats.arrays import read_arrays, write_npz
from motionsynth.motion import MAX_FPS, MIN_FPS


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    return tmp_path_factory.mktemp("arrays")


def same(a, b) -> None:
    np.testing.assert_array_equal(a.positions, b.positions)
    assert a.skeleton == b.skeleton and a.skeleton.parts == b.skeleton.parts
    assert a.fps == b.fps and a.labels == b.labels


@cases(50)
@given(motion=motions(), with_mask=st.booleans(), data=st.data())
def test_motionsynth_npz_round_trips(folder, motion, with_mask, data):
    mask = None
    if with_mask:
        mask = np.array(data.draw(st.lists(st.booleans(), min_size=motion.positions[..., 0].size,
                                           max_size=motion.positions[..., 0].size))).reshape(motion.positions.shape[:2])
    path = write_npz(motion, fresh(folder, "clip.npz"), mask=mask)
    back = outcome("npz", lambda: load(path), valid=True)
    same(back, motion)
    if mask is not None:
        np.testing.assert_array_equal(back.extras["mask"], mask)


@cases(40)
@given(motion=motions(), dtype=st.sampled_from(["float32", "float64", "float16", "int16", "int32"]),
       container=st.sampled_from(["npy", "npz-positions", "npz-single"]))
def test_users_arrays_read_with_a_skeleton_file(folder, motion, dtype, container):
    values = motion.positions.astype(dtype)
    sk_path = fresh(folder, "skeleton.json")
    sk_path.write_text(json.dumps({"joint_names": list(motion.skeleton.joint_names),
                                   "parents": list(motion.skeleton.parents)}))
    if container == "npy":
        path = fresh(folder, "mine.npy")
        np.save(path, values)
    else:
        path = fresh(folder, "mine.npz")
        np.savez(path, **({"positions": values} if container == "npz-positions" else {"whatever": values}))
    back = outcome("npz", lambda: read_arrays(path, skeleton=sk_path, fps=motion.fps), valid=True)
    np.testing.assert_array_equal(back.positions, values.astype(np.float32))
    assert back.skeleton.joint_names == motion.skeleton.joint_names and back.fps == motion.fps


def archive(kind: str) -> bytes:
    motion = tiny_motion(6)
    buf = io.BytesIO()
    if kind == "npz":
        record = {"positions": motion.positions, "fps": np.array(30.0),
                  "skeleton": np.array(json.dumps(motion.skeleton.to_dict())), "labels": np.array("{}")}
        np.savez_compressed(buf, **record)
    elif kind == "npz-stored":
        np.savez(buf, positions=motion.positions, fps=np.array(30.0),
                 skeleton=np.array(json.dumps(motion.skeleton.to_dict())))
    else:
        np.save(buf, motion.positions)
    return buf.getvalue()


ARCHIVES = {kind: archive(kind) for kind in ("npz", "npz-stored", "npy")}


def read_any(path, kind):
    sk = tiny_motion(1).skeleton
    return read_arrays(path, skeleton=sk, fps=30.0) if kind == "npy" else read_arrays(path)


@cases(60)
@given(kind=st.sampled_from(sorted(ARCHIVES)), data=st.data())
def test_a_truncated_archive_is_refused(folder, kind, data):
    raw = ARCHIVES[kind]
    cut = data.draw(st.integers(0, len(raw) - 1))
    path = fresh(folder, f"cut.{kind[:3]}")
    path.write_bytes(raw[:cut])
    outcome("npz", lambda: read_any(path, kind), valid=False, where=str(path))


@cases(80)
@given(kind=st.sampled_from(sorted(ARCHIVES)), data=st.data())
def test_flipped_inserted_or_deleted_bytes_are_refused_or_harmless(folder, kind, data):
    raw = bytearray(ARCHIVES[kind])
    for _ in range(data.draw(st.integers(1, 3))):
        p = data.draw(st.integers(0, len(raw) - 1))
        op = data.draw(st.sampled_from(["flip", "flip", "insert", "delete"]))
        if op == "flip":
            raw[p] ^= data.draw(st.integers(1, 255))
        elif op == "insert":
            raw[p:p] = data.draw(st.binary(min_size=1, max_size=8))
        else:
            del raw[p:p + data.draw(st.integers(1, 8))]
    path = fresh(folder, f"flipped.{kind[:3]}")
    path.write_bytes(bytes(raw))
    motion = outcome("npz", lambda: read_any(path, kind), valid=None, where=str(path))
    if motion is not None and kind != "npy":  # zip members carry a CRC: what reads is what was written
        same(motion, read_any_bytes(folder, ARCHIVES[kind], kind))
    if motion is not None:
        assert np.isfinite(motion.positions).all() and motion.num_frames >= 1


def read_any_bytes(folder, raw, kind):
    path = fresh(folder, f"orig.{kind[:3]}")
    path.write_bytes(raw)
    return read_any(path, kind)


# ---------------------------------------------------------------------------------------------- bad entries
def number_arrays():
    return st.one_of(
        st.floats(allow_nan=True, allow_infinity=True).map(np.array),
        st.integers(-10**6, 10**6).map(np.array),
        st.sampled_from([30.0, 60, 1e-300, 1e300, -30.0, 0.0, MIN_FPS, MAX_FPS, 0.009]).map(np.array),
        st.booleans().map(np.array),
        st.text(max_size=5).map(np.array),
        st.lists(st.floats(0, 100), min_size=0, max_size=3).map(lambda v: np.array(v, np.float64)),
        st.just(np.array(30 + 1j)),
    )


def valid_fps(a: np.ndarray) -> bool:
    if a.size != 1 or a.dtype.kind not in "iuf":
        return False
    v = float(a.reshape(()))
    return bool(np.isfinite(v) and v > 0 and MIN_FPS <= v <= MAX_FPS)


def json_entry(value) -> np.ndarray:
    return np.array(json.dumps(value))


def skeleton_records():
    base = tiny_motion(1).skeleton.to_dict()

    def broken(change):
        d = json.loads(json.dumps(base))
        change(d)
        return d

    changes = {
        "parents null": lambda d: d.update(parents=None),
        "parents strings": lambda d: d.update(parents=[str(p) for p in d["parents"]]),
        "parent out of range": lambda d: d["parents"].__setitem__(3, 99),
        "parent fractional": lambda d: d["parents"].__setitem__(2, 0.5),
        "names shorter": lambda d: d.update(joint_names=d["joint_names"][:-1]),
        "no root": lambda d: d["parents"].__setitem__(0, 1),
        "two roots": lambda d: d["parents"].__setitem__(2, -1),
        "cycle": lambda d: (d["parents"].__setitem__(1, 2), d["parents"].__setitem__(2, 1)),
        "nan offset": lambda d: d["offsets"][1].__setitem__(0, float("nan")),
        "short offset": lambda d: d["offsets"].__setitem__(1, [0.0, 1.0]),
        "offsets null": lambda d: d.update(offsets=None),
        "bad part": lambda d: d["parts"].update(left_arm=[0, 42]),
        "parts list": lambda d: d.update(parts=[1, 2]),
        "duplicate names": lambda d: d["joint_names"].__setitem__(1, d["joint_names"][0]),
        "name number": lambda d: d.update(name=7),
    }
    return st.one_of(
        st.sampled_from(sorted(changes)).map(lambda k: (broken(changes[k]), False)),
        st.sampled_from([None, [], [1, 2], 3, "skeleton", True]).map(lambda v: (v, False)),
        json_values.map(lambda v: (v, False)),
        st.just((base, True)),
        st.just((broken(lambda d: d.pop("parts")), True)),  # parts are optional in a record
    )


def valid_labels(v) -> bool:
    return isinstance(v, dict) and all(isinstance(x, (str, int, float)) and not isinstance(x, bool)
                                       for x in v.values())


@cases(120)
@given(entry=st.sampled_from(["fps", "skeleton", "labels", "mask", "positions", "format", "object"]), data=st.data())
def test_bad_entries_are_refused_naming_the_entry(folder, entry, data):
    motion = tiny_motion(5)
    record = {"positions": motion.positions, "fps": np.array(30.0),
              "skeleton": json_entry(motion.skeleton.to_dict()), "labels": json_entry({"action": "walk"}),
              "format": np.array("bvh")}
    if entry == "fps":
        record["fps"] = data.draw(number_arrays())
        valid = valid_fps(record["fps"])
    elif entry == "skeleton":
        value, valid = data.draw(skeleton_records())
        record["skeleton"] = json_entry(value) if data.draw(st.booleans()) or not valid else np.array(
            json.dumps(value).encode())
    elif entry == "labels":
        value = data.draw(json_values | st.dictionaries(st.text(max_size=5), st.text(max_size=5), max_size=3))
        record["labels"] = json_entry(value)
        valid = valid_labels(value)
    elif entry == "mask":
        shape = data.draw(st.sampled_from([(5, 7), (5, 6), (4, 7), (5,), (5, 7, 1)]))
        kind = data.draw(st.sampled_from(["bool", "01", "ints", "floats-nan", "strings"]))
        n = int(np.prod(shape))
        if kind == "bool":
            mask = np.array(data.draw(st.lists(st.booleans(), min_size=n, max_size=n)), bool)
        elif kind == "01":
            mask = np.array(data.draw(st.lists(st.sampled_from([0, 1]), min_size=n, max_size=n)), np.int8)
        elif kind == "ints":
            mask = np.array(data.draw(st.lists(st.integers(-2, 3), min_size=n, max_size=n)), np.int64)
        elif kind == "floats-nan":
            mask = np.full(n, np.nan)
        else:
            mask = np.array(["1"] * n)
        record["mask"] = mask.reshape(shape)
        valid = shape == (5, 7) and (kind in ("bool", "01") or kind == "ints" and np.isin(mask, (0, 1)).all())
    elif entry == "positions":
        shape = data.draw(st.sampled_from([(5, 7, 3), (0, 7, 3), (5, 7, 2), (5, 6, 3), (5, 0, 3), (35, 3),
                                           (5, 7, 3, 1)]))
        kind = data.draw(st.sampled_from(["float32", "float64-big", "nan", "int16", "bool", "complex", "strings"]))
        n = int(np.prod(shape))
        values = {"float32": np.linspace(-1, 1, n, dtype=np.float32), "float64-big": np.full(n, 1e39),
                  "nan": np.full(n, np.nan), "int16": np.arange(n, dtype=np.int16),
                  "bool": np.ones(n, bool), "complex": np.ones(n, complex), "strings": np.array(["1"] * n)}[kind]
        record["positions"] = values.reshape(shape)
        valid = shape == (5, 7, 3) and kind in ("float32", "int16")
    elif entry == "format":
        record["format"] = data.draw(st.sampled_from([np.array(3), np.array(["a", "b"]), np.array(""),
                                                      np.array("npz"), np.array(b"\xff\xfe")]))
        valid = record["format"].shape == () and record["format"].dtype.kind == "U"
    else:  # an object array: refused where it is read, never unpickled; ignored where it is not
        where_ = data.draw(st.sampled_from(["positions", "fps", "labels", "extra"]))
        record[where_] = np.array([{"__reduce__": "boom"}, 1], dtype=object)
        valid = where_ == "extra"
    path = fresh(folder, "entries.npz")
    with open(path, "wb") as f:
        np.savez(f, **record)  # object arrays are pickled by numpy's writer: the reader must refuse them
    back = outcome("npz", lambda: read_arrays(path), valid=valid, where=str(path))
    if back is not None:
        assert back.num_frames == 5 and np.isfinite(back.positions).all()
