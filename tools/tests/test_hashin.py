"""Hashin's variational stress analysis with rigid outer plies (tools/pyrocrack/theory/hashin.py,
docs/stress.md): the closed form against its own equations, limits and an independent numerical
solution."""
import math

import numpy as np
import pytest
from scipy.integrate import simpson, solve_bvp

from pyrocrack.theory import hashin

E, NU, G = hashin.lattice_constants(100.0)
T1 = 5.0


def test_lattice_coefficients_and_real_roots():
    p, q, kappa = hashin.coefficients(E, NU, G)
    # E/G = 8/3 for the lattice: p = -40, q = 45 * 8/9 = 40, kappa = 45/9 = 5
    assert p == pytest.approx(-40.0) and q == pytest.approx(40.0) and kappa == pytest.approx(5.0)
    r1, r2 = hashin.roots(p, q)
    assert abs(r1.imag) < 1e-12 and abs(r2.imag) < 1e-12
    assert r1.real == pytest.approx(math.sqrt(20.0 + math.sqrt(360.0)))
    assert r2.real == pytest.approx(math.sqrt(20.0 - math.sqrt(360.0)))
    for r in (r1, r2):
        assert abs(r ** 4 + p * r ** 2 + q) < 1e-9


@pytest.mark.parametrize("a", [0.5 * T1, 2.0 * T1, 7.0 * T1])
def test_crack_faces_are_traction_free(a):
    cell = hashin.cell(a, T1, E, NU, G, 1.0)
    z = np.linspace(-T1, T1, 7)
    for x in (0.0, 2.0 * a):
        sxx, _, txz = cell.stress(np.full_like(z, x), z)
        assert np.abs(sxx).max() < 1e-10
        assert np.abs(txz).max() < 1e-10
        assert abs(cell.psi(x, 1)[0]) < 1e-10


def test_symmetric_about_the_segment_middle():
    a = 1.3 * T1
    cell = hashin.cell(a, T1, E, NU, G, 2.5)
    u = np.linspace(0.0, a, 23)
    assert np.allclose(cell.sigma_xx(a - u), cell.sigma_xx(a + u), rtol=0, atol=1e-12)


@pytest.mark.parametrize("segment", [
    dict(p=-40.0, q=40.0, K=-1.3, rho=1.7),     # the lattice: real roots
    dict(p=-2.0, q=5.0, K=0.7, rho=2.3),        # complex roots
    dict(p=3.0, q=10.0, K=0.0, rho=0.9),        # complex roots, p > 0
    dict(p=-2.0, q=1.0, K=0.4, rho=1.1),        # double root r = 1
])
def test_euler_equation_and_face_conditions(segment):
    s = hashin.Segment(segment["rho"], segment["p"], segment["q"], segment["K"], sigma=1.0)
    xi = np.linspace(-segment["rho"], segment["rho"], 41)
    residual = s(xi, 4) + segment["p"] * s(xi, 2) + segment["q"] * s(xi) - segment["K"]
    assert np.abs(residual).max() < 1e-9 * max(1.0, np.abs(s(xi, 4)).max())
    for face in (-segment["rho"], segment["rho"]):
        assert s(face) == pytest.approx(1.0, abs=1e-12)
        assert abs(s(face, 1)) < 1e-12
    # the analytic derivatives are the derivatives (central differences of the order below)
    h = 1e-4
    inner = xi[5:-5]
    for n in (1, 2, 3, 4):
        fd = (s(inner + h, n - 1) - s(inner - h, n - 1)) / (2 * h)
        assert np.allclose(fd, s(inner, n), rtol=1e-5, atol=1e-6)


def test_double_root_is_the_limit_of_distinct_roots():
    exact = hashin.Segment(1.1, -2.0, 1.0, 0.4, sigma=1.0)
    near = hashin.Segment(1.1, -2.0, 1.0 - 1e-7, 0.4, sigma=1.0)
    assert exact.double and not near.double
    xi = np.linspace(-1.1, 1.1, 15)
    assert np.allclose(exact(xi), near(xi), atol=1e-5)
    assert exact.integral() == pytest.approx(near.integral(), abs=1e-5)


def test_integral_is_the_integral():
    s = hashin.Segment(1.9, -2.0, 5.0, 0.3, sigma=1.2)
    xi = np.linspace(-1.9, 1.9, 20001)
    assert s.integral() == pytest.approx(np.trapz(s(xi), xi), rel=1e-7)
    d = hashin.Segment(1.9, -2.0, 1.0, 0.3, sigma=1.2)
    assert d.integral() == pytest.approx(np.trapz(d(xi), xi), rel=1e-7)


