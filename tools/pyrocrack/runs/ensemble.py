"""Run a deck over many disorder samples (seeds), each in its folder <out>/seed-<S> (sample.py).

A finished sample is skipped, an interrupted one resumed from its newest whole restart file
with one continuous record (sample.py), one made by other settings refused (its sample.json
records the deck's SHA-256, the variables, the LAMMPS version and the SHA-256 of the LAMMPS
library and of the plugin files),
and a failed one reported without stopping the others.

The deck's part (examples/pyrolysis/in.pyrolysis keeps it): it takes `-var seed S`, continues
from `-var resume FILE` when that is a restart file (`run N upto`), and writes restart files
named name.<step>.restart into the folder it runs in.
"""
import concurrent.futures
import functools
import hashlib
import json
import os
import pathlib
import re
import shlex
import signal
import subprocess
import sys
import tempfile
import threading
import time
import typing

from .. import InputError
from ..io import logfile
from ..io.text import read_text
from . import sample


class SampleError(Exception):
    """A sample that was 'refused' or 'failed' (its outcome), and why, in one line."""

    def __init__(self, outcome, reason):
        super().__init__(f"{outcome}: {reason}")
        self.outcome = outcome


def parse_seeds(text):
    """'1-9' or '1,4,7' or '3' -> list of ints; a range from high to low, a seed given twice or
    none at all is an error (it would run nothing, or one sample twice, and say it ran)."""
    seeds = []
    try:
        for part in text.split(","):
            low, _, high = part.partition("-")
            low, high = int(low), int(high or low)
            if high < low:
                raise InputError(f"--seeds {text}: the range {part} runs backwards (write "
                                 f"{high}-{low})")
            seeds.extend(range(low, high + 1))
    except ValueError:
        raise InputError(f"--seeds {text}: expected e.g. 1-9 or 1,5,8") from None
    twice = sorted({s for s in seeds if seeds.count(s) > 1})
    if twice:
        raise InputError(f"--seeds {text}: seed {', '.join(map(str, twice))} given twice")
    if min(seeds) < 1:
        # LAMMPS's random seeds are positive: seed 0 failed once per sample
        raise InputError(f"--seeds {text}: seeds are 1 or more (LAMMPS takes positive seeds)")
    return seeds


def parse_variables(pairs):
    """--var NAME=VALUE ... -> {NAME: VALUE}; a name given twice is an error (`--var nx=30
    nx=40` kept the last without a word)."""
    wrong = [v for v in pairs if "=" not in v or not v.split("=", 1)[0]]
    if wrong:
        raise InputError(f"--var takes NAME=VALUE, not {' '.join(wrong)}")
    variables = {}
    for pair in pairs:
        name, value = pair.split("=", 1)
        if name in variables:
            raise InputError(f"--var {name} given twice ({name}={variables[name]}, "
                             f"{name}={value})")
        variables[name] = value
    return variables


def check_out(out):
    """The samples' folder: a file of that name is refused before anything runs (it failed
    once per sample)."""
    path = pathlib.Path(out)
    for above in [path, *path.parents]:
        if above.exists():
            if not above.is_dir():
                raise InputError(f"--out {out}: {above} is a file, not a folder")
            if not os.access(above, os.W_OK | os.X_OK):
                raise InputError(f"--out {out}: {above} is not writable")
            return


def mpi_env():
    env = dict(os.environ)
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    return env


def sha256(path):
    return hashlib.sha256(pathlib.Path(path).read_bytes()).hexdigest()


# LAMMPS's `shell` runs this in /bin/sh, whose parent is the LAMMPS process: its memory map names
# the shared libraries it runs on (the quotes keep LAMMPS from substituting $P)
MAPS_DECK = 'shell "cat /proc/$PPID/maps"\n'


