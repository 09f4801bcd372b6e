"""``motionsynth complete``, ``motionsynth generate`` and ``motionsynth demo``: synthesis for users.

    motionsynth complete walk.bvh --mask inbetween:20:40 --samples 3 --out out/
    motionsynth generate --action walking --seconds 4 --samples 3 --out out/ --bvh
    motionsynth generate --list-actions --checkpoint bandai
    motionsynth demo --out demo

Every sample is written as ``sample_K.npz`` (positions, mask, labels, frame rate, skeleton; K from 1), with
``--bvh`` also ``sample_K.bvh``, at the input's frame rate and frame count (``--model-rate``: at the model's), and
drawn: an animation (GIF or MP4) with the input first (when there is one)
and each sample beside it, given joints grey and synthesised ones coloured, and a PNG strip of key poses with one
row per motion (the paper's Figure 4).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING

from motionsynth.cli import CLIError, add_data_root
from motionsynth.cli.render import require_render_extra

if TYPE_CHECKING:
    import numpy as np

    from motionsynth.motion import Motion
    from motionsynth.synthesize import Synthesizer

RENDER_CHOICES = ("gif", "mp4", "strip", "none")
#: The task keys of motionsynth.demo.TASK_NAMES, in page order (listed here so that --help does not import the
#: demo, and with it torch; tests/cli/test_light.py keeps the two equal).
DEMO_TASKS = ("prediction", "inbetweening", "keyframes", "limb_repair", "recovery", "generation")


# ---------------------------------------------------------------------------------------------- parsers
def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--checkpoint", default=None, metavar="C",
                   help="a shipped model (cmu, bandai) or a checkpoint / run folder (default: cmu)")
    p.add_argument("--style", default=None, metavar="S", help="style label (models trained with styles)")
    p.add_argument("--samples", type=int, default=3, metavar="K", help="number of alternatives")
    p.add_argument("--seed", type=seed_number, default=0, metavar="S", help="random seed (same seed, same samples)")
    p.add_argument("--temperature", type=float, default=1.0, metavar="T",
                   help="scale of the prior's noise: 0 gives the most likely motion, 1 the trained spread")
    p.add_argument("--out", default=None, metavar="DIR", help="folder for the samples and pictures")
    p.add_argument("--render", default="gif", choices=RENDER_CHOICES,
                   help="gif/mp4: an animation plus a PNG strip of key poses; strip: the PNG only; none: no pictures")
    p.add_argument("--size", type=int, default=320, metavar="PX", help="pixel size of one animation panel")
    p.add_argument("--bvh", action="store_true", help="also write every sample as BVH")
    p.add_argument("--list-actions", action="store_true",
                   help="print the action and style labels the checkpoint knows, then stop")
    p.add_argument("--quiet", action="store_true", help="no progress bars")


def seed_number(text: str) -> int:
    """argparse type of ``--seed``: a whole number from 0 to 2**63 - 1 (what the random generators take)."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if not 0 <= value < 2**63:
        raise argparse.ArgumentTypeError(f"{value} is outside 0 .. 2**63 - 1")
    return value


