"""Helpers shared by test modules of several folders (importable as ``helpers``: pyproject's pytest pythonpath)."""

from __future__ import annotations

import shutil
import time

import pytest


def api_client(app, **kwargs):
    """A TestClient that reaches the web app the way its own page does: by a loopback name (the app refuses other
    Host names) and with the app's access token."""
    from fastapi.testclient import TestClient

    token = app.state.access.token
    headers = {"Authorization": f"Bearer {token}"} if token else {}
    return TestClient(app, base_url="http://127.0.0.1", headers=headers, **kwargs)


def wait_for_job(client, job_id: str, timeout: float = 20.0) -> dict:
    """Poll the web API's ``/api/jobs/ID`` until the job is done, failed or cancelled; its last status."""
    deadline = time.monotonic() + timeout
    status: dict = {}
    while time.monotonic() < deadline:
        status = client.get(f"/api/jobs/{job_id}").json()
        if status["state"] in ("done", "failed", "cancelled"):
            return status
        time.sleep(0.02)
    raise AssertionError(f"job {job_id} did not finish within {timeout} s: {status}")


def blender_or_skip(what: str) -> str:
    """The ``blender`` executable, else skip the test, naming ``what`` did not run and how CI installs Blender."""
    exe = shutil.which("blender")
    if exe is None:
        pytest.skip(f"BLENDER IS NOT INSTALLED: {what} did not run "
                    "(`apt-get install -y --no-install-recommends blender`, as .ci/run does)")
    return exe
