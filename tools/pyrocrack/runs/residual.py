"""The residual stiffness of a run's damaged ply (`pyrocrack residual`, docs/residual.md).

Each restart file of a run of the flagship deck (examples/pyrolysis/in.pyrolysis) is relaxed and
probed by examples/residual/in.residual in a work folder of its own, OUT/step-<S>, whose log is
kept; its `residual:` lines give the state A (the settled damage at the restart's load) and the
ply's tangent moduli E_x/E0 and G/G0. The run's log (or a sample folder's joined record) gives
eps/eps_c, eps and stretch at the restart's step; the spring stiffness k comes from the sample's
record or the log.

A probe whose settings, restart file and deck are those of a finished probe in its work folder is
not run again (its record `residual.json` says what ran).
"""
import dataclasses
import hashlib
import json
import math
import pathlib
import re
import struct
import subprocess
import time

import numpy as np

from .. import InputError
from ..io import logfile
from ..io.text import read_lines, read_text
from . import ensemble, sample

# the deck, in this checkout (an installed package has none: --deck)
DECK = pathlib.Path(__file__).resolve().parents[3] / "examples" / "residual" / "in.residual"
DEFAULT_K = 100.0
RECORD = "residual.json"

# the table: the columns asked for, then the rest of what the deck and the log say
COLUMNS = ["step", "eps/eps_c", "E_x/E0", "G/G0", "open", "closed", "porosity", "Nseg_t/l",
           "delaminated", "load", "settling_broke"]
EXTRA = ["eps", "stretch", "E_x", "G", "broken", "Nseg_rule_t/l", "stress"]

# LAMMPS's restart header (src/lmprestart.h, write_restart.cpp): the magic string, the endian
# and format ints, then (flag, value) items in this order up to the timestep
MAGIC = b"LammpS RestartT\0"
VERSION, SMALLINT, TAGINT, BIGINT, UNITS, NTIMESTEP, IMAGEINT = 0, 1, 2, 3, 4, 5, 48


class ProbeError(InputError):
    """The deck failed on one restart file (an ERROR line, or LAMMPS did not run)."""


def restart_step(path):
    """The timestep written into a LAMMPS restart file (its header)."""
    path = pathlib.Path(path)
    try:
        with open(path, "rb") as handle:
            head = handle.read(4096)
    except OSError as error:
        raise InputError(f"{path}: {error.strerror}") from None
    if not head.startswith(MAGIC) or len(head) < len(MAGIC) + 8:
        raise InputError(f"{path}: not a LAMMPS restart file")
    order = "<" if struct.unpack_from("<i", head, len(MAGIC))[0] == 1 else ">"
    at, bigint = len(MAGIC) + 8, 8
    try:
        while True:
            flag, value = struct.unpack_from(order + "ii", head, at)
            if flag in (VERSION, UNITS):
                at += 8 + value
            elif flag in (SMALLINT, TAGINT, IMAGEINT):
                at += 8
            elif flag == BIGINT:
                bigint, at = value, at + 8
            elif flag == NTIMESTEP:
                return struct.unpack_from(order + ("q" if bigint == 8 else "i"), head, at + 4)[0]
            else:
                raise struct.error(f"item {flag} before the timestep")
    except struct.error:
        raise InputError(f"{path}: a LAMMPS restart file whose header this reader does not "
                         "know (no timestep in it)") from None


def find_restarts(inputs):
    """(run folder, [(step, path), ...] by step) of a run folder (its name.<step>.restart files)
    or of restart files (their steps from their headers; the run folder is the first one's)."""
    paths = [pathlib.Path(p) for p in inputs]
    folders = [p for p in paths if p.is_dir()]
    if folders:
        if len(paths) > 1:
            raise InputError("give one run folder, or restart files, not both or several "
                             "folders")
        found = sample.restarts(paths[0])
        if not found:
            raise InputError(f"{paths[0]}: no restart files (name.<step>.restart)")
        return paths[0], found
    missing = [str(p) for p in paths if not p.exists()]
    if missing:
        raise InputError(f"no such file or folder: {', '.join(missing)}")
    found = sorted((restart_step(p), p) for p in paths)
    twice = sorted({s for s, _ in found if [t for t, _ in found].count(s) > 1})
    if twice:
        raise InputError(f"restart files of the same step {', '.join(map(str, twice))}")
    return paths[0].parent, found


