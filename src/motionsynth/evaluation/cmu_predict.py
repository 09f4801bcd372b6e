"""``cmu-predict``: deterministic prediction on CMU-Mocap as Mao et al. (LTD), MSR-GCN and PGBIG evaluate it,
with the published loaders' frame rate, root removal, units and joint copying."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from motionsynth import baselines
from motionsynth.evaluation.common import (EvalResult, EvaluationError, Table, checkpoint_name, even_subsample,
                                           expect, load_synthesizer, progress_bar)
from motionsynth.formats.expmap import (CMU_OFFSET_SCALE, CMU_OFFSETS_X70, CMU_PARENTS, CMU_SKELETON, CMU_UNIT_M,
                                        expmap_forward_kinematics, read_float_table)
from motionsynth.geometry import kabsch
from motionsynth.paths import dataset_dir

#: The 8 actions of the published CMU protocol (MSR-GCN's and PGBIG's averages cover all 8), in report order.
CMU_PUBLISHED_ACTIONS = ("walking", "running", "soccer", "basketball", "jumping", "basketball_signal",
                         "directing_traffic", "washwindow")
#: Test folders outside the published protocol: reported separately, never averaged.
CMU_EXTRA_ACTIONS = ("walking_extra",)
#: PGBIG (Ma et al., CVPR 2022) on this protocol (sliding windows, 10 given frames), in loader units at the
#: published horizons 80 / 160 / 320 / 400 / 560 / 1000 ms: its authors' evaluation of their released CMU model,
#: checkpoint/main_cmu_3d_all_in10_out25_ks10_dctn35_dropout_0.3_lr_0.005_d_model_16_e_6_d_6/test_all_eval.csv
#: of github.com/705062791/PGBIG (commit 9380daa), rounded to 0.01.
PGBIG_PUBLISHED_LOADER = {
    "walking": (6.23, 10.34, 16.84, 19.76, 25.06, 33.93),
    "running": (12.69, 23.18, 38.31, 42.24, 44.98, 51.71),
    "soccer": (11.09, 20.63, 39.48, 48.72, 65.41, 99.98),
    "basketball": (9.53, 17.53, 35.32, 44.23, 59.41, 84.14),
    "jumping": (13.93, 27.78, 55.80, 69.01, 91.65, 125.60),
    "basketball_signal": (2.71, 4.88, 10.77, 14.63, 23.69, 50.19),
    "directing_traffic": (4.83, 9.77, 23.62, 32.26, 51.60, 102.32),
    "washwindow": (4.63, 9.16, 20.87, 27.35, 39.70, 65.69),
}
CMU_INPUT_FRAMES, CMU_OUTPUT_FRAMES = 10, 25
CMU_SCORED_FRAMES = (1, 3, 7, 9, 13, 24)  # 0-based output frames of the published tables
CMU_PUBLISHED_MS = (80, 160, 320, 400, 560, 1000)  # their labels, which assume 25 fps
CMU_FILE_FPS = 120.0  # the benchmark files' rate (see shared/data/README.md); the loaders take every 2nd frame
CMU_PROTOCOL_FPS = CMU_FILE_FPS / 2
#: Joints the published models do not predict (constant after root removal, or duplicates) ...
CMU_IGNORED_JOINTS = (0, 1, 2, 7, 8, 13, 16, 20, 24, 27, 29, 33, 36)
#: ... of which these duplicates are copied from the output's joint after the loader's evaluation.
CMU_DUPLICATES = {16: 15, 20: 15, 29: 15, 24: 23, 27: 23, 33: 32, 36: 32}
CMU_USED_JOINTS = tuple(j for j in range(38) if j not in CMU_IGNORED_JOINTS)  # the 25 predicted joints
#: Positions of the loaders are in CMU units x 70 (their "mm"); one of those units in metres, and in mm:
CMU_LOADER_UNIT_M = CMU_UNIT_M / CMU_OFFSET_SCALE
CMU_MM_PER_LOADER_UNIT = CMU_LOADER_UNIT_M * 1000.0
LTD_SEED, LTD_WINDOWS_PER_FILE, LTD_SOURCE_LEN, LTD_TARGET_LEN = 1234567890, 8, 50, 25


# ============================================================================================ the loaders' view
@dataclass
class CMUProtocolFile:
    """One CMU test file as the protocol sees it: every 2nd frame of the file (frame 0 included)."""

    path: Path
    action: str  # the folder name (walking_extra kept apart)
    protocol: np.ndarray  # (T, 38, 3) loader units, global translation and root rotation removed (dims 0:6 zeroed)
    global_m: np.ndarray  # (T, 38, 3) metres, the full motion (what the model was trained on)

    @property
    def num_frames(self) -> int:
        return self.protocol.shape[0]


def read_cmu_protocol_file(path: str | Path) -> CMUProtocolFile:
    """Read a CMU benchmark file the way the published loaders do: take frames 0, 2, 4, ... of the ~120 Hz
    file (60 fps), zero the root translation and rotation (exp-map columns 0:6) and run forward kinematics with
    the loaders' offsets (CMU units x 70). The same frames with translation and rotation kept come back in metres.
    """
    path = Path(path)
    table = read_float_table(path, 3 + 3 * len(CMU_PARENTS))[::2]
    rotvecs = table[:, 3:].reshape(len(table), len(CMU_PARENTS), 3)
    zeroed = rotvecs.copy()
    zeroed[:, 0] = 0.0  # columns 3:6; the translation (0:3) is replaced by zeros below
    protocol = expmap_forward_kinematics(zeroed, np.zeros((len(table), 3)), CMU_OFFSETS_X70, CMU_PARENTS)
    global_m = expmap_forward_kinematics(rotvecs, table[:, :3] * CMU_UNIT_M, CMU_SKELETON.offsets.astype(np.float64),
                                         CMU_PARENTS)
    return CMUProtocolFile(path, path.parent.name, protocol.astype(np.float32), global_m.astype(np.float32))


def remove_root_cmu(positions_m: np.ndarray) -> np.ndarray:
    """The protocol's root removal on positions: (..., 38, 3) metres -> (..., 38, 3) loader units.

    Subtracts the root and undoes the root's rotation, which is fitted (orthogonal Procrustes) to the two hip
    joints ``lhip`` (2) and ``rhip`` (8): in these files their parents ``lhipjoint``/``rhipjoint`` have zero
    offset and never rotate, so both hips are rigid with the root and the fit is exact on real motion (the
    tests check this against zeroing dims 0:6 before forward kinematics). On a model's output it removes the
    heading the model chose, as the protocol does for the ground truth.
    """
    p = np.asarray(positions_m, np.float64)
    rel = p - p[..., :1, :]
    rest = CMU_SKELETON.offsets[[2, 8]].astype(np.float64)  # (2, 3): hips relative to the root at rest
    # Kabsch's R turns column vectors: rel[j] = R @ local[j], so the row vectors of the loaders are local = rel @ R
    R = kabsch(rest, rel[..., [2, 8], :])
    local = rel @ R
    return (local / CMU_LOADER_UNIT_M).astype(np.float32)


def copy_ignored_joints_cmu(pred: np.ndarray, target: np.ndarray) -> np.ndarray:
    """What the published evaluation scores: the 25 predicted joints of ``pred``, the other 13 from the target
    (they are constant after root removal), then each duplicate joint copied from its source in the output
    (16, 20, 29 <- 15; 24, 27 <- 23; 33, 36 <- 32). Shapes (..., 38, 3)."""
    out = np.array(pred, copy=True)
    out[..., list(CMU_IGNORED_JOINTS), :] = np.asarray(target)[..., list(CMU_IGNORED_JOINTS), :]
    for dup, src in CMU_DUPLICATES.items():
        out[..., dup, :] = out[..., src, :]
    return out


# ============================================================================================ test windows
def sliding_starts(num_frames: int, length: int = CMU_INPUT_FRAMES + CMU_OUTPUT_FRAMES) -> np.ndarray:
    """Every window start of a sequence (MSR-GCN / PGBIG test set): 0 .. num_frames - length."""
    return np.arange(max(num_frames - length + 1, 0))


def ltd_starts(num_frames: int, input_n: int = CMU_INPUT_FRAMES) -> np.ndarray:
    """The 8 test windows of a file in LTD (Mao et al.): a fresh ``RandomState(1234567890)`` per file draws
    ``idx = randint(0, num_frames - 75)`` eight times and the window is frames ``idx + 50 - input_n`` to
    ``idx + 50 + 25`` (the last ``input_n`` frames of a 50-frame source, then 25 targets). Returns the starts."""
    total = LTD_SOURCE_LEN + LTD_TARGET_LEN
    if num_frames - total <= 0:
        raise EvaluationError(f"a sequence of {num_frames} frames is too short for LTD's windows ({total}+ frames)")
    rng = np.random.RandomState(LTD_SEED)
    return np.array([rng.randint(0, num_frames - total) + LTD_SOURCE_LEN - input_n
                     for _ in range(LTD_WINDOWS_PER_FILE)])


@dataclass(frozen=True)
class CMUActionSets:
    """Which actions a copy of the CMU benchmark set supports, read from its folders (the shared copy lacks some
    files; see its README): ``comparable`` (published, with test and training files: like for like, averaged),
    ``separate`` (test files but no training files, or outside the protocol: listed, not averaged) and ``absent``
    (published, no test files)."""

    comparable: tuple[str, ...]
    separate: tuple[str, ...]
    absent: tuple[str, ...]

    def partial_note(self, published: bool = True) -> str:
        """The report's sentence on what the average covers (with ``published``, also what it may be compared
        with: the papers' 8-action averages)."""
        names = lambda actions: ", ".join(actions) if actions else "none"
        extra = [a for a in self.separate if a in CMU_EXTRA_ACTIONS]
        tail = (f" {names(extra)} {'is' if len(extra) == 1 else 'are'} not part of the published protocol and "
                f"{'is' if len(extra) == 1 else 'are'} listed separately." if extra else "")
        untrained = [a for a in self.separate if a in CMU_PUBLISHED_ACTIONS]
        if not self.absent and not untrained:
            return (f"Complete data: the average is over all {len(self.comparable)} published actions "
                    f"({names(self.comparable)})" + (", like for like with the published 8-action averages "
                                                      "(MSR-GCN, PGBIG)." if published else ".") + tail)
        gaps = []
        if self.absent:
            gaps.append(f"lacks the test files of {names(self.absent)}")
        if untrained:
            gaps.append(f"has no training files of {names(untrained)} (the model never saw "
                        f"{'it' if len(untrained) == 1 else 'them'}: listed separately)")
        count = f"{len(self.comparable)} action{'' if len(self.comparable) == 1 else 's'}"
        return (f"Partial data: this copy {'; it '.join(gaps)}, so the average is over {count} "
                f"({names(self.comparable)})" + (" and is NOT comparable with the published 8-action averages "
                                                  "(MSR-GCN, PGBIG); per-action rows are like for like." if published
                                                  else ".") + tail)


