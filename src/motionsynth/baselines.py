"""Non-learned baselines that complete a masked motion, usable wherever a model is.

Every baseline takes a motion ``x`` of shape (T, J, 3) or a batch (B, T, J, 3) and a mask of shape (T, J) or
(B, T, J) (True = given; a (T, J) mask applies to every item of a batch) and returns a full series of ``x``'s
shape and dtype whose given entries are exactly those of ``x``. Missing entries of ``x`` are never read, so
they may hold anything, NaN included. All work is vectorised over batch, time and joints.

A joint that is given at no frame of an item cannot be filled from its own history; it is placed at the
centroid of the item's other joints, frame by frame (a weak but finite guess). An item with no given entry at
all is an error: these baselines need something to copy.
"""

from __future__ import annotations

import numpy as np

from motionsynth.representation import (Representation, gather_frames, interpolate_in_time, last_given_frame,
                                         next_given_frame)

__all__ = ["zero_velocity", "constant_velocity", "linear_interpolation", "nearest_neighbour",
           "nearest_window_indices", "k_nearest_window_indices", "nearest_neighbour_shifted", "mean_offset"]


def _prepare(x, mask) -> tuple[np.ndarray, np.ndarray, bool]:
    """Validate and lift to a batch: (B, T, J, 3) float64 positions, (B, T, J) bool mask, was-unbatched flag."""
    if hasattr(x, "detach"):
        x = x.detach().cpu().numpy()
    if hasattr(mask, "detach"):
        mask = mask.detach().cpu().numpy()
    x, mask = np.asarray(x), np.asarray(mask)
    if x.ndim not in (3, 4) or x.shape[-1] != 3:
        raise ValueError(f"motion must have shape (T, J, 3) or (B, T, J, 3), got {x.shape}")
    single = x.ndim == 3
    xb = x[None] if single else x
    B, T, J, _ = xb.shape
    if mask.shape not in ((T, J), (B, T, J)):
        raise ValueError(
            f"mask shape {mask.shape} does not match motion shape {x.shape}: expected ({T}, {J})"
            + ("" if single else f" or ({B}, {T}, {J})")
        )
    if mask.dtype != bool:
        if not np.isin(mask, (0, 1)).all():
            raise ValueError(f"mask must be boolean (True = given) or 0/1, got values {np.unique(mask)[:5]}")
        mask = mask.astype(bool)
    mb = np.broadcast_to(mask, (B, T, J))
    empty = ~mb.any(axis=(1, 2))
    if empty.any():
        raise ValueError(f"mask gives no entry at all{'' if single else f' for batch item {int(np.argmax(empty))}'}; "
                         "a baseline needs given entries to copy")
    xf = xb.astype(np.float64)
    bad = mb & ~np.isfinite(xf).all(axis=-1)
    if bad.any():
        b, t, j = (int(i) for i in np.argwhere(bad)[0])
        raise ValueError(f"given entry is NaN or infinite at {'' if single else f'batch item {b}, '}frame {t}, joint {j}")
    return xf, mb, single


def _finish(m: np.ndarray, fill: np.ndarray, single: bool, like, fill_never: bool = True) -> np.ndarray:
    """Fill joints never given with the centroid of the others, copy given entries back, restore shape/dtype."""
    never = ~m.any(axis=1)  # (B, J)
    if fill_never and never.any():
        known = ~never[:, None, :, None]  # (B, 1, J, 1)
        # A never-given joint's fill was gathered from missing entries of x (maybe NaN): keep it out of the sum.
        centroid = np.where(known, fill, 0.0).sum(axis=2, keepdims=True) / known.sum(axis=2, keepdims=True)
        fill = np.where(never[:, None, :, None], centroid, fill)
    like = np.asarray(like.detach().cpu().numpy() if hasattr(like, "detach") else like)
    dtype = like.dtype if np.issubdtype(like.dtype, np.floating) else np.float64
    like_b = like[None] if single else like
    # Given entries come from the caller's array itself, not a float64 round trip: they stay bit-identical.
    out = np.where(m[..., None], like_b, fill.astype(dtype)).astype(dtype, copy=False)
    return out[0] if single else out


def zero_velocity(x, mask) -> np.ndarray:
    """Hold the last given value: each missing entry copies its joint's last given position before it, or the
    first given one after it when nothing comes before (backward prediction).

    The standard zero-velocity baseline of motion prediction (Martinez et al. 2017) and LaFAN1's "Zero-V".

    Args:
        x: (T, J, 3) or (B, T, J, 3) positions; mask: (T, J) or (B, T, J) bool, True = given.

    Returns:
        Full series, shape and dtype of ``x``, given entries unchanged.
    """
    xf, m, single = _prepare(x, mask)
    last, nxt = last_given_frame(m), next_given_frame(m)
    fill = gather_frames(xf, np.where(last >= 0, last, nxt))
    return _finish(m, fill, single, x)


