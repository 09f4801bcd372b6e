"""The editor page end to end, in headless Chromium driven by Playwright against a real uvicorn server.

Open a real clip, drag a gap on the timeline, ask for 3 samples, see three skeletons move (the canvas pixels
around each change between two screenshots), download a BVH and parse it back.

Needs Debian's ``chromium`` (``apt-get install -y chromium``); skipped when it is absent. Set
``MOTIONSYNTH_EDITOR_SCREENSHOT=docs/editor.png`` to also save a screenshot of the editor.
"""

from __future__ import annotations

import io
import os
import shutil
from pathlib import Path

import numpy as np
import pytest

from motionsynth import formats
from motionsynth.motion import Motion
from motionsynth.web import create_app

CHROMIUM = shutil.which("chromium")  # (the browser fixture, in conftest.py, launches it)
pytestmark = pytest.mark.skipif(CHROMIUM is None, reason="Debian's chromium is not installed "
                                                         "(apt-get install -y chromium)")
BANDAI_CLIP = "bandai_namco_2/data/dataset-2_walk_normal_007.bvh"
CMU_CLIP = "cmu_mocap/test/walking/walking_1.txt"
# Timeline geometry (web/frontend/src/timeline.js): ruler 24 px, then rows of 17 px with 3 px gaps.
ROW0_Y = 24 + 3 + 17 / 2
LABEL_W = 112


def _image(png: bytes) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("L"), dtype=np.int16)


def drive_editor(browser, url: str, demo_id: str, tmp_path: Path, job_timeout_s: float = 60,
                 screenshot: str | None = None) -> tuple[Path, dict]:
    """Run the whole workflow in the page; returns the downloaded BVH and the page's final summary."""
    size = {"width": 1440, "height": 860} if screenshot else {"width": 1200, "height": 720}
    page = browser.new_page(viewport=size, accept_downloads=True)
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.set_default_timeout(30_000)  # generous: CI machines may be busy
    try:
        page.goto(url, timeout=60_000)
        page.wait_for_function(f"[...document.querySelectorAll('#demo-select option')]"
                               f".some(o => o.value === 'demo:{demo_id}')")
        page.select_option("#demo-select", value=f"demo:{demo_id}")
        page.click("#open-demo")
        page.wait_for_function("window.motionsynthEditor.summary().source !== null")
        frames = page.evaluate("window.motionsynthEditor.summary().source.frames")

        # Mask a gap: drag across the middle of the "All joints" row of the timeline.
        box = page.locator("#timeline").bounding_box()
        track = box["width"] - LABEL_W - 8
        x0, x1 = box["x"] + LABEL_W + 0.4 * track, box["x"] + LABEL_W + 0.65 * track
        y = box["y"] + ROW0_Y
        page.mouse.move(x0, y)
        page.mouse.down()
        page.mouse.move(x1, y, steps=8)
        page.mouse.up()
        page.wait_for_function("window.motionsynthEditor.summary().missing > 0")
        summary = page.evaluate("window.motionsynthEditor.summary()")
        gap = summary["missing"] / summary["source"]["joints"]
        assert abs(gap - 0.25 * frames) <= 2, (gap, frames)  # whole frames, all joints

        page.fill("#samples", "3")
        page.click("#synthesize")
        page.wait_for_function("window.motionsynthEditor.summary().samples.length === 3"
                               " || document.querySelector('.toast.error') !== null", timeout=job_timeout_s * 1000)
        failure = page.locator(".toast.error")
        assert failure.count() == 0, failure.first.text_content()
        rigs = page.evaluate("window.motionsynthEditor.summary().rigs")
        assert rigs == ["input", "sample-0", "sample-1", "sample-2"]

        # Three skeletons move: the pixels around each of them change while it plays.
        if page.is_checked("#follow"):
            page.uncheck("#follow")  # a following camera would move the floor too
        page.add_style_tag(content=".labels, .hud, #toasts { display: none !important; }")
        canvas = page.locator("#view3d")
        origin = canvas.bounding_box()
        shots = []
        for _ in range(2):
            boxes = {b["key"]: b for b in page.evaluate("window.motionsynthEditor.screenBoxes()")}
            shots.append((_image(canvas.screenshot()), boxes))
            page.wait_for_timeout(700)
        (a, boxes_a), (b, boxes_b) = shots
        scale = a.shape[1] / origin["width"]
        for key in ("sample-0", "sample-1", "sample-2"):
            ba, bb = boxes_a[key], boxes_b[key]
            x_lo = int(max(0, min(ba["x0"], bb["x0"]) - 15) * scale)
            x_hi = int(min(origin["width"], max(ba["x1"], bb["x1"]) + 15) * scale)
            y_lo = int(max(0, min(ba["y0"], bb["y0"]) - 15) * scale)
            y_hi = int(min(origin["height"], max(ba["y1"], bb["y1"]) + 15) * scale)
            changed = np.abs(a[y_lo:y_hi, x_lo:x_hi] - b[y_lo:y_hi, x_lo:x_hi]) > 12
            assert changed.sum() > 30, f"{key} did not move on screen ({changed.sum()} pixels changed)"
        centres = sorted((bx["x0"] + bx["x1"]) / 2 for k, bx in boxes_b.items() if k.startswith("sample-"))
        assert min(np.diff(centres)) > 20, centres  # side by side, not on top of each other

        page.click(".sample-card[data-index='1']")
        with page.expect_download(timeout=30_000) as download:
            page.click("#dl-bvh")
        path = tmp_path / download.value.suggested_filename
        download.value.save_as(path)

        if screenshot:
            _save_screenshot(page, screenshot, box)
        assert errors == [], errors
        return path, page.evaluate("window.motionsynthEditor.summary()")
    finally:
        page.close()


