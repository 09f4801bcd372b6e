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

__all__ = ["zero_velocity", "constant_velocity", "linear_interpolation", "nearest_neighbour",
           "nearest_window_indices"]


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


def _last_given(m: np.ndarray) -> np.ndarray:
    """(B, T, J) index of the last given frame <= t for each joint, -1 if none."""
    t = np.arange(m.shape[1])[None, :, None]
    return np.maximum.accumulate(np.where(m, t, -1), axis=1)


def _next_given(m: np.ndarray) -> np.ndarray:
    """(B, T, J) index of the first given frame >= t for each joint, T if none."""
    T = m.shape[1]
    t = np.arange(T)[None, :, None]
    return np.minimum.accumulate(np.where(m, t, T)[:, ::-1], axis=1)[:, ::-1]


def _gather(x: np.ndarray, frames: np.ndarray) -> np.ndarray:
    """x[b, frames[b, t, j], j] for every (b, t, j): (B, T, J, 3). Out-of-range frames are clipped (callers mask)."""
    idx = np.clip(frames, 0, x.shape[1] - 1)
    return np.take_along_axis(x, idx[..., None], axis=1)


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
    last, nxt = _last_given(m), _next_given(m)
    fill = _gather(xf, np.where(last >= 0, last, nxt))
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
    last, nxt = _last_given(m), _next_given(m)
    # Given frame strictly before / after each t, so that frame a's predecessor is before_t[a].
    before_t = np.concatenate([np.full((B, 1, J), -1), last[:, :-1]], axis=1)
    after_t = np.concatenate([nxt[:, 1:], np.full((B, 1, J), T)], axis=1)

    a = last
    a_prev = np.take_along_axis(before_t, np.clip(a, 0, T - 1), axis=1)
    x_a, x_ap = _gather(xf, a), _gather(xf, a_prev)
    forward_vel = np.where((a_prev >= 0)[..., None], (x_a - x_ap) / np.maximum(a - a_prev, 1)[..., None], 0.0)
    forward = x_a + (t - a)[..., None] * forward_vel

    b = nxt
    b_next = np.take_along_axis(after_t, np.clip(b, 0, T - 1), axis=1)
    x_b, x_bn = _gather(xf, b), _gather(xf, b_next)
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
    T = m.shape[1]
    t = np.arange(T)[None, :, None]
    a, b = _last_given(m), _next_given(m)
    x_a, x_b = _gather(xf, a), _gather(xf, b)
    both = (a >= 0) & (b < T)
    w = np.where(both & (b > a), (t - a) / np.maximum(b - a, 1), 0.0)[..., None]
    inside = x_a + w * (x_b - x_a)
    fill = np.where(both[..., None], inside, np.where((a >= 0)[..., None], x_a, x_b))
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
