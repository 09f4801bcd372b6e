"""Fuzzing the web API (FastAPI TestClient): random JSON bodies for every POST, odd ids for every GET/DELETE, and
uploads of random and corrupted files never get a 5xx; every 4xx carries a one-line ``detail`` naming the field;
strict types (``"samples": "3"`` is not a number); whatever upload is accepted can be viewed, downloaded and
completed."""

from __future__ import annotations

import io
import json
import time
from urllib.parse import quote

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fuzzlib import big_skeleton_documents, bvh_documents, cases, count, json_values, tiny_motion
from helpers import api_client
from motionsynth.baselines import linear_interpolation
from motionsynth.formats.arrays import write_npz
from motionsynth.formats.bvh import write_bvh
from motionsynth.web import Limits, create_app

FIELDS = {"/api/jobs": ["motion_id", "mask", "action", "style", "samples", "seed", "frames"],
          "/api/masks": ["motion_id", "spec", "seed"], "/api/demos/open": ["demo_id"]}


class Interpolator:
    """TEST DOUBLE of a synthesizer: linear interpolation of the missing entries (the web tests' double, trimmed)."""

    actions = ("walk", "run")
    styles = ("normal",)
    fps = 30.0
    window = 32

    def __init__(self):
        self.skeleton = tiny_motion(1).skeleton

    def complete(self, motion, mask, action=None, style=None, samples=1, seed=None):
        mask = np.asarray(mask, bool)
        filled = linear_interpolation(motion.positions, mask) if mask.any() else np.broadcast_to(
            motion.skeleton.rest_positions(), motion.positions.shape)
        return [motion.with_positions(np.where(mask[..., None], motion.positions, filled).astype(np.float32))
                for _ in range(samples)]

    def generate(self, action, style=None, frames=32, samples=1, seed=None):
        from motionsynth.motion import Motion

        rest = np.broadcast_to(self.skeleton.rest_positions(), (frames, self.skeleton.num_joints, 3))
        return [Motion(rest.astype(np.float32), self.skeleton, self.fps, labels={"action": action})
                for _ in range(samples)]


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    empty = tmp_path_factory.mktemp("no-data")
    app = create_app(Interpolator(), data_root=empty, limits=Limits(max_frames=2000, max_upload_bytes=2**20),
                     temp_parent=tmp_path_factory.mktemp("web-tmp"))
    with api_client(app, raise_server_exceptions=True) as c:
        c.tmp = tmp_path_factory.mktemp("web-files")
        c.motion_id = None
        yield c


def base_motion(client) -> str:
    """The id of a 20-frame motion on the server, uploaded again when the store has dropped it (it keeps the newest
    256, and every job's samples count)."""
    if client.motion_id is None or client.get(f"/api/motions/{client.motion_id}").status_code == 404:
        path = write_npz(tiny_motion(20), client.tmp / "base.npz")
        r = client.post("/api/motions", files={"file": ("base.npz", path.read_bytes(), "application/octet-stream")})
        assert r.status_code == 201, r.text
        client.motion_id = r.json()["id"]
    return client.motion_id


def judged(target: str, response, fields=()) -> None:
    """No 5xx; a 4xx is a one-line detail (naming one of ``fields``, when given)."""
    status = response.status_code
    if status >= 500:
        count(target, "uncaught")
        raise AssertionError(f"{status}: {response.text[:500]}")
    if status >= 400:
        detail = response.json().get("detail")
        assert isinstance(detail, str) and detail.strip() and "\n" not in detail, response.text[:300]
        assert "failed unexpectedly" not in detail, detail
        if fields:
            assert any(f in detail for f in fields) or detail.startswith("request:"), detail
        count(target, "refused")
    else:
        count(target, "read")


def field_values():
    return json_values | st.sampled_from(["3", 3, 3.0, 2.5, True, None, -1, 0, 2**40, "predict:4", "walk",
                                          [[True] * 7] * 20, [[1] * 7] * 20, [[True] * 6] * 20, "", "x" * 3000])


