"""AMASS reader: rest joints from a generated body model, forward kinematics along the SMPL tree, Z up to Y up,
against values worked out by hand.

No AMASS clip or SMPL model file may be shipped, so every file here is written by the test in the published layout:
clips ``<amass>/<sub-dataset>/<subject>/<take>_poses.npz`` with ``poses`` (T, 156) float64, ``trans`` (T, 3) float64,
``mocap_framerate`` a 0-d float64, ``betas`` (16,) float64, ``gender`` a 0-d unicode string and ``dmpls`` (T, 8)
(SMPL-H); SMPL-X clips with ``poses`` (T, 165), ``mocap_frame_rate``, ``surface_model_type`` and the split pose
entries; body models ``model.npz`` with ``J_regressor`` (J, V), ``v_template`` (V, 3), ``shapedirs`` (V, 3, B),
``kintree_table`` (2, J) uint32 with 2**32 - 1 as the root's parent, and the other entries of the real files.
"""

import json

import numpy as np
import pytest

from motionsynth.cli import main
from motionsynth.datasets import DATASETS, amass_files, load_clips
from motionsynth.formats import FormatError, detect_format, load, load_directory
from motionsynth.formats.amass import SMPL_JOINT_NAMES, SMPL_PARENTS, read_amass
from motionsynth.skeleton import BODY_PARTS

# Hand parents of the 30 SMPL-H finger joints (15 per hand, hanging from the wrists 20 and 21).
_HAND_PARENTS = [20, 22, 23, 20, 25, 26, 20, 28, 29, 20, 31, 32, 20, 34, 35,
                 21, 37, 38, 21, 40, 41, 21, 43, 44, 21, 46, 47, 21, 49, 50]


def write_body_model(path, joints=52, vertices=30, betas=16, seed=0, regressor=None, template=None, shapedirs=None):
    """A tiny SMPL-H-like (52 joints) or SMPL-X-like (55) model.npz: random regressor rows that sum to 1."""
    rng = np.random.default_rng(seed)
    if regressor is None:
        regressor = rng.random((joints, vertices))
        regressor /= regressor.sum(axis=1, keepdims=True)
    if template is None:
        template = rng.normal(size=(vertices, 3)) * 0.3
    if shapedirs is None:
        shapedirs = rng.normal(size=(vertices, 3, betas)) * 0.02
    parents = list(SMPL_PARENTS) + (_HAND_PARENTS if joints == 52 else [15, 15, 15] + _HAND_PARENTS)[:joints - 22]
    kintree = np.array([[2**32 - 1] + parents[1:], list(range(joints))], dtype=np.uint32)
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez(path, J_regressor=np.asarray(regressor, np.float64), v_template=np.asarray(template, np.float64),
             shapedirs=np.asarray(shapedirs, np.float64), kintree_table=kintree,
             weights=rng.random((len(template), joints)), posedirs=np.zeros((len(template), 3, 9 * (joints - 1))),
             f=np.array([[0, 1, 2]], np.uint32), bs_style=np.array("lbs"), bs_type=np.array("lrotmin"))
    return path


def write_clip(path, poses, trans, rate=120.0, betas=None, gender="female", smplx=False):
    """An AMASS clip in the published layout (SMPL-H G, or SMPL-X N with its extra entries)."""
    poses, trans = np.asarray(poses, np.float64), np.asarray(trans, np.float64)
    betas = np.zeros(16) if betas is None else np.asarray(betas, np.float64)
    path.parent.mkdir(parents=True, exist_ok=True)
    if smplx:
        np.savez(path, gender=np.array(gender), surface_model_type=np.array("smplx"),
                 mocap_frame_rate=np.array(rate), mocap_time_length=np.array(len(poses) / rate), trans=trans,
                 poses=poses, betas=betas, num_betas=np.array(16), root_orient=poses[:, :3],
                 pose_body=poses[:, 3:66], pose_jaw=poses[:, 66:69], pose_eye=poses[:, 69:75],
                 pose_hand=poses[:, 75:165])
    else:
        np.savez(path, trans=trans, gender=np.array(gender), mocap_framerate=np.array(rate), betas=betas,
                 dmpls=np.zeros((len(poses), 8)), poses=poses)
    return path


def rest_by_hand(model_path, betas):
    """J_j = sum over vertices v of R[j, v] (T[v] + sum over b of S[v, :, b] beta_b), written out."""
    m = np.load(model_path)
    R, T, S = m["J_regressor"], m["v_template"], m["shapedirs"]
    J = np.zeros((22, 3))
    for j in range(22):
        for v in range(T.shape[0]):
            shaped = T[v] + sum(S[v, :, b] * betas[b] for b in range(len(betas)))
            J[j] += R[j, v] * shaped
    return J


