"""Only the editor's own page gets in: each attack a web page could make on a server on the animator's machine,
against the real app (TestClient for the headers, one real socket), and uploads that would cost unbounded work.

- DNS rebinding: a forged ``Host`` is refused before any route, the page included.
- Cross-site requests: a state-changing request from another origin is refused.
- No token: the API answers 401; with the token (header, or ``?token=`` for links) it answers as before.
- Unbounded work: a 5,000-deep or 100,000-joint skeleton is a 413 naming the limit, within a second.
"""

from __future__ import annotations

import http.client
import re
from urllib.parse import urlsplit

import pytest
from fastapi.testclient import TestClient

from helpers import api_client
from motionsynth.web import Limits, create_app
from motionsynth.web.security import Access

EVIL = "http://evil.example.com"
ROOT = ["HIERARCHY", "ROOT j0", "{", "OFFSET 0 0 0",
        "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"]


def bvh_text(parts: list[str], channels: int) -> bytes:
    rows = [" ".join(["0"] * channels)] * 2
    return ("\n".join(parts + ["MOTION", "Frames: 2", "Frame Time: 0.0333333"] + rows) + "\n").encode()


def chain(depth: int) -> bytes:
    parts = list(ROOT)
    for i in range(1, depth):
        parts += [f"JOINT j{i}", "{", "OFFSET 0 1 0", "CHANNELS 3 Zrotation Xrotation Yrotation"]
    return bvh_text(parts + ["End Site", "{", "OFFSET 0 1 0", "}"] + ["}"] * depth, 6 + 3 * (depth - 1))


def wide(joints: int, six: bool = False) -> bytes:
    """A root and ``joints - 1`` children with 3 channels each (6 with ``six``)."""
    channels = "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation" if six else \
        "CHANNELS 3 Zrotation Xrotation Yrotation"
    parts = list(ROOT)
    for i in range(1, joints):
        parts += [f"JOINT j{i}", "{", "OFFSET 0 1 0", channels, "}"]
    return bvh_text(parts + ["}"], 6 + (6 if six else 3) * (joints - 1))


def upload(client, name: str, data: bytes, **headers):
    return client.post("/api/motions", files={"file": (name, data, "application/octet-stream")}, headers=headers)


@pytest.fixture
def app(double, tmp_path):
    return create_app(double, data_root=tmp_path)


@pytest.fixture
def client(app):
    with api_client(app) as c:
        yield c


def detail(response, status: int, *words: str) -> str:
    assert response.status_code == status, (response.status_code, response.text)
    text = response.json()["detail"]
    for w in words:
        assert w in text, (w, text)
    return text


# ---------------------------------------------------------------------------------------------- DNS rebinding
@pytest.mark.parametrize("path", ["/api/motions", "/", "/static/app.js", "/docs", "/openapi.json"])
def test_a_forged_host_is_refused_everywhere(client, path):
    """A page on evil.example.com that re-points its name to 127.0.0.1 sends ``Host: evil.example.com``: refused
    before any route, even with the token (a rebinding page could not know it, but the check does not rely on that)."""
    r = client.get(path, headers={"Host": "evil.example.com"})
    detail(r, 403, "host:", "'evil.example.com'", "--allow-host evil.example.com")
    assert client.get(path, headers={"Host": "evil.example.com:8000"}).status_code == 403


@pytest.mark.parametrize("host", ["127.0.0.1:8000", "localhost:8000", "LOCALHOST", "[::1]:8000", "127.0.0.2"])
def test_loopback_names_are_answered(client, host):
    assert client.get("/api/motions", headers={"Host": host}).status_code == 200


def test_names_added_for_a_team_are_answered_and_others_not(double, tmp_path):
    app = create_app(double, data_root=tmp_path, access=Access.for_address("0.0.0.0", ["studio.example.com"]))
    with api_client(app) as c:
        assert c.get("/api/motions", headers={"Host": "studio.example.com:8000"}).status_code == 200
        assert c.get("/api/motions", headers={"Host": "other.example.com"}).status_code == 403


