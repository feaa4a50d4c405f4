"""Fixtures of the mpi.* tests."""
import pytest

import harness


@pytest.fixture
def check():
    """A fresh failure collector per test (harness.Checks): one test's failures do not fail the
    others, as one module-level list shared by six tests did."""
    return harness.Checks()
