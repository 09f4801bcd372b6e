"""Readers and writers of motion files; every reader returns a canonical :class:`~motionsynth.motion.Motion`.

======================  =========================================  ==========================================
format                  read                                       write
======================  =========================================  ==========================================
BVH                     :func:`~motionsynth.formats.bvh.read_bvh`  :func:`~motionsynth.formats.bvh.write_bvh`
CMU-Mocap exp-map .txt  :func:`read_cmu_expmap` (117 columns)
H3.6M exp-map .txt      :func:`~motionsynth.formats.h36m.read_h36m` (99 columns)
.npz / .npy positions   :func:`~motionsynth.formats.arrays.read_arrays`  :func:`~motionsynth.formats.arrays.write_npz`
AMASS .npz (SMPL-H/X)   :func:`~motionsynth.formats.amass.read_amass` (``body_model=``)
======================  =========================================  ==========================================

:func:`load` picks the reader by suffix and content, :func:`save` the writer by suffix, and
:func:`load_directory` reads a whole folder, reporting every file it could not read.
"""

from __future__ import annotations

import inspect
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterator

from motionsynth.errors import MotionsynthError
from motionsynth.formats.expmap import CMU_FPS, CMU_SKELETON, FormatError, read_cmu_expmap
from motionsynth.motion import Motion

__all__ = ["FormatError", "read_cmu_expmap", "CMU_SKELETON", "CMU_FPS", "load", "load_directory", "save",
           "LoadReport", "detect_format", "FORMATS", "MOTION_SUFFIXES"]

#: Format names accepted by :func:`load`.
FORMATS = ("bvh", "cmu-expmap", "h36m-expmap", "npz", "npy", "amass")
#: File suffixes :func:`load_directory` treats as motion files.
MOTION_SUFFIXES = (".bvh", ".txt", ".npz", ".npy")
_CMU_COLUMNS, _H36M_COLUMNS = 117, 99


