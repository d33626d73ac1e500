"""Every Python example of the README runs, and the results its comments state hold."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

CLAIM = re.compile(r"#\s*(?P<claim>[\w.\[\]()]+\s*==\s*.+)$")


def readme_blocks(repo: Path) -> list[str]:
    return re.findall(r"```python\n(.*?)```", (repo / "README.md").read_text(), re.S)


def test_readme_has_examples(repo: Path):
    assert len(readme_blocks(repo)) >= 3


def test_every_readme_example_runs(repo: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch):
    # The examples read maps/ from the repository and write beside the working directory.
    (tmp_path / "maps").symlink_to(repo / "maps")
    monkeypatch.chdir(tmp_path)
    namespace: dict[str, object] = {}
    claims = 0
    for block in readme_blocks(repo):
        exec(compile(block, "README.md", "exec"), namespace)
        for line in block.splitlines():
            match = CLAIM.search(line)
            if match:
                assert eval(match["claim"], namespace), match["claim"]
                claims += 1
    assert claims >= 2
