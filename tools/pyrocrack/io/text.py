"""Plain text files: the whole text, a log's or dump's lines, a user's two-column tables."""
from .. import InputError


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


def read_pairs(path, columns):
    """The rows of a two-column table the user wrote (comma or blank separated, `#` comments, an
    optional header as its first line that is not a comment): a list of [a, b]. columns names
    the two in the messages, e.g. "eps, T in K"."""
    rows, header_allowed = [], True
    for number, line in enumerate(read_table_lines(path), 1):
        words = line.replace(",", " ").split()
        if not words or words[0].startswith("#"):
            continue
        try:
            values = [float(w) for w in words]
        except ValueError:
            if not header_allowed:
                raise InputError(f"{path}:{number}: not two numbers: {line.strip()}") from None
            header_allowed = False
            continue
        header_allowed = False
        if len(values) != 2:
            raise InputError(f"{path}:{number}: expected 2 columns ({columns}), "
                             f"found {len(values)}")
        rows.append(values)
    return rows
