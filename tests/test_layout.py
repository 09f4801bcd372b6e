"""The package's layout follows the data's path: a module imports only modules that come before it in `PATH`
(lazy imports inside functions included), so nothing calls back up the path. And the documents hold together: the
README starts with its two commands and stays short, every link between README.md, CHANGELOG.md and docs/*.md
leads to a file (and heading) that exists, and every section of docs/design.md that the code cites is there."""

import ast
import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
PACKAGE = REPO / "src" / "motionsynth"
#: The data's path, first to last; a module may import from its own entry and the entries before it.
PATH = ("errors", "paths", "hardware", "geometry", "skeleton", "motion", "bones", "formats", "rig", "representation", "baselines",
        "datasets", "masks", "config", "layers", "transformer", "model", "losses", "checkpoint", "train", "synthesize", "metrics", "evaluation", "render",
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


DOCUMENTS = ("README.md", "CHANGELOG.md", "docs/*.md")


def _documents() -> list[Path]:
    return sorted({p for pattern in DOCUMENTS for p in REPO.glob(pattern)})


def _anchor(heading: str) -> str:
    """GitHub's anchor of a Markdown heading: lower case, punctuation dropped, spaces to hyphens."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def _anchors(path: Path) -> set[str]:
    text = re.sub(r"```.*?```", "", path.read_text(encoding="utf-8"), flags=re.S)
    return {_anchor(m) for m in re.findall(r"^#+ (.+)$", text, flags=re.M)}


def test_readme_starts_with_its_two_commands_and_stays_short():
    lines = (REPO / "README.md").read_text(encoding="utf-8").splitlines()
    assert lines[2] == "```bash" and lines[3].startswith("make demo ") and lines[4].startswith("make test "), lines[:6]
    assert len(lines) <= 300, f"README.md has {len(lines)} lines: move detail to docs/"


def test_every_document_link_resolves():
    broken = []
    for doc in _documents():
        text = re.sub(r"```.*?```", "", doc.read_text(encoding="utf-8"), flags=re.S)
        for target in re.findall(r"\]\(([^)\s]+)\)", text):
            if re.match(r"[a-z]+:", target):  # http:, https:, mailto:
                continue
            file, _, anchor = target.partition("#")
            path = (doc.parent / file).resolve() if file else doc
            if not path.exists():
                broken.append(f"{doc.relative_to(REPO)}: {target} (no such file)")
            elif anchor and path.suffix == ".md" and anchor not in _anchors(path):
                broken.append(f"{doc.relative_to(REPO)}: {target} (no such heading)")
    assert not broken, "links that lead nowhere:\n" + "\n".join(broken)


def test_the_readme_links_every_topic_document():
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    unlinked = [p.name for p in sorted((REPO / "docs").glob("*.md")) if f"](docs/{p.name})" not in readme]
    assert not unlinked, f"docs/ files the README does not link: {unlinked}"


def test_design_document_has_every_section_the_code_cites():
    headings = _anchors(REPO / "docs" / "design.md")
    outside = "DESIGN" + ".md"  # the brief outside the repository, spelt so that grep does not find it here
    missing, stale = [], []
    for folder in ("src", "tests", "benchmarks", "scripts"):
        for path in sorted((REPO / folder).rglob("*.py")):
            text = path.read_text(encoding="utf-8")
            stale += [str(path.relative_to(REPO))] * text.count(outside)
            for section in re.findall(r'docs/design\.md,? \(?"([^"]+)"', text):
                if _anchor(section) not in headings:
                    missing.append(f"{path.relative_to(REPO)}: {section!r}")
    assert not stale, f"{outside} cited instead of docs/design.md: {stale}"
    assert not missing, f"sections of docs/design.md cited but absent: {missing}"
