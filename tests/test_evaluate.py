"""Evaluation protocols on real data: window selection, the CMU protocol's root removal and joint copying, the
zero-velocity baseline against an independent computation, and every protocol end to end on a few windows."""

import json
import math
from dataclasses import replace

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation

from motionsynth import evaluate as ev
from motionsynth.checkpoint import save_checkpoint
from motionsynth.cli import main
from motionsynth.config import preset
from motionsynth.datasets import Normalizer, Representation, WindowDataset, collect_labels, load_clips
from motionsynth.formats.expmap import CMU_OFFSETS_X70, CMU_PARENTS
from motionsynth.model import CVAE, LatentBank
from motionsynth.synthesize import load


# ---------------------------------------------------------------------------------------------- fixtures
def _tiny_checkpoint(folder, name, clips, fps):
    """An untrained, small CVAE checkpoint on a dataset's skeleton (the residual scales set away from 0 and the
    zero-initialised output layers of the cpu preset randomised, so that the model's output differs from its
    interpolation base and depends on z)."""
    labels = collect_labels(clips)
    skel = clips[0].skeleton
    cfg = preset("cpu")
    cfg.model = replace(cfg.model, widths=(16, 32), latent_channels=8, disc_width=8, num_joints=skel.num_joints,
                        num_actions=len(labels.get("action", [])), num_styles=len(labels.get("style", [])))
    cfg.data, cfg.fps = name, fps
    ds = WindowDataset(clips, fps, cfg.model.window, labels)
    norm = Normalizer.fit(ds.sample(256, np.random.default_rng(0))[0], ds.root)
    torch.manual_seed(0)
    model = CVAE(cfg.model)
    with torch.no_grad():
        model.decoder.residual_scale.fill_(0.3)
        for conv in model.decoder.to_pose:
            torch.nn.init.normal_(conv.weight, std=0.05)
    record = {"config": cfg.to_dict(), "skeleton": skel.to_dict(), "labels": labels, "fps": fps, "window": 64,
              "representation": Representation(norm, ds.root).to_dict(), "step": 0, "code_revision": "test",
              "data": name}
    # A latent bank of random codes, 3 per action (or 3 unlabelled), for generation from nothing.
    actions = torch.arange(max(cfg.model.num_actions, 1)).repeat_interleave(3) - int(cfg.model.num_actions == 0)
    mu = torch.randn(len(actions), 8, 8, generator=torch.Generator().manual_seed(1))
    bank = LatentBank(mu, torch.full_like(mu, -1.0), actions, torch.full_like(actions, -1))
    save_checkpoint(folder, {**{f"model.{k}": v for k, v in model.state_dict().items()}, **bank.to_tensors()}, record)
    return str(folder)


@pytest.fixture(scope="module")
def cmu_ckpt(tmp_path_factory, data_root):
    clips = [c.resample(60.0) for c in load_clips("cmu", "test", data_root)]
    return _tiny_checkpoint(tmp_path_factory.mktemp("ck") / "cmu", "cmu", clips, 60.0)


@pytest.fixture(scope="module")
def bandai_ckpt(tmp_path_factory, data_root):
    clips = load_clips("bandai", "test", data_root)
    return _tiny_checkpoint(tmp_path_factory.mktemp("ck") / "bandai", "bandai", clips, 30.0)


def _independent_fk_x70(rotvecs):
    """Forward kinematics written out for the test (row vectors, as the published loaders): xyz_j =
    offset_j @ R_parent + xyz_parent, R_j = R_local_j @ R_parent; root at the origin."""
    T = len(rotvecs)
    local = Rotation.from_rotvec(rotvecs.reshape(-1, 3)).as_matrix().reshape(T, 38, 3, 3)
    xyz, rot = np.zeros((T, 38, 3)), np.zeros((T, 38, 3, 3))
    for j, p in enumerate(CMU_PARENTS):
        if p < 0:
            xyz[:, j], rot[:, j] = CMU_OFFSETS_X70[j], local[:, j]
        else:
            xyz[:, j] = np.einsum("k,tkl->tl", CMU_OFFSETS_X70[j], rot[:, p]) + xyz[:, p]
            rot[:, j] = local[:, j] @ rot[:, p]
    return xyz