# ---------------------------------------------------------------------------------------------- cross-site requests
def test_a_cross_site_upload_is_refused_and_stores_nothing(client, app):
    """A multipart POST is a "simple" request any page may send without asking first: the Origin says whose it is."""
    r = upload(client, "walk.bvh", chain(3), Origin=EVIL)
    detail(r, 403, "origin:", EVIL)
    assert app.state.store.list() == []
    detail(upload(client, "walk.bvh", chain(3), Referer=EVIL + "/page.html"), 403, "origin:")  # no Origin
    assert upload(client, "walk.bvh", chain(3), Origin="null").status_code == 403  # a sandboxed frame


@pytest.mark.parametrize("method, path, body", [("POST", "/api/jobs", {"mask": "predict:5", "motion_id": "x"}),
                                                ("POST", "/api/masks", {"motion_id": "x", "spec": "predict:5"}),
                                                ("POST", "/api/demos/open", {"demo_id": "x"}),
                                                ("DELETE", "/api/motions/x", None), ("DELETE", "/api/jobs/x", None)])
def test_every_state_changing_request_from_another_origin_is_refused(client, method, path, body):
    r = client.request(method, path, json=body, headers={"Origin": EVIL})
    detail(r, 403, "origin:")
    # The same request from the page's own origin reaches the route (which then answers on its merits).
    assert client.request(method, path, json=body, headers={"Origin": "http://127.0.0.1"}).status_code == 404


def test_the_pages_own_origin_and_tools_without_one_may_upload(client):
    assert upload(client, "walk.bvh", chain(3), Origin="http://127.0.0.1").status_code == 201
    assert upload(client, "walk.bvh", chain(3)).status_code == 201  # curl sends no Origin; the token still counts


def test_reading_from_another_origin_is_left_to_the_browser_and_the_token(client):
    """A GET from another origin is not refused by the Origin check (the browser keeps the answer from the page),
    and gets nothing without the token."""
    assert client.get("/api/motions", headers={"Origin": EVIL}).status_code == 200
    bare = TestClient(client.app, base_url="http://127.0.0.1")
    detail(bare.get("/api/motions", headers={"Origin": EVIL}), 401, "token:")


# ---------------------------------------------------------------------------------------------- the token
@pytest.mark.parametrize("method, path", [("GET", "/api/info"), ("GET", "/api/motions"), ("GET", "/api/demos"),
                                          ("GET", "/api/jobs"), ("GET", "/api/motions/x/download"),
                                          ("POST", "/api/motions"), ("POST", "/api/jobs"),
                                          ("DELETE", "/api/motions/x")])
def test_the_api_without_the_token_is_a_401(app, method, path):
    with TestClient(app, base_url="http://127.0.0.1") as bare:
        r = bare.request(method, path)
        detail(r, 401, "token:", "motionsynth serve")
        assert r.headers["www-authenticate"] == "Bearer"
        wrong = bare.request(method, path, headers={"Authorization": "Bearer " + "x" * 32})
        detail(wrong, 401, "wrong access token")


def test_the_token_opens_the_api_by_header_or_by_query(app):
    token = app.state.access.token
    with TestClient(app, base_url="http://127.0.0.1") as bare:
        assert bare.get("/", headers={}).status_code == 200  # the page itself loads, to say what is missing
        assert bare.get("/api/info", headers={"Authorization": f"Bearer {token}"}).status_code == 200
        assert bare.get(f"/api/motions?token={token}").status_code == 200  # download links carry it so
        assert bare.get("/api/motions", headers={"Authorization": f"Basic {token}"}).status_code == 401


def test_each_app_makes_its_own_token_and_none_turns_it_off(double, tmp_path):
    a, b = create_app(double), create_app(double)
    assert a.state.access.token != b.state.access.token
    open_app = create_app(double, access=Access(token=None))
    with TestClient(open_app, base_url="http://localhost") as bare:
        assert bare.get("/api/motions").status_code == 200
        assert bare.get("/api/motions", headers={"Host": "evil.example.com"}).status_code == 403  # still checked
        assert upload(bare, "walk.bvh", chain(3), Origin=EVIL).status_code == 403


