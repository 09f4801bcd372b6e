"""The package's layout follows the data's path: a module imports only modules that come before it in `PATH`
(lazy imports inside functions included), so nothing calls back up the path."""

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "motionsynth"
#: The data's path, first to last; a module may import from its own entry and the entries before it.
PATH = ("errors", "paths", "skeleton", "motion", "formats", "rig", "representation", "baselines", "datasets", "masks",
        "config", "model", "losses", "checkpoint", "train", "synthesize", "metrics", "evaluation", "render",
        "demo", "web", "cli", "__init__", "__main__")


def _entry(module: str) -> str:
    """``motionsynth.formats.bvh`` -> ``formats``."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "__init__"


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module == "motionsynth":  # from motionsynth import losses
            found.update(f"motionsynth.{a.name}" for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("motionsynth."):
            found.add(node.module)
        elif isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.startswith("motionsynth"))
    return found


def test_every_module_has_a_place_on_the_path():
    entries = {p.stem if p.parent == PACKAGE else p.relative_to(PACKAGE).parts[0] for p in PACKAGE.rglob("*.py")}
    assert entries <= set(PATH), f"modules not on the path: {sorted(entries - set(PATH))}"


def test_nothing_imports_from_further_down_the_path():
    rank = {name: i for i, name in enumerate(PATH)}
    upward = []
    for path in sorted(PACKAGE.rglob("*.py")):
        here = path.stem if path.parent == PACKAGE else path.relative_to(PACKAGE).parts[0]
        for module in _imports(path):
            there = _entry(module)
            if there in rank and rank[there] > rank[here]:
                upward.append(f"{path.relative_to(PACKAGE)} imports {module}")
    assert not upward, "imports that call back up the path:\n" + "\n".join(upward)
