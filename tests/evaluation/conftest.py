"""Fixtures of the evaluation tests: small untrained checkpoints on the CMU-Mocap and Bandai-Namco skeletons, and
the ``motionsynth evaluate`` command's JSON output."""

import json
import math
from dataclasses import replace

import numpy as np
import pytest
import torch

from motionsynth.checkpoint import save_checkpoint
from motionsynth.cli import main
from motionsynth.config import preset
from motionsynth.datasets import WindowDataset, collect_labels, load_clips
from motionsynth.model import CVAE, LatentBank
from motionsynth.representation import Normalizer, Representation


def _tiny_checkpoint(folder, name, clips, fps):
    """An untrained, small CVAE checkpoint on a dataset's skeleton (the residual scales set away from 0 and the
    zero-initialised output layers of the cpu preset randomised, so that the model's output differs from its
    interpolation base and depends on z)."""
    labels = collect_labels(clips)
    skel = clips[0].skeleton
    cfg = preset("cpu")
    cfg.model = replace(cfg.model, widths=(16, 32), latent_channels=8, disc_width=8, num_joints=skel.num_joints,
                        num_actions=len(labels.get("action", [])), num_styles=len(labels.get("style", [])))
    cfg.data, cfg.fps = name, fps
    ds = WindowDataset(clips, fps, cfg.model.window, labels)
    norm = Normalizer.fit(ds.sample(256, np.random.default_rng(0))[0], ds.root)
    torch.manual_seed(0)
    model = CVAE(cfg.model)
    with torch.no_grad():
        model.decoder.residual_scale.fill_(0.3)
        for conv in model.decoder.to_pose:
            torch.nn.init.normal_(conv.weight, std=0.05)
    record = {"config": cfg.to_dict(), "skeleton": skel.to_dict(), "labels": labels, "fps": fps, "window": 64,
              "representation": Representation(norm, ds.root).to_dict(), "step": 0, "code_revision": "test",
              "data": name}
    # A latent bank of random codes, 3 per action (or 3 unlabelled), for generation from nothing.
    actions = torch.arange(max(cfg.model.num_actions, 1)).repeat_interleave(3) - int(cfg.model.num_actions == 0)
    mu = torch.randn(len(actions), 8, 8, generator=torch.Generator().manual_seed(1))
    bank = LatentBank(mu, torch.full_like(mu, -1.0), actions, torch.full_like(actions, -1))
    save_checkpoint(folder, {**{f"model.{k}": v for k, v in model.state_dict().items()}, **bank.to_tensors()}, record)
    return str(folder)


@pytest.fixture(scope="session")
def cmu_ckpt(tmp_path_factory, data_root):
    clips = [c.resample(60.0) for c in load_clips("cmu", "test", data_root)]
    return _tiny_checkpoint(tmp_path_factory.mktemp("ck") / "cmu", "cmu", clips, 60.0)


@pytest.fixture(scope="session")
def bandai_ckpt(tmp_path_factory, data_root):
    clips = load_clips("bandai", "test", data_root)
    return _tiny_checkpoint(tmp_path_factory.mktemp("ck") / "bandai", "bandai", clips, 30.0)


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
