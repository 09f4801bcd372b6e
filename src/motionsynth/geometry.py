"""The geometry the rest of the package shares: rotations (Rodrigues), the best rotation between two point sets
(Kabsch, weighted and batched), the shortest rotation taking one direction to another (swing), and the heading
of a body (its turn about +Y).

Low on the data's path: numpy and scipy only, no skeletons, so that the skeleton, the formats, the rig, the bone
solver and the representation all use one implementation of each (issue #26)."""

from __future__ import annotations

from typing import Sequence

import numpy as np
from scipy.spatial.transform import Rotation

_ZERO = 1e-9  # a direction shorter than this says nothing (metres, or unit-free for unit vectors)


# --------------------------------------------------------------------------------------------- rotations
def rotvec_matrices(v: np.ndarray) -> np.ndarray:
    """(N, 3, 3) rotation matrices of (N, 3) rotation vectors (Rodrigues; no scipy object per call)."""
    angle = np.linalg.norm(v, axis=1)
    k = v / np.maximum(angle, 1e-12)[:, None]
    K = np.zeros(v.shape[:1] + (3, 3))
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -k[:, 2], k[:, 1], -k[:, 0]
    K[:, 1, 0], K[:, 2, 0], K[:, 2, 1] = k[:, 2], -k[:, 1], k[:, 0]
    s, c = np.sin(angle)[:, None, None], np.cos(angle)[:, None, None]
    return np.eye(3) + s * K + (1 - c) * (K @ K)


def kabsch(rest: np.ndarray, seen: np.ndarray, weights: np.ndarray | None = None) -> np.ndarray:
    """(..., 3, 3) proper rotations R minimising sum_k w_k |R rest_k - seen_k|^2 (no reflection, no translation:
    centre the points first where they need it).

    ``rest`` and ``seen`` are (..., K, 3) and broadcast against each other (one rest set for many frames: a
    (K, 3) ``rest`` and a (T, K, 3) ``seen``); ``weights`` (..., K), None for all ones. Where the points do not
    pin a rotation down (all on one line, or none) the result is one of the minimisers; `best_rotation` takes
    the swing there instead.
    """
    return _kabsch_svd(_covariance(rest, seen, weights))[0]


def best_rotation(ref: np.ndarray, cur: np.ndarray) -> np.ndarray:
    """(n, 3, 3) rotations R with R @ ref[:, k] ~ cur[:, k] for (n, R, 3) vectors: least squares over k
    (`kabsch`); where the vectors are collinear, or there is one, the shortest `swing` of the longest onto its
    match; none: identity."""
    n, R = ref.shape[:2]
    if R == 0:
        return np.broadcast_to(np.eye(3), (n, 3, 3)).copy()
    if R == 1:
        return swing(ref[:, 0], cur[:, 0])
    rot, S = _kabsch_svd(_covariance(ref, cur, None))
    degenerate = S[:, 1] < 1e-9 * np.maximum(S[:, 0], 1e-12)
    if degenerate.any():  # collinear vectors turn about their line freely: take no turn about it
        longest = np.linalg.norm(ref, axis=-1).argmax(axis=1)
        rows = np.flatnonzero(degenerate)
        rot[rows] = swing(ref[rows, longest[rows]], cur[rows, longest[rows]])
    return rot


def _covariance(rest: np.ndarray, seen: np.ndarray, weights: np.ndarray | None) -> np.ndarray:
    """(..., 3, 3) sum_k w_k rest_k seen_k^T of (..., K, 3) vectors."""
    if weights is not None:
        rest = rest * weights[..., None]
    return np.swapaxes(rest, -1, -2) @ seen


