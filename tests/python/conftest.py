"""Fixtures of the Python module's tests: where the samples are, and which somod is tested.

Environment: SOMOD_SAMPLES (the samples folder); SOMOD_PYTHON_DIR (optional: the folder the
somod package must be imported from, so a run proves it tests the build tree or the
install it means to)."""
import os
import pathlib

import pytest


@pytest.fixture(scope="session")
def samples() -> pathlib.Path:
    return pathlib.Path(os.environ["SOMOD_SAMPLES"])


@pytest.fixture(scope="session")
def objects(samples) -> pathlib.Path:
    return samples / "objects"