def _loader_sequence(path):
    """The published loaders' view of a file, computed independently: every 2nd line, dims 0:6 zeroed."""
    table = np.loadtxt(path, delimiter=",")[::2]
    table[:, 0:6] = 0.0
    return _independent_fk_x70(table[:, 3:].reshape(len(table), 38, 3))


# ---------------------------------------------------------------------------------------------- window selection
def test_ltd_starts_are_the_seeded_randomstate_draws():
    for n in (82, 289, 1043):
        rng = np.random.RandomState(1234567890)  # fresh per file, as LTD's loader does
        expected = [rng.randint(0, n - 75) + 40 for _ in range(8)]
        starts = ev.ltd_starts(n)
        assert starts.tolist() == expected
        assert ev.ltd_starts(n).tolist() == expected  # reproducible
        assert (starts >= 40).all() and (starts + 35 <= n).all()
    with pytest.raises(ev.EvaluationError, match="too short"):
        ev.ltd_starts(75)


def test_sliding_starts_cover_every_window():
    assert ev.sliding_starts(40, 35).tolist() == [0, 1, 2, 3, 4, 5]
    assert ev.sliding_starts(34, 35).tolist() == []


def test_even_subsample_is_deterministic_and_spans_the_set():
    idx = ev.even_subsample(100, 7)
    assert idx.tolist() == ev.even_subsample(100, 7).tolist()
    assert idx[0] == 0 and idx[-1] == 99 and len(idx) == 7 and (np.diff(idx) > 0).all()
    assert ev.even_subsample(5, None).tolist() == [0, 1, 2, 3, 4]
    assert ev.even_subsample(5, 50).tolist() == [0, 1, 2, 3, 4]


# ---------------------------------------------------------------------------------------------- CMU protocol
def test_protocol_file_matches_loaders_every_second_frame_with_dims_0_to_6_zeroed(data_root):
    path = data_root / "cmu_mocap/test/running/running_1.txt"
    seq = ev.read_cmu_protocol_file(path)
    lines = sum(1 for line in open(path) if line.strip())
    assert seq.num_frames == math.ceil(lines / 2)  # frames 0, 2, 4, ... of the file, the rest pose included
    np.testing.assert_allclose(seq.protocol, _loader_sequence(path), atol=2e-3)
    np.testing.assert_allclose(seq.protocol[:, 0], 0.0, atol=1e-6)  # root at the origin
    # global positions keep the trajectory: the runner moves several metres
    assert np.ptp(seq.global_m[:, 0, [0, 2]], axis=0).max() > 2.0


def test_remove_root_cmu_undoes_a_known_rotation_and_translation(data_root):
    seq = ev.read_cmu_protocol_file(data_root / "cmu_mocap/test/soccer/soccer_1.txt")
    local_m = seq.protocol[[0, 50, 100]].astype(np.float64) * ev.CMU_LOADER_UNIT_M  # (3, 38, 3) metres
    R = Rotation.from_euler("yxz", [[40, 10, -5], [-170, 0, 20], [90, -30, 0]], degrees=True).as_matrix()
    shift = np.array([[1.0, 0.9, -2.0], [0.0, 1.1, 0.0], [-3.0, 0.8, 4.0]])
    global_m = np.einsum("fjk,fkl->fjl", local_m, R) + shift[:, None]  # row vectors: x @ R + t
    np.testing.assert_allclose(ev.remove_root_cmu(global_m), seq.protocol[[0, 50, 100]], atol=1e-2)
    # and on the real file, where the root's own rotation and translation are undone
    np.testing.assert_allclose(ev.remove_root_cmu(seq.global_m), seq.protocol, atol=1e-2)


