"""``motionsynth demo``: one HTML page that shows every task of the shipped model side by side.

Prediction, in-betweening, key-frame interpolation, limb repair, spatio-temporal recovery and generation from an
action label, each with K samples, drawn as GIFs (the input or a real reference clip first, given joints grey,
synthesised ones coloured), with the mask spelled out, the action and the time synthesis took.

Inputs are real test clips when a data root is there (CMU-Mocap ``test/`` at its own 120 Hz, Bandai-Namco clip
ids 007-008), always the same files and the middle of each, so the page is the same on every run; without data,
each input is a motion the model first generates itself from the task's action label. A clip at another rate than
the model's is completed at the model's rate and its samples come back at the clip's rate with its frame numbers
(`Synthesizer.complete`, ``rate="input"``), so the masks and frame numbers on the page are the clip's; generated
samples are at the model's rate. Nothing is downloaded and everything runs on the CPU: about a minute on two
cores.
"""

from __future__ import annotations

import datetime as _dt
import html
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Sequence

from motionsynth.checkpoint import training_stages
from motionsynth.masks import describe_mask, parse_mask
from motionsynth.motion import Motion
from motionsynth.train import baseline_of

#: Demo task keys, in page order.
TASK_NAMES = ("prediction", "inbetweening", "keyframes", "limb_repair", "recovery", "generation")


@dataclass(frozen=True)
class Task:
    key: str
    title: str
    what: str  # one sentence for the page
    spec: Callable[[int], str]  # mask text for a clip of T frames
    clips: dict[str, tuple[str, str]]  # dataset -> (file relative to the data root, action label)
    style: str | None = None  # Bandai only


def _predict(T: int) -> str:
    return f"predict:{max(1, round(T / 3))}"


def _inbetween(T: int) -> str:
    context = max(1, round(T / 5))
    gap = max(1, min(T - context - 1, round(T / 2)))
    return f"inbetween:{context}:{gap}"


def _keyframes(T: int) -> str:
    return f"keyframes:{max(2, round(T / 6))}"


TASKS = (
    Task("prediction", "Prediction", "The first third of the clip is given; the model continues it.",
         _predict, {"cmu": ("cmu_mocap/test/walking/walking_1.txt", "walking"),
                    "bandai": ("bandai_namco_2/data/dataset-2_walk_normal_007.bvh", "walk")}),
    Task("inbetweening", "In-betweening", "A start and an end are given; the model fills the gap between them.",
         _inbetween, {"cmu": ("cmu_mocap/test/running/running_1.txt", "running"),
                      "bandai": ("bandai_namco_2/data/dataset-2_run_active_007.bvh", "run")}),
    Task("keyframes", "Key-frame interpolation", "Only every k-th pose is given; the model animates between them.",
         _keyframes, {"cmu": ("cmu_mocap/test/basketball/basketball_1.txt", "basketball"),
                      "bandai": ("bandai_namco_2/data/dataset-2_wave-both-hands_feminine_007.bvh",
                                 "wave-both-hands")}),
    Task("limb_repair", "Limb repair", "The left arm and right leg are missing in every frame (lost markers); the "
         "model re-creates them from the rest of the body.", lambda T: "joints:left_arm,right_leg",
         {"cmu": ("cmu_mocap/test/soccer/soccer_1.txt", "soccer"),
          "bandai": ("bandai_namco_2/data/dataset-2_walk_elderly_007.bvh", "walk")}),
    Task("recovery", "Spatio-temporal recovery", "60% of all joint positions, picked at random over joints and "
         "frames, are missing; the model recovers them.", lambda T: "random:0.6:seed=7",
         {"cmu": ("cmu_mocap/test/jumping/jumping_1.txt", "jumping"),
          "bandai": ("bandai_namco_2/data/dataset-2_raise-up-both-hands_youthful_007.bvh",
                     "raise-up-both-hands")}),
    Task("generation", "Generation from an action label", "Nothing is given but the label; the first panel is a "
         "real test clip of the same action for comparison (the model does not see it).", lambda T: "empty",
         {"cmu": ("cmu_mocap/test/walking_extra/walking_6.txt", "walking"),
          "bandai": ("bandai_namco_2/data/dataset-2_walk_youthful_008.bvh", "walk")}),
)

