"""Where data and caches live: one convention for the CLI, the API, the tests and the Makefile."""

from __future__ import annotations

import os
from pathlib import Path

from motionsynth.errors import DataRootError

DATA_ENV = "MOTIONSYNTH_DATA"
CACHE_ENV = "MOTIONSYNTH_CACHE"



def data_root(explicit: str | os.PathLike | None = None) -> Path:
    """The folder holding one folder per dataset (``cmu_mocap/``, ``bandai_namco_2/``, ``h36m/``, ...).

    ``explicit`` (the ``--data-root`` argument) wins over the ``MOTIONSYNTH_DATA`` environment variable.
    """
    value = explicit if explicit not in (None, "") else os.environ.get(DATA_ENV)
    if not value:
        raise DataRootError(
            f"no data root: pass --data-root DIR or set {DATA_ENV}=DIR, where DIR holds cmu_mocap/, "
            "bandai_namco_2/, h36m/, ... (in a checkout with ../shared beside it: ../shared/data)"
        )
    root = Path(value).expanduser()
    if not root.is_dir():
        raise DataRootError(f"data root {root} is not a directory (from {'--data-root' if explicit else DATA_ENV})")
    return root


def dataset_dir(name: str, explicit_root: str | os.PathLike | None = None) -> Path:
    """``<data root>/<name>``, with an error that lists what the root does hold."""
    root = data_root(explicit_root)
    path = root / name
    if not path.is_dir():
        have = sorted(p.name for p in root.iterdir() if p.is_dir())
        raise DataRootError(f"data root {root} has no {name}/ folder (it holds: {', '.join(have) or 'nothing'})")
    return path


def cache_dir() -> Path:
    """A writable cache folder (``MOTIONSYNTH_CACHE``, else ``~/.cache/motionsynth``); never inside the data."""
    path = Path(os.environ.get(CACHE_ENV) or Path.home() / ".cache" / "motionsynth").expanduser()
    path.mkdir(parents=True, exist_ok=True)
    return path
