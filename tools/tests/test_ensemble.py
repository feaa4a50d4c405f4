"""The ensemble runner without LAMMPS: a fake process writes what the deck would. Records of
what made a sample, refusals, failures that do not stop the others, progress, the choice of
the restart file and the dumps kept across resumes (killed at every point between steps)."""
import functools
import io
import json
import os
import pathlib
import re
import stat
import subprocess
import sys

import numpy as np
import pytest

from pyrocrack import InputError, cli
from pyrocrack.analysis import curves
from pyrocrack.io import dump
from pyrocrack.runs import ensemble, sample

VERSION = {"lammps": "LAMMPS (4 Jul 2026)", "plugins": {"pyrocrackplugin.so": "ab"}}
HEADER = "   Step          eps/eps_c      broken"


def thermo_log(steps, loop=True):
    rows = [f"  {s:8d}   {s / 1000:.3f}   {s // 100}" for s in steps]
    return "\n".join(["LAMMPS (4 Jul 2026)", HEADER, *rows]
                     + (["Loop time of 0.1 on 1 procs for 10 steps with 4 atoms"] if loop else [])
                     ) + "\n"


def atom_dump(steps):
    return "".join(f"ITEM: TIMESTEP\n{s}\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff pp\n"
                   f"0 1\n0 1\n-0.5 0.5\nITEM: ATOMS id x y\n1 {s} 0\n" for s in steps)


class Process:
    """A finished fake process; wait() times out `polls` times first, like a long run."""

    def __init__(self, code, polls):
        self.code, self.polls = code, polls

    def wait(self, timeout=None):
        if self.polls:
            self.polls -= 1
            raise subprocess.TimeoutExpired("lmp", timeout)
        return self.code


class FakeLammps:
    """Stands in for subprocess.Popen of LAMMPS: writes the log named by -log with thermo rows
    every 100 steps from the resume step (or 0) to 1000, restart files every 500 steps and an
    atom dump, or, for fail_seed, an ERROR line and exit code 1."""

    def __init__(self, fail_seed=None, polls=0):
        self.commands = []
        self.fail_seed, self.polls = fail_seed, polls

    def __call__(self, cmd, cwd, env, stdout, stderr):
        self.commands.append((cwd.name, cmd))
        log = cwd / cmd[cmd.index("-log") + 1]
        if int(cmd[cmd.index("seed") + 1]) == self.fail_seed:
            log.write_text("LAMMPS (4 Jul 2026)\nERROR: Illegal fix gear command (src/fix_gear.cpp:80)\n"
                           "Last command: fix move mobile gear order 9\n")
            return Process(1, 0)
        start = 0
        if "resume" in cmd:
            start = int(cmd[cmd.index("resume") + 1].split(".")[1])
        steps = range(start, 1001, 100)
        log.write_text(thermo_log(steps))
        (cwd / "dump.atoms").write_text(atom_dump(steps))
        for step in range(500, 1001, 500):
            (cwd / f"out.{step}.restart").write_text("x")
        return Process(0, self.polls)


def run(tmp_path, seeds, runner, variables=None, **options):
    return ensemble.run_ensemble("lmp", deck(tmp_path), seeds, tmp_path / "runs", variables or {},
                                 popen=runner, **options)


def deck(tmp_path):
    path = tmp_path / "in.deck"
    if not path.exists():
        path.write_text("variable m index 4\nvariable seed index 1\nrun 1000 upto\n")
    return path


@pytest.fixture(autouse=True)
def fake_version(monkeypatch):
    monkeypatch.setattr(ensemble, "lammps_version", lambda lmp: VERSION)
    monkeypatch.setattr(ensemble, "POLL_SECONDS", 0.0)


def test_parse_seeds():
    assert ensemble.parse_seeds("1-3,7") == [1, 2, 3, 7]
    assert ensemble.parse_seeds("5") == [5]
    with pytest.raises(InputError, match="--seeds 1-x"):
        ensemble.parse_seeds("1-x")
    # issue 20, item 8: 3-1 ran nothing with exit code 0
    with pytest.raises(InputError, match="the range 3-1 runs backwards"):
        ensemble.parse_seeds("3-1")
    with pytest.raises(InputError, match="seed 2 given twice"):
        ensemble.parse_seeds("1-3,2")