def to_y_up(p):
    """AMASS Z up -> canonical Y up: (x, y, z) -> (x, z, -y)."""
    p = np.asarray(p, np.float64)
    return np.stack([p[..., 0], p[..., 2], -p[..., 1]], axis=-1)


def test_zero_poses_give_the_rest_joints_plus_trans_at_every_frame(tmp_path):
    model = write_body_model(tmp_path / "smplh" / "model.npz")
    betas = np.linspace(-1.0, 1.5, 16)
    trans = np.array([[0.0, 0.0, 0.0], [0.5, -0.2, 0.1], [1.0, 2.0, -3.0]])
    clip = write_clip(tmp_path / "amass" / "ACCAD" / "Female1General_c3d" / "A1_-_Stand_poses.npz",
                      np.zeros((3, 156)), trans, betas=betas)
    m = read_amass(clip, body_model=model)
    J = rest_by_hand(model, betas)
    assert m.positions.shape == (3, 22, 3) and m.positions.dtype == np.float32
    for t in range(3):
        np.testing.assert_allclose(m.positions[t], to_y_up(J + trans[t]), atol=1e-5)
    assert m.fps == 120.0 and m.format == "amass" and m.skeleton.name == "smpl22"
    assert m.labels == {"dataset": "ACCAD", "subject": "Female1General_c3d"}
    assert list(m.skeleton.joint_names) == list(SMPL_JOINT_NAMES)
    # rest offsets are the model-frame (Y up) differences to the parent
    np.testing.assert_allclose(m.skeleton.offsets[7], J[7] - J[4], atol=1e-6)
    assert m.extras["gender"] == "female" and m.extras["model_family"] == "SMPL-H"


def _designed_model(path, joints=52):
    """A model whose rest joints are exactly chosen points: one-hot regressor rows (joint j = vertex j), a template
    holding the points, no shape blend shapes. Model frame, Y up: pelvis at 0.9 m, knees 0.45 m below it."""
    J = np.zeros((joints, 3))
    J[:22] = np.array([
        (0.0, 0.9, 0.0), (0.1, 0.8, 0.0), (-0.1, 0.8, 0.0), (0.0, 1.0, 0.0), (0.1, 0.45, 0.0), (-0.1, 0.45, 0.0),
        (0.0, 1.1, 0.0), (0.1, 0.05, 0.0), (-0.1, 0.05, 0.0), (0.0, 1.2, 0.0), (0.1, 0.0, 0.12), (-0.1, 0.0, 0.12),
        (0.0, 1.45, 0.0), (0.08, 1.35, 0.0), (-0.08, 1.35, 0.0), (0.0, 1.6, 0.0), (0.18, 1.38, 0.0),
        (-0.18, 1.38, 0.0), (0.45, 1.38, 0.0), (-0.45, 1.38, 0.0), (0.7, 1.38, 0.0), (-0.7, 1.38, 0.0)])
    return write_body_model(path, joints=joints, vertices=joints, regressor=np.eye(joints), template=J,
                            shapedirs=np.zeros((joints, 3, 16))), J[:22]


