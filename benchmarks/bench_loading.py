"""Time reading the whole of each shared dataset into canonical motions (files, frames, bytes, seconds).

    python benchmarks/bench_loading.py [--data-root DIR] [--repeats 2]

Writes benchmarks/results/loading.json. The best of ``--repeats`` runs is reported (the first may be slowed by a
cold file cache).
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

from motionsynth import hardware
from motionsynth.formats import load_directory
from motionsynth.paths import dataset_dir

DATASETS = {"cmu_mocap": "CMU-Mocap exp-map (120 Hz)", "bandai_namco_2": "Bandai-Namco-2 BVH (30 fps)"}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data-root", default=None)
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--out", default=str(Path(__file__).parent / "results" / "loading.json"))
    args = ap.parse_args()
    print(hardware.describe(), flush=True)
    rows = []
    for name, desc in DATASETS.items():
        folder = dataset_dir(name, args.data_root)
        best = None
        for _ in range(args.repeats):
            t0 = time.perf_counter()
            report = load_directory(folder, progress=False)
            dt = time.perf_counter() - t0
            best = dt if best is None else min(best, dt)
        files = [Path(m.source) for m in report.motions]
        rows.append({
            "dataset": name, "description": desc, "files": len(files),
            "frames": sum(m.num_frames for m in report.motions),
            "mib": round(sum(f.stat().st_size for f in files) / 2**20, 1),
            "seconds": round(best, 2), "skipped_non_motion_files": len(report.skipped),
        })
    result = {"cpu": hardware.facts(), "machine": f"{platform.machine()}, {__import__('os').cpu_count()} cores, {platform.python_version()}",
              "datasets": rows}
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(result, indent=1))
    print("| dataset | files | frames | MiB | seconds (best of %d) |" % args.repeats)
    print("|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['dataset']} | {r['files']} | {r['frames']:,} | {r['mib']} | {r['seconds']} |")


if __name__ == "__main__":
    main()