def constant_velocity(x, mask) -> np.ndarray:
    """Extrapolate each joint at the velocity of its last two given frames.

    For a missing frame t of joint j with last given frame a <= t and the given frame a' < a before it:
    ``x[t] = x[a] + (t - a) (x[a] - x[a']) / (a - a')``. Where fewer than two given frames precede t (backward
    prediction, or a gap right after a single given frame) the same runs backwards from the first given frame
    b >= t and the next given frame b' > b: ``x[t] = x[b] - (b - t) (x[b'] - x[b]) / (b' - b)``. With fewer
    than two given frames on either side the nearest given value is held (zero velocity).

    Args:
        x: (T, J, 3) or (B, T, J, 3); mask: (T, J) or (B, T, J) bool, True = given.

    Returns:
        Full series, shape and dtype of ``x``, given entries unchanged.
    """
    xf, m, single = _prepare(x, mask)
    B, T, J = m.shape
    t = np.arange(T)[None, :, None]
    last, nxt = last_given_frame(m), next_given_frame(m)
    # Given frame strictly before / after each t, so that frame a's predecessor is before_t[a].
    before_t = np.concatenate([np.full((B, 1, J), -1), last[:, :-1]], axis=1)
    after_t = np.concatenate([nxt[:, 1:], np.full((B, 1, J), T)], axis=1)

    a = last
    a_prev = np.take_along_axis(before_t, np.clip(a, 0, T - 1), axis=1)
    x_a, x_ap = gather_frames(xf, a), gather_frames(xf, a_prev)
    forward_vel = np.where((a_prev >= 0)[..., None], (x_a - x_ap) / np.maximum(a - a_prev, 1)[..., None], 0.0)
    forward = x_a + (t - a)[..., None] * forward_vel

    b = nxt
    b_next = np.take_along_axis(after_t, np.clip(b, 0, T - 1), axis=1)
    x_b, x_bn = gather_frames(xf, b), gather_frames(xf, b_next)
    backward_vel = np.where((b_next < T)[..., None], (x_bn - x_b) / np.maximum(b_next - b, 1)[..., None], 0.0)
    backward = x_b - (b - t)[..., None] * backward_vel

    use_forward = (a >= 0) & (a_prev >= 0)
    use_backward = ~use_forward & (b < T) & (b_next < T)
    hold = np.where((a >= 0)[..., None], x_a, x_b)
    fill = np.where(use_forward[..., None], forward, np.where(use_backward[..., None], backward, hold))
    return _finish(m, fill, single, x)


def linear_interpolation(x, mask) -> np.ndarray:
    """Interpolate each joint linearly in time between its given frames, holding the ends.

    For a missing frame t of joint j between given frames a < t < b:
    ``x[t] = x[a] + (t - a) / (b - a) (x[b] - x[a])``; before the first / after the last given frame the
    nearest given value is held. This is LaFAN1's interpolation baseline on positions (it interpolates the
    root position and slerps rotations; on joint positions both become this), and the temporal baseline for
    completion and spatio-temporal recovery.

    Args:
        x: (T, J, 3) or (B, T, J, 3); mask: (T, J) or (B, T, J) bool, True = given.

    Returns:
        Full series, shape and dtype of ``x``, given entries unchanged.
    """
    xf, m, single = _prepare(x, mask)
    fill = interpolate_in_time(xf, m)
    return _finish(m, fill, single, x)


def nearest_window_indices(x, mask, train_windows, chunk: int = 256) -> np.ndarray:
    """Index of the training window closest to each motion on its given entries.

    ``n* = argmin_n sum over given (t, j) of || x[t, j] - w_n[t, j] ||_2^2`` (first index on ties).

    Args:
        x: (T, J, 3) or (B, T, J, 3); mask: (T, J) or (B, T, J) bool, True = given.
        train_windows: (N, T, J, 3) in the same representation as ``x`` (e.g. both root-relative).
        chunk: windows compared at a time; memory grows as chunk * T * J * 3 float64.

    Returns:
        (B,) int array ((1,) for an unbatched motion).
    """
    xf, m, _ = _prepare(x, mask)
    w = np.asarray(train_windows.detach().cpu().numpy() if hasattr(train_windows, "detach") else train_windows)
    if w.ndim != 4 or w.shape[1:] != xf.shape[1:]:
        raise ValueError(f"train_windows must have shape (N, {', '.join(map(str, xf.shape[1:]))}), got {w.shape}")
    if w.shape[0] == 0:
        raise ValueError("train_windows is empty")
    B = xf.shape[0]
    weight = np.repeat(m[..., None], 3, axis=-1).reshape(B, -1).astype(np.float64)  # (B, D)
    given = np.where(weight > 0, xf.reshape(B, -1), 0.0)  # missing entries of x may be NaN
    best_d, best_i = np.full(B, np.inf), np.zeros(B, dtype=np.int64)
    for start in range(0, w.shape[0], chunk):
        wc = w[start:start + chunk].reshape(-1, given.shape[1]).astype(np.float64)
        # sum m (x - w)^2 = sum m x^2 - 2 (m x) . w + m . w^2; the first term is the same for every window.
        d = (wc ** 2) @ weight.T - 2.0 * wc @ given.T  # (chunk, B)
        i = d.argmin(axis=0)
        d_min = d[i, np.arange(B)]
        better = d_min < best_d
        best_d[better], best_i[better] = d_min[better], start + i[better]
    return best_i


