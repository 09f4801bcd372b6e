"""Evaluation metrics for motion prediction, in-betweening, completion, generation and plausibility.

Every function is plain numpy (torch tensors are accepted and converted) and states its formula and units.
Positions are in whatever unit the caller passes (the library stores metres; the prediction protocols report
millimetres, so callers multiply by 1000). Shapes follow the library's convention ``(..., T, J, 3)``: leading
batch axes, then time, joints and coordinates.

Where a metric belongs to a published protocol its docstring gives that protocol's exact definition:

- MPJPE: the Mao et al. (LTD) / MSR-GCN / PGBIG protocol on CMU-Mocap.
- APD, ADE, FDE, MMADE, MMFDE: DLow (Yuan & Kitani, ECCV 2020), ``motion_pred/eval.py`` of its public code.
- L2P, NPSS: the LaFAN1 benchmark (Harvey et al., SIGGRAPH 2020), ``lafan1/benchmarks.py`` of its public code.
- FID, accuracy, diversity, multimodality: Action2Motion (Guo et al., 2020) as used by ACTOR (Petrovich et al.,
  ICCV 2021).
"""

from __future__ import annotations

from typing import NamedTuple, Sequence

import numpy as np
from scipy import linalg
from scipy.spatial.distance import cdist, pdist

from motionsynth.skeleton import Skeleton

__all__ = [
    "mpjpe", "missing_mpjpe",
    "apd", "ade", "fde", "mmade", "mmfde", "similar_histories", "multimodal_futures",
    "global_position_stats", "l2p", "npss",
    "frechet_distance", "recognition_accuracy", "diversity", "multimodality",
    "BoneLengthError", "bone_length_violation", "foot_skating",
]


def _array(x, name: str, dtype=np.float64) -> np.ndarray:
    """``x`` as a numpy array; accepts torch tensors (detached, moved to the CPU) without importing torch."""
    if hasattr(x, "detach"):
        x = x.detach().cpu().numpy()
    try:
        return np.asarray(x, dtype=dtype)
    except (TypeError, ValueError) as err:
        raise ValueError(f"{name}: cannot be read as a {np.dtype(dtype).name} array ({err})") from None


def _same_shape(a: np.ndarray, b: np.ndarray, names: str) -> None:
    if a.shape != b.shape:
        raise ValueError(f"{names} must have the same shape, got {a.shape} and {b.shape}")


def _poses(x, name: str) -> np.ndarray:
    x = _array(x, name)
    if x.ndim < 3 or x.shape[-1] != 3:
        raise ValueError(f"{name} must have shape (..., T, J, 3), got {x.shape}")
    return x


# ---------------------------------------------------------------------------------------------- MPJPE
def mpjpe(pred, target, mask=None, per_frame: bool = False):
    """Mean per-joint position error.

    ``MPJPE = mean over scored (..., t, j) of || pred[..., t, j, :] - target[..., t, j, :] ||_2``

    Args:
        pred, target: (..., T, J, 3) joint positions, same shape.
        mask: optional (..., T, J) bool (broadcastable to it): True marks the entries that are scored. Note the
            sense: this is a *selection*, not the task mask; use `missing_mpjpe` to score the synthesised part.
        per_frame: if True, return a (T,) array: frame t's error averaged over every leading axis and joint
            (the per-horizon curve of the prediction protocols; a frame with no scored entry gives NaN).

    Returns:
        A float (or (T,) array), in the units of the input (metres in, metres out: multiply by 1000 for mm).
    """
    pred, target = _poses(pred, "pred"), _poses(target, "target")
    _same_shape(pred, target, "pred and target")
    err = np.linalg.norm(pred - target, axis=-1)  # (..., T, J)
    if mask is None:
        weight = np.ones_like(err)
    else:
        m = _array(mask, "mask", dtype=bool)
        try:
            weight = np.broadcast_to(m, err.shape).astype(np.float64)
        except ValueError:
            raise ValueError(f"mask of shape {m.shape} does not match positions {pred.shape[:-1]} (..., T, J)") from None
    if per_frame:
        axes = tuple(i for i in range(err.ndim) if i != err.ndim - 2)  # all but time
        total, count = (err * weight).sum(axis=axes), weight.sum(axis=axes)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(count > 0, total / np.maximum(count, 1), np.nan)
    count = weight.sum()
    if count == 0:
        raise ValueError("mpjpe: the mask selects no entries to score")
    return float((err * weight).sum() / count)


