"""The canonical motion: joint positions in metres, right-handed, Y up, with skeleton and frame rate.

Every reader in :mod:`motionsynth.formats` produces a `Motion` and every writer consumes one, so the rest
of the library never sees a file format.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from motionsynth.errors import MotionError
from motionsynth.skeleton import Skeleton

#: The frame rates a motion file may declare: a frame every 100 s up to 10 kHz (motion capture runs at 30-1000
#: Hz). Anything outside is a corrupt header (``Frame Time: 1e-300``), not a motion.
MIN_FPS, MAX_FPS = 0.01, 10_000.0


def check_frame_rate(fps: object, where: str, error: type[Exception] = MotionError) -> float:
    """``fps`` as a float if it is a finite number of frames per second within [MIN_FPS, MAX_FPS], else an
    ``error`` (a `MotionError` by default; readers pass `FormatError`) whose message starts with ``where``, the
    file and the line or field that gave the rate."""
    if isinstance(fps, (bool, np.bool_)) or not isinstance(fps, (int, float, np.integer, np.floating)):
        raise error(f"{where}: the frame rate must be a number of frames per second, got {fps!r}")
    value = float(fps)
    if not np.isfinite(value) or value <= 0:
        raise error(f"{where}: the frame rate must be a positive number of frames per second, got {fps!r}")
    if not MIN_FPS <= value <= MAX_FPS:
        raise error(f"{where}: a frame rate of {value:g} fps is outside {MIN_FPS:g}-{MAX_FPS:g} fps; the file "
                          "is corrupt or its frame rate is in other units")
    return value



@dataclass(eq=False)
class Motion:
    """A motion clip.

    Attributes:
        positions: (T, J, 3) float32 joint positions, metres, right-handed, Y up.
        skeleton: the kinematic tree the positions belong to (J joints).
        fps: frames per second.
        labels: optional labels, e.g. ``{"action": "walking", "style": "elderly"}``.
        source: the file it was read from, if any.
        format: the reader that produced it (``"bvh"``, ``"cmu-expmap"``, ...), if any.
        extras: reader-specific records that writers may use, e.g. ``"bvh_hierarchy"`` (the parsed BVH layout).
    """

    positions: np.ndarray
    skeleton: Skeleton
    fps: float
    labels: dict[str, str] = field(default_factory=dict)
    source: str | None = None
    format: str | None = None
    extras: dict[str, Any] = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        self.positions = np.asarray(self.positions, dtype=np.float32)
        where = f" ({self.source})" if self.source else ""
        if self.positions.ndim != 3 or self.positions.shape[2] != 3:
            raise MotionError(f"positions must have shape (T, J, 3), got {self.positions.shape}{where}")
        if self.positions.shape[1] != self.skeleton.num_joints:
            raise MotionError(
                f"positions have {self.positions.shape[1]} joints but skeleton {self.skeleton.name!r} has "
                f"{self.skeleton.num_joints}{where}"
            )
        if not np.isfinite(self.positions).all():
            frame = int(np.argwhere(~np.isfinite(self.positions))[0, 0])
            raise MotionError(f"positions hold NaN or infinite values, first at frame {frame}{where}")
        if not (np.isfinite(self.fps) and self.fps > 0):
            raise MotionError(f"frame rate must be positive, got {self.fps}{where}")
        self.fps = float(self.fps)
        self.labels = {str(k): str(v) for k, v in self.labels.items()}

    @property
    def num_frames(self) -> int:
        return self.positions.shape[0]

    @property
    def num_joints(self) -> int:
        return self.positions.shape[1]

    @property
    def duration(self) -> float:
        """Seconds covered by the frames."""
        return self.num_frames / self.fps

    @property
    def root_trajectory(self) -> np.ndarray:
        """(T, 3) position of the root joint."""
        return self.positions[:, self.skeleton.root]

    def __len__(self) -> int:
        return self.num_frames

    def __getitem__(self, frames: slice) -> "Motion":
        """A sub-clip over a slice of frames (same skeleton, labels and rate)."""
        if not isinstance(frames, slice):
            raise TypeError("index a Motion with a slice of frames, e.g. motion[10:50]")
        return replace(self, positions=self.positions[frames].copy(), labels=dict(self.labels))

    def with_positions(self, positions: np.ndarray) -> "Motion":
        return replace(self, positions=positions, labels=dict(self.labels))

    def resample(self, fps: float) -> "Motion":
        """The same motion at another frame rate.

        Integer down-sampling ratios (120 -> 30 Hz, 50 -> 10 Hz) take every k-th frame, as the published
        loaders do; other ratios interpolate linearly in time.
        """
        if fps <= 0:
            raise MotionError(f"target frame rate must be positive, got {fps}")
        ratio = self.fps / fps
        if abs(ratio - round(ratio)) < 1e-6 and round(ratio) >= 1:
            return replace(self, positions=self.positions[:: int(round(ratio))].copy(), fps=float(fps),
                           labels=dict(self.labels))
        t_src = np.arange(self.num_frames) / self.fps
        n = max(1, int(np.floor(t_src[-1] * fps + 1e-9)) + 1)
        t_dst = np.arange(n) / fps
        flat = self.positions.reshape(self.num_frames, -1)
        out = np.stack([np.interp(t_dst, t_src, flat[:, c]) for c in range(flat.shape[1])], axis=1)
        return replace(self, positions=out.reshape(n, self.num_joints, 3).astype(np.float32), fps=float(fps),
                       labels=dict(self.labels))

    def bone_length_drift(self) -> float:
        """Largest change over time of any bone length, metres (0 for a rigid skeleton)."""
        lengths = self.skeleton.bone_lengths(self.positions)
        return float((lengths.max(axis=0) - lengths.min(axis=0)).max())

    def summary(self) -> dict[str, Any]:
        return {
            "source": self.source,
            "format": self.format,
            "skeleton": self.skeleton.name,
            "frames": self.num_frames,
            "fps": self.fps,
            "duration_s": round(self.duration, 3),
            "joints": self.num_joints,
            "labels": dict(self.labels),
        }

    def __repr__(self) -> str:
        lab = f", labels={self.labels}" if self.labels else ""
        return (f"Motion({self.num_frames} frames @ {self.fps:g} fps, {self.num_joints} joints "
                f"[{self.skeleton.name}]{lab})")


def as_path(path: str | Path) -> Path:
    return Path(path).expanduser()
