"""Training on real CMU data with a tiny network: overfitting one batch, exact resumption (in process and through
the CLI after SIGKILL), checkpoint failure modes, and DDP over two gloo processes against one process."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import torch

from motionsynth import checkpoint as ckpt
from motionsynth.config import Config, preset
from motionsynth.errors import CheckpointError
from motionsynth.model import CVAE
from motionsynth.train import Data, Dist, Trainer, prepare_data, record, resolve_bf16, resolve_fps, resume, save

pytestmark = pytest.mark.slow  # every test reads the whole CMU training set (once per module)

REPO = Path(__file__).resolve().parents[1]
STATE_KEYS = ("model", "disc", "disc_rec", "classifier")


def tiny_config(**train) -> Config:
    """preset('cpu') shrunk to seconds: T=32, widths 16/32, latent 8, discriminators of width 16, batch 8, in
    float32 unless ``bf16=True`` is asked for (the tests compare losses and states to float32 precision)."""
    cfg = preset("cpu")
    cfg.model = replace(cfg.model, window=32, widths=(16, 32), latent_channels=8, disc_width=16)
    cfg.train = replace(cfg.train, **{"batch_size": 8, "bf16": False, **train})
    return resolve_fps(cfg)


@pytest.fixture(scope="module")
def data(data_root: Path) -> Data:
    return prepare_data(tiny_config(), data_root, verbose=False)


def run_steps(trainer: Trainer, n: int) -> list[dict[str, float]]:
    return [trainer.train_step(trainer.next_batch()) for _ in range(n)]


def states(trainer: Trainer) -> dict[str, torch.Tensor]:
    """Every weight and buffer of every network, and the optimisers' moments, by name."""
    out = {}
    for name in STATE_KEYS:
        module = getattr(trainer, name)
        if module is not None:
            out.update({f"{name}.{k}": v.detach().clone() for k, v in module.state_dict().items()})
    for name in ("opt_g", "opt_d"):
        opt = getattr(trainer, name)
        if opt is not None:
            for pid, st in opt.state_dict()["state"].items():
                out.update({f"{name}.{pid}.{k}": torch.as_tensor(v).clone() for k, v in st.items()})
    return out


# ------------------------------------------------------------------------------------------------ learning
def test_one_batch_overfit(data: Data):
    """The same 8 real windows 80 times: the appearance losses of both paths fall by more than 10x.

    The paper's (non-residual) decoder, a high learning rate and no discriminators; measured 1.72 -> 0.095 (18x)
    for the reconstruction path and 1.72 -> 0.089 (19x) for the generative path."""
    cfg = tiny_config(w_adversarial=0.0, lr=1e-2)
    cfg.model.residual = False
    trainer = Trainer(cfg, data)
    batch = trainer.next_batch()
    logs = [trainer.train_step(batch) for _ in range(80)]
    first, last = logs[0], logs[-1]
    for key in ("app_rec", "app_gen"):
        print(f"{key}: {first[key]:.4f} -> {last[key]:.4f} ({first[key] / last[key]:.1f}x)")
        assert first[key] / last[key] > 10.0
    assert all(np.isfinite(v) for entry in logs for v in entry.values())
    assert trainer.step == 80


def test_train_step_logs_every_loss(data: Data):
    trainer = Trainer(tiny_config(), data)
    logs = trainer.train_step(trainer.next_batch())
    assert set(logs) == {"app_rec", "kl_rec", "app_gen", "kl_gen", "adv", "fm", "cls_g", "d", "d_rec", "cls_real",
                         "total"}
    tc = trainer.cfg.train
    expected = (tc.w_appearance * (logs["app_rec"] + logs["app_gen"]) + tc.w_kl * (logs["kl_rec"] + logs["kl_gen"])
                + tc.w_adversarial * logs["adv"] + tc.w_feature_matching * logs["fm"] + tc.w_classifier * logs["cls_g"])
    assert logs["total"] == pytest.approx(expected, rel=1e-5)
    one_branch = Trainer(tiny_config(two_branch=False, w_adversarial=0.0), data)
    assert set(one_branch.train_step(one_branch.next_batch())) == {"app_rec", "kl_rec", "kl_gen", "total"}