@dataclasses.dataclass
class Run:
    """What the run's log and record say: its thermo record and the spring stiffness k."""
    folder: pathlib.Path
    record: dict
    k: float
    k_from: str

    def at(self, step):
        """{eps/eps_c, eps, stretch} at `step`, between two thermo rows in proportion (the deck
        loads linearly); stretch 0 for a log without it (the pyrolysis before the tension
        loading)."""
        steps = self.record.get("Step", [])
        if "eps/eps_c" not in self.record:
            raise InputError(f"{self.folder}: its log has no thermo column eps/eps_c")
        if not len(steps) or not steps[0] <= step <= steps[-1]:
            span = f"steps {steps[0]:.0f} to {steps[-1]:.0f}" if len(steps) else "no rows"
            raise InputError(f"{self.folder}: its thermo record ({span}) does not reach the "
                             f"restart's step {step}")
        values = {}
        for name in ("eps/eps_c", "eps", "stretch"):
            column = self.record.get(name)
            values[name] = 0.0 if column is None else float(np.interp(step, steps, column))
        return values


def logs_of(log):
    """The logs of a run: a sample folder's (first log and resumes) or one log file."""
    log = pathlib.Path(log)
    if log.is_dir():
        found = [path for _, path in sample.logs(log)]
        if not found:
            raise InputError(f"{log}: no log.lammps")
        return found
    if not log.exists():
        raise InputError(f"{log}: no such log")
    return [log]


def spring_stiffness(folder, logs):
    """(k, where from): the sample's record (-var k of ensemble), else the deck's matrix spring
    line as the log echoes it after substitution (`bond_coeff 1 spring K ...`: what ran, a -var
    k included), else the record's or the log's `variable k index V` (the deck's default), else
    100."""
    record, defaults = pathlib.Path(folder) / sample.RECORD, {}
    if record.exists():
        try:
            made = json.loads(record.read_text())
        except ValueError:
            raise InputError(f"{record} is garbled") from None
        if "k" in made.get("variables", {}):
            return float(made["variables"]["k"]), f"{record} (-var k)"
        defaults = made.get("deck_defaults", {})
    number = r"([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)"
    default = None
    for log in logs:
        for line in read_lines(log):
            coeff = re.match(r"bond_coeff\s+1\s+spring\s+" + number + r"\s", line)
            if coeff:
                return float(coeff.group(1)), f"{log} (bond_coeff 1 spring)"
            index = re.match(r"variable\s+k\s+index\s+" + number + r"\s*(#|$)", line)
            if index and default is None:
                default = float(index.group(1)), f"{log} (variable k)"
    if defaults.get("k") is not None:
        return float(defaults["k"]), f"{record} (the deck's default)"
    return default or (DEFAULT_K, "the default")


def read_run(folder, log=None, k=None):
    """The Run of a run folder (or of `log`: a log or a sample folder)."""
    logs = logs_of(log if log is not None else folder)
    record = logfile.read_record(logs)
    if k is None:
        made = log if log is not None and pathlib.Path(log).is_dir() else folder
        k, where = spring_stiffness(made, logs)
    else:
        where = "--k"
    return Run(pathlib.Path(folder), record, k, where)


