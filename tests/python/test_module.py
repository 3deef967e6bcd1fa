"""The package itself: which somod is imported, docstrings on everything public, and type
stubs that match the extension."""
import ast
import inspect
import os
import pathlib

import pytest

import somod
from somod import _somod


def test_imports_the_expected_module():
    expected = os.environ.get("SOMOD_PYTHON_DIR")
    if expected is None:
        pytest.skip("SOMOD_PYTHON_DIR not set")
    here = pathlib.Path(somod.__file__).resolve().parent.parent
    assert here == pathlib.Path(expected).resolve()


def test_every_public_name_has_a_docstring():
    missing = []
    for name in somod.__all__:
        item = getattr(somod, name)
        if inspect.isclass(item) or inspect.isfunction(item):
            if not inspect.getdoc(item):
                missing.append(name)
        if inspect.isclass(item):
            for member, value in vars(item).items():
                if member.startswith("_"):
                    continue
                if (inspect.isfunction(value) or isinstance(value, (property, staticmethod))) \
                        and not inspect.getdoc(getattr(item, member)):
                    missing.append("%s.%s" % (name, member))
    assert missing == []
    for name in dir(_somod):
        if not name.startswith("_") and callable(getattr(_somod, name)):
            assert getattr(_somod, name).__doc__, name


def test_the_stubs_cover_the_extension():
    stub = pathlib.Path(somod.__file__).parent / "_somod.pyi"
    tree = ast.parse(stub.read_text())
    declared = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    declared |= {n.target.id for n in tree.body if isinstance(n, ast.AnnAssign)}
    public = {n for n in dir(_somod) if not n.startswith("_")}
    assert public == declared
    assert (stub.parent / "py.typed").is_file()
