"""Zip the Blender add-on (blender/motionsynth_blender) for Blender's Edit > Preferences > Add-ons > Install.

    python scripts/build_blender_addon.py            # -> dist/motionsynth_blender.zip
    python scripts/build_blender_addon.py --out DIR

The zip holds the folder ``motionsynth_blender/`` at its top, as Blender's installer expects; caches are left out.
"""

from __future__ import annotations

import argparse
import zipfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
ADDON = REPO / "blender" / "motionsynth_blender"


def build(out_dir: Path) -> Path:
    """Write ``out_dir/motionsynth_blender.zip``; returns its path."""
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / "motionsynth_blender.zip"
    files = sorted(p for p in ADDON.rglob("*.py") if "__pycache__" not in p.parts)
    if not (ADDON / "__init__.py") in files:
        raise FileNotFoundError(f"{ADDON}/__init__.py is missing: not an add-on folder")
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for f in files:
            z.write(f, f.relative_to(ADDON.parent).as_posix())
    return path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=REPO / "dist", help="folder for the zip (default: dist/)")
    print(build(parser.parse_args().out))


if __name__ == "__main__":
    main()
