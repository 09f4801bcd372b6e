"""The conventions of the Bandai-Namco-Research-Motiondataset files: joint list, file names and label files.

Files are named ``dataset-2_{content}_{style}_{id}.bvh`` (``id`` is the take, 001-008 per content and style); a
JSON beside each (``{"content": i, "style": k}``) indexes the label lists ``../cfg/content_label.txt`` and
``style_label.txt``. The split into training and test clips is the dataset description's (`motionsynth.datasets`).
"""

from __future__ import annotations

import functools
import re
from pathlib import Path
from typing import NamedTuple

from motionsynth.formats.expmap import FormatError
from motionsynth.formats.records import loads_record

#: The joints of its BVH files (without the static ``joint_Root``), and the name the reader gives that skeleton.
JOINTS = ("Hips", "Spine", "Chest", "Neck", "Head", "Shoulder_L", "UpperArm_L", "LowerArm_L", "Hand_L",
          "Shoulder_R", "UpperArm_R", "LowerArm_R", "Hand_R", "UpperLeg_L", "LowerLeg_L", "Foot_L", "Toes_L",
          "UpperLeg_R", "LowerLeg_R", "Foot_R", "Toes_R")
SKELETON_NAME = "bandai21"

_NAME = re.compile(r"^dataset-\d+_(?P<content>.+)_(?P<style>[^_]+)_(?P<id>\d+)$")


class ClipName(NamedTuple):
    content: str
    style: str
    take: int


def parse_name(path: str | Path) -> ClipName | None:
    """``dataset-2_walk_elderly_007.bvh`` -> ``ClipName("walk", "elderly", 7)``; None for other names."""
    m = _NAME.match(Path(path).stem)
    return ClipName(m["content"], m["style"], int(m["id"])) if m else None


def labels(path: str | Path) -> dict[str, str]:
    """``{"action", "style"}`` of a clip from its JSON and ``../cfg`` label lists, else from its file name;
    ``{}`` for other files.

    Raises:
        FormatError: the JSON beside the file is unreadable, nested deeper than a label file can be
            (`motionsynth.formats.records.MAX_JSON_DEPTH`), or indexes outside the label lists.
    """
    path = Path(path)
    side = path.with_suffix(".json")
    cfg = path.parent.parent / "cfg"
    if side.is_file() and (cfg / "content_label.txt").is_file() and (cfg / "style_label.txt").is_file():
        record = loads_record(side.read_text(encoding="utf-8"), side, "Bandai-Namco label file")
        try:
            content, style = int(record["content"]), int(record["style"])
        except (ValueError, KeyError, TypeError) as e:
            raise FormatError(f"{side}: expected {{\"content\": i, \"style\": k}} ({e})") from None
        contents, styles = _label_list(cfg / "content_label.txt"), _label_list(cfg / "style_label.txt")
        if not (0 <= content < len(contents) and 0 <= style < len(styles)):
            raise FormatError(f"{side}: content {content} / style {style} outside the {len(contents)} / "
                              f"{len(styles)} labels of {cfg}")
        return {"action": contents[content], "style": styles[style]}
    name = parse_name(path)
    return {"action": name.content, "style": name.style} if name else {}


@functools.lru_cache(maxsize=16)
def _label_list(path: Path) -> tuple[str, ...]:
    """Label names of a cfg file, ``dataset-2_walk`` -> ``walk``."""
    lines = [line.strip() for line in path.read_text(encoding="utf-8").splitlines() if line.strip()]
    return tuple(re.sub(r"^dataset-\d+_", "", line) for line in lines)