def lammps_version(lmp):
    """What identifies the program that runs the samples: the LAMMPS banner, the SHA-256 of the
    LAMMPS library the binary runs on (where /proc tells it: the styles compiled into LAMMPS are
    in it) and of the files in each folder it loads plugins from (the package's plugin and its
    styles)."""
    with tempfile.NamedTemporaryFile("w", suffix=".maps.in") as deck:
        deck.write(MAPS_DECK if os.path.isdir("/proc/self") else "")
        deck.flush()
        try:
            result = subprocess.run([lmp, "-in", deck.name, "-log", "none"], env=mpi_env(),
                                    capture_output=True, text=True)
        except OSError as error:
            raise InputError(f"cannot run {lmp}: {error.strerror}") from None
    banner = re.search(r"^LAMMPS \(.*\)$", result.stdout, re.M)
    if result.returncode != 0 or not banner:
        last = (result.stdout + result.stderr).strip().splitlines() or ["no output"]
        raise InputError(f"{lmp} is no working LAMMPS: {last[-1]}")
    plugins = {}
    for folder in re.findall(r"^Loaded [1-9]\d* plugins? from (.+)$", result.stdout, re.M):
        for path in sorted(pathlib.Path(folder).glob("*.so")):
            plugins[path.name] = sha256(path)
    libraries = sorted(set(re.findall(r"\s(/\S*/liblammps[^/\s]*\.so[^/\s]*)$", result.stdout,
                                      re.M)))
    return {"lammps": banner.group(0), "plugins": plugins,
            "lammps_library": {pathlib.Path(p).name: sha256(p) for p in libraries}}


def deck_code(text):
    """The deck's lines as LAMMPS reads them: comments (from a # outside quotes) and blank lines
    left out, runs of blanks outside quotes made one, so that a comment does not change it."""
    lines = []
    # a triple-quoted string spans lines and is one word of its command (LAMMPS's rule): join it
    # to its command's line, so that its lines are not read as commands of their own
    text = re.sub(r'"""(.*?)"""', lambda m: '"""' + m.group(1).replace("\n", "\\n") + '"""', text,
                  flags=re.S)
    for line in text.splitlines():
        kept, quote, blank = [], None, False
        for char in line:
            if quote:
                kept.append(char)
                quote = None if char == quote else quote
            elif char == "#":
                break
            elif char.isspace():
                blank = bool(kept)
            else:
                if blank:
                    kept.append(" ")
                blank = False
                kept.append(char)
                quote = char if char in "'\"" else None
        if kept:
            lines.append("".join(kept))
    return lines


def deck_defaults(text):
    """{name: first value} of the deck's `variable NAME index VALUE ...` lines (None when it
    gives no value): what a sample gets for a variable that no -var sets."""
    found = {}
    for line in deck_code(text):
        words = line.split()
        if len(words) >= 3 and words[0] == "variable" and words[2] == "index":
            found.setdefault(words[1], words[3] if len(words) > 3 else None)
    return found


def record_of(deck, seed, variables, version):
    text = read_text(deck)
    code = "\n".join(deck_code(text)) + "\n"
    return {"deck": str(pathlib.Path(deck).resolve()), "deck_sha256": sha256(deck),
            "deck_code_sha256": hashlib.sha256(code.encode()).hexdigest(),
            "deck_defaults": deck_defaults(text),
            "variables": {"seed": str(seed), **{k: str(v) for k, v in variables.items()}},
            **version}


same_value = sample.same_value


def settings(old, new, same_deck):
    """The variables each record's sample ran with, the deck's defaults included, as
    {name: (value, from the deck)}. A record written before the defaults were recorded takes
    those of the deck now when the deck is the same; otherwise both compare as given."""
    def effective(record, defaults):
        values = {n: (v, True) for n, v in defaults.items() if v is not None}
        values.update({n: (v, False) for n, v in record.get("variables", {}).items()})
        return values
    if "deck_defaults" in old or same_deck:
        return (effective(old, old.get("deck_defaults", new.get("deck_defaults", {}))),
                effective(new, new.get("deck_defaults", {})))
    return effective(old, {}), effective(new, {})


