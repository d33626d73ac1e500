"""The planners' parameters as the compiled module declares them, for runs, sweeps and the CLI.

Each parameter struct of :mod:`hapf_cpp` (FieldParams, ApfParams, AStarParams) carries a
``_parameters`` table made from its one C++ declaration: name, Python type, default,
doc, valid range and choices. Nothing here restates a parameter; it reads that table.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, TypeVar

import hapf_cpp

#: The parameter structs whose values a run takes by name.
PARAM_CLASSES: tuple[type, ...] = (hapf_cpp.FieldParams, hapf_cpp.ApfParams, hapf_cpp.AStarParams,
                                   hapf_cpp.NavfnParams)

P = TypeVar("P")


@dataclass(frozen=True)
class ParamSpec:
    """One declared parameter."""

    name: str
    kind: str  # "float", "int", "bool" or "str"
    default: Any
    doc: str
    rule: str
    choices: tuple[Any, ...]
    owner: str  # the struct that declares it


def specs(cls: type) -> list[ParamSpec]:
    """The declared parameters of ``cls`` (a hapf_cpp parameter struct), in order."""
    return [ParamSpec(*row, owner=cls.__name__) for row in cls._parameters]  # type: ignore[attr-defined]


def names(cls: type) -> tuple[str, ...]:
    """The names of the declared parameters of ``cls``."""
    return tuple(s.name for s in specs(cls))


def all_specs() -> list[ParamSpec]:
    """Every parameter of every struct, each name once (the first struct that declares it)."""
    seen: dict[str, ParamSpec] = {}
    for cls in PARAM_CLASSES:
        for spec in specs(cls):
            seen.setdefault(spec.name, spec)
    return list(seen.values())


def build(cls: type[P], values: Mapping[str, Any], base: P | None = None) -> P:
    """``base`` (default: ``cls()``) with the values of ``values`` that ``cls`` declares.

    A bad value raises the struct's own TypeError or ValueError, naming the parameter.
    """
    out = base if base is not None else cls()
    for name in names(cls):
        if name in values:
            setattr(out, name, values[name])
    return out
