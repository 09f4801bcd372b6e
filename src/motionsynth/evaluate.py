"""Evaluation protocols: the standard benchmark of every task, with non-learned baselines in the same run.

Each protocol is a function ``protocol(checkpoint=None, data_root=None, max_windows=None, ..., progress=True)``
that returns an `EvalResult`: text tables (``result.text()``), machine output (``result.to_dict()``), the exact
windows it used and notes on what the numbers may and may not be compared with. `PROTOCOLS` maps the names used
by ``motionsynth evaluate --protocol NAME`` to them:

- ``cmu-predict``: deterministic prediction on CMU-Mocap, the Mao et al. (LTD) / MSR-GCN / PGBIG protocol.
- ``cmu-stochastic``: DLow-style stochastic prediction on CMU-Mocap (K = 50; APD, ADE, FDE, MMADE, MMFDE).
- ``bandai-inbetween``: LaFAN1-style in-betweening on the Bandai-Namco test clips (L2P, NPSS, MPJPE).
- ``completion``: body-part and random spatio-temporal masks, MPJPE on the missing entries.
- ``action-generation``: the ACTOR protocol (FID, accuracy, diversity, multimodality) with a recogniser trained on
  real Bandai-Namco windows (`Recognizer`, shipped in ``checkpoints/recognizer_bandai``).
- ``speed``: milliseconds per synthesised window and training samples per second, next to FLOP counts and the
  machine's measured matrix-multiply rate.

Every protocol fixes its seeds, so two runs give the same numbers; ``max_windows`` subsamples windows evenly (never
at random) for quick runs, and the result says so. The model is always scored on exactly the windows, masks and
units of the baselines beside it.
"""

from __future__ import annotations

import functools
import math
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Callable, Iterable, Sequence

import numpy as np
import torch
import torch.nn as nn

from motionsynth import baselines, metrics
from motionsynth.config import ModelConfig
from motionsynth.formats.expmap import (CMU_OFFSET_SCALE, CMU_OFFSETS_X70, CMU_PARENTS, CMU_SKELETON, CMU_UNIT_M,
                                        expmap_forward_kinematics, read_float_table)
from motionsynth.model import ActionClassifier, sn_linear
from motionsynth.motion import Motion
from motionsynth.paths import dataset_dir

__all__ = [
    "EvalResult", "Table", "EvaluationError", "PROTOCOLS", "run_protocol", "load_synthesizer", "synthesize_batch",
    "cmu_predict", "cmu_stochastic", "bandai_inbetween", "completion", "action_generation", "speed",
    "read_cmu_protocol_file", "remove_root_cmu", "copy_ignored_joints_cmu", "sliding_starts", "ltd_starts",
    "Recognizer", "LoadedRecognizer", "train_recognizer", "load_recognizer", "nearest_neighbour_shifted",
    "even_subsample", "matmul_gflops", "count_flops",
]


class EvaluationError(ValueError):
    """A protocol cannot run as asked: missing checkpoint or data, or a checkpoint of the wrong kind."""


# ============================================================================================ results
@dataclass
class Table:
    """A titled text table: ``rows`` are lists whose first entries are labels, the rest numbers (or text)."""

    title: str
    columns: list[str]
    rows: list[list[Any]]
    note: str = ""
    digits: int = 1

    def text(self) -> str:
        def cell(v: Any) -> str:
            if isinstance(v, (float, np.floating)):
                return "nan" if not math.isfinite(v) else f"{v:.{self.digits}f}"
            return str(v)

        cells = [[cell(v) for v in r] for r in self.rows]
        widths = [max(len(c), *(len(r[i]) for r in cells)) if cells else len(c) for i, c in enumerate(self.columns)]
        numeric = [all(isinstance(r[i], (int, float, np.number)) for r in self.rows) for i in range(len(self.columns))]
        fmt = lambda vals: "  ".join(v.rjust(w) if num else v.ljust(w) for v, w, num in zip(vals, widths, numeric))
        lines = [self.title, fmt(self.columns), "  ".join("-" * w for w in widths)]
        lines += [fmt(r) for r in cells]
        if self.note:
            lines.append(self.note)
        return "\n".join(lines)

    def markdown(self) -> str:
        """The table in GitHub markdown (title in bold above it, note in italics below)."""
        def cell(v: Any) -> str:
            if isinstance(v, (float, np.floating)):
                return "nan" if not math.isfinite(v) else f"{v:.{self.digits}f}"
            return str(v).replace("|", "/")

        lines = [f"**{self.title}**", "", "| " + " | ".join(self.columns) + " |",
                 "|" + "|".join("---:" if all(isinstance(r[i], (int, float, np.number)) for r in self.rows) else "---"
                                for i in range(len(self.columns))) + "|"]
        lines += ["| " + " | ".join(cell(v) for v in r) + " |" for r in self.rows]
        if self.note:
            lines += ["", f"*{self.note}*"]
        return "\n".join(lines)

    def to_dict(self) -> dict[str, Any]:
        return {"title": self.title, "columns": self.columns, "rows": _jsonable(self.rows), "note": self.note}


@dataclass
class EvalResult:
    """What a protocol measured: tables, the windows used, notes, and the numbers as nested dicts (``data``)."""

    protocol: str
    description: str
    checkpoint: str | None
    settings: dict[str, Any]
    windows: list[str]
    notes: list[str]
    tables: list[Table]
    data: dict[str, Any]
    seconds: float = 0.0
    curves: dict[str, Any] = field(default_factory=dict)  # series for plots (x, y per method)

    def text(self, show_windows: int = 12) -> str:
        out = [f"== {self.protocol}: {self.description}", f"checkpoint: {self.checkpoint or '(none)'}",
               "settings: " + ", ".join(f"{k}={v}" for k, v in self.settings.items())]
        out.append(f"windows ({len(self.windows)} lines):")
        shown = self.windows if show_windows < 0 else self.windows[:show_windows]
        out += ["  " + w for w in shown]
        if len(shown) < len(self.windows):
            out.append(f"  ... {len(self.windows) - len(shown)} more lines (all of them in --json output)")
        for t in self.tables:
            out += ["", t.text()]
        if self.notes:
            out += ["", "notes:"] + [f"- {n}" for n in self.notes]
        out.append(f"({self.seconds:.1f} s)")
        return "\n".join(out)

    def to_dict(self) -> dict[str, Any]:
        return _jsonable({"protocol": self.protocol, "description": self.description, "checkpoint": self.checkpoint,
                          "settings": self.settings, "windows": self.windows, "notes": self.notes,
                          "tables": [t.to_dict() for t in self.tables], "data": self.data,
                          "curves": self.curves, "seconds": round(self.seconds, 2)})


def _jsonable(x: Any) -> Any:
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return _jsonable(x.tolist())
    if isinstance(x, (np.floating, float)):
        v = float(x)
        return round(v, 6) if math.isfinite(v) else None
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, (np.bool_,)):
        return bool(x)
    return x


# ============================================================================================ shared helpers
def _progress(iterable: Iterable, desc: str, enabled: bool, total: int | None = None):
    from tqdm import tqdm

    return tqdm(iterable, desc=desc, total=total, disable=not enabled, leave=False, dynamic_ncols=True)


def even_subsample(n: int, cap: int | None) -> np.ndarray:
    """Indices of at most ``cap`` of ``n`` items, evenly spaced and always including the first and last
    (deterministic, so a capped run is reproducible and still spans the whole set)."""
    if cap is None or cap >= n:
        return np.arange(n)
    if cap < 1:
        raise EvaluationError(f"max_windows must be at least 1, got {cap}")
    return np.unique(np.linspace(0, n - 1, cap).round().astype(np.int64))


@functools.lru_cache(maxsize=8)
def _cached_clips(spec: str, split: str, data_root: str | None) -> tuple[Motion, ...]:
    from motionsynth.datasets import load_clips

    return tuple(load_clips(spec, split, data_root))


def _clips(spec: str, split: str, data_root: str | Path | None, fps: float | None = None) -> list[Motion]:
    """A dataset split (cached within the process: several protocols read the same clips), at ``fps``."""
    clips = _cached_clips(spec, split, None if data_root is None else str(data_root))
    if fps is None:
        return list(clips)
    return [c if abs(c.fps - fps) < 1e-6 else c.resample(fps) for c in clips]


def _group(clip: Motion) -> str:
    """Action folder of a clip (CMU keeps ``walking_extra`` apart as the ``subset`` label)."""
    return clip.labels.get("subset") or clip.labels.get("action") or "unlabelled"


def load_synthesizer(checkpoint: Any, default: str):
    """A `Synthesizer` from a checkpoint path, a shipped model name (``cmu``, ``bandai``), an already loaded
    Synthesizer, or None (the shipped ``default``)."""
    from motionsynth import synthesize
    from motionsynth.checkpoint import CheckpointError

    if checkpoint is not None and not isinstance(checkpoint, (str, Path)):
        return checkpoint  # a Synthesizer already
    name = default if checkpoint is None else str(checkpoint)
    shipped = Path(synthesize.__file__).resolve().parent / "checkpoints" / name
    if name in synthesize.SHIPPED:
        target: str | Path = name
    elif Path(name).name == name and shipped.is_dir():  # a shipped model the loader's table does not list yet
        target = shipped
    elif checkpoint is None:
        raise EvaluationError(f"the shipped {name!r} checkpoint is missing ({shipped}); pass --checkpoint")
    else:
        target = Path(name)
    try:
        return synthesize.load(target)
    except CheckpointError as e:
        raise EvaluationError(f"cannot load checkpoint {name}: {e}") from None


