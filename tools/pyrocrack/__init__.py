"""PYROCRACK Python tools: read LAMMPS logs and dumps, run ensembles, plot curves."""
__version__ = "0.1"


class InputError(Exception):
    """A problem with the user's files or options: the command line reports it in one line."""


def read_text(path):
    """The whole of a text file; a binary file is an InputError."""
    try:
        with open(path, encoding="utf-8") as handle:
            return handle.read()
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a text file") from None


def read_lines(path):
    """The lines of a text file. A last line without its newline is left out: it is the
    half-written line of a killed run (LAMMPS writes whole lines)."""
    return read_text(path).split("\n")[:-1]


def read_table_lines(path):
    """The lines of a table the user wrote (a last line without its newline is kept)."""
    return read_text(path).splitlines()
