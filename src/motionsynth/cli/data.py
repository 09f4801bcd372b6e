"""``motionsynth inspect`` (what is in a motion file or folder) and ``motionsynth export`` / ``convert``
(write a motion as BVH, .npz or JSON)."""

from __future__ import annotations

import argparse
import json
from collections import defaultdict
from pathlib import Path
from typing import Any

from motionsynth.cli import CLIError, add_data_root


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "inspect",
        help="describe a motion file, or summarise a folder of them by label",
        description="Describe a motion file (format, frames, frame rate, joints, duration, labels) or summarise "
                    "a folder: clips and frames per action and per style, and every file that was skipped, "
                    "with the reason. PATH may also name a dataset folder of the data root (e.g. cmu_mocap).",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    p.add_argument("path", metavar="PATH",
                   help="motion file (.bvh, CMU/H3.6M exp-map .txt, .npz/.npy, AMASS .npz) or folder")
    p.add_argument("--json", action="store_true", help="print one JSON document instead of text")
    p.add_argument("--files", action="store_true", help="folders: also list every motion (text output)")
    _add_input_options(p)
    add_data_root(p)
    p.set_defaults(handler=_inspect)

    e = subparsers.add_parser(
        "export",
        aliases=["convert"],
        help="write a motion file as BVH, .npz or JSON",
        description="Read any supported motion file and write it as BVH (joint rotations fitted to the "
                    "positions; a BVH input keeps its own hierarchy, channels, unit and frame time, anything "
                    "else is written in centimetres, Y up; the fit residual is printed), motionsynth .npz, or "
                    "JSON (positions for a browser viewer).",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    e.add_argument("input", metavar="INPUT", help="motion file to read")
    e.add_argument("--out", "-o", required=True, metavar="FILE", help="file to write")
    e.add_argument("--format", choices=("bvh", "npz", "json"), default=None,
                   help="output format (default: from the suffix of --out)")
    e.add_argument("--rotation-order", default=None, metavar="ORDER",
                   help="BVH: Euler order of the rotation channels, e.g. ZXY or XYZ (default: the input BVH's "
                        "per joint, else ZXY)")
    e.add_argument("--unit", default=None, choices=("cm", "m", "mm", "inch"),
                   help="BVH: units of the file (default: the input BVH's, else cm)")
    _add_input_options(e)
    add_data_root(e)
    e.set_defaults(handler=_export)


def _add_input_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--input-format", default=None, metavar="FMT",
                   help="input format: bvh, cmu-expmap, h36m-expmap, npz, npy, amass (default: detected)")
    p.add_argument("--skeleton", default=None, metavar="JSON",
                   help="bare .npy/.npz arrays: skeleton JSON with joint_names and parents")
    p.add_argument("--fps", type=float, default=None, metavar="N", help="bare .npy/.npz arrays: frame rate")
    p.add_argument("--body-model", default=None, metavar="PATH",
                   help="AMASS .npz clips: your SMPL-H (or SMPL-X) model.npz, or the folder of male/, female/, "
                        "neutral/model.npz (the model cannot be shipped)")


def _reader_kwargs(args: argparse.Namespace, path: Path) -> dict[str, Any]:
    kw: dict[str, Any] = {}
    if args.skeleton is not None or args.fps is not None:
        if args.input_format not in (None, "npz", "npy") or (path.is_file() and path.suffix.lower() not in
                                                               (".npz", ".npy")):
            raise CLIError("--skeleton and --fps apply to .npy/.npz arrays only")
        if args.skeleton is not None:
            kw["skeleton"] = args.skeleton
        if args.fps is not None:
            kw["fps"] = args.fps
    if getattr(args, "body_model", None) is not None:
        if args.input_format not in (None, "amass"):
            raise CLIError("--body-model applies to AMASS .npz clips only")
        if path.is_file():
            from motionsynth.formats import detect_format

            if (args.input_format or detect_format(path)) != "amass":
                raise CLIError(f"--body-model applies to AMASS .npz clips; {path} is not one")
        kw["body_model"] = args.body_model
    return kw


def _resolve(path_arg: str, data_root: str | None) -> Path:
    """PATH as given, else a dataset folder of the data root of that name."""
    if not path_arg.strip():
        raise CLIError("the path is empty: give a motion file or a folder")
    path = Path(path_arg).expanduser()
    try:
        if path.exists():
            return path
    except OSError as e:  # e.g. a name longer than the system allows
        raise CLIError(f"{path_arg[:80]}{'...' if len(path_arg) > 80 else ''}: {e.strerror or e}") from None
    if not path.is_absolute() and len(path.parts) == 1:
        from motionsynth.paths import DataRootError, dataset_dir

        try:
            return dataset_dir(path_arg, data_root)
        except DataRootError:
            pass
    raise CLIError(f"{path}: no such file or folder")


# ---------------------------------------------------------------------------------------------- inspect
def _inspect(args: argparse.Namespace) -> int:
    from motionsynth.formats import load, load_directory

    path = _resolve(args.path, args.data_root)
    kw = _reader_kwargs(args, path)
    if path.is_file():
        motion = load(path, format=args.input_format, **kw)
        info = _motion_info(motion)
        if args.json:
            print(json.dumps(info, indent=2))
        else:
            _print_motion(info)
        return 0
    report = load_directory(path, format=args.input_format, progress=not args.json, **kw)
    summary = summarise(report)
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        _print_summary(summary, args.files)
    if not report.motions:  # nothing to describe is the user's error: say so in one line, exit code 2
        where = "the JSON's skipped list" if args.json else "the list above"
        what = (f"all {len(report.skipped)} file(s) were skipped ({where} gives each reason)" if report.skipped
                else "the folder holds no files")
        raise CLIError(f"{path}: no readable motion file: {what}")
    return 0