def cmu_action_sets(data_root: str | Path | None = None) -> CMUActionSets:
    """The `CMUActionSets` of the CMU-Mocap copy under ``data_root`` (an action counts as present when its folder
    holds at least one ``.txt`` file)."""
    root = dataset_dir("cmu_mocap", data_root)
    has = lambda split, a: any((root / split / a).glob("*.txt"))
    comparable = tuple(a for a in CMU_PUBLISHED_ACTIONS if has("test", a) and has("train", a))
    separate = tuple(a for a in CMU_PUBLISHED_ACTIONS + CMU_EXTRA_ACTIONS
                     if has("test", a) and a not in comparable)
    absent = tuple(a for a in CMU_PUBLISHED_ACTIONS if not has("test", a))
    return CMUActionSets(comparable, separate, absent)


def _cmu_test_files(data_root, actions: Sequence[str]) -> dict[str, list[Path]]:
    test = dataset_dir("cmu_mocap", data_root) / "test"
    files = {a: sorted((test / a).glob("*.txt"), key=lambda p: (len(p.stem), p.stem)) for a in actions}
    if not any(files.values()):
        raise EvaluationError(f"no CMU-Mocap test files under {test}")
    return files


def _choose_windows(seqs: list[CMUProtocolFile], variant: str, action: str, max_windows: int | None
                    ) -> tuple[list[tuple[int, int]], list[str]]:
    """(file index, start) of one action's windows of a variant, and their lines for the window listing."""
    L, n_in = CMU_INPUT_FRAMES + CMU_OUTPUT_FRAMES, CMU_INPUT_FRAMES
    chosen = []
    for fi, s in enumerate(seqs):
        starts = sliding_starts(s.num_frames, L) if variant == "sliding" else ltd_starts(s.num_frames, n_in)
        chosen += [(fi, int(st)) for st in starts]
    if not chosen:
        return [], []
    chosen = [chosen[i] for i in even_subsample(len(chosen), max_windows)]
    lines = []
    for fi, s in enumerate(seqs):
        st = [c[1] for c in chosen if c[0] == fi]
        if st:
            every = variant == "sliding" and st == list(range(st[0], st[-1] + 1))
            listed = f"every window, starts {st[0]}..{st[-1]}" if every else "starts " + ",".join(map(str, st))
            lines.append(f"{variant}: {action}/{s.path.name} ({s.num_frames} frames at 60 fps): "
                         f"{len(st)} windows of 35 frames, {listed}")
    return chosen, lines


