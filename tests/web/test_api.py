"""The editor's JSON API: uploads (good, malformed, too large), demo clips, masks, jobs, downloads, cleanup."""

from __future__ import annotations

import io
import json
import os
import re
import shutil
import subprocess
import tempfile
import time
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest

from helpers import api_client, wait_for_job
from motionsynth import formats
from motionsynth.masks import parse_mask
from motionsynth.motion import Motion
from motionsynth.skeleton import BODY_PARTS
from motionsynth.web import Limits, create_app

REPO = Path(__file__).resolve().parents[2]
BANDAI_CLIP = "bandai_namco_2/data/dataset-2_walk_normal_007.bvh"
CMU_CLIP = "cmu_mocap/test/walking/walking_1.txt"


def tiny_bvh(frames: int = 40) -> str:
    """A 10-joint BVH (legs, spine, head) in centimetres at 30 fps, swinging its legs."""
    def limb(name: str, x: float) -> str:
        return (f"  JOINT {name}UpLeg\n  {{\n    OFFSET {x} -5 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
                f"    JOINT {name}Leg\n    {{\n      OFFSET 0 -42 0\n      CHANNELS 3 Zrotation Xrotation Yrotation\n"
                "      End Site\n      {\n        OFFSET 0 -40 0\n      }\n    }\n  }\n")
    head = ("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 90 0\n"
            "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
            + limb("Left", 10) + limb("Right", -10)
            + "  JOINT Spine\n  {\n    OFFSET 0 15 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
              "    JOINT Head\n    {\n      OFFSET 0 45 0\n      CHANNELS 3 Zrotation Xrotation Yrotation\n"
              "      End Site\n      {\n        OFFSET 0 15 0\n      }\n    }\n  }\n}\nMOTION\n")
    rows = []
    for k in range(frames):
        swing = 25 * np.sin(2 * np.pi * k / 30)
        values = [100 * k / 30, 90, 0, 0, 0, 0, 0, swing, 0, 0, max(0, -swing), 0, 0, -swing, 0, 0, max(0, swing), 0,
                  0, 3, 0, 0, 0, 0]
        rows.append(" ".join(f"{v:.4f}" for v in values))
    return head + f"Frames: {frames}\nFrame Time: 0.0333333\n" + "\n".join(rows) + "\n"


@contextmanager
def serve(synthesizer=None, **kwargs):
    app = create_app(synthesizer, **kwargs)
    with api_client(app) as client:
        client.app_state = app.state
        yield client


def upload(client, name: str, data: bytes, **fields):
    return client.post("/api/motions", files={"file": (name, data, "application/octet-stream")}, data=fields)


def frames_of(client, motion_id: str) -> dict:
    r = client.get(f"/api/motions/{motion_id}")
    assert r.status_code == 200, r.text
    return r.json()


def assert_error(response, status: int, *words: str) -> str:
    assert response.status_code == status, (response.status_code, response.text)
    detail = response.json()["detail"]
    assert isinstance(detail, str) and detail
    for w in words:
        assert w.lower() in detail.lower(), (w, detail)
    return detail


# ---------------------------------------------------------------------------------------------- page and schema
def test_page_and_bundle_are_served_without_outside_references():
    with serve() as client:
        page = client.get("/")
        assert page.status_code == 200 and "text/html" in page.headers["content-type"]
        # Everything the page loads is served by this server: no CDN, fonts or analytics.
        refs = re.findall(r'(?:src|href)="([^"]+)"', page.text)
        assert "/static/app.js" in refs and "/static/app.css" in refs
        assert all(r.startswith(("/static/", "data:")) for r in refs), refs
        js = client.get("/static/app.js")
        assert js.status_code == 200 and len(js.content) > 100_000  # three.js is bundled in
        assert "OrbitControls" not in page.text and b"motionsynthEditor" in js.content
        assert client.get("/static/app.css").status_code == 200


def test_the_api_page_loads_nothing_from_outside():
    """/docs (Swagger UI) from the swagger-ui-bundle package: every script, style and icon from this server."""
    with serve() as client:
        page = client.get("/docs")
        assert page.status_code == 200 and "text/html" in page.headers["content-type"]
        refs = re.findall(r'(?:src|href)="([^"]+)"', page.text) + re.findall(r"url: '([^']+)'", page.text)
        assert "/docs-assets/swagger-ui-bundle.js" in refs and "/openapi.json" in refs
        assert all(r.startswith("/") for r in refs), refs
        assert "cdn" not in page.text.lower()
        for ref in refs:
            assert client.get(ref).status_code == 200, ref
        assert client.get("/redoc").status_code == 404  # no local copy of ReDoc, so no page that cannot load


