import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def data_root() -> Path:
    """The shared data folder (MOTIONSYNTH_DATA, else ../shared/data beside the checkout)."""
    root = Path(os.environ.get("MOTIONSYNTH_DATA") or REPO.parent / "shared" / "data").resolve()  # symlinked from tmp
    if not root.is_dir():
        pytest.skip(f"shared data not found at {root}")
    return root
