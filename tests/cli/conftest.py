import os
import subprocess

import pytest


@pytest.fixture
def somod():
    exe = os.environ["SOMOD"]

    def run(*args, cwd=None):
        return subprocess.run([exe, *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=120)

    return run


@pytest.fixture
def samples():
    return os.environ["SOMOD_SAMPLES"]


@pytest.fixture
def invalid():
    return os.path.join(os.environ["SOMOD_TESTS"], "formats", "invalid")
