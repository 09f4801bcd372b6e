"""AMASS ``.npz`` files (Mahmood et al., ICCV 2019): SMPL-H or SMPL-X pose parameters turned into the 22 body joints
of the SMPL kinematic tree.

The published layout of one clip, ``<amass>/<sub-dataset>/<subject>/<take>_poses.npz`` (or ``_stageii.npz`` in the
SMPL-X release), holds (all float64 unless said):

==================================  ===========================================================================
``poses``                           (T, 156) SMPL-H or (T, 165) SMPL-X axis-angle rotations, 3 numbers a joint:
                                    the root (pelvis) first, then the 21 body joints (columns 0:66 in both), then
                                    jaw, eyes and hands, which the 22 body joints do not use
``trans``                           (T, 3) translation of the body, metres
``mocap_framerate``                 frame rate, a 0-d array (SMPL-H release); ``mocap_frame_rate`` in SMPL-X
``betas``                           (16,) shape coefficients of the subject (the first ones of ``shapedirs``)
``gender``                          a 0-d string array: ``male``, ``female`` or ``neutral``
``dmpls`` / ``root_orient`` ...     other entries (soft-tissue coefficients, the SMPL-X split of ``poses``): unused
==================================  ===========================================================================

A subject folder may also hold ``shape.npz`` (``betas`` and ``gender`` only), which is not a motion.

Joint positions need the subject's rest joints, and those come from the SMPL-H / SMPL-X body model file, which its
licence does not let anyone ship: pass your own (``body_model=PATH``, CLI ``--body-model PATH``), the ``model.npz``
of the model family the clip was fitted with, or the folder holding ``male/ female/ neutral/model.npz`` (AMASS's
``body_models/smplh`` layout; the clip's ``gender`` picks the file). From it the rest joints are

    ``J = J_regressor @ (v_template + shapedirs[:, :, :B] @ betas[:B])``

(rows 0-21, B = the betas both have), and forward kinematics along the SMPL tree gives, with column vectors,
``G_0 = R_0``, ``p_0 = J_0 + trans``; ``G_j = G_parent(j) R_j``, ``p_j = p_parent(j) + G_parent(j) (J_j - J_parent(j))``.
AMASS is Z up; positions are turned into the canonical right-handed Y-up frame by ``(x, y, z) -> (x, z, -y)`` (a
-90 degree rotation about x, no mirroring). The skeleton's rest offsets are ``J_j - J_parent(j)`` in the body
model's own frame, which is Y up already.
"""

from __future__ import annotations

import functools
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation

from motionsynth.errors import FormatError
from motionsynth.motion import Motion, check_frame_rate
from motionsynth.skeleton import Skeleton

#: The 22 body joints of the SMPL family (SMPL, SMPL-H and SMPL-X share them and their order).
SMPL_JOINT_NAMES = (
    "pelvis", "left_hip", "right_hip", "spine1", "left_knee", "right_knee", "spine2", "left_ankle", "right_ankle",
    "spine3", "left_foot", "right_foot", "neck", "left_collar", "right_collar", "head", "left_shoulder",
    "right_shoulder", "left_elbow", "right_elbow", "left_wrist", "right_wrist",
)
#: Their parents (the first 22 entries of the models' ``kintree_table[0]``).
SMPL_PARENTS = (-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19)
SMPL_BODY_JOINTS = len(SMPL_PARENTS)
# As for CMU and H3.6M, the collar joints that sit on the neck base count as torso; the arm starts at the shoulder.
_SMPL_PARTS = {
    "left_leg": (1, 4, 7, 10),
    "right_leg": (2, 5, 8, 11),
    "torso": (0, 3, 6, 9, 13, 14),
    "head": (12, 15),
    "left_arm": (16, 18, 20),
    "right_arm": (17, 19, 21),
}
_SMPL_PARTS["upper_body"] = tuple(sorted((3, 6, 9, 13, 14) + _SMPL_PARTS["head"] + _SMPL_PARTS["left_arm"]
                                         + _SMPL_PARTS["right_arm"]))
