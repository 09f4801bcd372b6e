"""Every file of the shared CMU-Mocap and Bandai-Namco sets, read once: counts, frame rates, labels, rigid
bones, Y up, and walking speeds that only come out right with the right units and frame rates."""

import numpy as np
import pytest

from motionsynth.formats import load_directory

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def cmu(data_root):
    return load_directory(data_root / "cmu_mocap", progress=False)


@pytest.fixture(scope="module")
def bandai(data_root):
    return load_directory(data_root / "bandai_namco_2", progress=False)


def walking_speed(motion) -> float:
    """Horizontal distance the root covers from first to last frame, per second (m/s)."""
    ground = motion.root_trajectory[:, [0, 2]]
    return float(np.linalg.norm(ground[-1] - ground[0]) / motion.duration)


def head_above_feet(motion, head: str, feet: tuple[str, str]) -> float:
    sk = motion.skeleton
    h = motion.positions[:, sk.index(head), 1]
    f = motion.positions[:, [sk.index(n) for n in feet], 1].max(axis=1)
    return float((h - f).mean())


def test_every_cmu_file_reads(cmu):
    # 96 files are present (PROVENANCE.txt); the folder's notes and skeleton.json are reported, not dropped
    assert len(cmu.motions) == 96 and cmu.num_frames == 67870
    assert sorted(p.name for p, _ in cmu.skipped) == ["MISSING_FILES.txt", "PROVENANCE.txt", "skeleton.json"]
    assert {m.fps for m in cmu.motions} == {120.0}
    assert {m.labels["action"] for m in cmu.motions} == {"basketball", "basketball_signal", "directing_traffic",
                                                           "jumping", "running", "soccer", "walking",
                                                           "walking_extra", "washwindow"}


def test_cmu_bones_are_rigid_and_y_is_up(cmu):
    for m in cmu.motions:
        assert m.bone_length_drift() < 1e-5, m.source
        assert head_above_feet(m, "head_site", ("lfoot", "rfoot")) > 0.5, m.source


def test_cmu_walking_speed_is_a_walk_at_120_hz(cmu):
    walking = [m for m in cmu.motions if m.labels["action"] == "walking"]
    assert len(walking) == 6
    for m in walking:
        assert 0.8 < walking_speed(m) < 2.0, m.source
    # walking_extra also holds slow walks and walks in circles; its typical clip is still a walk
    extra = [walking_speed(m) for m in cmu.motions if m.labels["action"] == "walking_extra"]
    assert 0.8 < np.median(extra) < 2.0


def test_every_bandai_file_reads_with_labels(bandai):
    assert len(bandai.motions) == 560
    assert sorted(p.name for p, _ in bandai.skipped) == ["LICENSE", "PROVENANCE.txt", "README.md",
                                                         "content_label.txt", "style_label.txt"]
    assert {m.fps for m in bandai.motions} == {30.0}
    assert {m.skeleton.name for m in bandai.motions} == {"bandai21"}
    pairs = {(m.labels["action"], m.labels["style"]) for m in bandai.motions}
    assert len(pairs) == 70  # 10 contents x 7 styles, 8 clips each
    for m in bandai.motions:  # the JSON labels agree with the file name
        assert m.source.endswith(f"dataset-2_{m.labels['action']}_{m.labels['style']}_"
                                 f"{m.source[-7:-4]}.bvh"), m.source


def test_bandai_bones_are_rigid_and_y_is_up(bandai):
    for m in bandai.motions:
        assert m.bone_length_drift() < 1e-5, m.source
        assert head_above_feet(m, "Head", ("Toes_L", "Toes_R")) > 0.5, m.source  # runs lean forward


def test_bandai_walk_speed_is_a_walk_at_30_fps(bandai):
    walks = [m for m in bandai.motions if m.labels["action"] == "walk"]
    assert len(walks) == 56
    for m in walks:
        speed = walking_speed(m)
        # measured: elderly 0.64-0.77 m/s, every other style 0.93-1.46 m/s
        low = 0.5 if m.labels["style"] == "elderly" else 0.8
        assert low < speed < 2.0, (m.source, speed)
