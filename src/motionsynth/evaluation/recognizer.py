"""The action and style recogniser of the ACTOR protocol: network, training on real Bandai-Namco windows, loading."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
import torch.nn as nn

from motionsynth import metrics
from motionsynth.config import ModelConfig
from motionsynth.evaluation.common import BANDAI_FPS, EvaluationError, clips, labelled_windows, progress_bar
from motionsynth.model import ActionClassifier, sn_linear

RECOGNIZER_DIR = Path(__file__).resolve().parents[1] / "checkpoints" / "recognizer_bandai"
RECOGNIZER_KIND = "motionsynth-recognizer"
RETRAIN_COMMAND = ("motionsynth evaluate --protocol action-generation --train-recognizer "
                   "src/motionsynth/checkpoints/recognizer_bandai")


class Recognizer(nn.Module):
    """Action and style recogniser for the ACTOR protocol: the library's `ActionClassifier` backbone (spectrally
    normalised residual 1D convolutions, pooled over time) over a window of normalised features, with an action
    head and a style head. ``embed`` gives the pooled features used for FID, diversity and multimodality.

    Input: (B, 3J, T) series from `LoadedRecognizer.series`; output: action logits (B, A) and style logits
    (B, S) (None without styles).
    """

    def __init__(self, num_joints: int, window: int, num_actions: int, num_styles: int, width: int = 32):
        super().__init__()
        cfg = ModelConfig(window=window, num_joints=num_joints, disc_width=width)
        self.backbone = ActionClassifier(cfg, num_actions)
        self.style_head = sn_linear(2 * width, num_styles) if num_styles else None

    def embed(self, series: torch.Tensor) -> torch.Tensor:
        """(B, 3J, T) -> (B, 2 * width) pooled features."""
        return self.backbone.embed(series)

    def forward(self, series: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor | None]:
        f = self.embed(series)
        return self.backbone.head(f), (self.style_head(f) if self.style_head is not None else None)


@dataclass
class LoadedRecognizer:
    """A trained recogniser with its input normalisation and label names."""

    net: Any
    normalizer: Any  # motionsynth.representation.Normalizer
    root: int
    actions: list[str]
    styles: list[str]
    window: int
    fps: float
    record: dict

    def series(self, positions: np.ndarray) -> np.ndarray:
        """(N, T, J, 3) metres -> (N, 3J, T): joints relative to the root, the root's path relative to its
        first frame's ground point, normalised (the model's own representation, fitted on training windows)."""
        from motionsynth.representation import to_features

        f = self.normalizer.normalize(to_features(positions, self.root, 0))
        N, T, J, _ = f.shape
        return np.ascontiguousarray(f.reshape(N, T, J * 3).transpose(0, 2, 1))

    def features(self, positions: np.ndarray, batch: int = 256) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """(embeddings (N, F), action logits (N, A), style logits (N, S) or None) of (N, T, J, 3) windows."""
        feats, acts, stys = [], [], []
        self.net.eval()
        with torch.no_grad():
            for i in range(0, len(positions), batch):
                x = torch.from_numpy(self.series(positions[i:i + batch]))
                f = self.net.embed(x)
                feats.append(f.numpy())
                acts.append(self.net.backbone.head(f).numpy())
                if self.net.style_head is not None:
                    stys.append(self.net.style_head(f).numpy())
        return np.concatenate(feats), np.concatenate(acts), (np.concatenate(stys) if stys else None)


def train_recognizer(out_dir: str | Path = RECOGNIZER_DIR, data_root=None, steps: int = 1500, batch: int = 64,
                     lr: float = 1e-3, seed: int = 0, window: int = 64, width: int = 32,
                     progress: bool = True) -> LoadedRecognizer:
    """Train the action/style recogniser on real Bandai-Namco training windows (clip ids 001-006) at 30 fps and
    save it to ``out_dir`` (``model.safetensors`` + ``checkpoint.json``, written atomically).

    Random windows and random headings (rotation about +Y) are drawn from a seeded generator, so the same
    arguments give the same weights on the same machine. Test-window accuracies are stored in the record.
    """
    import torch.nn.functional as F

    from motionsynth import checkpoint as ckpt
    from motionsynth.datasets import WindowDataset, collect_labels
    from motionsynth.representation import Normalizer

    t0 = time.time()
    train_clips = clips("bandai", "train", data_root, fps=BANDAI_FPS)
    test_clips = clips("bandai", "test", data_root, fps=BANDAI_FPS)
    labels = collect_labels(train_clips)
    ds = WindowDataset(train_clips, BANDAI_FPS, window, labels)
    rng = np.random.default_rng(seed)
    torch.manual_seed(seed)
    normalizer = Normalizer.fit(ds.sample(4096, np.random.default_rng(seed + 1), rotate=True)[0], ds.root)
    net = Recognizer(ds.skeleton.num_joints, window, len(labels["action"]), len(labels.get("style", [])), width)
    rec = LoadedRecognizer(net, normalizer, ds.root, labels["action"], labels.get("style", []), window, BANDAI_FPS, {})
    opt = torch.optim.Adam(net.parameters(), lr=lr)
    net.train()
    for step in progress_bar(range(steps), "train recogniser", progress):
        w, lab = ds.sample(batch, rng, rotate=True)
        logits_a, logits_s = net(torch.from_numpy(rec.series(w)))
        loss = F.cross_entropy(logits_a, torch.from_numpy(lab["action"]))
        if logits_s is not None:
            loss = loss + F.cross_entropy(logits_s, torch.from_numpy(lab["style"]))
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
    test_x, test_a, test_s = labelled_windows(test_clips, window, window // 2, rec.actions, rec.styles)
    _, la, ls = rec.features(test_x)
    record = {
        "kind": RECOGNIZER_KIND, "data": "bandai", "fps": BANDAI_FPS, "window": window, "width": width,
        "num_joints": ds.skeleton.num_joints, "joint_names": list(ds.skeleton.joint_names), "root": ds.root,
        "actions": rec.actions, "styles": rec.styles, "normalizer": normalizer.to_dict(),
        "train": {"steps": steps, "batch": batch, "lr": lr, "seed": seed, "seconds": round(time.time() - t0, 1),
                  "final_loss": float(loss.detach())},
        "test_windows": len(test_x),
        "test_accuracy": {"action": metrics.recognition_accuracy(la, test_a),
                          "style": metrics.recognition_accuracy(ls, test_s) if ls is not None else None},
        "retrain": RETRAIN_COMMAND, "code_revision": ckpt.code_revision(),
        "license": "trained on Bandai-Namco-Research-Motiondataset-2 (CC BY-NC 4.0): non-commercial use only",
    }
    folder = ckpt.save_checkpoint(out_dir, {f"net.{k}": v for k, v in net.state_dict().items()}, record)
    folder.chmod(0o755)  # the atomic writer's temporary folder is private; a shipped model must be readable
    for f in folder.iterdir():
        f.chmod(0o644)
    rec.record = {"format": ckpt.FORMAT, "version": ckpt.VERSION, **record}
    return rec


def load_recognizer(folder: str | Path = RECOGNIZER_DIR) -> LoadedRecognizer:
    """A recogniser saved by `train_recognizer`."""
    from motionsynth import checkpoint as ckpt
    from motionsynth.representation import Normalizer

    try:
        record = ckpt.load_record(folder)
    except ckpt.CheckpointError as e:
        raise EvaluationError(f"no action recogniser at {folder} ({e}); train one with: {RETRAIN_COMMAND}") from None
    if record.get("kind") != RECOGNIZER_KIND:
        raise EvaluationError(f"{folder} is not an action recogniser (kind {record.get('kind')!r})")
    net = Recognizer(record["num_joints"], record["window"], len(record["actions"]), len(record["styles"]),
                     record["width"])
    ckpt.load_state(net, ckpt.load_tensors(folder), "net", str(folder))
    net.eval()
    return LoadedRecognizer(net, Normalizer.from_dict(record["normalizer"]), int(record["root"]), record["actions"],
                            record["styles"], int(record["window"]), float(record["fps"]), record)
