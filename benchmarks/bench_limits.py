"""How long absurd skeletons take to be refused: a 5,000-deep chain and a 100,000-joint BVH, read by the library
(`formats.bvh.read_bvh` with its default limits) and uploaded to the editor's server (its own, lower limits, as
``GET /api/info`` states them), each the median of ``--repeats`` tries.

    .venv/bin/python benchmarks/bench_limits.py

The tests check that each is refused at the line where it crosses its limit (tests/formats/test_size_limits.py,
tests/web/test_security.py); this measures the seconds that costs on the machine at hand.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

from fastapi.testclient import TestClient

from motionsynth import hardware
from motionsynth.errors import SizeLimitError
from motionsynth.formats.bvh import read_bvh
from motionsynth.web.app import create_app

HEADER = ["HIERARCHY", "ROOT j0", "{", "OFFSET 0 0 0", "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
          "Yrotation"]


def skeleton_file(kind: str, joints: int) -> str:
    """A BVH whose ``joints`` joints form one chain (``deep``) or hang off the root (``wide``), two zero frames."""
    parts = list(HEADER)
    for i in range(1, joints):
        parts += [f"JOINT j{i}", "{", "OFFSET 0 1 0", "CHANNELS 3 Zrotation Xrotation Yrotation"]
        if kind == "wide":
            parts.append("}")
    parts += ["}"] * (joints if kind == "deep" else 1)
    frame = " ".join(["0"] * (6 + 3 * (joints - 1)))
    return "\n".join(parts + ["MOTION", "Frames: 2", "Frame Time: 0.0333333", frame, frame]) + "\n"


def seconds(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--repeats", type=int, default=3)
    args = p.parse_args(argv)
    print(hardware.describe(), flush=True)
    app = create_app(None)
    client = TestClient(app, base_url="http://127.0.0.1",
                        headers={"Authorization": f"Bearer {app.state.access.token}"})
    print("| file | size | library: refused in | naming | server: refused in | status, naming |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for kind, joints in (("deep", 5000), ("wide", 100_000)):
            text = skeleton_file(kind, joints)
            path = Path(tmp) / f"{kind}.bvh"
            path.write_text(text)
            caught: list[SizeLimitError] = []

            def read() -> None:
                try:
                    read_bvh(path)
                except SizeLimitError as e:
                    caught.append(e)

            library = seconds(read, args.repeats)
            answers = []
            server = seconds(lambda: answers.append(client.post(
                "/api/motions", files={"file": (path.name, text.encode(), "application/octet-stream")})),
                args.repeats)
            said = answers[-1].json().get("detail", "")
            limit = said.split("limits.")[1].split()[0] if "limits." in said else "?"
            print(f"| {kind}, {joints:,} joints | {len(text) / 1e6:.1f} MB | {library:.3f} s | "
                  f"{caught[-1].limit if caught else 'not refused'} | {server:.3f} s | {answers[-1].status_code}, "
                  f"{limit} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
