"""The editor as an animator keeps it open (issue 16), in headless Chromium against a default server.

A default server is what ``motionsynth serve`` starts without ``--checkpoint``: every shipped model
(`motionsynth.web.models.shipped_models`: cmu and bandai), each loaded on first use. These tests use the real
shipped models (a job of a few samples takes well under a second on a CPU); they skip when the models or Debian's
``chromium`` are missing. Covered: a Bandai clip synthesised with the model picked for its skeleton, a clip no
model takes refused before queueing, a 120 Hz clip kept at 120 Hz through synthesis and "Use as input", undo/redo
of mask edits and runs, earlier runs, re-rolling one sample, the temperature, timeline zoom, range selection, key
frame markers, presets placed at the playhead, the Gap field's limits, the layout at 800x600 and 1024x700, the
keyboard (Space, ``?``), toasts that cover no control, the foot-contact display, and issue 28's leftovers: undo
history per clip across clip switches, key markers per body part, a side panel that fits 800x600 without scrolling,
and the BVH fit residual beside the download button.

With ``MOTIONSYNTH_SCREENSHOTS=1`` the tests also write docs/editor_bandai.png, docs/editor_800x600.png,
docs/editor_1024x700.png and docs/editor_timeline.png (CI leaves docs alone).
"""

from __future__ import annotations

import io
import json
import os
import re
from pathlib import Path

import numpy as np
import pytest

from motionsynth.web import create_app

BANDAI_CLIP = "bandai_namco_2/data/dataset-2_walk_normal_007.bvh"
CMU_CLIP = "cmu_mocap/test/walking/walking_1.txt"  # 120 Hz, 359 frames
LONG_CLIP = "cmu_mocap/test/washwindow/washwindow_1.txt"  # 2,754 frames at 120 Hz: the longest test clip
REPO = Path(__file__).resolve().parents[2]
SCREENSHOTS = os.environ.get("MOTIONSYNTH_SCREENSHOTS") == "1"
# Timeline geometry (web/frontend/src/timeline.js): labels 112 px wide, ruler 24 px, rows of 17 px with 3 px gaps.
LABEL_W = 112
ROW0_Y = 24 + 3 + 17 / 2
# A fetch from the page's console needs the access token, as the page's own calls: it is in the page's address.
AUTH_JS = "{Authorization: 'Bearer ' + new URLSearchParams(location.search).get('token')}"


@pytest.fixture(scope="module")
def models():
    from motionsynth.web.models import shipped_models

    try:
        registry = shipped_models()
    except Exception as e:  # noqa: BLE001 - no torch or no shipped checkpoints: nothing to test
        pytest.skip(f"the shipped models cannot be listed ({type(e).__name__}: {e})")
    if registry.get("cmu") is None or registry.get("bandai") is None or \
            any(e.error for e in registry.entries.values()):
        pytest.skip("the shipped cmu and bandai checkpoints are not all installed")
    return registry


@pytest.fixture
def server(live_server, models, data_root):
    """A default server (every shipped model, demos from the data root); yields (url, app)."""
    app = create_app(models=models, data_root=data_root)
    with live_server(app) as url:
        yield url, app