@cases(120)
@given(data=st.data(), path=st.sampled_from(sorted(FIELDS)))
def test_random_json_bodies_are_answered_without_5xx(client, data, path):
    names = FIELDS[path]
    shape = data.draw(st.sampled_from([0, 1, 1, 2, 2, 3, 3]))
    if shape == 0:
        body = data.draw(json_values)
    elif shape <= 2:  # a valid body (shape 1), or one with a field changed, added or dropped (shape 2)
        body = data.draw(valid_bodies(base_motion(client), path))
        if shape == 2:
            key = data.draw(st.sampled_from(names + ["sample"]))
            if data.draw(st.integers(0, 3)) == 0:
                body.pop(key, None)
            else:
                body[key] = data.draw(field_values())
    else:
        body = data.draw(st.dictionaries(st.sampled_from(names + ["sample", "extra"]), field_values(), max_size=5))
        if data.draw(st.booleans()) and "motion_id" in names:
            body["motion_id"] = base_motion(client)
    # Sent as text: Python's json writes NaN and Infinity, which strict JSON has not, and a client may send them.
    r = client.post(path, content=json.dumps(body), headers={"content-type": "application/json"})
    keys = [k if k and k.isprintable() and k == k.strip() else repr(k) for k in body] if isinstance(body, dict) else []
    if shape == 1:  # built valid: it must be served (an unknown demo id is a 404 naming it)
        expected = {"/api/jobs": 202, "/api/masks": 200, "/api/demos/open": 404}[path]
        if r.status_code != expected:
            count("web", "valid_refused")
            raise AssertionError(f"{body}: {r.status_code} {r.text[:300]}")
    judged("web", r, names + keys + ["request"])
    if r.status_code == 202:
        wait(client, r.json()["id"])


def valid_bodies(motion_id: str, path: str):
    """Bodies the API accepts (a demo id that does not exist is still a well-formed request: a 404)."""
    seeds = st.none() | st.integers(0, 2**32 - 1)
    specs = st.sampled_from(["predict:4", "inbetween:2:5", "keyframes:5", "joints:left_leg@3-9", "random:0.5", "empty"])
    rows = st.lists(st.lists(st.booleans(), min_size=7, max_size=7), min_size=20, max_size=20)
    if path == "/api/jobs":
        complete = st.fixed_dictionaries({"motion_id": st.just(motion_id), "mask": specs | rows},
                                         optional={"samples": st.integers(1, 4), "seed": seeds,
                                                   "action": st.sampled_from(["walk", "run", None, ""]),
                                                   "style": st.sampled_from(["normal", None])})
        generate = st.fixed_dictionaries({"action": st.sampled_from(["walk", "run"])},
                                         optional={"frames": st.integers(1, 200), "samples": st.integers(1, 4),
                                                   "seed": seeds})
        return complete | generate
    if path == "/api/masks":
        return st.fixed_dictionaries({"motion_id": st.just(motion_id), "spec": specs}, optional={"seed": seeds})
    return st.fixed_dictionaries({"demo_id": st.text(max_size=20)})


def wait(client, job_id: str) -> None:
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline:
        status = client.get(f"/api/jobs/{job_id}").json()
        if status["state"] in ("done", "failed", "cancelled"):
            assert status["state"] == "done", status
            return
        time.sleep(0.01)
    raise AssertionError(f"job {job_id} never finished")


@cases(40)
@given(kind=st.sampled_from(["samples", "seed", "frames"]), value=st.sampled_from(["3", "1", 2.5, True, [3], {}]))
def test_numbers_in_requests_are_strict(client, kind, value):
    body = {"motion_id": base_motion(client), "mask": "predict:4", kind: value}
    if kind == "frames":
        body = {"action": "walk", "frames": value}
    r = client.post("/api/jobs", json=body)
    assert r.status_code == 422, r.text
    judged("web", r, [kind])


@cases(40)
@given(method=st.sampled_from(["get", "delete"]), kind=st.sampled_from(["motions", "jobs", "download"]),
       ident=st.text(alphabet=st.characters(blacklist_characters="/?#%", blacklist_categories=("Cs",)), min_size=1,
                     max_size=30), fmt=st.sampled_from(["bvh", "npz", "fbx", ""]))
