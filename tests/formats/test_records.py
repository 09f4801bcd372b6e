"""JSON records beside motion files (Bandai-Namco label files, ``.labels.json``, joint maps): absurd nesting is
refused with the library's error naming the file, never a RecursionError."""

from __future__ import annotations

import time

import pytest

from motionsynth.errors import FormatError, RigError
from motionsynth.formats.bandai import labels as bandai_labels
from motionsynth.formats.bvh import read_labels_file
from motionsynth.formats.records import MAX_JSON_DEPTH, json_depth, loads_record
from motionsynth.rig import load_joint_map_file

DEEP = "[" * 200_000 + "]" * 200_000  # far past Python's recursion limit


@pytest.mark.parametrize("text, depth", [("1", 0), ('"[[{"', 0), ("[]", 1), ('{"a": [1, {"b": []}]}', 4),
                                         (r'["\"[[", [[]]]', 3), ("[[[", 3)])
def test_json_depth_counts_brackets_outside_strings(text, depth):
    assert json_depth(text) == depth


def test_loads_record_refuses_deep_nesting_at_once_naming_the_limit():
    start = time.perf_counter()
    with pytest.raises(FormatError, match=rf"x.json: not a label file: .* deeper than {MAX_JSON_DEPTH} levels"):
        loads_record(DEEP, "x.json", "label file")
    assert time.perf_counter() - start < 1.0
    nested = "[" * MAX_JSON_DEPTH + "]" * MAX_JSON_DEPTH
    assert json_depth(nested) == MAX_JSON_DEPTH and loads_record(nested, "x.json") is not None
    with pytest.raises(FormatError, match="x.json: not a JSON record"):
        loads_record("{", "x.json")


def bandai_layout(tmp_path):
    """A clip in ``data/`` with the ``cfg/`` label lists beside it, as the dataset ships them."""
    (tmp_path / "data").mkdir()
    (tmp_path / "cfg").mkdir()
    (tmp_path / "cfg" / "content_label.txt").write_text("dataset-2_walk\n")
    (tmp_path / "cfg" / "style_label.txt").write_text("dataset-2_normal\n")
    return tmp_path / "data" / "dataset-2_walk_normal_001.bvh"


def test_bandai_label_file_nested_absurdly_deep_is_a_format_error(tmp_path):
    clip = bandai_layout(tmp_path)
    clip.with_suffix(".json").write_text(DEEP)
    with pytest.raises(FormatError, match=r"dataset-2_walk_normal_001\.json: not a Bandai-Namco label file"):
        bandai_labels(clip)
    clip.with_suffix(".json").write_text('{"content": 0, "style": 0, "note": "[[[{{{"}')
    assert bandai_labels(clip) == {"action": "walk", "style": "normal"}


def test_labels_file_and_joint_map_nested_absurdly_deep_name_the_file(tmp_path):
    (tmp_path / "walk.labels.json").write_text('{"a": ' * 100_000)
    with pytest.raises(FormatError, match=r"walk\.labels\.json: not a JSON object of labels"):
        read_labels_file(tmp_path / "walk.bvh")
    (tmp_path / "map.json").write_text(DEEP)
    with pytest.raises(RigError, match=r"map\.json: not a JSON joint map"):
        load_joint_map_file(tmp_path / "map.json")
