"""Fuzzing checkpoints (`motionsynth.synthesize.load`) on a tiny checkpoint written here: records broken in a
known way (wrong types, missing or absurd fields, a broken skeleton or normaliser), truncated or flipped record and
weight files and NaN weights are refused with a CheckpointError naming the file (and the field or tensor); valid
variants load; whatever loads also synthesises (or refuses a request with the project's error)."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest
import torch
from hypothesis import given
from hypothesis import strategies as st
from safetensors.torch import load_file, save_file

from fuzzlib import TINY_ACTIONS, cases, fresh, json_values, outcome, tiny_checkpoint, tiny_motion
from motionsynth import checkpoint as ckpt
from motionsynth.errors import MotionsynthError
from motionsynth.synthesize import load


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    return tmp_path_factory.mktemp("checkpoints")


@pytest.fixture(scope="module")
def original(folder):
    return tiny_checkpoint(folder / "original")


def copy(original, folder):
    target = fresh(folder, "ck")
    shutil.copytree(original, target)
    return target


def record_of(path):
    return json.loads((path / ckpt.RECORD_FILE).read_text())


def write_record(path, record) -> None:
    (path / ckpt.RECORD_FILE).write_text(json.dumps(record))


def synthesises(synth) -> None:
    """A loaded checkpoint must serve requests: finite motions, or the project's error for the request."""
    try:
        out = synth.complete(tiny_motion(40), "predict:4", samples=1, seed=0)
        assert len(out) == 1 and np.isfinite(out[0].positions).all()
        action = synth.actions[0] if synth.actions else None
        gen = synth.generate(action=action, frames=10, samples=1, seed=0)
        assert np.isfinite(gen[0].positions).all()
    except MotionsynthError:
        pass