def test_a_right_angle_at_the_knee_moves_the_ankle_as_worked_out_by_hand(tmp_path):
    model, J = _designed_model(tmp_path / "model.npz")
    poses = np.zeros((2, 156))
    poses[:, 0:3] = (np.pi / 2, 0.0, 0.0)  # root: +90 degrees about x, the model's Y up turned to AMASS's Z up
    poses[1, 12:15] = (np.pi / 2, 0.0, 0.0)  # left_knee (joint 4, columns 12:15): +90 degrees about x
    trans = np.array([[0.3, -0.2, 0.05]] * 2)
    m = read_amass(write_clip(tmp_path / "BMLrub" / "rub001" / "0001_treadmill_norm_poses.npz", poses, trans),
                   body_model=model)
    p = m.positions.astype(np.float64)
    # Frame 0, by hand. The pelvis is at J0 + trans = (0, 0.9, 0) + (0.3, -0.2, 0.05) = (0.3, 0.7, 0.05) in the
    # Z-up world. Rx(90) (column vectors) maps (x, y, z) -> (x, -z, y), so the knee is at pelvis + Rx(90) (J4 - J0)
    # = pelvis + Rx(90) (0.1, -0.45, 0) = pelvis + (0.1, 0, -0.45) = (0.4, 0.7, -0.4), and the ankle at knee +
    # Rx(90) (0, -0.4, 0) = (0.4, 0.7, -0.8). Y up, (x, y, z) -> (x, z, -y): an upright body, knee 0.45 m below
    # the pelvis, ankle 0.4 m below the knee.
    np.testing.assert_allclose(p[0, 0], [0.3, 0.05, -0.7], atol=1e-6)
    np.testing.assert_allclose(p[0, 4], [0.4, -0.4, -0.7], atol=1e-6)
    np.testing.assert_allclose(p[0, 7], [0.4, -0.8, -0.7], atol=1e-6)
    # Frame 1: the shin (J7 - J4 = (0, -0.4, 0)) turns by Rx(90) Rx(90) = Rx(180), (x, y, z) -> (x, -y, -z):
    # (0, 0.4, 0), so the ankle is at (0.4, 1.1, -0.4); Y up: (0.4, -0.4, -1.1), level with the knee and 0.4 m
    # behind it (the body faces +z: the model's +z -> Rx(90) -> the world's -y -> our +z). The foot
    # (J10 - J7 = (0, -0.05, 0.12)) turns the same way: (0, 0.05, -0.12), ours (0, -0.12, -0.05): it points down.
    np.testing.assert_allclose(p[1, 4], p[0, 4], atol=1e-6)
    np.testing.assert_allclose(p[1, 7], [0.4, -0.4, -1.1], atol=1e-6)
    np.testing.assert_allclose(p[1, 10] - p[1, 7], [0.0, -0.12, -0.05], atol=1e-6)
    np.testing.assert_allclose(p[1, [0, 1, 2, 3, 5, 8]], p[0, [0, 1, 2, 3, 5, 8]], atol=1e-6)  # nothing else moves
    assert m.labels == {"dataset": "BMLrub", "subject": "rub001"}
    assert m.bone_length_drift() < 1e-6


def test_smplx_clips_need_an_smplx_model(tmp_path):
    smplh = write_body_model(tmp_path / "smplh.npz", joints=52)
    smplx, J = _designed_model(tmp_path / "smplx.npz", joints=55)
    poses = np.zeros((4, 165))
    clip = write_clip(tmp_path / "CMU" / "01" / "01_01_stageii.npz", poses, np.zeros((4, 3)), rate=60.0, smplx=True)
    m = read_amass(clip, body_model=smplx)
    assert m.fps == 60.0 and m.extras["model_family"] == "SMPL-X"
    np.testing.assert_allclose(m.positions[2], to_y_up(J), atol=1e-6)
    with pytest.raises(FormatError, match=r"SMPL-X poses \(165 columns\) need an SMPL-X body model \(55 joints\)"):
        read_amass(clip, body_model=smplh)


def test_a_missing_body_model_names_what_to_pass(tmp_path):
    clip = write_clip(tmp_path / "KIT" / "3" / "walking_slow01_poses.npz", np.zeros((2, 156)), np.zeros((2, 3)))
    with pytest.raises(FormatError, match=r"walking_slow01_poses\.npz: .*body_model=PATH \(CLI: --body-model PATH\)"):
        read_amass(clip)
    with pytest.raises(FormatError, match="no such file"):
        read_amass(clip, body_model=tmp_path / "nope.npz")
    np.save(tmp_path / "plain.npy", np.zeros((2, 3, 3)))
    with pytest.raises(FormatError, match=r"body_model= applies to AMASS"):
        load(tmp_path / "plain.npy", body_model=tmp_path)


def test_a_gender_folder_picks_the_subjects_model(tmp_path):
    folder = tmp_path / "body_models" / "smplh"
    male, _ = _designed_model(folder / "male" / "model.npz")
    write_body_model(folder / "female" / "model.npz", seed=3)
    clip = write_clip(tmp_path / "SFU" / "0005" / "a_poses.npz", np.zeros((1, 156)), np.zeros((1, 3)), gender="male")
    m = read_amass(clip, body_model=folder)
    assert m.extras["body_model"] == str(male.resolve())
    clip = write_clip(tmp_path / "SFU" / "0006" / "b_poses.npz", np.zeros((1, 156)), np.zeros((1, 3)), gender="neutral")
    with pytest.raises(FormatError, match="no neutral/model.npz"):
        read_amass(clip, body_model=folder)


