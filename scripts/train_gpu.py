"""Train on one GPU for a fixed time with bf16, and export the checkpoint flat into a folder.

    python scripts/train_gpu.py OUT                                  # the paper preset, 12 minutes, CMU
    python scripts/train_gpu.py OUT --preset cpu --batch-size 512    # the cpu preset at a large batch
    python scripts/train_gpu.py OUT --init-from src/motionsynth/checkpoints/cmu --preset cpu --batch-size 512

It runs `motionsynth.train.train` (the same loop as ``motionsynth train``) on ``--device`` (default cuda) with
bf16 autocast, a time budget of ``--minutes`` (training stops there with a validated checkpoint) and the run
folder under OUT/run; then it copies the newest checkpoint's files into OUT itself (OUT/model.safetensors,
OUT/checkpoint.json, OUT/train.safetensors, OUT/log.jsonl), so that a machine that returns only files one or two
folders down returns all of it. Continue it anywhere with ``motionsynth train --init-from OUT``.

Needs only torch, numpy, scipy, safetensors and tqdm (tensorboard if present); run it from the repository root
with ``PYTHONPATH=src`` where the package is not installed. The data root is ``--data-root`` or
$MOTIONSYNTH_DATA. On a CPU (``--device cpu``) it runs the same way, for tests at a tiny size.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from motionsynth import checkpoint as ckpt  # noqa: E402
from motionsynth.config import preset, set_option, with_overrides  # noqa: E402
from motionsynth.train import train  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out", type=Path, help="output folder (created); the exported checkpoint lands in it")
    p.add_argument("--preset", default="paper", choices=["paper", "cpu"])
    p.add_argument("--data", default="cmu")
    p.add_argument("--data-root", default=None)
    p.add_argument("--minutes", type=float, default=12.0, help="training time budget (default 12)")
    p.add_argument("--steps", type=int, default=1_000_000, help="step limit (default: the time budget decides)")
    p.add_argument("--batch-size", type=int, default=None)
    p.add_argument("--lr", type=float, default=None)
    p.add_argument("--checkpoint-every", type=int, default=1000)
    p.add_argument("--init-from", default=None, help="start from this checkpoint (training or shipped)")
    p.add_argument("--set", action="append", default=[], metavar="SECTION.FIELD=VALUE")
    p.add_argument("--device", default="cuda")
    p.add_argument("--no-bf16", action="store_true", help="float32 throughout")
    args = p.parse_args(argv)
    if args.device.startswith("cuda"):
        import torch

        if not torch.cuda.is_available():
            sys.exit("train_gpu.py: no CUDA device here; pass --device cpu to run on the CPU")
        torch.backends.cuda.matmul.allow_tf32 = True
        torch.backends.cudnn.allow_tf32 = True
    cfg = preset(args.preset)
    cfg.data = args.data
    cfg = with_overrides(cfg, steps=args.steps, batch_size=args.batch_size, lr=args.lr,
                         checkpoint_every=args.checkpoint_every, keep_checkpoints=1)
    cfg.train.bf16 = not args.no_bf16
    for assignment in args.set:
        set_option(cfg, assignment)
    run_dir = args.out / "run"
    t0 = time.time()
    trainer = train(cfg, run_dir, data_root=args.data_root, device=args.device, init_from=args.init_from,
                    budget_s=60.0 * args.minutes)
    newest = ckpt.resolve(run_dir)
    for name in (ckpt.MODEL_FILE, ckpt.RECORD_FILE, ckpt.TRAIN_FILE):
        shutil.copy2(newest / name, args.out / name)
    shutil.copy2(run_dir / "log.jsonl", args.out / "log.jsonl")
    print(f"step {trainer.step} after {(time.time() - t0) / 60:.1f} min; checkpoint exported to {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
