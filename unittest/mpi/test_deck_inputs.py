"""The flagship deck (examples/pyrolysis/in.pyrolysis) refuses every bad value of its variables
before it builds anything, with a one-line message that names the variable (issue 28, item 7).
Before, `integrator foo` ran fix nve; nx 2, nx 10.5, ny 1, ny 2, eps_max -0.06 and out 0 ran;
nx 1 and steps 0 stopped with "Divide by 0", nx 0 and ny -5 with "Illegal region block", vf -0.5
with "Sqrt of negative", dt -0.035 and damping -1 were blamed on the timestep."""
import pathlib
import subprocess

import pytest

import harness

TOP = pathlib.Path(__file__).resolve().parents[2]
DECK = TOP / "examples" / "pyrolysis" / "in.pyrolysis"

BAD = [
    ("integrator", "foo", "integrator must be gear, nve or quasistatic, not foo"),
    ("nx", "2", "nx (fibres per row) must be a whole number >= 3, not 2"),
    ("nx", "1", "nx (fibres per row) must be a whole number >= 3, not 1"),
    ("nx", "0", "nx (fibres per row) must be a whole number >= 3, not 0"),
    ("nx", "10.5", "nx (fibres per row) must be a whole number >= 3, not 10.5"),
    ("ny", "1", "ny (rows of the ply) must be a whole number >= 3, not 1"),
    ("ny", "2", "ny (rows of the ply) must be a whole number >= 3, not 2"),
    ("ny", "-5", "ny (rows of the ply) must be a whole number >= 3, not -5"),
    ("steps", "0", "steps must be a whole number >= 1, not 0"),
    ("out", "0", "out (the thermo interval) must be a whole number >= 1, not 0"),
    ("vf", "-0.5", "vf (fibre volume fraction) must lie in (0, 0.9069), the densest packing, not -0.5"),
    ("vf", "0.95", "vf (fibre volume fraction) must lie in (0, 0.9069), the densest packing, not 0.95"),
    ("dt", "-0.035", "dt must be > 0, not -0.035"),
    ("damping", "-1", "damping must be >= 0, not -1"),
    ("eps_max", "-0.06", "eps_max must be >= 0 (the matrix shrinks), not -0.06"),
    ("m", "0", "the Weibull moduli m and mi must be > 0, not 0 and 4"),
    ("F0", "-0.2", "F0, F0i, k and ki must be > 0, not -0.2, 0.3, 100.0, 100.0"),
]


def run_deck(tmp_path, name, value):
    variables = {"nx": "30", "ny": "6", "steps": "200", "dumps": "no", name: value}
    cmd = [harness.LMP, "-in", str(DECK), "-log", "log.lammps", "-nocite"]
    for key, given in variables.items():
        cmd += ["-var", key, given]
    return subprocess.run(cmd, cwd=tmp_path, env=harness.mpi_env(), capture_output=True, text=True,
                          timeout=120)


@pytest.mark.parametrize("name,value,message", BAD, ids=[f"{n}={v}" for n, v, _ in BAD])
def test_bad_variable_is_refused_by_name(tmp_path, name, value, message):
    proc = run_deck(tmp_path, name, value)
    assert proc.returncode != 0, f"-var {name} {value} ran (exit 0)"
    assert f"in.pyrolysis: {message}" in proc.stdout, proc.stdout[-2000:]
    # refused before the scene is built: no atoms were created
    assert "Created" not in proc.stdout, f"-var {name} {value}: the scene was built first"


def test_good_values_pass_the_checks(tmp_path):
    proc = run_deck(tmp_path, "eps_max", "0.0")    # the scene at rest: allowed in the dynamics
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """A tension run at 30 x 6 of 400 steps with its restart files and pyrolysis.scene."""
    folder = tmp_path_factory.mktemp("built")
    cmd = [harness.LMP, "-in", str(DECK), "-log", "log.lammps", "-nocite", "-var", "nx", "30",
           "-var", "ny", "6", "-var", "steps", "400", "-var", "loading", "tension", "-var", "dumps",
           "no"]
    proc = subprocess.run(cmd, cwd=folder, env=harness.mpi_env(), capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stdout[-2000:]
    return folder


def resume(folder, *variables):
    cmd = [harness.LMP, "-in", str(DECK), "-log", "log.resumed", "-nocite", "-var", "resume",
           "pyrolysis.200.restart", *variables]
    return subprocess.run(cmd, cwd=folder, env=harness.mpi_env(), capture_output=True, text=True,
                          timeout=120)


# issue 28, item 5: a new -var nx was ignored, -var m 10 relabelled eps/eps_c while the springs kept
# m = 4, and a tension run resumed without -var loading tension went on as shrinkage (stress 0)
@pytest.mark.parametrize("name,value,built_value", [("nx", "40", "30"), ("m", "10", "4"),
                                                    ("loading", "shrinkage", "tension")])
def test_a_resume_that_contradicts_the_scene_is_refused(built, name, value, built_value):
    proc = resume(built, "-var", name, value)
    assert proc.returncode != 0, f"resumed with -var {name} {value}"
    want = (f"in.pyrolysis: resume: -var {name} {value} contradicts the scene of the run ({name} "
            f"{built_value} in pyrolysis.scene): leave it out or give {built_value}")
    assert want in proc.stdout, proc.stdout[-2000:]


def test_a_resume_takes_the_scene_from_its_file(built):
    # no variable given but the restart file: the tension scene of 30 x 6 goes on
    proc = resume(built)
    assert proc.returncode == 0, proc.stdout[-2000:]
    log = (built / "log.resumed").read_text()
    stress = [float(line.split()[4]) for line in log.splitlines()
              if line.strip() and line.split()[0] in ("300", "400")]
    assert len(stress) == 2 and all(s != 0.0 for s in stress), stress    # tension: stress > 0


def test_a_resume_elsewhere_needs_the_scene_file(tmp_path, built):
    (tmp_path / "pyrolysis.200.restart").write_bytes((built / "pyrolysis.200.restart").read_bytes())
    proc = resume(tmp_path)
    assert proc.returncode != 0
    assert ("in.pyrolysis: resume pyrolysis.200.restart: pyrolysis.scene (the variables of the "
            "scene, written when it was built) is not in this folder") in proc.stdout