_SMPL_PARTS["lower_body"] = tuple(sorted((0,) + _SMPL_PARTS["left_leg"] + _SMPL_PARTS["right_leg"]))
SMPL_PARTS = _SMPL_PARTS
#: Pose columns of each model family and the joints of its body model file.
POSE_COLUMNS = {156: ("SMPL-H", 52), 165: ("SMPL-X", 55)}
#: Z up (AMASS) -> Y up (canonical): x stays, y = z, z = -y.
Z_UP_TO_Y_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
GENDERS = ("male", "female", "neutral")
BODY_MODEL_HELP = ("pass your own body model file: body_model=PATH (CLI: --body-model PATH), the model.npz of the "
                   "SMPL-H (SMPL-X for SMPL-X clips) download, or the folder holding male/, female/, neutral/"
                   "model.npz (AMASS's body_models/smplh); the model cannot be shipped with motionsynth")


def is_amass_npz(path: str | Path) -> bool:
    """Whether an ``.npz`` holds AMASS entries (``poses`` and ``trans``, or a subject's ``betas`` + ``gender``
    shape file) rather than motionsynth positions. Reads the archive's member names only."""
    try:
        with zipfile.ZipFile(path) as z:
            names = {n[:-4] if n.endswith(".npy") else n for n in z.namelist()}
    except (zipfile.BadZipFile, OSError, ValueError):
        return False
    if "positions" in names:
        return False
    return {"poses", "trans"} <= names or ({"betas", "gender"} <= names and "poses" not in names)


# ---------------------------------------------------------------------------------------------- body models
@dataclass(frozen=True)
class BodyModel:
    """What the reader needs of an SMPL-H / SMPL-X model file: the 22 body joints' regression from the template
    and from the shape blend shapes (``J = template + shape_dirs @ betas``)."""

    path: Path
    num_joints: int  # rows of J_regressor: 52 SMPL-H, 55 SMPL-X
    template: np.ndarray  # (22, 3) J_regressor @ v_template
    shape_dirs: np.ndarray  # (22, 3, B) J_regressor @ shapedirs

    def rest_joints(self, betas: np.ndarray) -> np.ndarray:
        """(22, 3) rest joint positions of a body shape, the model's own frame (Y up), metres."""
        betas = np.asarray(betas, np.float64).reshape(-1)
        n = min(len(betas), self.shape_dirs.shape[2])
        return self.template + self.shape_dirs[:, :, :n] @ betas[:n]


def load_body_model(path: str | Path) -> BodyModel:
    """Read an SMPL-H / SMPL-X ``model.npz`` (``J_regressor``, ``v_template``, ``shapedirs``; ``kintree_table``
    checked when present). Cached per file (and its modification time): a dataset reads it once."""
    path = Path(path).expanduser()
    if not path.is_file():
        raise FormatError(f"body model {path}: no such file; {BODY_MODEL_HELP}")
    return _load_body_model(path.resolve(), path.stat().st_mtime_ns)


