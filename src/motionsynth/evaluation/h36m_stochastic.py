"""``h36m-stochastic``: stochastic prediction on Human3.6M, the DLow protocol (K samples; APD, ADE, FDE, MMADE,
MMFDE).

Facts, and where they come from (Khrylx/DLow, read for facts, no code copied):

- ``motion_pred/utils/dataset_h36m.py``: train subjects S1, S5, S6, S7, S8, test S9 and S11; ``t_his = 25``,
  ``t_pred = 100`` frames at the captures' 50 Hz; of the 32 joints it keeps 17 (it removes 4, 5, 9, 10, 11, 16, 20,
  21, 22, 23, 24, 28, 29, 30, 31), subtracts the root from the other 16 and scores those 16 (``data[..., 1:, :]``),
  global orientation kept.
- ``motion_pred/utils/dataset.py`` (``iter_generator(step=t_his)``): test windows start every 25 frames of every
  test sequence, ``range(0, len - 125, 25)``.
- ``motion_pred/eval.py``: APD (``compute_diversity``: the mean of ``pdist`` over the K flattened samples), ADE / FDE
  (best of K of the per-frame L2 distance of the flattened 48-number pose, averaged over frames / at the last
  one), MMADE / MMFDE over the futures of the test windows whose last given pose is within 0.5 (the
  ``--multimodal_threshold`` default) of the window's (``get_multimodal_gt``); ``nk = 50`` samples
  (``cfg/h36m_nsamp50.yml``). The definitions are `motionsynth.metrics`'.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np

from motionsynth import baselines, metrics
from motionsynth.datasets import H36M_SPLITS, dataset_name
from motionsynth.evaluation.common import (EvalResult, EvaluationError, Table, checkpoint_name, clips,
                                           even_subsample, progress_bar, starts_by_clip)
from motionsynth.evaluation.h36m_predict import expect_h36m, predict_on_model_grid, require_checkpoint
from motionsynth.formats.h36m import H36M_ACTIONS, H36M_FPS

DLOW_HISTORY, DLOW_FUTURE = 25, 100  # frames at 50 Hz: 0.5 s given, 2 s predicted
DLOW_FPS = H36M_FPS
DLOW_TEST_SUBJECTS = H36M_SPLITS["h36m-dlow"][1]
#: The 17 joints DLow keeps; the first (the root) is subtracted from the 16 others, which are scored.
DLOW_KEPT_JOINTS = (0, 1, 2, 3, 6, 7, 8, 12, 13, 14, 15, 17, 18, 19, 25, 26, 27)
DLOW_SCORED_JOINTS = DLOW_KEPT_JOINTS[1:]
METRICS = ("APD", "ADE", "FDE", "MMADE", "MMFDE")
#: Published ADE / FDE (metres), from docs/design.md ("Protocol facts"). Context only: positions of another export.
DLOW_PUBLISHED = {"DLow (published)": (0.425, 0.518), "GSPS (published)": (0.389, 0.496),
                  "HumanMAC (published)": (0.369, 0.480)}


def dlow_poses(positions: np.ndarray) -> np.ndarray:
    """(..., 32, 3) -> (..., 16, 3): DLow's 16 scored joints relative to the root, global orientation kept."""
    p = np.asarray(positions, np.float64)
    return p[..., list(DLOW_SCORED_JOINTS), :] - p[..., :1, :]


def dlow_starts(num_frames: int, history: int = DLOW_HISTORY, future: int = DLOW_FUTURE) -> list[int]:
    """DLow's test windows of a sequence: every ``history`` frames, ``range(0, num_frames - (history + future),
    history)`` (the last possible start excluded, as its ``iter_generator``)."""
    return list(range(0, num_frames - (history + future), history))


