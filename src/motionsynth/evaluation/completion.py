"""``completion``: spatial completion and spatio-temporal recovery (body-part and random masks), MPJPE on the
missing entries, on CMU-Mocap and Bandai-Namco."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Sequence

import numpy as np

from motionsynth import baselines, metrics
from motionsynth.evaluation.common import (EvalResult, EvaluationError, Table, checkpoint_name, clips,
                                           even_subsample, group, load_synthesizer, progress_bar, starts_by_clip,
                                           windows_of)
from motionsynth.formats.expmap import CMU_SKELETON
from motionsynth.geometry import rotate_about_y

COMPLETION_PARTS = ("left_arm", "right_arm", "left_leg", "right_leg", "upper_body", "lower_body")
COMPLETION_RATIOS = (0.3, 0.5, 0.7)
POOL_HEADINGS = 4
#: Report content: how the masks are drawn and what the figures cover.
NOTES = ("Random masks are drawn per window from numpy default_rng([seed, window index, ratio x 1000]); "
         "body-part masks remove the part over the middle half of every window.",
         "Positions are global (trajectory included); where a mask removes the root, the model and the "
         "baselines must place the whole body.",
         "CMU: test files of basketball_signal and directing_traffic are absent from the shared data; "
         "washwindow has no training files (partial data).")


def _completion_masks(skeleton, window: int, count: int, seed: int, ratios: Sequence[float]) -> dict[str, np.ndarray]:
    """Mask name -> (count, T, J) masks: each body part missing over the middle half of the window, and random
    masks with a fraction of entries missing, drawn per window from a seed of (seed, window, ratio)."""
    from motionsynth.masks import joints_mask, random_mask

    lo, hi = window // 4, 3 * window // 4
    out = {}
    for part in COMPLETION_PARTS:
        m = joints_mask(window, skeleton.num_joints, list(skeleton.part(part)), frames=slice(lo, hi))
        out[f"{part} missing, frames {lo}-{hi - 1}"] = np.repeat(m[None], count, axis=0)
    for r in ratios:
        out[f"random {round(100 * r)}% missing"] = np.stack(
            [random_mask(window, skeleton.num_joints, r, rng=np.random.default_rng([seed, i, round(1000 * r)]))
             for i in range(count)])
    return out


def _rotated_pool(windows: np.ndarray, root: int, headings: int = POOL_HEADINGS) -> np.ndarray:
    """Training windows at ``headings`` evenly spaced rotations about +Y through each window's first root."""
    return np.stack([rotate_about_y(w, 2 * np.pi * h / headings, root) for h in range(headings) for w in windows])


def _jobs(checkpoint, datasets: Sequence[str]) -> list[tuple[str, object]]:
    """(dataset, Synthesizer or the error that kept it from loading) for each dataset to run."""
    if checkpoint is not None:
        synth = load_synthesizer(checkpoint, "cmu")
        return [("cmu" if list(synth.skeleton.joint_names) == list(CMU_SKELETON.joint_names) else "bandai", synth)]
    jobs = []
    for name in datasets:
        try:
            jobs.append((name, load_synthesizer(None, name)))
        except EvaluationError as e:
            jobs.append((name, e))
    return jobs


def completion(checkpoint=None, data_root=None, max_windows: int | None = None, samples: int = 5, seed: int = 0,
               datasets: Sequence[str] = ("cmu", "bandai"), ratios: Sequence[float] = COMPLETION_RATIOS,
               batch: int = 32, progress: bool = True) -> EvalResult:
    """Spatial completion and spatio-temporal recovery: MPJPE (mm) on the missing entries only.

    Masks: each body part missing over the middle half of a window, and random masks with 30 / 50 / 70 % of the
    entries missing. Test windows: one model window every half window of each test clip. Methods: linear
    interpolation in time, nearest neighbour over training windows (4 headings, shifted on the ground), the mean
    offset (`baselines.mean_offset`: interpolation, never-given joints hung from their parents: the model's base),
    the model (first sample, mean of ``samples``). With ``checkpoint`` only its dataset is run; without, the shipped CMU
    model and the shipped Bandai-Namco model (when present). ``max_windows`` caps windows per dataset.
    """
    t0 = time.time()
    tables, data, windows_text, notes, names = [], {}, [], [], []
    for name, synth in _jobs(checkpoint, datasets):
        if isinstance(synth, Exception):
            notes.append(f"{name}: skipped ({synth})")
            continue
        names.append(f"{name}: {checkpoint_name(synth)}")
        table, plausible, data[name], lines, pool_size = _dataset(synth, name, data_root, max_windows, samples, seed,
                                                                  ratios, batch, progress)
        tables += [table, plausible]
        windows_text += lines
        W = synth.window
        notes.append(f"{name}: nearest-neighbour pool = {pool_size} training windows (every {W // 2} frames) "
                     "at 4 headings, each shifted on the ground to fit the given entries.")
    if not data:
        raise EvaluationError("completion: no checkpoint to evaluate (" + "; ".join(notes) + ")")
    notes += list(NOTES)
    if max_windows:
        notes.append(f"Capped at {max_windows} windows per dataset (evenly spaced).")
    return EvalResult("completion", "Spatial completion and spatio-temporal recovery", "; ".join(names),
                      {"samples": samples, "seed": seed, "ratios": list(ratios), "max_windows": max_windows},
                      windows_text, notes, tables, data, time.time() - t0)


