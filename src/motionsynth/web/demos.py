"""Demo clips: the test splits of the datasets under the data root, listed for the editor's picker.

Only test-split files are offered (CMU-Mocap ``test/``, Bandai-Namco ids 007-008, the split the project's
training leaves out), so a model is never shown off on clips it was trained on.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

#: CMU test files per action folder (walking_extra alone has a dozen; a picker needs a few).
CMU_FILES_PER_ACTION = 2
#: Bandai-Namco clip ids the suggested split holds out for testing (see its PROVENANCE.txt).
BANDAI_TEST_IDS = ("007", "008")

_BANDAI_NAME = re.compile(r"^dataset-2_(?P<content>[a-z-]+)_(?P<style>[a-z]+)_(?P<id>\d{3})\.bvh$")


@dataclass(frozen=True)
class DemoEntry:
    id: str  # the path relative to the data root; only ever looked up, never joined from client input
    name: str
    dataset: str
    path: Path
    labels: dict[str, str] = field(default_factory=dict)


def find_demo_clips(root: Path | None) -> list[DemoEntry]:
    """The demo clips under ``root`` (empty when there is no root or it holds none of the datasets)."""
    if root is None or not root.is_dir():
        return []
    clips: list[DemoEntry] = []
    cmu_test = root / "cmu_mocap" / "test"
    if cmu_test.is_dir():
        for action_dir in sorted(p for p in cmu_test.iterdir() if p.is_dir()):
            files = sorted(action_dir.glob("*.txt"), key=_natural_key)[:CMU_FILES_PER_ACTION]
            for f in files:
                clips.append(DemoEntry(f.relative_to(root).as_posix(), f"CMU {action_dir.name} / {f.stem}",
                                       "cmu_mocap", f, {"action": action_dir.name}))
    bandai = root / "bandai_namco_2" / "data"
    if bandai.is_dir():
        for f in sorted(bandai.glob("dataset-2_*.bvh")):
            m = _BANDAI_NAME.match(f.name)
            if m and m["id"] in BANDAI_TEST_IDS:
                clips.append(DemoEntry(f.relative_to(root).as_posix(),
                                       f"Bandai {m['content']} ({m['style']}) {m['id']}", "bandai_namco_2", f,
                                       {"action": m["content"], "style": m["style"]}))
    return clips


def _natural_key(path: Path) -> tuple:
    return tuple(int(t) if t.isdigit() else t for t in re.split(r"(\d+)", path.stem))