def test_long_segment_far_field_and_decay():
    """a -> infinity: the middle carries the uncracked stress, psi decays with the slow root, and
    the bar's mean Psi falls like 1/a."""
    sigma = 2.0
    bars = [hashin.cell(a, T1, E, NU, G, sigma) for a in (100 * T1, 200 * T1)]
    for bar in bars:
        assert bar.sigma_xx(bar.lengths[0] / 2)[0] == pytest.approx(sigma, rel=2e-3)
    # Psi = sigma U / (L (1 + kappa/q) - c): 1/a up to a correction of order t1/a
    assert bars[0].Psi / bars[1].Psi == pytest.approx(2.0, rel=3e-3)
    assert bars[0].Psi / bars[1].Psi > 2.0
    far = hashin.cell(1.0e4 * T1, T1, E, NU, G, sigma)
    assert far.sigma_xx(1.0e4 * T1)[0] == pytest.approx(sigma, rel=1e-4)
    # the decay rate away from a face is the slow root (r2 = 1.0131 per t1)
    r_slow = min(r.real for r in hashin.roots(*hashin.coefficients(E, NU, G)[:2]))
    x = np.array([6.0, 7.0]) * T1
    psi = far.psi(x) - far.K / far.q
    assert math.log(psi[0] / psi[1]) == pytest.approx(r_slow, rel=1e-4)


def test_equilibrium_pointwise():
    bar = hashin.Bar([12.0, 9.0, 15.0], T1, E, NU, G, 1.0)
    h = 1e-4
    x = np.linspace(1.0, 35.0, 31)
    x = x[np.all(np.abs(x[:, None] - bar.faces[None, :]) > 0.01, axis=1)]
    for z in (-0.7 * T1, 0.0, 0.4 * T1, T1):
        zz = np.full_like(x, z)
        dsxx_dx = (bar.stress(x + h, zz)[0] - bar.stress(x - h, zz)[0]) / (2 * h)
        dtxz_dz = (bar.stress(x, zz + h)[2] - bar.stress(x, zz - h)[2]) / (2 * h)
        dtxz_dx = (bar.stress(x + h, zz)[2] - bar.stress(x - h, zz)[2]) / (2 * h)
        dszz_dz = (bar.stress(x, zz + h)[1] - bar.stress(x, zz - h)[1]) / (2 * h)
        assert np.abs(dsxx_dx + dtxz_dz).max() < 1e-6
        assert np.abs(dtxz_dx + dszz_dz).max() < 1e-6


@pytest.mark.parametrize("a", [0.8 * T1, 3.0 * T1])
def test_integral_relations(a):
    """The shear the bar takes over half a cell is the force the ply carries at its middle; the
    bar takes no net normal force; the ply's thickness changes by the same amount everywhere."""
    sigma = 1.0
    cell = hashin.cell(a, T1, E, NU, G, sigma)
    x = np.linspace(0.0, a, 20001)
    _, _, tau = cell.stress(x, np.full_like(x, T1))
    shear = np.trapz(tau, x)
    assert abs(shear) == pytest.approx(T1 * cell.sigma_xx(a)[0], rel=1e-7)
    xs = np.linspace(0.0, 2 * a, 40001)
    szz = cell.stress(xs, np.full_like(xs, T1))[1]
    assert abs(np.trapz(szz, xs)) < 1e-8 * T1 * 2 * a
    # thickness mean of eps_zz = (sigma_zz - nu sigma_xx) / E (perturbation) is constant along x
    zeta = np.linspace(-1.0, 1.0, 2001)
    means = []
    for x0 in np.linspace(0.05 * a, 1.95 * a, 9):
        sxx, szz, _ = cell.stress(np.full_like(zeta, x0), zeta * T1)
        means.append(simpson(szz - NU * (sxx - sigma), x=zeta) / 2.0)
    assert np.ptp(means) < 1e-9


