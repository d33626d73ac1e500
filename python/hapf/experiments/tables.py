"""Result tables: rows written as CSV, JSON and Markdown, each file atomically."""

from __future__ import annotations

import csv
import io
import json
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from hapf.experiments.runs import COLUMNS
from hapf.io.files import atomic_write


def write_rows(
    rows: Sequence[dict[str, Any]],
    stem: str | os.PathLike[str],
    columns: Sequence[str] = COLUMNS,
) -> list[Path]:
    """Write rows as ``<stem>.csv`` (the ``columns``, default a run row's) and ``<stem>.json``
    (whole), atomically; return both paths."""
    stem = Path(stem)
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=list(columns), lineterminator="\n")
    writer.writeheader()
    for r in rows:
        writer.writerow({k: json.dumps(v) if isinstance(v, (list, dict)) else v
                         for k, v in r.items() if k in columns})
    csv_path, json_path = stem.with_suffix(".csv"), stem.with_suffix(".json")
    atomic_write(csv_path, lambda f: f.write(buffer.getvalue().encode()))
    text = json.dumps(list(rows), indent=1)
    atomic_write(json_path, lambda f: f.write(text.encode()))
    return [csv_path, json_path]


def format_cell(value: Any) -> str:
    """A table cell: '-' for an absent value, two decimals for a float."""
    if value is None:
        return "-"
    return f"{value:.2f}" if isinstance(value, float) else str(value)


def markdown_table(rows: Sequence[dict[str, Any]], columns: Sequence[tuple[str, str]]) -> list[str]:
    """The lines of a Markdown table of ``rows``; ``columns`` are (heading, row key) pairs."""
    lines = ["| " + " | ".join(head for head, _ in columns) + " |", "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(format_cell(r[key]) for _, key in columns) + " |" for r in rows]
    return lines


def write_text(text: str, path: str | os.PathLike[str]) -> Path:
    """Write ``text`` to ``path`` atomically; return the path."""
    path = Path(path)
    atomic_write(path, lambda f: f.write(text.encode()))
    return path
