"""The light command line (issue #15): ``--help``, ``--version``, every sub-command's ``--help`` and ``inspect``
import no torch (nor the web app, matplotlib or TensorBoard), and a command whose optional extra is missing says
so in one line, exit code 2."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tomllib
import types
from pathlib import Path

import pytest

from motionsynth.cli import EXTRAS, MissingExtraError, main, require_extra

REPO = Path(__file__).resolve().parents[2]
#: Imported by no command line that only parses its arguments.
HEAVY = ("torch", "fastapi", "uvicorn", "starlette", "matplotlib", "tensorboard", "imageio", "imageio_ffmpeg",
         "PIL", "pydantic", "motionsynth.synthesize", "motionsynth.train", "motionsynth.web", "motionsynth.render",
         "motionsynth.demo")
SUBCOMMANDS = ("inspect", "export", "convert", "render", "train", "validate", "complete", "generate", "demo",
               "evaluate", "serve")
#: Runs the command line as `python -m motionsynth` does, then prints the modules it left imported as JSON on
#: stderr's last line (stdout keeps the command's own output).
_WRAPPER = """
import json, runpy, sys
sys.argv = ["motionsynth", *sys.argv[1:]]
try:
    runpy.run_module("motionsynth", run_name="__main__", alter_sys=True)
except SystemExit as e:
    code = e.code
else:
    code = 0