def test_openapi_schema_lists_the_api():
    with serve() as client:
        schema = client.get("/openapi.json").json()
    paths = schema["paths"]
    for path, methods in {"/api/motions": {"post", "get"}, "/api/motions/{motion_id}": {"get", "delete"},
                          "/api/motions/{motion_id}/download": {"get"}, "/api/demos": {"get"},
                          "/api/motions/{motion_id}/bvh-fit": {"get"},
                          "/api/demos/open": {"post"}, "/api/masks": {"post"}, "/api/jobs": {"post", "get"},
                          "/api/jobs/{job_id}": {"get", "delete"}, "/api/info": {"get"}}.items():
        assert methods <= set(paths[path]), path
    assert "multipart/form-data" in paths["/api/motions"]["post"]["requestBody"]["content"]
    models = schema["components"]["schemas"]
    assert {"JobRequest", "JobStatus", "MotionFrames", "MotionInfo", "MaskRequest", "BVHFit"} <= set(models)
    assert models["JobRequest"]["additionalProperties"] is False


@pytest.mark.skipif(not (REPO / "web/frontend/node_modules/.bin/esbuild").exists(),
                    reason="web/frontend/node_modules not installed (run web/frontend/build.sh)")
def test_committed_bundle_matches_the_frontend_sources(tmp_path):
    # The page ships pre-built; a change to web/frontend/src without a rebuild would be served stale.
    front = REPO / "web/frontend"
    script = json.loads((front / "package.json").read_text())["scripts"]["build"]
    out = tmp_path / "app.js"
    cmd = script.replace("esbuild", str(front / "node_modules/.bin/esbuild"), 1)
    cmd = re.sub(r"--outfile=\S+", f"--outfile={out}", cmd)
    subprocess.run(cmd, shell=True, cwd=front, check=True, capture_output=True, timeout=60)
    static = REPO / "src/motionsynth/web/static"
    assert out.read_bytes() == (static / "app.js").read_bytes(), "run web/frontend/build.sh"
    assert (tmp_path / "app.css").read_bytes() == (static / "app.css").read_bytes(), "run web/frontend/build.sh"


def test_info_without_a_model_is_a_viewer_and_refuses_jobs():
    with serve(None) as client:
        info = client.get("/api/info").json()
        assert info["synthesizer"]["available"] is False
        r = upload(client, "walk.bvh", tiny_bvh().encode())
        assert r.status_code == 201
        job = client.post("/api/jobs", json={"motion_id": r.json()["id"], "mask": "predict:10"})
        assert_error(job, 503, "synthesizer", "--checkpoint")
        # Viewing and export still work.
        assert client.get(f"/api/motions/{r.json()['id']}/download?format=bvh").status_code == 200


# ---------------------------------------------------------------------------------------------- uploads
def _npz(**arrays) -> bytes:
    buf = io.BytesIO()
    np.savez(buf, **arrays)
    return buf.getvalue()


def _npy(array, allow_pickle=False) -> bytes:
    buf = io.BytesIO()
    np.save(buf, array, allow_pickle=allow_pickle)
    return buf.getvalue()


