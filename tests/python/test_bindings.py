"""The binding conventions: docstrings, the .pyi stub, named and keyword-only arguments."""

from __future__ import annotations

import ast
import inspect
from pathlib import Path

import hapf
import hapf_cpp

PUBLIC = [name for name in dir(hapf_cpp) if not name.startswith("__")]


def stub_path() -> Path:
    return Path(hapf_cpp.__file__).with_name("hapf_cpp.pyi")


def test_every_function_and_method_has_a_docstring():
    for name in PUBLIC:
        obj = getattr(hapf_cpp, name)
        if inspect.isclass(obj):
            assert obj.__doc__, name
            for member, value in vars(obj).items():
                if member.startswith("_") and member not in ("__init__", "__repr__", "__eq__"):
                    continue
                if member in ("name", "value") and hasattr(obj, "__members__"):
                    continue  # pybind11's own enum properties
                if callable(value) or isinstance(value, property):
                    assert getattr(value, "__doc__", None), f"{name}.{member}"
        elif callable(obj):
            doc = obj.__doc__ or ""
            # pybind11 puts the signature on the first line; a description must follow it.
            assert len(doc.strip().splitlines()) > 1, name


def test_stub_is_installed_and_lists_every_public_name():
    path = stub_path()
    assert path.is_file(), path
    tree = ast.parse(path.read_text())
    stubbed = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    stubbed |= {t.id for n in tree.body if isinstance(n, ast.AnnAssign) for t in [n.target]}
    module_names = {n for n in PUBLIC if not n.startswith("__")}
    assert module_names <= stubbed | {"__version__"}, module_names - stubbed


def test_every_argument_is_named():
    for name in PUBLIC:
        obj = getattr(hapf_cpp, name)
        if callable(obj) and not inspect.isclass(obj):
            first = (obj.__doc__ or "").splitlines()[0]
            assert "arg0" not in first, f"{name}: {first}"


def test_hapf_re_exports_the_compiled_api():
    for name in ("distance_transform", "compute_fields", "FieldParams", "Fields", "paper_map"):
        assert getattr(hapf, name) is getattr(hapf_cpp, name)
    assert hapf.__version__ == hapf_cpp.__version__