def missing_mpjpe(pred, target, mask, per_frame: bool = False):
    """MPJPE on the synthesised entries only: those where the task mask is False (True = given).

    ``mean over (..., t, j) with mask[..., t, j] == False of || pred - target ||_2``, in the input's units.
    The protocol for completion and spatio-temporal recovery: given entries are copied from the input, so
    scoring them would only dilute the error.
    """
    m = _array(mask, "mask", dtype=bool)
    return mpjpe(pred, target, mask=~m, per_frame=per_frame)


# ---------------------------------------------------------------------------------------------- DLow
def _samples(samples, name: str = "samples") -> np.ndarray:
    """(K, T, ...) -> (K, T, D): each frame's pose flattened, as DLow's metrics see it."""
    s = _array(samples, name)
    if s.ndim < 3:
        raise ValueError(f"{name} must have shape (K, T, J, 3) or (K, T, D), got {s.shape}")
    return s.reshape(s.shape[0], s.shape[1], -1)


def _frame_distances(samples: np.ndarray, target, name: str = "target") -> np.ndarray:
    """(K, T) L2 distance of each sample's flattened pose to the target's, frame by frame."""
    t = _array(target, name)
    if t.ndim < 2:
        raise ValueError(f"{name} must have shape (T, J, 3) or (T, D), got {t.shape}")
    t = t.reshape(t.shape[0], -1)
    if t.shape != samples.shape[1:]:
        raise ValueError(f"{name} has {t.shape} (T, D) per future but the samples have {samples.shape[1:]}")
    return np.linalg.norm(samples - t[None], axis=-1)


def apd(samples) -> float:
    """Average pairwise distance (DLow's "Diversity") of K samples of one future.

    ``APD = 1 / (K (K - 1)) * sum over i != j of || s_i - s_j ||_2``, where ``s_i`` is sample i flattened over
    frames, joints and coordinates (all T*J*3 numbers at once, not per frame). This equals the mean of
    ``scipy.spatial.distance.pdist`` over the K (K - 1) / 2 unordered pairs, which is how DLow computes it.
    One sample gives 0.

    Args:
        samples: (K, T, J, 3) (or (K, T, D)) predicted futures.

    Returns:
        float, input units (DLow reports metres on root-relative H3.6M / HumanEva poses).
    """
    s = _samples(samples)
    if s.shape[0] < 2:
        return 0.0
    return float(pdist(s.reshape(s.shape[0], -1)).mean())


def ade(samples, target) -> float:
    """Average displacement error, best of K (DLow).

    ``ADE = min over k of (1/T) sum over t of || s_k[t] - y[t] ||_2``, where ``s_k[t]`` and ``y[t]`` are the
    poses of frame t flattened to J*3 numbers: the L2 norm is over the whole pose, not averaged per joint
    (so it is not MPJPE). DLow scores the predicted future frames only, on root-relative joints.

    Args:
        samples: (K, T, J, 3) predicted futures.
        target: (T, J, 3) the true future.

    Returns:
        float, input units.
    """
    s = _samples(samples)
    return float(_frame_distances(s, target).mean(axis=1).min())


def fde(samples, target) -> float:
    """Final displacement error, best of K (DLow).

    ``FDE = min over k of || s_k[T-1] - y[T-1] ||_2``, the flattened-pose L2 error of the last frame.

    Args:
        samples: (K, T, J, 3) predicted futures; target: (T, J, 3).

    Returns:
        float, input units.
    """
    s = _samples(samples)
    return float(_frame_distances(s, target)[:, -1].min())