# ============================================================================================ the protocol
def cmu_predict(checkpoint=None, data_root=None, max_windows: int | None = None, samples: int = 10, seed: int = 0,
                variants: Sequence[str] = ("sliding", "ltd"), batch: int = 32, progress: bool = True) -> EvalResult:
    """Deterministic prediction on CMU-Mocap as Mao et al. (LTD), MSR-GCN and PGBIG evaluate it.

    10 given frames, 25 predicted, MPJPE over all 38 joints at output frames 1, 3, 7, 9, 13, 24 (and every
    frame in ``data``), per action, for the model (first sample of ``seed``, and the mean of ``samples``) and the
    zero- and constant-velocity baselines. ``variants``: ``sliding`` (every window of each test file, MSR-GCN /
    PGBIG) and ``ltd`` (8 seeded random windows per file). ``max_windows`` caps the windows per action and
    variant (evenly spaced).
    """
    t0 = time.time()
    synth = load_synthesizer(checkpoint, "cmu")
    expect(synth, CMU_SKELETON.joint_names, CMU_PROTOCOL_FPS, "cmu-predict")
    if synth.window < CMU_INPUT_FRAMES + CMU_OUTPUT_FRAMES:
        raise EvaluationError(f"the model's window of {synth.window} frames is shorter than the protocol's 35")
    sets = cmu_action_sets(data_root)
    actions = sets.comparable + sets.separate
    files = _cmu_test_files(data_root, actions)
    seqs = {a: [read_cmu_protocol_file(f) for f in fs] for a, fs in files.items()}
    L, n_in = CMU_INPUT_FRAMES + CMU_OUTPUT_FRAMES, CMU_INPUT_FRAMES
    mask = np.zeros((L, 38), bool)
    mask[:n_in] = True
    methods = ["zero-velocity", "constant-velocity", "model (sample 1, seed %d)" % seed, f"model (mean of {samples})"]
    windows_text, data, tables, curves = [], {}, [], {}
    for variant in variants:
        if variant not in ("sliding", "ltd"):
            raise EvaluationError(f"unknown cmu-predict variant {variant!r}: use sliding or ltd")
        per_action: dict[str, dict[str, np.ndarray]] = {}
        counts: dict[str, int] = {}
        for action in actions:
            chosen, lines = _choose_windows(seqs[action], variant, action, max_windows)
            if not chosen:
                continue
            counts[action] = len(chosen)
            windows_text += lines
            prot = np.stack([seqs[action][fi].protocol[st:st + L] for fi, st in chosen])
            glob = np.stack([seqs[action][fi].global_m[st:st + L] for fi, st in chosen])
            per_action[action] = _errors(synth, prot, glob, mask, samples, seed, batch, methods,
                                         progress, f"cmu-predict {variant} {action}")
        data[variant] = _summary(per_action, counts, methods, sets)
        for unit in ("mm", "loader"):
            tables.append(_table(data[variant], variant, unit, methods, sets))
        if variant == "sliding":  # PGBIG's own windows
            data[variant]["pgbig"] = _beside_pgbig(data[variant], model=methods[2], zero=methods[0])
            tables.append(_pgbig_table(data[variant]["pgbig"], max_windows))
        avg = data[variant]["average"]
        curves[variant] = {"x_frames": list(range(1, CMU_OUTPUT_FRAMES + 1)),
                           "x_ms_real": [round(1000 * (f + 1) / CMU_PROTOCOL_FPS, 1) for f in range(CMU_OUTPUT_FRAMES)],
                           "x_ms_published": [40 * (f + 1) for f in range(CMU_OUTPUT_FRAMES)],
                           "mm": {m: avg[m]["per_frame_mm"] for m in methods}}
    notes = _notes(max_windows, sets)
    if float(synth.record.get("step") or 0) == 0:
        notes.append("This checkpoint is untrained (step 0).")
    return EvalResult("cmu-predict", "CMU-Mocap deterministic prediction (Mao et al. / MSR-GCN / PGBIG protocol)",
                      checkpoint_name(synth), {"samples": samples, "seed": seed, "max_windows": max_windows,
                                               "variants": list(variants), "fps": CMU_PROTOCOL_FPS},
                      windows_text, notes, tables, data, time.time() - t0, curves)


