"""Generated Human3.6M copies and tiny checkpoints for the tests of the Human3.6M protocols and the seed experiment.

No file of Human3.6M may be shipped or downloaded: every copy here is written in the published layout
(``<root>/h36m/S5/walking_1.txt``, 99 comma-separated floats a line at 50 Hz, the first line's root numbers zero).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import torch

from motionsynth.checkpoint import save_checkpoint
from motionsynth.config import preset
from motionsynth.datasets import WindowDataset, collect_labels
from motionsynth.formats.h36m import H36M_ACTIONS, H36M_SUBJECTS
from motionsynth.model import CVAE, LatentBank
from motionsynth.representation import Normalizer, Representation

#: Offsets (mm) below the right knee (joint 2), in the knee's frame: the ankle (3), toe (4) and toe end (5).
RIGHT_SHIN = np.array([0.0, -454.206447, 0.0])
RIGHT_TOE = RIGHT_SHIN + [0.0, 0.0, 162.767078]
RIGHT_TOE_END = RIGHT_TOE + [0.0, 0.0, 74.999437]


def write_table(path: Path, table: np.ndarray) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savetxt(path, np.asarray(table), fmt="%.6f", delimiter=",")
    return path


def knee_table(lines: int, omega: float, step_mm: float = 0.0, yaw: float = 0.0) -> np.ndarray:
    """(lines, 99): only the right knee moves, turning ``omega`` radians a line about x (rotvec (omega n, 0, 0));
    the root steps ``step_mm`` forward and turns ``yaw`` a line (first line zero, as every published file)."""
    t = np.zeros((lines, 99))
    t[1:, 2] = step_mm
    t[1:, 4] = yaw
    t[:, 9] = omega * np.arange(lines)  # joint 2 (RightLeg) is columns 9:12
    return t


def varied_table(lines: int, rng: np.random.Generator) -> np.ndarray:
    """(lines, 99) a plausible motion: a walk (forward steps, slow turns) with every joint swinging at its own
    frequency and phase."""
    n = np.arange(lines)[:, None]
    freq = rng.uniform(0.02, 0.08, size=(1, 96))
    amp = rng.uniform(0.0, 0.3, size=(1, 96))
    phase = rng.uniform(0, 2 * np.pi, size=(1, 96))
    t = np.zeros((lines, 99))
    t[:, 3:] = amp * np.sin(freq * n + phase)
    t[:, 3:6] = 0.0
    t[1:, 2] = rng.uniform(8.0, 18.0)  # forward steps, mm a line
    t[1:, 4] = rng.uniform(-0.01, 0.01)  # yaw changes, rad a line
    return t


def write_h36m_copy(data_root: Path, subjects=H36M_SUBJECTS, actions=("walking", "eating"), lines: int = 340,
                    seed: int = 0, full_subjects=("S5",)) -> Path:
    """A Human3.6M copy under ``data_root/h36m``: both takes of ``actions`` for every subject (all 15 actions for
    ``full_subjects``), each a different `varied_table` motion. Returns the data root."""
    rng = np.random.default_rng(seed)
    for s in subjects:
        for a in (H36M_ACTIONS if s in full_subjects else actions):
            for take in (1, 2):
                write_table(data_root / "h36m" / s / f"{a}_{take}.txt", varied_table(lines, rng))
    return data_root


def tiny_checkpoint(folder: Path, name: str, clips, fps: float, window: int = 64, fit_windows: int = 128) -> str:
    """An untrained, small CVAE checkpoint on the clips' skeleton at ``fps`` (residual scales away from 0 and the
    output layers randomised, so that the output differs from its base and depends on z), with a latent bank of
    random codes (3 per action, or 3 unlabelled); the normaliser is fitted on ``fit_windows`` random windows."""
    labels = collect_labels(clips)
    skel = clips[0].skeleton
    cfg = preset("cpu")
    cfg.model = replace(cfg.model, window=window, widths=(16, 32), latent_channels=8, disc_width=8,
                        num_joints=skel.num_joints, num_actions=len(labels.get("action", [])),
                        num_styles=len(labels.get("style", [])))
    cfg.data, cfg.fps = name, fps
    ds = WindowDataset(clips, fps, window, labels)
    norm = Normalizer.fit(ds.sample(fit_windows, np.random.default_rng(0))[0], ds.root)
    torch.manual_seed(0)
    model = CVAE(cfg.model)
    with torch.no_grad():
        model.decoder.residual_scale.fill_(0.3)
        for conv in model.decoder.to_pose:
            torch.nn.init.normal_(conv.weight, std=0.05)
    record = {"config": cfg.to_dict(), "skeleton": skel.to_dict(), "labels": labels, "fps": fps, "window": window,
              "representation": Representation(norm, ds.root).to_dict(), "step": 0, "code_revision": "test",
              "data": name}
    actions = torch.arange(max(cfg.model.num_actions, 1)).repeat_interleave(3) - int(cfg.model.num_actions == 0)
    mu = torch.randn(len(actions), 8, window // 8, generator=torch.Generator().manual_seed(1))
    bank = LatentBank(mu, torch.full_like(mu, -1.0), actions, torch.full_like(actions, -1))
    save_checkpoint(folder, {**{f"model.{k}": v for k, v in model.state_dict().items()}, **bank.to_tensors()}, record)
    return str(folder)