print(json.dumps({"code": code, "modules": sorted(sys.modules)}), file=sys.stderr)
"""

TINY_BVH = """HIERARCHY
ROOT Hips
{
  OFFSET 0.0 0.0 0.0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Spine
  {
    OFFSET 0.0 10.0 0.0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0.0 10.0 0.0
    }
  }
}
MOTION
Frames: 3
Frame Time: 0.0333333
0.0 90.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0
1.0 90.0 0.0 0.0 0.0 0.0 5.0 0.0 0.0
2.0 90.0 0.0 0.0 0.0 0.0 10.0 0.0 0.0
"""


def run_cli(*argv: str) -> tuple[int, str, set[str]]:
    """(exit code, stdout, modules imported) of the command line in a fresh interpreter."""
    done = subprocess.run([sys.executable, "-c", _WRAPPER, *argv], capture_output=True, text=True, timeout=120,
                          env={**os.environ, "OMP_NUM_THREADS": "1"})
    report = json.loads(done.stderr.strip().splitlines()[-1])
    return report["code"] or 0, done.stdout, set(report["modules"])


def heavy_in(modules: set[str]) -> list[str]:
    return sorted(m for m in HEAVY if m in modules)


@pytest.mark.parametrize("argv", [["--help"], ["--version"]] + [[c, "--help"] for c in SUBCOMMANDS],
                         ids=lambda a: " ".join(a))
def test_help_and_version_import_nothing_heavy(argv):
    code, out, modules = run_cli(*argv)
    assert code == 0 and out.strip()
    assert not heavy_in(modules), f"motionsynth {' '.join(argv)} imported {heavy_in(modules)}"
    if argv == ["--help"]:
        assert not {"numpy", "scipy"} & modules  # parsing arguments needs neither


def test_python_m_motionsynth_cli_runs_the_command_line():
    done = subprocess.run([sys.executable, "-m", "motionsynth.cli", "--version"], capture_output=True, text=True,
                          timeout=60)
    assert done.returncode == 0 and done.stdout.startswith("motionsynth ")


def test_inspect_reads_a_file_without_torch(tmp_path):
    path = tmp_path / "tiny.bvh"
    path.write_text(TINY_BVH)
    code, out, modules = run_cli("inspect", str(path), "--json")
    assert code == 0 and json.loads(out)["frames"] == 3
    assert not heavy_in(modules), f"motionsynth inspect imported {heavy_in(modules)}"


def test_import_motionsynth_and_its_formats_is_light():
    probe = ("import sys, motionsynth; from motionsynth import formats; motionsynth.__version__; "
             "print('torch' in sys.modules, callable(motionsynth.load))")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=60, check=True)
    assert done.stdout.split() == ["False", "True"]


# ---------------------------------------------------------------------------------------------- --version
def test_version_is_the_package_metadata_and_pyproject(capsys):
    from importlib.metadata import version

    import motionsynth

    with pytest.raises(SystemExit) as e:
        main(["--version"])
    assert e.value.code == 0
    assert capsys.readouterr().out == f"motionsynth {motionsynth.__version__}\n"
    pyproject = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]["version"]
    assert motionsynth.__version__ == version("motionsynth") == pyproject, (
        "the installed metadata is stale: run `make setup` after changing pyproject.toml's version")


# ---------------------------------------------------------------------------------------------- extras
def test_the_extras_the_cli_names_are_the_packages_extras():
    declared = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]["optional-dependencies"]
    assert set(EXTRAS) <= set(declared)
    assert {"render", "web", "train", "all"} <= set(declared)


def test_require_extra_passes_when_installed_and_names_the_extra_when_not(monkeypatch):
    require_extra("web")
    require_extra("render")
    monkeypatch.setitem(sys.modules, "fastapi", None)  # as if `pip install motionsynth` without [web]
    with pytest.raises(MissingExtraError) as e:
        require_extra("web")
    message = str(e.value)
    assert "web extra" in message and "pip install 'motionsynth[web]'" in message and "fastapi" in message
    assert "\n" not in message


def one_line_error(capsys) -> str:
    err = capsys.readouterr().err
    assert err.count("\n") == 1, err
    return err


def test_serve_without_the_web_extra(monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "uvicorn", None)
    assert main(["serve"]) == 2
    err = one_line_error(capsys)
    assert err.startswith("motionsynth serve: error: needs the web extra")
    assert err.rstrip().endswith("pip install 'motionsynth[web]'")


@pytest.mark.parametrize("suffix, missing", [(".gif", "matplotlib"), (".png", "PIL"), (".mp4", "imageio_ffmpeg")])
def test_render_without_the_render_extra(suffix, missing, monkeypatch, tmp_path, capsys):
    path = tmp_path / "tiny.bvh"
    path.write_text(TINY_BVH)
    monkeypatch.setitem(sys.modules, missing, None)
    assert main(["render", str(path), "--out", str(tmp_path / f"out{suffix}")]) == 2
    err = one_line_error(capsys)
    assert "motionsynth render: error: needs the render extra" in err and "motionsynth[render]" in err
    assert not list(tmp_path.glob("out*"))


@pytest.fixture
def no_model(monkeypatch):
    """A stand-in motionsynth.synthesize that fails if a command loads a model (it must stop before)."""
    fake = types.ModuleType("motionsynth.synthesize")

    def load(*args, **kwargs):
        raise AssertionError("the model was loaded before the missing extra was reported")

    fake.load = load
    monkeypatch.setitem(sys.modules, "motionsynth.synthesize", fake)
    # `from motionsynth import synthesize` reads the package's attribute once another test has imported it
    import motionsynth

    monkeypatch.setattr(motionsynth, "synthesize", fake, raising=False)


@pytest.mark.parametrize("argv", [["complete", "x.bvh", "--mask", "predict:10", "--out", "OUT"],
                                  ["generate", "--out", "OUT"],
                                  ["generate", "--out", "OUT", "--render", "mp4"]])
def test_synthesis_without_the_render_extra_stops_before_the_model(argv, no_model, monkeypatch, tmp_path, capsys):
    monkeypatch.setitem(sys.modules, "imageio_ffmpeg" if "mp4" in argv else "matplotlib", None)
    assert main([str(tmp_path / "o") if a == "OUT" else a for a in argv]) == 2
    err = one_line_error(capsys)
    assert f"motionsynth {argv[0]}: error: needs the render extra" in err
    assert "pip install 'motionsynth[render]', or pass --render none" in err


def test_synthesis_with_render_none_needs_no_render_extra(no_model, monkeypatch, tmp_path):
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    with pytest.raises(AssertionError, match="model was loaded"):  # it goes on to the model
        main(["generate", "--out", str(tmp_path), "--render", "none"])


def test_demo_without_the_render_extra(monkeypatch, tmp_path, capsys):
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    monkeypatch.setitem(sys.modules, "motionsynth.demo", None)  # and nothing heavy is reached
    assert main(["demo", "--out", str(tmp_path)]) == 2
    assert "motionsynth demo: error: needs the render extra" in one_line_error(capsys)


# ---------------------------------------------------------------------------------------------- lists kept here
def test_the_names_listed_for_help_are_the_real_ones():
    from motionsynth.cli.evaluate import PROTOCOL_NAMES
    from motionsynth.cli.synth import DEMO_TASKS
    from motionsynth.demo import TASK_NAMES
    from motionsynth.evaluation import PROTOCOLS

    assert DEMO_TASKS == TASK_NAMES
    assert set(PROTOCOL_NAMES) == set(PROTOCOLS)
