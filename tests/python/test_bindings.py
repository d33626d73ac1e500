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


def _stub_classes() -> dict[str, ast.ClassDef]:
    tree = ast.parse(stub_path().read_text())
    return {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}


def _stub_members(classes: dict[str, ast.ClassDef], name: str) -> set[str]:
    """Names a stub class declares, its stub bases included."""
    node = classes[name]
    names = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
    names |= {n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
    for base in node.bases:
        if isinstance(base, ast.Name) and base.id in classes:
            names |= _stub_members(classes, base.id)
    return names


def test_stub_parameter_classes_match_their_declarations():
    """The stub's parameter classes are checked against the module's declaration table."""
    classes = _stub_classes()
    for cls in (hapf_cpp.FieldParams, hapf_cpp.ApfParams, hapf_cpp.AStarParams,
                hapf_cpp.NavfnParams, hapf_cpp.DiffDriveLimits, hapf_cpp.LidarParams,
                hapf_cpp.ObstacleLayerParams, hapf_cpp.TrackerParams, hapf_cpp.EvasionParams):
        node = classes[cls.__name__]
        fields = [(n.target.id, ast.unparse(n.annotation)) for n in node.body
                  if isinstance(n, ast.AnnAssign) and not n.target.id.startswith("_")]
        assert fields == [(s[0], s[1]) for s in cls._parameters], cls.__name__
        init = next(n for n in node.body if isinstance(n, ast.FunctionDef) and n.name == "__init__")
        assert [a.arg for a in init.args.args] == ["self"]  # keyword-only
        got = [(a.arg, ast.unparse(a.annotation), ast.literal_eval(d))
               for a, d in zip(init.args.kwonlyargs, init.args.kw_defaults)]
        assert got == [(s[0], s[1], s[2]) for s in cls._parameters], cls.__name__


def test_stub_classes_match_the_module_both_ways():
    classes = _stub_classes()
    statuses = {n.target.id for n in classes["PlanStatus"].body if isinstance(n, ast.AnnAssign)}
    assert statuses - {"__members__"} == set(hapf_cpp.PlanStatus.__members__)
    for name in PUBLIC:
        obj = getattr(hapf_cpp, name)
        if not inspect.isclass(obj) or name == "PlanStatus":
            continue
        module_members = {m for m in dir(obj) if not m.startswith("_")}
        stub_members = {m for m in _stub_members(classes, name) if not m.startswith("_")}
        assert module_members == stub_members, (name, module_members ^ stub_members)


def test_the_version_is_written_once(repo: Path):
    """CMakeLists.txt holds the version; the module and the package metadata read it."""
    import importlib.metadata
    import re

    import tomllib

    cmake = (repo / "CMakeLists.txt").read_text()
    written = re.search(r"project\(hapf VERSION ([0-9.]+)", cmake).group(1)
    pyproject = tomllib.loads((repo / "pyproject.toml").read_text())
    assert "version" not in pyproject["project"]
    assert pyproject["project"]["dynamic"] == ["version"]
    assert hapf_cpp.__version__ == hapf.__version__ == written
    assert importlib.metadata.version("hapf") == written