def _checkpoint_name(synth) -> str:
    rec = synth.record
    return f"{rec.get('data')} model, step {rec.get('step')}, code {rec.get('code_revision')}"


def _expect(synth, skeleton_names: Sequence[str], fps: float, what: str) -> None:
    if list(synth.skeleton.joint_names) != list(skeleton_names):
        raise EvaluationError(f"{what} needs a checkpoint trained on this dataset's skeleton "
                              f"({len(skeleton_names)} joints); this one is for {synth.skeleton.name!r} "
                              f"({synth.skeleton.num_joints} joints)")
    if abs(synth.fps - fps) > 1e-6:
        raise EvaluationError(f"{what} runs at {fps:g} fps but the checkpoint was trained at {synth.fps:g} fps")


def synthesize_batch(synth, positions: np.ndarray, mask: np.ndarray, samples: int = 1, seed: int = 0,
                     action: np.ndarray | int | None = None, style: np.ndarray | int | None = None,
                     temperature: float = 1.0) -> np.ndarray:
    """K samples for each of B windows at once; window b's sample k equals
    ``synth.complete(positions[b], mask[b], samples=K, seed=seed)[k]`` (same noise, same padding), so protocol
    figures are what a user of the API gets.

    Args:
        synth: a `Synthesizer`.
        positions: (B, T, J, 3) metres at the model's rate, T <= ``synth.window``; missing entries are not read.
        mask: (B, T, J) or (T, J) bool, True = given.
        samples: K.
        seed: the noise seed (every window uses the noise of ``complete(seed=seed)``).
        action, style: label indices, one per window ((B,) ints) or one for all; -1 / None = unlabelled.
        temperature: scale of the prior's noise.
    Returns:
        (B, K, T, J, 3) float32, given entries equal to ``positions``.
    """
    positions = np.asarray(positions, np.float32)
    B, T, J, _ = positions.shape
    W, K = synth.window, int(samples)
    if T > W:
        raise EvaluationError(f"synthesize_batch handles windows up to the model's {W} frames, got {T}")
    mask = np.broadcast_to(np.asarray(mask, bool), (B, T, J))
    pos = np.zeros((B, W, J, 3), np.float32)
    msk = np.zeros((B, W, J), bool)
    # Where `complete` pads a request (its first frame not wholly given), the request starts that far in.
    lead = np.array([synth._plan(m)[0] for m in mask])
    for b in range(B):
        pos[b, lead[b]:lead[b] + T] = np.where(mask[b, ..., None], positions[b], 0.0)
        msk[b, lead[b]:lead[b] + T] = mask[b]
    series, base, model_mask = synth.representation.encode(pos, msk)
    rep = lambda a: np.repeat(a, K, axis=0)  # window-major: row b*K + k is sample k of window b
    gen = torch.Generator(device="cpu").manual_seed(int(seed))
    noise = torch.randn((K, synth.model.cfg.latent_channels, W // 8), generator=gen).repeat(B, 1, 1)

    def labels(x) -> torch.Tensor:
        v = np.full(B, -1 if x is None else x, np.int64) if np.ndim(x) == 0 else np.asarray(x, np.int64)
        return torch.from_numpy(np.repeat(v, K)).to(synth.device)

    act, sty = labels(action), labels(style)
    args = [torch.from_numpy(rep(series)), torch.from_numpy(rep(model_mask)), act, sty, noise, temperature,
            torch.from_numpy(rep(base))]
    # Windows with nothing given draw z from the latent bank, as `complete` does (the same draw: the bank's
    # indices come from the generator's state after the noise).
    after_noise = gen.get_state()
    priors = [synth._bank_prior(msk[b], K, int(act[b * K]), int(sty[b * K]),
                                torch.Generator().set_state(after_noise)) for b in range(B)]
    banked = np.array([p is not None for p in priors])
    with torch.no_grad():
        out = np.empty((B * K,) + tuple(series.shape[1:]), np.float32)
        for use_bank in (False, True):
            rows = np.flatnonzero(np.repeat(banked == use_bank, K))
            if not len(rows):
                continue
            drawn = [p for p in priors if p is not None]
            prior = tuple(torch.cat(parts) for parts in zip(*drawn)) if use_bank else None
            out[rows] = synth._sample(*[a[rows] if torch.is_tensor(a) else a for a in args], prior)
    full = synth.representation.decode(out, rep(pos), rep(msk)).reshape(B, K, W, J, 3)
    decoded = np.stack([full[b, :, lead[b]:lead[b] + T] for b in range(B)])
    return np.where(mask[:, None, ..., None], positions[:, None], decoded).astype(np.float32)


def _label_index(names: Sequence[str], value: str | None) -> int:
    return names.index(value) if value in names else -1


def _rotation_y(angle: np.ndarray) -> np.ndarray:
    """(..., 3, 3) rotations about +Y by ``angle`` radians (column-vector convention)."""
    c, s = np.cos(angle), np.sin(angle)
    z, o = np.zeros_like(angle), np.ones_like(angle)
    return np.stack([np.stack([c, z, s], -1), np.stack([z, o, z], -1), np.stack([-s, z, c], -1)], -2)


# ============================================================================================ cmu-predict
#: Actions of the published CMU protocol with test files here: every figure of these is like for like.
CMU_COMPARABLE_ACTIONS = ("walking", "running", "soccer", "basketball", "jumping")
#: Reported separately: washwindow has test but no training files here; walking_extra is not in the protocol.
CMU_SEPARATE_ACTIONS = ("washwindow", "walking_extra")
#: The two actions of the published 8 whose test files the shared data lacks.
CMU_ABSENT_ACTIONS = ("basketball_signal", "directing_traffic")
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
    # Row vectors, as the loaders: rel[j] = local[j] @ R. Procrustes: R = U V^T from the SVD of rest^T @ observed.
    h = np.einsum("ki,...kj->...ij", rest, rel[..., [2, 8], :])
    u, _, vt = np.linalg.svd(h)
    d = np.sign(np.linalg.det(u @ vt))
    u[..., :, 2] *= d[..., None]
    R = u @ vt
    local = np.einsum("...jk,...lk->...jl", rel, R)  # rel @ R^T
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


def _cmu_test_files(data_root, actions: Sequence[str]) -> dict[str, list[Path]]:
    test = dataset_dir("cmu_mocap", data_root) / "test"
    files = {a: sorted((test / a).glob("*.txt"), key=lambda p: (len(p.stem), p.stem)) for a in actions}
    if not any(files.values()):
        raise EvaluationError(f"no CMU-Mocap test files under {test}")
    return files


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
    _expect(synth, CMU_SKELETON.joint_names, CMU_PROTOCOL_FPS, "cmu-predict")
    if synth.window < CMU_INPUT_FRAMES + CMU_OUTPUT_FRAMES:
        raise EvaluationError(f"the model's window of {synth.window} frames is shorter than the protocol's 35")
    actions = CMU_COMPARABLE_ACTIONS + CMU_SEPARATE_ACTIONS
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
            chosen = []
            for fi, s in enumerate(seqs[action]):
                starts = sliding_starts(s.num_frames, L) if variant == "sliding" else ltd_starts(s.num_frames, n_in)
                chosen += [(fi, int(st)) for st in starts]
            if not chosen:
                continue
            chosen = [chosen[i] for i in even_subsample(len(chosen), max_windows)]
            counts[action] = len(chosen)
            for fi, s in enumerate(seqs[action]):
                st = [c[1] for c in chosen if c[0] == fi]
                if st:
                    every = variant == "sliding" and st == list(range(st[0], st[-1] + 1))
                    listed = f"every window, starts {st[0]}..{st[-1]}" if every else "starts " + ",".join(map(str, st))
                    windows_text.append(f"{variant}: {action}/{s.path.name} ({s.num_frames} frames at 60 fps): "
                                        f"{len(st)} windows of 35 frames, {listed}")
            prot = np.stack([seqs[action][fi].protocol[st:st + L] for fi, st in chosen])
            glob = np.stack([seqs[action][fi].global_m[st:st + L] for fi, st in chosen])
            per_action[action] = _cmu_predict_errors(synth, prot, glob, mask, samples, seed, batch, methods,
                                                     progress, f"cmu-predict {variant} {action}")
        data[variant] = _cmu_predict_summary(per_action, counts, methods)
        for unit in ("mm", "loader"):
            tables.append(_cmu_predict_table(data[variant], variant, unit, methods))
        avg = data[variant]["average"]
        curves[variant] = {"x_frames": list(range(1, CMU_OUTPUT_FRAMES + 1)),
                           "x_ms_real": [round(1000 * (f + 1) / CMU_PROTOCOL_FPS, 1) for f in range(CMU_OUTPUT_FRAMES)],
                           "x_ms_published": [40 * (f + 1) for f in range(CMU_OUTPUT_FRAMES)],
                           "mm": {m: avg[m]["per_frame_mm"] for m in methods}}
    notes = [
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
        f"Partial data: the shared copy lacks the test files of {' and '.join(CMU_ABSENT_ACTIONS)}, so the "
        f"average is over {len(CMU_COMPARABLE_ACTIONS)} actions ({', '.join(CMU_COMPARABLE_ACTIONS)}) and is NOT "
        "comparable with published 8-action (MSR-GCN) or 7-action (PGBIG) averages; per-action rows are like for "
        "like. washwindow has no training files here (the model never saw it); walking_extra is not part of the "
        "published protocol. Both are listed separately.",
        "Windows: 'sliding' = every 35-frame window of each test file (MSR-GCN / PGBIG); 'ltd' = 8 windows per file "
        "from RandomState(1234567890), fresh per file (LTD)."
        + (f" Capped at {max_windows} windows per action (evenly spaced)." if max_windows else ""),
    ]
    if float(synth.record.get("step") or 0) == 0:
        notes.append("This checkpoint is untrained (step 0).")
    return EvalResult("cmu-predict", "CMU-Mocap deterministic prediction (Mao et al. / MSR-GCN / PGBIG protocol)",
                      _checkpoint_name(synth), {"samples": samples, "seed": seed, "max_windows": max_windows,
                                                 "variants": list(variants), "fps": CMU_PROTOCOL_FPS},
                      windows_text, notes, tables, data, time.time() - t0, curves)


def _cmu_predict_errors(synth, prot, glob, mask, samples, seed, batch, methods, progress, desc) -> dict[str, np.ndarray]:
    """(N, 25) per-window, per-output-frame MPJPE in loader units for every method."""
    n_in = CMU_INPUT_FRAMES
    target = prot[:, n_in:]
    out: dict[str, list[np.ndarray]] = {m: [] for m in methods}
    for i in _progress(range(0, len(prot), batch), desc, progress, total=-(-len(prot) // batch)):
        p, g, tgt = prot[i:i + batch], glob[i:i + batch], target[i:i + batch]
        score = lambda f: np.linalg.norm(copy_ignored_joints_cmu(f, tgt) - tgt, axis=-1).mean(axis=-1)
        out[methods[0]].append(score(baselines.zero_velocity(p, mask)[:, n_in:]))
        out[methods[1]].append(score(baselines.constant_velocity(p, mask)[:, n_in:]))
        samples_m = synthesize_batch(synth, g, mask, samples=samples, seed=seed)  # (b, K, 35, 38, 3) metres
        futures = remove_root_cmu(samples_m[:, :, n_in:])  # loader units
        out[methods[2]].append(score(futures[:, 0]))
        out[methods[3]].append(score(futures.mean(axis=1)))
    return {k: np.concatenate(v) for k, v in out.items()}


def _cmu_predict_summary(per_action, counts, methods) -> dict[str, Any]:
    def entry(curve_loader: np.ndarray) -> dict[str, Any]:
        idx = list(CMU_SCORED_FRAMES)
        return {"per_frame_loader": curve_loader, "per_frame_mm": curve_loader * CMU_MM_PER_LOADER_UNIT,
                "scored_loader": curve_loader[idx], "scored_mm": curve_loader[idx] * CMU_MM_PER_LOADER_UNIT,
                "mean_loader": float(curve_loader.mean()), "mean_mm": float(curve_loader.mean() * CMU_MM_PER_LOADER_UNIT)}

    summary: dict[str, Any] = {"actions": {}, "windows": counts}
    for action, errs in per_action.items():
        summary["actions"][action] = {m: entry(errs[m].mean(axis=0)) for m in methods}
    comparable = [a for a in CMU_COMPARABLE_ACTIONS if a in per_action]
    summary["average_actions"] = comparable
    summary["average"] = {m: entry(np.mean([per_action[a][m].mean(axis=0) for a in comparable], axis=0))
                          for m in methods}
    return summary


def _cmu_predict_table(summary, variant, unit, methods) -> Table:
    key = "scored_mm" if unit == "mm" else "scored_loader"
    mean_key = "mean_mm" if unit == "mm" else "mean_loader"
    cols = ["action", "method"] + [f"{ms}/{1000 * (f + 1) / CMU_PROTOCOL_FPS:.0f}ms"
                                   for ms, f in zip(CMU_PUBLISHED_MS, CMU_SCORED_FRAMES)] + ["mean 1-25"]
    rows = []
    groups = [(a, summary["actions"][a]) for a in CMU_COMPARABLE_ACTIONS if a in summary["actions"]]
    groups.append((f"AVERAGE ({len(summary['average_actions'])} actions)", summary["average"]))
    groups += [(f"{a} (separate)", summary["actions"][a]) for a in CMU_SEPARATE_ACTIONS if a in summary["actions"]]
    for label, res in groups:
        for m in methods:
            rows.append([label, m] + [float(v) for v in res[m][key]] + [res[m][mean_key]])
    n = sum(summary["windows"].values())
    title = (f"cmu-predict [{variant}] MPJPE in {'mm (metres x 1000)' if unit == 'mm' else 'loader units (x70 CMU units, the papers mm)'}"
             f" over 38 joints; columns = published label / real time at 60 fps; {n} windows")
    return Table(title, cols, rows, digits=1)


# ============================================================================================ cmu-stochastic
STOCHASTIC_HISTORY, STOCHASTIC_FUTURE = 16, 48  # frames at 60 fps: 0.27 s given, 0.8 s predicted (one window)


def _root_relative_used(positions: np.ndarray) -> np.ndarray:
    """(..., 38, 3) -> (..., 25, 3): joints relative to the root, the 25 joints the CMU protocol predicts."""
    return (positions - positions[..., :1, :])[..., list(CMU_USED_JOINTS), :]


def _windows_of(clips: Sequence[Motion], length: int, stride: int) -> list[tuple[int, int]]:
    return [(ci, s) for ci, c in enumerate(clips) for s in range(0, c.num_frames - length + 1, stride)]


def _nearest_by_history(test_hist: np.ndarray, pool_hist: np.ndarray, k: int, chunk: int = 64) -> np.ndarray:
    """(B, k) indices of the k pool histories nearest (L2 over every number) to each test history."""
    from scipy.spatial.distance import cdist

    a, b = test_hist.reshape(len(test_hist), -1), pool_hist.reshape(len(pool_hist), -1)
    k = min(k, len(b))
    out = []
    for i in range(0, len(a), chunk):
        d = cdist(a[i:i + chunk], b, "sqeuclidean")
        idx = np.argpartition(d, k - 1, axis=1)[:, :k]
        order = np.take_along_axis(d, idx, axis=1).argsort(axis=1)
        out.append(np.take_along_axis(idx, order, axis=1))
    return np.concatenate(out)


def cmu_stochastic(checkpoint=None, data_root=None, max_windows: int | None = None, samples: int = 50, seed: int = 0,
                   history: int = STOCHASTIC_HISTORY, future: int = STOCHASTIC_FUTURE, threshold: float = 0.5,
                   pool_stride: int = 4, batch: int = 8, progress: bool = True) -> EvalResult:
    """DLow-style stochastic prediction on CMU-Mocap: K samples of the future per test window; APD, ADE, FDE,
    MMADE, MMFDE (definitions in `motionsynth.metrics`) on root-relative positions in metres.

    Test windows start every ``history`` frames of each test clip (DLow's step); the multimodal ground truth of a
    window holds the futures of the test windows whose last given pose lies within ``threshold`` metres (DLow's
    rule). Baselines: zero- and constant-velocity (one sample each, so APD = 0) and the futures of the K training
    windows whose histories are nearest (a stochastic baseline with real motion in every sample).
    ``max_windows`` caps the windows per action (evenly spaced).
    """
    t0 = time.time()
    synth = load_synthesizer(checkpoint, "cmu")
    _expect(synth, CMU_SKELETON.joint_names, CMU_PROTOCOL_FPS, "cmu-stochastic")
    L = history + future
    if L > synth.window:
        raise EvaluationError(f"history {history} + future {future} frames exceed the model's window of {synth.window}")
    test = _clips("cmu", "test", data_root, fps=CMU_PROTOCOL_FPS)
    groups = [g for g in CMU_COMPARABLE_ACTIONS + CMU_SEPARATE_ACTIONS if any(_group(c) == g for c in test)]
    chosen, win_group, windows_text = [], [], []
    for g in groups:
        ids = [i for i, c in enumerate(test) if _group(c) == g]
        wins = [(ids[ci], s) for ci, s in _windows_of([test[i] for i in ids], L, history)]
        wins = [wins[i] for i in even_subsample(len(wins), max_windows)]
        chosen += wins
        win_group += [g] * len(wins)
        for ci in sorted({c for c, _ in wins}):
            st = [s for c, s in wins if c == ci]
            windows_text.append(f"{g}/{Path(test[ci].source).name} ({test[ci].num_frames} frames at 60 fps): "
                                f"{len(st)} windows of {L} frames, starts {','.join(map(str, st))}")
    glob = np.stack([test[ci].positions[s:s + L] for ci, s in chosen])
    rr = _root_relative_used(glob)  # (N, L, 25, 3)
    last, truth = rr[:, history - 1], rr[:, history:]
    similar = metrics.similar_histories(last, last, threshold)  # the test windows themselves form the pool (DLow)
    train = _clips("cmu", "train", data_root, fps=CMU_PROTOCOL_FPS)
    pool = np.stack([_root_relative_used(train[ci].positions[s:s + L]) for ci, s in _windows_of(train, L, pool_stride)])
    nn_idx = _nearest_by_history(rr[:, :history], pool[:, :history], samples)
    mask = np.zeros((L, 38), bool)
    mask[:history] = True
    methods = ["zero-velocity", "constant-velocity", f"nearest-neighbour ({samples} training futures)",
               f"model ({samples} samples)"]
    names = ("APD", "ADE", "FDE", "MMADE", "MMFDE")
    scores = {m: np.zeros((len(chosen), len(names))) for m in methods}

    def score(s: np.ndarray, i: int) -> list[float]:
        multi = truth[similar[i]]
        return [metrics.apd(s), metrics.ade(s, truth[i]), metrics.fde(s, truth[i]), metrics.mmade(s, multi),
                metrics.mmfde(s, multi)]

    cv = baselines.constant_velocity(rr, mask[:, :rr.shape[2]])[:, history:]  # first `history` frames given
    for i0 in _progress(range(0, len(chosen), batch), "cmu-stochastic", progress, total=-(-len(chosen) // batch)):
        out = synthesize_batch(synth, glob[i0:i0 + batch], mask, samples=samples, seed=seed)
        model_future = _root_relative_used(out[:, :, history:])
        for b in range(len(out)):
            i = i0 + b
            scores[methods[0]][i] = score(np.repeat(last[i][None, None], future, axis=1), i)
            scores[methods[1]][i] = score(cv[i][None], i)
            scores[methods[2]][i] = score(pool[nn_idx[i], history:], i)
            scores[methods[3]][i] = score(model_future[b], i)
    win_group = np.array(win_group)
    data: dict[str, Any] = {"metrics": list(names), "units": "metres", "groups": {}, "windows": {}}
    rows = []
    for g in groups:
        sel = win_group == g
        data["windows"][g] = int(sel.sum())
        data["groups"][g] = {m: dict(zip(names, scores[m][sel].mean(axis=0))) for m in methods}
    comparable = [g for g in CMU_COMPARABLE_ACTIONS if g in groups]
    data["average_actions"] = comparable
    data["average"] = {m: dict(zip(names, np.mean([scores[m][win_group == g].mean(axis=0) for g in comparable], axis=0)))
                       for m in methods}
    sizes = np.array([len(s) for s in similar])
    data["multimodal_set_size"] = {"mean": float(sizes.mean()), "min": int(sizes.min()), "max": int(sizes.max())}
    for label, res in [(f"AVERAGE ({len(comparable)} actions)", data["average"])] + \
            [(g if g in comparable else f"{g} (separate)", data["groups"][g]) for g in groups]:
        for m in methods:
            rows.append([label, m] + [float(res[m][n]) for n in names])
    table = Table(f"cmu-stochastic: K={samples}, {history} given / {future} predicted frames at 60 fps, metres "
                  f"(APD higher = more diverse; the rest lower = better); {len(chosen)} windows",
                  ["action", "method", *names], rows, digits=3)
    notes = [
        f"DLow-style protocol adapted to CMU-Mocap at 60 fps (DLow itself has no CMU benchmark, so no published "
        f"figure is comparable): {history} given frames ({history / 60:.2f} s), {future} predicted ({future / 60:.2f} s), "
        f"windows every {history} frames of each test clip.",
        "Poses: the 25 joints of the Mao et al. protocol relative to the root joint, global heading kept (as DLow "
        "keeps it); ADE/FDE are best-of-K flattened-pose L2 distances (not MPJPE).",
        f"Multimodal ground truth: futures of the test windows whose last given pose is within {threshold} m "
        f"(DLow's threshold; our poses have 25 joints against DLow's 16, so sets are smaller): mean "
        f"{sizes.mean():.1f} futures per window (min {sizes.min()}, max {sizes.max()}), the window itself included.",
        f"Nearest-neighbour baseline: the futures of the {samples} training windows (every {pool_stride} frames, "
        f"{len(pool)} windows) whose histories are nearest in the same root-relative coordinates.",
        "The model is fed the global positions of the given frames; its samples are scored after the same "
        "root-relative conversion as the ground truth.",
        f"Partial data: no test files for {' and '.join(CMU_ABSENT_ACTIONS)}; the average is over "
        f"{', '.join(comparable)}. washwindow (no training data here) and walking_extra are listed separately.",
    ]
    if max_windows:
        notes.append(f"Capped at {max_windows} windows per action (evenly spaced).")
    curves = {"methods": methods, "APD": [data["average"][m]["APD"] for m in methods],
              "ADE": [data["average"][m]["ADE"] for m in methods]}
    return EvalResult("cmu-stochastic", "CMU-Mocap stochastic prediction (DLow-style, K samples)",
                      _checkpoint_name(synth), {"samples": samples, "seed": seed, "history": history,
                                                 "future": future, "threshold": threshold, "max_windows": max_windows},
                      windows_text, notes, [table], data, time.time() - t0, curves)


# ============================================================================================ bandai-inbetween
BANDAI_FPS = 30.0
LAFAN_CONTEXT, LAFAN_GAPS = 10, (5, 15, 30)
#: LaFAN1's published baselines (Harvey et al. 2020, Table 1, L2P at gaps 5 / 15 / 30), on LaFAN1, not Bandai.
LAFAN_PUBLISHED_L2P = {"zero-velocity": (1.52, 3.69, 6.60), "interpolation": (0.37, 1.25, 2.32)}


def _bandai_joint_names(data_root) -> list[str]:
    """Joint names of the Bandai-Namco skeleton, read from one file (a quick check before loading every clip)."""
    from motionsynth.formats.bvh import read_bvh

    files = sorted((dataset_dir("bandai_namco_2", data_root) / "data").glob("*.bvh"))
    if not files:
        raise EvaluationError(f"no Bandai-Namco BVH files under {dataset_dir('bandai_namco_2', data_root) / 'data'}")
    return list(read_bvh(files[0]).skeleton.joint_names)


def _hip_joints(skeleton) -> tuple[int, int]:
    """(left, right) hip: the first joint of each leg part that sits away from its parent (not a duplicate)."""
    lengths = skeleton.rest_bone_lengths
    pick = lambda part: next(j for j in skeleton.part(part) if lengths[j] > 1e-6)
    return pick("left_leg"), pick("right_leg")


def _canonicalize(windows: np.ndarray, root: int, hips: tuple[int, int], frame: int,
                  reference: np.ndarray | None = None) -> np.ndarray:
    """LaFAN1's framing of a window: rotated about +Y so that the hips at ``frame`` (its last context frame)
    face a fixed way (left hip along +X of the right one), then shifted so the root's mean X/Z is 0.

    The rotation and shift are computed on ``reference`` (default: the windows themselves) and applied to
    ``windows``, so a prediction is framed exactly like its ground truth: a rigid motion of both, under which the
    shift cancels in every error. (..., T, J, 3) -> same.
    """
    ref = windows if reference is None else reference
    v = ref[..., frame, hips[0], :] - ref[..., frame, hips[1], :]
    R = _rotation_y(np.arctan2(v[..., 2], v[..., 0]))  # maps v's horizontal part onto +X
    centre = np.einsum("...tk,...lk->...tl", ref[..., :, root, :], R).mean(axis=-2)
    centre[..., 1] = 0.0
    return (np.einsum("...tjk,...lk->...tjl", windows, R) - centre[..., None, None, :]).astype(np.float32)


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
    _expect(synth, _bandai_joint_names(data_root), BANDAI_FPS, "bandai-inbetween")
    test = _clips("bandai", "test", data_root, fps=BANDAI_FPS)
    train = _clips("bandai", "train", data_root, fps=BANDAI_FPS)
    from motionsynth.datasets import trajectory_joint

    root, hips = trajectory_joint(train), _hip_joints(test[0].skeleton)
    L = context + max(gaps) + 1
    if L > synth.window:
        raise EvaluationError(f"context {context} + gap {max(gaps)} + 1 frames exceed the model's window of {synth.window}")
    chosen = _windows_of(test, L, stride)
    chosen = [chosen[i] for i in even_subsample(len(chosen), max_windows)]
    windows_text = []
    for ci in sorted({c for c, _ in chosen}):
        st = [s for c, s in chosen if c == ci]
        windows_text.append(f"{Path(test[ci].source).name} ({test[ci].num_frames} frames): {len(st)} windows of {L} "
                            f"frames, starts {','.join(map(str, st))}")
    glob = np.stack([test[ci].positions[s:s + L] for ci, s in chosen])
    frame = context - 1
    stats_windows = _canonicalize(np.stack([train[ci].positions[s:s + L] for ci, s in _windows_of(train, L, stride)]),
                                  root, hips, frame)
    mean, std = metrics.global_position_stats(stats_windows)
    keep = np.flatnonzero((std > 1e-8).all(axis=1))  # joints that never move in training have no scale
    act_names, sty_names = synth.labels.get("action", []), synth.labels.get("style", [])
    act = np.array([_label_index(act_names, test[ci].labels.get("action")) for ci, _ in chosen])
    sty = np.array([_label_index(sty_names, test[ci].labels.get("style")) for ci, _ in chosen])
    methods = ["zero-velocity", "interpolation", f"model (sample 1, seed {seed})", f"model (mean of {samples})",
               f"model (sample 1, true action+style labels)"]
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
        for i in _progress(range(0, len(x), batch), f"bandai-inbetween gap {g}", progress, total=-(-len(x) // batch)):
            out = synthesize_batch(synth, x[i:i + batch], mask, samples=samples, seed=seed)
            first.append(out[:, 0])
            mean_k.append(out.mean(axis=1))
            labelled.append(synthesize_batch(synth, x[i:i + batch], mask, samples=1, seed=seed,
                                             action=act[i:i + batch], style=sty[i:i + batch])[:, 0])
        preds[methods[2]], preds[methods[3]], preds[methods[4]] = (np.concatenate(first), np.concatenate(mean_k),
                                                                    np.concatenate(labelled))
        truth = _canonicalize(x, root, hips, frame)[:, context:context + g]
        for m, p in preds.items():
            pc = _canonicalize(p, root, hips, frame, reference=x)[:, context:context + g]
            per_gap[m]["L2P"].append(metrics.l2p(pc[:, :, keep], truth[:, :, keep], mean[keep], std[keep]))
            per_gap[m]["NPSS"].append(metrics.npss(pc, truth))
            per_gap[m]["MPJPE_mm"].append(1000 * metrics.mpjpe(p[:, context:context + g], x[:, context:context + g]))
    data["methods"] = per_gap
    cols = ["method"] + [f"L2P@{g}" for g in gaps] + [f"NPSS@{g}" for g in gaps] + [f"MPJPE mm@{g}" for g in gaps]
    rows = [[m] + per_gap[m]["L2P"] + per_gap[m]["NPSS"] + per_gap[m]["MPJPE_mm"] for m in methods]
    tables = [Table(f"bandai-inbetween: {len(chosen)} windows from {len({c for c, _ in chosen})} test clips at 30 fps, "
                    f"{context} context frames, gap g, 1 target frame; scored on the gap frames (lower = better)",
                    cols, rows, digits=3)]
    pub = [[f"LaFAN1 published {k} (LaFAN1 data, NOT this benchmark)"] + list(v) for k, v in LAFAN_PUBLISHED_L2P.items()]
    tables.append(Table("Context only, not like for like: LaFAN1's own baselines on the LaFAN1 dataset (L2P)",
                        ["method"] + [f"L2P@{g}" for g in LAFAN_GAPS], pub, digits=2))
    notes = [
        "LaFAN1-style protocol on Bandai-Namco-Research-Motiondataset-2 (a 560-clip subset; test = clip ids 007-008 "
        "of every content/style pair, train = 001-006) at its native 30 fps: different data, skeleton (21 joints) and "
        "clip lengths from LaFAN1, so only the same-run baselines are comparable. The LaFAN1 figures are context.",
        f"L2P: positions framed as LaFAN1 does (rotated to face a fixed way at the last context frame, root mean X/Z "
        f"at 0), normalised by the per-coordinate mean/std of {len(stats_windows)} training windows framed alike; "
        f"{data['num_joints'] - len(keep)} joints with zero std dropped ({len(keep)} kept).",
        "NPSS here is computed on joint positions of the gap frames (LaFAN1 computes it on global quaternions), so "
        "it is NOT comparable with published NPSS values.",
        "MPJPE: mm on the missing (gap) frames, global positions.",
        "The model sees only the context + gap + target frames of each gap length, as the protocol intends.",
    ]
    if max_windows:
        notes.append(f"Capped at {max_windows} windows (evenly spaced).")
    curves = {"gaps": list(gaps), "L2P": {m: per_gap[m]["L2P"] for m in methods},
              "MPJPE_mm": {m: per_gap[m]["MPJPE_mm"] for m in methods}}
    return EvalResult("bandai-inbetween", "Bandai-Namco in-betweening (LaFAN1-style)", _checkpoint_name(synth),
                      {"samples": samples, "seed": seed, "gaps": list(gaps), "context": context, "stride": stride,
                       "max_windows": max_windows, "fps": BANDAI_FPS},
                      windows_text, notes, tables, data, time.time() - t0, curves)


# ============================================================================================ completion
COMPLETION_PARTS = ("left_arm", "right_arm", "left_leg", "right_leg", "upper_body", "lower_body")
COMPLETION_RATIOS = (0.3, 0.5, 0.7)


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


def _rotated_pool(windows: np.ndarray, root: int, headings: int = 4) -> np.ndarray:
    """Training windows at ``headings`` evenly spaced rotations about +Y through each window's first root."""
    from motionsynth.datasets import rotate_about_y

    return np.stack([rotate_about_y(w, 2 * np.pi * h / headings, root) for h in range(headings) for w in windows])


def nearest_neighbour_shifted(x: np.ndarray, mask: np.ndarray, pool: np.ndarray, chunk: int = 256) -> np.ndarray:
    """Nearest-neighbour completion that also slides the candidate on the ground.

    For each motion, ``argmin over n, t`` of ``sum over given (t, j) of || x - (w_n + s) ||^2`` with
    ``s = (s_x, 0, s_z)`` a horizontal shift (closed form: the mean horizontal offset over the given entries),
    then the missing entries come from ``w_n + s``. Global positions need this: a test clip and a training clip
    rarely stand on the same spot.

    Args:
        x: (B, T, J, 3); mask: (B, T, J) bool, True = given; pool: (N, T, J, 3).
    Returns:
        (B, T, J, 3), given entries of ``x`` kept.
    """
    x = np.asarray(x, np.float64)
    B, T, J, _ = x.shape
    m = np.asarray(mask, bool).reshape(B, T * J).astype(np.float64)
    xg = np.where(mask[..., None], x, 0.0).reshape(B, T * J, 3)
    n_given = np.maximum(m.sum(axis=1), 1.0)
    sx = xg.sum(axis=1)  # (B, 3): sums of the given coordinates
    best_d, best_i, best_s = np.full(B, np.inf), np.zeros(B, np.int64), np.zeros((B, 3))
    for i0 in range(0, len(pool), chunk):
        w = pool[i0:i0 + chunk].reshape(-1, T * J, 3).astype(np.float64)  # (n, TJ, 3)
        d = (w ** 2).sum(-1) @ m.T - 2 * np.einsum("njc,bjc->nb", w, xg)  # sum_m ||w||^2 - 2 x.w  (+ const)
        sw = np.einsum("njc,bj->nbc", w, m)  # (n, B, 3) sums of w over given entries
        shift = (sx[None] - sw) / n_given[None, :, None]
        shift[..., 1] = 0.0
        d -= n_given[None] * (shift ** 2).sum(-1)  # the optimal shift lowers the distance by N ||s||^2
        k = d.argmin(axis=0)
        dk = d[k, np.arange(B)]
        better = dk < best_d
        best_d[better], best_i[better] = dk[better], i0 + k[better]
        best_s[better] = shift[k[better], np.flatnonzero(better)]
    fill = pool[best_i].astype(np.float64) + best_s[:, None, None, :]
    return np.where(mask[..., None], x, fill).astype(np.float32)


def completion(checkpoint=None, data_root=None, max_windows: int | None = None, samples: int = 5, seed: int = 0,
               datasets: Sequence[str] = ("cmu", "bandai"), ratios: Sequence[float] = COMPLETION_RATIOS,
               batch: int = 32, progress: bool = True) -> EvalResult:
    """Spatial completion and spatio-temporal recovery: MPJPE (mm) on the missing entries only.

    Masks: each body part missing over the middle half of a window, and random masks with 30 / 50 / 70 % of the
    entries missing. Test windows: one model window every half window of each test clip. Methods: linear
    interpolation in time, nearest neighbour over training windows (4 headings, shifted on the ground), the model
    (first sample, mean of ``samples``). With ``checkpoint`` only its dataset is run; without, the shipped CMU
    model and the shipped Bandai-Namco model (when present). ``max_windows`` caps windows per dataset.
    """
    t0 = time.time()
    jobs = []
    if checkpoint is not None:
        synth = load_synthesizer(checkpoint, "cmu")
        jobs.append(("cmu" if list(synth.skeleton.joint_names) == list(CMU_SKELETON.joint_names) else "bandai", synth))
    else:
        for name in datasets:
            try:
                jobs.append((name, load_synthesizer(None, name)))
            except EvaluationError as e:
                jobs.append((name, e))
    tables, data, windows_text, notes, names = [], {}, [], [], []
    for name, synth in jobs:
        if isinstance(synth, Exception):
            notes.append(f"{name}: skipped ({synth})")
            continue
        names.append(f"{name}: {_checkpoint_name(synth)}")
        test = _clips(name, "test", data_root, fps=synth.fps)
        train = _clips(name, "train", data_root, fps=synth.fps)
        if list(test[0].skeleton.joint_names) != list(synth.skeleton.joint_names):
            raise EvaluationError(f"the {name} test clips are not on the checkpoint's skeleton {synth.skeleton.name!r}")
        from motionsynth.datasets import trajectory_joint

        W = synth.window
        chosen = _windows_of(test, W, W // 2)
        chosen = [chosen[i] for i in even_subsample(len(chosen), max_windows)]
        for ci in sorted({c for c, _ in chosen}):
            st = [s for c, s in chosen if c == ci]
            windows_text.append(f"{name}: {_group(test[ci])}/{Path(test[ci].source).name} ({test[ci].num_frames} "
                                f"frames at {synth.fps:g} fps): {len(st)} windows of {W}, starts {','.join(map(str, st))}")
        x = np.stack([test[ci].positions[s:s + W] for ci, s in chosen])
        pool_src = np.stack([train[ci].positions[s:s + W] for ci, s in _windows_of(train, W, W // 2)])
        pool = _rotated_pool(pool_src, trajectory_joint(train))
        masks = _completion_masks(synth.skeleton, W, len(x), seed, ratios)
        methods = ["interpolation", "nearest-neighbour", f"model (sample 1, seed {seed})", f"model (mean of {samples})"]
        res: dict[str, dict[str, float]] = {}
        for mname, mk in _progress(masks.items(), f"completion {name}", progress, total=len(masks)):
            preds = {methods[0]: baselines.linear_interpolation(x, mk),
                     methods[1]: np.concatenate([nearest_neighbour_shifted(x[i:i + 64], mk[i:i + 64], pool)
                                                 for i in range(0, len(x), 64)])}
            first, mean_k = [], []
            for i in range(0, len(x), batch):
                out = synthesize_batch(synth, x[i:i + batch], mk[i:i + batch], samples=samples, seed=seed)
                first.append(out[:, 0])
                mean_k.append(out.mean(axis=1))
            preds[methods[2]], preds[methods[3]] = np.concatenate(first), np.concatenate(mean_k)
            res[mname] = {m: 1000 * metrics.missing_mpjpe(p, x, mk) for m, p in preds.items()}
        data[name] = {"windows": len(x), "pool_windows": len(pool), "masks": res}
        rows = [[k] + [v[m] for m in methods] for k, v in res.items()]
        rows.append(["MEAN over masks"] + [float(np.mean([v[m] for v in res.values()])) for m in methods])
        tables.append(Table(f"completion [{name}]: MPJPE in mm on the missing entries only (lower = better); "
                            f"{len(x)} windows of {W} frames at {synth.fps:g} fps", ["mask"] + methods, rows, digits=1))
        notes.append(f"{name}: nearest-neighbour pool = {len(pool_src)} training windows (every {W // 2} frames) "
                     "at 4 headings, each shifted on the ground to fit the given entries.")
    if not data:
        raise EvaluationError("completion: no checkpoint to evaluate (" + "; ".join(notes) + ")")
    notes += ["Random masks are drawn per window from numpy default_rng([seed, window index, ratio x 1000]); "
              "body-part masks remove the part over the middle half of every window.",
              "Positions are global (trajectory included); where a mask removes the root, the model and the "
              "baselines must place the whole body.",
              "CMU: test files of basketball_signal and directing_traffic are absent from the shared data; "
              "washwindow has no training files (partial data)."]
    if max_windows:
        notes.append(f"Capped at {max_windows} windows per dataset (evenly spaced).")
    return EvalResult("completion", "Spatial completion and spatio-temporal recovery", "; ".join(names),
                      {"samples": samples, "seed": seed, "ratios": list(ratios), "max_windows": max_windows},
                      windows_text, notes, tables, data, time.time() - t0)


# ============================================================================================ action-generation
RECOGNIZER_DIR = Path(__file__).resolve().parent / "checkpoints" / "recognizer_bandai"
RECOGNIZER_KIND = "motionsynth-recognizer"
RETRAIN_COMMAND = ("motionsynth evaluate --protocol action-generation --train-recognizer "
                   "src/motionsynth/checkpoints/recognizer_bandai")


class Recognizer(nn.Module):
    """Action and style recogniser for the ACTOR protocol: the library's `ActionClassifier` backbone (spectrally
    normalised residual 1D convolutions, pooled over time) over a window of normalised features, with an action
    head and a style head. ``embed`` gives the pooled features used for FID, diversity and multimodality.

    Input: (B, 3J, T) series from `LoadedRecognizer.series`; output: action logits (B, A) and style logits
    (B, S) (None without styles).
    """

    def __init__(self, num_joints: int, window: int, num_actions: int, num_styles: int, width: int = 32):
        super().__init__()
        cfg = ModelConfig(window=window, num_joints=num_joints, disc_width=width)
        self.backbone = ActionClassifier(cfg, num_actions)
        self.style_head = sn_linear(2 * width, num_styles) if num_styles else None

    def embed(self, series: torch.Tensor) -> torch.Tensor:
        """(B, 3J, T) -> (B, 2 * width) pooled features."""
        return self.backbone.embed(series)

    def forward(self, series: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor | None]:
        f = self.embed(series)
        return self.backbone.head(f), (self.style_head(f) if self.style_head is not None else None)


@dataclass
class LoadedRecognizer:
    """A trained recogniser with its input normalisation and label names."""

    net: Any
    normalizer: Any  # motionsynth.datasets.Normalizer
    root: int
    actions: list[str]
    styles: list[str]
    window: int
    fps: float
    record: dict

    def series(self, positions: np.ndarray) -> np.ndarray:
        """(N, T, J, 3) metres -> (N, 3J, T): joints relative to the root, the root's path relative to its
        first frame's ground point, normalised (the model's own representation, fitted on training windows)."""
        from motionsynth.datasets import to_features

        f = self.normalizer.normalize(to_features(positions, self.root, 0))
        N, T, J, _ = f.shape
        return np.ascontiguousarray(f.reshape(N, T, J * 3).transpose(0, 2, 1))

    def features(self, positions: np.ndarray, batch: int = 256) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """(embeddings (N, F), action logits (N, A), style logits (N, S) or None) of (N, T, J, 3) windows."""
        feats, acts, stys = [], [], []
        self.net.eval()
        with torch.no_grad():
            for i in range(0, len(positions), batch):
                x = torch.from_numpy(self.series(positions[i:i + batch]))
                f = self.net.embed(x)
                feats.append(f.numpy())
                acts.append(self.net.backbone.head(f).numpy())
                if self.net.style_head is not None:
                    stys.append(self.net.style_head(f).numpy())
        return np.concatenate(feats), np.concatenate(acts), (np.concatenate(stys) if stys else None)


def train_recognizer(out_dir: str | Path = RECOGNIZER_DIR, data_root=None, steps: int = 1500, batch: int = 64,
                     lr: float = 1e-3, seed: int = 0, window: int = 64, width: int = 32,
                     progress: bool = True) -> LoadedRecognizer:
    """Train the action/style recogniser on real Bandai-Namco training windows (clip ids 001-006) at 30 fps and
    save it to ``out_dir`` (``model.safetensors`` + ``checkpoint.json``, written atomically).

    Random windows and random headings (rotation about +Y) are drawn from a seeded generator, so the same
    arguments give the same weights on the same machine. Test-window accuracies are stored in the record.
    """
    import torch.nn.functional as F

    from motionsynth import checkpoint as ckpt
    from motionsynth.datasets import Normalizer, WindowDataset, collect_labels

    t0 = time.time()
    train_clips = _clips("bandai", "train", data_root, fps=BANDAI_FPS)
    test_clips = _clips("bandai", "test", data_root, fps=BANDAI_FPS)
    labels = collect_labels(train_clips)
    ds = WindowDataset(train_clips, BANDAI_FPS, window, labels)
    rng = np.random.default_rng(seed)
    torch.manual_seed(seed)
    normalizer = Normalizer.fit(ds.sample(4096, np.random.default_rng(seed + 1), rotate=True)[0], ds.root)
    net = Recognizer(ds.skeleton.num_joints, window, len(labels["action"]), len(labels.get("style", [])), width)
    rec = LoadedRecognizer(net, normalizer, ds.root, labels["action"], labels.get("style", []), window, BANDAI_FPS, {})
    opt = torch.optim.Adam(net.parameters(), lr=lr)
    net.train()
    for step in _progress(range(steps), "train recogniser", progress):
        w, lab = ds.sample(batch, rng, rotate=True)
        logits_a, logits_s = net(torch.from_numpy(rec.series(w)))
        loss = F.cross_entropy(logits_a, torch.from_numpy(lab["action"]))
        if logits_s is not None:
            loss = loss + F.cross_entropy(logits_s, torch.from_numpy(lab["style"]))
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
    test_x, test_a, test_s = _labelled_windows(test_clips, window, window // 2, rec.actions, rec.styles)
    _, la, ls = rec.features(test_x)
    record = {
        "kind": RECOGNIZER_KIND, "data": "bandai", "fps": BANDAI_FPS, "window": window, "width": width,
        "num_joints": ds.skeleton.num_joints, "joint_names": list(ds.skeleton.joint_names), "root": ds.root,
        "actions": rec.actions, "styles": rec.styles, "normalizer": normalizer.to_dict(),
        "train": {"steps": steps, "batch": batch, "lr": lr, "seed": seed, "seconds": round(time.time() - t0, 1),
                  "final_loss": float(loss.detach())},
        "test_windows": len(test_x),
        "test_accuracy": {"action": metrics.recognition_accuracy(la, test_a),
                          "style": metrics.recognition_accuracy(ls, test_s) if ls is not None else None},
        "retrain": RETRAIN_COMMAND, "code_revision": ckpt.code_revision(),
        "license": "trained on Bandai-Namco-Research-Motiondataset-2 (CC BY-NC 4.0): non-commercial use only",
    }
    folder = ckpt.save_checkpoint(out_dir, {f"net.{k}": v for k, v in net.state_dict().items()}, record)
    folder.chmod(0o755)  # the atomic writer's temporary folder is private; a shipped model must be readable
    for f in folder.iterdir():
        f.chmod(0o644)
    rec.record = {"format": ckpt.FORMAT, "version": ckpt.VERSION, **record}
    return rec


def load_recognizer(folder: str | Path = RECOGNIZER_DIR) -> LoadedRecognizer:
    """A recogniser saved by `train_recognizer`."""
    from motionsynth import checkpoint as ckpt
    from motionsynth.datasets import Normalizer

    try:
        record = ckpt.load_record(folder)
    except ckpt.CheckpointError as e:
        raise EvaluationError(f"no action recogniser at {folder} ({e}); train one with: {RETRAIN_COMMAND}") from None
    if record.get("kind") != RECOGNIZER_KIND:
        raise EvaluationError(f"{folder} is not an action recogniser (kind {record.get('kind')!r})")
    net = Recognizer(record["num_joints"], record["window"], len(record["actions"]), len(record["styles"]),
                     record["width"])
    ckpt.load_state(net, ckpt.load_tensors(folder), "net", str(folder))
    net.eval()
    return LoadedRecognizer(net, Normalizer.from_dict(record["normalizer"]), int(record["root"]), record["actions"],
                            record["styles"], int(record["window"]), float(record["fps"]), record)


def _labelled_windows(clips: Sequence[Motion], window: int, stride: int, actions: Sequence[str],
                      styles: Sequence[str]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(N, T, J, 3) windows every ``stride`` frames and their action and style indices."""
    wins = _windows_of(clips, window, stride)
    x = np.stack([clips[ci].positions[s:s + window] for ci, s in wins])
    a = np.array([_label_index(actions, clips[ci].labels.get("action")) for ci, _ in wins])
    s = np.array([_label_index(styles, clips[ci].labels.get("style")) for ci, _ in wins])
    return x, a, s


def _actor_scores(feats, act_logits, sty_logits, act, sty, train_feats, test_feats, seed) -> dict[str, float]:
    out = {"FID_train": metrics.frechet_distance(feats, train_feats),
           "FID_test": metrics.frechet_distance(feats, test_feats),
           "accuracy": metrics.recognition_accuracy(act_logits, act),
           "style_accuracy": metrics.recognition_accuracy(sty_logits, sty) if sty_logits is not None else float("nan"),
           "diversity": metrics.diversity(feats, rng=np.random.default_rng(seed)),
           "multimodality": metrics.multimodality(feats, act, rng=np.random.default_rng(seed + 1))}
    return out


def action_generation(checkpoint=None, data_root=None, max_windows: int | None = None, samples: int = 10,
                      seed: int = 0, temperatures: Sequence[float] = (1.0,), recognizer: str | Path | None = None,
                      progress: bool = True) -> EvalResult:
    """The ACTOR protocol on Bandai-Namco's labels: ``samples`` generated windows for every (action, style) pair,
    scored by a recogniser trained on real training windows: FID against training and test features,
    recognition accuracy (action, and style), diversity (200 random pairs) and multimodality (20 pairs per
    action). Real test windows' own scores are the ceiling; randomly chosen real training windows (a model
    that memorised its data) are a reference. ``temperatures`` scales the prior's noise (a sweep gives the
    diversity/accuracy trade-off). ``max_windows`` caps the real test windows (evenly spaced).
    """
    t0 = time.time()
    synth = load_synthesizer(checkpoint, "bandai")
    _expect(synth, _bandai_joint_names(data_root), BANDAI_FPS, "action-generation")
    rec = load_recognizer(recognizer or RECOGNIZER_DIR)
    test = _clips("bandai", "test", data_root, fps=BANDAI_FPS)
    train = _clips("bandai", "train", data_root, fps=BANDAI_FPS)
    if list(rec.record.get("joint_names", [])) != list(synth.skeleton.joint_names):
        raise EvaluationError("the recogniser was trained on another skeleton than the checkpoint's")
    missing = [a for a in rec.actions if a not in synth.actions] + [s for s in rec.styles if s not in synth.styles]
    if missing:
        raise EvaluationError(f"the checkpoint does not know the labels {missing} (it knows actions {synth.actions}, "
                              f"styles {synth.styles})")
    W = rec.window
    if synth.window < W:
        raise EvaluationError(f"the recogniser reads {W}-frame windows; the model's window is {synth.window}")
    test_x, test_a, test_s = _labelled_windows(test, W, W // 2, rec.actions, rec.styles)
    pick = even_subsample(len(test_x), max_windows)
    test_x, test_a, test_s = test_x[pick], test_a[pick], test_s[pick]
    train_x, train_a, train_s = _labelled_windows(train, W, W // 2, rec.actions, rec.styles)
    test_f, test_la, test_ls = rec.features(test_x)
    train_f, _, _ = rec.features(train_x)
    methods: dict[str, dict[str, Any]] = {}
    methods["real test windows (ceiling)"] = {
        **_actor_scores(test_f, test_la, test_ls, test_a, test_s, train_f, test_f, seed),
        "per_action": _per_label(test_la, test_a, rec.actions), "per_style": _per_label(test_ls, test_s, rec.styles)}
    methods["real test windows (ceiling)"]["FID_test"] = 0.0  # a set against itself, by definition
    pairs = [(a, s) for a in range(len(rec.actions)) for s in range(len(rec.styles) or 1)]
    n_gen = len(pairs) * samples
    mem = np.random.default_rng(seed).choice(len(train_x), size=min(n_gen, len(train_x)), replace=False)
    mf, mla, mls = rec.features(train_x[mem])
    methods["real training windows (memorised data, reference)"] = {
        **_actor_scores(mf, mla, mls, train_a[mem], train_s[mem], train_f, test_f, seed),
        "per_action": _per_label(mla, train_a[mem], rec.actions), "per_style": _per_label(mls, train_s[mem], rec.styles)}
    J = synth.skeleton.num_joints
    empty = np.zeros((1, W, J, 3), np.float32)
    curves = {"temperature": [], "diversity": [], "accuracy": [], "FID_test": []}
    # What `generate` does (z from the latent bank where the checkpoint has one), and, for comparison, z from the
    # conditional prior of an empty window.
    sources = [("", synth)]
    if synth.latents is not None:
        sources.append((", conditional prior", replace(synth, latents=None)))
    for temp in temperatures:
        for label, source in sources:
            gen, ga, gs = [], [], []
            for p, (a, s) in enumerate(_progress(pairs, f"generate T={temp:g}{label}", progress)):
                a_idx = source.actions.index(rec.actions[a])
                s_idx = source.styles.index(rec.styles[s]) if rec.styles else -1
                out = synthesize_batch(source, empty, np.zeros((W, J), bool), samples=samples,
                                       seed=seed * 100_003 + p, action=a_idx, style=s_idx, temperature=temp)
                gen.append(out[0])
                ga += [a] * samples
                gs += [s] * samples
            gen_x, ga, gs = np.concatenate(gen), np.array(ga), np.array(gs)
            f, la, ls = rec.features(gen_x)
            name = f"model{label} (temperature {temp:g})"
            methods[name] = {**_actor_scores(f, la, ls, ga, gs if rec.styles else ga, train_f, test_f, seed),
                             "per_action": _per_label(la, ga, rec.actions),
                             "per_style": _per_label(ls, gs, rec.styles)}
            if not label:
                for k in ("diversity", "accuracy", "FID_test"):
                    curves[k].append(methods[name][k])
        curves["temperature"].append(temp)
    curves["real"] = {k: methods["real test windows (ceiling)"][k] for k in ("diversity", "accuracy")}
    keys = ["FID_train", "FID_test", "accuracy", "style_accuracy", "diversity", "multimodality"]
    tables = [Table(f"action-generation (ACTOR protocol) on Bandai-Namco: {samples} generated windows of {W} frames "
                    f"per (action, style) pair = {n_gen} per temperature; {len(test_x)} real test windows",
                    ["method"] + keys, [[m] + [v[k] for k in keys] for m, v in methods.items()], digits=3,
                    note="FID lower = better; accuracy, style accuracy higher = better; diversity and multimodality: "
                         "closer to the real test windows = better.")]
    tables.append(Table("action recognition accuracy per action (generated windows are labelled by their condition)",
                        ["action"] + list(methods), [[a] + [methods[m]["per_action"][a] for m in methods]
                                                     for a in rec.actions], digits=3))
    if rec.styles:
        tables.append(Table("style recognition accuracy per style", ["style"] + list(methods),
                            [[s] + [methods[m]["per_style"][s] for m in methods] for s in rec.styles], digits=3))
    acc = rec.record.get("test_accuracy", {})
    notes = [
        f"Recogniser: {Path(recognizer or RECOGNIZER_DIR).name} ({rec.record.get('train', {}).get('steps')} steps on "
        f"real Bandai-Namco training windows, seed {rec.record.get('train', {}).get('seed')}; test accuracy "
        f"{acc.get('action', float('nan')):.3f} action / {(acc.get('style') or float('nan')):.3f} style); retrain with: "
        f"{rec.record.get('retrain', RETRAIN_COMMAND)}",
        "Features: the recogniser's pooled activations (64 numbers). FID uses the sample covariances; with a few "
        "hundred windows per set it is noisy, so compare rows of this run only.",
        "Diversity: 200 random pairs over all windows; multimodality: 20 random pairs within each action (ACTOR / "
        "Action2Motion definitions in motionsynth.metrics).",
        "The same windows as the synthesis model: Bandai-Namco at 30 fps, clip ids 007-008 of every (content, style) "
        "pair as test, 001-006 as training (a 560-clip subset of the dataset; CC BY-NC 4.0).",
        "Not comparable with published ACTOR figures (other data, recogniser and feature space).",
    ]
    if max_windows:
        notes.append(f"Real test windows capped at {max_windows} (evenly spaced).")
    data = {"methods": methods, "pairs": len(pairs), "samples_per_pair": samples, "test_windows": len(test_x),
            "train_windows": len(train_x), "recognizer": rec.record.get("test_accuracy")}
    windows_text = [f"real test windows: {len(test_x)} windows of {W} frames, every {W // 2} frames of "
                    f"{len({Path(c.source).name for c in test})} test clips (ids 007-008)",
                    f"real training windows (FID_train reference set): {len(train_x)}, every {W // 2} frames",
                    f"generated: {samples} per (action, style) pair, seed = {seed} * 100003 + pair index, "
                    f"pairs {len(pairs)}, temperatures {list(temperatures)}"]
    return EvalResult("action-generation", "Action- and style-conditioned generation (ACTOR protocol)",
                      _checkpoint_name(synth), {"samples": samples, "seed": seed, "temperatures": list(temperatures),
                                                 "max_windows": max_windows},
                      windows_text, notes, tables, data, time.time() - t0, curves)


def _per_label(logits, labels, names) -> dict[str, float]:
    if logits is None:
        return {}
    pred = np.asarray(logits).argmax(axis=1)
    labels = np.asarray(labels)
    return {n: float((pred[labels == i] == i).mean()) if (labels == i).any() else float("nan")
            for i, n in enumerate(names)}


# ============================================================================================ speed
def matmul_gflops(n: int = 1024, repeats: int = 20) -> float:
    """The machine's float32 matrix-multiply rate, GFLOP/s: ``2 n^3`` per n x n product over the fastest of
    ``repeats`` products (the practical peak; slower runs are other work on the machine), at torch's current
    thread count."""

    a, b = torch.randn(n, n), torch.randn(n, n)
    for _ in range(2):
        a @ b
    best = math.inf
    for _ in range(repeats):
        t = time.perf_counter()
        a @ b
        best = min(best, time.perf_counter() - t)
    return 2 * n ** 3 / best / 1e9


def count_flops(fn: Callable[[], Any]) -> int:
    """Floating-point operations of one call, counted by ``torch.utils.flop_counter.FlopCounterMode``
    (matrix multiplies and convolutions, forward and backward; element-wise work is not counted)."""
    from torch.utils.flop_counter import FlopCounterMode

    with FlopCounterMode(display=False) as counter:
        fn()
    return int(counter.get_total_flops())


def _timings(fn: Callable[[], Any], repeats: int) -> tuple[float, float]:
    """(median, fastest) seconds of ``repeats`` calls after one warm-up call."""
    fn()
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return float(np.median(times)), float(min(times))


def train_throughput(preset_name: str, data_root=None, batch: int | None = None, steps: int = 3) -> dict[str, Any]:
    """Training samples per second of a preset on CMU-Mocap: median over ``steps`` timed steps (after one
    warm-up) of the full step (generator, both discriminators, classifier), plus its FLOP count per sample."""

    from motionsynth.config import preset
    from motionsynth.datasets import Representation, WindowDataset, collect_labels
    from motionsynth.train import Data, Trainer

    cfg = preset(preset_name)
    cfg.data, cfg.fps = "cmu", CMU_PROTOCOL_FPS
    if batch:
        cfg.train.batch_size = batch
    clips = _clips("cmu", "train", data_root)
    labels = collect_labels(clips)
    ds = WindowDataset(clips, cfg.fps, cfg.model.window, labels)
    rep = Representation.fit(ds.sample(512, np.random.default_rng(0))[0], ds.skeleton, ds.root, cfg.train.canonical_heading)
    trainer = Trainer(cfg, Data(ds, ds, rep, labels))
    batches = [trainer.next_batch() for _ in range(steps + 2)]
    trainer.train_step(batches[0])
    flops = count_flops(lambda: trainer.train_step(batches[1]))
    times = []
    for b in batches[2:]:
        t = time.perf_counter()
        trainer.train_step(b)
        times.append(time.perf_counter() - t)
    sec = float(np.median(times))
    B = cfg.train.batch_size
    return {"preset": preset_name, "batch": B, "window": cfg.model.window, "sec_per_step": sec,
            "samples_per_sec": B / sec, "flops_per_sample": flops / B, "threads": torch.get_num_threads()}


def speed(checkpoint=None, data_root=None, max_windows: int | None = None, samples: Sequence[int] = (1, 50),
          repeats: int = 5, presets: Sequence[str] = ("cpu", "paper"), train_batch: dict[str, int] | None = None,
          progress: bool = True) -> EvalResult:
    """Milliseconds per synthesised window (K = 1 and K = 50 samples, prediction mask on a real CMU test window)
    and training samples per second of each preset, each next to its FLOP count and the machine's measured
    float32 matrix-multiply rate in the same run. ``train_batch`` overrides a preset's batch (e.g. to keep the
    ``paper`` preset affordable on a CPU); the table states the batch used."""

    t0 = time.time()
    synth = load_synthesizer(checkpoint, "cmu")
    peak = matmul_gflops()
    is_cmu = list(synth.skeleton.joint_names) == list(CMU_SKELETON.joint_names)
    clip = _clips("cmu", "test", data_root, fps=synth.fps)[0] if is_cmu else None
    W, J = synth.window, synth.skeleton.num_joints
    window = clip.positions[:W] if clip is not None and clip.num_frames >= W else np.zeros((W, J, 3), np.float32)
    mask = np.zeros((W, J), bool)
    mask[:10] = True
    rows, data = [], {"matmul_gflops": peak, "threads": torch.get_num_threads(), "device": str(synth.device),
                      "synthesis": {}, "training": {}}
    for k in _progress(samples, "speed: synthesis", progress):
        sec, best = _timings(lambda: synth.complete(window, mask, samples=k, seed=0), repeats)
        flops = count_flops(lambda: synthesize_batch(synth, window[None], mask, samples=k, seed=0))
        data["synthesis"][k] = {"ms_per_call": 1000 * sec, "ms_per_call_fastest": 1000 * best,
                                "ms_per_sample": 1000 * sec / k, "flops_per_call": flops}
        achieved = flops / sec / 1e9
        rows.append([f"synthesis, {W}-frame window, K={k}",
                     f"{1000 * sec:.1f} ms/call, fastest {1000 * best:.1f} ({1000 * sec / k:.2f} ms/sample)",
                     flops / 1e9, achieved, peak, 100 * achieved / peak])
    for name in _progress(presets, "speed: training", progress):
        r = train_throughput(name, data_root, batch=(train_batch or {}).get(name))
        data["training"][name] = r
        achieved = r["flops_per_sample"] * r["samples_per_sec"] / 1e9
        rows.append([f"training, preset {name} (batch {r['batch']}, window {r['window']})",
                     f"{r['samples_per_sec']:.1f} samples/s", r["flops_per_sample"] / 1e9, achieved, peak,
                     100 * achieved / peak])
    table = Table(f"speed on {synth.device} with {torch.get_num_threads()} thread(s)",
                  ["what", "measured", "GFLOP per item", "achieved GFLOP/s", "matmul GFLOP/s", "% of matmul"],
                  rows, digits=2)
    notes = ["FLOPs are counted by torch.utils.flop_counter.FlopCounterMode (matrix multiplies and convolutions; "
             "element-wise work is not counted), per synthesis call or per training sample.",
             "'matmul GFLOP/s' is the fastest of 20 float32 1024x1024 matrix products timed in the same run: the "
             "practical peak of this machine at this thread count; '% of matmul' says how close each workload comes "
             "to it (from median times). Timings are wall-clock: other work on the machine slows them.",
             "Synthesis times are medians of repeated Synthesizer.complete calls (encode, network, decode) with the "
             "prediction mask predict:10; training times are medians of full training steps (generator, "
             "discriminators, classifier) on CMU-Mocap windows."]
    return EvalResult("speed", "Synthesis and training speed", _checkpoint_name(synth),
                      {"samples": list(samples), "repeats": repeats, "presets": list(presets),
                       "train_batch": train_batch or {}}, [f"synthesis window: first {W} frames of a CMU test clip"],
                      notes, [table], data, time.time() - t0)


# ============================================================================================ registry
PROTOCOLS: dict[str, Callable[..., EvalResult]] = {
    "cmu-predict": cmu_predict,
    "cmu-stochastic": cmu_stochastic,
    "bandai-inbetween": bandai_inbetween,
    "completion": completion,
    "action-generation": action_generation,
    "speed": speed,
}


def run_protocol(name: str, **kwargs: Any) -> EvalResult:
    """Run a protocol by its CLI name with keyword arguments of its function."""
    if name not in PROTOCOLS:
        raise EvaluationError(f"unknown protocol {name!r}; choose from {', '.join(PROTOCOLS)}")
    return PROTOCOLS[name](**kwargs)