def _errors(synth, prot, glob, mask, samples, seed, batch, methods, progress, desc) -> dict[str, np.ndarray]:
    """(N, 25) per-window, per-output-frame MPJPE in loader units for every method."""
    n_in = CMU_INPUT_FRAMES
    target = prot[:, n_in:]
    out: dict[str, list[np.ndarray]] = {m: [] for m in methods}
    for i in progress_bar(range(0, len(prot), batch), desc, progress, total=-(-len(prot) // batch)):
        p, g, tgt = prot[i:i + batch], glob[i:i + batch], target[i:i + batch]
        score = lambda f: np.linalg.norm(copy_ignored_joints_cmu(f, tgt) - tgt, axis=-1).mean(axis=-1)
        out[methods[0]].append(score(baselines.zero_velocity(p, mask)[:, n_in:]))
        out[methods[1]].append(score(baselines.constant_velocity(p, mask)[:, n_in:]))
        samples_m = synth.complete_batch(g, mask, samples=samples, seed=seed)  # (b, K, 35, 38, 3) metres
        futures = remove_root_cmu(samples_m[:, :, n_in:])  # loader units
        out[methods[2]].append(score(futures[:, 0]))
        out[methods[3]].append(score(futures.mean(axis=1)))
    return {k: np.concatenate(v) for k, v in out.items()}


def _summary(per_action, counts, methods, sets: CMUActionSets) -> dict[str, Any]:
    def entry(curve_loader: np.ndarray) -> dict[str, Any]:
        idx = list(CMU_SCORED_FRAMES)
        return {"per_frame_loader": curve_loader, "per_frame_mm": curve_loader * CMU_MM_PER_LOADER_UNIT,
                "scored_loader": curve_loader[idx], "scored_mm": curve_loader[idx] * CMU_MM_PER_LOADER_UNIT,
                "mean_loader": float(curve_loader.mean()), "mean_mm": float(curve_loader.mean() * CMU_MM_PER_LOADER_UNIT)}

    summary: dict[str, Any] = {"actions": {}, "windows": counts}
    for action, errs in per_action.items():
        summary["actions"][action] = {m: entry(errs[m].mean(axis=0)) for m in methods}
    comparable = [a for a in sets.comparable if a in per_action]
    summary["average_actions"] = comparable
    summary["average"] = {m: entry(np.mean([per_action[a][m].mean(axis=0) for a in comparable], axis=0))
                          for m in methods}
    return summary


def _table(summary, variant, unit, methods, sets: CMUActionSets) -> Table:
    key = "scored_mm" if unit == "mm" else "scored_loader"
    mean_key = "mean_mm" if unit == "mm" else "mean_loader"
    cols = ["action", "method"] + [f"{ms}/{1000 * (f + 1) / CMU_PROTOCOL_FPS:.0f}ms"
                                   for ms, f in zip(CMU_PUBLISHED_MS, CMU_SCORED_FRAMES)] + ["mean 1-25"]
    rows = []
    groups = [(a, summary["actions"][a]) for a in sets.comparable if a in summary["actions"]]
    groups.append((f"AVERAGE ({len(summary['average_actions'])} actions)", summary["average"]))
    groups += [(f"{a} (separate)", summary["actions"][a]) for a in sets.separate if a in summary["actions"]]
    for label, res in groups:
        for m in methods:
            rows.append([label, m] + [float(v) for v in res[m][key]] + [res[m][mean_key]])
    n = sum(summary["windows"].values())
    title = (f"cmu-predict [{variant}] MPJPE in {'mm (metres x 1000)' if unit == 'mm' else 'loader units (x70 CMU units, the papers mm)'}"
             f" over 38 joints; columns = published label / real time at 60 fps; {n} windows")
    return Table(title, cols, rows, digits=1)


def _beside_pgbig(summary: dict[str, Any], model: str, zero: str) -> dict[str, Any]:
    """Per action (and their mean over the averaged actions), the loader-unit errors of method ``model``, of
    method ``zero`` (zero velocity) and PGBIG's published ones at the published horizons."""
    out: dict[str, Any] = {"horizons_ms": list(CMU_PUBLISHED_MS), "model": model, "actions": {}}
    groups = [a for a in summary["average_actions"] if a in PGBIG_PUBLISHED_LOADER]
    for a in groups:
        res = summary["actions"][a]
        out["actions"][a] = {"model": [float(v) for v in res[model]["scored_loader"]],
                             "zero-velocity": [float(v) for v in res[zero]["scored_loader"]],
                             "PGBIG (published)": list(PGBIG_PUBLISHED_LOADER[a])}
    if groups:
        mean = lambda key: [float(np.mean([out["actions"][a][key][i] for a in groups]))
                            for i in range(len(CMU_PUBLISHED_MS))]
        out["average"] = {k: mean(k) for k in ("model", "zero-velocity", "PGBIG (published)")}
        out["average_actions"] = groups
    return out


def _pgbig_table(beside: dict[str, Any], max_windows: int | None) -> Table:
    cols = ["action", "method"] + [f"{ms} ms" for ms in beside["horizons_ms"]]
    rows = []
    entries = list(beside["actions"].items())
    if "average" in beside:
        entries.append((f"AVERAGE ({len(beside['average_actions'])} actions)", beside["average"]))
    for label, res in entries:
        for method in ("model", "zero-velocity", "PGBIG (published)"):
            rows.append([label, beside["model"] if method == "model" else method] + res[method])
        rows.append([label, "model / PGBIG"] + [m / p for m, p in zip(res["model"], res["PGBIG (published)"])])
    return Table("cmu-predict [sliding] beside PGBIG's published figures (Ma et al., CVPR 2022), loader units at the "
                 "published labels", cols, rows, digits=2,
                 note="PGBIG: its authors' evaluation of their released CMU model (test_all_eval.csv of "
                      "github.com/705062791/PGBIG): the same test files, sliding windows and units, so each action's "
                      "rows are like for like" + (f" only with every window (this run caps them at {max_windows} an "
                                                  "action)" if max_windows else "") +
                      ". The AVERAGE row is the mean of PGBIG's per-action figures over the same actions (its own "
                      "8-action average includes actions this copy lacks). 'model / PGBIG': the model's error as a "
                      "multiple of PGBIG's.")


def _notes(max_windows: int | None, sets: CMUActionSets) -> list[str]:
    """What the figures may and may not be compared with (report content)."""
    return [
        f"Frame rate: the files are at about 120 Hz; the protocol takes every 2nd frame, so it runs at "
        f"{CMU_PROTOCOL_FPS:g} fps. The published tables label output frame 24 '1000 ms' (assuming 25 fps); at 60 fps "
        f"it is {1000 * 25 / CMU_PROTOCOL_FPS:.0f} ms after the last given frame. Columns give both: 'published "
        f"label / real time'.",
        "Units: 'mm' tables are true millimetres (metres x 1000). 'loader units' tables are the units of the "
        f"published loaders (CMU units x 70, which the papers call mm): 1 loader unit = {CMU_MM_PER_LOADER_UNIT:.4f} mm, "
        "so published CMU figures are in loader units.",
        "Root removal as the loaders: root translation and rotation (exp-map dims 0:6) zeroed before forward "
        "kinematics; MPJPE over all 38 joints with the 13 unpredicted joints taken from the ground truth and the "
        "7 duplicates copied from joints 15, 23, 32 of the output.",
        "Model input: the same frames with trajectory and heading (the model was trained on global positions); "
        "its output is brought into the protocol's frame by subtracting its root and undoing its root rotation "
        "(fitted to its hip joints, exact on real data), then scored exactly like the baselines.",
        sets.partial_note(),
        "Windows: 'sliding' = every 35-frame window of each test file (MSR-GCN / PGBIG); 'ltd' = 8 windows per file "
        "from RandomState(1234567890), fresh per file (LTD)."
        + (f" Capped at {max_windows} windows per action (evenly spaced)." if max_windows else ""),
    ]