def register(subparsers) -> None:
    fmt = argparse.ArgumentDefaultsHelpFormatter
    p = subparsers.add_parser(
        "complete", formatter_class=fmt,
        help="fill the missing part of a motion (predict, in-between, key frames, limbs, ...) with K samples",
        description="Complete a motion file with a trained model: every entry the mask leaves out is synthesised, "
                    "every given entry comes back unchanged. The samples have the input's frame rate and frame "
                    "count, and --frames, --extend and the mask count the input's frames, from 0; an input at "
                    "another rate than the model's is synthesised at the model's rate and resampled back "
                    "(--model-rate: the input is resampled to the model's rate first, the frame numbers count "
                    "frames at that rate and the samples keep it). Long clips are synthesised window by window.")
    p.add_argument("input", nargs="?", help="motion file (.bvh, CMU/H3.6M exp-map .txt, .npz/.npy)")
    p.add_argument("--mask", default=None, metavar="SPEC",
                   help="what is given, e.g. predict:25 (first 25 frames; the clip is extended by --extend), "
                        "inbetween:10:30, keyframes:16, joints:left_arm@20-80, random:0.5:seed=1, or a "
                        "combination with +; default: the mask stored in an .npz input")
    p.add_argument("--extend", type=int, default=0, metavar="N",
                   help="append N frames to synthesise after the clip (prediction beyond its end)")
    p.add_argument("--frames", default=None, metavar="START:END",
                   help="use only these frames of the input (END excluded; the input's frame numbers, with "
                        "--model-rate the model's)")
    p.add_argument("--model-rate", action="store_true",
                   help="resample the input to the model's frame rate first and write the samples at that rate "
                        "(without it they are written at the input's rate, with its frame numbers)")
    p.add_argument("--action", default=None, metavar="A",
                   help="action label (default: the input's own label, when the checkpoint knows it)")
    p.add_argument("--format", default=None, metavar="FMT", help="input format (default: detected)")
    p.add_argument("--up", default=None, choices=("y", "z"),
                   help="up axis of a BVH input (z: Blender's own axes, as its exporter writes them); the BVH "
                        "samples keep it (default: y)")
    p.add_argument("--joint-map", default=None, metavar="auto|FILE",
                   help="for a motion on another humanoid rig than the model's skeleton: 'auto' maps its joints "
                        "onto the model's by name, FILE is a JSON map {\"your joint\": \"model joint\" | null} "
                        "(motionsynth joint-map writes the automatic one to edit); the samples come back on your "
                        "rig (its joints, names and BVH layout)")
    _common(p)
    p.set_defaults(handler=run_complete)

    j = subparsers.add_parser(
        "joint-map", formatter_class=fmt,
        help="show (and write, to edit) how a motion's rig maps onto a model's skeleton",
        description="Map the joints of a motion on another humanoid rig onto a model's skeleton, by name (or check "
                    "a map file), print the pairs, the extra joints (carried along by their nearest mapped joint) "
                    "and the model joints the rig lacks (synthesised), and write the map as JSON "
                    "{\"your joint\": \"model joint\" | null} for editing; pass it to complete --joint-map FILE.")
    j.add_argument("input", help="motion file (.bvh, .npz, ...)")
    j.add_argument("--checkpoint", default=None, metavar="C",
                   help="a shipped model (cmu, bandai) or a checkpoint / run folder (default: cmu)")
    j.add_argument("--map", default=None, metavar="FILE", help="check this map file instead of the automatic map")
    j.add_argument("--out", default=None, metavar="FILE", help="write the map here (JSON)")
    j.add_argument("--format", default=None, metavar="FMT", help="input format (default: detected)")
    j.set_defaults(handler=run_joint_map)

    g = subparsers.add_parser(
        "generate", formatter_class=fmt,
        help="generate K new motions from an action (and style) label",
        description="Generate whole motions from nothing but labels. Lengths beyond the model's window are "
                    "synthesised window by window, each conditioned on the end of the one before.")
    g.add_argument("--action", default=None, metavar="A",
                   help="action label (see --list-actions); omitted: unconditioned motion")
    g.add_argument("--seconds", type=float, default=None, metavar="X", help="length (default: one model window)")
    _common(g)
    g.set_defaults(handler=run_generate)

    d = subparsers.add_parser(
        "demo", formatter_class=fmt,
        help="write an HTML page showing every task on real test clips (or generated motion) with the shipped model",
        description="Synthesise prediction, in-betweening, key-frame interpolation, limb repair, spatio-temporal "
                    "recovery and generation with three samples each, and write index.html with the animations. "
                    "Uses CMU test clips under the data root when there is one, else motion the model generates "
                    "itself. No download, no GPU; about a minute on two CPU cores.")
    d.add_argument("--out", default="demo", metavar="DIR", help="folder for index.html and the GIFs")
    add_data_root(d)
    d.add_argument("--no-data", action="store_true", help="ignore the data root: start from generated motion")
    d.add_argument("--checkpoint", default=None, metavar="C",
                   help="a shipped model (cmu, bandai) or a checkpoint folder (default: cmu)")
    d.add_argument("--samples", type=int, default=3, metavar="K", help="samples per task")
    d.add_argument("--size", type=int, default=240, metavar="PX", help="pixel size of one animation panel")
    d.add_argument("--seconds", type=float, default=2.0, metavar="X", help="length of every example")
    d.add_argument("--tasks", default=None, metavar="T,T",
                   help="only these tasks (default all): " + ", ".join(DEMO_TASKS))
    d.add_argument("--no-bandai", action="store_true", help="leave out the Bandai-Namco section")
    d.add_argument("--seed", type=seed_number, default=0, metavar="S", help="random seed")
    d.add_argument("--quiet", action="store_true", help="no progress output")
    d.set_defaults(handler=run_demo)


