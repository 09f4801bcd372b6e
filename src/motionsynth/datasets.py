"""Training and test data: which clips, at which frame rate, cut into fixed-length windows.

The windows are joint positions in metres; `motionsynth.representation` turns them into what the model reads.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

from motionsynth.errors import DatasetError
from motionsynth.formats import bandai
from motionsynth.motion import Motion
from motionsynth.paths import DataRootError, dataset_dir
from motionsynth.geometry import rotate_about_y
from motionsynth.skeleton import Skeleton, side_swapped


# --------------------------------------------------------------------------------------------- descriptions
@dataclass(frozen=True)
class DatasetInfo:
    """One named dataset: its folder under the data root, the files of each split, and the frame rate the model
    uses it at. Training, evaluation, the demo and the editor all read the splits from here."""

    name: str  # the name of ``--data`` (cmu, bandai, h36m, h36m-mao, h36m-dlow, amass)
    folder: str  # its folder under the data root
    title: str
    fps: float  # the model's rate for it
    split_rule: str  # the split, in words

    def files(self, split: str, data_root: str | Path | None = None) -> list[Path]:
        """The split's clip files, sorted."""
        _check_split(split)
        root = dataset_dir(self.folder, data_root)
        if self.name == "cmu":
            return sorted((root / split).glob("*/*.txt"))
        if self.name == "bandai":
            return [f for f in sorted((root / "data").glob("*.bvh")) if self.split_of(f) == split]
        if self.name == "amass":
            return amass_files(root, split)
        return [f for s in H36M_SPLITS[self.name][split == "test"] for f in sorted((root / s).glob("*.txt"))]

    def split_of(self, path: str | Path) -> str | None:
        """``train`` or ``test`` for one of this dataset's files, None for a file it does not name."""
        path = Path(path)
        if self.name == "cmu":
            return path.parent.parent.name if path.parent.parent.name in ("train", "test") else None
        if self.name == "bandai":
            clip = bandai.parse_name(path)
            return None if clip is None else ("test" if clip.take in BANDAI_TEST_TAKES else "train")
        if self.name == "amass":
            return _amass_split(path.parent.parent.name)
        train, test = H36M_SPLITS[self.name]
        subject = path.parent.name
        return "test" if subject in test else "train" if subject in train else None


#: Published Human3.6M split of the prediction benchmarks (Martinez et al.): S5 is the test subject.
H36M_TRAIN_SUBJECTS = ("S1", "S6", "S7", "S8", "S9", "S11")
H36M_TEST_SUBJECTS = ("S5",)
#: (train, test) subjects of each Human3.6M dataset: the paper's (Martinez et al.'s split); Mao et al.'s
#: deterministic protocol (utils/h36motion3d.py of wei-mao-2019/HisRepItself: S1, S6-S9 train, S11 validation,
#: S5 test); DLow's stochastic one (motion_pred/utils/dataset_h36m.py of Khrylx/DLow: S1, S5-S8 train, S9 and S11
#: test).
H36M_SPLITS = {"h36m": (H36M_TRAIN_SUBJECTS, H36M_TEST_SUBJECTS),
               "h36m-mao": (("S1", "S6", "S7", "S8", "S9"), ("S5",)),
               "h36m-dlow": (("S1", "S5", "S6", "S7", "S8"), ("S9", "S11"))}
#: The AMASS split of Mao et al. 2020 (utils/amass3d.py of wei-mao-2019/HisRepItself), by the sub-dataset names of
#: the AMASS release they used; `AMASS_ALIASES` gives today's download names of the renamed ones.
AMASS_TRAIN = ("CMU", "MPI_Limits", "TotalCapture", "Eyes_Japan_Dataset", "KIT", "EKUT", "TCD_handMocap", "ACCAD")
AMASS_VALIDATION = ("HumanEva", "MPI_HDM05", "SFU", "MPI_mosh")  # their validation split: in neither of ours
AMASS_TEST = ("BioMotionLab_NTroje",)
AMASS_ALIASES = {"MPI_Limits": "PosePrior", "Eyes_Japan_Dataset": "EyesJapanDataset", "TCD_handMocap": "TCDHands",
                 "MPI_HDM05": "HDM05", "MPI_mosh": "MoSh", "BioMotionLab_NTroje": "BMLrub"}