def test_records_skips_and_refuses_other_settings(tmp_path, capsys):
    runner = FakeLammps()
    assert run(tmp_path, [1, 2], runner, {"m": 4}) == {1: "ran", 2: "ran"}
    record = json.loads((tmp_path / "runs" / "seed-1" / "sample.json").read_text())
    assert record["variables"] == {"seed": "1", "m": "4"} and record["lammps"] == VERSION["lammps"]
    assert record["deck_sha256"] == ensemble.sha256(deck(tmp_path))
    assert run(tmp_path, [1, 2], runner, {"m": 4}) == {1: "skipped", 2: "skipped"}
    assert len(runner.commands) == 2
    capsys.readouterr()

    assert run(tmp_path, [1], runner, {"m": 10}) == {1: "refused"}
    assert "-var m 4 -> 10" in capsys.readouterr().err
    deck(tmp_path).write_text("variable m index 4\nvariable seed index 1\nrun 2000 upto\n")
    assert run(tmp_path, [1], runner, {"m": 4}) == {1: "refused"}
    assert "the deck changed" in capsys.readouterr().err
    deck(tmp_path).write_text("variable m index 4\nvariable seed index 1\nrun 1000 upto\n")
    changed = dict(VERSION, plugins={"pyrocrackplugin.so": "cd"})
    assert ensemble.differences(record, ensemble.record_of(deck(tmp_path), 1, {"m": 4}, changed)
                                ) == ["the package's build changed (pyrocrackplugin.so)"]
    assert len(runner.commands) == 2


def test_a_changed_lammps_library_is_a_difference(tmp_path):
    """With the styles compiled in, the library is what changes when the package is rebuilt."""
    deck(tmp_path).write_text("run 1000 upto\n")
    made = dict(VERSION, lammps_library={"liblammps.so.0": "ab"})
    record = ensemble.record_of(deck(tmp_path), 1, {}, made)
    now = ensemble.record_of(deck(tmp_path), 1, {}, dict(made, lammps_library={"liblammps.so.0": "cd"}))
    assert ensemble.differences(record, now) == [
        "the LAMMPS library changed (liblammps.so.0; with the styles compiled in, a rebuilt package)"]
    assert ensemble.differences(record, ensemble.record_of(deck(tmp_path), 1, {}, made)) == []
    # a record made before the library was recorded is not refused for that
    older = {k: v for k, v in record.items() if k != "lammps_library"}
    assert ensemble.differences(older, now) == []


def test_folder_without_record_is_refused_unless_adopted(tmp_path, capsys):
    legacy = tmp_path / "runs" / "seed-1"
    legacy.mkdir(parents=True)
    (legacy / "log.lammps").write_text(thermo_log(range(0, 1001, 100)))
    (legacy / "finished").write_text("")
    assert run(tmp_path, [1], FakeLammps()) == {1: "refused"}
    assert "no sample.json" in capsys.readouterr().err
    assert run(tmp_path, [1], FakeLammps(), adopt=True) == {1: "skipped"}
    assert (legacy / "sample.json").exists()