# ---------------------------------------------------------------------------------------------- shared
def describe_checkpoint(synth: "Synthesizer", checkpoint: str | None) -> str:
    rec = synth.record
    name = checkpoint or rec.get("shipped_name") or "cmu"
    data = (rec.get("dataset") or {}).get("name") or rec.get("data")
    return (f"checkpoint {name}: {data}, step {rec.get('step')}, skeleton {synth.skeleton.name} "
            f"({synth.skeleton.num_joints} joints), {synth.fps:g} fps, window {synth.window} frames "
            f"({synth.window / synth.fps:.2f} s)")


def list_labels(synth: "Synthesizer", checkpoint: str | None) -> int:
    print(describe_checkpoint(synth, checkpoint))
    print("actions: " + (", ".join(synth.actions) or "(none: this model takes no action label)"))
    print("styles:  " + (", ".join(synth.styles) or "(none: this model takes no style label)"))
    licence = synth.licence
    if licence:
        print(f"licence: {licence.get('name')} ({licence.get('terms')})")
    return 0


def _require_drawing(args: argparse.Namespace) -> None:
    """The render extra, when the samples are to be drawn: checked before the model is loaded."""
    if not args.list_actions:
        require_render_extra(args.render, otherwise="pass --render none")


def _check_common(args: argparse.Namespace) -> Path:
    if not 1 <= args.samples <= 100:
        raise CLIError(f"--samples {args.samples}: expected 1 to 100")
    if args.size < 64:
        raise CLIError(f"--size {args.size}: expected at least 64 pixels")
    if args.out is None:
        raise CLIError("--out DIR is required (the folder for the samples and pictures)")
    return Path(args.out)


class _WindowBar:
    """A tqdm bar over windows, shown only when a request spans several windows."""

    def __init__(self, quiet: bool, desc: str):
        self.quiet, self.desc, self.bar = quiet, desc, None

    def __call__(self, done: int, total: int) -> None:
        if self.bar is None:
            if self.quiet or total <= 1:
                return
            from tqdm.auto import tqdm

            self.bar = tqdm(total=total, desc=self.desc, unit="window", file=sys.stderr)
        self.bar.n = done
        self.bar.refresh()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def synthesize_with_bar(fn, quiet: bool, desc: str, *args, **kwargs):
    """Call a Synthesizer method with a progress bar over windows; returns (samples, seconds)."""
    bar = _WindowBar(quiet, desc)
    t0 = time.perf_counter()
    try:
        out = fn(*args, progress=bar, **kwargs)
    finally:
        bar.close()
    return out, time.perf_counter() - t0


def write_samples(out_dir: Path, samples: list["Motion"], mask: "np.ndarray", bvh: bool,
                  extra: dict | None = None) -> list[Path]:
    """``sample_K.npz`` (and ``.bvh``, with ``sample_K.labels.json``) for every sample; returns the written paths.
    Every BVH's fit residual is printed (a warning above 1 mm)."""
    from motionsynth.formats import save

    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for k, m in enumerate(samples, start=1):
        info = {"sample": k, **(extra or {})}
        written.append(save(m, out_dir / f"sample_{k}.npz", mask=mask,
                            extra={"synthesis": json.dumps(info)}))
        if bvh:
            written += write_bvh_printing(m, out_dir / f"sample_{k}.bvh")
    return written


def write_bvh_printing(motion: "Motion", path: Path, **kw) -> list[Path]:
    """Write a BVH file (on the input's own skeleton when the motion carries its BVH layout), print its fit
    residual, and a warning when it is above 1 mm; returns the paths written (the file and its labels)."""
    from motionsynth.formats.bvh import write_bvh_report

    report = write_bvh_report(motion, path, **kw)
    where = "the input's BVH skeleton" if report.layout == "hierarchy" else f"skeleton {motion.skeleton.name}"
    print(f"{path.name}: on {where}; {report.summary()}")
    if report.warning() is not None:
        print(f"warning: {report.warning()}", file=sys.stderr)
    return [report.path] + ([report.labels_path] if report.labels_path is not None else [])