def test_solution_is_the_minimum_of_the_complementary_energy():
    bar = hashin.Bar([10.0, 6.0], T1, E, NU, G, 1.0)
    base = bar.energy()
    for j in range(2):
        rho = bar.lengths[j] / (2 * T1)

        def bump(xi, n, rho=rho):
            # (1 - (xi/rho)^2)^2 and its derivatives: zero value and slope at the faces
            u = xi / rho
            return [(1 - u * u) ** 2, -4 * u * (1 - u * u) / rho,
                    (-4 + 12 * u * u) / rho ** 2][n]

        for delta in (0.05, -0.05):
            trial = [(lambda xi, n, s=s, k=k: s(xi, n) + (delta * bump(xi, n) if k == j else 0.0))
                     for k, s in enumerate(bar.segments)]
            assert bar.energy(trial) > base
        plus = bar.energy([(lambda xi, n, s=s, k=k: s(xi, n) + (1e-3 * bump(xi, n) if k == j else 0.0))
                           for k, s in enumerate(bar.segments)])
        minus = bar.energy([(lambda xi, n, s=s, k=k: s(xi, n) - (1e-3 * bump(xi, n) if k == j else 0.0))
                            for k, s in enumerate(bar.segments)])
        # stationary: the first variation vanishes (the second does not)
        assert abs(plus - minus) < 1e-3 * (plus + minus - 2 * base)


def test_against_an_independent_numerical_solution():
    """solve_bvp on psi'''' + p psi'' + q psi = -kappa Psi with Psi an unknown parameter fixed by
    the cell's own mean: the closed form to 1e-6."""
    p, q, kappa = hashin.coefficients(E, NU, G)
    rho, sigma = 1.4, 1.0

    def f(xi, y, par):
        # y = psi, psi', psi'', psi''', I (running integral of psi)
        return np.vstack([y[1], y[2], y[3], -p * y[2] - q * y[0] - kappa * par[0], y[0]])

    def bc(ya, yb, par):
        return np.array([ya[0] - sigma, ya[1], yb[0] - sigma, yb[1], ya[4],
                         yb[4] - 2 * rho * par[0]])

    xi = np.linspace(-rho, rho, 401)
    guess = np.vstack([np.full_like(xi, 0.5), np.zeros_like(xi), np.zeros_like(xi),
                       np.zeros_like(xi), 0.5 * (xi + rho)])
    num = solve_bvp(f, bc, xi, guess, p=[0.5], tol=1e-10, max_nodes=100000)
    assert num.status == 0
    cell = hashin.cell(rho * T1, T1, E, NU, G, sigma)
    assert num.p[0] == pytest.approx(cell.Psi, rel=1e-6)
    assert np.allclose(num.sol(xi)[0], cell.psi((xi + rho) * T1), atol=1e-6)


def test_bar_of_equal_segments_is_the_periodic_cell():
    cell = hashin.cell(7.0, T1, E, NU, G, 1.0)
    bar = hashin.Bar([14.0, 14.0, 14.0], T1, E, NU, G, 1.0)
    x = np.linspace(0.0, 14.0, 29)
    assert bar.Psi == pytest.approx(cell.Psi, rel=1e-12)
    assert np.allclose(bar.sigma_xx(x + 14.0), cell.sigma_xx(x), atol=1e-12)


def test_no_poisson_coupling_without_nu():
    """nu = 0: the bars' net-force condition does not couple the segments (kappa = 0), each
    segment is its own cell whatever its neighbours."""
    bar = hashin.Bar([4.0, 30.0], T1, E, 0.0, G, 1.0)
    alone = hashin.cell(2.0, T1, E, 0.0, G, 1.0)
    x = np.linspace(0.0, 4.0, 9)
    assert np.allclose(bar.sigma_xx(x), alone.sigma_xx(x), atol=1e-12)


def test_read_profile(tmp_path):
    path = tmp_path / "profile.stress"
    path.write_text("# Chunk-averaged data for fix profile and group ply\n"
                    "# Timestep Number-of-chunks Total-count\n"
                    "# Chunk Coord1 Ncount v_sxx v_syy v_sxy\n"
                    "0 2 3\n  1 0.75 2 0.5 0.1 0.0\n  2 1.75 2 0.6 0.1 0.0\n"
                    "# in.stress ny 11 gap 17 outer 50 eps 1.0e-4 k 100.0 vf 0.6\n")
    p = hashin.read_profile(path)
    assert p["ny"] == 11 and list(p["x"]) == [0.75, 1.75]
    assert list(p["lengths"]) == [50.5, 17.0, 50.0]
    assert p["t"] == pytest.approx(10 * math.sqrt(3) / 2)
    assert p["sigma_inf"] == pytest.approx(0.002154847843, rel=1e-9)
