"""`pyrocrack residual` without LAMMPS (issue 19, item 3): a fake lmp writes the residual lines
the deck would. The restart header's step, the deck's lines (not their echoes), eps/eps_c and
stretch from the run's log at a restart's step, k from the record or the log, the choice of the
restarts, the work folders and their reuse, the table and the figure, and a deck's ERROR as one
line naming the restart. The deck itself on real restart files: unittest/mpi/test_residual.py."""
import io
import json
import math
import os
import pathlib
import stat
import struct
import sys

import numpy as np
import pytest

from pyrocrack import InputError, cli
from pyrocrack.runs import residual

HEADER = "   Step          eps          stretch       eps/eps_c       broken"

# what the fake LAMMPS writes: the deck's echoed print command (which the reader must skip) and
# the lines it prints, with values that tell the restart files apart (E_x/E0 = 1 - step/10000)
FAKE_LMP = r'''#!{python}
import pathlib, re, sys
args = sys.argv[1:]
var = {{args[i + 1]: args[i + 2] for i, a in enumerate(args) if a == "-var"}}
log = pathlib.Path(args[args.index("-log") + 1])
step = int(re.search(r"\.(\d+)\.restart$", var["restart"]).group(1))
lines = ["LAMMPS (fake)", "command: " + " ".join(args),
         'print "residual: state A: step ${{restart_step}} broken ${{broken_restart}}"']
if float(var.get("probe", "-1e-6")) < -0.01:
    lines.append("ERROR: in.residual: the stretch probe broke 3 springs: use a smaller -var probe")
    log.write_text("\n".join(lines) + "\n")
    sys.exit(1)
lines += ["WARNING: in.residual: the settling stopped at fnorm 1e-7 > 1e-8 after 10 iterations"
          if step == 2000 else "",
          f"residual: state A: step {{step}} broken {{step // 10}} settling_broke 1 stress 0.01 "
          f"Nseg_t/l {{step / 4000}} Nseg_rule_t/l 0.1 porosity {{step * 1e-6}} closed "
          f"{{step * 4e-7}} open {{step * 6e-7}} delaminated 0 load {{1 - step / 5000}}",
          f"residual: stretch: E_x 100 E_x/E0 {{1 - step / 10000}}",
          f"residual: shear: G 40 G/G0 {{1 - step / 20000}}"]
log.write_text("\n".join(lines) + "\n")
'''


def restart_bytes(step, order="<"):
    """The opening of a LAMMPS restart file (write_restart.cpp's header) up to the timestep."""
    def string(flag, text):
        data = text.encode() + b"\0"
        return struct.pack(order + "ii", flag, len(data)) + data
    return (b"LammpS RestartT\0" + struct.pack(order + "ii", 1, 3) + string(0, "4 Jul 2026")
            + struct.pack(order + "iiiiiiii", 1, 4, 48, 4, 2, 4, 3, 8) + string(4, "lj")
            + struct.pack(order + "iq", 5, step) + struct.pack(order + "ii", 6, 2) + b"\0" * 64)


def make_run(folder, steps=(1000, 2000, 3000), log_k=None, stretch=False):
    """A run folder: log.lammps with thermo rows every 500 steps (eps/eps_c = step/1000, eps =
    step/1e5, stretch = step/1e6 if asked) and restart files."""
    folder.mkdir(parents=True, exist_ok=True)
    rows = [f"  {s:8d}  {0 if stretch else s / 1e5:.8g}  {s / 1e6 if stretch else 0:.8g}  "
            f"{s / 1000:.8g}  {s // 10}" for s in range(0, 3001, 500)]
    lines = ["LAMMPS (4 Jul 2026)", "variable k         index 100.0      # spring stiffness"]
    if log_k is not None:
        lines.append(f"bond_coeff 1 spring {log_k} 0.2 4 1 0.81338470265069 broken 2")
    (folder / "log.lammps").write_text("\n".join(lines + [HEADER, *rows, "Loop time of 1"]) + "\n")
    for s in steps:
        (folder / f"pyrolysis.{s}.restart").write_bytes(restart_bytes(s))
    return folder


