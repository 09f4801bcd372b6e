"""``motionsynth serve``: arguments, and that it serves the synthesizer `motionsynth.synthesize.load` returns."""

from __future__ import annotations

import sys
import types

import pytest

from motionsynth.cli import build_parser, main


def test_serve_defaults_to_loopback_port_8000():
    args = build_parser().parse_args(["serve"])
    assert (args.host, args.port, args.checkpoint, args.data_root) == ("127.0.0.1", 8000, None, None)
    args = build_parser().parse_args(["serve", "--host", "0.0.0.0", "--port", "9001", "--checkpoint", "m.st"])
    assert (args.host, args.port, args.checkpoint) == ("0.0.0.0", 9001, "m.st")


def test_serve_loads_the_checkpoint_and_runs_uvicorn(monkeypatch, tmp_path, capsys):
    loaded, ran = [], {}

    class StandIn:  # TEST DOUBLE for the synthesizer; only its presence in the app is checked
        actions, styles, skeleton, fps = ("walk",), (), None, 30.0

    fake = types.ModuleType("motionsynth.synthesize")
    fake.load = lambda checkpoint=None: loaded.append(checkpoint) or StandIn()
    monkeypatch.setitem(sys.modules, "motionsynth.synthesize", fake)
    import uvicorn

    monkeypatch.setattr(uvicorn, "run", lambda app, host, port, **kw: ran.update(app=app, host=host, port=port))
    code = main(["serve", "--port", "8123", "--checkpoint", "model.safetensors", "--data-root", str(tmp_path),
                 "--max-samples", "4"])
    assert code == 0 and loaded == ["model.safetensors"]
    assert (ran["host"], ran["port"]) == ("127.0.0.1", 8123)
    assert ran["app"].state.limits.max_samples == 4 and ran["app"].state.jobs.synthesizer.fps == 30.0
    assert "http://127.0.0.1:8123/" in capsys.readouterr().err


@pytest.mark.parametrize("argv, words", [(["--port", "0"], "--port"), (["--max-samples", "0"], "positive")])
def test_serve_refuses_bad_arguments_in_one_line(argv, words, capsys):
    assert main(["serve", *argv]) == 2
    assert words in capsys.readouterr().err


def test_serve_warns_when_listening_beyond_this_machine(monkeypatch, capsys):
    fake = types.ModuleType("motionsynth.synthesize")
    fake.load = lambda checkpoint=None: None
    monkeypatch.setitem(sys.modules, "motionsynth.synthesize", fake)
    import uvicorn

    monkeypatch.setattr(uvicorn, "run", lambda *a, **kw: None)
    assert main(["serve", "--host", "0.0.0.0"]) == 0
    assert "no login" in capsys.readouterr().err