def test_copy_ignored_joints_takes_constants_from_truth_and_duplicates_from_output():
    pred = np.arange(38 * 3, dtype=np.float32).reshape(38, 3)
    truth = -np.ones((38, 3), np.float32)
    out = ev.copy_ignored_joints_cmu(pred, truth)
    for j in (0, 1, 2, 7, 8, 13):
        np.testing.assert_array_equal(out[j], truth[j])
    for dup, src in {16: 15, 20: 15, 29: 15, 24: 23, 27: 23, 33: 32, 36: 32}.items():
        np.testing.assert_array_equal(out[dup], pred[src])
    for j in ev.CMU_USED_JOINTS:
        np.testing.assert_array_equal(out[j], pred[j])
    assert len(ev.CMU_USED_JOINTS) == 25


def test_cmu_predict_zero_velocity_matches_an_independent_computation(data_root, cmu_ckpt):
    res = ev.cmu_predict(cmu_ckpt, data_root, samples=1, variants=("ltd",), progress=False)
    curves = {}
    for action in ev.CMU_COMPARABLE_ACTIONS:
        files = sorted((data_root / "cmu_mocap/test" / action).glob("*.txt"))
        errs = []
        for f in files:
            seq = _loader_sequence(f)
            rng = np.random.RandomState(1234567890)
            for _ in range(8):
                idx = rng.randint(0, len(seq) - 75)
                window = seq[idx + 40: idx + 75]
                held = np.repeat(window[9:10], 25, axis=0)  # zero velocity: the last given frame
                errs.append(np.linalg.norm(held - window[10:], axis=-1).mean(axis=-1))  # over all 38 joints
        curves[action] = np.mean(errs, axis=0)
        got = res.data["ltd"]["actions"][action]["zero-velocity"]
        np.testing.assert_allclose(got["per_frame_loader"], curves[action], rtol=1e-4, atol=1e-3)
        np.testing.assert_allclose(got["scored_mm"], curves[action][[1, 3, 7, 9, 13, 24]] * ev.CMU_MM_PER_LOADER_UNIT,
                                   rtol=1e-4, atol=1e-3)
    avg = np.mean([curves[a] for a in ev.CMU_COMPARABLE_ACTIONS], axis=0)
    np.testing.assert_allclose(res.data["ltd"]["average"]["zero-velocity"]["per_frame_loader"], avg, rtol=1e-4)
    assert res.data["ltd"]["windows"]["running"] == 8
    # the zero-velocity error grows with the horizon at first
    assert avg[0] < avg[5] < avg[13]


def test_cmu_predict_windows_are_reproducible_and_listed(data_root, cmu_ckpt):
    a = ev.cmu_predict(cmu_ckpt, data_root, max_windows=3, samples=2, variants=("sliding",), progress=False)
    b = ev.cmu_predict(cmu_ckpt, data_root, max_windows=3, samples=2, variants=("sliding",), progress=False)
    assert a.windows == b.windows and len(a.windows) > 0
    assert a.to_dict()["data"] == b.to_dict()["data"]
    assert a.data["sliding"]["windows"]["walking"] == 3
    assert any("walking/walking_1.txt" in w for w in a.windows)
    text = a.text()
    assert "1000/417ms" in text and "loader units" in text and "NOT" in text  # both labels, units, partial data


def test_lafan_framing_faces_the_hips_along_x_and_centres_the_root():
    rng = np.random.default_rng(0)
    w = rng.normal(size=(5, 12, 4, 3)).astype(np.float32)
    c = ev._canonicalize(w, root=0, hips=(1, 2), frame=9)
    hip = c[:, 9, 1] - c[:, 9, 2]
    np.testing.assert_allclose(hip[:, 2], 0.0, atol=1e-5)  # left hip straight along +X of the right one
    assert (hip[:, 0] > 0).all()
    np.testing.assert_allclose(c[:, :, 0, [0, 2]].mean(axis=1), 0.0, atol=1e-5)
    dist = lambda x: np.linalg.norm(x[:, :, 1] - x[:, :, 3], axis=-1)
    np.testing.assert_allclose(dist(c), dist(w), atol=1e-5)  # a rigid motion
    moved = ev._canonicalize(w + 1.0, 0, (1, 2), 9, reference=w)  # framed by another window: shifted by the same
    np.testing.assert_allclose(moved - c, np.broadcast_to(moved[:, :1, :1] - c[:, :1, :1], c.shape), atol=1e-5)