@pytest.fixture
def fake_lmp(tmp_path):
    path = tmp_path / "fake-lmp"
    path.write_text(FAKE_LMP.format(python=sys.executable))
    path.chmod(path.stat().st_mode | stat.S_IXUSR)
    return str(path)


@pytest.fixture
def deck(tmp_path):
    path = tmp_path / "in.residual"
    path.write_text('print "residual: state A: ..."\n')
    return str(path)


def test_restart_header_gives_the_step(tmp_path):
    for order in "<>":
        path = tmp_path / f"x{order == '<'}.restart"
        path.write_bytes(restart_bytes(123456789012, order))
        assert residual.restart_step(path) == 123456789012
    (tmp_path / "not.restart").write_text("hello")
    with pytest.raises(InputError, match="not a LAMMPS restart file"):
        residual.restart_step(tmp_path / "not.restart")
    (tmp_path / "cut.restart").write_bytes(restart_bytes(5)[:40])
    with pytest.raises(InputError, match="does not know"):
        residual.restart_step(tmp_path / "cut.restart")


def test_restart_header_of_a_real_restart(build, tmp_path):
    """The header as LAMMPS writes it (the flagship deck at its smallest)."""
    import subprocess
    deck = pathlib.Path(__file__).resolve().parents[2] / "examples" / "pyrolysis" / "in.pyrolysis"
    subprocess.run([str(build / "bin" / "lmp"), "-in", str(deck), "-var", "nx", "20", "-var",
                    "ny", "6", "-var", "steps", "8", "-var", "eps_max", "0", "-log", "none",
                    "-screen", "none"], cwd=tmp_path, check=True)
    assert residual.restart_step(tmp_path / "pyrolysis.6.restart") == 6
    assert residual.restart_step(tmp_path / "pyrolysis.final.restart") == 8


def test_the_decks_lines_not_their_echoes(tmp_path):
    log = tmp_path / "log.lammps"
    log.write_text('print "residual: stretch: E_x $(v_E:%.10g) E_x/E0 $(v_E/v_E0:%.10g)"\n'
                   "residual: minimize tolerance 4e-09 (force two-norm), at most 200000 "
                   "iterations\n"
                   "residual: state A: step 12 broken 3 settling_broke 0 load 0.5\n"
                   "residual: stretch: E_x 57.7 E_x/E0 0.5\n"
                   "  print 'WARNING: in.residual: quoted'\n"
                   "WARNING: in.residual: the stretch probe stopped at fnorm 2 > 1\n"
                   "residual: shear: G 21.6 G/G0 0.5\n")
    values, warnings = residual.parse_log(log)
    assert values == {"step": 12, "broken": 3, "settling_broke": 0, "load": 0.5, "E_x": 57.7,
                      "E_x/E0": 0.5, "G": 21.6, "G/G0": 0.5}
    assert warnings == ["WARNING: in.residual: the stretch probe stopped at fnorm 2 > 1"]
    assert residual.complete(values)
    log.write_text("residual: state A: step 12 broken x\n")
    with pytest.raises(InputError, match="garbled residual line"):
        residual.parse_log(log)


def test_strain_and_stretch_at_a_restarts_step(tmp_path):
    run = residual.read_run(make_run(tmp_path / "run"))
    at = run.at(1428)
    assert at["eps/eps_c"] == pytest.approx(1.428) and at["eps"] == pytest.approx(0.01428)
    assert at["stretch"] == 0.0
    tension = residual.read_run(make_run(tmp_path / "tension", stretch=True))
    assert tension.at(2250)["stretch"] == pytest.approx(2.25e-3)
    assert tension.at(2250)["eps"] == 0.0
    with pytest.raises(InputError, match="does not reach the restart's step 3100"):
        run.at(3100)
    # a log from before the tension loading has no stretch column: 0
    old = tmp_path / "old"
    old.mkdir()
    (old / "log.lammps").write_text("Step eps/eps_c\n0 0\n100 1\n")
    assert residual.read_run(old).at(50) == {"eps/eps_c": 0.5, "eps": 0.0, "stretch": 0.0}