def test_failed_sample_is_reported_and_the_others_run(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(ensemble, "run_ensemble", functools.partial(
        ensemble.run_ensemble, popen=FakeLammps(fail_seed=2)))
    assert cli.main(["ensemble", str(deck(tmp_path)), "--seeds", "1-3", "--out",
                     str(tmp_path / "runs")]) == 1
    out, err = capsys.readouterr()
    assert out.splitlines() == ["seed 1: ran", "seed 3: ran", "2 ran, 1 failed"]
    log = tmp_path / "runs" / "seed-2" / "log.lammps"
    # stderr is no terminal here: no bar, a plain line per finished sample (issue 28, item 11)
    assert [re.sub(r"\(elapsed [\d:]+\)", "(elapsed T)", line) for line in err.splitlines()] == [
        "pyrocrack ensemble: 1/3 samples done (elapsed T)",
        f"seed 2: failed: exit code 1: ERROR: Illegal fix gear command (src/fix_gear.cpp:80) "
        f"(log: {log})", "pyrocrack ensemble: 2/3 samples done (elapsed T)",
        "pyrocrack ensemble: 3/3 samples done (elapsed T)"]
    assert not (log.parent / "finished").exists()


def test_bar_shows_the_running_samples_step_and_strain(tmp_path):
    class Terminal(io.StringIO):
        def isatty(self):
            return True

    screen = Terminal()
    run(tmp_path, [1, 2], FakeLammps(polls=2), bar_file=screen)
    shown = screen.getvalue()
    assert "seed 2: step 1000, eps/eps_c 1" in shown and "2/2" in shown
    assert "samples done" not in shown    # the bar says it


def test_without_a_terminal_plain_lines_say_how_far(tmp_path, monkeypatch):
    """issue 28, item 11: with stdout redirected and no terminal for the bar, a sample of hours
    said nothing until it ended. Now plain lines on stderr: the running sample's step and
    eps/eps_c every PLAIN_SECONDS, and the samples done so far."""
    monkeypatch.setattr(ensemble, "PLAIN_SECONDS", 0.0)
    pipe = io.StringIO()    # no terminal
    run(tmp_path, [1, 2], FakeLammps(polls=2), bar_file=pipe)
    lines = [re.sub(r"\(elapsed [\d:]+\)", "(elapsed T)", line)
             for line in pipe.getvalue().splitlines()]
    assert lines == ["pyrocrack ensemble: seed 1: step 1000, eps/eps_c 1 (elapsed T)"] * 2 + [
        "pyrocrack ensemble: 1/2 samples done (elapsed T)"] + [
        "pyrocrack ensemble: seed 2: step 1000, eps/eps_c 1 (elapsed T)"] * 2 + [
        "pyrocrack ensemble: 2/2 samples done (elapsed T)"]
    monkeypatch.setattr(ensemble, "PLAIN_SECONDS", 3600.0)    # a line an hour at most
    pipe = io.StringIO()
    run(tmp_path, [3], FakeLammps(polls=2), bar_file=pipe)
    assert [line.split(" (")[0] for line in pipe.getvalue().splitlines()] == [
        "pyrocrack ensemble: 1/1 samples done"]


FAKE_LMP = r'''#!{python}
import pathlib, sys
args = sys.argv[1:]
print("LAMMPS (4 Jul 2026)")
if "-log" in args and args[args.index("-log") + 1] != "none":
    log = pathlib.Path(args[args.index("-log") + 1])
    rows = "\n".join(f"  {{s:8d}}   {{s / 1000:.3f}}   {{s // 100}}" for s in range(0, 1001, 100))
    log.write_text("LAMMPS (4 Jul 2026)\n   Step          eps/eps_c      broken\n" + rows
                   + "\nLoop time of 0.1 on 1 procs for 10 steps with 4 atoms\n")
'''


def test_progress_lines_when_stdout_and_stderr_are_pipes(tmp_path):
    """issue 28, item 11, as a user meets it: `pyrocrack ensemble ... > out 2> err` with a
    program that runs (a fake LAMMPS): stdout has a line per sample and the summary, stderr the
    samples done."""
    fake = tmp_path / "fake-lmp"
    fake.write_text(FAKE_LMP.format(python=sys.executable))
    fake.chmod(fake.stat().st_mode | stat.S_IXUSR)
    tools = pathlib.Path(__file__).resolve().parents[1]
    done = subprocess.run([sys.executable, "-m", "pyrocrack", "ensemble", str(deck(tmp_path)),
                           "--seeds", "1-2", "--out", str(tmp_path / "runs"), "--lmp", str(fake)],
                          cwd=tmp_path, capture_output=True, text=True, timeout=120,
                          env={"PATH": os.environ.get("PATH", "/usr/bin:/bin"),
                               "PYTHONPATH": str(tools), "PYTHONDONTWRITEBYTECODE": "1"})
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines() == ["seed 1: ran", "seed 2: ran", "2 ran"]
    assert [re.sub(r"\(elapsed [\d:]+\)", "(elapsed T)", line)
            for line in done.stderr.splitlines()] == [
        "pyrocrack ensemble: 1/2 samples done (elapsed T)",
        "pyrocrack ensemble: 2/2 samples done (elapsed T)"]


@pytest.mark.parametrize("command, message", [
    (["ensemble", "in.none"], "in.none: no such deck"),
    (["ensemble", "{deck}", "--var", "m4"], "--var takes NAME=VALUE, not m4"),
    (["ensemble", "{deck}", "--seeds", "a"], "--seeds a: expected"),
    # issue 20, item 7: a misspelled variable ran the deck's default
    (["ensemble", "{deck}", "--var", "mm=2", "--out", "{out}"],
     "--var mm: not an index variable of"),
    (["ensemble", "{deck}", "--sweep", "m", "--out", "{out}"], "--sweep m: expected NAME=VALUE"),
    (["ensemble", "{deck}", "--sweep", "m=2,,4", "--out", "{out}"], "--sweep m=2,,4: expected"),
    (["ensemble", "{deck}", "--sweep", "m=2,4,2", "--out", "{out}"], "2 given twice"),
    (["ensemble", "{deck}", "--sweep", "m=2,4", "--var", "m=4", "--out", "{out}"],
     "--sweep m: m is also given as --var m=4"),
    (["ensemble", "{deck}", "--sweep", "mm=2,4", "--out", "{out}"],
     "--var mm: not an index variable of"),
    (["ensemble", "{deck}", "--jobs", "0", "--out", "{out}"], "--jobs must be 1 or more, not 0"),
])
def test_command_line_mistakes_are_one_line(tmp_path, capsys, command, message):
    assert cli.main([c.format(deck=deck(tmp_path), out=tmp_path / "runs") for c in command]) == 1
    error = capsys.readouterr().err
    assert message in error and error.count("\n") == 1


def test_resume_point_trusts_only_restart_files_before_a_logged_row(tmp_path):
    def restarts(*steps):
        for step in steps:
            (tmp_path / f"out.{step}.restart").write_text("x")

    assert sample.resume_point(tmp_path) is None
    restarts(500, 1000, 1500)
    # the first run's log reached step 1250 (the rest was in LAMMPS's buffer when it died)
    (tmp_path / "log.lammps").write_text(thermo_log(range(0, 1251, 50), loop=False))
    assert sample.resume_point(tmp_path)[1].name == "out.1000.restart"
    # a resume from 1000 whose log got no row yet: restart 1500 may be its half-written one
    (tmp_path / "log.resumed.1000.lammps").write_text("LAMMPS (4 Jul 2026)\n")
    assert sample.resume_point(tmp_path)[1].name == "out.1000.restart"
    (tmp_path / "log.resumed.1000.lammps").write_text(thermo_log(range(1000, 1601, 50), False))
    assert sample.resume_point(tmp_path)[1].name == "out.1500.restart"
    assert [p.name for _, p in sample.logs(tmp_path)] == ["log.lammps", "log.resumed.1000.lammps"]


def test_logs_in_the_order_they_were_written(tmp_path):
    names = ["log.lammps", "log.resumed.lammps", "log.resumed.500.lammps",
             "log.resumed.1500.lammps"]    # log.resumed.lammps: the one resume of pyrocrack < 0.1
    for name in names[::-1]:
        (tmp_path / name).write_text("")
    assert [p.name for _, p in sample.logs(tmp_path)] == names
    (tmp_path / "run.500.restart").write_text("")
    (tmp_path / "dump.atoms.part").write_text("")
    sample.clear_resumes(tmp_path)
    assert [p.name for p in tmp_path.iterdir()] == ["log.lammps"]


def test_interrupted_samples_resume_to_one_continuous_record(tmp_path):
    """Kill the fake run after each number of its steps; the resumed record is the whole one."""
    folder = tmp_path / "runs" / "seed-1"
    runner = FakeLammps()
    # a run killed at step 700: log rows to 600 reached the file, dumps to 700, restart 500
    folder.mkdir(parents=True)
    (folder / "sample.json").write_text(json.dumps(ensemble.record_of(deck(tmp_path), 1, {},
                                                                      VERSION)))
    (folder / "log.lammps").write_text(thermo_log(range(0, 601, 100), loop=False) + "  70")
    (folder / "dump.atoms").write_text(atom_dump(range(0, 701, 100)) + "ITEM: TIMESTEP\n800\n")
    (folder / "out.500.restart").write_text("x")
    (folder / "out.1000.restart").write_text("half")    # of an older attempt
    assert run(tmp_path, [1], runner) == {1: "resumed"}
    assert runner.commands[-1][1][-2:] == ["resume", "out.500.restart"]
    table = curves.thermo_table([p for _, p in sample.logs(folder)])
    np.testing.assert_array_equal(table["Step"], range(0, 1001, 100))
    assert [s for s, _, _ in dump.split(folder / "dump.atoms")] == list(range(0, 1001, 100))
    assert not list(folder.glob("*.part"))


def test_dumps_survive_a_kill_at_any_point_of_a_resume(tmp_path):
    """keep_dumps and join_dumps leave the record whole whatever file operation a kill stops."""
    whole = atom_dump(range(0, 1001, 100))
    for stop in range(6):
        folder = tmp_path / f"stop{stop}"
        folder.mkdir()
        (folder / "dump.atoms").write_text(atom_dump(range(0, 701, 100)))
        operations = iter(range(stop))
        real_replace, real_unlink = sample.os.replace, type(folder).unlink

        def counted(operation):
            def act(*args, **kwargs):
                if next(operations, None) is None:
                    raise KeyboardInterrupt
                return operation(*args, **kwargs)
            return act

        sample.os.replace, type(folder).unlink = counted(real_replace), counted(real_unlink)
        try:
            sample.keep_dumps(folder, 500)
            (folder / "dump.atoms").write_text(atom_dump(range(500, 1001, 100)))
            sample.join_dumps(folder)
        except KeyboardInterrupt:
            # killed: the next attempt resumes from 500 again and runs to the end
            sample.os.replace, type(folder).unlink = real_replace, real_unlink
            sample.keep_dumps(folder, 500)
            (folder / "dump.atoms").write_text(atom_dump(range(500, 1001, 100)))
            sample.join_dumps(folder)
        finally:
            sample.os.replace, type(folder).unlink = real_replace, real_unlink
        assert (folder / "dump.atoms").read_text() == whole, stop
        assert sorted(p.name for p in folder.iterdir()) == ["dump.atoms"]


def test_resumed_logs_join_and_average(tmp_path):
    log1 = tmp_path / "a.log"
    log1.write_text("Step v_eps c_n\n0 0 0\n10 0.1 2\n20 0.2 4\n30 0.3 5\n")    # killed
    log2 = tmp_path / "b.log"
    log2.write_text("Step v_eps c_n\n20 0.2 6\n30 0.3 8\nLoop time\n")    # resumed from 20
    table = curves.thermo_table([log1, log2])
    np.testing.assert_array_equal(table["Step"], [0, 10, 20, 30])
    np.testing.assert_array_equal(table["c_n"], [0, 2, 4, 8])    # step 20: the run through it
    other = {"v_eps": np.array([0.0, 0.1, 0.2, 0.3]), "c_n": np.array([0.0, 4.0, 8.0, 12.0])}
    grid, mean, error = curves.ensemble_average([table, other], "v_eps", "c_n")
    np.testing.assert_allclose(mean, [0, 3, 6, 10])
    np.testing.assert_allclose(error, np.std([[0, 2, 4, 8], [0, 4, 8, 12]], axis=0, ddof=1) / np.sqrt(2))


def test_garbled_file_fails_its_sample_only(tmp_path, capsys):
    folder = tmp_path / "runs" / "seed-2"
    folder.mkdir(parents=True)
    (folder / "sample.json").write_text(json.dumps(ensemble.record_of(deck(tmp_path), 2, {},
                                                                      VERSION)))
    (folder / "log.lammps").write_text(thermo_log([0, 100]).replace("0.100", "0.1x0"))
    assert run(tmp_path, [2, 3], FakeLammps()) == {2: "failed", 3: "ran"}
    assert "seed 2: failed: " in capsys.readouterr().err


@pytest.mark.parametrize("program, message", [
    ("/nonexistent/lmp", "cannot run /nonexistent/lmp: No such file or directory"),
    ("false", "false is no working LAMMPS: no output"),
])
def test_lammps_that_does_not_run_is_one_line(tmp_path, capsys, monkeypatch, program, message):
    monkeypatch.undo()    # the real lammps_version
    assert cli.main(["ensemble", str(deck(tmp_path)), "--lmp", program, "--out",
                     str(tmp_path / "runs")]) == 1
    assert capsys.readouterr().err == f"pyrocrack ensemble: {message}\n"


def test_equal_settings_are_not_refused(tmp_path, capsys):
    """issue 20, item 8: --var m=4 (the deck's default) was refused against a sample made with m
    unset, nx=200.0 against 200, and a comment added to the deck was a changed deck."""
    deck(tmp_path).write_text("variable m index 4\nvariable nx index 100\nvariable seed index 1\n"
                              "run 1000 upto\n")
    runner = FakeLammps()
    assert run(tmp_path, [1], runner, {"nx": "200"}) == {1: "ran"}
    assert run(tmp_path, [1], runner, {"nx": "200.0", "m": "4"}) == {1: "skipped"}
    deck(tmp_path).write_text("# a comment\nvariable  m index 4   # Weibull modulus\n\n"
                              "variable nx index 100\nvariable seed index 1\nrun 1000 upto\n")
    assert run(tmp_path, [1], runner, {"nx": "2e2"}) == {1: "skipped"}
    # an interrupted sample continues with the values its record names
    (tmp_path / "runs" / "seed-1" / "finished").unlink()
    assert run(tmp_path, [1], runner, {"nx": "200.0", "m": "4.0"}) == {1: "resumed"}
    command = runner.commands[-1][1]
    assert command[command.index("nx") + 1] == "200" and "m" not in command
    capsys.readouterr()
    # what differs is still a difference, and a changed line of code is a changed deck
    assert run(tmp_path, [1], runner, {"nx": "200", "m": "2"}) == {1: "refused"}
    assert "-var m 4 (the deck's) -> 2" in capsys.readouterr().err
    deck(tmp_path).write_text("variable m index 4\nvariable nx index 100\nvariable seed index 1\n"
                              "run 2000 upto\n")
    assert run(tmp_path, [1], runner, {"nx": "200"}) == {1: "refused"}
    assert "the deck changed" in capsys.readouterr().err


def test_a_record_without_the_decks_defaults_takes_those_of_the_same_deck(tmp_path):
    """Records written before the defaults were recorded: m unset equals --var m=4 when the
    deck is the same file."""
    old = ensemble.record_of(deck(tmp_path), 1, {}, VERSION)
    del old["deck_defaults"], old["deck_code_sha256"]
    now = ensemble.record_of(deck(tmp_path), 1, {"m": "4"}, VERSION)
    assert ensemble.differences(old, now) == []
    assert ensemble.differences(old, ensemble.record_of(deck(tmp_path), 1, {"m": "2"}, VERSION)
                                ) == ["-var m 4 (the deck's) -> 2"]


def test_a_failed_sample_is_retried_with_other_settings(tmp_path, capsys):
    """issue 20, item 8: a failed sample could not be rerun with fixed settings without
    deleting its folder by hand."""
    assert run(tmp_path, [1, 2], FakeLammps(fail_seed=1)) == {1: "failed", 2: "ran"}
    folder = tmp_path / "runs" / "seed-1"
    assert sample.status(folder)[0] == "failed"
    capsys.readouterr()
    assert run(tmp_path, [1, 2], FakeLammps(), {"m": "2"}) == {1: "refused", 2: "refused"}
    errors = capsys.readouterr().err.splitlines()
    assert errors[0].endswith("It failed: --retry starts it afresh with these settings.")
    assert "--retry" not in errors[1]    # seed 2 finished: it is not retried
    (folder / "out.500.restart").write_text("x")
    runner = FakeLammps()
    assert cli.build_parser().parse_args(["ensemble", "in.deck", "--retry"]).retry
    assert run(tmp_path, [1, 2], runner, {"m": "2"}, retry=True) == {1: "ran", 2: "refused"}
    assert "resume" not in runner.commands[0][1]    # afresh, not from the earlier restart
    assert json.loads((folder / "sample.json").read_text())["variables"]["m"] == "2"
    assert "ERROR: Illegal fix gear" in (folder / "log.failed.lammps").read_text()
    assert sample.status(folder) == ("finished", "")
    assert sorted(p.name for p in folder.iterdir() if p.name != sample.LOCK) == [
        "dump.atoms", "finished", "log.failed.lammps", "log.lammps", "out.1000.restart",
        "out.500.restart", "sample.json"]


# --- stopping and sharing a sample (issue 28, item 4) -----------------------------------------

def test_sigterm_stops_the_runner_and_its_lammps(tmp_path, capsys):
    """SIGTERM to the runner printed nothing and left lmp running, writing the sample."""
    import os
    import signal
    import threading

    started = []

    def slow_lammps(cmd, cwd, env, stdout, stderr):
        process = subprocess.Popen(["sleep", "60"], stdout=stdout, stderr=stderr)
        started.append(process)
        threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGTERM)).start()
        return process

    with pytest.raises(SystemExit) as stop:
        run(tmp_path, [1, 2], slow_lammps)
    assert stop.value.code == 128 + signal.SIGTERM
    assert len(started) == 1 and started[0].poll() is not None, "LAMMPS was left running"
    assert "pyrocrack ensemble: stopped by SIGTERM: seed 1 interrupted (rerun the command to " \
           "resume it)" in capsys.readouterr().err
    assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL    # the handler is gone again
    assert not (tmp_path / "runs" / "seed-1" / "finished").exists()


