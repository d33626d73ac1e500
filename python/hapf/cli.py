"""The ``hapf`` command line."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line and exit 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message}\n")


def _reproduce(args: argparse.Namespace) -> int:
    from hapf.plotting import paper_field_figures

    for path in paper_field_figures(args.out, number=1):
        print(path)
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The parser for ``hapf`` and its subcommands."""
    parser = _Parser(
        prog="hapf",
        description="Path planning on occupancy grids with artificial potential fields.",
    )
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    reproduce = sub.add_parser(
        "reproduce",
        help="regenerate the paper's figures",
        description="Write the paper's field figures of map 1 (Figs. 1-3) as PNG.",
        epilog="example: hapf reproduce --out results",
    )
    reproduce.add_argument("--out", type=Path, default=Path("results"), help="output folder")
    reproduce.set_defaults(run=_reproduce)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; a user error prints one line and returns 2."""
    args = build_parser().parse_args(argv)
    try:
        return int(args.run(args))
    except (ValueError, IndexError, TypeError, OSError) as error:
        print(f"hapf {args.command}: error: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
