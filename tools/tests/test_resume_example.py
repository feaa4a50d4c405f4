"""End to end with the real LAMMPS: a sample of the flagship deck killed at random points, again
and again, and resumed by the ensemble runner ends with the record of the uninterrupted run
(thermo rows and dump snapshots, no gap, no repeated step); a sample made by other settings is
refused; a failed sample reports the LAMMPS ERROR line."""
import pathlib
import random
import re
import shutil
import subprocess
import threading
import time


from pyrocrack import cli
from pyrocrack.io import dump
from pyrocrack.runs import ensemble, sample

TOP = pathlib.Path(__file__).resolve().parents[2]
DECK = TOP / "examples" / "pyrolysis" / "in.pyrolysis"
# thermo every 10 steps, so that the log reaches the file (LAMMPS buffers it) between kills
SMALL = {"nx": 40, "ny": 10, "steps": 2000, "out": 10}
DUMPS = ("dump.pyrolysis.atoms", "dump.pyrolysis.bonds", "dump.pyrolysis.cracks")


def killing_popen(lengths, commands):
    """subprocess.Popen that kills each LAMMPS it starts once its log file shows the next
    length of steps run (LAMMPS is then up to about 150 steps further, as the log reaches the
    file in blocks: a random point of the run), until no lengths are left; it records the
    commands."""
    def popen(cmd, cwd, **options):
        commands.append(cmd)
        process = subprocess.Popen(cmd, cwd=cwd, **options)
        if lengths:
            start = int(cmd[cmd.index("resume") + 1].split(".")[1]) if "resume" in cmd else 0
            target, log = start + lengths.pop(0), cwd / cmd[cmd.index("-log") + 1]

            def watch():
                while process.poll() is None:
                    row = ensemble.latest_row(log)
                    if row and row["Step"] >= target:
                        process.kill()
                    time.sleep(0.002)
            threading.Thread(target=watch, daemon=True).start()
        return process
    return popen


def test_killed_sample_resumes_to_the_uninterrupted_record(lmp, tmp_path):
    assert ensemble.run_sample(lmp, DECK, 7, tmp_path / "full", SMALL) == "ran"
    full = tmp_path / "full" / "seed-7"
    assert ensemble.run_sample(lmp, DECK, 7, tmp_path / "full", SMALL) == "skipped"

    rng = random.Random(10)
    lengths = [100] + [rng.randrange(0, 700) for _ in range(5)]
    commands = []
    popen = killing_popen(lengths, commands)
    kills = 0
    while True:
        try:
            outcome = ensemble.run_sample(lmp, DECK, 7, tmp_path / "killed", SMALL,
                                          popen=popen)
            break
        except ensemble.SampleError as error:
            assert "killed by signal 9 (SIGKILL)" in str(error)
            kills += 1
    killed = tmp_path / "killed" / "seed-7"
    assert kills >= 4 and outcome == "resumed", (kills, commands)
    # resumed again and again, from several restart files
    resumes = [c[c.index("resume") + 1] for c in commands if "resume" in c]
    assert len(resumes) >= 4 and len(set(resumes)) >= 2, resumes

    reference, record = sample.read_record(full), sample.read_record(killed)
    assert record["Step"] == reference["Step"] == list(range(0, 2001, 10))
    assert reference["broken"][-1] > 0    # springs broke: the comparison is not trivial
    for column in reference:
        if column != "CPULeft":
            # the same values, the undefined ones (nan: the spacing before two cracks) included
            assert ([repr(v) for v in record[column]] == [repr(v) for v in reference[column]]
                    ), column
    for name in DUMPS:
        assert [s for s, _, _ in dump.split(killed / name)] == list(range(0, 2001, 200))
        assert (killed / name).read_bytes() == (full / name).read_bytes(), name
    assert not list(killed.glob("*.part")) and not list(killed.glob("*.tmp"))
    # the profile: every step once and in order, the blocks those of the uninterrupted run
    # (issue 28, item 4: after kill -9 and a resume it repeated and reordered steps)
    killed_blocks = sample.ave_time_blocks(killed / "profile.pyrolysis")[1]
    full_blocks = sample.ave_time_blocks(full / "profile.pyrolysis")[1]
    assert [step for step, _ in killed_blocks] == list(range(0, 2001, 200))
    assert killed_blocks == full_blocks