def _save_screenshot(page, path: str, timeline_box: dict) -> None:
    """The editor paused inside the gap, as a small PNG (palette-quantised to stay well under 300 KB)."""
    from PIL import Image

    page.evaluate("document.querySelectorAll('style').forEach(s => s.textContent.includes('.labels') && s.remove())")
    if page.evaluate("window.motionsynthEditor.summary().playing"):
        page.click("#play")
    track = timeline_box["width"] - LABEL_W - 8
    page.mouse.click(timeline_box["x"] + LABEL_W + 0.55 * track, timeline_box["y"] + 10)  # scrub into the gap
    page.click("#reframe")
    page.wait_for_timeout(600)
    image = Image.open(io.BytesIO(page.screenshot())).convert("RGB")
    image = image.quantize(colors=256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    image.save(path, optimize=True)


def _check_download(path: Path, data_root: Path, clip: str) -> None:
    back = formats.load(path)
    source = formats.load(data_root / clip)
    assert path.suffix == ".bvh"
    # The sample is at the clip's own frame rate, with its frame count (the model works at its own rate inside).
    assert back.fps == source.fps and back.num_frames == source.num_frames, (back, source)
    assert back.num_joints == source.num_joints and np.isfinite(back.positions).all()


def test_editor_workflow_with_a_test_double(browser, live_server, data_root, double, tmp_path):
    # The synthesizer here is the TEST DOUBLE of tests/web/conftest.py (linear interpolation plus a wobble).
    app = create_app(double, data_root=data_root)
    with live_server(app) as url:  # (the real-model test below overwrites the screenshot when it runs)
        path, summary = drive_editor(browser, url, BANDAI_CLIP, tmp_path,
                                     screenshot=os.environ.get("MOTIONSYNTH_EDITOR_SCREENSHOT"))
    _check_download(path, data_root, BANDAI_CLIP)
    assert [c["samples"] for c in double.calls] == [1, 1, 1] and summary["chosen"] == 1
    assert not app.state.workdir.exists()  # uvicorn's shutdown removed the server's temporary folder


def test_editor_workflow_with_the_real_model(browser, live_server, data_root, tmp_path):
    try:
        from motionsynth.synthesize import load

        synthesizer = load()
    except Exception as e:  # noqa: BLE001 - any failure to load means there is no model to test here
        pytest.skip(f"the real synthesizer could not be loaded ({type(e).__name__}: {e})")
    clip = next((c for c in (BANDAI_CLIP, CMU_CLIP)
                 if formats.load(data_root / c).skeleton.same_structure(synthesizer.skeleton)), None)
    if clip is None:
        pytest.skip(f"no demo clip has the model's skeleton {synthesizer.skeleton.name!r}")
    app = create_app(synthesizer, data_root=data_root)
    with live_server(app) as url:
        path, _ = drive_editor(browser, url, clip, tmp_path, job_timeout_s=300,
                               screenshot=os.environ.get("MOTIONSYNTH_EDITOR_SCREENSHOT"))
    _check_download(path, data_root, clip)


def test_editor_shows_a_clear_error_for_a_bad_upload(browser, live_server, double, tmp_path):
    app = create_app(double)
    bad = tmp_path / "broken.bvh"
    bad.write_bytes(b"HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n")
    with live_server(app) as url:
        page = browser.new_page()
        try:
            page.goto(url, timeout=60_000)
            page.wait_for_function("document.querySelector('#model-status').textContent.includes('Model')")
            page.set_input_files("#file-input", str(bad))
            toast = page.locator(".toast.error")
            toast.wait_for(timeout=10_000)
            assert "broken.bvh" in toast.text_content()
            # The page stays usable: a good upload afterwards opens.
            good = tmp_path / "pose.npz"
            rest = double.skeleton.rest_positions()
            formats.save(Motion(np.repeat(rest[None], 12, axis=0), double.skeleton, 30.0), good)
            page.set_input_files("#file-input", str(good))
            page.wait_for_function("window.motionsynthEditor.summary().source !== null", timeout=10_000)
            assert page.evaluate("window.motionsynthEditor.summary().source.frames") == 12
        finally:
            page.close()
