"""The seed's one experiment: diversity of the two-branch against the one-branch CVAE on Human3.6M ("ours w/o
action"; the supplementary, section 4.1, reports 0.26 against 0.16).

One command trains both models with the same settings (``motionsynth train --data h36m-dlow ...``, then the same
with ``--one-branch``), scores both with the DLow protocol (``motionsynth evaluate --protocol h36m-stochastic``) and
prints one table: APD (the diversity), ADE, FDE, MMADE, MMFDE of both models, and the baselines of the same run.

    .venv/bin/python scripts/seed_experiment.py --data-root DIR --out runs/seed_experiment [--steps N]
        [--preset cpu|paper] [--set SECTION.FIELD=VALUE ...] [--samples 50] [--max-windows N] [--skip-train]

Both runs train on DLow's split (S1, S5-S8; S9 and S11 are the protocol's test subjects) at its 50 fps, so the
window must hold the protocol's 125 frames: the ``cpu`` preset's 64-frame window becomes 128 (the paper's T) unless
``--set model.window=...`` says otherwise. The commands are printed before they run; the table is written to
``OUT/seed_experiment.md`` and ``OUT/seed_experiment.json`` too.
"""

from __future__ import annotations

import argparse
import json
import shlex
import subprocess
import sys
from pathlib import Path

VARIANTS = (("two-branch CVAE", "two_branch", []), ("one-branch CVAE", "one_branch", ["--one-branch"]))
METRICS = ("APD", "ADE", "FDE", "MMADE", "MMFDE")
PAPER_DIVERSITY = {"two-branch CVAE": 0.26, "one-branch CVAE": 0.16}


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--data-root", default=None, metavar="DIR", help="holds h36m/S1/... (default $MOTIONSYNTH_DATA)")
    p.add_argument("--out", default="runs/seed_experiment", metavar="DIR", help="the two runs and the table")
    p.add_argument("--data", default="h36m-dlow", help="training data (default h36m-dlow: DLow's split, 50 fps)")
    p.add_argument("--preset", default="cpu", choices=["cpu", "paper"])
    p.add_argument("--steps", type=int, default=None, help="training steps of each run (default: the preset's)")
    p.add_argument("--seed", type=int, default=0, help="training seed (the same for both) and evaluation noise seed")
    p.add_argument("--set", action="append", default=[], metavar="SECTION.FIELD=VALUE",
                   help="config overrides for both runs (repeatable), as motionsynth train --set")
    p.add_argument("--device", default=None, help="training device (cpu, cuda, ...)")
    p.add_argument("--samples", type=int, default=50, help="K of the protocol (default 50, DLow's)")
    p.add_argument("--max-windows", type=int, default=None, metavar="N",
                   help="score at most N windows per action (evenly spaced; default all)")
    p.add_argument("--skip-train", action="store_true", help="score the runs already in OUT")
    return p.parse_args(argv)


def run(cmd: list[str], capture: bool = False) -> str:
    print("$ " + " ".join(shlex.quote(c) for c in cmd), flush=True)
    done = subprocess.run(cmd, check=True, stdout=subprocess.PIPE if capture else None, text=True)
    return done.stdout or ""


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    motionsynth = [sys.executable, "-m", "motionsynth"]
    root = ["--data-root", args.data_root] if args.data_root else []
    sets = list(args.set)
    if args.preset == "cpu" and not any(s.strip().startswith("model.window=") for s in sets):
        sets.append("model.window=128")  # 125 frames at 50 fps must fit one window
    results = {}
    for title, folder, flags in VARIANTS:
        run_dir = out / folder
        if not args.skip_train:
            cmd = motionsynth + ["train", "--data", args.data, "--preset", args.preset, "--out", str(run_dir),
                                 "--seed", str(args.seed), *root, *flags]
            cmd += ["--steps", str(args.steps)] if args.steps is not None else []
            cmd += ["--device", args.device] if args.device else []
            for s in sets:
                cmd += ["--set", s]
            run(cmd)
        scores = out / f"{folder}_h36m_stochastic.json"
        cmd = motionsynth + ["evaluate", "--protocol", "h36m-stochastic", "--checkpoint", str(run_dir), *root,
                             "--samples", str(args.samples), "--seed", str(args.seed), "--out", str(scores), "--quiet"]
        cmd += ["--max-windows", str(args.max_windows)] if args.max_windows else []
        report = run(cmd, capture=True)  # the text report (every window listed) goes to a file beside the JSON
        scores.with_suffix(".txt").write_text(report)
        results[title] = json.loads(scores.read_text())
    table, record = summarise(results, args)
    print(table)
    (out / "seed_experiment.md").write_text(table + "\n")
    (out / "seed_experiment.json").write_text(json.dumps(record, indent=1) + "\n")
    print(f"\nwritten: {out / 'seed_experiment.md'}, {out / 'seed_experiment.json'}")
    return 0


def summarise(results: dict[str, dict], args: argparse.Namespace) -> tuple[str, dict]:
    """The table (markdown) and its record: both models, then the baselines of the first run (same windows)."""
    first = next(iter(results.values()))
    average = first["data"]["average"]
    baselines = [m for m in average if not m.startswith("model")]
    lines = [f"Seed experiment: two-branch vs one-branch CVAE, Human3.6M, DLow protocol (h36m-stochastic), K = "
             f"{args.samples}, {sum(first['data']['windows'].values())} windows; metres, APD = diversity (higher = more "
             "diverse), the rest lower = better", "",
             "| model | steps | APD | ADE | FDE | MMADE | MMFDE | paper's diversity |",
             "|---|---:|---:|---:|---:|---:|---:|---:|"]
    record = {"samples": args.samples, "data": args.data, "preset": args.preset, "models": {}, "baselines": {}}
    for title, r in results.items():
        model = next(m for m in r["data"]["average"] if m.startswith("model"))
        values = r["data"]["average"][model]
        step = r["checkpoint"].split("step ")[-1].split(",")[0] if "step " in (r["checkpoint"] or "") else "?"
        lines.append(f"| {title} | {step} | " + " | ".join(f"{values[k]:.3f}" for k in METRICS)
                     + f" | {PAPER_DIVERSITY[title]:.2f} |")
        record["models"][title] = {"checkpoint": r["checkpoint"], **{k: values[k] for k in METRICS}}
    for m in baselines:
        lines.append(f"| {m} (baseline) | | " + " | ".join(f"{average[m][k]:.3f}" for k in METRICS) + " | |")
        record["baselines"][m] = {k: average[m][k] for k in METRICS}
    two, one = (record["models"][t]["APD"] for t, _, _ in VARIANTS)
    record["apd_ratio_two_over_one"] = two / one if one else None
    lines += ["", f"APD two-branch / one-branch: {two / one:.2f} (the paper: 0.26 / 0.16 = 1.63)" if one else
              "APD of the one-branch model is 0",
              "The paper's diversity figures are context: the supplementary does not define its diversity score's "
              "units or windows, so only the ratio is comparable, not the values."]
    return "\n".join(lines), record


if __name__ == "__main__":
    sys.exit(main())