def _multimodal(samples, multimodal_targets, last_only: bool) -> float:
    s = _samples(samples)
    targets = _array(multimodal_targets, "multimodal_targets")
    if targets.ndim < 2 or targets.shape[0] == 0:
        raise ValueError(
            "multimodal_targets must be a non-empty (N, T, J, 3) set of futures; DLow's set always holds the "
            "test window's own future"
        )
    targets = targets.reshape(targets.shape[0], targets.shape[1], -1)
    if targets.shape[1:] != s.shape[1:]:
        raise ValueError(f"multimodal_targets have {targets.shape[1:]} (T, D) per future but samples {s.shape[1:]}")
    best = []
    for start in range(0, targets.shape[0], 16):  # chunks keep (chunk, K, T, D) differences small
        dist = np.linalg.norm(s[None] - targets[start:start + 16, None], axis=-1)  # (chunk, K, T)
        per_target = dist[..., -1] if last_only else dist.mean(axis=-1)
        best.append(per_target.min(axis=1))
    return float(np.concatenate(best).mean())


def mmade(samples, multimodal_targets) -> float:
    """Multi-modal ADE (DLow).

    ``MMADE = (1/N) sum over n of ADE(samples, y_n)``: the best-of-K ADE against each of the N futures
    ``y_n`` of windows whose history ends like this one's (see `multimodal_futures`), averaged over them.

    Args:
        samples: (K, T, J, 3); multimodal_targets: (N, T, J, 3), N >= 1.

    Returns:
        float, input units.
    """
    return _multimodal(samples, multimodal_targets, last_only=False)


def mmfde(samples, multimodal_targets) -> float:
    """Multi-modal FDE (DLow): ``MMFDE = (1/N) sum over n of FDE(samples, y_n)``, input units."""
    return _multimodal(samples, multimodal_targets, last_only=True)


def similar_histories(test_last_poses, pool_last_poses, threshold: float = 0.5) -> list[np.ndarray]:
    """Indices of the pool windows whose last history pose is within ``threshold`` of each test window's.

    DLow's rule (``get_multimodal_gt``): window i's similar set is ``{n : || p_i - q_n ||_2 < threshold}``,
    where p_i and q_n are the last given (history) poses flattened to J*3 numbers, root-relative with the root
    joint left out, in metres; threshold 0.5 (its ``--multimodal_threshold`` default). DLow builds the pool
    from the *same split* it evaluates (the test windows, taken every t_his frames), so every window counts
    itself (distance 0) and the set is never empty; pass the test windows themselves as the pool to reproduce
    that, or training windows for a stricter variant.

    Args:
        test_last_poses: (M, J, 3) or (M, D).
        pool_last_poses: (N, J, 3) or (N, D), same D.
        threshold: distance bound, units of the poses (strict ``<`` as in DLow).

    Returns:
        M integer arrays of pool indices, in increasing order.
    """
    a = _array(test_last_poses, "test_last_poses")
    b = _array(pool_last_poses, "pool_last_poses")
    a, b = a.reshape(a.shape[0], -1), b.reshape(b.shape[0], -1)
    if a.shape[1] != b.shape[1]:
        raise ValueError(f"test poses have {a.shape[1]} numbers each but pool poses {b.shape[1]}")
    out: list[np.ndarray] = []
    for start in range(0, a.shape[0], 1024):  # bounds memory at 1024 x N distances
        d = cdist(a[start:start + 1024], b)
        out.extend(np.flatnonzero(row < threshold) for row in d)
    return out


def multimodal_futures(test_last_poses, pool_last_poses, pool_futures, threshold: float = 0.5) -> list[np.ndarray]:
    """The futures of the similar windows of `similar_histories`, one (N_i, T, J, 3) array per test window.

    These are the ``multimodal_targets`` of `mmade` / `mmfde`.

    Args:
        test_last_poses: (M, J, 3); pool_last_poses: (N, J, 3); pool_futures: (N, T, J, 3) the future frames of
            the same N pool windows.
    """
    futures = _array(pool_futures, "pool_futures")
    n = _array(pool_last_poses, "pool_last_poses").shape[0]
    if futures.shape[0] != n:
        raise ValueError(f"pool_futures holds {futures.shape[0]} windows but pool_last_poses {n}")
    return [futures[idx] for idx in similar_histories(test_last_poses, pool_last_poses, threshold)]


