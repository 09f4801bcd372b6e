"""``make bench``: every evaluation protocol on the shipped checkpoints, baselines in the same run.

    .venv/bin/python benchmarks/run_all.py                  # the full benchmark (target: < 15 min on 2 cores)
    .venv/bin/python benchmarks/run_all.py --quick          # a few windows per protocol, to check the pipeline
    .venv/bin/python benchmarks/run_all.py --only cmu-predict,speed

Writes ``benchmarks/results/REPORT.md`` (every table, notes, a verdict per protocol, plots) and
``benchmarks/results/results.json`` (every number and every window used). To fit the time budget some protocols
evaluate a deterministic, evenly spaced subset of their windows (``BENCH`` below); the report says which.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import traceback
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from motionsynth import hardware  # noqa: E402
from motionsynth import evaluation as ev  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results"
#: The evaluation protocols, then the speed benchmark (bench_speed.py), in report order.
NAMES = (*ev.PROTOCOLS, "speed")
#: What `make bench` runs: the protocols of the shipped checkpoints (the Human3.6M ones need a checkpoint trained on
#: a copy of Human3.6M, which cannot ship; `motionsynth evaluate --protocol h36m-... --checkpoint C` runs them).
DEFAULT = ("cmu-predict", "cmu-stochastic", "bandai-inbetween", "completion", "action-generation", "speed")

#: Per-protocol arguments of the full benchmark: window caps keep the total on 2 CPU cores under ~15 minutes.
BENCH: dict[str, dict] = {
    # 1100 per action: the 5 comparable actions keep every window (the exact MSR-GCN / PGBIG test set; jumping has
    # 1009), washwindow and walking_extra are subsampled; LTD's 8 windows per file are all kept.
    "cmu-predict": {"max_windows": 1100, "samples": 10},
    "cmu-stochastic": {"max_windows": 60, "samples": 50},
    "bandai-inbetween": {"samples": 10},
    "completion": {"max_windows": 96, "samples": 5},
    "action-generation": {"samples": 20, "temperatures": (0.0, 0.5, 1.0, 1.5)},
    "speed": {"repeats": 5},
}
#: What the report says about the subsampling above.
BENCH_SUBSAMPLING = (
    "cmu-predict: every sliding window of walking, running, soccer, basketball and jumping, and every LTD window; "
    "washwindow and walking_extra capped at 1100 sliding windows each. cmu-stochastic: at most 60 windows per "
    "action. completion: 96 windows per dataset. bandai-inbetween and action-generation: every test window. "
    "Capped sets are evenly spaced over the action's windows (deterministic), never random."
)
QUICK: dict[str, dict] = {
    "cmu-predict": {"max_windows": 4, "samples": 2},
    "cmu-stochastic": {"max_windows": 2, "samples": 8},
    "bandai-inbetween": {"max_windows": 8, "samples": 2},
    "completion": {"max_windows": 4, "samples": 2},
    "action-generation": {"samples": 2, "temperatures": (1.0,), "max_windows": 40},
    "speed": {"repeats": 1},
}


# ---------------------------------------------------------------------------------------------- verdicts
def _model_vs_best(values: dict[str, float], lower_is_better: bool = True) -> tuple[str, float, str, float]:
    """(model name, model value, best baseline name, its value) from a method -> value dict."""
    models = {k: v for k, v in values.items() if k.startswith("model")}
    base = {k: v for k, v in values.items() if not k.startswith("model") and not k.startswith("real")}
    pick = min if lower_is_better else max
    m = pick(models, key=models.get)
    b = pick(base, key=base.get)
    return m, models[m], b, base[b]


def verdict(res: ev.EvalResult) -> list[str]:
    """Plain sentences comparing the model's best row with the best baseline, wins and losses alike."""
    out = []
    if res.protocol == "cmu-predict":
        for variant, d in res.data.items():
            avg = d["average"]
            first = next(k for k in avg if k.startswith("model (sample 1"))
            best_base = {h: min((avg[b]["scored_mm"][i], b) for b in avg if not b.startswith("model"))
                         for i, h in enumerate(ev.CMU_PUBLISHED_MS)}
            wins = sum(avg[first]["scored_mm"][i] < best_base[h][0] for i, h in enumerate(ev.CMU_PUBLISHED_MS))
            i = len(ev.CMU_PUBLISHED_MS) - 1
            out.append(f"[{variant}] {first} beats the best baseline at {wins} of 6 horizons "
                       f"({len(d['average_actions'])}-action average); at "
                       f"'1000 ms' (417 ms real) {avg[first]['scored_mm'][i]:.1f} mm against "
                       f"{best_base[1000][0]:.1f} mm ({best_base[1000][1]}).")
        beside = res.data.get("sliding", {}).get("pgbig", {})
        if "average" in beside:
            avg = beside["average"]
            ratios = [m / p for m, p in zip(avg["model"], avg["PGBIG (published)"])]
            ahead = [a for a, r in beside["actions"].items() if r["model"][-1] < r["PGBIG (published)"][-1]]
            out.append(f"Beside PGBIG's published figures (sliding, loader units, mean of "
                       f"{len(beside['average_actions'])} actions): the model's error is {ratios[0]:.2f}x PGBIG's "
                       f"at 80 ms, {ratios[3]:.2f}x at 400 ms, {ratios[-1]:.2f}x at 1000 ms; at 1000 ms below "
                       f"PGBIG's on {', '.join(ahead) if ahead else 'no action'}.")
    elif res.protocol == "cmu-stochastic":
        avg = res.data["average"]
        for k in ("ADE", "FDE", "MMADE", "MMFDE"):
            m, mv, b, bv = _model_vs_best({n: v[k] for n, v in avg.items()})
            out.append(f"{k}: {m} {mv:.3f} m vs best baseline {b} {bv:.3f} m -> "
                       f"{'model better' if mv < bv else 'BASELINE BETTER'}.")
        m, mv, b, bv = _model_vs_best({n: v["APD"] for n, v in avg.items()}, lower_is_better=False)
        out.append(f"APD (diversity): {m} {mv:.3f} m vs {b} {bv:.3f} m.")
    elif res.protocol == "bandai-inbetween":
        meth = res.data["methods"]
        for i, g in enumerate(res.data["gaps"]):
            m, mv, b, bv = _model_vs_best({n: v["L2P"][i] for n, v in meth.items()})
            out.append(f"gap {g}: L2P {m} {mv:.3f} vs {b} {bv:.3f} -> "
                       f"{'model better' if mv < bv else 'BASELINE BETTER'}.")
    elif res.protocol == "completion":
        for name, d in res.data.items():
            masks = d["masks"]
            wins = 0
            for vals in masks.values():
                _, mv, _, bv = _model_vs_best(vals)
                wins += mv < bv
            mean = {k: float(np.mean([v[k] for v in masks.values()])) for k in next(iter(masks.values()))}
            m, mv, b, bv = _model_vs_best(mean)
            out.append(f"[{name}] the model beats every baseline on {wins} of {len(masks)} masks; mean over masks "
                       f"{m} {mv:.1f} mm vs {b} {bv:.1f} mm.")
    elif res.protocol == "action-generation":
        meth = res.data["methods"]
        real = meth["real test windows (ceiling)"]
        for name, v in meth.items():
            if name.startswith("model"):
                out.append(f"{name}: accuracy {v['accuracy']:.3f} (real {real['accuracy']:.3f}), style accuracy "
                           f"{v['style_accuracy']:.3f} (real {real['style_accuracy']:.3f}), FID_test "
                           f"{v['FID_test']:.2f}, diversity {v['diversity']:.2f} (real {real['diversity']:.2f}).")
    return out