@functools.lru_cache(maxsize=8)
def _load_body_model(path: Path, _mtime: int) -> BodyModel:
    if path.suffix.lower() == ".pkl":
        raise FormatError(f"body model {path}: .pkl model files need pickle (and chumpy), which motionsynth does not "
                          "unpickle; use the .npz version of the model (the SMPL-H / SMPL-X downloads include it)")
    try:
        data = np.load(path, allow_pickle=False)
    except Exception as e:  # corrupt, truncated, not numpy at all
        raise FormatError(f"body model {path}: not a readable .npz body model file ({type(e).__name__}: {e})") \
            from None
    if not isinstance(data, np.lib.npyio.NpzFile):
        raise FormatError(f"body model {path}: a single array, not an .npz body model (J_regressor, v_template, "
                          "shapedirs)")
    with data:
        keys = set(data.keys())
        missing = [k for k in ("J_regressor", "v_template", "shapedirs") if k not in keys]
        if missing:
            raise FormatError(f"body model {path}: lacks {', '.join(missing)} (it holds {', '.join(sorted(keys))}); "
                              "an SMPL-H / SMPL-X model.npz holds J_regressor, v_template and shapedirs")
        arrays = {k: _model_entry(data, k, path) for k in ("J_regressor", "v_template", "shapedirs")}
        kintree = _model_entry(data, "kintree_table", path) if "kintree_table" in keys else None
    regressor, template, shapedirs = arrays["J_regressor"], arrays["v_template"], arrays["shapedirs"]
    if template.ndim != 2 or template.shape[1] != 3:
        raise FormatError(f"body model {path}: v_template must be (V, 3), got {template.shape}")
    V = template.shape[0]
    if regressor.ndim != 2 or regressor.shape[1] != V or regressor.shape[0] < SMPL_BODY_JOINTS:
        raise FormatError(f"body model {path}: J_regressor must be (J, {V}) with J >= {SMPL_BODY_JOINTS}, got "
                          f"{regressor.shape}")
    if shapedirs.ndim != 3 or shapedirs.shape[:2] != (V, 3):
        raise FormatError(f"body model {path}: shapedirs must be ({V}, 3, B), got {shapedirs.shape}")
    if kintree is not None:
        if kintree.ndim != 2 or kintree.shape[0] != 2 or kintree.shape[1] < SMPL_BODY_JOINTS:
            raise FormatError(f"body model {path}: kintree_table must be (2, J), got {kintree.shape}")
        parents = [-1 if p < 0 or p >= kintree.shape[1] else int(p) for p in kintree[0, :SMPL_BODY_JOINTS]]
        if tuple(parents) != SMPL_PARENTS:
            raise FormatError(f"body model {path}: its kinematic tree {parents} is not the SMPL tree of the 22 body "
                              f"joints {list(SMPL_PARENTS)}")
    body = regressor[:SMPL_BODY_JOINTS]
    with np.errstate(over="ignore", invalid="ignore"):
        model = BodyModel(path, int(regressor.shape[0]), body @ template, np.einsum("jv,vcb->jcb", body, shapedirs))
    if not (np.isfinite(model.template).all() and np.isfinite(model.shape_dirs).all()):
        raise FormatError(f"body model {path}: J_regressor, v_template or shapedirs hold NaN or infinite values")
    return model


def _model_entry(data, key: str, path: Path) -> np.ndarray:
    try:
        value = np.asarray(data[key])
    except Exception as e:
        raise FormatError(f"body model {path}: entry {key!r} is unreadable ({type(e).__name__}: {e}); object arrays "
                          "(a pickled sparse regressor) are refused: store dense numeric arrays") from None
    if not (np.issubdtype(value.dtype, np.floating) or np.issubdtype(value.dtype, np.integer)):
        raise FormatError(f"body model {path}: entry {key!r} must be numeric, got {value.dtype}")
    return value.astype(np.float64) if key != "kintree_table" else value.astype(np.int64)


def resolve_body_model(body_model: str | Path | None, gender: str | None, clip: Path) -> Path:
    """The model file for a clip: ``body_model`` itself, or ``<body_model>/<gender>/model.npz`` for a folder."""
    if body_model is None or str(body_model).strip() == "":
        raise FormatError(f"{clip}: an AMASS clip holds SMPL pose parameters, and joint positions need the rest "
                          f"joints of a body model: {BODY_MODEL_HELP}")
    path = Path(body_model).expanduser()
    if path.is_dir():
        if gender is None:
            raise FormatError(f"{clip}: no 'gender' entry to pick a model file in {path}; pass the model.npz itself")
        for candidate in (path / gender / "model.npz", path / f"{gender}.npz", path / f"model_{gender}.npz"):
            if candidate.is_file():
                return candidate
        raise FormatError(f"{clip}: the body model folder {path} has no {gender}/model.npz for this {gender} "
                          "subject (AMASS's body_models/smplh layout: male/, female/, neutral/model.npz)")
    if not path.is_file():
        raise FormatError(f"{clip}: body model {path}: no such file or folder; {BODY_MODEL_HELP}")
    return path


