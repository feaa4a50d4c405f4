"""End to end with the real LAMMPS: examples/stress/in.stress, small (ny = 11, t = 8.66 s; cracks
17 s = 1.96 t apart; outer segments 50 s), its thickness-averaged sigma_xx against the exact
far-field stress and against Hashin's rigid-ply analysis (docs/stress.md)."""
import pathlib
import subprocess

import numpy as np
import pytest

from pyrocrack.theory import hashin

TOP = pathlib.Path(__file__).resolve().parents[2]
DECK = TOP / "examples" / "stress" / "in.stress"
SMALL = {"ny": 11, "gap": 17, "outer": 50, "eps": 1.0e-4}


def run_deck(lmp, tmp_path, **extra):
    cmd = [lmp, "-in", str(DECK), "-log", "log.lammps"]
    for key, value in {**SMALL, **extra}.items():
        cmd += ["-var", key, str(value)]
    run = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    log = (tmp_path / "log.lammps").read_text()
    assert "Stopping criterion = force tolerance" in log
    assert "broken = 0" in log
    return hashin.read_profile(tmp_path / "profile.stress")


@pytest.fixture
def profile(lmp, tmp_path):
    return run_deck(lmp, tmp_path)


def test_far_field_is_the_uncracked_stress(profile):
    """The middle of an outer segment (25 s = 2.9 t from the faces) carries E beta eps, the exact
    stress of the ply held in x and free across (docs/elastic.md, shrink). The tolerance, 2 %: the
    bars take no net force, which couples the segments through Poisson's ratio (Hashin puts this
    at +1.6 to +2.2 % here, the lattice shows +0.5 %), and the segment is not infinitely long
    (the slow decay exp(-1.01 x/t1) is below 1e-2 there)."""
    x0, x1 = profile["faces"][:2]
    far = np.interp(0.5 * (x0 + x1), profile["x"], profile["sxx"])
    assert profile["sigma_inf"] == pytest.approx(2.0 / np.sqrt(3.0) * 100.0 * 0.1866152973 * 1e-4,
                                                 rel=1e-8)
    assert far == pytest.approx(profile["sigma_inf"], rel=0.02)
    # across, the bars pull the segments' middles (they push near the faces, no net force):
    # Hashin's thickness mean of sigma_zz there is nu Psi (1 + kappa/q) = 0.086 to 0.10 of the far
    # field for the two thicknesses; the lattice's sigma_yy is 0.07 of it. Same sign, same size.
    syy = np.interp(0.5 * (x0 + x1), profile["x"], profile["syy"])
    for thickness in (profile["t"], profile["t_bars"]):
        bar = hashin.profile_bar(profile, thickness)
        predicted = bar.nu * bar.Psi * (1.0 + bar.kappa / bar.q)
        assert 0.5 * predicted < syy < 1.5 * predicted


def test_mid_segment_between_close_cracks_against_hashin(profile):
    """Cracks 1.96 t apart: the stress in the segment's middle against Hashin with the ply's
    thickness taken between the rigid bars' rows, t + 2h (each interface layer of springs is one
    more layer of the lattice, as compliant as the ply: docs/stress.md). 3 %: the lattice is
    discrete (ny = 11 rows; at ny = 21 the difference is 0.9 %, here 1.0 %). With the nominal
    thickness t Hashin's perfect interfaces overestimate the stress by more than 10 %."""
    x0, x1, x2, _ = profile["faces"]
    centre = 0.5 * (x1 + x2)
    lattice = np.interp(centre, profile["x"], profile["sxx"])
    bars = hashin.profile_bar(profile, profile["t_bars"]).sigma_xx(centre - x0)[0]
    nominal = hashin.profile_bar(profile, profile["t"]).sigma_xx(centre - x0)[0]
    assert lattice == pytest.approx(bars, rel=0.03)
    assert nominal > 1.10 * lattice
    # the stress is relieved: well below the far field, and zero at the crack faces
    assert lattice < 0.7 * profile["sigma_inf"]
    inside = (profile["x"] > x1) & (profile["x"] < x2)
    edge = profile["sxx"][inside][[0, -1]]
    assert np.all(np.abs(edge) < 0.15 * profile["sigma_inf"])


def test_profile_is_nearly_symmetric_between_the_cracks(profile):
    """The lattice's rows are staggered, so the segment is not mirror symmetric bin by bin; the
    mirrored profiles agree to 0.1 of the far field (about 0.07 at the faces, docs/stress.md)."""
    x0, x1, x2, _ = profile["faces"]
    inside = (profile["x"] > x1) & (profile["x"] < x2)
    s = profile["sxx"][inside]
    assert np.abs(s - s[::-1]).max() < 0.1 * profile["sigma_inf"]


def test_stiff_interface_approaches_hashins_perfect_interface(lmp, tmp_path):
    """Interface springs 100 times stiffer than the matrix springs (-var ki 1e4): the ply's boundary
    rows are then nearly glued to the bars, and the mid-segment stress meets Hashin's with the
    nominal thickness t (4 %: measured +2.6 % at ny = 11, +1.9 % at ny = 21; the remainder is the
    lattice's discreteness and Hashin's assumed z-uniform sigma_xx)."""
    p = run_deck(lmp, tmp_path, ki=1.0e4)
    x0, x1, x2, _ = p["faces"]
    centre = 0.5 * (x1 + x2)
    lattice = np.interp(centre, p["x"], p["sxx"])
    nominal = hashin.profile_bar(p, p["t"]).sigma_xx(centre - x0)[0]
    assert lattice == pytest.approx(nominal, rel=0.04)
