"""Parameters declared once in C++: init, properties, repr, equality and pickling all follow."""

from __future__ import annotations

import copy
import itertools
import math
import pickle

import pytest

import hapf

PARAM_CLASSES = [hapf.FieldParams, hapf.ApfParams, hapf.AStarParams, hapf.NavfnParams]


def other_value(spec: tuple) -> object:
    """A valid value of a parameter that differs from its default."""
    name, kind, default, _doc, _rule, choices = spec
    if choices:
        return next(c for c in choices if c != default)
    if kind == "bool":
        return not default
    if kind == "int":
        return default + 7
    if name == "heuristic_weight":
        return default + 0.75
    return default + 0.375 if default else 0.625


@pytest.mark.parametrize("cls", PARAM_CLASSES, ids=lambda c: c.__name__)
def test_declaration_table_matches_the_defaults(cls):
    p = cls()
    assert [s[0] for s in cls._parameters]
    for name, kind, default, doc, rule, _choices in cls._parameters:
        assert getattr(p, name) == default
        assert type(default).__name__ == kind
        assert doc and rule
        assert getattr(cls, name).__doc__ == doc  # the property's doc is the declaration's


@pytest.mark.parametrize("cls", PARAM_CLASSES, ids=lambda c: c.__name__)
def test_repr_eval_round_trip_equality_and_pickle(cls):
    default = cls()
    changed = cls(**{s[0]: other_value(s) for s in cls._parameters})
    for p in (default, changed):
        again = eval(repr(p), {cls.__name__: cls})
        assert again == p and not (again != p)
        assert pickle.loads(pickle.dumps(p)) == p
        assert copy.deepcopy(p) == p
    assert default != changed
    assert (default == "not params") is False
    infinite = hapf.FieldParams(influence_distance=math.inf)
    assert eval(repr(infinite), {"FieldParams": hapf.FieldParams}) == infinite


@pytest.mark.parametrize("cls", PARAM_CLASSES, ids=lambda c: c.__name__)
def test_keyword_only_and_named_errors(cls):
    first = cls._parameters[0]
    with pytest.raises(TypeError):
        cls(other_value(first))
    with pytest.raises(TypeError, match="unexpected keyword argument 'no_such_parameter'"):
        cls(no_such_parameter=1)
    for name, kind, *_ in cls._parameters:
        if kind in ("float", "int"):
            with pytest.raises(TypeError, match=name):
                cls(**{name: "1"})


@pytest.mark.parametrize("cls", PARAM_CLASSES, ids=lambda c: c.__name__)
def test_two_fields_cannot_be_swapped(cls):
    """Every pair of same-typed fields keeps its own value, given in either order."""
    specs = cls._parameters
    for a, b in itertools.combinations(specs, 2):
        if a[1] != b[1]:
            continue
        va, vb = other_value(a), other_value(b)
        for kwargs in ({a[0]: va, b[0]: vb}, {b[0]: vb, a[0]: va}):
            p = cls(**kwargs)
            assert getattr(p, a[0]) == va and getattr(p, b[0]) == vb, (a[0], b[0])


def test_setter_validates_and_keeps_the_old_value():
    p = hapf.AStarParams()
    with pytest.raises(ValueError, match="heuristic_weight"):
        p.heuristic_weight = 0.5
    assert p.heuristic_weight == 1.0
    with pytest.raises(ValueError, match="cost_model"):
        p.cost_model = "euclid"
    assert p.cost_model == "length_weighted"
    with pytest.raises(TypeError, match="cost_model"):
        p.cost_model = 3


def test_choices_come_from_the_declaration():
    table = {s[0]: s for s in hapf.AStarParams._parameters}
    assert table["cost_model"][5] == ("additive", "length_weighted", "trapezoid")
    assert table["connectivity"][5] == (4, 8)
    assert dict((s[0], s[5]) for s in hapf.ApfParams._parameters)["sampling"] == (
        "nearest", "bilinear")


def test_an_integer_beyond_its_cpp_type_is_a_value_error():
    with pytest.raises(ValueError, match="max_expansions must be >= 0"):
        hapf.AStarParams(max_expansions=2**70)
    with pytest.raises(ValueError, match="connectivity"):
        hapf.AStarParams(connectivity=2**40)
    with pytest.raises(TypeError, match="connectivity must be int, got float"):
        hapf.AStarParams(connectivity=8.0)
