"""Let `python3 -m pytest tools/tests` import the tools without PYTHONPATH (ctest sets it), and
give the tests that run the real LAMMPS the build they run (skipped without one). The suite
writes no bytecode into the checkout (issue 28, item 3): not for the modules it imports, nor in
the programs it starts (the study scripts' `pyrocrack` inherit the environment)."""
import os
import pathlib
import sys

import pytest

sys.dont_write_bytecode = True
os.environ["PYTHONDONTWRITEBYTECODE"] = "1"
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))


@pytest.fixture
def build():
    build = os.environ.get("PYROCRACK_BUILD_DIR")
    if not build:
        pytest.skip("needs PYROCRACK_BUILD_DIR (set by ctest)")
    return pathlib.Path(build)


@pytest.fixture
def lmp(build):
    return str(build / "bin" / "lmp")