# ---------------------------------------------------------------------------------------------- model path
def test_synthesize_batch_equals_the_api(data_root, cmu_ckpt):
    synth = load(cmu_ckpt)
    seq = ev.read_cmu_protocol_file(data_root / "cmu_mocap/test/walking/walking_1.txt")
    windows = np.stack([seq.global_m[10:45], seq.global_m[60:95]])
    mask = np.zeros((35, 38), bool)
    mask[:10] = True
    batch = ev.synthesize_batch(synth, windows, mask, samples=3, seed=7)
    assert batch.shape == (2, 3, 35, 38, 3)
    for b in range(2):
        api = synth.complete(windows[b], mask, samples=3, seed=7)
        for k in range(3):
            np.testing.assert_allclose(batch[b, k], api[k].positions, atol=1e-5)
    np.testing.assert_array_equal(batch[:, :, :10], np.repeat(windows[:, None, :10], 3, axis=1))
    assert not np.allclose(batch[0, 0, 10:], batch[0, 1, 10:])  # samples differ where nothing is given


def test_synthesize_batch_equals_the_api_where_nothing_is_given(data_root, cmu_ckpt):
    """Windows with nothing given draw z from the latent bank, in the batch as in `complete` (same draws), each
    with its own action; windows with given frames in the same batch use the conditional prior."""
    synth = load(cmu_ckpt)
    assert synth.latents is not None
    seq = ev.read_cmu_protocol_file(data_root / "cmu_mocap/test/walking/walking_1.txt")
    windows = np.stack([seq.global_m[10:45], np.zeros((35, 38, 3), np.float32), np.zeros((35, 38, 3), np.float32)])
    mask = np.zeros((3, 35, 38), bool)
    mask[0, :10] = True
    actions = [0, 2, 5]
    batch = ev.synthesize_batch(synth, windows, mask, samples=2, seed=3, action=np.array(actions))
    for b in range(3):
        api = synth.complete(windows[b], mask[b], action=synth.actions[actions[b]], samples=2, seed=3)
        for k in range(2):
            np.testing.assert_allclose(batch[b, k], api[k].positions, atol=1e-5)
    assert not np.allclose(batch[1], batch[2], atol=1e-3)  # another action, other codes


def test_nearest_neighbour_shifted_finds_a_window_moved_on_the_ground():
    rng = np.random.default_rng(0)
    pool = rng.normal(size=(20, 8, 4, 3)).astype(np.float32)
    x = pool[[13]] + np.array([2.0, 0.0, -1.5], np.float32)
    mask = rng.random((1, 8, 4)) < 0.6
    out = ev.nearest_neighbour_shifted(x, mask, pool)
    np.testing.assert_allclose(out, x, atol=1e-5)


# ---------------------------------------------------------------------------------------------- every protocol
def _cli_json(capsys, *args):
    code = main(["evaluate", *args, "--json", "--quiet"])
    assert code == 0
    return json.loads(capsys.readouterr().out)


def _all_finite(table):
    return all(math.isfinite(v) for r in table["rows"] for v in r if isinstance(v, float))


@pytest.mark.slow
def test_cmu_protocols_run_on_a_few_windows(capsys, data_root, cmu_ckpt):
    for protocol in ("cmu-predict", "cmu-stochastic", "completion"):
        out = _cli_json(capsys, "--protocol", protocol, "--checkpoint", cmu_ckpt, "--data-root", str(data_root),
                        "--max-windows", "2", "--samples", "3")
        assert out["protocol"] == protocol and out["windows"] and out["tables"]
        assert all(_all_finite(t) for t in out["tables"])
        assert any("partial" in n.lower() for n in out["notes"])
    stoch = ev.cmu_stochastic(cmu_ckpt, data_root, max_windows=2, samples=4, progress=False)
    avg = stoch.data["average"]
    assert avg["zero-velocity"]["APD"] == 0.0 and avg["model (4 samples)"]["APD"] > 0.0
    assert avg["nearest-neighbour (4 training futures)"]["APD"] > 0.0
    # one sample: best-of-K is that sample, so the zero-velocity FDE is its plain final-pose error
    assert avg["zero-velocity"]["FDE"] > 0.0