def h36m_stochastic(checkpoint=None, data_root=None, max_windows: int | None = None, samples: int = 50, seed: int = 0,
                    threshold: float = 0.5, pool_stride: int = DLOW_HISTORY, batch: int = 8,
                    progress: bool = True) -> EvalResult:
    """The DLow protocol on Human3.6M: K samples of the 100 frames after 25 given ones at 50 fps, for every test
    window of S9 and S11; APD, ADE, FDE, MMADE, MMFDE in metres on DLow's 16 root-relative joints.

    Baselines on the same windows: zero- and constant-velocity (one sample each, so APD = 0) and the futures of the
    K training windows (S1, S5-S8, every ``pool_stride`` frames) whose histories are nearest. The model runs at its
    own frame rate (`~motionsynth.evaluation.h36m_predict.predict_on_model_grid`). ``max_windows`` caps the windows
    per action (evenly spaced).
    """
    t0 = time.time()
    synth = require_checkpoint(checkpoint, "h36m-stochastic", "h36m-dlow")
    expect_h36m(synth, "h36m-stochastic")
    H, F = DLOW_HISTORY, DLOW_FUTURE
    L = H + F
    test = clips("h36m-dlow", "test", data_root, fps=DLOW_FPS)
    actions = [a for a in H36M_ACTIONS if any(c.labels.get("action") == a for c in test)]
    chosen, win_action, windows_text = [], [], []
    for action in actions:
        ids = [i for i, c in enumerate(test) if c.labels.get("action") == action]
        wins = [(ci, s) for ci in ids for s in dlow_starts(test[ci].num_frames, H, F)]
        wins = [wins[i] for i in even_subsample(len(wins), max_windows)]
        chosen += wins
        win_action += [action] * len(wins)
        windows_text += [f"{test[ci].labels.get('subject')}/{Path(test[ci].source).name} ({test[ci].num_frames} "
                         f"frames at 50 fps): {len(st)} windows of {L} frames, starts {','.join(map(str, st))}"
                         for ci, st in starts_by_clip(wins)]
    if not chosen:
        raise EvaluationError(f"no test sequence of {', '.join(DLOW_TEST_SUBJECTS)} is longer than {L} frames")
    glob = np.stack([test[ci].positions[s:s + L] for ci, s in chosen])  # (N, 125, 32, 3) metres
    rr = dlow_poses(glob)  # (N, 125, 16, 3)
    last, truth = rr[:, H - 1], rr[:, H:]
    similar = metrics.similar_histories(last, last, threshold)  # DLow: the test windows themselves form the pool
    train = clips("h36m-dlow", "train", data_root, fps=DLOW_FPS)
    pool_where = [(ci, s) for ci, c in enumerate(train) for s in range(0, c.num_frames - L + 1, pool_stride)]
    if not pool_where:
        raise EvaluationError(f"no training sequence is longer than {L} frames for the nearest-neighbour baseline")
    pool_hist = np.stack([dlow_poses(train[ci].positions[s:s + H]) for ci, s in pool_where]).astype(np.float32)
    nn_idx = baselines.k_nearest_window_indices(rr[:, :H].astype(np.float32), pool_hist, samples)
    mask = np.zeros((L, rr.shape[2]), bool)
    mask[:H] = True
    methods = ["zero-velocity", "constant-velocity", f"nearest-neighbour ({min(samples, len(pool_where))} training "
               "futures)", f"model ({samples} samples)"]
    scores = {m: np.zeros((len(chosen), len(METRICS))) for m in methods}

    def score(s: np.ndarray, i: int) -> list[float]:
        multi = truth[similar[i]]
        return [metrics.apd(s), metrics.ade(s, truth[i]), metrics.fde(s, truth[i]), metrics.mmade(s, multi),
                metrics.mmfde(s, multi)]

    cv = baselines.constant_velocity(rr, mask)[:, H:]
    for i0 in progress_bar(range(0, len(chosen), batch), "h36m-stochastic", progress, total=-(-len(chosen) // batch)):
        full = predict_on_model_grid(synth, glob[i0:i0 + batch], H, DLOW_FPS, samples, seed, "h36m-stochastic")
        model_future = dlow_poses(full[:, :, H:])
        for b in range(len(full)):
            i = i0 + b
            nn = np.stack([dlow_poses(train[ci].positions[s + H:s + L]) for ci, s in
                           (pool_where[k] for k in nn_idx[i])])
            scores[methods[0]][i] = score(np.repeat(last[i][None, None], F, axis=1), i)
            scores[methods[1]][i] = score(cv[i][None], i)
            scores[methods[2]][i] = score(nn, i)
            scores[methods[3]][i] = score(model_future[b], i)
    title = (f"h36m-stochastic (DLow protocol): K={samples}, {H} given / {F} predicted frames at 50 fps, metres on "
             f"16 root-relative joints (APD higher = more diverse; the rest lower = better); {len(chosen)} windows")
    data, table = _summary(scores, np.array(win_action), actions, methods, similar, title)
    notes = _notes(synth, samples, threshold, pool_stride, len(pool_where), data, max_windows)
    curves = {"methods": methods, "APD": [data["average"][m]["APD"] for m in methods],
              "ADE": [data["average"][m]["ADE"] for m in methods]}
    return EvalResult("h36m-stochastic", "Human3.6M stochastic prediction (DLow protocol, K samples)",
                      checkpoint_name(synth), {"samples": samples, "seed": seed, "history": H, "future": F,
                                               "threshold": threshold, "max_windows": max_windows,
                                               "fps": DLOW_FPS, "model_fps": synth.fps},
                      windows_text, notes, [table], data, time.time() - t0, curves)


def _summary(scores, win_action, actions, methods, similar, title: str) -> tuple[dict[str, Any], Table]:
    """The average over all windows (as DLow reports it), per action, the multimodal set sizes, and the table."""
    data: dict[str, Any] = {"metrics": list(METRICS), "units": "metres", "actions": {}, "windows": {}}
    for a in actions:
        sel = win_action == a
        data["windows"][a] = int(sel.sum())
        data["actions"][a] = {m: dict(zip(METRICS, scores[m][sel].mean(axis=0))) for m in methods}
    data["average"] = {m: dict(zip(METRICS, scores[m].mean(axis=0))) for m in methods}
    sizes = np.array([len(s) for s in similar])
    data["multimodal_set_size"] = {"mean": float(sizes.mean()), "min": int(sizes.min()), "max": int(sizes.max())}
    data["published_figures"] = {k: {"ADE": v[0], "FDE": v[1]} for k, v in DLOW_PUBLISHED.items()}
    nan = float("nan")
    rows = [[f"ALL ({len(win_action)} windows)", m] + [float(data["average"][m][n]) for n in METRICS] for m in methods]
    rows += [["ALL (published)", name, nan, ade, fde, nan, nan] for name, (ade, fde) in DLOW_PUBLISHED.items()]
    for a in actions:
        rows += [[a, m] + [float(data["actions"][a][m][n]) for n in METRICS] for m in methods]
    return data, Table(title, ["windows", "method", *METRICS], rows, digits=3)


def _notes(synth, samples, threshold, pool_stride, pool_size, data, max_windows) -> list[str]:
    sizes = data["multimodal_set_size"]
    trained_on = synth.record.get("data") or ""
    notes = [
        "DLow protocol: test subjects S9 and S11, every sequence, a window every 25 frames at 50 fps (25 given, 100 "
        "predicted); DLow's 16 joints relative to the root, global orientation kept; APD, ADE, FDE, MMADE, MMFDE in "
        f"metres on the flattened 48-number poses (ADE/FDE best of K = {samples}); the average is over all windows, "
        "as DLow reports it.",
        f"Multimodal ground truth: the futures of the test windows whose last given pose lies within {threshold} m "
        f"(DLow's rule and threshold): mean {sizes['mean']:.1f} futures a window (min {sizes['min']}, max "
        f"{sizes['max']}), the window itself included.",
        "Published figures (DLow, GSPS, HumanMAC; ADE/FDE from docs/design.md) are context, not like for like: their "
        "positions come from another export of the same captures (VideoPose3D's data_3d_h36m.npz, each subject's own "
        "skeleton), ours from the exp-map files' forward kinematics on the one published skeleton (Martinez et al.'s "
        "offsets), and their models were trained by their authors.",
        f"Nearest-neighbour baseline: the futures of the {min(samples, pool_size)} training windows (S1, S5-S8, every "
        f"{pool_stride} frames, {pool_size} windows) whose histories are nearest in the same coordinates.",
        "The model is fed the given frames' global positions (the root's path accumulated from the files' per-frame "
        "changes)" + (f" resampled from 50 to its {synth.fps:g} fps (its frames ending on the last given frame), its "
                      "prediction interpolated linearly back to 50 fps" if abs(synth.fps - DLOW_FPS) > 1e-6 else "")
        + "; its samples are scored after the same root-relative conversion as the ground truth.",
    ]
    name = dataset_name(trained_on) if trained_on else ""
    seen = [s for s in DLOW_TEST_SUBJECTS if s in H36M_SPLITS.get(name, ((), ()))[0]]
    if seen:
        notes.append(f"WARNING: this checkpoint was trained on --data {name}, whose training subjects include "
                     f"{' and '.join(seen)}, the test subjects here: its figures are on training data. Train on "
                     "--data h36m-dlow (DLow's split) for held-out figures.")
    if max_windows:
        notes.append(f"Capped at {max_windows} windows per action (evenly spaced); the multimodal sets are built "
                     "from the windows kept.")
    if float(synth.record.get("step") or 0) == 0:
        notes.append("This checkpoint is untrained (step 0).")
    return notes