def differences(old, new):
    """What differs between two records, in words (the deck's path may change; its comments,
    and a variable given with the deck's default value or as another spelling of the same
    number, are no difference)."""
    found = []
    if "deck_code_sha256" in old and "deck_code_sha256" in new:
        same_deck = old["deck_code_sha256"] == new["deck_code_sha256"]
    else:    # a record made before the deck's code was hashed
        same_deck = old.get("deck_sha256") == new.get("deck_sha256")
    if not same_deck:
        found.append(f"the deck changed ({old.get('deck')} had SHA-256 "
                     f"{str(old.get('deck_sha256'))[:12]}, now {str(new.get('deck_sha256'))[:12]})")
    before, now = settings(old, new, same_deck)

    def shown(entry):
        if entry is None:
            return "(unset)"
        return f"{entry[0]} (the deck's)" if entry[1] else entry[0]

    for name in sorted(set(before) | set(now)):
        a, b = before.get(name), now.get(name)
        if a is None or b is None or not same_value(a[0], b[0]):
            found.append(f"-var {name} {shown(a)} -> {shown(b)}")
    if old.get("lammps") != new.get("lammps"):
        found.append(f"{old.get('lammps')} -> {new.get('lammps')}")
    plugins = old.get("plugins", {}), new.get("plugins", {})
    changed = sorted(n for n in set(plugins[0]) | set(plugins[1])
                     if plugins[0].get(n) != plugins[1].get(n))
    if changed:
        found.append(f"the package's build changed ({', '.join(changed)})")
    # records written before the library was recorded are not refused for lacking it
    if "lammps_library" in old and old["lammps_library"] != new.get("lammps_library"):
        names = sorted(set(old["lammps_library"]) | set(new.get("lammps_library", {})))
        found.append(f"the LAMMPS library changed ({', '.join(names)}; with the styles compiled "
                     "in, a rebuilt package)")
    return found


def check_record(folder, record, adopt, retry=False):
    """The record of what made the sample: the folder's, or `record` written for a new sample
    (or, with retry, for a failed one made by other settings, started afresh). SampleError
    when the folder's is another one."""
    path = folder / sample.RECORD
    if path.exists():
        try:
            old = json.loads(path.read_text())
        except ValueError:
            raise SampleError("refused", f"{path} is garbled; delete {folder} to rerun "
                              "it") from None
        found = differences(old, record)
        if not found:
            return old
        failed = sample.status(folder)[0] == "failed"
        if failed and retry:
            start_afresh(folder)
            path.write_text(json.dumps(record, indent=1) + "\n")
            return record
        hint = (" It failed: --retry starts it afresh with these settings." if failed else "")
        raise SampleError("refused", f"made with other settings: {'; '.join(found)}. "
                          f"Delete {folder} to rerun it, or use another --out.{hint}")
    if any(p.name != sample.LOCK for p in folder.iterdir()) and not adopt:
        raise SampleError("refused", f"{folder} holds files but no {sample.RECORD} (made by "
                          "in.partition or an older pyrocrack?); --adopt takes it as made by "
                          "these settings")
    path.write_text(json.dumps(record, indent=1) + "\n")
    return record


FAILED_LOG = "log.failed.lammps"


def start_afresh(folder):
    """Before a failed sample is retried with other settings: its last log is kept as
    log.failed.lammps (the readers do not take it), the other logs, dumps, dump parts and
    restart files of its tries are removed."""
    found = sample.logs(folder)
    if found:
        os.replace(found[-1][1], folder / FAILED_LOG)
    sample.clear_resumes(folder)
    for path in [*sample.dump_files(folder), folder / sample.FIRST_LOG, folder / sample.FAILED]:
        path.unlink(missing_ok=True)


def sample_command(lmp, deck, seed, variables, nprocs, resume, log):
    cmd = [] if nprocs <= 1 else ["mpirun", "-np", str(nprocs), "--oversubscribe"]
    cmd += [lmp, "-in", str(pathlib.Path(deck).resolve()), "-var", "seed", str(seed),
            "-log", log, "-screen", "none"]
    for name, value in variables.items():
        cmd += ["-var", name, str(value)]
    if resume is not None:
        cmd += ["-var", "resume", resume]
    return cmd