def _kabsch_svd(H: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(..., 3, 3) the rotations V D U^T of covariances H = U S V^T, D flipping the last axis where V U^T would
    be a reflection; and the (..., 3) singular values S, largest first."""
    U, S, Vt = np.linalg.svd(H)
    d = np.sign(np.linalg.det(np.swapaxes(Vt, -1, -2) @ np.swapaxes(U, -1, -2)))  # det(V U^T)
    D = np.broadcast_to(np.eye(3), H.shape).copy()
    D[..., 2, 2] = np.where(d == 0, 1.0, d)
    return np.einsum("...ji,...jk,...lk->...il", Vt, D, U), S  # V D U^T


def swing(a: np.ndarray, b: np.ndarray, sequence: bool = False) -> np.ndarray:
    """(..., 3, 3) shortest rotations taking directions ``a`` onto ``b`` ((..., 3) each, broadcast: one (3,)
    ``a`` for a (T, 3) ``b``); identity where either is zero. Where they are opposite, half a turn about an
    axis normal to ``a``.

    With ``sequence`` (``b`` (T, 3), frames in order) the rotation is continuous in time: where ``b`` is zero
    the previous frame's rotation is kept, and where it is opposite to ``a`` the axis is the previous frame's,
    so that a twist fitted on top of it does not jump.
    """
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    na, nb = np.linalg.norm(a, axis=-1), np.linalg.norm(b, axis=-1)
    au = np.where((na > _ZERO)[..., None], a / np.where(na > _ZERO, na, 1.0)[..., None], [1.0, 0.0, 0.0])
    ok = (na > _ZERO) & (nb > _ZERO)
    wide, b = np.broadcast_arrays(au, b)
    bu = np.where(ok[..., None], b / np.where(ok, nb, 1.0)[..., None], wide)  # no direction: no turn
    axis = np.cross(wide, bu)
    s = np.linalg.norm(axis, axis=-1)
    # one direction for all: a matrix-vector product (its summation order is the BVH writer's since #15)
    c = bu @ au if au.ndim == 1 else np.einsum("...i,...i->...", bu, wide)
    angle = np.arctan2(s, c)
    rotvec = np.where((s > _ZERO)[..., None], axis / np.maximum(s, 1e-12)[..., None] * angle[..., None], 0.0)
    opposite = (s <= _ZERO) & (c < 0)
    perp = np.cross(wide, np.where(np.abs(wide[..., :1]) < 0.9, [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]))
    perp /= np.linalg.norm(perp, axis=-1, keepdims=True)
    if sequence and opposite.any():  # the axis of the last frame that had one (else a's normal)
        prev = perp[0]
        for t in range(len(b)):
            if opposite[t]:
                rotvec[t] = prev * np.pi
            elif s[t] > _ZERO:
                prev = axis[t] / s[t]
    elif opposite.any():
        rotvec[opposite] = perp[opposite] * np.pi
    out = Rotation.from_rotvec(rotvec.reshape(-1, 3)).as_matrix().reshape(rotvec.shape + (3,))
    if sequence and not ok.all():  # a collapsed direction says nothing: hold the last rotation pinned down
        last = np.eye(3)
        for t in range(len(b)):
            if ok[t]:
                last = out[t]
            else:
                out[t] = last
    return out


# --------------------------------------------------------------------------------------------- heading
def rotate_about_y(positions: np.ndarray, angle: float, root: int) -> np.ndarray:
    """Rotate (T, J, 3) positions about the vertical axis through the first frame's root. (`rotate_windows` is
    the batched form; this one's matrix product is kept because training draws its windows with it, and Adam's
    first steps turn even float rounding into different weights.)"""
    c, s = np.cos(angle), np.sin(angle)
    rot = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]], np.float32)
    pivot = positions[0, root].copy()
    pivot[1] = 0.0
    return ((positions - pivot) @ rot.T + pivot).astype(np.float32)


def rotate_windows(positions: np.ndarray, angles: np.ndarray, pivots: np.ndarray) -> np.ndarray:
    """Rotate (B, T, J, 3) positions about the vertical axes through (B, 3) ground pivots by (B,) angles (the
    convention of :func:`rotate_about_y`)."""
    c = np.cos(angles).astype(np.float32)[:, None, None]
    s = np.sin(angles).astype(np.float32)[:, None, None]
    p = pivots[:, None, None, :].astype(np.float32)
    d = positions - p
    x, z = d[..., 0], d[..., 2]
    out = np.empty(d.shape, d.dtype)  # filled in place: no stacked copy
    out[..., 0], out[..., 1], out[..., 2] = c * x + s * z, d[..., 1], -s * x + c * z
    out += p
    return out.astype(np.float32, copy=False)


def across_vectors(positions: np.ndarray, mask: np.ndarray, pairs: Sequence[tuple[int, int]]
                   ) -> tuple[np.ndarray, np.ndarray]:
    """(B, T, 3) sum over ``pairs`` given at each frame of left minus right, and the (B, T) frames where its
    horizontal part is long enough to give a heading. Missing entries are never read (they may be NaN)."""
    across = np.zeros(positions.shape[:2] + (3,), np.float32)
    for left, right in pairs:
        both = (mask[..., left] & mask[..., right])[..., None]
        across += np.where(both, positions[..., left, :] - positions[..., right, :], 0.0)
    return across, np.hypot(across[..., 0], across[..., 2]) > 1e-6


def heading_angles(positions: np.ndarray, mask: np.ndarray, root: int, pairs: Sequence[tuple[int, int]]) -> np.ndarray:
    """(B,) yaw of each window: the angle of the horizontal left-minus-right vector of ``pairs`` at the first
    frame where the root and at least one pair are given (0 where there is none). Rotating by it with
    :func:`rotate_about_y` turns that vector to +x."""
    across, known = across_vectors(positions, mask, pairs)
    usable = known & mask[..., root]
    first = across[np.arange(len(across)), usable.argmax(axis=1)]
    return np.where(usable.any(axis=1), np.arctan2(first[:, 2], first[:, 0]), 0.0).astype(np.float32)