def draw_samples(out_dir: Path, samples: list["Motion"], mask: "np.ndarray", kind: str, size: int,
                 reference: "Motion | None" = None, reference_title: str = "input", caption: str | None = None,
                 quiet: bool = False) -> list[Path]:
    """The animation (input first, then the samples) and the strip of key poses; returns the paths."""
    if kind == "none":
        return []
    from motionsynth import render

    motions = ([reference] if reference is not None else []) + list(samples)
    masks = [mask] * len(motions)
    titles = ([reference_title] if reference is not None else []) + [f"sample {k}" for k in
                                                                    range(1, len(samples) + 1)]
    written = []
    if kind in ("gif", "mp4"):
        res = render.render_animation(motions, out_dir / f"samples.{kind}", masks=masks, titles=titles,
                                      caption=caption, size=size, progress=not quiet)
        written.append(res.path)
    res = render.render_strip(motions, out_dir / "samples_strip.png", masks=masks, titles=titles, num_poses=8,
                              caption=caption)
    written.append(res.path)
    return written


def _parse_range(text: str, num_frames: int, fps: float) -> slice:
    start, sep, end = text.partition(":")
    if not sep:
        raise CLIError(f"--frames {text!r}: expected START:END, e.g. 0:120 (END excluded; either may be left out)")
    try:
        a = int(start) if start.strip() else 0
        b = int(end) if end.strip() else num_frames
    except ValueError:
        raise CLIError(f"--frames {text!r}: START and END must be whole frame numbers") from None
    if not 0 <= a < b <= num_frames:
        raise CLIError(f"--frames {text!r}: must satisfy 0 <= START < END <= {num_frames} (the clip has "
                       f"{num_frames} frames at {fps:g} fps)")
    return slice(a, b)


# ---------------------------------------------------------------------------------------------- complete
def _bvh_options(args: argparse.Namespace) -> dict:
    """Reader options of ``--up``: only a BVH file has an up axis to choose."""
    if args.up is None:
        return {}
    from motionsynth.formats import detect_format

    fmt = args.format or detect_format(args.input)
    if fmt != "bvh":
        raise CLIError(f"--up {args.up}: applies to BVH input; {args.input} reads as {fmt}")
    return {"up": args.up}