def test_spring_stiffness_from_record_log_or_default(tmp_path):
    run = make_run(tmp_path / "a", log_k="50.0")
    assert residual.read_run(run).k == 50.0           # the substituted bond_coeff: what ran
    assert "bond_coeff" in residual.read_run(run).k_from
    (run / "sample.json").write_text(json.dumps({"variables": {"seed": "1", "k": "25"},
                                                 "deck_defaults": {"k": "100.0"}}))
    assert residual.read_run(run).k == 25.0
    assert residual.read_run(run, k=7.0).k == 7.0
    plain = make_run(tmp_path / "b")                    # only the deck's `variable k index`
    assert residual.read_run(plain).k == 100.0 and "variable k" in residual.read_run(plain).k_from
    bare = tmp_path / "c"
    bare.mkdir()
    (bare / "log.lammps").write_text("Step eps/eps_c\n0 0\n")
    assert residual.read_run(bare).k == residual.DEFAULT_K


def test_choice_of_restarts(tmp_path):
    folder, found = residual.find_restarts([make_run(tmp_path / "run")])
    run = residual.read_run(folder)
    assert [s for s, _ in found] == [1000, 2000, 3000]
    assert [s for s, _ in residual.select(found, run, steps=[3000, 1000])] == [1000, 3000]
    assert [s for s, _ in residual.select(found, run, strains=[1.4, 2.9, 2.6])] == [1000, 3000]
    assert residual.select(found, run) == found
    with pytest.raises(InputError, match=r"no restart file of step 1500 \(have: 1000 2000 3000"):
        residual.select(found, run, steps=[1500])
    with pytest.raises(InputError, match="not both"):
        residual.select(found, run, steps=[1000], strains=[1.0])
    # restart files given one by one: their steps from the headers, whatever their names
    renamed = tmp_path / "run" / "late.restart"
    renamed.write_bytes(restart_bytes(2500))
    folder, found = residual.find_restarts([renamed, tmp_path / "run" / "pyrolysis.1000.restart"])
    assert folder == tmp_path / "run" and [s for s, _ in found] == [1000, 2500]
    with pytest.raises(InputError, match="same step 1000"):
        residual.find_restarts([tmp_path / "run" / "pyrolysis.1000.restart"] * 2)
    with pytest.raises(InputError, match="no restart files"):
        residual.find_restarts([tmp_path])