class Editor:
    """The page, with the few moves every test makes."""

    def __init__(self, browser, url: str, width: int = 1280, height: int = 800):
        self.page = browser.new_page(viewport={"width": width, "height": height}, accept_downloads=True)
        self.errors: list[str] = []
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        self.page.set_default_timeout(30_000)
        self.page.goto(url, timeout=60_000)
        self.page.wait_for_function("window.motionsynthEditor && "
                                    "document.querySelector('#model-status').textContent.includes('Model')")

    def summary(self) -> dict:
        return self.page.evaluate("window.motionsynthEditor.summary()")

    def open_demo(self, demo_id: str) -> dict:
        page = self.page
        page.wait_for_function(f"[...document.querySelectorAll('#demo-select option')]"
                               f".some(o => o.value === 'demo:{demo_id}')")
        before = (self.summary()["source"] or {}).get("id")
        page.select_option("#demo-select", value=f"demo:{demo_id}")
        page.click("#open-demo")
        page.wait_for_function(f"(window.motionsynthEditor.summary().source || {{}}).id !== {json.dumps(before)} && "
                               "window.motionsynthEditor.summary().source !== null")
        return self.summary()

    def open_paused(self, demo_id: str) -> dict:
        """Open a demo clip and stop its playback, so that the playhead stays where a test puts it."""
        self.open_demo(demo_id)
        self.pause()
        return self.summary()

    def pause(self) -> None:
        if self.summary()["playing"]:
            self.page.click("#play")
        assert not self.summary()["playing"]

    def timeline_box(self) -> dict:
        return self.page.locator("#timeline").bounding_box()

    def x_of(self, frame: float) -> float:
        """The page x of the middle of ``frame`` on the timeline, at its current zoom."""
        box, view = self.timeline_box(), self.summary()["view"]
        track = box["width"] - LABEL_W - 8
        return box["x"] + LABEL_W + (frame + 0.5 - view["v0"]) / (view["v1"] - view["v0"]) * track

    def seek(self, frame: int) -> int:
        """Click the ruler at ``frame``; returns the frame the playhead landed on."""
        self.page.mouse.click(self.x_of(frame), self.timeline_box()["y"] + 12)
        return self.summary()["frame"]

    def drag_row0(self, f0: float, f1: float, shift: bool = False) -> None:
        y = self.timeline_box()["y"] + ROW0_Y
        page = self.page
        if shift:
            page.keyboard.down("Shift")
        page.mouse.move(self.x_of(f0), y)
        page.mouse.down()
        page.mouse.move(self.x_of(f1), y, steps=6)
        page.mouse.up()
        if shift:
            page.keyboard.up("Shift")

    def reveal(self, selector: str) -> None:
        """Unfold the side panel's section that holds ``selector``, as a person would (a short window folds the
        sections used longest ago)."""
        self.page.evaluate("""(sel) => {
            const section = document.querySelector(sel).closest('.panel[data-section]');
            if (section && section.classList.contains('folded')) section.querySelector('.fold').click();
        }""", selector)

    def synthesize(self, samples: int = 2, timeout_s: float = 120) -> dict:
        page = self.page
        runs = len(self.summary()["runs"])
        self.reveal("#synthesize")
        page.fill("#samples", str(samples))
        page.click("#synthesize")
        page.wait_for_function(f"window.motionsynthEditor.summary().runs.length > {runs} || "
                               "document.querySelector('.toast.error') !== null", timeout=timeout_s * 1000)
        assert page.locator(".toast.error").count() == 0, page.locator(".toast.error").first.text_content()
        return self.summary()

    def screenshot(self, path: str) -> None:
        """A palette PNG of the window (small enough for the README) under docs/."""
        from PIL import Image

        image = Image.open(io.BytesIO(self.page.screenshot())).convert("RGB")
        image = image.quantize(colors=256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
        out = REPO / path
        out.parent.mkdir(parents=True, exist_ok=True)
        image.save(out, optimize=True)

    def close(self) -> None:
        self.page.close()


@pytest.fixture
def editor(browser, server):
    url, _ = server
    made = []

    def make(width: int = 1280, height: int = 800) -> Editor:
        made.append(Editor(browser, url, width, height))
        return made[-1]

    yield make
    for e in made:
        errors = e.errors
        e.close()
        assert errors == [], errors


# ---------------------------------------------------------------------------------------------- 1. models
def test_a_bandai_clip_is_synthesised_on_a_default_server_by_the_model_for_its_skeleton(editor, server, tmp_path):
    _, app = server
    ed = editor(1440, 860)
    page = ed.page
    summary = ed.summary()
    assert [m["name"] for m in summary["models"]] == ["cmu", "bandai"]
    assert not any(m["loaded"] for m in summary["models"])  # nothing is loaded before it is used

    summary = ed.open_demo(BANDAI_CLIP)
    assert summary["source"]["models"] == ["bandai"] and summary["model"] == "bandai"
    assert [o for o in page.eval_on_selector_all("#model option", "os => os.map(o => o.value)") if o] == ["bandai"]
    assert "bandai" in page.text_content("#model-status") and "bandai21" in page.text_content("#model-status")
    # The labels are the bandai model's, and the clip's own labels are picked.
    assert "walk" in summary["actions"] and "walking" not in summary["actions"] and "normal" in summary["styles"]
    assert page.input_value("#action") == "walk" and page.input_value("#style") == "normal"
    assert page.is_enabled("#synthesize")

    ed.pause()
    ed.seek(112)
    page.click("[data-preset=inbetween]")  # a one-second gap (30 frames at 30 Hz) around the playhead
    page.wait_for_function("window.motionsynthEditor.summary().missing > 0")
    assert ed.summary()["maskSpec"] == "inbetween:97:30"
    summary = ed.synthesize(samples=3)
    run = summary["runs"][0]
    assert run["model"] == "bandai" and len(run["samples"]) == 3
    assert all((s["frames"], s["fps"]) == (224, 30.0) for s in summary["sampleInfo"])
    job = app.state.jobs.list()[-1]
    assert (job.model, job.action, job.style) == ("bandai", "walk", "normal")
    info = page.evaluate(f"fetch('/api/info', {{headers: {AUTH_JS}}}).then(r => r.json())")
    assert {m["name"]: m["loaded"] for m in info["models"]} == {"cmu": False, "bandai": True}
    if SCREENSHOTS:
        ed.pause()
        ed.seek(112)  # inside the gap, where the samples differ
        page.keyboard.press("f")
        page.wait_for_timeout(400)
        ed.screenshot("docs/editor_bandai.png")
    with page.expect_download() as download:
        page.click("#dl-bvh")
    assert re.fullmatch(r"Bandai_walk_normal_007_inbetween_random_sample1\.bvh", download.value.suggested_filename)

    # A CMU clip switches to the cmu model and its labels.
    summary = ed.open_demo(CMU_CLIP)
    assert summary["model"] == "cmu" and "walking" in summary["actions"] and "walk" not in summary["actions"]
    assert page.input_value("#action") == "walking"


def test_a_clip_no_model_takes_is_refused_when_it_opens_naming_the_skeletons_that_fit(editor, server, tmp_path):
    _, app = server
    ed = editor()
    page = ed.page
    from motionsynth import formats
    from motionsynth.motion import Motion
    from motionsynth.skeleton import Skeleton

    names = ["Hips", "LeftUpLeg", "LeftLeg", "RightUpLeg", "RightLeg", "Spine", "Head"]
    skeleton = Skeleton("tiny7", names, [-1, 0, 1, 0, 3, 0, 5],
                        np.array([[0, 0.9, 0], [0.1, -0.05, 0], [0, -0.42, 0], [-0.1, -0.05, 0], [0, -0.42, 0],
                                  [0, 0.15, 0], [0, 0.45, 0]], np.float32))
    path = tmp_path / "tiny.npz"
    formats.save(Motion(np.repeat(skeleton.rest_positions()[None], 30, axis=0).astype(np.float32), skeleton, 30.0),
                 path)
    page.set_input_files("#file-input", str(path))
    page.wait_for_function("(window.motionsynthEditor.summary().source || {}).frames === 30")
    assert ed.summary()["model"] is None and ed.summary()["source"]["models"] == []
    assert page.is_disabled("#synthesize")
    note = page.text_content("#model-note")
    for words in ("tiny7", "cmu38", "38 joints", "bandai21", "21 joints"):
        assert words in note, (words, note)
    warning = page.locator(".toast.warn")
    warning.wait_for()
    assert "bandai21" in warning.first.text_content()
    page.click("[data-preset=predict]")
    page.wait_for_function("window.motionsynthEditor.summary().missing > 0")
    page.click("#synthesize", force=True)  # a disabled button does nothing
    page.wait_for_timeout(300)
    assert app.state.jobs.list() == []  # nothing was queued


# ---------------------------------------------------------------------------------------------- 2. frame rate
def test_a_120_hz_clip_stays_120_hz_through_synthesis_and_use_as_input(editor, data_root):
    ed = editor()
    page = ed.page
    page.set_input_files("#file-input", str(data_root / CMU_CLIP))
    page.wait_for_function("window.motionsynthEditor.summary().source !== null")
    source = ed.summary()["source"]
    assert (source["fps"], source["frames"], source["models"]) == (120.0, 359, ["cmu"])
    ed.pause()
    assert ed.seek(180) in range(178, 183)
    page.click("[data-preset=inbetween]")
    page.wait_for_function("window.motionsynthEditor.summary().missing > 0")
    summary = ed.synthesize(samples=2)
    assert [(s["frames"], s["fps"], s["maskFrames"]) for s in summary["sampleInfo"]] == [(359, 120.0, 359)] * 2
    assert summary["view"]["frames"] == 359 and summary["source"]["fps"] == 120.0
    assert page.text_content(".sample-card[data-index='0'] .meta") == "359 frames · 120 fps"

    # The chosen sample becomes the input, still at 120 Hz with the same frame numbers.
    page.click(".sample-card[data-index='1']")
    chosen = summary["samples"][1]
    page.click("#use-as-input")
    page.wait_for_function(f"window.motionsynthEditor.summary().source.id === {chosen!r}")
    source = ed.summary()["source"]
    assert (source["fps"], source["frames"], source["models"]) == (120.0, 359, ["cmu"])
    assert "359 frames · 120 fps" in page.text_content("#hud-info")
    ed.pause()
    page.keyboard.press("End")
    assert ed.summary()["frame"] == 358
    page.wait_for_function("document.querySelector('#counter').textContent.startsWith('358 / 358')")
    page.click("[data-preset=predict]")  # the frames before the playhead are given
    page.wait_for_function("window.motionsynthEditor.summary().maskSpec === 'predict:358'")
    summary = ed.synthesize(samples=1)
    assert [(s["frames"], s["fps"]) for s in summary["sampleInfo"]] == [(359, 120.0)]


# ---------------------------------------------------------------------------------------------- 3. undo, runs
def test_undo_redo_of_mask_edits_and_runs_earlier_runs_reroll_and_temperature(editor, server):
    _, app = server
    ed = editor()
    page = ed.page
    ed.open_demo(BANDAI_CLIP)
    ed.pause()
    ed.drag_row0(40, 60)
    first = ed.summary()["missing"]
    assert first > 0 and ed.page.evaluate("window.motionsynthEditor.gaps()")
    ed.drag_row0(120, 150)
    second = ed.summary()["missing"]
    assert second > first
    page.keyboard.press("Control+z")
    assert ed.summary()["missing"] == first
    page.keyboard.press("Control+z")
    assert ed.summary()["missing"] == 0
    page.keyboard.press("Control+Shift+z")
    page.keyboard.press("Control+Shift+z")
    assert ed.summary()["missing"] == second
    page.keyboard.press("Control+z")
    page.click("#redo")  # the buttons do the same
    assert ed.summary()["missing"] == second and ed.summary()["redo"] == 0

    page.fill("#temperature", "0.5")
    page.fill("#seed", "11")
    run1 = ed.synthesize(samples=3)["runs"][0]
    assert (run1["temperature"], run1["seed"]) == (0.5, 11)
    assert app.state.jobs.list()[-1].temperature == 0.5  # the server got it
    page.fill("#temperature", "0")
    summary = ed.synthesize(samples=2)
    assert [r["temperature"] for r in summary["runs"]] == [0.5, 0.0] and summary["run"] == 1
    assert page.locator(".run-row").count() == 2

    # Undo takes back the last run, then the mask edits before it; redo brings them back.
    page.keyboard.press("Control+z")
    summary = ed.summary()
    assert len(summary["runs"]) == 1 and summary["samples"] == run1["samples"] and summary["missing"] == second
    page.keyboard.press("Control+z")
    assert ed.summary()["runs"] == [] and ed.summary()["missing"] == second
    page.keyboard.press("Control+z")
    assert ed.summary()["missing"] == first
    for _ in range(3):
        page.keyboard.press("Control+Shift+z")
    summary = ed.summary()
    assert len(summary["runs"]) == 2 and summary["missing"] == second

    # An earlier run is one click away; its samples come back as they were.
    page.click(".run-row[data-index='0']")
    summary = ed.summary()
    assert summary["run"] == 0 and summary["samples"] == run1["samples"]
    assert summary["rigs"] == ["input", "sample-0", "sample-1", "sample-2"]
    page.keyboard.press("]")
    assert ed.summary()["run"] == 1
    page.keyboard.press("[")
    # Re-roll one sample: only that one changes, with a new seed; undo puts the old one back.
    page.click(".sample-card[data-index='1'] .reroll")
    page.wait_for_function(f"window.motionsynthEditor.summary().samples[1] !== {run1['samples'][1]!r}")
    after = ed.summary()["samples"]
    assert after[0] == run1["samples"][0] and after[2] == run1["samples"][2] and after[1] != run1["samples"][1]
    job = app.state.jobs.list()[-1]
    assert job.samples == 1 and job.temperature == 0.5 and job.seed != 11
    page.keyboard.press("Control+z")
    assert ed.summary()["samples"] == run1["samples"]
    # Comparing runs shows the chosen sample of each.
    page.check("#compare-runs")
    assert ed.summary()["rigs"] == ["input", "run-0", "run-1"]


# ---------------------------------------------------------------------------------------------- 4. timeline
def test_timeline_zoom_range_markers_and_presets_at_the_playhead_on_a_2754_frame_clip(editor, data_root):
    ed = editor(1280, 800)
    page = ed.page
    summary = ed.open_demo(LONG_CLIP)
    T = summary["source"]["frames"]
    assert T == 2754 and summary["source"]["fps"] == 120.0
    ed.pause()
    at = ed.seek(1500)
    assert abs(at - 1500) <= 3

    # In-betweening puts a one-second gap (120 frames at 120 Hz) around the playhead.
    page.click("[data-preset=inbetween]")
    page.wait_for_function("window.motionsynthEditor.summary().maskSpec !== 'full'")
    summary = ed.summary()
    start, gap = map(int, re.fullmatch(r"inbetween:(\d+):(\d+)", summary["maskSpec"]).groups())
    assert gap == 120 and start <= at < start + gap and abs(start + gap / 2 - at) <= 1
    assert page.evaluate("window.motionsynthEditor.gaps()") == [[start, start + gap - 1]]
    assert page.input_value("[data-field=gap]") == "120" and "1.00 s" in page.text_content("#preset-params")

    # The Gap field takes what the server takes (at most T - start - 1 frames) and refuses the rest, keeping
    # the mask and the field in agreement.
    limit = T - start - 1
    assert page.get_attribute("[data-field=gap]", "max") == str(limit)
    for bad in (str(limit + 1), "0", "12.5", "99999"):
        page.fill("[data-field=gap]", bad)
        page.press("[data-field=gap]", "Enter")
        assert page.input_value("[data-field=gap]") == "120", bad
        assert f"from 1 to {limit}" in page.text_content("#preset-error"), bad
        assert page.evaluate("window.motionsynthEditor.gaps()") == [[start, start + gap - 1]]
    assert page.locator(".toast.error").count() == 0  # refused in the page, never sent
    refused = page.evaluate(f"""async () => {{
        const id = window.motionsynthEditor.summary().source.id;
        const ask = (spec) => fetch('/api/masks', {{method: 'POST',
                                   headers: {{...{AUTH_JS}, 'Content-Type': 'application/json'}},
                                   body: JSON.stringify({{motion_id: id, spec}})}}).then(r => r.status);
        return [await ask('inbetween:{start}:{limit}'), await ask('inbetween:{start}:{limit + 1}')];
    }}""")
    assert refused == [200, 422]  # the same limit as the server's
    ed.errors[:] = [e for e in ed.errors if "422" not in e]  # (the console's note of that refusal)
    page.fill("[data-field=gap]", str(limit))
    page.press("[data-field=gap]", "Enter")
    page.wait_for_function(f"window.motionsynthEditor.summary().maskSpec === 'inbetween:{start}:{limit}'")
    assert page.evaluate("window.motionsynthEditor.gaps()") == [[start, T - 2]]
    assert page.text_content("#preset-error") == ""
    page.keyboard.press("Escape")  # leave the field: Ctrl+Z in a field is the field's own undo
    page.keyboard.press("Control+z")
    page.wait_for_function(f"window.motionsynthEditor.summary().maskSpec === 'inbetween:{start}:{gap}'")
    assert page.input_value("[data-field=gap]") == str(gap)  # the fields follow the mask back

    # Zoom: buttons, keys and the wheel; the playhead stays in view.
    assert summary["view"]["span"] == T
    page.click("#zoom-in")
    page.click("#zoom-in")
    view = ed.summary()["view"]
    assert view["span"] == pytest.approx(T / 4) and view["first"] <= at <= view["last"]
    box = ed.timeline_box()
    page.mouse.move(ed.x_of(at), box["y"] + ROW0_Y)
    page.mouse.wheel(0, -400)
    page.wait_for_function(f"window.motionsynthEditor.summary().view.span < {T / 4 - 1}")
    view = ed.summary()["view"]
    assert view["first"] <= at <= view["last"]
    # Zoomed in, one frame is several pixels wide: a click lands on the frame asked for.
    if view["span"] < 300:
        assert ed.seek(at + 10) == at + 10
    if SCREENSHOTS:
        ed.screenshot("docs/editor_timeline.png")
    page.keyboard.press("0")
    assert ed.summary()["view"]["span"] == T
    page.keyboard.press("+")
    assert ed.summary()["view"]["span"] == pytest.approx(T / 2)
    page.click("#zoom-fit")

    # Shift+drag selects a range; its buttons mark it; undo takes it back.
    page.click("[data-preset=keyframes]")
    page.wait_for_function("window.motionsynthEditor.summary().maskSpec === 'keyframes:60'")  # every 0.5 s
    markers = ed.summary()["markers"]
    assert markers[:3] == [0, 60, 120] and markers[-1] == T - 1 and len(markers) == len(range(0, T, 60)) + 1
    page.click("#zoom-in")
    view = ed.summary()["view"]
    a, b = view["first"] + 100, view["first"] + 300
    ed.drag_row0(a, b, shift=True)
    rng = ed.summary()["range"]
    assert abs(rng["a"] - a) <= 2 and abs(rng["b"] - b) <= 2
    assert page.is_visible("#range-bar") and f"Range {rng['a']}–{rng['b']}" in page.text_content("#range-text")
    page.click("#range-given")
    gaps = page.evaluate("window.motionsynthEditor.gaps()")
    assert not any(g0 <= rng["b"] and g1 >= rng["a"] for g0, g1 in gaps)  # all given inside the range
    page.keyboard.press("Control+z")
    assert ed.summary()["maskSpec"] == "keyframes:60"
    page.keyboard.press("Escape")
    assert ed.summary()["range"] is None and page.is_hidden("#range-bar")
    # K makes the playhead's frame a key frame, and takes it away again.
    f = ed.seek((view["first"] // 60 + 1) * 60 + 30)  # half-way between two key frames
    assert f % 60 != 0 and f not in ed.summary()["markers"]
    page.keyboard.press("k")
    assert f in ed.summary()["markers"]
    page.keyboard.press("k")
    assert f not in ed.summary()["markers"] and ed.summary()["undo"] >= 2


# ---------------------------------------------------------------------------------------------- 5. layout, keys
_CONTROLS = """() => [...document.querySelectorAll('button, select, input:not([type=file]), a.btn, label.btn')]
    .filter(el => !el.closest('[hidden], #shortcuts') && el.getClientRects().length > 0)
    .map(el => el.id || el.dataset.preset || el.dataset.mode || el.dataset.part ||
               (el.closest('[data-index]') ? el.className + ':' + el.closest('[data-index]').dataset.index : '') ||
               el.className || el.tagName)"""


def _unreachable(page) -> list[str]:
    """Controls that cannot be seen and clicked, after scrolling them into view (the side panel scrolls)."""
    return page.evaluate("""() => {
        const out = [];
        const els = [...document.querySelectorAll('button, select, input:not([type=file]), a.btn, label.btn')]
            .filter(el => !el.closest('[hidden], #shortcuts') && el.getClientRects().length > 0);
        for (const el of els) {
            el.scrollIntoView({block: 'nearest', inline: 'nearest'});
            const r = el.getBoundingClientRect();
            const name = el.id || el.dataset.preset || el.dataset.mode || el.dataset.part || el.textContent.trim() ||
                el.className;
            if (r.left < -0.5 || r.top < -0.5 || r.right > innerWidth + 0.5 || r.bottom > innerHeight + 0.5) {
                out.push(`${name}: outside the window (${r.left},${r.top},${r.right},${r.bottom})`);
                continue;
            }
            const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
            const label = el.closest('label');
            // (a disabled control lets the pointer through to what holds it)
            const disabled = el.disabled || el.getAttribute('aria-disabled') === 'true';
            if (!hit || !(el.contains(hit) || (hit.contains(el) && (hit.tagName === 'LABEL' || disabled)) ||
                          (label && label.contains(hit)))) {
                out.push(`${name}: covered by ${hit ? (hit.id || hit.className || hit.tagName) : 'nothing'}`);
            }
        }
        return out;
    }""")


def _overlap(a: dict, b: dict) -> bool:
    return a["x"] < b["x"] + b["width"] and b["x"] < a["x"] + a["width"] and \
        a["y"] < b["y"] + b["height"] and b["y"] < a["y"] + a["height"]


@pytest.mark.parametrize("width, height", [(800, 600), (1024, 700)])
def test_the_layout_works_at_small_window_sizes(editor, width, height):
    ed = editor(width, height)
    page = ed.page
    ed.open_demo(BANDAI_CLIP)
    ed.pause()
    ed.seek(112)
    page.click("[data-preset=inbetween]")
    page.wait_for_function("window.motionsynthEditor.summary().missing > 0")
    ed.synthesize(samples=3)
    ed.pause()
    ed.seek(112)
    overflow = page.evaluate("[document.documentElement.scrollWidth, document.body.scrollWidth, window.innerWidth]")
    assert overflow[0] <= overflow[2] and overflow[1] <= overflow[2], overflow
    assert page.evaluate("document.documentElement.scrollHeight") <= height
    # The clip's name and the view's tools do not sit on each other; the timeline is whole.
    assert not _overlap(page.locator("#hud-info").bounding_box(), page.locator(".hud-tr").bounding_box())
    box = ed.timeline_box()
    assert box["x"] >= 0 and box["x"] + box["width"] <= width and box["y"] + box["height"] <= height + 0.5
    assert page.evaluate(_CONTROLS)  # (the list is not empty)
    problems = _unreachable(page)
    assert problems == [], problems
    for name in ("#synthesize", "#dl-bvh", "#use-as-input", "#loop", "#zoom-in", "#brush", "#model", "#temperature",
                 ".sample-card[data-index='2'] .reroll", ".run-row[data-index='0']", "#part-chips .chip"):
        ed.reveal(name)
        page.locator(name).first.scroll_into_view_if_needed()
        assert page.locator(name).first.is_visible(), name
    if SCREENSHOTS:
        ed.reveal(".sample-card")
        page.evaluate("document.querySelector('#samples-panel .panel-body').scrollTop = 0")  # (the first sample)
        page.keyboard.press("f")
        page.wait_for_timeout(400)
        ed.screenshot(f"docs/editor_{width}x{height}.png")


def test_space_plays_unless_typing_the_play_icon_follows_and_the_shortcut_sheet(editor):
    ed = editor(1024, 700)
    page = ed.page
    ed.open_demo(BANDAI_CLIP)
    assert ed.summary()["playing"] and page.get_attribute("#play", "data-state") == "playing"
    assert page.get_attribute("#play", "aria-label") == "Pause"  # the icon shows what a click does
    # After clicking a checkbox, Space plays/pauses instead of toggling the checkbox.
    page.click("#loop")
    assert not page.is_checked("#loop")
    page.keyboard.press("Space")
    assert not ed.summary()["playing"] and not page.is_checked("#loop")
    assert page.get_attribute("#play", "data-state") == "paused" and page.get_attribute("#play", "aria-label") == "Play"
    # The same with a focused select and a focused button.
    page.focus("#speed")
    page.keyboard.press("Space")
    assert ed.summary()["playing"] and page.input_value("#speed") == "1"
    page.focus("#reframe")
    page.keyboard.press("Space")
    assert not ed.summary()["playing"]
    page.click("#play")
    assert ed.summary()["playing"]
    # In a text field Space is typed.
    page.click("#mask-spec")
    page.keyboard.type("predict:5 ")
    assert ed.summary()["playing"] and page.input_value("#mask-spec") == "predict:5 "
    page.keyboard.press("Escape")  # leaves the field
    page.keyboard.press("Space")
    assert not ed.summary()["playing"]
    # ? shows the shortcut sheet; Esc closes it.
    page.keyboard.press("?")
    assert page.is_visible("#shortcuts") and "Ctrl" in page.text_content("#shortcuts")
    page.keyboard.press("Escape")
    assert page.is_hidden("#shortcuts")
    page.click("#help")
    assert page.is_visible("#shortcuts")
    page.click("#shortcuts-close")
    assert page.is_hidden("#shortcuts")


def test_toasts_cover_no_control(editor):
    ed = editor(1024, 700)
    page = ed.page
    ed.open_demo(BANDAI_CLIP)
    page.click("[data-preset=inbetween]")
    page.wait_for_function("window.motionsynthEditor.summary().missing > 0")
    ed.synthesize(samples=3)
    last = "Number((document.querySelector('#toasts').lastChild || {dataset: {}}).dataset.n || 0)"
    for _ in range(3):  # errors pile up: a long message, several times
        n = page.evaluate(last)
        ed.reveal("#mask-spec")
        page.fill("#mask-spec", "joints:tail_and_wings_and_other_parts_this_skeleton_does_not_have@3-9")
        page.click("#apply-spec")
        page.wait_for_function(f"{last} > {n} && "
                               "document.querySelector('#toasts').lastChild.classList.contains('error')")
    ed.errors[:] = []  # (those errors were asked for)
    toasts = [page.locator(".toast").nth(i).bounding_box() for i in range(page.locator(".toast").count())]
    controls = page.evaluate("""() => [...document.querySelectorAll(
            'button, select, input:not([type=file]), a.btn, label.btn, label.check')]
        .filter(el => !el.closest('[hidden], #shortcuts') && el.getClientRects().length > 0)
        .map(el => { const r = el.getBoundingClientRect();
                     return {name: el.id || el.textContent.trim() || el.className,
                             x: r.x, y: r.y, width: r.width, height: r.height}; })""")
    covered = [c["name"] for c in controls for t in toasts if _overlap(c, t)]
    assert covered == [], covered
    for name in ("#dl-bvh", "#dl-npz", "#use-as-input"):
        ed.reveal(name)
        assert not any(_overlap(page.locator(name).bounding_box(), t) for t in toasts), name


# ---------------------------------------------------------------------------------------------- 6. contacts
def test_feet_on_the_ground_are_coloured(editor):
    ed = editor(1024, 700)
    page = ed.page
    ed.open_demo(CMU_CLIP)
    ed.pause()
    contacts = page.evaluate("window.motionsynthEditor.contacts()")
    rig = next(c for c in contacts if c["key"] == "input")
    assert {"lfoot", "rfoot"} <= set(rig["feet"])
    per_frame = rig["perFrame"]
    # Walking: some foot is on the ground most of the time, and feet lift and land.
    assert rig["share"] > 0.6 and max(per_frame) > min(per_frame)
    frame = next(t for t, n in enumerate(per_frame) if n > 0 and t > 10)
    ed.seek(frame)
    page.add_style_tag(content=".labels, .hud, #toasts, .hud-top { display: none !important; }")
    page.keyboard.press("f")  # frame the skeleton
    page.wait_for_timeout(400)

    def green_pixels() -> int:
        from PIL import Image

        a = np.asarray(Image.open(io.BytesIO(page.locator("#view3d").screenshot())).convert("RGB"), np.int16)
        r, g, b = a[..., 0], a[..., 1], a[..., 2]
        return int(((g > 150) & (g > r + 70) & (g > b + 30)).sum())

    assert green_pixels() > 20
    page.evaluate("document.querySelector('#contacts').click()")  # (its toolbar is hidden for the picture)
    assert not page.is_checked("#contacts")
    page.wait_for_timeout(300)
    assert green_pixels() == 0


# ---------------------------------------------------------------------------------------------- 6. issue 28
def test_each_clip_keeps_its_own_undo_history_mask_and_runs_across_clip_switches(editor):
    ed = editor()
    page = ed.page
    ed.open_paused(BANDAI_CLIP)
    ed.drag_row0(40, 60)
    first = ed.summary()["missing"]
    ed.drag_row0(120, 150)
    second = ed.summary()["missing"]
    runs = ed.synthesize(samples=2)["runs"]
    assert ed.summary()["undo"] == 3

    other = ed.open_demo(CMU_CLIP)  # another clip: a history of its own, empty
    assert (other["undo"], other["redo"], other["missing"], other["runs"]) == (0, 0, 0, [])
    assert other["savedClips"] == [f"demo:{BANDAI_CLIP}"]
    ed.pause()
    ed.drag_row0(100, 200)
    cmu_missing = ed.summary()["missing"]
    assert ed.summary()["undo"] == 1

    # Every toast shown from here on, kept: a toast leaves after a few seconds, which a loaded machine can outlast
    page.evaluate("window.toastLog = []; new MutationObserver(changes => changes.forEach(c => c.addedNodes.forEach("
                  "n => window.toastLog.push(n.textContent)))).observe(document.querySelector('#toasts'), "
                  "{childList: true})")
    back = ed.open_demo(BANDAI_CLIP)  # opened again (a new motion id on the server): its own history is back
    assert back["clip"] == f"demo:{BANDAI_CLIP}" and back["source"]["id"] != other["source"]["id"]
    assert (back["undo"], back["missing"], back["runs"]) == (3, second, runs)
    assert any("undo steps are back" in text for text in page.evaluate("window.toastLog"))
    page.keyboard.press("Control+z")
    assert ed.summary()["runs"] == [] and ed.summary()["missing"] == second
    page.keyboard.press("Control+z")
    assert ed.summary()["missing"] == first
    page.keyboard.press("Control+Shift+z")
    page.keyboard.press("Control+Shift+z")
    assert ed.summary()["runs"] == runs
    # A restored run's sample is drawn again on the clip's new motion id.
    old = ed.summary()["samples"][1]
    ed.reveal(".sample-card")
    page.click(".sample-card[data-index='1'] .reroll")
    page.wait_for_function(f"window.motionsynthEditor.summary().samples[1] !== {old!r}")

    cmu = ed.open_demo(CMU_CLIP)
    assert (cmu["undo"], cmu["missing"]) == (1, cmu_missing)
    page.keyboard.press("Control+z")
    assert ed.summary()["missing"] == 0


def _key_pixels(ed, frame: int, row: int) -> int:
    """Pixels of the key markers' yellow (#ffd54a) around ``frame`` in timeline row ``row``."""
    from PIL import Image

    box = ed.timeline_box()
    x, y = ed.x_of(frame), box["y"] + 24 + row * 20 + 3 + 17 / 2
    clip = {"x": x - 6, "y": y - 6, "width": 12, "height": 12}
    rgb = np.asarray(Image.open(io.BytesIO(ed.page.screenshot(clip=clip))).convert("RGB"), dtype=np.int16)
    return int((np.abs(rgb - [255, 213, 74]).sum(axis=-1) < 60).sum())


def test_key_markers_mark_body_parts_keyed_on_their_own_as_well_as_whole_poses(editor):
    ed = editor()
    page = ed.page
    ed.open_paused(BANDAI_CLIP)
    ed.drag_row0(40, 90)
    rows = page.evaluate("window.motionsynthEditor.summary().partMarkers")
    assert list(rows) == ["Head", "Torso", "Left arm", "Right arm", "Left leg", "Right leg"]
    assert all(frames == [] for frames in rows.values())
    left_arm_row = 1 + list(rows).index("Left arm")

    # The left arm alone keyed at frame 60 (select it, K): a marker in its row, none on the ruler.
    f = ed.seek(60)
    ed.reveal("#part-chips")
    page.click("#part-chips .chip[data-part=left_arm]")
    page.keyboard.press("k")
    summary = ed.summary()
    assert summary["partMarkers"]["Left arm"] == [f] and summary["partMarkers"]["Right arm"] == []
    assert f not in summary["markers"]
    assert _key_pixels(ed, f, left_arm_row) > 10 and _key_pixels(ed, f, left_arm_row + 1) == 0
    assert "1 part key" in page.text_content("#mask-summary")
    page.keyboard.press("k")  # K again takes the part's key away
    assert ed.summary()["partMarkers"]["Left arm"] == [] and _key_pixels(ed, f, left_arm_row) == 0

    # Nothing selected, K keys the whole pose: a marker on the ruler, not repeated in every row.
    page.keyboard.press("Escape")
    page.keyboard.press("Escape")
    f = ed.seek(70)
    page.keyboard.press("k")
    summary = ed.summary()
    assert f in summary["markers"] and all(f not in frames for frames in summary["partMarkers"].values())
    assert _key_pixels(ed, f, left_arm_row) == 0
    # The legs given over 75-76 inside the gap: two frames, not keys; one frame alone is.
    page.keyboard.press("Control+z")
    page.keyboard.press("Control+z")
    page.keyboard.press("Control+z")
    assert ed.summary()["missing"] > 0 and ed.summary()["markers"] == []


def test_the_side_panel_fits_800x600_without_scrolling_by_folding_what_was_used_longest_ago(editor):
    ed = editor(800, 600)
    page = ed.page
    fits = "(() => { const s = document.querySelector('#sidebar'); return [s.scrollHeight, s.clientHeight]; })()"

    def assert_fits(when: str) -> None:
        page.wait_for_timeout(50)  # (the panel refits as its content changes, before the next frame)
        scroll, client = page.evaluate(fits)
        assert scroll <= client, (when, scroll, client, ed.summary()["sections"])

    assert_fits("empty page")
    ed.open_paused(BANDAI_CLIP)
    assert_fits("a clip open")
    ed.seek(112)
    page.click("[data-preset=inbetween]")
    page.wait_for_function("window.motionsynthEditor.summary().missing > 0")
    assert_fits("a preset's fields")
    ed.synthesize(samples=3)
    assert ed.summary()["sections"]["samples"]  # the samples are shown when they come
    assert_fits("3 samples")
    ed.synthesize(samples=16)
    assert_fits("16 samples and 2 runs")  # the sample list scrolls inside its section, the panel does not
    # Each section opens from its header, and the panel still fits: the one used longest ago folds.
    for name in ("synthesis", "body", "task", "samples"):
        page.click(f"[data-section={name}] .fold")
        sections = ed.summary()["sections"]
        assert sections[name] and sum(sections.values()) < 4, (name, sections)
        assert_fits(f"{name} opened")
        box = page.locator(f"[data-section={name}]").bounding_box()
        side = page.locator("#sidebar").bounding_box()
        assert side["y"] - 0.5 <= box["y"] and box["y"] + box["height"] <= side["y"] + side["height"] + 0.5
    # A section folded by hand stays folded.
    page.click("[data-section=samples] .fold")
    page.set_viewport_size({"width": 800, "height": 1200})  # (17 skeletons in software WebGL: frames are slow)
    page.wait_for_function("(s => s.task && s.body && s.synthesis)(window.motionsynthEditor.summary().sections)")
    assert not ed.summary()["sections"]["samples"]


def test_the_bvh_fit_residual_is_shown_beside_the_download_button(editor, server):
    ed = editor(1024, 700)
    page = ed.page
    ed.open_paused(BANDAI_CLIP)
    page.click("[data-preset=inbetween]")
    page.wait_for_function("window.motionsynthEditor.summary().missing > 0")
    assert page.is_hidden("#bvh-fit")  # no sample chosen, nothing to download
    ed.synthesize(samples=2)
    ed.reveal("#dl-bvh")
    for k in (0, 1):
        page.click(f".sample-card[data-index='{k}']")
        sample = ed.summary()["samples"][k]
        page.wait_for_function(f"document.querySelector('#bvh-fit').dataset.motion === {sample!r} && "
                               "document.querySelector('#bvh-fit').textContent.includes('mm')")
        fit = page.evaluate(f"fetch('/api/motions/{sample}/bvh-fit', {{headers: {AUTH_JS}}}).then(r => r.json())")
        text = page.text_content("#bvh-fit")
        shown = "< 0.01 mm" if fit["residual_max_mm"] < 0.01 else f"{fit['residual_max_mm']:.2f} mm"
        assert text == f"fit {shown}", (text, fit)
        assert fit["summary"] in page.get_attribute("#bvh-fit", "title")
        assert ("ok" in page.get_attribute("#bvh-fit", "class")) == fit["ok"]
        # Beside the button: on its row, right after it.
        button, label = page.locator("#dl-bvh").bounding_box(), page.locator("#bvh-fit").bounding_box()
        assert abs((button["y"] + button["height"] / 2) - (label["y"] + label["height"] / 2)) < 4
        assert 0 <= label["x"] - (button["x"] + button["width"]) < 20
        with page.expect_download() as info:
            page.click("#dl-bvh")
        assert info.value.suggested_filename.endswith(f"_sample{k + 1}.bvh")