def run_complete(args: argparse.Namespace) -> int:
    _require_drawing(args)
    if args.mask:  # a malformed spec or a missing file is refused before the model (and torch) loads
        from motionsynth.masks import MaskSpec

        MaskSpec.parse(args.mask)
    if args.input and not Path(args.input).exists():
        raise CLIError(f"{args.input}: no such file")
    from motionsynth import synthesize

    synth = synthesize.load(args.checkpoint)
    if args.list_actions:
        return list_labels(synth, args.checkpoint)
    if not args.input:
        raise CLIError("give an INPUT motion file (or --list-actions)")
    out_dir = _check_common(args)
    import numpy as np

    from motionsynth.formats import load
    from motionsynth.masks import MaskSpec, describe_mask

    motion = load(args.input, format=args.format, **_bvh_options(args))
    stored_mask = motion.extras.get("mask")
    # a motion on another skeleton is refused before anything else (unless --joint-map maps it)
    joint_map = synth.check_motion(motion, joint_map=args.joint_map)
    if joint_map is not None:
        print(joint_map.summary())
        for note in joint_map.notes:
            print(f"note: {note}")
    input_fps = motion.fps
    rate = "model" if args.model_rate else "input"
    note = rate_note = ""
    if abs(motion.fps - synth.fps) > 1e-6:
        rate_note = (f"input {input_fps:g} fps, model {synth.fps:g} fps: " +
                     (f"samples kept at the model's {synth.fps:g} fps (--model-rate)" if args.model_rate else
                      f"samples resampled back to {input_fps:g} fps (use --model-rate to keep {synth.fps:g})"))
        if args.model_rate:  # frame numbers, mask and samples at the model's rate
            note = f" (resampled from {motion.fps:g} fps)"
            if stored_mask is not None:
                src = np.minimum(np.rint(np.arange(motion.resample(synth.fps).num_frames) * motion.fps / synth.fps)
                                 .astype(int), motion.num_frames - 1)
                stored_mask = stored_mask[src]
            motion = motion.resample(synth.fps)
    if args.frames:
        cut = _parse_range(args.frames, motion.num_frames, motion.fps)
        motion = motion[cut]
        stored_mask = stored_mask[cut] if stored_mask is not None else None
    if args.extend < 0:
        raise CLIError(f"--extend {args.extend}: expected 0 or more frames")
    positions = motion.positions
    if args.extend:
        pad = np.repeat(positions[-1:], args.extend, axis=0)  # never read: these frames are to synthesise
        motion = motion.with_positions(np.concatenate([positions, pad]))
        stored_mask = (np.concatenate([stored_mask, np.zeros((args.extend, motion.num_joints), bool)])
                       if stored_mask is not None else None)
    T = motion.num_frames
    if args.mask is not None:
        spec = MaskSpec.parse(args.mask)
        mask = spec.build(T, synth.skeleton, rng=args.seed)
        if joint_map is not None:  # built on the model's joints; the rig's follow them
            mask = joint_map.user_mask(mask & joint_map.available[None])
        if args.extend:
            mask[T - args.extend:] = False  # appended frames are never given
    elif stored_mask is not None:
        spec, mask = None, np.asarray(stored_mask, bool)
    else:
        raise CLIError("--mask SPEC is required (e.g. --mask predict:25), unless the input .npz stores a mask")

    action, style = args.action, args.style
    for key, chosen, known in (("action", action, synth.actions), ("style", style, synth.styles)):
        own = motion.labels.get(key)
        if chosen is None and own is not None and own not in known:
            print(f"note: the input's {key} {own!r} is not one of this model's ({', '.join(known) or 'none'}); "
                  f"synthesising without it (--{key} to choose one)", file=sys.stderr)
    own = motion.labels.get("action")
    if action is None and own in synth.actions:
        action = own
    if style is None and motion.labels.get("style") in synth.styles:
        style = motion.labels["style"]
    synth.check_labels(action, style)
    print(f"input {args.input}: {T} frames at {motion.fps:g} fps{note}; mask {spec or 'from the file'}: "
          f"{describe_mask(mask, synth.skeleton if joint_map is None else motion.skeleton)}; action {action or '(none)'}"
          + (f", style {style}" if style else ""))
    if rate_note:
        print(rate_note)
    samples, seconds = synthesize_with_bar(synth.complete, args.quiet, "synthesising", motion, mask,
                                           action=action, style=style, samples=args.samples, seed=args.seed,
                                           temperature=args.temperature, rate=rate, joint_map=joint_map)
    written = write_samples(out_dir, samples, mask, args.bvh,
                            {"input": str(args.input), "mask": str(spec) if spec else None, "seed": args.seed,
                             "action": action, "style": style, "checkpoint": args.checkpoint or "cmu",
                             "input_fps": input_fps, "model_fps": synth.fps, "rate": rate,
                             **({"joint_map": joint_map.to_dict(extras=False)} if joint_map is not None else {})})
    caption = f"{Path(args.input).name}  {spec or 'stored mask'}  action {action or '-'}"
    written += draw_samples(out_dir, samples, mask, args.render, args.size, reference=motion,
                            reference_title="input (colour: original)", caption=caption, quiet=args.quiet)
    _report(samples, seconds, written)
    return 0


