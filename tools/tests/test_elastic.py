"""End to end with the real LAMMPS: the elastic constants of the intact triangular lattice of
spring/weibull springs (examples/elastic/in.elastic) against the exact values of an infinite
lattice of central springs of stiffness k and spacing s at unit thickness (docs/elastic.md):
lambda = mu = G = sqrt(3) k / 4, E = 2 k / sqrt(3), nu = 1/3, in both lattice orientations,
within 1 %; and the paper's loading (the rest-length law, x held, y free) against the stress and
the transverse strain it implies. The exact values are computed here from the lattice sum,
independently of the deck's closed form, which they check too."""
import math
import pathlib
import re
import subprocess

import numpy as np
import pytest

TOP = pathlib.Path(__file__).resolve().parents[2]
DECK = TOP / "examples" / "elastic" / "in.elastic"
TOLERANCE = 0.01
LINE = re.compile(r"(\w+) = (\S+)(?: exact (\S+))?")


def stiffness_from_lattice_sum(k, s, theta0):
    """C_ijkl = (k s^2 / A0) sum_a n_i n_j n_k n_l over the three spring directions theta0 + 0,
    60, 120 degrees; A0 = sqrt(3)/2 s^2 is the area per atom (three springs per atom)."""
    area = math.sqrt(3.0) / 2.0 * s * s
    stiffness = np.zeros((2, 2, 2, 2))
    for a in range(3):
        theta = theta0 + a * math.pi / 3.0
        n = np.array([math.cos(theta), math.sin(theta)])
        stiffness += k * s * s / area * np.einsum("i,j,k,l->ijkl", n, n, n, n)
    return stiffness


def exact(k):
    """The lattice's constants from the lattice sum itself (not from the closed form the deck
    and docs/elastic.md print, lambda = mu = sqrt(3) k / 4, which the tests check): C11, C12 from
    the stiffness tensor, E, nu, G by solving the elastic problems with its Voigt compliance
    (engineering shear strain gamma = 2 e_xy)."""
    c = stiffness_from_lattice_sum(k, 1.0, 0.0)
    voigt = np.array([[c[0, 0, 0, 0], c[0, 0, 1, 1], c[0, 0, 0, 1]],
                      [c[1, 1, 0, 0], c[1, 1, 1, 1], c[1, 1, 0, 1]],
                      [c[0, 1, 0, 0], c[0, 1, 1, 1], c[0, 1, 0, 1]]])
    compliance = np.linalg.inv(voigt)
    return {"C11": c[0, 0, 0, 0], "C12": c[0, 0, 1, 1], "E": 1.0 / compliance[0, 0],
            "nu": -compliance[1, 0] / compliance[0, 0], "G": 1.0 / compliance[2, 2]}


