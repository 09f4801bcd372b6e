"""One plain test per class of failure the fuzzing of issue #14 found: each input used to escape as another
exception, be accepted although broken, or be refused although valid; each is now read, or refused with the
project's error naming the file and the line or field."""

from __future__ import annotations

import io
import json
import shutil
import zipfile

import numpy as np
import pytest
from safetensors.torch import load_file, save_file

from fuzzlib import tiny_checkpoint, tiny_motion
from helpers import api_client
from motionsynth import checkpoint as ckpt
from motionsynth.cli import main
from motionsynth.errors import CheckpointError, FormatError
from motionsynth.formats import load
from motionsynth.formats.arrays import read_arrays, skeleton_from_json, write_npz
from motionsynth.formats.bvh import read_bvh, write_bvh
from motionsynth.synthesize import SHIPPED
from motionsynth.synthesize import load as load_synthesizer
from motionsynth.web import create_app


def cli(capsys, *argv):
    try:
        code = main([str(a) for a in argv])
    except SystemExit as e:  # argparse refuses a malformed argument with exit 2
        code = e.code
    out = capsys.readouterr()
    assert "Traceback" not in out.err
    return code, out.out, out.err


def last_line(err: str) -> str:
    return err.strip().splitlines()[-1]


# ---------------------------------------------------------------------------------------------- .npz / .npy
def test_npz_truncated_or_corrupt_archive(tmp_path):
    path = write_npz(tiny_motion(10), tmp_path / "clip.npz")
    raw = path.read_bytes()
    for name, data in (("cut.npz", raw[: len(raw) // 2]), ("empty.npz", b""), ("tail.npz", raw[:-5])):
        (tmp_path / name).write_bytes(data)
        with pytest.raises(FormatError, match="truncated or corrupt") as e:
            read_arrays(tmp_path / name)
        assert str(tmp_path / name) in str(e.value)
    # a flipped byte inside a compressed member: the CRC (or zlib) says so, as a FormatError naming the entry
    with zipfile.ZipFile(path) as z:
        info = z.getinfo("positions.npy")
    bad = bytearray(raw)
    bad[info.header_offset + 30 + len(info.filename) + info.compress_size // 2] ^= 0xFF
    (tmp_path / "crc.npz").write_bytes(bytes(bad))
    with pytest.raises(FormatError, match=r"crc\.npz: entry 'positions' is truncated or corrupt"):
        read_arrays(tmp_path / "crc.npz")
    np.save(tmp_path / "short.npy", tiny_motion(10).positions)
    (tmp_path / "short.npy").write_bytes((tmp_path / "short.npy").read_bytes()[:-12])
    with pytest.raises(FormatError, match="short.npy: not a readable numpy"):
        read_arrays(tmp_path / "short.npy", skeleton=tiny_motion(1).skeleton, fps=30)


def test_npy_header_that_numpys_parser_chokes_on(tmp_path):
    buf = io.BytesIO()
    np.save(buf, np.zeros((6, 7, 3), np.float32))
    raw = bytearray(buf.getvalue())
    raw[raw.index(b"(6,")] = ord("[")  # an unclosed bracket: numpy's header parser raises tokenize.TokenError
    (tmp_path / "header.npy").write_bytes(bytes(raw))
    with pytest.raises(FormatError, match=r"header\.npy: not a readable numpy"):
        read_arrays(tmp_path / "header.npy", skeleton=tiny_motion(1).skeleton, fps=30)
    with api_client(create_app(None, data_root=tmp_path)) as client:
        r = client.post("/api/motions", files={"file": ("header.npy", bytes(raw))})
    assert r.status_code == 400 and r.json()["detail"].startswith("file: header.npy is not a valid .npy"), r.text


def test_npz_object_arrays_are_refused_naming_the_file(tmp_path):
    np.savez(tmp_path / "objects.npz", positions=np.array([{"a": 1}, None], dtype=object))
    with pytest.raises(FormatError, match=r"objects\.npz: entry 'positions' is an object array, which needs pickle"):
        read_arrays(tmp_path / "objects.npz")
    np.save(tmp_path / "objects.npy", np.array([None], dtype=object), allow_pickle=True)
    with pytest.raises(FormatError, match=r"objects\.npy: .*pickle"):
        read_arrays(tmp_path / "objects.npy", skeleton=tiny_motion(1).skeleton, fps=30)


@pytest.mark.parametrize("entry, value, words", [
    ("fps", np.array("thirty"), "entry 'fps' must be one number"),
    ("fps", np.array([30.0, 60.0]), "entry 'fps' must be one number"),
    ("fps", np.array(float("nan")), "entry 'fps'"),
    ("fps", np.array(-30.0), "entry 'fps'"),
    ("fps", np.array(1e300), "outside"),
    ("skeleton", np.array(3.0), "entry 'skeleton' must be one string"),
    ("skeleton", np.array("[1, 2]"), "entry 'skeleton'"),
    ("skeleton", np.array("null"), "entry 'skeleton'"),
    ("skeleton", np.array("{not json"), "entry 'skeleton' is not valid JSON"),
    ("labels", np.array("[1, 2]"), "entry 'labels' must be a JSON object"),
    ("labels", np.array('{"action": null}'), "entry 'labels': label 'action'"),
    ("labels", np.array(5), "entry 'labels' must be one string"),
])
def test_npz_bad_fps_skeleton_or_labels_entry(tmp_path, entry, value, words):
    motion = tiny_motion(6)
    record = {"positions": motion.positions, "fps": np.array(30.0),
              "skeleton": np.array(json.dumps(motion.skeleton.to_dict())), "labels": np.array("{}"), entry: value}
    np.savez(tmp_path / "bad.npz", **record)
    with pytest.raises(FormatError, match=words) as e:
        read_arrays(tmp_path / "bad.npz")
    assert str(tmp_path / "bad.npz") in str(e.value)


def test_npz_zero_frame_array_is_refused(tmp_path):
    motion = tiny_motion(6)
    write_npz(motion, tmp_path / "ok.npz")
    np.savez(tmp_path / "empty.npz", positions=np.zeros((0, 7, 3), np.float32), fps=np.array(30.0),
             skeleton=np.array(json.dumps(motion.skeleton.to_dict())))
    with pytest.raises(FormatError, match=r"empty\.npz: positions \(0, 7, 3\) hold no frames"):
        read_arrays(tmp_path / "empty.npz")
    np.save(tmp_path / "empty.npy", np.zeros((0, 7, 3)))
    with pytest.raises(FormatError, match="no frames"):
        read_arrays(tmp_path / "empty.npy", skeleton=motion.skeleton, fps=30)
    assert read_arrays(tmp_path / "ok.npz").num_frames == 6


# ---------------------------------------------------------------------------------------------- skeleton JSON
NAMES = ["Hips", "Spine", "Head", "LeftUpLeg", "RightUpLeg"]
PARENTS = [-1, 0, 1, 0, 0]


def skeleton_file(tmp_path, value) -> object:
    path = tmp_path / "skeleton.json"
    path.write_text(json.dumps(value))
    return path


@pytest.mark.parametrize("value", [None, [], [{"joint_names": NAMES, "parents": PARENTS}], 3, "skeleton"])
def test_skeleton_json_top_level_null_or_list(tmp_path, value):
    path = skeleton_file(tmp_path, value)
    with pytest.raises(FormatError, match="a skeleton JSON must be an object") as e:
        skeleton_from_json(path)
    assert str(path) in str(e.value)


@pytest.mark.parametrize("parents, words", [
    (None, "field 'parents' must be a list"), ("-1 0 1 0 0", "field 'parents' must be a list"),
    (["-1", "0", "1", "0", "0"], "joint indices must be whole numbers"), ([-1, 0, 1, 0, 9], "missing parent index 9"),
    ([-1, 0, 1, 0, 0.5], "joint indices must be whole numbers"), ([-1, 0, 1, 0, True], "whole numbers")])
def test_skeleton_json_parents_null_strings_or_out_of_range(tmp_path, parents, words):
    path = skeleton_file(tmp_path, {"joint_names": NAMES, "parents": parents})
    with pytest.raises(FormatError, match=words) as e:
        skeleton_from_json(path, np.zeros((2, 5, 3)))
    assert str(path) in str(e.value)


def test_skeleton_json_names_shorter_than_parents(tmp_path):
    path = skeleton_file(tmp_path, {"joint_names": NAMES[:3], "parents": PARENTS})
    with pytest.raises(FormatError, match=r"5 parents for 3 joints") as e:
        skeleton_from_json(path, np.zeros((2, 3, 3)))
    assert str(path) in str(e.value)


def test_skeleton_json_without_a_root(tmp_path):
    for parents in ([0, 0, 1, 0, 0], [1, 0, 1, 0, 0]):
        path = skeleton_file(tmp_path, {"joint_names": NAMES, "parents": parents})
        with pytest.raises(FormatError, match="root|cyclic") as e:
            skeleton_from_json(path)
        assert str(path) in str(e.value)


def test_skeleton_json_nan_offsets_are_refused(tmp_path):
    offsets = [[0, 1, 0], [0, float("nan"), 0], [0, 1, 0], [0.1, -0.1, 0], [-0.1, -0.1, 0]]
    path = skeleton_file(tmp_path, {"joint_names": NAMES, "parents": PARENTS, "offsets": offsets})
    with pytest.raises(FormatError, match=r"offset of joint 1 \(Spine\) holds NaN") as e:
        skeleton_from_json(path)
    assert str(path) in str(e.value)


def test_skeleton_json_messages_name_the_file(tmp_path):
    path = skeleton_file(tmp_path, {"joint_names": NAMES, "parents": PARENTS, "offsets": [[0, 0, 0]]})
    np.save(tmp_path / "mine.npy", np.zeros((3, 5, 3), np.float32))
    with pytest.raises(FormatError) as e:
        read_arrays(tmp_path / "mine.npy", skeleton=path, fps=30)
    assert str(path) in str(e.value) and "offsets" in str(e.value)
    good = skeleton_file(tmp_path, {"joint_names": NAMES, "parents": PARENTS})
    assert read_arrays(tmp_path / "mine.npy", skeleton=good, fps=30).skeleton.parents == tuple(PARENTS)


# ---------------------------------------------------------------------------------------------- BVH
def deep_bvh(depth: int) -> str:
    parts = ["HIERARCHY", "ROOT j0", "{", "OFFSET 0 0 0", "CHANNELS 6 Xposition Yposition Zposition Zrotation "
             "Xrotation Yrotation"]
    for i in range(1, depth):
        parts += [f"JOINT j{i}", "{", "OFFSET 0 1 0", "CHANNELS 3 Zrotation Xrotation Yrotation"]
    parts += ["End Site", "{", "OFFSET 0 1 0", "}"] + ["}"] * depth
    row = " ".join(["0.5"] * (6 + 3 * (depth - 1)))
    return "\n".join(parts + ["MOTION", "Frames: 2", "Frame Time: 0.0333333", row, row]) + "\n"


def test_bvh_hierarchy_nested_1000_deep(tmp_path):
    path = tmp_path / "deep.bvh"
    path.write_text(deep_bvh(1000))
    motion = read_bvh(path)  # was RecursionError
    assert motion.num_joints == 1001 and motion.num_frames == 2
    again = read_bvh(write_bvh(motion, tmp_path / "again.bvh"))  # the writer's tree walks are loops too
    assert again.num_joints == 1001
    assert np.abs(again.positions - motion.positions).max() < 1e-3


def test_bvh_utf8_byte_order_mark(tmp_path):
    text = deep_bvh(3)
    (tmp_path / "plain.bvh").write_text(text)
    (tmp_path / "bom.bvh").write_bytes(b"\xef\xbb\xbf" + text.replace("\n", "\r\n").encode())
    np.testing.assert_array_equal(read_bvh(tmp_path / "bom.bvh").positions, read_bvh(tmp_path / "plain.bvh").positions)
    table = "\n".join(",".join(["0.1"] * 117) for _ in range(3))
    (tmp_path / "bom.txt").write_bytes(b"\xef\xbb\xbf" + table.encode())
    assert load(tmp_path / "bom.txt").num_frames == 3


@pytest.mark.parametrize("frame_time", ["1e-300", "1e-05", "1e300", "1000"])
def test_bvh_absurd_frame_time(tmp_path, frame_time):
    path = tmp_path / "rate.bvh"
    path.write_text(deep_bvh(2).replace("Frame Time: 0.0333333", f"Frame Time: {frame_time}"))
    with pytest.raises(FormatError, match=rf"rate\.bvh: line \d+: Frame Time {frame_time} s means .* frames per "
                                          r"second, outside"):
        read_bvh(path)


def test_bvh_repeated_offset_or_channels_line(tmp_path):
    text = deep_bvh(2)
    for line in ("OFFSET 0 1 0", "CHANNELS 3 Zrotation Xrotation Yrotation"):
        path = tmp_path / "twice.bvh"
        path.write_text(text.replace(line, f"{line}\n{line}", 1))
        with pytest.raises(FormatError, match=r"line \d+: a second (OFFSET|CHANNELS)"):
            read_bvh(path)


# ---------------------------------------------------------------------------------------------- checkpoints
@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    return tiny_checkpoint(tmp_path_factory.mktemp("tiny") / "ck")


def with_record(tiny, tmp_path, change):
    folder = tmp_path / "ck"
    shutil.copytree(tiny, folder)
    record = json.loads((folder / ckpt.RECORD_FILE).read_text())
    record = change(record)
    (folder / ckpt.RECORD_FILE).write_text(json.dumps(record))
    return folder


@pytest.mark.parametrize("value", [[], None, 3, "record"])
def test_checkpoint_record_that_is_a_list_or_null(tiny, tmp_path, value):
    folder = with_record(tiny, tmp_path, lambda r: value)
    with pytest.raises(CheckpointError, match="is not a motionsynth-checkpoint record") as e:
        load_synthesizer(folder)
    assert str(folder / ckpt.RECORD_FILE) in str(e.value)
    with pytest.raises(CheckpointError):
        ckpt.load_record(folder)


@pytest.mark.parametrize("change, words", [
    (lambda r: {k: v for k, v in r.items() if k != "fps"}, "field fps: Field required"),
    (lambda r: {**r, "fps": "thirty"}, "field fps"), (lambda r: {**r, "fps": None}, "field fps"),
    (lambda r: {**r, "fps": [30]}, "field fps")])
def test_checkpoint_fps_missing_or_not_a_number(tiny, tmp_path, change, words):
    folder = with_record(tiny, tmp_path, change)
    with pytest.raises(CheckpointError, match=words) as e:
        load_synthesizer(folder)
    assert str(folder) in str(e.value)


@pytest.mark.parametrize("value", [[], None, "cpu"])
def test_checkpoint_config_that_is_not_an_object(tiny, tmp_path, value):
    folder = with_record(tiny, tmp_path, lambda r: {**r, "config": value})
    with pytest.raises(CheckpointError, match="field config"):
        load_synthesizer(folder)


@pytest.mark.parametrize("field, value", [("window", "32"), ("widths", "ab"), ("widths", [8, "8"]),
                                          ("latent_channels", 4.5), ("use_aam", 1), ("num_actions", None),
                                          ("attention_heads", 3), ("widths", [2**63, 8]),
                                          ("latent_channels", 10**6), ("num_joints", 10**400)])
def test_checkpoint_model_field_of_a_wrong_type(tiny, tmp_path, field, value):
    def change(r):
        r["config"]["model"][field] = value
        return r

    folder = with_record(tiny, tmp_path, change)
    with pytest.raises(CheckpointError, match=f"field config.model.{field}|model.widths") as e:
        load_synthesizer(folder)
    assert str(folder) in str(e.value)


def test_checkpoint_nan_weights_are_refused_naming_the_tensor(tiny, tmp_path):
    folder = tmp_path / "ck"
    shutil.copytree(tiny, folder)
    tensors = load_file(folder / ckpt.MODEL_FILE)
    name = sorted(k for k, v in tensors.items() if v.is_floating_point())[3]
    tensors[name] = tensors[name].clone().fill_(float("nan"))
    save_file(tensors, folder / ckpt.MODEL_FILE)
    with pytest.raises(CheckpointError, match=rf"tensor '{name}' holds NaN or infinite values"):
        load_synthesizer(folder)


@pytest.mark.parametrize("change, words", [
    (lambda r: {**r, "fps": -30}, "field fps"), (lambda r: {**r, "fps": 0}, "field fps"),
    (lambda r: {**r, "fps": float("nan")}, "field fps"), (lambda r: {**r, "window": 0}, "field window"),
    (lambda r: {**r, "window": 64}, "field window: 64, but the network's window"),
    (lambda r: {**r, "config": {**r["config"], "model": {**r["config"]["model"], "window": 0}}},
     "field config.model.window"),
    (lambda r: {**r, "config": {**r["config"], "model": {**r["config"]["model"], "window": 16}}},
     "field config.model.window")])
def test_checkpoint_negative_fps_or_zero_window(tiny, tmp_path, change, words):
    folder = with_record(tiny, tmp_path, change)
    with pytest.raises(CheckpointError, match=words):
        load_synthesizer(folder)


def test_tiny_and_shipped_checkpoints_still_load(tiny):
    synth = load_synthesizer(tiny)
    assert synth.window == 32 and synth.actions == ["walk", "run"]
    for name in ("cmu", "bandai"):
        folder = ckpt.resolve(SHIPPED[name])
        ckpt.validate_synthesis_record(ckpt.load_record(folder), folder)


# ---------------------------------------------------------------------------------------------- CLI
@pytest.fixture
def broken_folder(tmp_path):
    folder = tmp_path / "broken"
    folder.mkdir()
    (folder / "a.bvh").write_text("garbage")
    (folder / "b.bvh").write_text("HIERARCHY\n")
    (folder / "c.npz").write_bytes(b"PK\x03\x04 truncated")
    return folder


def test_cli_train_with_unusable_data(capsys, tmp_path, broken_folder, monkeypatch):
    monkeypatch.setenv("MOTIONSYNTH_DATA", str(tmp_path))
    (tmp_path / "empty").mkdir()
    for data, words in (("nonsense", "unknown dataset 'nonsense'"), (f"npz:{tmp_path / 'empty'}", "no train clips"),
                        (f"bvh:{broken_folder}", "no train clips")):
        code, _, err = cli(capsys, "train", "--data", data, "--out", tmp_path / "run")
        assert code == 2 and last_line(err).startswith("motionsynth train: error: ") and words in last_line(err)


def test_cli_train_bad_set_exits_2(capsys, tmp_path):
    for assignment, words in (("train.nope=1", "train has no field 'nope'"), ("nonsense", "expected model.FIELD"),
                              ("model.window=60", "divisible by 8"), ("train.lr=fast", "not a valid float")):
        code, _, err = cli(capsys, "train", "--set", assignment, "--out", tmp_path / "run")
        assert code == 2, err
        assert len(err.strip().splitlines()) == 1 and err.startswith("motionsynth train: error: --set")
        assert words in err


def test_cli_inspect_a_folder_of_only_broken_files(capsys, broken_folder):
    code, out, err = cli(capsys, "inspect", broken_folder)
    assert code == 2
    assert "skipped: 3 file(s)" in out and "a.bvh" in out
    assert err.strip() == (f"motionsynth inspect: error: {broken_folder}: no readable motion file: all 3 file(s) "
                           "were skipped (the list above gives each reason)")
    code, out, err = cli(capsys, "inspect", broken_folder, "--json")
    assert code == 2 and len(json.loads(out)["skipped"]) == 3 and "no readable motion file" in err


def test_cli_inspect_a_broken_npz_or_a_deep_bvh(capsys, tmp_path):
    raw = write_npz(tiny_motion(5), tmp_path / "clip.npz").read_bytes()
    (tmp_path / "broken.npz").write_bytes(raw[:100])
    code, _, err = cli(capsys, "inspect", tmp_path / "broken.npz")
    assert code == 2 and f"{tmp_path / 'broken.npz'}: not a readable numpy" in err
    (tmp_path / "deep.bvh").write_text(deep_bvh(1000))
    code, out, _ = cli(capsys, "inspect", tmp_path / "deep.bvh")
    assert code == 0 and "1001 (skeleton" in out


def test_cli_paths_the_system_refuses(capsys, tmp_path):
    long = "x" * 300  # longer than a file name may be: the system says ENAMETOOLONG
    for argv in (["inspect", long], ["export", tmp_path / "nothing.bvh", "--out", tmp_path / f"{long}.npz"],
                 ["train", "--data", f"npz:{tmp_path / long}", "--out", tmp_path / "run"]):
        code, _, err = cli(capsys, *argv)
        assert code == 2 and len(err.strip().splitlines()) == 1 and "error:" in err, err
    (tmp_path / "deep.bvh").write_text(deep_bvh(2))
    code, _, err = cli(capsys, "export", tmp_path / "deep.bvh", "--out", tmp_path / f"{long}.npz")
    assert code == 2 and "File name too long" in err
    with pytest.raises(FormatError, match="too long"):
        load(tmp_path / f"{long}.bvh")


def test_cli_error_naming_an_argument_with_control_characters_is_one_line(capsys):
    code, _, err = cli(capsys, "inspect", "clip\r\n\x1b[2J.bvh")
    assert code == 2 and err == "motionsynth inspect: error: clip\\r\\n\\x1b[2J.bvh: no such file or folder\n"


def test_a_negative_seed_with_a_mask_text_is_refused():
    """Found by the fuzz suite: a negative seed reached np.random.default_rng, whose ValueError escaped."""
    from motionsynth.errors import MotionsynthError
    from motionsynth.masks import parse_mask

    with pytest.raises(MotionsynthError, match="seed"):
        parse_mask("predict:4", 10, tiny_motion(1).skeleton, rng=-1)


def test_a_seed_beyond_63_bits_is_refused(capsys, tiny, tmp_path):
    """Found by the fuzz suite: a --seed from 2**63 up reached torch.Generator.manual_seed and overflowed."""
    code, _, err = cli(capsys, "generate", "--action", "walk", "--seconds", "0.5", "--seed", str(2**64),
                       "--checkpoint", tiny, "--render", "none", "--quiet", "--out", tmp_path / "out")
    assert code == 2 and "--seed" in err


# ---------------------------------------------------------------------------------------------- server
def test_server_strict_types_in_requests(tmp_path):
    class Double:
        actions, styles, fps, window = ("walk",), (), 30.0, 32
        skeleton = tiny_motion(1).skeleton

        def complete(self, motion, mask, **kw):
            return [motion]

        def generate(self, action, **kw):
            return [tiny_motion(kw.get("frames", 10))]

    with api_client(create_app(Double(), data_root=tmp_path)) as client:
        buf = io.BytesIO()
        write_npz(tiny_motion(10), tmp_path / "m.npz")
        buf.write((tmp_path / "m.npz").read_bytes())
        motion_id = client.post("/api/motions", files={"file": ("m.npz", buf.getvalue())}).json()["id"]
        for body, field in (({"motion_id": motion_id, "mask": "predict:4", "samples": "3"}, "samples"),
                            ({"motion_id": motion_id, "mask": "predict:4", "seed": "1"}, "seed"),
                            ({"motion_id": motion_id, "mask": "predict:4", "samples": 2.5}, "samples"),
                            ({"action": "walk", "frames": "10"}, "frames"),
                            ({"motion_id": motion_id, "mask": [[1] * 7] * 10}, "mask")):
            r = client.post("/api/jobs", json=body)
            assert r.status_code == 422 and r.json()["detail"].startswith(field), r.text
        r = client.post("/api/masks", json={"motion_id": motion_id, "spec": "predict:4", "seed": True})
        assert r.status_code == 422 and r.json()["detail"].startswith("seed")
        ok = client.post("/api/jobs", json={"motion_id": motion_id, "mask": "predict:4", "samples": 3})
        assert ok.status_code == 202, ok.text

