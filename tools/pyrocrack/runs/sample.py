"""The files of one sample folder, and how its record stays continuous across resumes.

    sample.json              what produced the sample (written and checked by ensemble.py)
    finished                 LAMMPS ended without error
    failed                   its last run failed: why, in one line (removed when it runs again)
    log.lammps               the log of the first run
    log.resumed.<R>.lammps   the log of a resume from the restart file of step R
    <dump>, <dump>.part      a text dump; while a resume runs, the snapshots up to its restart
                             step are in <dump>.part, joined into <dump> when it ends
    <name>.<R>.restart       the deck's restart files

The logs stay apart (they hold more than thermo); read_record() joins their thermo tables.
"""
import os
import pathlib
import re

from .. import InputError
from ..io import dump, logfile
from ..io.text import read_lines

RECORD = "sample.json"
FINISHED = "finished"
FAILED = "failed"
FIRST_LOG = "log.lammps"
PART = ".part"


def resumed_log(step):
    return f"log.resumed.{step}.lammps"


def logs(folder):
    """(start step, path) of the sample's logs in the order they were written. Resumes never
    go back before the latest one's start, so their start steps order them; a second resume
    from the same step overwrites the first one's log, whose rows it repeats.
    log.resumed.lammps is the one resume of the runner before 0.1 (start unknown: 0)."""
    folder = pathlib.Path(folder)
    found = [(0, folder / FIRST_LOG)] if (folder / FIRST_LOG).exists() else []
    resumed = []
    for path in folder.glob("log.resumed*.lammps"):
        match = re.fullmatch(r"log\.resumed(?:\.(\d+))?\.lammps", path.name)
        if match:
            resumed.append((int(match.group(1) or 0), match.group(1) is not None, path))
    return found + [(start, path) for start, _, path in sorted(resumed)]


def read_record(folder):
    """The sample's continuous thermo record (logfile.read_record of its logs)."""
    return logfile.read_record([path for _, path in logs(folder)])


def error_line(log):
    """The first ERROR line of a log, or None."""
    try:
        return next((line for line in read_lines(log) if line.startswith("ERROR")), None)
    except (OSError, InputError):
        return None


def status(folder):
    """What became of a sample: ("finished", ""), ("failed", why) or ("unfinished", where it
    stopped). Finished: the file `finished` (ensemble), or, for a folder without a record (made
    by in.partition or by hand), a last log that reached LAMMPS's "Total wall time" line.
    Failed: the file `failed` (ensemble), or an ERROR line in the last log. Otherwise the sample
    was interrupted, is running, or never started."""
    folder = pathlib.Path(folder)
    if (folder / FINISHED).exists():
        return "finished", ""
    if (folder / FAILED).exists():
        return "failed", (folder / FAILED).read_text().strip() or "failed"
    found = logs(folder)
    if not found:
        return "unfinished", "not started"
    last = found[-1][1]
    error = error_line(last)
    if error:
        return "failed", error
    try:
        ended = any(line.startswith("Total wall time") for line in read_lines(last))
        steps = read_record(folder).get("Step", [])
    except (OSError, InputError) as problem:
        return "failed", str(problem)
    if ended and not (folder / RECORD).exists():
        return "finished", ""
    return "unfinished", f"stopped at step {steps[-1]:.0f}" if steps else "no thermo rows"


def restarts(folder):
    """(step, path) of the restart files named name.<step>.restart, by step."""
    found = []
    for path in pathlib.Path(folder).glob("*.restart"):
        match = re.search(r"\.(\d+)\.restart$", path.name)
        if match:
            found.append((int(match.group(1)), path))
    return sorted(found)


def resume_point(folder):
    """(step, path) of the restart file to resume from, or None to start afresh.

    LAMMPS writes a step's thermo row before that step's restart file and buffers its log, so
    a restart file is known to be whole only when a later row reached the log of the run that
    wrote it. A resume deletes the restart files after its start (it writes them again), so
    those after the latest log's start are that run's, and those up to it were checked before.
    """
    found = logs(folder)
    if not found:
        return None
    start, latest = found[-1]
    rows = logfile.read_record([latest]).get("Step", [])
    last = rows[-1] if rows else -1
    sound = [(step, path) for step, path in restarts(folder) if step <= start or step < last]
    return sound[-1] if sound else None


def _is_dump(path):
    with open(path, "rb") as handle:
        return handle.read(6) == b"ITEM: "


def dump_files(folder):
    """The text dumps of the folder (found by their first line) and those with a part only."""
    names = set()
    for path in pathlib.Path(folder).iterdir():
        if path.name.endswith(PART):
            names.add(path.name[:-len(PART)])
        elif path.is_file() and not path.name.endswith(".tmp") and _is_dump(path):
            names.add(path.name)
    return [pathlib.Path(folder) / name for name in sorted(names)]


def _joined(paths):
    """The snapshots of dump pieces in the order they were written, joined as
    logfile.read_record joins thermo rows: each piece replaces the earlier snapshots after its
    first step, and that step's snapshot stays the earlier one's if there is one. A snapshot
    cut off by a kill is left out."""
    snapshots = []
    for path in paths:
        if path.exists():
            piece = dump.split(path, truncated_ok=True)
            if piece:
                first = piece[0][0]
                kept = [s for s in snapshots if s[0] <= first]
                snapshots = kept + piece[1 if kept and kept[-1][0] == first else 0:]
    return snapshots


def _write(path, snapshots):
    """Replace `path` in one step, so that a kill leaves the old or the new file whole."""
    temporary = path.with_name(path.name + ".tmp")
    temporary.write_text("".join(line + "\n" for _, lines, _ in snapshots for line in lines))
    os.replace(temporary, path)


def prepare_resume(folder, step):
    """Before a resume from `step`: delete the later restart files (the resume writes them
    again; a kill may have cut them off) and keep the dumps' snapshots up to it."""
    for later, path in restarts(folder):
        if later > step:
            path.unlink()
    keep_dumps(folder, step)


def keep_dumps(folder, step):
    """Move each dump's snapshots up to `step` into <dump>.part. The dump and its part
    together always hold the record, whenever a kill comes."""
    for path in dump_files(folder):
        part = path.with_name(path.name + PART)
        _write(part, [s for s in _joined([part, path]) if s[0] <= step])
        path.unlink(missing_ok=True)


def join_dumps(folder):
    """After a run ended: each dump becomes its part followed by what the run wrote."""
    for path in dump_files(folder):
        part = path.with_name(path.name + PART)
        if part.exists():
            _write(path, _joined([part, path]))
            part.unlink()


def clear_resumes(folder):
    """Before a fresh start: remove what earlier attempts left that the new run does not
    overwrite (resumed logs, dump parts, restart files of steps it has not reached)."""
    folder = pathlib.Path(folder)
    for path in [*folder.glob("log.resumed*.lammps"), *folder.glob("*" + PART),
                 *(p for _, p in restarts(folder))]:
        path.unlink()
