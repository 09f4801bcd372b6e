"""``h36m-predict``: deterministic prediction on Human3.6M as Mao et al. (LTD, HisRepItself) and siMLPe evaluate it,
with the published loaders' frame rate, root removal, test windows, scored joints and seeds.

Facts, and where they come from (read for facts, no code copied):

- Test subject S5, the 15 actions, both takes of each (``S5/<action>_1.txt``, ``_2.txt``); every 2nd frame of the
  50 Hz files (25 fps); columns 0:6 (root translation and rotation) zeroed before forward kinematics, millimetres:
  ``utils/h36motion3d.py`` of wei-mao-2019/HisRepItself (``sample_rate = 2``, ``the_seq[:, 0:6] = 0``,
  ``subs = [[1, 6, 7, 8, 9], [11], [5]]``), and ``lib/datasets/h36m_eval.py`` of dulucas/siMLPe.
- Test windows, per action: a fresh ``np.random.RandomState(1234567890)`` draws, ``n`` times in turn, a start for
  take 1 and one for take 2, ``idx = rng.randint(16, frames - 150)`` (frames at 25 fps), and the window is frames
  ``idx + 50 - input_n`` to ``idx + 50 - input_n + input_n + 25``. ``n = 4`` (8 windows an action) in
  ``find_indices_srnn``, LTD's test set (after Martinez et al.'s SRNN windows); ``n = 128`` (256 an action) in
  ``find_indices_256``, HisRepItself's and siMLPe's (``utils/data_utils.py`` of HisRepItself, ``utils/misc.py`` of
  siMLPe).
- Scored: 25 output frames after 10 (or 50, HisRepItself's and siMLPe's own setting) given ones; 22 joints
  predicted (``dim_used`` of ``main_h36m_3d_eval.py``, ``joint_used_xyz`` of siMLPe's ``test.py``: 2-5, 7-10, 12-15,
  17-19, 21, 22, 25-27, 29, 30); the other 10 taken from the ground truth (0, 1, 6, 11 are constant once the root
  is removed) and the 6 duplicates 16, 20, 23, 24, 28, 31 copied from 13, 19, 22, 13, 27, 30 of the output; MPJPE
  in mm averaged over all 32 joints (``torch.mean(torch.norm(..., dim=3), dim=2)`` on (B, 25, 32, 3)), then over
  the windows of an action, then over the 15 actions; reported at output frames 2, 4, 8, 10, 14, 25 (1-based, 80 ...
  1000 ms at 25 fps).
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from motionsynth import baselines
from motionsynth.evaluation.common import (EvalResult, EvaluationError, Table, checkpoint_name, even_subsample,
                                           load_synthesizer, progress_bar)
from motionsynth.formats.h36m import H36M_ACTIONS, H36M_FPS, H36M_SKELETON, read_h36m
from motionsynth.paths import dataset_dir

H36M_PROTOCOL_FPS = H36M_FPS / 2  # every 2nd frame of the 50 Hz files
H36M_TEST_SUBJECT = "S5"
H36M_INPUT_FRAMES, H36M_OUTPUT_FRAMES = 10, 25
H36M_SCORED_FRAMES = (1, 3, 7, 9, 13, 24)  # 0-based output frames of the published tables
H36M_PUBLISHED_MS = (80, 160, 320, 400, 560, 1000)  # real times at 25 fps
#: The 22 joints the published models predict and score.
H36M_PREDICTED_JOINTS = (2, 3, 4, 5, 7, 8, 9, 10, 12, 13, 14, 15, 17, 18, 19, 21, 22, 25, 26, 27, 29, 30)
#: Constant once the root is removed (the hips and the spine base hang rigidly from it): from the ground truth.
H36M_CONSTANT_JOINTS = (0, 1, 6, 11)
#: Duplicates, copied from the output's joint after prediction (``joint_to_ignore`` <- ``joint_equal``).
H36M_DUPLICATES = {16: 13, 20: 19, 23: 22, 24: 13, 28: 27, 31: 30}
H36M_SEED = 1234567890
#: Windows per action of each variant: LTD's ``find_indices_srnn`` and HisRepItself's ``find_indices_256``.
H36M_VARIANTS = {"ltd": 8, "hisrep": 256}
#: Published figures (mm at 80, 160, 320, 400, 560, 1000 ms; 15-action averages, 256 windows an action, 50 given
#: frames), from docs/design.md ("Protocol facts"). Context only: other models, trained by their authors.
H36M_PUBLISHED = {
    "HisRepItself (published)": (10.4, 22.6, 47.1, 58.3, 77.3, 112.1),
    "siMLPe (published)": (9.6, 21.7, 46.3, 57.3, 75.7, 109.4),
}


# ============================================================================================ the loaders' view
def read_h36m_protocol_file(path: str | Path) -> np.ndarray:
    """A Human3.6M file as the published loaders see it: (T, 32, 3) millimetres, every 2nd frame (frame 0
    included), root translation and rotation (columns 0:6) zeroed before forward kinematics."""
    return read_h36m(path, root="zero").positions[::2].astype(np.float64) * 1000.0


def h36m_test_starts(frames1: int, frames2: int, per_action: int = 8, input_n: int = H36M_INPUT_FRAMES
                     ) -> tuple[np.ndarray, np.ndarray]:
    """Window starts in take 1 and take 2 of one action (``per_action // 2`` each), the published rule (module
    docstring): a fresh ``RandomState(1234567890)``; each round draws ``randint(16, frames1 - 150)`` then
    ``randint(16, frames2 - 150)``; the window starts ``50 - input_n`` frames after the draw."""
    if per_action % 2:
        raise EvaluationError(f"windows per action must be even (half from each take), got {per_action}")
    short = [n for n in (frames1, frames2) if n - 150 <= 16]
    if short:
        raise EvaluationError(f"a take of {min(short)} frames at 25 fps is too short for the protocol's windows "
                              "(more than 166 frames)")
    rng = np.random.RandomState(H36M_SEED)
    s1, s2 = [], []
    for _ in range(per_action // 2):
        s1.append(rng.randint(16, frames1 - 150) + 50 - input_n)
        s2.append(rng.randint(16, frames2 - 150) + 50 - input_n)
    return np.array(s1), np.array(s2)


def copy_ignored_joints_h36m(pred: np.ndarray, target: np.ndarray) -> np.ndarray:
    """What the published evaluation scores: the 22 predicted joints of ``pred``, the constant joints 0, 1, 6, 11
    from ``target``, then the duplicates 16, 20, 23, 24, 28, 31 copied from 13, 19, 22, 13, 27, 30 of the result.
    Shapes (..., 32, 3)."""
    out = np.array(pred, dtype=np.float64, copy=True)
    out[..., list(H36M_CONSTANT_JOINTS), :] = np.asarray(target)[..., list(H36M_CONSTANT_JOINTS), :]
    for dup, src in H36M_DUPLICATES.items():
        out[..., dup, :] = out[..., src, :]
    return out


def mpjpe_h36m(pred: np.ndarray, target: np.ndarray, joints: str = "published") -> np.ndarray:
    """(...) per-frame MPJPE of (..., 32, 3) positions: ``published`` = over all 32 joints after
    `copy_ignored_joints_h36m` (as the papers), ``predicted`` = over the 22 predicted joints only."""
    if joints == "published":
        return np.linalg.norm(copy_ignored_joints_h36m(pred, target) - target, axis=-1).mean(axis=-1)
    idx = list(H36M_PREDICTED_JOINTS)
    return np.linalg.norm(np.asarray(pred)[..., idx, :] - np.asarray(target)[..., idx, :], axis=-1).mean(axis=-1)


# ============================================================================================ the model's grid
def model_grid(given: int, total: int, protocol_fps: float, model_fps: float) -> tuple[np.ndarray, int]:
    """Where a model at ``model_fps`` sees and predicts a protocol window of ``total`` frames at ``protocol_fps``
    whose first ``given`` are given: its frames every ``protocol_fps / model_fps`` protocol frames, one of them
    on the last given frame, as many before it as fit in the given span and as many after as cover the window.

    Returns:
        (times, n_given): the model's frames in (fractional) protocol frames, and how many of them are given.
        At the protocol's own rate the times are 0 .. total - 1 exactly.
    """
    step = protocol_fps / model_fps
    last = given - 1
    n_given = int(np.floor(last / step + 1e-9)) + 1
    n_after = int(np.ceil((total - 1 - last) / step - 1e-9))
    return last + step * np.arange(-(n_given - 1), n_after + 1), n_given


def interpolate_frames(x: np.ndarray, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """Linear interpolation in time of (..., T, J, 3) frames at times ``src`` (T,) to times ``dst`` (increasing,
    inside ``[src[0], src[-1]]``); exact where a destination time is a source time."""
    src, dst = np.asarray(src, np.float64), np.asarray(dst, np.float64)
    if len(src) == len(dst) and np.allclose(src, dst, atol=1e-9):
        return np.asarray(x)
    hi = np.clip(np.searchsorted(src, dst - 1e-9), 1, len(src) - 1)
    lo = hi - 1
    w = ((dst - src[lo]) / (src[hi] - src[lo]))[:, None, None]
    x = np.asarray(x, np.float64)
    return x[..., lo, :, :] * (1.0 - w) + x[..., hi, :, :] * w


def predict_on_model_grid(synth, windows: np.ndarray, given: int, protocol_fps: float, samples: int, seed: int,
                          what: str) -> np.ndarray:
    """The model's K continuations of protocol windows (B, L, J, 3) metres whose first ``given`` frames are given:
    the given frames resampled onto the model's grid (`model_grid`), `Synthesizer.complete_batch`, and the result
    interpolated back to the protocol's frames. Returns (B, K, L, J, 3) metres (given frames as the input)."""
    B, L, J, _ = windows.shape
    times, n_given = model_grid(given, L, protocol_fps, synth.fps)
    if len(times) > synth.window:
        raise EvaluationError(f"{what}: {L} frames at {protocol_fps:g} fps are {len(times)} frames at the "
                              f"checkpoint's {synth.fps:g} fps, more than its window of {synth.window}")
    given_times = times[:n_given]
    model_in = np.zeros((B, len(times), J, 3), np.float32)
    model_in[:, :n_given] = interpolate_frames(windows[:, :given], np.arange(given), given_times)
    mask = np.zeros((len(times), J), bool)
    mask[:n_given] = True
    out = synth.complete_batch(model_in, mask, samples=samples, seed=seed)  # (B, K, n, J, 3)
    result = np.empty((B, out.shape[1], L, J, 3), np.float64)
    result[:, :, :given] = windows[:, None, :given]
    if L > given:  # from the last given frame (exact) to the model's last frame, which covers the window
        result[:, :, given:] = interpolate_frames(out[:, :, n_given - 1:], times[n_given - 1:], np.arange(given, L))
    return result