def test_other_settings_are_refused_and_errors_reported(lmp, tmp_path, capsys):
    small = dict(SMALL, steps=200, out=100)
    assert ensemble.run_ensemble(lmp, DECK, [1], tmp_path / "runs", small) == {1: "ran"}
    capsys.readouterr()
    common = ["ensemble", "--lmp", lmp, "--seeds", "1", "--out", str(tmp_path / "runs")]
    options = [f"--var={k}={v}" for k, v in small.items()]
    assert cli.main(common + [str(DECK)] + options) == 0
    assert capsys.readouterr().out.splitlines() == ["seed 1: skipped", "1 skipped"]

    assert cli.main(common + [str(DECK)] + options[1:] + ["--var", "nx=60"]) == 1
    assert "refused: made with other settings: -var nx 40 -> 60. Delete" in capsys.readouterr().err
    deck = tmp_path / "in.pyrolysis"
    shutil.copy(DECK, deck)
    with open(deck, "a") as handle:    # issue 20, item 8: a comment is no change of the deck
        handle.write("# changed\n")
    assert cli.main(common + [str(deck)] + options) == 0
    assert capsys.readouterr().out.splitlines() == ["seed 1: skipped", "1 skipped"]
    with open(deck, "a") as handle:
        handle.write("variable unused equal 1\n")
    assert cli.main(common + [str(deck)] + options) == 1
    assert "the deck changed" in capsys.readouterr().err

    assert cli.main(common[:-1] + [str(tmp_path / "bad"), str(DECK)] + options
                    + ["--var", "dt=abc"]) == 1
    error = capsys.readouterr().err
    log = tmp_path / "bad" / "seed-1" / "log.lammps"
    # the deck checks its variables first: LAMMPS names the one that is no number
    assert error.startswith("seed 1: failed: exit code 1: ERROR: ") and "Variable dt" in error
    # the failure names its log; without a terminal the runner's progress line follows it
    failure, _, progress = error.partition("\npyrocrack ensemble: ")
    assert failure.rstrip().endswith(f"(log: {log})")
    assert progress.startswith("1/1 samples done")


def test_version_names_lammps_its_library_and_the_plugin_files(lmp, build):
    version = ensemble.lammps_version(lmp)
    assert version["lammps"].startswith("LAMMPS (")
    cache = (build / "CMakeCache.txt").read_text()
    library = pathlib.Path(re.search(r"^LAMMPS_BUILD_DIR:PATH=(.*)$", cache, re.M).group(1))
    assert version["lammps_library"] == {"liblammps.so.0": ensemble.sha256(library / "liblammps.so.0")}
    plugin = build / "lib" / "pyrocrackplugin.so"
    if "PYROCRACK_COMPILED_IN:BOOL=ON" in cache:
        assert version["plugins"] == {}    # the styles are in the library
        return
    assert version["plugins"]["pyrocrackplugin.so"] == ensemble.sha256(plugin)
    assert "pyrocrackstyles.so" in version["plugins"]


def deck(lmp, folder, variables, log):
    command = [lmp, "-in", str(DECK), "-log", log, "-nocite"]
    for name, value in variables.items():
        command += ["-var", name, str(value)]
    return subprocess.run(command, cwd=folder, capture_output=True, text=True)


def test_a_resume_by_hand_errs_on_a_mistyped_file_and_appends_to_the_dumps(lmp, tmp_path):
    """issue 20, item 9: a mistyped -var resume file rebuilt the scene and overwrote the dumps
    with exit code 0; a correct one overwrote dump.pyrolysis.atoms, which then started at the
    resumed step."""
    small = {**SMALL, "steps": 400, "out": 100}
    assert deck(lmp, tmp_path, small, "log.lammps").returncode == 0
    first = {name: (tmp_path / name).read_bytes() for name in DUMPS}
    typo = deck(lmp, tmp_path, {**small, "resume": "pyrolysis.200.restrat"}, "log.typo.lammps")
    assert typo.returncode != 0
    assert re.search(r"ERROR: .*pyrolysis\.200\.restrat", typo.stdout), typo.stdout[-2000:]
    assert {name: (tmp_path / name).read_bytes() for name in DUMPS} == first
    resumed = deck(lmp, tmp_path, {**small, "resume": "pyrolysis.200.restart"},
                   "log.resumed.200.lammps")
    assert resumed.returncode == 0, resumed.stdout[-2000:]
    for name in DUMPS:
        steps = [step for step, _, _ in dump.split(tmp_path / name)]
        # the first run's record, then the resume's from its restart step on
        assert steps == [0, 40, 80, 120, 160, 200, 240, 280, 320, 360, 400,
                         200, 240, 280, 320, 360, 400], (name, steps)
        # the last snapshot of each step is the resumed run's, the same as the first run's
        assert dump.snapshot_at(tmp_path / name, 400)[2].tolist() == \
            dump.parse(tmp_path / name, dump.split(tmp_path / name)[10])[2].tolist()
    record = sample.read_record(tmp_path)
    assert record["Step"] == list(range(0, 401, 100))
