"""Fixtures of the evaluation tests: small untrained checkpoints on the CMU-Mocap and Bandai-Namco skeletons, and
the ``motionsynth evaluate`` command's JSON output."""

import json
import math

import pytest

from h36m_data import tiny_checkpoint
from motionsynth.cli import main
from motionsynth.datasets import load_clips


@pytest.fixture(scope="session")
def cmu_ckpt(tmp_path_factory, data_root):
    clips = [c.resample(60.0) for c in load_clips("cmu", "test", data_root)]
    return tiny_checkpoint(tmp_path_factory.mktemp("ck") / "cmu", "cmu", clips, 60.0, fit_windows=256)


@pytest.fixture(scope="session")
def bandai_ckpt(tmp_path_factory, data_root):
    clips = load_clips("bandai", "test", data_root)
    return tiny_checkpoint(tmp_path_factory.mktemp("ck") / "bandai", "bandai", clips, 30.0, fit_windows=256)


@pytest.fixture
def cli_json(capsys):
    """Run ``motionsynth evaluate ARGS --json --quiet``, check it succeeds, and return its JSON output."""
    def run(*args):
        code = main(["evaluate", *args, "--json", "--quiet"])
        assert code == 0
        return json.loads(capsys.readouterr().out)

    return run


def all_finite(table) -> bool:
    return all(math.isfinite(v) for r in table["rows"] for v in r if isinstance(v, float))


@pytest.fixture
def finite():
    """`all_finite`: every float of a JSON table is finite."""
    return all_finite