# ---------------------------------------------------------------------------------------------- records
def known_breakages():
    """(description, change(record)) pairs, each making the record unusable."""
    def setter(*path, value):
        def change(r):
            node = r
            for key in path[:-1]:
                node = node[key]
            node[path[-1]] = value
        return change

    def deleter(*path):
        def change(r):
            node = r
            for key in path[:-1]:
                node = node[key]
            del node[path[-1]]
        return change

    out = []
    for v in ("30", None, float("nan"), float("inf"), -30.0, 0.0, 1e300, True, [30.0], {}):
        out.append((f"fps={v!r}", setter("fps", value=v)))
    out.append(("no fps", deleter("fps")))
    for v in (0, "32", 16, 8, 64, True, 2.5, -32):
        out.append((f"window={v!r}", setter("window", value=v)))
    for key in ("config", "skeleton", "representation"):
        out.append((f"no {key}", deleter(key)))
        for v in ([], None, "x", 3):
            out.append((f"{key}={v!r}", setter(key, value=v)))
    model_values = {"window": ["32", 2.5, True, None, [32], 30, 0, 16], "num_joints": ["7", 6, 8, 0, None, 7.5],
                    "widths": ["ab", 8, [8], [8, "8"], [0, 8], [8, 8, 8], None], "latent_channels": [0, "4", 4.5, -1],
                    "num_actions": [3, 1, "2", -1, None], "num_styles": [1, "0", None], "time_channels": [0, "4", None],
                    "attention_heads": [3, 0, "2", None], "use_aam": [1, "true", None], "use_attention": [0, "yes"],
                    "residual": [1, None], "generator_spectral_norm": ["false"], "disc_width": ["4", None]}
    for field, values in model_values.items():
        for v in values:
            out.append((f"config.model.{field}={v!r}", setter("config", "model", field, value=v)))
    for field, v in (("betas", "ab"), ("betas", 5), ("lr", "fast"), ("two_branch", 1), ("steps", 1.5),
                     ("w_speed", 1.0), ("grad_clip", None)):
        out.append((f"config.train.{field}={v!r}", setter("config", "train", field, value=v)))
    out += [("config.model=[]", setter("config", "model", value=[])),
            ("config.fps='x'", setter("config", "fps", value="x")),
            ("config.data=3", setter("config", "data", value=3))]
    out += [("skeleton parents null", setter("skeleton", "parents", value=None)),
            ("skeleton parents strings", setter("skeleton", "parents", value=["-1", "0", "1", "0", "3", "0", "5"])),
            ("skeleton parent out of range", setter("skeleton", "parents", value=[-1, 0, 1, 0, 3, 0, 50])),
            ("skeleton no root", setter("skeleton", "parents", value=[1, 0, 1, 0, 3, 0, 5])),
            ("skeleton names short", setter("skeleton", "joint_names", value=["a", "b"])),
            ("skeleton offset nan", setter("skeleton", "offsets", 1, value=[float("nan"), 0, 0])),
            ("skeleton top list", setter("skeleton", value=[1, 2]))]
    rep = ("representation",)
    out += [("mean nan", setter(*rep, "normalizer", "mean", 0, 0, value=float("nan"))),
            ("mean string", setter(*rep, "normalizer", "mean", 0, 0, value="0")),
            ("mean short", setter(*rep, "normalizer", "mean", value=[[0.0, 0.0, 0.0]] * 6)),
            ("scale zero", setter(*rep, "normalizer", "scale", 1, 1, value=0.0)),
            ("scale negative", setter(*rep, "normalizer", "scale", 1, 1, value=-1.0)),
            ("scale inf", setter(*rep, "normalizer", "scale", 1, 1, value=float("inf"))),
            ("normalizer null", setter(*rep, "normalizer", value=None)),
            ("trajectory 7", setter(*rep, "trajectory_joint", value=7)),
            ("trajectory -1", setter(*rep, "trajectory_joint", value=-1)),
            ("trajectory str", setter(*rep, "trajectory_joint", value="0")),
            ("facing range", setter(*rep, "facing", value=[[0, 99]])),
            ("facing short", setter(*rep, "facing", value=[[0]])),
            ("facing str", setter(*rep, "facing", value="x")),
            ("rep parents", setter(*rep, "parents", value=[-1, 0]))]
    out += [("labels list", setter("labels", value=[])),
            ("labels action str", setter("labels", "action", value="walk")),
            ("labels action ints", setter("labels", "action", value=[1, 2])),
            ("labels action count", setter("labels", "action", value=["walk"])),
            ("labels action dup", setter("labels", "action", value=["walk", "walk"])),
            ("labels style count", setter("labels", "style", value=["normal"])),
            ("no labels", deleter("labels")),
            ("step -1", setter("step", value=-1)), ("step str", setter("step", value="0")),
            ("step float", setter("step", value=1.5)), ("dataset str", setter("dataset", value="cmu")),
            ("licence list", setter("licence", value=[1])), ("validation str", setter("validation", value={"a": 1})),
            ("format", setter("format", value="other")), ("version", setter("version", value=2)),
            ("no version", deleter("version"))]
    return out


BREAKAGES = known_breakages()
VALID_VARIANTS = [
    ("extra key", lambda r: r.update(something_new={"a": [1, 2]})),
    ("no window", lambda r: r.pop("window")),
    ("window null", lambda r: r.update(window=None)),
    ("no step", lambda r: r.pop("step")),
    ("fps int", lambda r: r.update(fps=30)),
    ("train lr int", lambda r: r["config"]["train"].update(lr=1)),
    ("unknown model field", lambda r: r["config"]["model"].update(some_future_switch=True)),
    ("licence", lambda r: r.update(licence={"name": "CC BY 4.0", "terms": "attribution"})),
    ("validation", lambda r: r.update(validation={"predict": {"model_mm": 12.5}})),
    ("skeleton without parts", lambda r: r["skeleton"].pop("parts")),
    ("rep without facing", lambda r: r["representation"].pop("facing")),
    ("rep parents empty", lambda r: r["representation"].update(parents=[])),
    ("style empty", lambda r: r["labels"].update(style=[])),
]