def expect_h36m(synth, what: str) -> None:
    if list(synth.skeleton.joint_names) != list(H36M_SKELETON.joint_names):
        raise EvaluationError(f"{what} needs a checkpoint trained on Human3.6M (skeleton h36m32, 32 joints); this "
                              f"one is for {synth.skeleton.name!r} ({synth.skeleton.num_joints} joints)")


def require_checkpoint(checkpoint, what: str, data: str):
    if checkpoint is None:
        raise EvaluationError(f"{what} needs a checkpoint trained on Human3.6M, and none is shipped (the dataset's "
                              f"licence does not allow it): train one on your copy, e.g. `motionsynth train --data "
                              f"{data} --out runs/{data}`, then pass --checkpoint runs/{data}")
    return load_synthesizer(checkpoint, "cmu")


# ============================================================================================ the protocol
def _test_files(data_root, actions: Sequence[str]) -> dict[str, tuple[Path, Path]]:
    folder = dataset_dir("h36m", data_root) / H36M_TEST_SUBJECT
    files = {a: (folder / f"{a}_1.txt", folder / f"{a}_2.txt") for a in actions}
    missing = [str(p) for pair in files.values() for p in pair if not p.is_file()]
    if missing:
        raise EvaluationError(f"h36m-predict reads both takes of every action of {H36M_TEST_SUBJECT}; missing: "
                              f"{', '.join(missing[:6])}" + (f" and {len(missing) - 6} more" if len(missing) > 6
                                                             else ""))
    return files


