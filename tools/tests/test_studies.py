"""The studies of examples/ in a reduced size, with the real LAMMPS: each one command that ends
with the paper's figures, and the -partition mode giving the same samples as the ensemble runner."""
import csv
import os
import pathlib
import shutil
import subprocess

import pytest

from pyrocrack.analysis import curves
from pyrocrack.runs import ensemble

TOP = pathlib.Path(__file__).resolve().parents[2]
SMALL = ["--var", "steps=1000", "--var", "out=100"]


@pytest.fixture
def examples(tmp_path):
    for name in ("pyrolysis", "disorder", "thickness", "rate"):
        shutil.copytree(TOP / "examples" / name, tmp_path / name,
                        ignore=shutil.ignore_patterns("runs", "*.png", "*.csv", "log.*", "dump.*"))
    shutil.copy(TOP / "examples" / "study.sh", tmp_path / "study.sh")
    return tmp_path


def test_reduced_studies_share_their_samples_and_draw_their_figures(build, examples):
    """The disorder study, then the thickness study: each ends with its figures, both keep their
    samples in one store, and the thickness study's ny = 20 is the disorder study's m = 4,
    skipped (run once: issue 30's 54 distinct runs of 63)."""
    # the disorder study fixes ny itself (NY, default 20): a --var ny would be given twice
    # the scripts' pyrocrack and analyse.py import the checkout's tools: no __pycache__ there
    env = dict(os.environ, PYROCRACK_BIN=str(build / "bin"), NX="30", NY="20", SEEDS="1-2",
               PYTHONDONTWRITEBYTECODE="1")
    said = {}
    for study in ("disorder", "thickness"):
        said[study] = subprocess.run(["sh", str(examples / study / "run.sh"), *SMALL], env=env,
                                     check=True, capture_output=True, text=True).stdout
    scenes = sorted(p.name.rsplit("-", 1)[0] for p in (examples / "runs").iterdir())
    assert scenes == sorted(["nx30-m2-ny20", "nx30-m4-ny20", "nx30-m10-ny20", "nx30-m4-ny10",
                             "nx30-m4-ny30", "nx30-m4-ny40"])
    for folder in (examples / "runs").iterdir():
        for seed in (1, 2):
            assert (folder / f"seed-{seed}" / "finished").exists()
    assert "m=4 seed 1: ran" in said["disorder"]
    assert "ny=20 seed 1: skipped" in said["thickness"] and "ny=10 seed 1: ran" in said["thickness"]
    for study, first in (("disorder", "m2"), ("thickness", "ny10")):
        for png in ("crackdist.png", "porosity.png", f"snapshot-{first}.png"):
            assert (examples / study / png).stat().st_size > 10000
        with open(examples / study / "crackdist.csv") as handle:
            rows = list(csv.reader(handle))
        assert len(rows) > 5 and any("Nseg_t/l" in column for column in rows[0])


def test_partition_mode_gives_the_ensemble_runner_samples(build, examples):
    lmp = str(build / "bin" / "lmp")
    deck = examples / "pyrolysis"
    small = {"nx": 30, "ny": 8, "steps": 1000, "out": 100}
    ensemble.run_sample(lmp, deck / "in.pyrolysis", 2, examples / "ensemble", small)
    command = ["mpirun", "-np", "2", "--oversubscribe", lmp, "-partition", "2x1",
               "-in", "in.partition", "-var", "seeds", "1 2", "-var", "runs", "partitioned"]
    for name, value in small.items():
        command += ["-var", name, str(value)]
    subprocess.run(command, cwd=deck, env=ensemble.mpi_env(), check=True,
                   stdout=subprocess.DEVNULL)
    by_runner = curves.thermo_table([examples / "ensemble" / "seed-2" / "log.lammps"])
    by_partition = curves.thermo_table([deck / "partitioned" / "seed-2" / "log.lammps"])
    other_seed = curves.thermo_table([deck / "partitioned" / "seed-1" / "log.lammps"])
    assert by_partition["broken"][-1] > 0
    for column in ("Step", "broken", "cracks", "Nseg", "porosity"):
        assert list(by_partition[column]) == list(by_runner[column])
    assert list(other_seed["broken"]) != list(by_runner["broken"])


def test_partition_mode_takes_an_absolute_deck_path(build, examples, tmp_path):
    """-var deck /abs/in.pyrolysis from another folder (it became ${PWD}//abs/... and failed)."""
    lmp = str(build / "bin" / "lmp")
    deck = examples / "pyrolysis"
    command = ["mpirun", "-np", "2", "--oversubscribe", lmp, "-partition", "2x1",
               "-in", str(deck / "in.partition"), "-var", "seeds", "3 4", "-var", "runs", "abs",
               "-var", "deck", str((deck / "in.pyrolysis").resolve()), "-var", "nx", "20",
               "-var", "ny", "6", "-var", "steps", "200", "-var", "out", "100"]
    subprocess.run(command, cwd=tmp_path, env=ensemble.mpi_env(), check=True,
                   stdout=subprocess.DEVNULL)
    for seed in (3, 4):
        table = curves.thermo_table([tmp_path / "abs" / f"seed-{seed}" / "log.lammps"])
        assert list(table["Step"]) == [0, 100, 200]


def test_flagship_deck_takes_any_number_of_steps(build, tmp_path):
    """333 steps: dumps every 33 steps and at the end, restarts every 83 steps (the deck failed
    with "Expected integer parameter" unless steps was a multiple of 20)."""
    deck = TOP / "examples" / "pyrolysis" / "in.pyrolysis"
    subprocess.run([str(build / "bin" / "lmp"), "-in", str(deck), "-var", "nx", "30", "-var", "ny",
                    "6", "-var", "steps", "333", "-var", "out", "111", "-screen", "none"],
                   cwd=tmp_path, check=True)
    steps = [int(line.split()[0]) for line in
             (tmp_path / "dump.pyrolysis.atoms").read_text().split("ITEM: TIMESTEP\n")[1:]]
    # and the final state (issue 28, item 12: the "last" snapshot was step 330 of 333)
    assert steps == list(range(0, 334, 33)) + [333]
    assert sorted(int(p.name.split(".")[1]) for p in tmp_path.glob("pyrolysis.[0-9]*.restart")) \
        == [83, 166, 249, 332]