def test_bf16_autocast_runs_on_the_cpu_and_stays_near_float32(data: Data):
    """The same first batch in float32 and under bf16 autocast: every loss term within 5 % or 0.002 (bf16 keeps 8
    bits of mantissa, about 0.4 % of outputs of order 1), finite, and the weights move."""
    exact, fast = Trainer(tiny_config(), data), Trainer(tiny_config(bf16=True), data)
    before = {k: v.clone() for k, v in fast.model.state_dict().items()}
    a, b = exact.train_step(exact.next_batch()), fast.train_step(fast.next_batch())
    assert set(a) == set(b) and all(np.isfinite(v) for v in b.values())
    for key in ("app_rec", "app_gen", "kl_rec", "kl_gen", "total"):
        assert b[key] == pytest.approx(a[key], rel=0.05, abs=2e-3), key
    assert any(not torch.equal(before[k], v) for k, v in fast.model.state_dict().items())


def test_the_callers_config_is_not_changed(data: Data):
    cfg = tiny_config()
    copy = Config.from_dict(cfg.to_dict())
    trainer = Trainer(cfg, data)
    assert cfg.to_dict() == copy.to_dict()
    assert trainer.cfg.model.num_joints == data.train.skeleton.num_joints


def test_optional_losses_join_the_total(data: Data):
    trainer = Trainer(tiny_config(w_velocity=3.0, w_speed=7.0), data)
    logs = trainer.train_step(trainer.next_batch())
    assert {"vel_rec", "vel_gen", "speed_gen"} <= set(logs)
    tc = trainer.cfg.train
    expected = (tc.w_appearance * (logs["app_rec"] + logs["app_gen"]) + tc.w_kl * (logs["kl_rec"] + logs["kl_gen"])
                + 3.0 * (logs["vel_rec"] + logs["vel_gen"]) + 7.0 * logs["speed_gen"]
                + tc.w_adversarial * logs["adv"] + tc.w_feature_matching * logs["fm"] + tc.w_classifier * logs["cls_g"])
    assert logs["total"] == pytest.approx(expected, rel=1e-5)


def test_learning_rate_falls_to_a_tenth_over_the_last_steps(data: Data):
    trainer = Trainer(tiny_config(steps=10, lr_decay_steps=4), data)
    lr = trainer.cfg.train.lr
    seen = []
    for _ in range(10):
        trainer.train_step(trainer.next_batch())
        seen.append([g["lr"] for opt in (trainer.opt_g, trainer.opt_d) for g in opt.param_groups])
    expected = [lr] * 6 + [lr * (1 - 0.9 * k / 4) for k in (1, 2, 3, 4)]
    for step_lrs, want in zip(seen, expected):
        assert step_lrs == pytest.approx([want] * len(step_lrs))


def test_every_checkpoint_carries_a_latent_bank(data: Data, tmp_path: Path):
    """The posterior codes of training windows with nothing given, per label, for generation from nothing; the
    record says how many, and the synthesiser loads them."""
    from motionsynth.synthesize import load

    trainer = Trainer(tiny_config(), data)
    run_steps(trainer, 1)
    folder = save(trainer, tmp_path / "run")
    tensors = ckpt.load_tensors(folder)
    n = ckpt.load_record(folder)["latent_bank"]["codes"]
    assert tensors["latents.mu"].shape == (n, 8, 4) == tensors["latents.logvar"].shape
    actions = tensors["latents.action"]
    assert set(actions.tolist()) == set(range(len(data.labels["action"])))  # every action has codes
    assert max((actions == a).sum() for a in actions.unique()) <= 32
    synth = load(folder)
    assert synth.latents is not None and len(synth.latents) == n


# ------------------------------------------------------------------------------------------------ resumption
def test_resume_reproduces_the_uninterrupted_run_exactly(data: Data, tmp_path: Path):
    # A: 6 steps, checkpointed after step 3 (as the training loop does)
    a = Trainer(tiny_config(), data)
    first_a = run_steps(a, 3)
    save(a, tmp_path / "a")
    rest_a = run_steps(a, 3)
    # B: 3 steps and a checkpoint, then the process "dies"
    b = Trainer(tiny_config(), data)
    assert run_steps(b, 3) == first_a
    save(b, tmp_path / "b")
    del b
    # C: a fresh trainer with other initial weights and random streams, resumed from B's checkpoint
    c = Trainer(tiny_config(seed=123), data)
    torch.manual_seed(999)
    resume(c, tmp_path / "b")
    assert c.step == 3
    rest_c = run_steps(c, 3)
    assert rest_c == rest_a  # every loss of every step, bit for bit
    sa, sc = states(a), states(c)
    assert sa.keys() == sc.keys() and len(sa) > 100
    assert all(torch.equal(sa[k], sc[k]) for k in sa), [k for k in sa if not torch.equal(sa[k], sc[k])][:5]


