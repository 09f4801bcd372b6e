"""Fuzzing the BVH reader: valid files of every layout read; truncated, cut, repeated, garbled and absurd ones are
refused with a FormatError naming the file (and the line); random mutations are one or the other, never a crash."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fuzzlib import big_skeleton_documents, bvh_documents, cases, fresh, outcome, write_text
from motionsynth.formats import load
from motionsynth.errors import SizeLimitError
from motionsynth.formats.bvh import MAX_CHANNELS, read_bvh
from motionsynth.motion import MAX_FPS, MIN_FPS
from motionsynth.skeleton import MAX_DEPTH, MAX_JOINTS


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    return tmp_path_factory.mktemp("bvh")


def check_read(motion, doc) -> None:
    assert motion.num_frames == doc["frames"]
    assert motion.num_joints in (doc["joints"], doc["joints"] - 1)  # a static ROOT is left out
    assert motion.fps == pytest.approx(1.0 / doc["frame_time"], rel=1e-3)
    assert np.isfinite(motion.positions).all() and motion.positions.dtype == np.float32


@cases(60)
@given(doc=bvh_documents())
def test_valid_files_of_any_layout_read(folder, doc):
    path = write_text(fresh(folder, "valid.bvh"), doc["text"])
    motion = outcome("bvh", lambda: load(path), valid=True)
    check_read(motion, doc)


@cases(60)
@given(doc=bvh_documents(), data=st.data())
def test_a_truncated_file_is_refused(folder, doc, data):
    text = doc["text"]
    cut = data.draw(st.integers(0, len(text) - 1))
    body = text.rstrip()
    last_line = body.rfind("\n") + 1
    if cut >= len(body):
        valid = True  # only trailing blanks went
    elif cut > last_line and len(text[last_line:cut].split()) == doc["channels"]:
        valid = None  # the cut fell inside the last number of the last frame: a shorter number, no way to tell
    else:
        valid = False
    path = write_text(fresh(folder, "cut.bvh"), text[:cut])
    outcome("bvh", lambda: read_bvh(path), valid=valid, where=str(path))


@cases(60)
@given(doc=bvh_documents(), data=st.data(), op=st.sampled_from(["drop", "repeat"]))
def test_a_dropped_or_repeated_line_is_refused(folder, doc, data, op):
    lines = doc["text"].splitlines(keepends=True)
    candidates = [i for i, line in enumerate(lines) if line.strip().lstrip("\ufeff")]
    i = data.draw(st.sampled_from(candidates))
    changed = lines[:i] + ([] if op == "drop" else [lines[i], lines[i]]) + lines[i + 1:]
    if op == "repeat" and not lines[i].endswith("\n"):
        changed[i] = lines[i] + "\n"
    path = write_text(fresh(folder, f"{op}.bvh"), "".join(changed))
    outcome("bvh", lambda: read_bvh(path), valid=False, where=str(path))


BAD_NUMBERS = ["nan", "NaN", "inf", "-inf", "1e999", "x", "1,5", "--1", "0x10", "", "1.2.3", "e5"]


@cases(60)
@given(doc=bvh_documents(), data=st.data(), bad=st.sampled_from(BAD_NUMBERS),
       where_=st.sampled_from(["frame", "offset"]), extra=st.sampled_from(["replace", "remove", "add"]))
def test_a_garbled_number_names_its_line(folder, doc, data, bad, where_, extra):
    lines = doc["text"].splitlines(keepends=True)
    if where_ == "frame":
        rows = list(range(len(lines) - doc["frames"], len(lines)))
        rows = [i for i in rows if lines[i].strip()] or [i for i, line in enumerate(lines) if line.strip()][-1:]
    else:
        rows = [i for i, line in enumerate(lines) if line.strip().upper().startswith("OFFSET")]
    i = data.draw(st.sampled_from(rows))
    body, end = lines[i].rstrip("\r\n"), lines[i][len(lines[i].rstrip("\r\n")):]
    head, values = (body.split()[:1], body.split()[1:]) if where_ == "offset" else ([], body.split())
    k = data.draw(st.integers(0, len(values) - 1))
    if extra == "replace":
        values[k] = bad if bad else "x"
    elif extra == "remove":
        del values[k]
    else:
        values.insert(k, data.draw(st.sampled_from(["0", "1.5", bad or "x"])))
    lines[i] = " ".join(head + values) + end
    path = write_text(fresh(folder, "number.bvh"), "".join(lines))
    outcome("bvh", lambda: read_bvh(path), valid=False, where=str(path), line=True)


@cases(60)
@given(doc=bvh_documents(max_joints=3, max_frames=3), data=st.data(), header=st.sampled_from(["time", "frames"]))
def test_frame_time_and_frame_count_are_checked(folder, doc, data, header):
    text = doc["text"]
    if header == "time":
        value = data.draw(st.sampled_from(["0", "-0.033", "1e-300", "1e300", "nan", "inf", "abc", "1e-5", "150",
                                           "0.0333333", "0.001", "99", "1/30"])
                          | st.floats(1e-9, 1e9).map(lambda v: f"{v:.4g}"))
        try:
            ft = float(value)
            valid = bool(np.isfinite(ft) and ft > 0 and MIN_FPS <= 1.0 / ft <= MAX_FPS)
        except ValueError:
            valid = False
        text = text.replace(f"Frame Time: {doc['frame_time']:.6g}", f"Frame Time: {value}")
    else:
        value = data.draw(st.integers(-3, 8).map(str) | st.sampled_from(["2.0", "", "x", "99999999999999999999"]))
        valid = value == str(doc["frames"])
        text = text.replace(f"Frames: {doc['frames']}", f"Frames: {value}")
    path = write_text(fresh(folder, "header.bvh"), text)
    motion = outcome("bvh", lambda: read_bvh(path), valid=valid, where=str(path), line=True)
    if motion is not None:
        assert motion.num_frames == doc["frames"]


MUTATION_CHARS = st.sampled_from(list("{}0123456789.-+eE \t\n\r:") + ["\x00", "\u00e9", "\ufeff", "JOINT", "End Site",
                                                                      "CHANNELS 3", "OFFSET", "MOTION", "nan"])


@cases(80)
@given(doc=bvh_documents(max_joints=4, max_frames=3), data=st.data())
def test_random_mutations_are_read_or_refused(folder, doc, data):
    text = doc["text"]
    for _ in range(data.draw(st.integers(1, 4))):
        op = data.draw(st.sampled_from(["insert", "delete", "replace", "swap_lines", "bytes"]))
        p = data.draw(st.integers(0, max(0, len(text) - 1)))
        if op == "insert":
            text = text[:p] + data.draw(MUTATION_CHARS) + text[p:]
        elif op == "delete":
            text = text[:p] + text[p + data.draw(st.integers(1, 12)):]
        elif op == "replace":
            text = text[:p] + data.draw(MUTATION_CHARS) + text[p + 1:]
        elif op == "swap_lines":
            lines = text.splitlines(keepends=True)
            if len(lines) > 1:
                a, b = data.draw(st.integers(0, len(lines) - 1)), data.draw(st.integers(0, len(lines) - 1))
                lines[a], lines[b] = lines[b], lines[a]
                text = "".join(lines)
    raw = text.encode("utf-8")
    if data.draw(st.booleans()):  # bytes that are not UTF-8 at all
        p = data.draw(st.integers(0, max(0, len(raw) - 1)))
        raw = raw[:p] + data.draw(st.binary(min_size=1, max_size=4)) + raw[p:]
    path = fresh(folder, "mutated.bvh")
    path.write_bytes(raw)
    motion = outcome("bvh", lambda: read_bvh(path), valid=None, where=str(path))
    if motion is not None:
        assert motion.num_frames >= 1 and np.isfinite(motion.positions).all()


@cases(4)
@given(depth=st.integers(200, 1200), frames=st.integers(1, 3))
def test_hierarchies_thousands_deep_read(folder, depth, frames):
    parts = ["HIERARCHY", "ROOT j0", "{", "OFFSET 0 0 0", "CHANNELS 6 Xposition Yposition Zposition Zrotation "
             "Xrotation Yrotation"]
    for i in range(1, depth):
        parts += [f"JOINT j{i}", "{", "OFFSET 0 1 0", "CHANNELS 3 Zrotation Xrotation Yrotation"]
    parts += ["End Site", "{", "OFFSET 0 1 0", "}"] + ["}"] * depth
    row = " ".join(["1"] * (6 + 3 * (depth - 1)))
    text = "\n".join(parts + ["MOTION", f"Frames: {frames}", "Frame Time: 0.0333333"] + [row] * frames) + "\n"
    path = write_text(fresh(folder, "deep.bvh"), text)
    motion = outcome("bvh", lambda: read_bvh(path), valid=True)
    assert motion.num_joints == depth + 1 and motion.num_frames == frames


@cases(20)
@given(doc=big_skeleton_documents(), data=st.data())
def test_deep_and_wide_skeletons_read_within_the_limits_and_are_refused_past_them(folder, doc, data):
    """Skeletons thousands deep or wide, read with the default limits or with limits drawn around their own
    sizes: within every limit they read; past one they are refused with a SizeLimitError naming the file, the
    line and a limit the file is past."""
    limits = {}
    for key, size in (("max_joints", doc["entries"]), ("max_depth", doc["depth"]), ("max_channels", doc["channels"])):
        if data.draw(st.booleans()):
            limits[key] = data.draw(st.sampled_from([max(1, size - 1), size, size + 1]))
    effective = {"max_joints": MAX_JOINTS, "max_depth": MAX_DEPTH, "max_channels": MAX_CHANNELS} | limits
    past = [key for key, size in (("max_joints", doc["entries"]), ("max_depth", doc["depth"]),
                                  ("max_channels", doc["channels"])) if size > effective[key]]
    path = write_text(fresh(folder, f"{doc['shape']}.bvh"), doc["text"])
    # Refused only with the limits' own error (it starts with the file), naming a limit the file is past.
    motion = outcome("bvh", lambda: read_bvh(path, **limits), valid=not past, line=True,
                     where=[f"the limit is {key}=" for key in past], errors=(SizeLimitError,))
    if motion is not None:
        assert motion.num_frames == 2 and np.isfinite(motion.positions).all()


@cases(30)
@given(raw=st.binary(max_size=300) | st.text(max_size=300).map(lambda t: ("HIERARCHY\nROOT a\n{" + t).encode()))
def test_random_bytes_are_refused(folder, raw):
    path = fresh(folder, "random.bvh")
    path.write_bytes(raw)
    outcome("bvh", lambda: read_bvh(path), valid=False, where=str(path))
