"""Plot a training run's loss curves and validation errors from its log.jsonl.

    python scripts/plot_training.py RUN_DIR --out docs/training_cmu.png
    python scripts/plot_training.py FIRST_RUN FINE_TUNED_RUN --out docs/training_cmu.png

Several runs (a run and the runs fine-tuned from it, in order) are drawn as one curve: each later run replaces
the earlier runs' entries from its first step on, and a dotted line marks where it starts.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))
from motionsynth.train import baseline_of  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", nargs="+")
    ap.add_argument("--out", required=True)
    ap.add_argument("--title", default=None)
    args = ap.parse_args()
    train, val, starts = [], [], []
    for run in args.run_dir:
        entries = [json.loads(line) for line in (Path(run) / "log.jsonl").read_text().splitlines()]
        if not entries:
            continue
        first = entries[0]["step"]
        if train or val:
            starts.append(first)
        train = [e for e in train if e["step"] < first] + [e for e in entries if "validation" not in e]
        val = [e for e in val if e["step"] < first] + [e for e in entries if "validation" in e]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.2))
    for ax in (ax1, ax2):
        for step in starts:
            ax.axvline(step, color="grey", ls=":", lw=1)
    steps = [e["step"] for e in train]
    for key, label in (("app_rec", "appearance, reconstructive"), ("app_gen", "appearance, generative"),
                       ("kl_rec", "KL reconstructive"), ("kl_gen", "KL generative"), ("adv", "adversarial (G)"),
                       ("d", "discriminator")):
        if train and key in train[0]:
            ax1.plot(steps, [e[key] for e in train], label=label, lw=1)
    ax1.set_yscale("log")
    ax1.set_xlabel("step")
    ax1.set_ylabel("loss (log scale)")
    ax1.set_title("training losses")
    ax1.legend(fontsize=8)
    if val:
        vsteps = [e["step"] for e in val]
        colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        for i, task in enumerate(val[0]["validation"]):
            rows = [e["validation"][task] for e in val]
            ax2.plot(vsteps, [r["model_mm"] for r in rows], color=colours[i % 10], label=f"{task}: model")
            bname, bval = baseline_of(rows[-1])
            ax2.axhline(bval, color=colours[i % 10], ls="--", lw=1, label=f"{task}: {bname}")
        ax2.set_yscale("log")
        ax2.set_xlabel("step")
        ax2.set_ylabel("MPJPE on missing entries (mm, log)")
        ax2.set_title("validation on the test split (dashed: baseline)")
        ax2.legend(fontsize=6.5, ncol=2)
    fig.suptitle(args.title or " + ".join(args.run_dir))
    fig.tight_layout()
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=90)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
