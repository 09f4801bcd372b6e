"""Demo clips: the test splits of the datasets under the data root, listed for the editor's picker.

Only test-split files are offered (the split of `motionsynth.datasets.DATASETS` that training leaves out), so a
model is never shown off on clips it was trained on.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from motionsynth.datasets import DATASETS
from motionsynth.formats import bandai

#: CMU test files per action folder (walking_extra alone has a dozen; a picker needs a few).
CMU_FILES_PER_ACTION = 2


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
    cmu, bandai_data = DATASETS["cmu"], DATASETS["bandai"]
    if (root / cmu.folder / "test").is_dir():
        by_action: dict[str, list[Path]] = {}
        for f in cmu.files("test", root):
            by_action.setdefault(f.parent.name, []).append(f)
        for action, files in by_action.items():
            for f in sorted(files, key=_natural_key)[:CMU_FILES_PER_ACTION]:
                clips.append(DemoEntry(f.relative_to(root).as_posix(), f"CMU {action} / {f.stem}", cmu.folder, f,
                                       {"action": action}))
    if (root / bandai_data.folder / "data").is_dir():
        for f in bandai_data.files("test", root):
            clip = bandai.parse_name(f)
            clips.append(DemoEntry(f.relative_to(root).as_posix(),
                                   f"Bandai {clip.content} ({clip.style}) {clip.take:03d}", bandai_data.folder, f,
                                   {"action": clip.content, "style": clip.style}))
    return clips


def _natural_key(path: Path) -> tuple:
    return tuple(int(t) if t.isdigit() else t for t in re.split(r"(\d+)", path.stem))
