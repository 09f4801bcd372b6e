"""``benchmarks/bench_backbones.py`` (the bake-off table): it rebuilds a checkpoint's training settings, reads its
validation, and times training and synthesis of every checkpoint given."""

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))

import bench_backbones  # noqa: E402

from motionsynth.synthesize import SHIPPED  # noqa: E402


@pytest.mark.parametrize("name", sorted(SHIPPED))
def test_settings_of_a_record_rebuild_its_config(name: str):
    from motionsynth.checkpoint import load_record
    from motionsynth.config import DATA_FIELDS, Config, differences, preset, set_option

    record = load_record(SHIPPED[name])
    preset_name, sets = bench_backbones.settings_of(record)
    assert sets  # the shipped models depart from their preset (velocity damping, mirroring, ...)
    cfg = preset(preset_name)
    for assignment in sets:
        set_option(cfg, assignment)
    assert differences(cfg, Config.from_dict(record["config"]), ignore=DATA_FIELDS + ("steps",)) == []


@pytest.mark.slow
def test_the_table_has_a_row_per_checkpoint_with_every_column(tmp_path: Path, data_root: Path):
    out = tmp_path / "backbones.json"
    assert bench_backbones.main(["cmu", "--data-root", str(data_root), "--rounds", "1", "--steps", "1",
                                 "--repeats", "1", "--out", str(out)]) == 0
    rows = json.loads(out.read_text())["rows"]
    assert len(rows) == 1 and rows[0]["backbone"] == "conv" and rows[0]["parameters"] > 0
    assert set(rows[0]["validation_mm"]) == {"predict 10->25", "inbetween gap 30", "keyframes every 8",
                                             "left_arm missing", "random 50%"}
    assert rows[0]["train"] > 0 and 0 < rows[0]["k1"] < rows[0]["k50"]
