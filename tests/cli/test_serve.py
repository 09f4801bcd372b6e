"""``motionsynth serve``: arguments, and that it serves every model `motionsynth.synthesize.load` can load."""

from __future__ import annotations

import shutil
import sys
import types
from pathlib import Path

import pytest

from motionsynth.cli import build_parser, main


def test_serve_defaults_to_loopback_port_8000():
    args = build_parser().parse_args(["serve"])
    assert (args.host, args.port, args.checkpoint, args.data_root) == ("127.0.0.1", 8000, None, None)
    args = build_parser().parse_args(["serve", "--host", "0.0.0.0", "--port", "9001", "--checkpoint", "m.st"])
    assert (args.host, args.port, args.checkpoint) == ("0.0.0.0", 9001, "m.st")


def test_serve_offers_every_shipped_model_and_the_checkpoint_loading_each_on_first_use(monkeypatch, tmp_path,
                                                                                       capsys):
    loaded, ran = [], {}

    class StandIn:  # TEST DOUBLE for the synthesizer; only its presence in the app is checked
        actions, styles, skeleton, fps = ("walk",), (), None, 30.0

    checkpoints = Path(__file__).resolve().parents[2] / "src/motionsynth/checkpoints"
    if not (checkpoints / "bandai/checkpoint.json").is_file():
        pytest.skip("the shipped checkpoints are not installed")
    fake = types.ModuleType("motionsynth.synthesize")
    fake.load = lambda checkpoint=None: loaded.append(checkpoint) or StandIn()
    fake.SHIPPED = {"bandai": checkpoints / "bandai", "cmu": checkpoints / "cmu"}
    fake.DEFAULT = "cmu"
    monkeypatch.setitem(sys.modules, "motionsynth.synthesize", fake)
    import uvicorn

    monkeypatch.setattr(uvicorn, "run", lambda app, host, port, **kw: ran.update(app=app, host=host, port=port))
    run = tmp_path / "my_run"
    shutil.copytree(checkpoints / "bandai", run)
    code = main(["serve", "--port", "8123", "--checkpoint", str(run), "--data-root", str(tmp_path),
                 "--max-samples", "4"])
    assert code == 0 and loaded == []  # nothing is loaded before a job needs it
    assert (ran["host"], ran["port"]) == ("127.0.0.1", 8123)
    models = ran["app"].state.models
    assert list(models.entries) == ["my_run", "cmu", "bandai"]  # the checkpoint first, then the default
    assert ran["app"].state.limits.max_samples == 4 and models.get("cmu").get().fps == 30.0
    assert loaded == ["cmu"]
    err = capsys.readouterr().err
    assert "http://127.0.0.1:8123/" in err and "my_run, cmu, bandai" in err

    assert main(["serve", "--checkpoint", str(tmp_path / "nope")]) == 2  # a typo fails at start, in one line
    assert "does not exist" in capsys.readouterr().err


@pytest.mark.parametrize("argv, words", [(["--port", "0"], "--port"), (["--max-samples", "0"], "positive")])
def test_serve_refuses_bad_arguments_in_one_line(argv, words, capsys):
    assert main(["serve", *argv]) == 2
    assert words in capsys.readouterr().err


@pytest.fixture
def no_models(monkeypatch):
    """`serve` with no shipped models and uvicorn.run recording its app instead of serving it."""
    fake = types.ModuleType("motionsynth.synthesize")
    fake.load = lambda checkpoint=None: None
    fake.SHIPPED = {}
    monkeypatch.setitem(sys.modules, "motionsynth.synthesize", fake)
    import uvicorn

    ran: dict = {}
    monkeypatch.setattr(uvicorn, "run", lambda app, host, port, **kw: ran.update(app=app, host=host, port=port))
    return ran


def test_serve_prints_the_address_with_a_fresh_token_and_answers_to_loopback_names(no_models, capsys):
    assert main(["serve", "--port", "8124"]) == 0
    access = no_models["app"].state.access
    assert access.token and len(access.token) >= 32
    assert f"http://127.0.0.1:8124/?token={access.token}" in capsys.readouterr().err
    assert access.hosts == {"localhost", "127.0.0.1", "::1"}
    assert main(["serve"]) == 0 and no_models["app"].state.access.token != access.token  # one per launch


def test_serve_beyond_this_machine_keeps_the_token_and_adds_the_names_given(no_models, capsys):
    assert main(["serve", "--host", "0.0.0.0", "--allow-host", "Studio.Example.com", "--allow-host",
                 "10.0.0.7"]) == 0
    access = no_models["app"].state.access
    assert access.token and {"studio.example.com", "10.0.0.7", "localhost"} <= access.hosts
    err = capsys.readouterr().err
    assert f"?token={access.token}" in err and "share it only with your team" in err and "--allow-host" in err
    assert main(["serve", "--host", "192.168.1.20"]) == 0
    assert "192.168.1.20" in no_models["app"].state.access.hosts  # the address it listens on


def test_serve_without_a_token_beyond_this_machine_is_refused_saying_how(no_models, capsys):
    assert main(["serve", "--host", "0.0.0.0", "--no-token"]) == 2
    err = capsys.readouterr().err
    assert "refusing to serve on 0.0.0.0 without a token" in err and "--trusted-network" in err
    assert "app" not in no_models
    assert main(["serve", "--host", "0.0.0.0", "--no-token", "--trusted-network"]) == 0
    assert no_models["app"].state.access.token is None
    assert "no token: anyone who can reach this port" in capsys.readouterr().err
    assert main(["serve", "--no-token"]) == 0  # on loopback: the Host and Origin checks still hold
    assert no_models["app"].state.access.token is None
    assert main(["serve", "--trusted-network"]) == 2 and "only applies with --no-token" in capsys.readouterr().err
