"""Thermo tables of LAMMPS logs: centred headers, WARNING lines inside a table, logs of killed
runs, one-line errors, and why the package keeps its reader instead of lammps.formats.LogFile."""
import os
import pathlib
import re
import sys

import pytest

from pyrocrack import cli
from pyrocrack.analysis import curves
from pyrocrack.io import logfile

LOG = """LAMMPS (4 Jul 2026)
Setting up Verlet run ...
   Step          Temp          E_pair         Press
         0   0              0              0
        10   0.5           -1.25           3e-05
Loop time of 0.001 on 1 procs for 10 steps with 4 atoms
WARNING: something
   Step          Temp          E_pair         Press
        10   0.5           -1.25           3e-05
WARNING: Bond/angle/dihedral extent > half of periodic box length (src/domain.cpp:1000)
15 springs broke
        20   0.25          -1.5            -2
Loop time of 0.001 on 1 procs for 10 steps with 4 atoms
"""

# the log of a run killed while LAMMPS wrote the row of step 30 (its last line has no newline)
KILLED = LOG.split("Loop time")[0] + "        20   0.25  -1.5  -2\n        30   0.125  -1.75  3e-0"


@pytest.fixture
def log(tmp_path):
    path = tmp_path / "log.lammps"
    path.write_text(LOG)
    return path


def test_reads_every_run_with_centred_headers_and_warnings_inside(log):
    runs = logfile.read_thermo(log)
    assert len(runs) == 2
    assert runs[0]["Step"] == [0, 10]
    assert runs[1]["Step"] == [10, 20]    # the WARNING and print lines do not end the table
    assert runs[1]["Press"] == [3e-05, -2]
    assert runs[1]["E_pair"] == [-1.25, -1.5]


def test_killed_run_keeps_its_whole_rows(tmp_path):
    path = tmp_path / "log.lammps"
    path.write_text(KILLED)
    assert logfile.read_thermo(path)[0]["Press"] == [0, 3e-05, -2]    # not 3e-0 of the cut row


def test_cli_prints_selected_columns(log, capsys):
    assert cli.main(["thermo", str(log), "Step", "Temp"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out == ["Step Temp", "10 0.5", "20 0.25"]
    assert cli.main(["thermo", "--run", "-2", str(log), "Step"]) == 0
    assert capsys.readouterr().out.split() == ["Step", "0", "10"]
    # issue 20, item 15: the columns after the option were rejected
    assert cli.main(["thermo", str(log), "--run", "-2", "Step"]) == 0
    assert capsys.readouterr().out.split() == ["Step", "0", "10"]
    assert cli.main(["thermo", str(log), "Step", "--run", "-2", "Temp"]) == 0
    assert capsys.readouterr().out.split() == ["Step", "Temp", "0", "0", "10", "0.5"]


def test_cli_prints_the_joined_record_of_a_sample_folder(tmp_path, capsys):
    (tmp_path / "log.lammps").write_text(KILLED)
    (tmp_path / "log.resumed.10.lammps").write_text(
        "   Step  Temp  E_pair  Press\n  10  0.5  -1.25  3e-05\n  20  0.5  -1  7\n"
        "  30  0.125  -1.75  3e-05\nLoop time of 0.1\n")
    assert cli.main(["thermo", str(tmp_path), "Step", "Press"]) == 0
    assert capsys.readouterr().out.splitlines() == ["Step Press", "0 0", "10 3e-05", "20 7",
                                                    "30 3e-05"]


def test_warning_inside_a_table_is_kept_by_average_and_curves(tmp_path, capsys):
    for seed in (1, 2):
        run = tmp_path / "runs" / f"seed-{seed}"
        run.mkdir(parents=True)
        (run / "log.lammps").write_text(LOG.replace("-2\n", f"-{2 * seed}\n"))
        (run / "finished").write_text("")    # as ensemble marks it (only those are averaged)
    assert cli.main(["average", str(tmp_path / "runs"), "--x", "Step", "--y", "Press"]) == 0
    assert capsys.readouterr().out.splitlines()[-1].split()[:2] == ["20", "-3"]
    csv = tmp_path / "c.csv"
    assert cli.main(["curves", str(tmp_path / "runs"), "--x", "Step", "--y", "Press", "--csv",
                     str(csv)]) == 0
    assert csv.read_text().splitlines()[-1].startswith("runs,2,0,20,-3")    # 0 unfinished


@pytest.mark.parametrize("text, arguments, message", [
    (LOG.split("Loop time")[0], ["--run", "1"], "no run 1: it has 1 (--run counts from 0"),
    (None, [], "No such file or directory"),
    ("", [], "no thermo output found"),
    (b"\x00\xff\xfe garbage \x89PNG", [], "not a text file"),
    (LOG.replace("-1.5 ", "-1.5x"), [], ":12: garbled thermo row: 20   0.25          -1.5x"),
    (LOG, ["Volume"], "no column Volume (have: Step Temp E_pair Press)"),
])
def test_mistakes_are_one_line(tmp_path, capsys, text, arguments, message):
    path = tmp_path / "log.lammps"
    if isinstance(text, bytes):
        path.write_bytes(text)
    elif text is not None:
        path.write_text(text)
    assert cli.main(["thermo", str(path)] + arguments) == 1
    captured = capsys.readouterr()
    assert message in captured.err and captured.err.count("\n") == 1 and not captured.out
    assert captured.err.startswith("pyrocrack thermo: ")


def test_cli_help_lists_commands_and_option_mistakes_are_one_line(capsys):
    with pytest.raises(SystemExit) as stop:
        cli.main(["--help"])
    assert stop.value.code == 0
    assert "thermo" in capsys.readouterr().out
    with pytest.raises(SystemExit) as stop:
        cli.main(["thermo", "log.lammps", "--run", "last"])
    assert stop.value.code == 1
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "--run: invalid int value: 'last'" in error


@pytest.fixture
def lammps_logfile():
    """lammps.formats.LogFile from the LAMMPS source tree the build was made with."""
    build = os.environ.get("PYROCRACK_BUILD_DIR")
    if not build:
        pytest.skip("needs PYROCRACK_BUILD_DIR (set by ctest)")
    cache = (pathlib.Path(build) / "CMakeCache.txt").read_text()
    source = re.search(r"^LAMMPS_SOURCE_DIR:PATH=(.*)$", cache, re.M).group(1)
    sys.path.insert(0, str(pathlib.Path(source) / "python"))
    try:
        from lammps.formats import LogFile
    finally:
        sys.path.pop(0)
    return LogFile


def test_why_not_lammps_own_reader(lammps_logfile, log, tmp_path):
    # on a finished log it reads what the package reads, centred headers and warnings included
    assert lammps_logfile(str(log)).runs == logfile.read_thermo(log)
    # the log of a killed (or still running) sample: LogFile has no table for its run
    killed = tmp_path / "killed.lammps"
    killed.write_text(KILLED)
    assert lammps_logfile(str(killed)).runs == []
    assert curves.thermo_table([killed])["Step"].tolist() == [0, 10, 20]
    # a row with nan (LAMMPS prints it for an undefined quantity) is dropped without a word,
    # a gap in the record; the package keeps the row
    undefined = tmp_path / "nan.lammps"
    undefined.write_text(LOG.replace("        20   0.25 ", "        20   nan  "))
    assert lammps_logfile(str(undefined)).runs[1]["Step"] == [10]
    assert logfile.read_thermo(undefined)[1]["Step"] == [10, 20]
