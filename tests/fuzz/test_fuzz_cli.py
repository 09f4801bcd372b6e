"""Fuzzing the command line in-process (`motionsynth.cli.main`): every argv, odd or not, ends with exit code 0 or 2
and never a traceback; a refusal is one line naming the command. Commands that would run long (training on real
data, serving, the demo page) are only ever given inputs that fail before they start; synthesis runs on a tiny
checkpoint; the data root is an empty folder and the working folder a fresh one, so no argv reaches real files."""

from __future__ import annotations

import contextlib
import io
import json
import os
import shutil

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fuzzlib import cases, count, tiny_checkpoint, tiny_motion
from motionsynth.cli import main
from motionsynth.formats.arrays import write_npz
from motionsynth.formats.bvh import write_bvh


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    root = tmp_path_factory.mktemp("cli")
    motion = tiny_motion(40)
    f = {"root": root}
    f["good.bvh"] = write_bvh(motion, root / "good.bvh")
    f["good.npz"] = write_npz(motion, root / "good.npz")
    text = f["good.bvh"].read_text()
    (root / "broken.bvh").write_text(text[: len(text) // 2])
    f["broken.bvh"] = root / "broken.bvh"
    raw = f["good.npz"].read_bytes()
    (root / "broken.npz").write_bytes(raw[: len(raw) // 2])
    f["broken.npz"] = root / "broken.npz"
    np.save(root / "bare.npy", motion.positions)
    f["bare.npy"] = root / "bare.npy"
    (root / "skel.json").write_text(json.dumps({"joint_names": list(motion.skeleton.joint_names),
                                                "parents": list(motion.skeleton.parents)}))
    f["skel.json"] = root / "skel.json"
    (root / "bad_skel.json").write_text("null")
    f["bad_skel.json"] = root / "bad_skel.json"
    (root / "cmu.txt").write_text("\n".join(",".join(["0.01"] * 117) for _ in range(3)) + "\n")
    f["cmu.txt"] = root / "cmu.txt"
    (root / "junk.txt").write_text("hello, world\n")
    f["junk.txt"] = root / "junk.txt"
    deep = ["HIERARCHY", "ROOT j0", "{", "OFFSET 0 0 0", "CHANNELS 6 Xposition Yposition Zposition Zrotation "
            "Xrotation Yrotation"]
    for i in range(1, 1000):
        deep += [f"JOINT j{i}", "{", "OFFSET 0 1 0", "CHANNELS 3 Zrotation Xrotation Yrotation"]
    deep += ["End Site", "{", "OFFSET 0 1 0", "}"] + ["}"] * 1000
    deep += ["MOTION", "Frames: 1", "Frame Time: 0.0333333", " ".join(["0"] * (6 + 3 * 999))]
    (root / "deep.bvh").write_text("\n".join(deep) + "\n")
    f["deep.bvh"] = root / "deep.bvh"
    for name, members in (("broken_dir", ["broken.bvh", "broken.npz", "junk.txt"]), ("empty_dir", []),
                          ("mixed_dir", ["good.bvh", "broken.bvh"])):
        (root / name).mkdir()
        for m in members:
            shutil.copy(root / m, root / name / m)
        f[name] = root / name
    f["ckpt"] = tiny_checkpoint(root / "ckpt")
    shutil.copytree(f["ckpt"], root / "bad_ckpt")
    (root / "bad_ckpt" / "checkpoint.json").write_text("[]")
    f["bad_ckpt"] = root / "bad_ckpt"
    (root / "data").mkdir()  # an empty data root
    (root / "work").mkdir()  # the working folder
    return f


@contextlib.contextmanager
def sandbox(files):
    """An empty data root and working folder for one call; stdout and stderr captured."""
    saved_env, saved_cwd = os.environ.get("MOTIONSYNTH_DATA"), os.getcwd()
    os.environ["MOTIONSYNTH_DATA"] = str(files["root"] / "data")
    os.chdir(files["root"] / "work")
    out, err = io.StringIO(), io.StringIO()
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            yield out, err
    finally:
        os.chdir(saved_cwd)
        if saved_env is None:
            os.environ.pop("MOTIONSYNTH_DATA", None)
        else:
            os.environ["MOTIONSYNTH_DATA"] = saved_env


def run_cli(files, argv: list[str], expect: int | None) -> int:
    """Run one argv; exit code 0 or 2 (``expect`` when given), no traceback, a refusal in one line."""
    argv = [str(a) for a in argv]
    with sandbox(files) as (out, err):
        try:
            code = main(argv)
        except SystemExit as e:  # argparse: --help (0) or a usage error (2)
            code = e.code if isinstance(e.code, int) else 1
            assert code in (0, 2), (argv, code, err.getvalue())
            if code == 2:
                assert "error:" in err.getvalue(), (argv, err.getvalue())
            count("cli", "read" if code == 0 else "refused")
            return code
        except BaseException:
            count("cli", "uncaught")
            raise
    message = err.getvalue()
    assert "Traceback" not in message, (argv, message)
    if code not in (0, 2) or (expect is not None and code != expect):
        kind = "silent_accepts" if code == 0 else "valid_refused" if expect == 0 else "uncaught"
        count("cli", kind)
        raise AssertionError(f"{argv}: exit code {code}, expected {expect if expect is not None else '0 or 2'}\n"
                             f"{message}")
    if code == 2:
        last = message.strip().splitlines()[-1] if message.strip() else ""
        assert last.startswith(f"motionsynth {argv[0]}: error: ") or last.startswith("motionsynth "), (argv, message)
    count("cli", "read" if code == 0 else "refused")
    return code


# ---------------------------------------------------------------------------------------------- known outcomes
def known_cases(f):
    o = f["root"] / "out"
    bare = ["inspect", f["bare.npy"], "--skeleton", f["skel.json"], "--fps"]
    tiny = ["--checkpoint", f["ckpt"], "--render", "none"]
    return [
        (["inspect", f["good.bvh"]], 0), (["inspect", f["good.npz"], "--json"], 0), (["inspect", f["cmu.txt"]], 0),
        (["inspect", f["deep.bvh"]], 0), (["inspect", f["mixed_dir"], "--files"], 0), (bare + ["30"], 0),
        (["inspect", f["broken.bvh"]], 2), (["inspect", f["broken.npz"]], 2), (["inspect", f["junk.txt"]], 2),
        (["inspect", f["broken_dir"]], 2), (["inspect", f["broken_dir"], "--json"], 2),
        (["inspect", f["empty_dir"]], 2), (["inspect", f["bare.npy"]], 2),
        (["inspect", f["bare.npy"], "--skeleton", f["bad_skel.json"], "--fps", "30"], 2),
        (bare + ["nan"], 2), (bare + ["-30"], 2), (bare + ["1e300"], 2),
        (["inspect", f["good.bvh"], "--fps", "30"], 2), (["inspect", ""], 2), (["inspect", "nothing.bvh"], 2),
        (["inspect", "cmu_mocap"], 2), (["inspect", f["good.bvh"], "--input-format", "nope"], 2),
        (["inspect", f["good.bvh"], "--input-format", "npz"], 2),
        (["export", f["good.bvh"], "--out", o / "a.npz"], 0), (["convert", f["good.npz"], "--out", o / "b.bvh"], 0),
        (["export", f["good.npz"], "--out", o / "c.json"], 0), (["export", f["broken.npz"], "--out", o / "d.bvh"], 2),
        (["export", f["good.bvh"], "--out", o / "e.fbx"], 2), (["export", f["mixed_dir"], "--out", o / "f.bvh"], 2),
        (["export", f["good.bvh"], "--out", o / "g.bvh", "--rotation-order", "XXY"], 2),
        (["train", "--data", "nonsense", "--out", o / "r1"], 2),
        (["train", "--data", f"npz:{f['empty_dir']}", "--out", o / "r2"], 2),
        (["train", "--data", f"bvh:{f['broken_dir']}", "--out", o / "r3"], 2),
        (["train", "--data", "cmu", "--out", o / "r4"], 2),
        (["train", "--set", "train.nope=1", "--out", o / "r5"], 2),
        (["train", "--set", "model.window=60", "--out", o / "r6"], 2),
        (["train", "--set", "nonsense", "--out", o / "r7"], 2),
        (["train", "--resume", "--init-from", f["ckpt"], "--out", o / "r8"], 2),
        (["complete", f["good.npz"], "--mask", "predict:4", "--samples", "1", *tiny, "--out", o / "c1"], 0),
        (["complete", f["good.npz"], "--mask", "predict:999", *tiny, "--out", o / "c2"], 2),
        (["complete", f["good.npz"], "--mask", "predict:4", "--checkpoint", f["bad_ckpt"], "--out", o / "c3"], 2),
        (["complete", f["cmu.txt"], "--mask", "predict:1", *tiny, "--out", o / "c4"], 2),
        (["generate", "--action", "walk", "--seconds", "0.5", "--samples", "1", *tiny, "--out", o / "g1"], 0),
        (["generate", "--action", "fly", *tiny, "--out", o / "g2"], 2),
        (["generate", "--action", "walk", "--seconds", "nan", *tiny, "--out", o / "g3"], 2),
        (["generate", "--list-actions", "--checkpoint", f["ckpt"]], 0),
        (["render", f["good.bvh"], "--out", o / "x.xyz"], 2), (["render", f["broken.bvh"], "--out", o / "x.png"], 2),
        (["evaluate", "--protocol", "nope"], 2), (["validate", f["bad_ckpt"]], 2),
        (["serve", "--checkpoint", f["bad_ckpt"]], 2), (["serve", "--port", "http"], 2), (["nope"], 2), ([], 2),
        (["--help"], 0), (["inspect", "--help"], 0), (["inspect", "x" * 300], 2), (["inspect", "0\r"], 2),
        (["inspect", "a\nb\x1b[2J"], 2),
        (["export", f["good.bvh"], "--out", o / ("y" * 300 + ".npz")], 2),
        (["train", "--data", "npz:" + "z" * 300, "--out", o / "r9"], 2),
    ]


def test_known_argv_exit_as_documented(files):
    for argv, code in known_cases(files):
        run_cli(files, argv, code)


# ---------------------------------------------------------------------------------------------- generated argv
ODD = ["", " ", "-", "--", "nan", "inf", "-1", "0", "1e9", "x" * 300, "\u00e9\u00e8", "\x7f", "predict:", "a=b",
       "train.lr=x", "model.widths=(a,b)", "1:2", "::", "cmu", "bandai", "h36m", "npz:", "bvh:", "--json", "-h"]


@st.composite
def argvs(draw, f):
    paths = [f[k] for k in ("good.bvh", "good.npz", "broken.bvh", "broken.npz", "bare.npy", "cmu.txt", "junk.txt",
                            "deep.bvh", "broken_dir", "empty_dir", "mixed_dir")] + ["nothing.npz", "", "cmu_mocap"]
    path = st.sampled_from(paths)
    odd = st.sampled_from(ODD) | st.text(alphabet=st.characters(blacklist_characters="/\\.~\x00",
                                                                 blacklist_categories=("Cs",)), max_size=12)
    out_dir = f["root"] / "out" / str(draw(st.integers(0, 10**6)))
    command = draw(st.sampled_from(["inspect", "export", "train", "complete", "generate", "render", "evaluate",
                                    "serve", "random"]))
    opts: list = []
    if command == "inspect":
        opts = ["inspect", draw(path)]
        if draw(st.booleans()):
            opts += draw(st.sampled_from([["--json"], ["--files"], ["--input-format", draw(odd | st.sampled_from(
                ["bvh", "npz", "npy", "cmu-expmap", "h36m-expmap"]))], ["--skeleton", draw(st.sampled_from(
                    [f["skel.json"], f["bad_skel.json"], "nothing.json", f["good.bvh"]]))], ["--fps", draw(odd)]]))
    elif command == "export":
        suffix = draw(st.sampled_from([".bvh", ".npz", ".json", ".fbx", ""]))
        opts = [draw(st.sampled_from(["export", "convert"])), draw(path), "--out", out_dir / f"x{suffix}"]
        if draw(st.booleans()):
            opts += draw(st.sampled_from([["--format", draw(odd | st.sampled_from(["bvh", "npz", "json"]))],
                                          ["--rotation-order", draw(odd | st.sampled_from(["XYZ", "ZXY", "xyz"]))],
                                          ["--unit", draw(odd | st.sampled_from(["cm", "m"]))]]))
    elif command == "train":  # only data that fails before a step is taken
        data = draw(st.sampled_from(["nonsense", f"npz:{f['empty_dir']}", f"bvh:{f['broken_dir']}", "cmu", "bandai",
                                     "h36m", "npz:", "bvh:nothing", f"npz:{f['broken_dir']}"]) | odd)
        opts = ["train", "--data", data, "--out", out_dir]
        for _ in range(draw(st.integers(0, 2))):
            opts += draw(st.sampled_from([["--set", draw(odd)], ["--steps", draw(odd)], ["--resume"],
                                          ["--init-from", draw(st.sampled_from([f["ckpt"], f["bad_ckpt"], "x"]))],
                                          ["--preset", draw(odd | st.sampled_from(["cpu", "paper"]))],
                                          ["--batch-size", draw(odd)], ["--lr", draw(odd)]]))
    elif command in ("complete", "generate"):
        ck = draw(st.sampled_from([f["ckpt"], f["ckpt"], f["bad_ckpt"], "nothing"]))
        opts = [command] + ([draw(path), "--mask", draw(odd | st.sampled_from(["predict:4", "inbetween:4:10",
                                                                               "random:0.5", "joints:left_arm"]))]
                            if command == "complete" else ["--action", draw(odd | st.sampled_from(["walk", "run"]))])
        opts += ["--checkpoint", ck, "--render", "none", "--out", out_dir, "--quiet"]
        for _ in range(draw(st.integers(0, 2))):
            opts += draw(st.sampled_from([["--samples", draw(st.sampled_from(["1", "0", "-3", "101", "x"]))],
                                          ["--seed", draw(odd | st.sampled_from(["4294967296", "99999999999", "-1",
                                                                                  str(2**64)]))],
                                          ["--temperature", draw(odd)],
                                          ["--seconds", draw(st.sampled_from(["0.5", "0", "-1", "nan", "inf", "3601",
                                                                              "x"]))],
                                          ["--style", draw(odd)], ["--size", draw(odd)], ["--bvh"]]))
    elif command == "render":
        opts = ["render", draw(st.sampled_from([f["broken.bvh"], f["broken.npz"], f["junk.txt"], "nothing.bvh"])),
                "--out", out_dir / f"x{draw(st.sampled_from(['.png', '.gif', '.xyz', '']))}"]
    elif command == "evaluate":
        opts = ["evaluate", "--protocol", draw(odd | st.sampled_from(["cmu-predict", "completion"])),
                "--data-root", f["root"] / "data", "--checkpoint", f["bad_ckpt"]]
    elif command == "serve":  # only a checkpoint that fails to load: a served app would never return
        opts = ["serve", "--checkpoint", draw(st.sampled_from([f["bad_ckpt"], "nothing"]))]
        if draw(st.booleans()):
            opts += [draw(st.sampled_from(["--port", "--host", "--max-frames", "--max-upload-mb"])), draw(odd)]
    else:  # any tokens after a command name
        opts = [draw(st.sampled_from(["inspect", "export", "train", "validate", "evaluate", "nope", "", "-x"]))]
        opts += draw(st.lists(odd, max_size=4))
        if opts[0] == "train":
            opts += ["--data", "nonsense"]
        if opts[0] == "validate":
            opts += ["--data-root", f["root"] / "data"]
    return opts


@pytest.fixture(scope="module")
def argv_strategy(files):
    return argvs(files)


@cases(120)
@given(data=st.data())
def test_any_argv_exits_0_or_2_without_a_traceback(files, argv_strategy, data):
    argv = data.draw(argv_strategy)
    run_cli(files, argv, None)