def test_a_lammps_killed_by_a_signal_says_so(tmp_path, capsys):
    def killed(cmd, cwd, env, stdout, stderr):
        (cwd / cmd[cmd.index("-log") + 1]).write_text(thermo_log(range(0, 301, 100)))
        return Process(-9, 0)

    assert run(tmp_path, [1], killed) == {1: "failed"}
    err = capsys.readouterr().err
    assert err.startswith("seed 1: failed: killed by signal 9 (SIGKILL): "), err


def test_a_second_runner_is_refused_while_the_first_writes(tmp_path, capsys):
    folder = tmp_path / "runs" / "seed-1"
    folder.mkdir(parents=True)
    with sample.Lock(folder):    # the first runner
        assert run(tmp_path, [1], FakeLammps()) == {1: "refused"}
    err = capsys.readouterr().err
    assert err.startswith("seed 1: refused: another runner (pid ") and str(folder) in err
    assert run(tmp_path, [1], FakeLammps()) == {1: "ran"}    # the lock went with its holder


def profile_text(steps, header=True, cut=False):
    lines = ["# Time-averaged data for fix profile", "# TimeStep Number-of-rows",
             "# Row c_cracks[1]"] if header else []
    for step in steps:
        lines += [f"{step} 2", f"1 {step}.5", f"2 {step}.25"]
    if cut:
        lines += ["9999 2", "1 0.5"]    # a block a kill cut off
    return "\n".join(lines) + "\n"