def test_through_a_real_socket_only_the_page_with_its_token_gets_in(app, live_server):
    """uvicorn on 127.0.0.1 and a free port, spoken to over TCP (http.client sends the bytes as written): the
    page's address with the token opens the API; a rebinding Host, a cross-site upload and a missing token
    are refused."""
    with live_server(app) as url:
        parts = urlsplit(url)
        token = app.state.access.token
        auth = {"Authorization": f"Bearer {token}"}

        def ask(method: str, path: str, headers: dict, body: bytes | None = None) -> tuple[int, bytes]:
            conn = http.client.HTTPConnection(parts.hostname, parts.port, timeout=10)
            try:
                conn.request(method, path, body=body, headers=headers)
                response = conn.getresponse()
                return response.status, response.read()
            finally:
                conn.close()

        status, page = ask("GET", f"/?token={token}", {})
        assert status == 200 and b"<html" in page.lower()
        assert ask("GET", "/api/info", auth)[0] == 200
        assert ask("GET", "/api/info", {})[0] == 401
        assert ask("GET", "/api/motions", {**auth, "Host": "evil.example.com"})[0] == 403
        boundary = "x0x0x0"
        body = (f"--{boundary}\r\nContent-Disposition: form-data; name=\"file\"; filename=\"w.bvh\"\r\n\r\n"
                ).encode() + chain(3) + f"\r\n--{boundary}--\r\n".encode()
        form = {"Content-Type": f"multipart/form-data; boundary={boundary}"}
        assert ask("POST", "/api/motions", {**auth, **form, "Origin": EVIL}, body)[0] == 403
        assert ask("POST", "/api/motions", {**auth, **form, "Origin": f"http://{parts.netloc}"}, body)[0] == 201
    assert not app.state.workdir.exists()  # the server stopped and cleaned up


# ---------------------------------------------------------------------------------------------- bounded cost
def test_the_skeleton_limits_are_stated_in_info(client):
    limits = client.get("/api/info").json()["limits"]
    assert (limits["max_joints"], limits["max_depth"], limits["max_channels"]) == (1024, 256, 6144)


@pytest.mark.parametrize("name, data, limit", [("deep.bvh", chain(5000), "max_depth"),
                                               ("wide.bvh", wide(100_000), "max_joints")])
def test_absurd_skeletons_are_refused_where_they_cross_the_limit(client, name, data, limit):
    """A 413 naming the limit, from the line where the upload crosses it: the server's work is bounded by its
    limits, not by the file (how long it takes: benchmarks/bench_limits.py)."""
    r = upload(client, name, data)
    detail(r, 413, f"file: {name}: line ", f"limits.{limit} in GET /api/info")
    stopped_at = int(re.search(r"line (\d+)", r.json()["detail"]).group(1))
    assert stopped_at < 0.1 * data.count(b"\n"), (stopped_at, data.count(b"\n"))


def test_skeletons_within_the_limits_are_read_and_the_limits_are_the_servers(double, tmp_path):
    app = create_app(double, data_root=tmp_path, limits=Limits(max_joints=30, max_depth=20, max_channels=100))
    with api_client(app) as c:
        assert c.get("/api/info").json()["limits"]["max_depth"] == 20
        assert upload(c, "ok.bvh", chain(19)).status_code == 201  # 19 joints and an End Site: 20 levels
        detail(upload(c, "deep.bvh", chain(20)), 413, "nests deeper than 20 levels", "at most 20")
        assert upload(c, "ok.bvh", wide(30)).status_code == 201  # 93 channels
        detail(upload(c, "wide.bvh", wide(31)), 413, "over 30 joints", "limits.max_joints")
        detail(upload(c, "many.bvh", wide(20, six=True)), 413, "over 100 channels", "limits.max_channels")