#: Fixed Bandai-Namco split: takes 001-006 of every (content, style) pair train, 007-008 test.
BANDAI_TEST_TAKES = (7, 8)
DATASETS = {d.name: d for d in (
    # every 2nd frame of the 120 Hz files, as the published loaders take them
    DatasetInfo("cmu", "cmu_mocap", "CMU-Mocap", 60.0, "the benchmark's own train/ and test/ folders"),
    DatasetInfo("bandai", "bandai_namco_2", "Bandai-Namco-Research-Motiondataset-2", 30.0,
                "takes 001-006 of every content and style train, 007-008 test"),
    # 50 Hz / 5, as the paper
    DatasetInfo("h36m", "h36m", "Human3.6M", 10.0, "S5 tests; S1, S6, S7, S8, S9, S11 train"),
    # every 2nd frame, root translation and rotation removed, as Mao et al.'s loader trains and tests
    DatasetInfo("h36m-mao", "h36m", "Human3.6M, Mao et al.'s prediction data (root removed)", 25.0,
                "S5 tests; S1, S6, S7, S8, S9 train (S11 is HisRepItself's validation subject)"),
    # every frame, as DLow
    DatasetInfo("h36m-dlow", "h36m", "Human3.6M, DLow's split", 50.0, "S9 and S11 test; S1, S5, S6, S7, S8 train"),
    # the rate of Mao et al.'s AMASS protocol (they take every int(rate // 25)-th frame; we resample to 25 exactly)
    DatasetInfo("amass", "amass", "AMASS", 25.0,
                "Mao et al. 2020: " + ", ".join(AMASS_TRAIN) + " train; " + ", ".join(AMASS_TEST) + " tests; "
                + ", ".join(AMASS_VALIDATION) + " (their validation) unused"),
)}
#: Frame rate each named dataset is used at by the model.
DATASET_FPS = {name: d.fps for name, d in DATASETS.items()}


def _check_split(split: str) -> None:
    if split not in ("train", "test"):
        raise DatasetError(f"split must be 'train' or 'test', got {split!r}")


def _amass_split(subset: str) -> str | None:
    for split, names in (("train", AMASS_TRAIN), ("test", AMASS_TEST)):
        if subset in names or subset in (AMASS_ALIASES.get(n) for n in names):
            return split
    return None


def amass_files(root: str | Path, split: str) -> list[Path]:
    """The clips of an AMASS split under its folder (``<root>/<sub-dataset>/<subject>/*.npz``, under either name
    of a renamed sub-dataset; the subjects' ``shape.npz`` files are not clips), sorted."""
    _check_split(split)
    root = Path(root)
    return sorted(f for d in sorted(root.iterdir()) if d.is_dir() and _amass_split(d.name) == split
                  for f in d.glob("*/*.npz") if f.name != "shape.npz")


# --------------------------------------------------------------------------------------------- clip loading
def dataset_name(spec: str) -> str:
    """``cmu``, ``bandai``, ``h36m``, ``bvh:DIR``, ``npz:DIR``, ``amass[:DIR][?body_model=PATH]`` -> the short name
    used for rates and records."""
    return spec.split("?", 1)[0].split(":", 1)[0]