def test_a_resume_after_a_kill_leaves_every_profile_step_once(tmp_path):
    """kill -9 of lmp and a resume left profile.pyrolysis with ...120000, 120000, 160000, 200000,
    240000, 200000...: the killed run had written past its last restart file."""
    folder = tmp_path / "seed-1"
    folder.mkdir()
    profile = folder / "profile.pyrolysis"
    profile.write_text(profile_text(range(0, 701, 100), cut=True))    # killed after 700
    sample.prepare_resume(folder, 500)                                # its last restart: 500
    with open(profile, "a") as handle:                                # the resume appends
        handle.write(profile_text(range(500, 1001, 100)))
    _, blocks = sample.ave_time_blocks(profile)
    steps = [step for step, _ in blocks]
    assert steps == list(range(0, 1001, 100)), steps


class Together(FakeLammps):
    """A LAMMPS that starts only when `jobs` of them run at once (a barrier): a runner that runs
    one sample at a time fails every sample."""

    def __init__(self, jobs):
        super().__init__()
        import threading
        self.barrier = threading.Barrier(jobs, timeout=10)

    def __call__(self, cmd, cwd, env, stdout, stderr):
        self.barrier.wait()
        return super().__call__(cmd, cwd, env, stdout, stderr)


def test_a_sweep_runs_an_ensemble_per_value_jobs_at_a_time(tmp_path, capsys):
    runner = Together(jobs=2)
    outcome = run(tmp_path, [1, 2], runner, jobs=2, sweep=("m", ["2", "10"]))
    assert outcome == {(m, seed): "ran" for m in ("2", "10") for seed in (1, 2)}
    for m in ("2", "10"):
        for seed in (1, 2):
            folder = tmp_path / "runs" / f"m{m}" / f"seed-{seed}"
            assert (folder / sample.FINISHED).exists()
            record = json.loads((folder / sample.RECORD).read_text())
            assert record["variables"] == {"seed": str(seed), "m": m}
    assert sorted(capsys.readouterr().out.splitlines()) == [
        "m=10 seed 1: ran", "m=10 seed 2: ran", "m=2 seed 1: ran", "m=2 seed 2: ran"]
    # the same sweep again skips them all; a sample of the sweep is its ensemble's sample
    assert set(run(tmp_path, [1, 2], FakeLammps(), jobs=2, sweep=("m", ["2", "10"])).values()) \
        == {"skipped"}
    assert ensemble.run_ensemble("lmp", deck(tmp_path), [1], tmp_path / "runs" / "m2",
                                 {"m": "2"}, popen=FakeLammps()) == {1: "skipped"}


