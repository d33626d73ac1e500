"""Every Python example of the README and of the user guide runs, and the results its
comments state hold."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

CLAIM = re.compile(r"#\s*(?P<claim>[\w.\[\]()]+\s*==\s*.+)$")
#: A line that is an expression the comment says is True: ``p.status.name == "X"  # True``.
TRUE_LINE = re.compile(r"^(?P<claim>[^#=]+==[^#]+?)\s*#\s*True\b")


#: The user guide's pages, in the order their examples build on each other.
GUIDE = ("getting-started", "planners", "grid", "maps", "dynamic", "simulator", "benchmarks",
         "playground", "cli", "reliability", "architecture")


def blocks(path: Path) -> list[str]:
    return re.findall(r"```python\n(.*?)```", path.read_text(), re.S)


def readme_blocks(repo: Path) -> list[str]:
    return blocks(repo / "README.md")


def test_the_guide_lists_every_page(repo: Path):
    pages = {p.stem for p in (repo / "docs" / "guide").glob("*.md")}
    assert pages == {*GUIDE, "performance"}


def test_readme_has_examples(repo: Path):
    assert len(readme_blocks(repo)) >= 3


def _run(named_blocks: list[tuple[str, str]]) -> int:
    namespace: dict[str, object] = {}
    claims = 0
    for name, block in named_blocks:
        exec(compile(block, name, "exec"), namespace)
        for line in block.splitlines():
            match = CLAIM.search(line) or TRUE_LINE.search(line)
            if match:
                assert eval(match["claim"], namespace), (name, match["claim"])
                claims += 1
    return claims


def test_every_readme_example_runs(repo: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch):
    # The examples read maps/ from the repository and write beside the working directory.
    (tmp_path / "maps").symlink_to(repo / "maps")
    monkeypatch.chdir(tmp_path)
    assert _run([("README.md", b) for b in readme_blocks(repo)]) >= 2


def test_every_guide_example_runs(repo: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch):
    (tmp_path / "maps").symlink_to(repo / "maps")
    monkeypatch.chdir(tmp_path)
    named = [(f"docs/guide/{page}.md", b) for page in GUIDE
             for b in blocks(repo / "docs" / "guide" / f"{page}.md")]
    assert len(named) >= 8
    assert _run(named) >= 7