# ---------------------------------------------------------------------------------------------- joint-map
def run_joint_map(args: argparse.Namespace) -> int:
    from motionsynth import synthesize
    from motionsynth.formats import load
    from motionsynth.rig import auto_joint_map, joint_map_from_dict, load_joint_map_file

    synth = synthesize.load(args.checkpoint)
    motion = load(args.input, format=args.format)
    model = synth.skeleton
    if args.map:
        jm = joint_map_from_dict(load_joint_map_file(args.map), motion.skeleton, model, source=args.map)
    else:
        jm = auto_joint_map(motion.skeleton, model, where=str(args.input), strict=False)
    print(f"{args.input}: {motion.skeleton.num_joints} joints; {describe_checkpoint(synth, args.checkpoint)}")
    print(jm.summary())
    width = max(len(n) for n in motion.skeleton.joint_names)
    for name, target in jm.to_dict().items():
        carried = "" if target is not None else (
            f"(extra: carried by {motion.skeleton.joint_names[jm.anchor[motion.skeleton.index(name)]]})"
            if jm.anchor[motion.skeleton.index(name)] >= 0 else "(extra: nothing mapped near it)")
        print(f"  {name:<{width}}  ->  {target if target is not None else carried}")
    for note in jm.notes:
        print(f"note: {note}")
    if args.out:
        print(f"wrote {jm.save(args.out)}")
    return 0


# ---------------------------------------------------------------------------------------------- generate
def run_generate(args: argparse.Namespace) -> int:
    _require_drawing(args)
    from motionsynth import synthesize

    synth = synthesize.load(args.checkpoint)
    if args.list_actions:
        return list_labels(synth, args.checkpoint)
    out_dir = _check_common(args)
    if args.seconds is not None and not 0 < args.seconds <= 3600:
        raise CLIError(f"--seconds {args.seconds}: expected more than 0 and at most 3600")
    import numpy as np

    synth.check_labels(args.action, args.style)
    frames = max(1, int(round(args.seconds * synth.fps))) if args.seconds is not None else synth.window
    print(f"generating {args.samples} x {frames} frames ({frames / synth.fps:.2f} s at {synth.fps:g} fps), "
          f"action {args.action or '(none)'}" + (f", style {args.style}" if args.style else ""))
    samples, seconds = synthesize_with_bar(synth.generate, args.quiet, "generating", action=args.action,
                                           style=args.style, frames=frames, samples=args.samples, seed=args.seed,
                                           temperature=args.temperature)
    mask = np.zeros((frames, synth.skeleton.num_joints), bool)
    written = write_samples(out_dir, samples, mask, args.bvh,
                            {"mask": "empty", "seed": args.seed, "action": args.action, "style": args.style,
                             "checkpoint": args.checkpoint or "cmu"})
    caption = f"generated: action {args.action or '-'}" + (f", style {args.style}" if args.style else "")
    written += draw_samples(out_dir, samples, mask, args.render, args.size, caption=caption, quiet=args.quiet)
    _report(samples, seconds, written)
    return 0


def _report(samples: list["Motion"], seconds: float, written: list[Path]) -> None:
    m = samples[0]
    print(f"synthesised {len(samples)} sample{'s' if len(samples) != 1 else ''} of {m.num_frames} frames at "
          f"{m.fps:g} fps in {seconds:.2f} s")
    for path in written:
        print(f"wrote {path}")


# ---------------------------------------------------------------------------------------------- demo
def run_demo(args: argparse.Namespace) -> int:
    require_render_extra("gif")  # before torch and the model: the page is GIFs
    from motionsynth.demo import build_demo
    from motionsynth.paths import DataRootError, data_root

    if not 1 <= args.samples <= 8:
        raise CLIError(f"--samples {args.samples}: expected 1 to 8")
    if not 0.5 <= args.seconds <= 20:
        raise CLIError(f"--seconds {args.seconds}: expected 0.5 to 20")
    tasks = None
    if args.tasks:
        tasks = [t.strip() for t in args.tasks.split(",") if t.strip()]
        unknown = [t for t in tasks if t not in DEMO_TASKS]
        if unknown:
            raise CLIError(f"--tasks: unknown {', '.join(unknown)}; known: {', '.join(DEMO_TASKS)}")
    root = None
    if not args.no_data:
        try:
            root = data_root(args.data_root)
        except DataRootError:  # no data: the demo starts from motion the model generates instead
            if args.data_root:
                raise
            print("no data root (--data-root or MOTIONSYNTH_DATA): starting from generated motion",
                  file=sys.stderr)
    page = build_demo(Path(args.out), checkpoint=args.checkpoint, data_root=root, samples=args.samples,
                      size=args.size, seconds=args.seconds, tasks=tasks, bandai=not args.no_bandai,
                      seed=args.seed, quiet=args.quiet)
    print(page.resolve())
    return 0