def latest_row(log):
    """The last thermo row of a log being written, or None."""
    try:
        runs = logfile.read_thermo(log)
    except (OSError, InputError):
        return None
    return {c: v[-1] for c, v in runs[-1].items()} if runs else None


POLL_SECONDS = 1.0    # how often the progress reads the running sample's log


class Cancelled(BaseException):
    """The runner is stopping (a signal or Ctrl-C reached it while samples ran in worker
    threads): the sample's LAMMPS was stopped, the sample stays resumable."""


def run_lammps(cmd, folder, log, progress, popen, cancel=None):
    """Run LAMMPS; while it runs, pass the last row of its log to progress(row).
    Returns the exit code and the last line LAMMPS or mpirun wrote to stderr. When the event
    `cancel` is set (by the thread that took a signal), LAMMPS is stopped and Cancelled raised."""
    with tempfile.TemporaryFile() as stderr:
        process = popen(cmd, cwd=folder, env=mpi_env(), stdout=subprocess.DEVNULL,
                        stderr=stderr)
        try:
            while True:
                try:
                    code = process.wait(timeout=POLL_SECONDS)
                    break
                except subprocess.TimeoutExpired:
                    if cancel is not None and cancel.is_set():
                        raise Cancelled() from None
                    progress(latest_row(folder / log))
        except BaseException:
            process.kill()    # an interrupted runner leaves no LAMMPS behind
            process.wait()
            raise
        stderr.seek(0)
        lines = stderr.read().decode(errors="replace").strip().splitlines()
    return code, lines[-1] if lines else ""


def exit_status(code):
    """'exit code 1', or for a process a signal ended (Popen's negative code) 'killed by signal 9
    (SIGKILL)'."""
    if code >= 0:
        return f"exit code {code}"
    try:
        return f"killed by signal {-code} ({signal.Signals(-code).name})"
    except ValueError:
        return f"killed by signal {-code}"


def run_sample(lmp, deck, seed, out, variables=None, nprocs=1, version=None,
               popen=subprocess.Popen, progress=lambda row: None, adopt=False, retry=False,
               cancel=None):
    """Run, resume or skip one sample; returns 'skipped', 'resumed' or 'ran'.
    SampleError when it was refused or failed. A sample is continued with the variables its
    record names (the same settings, perhaps spelled otherwise: 200 for 200.0)."""
    variables = variables or {}
    folder = pathlib.Path(out) / f"seed-{seed}"
    folder.mkdir(parents=True, exist_ok=True)
    try:
        with sample.Lock(folder):
            return _run_locked_sample(lmp, deck, seed, folder, variables, nprocs, version, popen,
                                      progress, adopt, retry, cancel)
    except sample.Busy as busy:
        raise SampleError("refused", str(busy)) from None


def _run_locked_sample(lmp, deck, seed, folder, variables, nprocs, version, popen, progress,
                       adopt, retry, cancel):
    record = record_of(deck, seed, variables, version or lammps_version(lmp))
    made = check_record(folder, record, adopt, retry)
    variables = {k: v for k, v in made.get("variables", {}).items() if k != "seed"}
    if (folder / sample.FINISHED).exists():
        return "skipped"
    (folder / sample.FAILED).unlink(missing_ok=True)
    start = sample.resume_point(folder)
    if start is None:
        sample.clear_resumes(folder)
        log, resume = sample.FIRST_LOG, None
    else:
        step, restart = start
        sample.prepare_resume(folder, step)
        log, resume = sample.resumed_log(step), restart.name
    cmd = sample_command(lmp, deck, seed, variables, nprocs, resume, log)
    code, stderr = run_lammps(cmd, folder, log, progress, popen, cancel)
    if code != 0:
        reason = sample.error_line(folder / log) or stderr or "no ERROR line in the log"
        why = f"{exit_status(code)}: {reason} (log: {folder / log})"
        (folder / sample.FAILED).write_text(why + "\n")
        raise SampleError("failed", why)
    sample.join_dumps(folder)
    (folder / sample.FINISHED).write_text(shlex.join(cmd) + "\n")
    return "ran" if resume is None else "resumed"