#: Styles shown in the Bandai section (generation of one action in each).
BANDAI_STYLES = ("elderly", "feminine", "exhausted")
BANDAI_STYLE_ACTION = "walk"


@dataclass
class Example:
    """One task on the page: what was asked, what came back, how long it took."""

    key: str
    title: str
    what: str
    spec: str
    described: str
    action: str | None
    style: str | None
    source: str
    reference_title: str
    seconds: float
    gif: str
    frames: int
    fps: float
    extra: list[str] = field(default_factory=list)


# ---------------------------------------------------------------------------------------------- inputs
def _dataset_key(synth) -> str:
    data = str(synth.record.get("data", ""))
    return "bandai" if data.startswith("bandai") else "cmu"


def _read_clip(path: Path, dataset: str) -> Motion:
    """A demo clip at its own frame rate."""
    if dataset == "cmu":
        from motionsynth.formats.expmap import read_cmu_expmap

        clip = read_cmu_expmap(path)[1:]  # frame 0 of every CMU file is a rest (T) pose
    else:
        from motionsynth.formats.bvh import read_bvh

        clip = read_bvh(path)
    return clip


def _middle(clip: Motion, frames: int) -> tuple[Motion, int]:
    start = max(0, (clip.num_frames - frames) // 2)
    return clip[start:start + frames], start


def _frames(seconds: float, fps: float) -> int:
    return max(16, int(round(seconds * fps)))


def _input_for(synth, task: Task, dataset: str, data_root: Path | None, seconds: float, seed: int
               ) -> tuple[Motion, str, str | None, str]:
    """(clip, where it came from, action label, panel title) for a task: ``seconds`` long, at the file's rate
    (a generated input: at the model's)."""
    rel, action = task.clips[dataset]
    action = action if action in synth.actions else None
    if data_root is not None and (data_root / rel).is_file():
        clip = _read_clip(data_root / rel, dataset)
        if clip.skeleton.same_structure(synth.skeleton) and clip.num_frames >= 16:
            part, start = _middle(clip, _frames(seconds, clip.fps))
            where = f"{rel}, frames {start}-{start + part.num_frames - 1} at {clip.fps:g} fps"
            title = "real clip (reference)" if task.key == "generation" else "input (colour: original)"
            return part, where, action, title
    made = synth.generate(action, frames=_frames(seconds, synth.fps), samples=1, seed=1000 + seed)[0]
    where = f"generated by the model from the label {action or '(none)'} (seed {1000 + seed}): no data root"
    title = "generated (reference)" if task.key == "generation" else "input (generated)"
    return made, where, action, title


# ---------------------------------------------------------------------------------------------- synthesis
def _run_example(synth, task: Task, clip: Motion, where: str, action: str | None, style: str | None,
                 ref_title: str, out: Path, name: str, samples: int, size: int, seed: int, quiet: bool) -> Example:
    from motionsynth import render

    T = clip.num_frames
    spec = task.spec(T)
    mask = parse_mask(spec, T, synth.skeleton, rng=seed)
    t0 = time.perf_counter()
    if task.key == "generation":  # as long as the reference clip, at the model's rate
        frames = max(1, int(round(clip.duration * synth.fps))) if abs(clip.fps - synth.fps) > 1e-6 else T
        results = synth.generate(action, style=style, frames=frames, samples=samples, seed=seed)
    else:  # at the clip's rate and frame numbers
        results = synth.complete(clip, mask, action=action, style=style, samples=samples, seed=seed)
    seconds = time.perf_counter() - t0
    titles = [ref_title] + [f"sample {k}" for k in range(1, samples + 1)]
    gif = out / f"{name}.gif"
    t1 = time.perf_counter()
    render.render_animation([clip] + results, gif, masks=[mask] + [r.extras["mask"] for r in results],
                            titles=titles, size=size, progress=False)
    if not quiet:
        print(f"{name}: {spec} on {T} frames at {clip.fps:g} fps, synthesised in {seconds * 1000:.0f} ms, "
              f"drawn in {time.perf_counter() - t1:.1f} s", file=sys.stderr)
    return Example(task.key, task.title, task.what, spec, describe_mask(mask, synth.skeleton), action, style,
                   where, ref_title, seconds, gif.name, results[0].num_frames, results[0].fps)


def _section(synth, dataset: str, data_root: Path | None, out: Path, prefix: str, tasks: Sequence[str],
             samples: int, size: int, seconds: float, seed: int, quiet: bool) -> list[Example]:
    examples = []
    for i, task in enumerate(t for t in TASKS if t.key in tasks):
        clip, where, action, title = _input_for(synth, task, dataset, data_root, seconds, seed + i)
        style = clip.labels.get("style") if clip.labels.get("style") in synth.styles else None
        examples.append(_run_example(synth, task, clip, where, action, style, title, out, f"{prefix}{task.key}",
                                     samples, size, seed, quiet))
    return examples


def _style_examples(synth, data_root: Path | None, out: Path, samples: int, size: int, seconds: float,
                    seed: int, quiet: bool) -> list[Example]:
    """Generation of one action in several styles (Bandai-Namco), each next to a real clip of that style."""
    action = BANDAI_STYLE_ACTION if BANDAI_STYLE_ACTION in synth.actions else (synth.actions or [None])[0]
    examples = []
    for style in [s for s in BANDAI_STYLES if s in synth.styles]:
        rel = f"bandai_namco_2/data/dataset-2_{action}_{style}_007.bvh"
        task = Task("generation", f"Style: {action}, {style}", f"Generated from the labels action={action}, "
                    f"style={style}; the first panel is a real test clip with those labels (not seen by the "
                    "model).", lambda T: "empty", {"bandai": (rel, action)})
        clip, where, _, title = _input_for(synth, task, "bandai", data_root, seconds, seed)
        examples.append(_run_example(synth, task, clip, where, action, style, title, out,
                                     f"bandai_style_{style}", samples, size, seed, quiet))
    return examples


# ---------------------------------------------------------------------------------------------- page
_CSS = """
:root { color-scheme: dark; }
body { margin: 0; background: #15171c; color: #d9dce3; font: 15px/1.5 system-ui, -apple-system, "Segoe UI",
       Roboto, sans-serif; }
main { max-width: 1100px; margin: 0 auto; padding: 28px 20px 60px; }
h1 { font-size: 26px; margin: 0 0 4px; color: #fff; }
h2 { font-size: 19px; margin: 0 0 6px; color: #fff; }
h3 { font-size: 21px; margin: 40px 0 10px; color: #fff; border-bottom: 1px solid #2c3039; padding-bottom: 6px; }
p { margin: 4px 0 10px; }
.sub { color: #9aa1ad; }
.card { background: #1d2027; border: 1px solid #2c3039; border-radius: 10px; padding: 16px 18px; margin: 18px 0; }
.card img { display: block; max-width: 100%; height: auto; border-radius: 6px; margin: 10px 0; background: #fff; }
dl { display: grid; grid-template-columns: max-content 1fr; gap: 2px 14px; margin: 6px 0 0; font-size: 14px; }
dt { color: #9aa1ad; }
ol.chain { margin: 0 0 2px; padding-left: 20px; }
ol.chain code { font-size: 12px; word-break: break-word; }
dd { margin: 0; }
code { font: 13px ui-monospace, SFMono-Regular, Menlo, Consolas, monospace; background: #272b33; padding: 1px 5px;
       border-radius: 4px; color: #e8c97a; }
.legend span { display: inline-block; margin-right: 16px; }
.dot { display: inline-block; width: 11px; height: 11px; border-radius: 50%; margin-right: 5px;
       vertical-align: -1px; }
.note { border-left: 3px solid #e8c97a; padding: 6px 12px; background: #23262d; border-radius: 4px; }
table { border-collapse: collapse; font-size: 14px; margin: 6px 0; }
td, th { padding: 3px 12px 3px 0; text-align: left; }
th { color: #9aa1ad; font-weight: normal; }
footer { margin-top: 40px; color: #79808c; font-size: 13px; }
"""


def _e(text: object) -> str:
    return html.escape(str(text))


def _training_chain(command: str | None) -> str:
    """A record's ``training_command`` (`checkpoint.training_stages`, each stage's run folder named
    RUN_DIR_<step>) as an ordered list, HTML."""
    if not command:
        return _e("(not recorded)")
    stages = training_stages(command)
    if len(stages) == 1:
        return f"<code>{_e(command)}</code>"
    items = "".join(f"<li><code>{_e(stage)}</code></li>" for stage in stages)
    return (f"<ol class='chain'>{items}</ol><span class='sub'>RUN_DIR_N is the run folder of the stage that "
            "reached step N; RUN_DIR that of the last stage.</span>")


def _model_info(synth) -> str:
    rec = synth.record
    data = (rec.get("dataset") or {}).get("name") or rec.get("data")
    # (label, value as HTML)
    rows = [("data", _e(data)), ("skeleton", _e(f"{synth.skeleton.name} ({synth.skeleton.num_joints} joints)")),
            ("frame rate / window", _e(f"{synth.fps:g} fps, {synth.window} frames ({synth.window / synth.fps:.2f} "
                                       "s); longer clips are synthesised window by window")),
            ("training step", _e(f"{rec.get('step')} (code {rec.get('code_revision', 'unknown')})")),
            ("trained with", _training_chain(rec.get("training_command"))),
            ("actions", _e(", ".join(synth.actions) or "(none)"))]
    if synth.styles:
        rows.append(("styles", _e(", ".join(synth.styles))))
    licence = synth.licence
    if licence:
        rows.append(("licence", _e(f"{licence.get('name')}: {licence.get('terms')}")))
    out = "<dl>" + "".join(f"<dt>{_e(k)}</dt><dd>{v}</dd>" for k, v in rows) + "</dl>"
    val = rec.get("validation") or {}
    if val:
        out += ("<p class='sub'>Validation at this step (mean error on the missing entries of held-out windows, "
                "mm; lower is better):</p><table><tr><th>task</th><th>model</th><th>baseline</th></tr>")
        for name, v in val.items():
            base = baseline_of(v)
            b = f"{base[1]:.1f} ({base[0].replace('_', ' ')})" if base else "-"
            out += f"<tr><td>{_e(name)}</td><td>{v.get('model_mm', float('nan')):.1f}</td><td>{_e(b)}</td></tr>"
        out += "</table>"
        worse = [name for name, v in val.items() if _beats_baseline(v) is False]
        if worse:
            out += (f"<p class='note'>At this step the model does not beat the simple baseline on {len(worse)} of "
                    f"{len(val)} validation tasks ({_e(', '.join(worse))}): expect samples there that look like "
                    "the baseline (held poses, straight-line interpolation) and that differ little from each "
                    "other.</p>")
    return out


def _beats_baseline(v: dict) -> bool | None:
    """Whether a validation entry's model error is below its baseline's (None when it has no baseline)."""
    base = baseline_of(v)
    if base is None or "model_mm" not in v:
        return None
    return bool(v["model_mm"] < 0.98 * base[1])


def _example_html(ex: Example) -> str:
    rows = [("mask", f"<code>{_e(ex.spec)}</code>: {_e(ex.described)}"),
            ("action", _e(ex.action or "(none: unconditioned)"))]
    if ex.style:
        rows.append(("style", _e(ex.style)))
    rows += [("input", _e(ex.source)),
             ("length", _e(f"{ex.frames} frames, {ex.frames / ex.fps:.2f} s at {ex.fps:g} fps")),
             ("synthesis", _e(f"{ex.seconds * 1000:.0f} ms for all samples (CPU)"))]
    dl = "<dl>" + "".join(f"<dt>{k}</dt><dd>{v}</dd>" for k, v in rows) + "</dl>"
    return (f"<section class='card' id='{_e(ex.gif[:-4])}'><h2>{_e(ex.title)}</h2><p>{_e(ex.what)}</p>"
            f"<img src='{_e(ex.gif)}' alt='{_e(ex.title)}: {_e(ex.reference_title)}, then the samples' "
            f"loading='lazy'>{dl}</section>")


def _legend(synth) -> str:
    from motionsynth.render import Palette

    p = Palette()
    items = [(p.given, "given (the model keeps these exactly)"), (p.left, "synthesised, left side"),
             (p.right, "synthesised, right side"), (p.centre, "synthesised, spine and head")]
    return "<p class='legend'>" + "".join(f"<span><span class='dot' style='background:{c}'></span>{_e(t)}</span>"
                                         for c, t in items) + "</p>"


def _page(synth, examples: list[Example], bandai, bandai_examples: list[Example], total: float,
          used_data: bool, samples: int) -> str:
    parts = [f"<!doctype html><html lang='en'><head><meta charset='utf-8'><meta name='viewport' "
             f"content='width=device-width, initial-scale=1'><title>motionsynth demo</title><style>{_CSS}</style>"
             "</head><body><main>",
             "<h1>motionsynth demo</h1><p class='sub'>One masked conditional VAE (Cai et al., ICCV 2021) for every "
             "motion task: each task below is the same model with a different mask of given frames and joints. "
             f"Each animation shows the input (or a real reference clip) first, then {samples} samples: "
             "different draws of the model's random latent code for the same request.</p>",
             _legend(synth)]
    if not used_data:
        parts.append("<p class='note'>No data root was found, so every input is a motion the model first generated "
                     "itself from the action label. Set MOTIONSYNTH_DATA (or pass --data-root) to a folder "
                     "holding cmu_mocap/ to see real test clips.</p>")
    parts.append(f"<div class='card'><h2>The model</h2>{_model_info(synth)}</div>")
    ack = (synth.licence or {}).get("acknowledgement")
    parts += [_example_html(ex) for ex in examples]
    if bandai is not None and bandai_examples:
        lic = bandai.licence or {}
        parts.append("<h3>Bandai-Namco model: styles</h3>"
                     f"<p class='note'>This model is trained on Bandai-Namco-Research-Motiondataset-2, licensed "
                     f"{_e(lic.get('name', 'CC BY-NC 4.0'))}: <b>non-commercial use only</b>; the model and what it "
                     f"makes inherit that term. {_e(lic.get('attribution', ''))}</p>"
                     f"<div class='card'><h2>The model</h2>{_model_info(bandai)}</div>")
        parts += [_example_html(ex) for ex in bandai_examples]
    stamp = _dt.datetime.now().strftime("%Y-%m-%d %H:%M")
    parts.append(f"<footer>Written by <code>motionsynth demo</code> on {stamp} in {total:.0f} s on the CPU. "
                 + (_e(ack) if ack else "") + "</footer></main></body></html>")
    return "\n".join(parts)


# ---------------------------------------------------------------------------------------------- entry point
def build_demo(out: Path, checkpoint: str | Path | None = None, data_root: Path | None = None, samples: int = 3,
               size: int = 240, seconds: float = 2.0, tasks: Sequence[str] | None = None, bandai: bool = True,
               seed: int = 0, quiet: bool = False) -> Path:
    """Synthesise every task and write ``out/index.html`` with its GIFs; returns the page's path.

    Args:
        out: folder for the page and the pictures (created).
        checkpoint: the main model (a shipped name or a path; default the shipped CMU model).
        data_root: folder holding cmu_mocap/ (and bandai_namco_2/); None: inputs generated by the model.
        samples: samples per task.
        size: pixel size of one animation panel.
        seconds: length of every example.
        tasks: the task keys to show (default all of `TASK_NAMES`).
        bandai: add the Bandai-Namco section when that model is shipped (and the main one is not it).
    """
    from motionsynth.synthesize import SHIPPED, load

    t0 = time.perf_counter()
    tasks = tuple(tasks) if tasks else TASK_NAMES
    out.mkdir(parents=True, exist_ok=True)
    synth = load(checkpoint)
    dataset = _dataset_key(synth)
    examples = _section(synth, dataset, data_root, out, "", tasks, samples, size, seconds, seed, quiet)
    bandai_synth, bandai_examples = None, []
    has_bandai = (SHIPPED["bandai"] / "model.safetensors").is_file()
    if bandai and has_bandai and dataset != "bandai":
        bandai_synth = load("bandai")
        bandai_examples = _style_examples(bandai_synth, data_root, out, samples, size, seconds, seed, quiet)
        if "inbetweening" in tasks:
            bandai_examples += _section(bandai_synth, "bandai", data_root, out, "bandai_", ("inbetweening",),
                                        samples, size, seconds, seed, quiet)
    page = out / "index.html"
    used_data = data_root is not None and any("generated by the model" not in ex.source for ex in examples)
    page.write_text(_page(synth, examples, bandai_synth, bandai_examples, time.perf_counter() - t0, used_data,
                          samples),
                    encoding="utf-8")
    return page