def test_command_runs_each_restart_in_its_folder_and_reuses_it(tmp_path, fake_lmp, deck,
                                                                capsys):
    run = make_run(tmp_path / "run", log_k="50.0")
    argv = ["residual", str(run), "--lmp", fake_lmp, "--deck", deck, "--steps", "1000", "2000",
            "--png", str(tmp_path / "r.png")]
    assert cli.main(argv) == 0
    out, err = capsys.readouterr()
    assert "k = 50 (from" in out and "step 1000: ran" in out and "step 2000: ran" in out
    assert "step 2000: WARNING: in.residual: the settling stopped" in err
    # the restart's folder gets one folder, each probe its own work folder with its log
    assert sorted(p.name for p in (run / "residual").iterdir()) == ["residual.csv", "step-1000",
                                                                    "step-2000"]
    log = (run / "residual" / "step-1000" / "log.lammps").read_text()
    assert "-var stretch 0.0 -var k 50.0" in log and "pyrolysis.1000.restart" in log
    lines = (run / "residual" / "residual.csv").read_text().splitlines()
    assert lines[0].split(",")[:11] == residual.COLUMNS
    first = dict(zip(lines[0].split(","), lines[1].split(",")))
    assert first["step"] == "1000" and float(first["eps/eps_c"]) == 1.0
    assert float(first["E_x/E0"]) == 0.9 and float(first["G/G0"]) == 0.95
    assert float(first["eps"]) == 0.01 and first["settling_broke"] == "1"
    assert (tmp_path / "r.png").stat().st_size > 10000
    # the readable table: a header of the columns and a row per restart
    table = [line for line in out.splitlines()
             if line.split() == residual.COLUMNS or line.split()[:1] in (["1000"], ["2000"])]
    assert table[0].split() == residual.COLUMNS and table[1].split()[:4] == ["1000", "1", "0.9",
                                                                             "0.95"]
    # the same settings again: reused; another probe strain or --rerun: run again
    assert cli.main(argv) == 0
    assert "step 1000: reused" in capsys.readouterr()[0]
    assert cli.main(argv + ["--probe=-2e-6"]) == 0
    out = capsys.readouterr()[0]
    assert "step 1000: ran" in out
    assert "-var probe -2e-06" in (run / "residual" / "step-1000" / "log.lammps").read_text()
    assert cli.main(argv + ["--probe=-2e-6", "--rerun"]) == 0
    assert "step 1000: ran" in capsys.readouterr()[0]


def test_a_decks_error_names_the_restart_and_its_line(tmp_path, fake_lmp, deck, capsys):
    run = make_run(tmp_path / "run")
    code = cli.main(["residual", str(run), "--lmp", fake_lmp, "--deck", deck,
                     "--probe=-0.05", "--strains", "1"])
    out, err = capsys.readouterr()
    assert code == 1 and "Traceback" not in err
    assert (f"pyrocrack residual: {run / 'pyrolysis.1000.restart'}: exit code 1: ERROR: "
            "in.residual: the stretch probe broke 3 springs: use a smaller -var probe (log: "
            f"{run / 'residual' / 'step-1000' / 'log.lammps'})") in err
    assert "1 of 1 restart files failed" in err and not (run / "residual" / "residual.csv").exists()


def test_temperature_axis(tmp_path, fake_lmp, deck, capsys):
    run = make_run(tmp_path / "run")
    table = tmp_path / "T.csv"
    table.write_text("eps,T\n0,773\n0.02,1000\n0.04,1173\n")
    argv = ["residual", str(run), "--lmp", fake_lmp, "--deck", deck, "--png",
            str(tmp_path / "T.png")]
    assert cli.main(argv + ["--temperature", str(table)]) == 0
    assert (tmp_path / "T.png").exists()
    from pyrocrack.analysis import curves
    from pyrocrack.plot import residual_figures
    rows = [{"eps": 0.01}, {"eps": 0.03}]
    x, label = residual_figures.abscissa(rows, curves.read_temperature(table))
    assert np.allclose(x, [886.5, 1086.5]) and "(K)" in label
    capsys.readouterr()
    table.write_text("eps,T\n0,773\n0.02,1000\n")
    assert cli.main(argv + ["--temperature", str(table)]) == 1
    assert "covers eps 0 to 0.02, the restarts 0.01 to 0.03" in capsys.readouterr()[1]
    tension = make_run(tmp_path / "tension", stretch=True)
    assert cli.main(["residual", str(tension), "--lmp", fake_lmp, "--deck", deck, "--png",
                     str(tmp_path / "t.png"), "--temperature", str(tmp_path / "T.csv")]) == 1
    assert "a tension loading" in capsys.readouterr()[1]


@pytest.mark.parametrize("argv, message", [
    (["--np", "0"], "--np must be 1 or more"),
    (["--deck", "no-such-deck"], "no deck no-such-deck"),
    (["--steps", "5"], "no restart file of step 5"),
])
def test_command_line_mistakes_are_one_line(tmp_path, capsys, fake_lmp, argv, message):
    run = make_run(tmp_path / "run")
    deck = tmp_path / "in.residual"
    deck.write_text('print "residual: ..."\n')
    args = ["residual", str(run), "--lmp", fake_lmp] + (argv if "--deck" in argv else
                                                         ["--deck", str(deck)] + argv)
    assert cli.main(args) == 1
    err = capsys.readouterr()[1]
    assert err.startswith("pyrocrack residual: ") and message in err and "Traceback" not in err