def index_variables(deck):
    """The names the deck defines with `variable NAME index ...`: the ones `lmp -var NAME VALUE`
    sets (LAMMPS skips an index variable's line when -var defined it)."""
    return set(deck_defaults(read_text(deck)))


# the variables the runner itself passes: each sample's seed, and the restart file to resume from
RUNNER_VARIABLES = {
    "seed": "the runner passes each sample's seed from --seeds (-var seed S); give --seeds "
            "instead",
    "resume": "the runner passes it itself when it resumes an interrupted sample (its newest "
              "whole restart file)",
}


def check_variables(deck, variables):
    """A --var the deck does not define as an index variable would be defined by lmp -var and
    then never read: LAMMPS says nothing, and the sample would run with the deck's value. The
    runner's own variables (seed, resume) are refused: a --var seed=5 was recorded in
    sample.json while LAMMPS ran the seed of --seeds (issue 28, item 6)."""
    for name, why in RUNNER_VARIABLES.items():
        if name in variables:
            raise InputError(f"--var {name}={variables[name]}: {why}")
    known = index_variables(deck)
    unknown = sorted(set(variables) - known)
    if unknown:
        raise InputError(f"--var {', '.join(unknown)}: not an index variable of {deck} (it has "
                         f"{' '.join(sorted(known)) or 'none'}); LAMMPS would ignore it")


class Stopped(BaseException):
    """SIGTERM or SIGHUP reached the runner: like Ctrl-C, it stops the running LAMMPS (the sample
    stays resumable) and the runner ends."""

    def __init__(self, signum):
        super().__init__(signum)
        self.signum = signum


class stopped_by_signals:
    """While the runner runs, SIGTERM and SIGHUP raise Stopped (Python's default for them ends
    the runner at once and leaves its LAMMPS running, writing the sample); on the way out it says
    which sample was interrupted and ends with 128 + the signal's number, as a shell would."""

    SIGNALS = (signal.SIGTERM, signal.SIGHUP)

    def __enter__(self):
        self.running = None    # what runs, in words ('seed 4', or 'm=2 seed 4, m=2 seed 5')
        self.previous = {}
        for number in self.SIGNALS:
            self.previous[number] = signal.signal(number, self._raise)
        return self

    @staticmethod
    def _raise(number, frame):
        raise Stopped(number)

    def __exit__(self, kind, error, trace):
        for number, handler in self.previous.items():
            signal.signal(number, handler)
        if isinstance(error, Stopped):
            name = signal.Signals(error.signum).name
            where = f"{self.running} interrupted (rerun the command to resume it)" \
                if self.running else "nothing was running"
            print(f"pyrocrack ensemble: stopped by {name}: {where}", file=sys.stderr, flush=True)
            raise SystemExit(128 + error.signum)
        return False


# without a terminal for the bar: how often a line says how far the running sample is
PLAIN_SECONDS = 60.0


def strain_text(row):
    return f", eps/eps_c {row['eps/eps_c']:.3g}" if "eps/eps_c" in row else ""


def row_text(row):
    return f"step {row['Step']:.0f}{strain_text(row)}"


class Planned(typing.NamedTuple):
    """One sample of a run of the ensemble: its key in the outcome (the seed, or (value, seed)
    in a sweep), its name in the runner's lines, its ensemble folder and variables."""
    key: object
    label: str
    out: pathlib.Path
    variables: dict
    seed: int


def parse_sweep(text):
    """'m=2,4,10' -> ('m', ['2', '4', '10']): one deck variable over several values, an
    ensemble of the seeds for each."""
    name, _, values = text.partition("=")
    values = values.split(",") if values else []
    if not name or not values or not all(values):
        raise InputError(f"--sweep {text}: expected NAME=VALUE,VALUE,... (e.g. m=2,4,10)")
    twice = sorted({v for v in values if values.count(v) > 1})
    if twice:
        raise InputError(f"--sweep {text}: {', '.join(twice)} given twice")
    return name, values