def select(restarts, run, steps=None, strains=None):
    """The restart files asked for: those of `steps`, or the nearest in eps/eps_c to each of
    `strains`, or all."""
    if steps and strains:
        raise InputError("--steps or --strains, not both")
    have = {step: path for step, path in restarts}
    if steps:
        missing = [s for s in steps if s not in have]
        if missing:
            raise InputError(f"no restart file of step {', '.join(map(str, missing))} (have: "
                             f"{' '.join(map(str, sorted(have)))})")
        return [(s, have[s]) for s in sorted(set(steps))]
    if strains:
        chosen = set()
        at = {step: run.at(step)["eps/eps_c"] for step in have}
        for strain in strains:
            chosen.add(min(have, key=lambda s: (abs(at[s] - strain), s)))
        return [(s, have[s]) for s in sorted(chosen)]
    return list(restarts)


def parse_log(path):
    """The deck's results from its log: {name: value} of the `residual:` lines (state A,
    stretch, shear), and the deck's WARNING lines. Missing lines: the keys are missing."""
    values, warnings = {}, []
    for line in read_lines(path):
        if line.startswith("WARNING: in.residual:"):
            warnings.append(line)
        match = re.match(r"residual: (state A|stretch|shear): (.*)$", line)
        if not match:
            continue
        words = match.group(2).split()
        for name, value in zip(words[::2], words[1::2]):
            try:
                values[name] = float(value)
            except ValueError:
                raise InputError(f"{path}: garbled residual line: {line}") from None
    return values, warnings


def complete(values):
    return all(name in values for name in ("step", "E_x/E0", "G/G0", "load", "settling_broke"))


def sha256(path):
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def command(lmp, deck, restart, variables, nprocs):
    cmd = [] if nprocs <= 1 else ["mpirun", "-np", str(nprocs), "--oversubscribe"]
    cmd += [lmp, "-in", str(pathlib.Path(deck).resolve()), "-log", "log.lammps",
            "-screen", "none", "-var", "restart", str(pathlib.Path(restart).resolve())]
    for name, value in variables.items():
        cmd += ["-var", name, repr(float(value)) if isinstance(value, float) else str(value)]
    return cmd


@dataclasses.dataclass
class Probe:
    step: int
    restart: pathlib.Path
    log: pathlib.Path
    values: dict
    warnings: list
    outcome: str        # "ran" or "reused"
    seconds: float = 0.0


# the deck's stages, each ended by its `residual:` line (the value parse_log then has)
STAGES = (("settling", "settling_broke"), ("stretch probe", "E_x/E0"), ("shear probe", "G/G0"))


def stage(log, row):
    """How far a running probe is, from its log: its stage (settling, stretch probe, shear
    probe), and minimize's step and force norm from the last thermo row (None: no row yet)."""
    try:
        values, _ = parse_log(log)
    except (OSError, InputError):    # not written yet, or written as it is read
        values = {}
    text = next((name for name, done in STAGES if done not in values), "done")
    if row and "Step" in row:
        text += f", step {row['Step']:.0f}"
        if "Fnorm" in row:
            text += f", fnorm {row['Fnorm']:.3g}"
    return text


def probe(lmp, deck, step, restart, workdir, variables, nprocs=1, rerun=False,
          progress=lambda text: None):
    """Run the deck on one restart file in workdir (or reuse the finished probe there of the
    same settings); a ProbeError names the restart and the deck's ERROR line. While it runs,
    progress(text) is passed its stage (`stage`) every ensemble.POLL_SECONDS."""
    workdir = pathlib.Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    log = workdir / "log.lammps"
    record = {"restart": str(pathlib.Path(restart).resolve()),
              "restart_sha256": sha256(restart), "deck": str(pathlib.Path(deck).resolve()),
              "deck_sha256": sha256(deck), "variables": {n: str(v) for n, v in
                                                         variables.items()},
              "ranks": nprocs}
    saved = workdir / RECORD
    if not rerun and saved.exists() and log.exists():
        try:
            same = json.loads(saved.read_text()) == record
        except ValueError:
            same = False
        if same:
            values, warnings = parse_log(log)
            if complete(values):
                return Probe(step, pathlib.Path(restart), log, values, warnings, "reused")
    saved.unlink(missing_ok=True)
    cmd = command(lmp, deck, restart, variables, nprocs)
    start = time.monotonic()
    try:
        code, last = ensemble.run_lammps(cmd, workdir, log.name,
                                         lambda row: progress(stage(log, row)), subprocess.Popen)
    except OSError as error:
        raise InputError(f"cannot run {cmd[0]}: {error.strerror}") from None
    seconds = time.monotonic() - start
    if code != 0:
        reason = sample.error_line(log) or last or "no ERROR line in the log"
        raise ProbeError(f"{restart}: exit code {code}: {reason} (log: {log})")
    values, warnings = parse_log(log)
    if not complete(values):
        raise ProbeError(f"{restart}: the deck ended without its residual lines (log: {log}; "
                         f"is {deck} examples/residual/in.residual?)")
    saved.write_text(json.dumps(record, indent=1) + "\n")
    return Probe(step, pathlib.Path(restart), log, values, warnings, "ran", seconds)