def h36m_predict(checkpoint=None, data_root=None, max_windows: int | None = None, samples: int = 10, seed: int = 0,
                 variants: Sequence[str] = ("ltd", "hisrep"), input_frames: int = H36M_INPUT_FRAMES,
                 actions: Sequence[str] = H36M_ACTIONS, batch: int = 32, progress: bool = True) -> EvalResult:
    """Deterministic prediction on Human3.6M as Mao et al. (LTD, HisRepItself) and siMLPe evaluate it.

    ``input_frames`` (10, or 50 as HisRepItself and siMLPe) given frames at 25 fps, 25 predicted; MPJPE in mm at
    80, 160, 320, 400, 560 and 1000 ms (and every frame in ``data``) per action and averaged over the actions, for
    the model (first sample of ``seed``, and the mean of ``samples``) and the zero- and constant-velocity
    baselines, on the windows of each variant: ``ltd`` (8 an action) and ``hisrep`` (256 an action), both seeded.
    The model is fed the protocol's own view (root removed) at its own frame rate (`predict_on_model_grid`).
    ``max_windows`` caps the windows per action and variant (evenly spaced).
    """
    t0 = time.time()
    synth = require_checkpoint(checkpoint, "h36m-predict", "h36m-mao")
    expect_h36m(synth, "h36m-predict")
    if input_frames < 2:
        raise EvaluationError(f"input_frames must be at least 2 (constant velocity needs two), got {input_frames}")
    for variant in variants:
        if variant not in H36M_VARIANTS:
            raise EvaluationError(f"unknown h36m-predict variant {variant!r}: use {' or '.join(H36M_VARIANTS)}")
    files = _test_files(data_root, actions)
    seqs = {a: tuple(read_h36m_protocol_file(p) for p in pair) for a, pair in files.items()}
    L, n_in = input_frames + H36M_OUTPUT_FRAMES, input_frames
    mask = np.zeros((L, 32), bool)
    mask[:n_in] = True
    methods = ["zero-velocity", "constant-velocity", f"model (sample 1, seed {seed})", f"model (mean of {samples})"]
    windows_text, data, tables, curves = [], {}, [], {}
    for variant in variants:
        per_action: dict[str, dict[str, dict[str, np.ndarray]]] = {}
        counts: dict[str, int] = {}
        for action in actions:
            (take1, take2), (p1, p2) = seqs[action], files[action]
            s1, s2 = h36m_test_starts(len(take1), len(take2), H36M_VARIANTS[variant], n_in)
            chosen = [(0, int(s)) for s in s1] + [(1, int(s)) for s in s2]  # HisRepItself: take 1's, then take 2's
            chosen = [chosen[i] for i in even_subsample(len(chosen), max_windows)]
            counts[action] = len(chosen)
            for take, (path, seq) in enumerate(((p1, take1), (p2, take2))):
                st = [s for t, s in chosen if t == take]
                if st:
                    windows_text.append(f"{variant}: {H36M_TEST_SUBJECT}/{path.name} ({len(seq)} frames at 25 fps): "
                                        f"{len(st)} windows of {L} frames, starts {','.join(map(str, st))}")
            wins = np.stack([seqs[action][t][s:s + L] for t, s in chosen])  # (N, L, 32, 3) mm
            per_action[action] = _errors(synth, wins, mask, n_in, samples, seed, batch, methods, progress,
                                         f"h36m-predict {variant} {action}")
        data[variant] = _summary(per_action, counts, methods, actions)
        for joints in ("published", "predicted"):
            tables.append(_table(data[variant], variant, joints, methods, actions, n_in))
        avg = data[variant]["average"]["published"]
        curves[variant] = {"x_ms": [40 * (f + 1) for f in range(H36M_OUTPUT_FRAMES)],
                           "mm": {m: avg[m]["per_frame_mm"] for m in methods}}
    notes = _notes(synth, max_windows, n_in, actions)
    return EvalResult("h36m-predict", "Human3.6M deterministic prediction (Mao et al. / HisRepItself / siMLPe protocol)",
                      checkpoint_name(synth), {"samples": samples, "seed": seed, "max_windows": max_windows,
                                               "variants": list(variants), "input_frames": n_in,
                                               "fps": H36M_PROTOCOL_FPS, "model_fps": synth.fps},
                      windows_text, notes, tables, data, time.time() - t0, curves)