def test_bytes_gender_and_bad_entries(tmp_path):
    model = write_body_model(tmp_path / "m.npz")
    path = tmp_path / "TotalCapture" / "s1" / "acting1_poses.npz"
    path.parent.mkdir(parents=True)
    np.savez(path, trans=np.zeros((2, 3)), gender=np.array(b"male"), mocap_framerate=np.array(60.0),
             betas=np.zeros(16), poses=np.zeros((2, 156)))
    assert read_amass(path, body_model=model).extras["gender"] == "male"
    np.savez(path, trans=np.zeros((3, 3)), mocap_framerate=np.array(60.0), betas=np.zeros(16), poses=np.zeros((2, 156)))
    with pytest.raises(FormatError, match=r"'trans' must be \(2, 3\)"):
        read_amass(path, body_model=model)
    np.savez(path, trans=np.zeros((2, 3)), mocap_framerate=np.array(60.0), betas=np.zeros(16), poses=np.zeros((2, 72)))
    with pytest.raises(FormatError, match=r"\(T, 156\) SMPL-H or \(T, 165\) SMPL-X"):
        read_amass(path, body_model=model)
    bad = np.zeros((2, 156))
    bad[1, 7] = np.nan
    np.savez(path, trans=np.zeros((2, 3)), mocap_framerate=np.array(60.0), betas=np.zeros(16), poses=bad)
    with pytest.raises(FormatError, match="'poses' holds NaN"):
        read_amass(path, body_model=model)
    shape = tmp_path / "TotalCapture" / "s1" / "shape.npz"
    np.savez(shape, betas=np.zeros(16), gender=np.array("male"))
    assert detect_format(shape) == "amass"
    with pytest.raises(FormatError, match="shape file"):
        read_amass(shape, body_model=model)
    np.savez(tmp_path / "broken_model.npz", v_template=np.zeros((5, 3)))
    with pytest.raises(FormatError, match="lacks J_regressor, shapedirs"):
        read_amass(write_clip(tmp_path / "A" / "b" / "c.npz", np.zeros((1, 156)), np.zeros((1, 3))),
                   body_model=tmp_path / "broken_model.npz")


def test_detect_and_load_tell_amass_from_motionsynth_arrays(tmp_path):
    model = write_body_model(tmp_path / "m.npz")
    clip = write_clip(tmp_path / "ACCAD" / "s" / "walk_poses.npz", np.zeros((5, 156)), np.zeros((5, 3)), rate=100.0)
    assert detect_format(clip) == "amass"
    m = load(clip, body_model=model)
    assert m.format == "amass" and m.num_frames == 5 and m.fps == 100.0
    ours = tmp_path / "ours.npz"
    np.savez(ours, positions=np.zeros((2, 3, 3)))
    assert detect_format(ours) == "npz"
    report = load_directory(tmp_path / "ACCAD", body_model=model, progress=False)
    assert len(report.motions) == 1 and not report.skipped
    report = load_directory(tmp_path / "ACCAD", progress=False)  # without the model: skipped, with the reason
    assert not report.motions and "--body-model" in report.skipped[0][1]


def _walking_clip(frames=50, rate=100.0, speed=1.2):
    """A subject walking along the AMASS world's +y at ``speed`` m/s, upright (root +90 degrees about x)."""
    poses = np.zeros((frames, 156))
    poses[:, 0] = np.pi / 2
    t = np.arange(frames) / rate
    poses[:, 12] = 0.3 * np.sin(2 * np.pi * t)  # the left knee swings
    trans = np.stack([np.zeros(frames), speed * t, np.zeros(frames)], axis=1)
    return poses, trans