# ---------------------------------------------------------------------------------------------- LaFAN1
def global_position_stats(global_positions) -> tuple[np.ndarray, np.ndarray]:
    """Per-coordinate mean and standard deviation of global positions, the normaliser of `l2p`.

    LaFAN1 (``get_train_stats``) flattens each frame to J*3 numbers and takes the mean and (population) std of
    every coordinate over all training windows and frames. Its training windows are 50 frames, 20 apart, each
    recentred so the root's mean XZ is 0 and rotated to face a fixed way at the last context frame (frame 10).

    Args:
        global_positions: (..., T, J, 3) training-set positions.

    Returns:
        ``(mean, std)``, each (J, 3), input units.
    """
    x = _poses(global_positions, "global_positions")
    flat = x.reshape(-1, x.shape[-2], 3)
    return flat.mean(axis=0), flat.std(axis=0)


def l2p(pred_global, target_global, mean, std) -> float:
    """L2P, the LaFAN1 global-position error.

    ``L2P = mean over (..., t) of || (p[t] - mean) / std - (y[t] - mean) / std ||_2``, with p[t], y[t] frame t's
    global positions flattened to J*3 numbers and ``mean``, ``std`` the training set's per-coordinate statistics
    (`global_position_stats`). The mean cancels in the difference; it is taken for fidelity to the definition.
    The benchmark scores the gap (transition) frames only: pass just those. Its windows are 65 frames, 40 apart,
    with 10 context frames, then the gap of 5 / 15 / 30 / 45 frames, then target frames.

    Args:
        pred_global, target_global: (..., T, J, 3) global positions.
        mean, std: (J, 3) or (J*3,) statistics in the same units.

    Returns:
        float, dimensionless (in training-set standard deviations).
    """
    pred, target = _poses(pred_global, "pred_global"), _poses(target_global, "target_global")
    _same_shape(pred, target, "pred_global and target_global")
    J = pred.shape[-2]
    mean, std = _array(mean, "mean"), _array(std, "std")
    if mean.size != 3 * J or std.size != 3 * J:
        raise ValueError(f"mean and std need {3 * J} numbers ((J, 3) for J={J}), got {mean.shape} and {std.shape}")
    mean, std = mean.reshape(J, 3), std.reshape(J, 3)
    if not (std > 0).all():
        j = int(np.argwhere(~(std > 0))[0, 0])
        raise ValueError(
            f"std must be positive everywhere, joint {j} has {std[j].tolist()}: a joint that never moves in the "
            "training set (e.g. a fixed root marker) has no scale; leave it out of pred, target, mean and std"
        )
    diff = (pred - mean) / std - (target - mean) / std
    return float(np.sqrt((diff ** 2).sum(axis=(-1, -2))).mean())