def test_a_failed_sample_does_not_stop_the_others_running_at_once(tmp_path, capsys):
    outcome = run(tmp_path, [1, 2, 3], FakeLammps(fail_seed=2), jobs=2)
    assert outcome == {1: "ran", 2: "failed", 3: "ran"}
    assert "seed 2: failed: exit code 1: ERROR: Illegal fix gear command" in \
        capsys.readouterr().err


@pytest.mark.parametrize("signal_name", ["SIGTERM", "SIGINT"])
def test_a_signal_stops_every_running_lammps(tmp_path, capsys, signal_name):
    import signal
    import threading

    number = getattr(signal, signal_name)
    started = []

    def slow_lammps(cmd, cwd, env, stdout, stderr):
        process = subprocess.Popen(["sleep", "60"], stdout=stdout, stderr=stderr)
        started.append(process)
        if len(started) == 2:
            threading.Timer(0.5, os.kill, (os.getpid(), number)).start()
        return process

    with pytest.raises(SystemExit if number == signal.SIGTERM else KeyboardInterrupt) as stop:
        run(tmp_path, [1, 2, 3], slow_lammps, jobs=2)
    assert len(started) == 2, "a sample started after the signal"
    assert all(p.poll() is not None for p in started), "LAMMPS was left running"
    if number == signal.SIGTERM:
        assert stop.value.code == 128 + signal.SIGTERM
        err = capsys.readouterr().err
        assert "pyrocrack ensemble: stopped by SIGTERM: seed 1, seed 2 interrupted" in err or \
            "pyrocrack ensemble: stopped by SIGTERM: seed 2, seed 1 interrupted" in err, err
    for seed in (1, 2, 3):
        folder = tmp_path / "runs" / f"seed-{seed}"
        assert not (folder / sample.FINISHED).exists() and not (folder / sample.FAILED).exists()
    assert signal.getsignal(number) in (signal.SIG_DFL, signal.default_int_handler)


def test_a_sweep_names_its_folders_where_out_says(tmp_path):
    out = tmp_path / "store" / "nx30-m{m}-ny8"
    outcome = ensemble.run_ensemble("lmp", deck(tmp_path), [1], out, {}, popen=FakeLammps(),
                                    sweep=("m", ["2", "4"]))
    assert outcome == {("2", 1): "ran", ("4", 1): "ran"}
    assert sorted(p.name for p in (tmp_path / "store").iterdir()) == ["nx30-m2-ny8", "nx30-m4-ny8"]
