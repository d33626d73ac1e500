"""Sphinx configuration of hapf's documentation (``make docs`` builds it into build/docs/html,
warnings as errors)."""

from __future__ import annotations

import inspect
import io
import os
import re
from pathlib import Path

DOCS = Path(__file__).resolve().parent
REPO = DOCS.parent
os.environ.setdefault("MPLBACKEND", "Agg")

import hapf  # noqa: E402  (the installed package: the wheel's, not the tree's)
import hapf_cpp  # noqa: E402

project = "hapf"
author = "the hapf authors"
copyright = "2026, the hapf authors"
release = version = hapf.__version__

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
    "sphinx_gallery.gen_gallery",
    "sphinxarg.ext",
]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
exclude_patterns = ["_build", "examples/README.rst", "auto_examples/*.ipynb",
                    "auto_examples/*.py", "auto_examples/*.zip", "auto_examples/*.json"]
myst_enable_extensions = ["colon_fence", "dollarmath"]
myst_heading_anchors = 3
html_theme = "furo"
html_title = f"hapf {release}"
html_static_path: list[str] = []

autosummary_generate = True
autodoc_default_options = {"members": True, "undoc-members": False, "show-inheritance": False}
autodoc_typehints = "signature"
autodoc_member_order = "bysource"

sphinx_gallery_conf = {
    "examples_dirs": str(DOCS / "examples"),
    "gallery_dirs": str(DOCS / "auto_examples"),
    "filename_pattern": r"/plot_",
    "download_all_examples": False,
    "remove_config_comments": True,
    "within_subsection_order": "FileNameSortKey",
    "abort_on_example_error": True,
    "matplotlib_animations": False,
    "image_scrapers": ("matplotlib",),
}

# The modules the reference covers, each with its public names.
REFERENCE = {
    "hapf": list(hapf.__all__),
    "hapf.sim": None,
    "hapf.sim.gym": None,
    "hapf_cpp": sorted(n for n in dir(hapf_cpp) if not n.startswith("_")),
}


def _module(name: str):
    import importlib

    return importlib.import_module(name)


def _public(name: str) -> list[str]:
    names = REFERENCE[name]
    return list(_module(name).__all__) if names is None else names


def _description(obj) -> list[str]:
    """An object's docstring lines, without the signature line pybind11 puts first on a
    compiled function."""
    lines = (inspect.getdoc(obj) or "").splitlines()
    compiled = getattr(obj, "__module__", "") == "hapf_cpp"
    if callable(obj) and not inspect.isclass(obj) and compiled:
        lines = lines[1:]
    return lines


def _undocumented() -> list[str]:
    """Every public name of the reference, constants aside, without a docstring of its own."""
    missing = []
    for mod in REFERENCE:
        module = _module(mod)
        for name in _public(mod):
            obj = getattr(module, name)
            if _is_constant(obj):
                continue  # documented by the comment beside it (autodata)
            if not any(line.strip() for line in _description(obj)):
                missing.append(f"{mod}.{name}")
    return missing


def _compiled_name(obj) -> str | None:
    """The hapf_cpp name of a compiled object (a re-export or an alias of it), else None."""
    for name in REFERENCE["hapf_cpp"]:
        if getattr(hapf_cpp, name) is obj and not _is_constant(obj):
            return name
    return None


def _summary(obj) -> list[str]:
    """The first paragraph of an object's docstring as reST lines (a literal block when it
    is not valid reStructuredText)."""
    lines = _description(obj)
    while lines and not lines[0].strip():
        lines.pop(0)
    paragraph = []
    for line in lines:
        if not line.strip():
            break
        paragraph.append(line)
    return _rst_or_literal(paragraph)