def sweep_folder(out, name, value):
    """The ensemble of value v of the swept NAME: OUT/NAMEv (m=2,4 -> runs/m2, runs/m4), or OUT
    with {NAME} replaced by v where OUT names it (runs/m{m}-ny20 -> runs/m2-ny20)."""
    field = "{" + name + "}"
    if field in str(out):
        return pathlib.Path(str(out).replace(field, value))
    return pathlib.Path(out) / f"{name}{value}"


def plan(seeds, out, variables, sweep):
    """The samples in the order they start: every seed of the first swept value first."""
    if sweep is None:
        return [Planned(seed, f"seed {seed}", pathlib.Path(out), dict(variables), seed)
                for seed in seeds]
    name, values = sweep
    if name in variables:
        raise InputError(f"--sweep {name}: {name} is also given as --var {name}="
                         f"{variables[name]}")
    return [Planned((value, seed), f"{name}={value} seed {seed}", sweep_folder(out, name, value),
                    {**variables, name: value}, seed)
            for value in values for seed in seeds]


def run_planned(lmp, deck, planned, nprocs, version, popen, progress, adopt, retry, cancel=None):
    """One sample: (outcome, the runner's line for it, whether that line is an error's)."""
    try:
        outcome = run_sample(lmp, deck, planned.seed, planned.out, planned.variables, nprocs,
                             version, popen, progress, adopt, retry, cancel)
        return outcome, f"{planned.label}: {outcome}", False
    except SampleError as error:
        return error.outcome, f"{planned.label}: {error}", True
    except (InputError, OSError) as error:    # a garbled or unreadable file of it
        return "failed", f"{planned.label}: failed: {error}", True


def run_ensemble(lmp, deck, seeds, out, variables=None, nprocs=1, popen=subprocess.Popen,
                 adopt=False, bar_file=None, retry=False, jobs=1, sweep=None):
    """Run every seed (of every value of `sweep`, (NAME, [values])); returns {seed: 'ran',
    'resumed', 'skipped', 'refused' or 'failed'} ({(value, seed): ...} for a sweep).
    `jobs` samples run at a time. A progress bar over the samples (on a terminal) shows the
    running ones' step and eps/eps_c from their logs; a line per sample says what became of it.
    Where bar_file (default stderr) is no terminal, the bar is off and plain lines go there
    instead: one per finished sample ('pyrocrack ensemble: 3/9 samples done (elapsed 00:42)')
    and, every PLAIN_SECONDS, the running samples' step and eps/eps_c (with stdout redirected as
    well, a sample of hours said nothing until it ended)."""
    from tqdm import tqdm

    if not pathlib.Path(deck).is_file():
        raise InputError(f"{deck}: no such deck")
    if nprocs < 1:
        raise InputError(f"--np must be 1 or more, not {nprocs}")
    if jobs < 1:
        raise InputError(f"--jobs must be 1 or more, not {jobs}")
    variables = variables or {}
    planned = plan(seeds, out, variables, sweep)
    check_variables(deck, planned[0].variables)
    for folder in sorted({str(p.out) for p in planned}):
        check_out(folder)
    version = lammps_version(lmp)
    stream = bar_file or sys.stderr
    start = time.monotonic()

    def plain(text):
        elapsed = tqdm.format_interval(time.monotonic() - start)
        print(f"pyrocrack ensemble: {text} (elapsed {elapsed})", file=stream, flush=True)

    def run_one(sample_plan, progress, cancel=None):
        return run_planned(lmp, deck, sample_plan, nprocs, version, popen, progress, adopt,
                           retry, cancel)

    with tqdm(total=len(planned), unit="sample", file=stream, disable=None,
              dynamic_ncols=True) as bar, stopped_by_signals() as stop:
        runner = run_in_turn if jobs == 1 else functools.partial(run_at_once, jobs=jobs)
        return runner(planned, run_one, bar, plain, stop)


