"""PYROCRACK Python tools: read LAMMPS logs and dumps, run ensembles, plot curves.

The subpackages import in one direction only (tools/tests/test_layout.py checks it):
io (files) <- runs (sample folders, ensembles) <- analysis <- theory <- plot (the only place
matplotlib is imported) <- cli (the command line, which only wires the commands)."""
__version__ = "0.1"


class InputError(Exception):
    """A problem with the user's files or options: the command line reports it in one line."""