# ---------------------------------------------------------------------------------------------- clips
def smpl_forward_kinematics(poses: np.ndarray, trans: np.ndarray, rest_joints: np.ndarray) -> np.ndarray:
    """(T, 22, 3) body joint positions in the clip's own frame (Z up for AMASS) from axis-angle ``poses``
    (T, >= 66), ``trans`` (T, 3) and the (22, 3) rest joints, by the SMPL tree (module docstring)."""
    T = len(poses)
    local = Rotation.from_rotvec(np.asarray(poses, np.float64)[:, :3 * SMPL_BODY_JOINTS].reshape(-1, 3)).as_matrix()
    local = local.reshape(T, SMPL_BODY_JOINTS, 3, 3)
    J = np.asarray(rest_joints, np.float64)
    glob = np.empty_like(local)
    pos = np.empty((T, SMPL_BODY_JOINTS, 3))
    for j, p in enumerate(SMPL_PARENTS):
        if p < 0:
            glob[:, j] = local[:, j]
            pos[:, j] = J[j] + np.asarray(trans, np.float64)
        else:
            glob[:, j] = glob[:, p] @ local[:, j]
            pos[:, j] = pos[:, p] + np.einsum("tab,b->ta", glob[:, p], J[j] - J[p])
    return pos


def smpl_skeleton(rest_joints: np.ndarray) -> Skeleton:
    """The ``smpl22`` skeleton of a body shape: rest offsets ``J_j - J_parent(j)`` (the root's is ``J_0``)."""
    J = np.asarray(rest_joints, np.float64)
    offsets = np.array([J[j] - (J[p] if p >= 0 else 0.0) for j, p in enumerate(SMPL_PARENTS)])
    return Skeleton("smpl22", SMPL_JOINT_NAMES, SMPL_PARENTS, offsets.astype(np.float32), SMPL_PARTS)