def _write_reference(app) -> None:
    """docs/api/<module>.rst from each module's public names (so that a new name appears
    without an edit), then the check that each has a docstring."""
    missing = _undocumented()
    if missing:
        from sphinx.errors import ExtensionError

        raise ExtensionError("public names without a docstring: " + ", ".join(missing))
    out = DOCS / "api"
    out.mkdir(exist_ok=True)
    for mod in REFERENCE:
        module = _module(mod)
        names = _public(mod)
        title = f"``{mod}``"
        lines = [title, "=" * len(title), "", f".. automodule:: {mod}", "   :no-members:", "",
                 f".. currentmodule:: {mod}", ""]
        compiled = {} if mod == "hapf_cpp" else {
            n: c for n in names if (c := _compiled_name(getattr(module, n))) is not None}
        own = [n for n in names if n not in compiled]
        lines += [".. autosummary::", "   :toctree: generated", "   :nosignatures:", ""]
        lines += [f"   {n}" for n in own if not _is_constant(getattr(module, n))]
        lines.append("")
        constants = [n for n in own if _is_constant(getattr(module, n))]
        if constants:
            lines += ["Constants", "---------", ""]
            for n in constants:
                lines += [f".. autodata:: {n}", "   :no-value:", ""]
        if compiled:
            lines += ["Compiled names", "--------------", "",
                      f"``{mod}`` re-exports these from :doc:`hapf_cpp`, where each is "
                      "described in full.", ""]
            for n, c in compiled.items():
                obj = getattr(module, n)
                kind = "class" if inspect.isclass(obj) else "function" if callable(obj) else "data"
                same = "" if n == c else f" (an alias of ``hapf_cpp.{c}``)"
                lines += [f".. py:{kind}:: {n}", "   :no-index-entry:", "",
                          f"   :py:obj:`hapf_cpp.{c}`{same}:", ""]
                lines += ["   " + line if line.strip() else "" for line in _summary(obj)]
                lines.append("")
        (out / f"{mod}.rst").write_text("\n".join(lines))


def _is_constant(obj) -> bool:
    return isinstance(obj, (int, float, str, tuple, dict, list, frozenset)) and not callable(obj)


def _rst_or_literal(lines: list[str]) -> list[str]:
    """The lines as they are when they are valid reStructuredText, else as a literal block
    (pybind11's docstrings and some plain-text ones), so that they read as written and warn
    of nothing."""
    if not lines:
        return lines
    from docutils.core import publish_doctree
    from docutils.utils import Reporter

    text = "\n".join(lines)
    # Sphinx's roles (:func:, :class:, ...) are unknown to plain docutils: checked as
    # literals.
    checked = re.sub(r":[\w:.]+:`([^`]*)`", r"``\1``", text)
    try:
        tree = publish_doctree(checked, settings_overrides={
            "report_level": Reporter.SEVERE_LEVEL + 1, "halt_level": Reporter.SEVERE_LEVEL + 1,
            "warning_stream": io.StringIO()})
        problems = list(tree.findall(lambda n: n.tagname == "system_message"))
    except Exception:
        problems = [True]
    if problems:
        return ["::", ""] + ["   " + line for line in text.splitlines()] + [""]
    return lines


def _docstring_as_rst_or_literal(app, what, name, obj, options, lines) -> None:
    """autodoc's hook: every docstring through :func:`_rst_or_literal`."""
    lines[:] = _rst_or_literal(lines)


def _check_entries(app, exception) -> None:
    """After a build: every public name has an entry (an anchor ``<module>.<name>``) in the
    reference's HTML."""
    if exception is not None or app.builder.name != "html":
        return
    api = Path(app.outdir) / "api"
    html = "".join(p.read_text(errors="replace") for p in api.rglob("*.html"))
    absent = [f"{mod}.{n}" for mod in REFERENCE for n in _public(mod)
              if f'id="{mod}.{n}"' not in html and f'id="module-{mod}.{n}"' not in html]
    if absent:
        from sphinx.errors import ExtensionError

        raise ExtensionError("public names without a reference entry: " + ", ".join(absent))


def setup(app):
    app.connect("build-finished", _check_entries)
    app.connect("config-inited", lambda app, config: _write_reference(app))
    app.connect("autodoc-process-docstring", _docstring_as_rst_or_literal)