def npss(pred, target) -> float:
    """Normalised power spectrum similarity, as LaFAN1's ``fast_npss`` computes it (0 = identical spectra).

    For every sequence b and feature f (the last two axes flattened, e.g. J*3 coordinates or J*4 quaternion
    components), over the T frames:

    - power ``P[b, k, f] = Re(FFT_t(x)[k])^2`` (the square of the *real part* of the DFT, as in ``fast_npss``);
    - total ``W[b, f] = sum_k P_target[b, k, f]``; normalised ``p = P / sum_k P`` for each series;
    - ``EMD[b, f] = sum_k | cumsum_k(p_pred) - cumsum_k(p_target) |`` (earth mover's distance via cumulative sums);
    - ``NPSS = sum_{b,f} W[b, f] EMD[b, f] / sum_{b,f} W[b, f]`` (weighted by the target's power).

    A feature whose series has zero power has no spectrum to normalise: it gets weight 0 (target) or an all-zero
    cumulative spectrum (prediction) instead of the NaN of the reference code. LaFAN1 applies NPSS to global
    quaternions of the gap frames; on positions the numbers are not comparable to its published ones.

    Args:
        pred, target: (..., T, J, C), same shape; time is axis -3.

    Returns:
        float, dimensionless.
    """
    pred, target = _array(pred, "pred"), _array(target, "target")
    _same_shape(pred, target, "pred and target")
    if pred.ndim < 3:
        raise ValueError(f"npss needs (..., T, J, C) arrays with time on axis -3, got {pred.shape}")
    T = pred.shape[-3]
    pred = np.moveaxis(pred.reshape(-1, T, pred.shape[-2] * pred.shape[-1]), 1, -1)  # (B, F, T)
    target = np.moveaxis(target.reshape(-1, T, target.shape[-2] * target.shape[-1]), 1, -1)
    p_pred = np.real(np.fft.fft(pred, axis=-1)) ** 2
    p_target = np.real(np.fft.fft(target, axis=-1)) ** 2
    w_pred, w_target = p_pred.sum(axis=-1), p_target.sum(axis=-1)
    if not (w_target > 0).any():
        raise ValueError("npss: the target has zero power in every feature (all values 0)")
    norm_pred = p_pred / np.where(w_pred > 0, w_pred, 1.0)[..., None]
    norm_target = p_target / np.where(w_target > 0, w_target, 1.0)[..., None]
    emd = np.abs(np.cumsum(norm_pred, axis=-1) - np.cumsum(norm_target, axis=-1)).sum(axis=-1)
    return float((emd * w_target).sum() / w_target.sum())


# ---------------------------------------------------------------------------------------------- ACTOR
def frechet_distance(feat_a, feat_b, eps: float = 1e-6) -> float:
    """Fréchet distance between Gaussians fitted to two feature sets (FID when the features come from the
    action recogniser).

    ``FID = || mu_a - mu_b ||^2 + Tr(S_a + S_b - 2 (S_a S_b)^(1/2))`` with the sample means mu and sample
    covariances S (``np.cov``, N - 1 normalisation) and the principal matrix square root
    (``scipy.linalg.sqrtm``). If the product is too singular for a finite root, ``eps`` is added to both
    diagonals first (as pytorch-fid does).

    Args:
        feat_a: (N_a, F), feat_b: (N_b, F), N >= 2 each.

    Returns:
        float, squared feature units. A set against itself gives ~0.
    """
    a, b = _array(feat_a, "feat_a"), _array(feat_b, "feat_b")
    if a.ndim != 2 or b.ndim != 2 or a.shape[1] != b.shape[1]:
        raise ValueError(f"features must be (N, F) with the same F, got {a.shape} and {b.shape}")
    if a.shape[0] < 2 or b.shape[0] < 2:
        raise ValueError(f"need at least 2 feature vectors per set for a covariance, got {a.shape[0]} and {b.shape[0]}")
    mu_a, mu_b = a.mean(axis=0), b.mean(axis=0)
    s_a, s_b = np.atleast_2d(np.cov(a, rowvar=False)), np.atleast_2d(np.cov(b, rowvar=False))
    root = linalg.sqrtm(s_a @ s_b)
    if not np.isfinite(root).all():
        offset = np.eye(s_a.shape[0]) * eps
        root = linalg.sqrtm((s_a + offset) @ (s_b + offset))
    if np.iscomplexobj(root):
        # Rounding can leave tiny imaginary parts; large ones mean the covariances are not PSD.
        if not np.allclose(np.diagonal(root).imag, 0, atol=1e-3):
            raise ValueError(f"frechet_distance: matrix square root has imaginary part {np.abs(root.imag).max():.3g}")
        root = root.real
    diff = mu_a - mu_b
    return float(diff @ diff + np.trace(s_a) + np.trace(s_b) - 2.0 * np.trace(root))