@pytest.mark.slow
def test_bandai_protocols_run_on_a_few_windows(capsys, data_root, bandai_ckpt, tmp_path):
    out = _cli_json(capsys, "--protocol", "bandai-inbetween", "--checkpoint", bandai_ckpt, "--data-root",
                    str(data_root), "--max-windows", "4", "--samples", "2")
    l2p = out["data"]["methods"]
    # interpolation beats holding the last context pose once the gap is long
    assert l2p["interpolation"]["L2P"][-1] < l2p["zero-velocity"]["L2P"][-1]
    assert len(l2p["interpolation"]["L2P"]) == 3
    out = _cli_json(capsys, "--protocol", "completion", "--checkpoint", bandai_ckpt, "--data-root", str(data_root),
                    "--max-windows", "2", "--samples", "2")
    assert "bandai" in out["data"] and out["data"]["bandai"]["windows"] == 2
    rec_dir = tmp_path / "rec"
    ev.train_recognizer(rec_dir, data_root, steps=3, batch=8, progress=False)
    out = _cli_json(capsys, "--protocol", "action-generation", "--checkpoint", bandai_ckpt, "--data-root",
                    str(data_root), "--max-windows", "20", "--samples", "2", "--recognizer", str(rec_dir),
                    "--temperatures", "0,1")
    methods = out["data"]["methods"]
    assert set(methods) >= {"real test windows (ceiling)", "model (temperature 0)", "model (temperature 1)",
                            "model, conditional prior (temperature 1)"}  # the checkpoint has a latent bank
    assert methods["model (temperature 1)"] != methods["model, conditional prior (temperature 1)"]
    assert out["data"]["pairs"] == 70 and out["data"]["test_windows"] == 20
    assert methods["real test windows (ceiling)"]["FID_test"] == 0.0


@pytest.mark.slow
def test_shipped_recognizer_recognises_real_test_windows(data_root):
    if not (ev.RECOGNIZER_DIR / "model.safetensors").is_file():
        pytest.skip("no shipped recogniser")
    rec = ev.load_recognizer()
    clips = load_clips("bandai", "test", data_root)
    x, a, s = ev._labelled_windows(clips, rec.window, rec.window // 2, rec.actions, rec.styles)
    _, la, ls = rec.features(x[::3])
    assert ev.metrics.recognition_accuracy(la, a[::3]) > 0.5  # 10 actions: chance is 0.1
    assert ev.metrics.recognition_accuracy(ls, s[::3]) > 0.3  # 7 styles: chance is 0.14


@pytest.mark.slow
def test_speed_protocol_reports_flops_and_matmul_rate(data_root, cmu_ckpt):
    res = ev.speed(cmu_ckpt, data_root, samples=(1, 2), repeats=1, presets=("cpu",), train_batch={"cpu": 4},
                   progress=False)
    assert res.data["matmul_gflops"] > 0
    assert res.data["synthesis"][2]["flops_per_call"] > res.data["synthesis"][1]["flops_per_call"] > 0
    assert res.data["training"]["cpu"]["samples_per_sec"] > 0 and res.data["training"]["cpu"]["batch"] == 4


def test_cli_refuses_bad_arguments(capsys, data_root, cmu_ckpt):
    assert main(["evaluate", "--protocol", "cmu-predict", "--max-windows", "0"]) == 2
    assert "--max-windows" in capsys.readouterr().err
    assert main(["evaluate", "--protocol", "cmu-predict", "--checkpoint", "/nonexistent/ckpt", "--quiet"]) == 2
    assert "nonexistent" in capsys.readouterr().err
    assert main(["evaluate", "--protocol", "bandai-inbetween", "--checkpoint", cmu_ckpt, "--data-root",
                 str(data_root), "--quiet"]) == 2
    assert "skeleton" in capsys.readouterr().err