def run_deck(lmp, cwd, **variables):
    """Run the deck; {name: (value, the deck's exact value or None)} of its `elastic:` lines."""
    command = [lmp, "-in", str(DECK), "-log", "log.lammps", "-echo", "none"]
    for name, value in variables.items():
        command += ["-var", name, str(value)]
    done = subprocess.run(command, cwd=cwd, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    results = {}
    for line in done.stdout.splitlines():
        if line.startswith("elastic: "):
            for name, value, reference in LINE.findall(line):
                results[name] = (float(value), float(reference) if reference else None)
    return results


def close(value, reference, tolerance=TOLERANCE):
    return abs(value - reference) <= tolerance * abs(reference)


def check_lattice(results, orient):
    """A perfect periodic triangular lattice, stress-free, turned as asked."""
    atoms, bonds = results["atoms"][0], results["bonds"][0]
    assert atoms == 168 and bonds == 3 * atoms, (atoms, bonds)
    along, across = (results["spring_dx"][0], results["spring_dy"][0])
    if orient == "y":
        along, across = across, along
    assert along == pytest.approx(1.0, abs=1e-9) and across == pytest.approx(math.sqrt(3) / 2, abs=1e-9)
    assert results["prestress"][0] < 1e-10


def check_exact(results, names, k):
    """Every measured constant within 1 % of the exact one; the deck prints the same exact values."""
    values = exact(k)
    for name in names:
        measured, printed = results[name]
        reference = values[name.split("_")[0]]
        assert printed == pytest.approx(reference, rel=1e-8), (name, printed, reference)
        assert close(measured, reference), (name, measured, reference)


@pytest.mark.parametrize("orient", ["x", "y"])
def test_tension_gives_young_modulus_and_poisson_ratio(lmp, tmp_path, orient):
    results = run_deck(lmp, tmp_path, orient=orient, mode="tension")
    check_lattice(results, orient)
    # uniaxial stress (box relaxed in y), and the same from uniaxial strain with the 2D relations
    check_exact(results, ["E", "nu", "C11", "C12", "C11_energy", "nu_strain", "E_strain"], 100.0)
    assert abs(results["syy_residual"][0]) < 1e-6 * results["E"][0] * 1e-4   # 1e-6 sigma_xx
    # the springs' forces per applied stress tell the orientation: with springs along x only they
    # are stretched (sqrt(3)/2 s sigma) and the +-60 degree springs carry nothing; turned by 90
    # degrees the +-30 degree springs carry s sigma / sqrt(3) and the springs along y are compressed
    tension, compression = {"x": (math.sqrt(3) / 2, 0.0), "y": (1 / math.sqrt(3), 0.5 / math.sqrt(3))}[orient]
    assert close(results["spring_tension_per_stress"][0], tension)
    assert abs(results["spring_compression_per_stress"][0] - compression) < TOLERANCE * tension


@pytest.mark.parametrize("orient", ["x", "y"])
def test_simple_shear_gives_shear_modulus(lmp, tmp_path, orient):
    results = run_deck(lmp, tmp_path, orient=orient, mode="shear")
    check_lattice(results, orient)
    check_exact(results, ["G", "G_energy"], 100.0)
    assert results["normal_residual"][0] < 1e-2       # normal stresses are of second order
    assert close(results["spring_force_per_stress"][0], 1.0)


@pytest.mark.parametrize("orient", ["x", "y"])
def test_constants_scale_with_k_and_minimize_finds_the_homogeneous_state(lmp, tmp_path, orient):
    """Another k, a larger strain, and random displacements of the atoms after straining, that
    the minimizer must remove: the same constants (a deck that ignored k, or a minimizer that
    stopped early, would fail)."""
    k = 37.5
    tension = run_deck(lmp, tmp_path, orient=orient, mode="tension", k=k, strain=1e-3, jiggle=0.02)
    check_exact(tension, ["E", "nu", "C11", "C12"], k)
    shear = run_deck(lmp, tmp_path, orient=orient, mode="shear", k=k, strain=1e-3, jiggle=0.02)
    check_exact(shear, ["G"], k)
    # isotropy: E = 2 G (1 + nu) holds between the two runs
    assert close(tension["E"][0], 2.0 * shear["G"][0] * (1.0 + tension["nu"][0]))


@pytest.mark.parametrize("orient", ["x", "y"])
def test_matrix_shrinkage_with_x_held_and_y_free(lmp, tmp_path, orient):
    """The paper's loading: only the matrix part s - 2 r_f of a spring shrinks (Eq. Kantenlange2),
    so the lattice's free strain is -(1 - 2 r_f/s) eps; held in x and free in y it carries
    sigma_xx = E (1 - 2 r_f/s) eps and contracts by e_yy = -(1 + nu)(1 - 2 r_f/s) eps."""
    vf = 0.6
    results = run_deck(lmp, tmp_path, orient=orient, mode="shrink", vf=vf)
    check_lattice(results, orient)
    beta = 1.0 - 2.0 * math.sqrt(vf * math.sqrt(3.0)) / math.sqrt(2.0 * math.pi)
    assert results["shrink_beta"][0] == pytest.approx(beta, rel=1e-8)
    values = exact(100.0)
    assert close(results["shrink_stress"][0], values["E"] * beta)
    assert close(results["shrink_eyy"][0], -(1.0 + values["nu"]) * beta)
    assert abs(results["syy_residual"][0]) < 1e-6 * results["shrink_stress"][0] * 1e-4   # y free
    # springs along x carry k (s - 2 r_f) eps, as if held at both ends; turned, 2/3 of that
    assert close(results["shrink_spring_tension"][0], {"x": 1.0, "y": 2.0 / 3.0}[orient])


def test_wrong_values_are_refused(lmp, tmp_path):
    """The check itself: a modulus 2 % off, or nu = 1/4 (the value of a plane-strain reading),
    is not accepted; an unknown orientation stops the deck."""
    values = exact(100.0)
    assert not close(1.02 * values["E"], values["E"])
    assert not close(0.25, values["nu"])
    done = subprocess.run([lmp, "-in", str(DECK), "-log", "none", "-var", "orient", "z"],
                          cwd=tmp_path, capture_output=True, text=True, timeout=60)
    assert done.returncode == 1 and "orient must be x or y, not z" in done.stdout
