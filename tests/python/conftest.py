"""Shared helpers of the Python module's tests: mmsim-headless, run the way
ctest passes it (tests/python/CMakeLists.txt)."""
import os
import pathlib
import subprocess

import pytest


def _env(name):
    value = os.environ.get(name)
    if not value:
        pytest.fail(f"{name} is not set: run these tests through ctest (tests/python/CMakeLists.txt)")
    return value


@pytest.fixture(scope="session")
def headless():
    return _env("MMSIM_HEADLESS")


@pytest.fixture(scope="session")
def source_dir():
    return pathlib.Path(_env("MMSIM_SOURCE_DIR"))


@pytest.fixture(scope="session")
def cli(headless):
    """cli(*args) -> CompletedProcess of mmsim-headless with those arguments."""

    def run(*args, ok=(0,)):
        r = subprocess.run([headless, *map(str, args)], capture_output=True, text=True)
        if ok is not None and r.returncode not in ok:
            raise AssertionError(f"mmsim-headless {' '.join(map(str, args))}: exit {r.returncode}\n{r.stderr}")
        return r

    return run


def digits10(v):
    """A trace number as the trace writes it (%.10g, core/util/number_text.hpp)."""
    return "%.10g" % v
