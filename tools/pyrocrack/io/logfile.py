"""Read the thermo tables of LAMMPS log files (one-line thermo styles, LAMMPS 2020 and newer).

LAMMPS's own reader, lammps.formats.LogFile, is not used: it keeps a run's table only when the
run's "Loop time" line follows it, so the log of a running or killed sample (what `ensemble`
reads for its progress and to resume) has no table, and it drops rows holding nan or inf without
a word, a gap in the record (tools/tests/test_logfile.py shows both).
"""
import bisect

from .. import InputError
from .text import read_lines


def _number(word):
    try:
        return float(word)
    except ValueError:
        return None


def read_thermo(path):
    """Return one dict per run: column name -> list of floats.

    A table starts at a header line whose first word is "Step" (LAMMPS centres it) and ends at
    the run's "Loop time" line, the next header or the end of the file. Its rows are the lines
    of as many numbers as there are columns. Other lines inside it (WARNING lines, fix print
    output) are skipped, but a line of as many words, the first a number, is a garbled row.
    """
    runs, table = [], None
    for number, line in enumerate(read_lines(path), 1):
        words = line.split()
        if words and words[0] == "Step":
            table = {c: [] for c in words}
            runs.append(table)
        elif line.startswith("Loop time"):
            table = None
        elif table is not None and len(words) == len(table) and _number(words[0]) is not None:
            values = [_number(w) for w in words]
            if None in values:
                raise InputError(f"{path}:{number}: garbled thermo row: {line.strip()}")
            for column, value in zip(table.values(), values):
                column.append(value)
    return [run for run in runs if run["Step"]]


def read_record(paths):
    """The continuous thermo record of one sample from its logs in the order they were written
    (a run and its resumes). A resumed run repeats the steps after its restart file: its rows
    replace the earlier ones after its first step. The row of that first step stays the earlier
    run's when it has one: the resumed run's setup measures the restored state anew, which
    differs in the last digits (fix gear's energy is that of the predicted positions mid-step)."""
    record = {}
    for path in paths:
        for run in read_thermo(path):
            if record and list(run) != list(record):
                raise InputError(f"{path}: thermo columns {' '.join(run)} differ from those of "
                                 f"the earlier runs ({' '.join(record)})")
            steps, first = record.get("Step", []), run["Step"][0]
            keep = bisect.bisect_right(steps, first)
            skip = 1 if keep and steps[keep - 1] == first else 0
            record = {c: record.get(c, [])[:keep] + values[skip:] for c, values in run.items()}
    return record


def _box(line):
    """The six bounds of LAMMPS's "orthogonal box = (xlo ylo zlo) to (xhi yhi zhi)" line."""
    numbers = line.split("=", 1)[1].replace("(", " ").replace(")", " ").replace("to", " ")
    try:
        lo_hi = [float(w) for w in numbers.split()]
    except ValueError:
        return None
    return lo_hi if len(lo_hi) == 6 else None


def read_settings(path):
    """What a log says about the run that wrote it, to match a run's files to it: 'variables',
    {name: value} of each ${name} LAMMPS substituted in the commands it echoed (it echoes a
    line, then the line with its first variable replaced, so the two lines give the value; the
    first value of a name), 'box', the bounds (xlo ylo zlo xhi yhi zhi) of the first box it
    created or read, its 'box_step' (the first thermo row's step), and 'atoms', the atom count
    of its last run (None where the log does not say)."""
    lines = read_lines(path)
    variables, box, atoms = {}, None, None
    for k, line in enumerate(lines):
        start = line.find("${")
        end = line.find("}", start)
        if start >= 0 and end > start and k + 1 < len(lines):
            before, after, echoed = line[:start], line[end + 1:], lines[k + 1]
            if (echoed.startswith(before) and echoed.endswith(after)
                    and len(echoed) > len(before) + len(after)):
                value = echoed[len(before):len(echoed) - len(after)]
                if "$" not in value and value.strip() == value:
                    variables.setdefault(line[start + 2:end], value)
        if box is None and "orthogonal box = (" in line:
            box = _box(line)
        if line.startswith("Loop time of ") and line.endswith(" atoms"):
            words = line.split()
            atoms = int(words[-2]) if words[-2].isdigit() else atoms
    if atoms is None:
        created = [ln.split()[1] for ln in lines if ln.startswith("Created ")
                   and ln.endswith(" atoms") and ln.split()[1].isdigit()]
        atoms = int(created[0]) if created else None
    runs = read_thermo(path)
    step = int(runs[0]["Step"][0]) if runs else None
    return {"variables": variables, "box": box, "box_step": step, "atoms": atoms}