def detect_format(path: str | Path) -> str:
    """The format of a motion file, by suffix, and for ``.txt`` by the number of columns (117 CMU, 99 H3.6M); an
    ``.npz`` holding AMASS entries (``poses`` and ``trans``, or a subject's ``shape.npz``) is ``amass``.

    Raises:
        FormatError: the suffix is unknown or a ``.txt`` file is not a table of 117 or 99 columns.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".bvh":
        return "bvh"
    if suffix == ".npz":
        from motionsynth.formats.amass import is_amass_npz

        return "amass" if is_amass_npz(path) else "npz"
    if suffix == ".npy":
        return "npy"
    if suffix == ".txt":
        with open(path, "r", encoding="utf-8-sig", errors="replace") as f:  # -sig: skip a byte-order mark
            for lineno, line in enumerate(f, start=1):
                if line.strip():
                    break
            else:
                raise FormatError(f"{path}: empty file")
        fields = [x for x in line.replace("\t", ",").split(",") if x.strip()]
        try:
            [float(x) for x in fields]
        except ValueError:
            raise FormatError(f"{path}: line {lineno} is not comma-separated numbers, so not an exp-map motion "
                              "table") from None
        if len(fields) == _CMU_COLUMNS:
            return "cmu-expmap"
        if len(fields) == _H36M_COLUMNS:
            return "h36m-expmap"
        raise FormatError(f"{path}: line {lineno} has {len(fields)} columns; exp-map tables have 117 (CMU-Mocap, "
                          f"38 joints) or 99 (Human3.6M, 32 joints)")
    raise FormatError(f"{path}: unknown motion file type {suffix or '(no suffix)'!r}; readable are .bvh, .txt "
                      "(CMU / H3.6M exp-map), .npz, .npy")


def _reader(fmt: str) -> Callable[..., Motion]:
    if fmt == "bvh":
        from motionsynth.formats.bvh import read_bvh

        return read_bvh
    if fmt == "cmu-expmap":
        return read_cmu_expmap
    if fmt == "h36m-expmap":
        from motionsynth.formats.h36m import read_h36m

        return read_h36m
    if fmt in ("npz", "npy"):
        from motionsynth.formats.arrays import read_arrays

        return read_arrays
    if fmt == "amass":
        from motionsynth.formats.amass import read_amass

        return read_amass
    raise FormatError(f"unknown format {fmt!r}; known: {', '.join(FORMATS)}")


def load(path: str | Path, format: str | None = None, **kw: Any) -> Motion:
    """Read any supported motion file.

    Args:
        path: the file.
        format: one of :data:`FORMATS`, default detected by :func:`detect_format`.
        **kw: passed to the reader (e.g. ``unit=``/``up=`` for BVH, ``skeleton=``/``fps=`` for arrays,
            ``action=`` for exp-map tables, ``body_model=`` for AMASS, where it is required).
    """
    path = Path(path).expanduser()
    try:
        exists = path.exists()
    except OSError as e:  # e.g. a name longer than the system allows
        raise FormatError(f"{path}: {e.strerror or e}") from None
    if not exists:
        raise FileNotFoundError(f"{path}: no such file")
    if path.is_dir():
        raise IsADirectoryError(f"{path} is a folder: use load_directory (CLI: inspect/export take files and "
                                "folders)")
    fmt = format or detect_format(path)
    if kw.get("body_model") is not None and fmt != "amass":
        raise FormatError(f"{path}: body_model= applies to AMASS .npz clips; this file reads as {fmt}")
    kw = {k: v for k, v in kw.items() if not (k == "body_model" and v is None)}
    reader = _reader(fmt)
    try:
        return reader(path, **kw)
    except (FileNotFoundError, IsADirectoryError):
        raise
    except OSError as e:  # unreadable (permissions, I/O): the user's file, one line
        raise FormatError(f"{path}: cannot read the file ({e.strerror or e})") from None


@dataclass
class LoadReport:
    """What :func:`load_directory` read: the motions, and every file it did not read with the reason.

    Unpacks as ``motions, skipped = load_directory(folder)``.
    """

    root: Path
    motions: list[Motion] = field(default_factory=list)
    skipped: list[tuple[Path, str]] = field(default_factory=list)

    def __iter__(self) -> Iterator[Any]:
        return iter((self.motions, self.skipped))

    @property
    def num_frames(self) -> int:
        return sum(m.num_frames for m in self.motions)


def load_directory(path: str | Path, format: str | None = None, progress: bool = True, **kw: Any) -> LoadReport:
    """Read every motion file below a folder (recursively, in sorted order).

    Files with a motion suffix (:data:`MOTION_SUFFIXES`) that fail to read are skipped with the reason; every
    other file is skipped as "not a motion file", except the JSON label files that sit beside BVH clips
    (``clip.json``, Bandai-Namco's, and ``clip.labels.json``, the writer's: they are read with the clip).
    Nothing is dropped silently.

    Args:
        path: the folder.
        format: force one reader for every file (default: detect per file).
        progress: show a tqdm progress bar on stderr (when it is a terminal).
        **kw: passed to every reader that takes them (``skeleton=`` and ``fps=`` reach only the array reader).
    """
    root = Path(path).expanduser()
    if not root.is_dir():
        raise FileNotFoundError(f"{root}: not a folder")
    files = sorted(p for p in root.rglob("*") if p.is_file())
    report = LoadReport(root)
    candidates = []
    for f in files:
        if f.suffix.lower() in MOTION_SUFFIXES:
            candidates.append(f)
        elif f.suffix.lower() == ".json" and f.with_suffix(".bvh").is_file():
            continue  # a clip's label file: formats.bandai.labels reads it
        elif f.name.lower().endswith(".labels.json") and f.with_name(f.name[:-len(".labels.json")] + ".bvh").is_file():
            continue  # the labels write_bvh keeps beside a BVH file: read_bvh reads them
        else:
            report.skipped.append((f, f"not a motion file ({f.suffix or 'no suffix'}; readable are "
                                      f"{', '.join(MOTION_SUFFIXES)})"))
    iterator = candidates
    if progress:
        from tqdm import tqdm

        iterator = tqdm(candidates, desc=f"reading {root.name or root}", unit="file", file=sys.stderr,
                        disable=None)
    for f in iterator:
        try:
            fmt = format or detect_format(f)
            accepted = inspect.signature(_reader(fmt)).parameters
            report.motions.append(load(f, format=fmt, **{k: v for k, v in kw.items() if k in accepted}))
        except (MotionsynthError, ValueError, OSError) as e:
            reason = str(e)
            if reason.startswith(str(f)):  # the messages name the file already; keep what follows
                reason = reason[len(str(f)):].lstrip(": ")
            report.skipped.append((f, reason))
    report.skipped.sort(key=lambda item: item[0])
    return report


def save(motion: Motion, path: str | Path, **kw: Any) -> Path:
    """Write a motion by suffix: ``.bvh`` (:func:`~motionsynth.formats.bvh.write_bvh`) or ``.npz``
    (:func:`~motionsynth.formats.arrays.write_npz`); ``**kw`` goes to the writer."""
    path = Path(path).expanduser()
    suffix = path.suffix.lower()
    if suffix == ".bvh":
        from motionsynth.formats.bvh import write_bvh

        return write_bvh(motion, path, **kw)
    if suffix == ".npz":
        from motionsynth.formats.arrays import write_npz

        return write_npz(motion, path, **kw)
    raise ValueError(f"{path}: can write .bvh or .npz, not {suffix or '(no suffix)'!r}")