def test_odd_ids_are_a_404(client, method, kind, ident, fmt):
    ident = quote(ident, safe="")
    if kind == "download":
        r = client.get(f"/api/motions/{ident}/download", params={"format": fmt})
    else:
        r = getattr(client, method)(f"/api/{kind}/{ident}")
    judged("web", r)
    assert r.status_code in (200, 204, 404, 405, 422), r.status_code


@cases(60)
@given(data=st.data(), suffix=st.sampled_from([".bvh", ".npz", ".npy", ".txt", ".fbx", ""]))
def test_uploads_of_any_bytes_are_accepted_or_refused(client, data, suffix):
    source = data.draw(st.sampled_from(["bvh", "npz", "npy", "random"]))
    if source == "npy":
        buf = io.BytesIO()
        np.save(buf, tiny_motion(data.draw(st.integers(1, 10))).positions)
        raw = buf.getvalue()
        if data.draw(st.booleans()):  # aim at the header, where numpy's own parser reads
            raw = bytearray(raw)
            raw[data.draw(st.integers(8, 127))] = data.draw(st.sampled_from(list(b"()[]{}'\":,0L\n#")))
            raw = bytes(raw)
    elif source == "bvh":
        raw = data.draw(bvh_documents(max_joints=4, max_frames=4))["text"].encode("utf-8")
    elif source == "npz":
        path = client.tmp / f"u{data.draw(st.integers(0, 10**9))}.npz"
        write_npz(tiny_motion(data.draw(st.integers(1, 30))), path)
        raw = path.read_bytes()
    else:
        raw = data.draw(st.binary(max_size=400))
    raw = bytearray(raw)
    if raw and data.draw(st.booleans()):
        for _ in range(data.draw(st.integers(1, 3))):
            p = data.draw(st.integers(0, len(raw) - 1))
            if data.draw(st.booleans()):
                raw[p] ^= data.draw(st.integers(1, 255))
            else:
                del raw[p:]
                if not raw:
                    break
    if data.draw(st.booleans()):  # the suffix of what it holds, as most clients send
        suffix = {"bvh": ".bvh", "npz": ".npz", "npy": ".npy"}.get(source, suffix)
    r = client.post("/api/motions", files={"file": (f"upload{suffix}", bytes(raw), "application/octet-stream")})
    judged("web", r, ["file"])
    if r.status_code == 201:
        motion_id = r.json()["id"]
        assert client.get(f"/api/motions/{motion_id}").status_code == 200
        for fmt in ("bvh", "npz"):
            judged("web", client.get(f"/api/motions/{motion_id}/download", params={"format": fmt}))
        job = client.post("/api/jobs", json={"motion_id": motion_id, "mask": "random:0.5", "seed": 1})
        judged("web", job, ["mask", "motion_id"])
        if job.status_code == 202:
            wait(client, job.json()["id"])
        client.delete(f"/api/motions/{motion_id}")


@cases(20)
@given(doc=big_skeleton_documents(max_size=4000))
def test_deep_and_wide_skeletons_upload_within_the_limits_and_are_a_413_past_them(client, doc):
    """Uploads of skeletons thousands deep or wide: within the server's limits (GET /api/info) a 201, past one a
    413 naming it; never a 5xx."""
    limits = client.get("/api/info").json()["limits"]
    past = [key for key, size in (("max_joints", doc["entries"]), ("max_depth", doc["depth"]),
                                  ("max_channels", doc["channels"])) if size > limits[key]]
    raw = doc["text"].encode()
    r = client.post("/api/motions", files={"file": (f"{doc['shape']}.bvh", raw, "application/octet-stream")})
    judged("web", r, ["file"])
    if len(raw) > limits["max_upload_bytes"]:
        assert r.status_code == 413 and "larger than the limit" in r.json()["detail"], r.text
    elif past:
        assert r.status_code == 413 and any(f"limits.{key} in GET /api/info" in r.json()["detail"]
                                            for key in past), r.text
    else:
        assert r.status_code == 201, r.text
        client.delete(f"/api/motions/{r.json()['id']}")


def test_a_motion_written_by_the_server_uploads_again(client, tmp_path):
    motion = tiny_motion(15)
    path = write_bvh(motion, tmp_path / "again.bvh")
    r = client.post("/api/motions", files={"file": ("again.bvh", path.read_bytes(), "text/plain")})
    assert r.status_code == 201, r.text