def test_save_writes_atomically_and_prunes(data: Data, tmp_path: Path, monkeypatch: pytest.MonkeyPatch):
    cfg = tiny_config(keep_checkpoints=2)
    trainer = Trainer(cfg, data)
    run = tmp_path / "run"
    for _ in range(3):
        run_steps(trainer, 1)
        save(trainer, run)
    assert sorted(p.name for p in run.iterdir()) == ["latest", "step-0000002", "step-0000003"]
    assert (run / "latest").read_text().strip() == "step-0000003"
    assert sorted(p.name for p in (run / "step-0000003").iterdir()) == [ckpt.RECORD_FILE, ckpt.MODEL_FILE,
                                                                       ckpt.TRAIN_FILE]
    record = ckpt.load_record(run)
    assert record["step"] == 3 and record["window"] == 32 and record["skeleton"]["name"] == "cmu38"
    assert record["labels"]["action"] == data.labels["action"]

    # a crash half-way through writing the next checkpoint (disk full) leaves the last one named and intact
    run_steps(trainer, 1)
    real_save = ckpt.save_file

    def crash_after_half(tensors, path, *args, **kw):
        real_save(tensors, path, *args, **kw)
        Path(path).write_bytes(Path(path).read_bytes()[:100])
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(ckpt, "save_file", crash_after_half)
    with pytest.raises(OSError, match="No space"):
        save(trainer, run)
    monkeypatch.undo()
    assert sorted(p.name for p in run.iterdir()) == ["latest", "step-0000002", "step-0000003"]  # no temp folder left
    assert ckpt.load_record(run)["step"] == 3
    assert ckpt.load_tensors(run) and ckpt.load_tensors(run, ckpt.TRAIN_FILE)


# ------------------------------------------------------------------------------------------------ bad checkpoints
@pytest.fixture
def saved(data: Data, tmp_path: Path) -> Path:
    trainer = Trainer(tiny_config(), data)
    run_steps(trainer, 1)
    return save(trainer, tmp_path / "run")


def resume_into_fresh_trainer(data: Data, where: Path) -> None:
    resume(Trainer(tiny_config(), data), where)