@cases(70)
@given(change=st.sampled_from(BREAKAGES))
def test_records_broken_in_known_ways_are_refused_naming_the_field(original, folder, change):
    name, apply = change
    path = copy(original, folder)
    record = record_of(path)
    apply(record)
    write_record(path, record)
    outcome("checkpoint", lambda: load(path), valid=False, where=str(path))


@cases(20)
@given(variant=st.sampled_from(VALID_VARIANTS))
def test_valid_record_variants_load_and_synthesise(original, folder, variant):
    path = copy(original, folder)
    record = record_of(path)
    variant[1](record)
    write_record(path, record)
    synth = outcome("checkpoint", lambda: load(path), valid=True)
    assert synth.actions == TINY_ACTIONS
    synthesises(synth)


def paths(value, prefix=()):
    """Every (path) into a JSON value, the value itself first."""
    yield prefix
    if isinstance(value, dict):
        for k, v in value.items():
            yield from paths(v, prefix + (k,))
    elif isinstance(value, list):
        for i, v in enumerate(value[:4]):
            yield from paths(v, prefix + (i,))


@cases(60)
@given(data=st.data())
def test_random_record_changes_load_and_synthesise_or_are_refused(original, folder, data):
    path = copy(original, folder)
    record = record_of(path)
    for _ in range(data.draw(st.integers(1, 3))):
        where = data.draw(st.sampled_from(list(paths(record))[1:]))
        node = record
        for key in where[:-1]:
            node = node[key]
        if data.draw(st.integers(0, 4)) == 0:
            del node[where[-1]]
        else:
            node[where[-1]] = data.draw(json_values)
    write_record(path, record)
    synth = outcome("checkpoint", lambda: load(path), valid=None, where=str(path))
    if synth is not None:
        synthesises(synth)


# ---------------------------------------------------------------------------------------------- bytes and weights
@cases(40)
@given(which=st.sampled_from([ckpt.RECORD_FILE, ckpt.MODEL_FILE]), data=st.data())
def test_truncated_files_are_refused(original, folder, which, data):
    path = copy(original, folder)
    raw = (path / which).read_bytes()
    (path / which).write_bytes(raw[:data.draw(st.integers(0, len(raw) - 1))])
    outcome("checkpoint", lambda: load(path), valid=False, where=str(path))


@cases(60)
@given(which=st.sampled_from([ckpt.RECORD_FILE, ckpt.MODEL_FILE]), data=st.data())
def test_flipped_bytes_load_and_synthesise_or_are_refused(original, folder, which, data):
    path = copy(original, folder)
    raw = bytearray((path / which).read_bytes())
    # Most of a weight file is weights: aim half the flips at its header (the first kilobytes).
    span = min(len(raw), 4096) if which == ckpt.MODEL_FILE and data.draw(st.booleans()) else len(raw)
    rnd = data.draw(st.randoms(use_true_random=False))  # uniform over the file (hypothesis favours small offsets)
    for _ in range(data.draw(st.integers(1, 4))):
        raw[rnd.randrange(span)] ^= data.draw(st.integers(1, 255))
    (path / which).write_bytes(bytes(raw))
    synth = outcome("checkpoint", lambda: load(path), valid=None, where=str(path))
    if synth is not None:
        synthesises(synth)


@cases(30)
@given(data=st.data(), bad=st.sampled_from([float("nan"), float("inf"), float("-inf")]))
def test_nan_or_infinite_weights_are_refused_naming_the_tensor(original, folder, data, bad):
    path = copy(original, folder)
    tensors = load_file(path / ckpt.MODEL_FILE)
    name = data.draw(st.sampled_from(sorted(k for k, v in tensors.items() if v.is_floating_point())))
    t = tensors[name].clone()
    t.view(-1)[data.draw(st.integers(0, t.numel() - 1))] = bad
    tensors[name] = t
    save_file(tensors, path / ckpt.MODEL_FILE)
    outcome("checkpoint", lambda: load(path), valid=False, where=name)
    with pytest.raises(MotionsynthError, match=str(path)):
        load(path)
    assert torch.isfinite(load_file(original / ckpt.MODEL_FILE)[name]).all()