def _dataset(synth, name, data_root, max_windows, samples, seed, ratios, batch, progress):
    """One dataset's table, data, window listing and nearest-neighbour pool size (before rotation)."""
    from motionsynth.datasets import trajectory_joint

    test = clips(name, "test", data_root, fps=synth.fps)
    train = clips(name, "train", data_root, fps=synth.fps)
    if list(test[0].skeleton.joint_names) != list(synth.skeleton.joint_names):
        raise EvaluationError(f"the {name} test clips are not on the checkpoint's skeleton {synth.skeleton.name!r}")
    W = synth.window
    chosen = windows_of(test, W, W // 2)
    chosen = [chosen[i] for i in even_subsample(len(chosen), max_windows)]
    lines = [f"{name}: {group(test[ci])}/{Path(test[ci].source).name} ({test[ci].num_frames} "
             f"frames at {synth.fps:g} fps): {len(st)} windows of {W}, starts {','.join(map(str, st))}"
             for ci, st in starts_by_clip(chosen)]
    x = np.stack([test[ci].positions[s:s + W] for ci, s in chosen])
    pool_src = np.stack([train[ci].positions[s:s + W] for ci, s in windows_of(train, W, W // 2)])
    pool = _rotated_pool(pool_src, trajectory_joint(train))
    masks = _completion_masks(synth.skeleton, W, len(x), seed, ratios)
    methods = ["interpolation", "nearest-neighbour", "mean offset", f"model (sample 1, seed {seed})",
               f"model (mean of {samples})"]
    res: dict[str, dict[str, float]] = {}
    physical: dict[str, dict[str, float]] = {}
    feet = foot_joints(synth.skeleton)
    for mname, mk in progress_bar(masks.items(), f"completion {name}", progress, total=len(masks)):
        preds = {methods[0]: baselines.linear_interpolation(x, mk),
                 methods[1]: np.concatenate([baselines.nearest_neighbour_shifted(x[i:i + 64], mk[i:i + 64], pool)
                                             for i in range(0, len(x), 64)]),
                 methods[2]: baselines.mean_offset(x, mk, synth.representation)}
        first, mean_k = [], []
        for i in range(0, len(x), batch):
            out = synth.complete_batch(x[i:i + batch], mk[i:i + batch], samples=samples, seed=seed)
            first.append(out[:, 0])
            mean_k.append(out.mean(axis=1))
        preds[methods[3]], preds[methods[4]] = np.concatenate(first), np.concatenate(mean_k)
        res[mname] = {m: 1000 * metrics.missing_mpjpe(p, x, mk) for m, p in preds.items()}
        sample = preds[methods[3]]
        bones = bone_deviation_mm(sample, x, mk, synth.skeleton.parents)
        physical[mname] = {"bone deviation median mm": bones[0], "bone deviation max mm": bones[1],
                           "foot skating model m/s": metrics.foot_skating(sample, None, synth.fps, feet),
                           "foot skating real m/s": metrics.foot_skating(x, None, synth.fps, feet),
                           "foot skating interpolation m/s": metrics.foot_skating(preds[methods[0]], None,
                                                                                  synth.fps, feet)}
    rows = [[k] + [v[m] for m in methods] for k, v in res.items()]
    rows.append(["MEAN over masks"] + [float(np.mean([v[m] for v in res.values()])) for m in methods])
    table = Table(f"completion [{name}]: MPJPE in mm on the missing entries only (lower = better); "
                  f"{len(x)} windows of {W} frames at {synth.fps:g} fps", ["mask"] + methods, rows, digits=1)
    columns = list(next(iter(physical.values())))
    plausible = Table(f"completion [{name}]: physical validity of the model's first sample (bones with a "
                      f"synthesised end, against the real window's own bone lengths; foot skating = mean "
                      f"horizontal speed of {', '.join(synth.skeleton.joint_names[f] for f in feet)} while on "
                      "the ground, model and real windows alike)", ["mask"] + columns,
                      [[k] + [v[c] for c in columns] for k, v in physical.items()], digits=3)
    return (table, plausible, {"windows": len(x), "pool_windows": len(pool), "masks": res, "physical": physical},
            lines, len(pool_src))


def foot_joints(skeleton) -> list[int]:
    """The joints that touch the ground: in each leg, its end (toe) and the end's parent (foot or ankle)."""
    out = []
    for leg in ("left_leg", "right_leg"):
        joints = skeleton.part(leg)
        ends = [j for j in joints if not any(c in joints for c in skeleton.children(j))]
        out += [j for e in ends for j in (skeleton.parents[e], e)]
    return sorted(set(out))


def bone_deviation_mm(samples: np.ndarray, truth: np.ndarray, mask: np.ndarray, parents) -> tuple[float, float]:
    """(median, max) over frames and bones with a synthesised end of ``| ||x_j - x_p|| - L |``, mm, where L is
    the bone's median length in the real window ``truth``; (B, T, J, 3) positions, (B, T, J) mask."""
    parents = np.asarray(parents)
    bones = np.flatnonzero(parents >= 0)
    length = lambda x: np.linalg.norm(x[..., bones, :] - x[..., parents[bones], :], axis=-1)  # (B, T, bones)
    true = np.median(length(truth), axis=1, keepdims=True)
    free = ~(mask[..., bones] & mask[..., parents[bones]])
    if not free.any():
        return 0.0, 0.0
    err = np.abs(length(samples) - true)[free]
    return 1000 * float(np.median(err)), 1000 * float(err.max())