def _motion_info(motion) -> dict[str, Any]:
    return {
        "path": motion.source,
        "format": motion.format,
        "frames": motion.num_frames,
        "fps": round(motion.fps, 6),
        "duration_s": round(motion.duration, 3),
        "joints": motion.num_joints,
        "skeleton": motion.skeleton.name,
        "labels": dict(motion.labels),
        "bone_length_drift_mm": round(motion.bone_length_drift() * 1000.0, 4),
    }


def summarise(report) -> dict[str, Any]:
    """A JSON-able summary of a :class:`~motionsynth.formats.LoadReport`: totals, counts of clips and frames
    per value of every label (action, style, subject, ...), skeletons, formats, frame rates and skipped files."""
    by_label: dict[str, dict[str, dict[str, int]]] = defaultdict(lambda: defaultdict(lambda: {"clips": 0,
                                                                                               "frames": 0}))
    formats: dict[str, int] = defaultdict(int)
    skeletons: dict[str, int] = defaultdict(int)
    rates: dict[str, int] = defaultdict(int)
    for m in report.motions:
        for key, value in m.labels.items():
            entry = by_label[key][value]
            entry["clips"] += 1
            entry["frames"] += m.num_frames
        formats[m.format or "?"] += 1
        skeletons[f"{m.skeleton.name} ({m.num_joints} joints)"] += 1
        rates[f"{m.fps:g}"] += 1
    unlabelled = sum(1 for m in report.motions if not m.labels)
    return {
        "path": str(report.root),
        "clips": len(report.motions),
        "frames": report.num_frames,
        "duration_s": round(sum(m.duration for m in report.motions), 3),
        "formats": dict(formats),
        "skeletons": dict(skeletons),
        "fps": dict(rates),
        "by_label": {key: dict(sorted(values.items())) for key, values in sorted(by_label.items())},
        "unlabelled_clips": unlabelled,
        "skipped": [{"path": str(p), "reason": why} for p, why in report.skipped],
        "motions": [_motion_info(m) for m in report.motions],
    }


def _print_motion(info: dict[str, Any]) -> None:
    labels = ", ".join(f"{k}={v}" for k, v in info["labels"].items()) or "none"
    print(f"{info['path']}\n  format     {info['format']}\n  frames     {info['frames']} at {info['fps']:g} fps "
          f"({info['duration_s']:.2f} s)\n  joints     {info['joints']} (skeleton {info['skeleton']})\n"
          f"  labels     {labels}\n  bone drift {info['bone_length_drift_mm']:.3f} mm")


def _print_summary(s: dict[str, Any], files: bool) -> None:
    def listing(d: dict[str, int]) -> str:
        return ", ".join(f"{k} x{v}" for k, v in d.items()) or "none"

    print(f"{s['path']}: {s['clips']} clips, {s['frames']} frames, {s['duration_s'] / 60:.1f} min")
    print(f"  formats   {listing(s['formats'])}\n  skeletons {listing(s['skeletons'])}\n  fps       "
          f"{listing(s['fps'])}")
    for key, values in s["by_label"].items():
        width = max(len(v) for v in values)
        print(f"  by {key}:")
        for value, c in values.items():
            print(f"    {value:<{width}}  {c['clips']:>5} clips  {c['frames']:>8} frames")
    if s["unlabelled_clips"]:
        print(f"  unlabelled clips: {s['unlabelled_clips']}")
    if files:
        print("  motions:")
        for m in s["motions"]:
            labels = ", ".join(f"{k}={v}" for k, v in m["labels"].items())
            print(f"    {m['path']}: {m['frames']} frames at {m['fps']:g} fps, {m['joints']} joints  {labels}")
    print(f"  skipped: {len(s['skipped'])} file(s)")
    for item in s["skipped"]:
        print(f"    {item['path']}: {item['reason']}")


# ---------------------------------------------------------------------------------------------- export
def _export(args: argparse.Namespace) -> int:
    from motionsynth.formats import load
    from motionsynth.formats.arrays import write_json, write_npz
    src = _resolve(args.input, args.data_root)
    if src.is_dir():
        raise CLIError(f"{src} is a folder; export takes one motion file")
    out = Path(args.out).expanduser()
    fmt = args.format or {".bvh": "bvh", ".npz": "npz", ".json": "json"}.get(out.suffix.lower())
    if fmt is None:
        raise CLIError(f"--out {out}: cannot tell the format from {out.suffix or 'no suffix'!r}; give --format "
                       "bvh|npz|json or use one of those suffixes")
    if args.rotation_order is not None and fmt != "bvh":
        raise CLIError("--rotation-order applies to --format bvh only")
    motion = load(src, format=args.input_format, **_reader_kwargs(args, src))
    if fmt == "bvh":
        from motionsynth.cli.synth import write_bvh_printing

        try:
            write_bvh_printing(motion, out, rotation_order=args.rotation_order, unit=args.unit)
        except ValueError as e:
            raise CLIError(str(e)) from None
    elif fmt == "npz":
        write_npz(motion, out)
    else:
        write_json(motion, out)
    print(f"wrote {out} ({fmt}: {motion.num_frames} frames at {motion.fps:g} fps, {motion.num_joints} joints, "
          f"from {src})")
    return 0