def row(found, run):
    """One row of the table: the deck's values and the log's eps/eps_c, eps and stretch."""
    values = dict(found.values)
    values.update(run.at(found.step))
    values["step"] = found.step
    values["restart"] = str(found.restart)
    return values


def write_csv(path, rows):
    """The table, comma-separated with a header line (as `curves --csv`)."""
    names = COLUMNS + EXTRA + ["restart"]
    lines = [",".join(names)]
    for r in rows:
        lines.append(",".join(str(r.get(n, "")) if n == "restart" else
                              (f"{r[n]:.0f}" if n in ("step", "settling_broke", "broken")
                               else f"{r.get(n, math.nan):.10g}") for n in names))
    pathlib.Path(path).write_text("\n".join(lines) + "\n")


def format_table(rows):
    """The table for the terminal: the asked-for columns, aligned."""
    cells = [COLUMNS] + [[f"{r[n]:.0f}" if n in ("step", "settling_broke") else f"{r[n]:.5g}"
                          for n in COLUMNS] for r in rows]
    widths = [max(len(c[i]) for c in cells) for i in range(len(COLUMNS))]
    return [" ".join(c.rjust(w) for c, w in zip(line, widths)) for line in cells]


def deck_variables(run, step, probe_strain=None, ftol=None, maxiter=None):
    """The deck's -var values for one restart: its stretch and k, and the options given."""
    variables = {"stretch": run.at(step)["stretch"], "k": run.k}
    if probe_strain is not None:
        variables["probe"] = probe_strain
    if ftol is not None:
        variables["ftol"] = ftol
    if maxiter is not None:
        variables["maxiter"] = maxiter
    return variables


def check_options(nprocs=1, k=None, probe_strain=None, ftol=None, maxiter=None):
    """The options, before any probe runs: each error names the option (a --k -5 was a minimize
    force tolerance error, a --probe=0 a "Divide by 0" of the deck, and a --maxiter 0 wrote an
    unsettled state's numbers with exit code 0)."""
    if nprocs < 1:
        raise InputError(f"--np must be 1 or more, not {nprocs}")
    if k is not None and not (k > 0 and math.isfinite(k)):
        raise InputError(f"--k must be above 0 (the matrix springs' stiffness), not {k:g}")
    if probe_strain is not None and not (probe_strain != 0 and math.isfinite(probe_strain)):
        raise InputError(f"--probe must be a strain other than 0 (the deck's is -1e-6), not "
                         f"{probe_strain:g}")
    if ftol is not None and not (ftol > 0 and math.isfinite(ftol)):
        raise InputError(f"--ftol must be above 0, not {ftol:g}")
    if maxiter is not None and maxiter < 1:
        raise InputError(f"--maxiter must be 1 or more, not {maxiter} (minimize's iteration "
                         "limit; the deck's is 200000)")


def check_deck(deck):
    deck = pathlib.Path(deck)
    if not deck.exists():
        raise InputError(f"no deck {deck}: give examples/residual/in.residual of a PYROCRACK "
                         "checkout with --deck")
    if "residual:" not in read_text(deck):
        raise InputError(f"{deck} does not print residual: lines (examples/residual/in.residual?)")
    return deck