def test_inspect_reads_a_generated_amass_file_and_folder(tmp_path, capsys):
    model = write_body_model(tmp_path / "smplh" / "neutral" / "model.npz")
    poses, trans = _walking_clip()
    clip = write_clip(tmp_path / "amass" / "BMLrub" / "rub002" / "0005_walking_poses.npz", poses, trans, rate=100.0)
    np.savez(clip.parent / "shape.npz", betas=np.zeros(16), gender=np.array("female"))
    assert main(["inspect", str(clip), "--body-model", str(model), "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["format"] == "amass" and info["frames"] == 50 and info["fps"] == 100.0 and info["joints"] == 22
    assert info["labels"] == {"dataset": "BMLrub", "subject": "rub002"} and info["bone_length_drift_mm"] < 1e-3
    m = load(clip, body_model=model)
    speed = np.linalg.norm(np.diff(m.positions[:, 0], axis=0), axis=-1) * m.fps
    np.testing.assert_allclose(speed, 1.2, atol=1e-4)  # walking walks: the root's speed is the one put in
    assert np.diff(m.positions[:, 0, 2]).min() < 0  # +y of the Z-up world is -z of ours
    assert main(["inspect", str(tmp_path / "amass"), "--body-model", str(model), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["clips"] == 1 and summary["by_label"]["dataset"] == {"BMLrub": {"clips": 1, "frames": 50}}
    assert [s["reason"] for s in summary["skipped"]] == ["an AMASS subject's shape file (betas and gender only), "
                                                         "not a motion"]
    assert main(["inspect", str(clip)]) == 2
    assert "--body-model PATH" in capsys.readouterr().err
    plain = tmp_path / "plain.npy"
    np.save(plain, np.zeros((2, 3, 3)))
    assert main(["inspect", str(plain), "--body-model", str(model)]) == 2
    assert "--body-model applies to AMASS" in capsys.readouterr().err


def test_the_mao_split_reads_train_and_test_subdatasets(tmp_path):
    model = write_body_model(tmp_path / "model.npz")
    root = tmp_path / "amass"
    poses, trans = _walking_clip(frames=20)
    for ds in ("ACCAD", "PosePrior", "BMLrub", "HumanEva", "Unknown"):  # PosePrior is MPI_Limits, BMLrub the test set
        write_clip(root / ds / "s1" / "take_poses.npz", poses, trans)
        np.savez(root / ds / "s1" / "shape.npz", betas=np.zeros(16), gender=np.array("female"))
    assert [f.parent.parent.name for f in amass_files(root, "train")] == ["ACCAD", "PosePrior"]
    assert [f.parent.parent.name for f in amass_files(root, "test")] == ["BMLrub"]
    info = DATASETS["amass"]
    assert info.fps == 25.0
    assert info.split_of(root / "HumanEva" / "s1" / "take_poses.npz") is None  # Mao's validation: in neither split
    train = load_clips(f"amass:{root}", "train", body_model=model)
    assert len(train) == 2 and {c.labels["dataset"] for c in train} == {"ACCAD", "PosePrior"}
    test = load_clips(f"amass:{root}?body_model={model}", "test")
    assert len(test) == 1 and test[0].labels["dataset"] == "BMLrub"
    assert info.files("test", tmp_path) == amass_files(root, "test")  # the data root's amass/ folder
    with pytest.raises(FormatError, match="--body-model"):
        load_clips(f"amass:{root}", "test")


def test_skeleton_names_every_body_part(tmp_path):
    model = write_body_model(tmp_path / "m.npz")
    sk = read_amass(write_clip(tmp_path / "A" / "b" / "c.npz", np.zeros((1, 156)), np.zeros((1, 3))),
                    body_model=model).skeleton
    assert set(BODY_PARTS) <= set(sk.parts)
    base = [j for p in ("left_arm", "right_arm", "left_leg", "right_leg", "torso", "head") for j in sk.part(p)]
    assert sorted(base) == list(range(22))
    assert sorted(sk.part("upper_body") + sk.part("lower_body")) == list(range(22))
    assert {sk.joint_names[j] for j in sk.part("left_leg")} == {"left_hip", "left_knee", "left_ankle", "left_foot"}


@pytest.mark.slow
def test_body_model_reaches_the_reader_from_motionsynth_train(tmp_path, capsys):
    from motionsynth.cli.train import _data_spec
    from motionsynth.datasets import dataset_name

    model = write_body_model(tmp_path / "smplh" / "model.npz")
    root = tmp_path / "amass"
    rng = np.random.default_rng(0)
    for ds, subject in (("ACCAD", "s1"), ("KIT", "s2"), ("BMLrub", "rub001")):
        poses, trans = _walking_clip(frames=300, rate=100.0)
        poses[:, 3:66] += 0.2 * np.sin(np.arange(300)[:, None] / 20.0 + rng.uniform(0, 6, 63))
        write_clip(root / ds / subject / "walk_poses.npz", poses, trans, rate=100.0)
    spec = _data_spec(f"amass:{root}", str(model))
    assert spec == f"amass:{root}?body_model={model.resolve()}" and dataset_name(spec) == "amass"
    assert len(load_clips(spec, "train")) == 2  # the spec alone carries the body model, as the run records it
    with pytest.raises(Exception, match="--body-model applies to --data amass"):
        _data_spec("h36m", str(model))
    out = tmp_path / "run"
    code = main(["train", "--data", f"amass:{root}", "--body-model", str(model), "--steps", "1", "--device", "cpu",
                 "--set", "model.widths=16,32", "--set", "model.latent_channels=8", "--set", "model.disc_width=8",
                 "--set", "train.batch_size=2", "--set", "train.val_windows=2", "--out", str(out)])
    assert code == 0, capsys.readouterr().err
    config = json.loads((out / "config.json").read_text())
    assert config["data"] == spec and config["fps"] == 25.0 and config["model"]["num_joints"] == 22
    assert main(["train", "--data", f"amass:{root}", "--steps", "1", "--out", str(tmp_path / "run2")]) == 2
    assert "--body-model PATH" in capsys.readouterr().err