_GOOD = tiny_bvh()
_MALFORMED = {
    "empty.bvh": (b"", 400),
    "garbage.bvh": (bytes(range(256)) * 20, 400),
    "truncated.bvh": (_GOOD[: len(_GOOD) * 2 // 3].encode(), 400),
    "header_only.bvh": (_GOOD[: _GOOD.index("MOTION")].encode(), 400),
    "nan.bvh": (_GOOD.replace("90.0000", "nan", 3).encode(), 400),
    "lying_count.bvh": (re.sub(r"Frames: \d+", "Frames: 1000000000", _GOOD).encode(), 400),
    "unbalanced.bvh": (_GOOD.replace("}", "", 2).encode(), 400),
    "words.txt": (b"hello world\nthis is not a motion\n", 400),
    "nan.txt": (("0.5," * 116 + "nan\n").encode() * 3, 400),
    "short_row.txt": (("0.5," * 116 + "0.5\n" + "0.5," * 20 + "0.5\n").encode(), 400),
    "binary.txt": (os.urandom(4096), 400),
    "empty.npz": (b"", 400),
    "garbage.npz": (b"PK\x03\x04" + os.urandom(2000), 400),
    "wrong_shape.npz": (_npz(positions=np.zeros((10, 5), np.float32)), 400),
    "nan.npz": (_npz(positions=np.full((10, 22, 3), np.nan, np.float32)), 400),
    "strings.npz": (_npz(positions=np.array(["a", "b"])), 400),
    "object.npy": (_npy(np.array([{"evil": 1}], dtype=object), allow_pickle=True), 400),
    "bad_header.npy": (b"\x93NUMPY\x01\x00" + os.urandom(200), 400),
    "motion.fbx": (b"Kaydara FBX Binary", 415),
    "no_suffix": (b"HIERARCHY", 415),
}


@pytest.mark.parametrize("name", sorted(_MALFORMED))
def test_malformed_uploads_are_refused_with_a_message_and_the_server_keeps_serving(name, double):
    data, status = _MALFORMED[name]
    with serve(double) as client:
        r = upload(client, name, data)
        detail = assert_error(r, status, "file")
        assert name in detail  # the client's own file name, not the server's temporary path
        assert client.app_state.workdir.as_posix() not in detail
        assert client.get("/api/info").status_code == 200
        assert upload(client, "walk.bvh", _GOOD.encode()).status_code == 201
        assert client.get("/api/motions").json()[-1]["name"] == "walk.bvh"
        assert list(client.app_state.workdir.iterdir()) == []  # nothing left behind


def test_upload_must_be_multipart_with_a_file_part():
    with serve() as client:
        assert_error(client.post("/api/motions", json={"file": "walk.bvh"}), 415, "multipart")
        assert_error(client.post("/api/motions", data={"file": "not a file"}), 415, "multipart")
        r = client.post("/api/motions", files={"other": ("walk.bvh", _GOOD.encode())})
        assert_error(r, 422, "file")
        body = b"--xyz\r\nContent-Disposition: form-data; name=\"file\"; filename=\"a.bvh\"\r\n\r\nHIER"
        r = client.post("/api/motions", content=body, headers={"content-type": "multipart/form-data; boundary=xyz"})
        assert r.status_code in (400, 422), r.text  # a body cut off mid-part
        assert client.get("/api/info").status_code == 200


def test_upload_size_and_frame_limits_give_413_naming_the_limit():
    limits = Limits(max_upload_bytes=20_000, max_frames=30, max_unpacked_bytes=10_000)
    with serve(limits=limits) as client:
        assert_error(upload(client, "big.bvh", b"x" * 25_000), 413, "file", "limit")
        assert_error(upload(client, "long.bvh", tiny_bvh(31).encode()), 413, "31 frames", "30")
        assert upload(client, "ok.bvh", tiny_bvh(30).encode()).status_code == 201
        # A small archive that would unpack to more than the limit (a zip bomb) is refused before reading.
        bomb = io.BytesIO()
        np.savez_compressed(bomb, positions=np.zeros((100, 22, 3), np.float32))
        assert len(bomb.getvalue()) < 20_000
        assert_error(upload(client, "bomb.npz", bomb.getvalue()), 413, "unpacks")
        assert_error(upload(client, "big.npy", _npy(np.zeros((100, 22, 3), np.float32))[:19_000]), 413, "larger")
        assert client.get("/api/info").status_code == 200


def test_uploaded_bvh_keeps_labels_from_its_name_and_form_fields(data_root):
    data = (data_root / BANDAI_CLIP).read_bytes()
    with serve() as client:
        r = upload(client, "dataset-2_walk_normal_007.bvh", data)
        assert r.status_code == 201, r.text
        info = r.json()
        assert info["labels"] == {"action": "walk", "style": "normal"}
        assert info["frames"] == formats.load(data_root / BANDAI_CLIP).num_frames
        r = upload(client, "my take.bvh", data, action="run", style="elderly")
        assert r.json()["labels"] == {"action": "run", "style": "elderly"}


# ---------------------------------------------------------------------------------------------- demos and frames
def test_demo_clips_are_test_split_files_and_open_as_frames(data_root):
    with serve(data_root=data_root) as client:
        demos = client.get("/api/demos").json()
        ids = [d["id"] for d in demos]
        assert any(i.startswith("cmu_mocap/test/") for i in ids)
        bandai = [i for i in ids if i.startswith("bandai_namco_2/")]
        assert bandai and all(re.search(r"_00[78]\.bvh$", i) for i in bandai)
        assert not any("/train/" in i for i in ids)

        opened = client.post("/api/demos/open", json={"demo_id": CMU_CLIP})
        assert opened.status_code == 201, opened.text
        frames = frames_of(client, opened.json()["id"])
        reference = formats.load(data_root / CMU_CLIP)
        positions = np.array(frames["positions"])
        assert positions.shape == (reference.num_frames, reference.num_joints, 3)
        np.testing.assert_allclose(positions, reference.positions, atol=1e-4)  # JSON keeps 0.1 mm
        skel = frames["skeleton_info"]
        assert skel["parents"] == list(reference.skeleton.parents)
        assert skel["joint_names"] == list(reference.skeleton.joint_names)
        assert set(BODY_PARTS) <= set(skel["parts"])
        assert frames["fps"] == reference.fps and frames["labels"]["action"] == "walking"

        for bad in ("../../../etc/passwd", "cmu_mocap/train/walking/walking_1.txt", "nope"):
            assert_error(client.post("/api/demos/open", json={"demo_id": bad}), 404, "demo_id")
        assert_error(client.post("/api/demos/open", json={"demo_id": 7}), 422, "demo_id")
        assert_error(client.get("/api/motions/ffffffffffff"), 404, "motion_id")


def test_no_demos_without_a_data_root(monkeypatch):
    monkeypatch.delenv("MOTIONSYNTH_DATA", raising=False)
    with serve() as client:
        assert client.get("/api/demos").json() == []
        assert client.get("/api/info").json()["demos"] == 0


# ---------------------------------------------------------------------------------------------- masks
def test_mask_text_becomes_the_motions_mask(tmp_path):
    (tmp_path / "walk.bvh").write_text(_GOOD)
    motion = formats.load(tmp_path / "walk.bvh")
    with serve() as client:
        motion_id = upload(client, "walk.bvh", _GOOD.encode()).json()["id"]
        r = client.post("/api/masks", json={"motion_id": motion_id, "spec": "inbetween:10:15"})
        assert r.status_code == 200, r.text
        body = r.json()
        assert (body["frames"], body["joints"]) == (40, 10)
        assert body["mask"][:10] == ["1" * 10] * 10 and body["mask"][10:25] == ["0" * 10] * 15
        assert body["mask"][25:] == ["1" * 10] * 15
        expected = parse_mask("joints:left_leg@5-20", 40, motion.skeleton)
        rows = client.post("/api/masks", json={"motion_id": motion_id, "spec": "joints:left_leg@5-20"}).json()["mask"]
        assert np.array_equal(np.array([[c == "1" for c in row] for row in rows]), expected)
        assert_error(client.post("/api/masks", json={"motion_id": motion_id, "spec": "predict:500"}), 422,
                     "mask", "40-frame")
        assert_error(client.post("/api/masks", json={"motion_id": motion_id, "spec": "bogus:3"}), 422, "mask")
        assert_error(client.post("/api/masks", json={"motion_id": motion_id, "spec": "joints:tail"}), 422, "tail")


# ---------------------------------------------------------------------------------------------- jobs
def test_job_requests_are_validated_field_by_field(double):
    with serve(double) as client:
        mid = upload(client, "walk.bvh", _GOOD.encode()).json()["id"]
        ok = {"motion_id": mid, "mask": "inbetween:10:15", "samples": 2}
        cases = [
            ({"samples": 17}, 422, "samples"),
            ({"samples": 0}, 422, "samples"),
            ({"samples": "three"}, 422, "samples"),
            ({"samples": 2.5}, 422, "samples"),
            ({"seed": -1}, 422, "seed"),
            ({"seed": "x"}, 422, "seed"),
            ({"mask": 5}, 422, "mask"),
            ({"mask": "bogus:1"}, 422, "mask"),
            ({"mask": [[True] * 10] * 39}, 422, "mask"),
            ({"mask": [[True] * 9] * 40}, 422, "mask"),
            ({"mask": [["yes?"] * 10] * 40}, 422, "mask"),
            ({"mask": None}, 422, "mask"),
            ({"motion_id": "nope"}, 404, "motion_id"),
            ({"motion_id": 12}, 422, "motion_id"),
            ({"action": "fly"}, 422, "action"),
            ({"style": "angry"}, 422, "style"),
            ({"frames": 10}, 422, "frames"),
            ({"sample": 3}, 422, "sample"),
        ]
        for change, status, word in cases:
            assert_error(client.post("/api/jobs", json={**ok, **change}), status, word)
        assert_error(client.post("/api/jobs", json={"samples": 1}), 422, "action")
        assert_error(client.post("/api/jobs", json={"action": "walk", "frames": 10**6}), 422, "frames")
        assert_error(client.post("/api/jobs", content=b"{not json", headers={"content-type": "application/json"}),
                     422)
        assert double.calls == []  # nothing reached the synthesizer
        status = wait_for_job(client, client.post("/api/jobs", json=ok).json()["id"])
        assert status["state"] == "done" and len(status["samples"]) == 2


def test_bandai_bvh_round_trip_through_a_job(data_root, double, tmp_path):
    source = formats.load(data_root / BANDAI_CLIP)
    with serve(double) as client:
        mid = upload(client, Path(BANDAI_CLIP).name, (data_root / BANDAI_CLIP).read_bytes()).json()["id"]
        r = client.post("/api/jobs", json={"motion_id": mid, "mask": "inbetween:10:30", "samples": 3, "seed": 7,
                                           "action": "walk", "style": "normal"})
        assert r.status_code == 202, r.text
        status = wait_for_job(client, r.json()["id"])
        assert status["state"] == "done", status
        assert (status["done"], status["total"], status["progress"]) == (3, 3, 1.0)
        mask = np.array([[c == "1" for c in row] for row in status["mask"]])
        assert np.array_equal(mask, parse_mask("inbetween:10:30", source.num_frames, source.skeleton))
        assert double.calls[0]["action"] == "walk" and double.calls[0]["style"] == "normal"
        assert [c["seed"] for c in double.calls] == [7, 8, 9]  # sample k draws with seed + k

        samples = [np.array(frames_of(client, s["id"])["positions"]) for s in status["samples"]]
        for pos in samples:  # given entries are the input's, missing ones were synthesised
            np.testing.assert_allclose(pos[mask], source.positions[mask], atol=1e-4)
        assert np.abs(samples[0][~mask] - samples[1][~mask]).max() > 1e-3

        r = client.get(f"/api/motions/{status['samples'][1]['id']}/download?format=bvh")
        assert r.status_code == 200
        # <clip>_<task>_<seed>_sample<k>
        assert 'attachment; filename="dataset-2_walk_normal_007_inbetween_7_sample2.bvh"' in \
            r.headers["content-disposition"]
        (tmp_path / "sample.bvh").write_bytes(r.content)
        back = formats.load(tmp_path / "sample.bvh")
        assert back.positions.shape == source.positions.shape and back.fps == pytest.approx(source.fps)
        # On the upload's own hierarchy (joint_Root, six channels a joint): within a millimetre of the sample.
        assert r.content.decode().splitlines()[1] == "ROOT joint_Root"
        assert np.abs(back.positions - samples[1]).max() < 1e-3
        assert list(client.app_state.workdir.iterdir()) == []  # no labels file left beside the download


def test_the_bvh_fit_residual_is_given_before_the_download_and_with_it(data_root, tmp_path):
    """GET /api/motions/{id}/bvh-fit measures the BVH download's fit (the page shows it beside the button); the
    download carries the same figure in its headers. A hand whose bone stretches by 3 cm cannot be fitted."""
    clip = formats.load(data_root / BANDAI_CLIP)
    hand = clip.skeleton.index("Hand_R")
    pos = clip.positions.copy()
    bone = pos[:, hand] - pos[:, clip.skeleton.parents[hand]]
    stretch = 0.03 * np.sin(np.linspace(0, np.pi, clip.num_frames))[:, None]  # 0 to 3 cm longer, and back
    pos[:, hand] += stretch * bone / np.linalg.norm(bone, axis=-1, keepdims=True)
    formats.save(clip.with_positions(pos), tmp_path / "stretched.npz")
    with serve() as client:
        exact = upload(client, "walk.bvh", (data_root / BANDAI_CLIP).read_bytes()).json()["id"]
        stretched = upload(client, "stretched.npz", (tmp_path / "stretched.npz").read_bytes()).json()["id"]
        fit = client.get(f"/api/motions/{exact}/bvh-fit").json()
        assert fit["ok"] and fit["residual_max_mm"] < 0.1 and fit["warning"] is None, fit
        bad = client.get(f"/api/motions/{stretched}/bvh-fit").json()
        assert not bad["ok"] and 5 < bad["residual_max_mm"] < 30 and bad["worst_joint"] == "Hand_R", bad
        assert "Hand_R" in bad["warning"] and "walk" not in bad["warning"] and "download-" not in bad["warning"]
        r = client.get(f"/api/motions/{stretched}/download?format=bvh")
        assert float(r.headers["x-bvh-residual-max-mm"]) == pytest.approx(bad["residual_max_mm"], abs=1e-3)
        assert float(r.headers["x-bvh-residual-mean-mm"]) == pytest.approx(bad["residual_mean_mm"], abs=1e-3)
        assert "x-bvh-residual-max-mm" not in client.get(f"/api/motions/{exact}/download?format=npz").headers
        assert_error(client.get("/api/motions/nope/bvh-fit"), 404, "motion_id")
        assert list(client.app_state.workdir.iterdir()) == []  # measured, not kept


def test_cmu_text_upload_with_an_explicit_mask_downloads_as_npz(data_root, double, tmp_path):
    source = formats.load(data_root / CMU_CLIP)
    with serve(double) as client:
        r = upload(client, "walking_1.txt", (data_root / CMU_CLIP).read_bytes())
        assert r.status_code == 201, r.text
        info = r.json()
        assert info["skeleton"] == "cmu38" and info["frames"] == source.num_frames
        assert "action" not in info["labels"]  # not the name of the server's temporary folder
        mask = np.ones((source.num_frames, source.num_joints), bool)
        mask[50:120, list(source.skeleton.part("right_arm"))] = False
        r = client.post("/api/jobs", json={"motion_id": info["id"], "mask": mask.tolist(), "samples": 1})
        status = wait_for_job(client, r.json()["id"])
        assert status["state"] == "done", status
        r = client.get(f"/api/motions/{status['samples'][0]['id']}/download?format=npz")
        (tmp_path / "sample.npz").write_bytes(r.content)
        back = formats.load(tmp_path / "sample.npz")
        assert back.skeleton.same_structure(source.skeleton)
        np.testing.assert_array_equal(back.positions[mask], source.positions[mask])
        assert not np.allclose(back.positions[~mask], source.positions[~mask], atol=1e-3)
        with np.load(tmp_path / "sample.npz") as z:
            np.testing.assert_array_equal(z["mask"], mask)  # the npz says what was given


def test_generation_job_without_a_motion(double):
    with serve(double) as client:
        r = client.post("/api/jobs", json={"action": "run", "style": "elderly", "frames": 33, "samples": 2})
        status = wait_for_job(client, r.json()["id"])
        assert status["state"] == "done" and status["task"] == "generate" and status["mask"] is None
        assert [s["frames"] for s in status["samples"]] == [33, 33]
        assert status["samples"][0]["labels"] == {"action": "run", "style": "elderly"}
        assert double.calls[0] == {"task": "generate", "frames": 33, "samples": 1, "seed": None, "action": "run",
                                   "style": "elderly"}


def test_cancel_stops_between_samples_and_a_queued_job_never_runs(gated_double):
    with serve(gated_double) as client:
        mid = upload(client, "walk.bvh", _GOOD.encode()).json()["id"]
        first = client.post("/api/jobs", json={"motion_id": mid, "mask": "predict:10", "samples": 6}).json()
        assert gated_double.started.wait(5)
        queued = client.post("/api/jobs", json={"motion_id": mid, "mask": "predict:10", "samples": 2}).json()
        assert client.get(f"/api/jobs/{queued['id']}").json()["state"] == "queued"
        assert client.delete(f"/api/jobs/{queued['id']}").json()["state"] == "cancelled"

        gated_double.gate.release()  # let sample 1 finish
        deadline = time.monotonic() + 5
        while client.get(f"/api/jobs/{first['id']}").json()["done"] < 1 and time.monotonic() < deadline:
            time.sleep(0.01)
        running = client.get(f"/api/jobs/{first['id']}").json()
        assert running["state"] == "running" and running["done"] == 1
        assert running["progress"] == pytest.approx(1 / 6)
        client.delete(f"/api/jobs/{first['id']}")
        gated_double.gate.release()  # sample 2 may finish; the flag is seen before sample 3
        status = wait_for_job(client, first["id"])
        assert status["state"] == "cancelled" and status["done"] < 6 and status["samples"] == []
        assert len(gated_double.calls) <= 2
        assert wait_for_job(client, queued["id"])["state"] == "cancelled"
        assert_error(client.delete("/api/jobs/unknown"), 404, "job_id")


def test_a_failing_synthesizer_fails_the_job_not_the_server(failing_double):
    with serve(failing_double) as client:
        mid = upload(client, "walk.bvh", _GOOD.encode()).json()["id"]
        job = client.post("/api/jobs", json={"motion_id": mid, "mask": "predict:10"}).json()
        status = wait_for_job(client, job["id"])
        assert status["state"] == "failed" and "skeleton 'bandai22'" in status["error"]
        assert client.get("/api/info").status_code == 200


def test_synthesizer_with_a_progress_hook_draws_all_samples_in_one_call(double):
    calls = []

    class WithProgress(type(double)):
        def complete(self, motion, mask, action=None, style=None, samples=1, seed=None, progress=None):
            calls.append(samples)
            for w in range(4):
                progress(w + 1, 4)  # e.g. after each window
            return super().complete(motion, mask, action, style, samples, seed)

    with serve(WithProgress()) as client:
        mid = upload(client, "walk.bvh", _GOOD.encode()).json()["id"]
        r = client.post("/api/jobs", json={"motion_id": mid, "mask": "predict:10", "samples": 4, "seed": 1})
        status = wait_for_job(client, r.json()["id"])
        assert status["state"] == "done" and len(status["samples"]) == 4 and calls == [4]


# ---------------------------------------------------------------------------------------------- temp folder
def test_files_stay_in_the_servers_temp_folder_which_is_removed_at_shutdown(tmp_path, monkeypatch, double):
    system_tmp = tmp_path / "system-tmp"
    system_tmp.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(system_tmp))  # where any library's temp files would go
    cwd = tmp_path / "cwd"
    cwd.mkdir()
    monkeypatch.chdir(cwd)
    app = create_app(double)
    workdir = app.state.workdir
    assert workdir.parent == system_tmp and workdir.is_dir()
    big = tiny_bvh(7000).encode()  # > 1 MB, past the size where form parsers spill to disk
    assert len(big) > 2**20
    with api_client(app) as client:
        mid = upload(client, "big.bvh", big).json()["id"]
        job = client.post("/api/jobs", json={"motion_id": mid, "mask": "predict:100"}).json()
        status = wait_for_job(client, job["id"])
        for fmt in ("bvh", "npz"):
            assert client.get(f"/api/motions/{status['samples'][0]['id']}/download?format={fmt}").status_code == 200
        upload(client, "junk.npz", b"PK\x03\x04junk")
        assert list(system_tmp.iterdir()) == [workdir]
        assert list(workdir.iterdir()) == []
    assert not workdir.exists()
    assert list(system_tmp.iterdir()) == [] and list(cwd.iterdir()) == []


# ---------------------------------------------------------------------------------------------- several models
def _real_registry():
    """The default server's models (every shipped checkpoint), skipping when they cannot be loaded here."""
    from motionsynth.web.models import shipped_models

    try:
        registry = shipped_models()
    except Exception as e:  # noqa: BLE001 - no torch, no shipped checkpoints: nothing to test
        pytest.skip(f"the shipped models cannot be listed ({type(e).__name__}: {e})")
    if registry.get("cmu") is None or registry.get("bandai") is None or \
            any(e.error for e in registry.entries.values()):
        pytest.skip("the shipped cmu and bandai checkpoints are not all installed")
    return registry


def test_a_default_server_offers_every_shipped_model_and_loads_each_on_first_use(data_root):
    registry = _real_registry()
    with serve(models=registry, data_root=data_root) as client:
        info = client.get("/api/info").json()
        models = {m["name"]: m for m in info["models"]}
        assert list(models)[:2] == ["cmu", "bandai"] and models["cmu"]["default"]
        assert (models["cmu"]["skeleton"], models["cmu"]["joints"], models["cmu"]["fps"]) == ("cmu38", 38, 60.0)
        assert (models["bandai"]["skeleton"], models["bandai"]["fps"]) == ("bandai21", 30.0)
        assert "walk" in models["bandai"]["actions"] and "normal" in models["bandai"]["styles"]
        assert models["bandai"]["commercial_use"] is False
        assert not any(m["loaded"] for m in models.values())  # listing reads the records, not the weights
        assert info["synthesizer"]["skeleton"] == "cmu38"  # the default model, as before

        bandai = client.post("/api/demos/open", json={"demo_id": BANDAI_CLIP}).json()
        cmu = client.post("/api/demos/open", json={"demo_id": CMU_CLIP}).json()
        assert bandai["models"] == ["bandai"] and bandai["model_message"] is None
        assert cmu["models"] == ["cmu"]
        assert frames_of(client, bandai["id"])["models"] == ["bandai"]

        # A Bandai clip goes to the bandai model without being told; its labels are bandai's.
        r = client.post("/api/jobs", json={"motion_id": bandai["id"], "mask": "inbetween:20:40", "samples": 2,
                                           "seed": 3, "action": "walk", "style": "normal", "temperature": 0.5})
        assert r.status_code == 202, r.text
        status = wait_for_job(client, r.json()["id"], timeout=120)
        assert status["state"] == "done", status
        assert (status["model"], status["temperature"], status["seed"]) == ("bandai", 0.5, 3)
        sample = status["samples"][0]
        assert (sample["frames"], sample["fps"], sample["models"]) == (bandai["frames"], bandai["fps"], ["bandai"])
        loaded = {m["name"]: m["loaded"] for m in client.get("/api/info").json()["models"]}
        assert loaded == {"cmu": False, "bandai": True}  # only what was used

        # The labels follow the model: a CMU action is unknown to bandai, and the other way round.
        assert_error(client.post("/api/jobs", json={"motion_id": bandai["id"], "mask": "predict:20",
                                                    "action": "walking"}), 422, "action", "walk")
        assert_error(client.post("/api/jobs", json={"motion_id": cmu["id"], "mask": "predict:20",
                                                    "action": "walk"}), 422, "action", "walking")
        # A model that does not take the clip is refused before anything is queued.
        before = len(client.get("/api/jobs").json())
        detail = assert_error(client.post("/api/jobs", json={"motion_id": bandai["id"], "mask": "predict:20",
                                                             "model": "cmu"}), 422, "model", "cmu38")
        assert "bandai21" in detail
        assert_error(client.post("/api/jobs", json={"motion_id": bandai["id"], "mask": "predict:20",
                                                    "model": "nope"}), 422, "model", "cmu, bandai")
        assert_error(client.post("/api/jobs", json={"motion_id": bandai["id"], "mask": "predict:20",
                                                    "temperature": 9}), 422, "temperature")
        assert len(client.get("/api/jobs").json()) == before

        # Generation names its model; without one it is the default's.
        r = client.post("/api/jobs", json={"model": "bandai", "action": "run", "style": "elderly", "frames": 40})
        status = wait_for_job(client, r.json()["id"], timeout=120)
        assert status["state"] == "done" and status["model"] == "bandai"
        assert status["samples"][0]["skeleton"] == "bandai21"


def test_a_clip_no_model_takes_is_refused_before_queueing_naming_the_skeletons_they_want():
    registry = _real_registry()
    with serve(models=registry) as client:
        info = upload(client, "walk.bvh", _GOOD.encode()).json()  # a 10-joint skeleton of its own
        assert info["models"] == []
        for words in ("cmu38", "38 joints", "bandai21", "21 joints", "--checkpoint"):
            assert words in info["model_message"], (words, info["model_message"])
        detail = assert_error(client.post("/api/jobs", json={"motion_id": info["id"], "mask": "predict:10"}),
                              422, "model", "cmu38", "bandai21")
        assert "no model" in detail
        assert client.get("/api/jobs").json() == []
        assert not any(m["loaded"] for m in client.get("/api/info").json()["models"])


def test_models_are_loaded_once_on_first_use_and_a_broken_one_does_not_stop_the_others(double, tmp_path):
    from motionsynth.web.models import ModelEntry, ModelRegistry

    class Checking(type(double)):  # TEST DOUBLE that refuses other skeletons, as the real model does
        def check_motion(self, motion):
            from motionsynth.errors import SynthesisError

            if not motion.skeleton.same_structure(self.skeleton):
                raise SynthesisError(f"this checkpoint wants skeleton {self.skeleton.name!r}")

    loads = []

    def loader():
        loads.append(1)
        return Checking()

    def broken():
        raise FileNotFoundError("model.safetensors is missing")

    registry = ModelRegistry([ModelEntry("broken", loader=broken), ModelEntry("lazy", loader=loader)])
    with serve(models=registry) as client:
        assert loads == []
        skeleton = Checking().skeleton
        rest = np.repeat(skeleton.rest_positions()[None], 20, axis=0).astype(np.float32)
        formats.save(Motion(rest, skeleton, 30.0), tmp_path / "rest.npz")
        info = upload(client, "rest.npz", (tmp_path / "rest.npz").read_bytes()).json()
        # Deciding the fit loaded the record-less models (the broken one reports why it is out).
        assert info["models"] == ["lazy"] and loads == [1]
        models = {m["name"]: m for m in client.get("/api/info").json()["models"]}
        assert models["broken"]["available"] is False and "missing" in models["broken"]["error"]
        for _ in range(2):
            status = wait_for_job(client, client.post("/api/jobs", json={"motion_id": info["id"],
                                                                         "mask": "predict:5"}).json()["id"])
            assert status["state"] == "done" and status["model"] == "lazy"
        assert loads == [1]
        assert_error(client.post("/api/jobs", json={"motion_id": info["id"], "mask": "predict:5",
                                                    "model": "broken"}), 503, "model", "missing")
        # A double without a temperature keyword: the default is fine, another value is refused.
        assert client.post("/api/jobs", json={"motion_id": info["id"], "mask": "predict:5",
                                              "temperature": 1.0}).status_code == 202
        assert_error(client.post("/api/jobs", json={"motion_id": info["id"], "mask": "predict:5",
                                                    "temperature": 0.3}), 422, "temperature")


def test_shipped_models_put_a_checkpoint_first_and_refuse_a_bad_path(tmp_path):
    from motionsynth.errors import CheckpointError
    from motionsynth.web.models import shipped_models

    calls = []
    shipped = {"cmu": REPO / "src/motionsynth/checkpoints/cmu", "bandai": REPO / "src/motionsynth/checkpoints/bandai"}
    if not all((p / "checkpoint.json").is_file() for p in shipped.values()):
        pytest.skip("the shipped checkpoints are not installed")
    load = lambda name: calls.append(name) or object()  # noqa: E731 - TEST DOUBLE loader
    registry = shipped_models(None, load=load, shipped=shipped)
    assert list(registry.entries) == ["cmu", "bandai"] and calls == []
    registry = shipped_models("bandai", load=load, shipped=shipped)
    assert list(registry.entries) == ["bandai", "cmu"]
    run = tmp_path / "my_run"
    shutil.copytree(shipped["bandai"], run / "step-0000100")
    (run / "latest").write_text("step-0000100\n")
    registry = shipped_models(str(run), load=load, shipped=shipped)
    assert list(registry.entries) == ["my_run", "cmu", "bandai"]
    assert registry.default.meta.skeleton.name == "bandai21" and calls == []
    registry.default.get()
    assert calls == [str(run)]
    with pytest.raises(CheckpointError):
        shipped_models(str(tmp_path / "nope"), load=load, shipped=shipped)


def test_openapi_documents_the_model_and_temperature_fields():
    with serve() as client:
        schemas = client.get("/openapi.json").json()["components"]["schemas"]
    request = schemas["JobRequest"]["properties"]
    assert "model" in request and "GET /api/info" in request["model"]["description"]
    assert "temperature" in request
    assert "models" in schemas["MotionInfo"]["properties"] and "model_message" in schemas["MotionInfo"]["properties"]
    assert "ModelInfo" in schemas and "skeleton" in schemas["ModelInfo"]["properties"]
    assert "models" in schemas["ServerInfo"]["properties"]
