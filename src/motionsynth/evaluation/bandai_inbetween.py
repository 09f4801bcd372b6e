"""``bandai-inbetween``: LaFAN1-style in-betweening on the Bandai-Namco test clips (L2P, NPSS, MPJPE)."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from motionsynth import baselines, metrics
from motionsynth.evaluation.common import (BANDAI_FPS, EvalResult, EvaluationError, Table, bandai_joint_names,
                                           checkpoint_name, clips, even_subsample, expect, label_index,
                                           load_synthesizer, progress_bar, starts_by_clip, windows_of)
from motionsynth.geometry import rotate_windows
from motionsynth.representation import facing_pairs

LAFAN_CONTEXT, LAFAN_GAPS = 10, (5, 15, 30)
#: LaFAN1's published baselines (Harvey et al. 2020, Table 1, L2P at gaps 5 / 15 / 30), on LaFAN1, not Bandai.
LAFAN_PUBLISHED_L2P = {"zero-velocity": (1.52, 3.69, 6.60), "interpolation": (0.37, 1.25, 2.32)}
#: What the figures may and may not be compared with (report content; the L2P note is built in `_notes`).
NOTE_DATA = ("LaFAN1-style protocol on Bandai-Namco-Research-Motiondataset-2 (a 560-clip subset; test = clip ids "
             "007-008 of every content/style pair, train = 001-006) at its native 30 fps: different data, skeleton "
             "(21 joints) and clip lengths from LaFAN1, so only the same-run baselines are comparable. The LaFAN1 "
             "figures are context.")
NOTE_NPSS = ("NPSS here is computed on joint positions of the gap frames (LaFAN1 computes it on global quaternions), "
             "so it is NOT comparable with published NPSS values.")
NOTE_MPJPE = "MPJPE: mm on the missing (gap) frames, global positions."
NOTE_INPUT = "The model sees only the context + gap + target frames of each gap length, as the protocol intends."


def canonicalize(windows: np.ndarray, root: int, hips: tuple[int, int], frame: int,
                 reference: np.ndarray | None = None) -> np.ndarray:
    """LaFAN1's framing of (N, T, J, 3) float32 windows: rotated about +Y so that the hips at ``frame`` (the
    last context frame) face a fixed way (left hip along +X of the right one), then shifted so that the root's
    mean X/Z is 0.

    The rotation and shift are computed on ``reference`` (default: the windows themselves) and applied to
    ``windows``, so a prediction is framed exactly like its ground truth: a rigid motion of both, under which the
    shift cancels in every error.
    """
    ref = windows if reference is None else reference
    v = ref[:, frame, hips[0]] - ref[:, frame, hips[1]]
    angle = np.arctan2(v[:, 2], v[:, 0])  # turns v's horizontal part onto +X
    about_origin = np.zeros((len(ref), 3), np.float32)
    centre = rotate_windows(ref[:, :, root:root + 1], angle, about_origin)[:, :, 0].mean(axis=1)
    centre[:, 1] = 0.0
    return rotate_windows(windows, angle, about_origin) - centre[:, None, None, :]


def bandai_inbetween(checkpoint=None, data_root=None, max_windows: int | None = None, samples: int = 10,
                     seed: int = 0, gaps: Sequence[int] = LAFAN_GAPS, context: int = LAFAN_CONTEXT, stride: int = 20,
                     batch: int = 32, progress: bool = True) -> EvalResult:
    """LaFAN1-style in-betweening on the Bandai-Namco test clips (ids 007-008) at 30 fps.

    Windows of ``context + max(gaps) + 1`` frames every ``stride`` frames; for a gap g the first
    ``context + g + 1`` frames are used: ``context`` given, g to fill, 1 target frame given. Scored on the gap
    frames: L2P (LaFAN1's normalised global-position error, training-set statistics of windows framed the same
    way), NPSS on positions, and MPJPE in mm. Methods: zero-velocity, linear interpolation, the model (first
    sample; mean of ``samples``; first sample given the clip's true action and style labels).
    ``max_windows`` caps the number of windows (evenly spaced).
    """
    t0 = time.time()
    synth = load_synthesizer(checkpoint, "bandai")
    expect(synth, bandai_joint_names(data_root), BANDAI_FPS, "bandai-inbetween")
    test = clips("bandai", "test", data_root, fps=BANDAI_FPS)
    train = clips("bandai", "train", data_root, fps=BANDAI_FPS)
    from motionsynth.datasets import trajectory_joint

    root = trajectory_joint(train)
    hips = facing_pairs(test[0].skeleton, root)[0]  # the first facing pair is the hips
    L = context + max(gaps) + 1
    if L > synth.window:
        raise EvaluationError(f"context {context} + gap {max(gaps)} + 1 frames exceed the model's window of {synth.window}")
    chosen = windows_of(test, L, stride)
    chosen = [chosen[i] for i in even_subsample(len(chosen), max_windows)]
    windows_text = [f"{Path(test[ci].source).name} ({test[ci].num_frames} frames): {len(st)} windows of {L} "
                    f"frames, starts {','.join(map(str, st))}" for ci, st in starts_by_clip(chosen)]
    glob = np.stack([test[ci].positions[s:s + L] for ci, s in chosen])
    frame = context - 1
    stats_windows = canonicalize(np.stack([train[ci].positions[s:s + L] for ci, s in windows_of(train, L, stride)]),
                                 root, hips, frame)
    mean, std = metrics.global_position_stats(stats_windows)
    keep = np.flatnonzero((std > 1e-8).all(axis=1))  # joints that never move in training have no scale
    act_names, sty_names = synth.labels.get("action", []), synth.labels.get("style", [])
    act = np.array([label_index(act_names, test[ci].labels.get("action")) for ci, _ in chosen])
    sty = np.array([label_index(sty_names, test[ci].labels.get("style")) for ci, _ in chosen])
    methods = ["zero-velocity", "interpolation", f"model (sample 1, seed {seed})", f"model (mean of {samples})",
               "model (sample 1, true action+style labels)"]
    data: dict[str, Any] = {"gaps": list(gaps), "methods": {}, "windows": len(chosen),
                            "l2p_joints_kept": int(len(keep)), "num_joints": int(glob.shape[2])}
    per_gap: dict[str, dict[str, list[float]]] = {m: {"L2P": [], "NPSS": [], "MPJPE_mm": []} for m in methods}
    for g in gaps:
        n = context + g + 1
        x = glob[:, :n]
        mask = np.zeros((n, x.shape[2]), bool)
        mask[:context] = True
        mask[-1] = True
        preds = {methods[0]: baselines.zero_velocity(x, mask), methods[1]: baselines.linear_interpolation(x, mask)}
        first, mean_k, labelled = [], [], []
        for i in progress_bar(range(0, len(x), batch), f"bandai-inbetween gap {g}", progress, total=-(-len(x) // batch)):
            out = synth.complete_batch(x[i:i + batch], mask, samples=samples, seed=seed)
            first.append(out[:, 0])
            mean_k.append(out.mean(axis=1))
            labelled.append(synth.complete_batch(x[i:i + batch], mask, samples=1, seed=seed,
                                                 action=act[i:i + batch], style=sty[i:i + batch])[:, 0])
        preds[methods[2]], preds[methods[3]], preds[methods[4]] = (np.concatenate(first), np.concatenate(mean_k),
                                                                    np.concatenate(labelled))
        truth = canonicalize(x, root, hips, frame)[:, context:context + g]
        for m, p in preds.items():
            pc = canonicalize(p, root, hips, frame, reference=x)[:, context:context + g]
            per_gap[m]["L2P"].append(metrics.l2p(pc[:, :, keep], truth[:, :, keep], mean[keep], std[keep]))
            per_gap[m]["NPSS"].append(metrics.npss(pc, truth))
            per_gap[m]["MPJPE_mm"].append(1000 * metrics.mpjpe(p[:, context:context + g], x[:, context:context + g]))
    data["methods"] = per_gap
    tables = _tables(per_gap, methods, gaps, context, chosen)
    notes = _notes(len(stats_windows), data["num_joints"], len(keep))
    if max_windows:
        notes.append(f"Capped at {max_windows} windows (evenly spaced).")
    curves = {"gaps": list(gaps), "L2P": {m: per_gap[m]["L2P"] for m in methods},
              "MPJPE_mm": {m: per_gap[m]["MPJPE_mm"] for m in methods}}
    return EvalResult("bandai-inbetween", "Bandai-Namco in-betweening (LaFAN1-style)", checkpoint_name(synth),
                      {"samples": samples, "seed": seed, "gaps": list(gaps), "context": context, "stride": stride,
                       "max_windows": max_windows, "fps": BANDAI_FPS},
                      windows_text, notes, tables, data, time.time() - t0, curves)


def _tables(per_gap, methods, gaps, context, chosen) -> list[Table]:
    cols = ["method"] + [f"L2P@{g}" for g in gaps] + [f"NPSS@{g}" for g in gaps] + [f"MPJPE mm@{g}" for g in gaps]
    rows = [[m] + per_gap[m]["L2P"] + per_gap[m]["NPSS"] + per_gap[m]["MPJPE_mm"] for m in methods]
    tables = [Table(f"bandai-inbetween: {len(chosen)} windows from {len({c for c, _ in chosen})} test clips at 30 fps, "
                    f"{context} context frames, gap g, 1 target frame; scored on the gap frames (lower = better)",
                    cols, rows, digits=3)]
    pub = [[f"LaFAN1 published {k} (LaFAN1 data, NOT this benchmark)"] + list(v) for k, v in LAFAN_PUBLISHED_L2P.items()]
    tables.append(Table("Context only, not like for like: LaFAN1's own baselines on the LaFAN1 dataset (L2P)",
                        ["method"] + [f"L2P@{g}" for g in LAFAN_GAPS], pub, digits=2))
    return tables


def _notes(stats_windows: int, num_joints: int, kept: int) -> list[str]:
    l2p = (f"L2P: positions framed as LaFAN1 does (rotated to face a fixed way at the last context frame, root mean "
           f"X/Z at 0), normalised by the per-coordinate mean/std of {stats_windows} training windows framed alike; "
           f"{num_joints - kept} joints with zero std dropped ({kept} kept).")
    return [NOTE_DATA, l2p, NOTE_NPSS, NOTE_MPJPE, NOTE_INPUT]