def k_nearest_window_indices(x: np.ndarray, train_windows: np.ndarray, k: int, chunk: int = 64) -> np.ndarray:
    """Indices of the ``k`` training windows closest to each motion over every entry, nearest first.

    The unmasked, top-k twin of `nearest_window_indices` (a stochastic baseline takes the futures of several
    windows whose histories are nearest): squared L2 over all numbers, computed exactly (``scipy``'s ``cdist``)
    ``chunk`` motions at a time.

    Args:
        x: (B, ...) motions; train_windows: (N, ...) of the same trailing shape.
        k: neighbours per motion (at most N).

    Returns:
        (B, min(k, N)) int array.
    """
    from scipy.spatial.distance import cdist

    a, b = x.reshape(len(x), -1), train_windows.reshape(len(train_windows), -1)
    k = min(k, len(b))
    out = []
    for i in range(0, len(a), chunk):
        d = cdist(a[i:i + chunk], b, "sqeuclidean")
        idx = np.argpartition(d, k - 1, axis=1)[:, :k]
        order = np.take_along_axis(d, idx, axis=1).argsort(axis=1)
        out.append(np.take_along_axis(idx, order, axis=1))
    return np.concatenate(out)


def nearest_neighbour(x, mask, train_windows, chunk: int = 256) -> np.ndarray:
    """Complete each motion with the training window closest on the given entries (`nearest_window_indices`).

    The missing entries are copied from that window; given entries are kept. Comparison runs ``chunk``
    windows at a time, so 10k windows of 128 frames x 38 joints need about 60 MB of work space
    (besides the windows themselves).

    Args:
        x: (T, J, 3) or (B, T, J, 3); mask: (T, J) or (B, T, J) bool, True = given;
        train_windows: (N, T, J, 3) in the representation of ``x``.

    Returns:
        Full series, shape and dtype of ``x``, given entries unchanged.
    """
    xf, m, single = _prepare(x, mask)
    idx = nearest_window_indices(x, mask, train_windows, chunk=chunk)
    w = np.asarray(train_windows.detach().cpu().numpy() if hasattr(train_windows, "detach") else train_windows)
    fill = w[idx].astype(np.float64)
    return _finish(m, fill, single, x, fill_never=False)  # the window supplies never-given joints too


def nearest_neighbour_shifted(x: np.ndarray, mask: np.ndarray, pool: np.ndarray, chunk: int = 256) -> np.ndarray:
    """`nearest_neighbour` that also slides each candidate window on the ground.

    For each motion, ``argmin over n`` of ``sum over given (t, j) of || x - (w_n + s) ||^2`` with
    ``s = (s_x, 0, s_z)`` a horizontal shift (closed form: the mean horizontal offset over the given entries),
    then the missing entries come from ``w_n + s``. Global positions need this: a test clip and a training clip
    rarely stand on the same spot.

    Args:
        x: (B, T, J, 3); mask: (B, T, J) bool, True = given; pool: (N, T, J, 3).
    Returns:
        (B, T, J, 3) float32, given entries of ``x`` kept.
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


def mean_offset(x, mask, representation: Representation) -> np.ndarray:
    """The representation's base as a baseline: missing entries interpolated in time between each joint's given
    frames, and each joint given at no frame hung from its parent at its mean offset (the training data's),
    turned frame by frame with the body's heading (`Representation.encode`). The strong simple answer to limb
    repair: a residual model that only returns its base scores exactly this.

    Args:
        x: (T, J, 3) or (B, T, J, 3); mask: (T, J) or (B, T, J) bool, True = given.
        representation: a checkpoint's representation (``synth.representation``), fitted on its training data.
    Returns:
        Full series, shape and dtype of ``x``, given entries unchanged.
    """
    xf, m, single = _prepare(x, mask)
    positions = np.where(m[..., None], xf, 0.0).astype(np.float32)
    _, base, _ = representation.encode(positions, m)
    fill = representation.decode(base, positions, m).astype(np.float64)
    return _finish(m, fill, single, x, fill_never=False)