def load_clips(spec: str, split: str = "train", data_root: str | Path | None = None,
               body_model: str | Path | None = None) -> list[Motion]:
    """Every clip of a dataset split, read into canonical motions at the file's own frame rate.

    Args:
        spec: ``cmu`` | ``bandai`` | ``h36m`` | ``h36m-mao`` | ``h36m-dlow`` | ``amass`` (folders of the data root,
            see `DATASETS`) or ``bvh:DIR`` | ``npz:DIR`` (a user's own folder; files whose name contains ``test``
            form the test split, or a ``test/`` sub-folder). ``amass:DIR`` reads an AMASS folder elsewhere, and
            ``amass...?body_model=PATH`` names the body model in the spec itself (as training records it).
        split: ``train`` or ``test``.
        data_root: the folder holding ``cmu_mocap/``, ``bandai_namco_2/``, ``h36m/`` (default $MOTIONSYNTH_DATA).
        body_model: AMASS: the SMPL-H / SMPL-X model file (or folder), `motionsynth.formats.amass.read_amass`.
    """
    _check_split(split)
    spec, _, options = spec.partition("?")
    kind, _, folder = spec.partition(":")
    if kind == "amass":
        for option in filter(None, options.split("&")):
            key, _, value = option.partition("=")
            if key != "body_model" or not value:
                raise DatasetError(f"{spec}?{options}: unknown option {option!r}; amass takes ?body_model=PATH")
            body_model = value if body_model is None else body_model
        from motionsynth.formats.amass import read_amass

        root = Path(folder).expanduser() if folder else dataset_dir("amass", data_root)
        if not root.is_dir():
            raise DataRootError(f"{root}: not a folder (expected AMASS sub-dataset folders such as ACCAD/, CMU/)")
        files = amass_files(root, split)
        if not files:
            wanted = AMASS_TRAIN if split == "train" else AMASS_TEST
            raise DataRootError(f"no AMASS {split} clips under {root}: looked for <sub-dataset>/<subject>/*.npz in "
                                f"{', '.join(wanted)} (or their current names); it holds "
                                f"{', '.join(sorted(p.name for p in root.iterdir() if p.is_dir())) or 'nothing'}")
        return [read_amass(f, body_model=body_model) for f in files]
    if options:
        raise DatasetError(f"{spec}?{options}: only amass takes options (?body_model=PATH)")
    if kind == "cmu":
        from motionsynth.formats.expmap import read_cmu_expmap

        files = DATASETS["cmu"].files(split, data_root)
        if not files:
            raise DataRootError(f"no CMU-Mocap files under {dataset_dir('cmu_mocap', data_root) / split}")
        clips = [read_cmu_expmap(f)[1:] for f in files]  # frame 0 of every file is a rest (T) pose
        for clip in clips:  # walking_extra holds more walking: one action label, the folder kept as "subset"
            if clip.labels.get("action") == "walking_extra":
                clip.labels.update(action="walking", subset="walking_extra")
        return clips
    if kind == "bandai":
        from motionsynth.formats.bvh import read_bvh

        files = DATASETS["bandai"].files(split, data_root)
        if not files:
            raise DataRootError(f"no {split} BVH files under {dataset_dir('bandai_namco_2', data_root) / 'data'}")
        return [read_bvh(f) for f in files]
    if kind in H36M_SPLITS:
        from motionsynth.formats.h36m import read_h36m_dir

        subjects = H36M_SPLITS[kind][split == "test"]
        return read_h36m_dir(dataset_dir("h36m", data_root), subjects=subjects,
                             root_mode="zero" if kind == "h36m-mao" else "trajectory")
    if kind in ("bvh", "npz"):
        if not folder:
            raise DatasetError(f"{kind}: needs a folder, e.g. --data {kind}:/path/to/clips")
        from motionsynth.formats import load_directory

        report = load_directory(Path(folder).expanduser())
        if report.skipped:
            for path, why in report.skipped:
                print(f"skipped {path}: {why}")
        motions = [m for m in report.motions if _is_test_file(m.source) == (split == "test")]
        if not motions:
            raise DatasetError(f"{spec}: no {split} clips (test clips have 'test' in their path)")
        return motions
    raise DatasetError(f"unknown dataset {spec!r}: use cmu, bandai, h36m, h36m-mao, h36m-dlow, amass[:DIR], bvh:DIR "
                       "or npz:DIR")


def _is_test_file(source: str | None) -> bool:
    return bool(source) and "test" in Path(source).as_posix().lower()