def _errors(synth, wins_mm, mask, n_in, samples, seed, batch, methods, progress, desc
            ) -> dict[str, dict[str, np.ndarray]]:
    """{"published" | "predicted": {method: (N, 25) per-window, per-output-frame MPJPE in mm}}."""
    out: dict[str, dict[str, list[np.ndarray]]] = {j: {m: [] for m in methods} for j in ("published", "predicted")}
    for i in progress_bar(range(0, len(wins_mm), batch), desc, progress, total=-(-len(wins_mm) // batch)):
        w = wins_mm[i:i + batch]
        target = w[:, n_in:]
        predictions = {methods[0]: baselines.zero_velocity(w, mask)[:, n_in:],
                       methods[1]: baselines.constant_velocity(w, mask)[:, n_in:]}
        full = predict_on_model_grid(synth, (w / 1000.0).astype(np.float32), n_in, H36M_PROTOCOL_FPS, samples, seed,
                                     "h36m-predict")
        futures = full[:, :, n_in:] * 1000.0
        futures = futures - futures[..., :1, :]  # the protocol's frame: the root at the origin
        predictions[methods[2]] = futures[:, 0]
        predictions[methods[3]] = futures.mean(axis=1)
        for joints in out:
            for m, pred in predictions.items():
                out[joints][m].append(mpjpe_h36m(pred, target, joints))
    return {j: {m: np.concatenate(v) for m, v in d.items()} for j, d in out.items()}


def _summary(per_action, counts, methods, actions) -> dict[str, Any]:
    def entry(curve: np.ndarray) -> dict[str, Any]:
        return {"per_frame_mm": curve, "scored_mm": curve[list(H36M_SCORED_FRAMES)], "mean_mm": float(curve.mean())}

    summary: dict[str, Any] = {"windows": counts, "average_actions": list(actions), "actions": {}, "average": {}}
    for action, errs in per_action.items():
        summary["actions"][action] = {j: {m: entry(errs[j][m].mean(axis=0)) for m in methods} for j in errs}
    for joints in ("published", "predicted"):
        summary["average"][joints] = {m: entry(np.mean([per_action[a][joints][m].mean(axis=0) for a in actions],
                                                       axis=0)) for m in methods}
    summary["published_figures"] = {k: dict(zip(H36M_PUBLISHED_MS, v)) for k, v in H36M_PUBLISHED.items()}
    return summary


def _table(summary, variant, joints, methods, actions, n_in) -> Table:
    cols = ["action", "method"] + [f"{ms}ms" for ms in H36M_PUBLISHED_MS] + ["mean 1-25"]
    rows = []
    for action in actions:
        res = summary["actions"][action][joints]
        rows += [[action, m] + [float(v) for v in res[m]["scored_mm"]] + [res[m]["mean_mm"]] for m in methods]
    avg = summary["average"][joints]
    label = f"AVERAGE ({len(actions)} actions)"
    rows += [[label, m] + [float(v) for v in avg[m]["scored_mm"]] + [avg[m]["mean_mm"]] for m in methods]
    if joints == "published":
        rows += [[label, name] + list(map(float, values)) + [float("nan")] for name, values in H36M_PUBLISHED.items()]
    n = sum(summary["windows"].values())
    over = ("all 32 joints as the published code (22 predicted, 0/1/6/11 from the truth, duplicates copied)"
            if joints == "published" else "the 22 predicted joints only")
    return Table(f"h36m-predict [{variant}, {H36M_VARIANTS[variant]} windows an action] MPJPE in mm over {over}; "
                 f"{n_in} given frames at 25 fps; {n} windows", cols, rows, digits=1)


def _notes(synth, max_windows, n_in, actions) -> list[str]:
    data = synth.record.get("data")
    notes = [
        "Protocol: subject S5, both takes of each action, every 2nd frame of the 50 Hz files (25 fps, so the "
        "80 ... 1000 ms columns are real times: output frames 2, 4, 8, 10, 14, 25); root translation and rotation "
        "removed (exp-map columns 0:6 zeroed before forward kinematics), millimetres.",
        "Windows: 'ltd' = 8 an action (4 a take), LTD's find_indices_srnn; 'hisrep' = 256 an action (128 a take), "
        "HisRepItself's and siMLPe's find_indices_256; both from a fresh RandomState(1234567890) per action."
        + (f" Capped at {max_windows} windows per action (evenly spaced)." if max_windows else ""),
        "Scoring as the published code: 22 joints predicted, joints 0, 1, 6, 11 taken from the truth, the duplicates "
        "16, 20, 23, 24, 28, 31 copied from 13, 19, 22, 13, 27, 30 of the output, the mean over all 32 joints. A "
        "second table gives the mean over the 22 predicted joints alone (larger: no zero-error joints in it).",
        f"Published figures (HisRepItself, siMLPe: 50 given frames, 256 windows an action) are context, not a "
        f"baseline of this run; this run gives {n_in} frames" + (" (compare with the 'hisrep' table)" if n_in == 50
                                                                 else ", so its figures are not like for like") +
        ". PGBIG's Human3.6M figures are not listed: docs/design.md does not give them and they were not checked here.",
        f"The model (trained on {data!r}) is fed the protocol's own view of the given frames (root at the origin, "
        "no root rotation)" + (f" resampled from 25 to its {synth.fps:g} fps (linear in time, its frames ending on "
                               "the last given frame), its prediction interpolated back to 25 fps"
                               if abs(synth.fps - H36M_PROTOCOL_FPS) > 1e-6 else "")
        + "; its output's root is moved to the origin, then it is scored exactly like the baselines."
        + ("" if data == "h36m-mao" else " A model trained on global motion (not on --data h36m-mao, Mao et al.'s "
                                            "root-removed data) sees a root that never moves here."),
    ]
    if len(actions) != len(H36M_ACTIONS):
        notes.append(f"Only {len(actions)} of the 15 actions: the average is not the published one.")
    if float(synth.record.get("step") or 0) == 0:
        notes.append("This checkpoint is untrained (step 0).")
    return notes