def test_truncated_weights_are_a_checkpoint_error(data: Data, saved: Path):
    path = saved / ckpt.MODEL_FILE
    whole = path.read_bytes()
    for size in (len(whole) // 2, 5):  # cut in the tensor data, then inside the 8-byte header length
        path.write_bytes(whole[:size])
        with pytest.raises(CheckpointError, match="corrupt or truncated") as err:
            resume_into_fresh_trainer(data, saved.parent)
        assert str(path) in str(err.value)
    train_path = saved / ckpt.TRAIN_FILE
    train_path.write_bytes(train_path.read_bytes()[:-1000])
    with pytest.raises(CheckpointError, match="corrupt or truncated") as err:
        ckpt.load_tensors(saved, ckpt.TRAIN_FILE)
    assert str(train_path) in str(err.value)


def test_corrupt_record_is_a_checkpoint_error(data: Data, saved: Path):
    path = saved / ckpt.RECORD_FILE
    path.write_text(path.read_text()[:200])
    with pytest.raises(CheckpointError, match="corrupt or truncated") as err:
        resume_into_fresh_trainer(data, saved.parent)
    assert str(path) in str(err.value)
    path.write_bytes(b"\xff\xfe\x00garbage")
    with pytest.raises(CheckpointError, match="corrupt or truncated"):
        ckpt.load_record(saved)
    path.write_text(json.dumps({"hello": 1}))
    with pytest.raises(CheckpointError, match="not a motionsynth-checkpoint record") as err:
        ckpt.load_record(saved)
    assert str(path) in str(err.value)


def test_unknown_version_is_a_checkpoint_error(data: Data, saved: Path):
    path = saved / ckpt.RECORD_FILE
    record = json.loads(path.read_text())
    record["version"] = 99
    path.write_text(json.dumps(record))
    with pytest.raises(CheckpointError, match="version 99 is unknown") as err:
        resume_into_fresh_trainer(data, saved)
    assert str(saved) in str(err.value)


def test_checkpoint_for_another_skeleton_is_a_checkpoint_error(data: Data, data_root: Path, saved: Path):
    from motionsynth.formats import load

    bvh = sorted((data_root / "bandai_namco_2" / "data").glob("*.bvh"))[0]
    other = load(bvh).skeleton
    path = saved / ckpt.RECORD_FILE
    record = json.loads(path.read_text())
    record["skeleton"] = other.to_dict()
    path.write_text(json.dumps(record))
    with pytest.raises(CheckpointError, match="trained on skeleton") as err:
        resume_into_fresh_trainer(data, saved)
    message = str(err.value)
    assert str(saved) in message and "cmu38" in message and f"{other.num_joints} joints" in message


def test_weights_of_another_size_are_a_checkpoint_error(data: Data, saved: Path):
    cfg = tiny_config()
    cfg.model.widths = (24, 48)
    with pytest.raises(CheckpointError, match="do not fit the network") as err:
        resume(Trainer(cfg, data), saved)
    assert str(saved) in str(err.value)


def test_missing_pieces_are_checkpoint_errors(data: Data, saved: Path, tmp_path: Path):
    (saved / ckpt.TRAIN_FILE).unlink()
    with pytest.raises(CheckpointError, match=f"{ckpt.TRAIN_FILE} is missing"):
        resume_into_fresh_trainer(data, saved)
    with pytest.raises(CheckpointError, match="does not exist"):
        ckpt.resolve(tmp_path / "nowhere")
    (tmp_path / "empty").mkdir()
    with pytest.raises(CheckpointError, match="is not a motionsynth checkpoint"):
        ckpt.resolve(tmp_path / "empty")
    (saved.parent / "latest").write_text("step-0009999\n")
    with pytest.raises(CheckpointError, match="step-0009999 does not exist"):
        ckpt.resolve(saved.parent)


# ------------------------------------------------------------------------------------------------ the CLI
@pytest.fixture(scope="module")
def small_root(data_root: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A data root holding a few real CMU clips (symlinks), so that each CLI run loads in a moment."""
    root = tmp_path_factory.mktemp("cmu_subset")
    files = {"train": ["walking/walking_1.txt", "walking/walking_2.txt", "running/running_1.txt"],
             "test": ["walking/walking_1.txt", "running/running_1.txt"]}
    for split, names in files.items():
        for name in names:
            dst = root / "cmu_mocap" / split / name
            dst.parent.mkdir(parents=True, exist_ok=True)
            dst.symlink_to(data_root / "cmu_mocap" / split / name)
    return root


def cli_train(root: Path, out: Path, *extra: str, launcher: list[str] | None = None) -> list[str]:
    """The CLI run of the tests below: the cpu preset at batch 8, in float32 (the preset's bf16 autocast rounds
    differently with two ranks' half batches, and the DDP test compares weights to 1e-4); a resumed run keeps
    the settings it started with."""
    precision = [] if "--resume" in extra else ["--set", "train.bf16=false"]
    args = ["train", "--data", "cmu", "--data-root", str(root), "--preset", "cpu", "--batch-size", "8",
            *precision, "--checkpoint-every", "2", "--out", str(out), *extra]
    return (launcher or [sys.executable]) + ["-m", "motionsynth"] + args


ENV = {**os.environ, "OMP_NUM_THREADS": "1", "PYTHONPATH": str(REPO / "src")}


@pytest.fixture(scope="module")
def uninterrupted(small_root: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A CLI run of 6 steps that nobody interrupts (checkpoints at 2, 4 and 6 all kept)."""
    out = tmp_path_factory.mktemp("uninterrupted") / "run"
    done = subprocess.run(cli_train(small_root, out, "--steps", "6", "--keep-checkpoints", "5"), env=ENV,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr
    assert sorted(p.name for p in out.glob("step-*")) == ["step-0000002", "step-0000004", "step-0000006"]
    return out


def all_tensors(folder: Path) -> dict[str, torch.Tensor]:
    return {**ckpt.load_tensors(folder), **ckpt.load_tensors(folder, ckpt.TRAIN_FILE)}


def test_cli_killed_then_resumed_matches_the_uninterrupted_run(small_root: Path, uninterrupted: Path,
                                                               tmp_path: Path):
    out = tmp_path / "run"
    console = tmp_path / "killed.log"  # a file, not a pipe nobody reads, which could block the child
    with open(console, "w") as sink:
        proc = subprocess.Popen(cli_train(small_root, out, "--steps", "6"), env=ENV, stdout=sink,
                                stderr=subprocess.STDOUT)
        deadline = time.time() + 600
        while not (out / "latest").exists():
            assert proc.poll() is None, console.read_text()
            assert time.time() < deadline, "no checkpoint within 600 s"
            time.sleep(0.01)
        assert proc.poll() is None  # still training when killed
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
    assert proc.returncode == -signal.SIGKILL
    # whatever the moment of death, `latest` names a whole checkpoint, and so does every visible step folder
    killed_at = ckpt.load_record(out)["step"]
    print(f"killed with `latest` at step {killed_at}; step folders {sorted(p.name for p in out.glob('step-*'))}")
    assert killed_at in (2, 4)
    for folder in out.glob("step-*"):
        assert ckpt.load_record(folder)["step"] == int(folder.name[5:])
        assert all_tensors(folder)

    done = subprocess.run(cli_train(small_root, out, "--steps", "6", "--resume"), env=ENV, capture_output=True,
                          text=True, timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr
    assert f"resumed {out} at step {killed_at}" in done.stdout
    assert "finished at step 6" in done.stdout
    assert (out / "latest").read_text().strip() == "step-0000006"
    resumed, reference = all_tensors(out / "step-0000006"), all_tensors(uninterrupted / "step-0000006")
    assert resumed.keys() == reference.keys()
    assert all(torch.equal(resumed[k], reference[k]) for k in reference), "resumed run differs from uninterrupted"


def test_cli_resume_from_a_corrupt_checkpoint_is_one_clear_line(small_root: Path, uninterrupted: Path,
                                                              tmp_path: Path):
    import shutil

    out = tmp_path / "run"
    shutil.copytree(uninterrupted, out)
    model = out / "step-0000006" / ckpt.MODEL_FILE
    model.write_bytes(model.read_bytes()[:1000])
    done = subprocess.run(cli_train(small_root, out, "--steps", "8", "--resume"), env=ENV, capture_output=True,
                          text=True, timeout=600)
    assert done.returncode == 2, done.stdout + done.stderr
    assert "Traceback" not in done.stderr
    assert f"{model} is corrupt or truncated" in done.stderr


def test_cli_init_from_fine_tunes_under_new_settings(small_root: Path, uninterrupted: Path, tmp_path: Path):
    """--init-from starts a new run from another run's checkpoint (weights, optimiser, step) under this
    command's settings, and the record keeps where it came from."""
    out = tmp_path / "tuned"
    source = uninterrupted / "step-0000006"
    done = subprocess.run(cli_train(small_root, out, "--steps", "8", "--init-from", str(source),
                                    "--set", "train.w_velocity=5"), env=ENV, capture_output=True, text=True,
                          timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr
    assert f"initialised from {source} at step 6" in done.stdout
    assert sorted(p.name for p in out.glob("step-*")) == ["step-0000008"]
    record = ckpt.load_record(out)
    assert record["step"] == 8 and record["config"]["train"]["w_velocity"] == 5.0
    lineage = record["initialised_from"]
    assert lineage["checkpoint"] == str(source) and lineage["step"] == 6
    assert lineage["config"]["train"]["w_velocity"] == 0.0
    assert json.loads((out / "config.json").read_text())["train"]["w_velocity"] == 5.0
    # the next link of the chain keeps the settings it comes from without repeating them
    chained = subprocess.run(cli_train(small_root, tmp_path / "chained", "--steps", "9", "--init-from", str(out)),
                             env=ENV, capture_output=True, text=True, timeout=600)
    assert chained.returncode == 0, chained.stdout + chained.stderr
    settings = next(line for line in chained.stdout.splitlines() if line.startswith(f"settings of {out}: "))
    assert "the 'cpu' preset on --data cmu with " in settings and "--set train.w_velocity=5.0" in settings
    assert ckpt.load_record(tmp_path / "chained")["config"]["train"]["w_velocity"] == 5.0
    for extra, words in ((("--init-from", str(source), "--resume"), "--resume and --init-from exclude each other"),
                         (("--resume", "--set", "train.w_speed=1"), "--set does not apply with --resume"),
                         (("--init-from", str(source)), "is at step 6; --steps counts from the first run's step 0"),
                         (("--init-from", str(source), "--set", "model.widths=(8,16)"), "networks do not fit"),
                         (("--init-from", str(source), "--preset", "paper"), "drop --preset paper")):
        steps = "6" if "--set does not" not in words and "step 6" in words else "8"
        refused = subprocess.run(cli_train(small_root, tmp_path / "refused", "--steps", steps, *extra), env=ENV,
                                 capture_output=True, text=True, timeout=600)
        assert refused.returncode != 0 and words in refused.stderr, refused.stderr
        assert "Traceback" not in refused.stderr


# ------------------------------------------------------------------------------------------------ DDP
def _ddp_worker(rank: int, world: int, cfg: dict, data: Data, steps: int, folder: str) -> None:
    """One gloo rank: ``steps`` training steps, then its losses and every weight saved to ``folder``."""
    import torch.distributed as dist

    torch.set_num_threads(1)
    dist.init_process_group("gloo", init_method=f"file://{folder}/rendezvous", rank=rank, world_size=world)
    try:
        trainer = Trainer(Config.from_dict(cfg), data, "cpu", Dist(rank, world, rank))
        losses = run_steps(trainer, steps)
        torch.save({"losses": losses, "states": states(trainer)}, f"{folder}/rank{rank}.pt")
    finally:
        dist.destroy_process_group()


def ddp_config() -> Config:
    """tiny_config with spectral norm in the generator too (the paper's networks) and Adam at 5e-4, betas
    (0.5, 0.999). Adam turns the float summation noise of gradients whose true value is ~0 into steps of +-lr;
    the cpu preset's zero-initialised output layers and its 1e-3 / beta1 0.9 leave enough of those that the
    weights end up to 4.6e-4 apart after 4 steps, which says nothing about DDP's arithmetic. The velocity and
    speed losses are on: their denominators depend on the masks, so each rank must divide by the global count."""
    cfg = tiny_config(lr=5e-4, betas=(0.5, 0.999), w_velocity=3.0, w_speed=7.0)
    cfg.model.generator_spectral_norm = True
    return cfg


def test_ddp_two_gloo_processes_match_one_process(data: Data, tmp_path: Path):
    """2 ranks x 4 windows == 1 process x 8 windows: same weights on both ranks, same losses as one process.

    Every process runs one thread (with two threads in the reference alone the summation order differs and Adam
    amplifies it: a 1.6e-3 drift over 4 steps was measured)."""
    import torch.multiprocessing as mp

    steps = 4
    cfg = ddp_config()
    mp.spawn(_ddp_worker, args=(2, cfg.to_dict(), data, steps, str(tmp_path)), nprocs=2, join=True)
    r0, r1 = (torch.load(tmp_path / f"rank{r}.pt") for r in (0, 1))
    # both ranks hold identical networks (and optimiser moments): gradients were averaged, not kept per rank
    assert r0["states"].keys() == r1["states"].keys()
    assert all(torch.equal(r0["states"][k], r1["states"][k]) for k in r0["states"])
    assert r0["losses"] == r1["losses"]  # the logged losses are all-reduced

    # One thread, as in the workers: the same summation order on both sides of the comparison.
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        single = Trainer(ddp_config(), data)
        reference = run_steps(single, steps)
    finally:
        torch.set_num_threads(threads)
    worst = max(abs(d[k] - r[k]) / max(abs(r[k]), 1e-3) for d, r in zip(r0["losses"], reference) for k in r)
    print(f"DDP vs one process: worst relative loss difference {worst:.2e}")
    for step, (ddp_logs, ref_logs) in enumerate(zip(r0["losses"], reference)):
        assert ddp_logs.keys() == ref_logs.keys()
        for k in ref_logs:
            assert ddp_logs[k] == pytest.approx(ref_logs[k], rel=1e-4, abs=1e-6), (step, k, ddp_logs[k], ref_logs[k])
    ref_states = states(single)
    # The conv1 bias of every decoder block feeds only an instance normalisation, which removes it: its true
    # gradient is 0, and Adam turns the rounding noise left in it into steps of +-lr. It cannot change any output.
    dead = {f"model.decoder.blocks.{i}.conv1.bias" for i in range(4)}
    weights = [k for k in ref_states if not k.startswith("opt_") and k not in dead]
    diff = torch.cat([(r0["states"][k] - ref_states[k]).abs().flatten() for k in weights]).double()
    near = torch.quantile(diff, 0.999).item()
    print(f"DDP vs one process: weight differences: 99.9th percentile {near:.2e}, largest {diff.max().item():.2e}")
    # A tenth of one Adam step (lr 5e-4) for all but 0.1 % of the weights. The few beyond it are weights whose
    # gradient is near rounding level, where Adam's normalised step turns summation-order noise into steps of
    # up to +-lr: measured 21 of 525,372 weights over 5e-5 (AMD EPYC, AVX2; the largest 2.4e-4), against 9.6e-6
    # for every weight on an AMX machine. Gradients that were not the global batch's (a rank dividing by its own
    # count) would move most weights in other directions.
    assert near < 5e-5
    # and the trained networks compute the same function (dead biases included), to a small share of what the
    # four steps changed in it: measured 2.6e-6 of ~1 on an AMX machine, 1.2e-3 on AMD EPYC (AVX2), where the few
    # weights above moved by up to 2.4e-4; the steps themselves move the outputs by tenths.
    ddp_model = CVAE(single.model.cfg)
    ddp_model.load_state_dict({k[len("model."):]: v for k, v in r0["states"].items() if k.startswith("model.")})
    untrained = Trainer(ddp_config(), data).model
    batch = single.next_batch()
    outputs = [m.eval().sample(batch.series, batch.mask, batch.action, base=batch.base,
                               generator=torch.Generator().manual_seed(0)) for m in (ddp_model, single.model, untrained)]
    out_diff = (outputs[0] - outputs[1]).abs().max().item()
    trained_by = (outputs[1] - outputs[2]).abs().max().item()
    print(f"DDP vs one process: largest output difference {out_diff:.2e}; the steps moved the outputs by "
          f"up to {trained_by:.2e}")
    assert out_diff < 0.02 * trained_by


def test_torchrun_cli_matches_one_process(small_root: Path, uninterrupted: Path, tmp_path: Path):
    """`torchrun --nproc-per-node 2 -m motionsynth train`: rank 0 alone writes the run, whose weights after two
    steps match the one-process CLI run's (global batch 8 in both)."""
    torchrun = Path(sys.executable).with_name("torchrun")
    if not torchrun.exists():
        pytest.skip(f"{torchrun} not installed")
    out = tmp_path / "run"
    launcher = [str(torchrun), "--standalone", "--nproc-per-node", "2"]  # + "-m motionsynth train ..."
    done = subprocess.run(cli_train(small_root, out, "--steps", "2", launcher=launcher), env=ENV,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stdout.count("finished at step 2") == 2  # both ranks ran to the end
    assert sorted(p.name for p in out.glob("step-*")) == ["step-0000002"]
    log = [json.loads(line) for line in (out / "log.jsonl").read_text().splitlines()]
    ref_log = [json.loads(line) for line in (uninterrupted / "log.jsonl").read_text().splitlines()]
    first, ref_first = log[0], ref_log[0]
    assert first["step"] == ref_first["step"] == 1
    for k, v in ref_first.items():
        if k not in ("step", "time", "sec_per_step"):
            assert first[k] == pytest.approx(v, rel=1e-4, abs=1e-6), k
    ddp_w, ref_w = ckpt.load_tensors(out), ckpt.load_tensors(uninterrupted / "step-0000002")
    assert ddp_w.keys() == ref_w.keys()
    assert max((ddp_w[k] - ref_w[k]).abs().max().item() for k in ref_w) < 1e-4


def test_the_gpu_script_stops_at_its_time_budget_and_exports_flat(small_root: Path, tmp_path: Path):
    """scripts/train_gpu.py on the CPU at a tiny size: a 1-second budget stops the run long before its step
    limit, with a validated checkpoint whose files land in OUT itself, and OUT continues with --init-from."""
    out = tmp_path / "gpu"
    tiny = ["--set", "model.widths=16,32", "--set", "model.latent_channels=8",
            "--set", "model.disc_width=16", "--set", "train.val_windows=4"]
    done = subprocess.run([sys.executable, str(REPO / "scripts" / "train_gpu.py"), str(out), "--preset", "cpu",
                           "--device", "cpu", "--data-root", str(small_root), "--batch-size", "4",
                           "--minutes", str(1 / 60), "--steps", "100000", *tiny],
                          env=ENV, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "time budget of 1 s spent at step" in done.stdout + done.stderr
    record = json.loads((out / "checkpoint.json").read_text())
    assert 0 < record["step"] < 100000 and record["config"]["train"]["bf16"] is True
    assert set(record["validation"]) == {"predict 10->25", "inbetween gap 30", "keyframes every 8",
                                         "left_arm missing", "random 50%"}
    assert {p.name for p in out.iterdir()} == {"model.safetensors", "checkpoint.json", "train.safetensors",
                                               "log.jsonl", "run"}
    again = subprocess.run(cli_train(small_root, tmp_path / "next", "--steps", str(record["step"] + 2),
                                     "--init-from", str(out), "--batch-size", "4", *tiny),
                           env=ENV, capture_output=True, text=True, timeout=600)
    assert again.returncode == 0, again.stderr[-2000:]
    assert f"initialised from {out} at step {record['step']}" in again.stdout


def test_a_checkpoint_names_the_code_its_run_started_with(data: Data, monkeypatch: pytest.MonkeyPatch):
    """A long run's checkpoints keep the revision of the code the process imported, though the working tree
    moves on to new commits while it trains."""
    monkeypatch.setattr(ckpt, "code_revision", lambda: "aaaaaaa")
    trainer = Trainer(tiny_config(), data)
    monkeypatch.setattr(ckpt, "code_revision", lambda: "bbbbbbb+dirty")
    assert record(trainer)["code_revision"] == "aaaaaaa"


@pytest.mark.parametrize("units", [False, True])
def test_the_cpu_preset_trains_in_bf16_only_where_the_cpu_has_bf16_units(data: Data, units: bool, tmp_path: Path,
                                                                          monkeypatch: pytest.MonkeyPatch):
    """``train.bf16`` left on auto (the cpu preset): bf16 autocast on a CPU with bf16 units, float32 without
    (with no warning); the record says which ran and why, and keeps auto in its settings, so that a chain continued
    on another CPU decides again there."""
    import motionsynth.train as train_module

    monkeypatch.setattr(train_module, "cpu_has_bf16_units", lambda: units)
    cfg = tiny_config()
    cfg.train.bf16 = None
    assert preset("cpu").train.bf16 is None
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        trainer = Trainer(cfg, data)
    assert trainer.bf16 is units
    meta = record(trainer)
    assert meta["precision"]["bf16"] is units and meta["config"]["train"]["bf16"] is None
    assert meta["precision"]["reason"].startswith("auto: ") and ("has no bf16" in meta["precision"]["reason"]) != units
    logs = trainer.train_step(trainer.next_batch())
    assert all(np.isfinite(v) for v in logs.values())
    if not units:  # the record's schema takes auto: the checkpoint loads as a synthesizer
        from motionsynth.synthesize import load

        assert load(save(trainer, tmp_path)).record["precision"]["bf16"] is False


def test_an_explicit_bf16_setting_wins(monkeypatch: pytest.MonkeyPatch):
    import motionsynth.train as train_module

    monkeypatch.setattr(train_module, "cpu_has_bf16_units", lambda: True)
    assert resolve_bf16(False, "cpu") == (False, "train.bf16=false as set")
    assert resolve_bf16(None, "cpu")[0] is True
    monkeypatch.setattr(train_module, "cpu_has_bf16_units", lambda: False)
    assert resolve_bf16(True, "cpu") == (True, "train.bf16=true as set")
    assert resolve_bf16(None, "cpu")[0] is False


def test_cpu_has_bf16_units_reads_the_cpu_flags_where_torch_cannot_tell(monkeypatch: pytest.MonkeyPatch):
    from motionsynth import hardware

    for probe in ("_is_avx512_bf16_supported", "_is_amx_tile_supported"):
        monkeypatch.delattr(torch.cpu, probe, raising=False)
    monkeypatch.setattr(hardware, "cpu_flags", lambda: {"avx2", "fma"})
    assert hardware.cpu_has_bf16_units() is False
    monkeypatch.setattr(hardware, "cpu_flags", lambda: {"avx2", "avx512_bf16"})
    assert hardware.cpu_has_bf16_units() is True


def test_bf16_on_a_cpu_without_bf16_units_warns(data: Data, monkeypatch: pytest.MonkeyPatch):
    import motionsynth.train as train_module

    monkeypatch.setattr(train_module, "cpu_has_bf16_units", lambda: False)
    with pytest.warns(UserWarning, match="without bf16 units"):
        Trainer(tiny_config(bf16=True), data)
    monkeypatch.setattr(train_module, "cpu_has_bf16_units", lambda: True)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        Trainer(tiny_config(bf16=True), data)