def report(bar, plain, outcome, line, is_error, done, total):
    bar.write(line, file=sys.stderr if is_error else sys.stdout)
    bar.update()
    if bar.disable:
        plain(f"{done}/{total} samples done")
    return outcome


def run_in_turn(planned, run_one, bar, plain, stop):
    """The samples one after the other, in this thread (where a signal's Stopped stops the
    running LAMMPS)."""
    outcome = {}
    for done, sample_plan in enumerate(planned, 1):
        stop.running = sample_plan.label
        said = [time.monotonic()]

        def progress(row):
            if not row:
                return
            if not bar.disable:
                bar.set_postfix_str(f"{sample_plan.label}: {row_text(row)}")
            elif time.monotonic() - said[0] >= PLAIN_SECONDS:
                said[0] = time.monotonic()
                plain(f"{sample_plan.label}: {row_text(row)}")
        bar.set_postfix_str(sample_plan.label)
        outcome[sample_plan.key] = report(bar, plain, *run_one(sample_plan, progress), done,
                                          len(planned))
    return outcome


class signals_noted:
    """While the workers run, SIGINT, SIGTERM and SIGHUP are only noted (`numbers`): raised in
    this thread at any bytecode, they could land inside concurrent.futures' locking and leave a
    future's lock held, so that its worker never finished (a hang, seen once in the tests)."""

    SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)

    def __enter__(self):
        self.numbers = []
        self.previous = {n: signal.signal(n, lambda n, frame: self.numbers.append(n))
                         for n in self.SIGNALS}
        return self

    def __exit__(self, *error):
        for number, handler in self.previous.items():
            signal.signal(number, handler)
        return False

    def raise_first(self):
        """The first signal as the runner takes it in turn: Ctrl-C, or Stopped."""
        if self.numbers[0] == signal.SIGINT:
            raise KeyboardInterrupt
        raise Stopped(self.numbers[0])


def run_at_once(planned, run_one, bar, plain, stop, jobs):
    """The samples `jobs` at a time in worker threads, each waiting for its LAMMPS. This thread
    reports them as they end and shows the running ones' progress; a signal or Ctrl-C sets
    `cancel`, each worker stops its LAMMPS within a poll (the samples stay resumable), and the
    signal is raised here once they have."""
    cancel = threading.Event()
    rows, lock = {}, threading.Lock()    # label -> the running sample's last row (None: started)

    def work(sample_plan):
        def progress(row):
            with lock:
                rows[sample_plan.label] = row
        if cancel.is_set():
            raise Cancelled()
        progress(None)
        try:
            return run_one(sample_plan, progress, cancel)
        finally:
            with lock:
                rows.pop(sample_plan.label, None)

    outcome, said = {}, time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool, signals_noted() as noted:
        pending = {pool.submit(work, p): p for p in planned}
        try:
            while pending and not noted.numbers:
                finished, _ = concurrent.futures.wait(pending, timeout=POLL_SECONDS,
                                                      return_when=concurrent.futures.FIRST_COMPLETED)
                for future in finished:
                    sample_plan = pending.pop(future)
                    outcome[sample_plan.key] = report(bar, plain, *future.result(),
                                                      len(outcome) + 1, len(planned))
                with lock:
                    running = dict(rows)
                stop.running = ", ".join(running)
                if not bar.disable:
                    bar.set_postfix_str("; ".join(f"{label}: {row_text(row)}" if row else label
                                                  for label, row in running.items()))
                elif time.monotonic() - said >= PLAIN_SECONDS:
                    said = time.monotonic()
                    for label, row in running.items():
                        if row:
                            plain(f"{label}: {row_text(row)}")
        finally:
            if pending:    # a signal, or an error in this thread
                cancel.set()
                for future in pending:
                    future.cancel()    # those not started
                concurrent.futures.wait(pending)
        if noted.numbers:
            noted.raise_first()
    return outcome
