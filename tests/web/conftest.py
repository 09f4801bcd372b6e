"""Test doubles and fixtures for the web editor's tests.

`LinearInterpolationSynthesizer` is a TEST DOUBLE with the interface of `motionsynth.synthesize.load()`'s
synthesizer (``complete``, ``generate``, ``actions``, ``styles``, ``skeleton``, ``fps``, ``window``): it fills
missing entries by linear interpolation in time (`motionsynth.baselines.linear_interpolation`) plus a small,
seeded, smooth wobble per sample, so that K samples differ and move. It is never used outside the tests; the
real server uses `motionsynth.synthesize.load(checkpoint)`.
"""

from __future__ import annotations

import shutil
import socket
import threading
import time
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest

from motionsynth.baselines import linear_interpolation
from motionsynth.formats import CMU_SKELETON
from motionsynth.motion import Motion

BANDAI_CLIP = "bandai_namco_2/data/dataset-2_walk_normal_007.bvh"
CMU_CLIP = "cmu_mocap/test/walking/walking_1.txt"
CHROMIUM = shutil.which("chromium")
# Chromium without a GPU draws WebGL with SwiftShader, which it only enables when asked.
CHROMIUM_ARGS = ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist",
                 "--no-sandbox", "--disable-dev-shm-usage"]


class LinearInterpolationSynthesizer:
    """TEST DOUBLE: linear interpolation of the missing entries plus a seeded wobble of up to 4 cm."""

    actions = ("walk", "run", "wave-both-hands")
    styles = ("normal", "elderly")
    fps = 30.0
    window = 48
    wobble_m = 0.04

    def __init__(self, skeleton=CMU_SKELETON):
        self.skeleton = skeleton
        self.calls: list[dict] = []

    def _wobble(self, shape: tuple[int, int], rng: np.random.Generator) -> np.ndarray:
        T, J = shape
        t = np.arange(T)[:, None, None] / self.fps
        freq = rng.uniform(0.4, 1.2, size=(1, J, 3))
        phase = rng.uniform(0, 2 * np.pi, size=(1, J, 3))
        return self.wobble_m * np.sin(2 * np.pi * freq * t + phase)

    def complete(self, motion: Motion, mask: np.ndarray, action=None, style=None, samples: int = 1, seed=None):
        mask = np.asarray(mask, bool)
        self.calls.append({"task": "complete", "frames": motion.num_frames, "samples": samples, "seed": seed,
                           "action": action, "style": style, "missing": int((~mask).sum())})
        if mask.any():
            filled = linear_interpolation(motion.positions, mask)
        else:  # nothing given: a rest pose standing where the clip starts
            filled = np.broadcast_to(motion.skeleton.rest_positions(), motion.positions.shape)
        rng = np.random.default_rng(seed)
        out = []
        for _ in range(samples):
            pos = np.where(mask[..., None], motion.positions, filled + self._wobble(mask.shape, rng))
            out.append(motion.with_positions(pos.astype(np.float32)))
        return out

    def generate(self, action, style=None, frames: int = 48, samples: int = 1, seed=None):
        self.calls.append({"task": "generate", "frames": frames, "samples": samples, "seed": seed,
                           "action": action, "style": style})
        rng = np.random.default_rng(seed)
        rest = self.skeleton.rest_positions()[None]
        rest = rest - [0.0, rest[..., 1].min(), 0.0]  # feet on the floor
        out = []
        for _ in range(samples):
            pos = rest + self._wobble((frames, self.skeleton.num_joints), rng)
            out.append(Motion(pos.astype(np.float32), self.skeleton, self.fps,
                              labels={"action": action} | ({"style": style} if style else {})))
        return out


class GatedSynthesizer(LinearInterpolationSynthesizer):
    """TEST DOUBLE that draws one sample only each time ``gate`` is released, to test progress and cancel."""

    def __init__(self):
        super().__init__()
        self.gate = threading.Semaphore(0)
        self.started = threading.Event()

    def complete(self, motion, mask, action=None, style=None, samples=1, seed=None):
        self.started.set()
        if not self.gate.acquire(timeout=10):
            raise TimeoutError("the test never released the gate")
        return super().complete(motion, mask, action, style, samples, seed)


class FailingSynthesizer(LinearInterpolationSynthesizer):
    """TEST DOUBLE whose completion always raises, as a model refusing a skeleton would."""

    def complete(self, *args, **kwargs):
        raise ValueError("skeleton 'bandai22' does not match the model's 'cmu38'")


@pytest.fixture
def double():
    return LinearInterpolationSynthesizer()


@pytest.fixture
def gated_double():
    return GatedSynthesizer()


@pytest.fixture
def failing_double():
    return FailingSynthesizer()


def repo_root() -> Path:
    return Path(__file__).resolve().parents[2]


# ---------------------------------------------------------------------------------------------- browser tests
@contextmanager
def running_server(app):
    """uvicorn on 127.0.0.1 and a free port, in a thread; yields the page's address with the app's access token
    (``http://127.0.0.1:PORT/?token=...``, what `motionsynth serve` prints)."""
    import uvicorn

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    server = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning"))
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 20
    while not server.started:
        if time.monotonic() > deadline or not thread.is_alive():
            raise RuntimeError("uvicorn did not start within 20 s")
        time.sleep(0.05)
    try:
        yield app.state.access.page_url(f"http://127.0.0.1:{port}")
    finally:
        server.should_exit = True
        thread.join(timeout=15)


@pytest.fixture
def live_server():
    """``with live_server(app) as url:`` serves ``app`` with uvicorn for a browser test."""
    return running_server


@pytest.fixture(scope="module")
def browser():
    """Headless Debian chromium driven by Playwright (skips when either is missing)."""
    if CHROMIUM is None:
        pytest.skip("Debian's chromium is not installed (apt-get install -y chromium)")
    sync_api = pytest.importorskip("playwright.sync_api")
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True, timeout=60_000)
        yield b
        b.close()
