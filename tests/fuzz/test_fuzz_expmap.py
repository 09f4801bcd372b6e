"""Fuzzing the exp-map text readers (CMU-Mocap, 117 columns; Human3.6M, 99): valid tables in any spacing read
frame for frame; short rows, junk, NaN, overflowing values and empty files are refused naming the file and line;
random mutations are one or the other."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fuzzlib import cases, fresh, outcome
from motionsynth.formats import detect_format, load

COLUMNS = {"cmu": 117, "h36m": 99}


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    return tmp_path_factory.mktemp("expmap")


@st.composite
def tables(draw, max_frames: int = 4) -> dict:
    kind = draw(st.sampled_from(sorted(COLUMNS)))
    C = COLUMNS[kind]
    T = draw(st.integers(1, max_frames))
    value = st.floats(-3, 3, allow_nan=False).map(lambda v: round(v, 5))
    rows = [draw(st.lists(value, min_size=C, max_size=C)) for _ in range(T)]
    fmt = draw(st.sampled_from(["{:g}", "{:.6f}", "{:e}", "{:+.3f}"]))
    sep = draw(st.sampled_from([",", ", ", " ,", "\t", ",\t"]))
    nl = draw(st.sampled_from(["\n", "\r\n"]))
    lines = [sep.join(fmt.format(v) for v in row) + draw(st.sampled_from(["", ",", " "])) for row in rows]
    if draw(st.booleans()):
        lines.insert(draw(st.integers(0, len(lines))), "")  # a blank line anywhere is skipped
    text = nl.join(lines) + draw(st.sampled_from([nl, "", nl + nl]))
    if draw(st.booleans()):
        text = "\ufeff" + text
    return {"kind": kind, "text": text, "frames": T, "rows": np.array(rows)}


def write(folder, table_or_text, kind="x"):
    path = fresh(folder, f"{kind}.txt")
    path.write_bytes((table_or_text if isinstance(table_or_text, str) else table_or_text["text"]).encode("utf-8"))
    return path


@cases(50)
@given(table=tables())
def test_valid_tables_read_frame_for_frame(folder, table):
    path = write(folder, table)
    motion = outcome("expmap", lambda: load(path), valid=True)
    assert motion.num_frames == table["frames"]
    assert motion.format == {"cmu": "cmu-expmap", "h36m": "h36m-expmap"}[table["kind"]]
    assert motion.num_joints == {"cmu": 38, "h36m": 32}[table["kind"]]


BAD_VALUES = ["nan", "NaN", "inf", "-inf", "1e999", "x", "0x10", "1.2.3", "--1", "e5", "1e", "\u00e9"]


@cases(80)
@given(table=tables(), data=st.data(), op=st.sampled_from(["bad value", "short row", "long row", "huge"]))
def test_broken_rows_name_their_line(folder, table, data, op):
    lines = table["text"].lstrip("\ufeff").splitlines()
    rows = [i for i, line in enumerate(lines) if line.strip()]
    i = data.draw(st.sampled_from(rows))
    fields = [x for x in lines[i].replace("\t", ",").split(",") if x.strip()]
    k = data.draw(st.integers(0, len(fields) - 1))
    valid = False
    if op == "bad value":
        fields[k] = data.draw(st.sampled_from(BAD_VALUES))
    elif op == "short row":
        del fields[k]
    elif op == "long row":
        fields.insert(k, "0.5")
    else:  # a value too large to be a motion: must not come out as inf or NaN positions
        fields[k] = data.draw(st.sampled_from(["1e300", "-1e308", "1e30", "3e38"]))
        valid = None  # a huge rotation is still a rotation; a huge translation overflows
    lines[i] = ",".join(fields)
    path = write(folder, "\n".join(lines) + "\n", table["kind"])
    reader = table["kind"]  # the column count of the first line decides the reader: force it
    fmt = {"cmu": "cmu-expmap", "h36m": "h36m-expmap"}[reader]
    motion = outcome("expmap", lambda: load(path, format=fmt), valid=valid, where=str(path), line=True)
    if motion is not None:
        assert np.isfinite(motion.positions).all()


@cases(60)
@given(table=tables(max_frames=2), data=st.data())
def test_random_mutations_are_read_or_refused(folder, table, data):
    raw = bytearray(table["text"].encode("utf-8"))
    for _ in range(data.draw(st.integers(1, 5))):
        p = data.draw(st.integers(0, max(0, len(raw) - 1)))
        op = data.draw(st.sampled_from(["flip", "insert", "delete", "cut"]))
        if op == "flip" and raw:
            raw[p] = data.draw(st.sampled_from(list(b",.-+e0123456789 \t\n\r\x00") + [0xff, 0xc3]))
        elif op == "insert":
            raw[p:p] = data.draw(st.sampled_from([b",", b"\n", b"nan", b"1e400", b"\xef\xbb\xbf", b"\r", b",,"]))
        elif op == "delete":
            del raw[p:p + data.draw(st.integers(1, 20))]
        else:
            del raw[p:]
    path = fresh(folder, "mutated.txt")
    path.write_bytes(bytes(raw))
    motion = outcome("expmap", lambda: load(path), valid=None, where=str(path))
    if motion is not None:
        assert motion.num_frames >= 1 and np.isfinite(motion.positions).all()


@cases(20)
@given(raw=st.sampled_from([b"", b"\n\n", b"\xef\xbb\xbf", b"   \r\n", b"a,b,c\n", b"1,2,3\n"])
       | st.binary(max_size=64))
def test_empty_or_junk_text_is_refused(folder, raw):
    path = fresh(folder, "junk.txt")
    path.write_bytes(raw)
    outcome("expmap", lambda: detect_format(path) and load(path), valid=False, where=str(path))