def recognition_accuracy(logits_or_pred, labels) -> float:
    """Fraction of motions the action recogniser labels correctly, in [0, 1].

    ``accuracy = (1/N) sum_n [argmax_c logits[n, c] == labels[n]]``; 1-D integer input is taken as the
    predicted labels already.

    Args:
        logits_or_pred: (N, C) scores or (N,) predicted class indices.
        labels: (N,) true class indices.
    """
    scores = _array(logits_or_pred, "logits_or_pred")
    truth = _array(labels, "labels", dtype=np.int64)
    pred = scores.argmax(axis=1) if scores.ndim == 2 else scores
    if pred.ndim != 1 or truth.ndim != 1 or pred.shape[0] != truth.shape[0]:
        raise ValueError(f"need (N, C) or (N,) predictions and (N,) labels, got {scores.shape} and {truth.shape}")
    if truth.shape[0] == 0:
        raise ValueError("recognition_accuracy: no motions")
    return float((pred.astype(np.int64) == truth).mean())


def _rng(rng) -> np.random.Generator:
    return rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)


def diversity(features, labels=None, pairs: int = 200, rng=None) -> float:
    """Diversity (Action2Motion / ACTOR): mean L2 distance between random pairs of feature vectors.

    ``Diversity = (1/S) sum_{s=1..S} || f[i_s] - f[j_s] ||_2`` with S = ``pairs`` (200 in the protocol) and
    i_s, j_s drawn uniformly and independently from all N motions (with replacement, so a pair may repeat a
    motion, as in the reference code). Labels play no part in the value; when given they are only checked
    against the features, so both metrics can be called alike.

    Args:
        features: (N, F) recogniser features; labels: optional (N,); rng: a numpy Generator or seed.

    Returns:
        float, feature units.
    """
    f = _array(features, "features")
    if f.ndim != 2 or f.shape[0] == 0:
        raise ValueError(f"features must be a non-empty (N, F) array, got {f.shape}")
    if labels is not None and len(labels) != f.shape[0]:
        raise ValueError(f"{len(labels)} labels for {f.shape[0]} feature vectors")
    gen = _rng(rng)
    i, j = gen.integers(0, f.shape[0], pairs), gen.integers(0, f.shape[0], pairs)
    return float(np.linalg.norm(f[i] - f[j], axis=1).mean())


def multimodality(features, labels, pairs: int = 20, rng=None) -> float:
    """Multimodality (Action2Motion / ACTOR): mean L2 distance between random pairs sharing an action label.

    For each label c present, draw ``pairs`` pairs (20 in the protocol) uniformly with replacement from the
    motions labelled c; ``Multimodality = mean over all drawn pairs of || f[i] - f[j] ||_2``. (The reference
    code divides by 20 x the number of classes; here only classes present count, which is the same when every
    class appears.)

    Args:
        features: (N, F); labels: (N,) class of each motion; rng: a numpy Generator or seed.

    Returns:
        float, feature units.
    """
    f = _array(features, "features")
    lab = np.asarray(labels)
    if f.ndim != 2 or lab.shape != (f.shape[0],) or f.shape[0] == 0:
        raise ValueError(f"need (N, F) features and (N,) labels, got {f.shape} and {lab.shape}")
    gen = _rng(rng)
    dists = []
    for c in np.unique(lab):
        members = np.flatnonzero(lab == c)
        i, j = gen.choice(members, pairs), gen.choice(members, pairs)
        dists.append(np.linalg.norm(f[i] - f[j], axis=1))
    return float(np.concatenate(dists).mean())


# ---------------------------------------------------------------------------------------------- plausibility
class BoneLengthError(NamedTuple):
    """Deviation of bone lengths from the rest lengths, metres."""

    mean: float
    max: float