def read_amass(path: str | Path, body_model: str | Path | None = None) -> Motion:
    """Read one AMASS clip into the 22 SMPL body joints, metres, right-handed, Y up, at its capture rate.

    Args:
        path: the ``.npz`` (layout in the module docstring).
        body_model: the SMPL-H / SMPL-X ``model.npz`` (or a folder of ``<gender>/model.npz``); required.
    Labels: ``dataset`` and ``subject`` from the published layout ``<sub-dataset>/<subject>/<file>.npz``.
    Raises:
        FormatError: no body model, a shape file instead of a clip, a missing or malformed entry, a body model
            of the other family (SMPL-X clips need an SMPL-X model), values that are not finite.
    """
    path = Path(path)
    try:
        data = np.load(path, allow_pickle=False)
    except (FileNotFoundError, IsADirectoryError):
        raise
    except Exception as e:
        raise FormatError(f"{path}: not a readable AMASS .npz ({type(e).__name__}: {e})") from None
    if not isinstance(data, np.lib.npyio.NpzFile):
        raise FormatError(f"{path}: a single array, not an AMASS .npz (poses, trans, mocap_framerate, betas, gender)")
    with data:
        keys = set(data.keys())
        if "poses" not in keys and {"betas", "gender"} <= keys:
            raise FormatError(f"{path}: an AMASS subject's shape file (betas and gender only), not a motion")
        missing = [k for k in ("poses", "trans") if k not in keys]
        rate_key = next((k for k in ("mocap_framerate", "mocap_frame_rate") if k in keys), None)
        if rate_key is None:
            missing.append("mocap_framerate (or mocap_frame_rate)")
        if missing:
            raise FormatError(f"{path}: an AMASS clip needs {', '.join(missing)}; it holds {', '.join(sorted(keys))}")
        poses = _entry(data, "poses", path)
        trans = _entry(data, "trans", path)
        betas = _entry(data, "betas", path).reshape(-1) if "betas" in keys else np.zeros(0)
        gender = _gender(data, path) if "gender" in keys else None
        rate = _entry(data, rate_key, path)
    if poses.ndim != 2 or poses.shape[1] not in POSE_COLUMNS:
        raise FormatError(f"{path}: 'poses' must be (T, 156) SMPL-H or (T, 165) SMPL-X, got {poses.shape}")
    if len(poses) == 0:
        raise FormatError(f"{path}: 'poses' holds no frames")
    if trans.shape != (len(poses), 3):
        raise FormatError(f"{path}: 'trans' must be ({len(poses)}, 3) like 'poses', got {trans.shape}")
    rate_value = np.asarray(rate)
    if rate_value.size != 1:
        raise FormatError(f"{path}: '{rate_key}' must be one number, got shape {rate_value.shape}")
    rate = check_frame_rate(float(rate_value.reshape(())), f"{path}: frame rate", FormatError)
    for name, value in (("poses", poses), ("trans", trans), ("betas", betas)):
        if not np.isfinite(value).all():
            where = int(np.argwhere(~np.isfinite(value.reshape(len(value), -1) if value.ndim else value))[0, 0])
            raise FormatError(f"{path}: '{name}' holds NaN or infinite values (first at row {where})")
    family, joints = POSE_COLUMNS[poses.shape[1]]
    model = load_body_model(resolve_body_model(body_model, gender, path))
    if model.num_joints != joints:
        other = {j: f"an {f} model ({j} joints)" for f, j in POSE_COLUMNS.values()}.get(
            model.num_joints, f"a {model.num_joints}-joint model")
        raise FormatError(f"{path}: {family} poses ({poses.shape[1]} columns) need an {family} body model "
                          f"({joints} joints); {model.path} is {other}")
    rest = model.rest_joints(betas)
    with np.errstate(over="ignore", invalid="ignore"):
        xyz = smpl_forward_kinematics(poses, trans, rest) @ Z_UP_TO_Y_UP.T
        xyz32 = xyz.astype(np.float32)
    if not np.isfinite(xyz32).all():
        raise FormatError(f"{path}: frame {int(np.argwhere(~np.isfinite(xyz32))[0, 0])} puts joints beyond any "
                          "finite position")
    labels = {}
    if path.parent.parent.name and path.parent.name:
        labels = {"dataset": path.parent.parent.name, "subject": path.parent.name}
    extras: dict[str, Any] = {"body_model": str(model.path), "model_family": family}
    if gender:
        extras["gender"] = gender
    return Motion(xyz32, smpl_skeleton(rest), rate, labels=labels, source=str(path), format="amass", extras=extras)


def _entry(data, key: str, path: Path) -> np.ndarray:
    try:
        value = np.asarray(data[key])
    except Exception as e:
        raise FormatError(f"{path}: entry {key!r} is truncated, corrupt or an object array, which needs pickle and "
                          f"is refused ({type(e).__name__}: {e})") from None
    if not (np.issubdtype(value.dtype, np.floating) or np.issubdtype(value.dtype, np.integer)):
        raise FormatError(f"{path}: entry {key!r} must be numeric, got {value.dtype}")
    return value.astype(np.float64)


def _gender(data, path: Path) -> str | None:
    try:
        value = np.asarray(data["gender"])
    except Exception:
        return None
    if value.dtype.kind == "S":
        text = value.reshape(-1)[0].decode("utf-8", "replace") if value.size else ""
    elif value.dtype.kind == "U":
        text = str(value.reshape(-1)[0]) if value.size else ""
    else:
        return None
    text = text.strip().lower()
    return text if text in GENDERS else None
