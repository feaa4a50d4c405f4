"""Bad inputs of the command line (issue 28, items 6 and 9): each is refused with exit code 1
and one line on stderr that names the problem, without a Python traceback, and before the work
starts (nothing is run, nothing written). docs/tools.md's table "Bad inputs and their messages"
lists them. The command runs as a user runs it, `python3 -m pyrocrack ...` in a process of its
own, with a time limit: a hang fails the test too."""
import os
import pathlib
import shutil
import subprocess
import sys

import pytest

TOOLS = pathlib.Path(__file__).resolve().parents[1]
CHECKOUT = TOOLS.parent
DECK = CHECKOUT / "examples" / "pyrolysis" / "in.pyrolysis"


def pyrocrack(arguments, cwd, timeout=60):
    """Run `python3 -m pyrocrack ARGUMENTS` in cwd; the finished process."""
    env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "PYTHONPATH": str(TOOLS),
           "PYTHONDONTWRITEBYTECODE": "1", "PYROCRACK_LMP": str(cwd / "no-lmp")}
    return subprocess.run([sys.executable, "-m", "pyrocrack", *map(str, arguments)], cwd=cwd,
                          env=env, capture_output=True, text=True, timeout=timeout)


def assert_refused(done, message):
    """Exit code 1, one line on stderr naming the problem, no traceback."""
    assert "Traceback" not in done.stderr, done.stderr
    assert done.returncode == 1, (done.returncode, done.stderr)
    assert done.stderr.count("\n") == 1, done.stderr
    assert message in done.stderr, done.stderr


# --- ensemble: refused before anything runs ------------------------------------------------

ENSEMBLE_DECK = "variable nx index 10\nvariable seed index 1\nvariable resume index none\nrun 1\n"


@pytest.mark.parametrize("options, message", [
    # item 6: sample.json recorded seed 5 while LAMMPS ran seed 1
    (["--var", "seed=5", "--seeds", "1"], "--var seed=5: the runner passes each sample's seed "
     "from --seeds"),
])
def test_ensemble_refuses_before_running(tmp_path, options, message):
    (tmp_path / "in.deck").write_text(ENSEMBLE_DECK)
    done = pyrocrack(["ensemble", "in.deck", "--out", "runs", *options], tmp_path)
    assert_refused(done, message)
    # refused before LAMMPS was asked anything ($PYROCRACK_LMP does not exist) or a sample made
    assert "no-lmp" not in done.stderr and not (tmp_path / "runs").exists()