def bone_length_violation(positions, skeleton: Skeleton | Sequence[int], rest_lengths=None) -> BoneLengthError:
    """How far bones stretch or shrink away from their rest lengths.

    For every non-root joint j with parent p(j) and every frame: ``e = | ||x_j - x_p(j)||_2 - L_j |``;
    returns the mean and the maximum of e over frames and bones, in the positions' units (metres).

    Args:
        positions: (..., T, J, 3).
        skeleton: a `Skeleton` (rest lengths from its offsets unless ``rest_lengths`` is given), or a parents
            sequence (then ``rest_lengths`` is required).
        rest_lengths: optional (J,) rest length of the bone ending at each joint (the root's is ignored).
    """
    x = _poses(positions, "positions")
    parents = np.asarray(skeleton.parents if isinstance(skeleton, Skeleton) else skeleton, dtype=np.int64)
    J = x.shape[-2]
    if parents.shape != (J,):
        raise ValueError(f"{parents.shape[0]} parents for positions with {J} joints")
    if rest_lengths is None:
        if not isinstance(skeleton, Skeleton):
            raise ValueError("bone_length_violation: give rest_lengths when passing parents instead of a Skeleton")
        rest = skeleton.rest_bone_lengths.astype(np.float64)
    else:
        rest = _array(rest_lengths, "rest_lengths")
        if rest.shape != (J,):
            raise ValueError(f"rest_lengths must have shape ({J},), got {rest.shape}")
    bones = np.flatnonzero(parents >= 0)
    if bones.size == 0:
        return BoneLengthError(0.0, 0.0)
    lengths = np.linalg.norm(x[..., bones, :] - x[..., parents[bones], :], axis=-1)
    err = np.abs(lengths - rest[bones])
    return BoneLengthError(float(err.mean()), float(err.max()))


def foot_skating(positions, skeleton: Skeleton | None, fps: float, foot_joints: Sequence[str | int],
                 height_threshold: float = 0.05, up_axis: int = 1) -> float:
    """Foot skating: mean horizontal speed of a foot while it is on the ground, m/s (0 for planted feet).

    Definition. Per sequence, the ground height g is the lowest height any foot joint reaches over the clip.
    A foot joint f is in contact over the step t -> t+1 when its height is below ``g + height_threshold`` at
    both frames. Its horizontal speed over that step is ``|| h(x_f[t+1]) - h(x_f[t]) ||_2 * fps``, h dropping
    the up coordinate. The metric is the mean of that speed over all contact steps of all foot joints (and
    sequences); a clip with no contact step gives 0. Heights and thresholds are in metres.

    Args:
        positions: (..., T, J, 3) positions in metres, ``up_axis`` up (Y by the library's convention).
        skeleton: resolves joint names in ``foot_joints``; may be None when they are indices.
        fps: frames per second.
        foot_joints: names or indices of the joints that touch the ground (e.g. toes and heels).
        height_threshold: metres above the ground still counted as contact.

    Returns:
        float, m/s.
    """
    x = _poses(positions, "positions")
    if x.shape[-3] < 2:
        raise ValueError(f"foot_skating needs at least 2 frames, got {x.shape[-3]}")
    if not fps > 0:
        raise ValueError(f"fps must be positive, got {fps}")
    if len(foot_joints) == 0:
        raise ValueError("foot_skating: no foot joints given")
    idx = []
    for f in foot_joints:
        if isinstance(f, str):
            if skeleton is None:
                raise ValueError(f"foot joint {f!r} given by name but no skeleton to look it up")
            idx.append(skeleton.index(f))
        elif not 0 <= int(f) < x.shape[-2]:
            raise ValueError(f"foot joint index {f} outside 0..{x.shape[-2] - 1}")
        else:
            idx.append(int(f))
    feet = x[..., idx, :].reshape(-1, x.shape[-3], len(idx), 3)  # (B, T, F, 3)
    height = feet[..., up_axis]
    ground = height.min(axis=(1, 2), keepdims=True)
    low = height < ground + height_threshold
    contact = low[:, 1:] & low[:, :-1]  # (B, T-1, F)
    if not contact.any():
        return 0.0
    horizontal = np.delete(feet, up_axis, axis=-1)
    speed = np.linalg.norm(np.diff(horizontal, axis=1), axis=-1) * fps
    return float(speed[contact].mean())
