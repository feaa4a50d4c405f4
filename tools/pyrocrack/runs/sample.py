"""The files of one sample folder, and how its record stays continuous across resumes.

    sample.json              what produced the sample (written and checked by ensemble.py)
    finished                 LAMMPS ended without error
    failed                   its last run failed: why, in one line (removed when it runs again)
    log.lammps               the log of the first run
    log.resumed.<R>.lammps   the log of a resume from the restart file of step R
    <dump>, <dump>.part      a text dump; while a resume runs, the snapshots up to its restart
                             step are in <dump>.part, joined into <dump> when it ends
    <name>.<R>.restart       the deck's restart files
    profile.*                a fix ave/time file the deck appends to; cut back to the steps
                             before a resume's restart step, which the resume writes again
    .lock                    held (flock) by the runner that writes the sample

The logs stay apart (they hold more than thermo); read_record() joins their thermo tables.
"""
import fcntl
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
LOCK = ".lock"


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
    again; a kill may have cut them off), keep the dumps' snapshots up to it and the profiles'
    blocks before it."""
    for later, path in restarts(folder):
        if later > step:
            path.unlink()
    keep_dumps(folder, step)
    keep_profiles(folder, step)


def _is_ave_time(path):
    with open(path, "rb") as handle:
        return handle.read(27) == b"# Time-averaged data for fi"


def profile_files(folder):
    """The fix ave/time files of the folder (found by their first line)."""
    return [path for path in sorted(pathlib.Path(folder).glob("profile.*"))
            if path.is_file() and not path.name.endswith(".tmp") and _is_ave_time(path)]


def ave_time_blocks(path):
    """(header lines, [(step, lines of the block)]) of a fix ave/time vector file; a block cut
    off by a kill (fewer rows than its count) is left out, and so is everything after it."""
    header, blocks = [], []
    lines = read_lines(path)
    k = 0
    while k < len(lines) and lines[k].startswith("#"):
        header.append(lines[k])
        k += 1
    while k < len(lines):
        if lines[k].startswith("#") or not lines[k].strip():    # a resume's header again
            k += 1
            continue
        words = lines[k].split()
        try:
            step, rows = int(words[0]), int(words[1])
        except (IndexError, ValueError):
            break
        if k + 1 + rows > len(lines):
            break
        blocks.append((step, lines[k:k + 1 + rows]))
        k += 1 + rows
    return header, blocks


def keep_profiles(folder, step):
    """Cut each profile back to its blocks before `step` (the resume writes `step` and what
    follows again; a killed run may have written past its last restart file), so that the joined
    file holds every step once and in order."""
    for path in profile_files(folder):
        header, blocks = ave_time_blocks(path)
        temporary = path.with_name(path.name + ".tmp")
        kept = [line for block_step, block in blocks if block_step < step for line in block]
        temporary.write_text("".join(line + "\n" for line in header + kept))
        os.replace(temporary, path)


class Busy(Exception):
    """Another runner holds the sample."""


class Lock:
    """The sample's .lock, held with flock while a runner writes it: a second runner on the same
    sample is refused instead of writing it too (the lock goes with the process, also when it
    is killed)."""

    def __init__(self, folder):
        self.path = pathlib.Path(folder) / LOCK

    def __enter__(self):
        self.handle = open(self.path, "a+")
        try:
            fcntl.flock(self.handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            self.handle.seek(0)
            holder = self.handle.read().strip() or "unknown"
            self.handle.close()
            raise Busy(f"another runner (pid {holder}) is writing {self.path.parent}") from None
        self.handle.seek(0)
        self.handle.truncate()
        self.handle.write(f"{os.getpid()}\n")
        self.handle.flush()
        return self

    def __exit__(self, *exception):
        fcntl.flock(self.handle, fcntl.LOCK_UN)
        self.handle.close()
        return False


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


# --- which run a file is of -----------------------------------------------------------------

def same_value(a, b):
    """Two values of a variable are the same when equal as text or as numbers (200 and 200.0)."""
    if a == b:
        return True
    try:
        return float(a) == float(b)
    except (TypeError, ValueError):
        return False


def run_settings(path):
    """What identifies the run a log, a sample folder or a dump's folder is of
    (logfile.read_settings: the variables LAMMPS substituted, the box, the atom count), from
    the folder's first log, or for a folder without a log from its sample.json (its variables
    and the deck's defaults); None where neither says."""
    import json
    path = pathlib.Path(path)
    if path.is_file():
        return dict(logfile.read_settings(path), source=str(path))
    found = logs(path)
    if found:
        return dict(logfile.read_settings(found[0][1]), source=str(found[0][1]))
    if (path / RECORD).is_file():
        try:
            record = json.loads((path / RECORD).read_text())
        except ValueError:
            return None
        values = {n: v for n, v in record.get("deck_defaults", {}).items() if v is not None}
        values.update(record.get("variables", {}))
        return {"variables": values, "box": None, "box_step": None, "atoms": None,
                "source": str(path / RECORD)}
    return None