def test_lammps_that_does_not_run(tmp_path, capsys, deck):
    run = make_run(tmp_path / "run")
    assert cli.main(["residual", str(run), "--lmp", str(tmp_path / "no-lmp"), "--deck",
                     deck]) == 1
    assert "cannot run" in capsys.readouterr()[1]


def test_the_default_deck_is_the_checkouts():
    assert residual.DECK.exists() and residual.check_deck(residual.DECK) == residual.DECK
    assert os.path.basename(residual.DECK) == "in.residual"
    assert math.isclose(residual.DEFAULT_K, 100.0)


# a fake LAMMPS that takes its time: the deck's stages one after another, each after a thermo
# row of its minimize, as the real deck writes them
SLOW_LMP = r'''#!{python}
import pathlib, re, sys, time
args = sys.argv[1:]
var = {{args[i + 1]: args[i + 2] for i, a in enumerate(args) if a == "-var"}}
log = pathlib.Path(args[args.index("-log") + 1])
step = int(re.search(r"\.(\d+)\.restart$", var["restart"]).group(1))
stages = [f"residual: state A: step {{step}} broken 1 settling_broke 0 stress 0.01 Nseg_t/l 0.5 "
          "Nseg_rule_t/l 0.1 porosity 0 closed 0 open 0 delaminated 0 load 0.5",
          "residual: stretch: E_x 100 E_x/E0 0.9", "residual: shear: G 40 G/G0 0.8"]
log.write_text("LAMMPS (fake)\n")
for k, line in enumerate(stages):
    with open(log, "a") as out:
        out.write(f"   Step          PotEng          Fnorm\n  {{step + 100 * (k + 1)}}  -1  "
                  f"0.{{k + 1}}\nLoop time of 0.1\n")
    time.sleep(0.25)
    with open(log, "a") as out:
        out.write(line + "\n")
'''


def test_a_bar_on_a_terminal_shows_each_probes_stage(tmp_path, deck, monkeypatch, capsys):
    """issue 28, item 11: the probes (minutes each) showed nothing until each ended. On a
    terminal a bar over the probes shows the running one's stage (settling, stretch probe,
    shear probe) with minimize's step and force norm, read from its log; without a terminal
    there is no bar and the output is the lines it was."""
    from pyrocrack.runs import ensemble
    monkeypatch.setattr(ensemble, "POLL_SECONDS", 0.05)
    slow = tmp_path / "slow-lmp"
    slow.write_text(SLOW_LMP.format(python=sys.executable))
    slow.chmod(slow.stat().st_mode | stat.S_IXUSR)
    run = make_run(tmp_path / "run")
    argv = ["residual", str(run), "--lmp", str(slow), "--deck", deck, "--steps", "1000", "2000"]

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    screen = Terminal()
    monkeypatch.setattr(sys, "stderr", screen)
    assert cli.main(argv) == 0
    shown = screen.getvalue()
    for text in ("step 1000: settling, step 1100, fnorm 0.1",
                 "step 1000: stretch probe, step 1200, fnorm 0.2",
                 "step 2000: shear probe, step 2300, fnorm 0.3", "1/2", "residual"):
        assert text in shown, text
    out = capsys.readouterr()[0]
    assert "step 1000: ran in" in out and "step 2000: ran in" in out
    monkeypatch.setattr(sys, "stderr", io.StringIO())    # a pipe: no bar
    assert cli.main(argv + ["--rerun"]) == 0
    assert sys.stderr.getvalue() == ""
    assert residual.stage(tmp_path / "no-log", None) == "settling"