# ---------------------------------------------------------------------------------------------- plots
def plots(results: dict[str, ev.EvalResult], out: Path) -> list[tuple[str, str]]:
    """PNG figures; returns (file name, caption) pairs."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    made = []

    def save(fig, name: str, caption: str) -> None:
        fig.tight_layout()
        fig.savefig(out / name, dpi=110)
        plt.close(fig)
        made.append((name, caption))

    r = results.get("cmu-predict")
    if r is not None:
        fig, axes = plt.subplots(1, len(r.curves), figsize=(6 * len(r.curves), 4), squeeze=False)
        for ax, (variant, c) in zip(axes[0], r.curves.items()):
            for m, y in c["mm"].items():
                ax.plot(c["x_ms_real"], y, marker=".", label=m)
            ax.set_xlabel("time after the last given frame, ms (60 fps)")
            ax.set_ylabel(f"MPJPE, mm ({len(r.data[variant]['average_actions'])}-action average)")
            ax.set_title(f"cmu-predict [{variant}]")
            top = ax.secondary_xaxis("top", functions=(lambda x: x * 60 / 25, lambda x: x * 25 / 60))
            top.set_xlabel("published label, ms (assumes 25 fps)")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
        save(fig, "cmu_predict_error_vs_horizon.png", "cmu-predict: MPJPE against the prediction horizon")
    r = results.get("bandai-inbetween")
    if r is not None:
        fig, axes = plt.subplots(1, 2, figsize=(11, 4))
        for ax, key, label in ((axes[0], "L2P", "L2P (training-set std units)"), (axes[1], "MPJPE_mm", "MPJPE, mm")):
            for m, y in r.curves[key].items():
                ax.plot(r.curves["gaps"], y, marker="o", label=m)
            ax.set_xlabel("gap length, frames at 30 fps")
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
        axes[0].legend(fontsize=8)
        fig.suptitle("bandai-inbetween: error against gap length")
        save(fig, "bandai_inbetween_error_vs_gap.png", "bandai-inbetween: L2P and MPJPE against the gap length")
    r = results.get("action-generation")
    if r is not None:
        fig, ax = plt.subplots(figsize=(6, 4.5))
        c = r.curves
        ax.plot(c["diversity"], c["accuracy"], marker="o", label="model (temperature sweep)")
        prior = [v for name, v in r.data["methods"].items() if "conditional prior" in name]
        if prior:
            ax.plot([v["diversity"] for v in prior], [v["accuracy"] for v in prior], marker="s", ls="--",
                    label="model, z from the conditional prior (same temperatures)")
        for t, x, y in zip(c["temperature"], c["diversity"], c["accuracy"]):
            ax.annotate(f"T={t:g}", (x, y), textcoords="offset points", xytext=(4, 4), fontsize=8)
        for name, v in r.data["methods"].items():
            if not name.startswith("model"):
                ax.scatter([v["diversity"]], [v["accuracy"]], marker="*", s=120, label=name)
        ax.set_xlabel("diversity (recogniser feature units)")
        ax.set_ylabel("action recognition accuracy")
        ax.set_title("action-generation: diversity against accuracy")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        save(fig, "action_generation_diversity_vs_accuracy.png",
             "action-generation: diversity against recognition accuracy (temperatures of the prior)")
    r = results.get("completion")
    if r is not None:
        for name, d in r.data.items():
            masks = list(d["masks"])
            methods = list(d["masks"][masks[0]])
            fig, ax = plt.subplots(figsize=(10, 4))
            w = 0.8 / len(methods)
            for i, m in enumerate(methods):
                ax.bar(np.arange(len(masks)) + i * w, [d["masks"][k][m] for k in masks], w, label=m)
            ax.set_xticks(np.arange(len(masks)) + 0.4 - w / 2, [k.split(",")[0] for k in masks], rotation=30,
                          ha="right", fontsize=8)
            ax.set_ylabel("MPJPE on missing entries, mm")
            ax.set_title(f"completion [{name}]")
            ax.legend(fontsize=8)
            save(fig, f"completion_{name}.png", f"completion [{name}]: error per mask")
    return made


# ---------------------------------------------------------------------------------------------- report
def report(results: dict[str, ev.EvalResult], failures: dict[str, str], figures, total: float, quick: bool) -> str:
    from motionsynth.checkpoint import code_revision

    import torch

    lines = ["# motionsynth benchmark report", "",
             f"Generated by `benchmarks/run_all.py{' --quick' if quick else ''}` (`make bench`) on "
             f"{time.strftime('%Y-%m-%d %H:%M')}; code {code_revision()}; {hardware.describe()}; "
             f"torch {torch.__version__}; total {total / 60:.1f} min.", "",
             "Every protocol runs the model and its baselines on the same windows, masks and units. Where the model "
             "loses to a baseline, the table shows it and the verdict says so. All numbers are from this run; "
             "every window used is listed in `results.json`.", ""]
    if quick:
        lines += ["**Quick run: a handful of windows per protocol, for checking the pipeline only.**", ""]
    else:
        lines += [f"Subsampling to keep the run short: {BENCH_SUBSAMPLING}", ""]
    lines += ["Contents: " + ", ".join(f"[{n}](#{n})" for n in list(results) + list(failures)), ""]
    for name, res in results.items():
        lines += [f"## {name}", "", f"{res.description}. Checkpoint: {res.checkpoint}. Settings: "
                  + ", ".join(f"`{k}={v}`" for k, v in res.settings.items()) + f". Time {res.seconds:.0f} s.", ""]
        v = verdict(res)
        if v:
            lines += ["**Verdict.**", ""] + [f"- {s}" for s in v] + [""]
        for t in res.tables:
            lines += [t.markdown(), ""]
        lines += ["Notes:", ""] + [f"- {n}" for n in res.notes] + [""]
        shown = [w if len(w) <= 240 else w[:240] + " ..." for w in res.windows[:8]]
        lines += [f"Windows ({len(res.windows)} lines in results.json), first lines:", "", "```"] + shown
        lines += (["..."] if len(res.windows) > len(shown) else []) + ["```", ""]
        for fname, caption in figures:
            if fname.startswith(name.replace("-", "_")):
                lines += [f"![{caption}]({fname})", "", f"*{caption}*", ""]
    for name, err in failures.items():
        lines += [f"## {name}", "", "**FAILED** in this run:", "", "```", err.strip()[-3000:], "```", ""]
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data-root", default=None)
    ap.add_argument("--out", type=Path, default=RESULTS)
    ap.add_argument("--only", default=None, help=f"comma-separated protocols (default: {','.join(DEFAULT)})")
    ap.add_argument("--quick", action="store_true", help="a few windows per protocol (pipeline check)")
    ap.add_argument("--no-progress", action="store_true")
    args = ap.parse_args()
    print(hardware.describe(), flush=True)
    names = args.only.split(",") if args.only else list(DEFAULT)
    unknown = [n for n in names if n not in NAMES]
    if unknown:
        ap.error(f"unknown protocols {unknown}; choose from {', '.join(NAMES)}")
    settings = QUICK if args.quick else BENCH
    args.out.mkdir(parents=True, exist_ok=True)
    t0 = time.time()
    results: dict[str, ev.EvalResult] = {}
    failures: dict[str, str] = {}
    for name in names:
        print(f"== {name} ...", flush=True)
        kw = dict(settings.get(name, {}), data_root=args.data_root, progress=not args.no_progress)
        try:
            if name == "speed":
                import bench_speed

                steps = {"timed": 1, "warmup": 1} if args.quick else {"timed": 2, "warmup": 1}
                results[name] = bench_speed.run(data_root=args.data_root, repeats=kw["repeats"], steps=steps,
                                                progress=kw["progress"])
            else:
                results[name] = ev.run_protocol(name, **kw)
            print(results[name].text(show_windows=3), flush=True)
        except Exception:  # a failing protocol is reported, the others still run
            failures[name] = traceback.format_exc()
            print(failures[name], file=sys.stderr, flush=True)
    total = time.time() - t0
    figures = plots(results, args.out)
    payload = {"generated": time.strftime("%Y-%m-%dT%H:%M:%S%z"), "cpu": hardware.facts(), "total_seconds": round(total, 1),
               "quick": args.quick, "settings": {k: {kk: list(vv) if isinstance(vv, tuple) else vv
                                                     for kk, vv in v.items()} for k, v in settings.items()},
               "results": {k: v.to_dict() for k, v in results.items()}, "failures": failures}
    (args.out / "results.json").write_text(json.dumps(payload, indent=1) + "\n")
    (args.out / "REPORT.md").write_text(report(results, failures, figures, total, args.quick) + "\n")
    print(f"wrote {args.out / 'REPORT.md'} and results.json ({total / 60:.1f} min)")
    return 1 if failures else 0


if __name__ == "__main__":
    raise SystemExit(main())
