"""Fixtures of the Python module's tests: where the samples are, and which somod is tested.

Environment: SOMOD_SAMPLES (the samples folder); SOMOD_PYTHON_DIR (optional: the folder the
somod package must be imported from, so a run proves it tests the build tree or the
install it means to)."""
import os
import pathlib

import pytest

import somod


@pytest.fixture(scope="session")
def samples() -> pathlib.Path:
    return pathlib.Path(os.environ["SOMOD_SAMPLES"])


@pytest.fixture(scope="session")
def objects(samples) -> pathlib.Path:
    return samples / "objects"


def test_imports_the_expected_module():
    expected = os.environ.get("SOMOD_PYTHON_DIR")
    if expected is None:
        pytest.skip("SOMOD_PYTHON_DIR not set")
    here = pathlib.Path(somod.__file__).resolve().parent.parent
    assert here == pathlib.Path(expected).resolve()