# variables whose values differ between the logs of one run (resume) or that are not settings
NOT_SETTINGS = ("resume",)


def setting_differences(first, other, ignore=()):
    """What differs between two runs' settings (run_settings), in words: "seed 1 -> 2",
    "atoms 252 -> 322", the box; only what both say is compared."""
    found = []
    a, b = first["variables"], other["variables"]
    for name in sorted(set(a) & set(b)):
        if name not in ignore and name not in NOT_SETTINGS and not same_value(a[name], b[name]):
            found.append(f"{name} {a[name]} -> {b[name]}")
    if first.get("atoms") is not None and other.get("atoms") is not None \
            and first["atoms"] != other["atoms"]:
        found.append(f"atoms {first['atoms']} -> {other['atoms']}")
    if first.get("box") and other.get("box") and first.get("box_step") == other.get("box_step") \
            and not boxes_agree(first["box"], other["box"]):
        found.append(f"box {box_text(first['box'])} -> {box_text(other['box'])}")
    return found


def boxes_agree(a, b, tolerance=1e-5):
    """Two boxes' bounds alike to the digits a log prints them with (7)."""
    scale = max(1.0, *(abs(v) for v in a), *(abs(v) for v in b))
    return len(a) == len(b) and all(abs(x - y) <= tolerance * scale for x, y in zip(a, b))


def box_text(bounds):
    """(xlo ylo zlo) to (xhi yhi zhi) as LAMMPS prints a box."""
    half = len(bounds) // 2
    return (f"({' '.join(f'{v:.6g}' for v in bounds[:half])}) to "
            f"({' '.join(f'{v:.6g}' for v in bounds[half:])})")


def run_of(path):
    """Where the settings of the run of a file come from: a dump's folder (its logs, its
    sample.json), a log itself, a folder itself."""
    path = pathlib.Path(path)
    if path.is_dir():
        return path
    with open(path, "rb") as handle:
        head = handle.read(16)
    # a dump (ITEM: ...) or a fix ave/time file (# ...) is of the run of its folder
    return path.parent if head.startswith((b"ITEM: ", b"# ")) else path


def check_same_run(files):
    """files: [(option, path)] of files that must be of one run (the first is the reference: the
    atom dump, a run's folder). InputError naming the first file of another run and what
    differs, where their logs (or records) say; files in one folder are taken as one run's."""
    reference, seen = None, set()
    for option, path in files:
        source = run_of(path)
        if source.resolve() in seen:
            continue
        seen.add(source.resolve())
        settings = run_settings(source)
        if settings is None:
            continue
        if reference is None:
            reference = (option, path, settings)
            continue
        found = setting_differences(reference[2], settings)
        if found:
            first = f"{reference[0]} {reference[1]}" if reference[0] else str(reference[1])
            this = f"{option} {path}" if option else str(path)
            raise InputError(f"{this} is of another run than {first}: "
                             f"{', '.join(found)} (from {reference[2]['source']} and "
                             f"{settings['source']})")


def check_log_fits_dump(option, log, atom_dump):
    """InputError when the log (or sample folder) `log` given with `option` is of another run
    than the atom dump: the box it created, or its atom count, is not the dump's at the log's
    first step (another ply size); files in one folder are not compared."""
    if run_of(log).resolve() == run_of(atom_dump).resolve():
        return
    settings = run_settings(log)
    if not settings or settings["box_step"] is None:
        return
    try:
        snapshot, box = dump.snapshot_at(atom_dump, settings["box_step"], box=True)
    except InputError:
        return    # the dump lacks that step: nothing to compare
    found = []
    if settings["box"] and box and not boxes_agree(settings["box"], box):
        found.append(f"box {box_text(box)} there, {box_text(settings['box'])} in the log")
    if settings["atoms"] is not None and len(snapshot[2]) != settings["atoms"]:
        found.append(f"{len(snapshot[2])} atoms there, {settings['atoms']} in the log")
    if found:
        raise InputError(f"{option} {log} is of another run than {atom_dump} (step "
                         f"{settings['box_step']}: {'; '.join(found)})")