# --------------------------------------------------------------------------------------------- windows
class WindowDataset:
    """Clips resampled to one frame rate, from which fixed-length windows are drawn.

    Random windows (training) pick a clip with probability proportional to its number of windows, a random
    start, and a random rotation about the vertical axis (global orientation is part of the representation, so
    the model should see every heading). Clips shorter than the window are skipped and reported.
    """

    def __init__(self, clips: Sequence[Motion], fps: float, window: int, labels: dict[str, list[str]] | None = None,
                 root: int | None = None):
        if not clips:
            raise DatasetError("no clips to build windows from")
        self.fps, self.window = float(fps), int(window)
        self.skeleton: Skeleton = clips[0].skeleton
        self.root = trajectory_joint(clips) if root is None else root
        resampled, self.skipped = [], []
        for clip in clips:
            if not clip.skeleton.same_structure(self.skeleton):
                raise DatasetError(f"{clip.source}: skeleton {clip.skeleton.name!r} differs from "
                                   f"{self.skeleton.name!r} of the first clip")
            r = clip.resample(fps) if abs(clip.fps - fps) > 1e-6 else clip
            (resampled if r.num_frames >= window else self.skipped).append(r)
        if not resampled:
            raise DatasetError(f"every clip is shorter than the window of {window} frames at {fps:g} fps")
        self.clips = resampled
        self.labels = labels if labels is not None else collect_labels(self.clips)
        self._counts = np.array([c.num_frames - window + 1 for c in self.clips])
        self._p = self._counts / self._counts.sum()

    def __len__(self) -> int:
        return len(self.clips)

    @property
    def num_windows(self) -> int:
        return int(self._counts.sum())

    def label_indices(self, clip: Motion) -> dict[str, int]:
        """Label name -> index (``-1`` when the clip lacks a label or it is unknown to the dataset)."""
        return {k: (names.index(clip.labels[k]) if clip.labels.get(k) in names else -1)
                for k, names in self.labels.items()}

    def sample(self, batch: int, rng: np.random.Generator, rotate: bool = True, mirror: float = 0.0
               ) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        """(B, T, J, 3) random windows and their label indices {"action": (B,), "style": (B,)}; with ``mirror``
        > 0 that share of the windows is mirrored left to right (`mirrored`)."""
        clip_idx = rng.choice(len(self.clips), size=batch, p=self._p)
        starts = (rng.random(batch) * self._counts[clip_idx]).astype(np.int64)
        yaw = rng.uniform(-np.pi, np.pi, size=batch) if rotate else np.zeros(batch)
        out = np.empty((batch, self.window, self.skeleton.num_joints, 3), np.float32)
        labels = {k: np.empty(batch, np.int64) for k in self.labels}
        for b, (c, s) in enumerate(zip(clip_idx, starts)):
            out[b] = rotate_about_y(self.clips[c].positions[s : s + self.window], yaw[b], self.root)
            for k, v in self.label_indices(self.clips[c]).items():
                labels[k][b] = v
        if mirror > 0:  # drawn only when asked for, so that runs without it keep their random stream
            flip = rng.random(batch) < mirror
            out[flip], mirrored_labels = self.mirrored(out[flip], {k: v[flip] for k, v in labels.items()})
            for k, v in mirrored_labels.items():
                labels[k][flip] = v
        return out, labels

    def mirrored(self, windows: np.ndarray, labels: dict[str, np.ndarray]) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        """(N, T, J, 3) windows reflected in a vertical plane with left and right joints swapped
        (`Skeleton.mirror_joints`), and their label indices with left and right swapped where the names say so
        (``walk-turn-left`` <-> ``walk-turn-right``): a mirrored walk is a walk of the same skeleton."""
        joints, label_maps = self._mirror_maps
        out = windows[:, :, joints] * np.array([-1.0, 1.0, 1.0], np.float32)
        return out.astype(np.float32), {k: label_maps[k][v] for k, v in labels.items()}

    @functools.cached_property
    def _mirror_maps(self) -> tuple[list[int], dict[str, np.ndarray]]:
        """The joint permutation of `mirrored`, and per label kind the index of each label's mirror image, with
        one more entry so that index -1 (no label) stays -1 (worked out once per dataset, not per batch)."""
        maps = {}
        for k, names in self.labels.items():
            # a sided label whose other side the data lacks (only walk-turn-left known) becomes no label
            other = [names.index(m) if m in names else -1 for m in map(side_swapped, names)]
            maps[k] = np.array(other + [-1], np.int64)
        return list(self.skeleton.mirror_joints()), maps

    def sliding_windows(self, stride: int) -> tuple[np.ndarray, list[tuple[int, int]]]:
        """Every window at the given stride: (N, T, J, 3) and the (clip index, start frame) of each."""
        wins, where = [], []
        for ci, clip in enumerate(self.clips):
            for s in range(0, clip.num_frames - self.window + 1, stride):
                wins.append(clip.positions[s : s + self.window])
                where.append((ci, s))
        return np.stack(wins), where


def trajectory_joint(clips: Sequence[Motion]) -> int:
    """The joint whose path is the character's trajectory: the skeleton's root, unless the root never moves
    (BVH files such as Bandai-Namco's keep a static ``joint_Root`` above the hips), then its only child."""
    skeleton = clips[0].skeleton
    root = skeleton.root
    still = all(np.ptp(c.positions[:, root], axis=0).max() < 1e-6 for c in clips)
    children = skeleton.children(root)
    return children[0] if still and len(children) == 1 else root


def collect_labels(clips: Sequence[Motion]) -> dict[str, list[str]]:
    """Sorted label names per label kind (``action``, ``style``) over clips."""
    kinds: dict[str, set[str]] = {}
    for c in clips:
        for k, v in c.labels.items():
            if k in ("action", "style"):
                kinds.setdefault(k, set()).add(v)
    return {k: sorted(v) for k, v in sorted(kinds.items())}


