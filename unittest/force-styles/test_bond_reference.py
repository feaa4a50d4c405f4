"""The stored reference of bond-spring_weibull.yaml against an independent calculation.

LAMMPS's test_bond_style checks the bond style against the reference values the yaml file
stores (init_energy, init_forces, init_stress), which were written by the style itself
(test_bond_style -g). This test recomputes them from LAMMPS's data.fourmol and the yaml file's
bond coefficients with the laws of the doc page (docs/bond_spring_weibull.rst): a spring pulls
with k (r - l0), l0 = rcore + (r0 - rcore)(1 - eps); a contact pushes with kc (d - r) for r < d
only; no spring breaks in the setup evaluation.

usage (ctest styles.reference): pytest test_bond_reference.py, with PYROCRACK_FOURMOL_DATA
naming LAMMPS's unittest/force-styles/tests/data.fourmol.
"""
import os
import pathlib

import numpy as np
import pytest
import yaml

HERE = pathlib.Path(__file__).resolve().parent
REFERENCE = HERE / "bond-spring_weibull.yaml"


def data_section(lines, name):
    """The rows of a data-file section (the header line starts with `name`)."""
    start = next(i for i, line in enumerate(lines) if line.startswith(name))
    rows = []
    for line in lines[start + 2:]:
        if not line.strip():
            break
        rows.append(line.split())
    return rows


def read_fourmol(path):
    lines = pathlib.Path(path).read_text().splitlines()
    box = []
    for axis in "xyz":
        lo, hi = next(line.split()[:2] for line in lines if line.endswith(f"{axis}lo {axis}hi"))
        box.append(float(hi) - float(lo))
    atoms = {int(row[0]): np.array([float(v) for v in row[4:7]]) for row in data_section(lines, "Atoms")}
    bonds = [(int(row[1]), int(row[2]), int(row[3])) for row in data_section(lines, "Bonds")]
    return np.array(box), atoms, bonds


def bond_laws(coeff_block):
    """type -> (law, stiffness, length) with length l0 for a spring, d for a contact."""
    laws = {}
    for line in coeff_block.strip().splitlines():
        words = line.split()
        bond_type, law = int(words[0]), words[1]
        if law == "spring":
            k, r0, rcore = float(words[2]), float(words[5]), float(words[6])
            eps = float(words[words.index("eps") + 1]) if "eps" in words else 0.0
            laws[bond_type] = ("spring", k, rcore + (r0 - rcore) * (1.0 - eps))
        else:
            laws[bond_type] = ("contact", float(words[2]), float(words[3]))
    return laws


def bond_force_and_energy(law, stiffness, length, r):
    """fbond (force / r, LAMMPS's sign: positive pushes apart) and the energy of one bond."""
    if law == "spring":
        stretch = r - length
        return -stiffness * stretch / r, 0.5 * stiffness * stretch**2
    overlap = length - r
    if overlap <= 0.0:
        return 0.0, 0.0
    return stiffness * overlap / r, 0.5 * stiffness * overlap**2


def setup_evaluation(box, atoms, bonds, laws):
    energy, virial = 0.0, np.zeros(6)
    forces = {tag: np.zeros(3) for tag in atoms}
    for bond_type, i, j in bonds:
        delta = atoms[i] - atoms[j]
        delta -= box * np.round(delta / box)
        fbond, e = bond_force_and_energy(*laws[bond_type], np.linalg.norm(delta))
        energy += e
        forces[i] += fbond * delta
        forces[j] -= fbond * delta
        dx, dy, dz = delta
        virial += fbond * np.array([dx * dx, dy * dy, dz * dz, dx * dy, dx * dz, dy * dz])
    return energy, forces, virial


@pytest.fixture(scope="module")
def reference():
    return yaml.safe_load(REFERENCE.read_text())


@pytest.fixture(scope="module")
def scene(reference):
    data = os.environ.get("PYROCRACK_FOURMOL_DATA")
    if not data or not pathlib.Path(data).is_file():
        pytest.fail("PYROCRACK_FOURMOL_DATA must name LAMMPS's unittest/force-styles/tests/data.fourmol")
    return (*read_fourmol(data), bond_laws(reference["bond_coeff"]))


@pytest.fixture(scope="module")
def computed(scene):
    return setup_evaluation(*scene)


def test_every_branch_of_the_laws_is_exercised(scene):
    """Stretched springs, contacts that touch and contacts that do not."""
    box, atoms, bonds, laws = scene
    states = set()
    for bond_type, i, j in bonds:
        delta = atoms[i] - atoms[j]
        r = np.linalg.norm(delta - box * np.round(delta / box))
        law, _, length = laws[bond_type]
        states.add((law, r > length))
    assert {("spring", True), ("contact", True), ("contact", False)} <= states


def test_init_energy(reference, computed):
    assert computed[0] == pytest.approx(reference["init_energy"], rel=1e-12)


def test_init_forces(reference, computed):
    stored = {int(row.split()[0]): np.array([float(v) for v in row.split()[1:]])
              for row in reference["init_forces"].strip().splitlines()}
    assert stored.keys() == computed[1].keys()
    for tag, force in computed[1].items():
        np.testing.assert_allclose(stored[tag], force, rtol=1e-10, atol=1e-11, err_msg=f"atom {tag}")


def test_init_stress(reference, computed):
    stored = np.array([float(v) for v in reference["init_stress"].split()])
    np.testing.assert_allclose(stored, computed[2], rtol=1e-10, atol=1e-11)


def test_equilibrium_distances(reference):
    laws = bond_laws(reference["bond_coeff"])
    stored = [float(v) for v in str(reference["equilibrium"]).split()]
    assert int(stored[0]) == len(laws)
    np.testing.assert_allclose(stored[1:], [laws[t][2] for t in sorted(laws)], rtol=1e-14)
