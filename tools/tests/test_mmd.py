"""The MMD analysis (tools/pyrocrack/theory/nairn.py, tools/pyrocrack/theory/mmd.py,
docs/mmd.md): Hashin's elastic-ply stress field and Nairn's energy release rates against their
own equations, an independent numerical solution of the Euler equation, energies integrated from
the stress field, the limits derived on docs/mmd.md, hashin.py's rigid bars, and the command
line."""
import dataclasses
import math
import pathlib
import tomllib

import numpy as np
import pytest
from scipy.integrate import simpson, solve_bvp
from scipy.optimize import brentq

from pyrocrack import cli
from pyrocrack.plot import mmd_figures
from pyrocrack.theory import hashin, mmd, nairn

PARAMS = mmd.load_parameters()
PLIES = mmd.plies_at(PARAMS, 800.0)          # the paper's laminate at 800 K, SI units
T1 = 1.0e-4                                   # half thickness of a 0.2 mm 90° ply, m
SIGMA1 = 3.0e7                                # Pa


def laminate_cell(lam, rho, plies=PLIES, sigma1=SIGMA1):
    sigma2 = -sigma1 / lam                    # a pure misfit load: no net force
    return nairn.Cell(plies, lam, T1, rho * T1, sigma1, sigma2)


def compliance_energy(plies, ply, sxx, szz, txz):
    """Complementary energy density 1/2 s:S:s of a ply in plane stress (x-z)."""
    E, Ez, nu, G = ((plies.E1, plies.Ez1, plies.nu1, plies.G1) if ply == 1
                    else (plies.E2, plies.Ez2, plies.nu2, plies.G2))
    return 0.5 * (sxx ** 2 / E - 2 * nu * sxx * szz / E + szz ** 2 / Ez + txz ** 2 / G)


def integrated_energy(cell, nx=1201, nz=201):
    """1/2 int s':S:s' dx dz over the cell and both halves of the laminate's thickness, from the
    stress field alone (Simpson's rule): independent of the C coefficients."""
    x = np.linspace(0.0, 2.0 * cell.a, nx)
    h = cell.t1 * (1.0 + cell.lam)
    total = 0.0
    for ply, (z0, z1), stress, base in ((1, (0.0, cell.t1), cell.ply1_stress, cell.sigma1),
                                        (2, (cell.t1, h), cell.ply2_stress, cell.sigma2)):
        z = np.linspace(z0, z1, nz)
        X, Z = np.meshgrid(x, z, indexing="ij")
        sxx, szz, txz = stress(X, Z)
        density = compliance_energy(cell.plies, ply, sxx - base, szz, txz)
        total += simpson(simpson(density, x=z, axis=1), x=x)
    return 2.0 * total


def delaminated_zone_energy(plies, lam, t1, sigma1, length):
    """The ends where the 90° ply is free: it carries nothing, the 0° plies all (per unit width,
    full thickness)."""
    ply1 = compliance_energy(plies, 1, -sigma1, 0.0, 0.0) * t1
    ply2 = compliance_energy(plies, 2, sigma1 / lam, 0.0, 0.0) * lam * t1
    return 2.0 * (ply1 + ply2) * length


def delaminated_cell_energy(lam, rho, delta_left, delta_right):
    """A cell of half length rho with delaminations delta_left, delta_right (all in t1)."""
    bonded = rho - 0.5 * (delta_left + delta_right)      # half length of the bonded part
    energy = integrated_energy(laminate_cell(lam, bonded))
    return energy + delaminated_zone_energy(PLIES, lam, T1, SIGMA1,
                                            (delta_left + delta_right) * T1)


# --- the coefficients and chi ------------------------------------------------------------------

def test_coefficients_reduce_to_nairns_printed_form():
    """With E_z equal in both plies (a [0/90]s of one material), C22 is Nairn's
    (lam + 1)(3 lam^2 + 12 lam + 8) / (60 E_T)."""
    for lam in (0.25, 1.0, 3.0):
        c = nairn.coefficients(PLIES, lam)
        E_T, E_A = PLIES.E1, PLIES.E2
        assert c.C22 == pytest.approx((lam + 1) * (3 * lam ** 2 + 12 * lam + 8) / (60 * E_T))
        assert c.C00 == pytest.approx(1 / E_T + 1 / (lam * E_A))
        assert c.C11 == pytest.approx((1 / PLIES.G1 + lam / PLIES.G2) / 3)
        assert c.C01 == pytest.approx(PLIES.nu1 / E_T * (lam + 2 / 3) - lam * PLIES.nu2 / (3 * E_A))


@pytest.mark.parametrize("p, q", [(-1.43, 1.40),     # the paper's laminate: complex roots
                                  (-40.0, 40.0),     # real roots (the lattice between bars)
                                  (-2.0, 1.0),       # a double root
                                  (1.0, 3.0)])       # complex roots, p > 0
def test_chi_against_an_independent_numerical_solution(p, q):
    """solve_bvp on psi'''' + p psi'' + q psi = 0, psi = 1 and psi' = 0 at the faces: chi =
    -psi'''(rho) to 1e-6."""
    for rho in (0.4, 1.5, 4.0):
        xi = np.linspace(-rho, rho, 201)

        def f(_, y):
            return np.vstack([y[1], y[2], y[3], -p * y[2] - q * y[0]])

        def bc(ya, yb):
            return np.array([ya[0] - 1.0, ya[1], yb[0] - 1.0, yb[1]])

        solution = solve_bvp(f, bc, xi, np.vstack([np.ones_like(xi)] + [0 * xi] * 3),
                             tol=1e-10, max_nodes=200000)
        assert solution.status == 0
        assert -solution.sol(rho)[3] == pytest.approx(float(nairn.chi(rho, p, q)), rel=1e-6)


@pytest.mark.parametrize("p, q", [(-1.43, 1.40), (-40.0, 40.0), (-2.0, 1.0), (1.0, 3.0)])
def test_chi_slope_is_the_derivative_and_small_rho_is_q_rho(p, q):
    rho = np.array([0.3, 1.0, 2.5, 6.0])
    h = 1e-4                 # central differences: truncation ~1e-9 here, roundoff ~1e-12
    numeric = (nairn.chi(rho + h, p, q) - nairn.chi(rho - h, p, q)) / (2 * h)
    assert np.allclose(nairn.chi_slope(rho, p, q), numeric, rtol=1e-6, atol=1e-9)
    # a short segment is unloaded throughout (psi = sigma1): energy 2 rho t1^2 sigma1^2 C00
    assert float(nairn.chi(1e-4, p, q)) == pytest.approx(q * 1e-4, rel=1e-6)


def test_double_root_is_the_limit_of_distinct_roots():
    for rho in (0.5, 2.0, 7.0):
        assert float(nairn.chi(rho, -2.0, 1.0)) == pytest.approx(
            float(nairn.chi(rho, -2.0, 1.0 - 1e-6)), rel=1e-5)
        assert float(nairn.chi_slope(rho, -2.0, 1.0)) == pytest.approx(
            float(nairn.chi_slope(rho, -2.0, 1.0 - 1e-6)), rel=1e-4, abs=1e-9)


# --- the stress field ---------------------------------------------------------------------------

def test_field_is_in_equilibrium_and_traction_free():
    lam = 1.3
    cell = laminate_cell(lam, 2.2)
    h = T1 * (1 + lam)
    z1 = np.linspace(-T1, T1, 9)
    for x in (0.0, 2 * cell.a):                       # crack faces of the 90° ply
        sxx, _, txz = cell.ply1_stress(np.full_like(z1, x), z1)
        assert np.abs(sxx).max() < 1e-9 * SIGMA1 and np.abs(txz).max() < 1e-9 * SIGMA1
    x = np.linspace(0.1, 1.9, 13) * cell.a
    for z in (h, -h):                                 # free outer surfaces
        _, szz, txz = cell.ply2_stress(x, np.full_like(x, z))
        assert np.abs(szz).max() < 1e-9 * SIGMA1 and np.abs(txz).max() < 1e-9 * SIGMA1
    interface = np.full_like(x, T1)
    inner, outer = cell.ply1_stress(x, interface), cell.ply2_stress(x, interface)
    assert np.allclose(inner[1], outer[1], atol=1e-9 * SIGMA1)    # sigma_zz and tau continuous
    assert np.allclose(inner[2], outer[2], atol=1e-9 * SIGMA1)
    # the axial force through every section is the uncracked one (here zero: misfit only)
    z1, z2 = np.linspace(0, T1, 201), np.linspace(T1, h, 201)
    for x0 in (0.0, 0.3 * cell.a, cell.a):
        force = (simpson(cell.ply1_stress(np.full_like(z1, x0), z1)[0], x=z1)
                 + simpson(cell.ply2_stress(np.full_like(z2, x0), z2)[0], x=z2))
        assert abs(force) < 1e-9 * SIGMA1 * h
    # pointwise equilibrium (central differences) in both plies
    d = 1e-4 * T1
    for z in (0.4 * T1, -0.8 * T1, 1.5 * T1, -2.0 * T1):
        zz = np.full_like(x, z)
        def dx(i):
            return (cell.stress(x + d, zz)[i] - cell.stress(x - d, zz)[i]) / (2 * d)

        def dz(i):
            return (cell.stress(x, zz + d)[i] - cell.stress(x, zz - d)[i]) / (2 * d)

        r1, r2 = dx(0) + dz(2), dx(2) + dz(1)
        assert np.abs(r1).max() < 1e-5 * SIGMA1 / T1 and np.abs(r2).max() < 1e-5 * SIGMA1 / T1


def test_no_cracks_is_laminate_theory():
    """Uncracked: the force balance and one axial strain in both plies; far from the cracks of a
    long cell Hashin's field is the uncracked one."""
    lam, misfit, sigma0 = 0.7, 4e-3, 2e7
    s1, s2 = nairn.uncracked_stresses(PLIES, lam, misfit, sigma0)
    assert s1 + lam * s2 == pytest.approx((1 + lam) * sigma0)
    # free strains: 90° ply -misfit, 0° plies 0; the total strain is common
    assert s1 / PLIES.E1 - misfit == pytest.approx(s2 / PLIES.E2, rel=1e-12)
    cell = nairn.Cell(PLIES, lam, T1, 200 * T1, s1, s2)
    z = np.array([0.0, 0.5 * T1, 1.5 * T1])
    sxx, szz, txz = cell.stress(np.full_like(z, cell.a), z)
    assert sxx == pytest.approx([s1, s1, s2], rel=1e-10)
    assert np.abs(szz).max() < 1e-10 * s1 and np.abs(txz).max() < 1e-10 * s1
    # the laminate's mechanical stress ratio k1 = E_T / E_x0 (Hashin)
    E_x0 = (PLIES.E1 + lam * PLIES.E2) / (1 + lam)
    assert nairn.uncracked_stresses(PLIES, lam, 0.0, 1.0)[0] == pytest.approx(PLIES.E1 / E_x0)


# --- energies and energy release rates ------------------------------------------------------------

@pytest.mark.parametrize("lam", [0.5, 1.0, 3.0])
@pytest.mark.parametrize("rho", [0.6, 2.0, 5.0])
def test_cell_energy_is_the_integrated_field_energy(lam, rho):
    """2 t1^2 sigma1^2 C22 chi(rho) equals 1/2 int s':S:s' of the field (checks C00..C22 and
    chi together)."""
    c = nairn.coefficients(PLIES, lam)
    closed = float(nairn.cell_energy(SIGMA1, T1, c, rho))
    assert integrated_energy(laminate_cell(lam, rho)) == pytest.approx(closed, rel=1e-7)


def test_thermal_load_enters_only_through_sigma1():
    """With the misfit as an eigenstrain of the 90° ply, the linear term int s':(S s0 + e*) of the
    complementary energy vanishes: Pi*(cracked) - Pi*(uncracked) = 1/2 int s':S:s'."""
    lam, misfit = 1.0, 5e-3
    s1, s2 = nairn.uncracked_stresses(PLIES, lam, misfit)
    cell = nairn.Cell(PLIES, lam, T1, 1.7 * T1, s1, s2)
    # uncracked total strains: axial common, transverse from Poisson (free strain along x only)
    e_xx = s1 / PLIES.E1 - misfit
    e_zz = (-PLIES.nu1 * s1 / PLIES.E1, -PLIES.nu2 * s2 / PLIES.E2)
    x = np.linspace(0, 2 * cell.a, 801)
    linear = 0.0
    for ply, (z0, z1), stress, base in ((0, (0, T1), cell.ply1_stress, s1),
                                        (1, (T1, 2 * T1), cell.ply2_stress, s2)):
        z = np.linspace(z0, z1, 201)
        X, Z = np.meshgrid(x, z, indexing="ij")
        sxx, szz, _ = stress(X, Z)
        work = (sxx - base) * e_xx + szz * e_zz[ply]
        linear += simpson(simpson(work, x=z, axis=1), x=x)
    assert abs(linear) < 1e-9 * integrated_energy(cell)


@pytest.mark.parametrize("lam", [0.5, 2.0])
@pytest.mark.parametrize("rho, delta", [(1.2, 0.0), (3.0, 0.0), (6.0, 0.0), (3.0, 0.8), (5.0, 2.5)])
def test_microcrack_err_is_the_energy_change(lam, rho, delta):
    """G_m = [2 Pi(rho/2, delta | 0) - Pi(rho, delta | delta)] / (2 t1), energies integrated from
    the field: a new crack midway between two cracks (that may carry delaminations delta)."""
    before = delaminated_cell_energy(lam, rho, delta, delta)
    after = 2 * delaminated_cell_energy(lam, rho / 2, delta, 0.0)
    closed = nairn.microcrack_err(SIGMA1, T1, nairn.coefficients(PLIES, lam), rho - delta)
    assert (after - before) / (2 * T1) == pytest.approx(float(closed), rel=1e-6)


@pytest.mark.parametrize("lam", [0.5, 2.0])
@pytest.mark.parametrize("rho, delta", [(2.0, 0.0), (3.0, 1.0), (6.0, 0.5)])
def test_delamination_err_is_the_energy_change(lam, rho, delta):
    """G_d = dPi/dA: four delamination fronts per cell (both ends, top and bottom) grow by
    t1 d delta each; central difference of the integrated energies."""
    h = 1e-3
    slope = (delaminated_cell_energy(lam, rho, delta + h, delta + h)
             - delaminated_cell_energy(lam, rho, delta - h, delta - h)) / (2 * h * T1)
    closed = nairn.delamination_err(SIGMA1, T1, nairn.coefficients(PLIES, lam), rho - delta)
    assert slope / 4 == pytest.approx(float(closed), rel=1e-5)


def test_psi_minimises_the_complementary_energy():
    """Perturbing psi by a bump that keeps the face conditions raises the integrated energy."""
    cell = laminate_cell(1.0, 2.0)
    base = integrated_energy(cell)

    class Bumped(nairn.Cell):
        def psi(self, x, n=0):
            u = (np.asarray(x, float) - self.a) / self.a           # -1..1 over the cell
            bump = [(1 - u * u) ** 2, -4 * u * (1 - u * u), -4 + 12 * u * u][n] / self.rho ** n
            return super().psi(x, n) + self.amplitude * bump

    for amplitude in (0.02 * SIGMA1, -0.02 * SIGMA1):
        trial = Bumped(PLIES, 1.0, T1, 2.0 * T1, SIGMA1, -SIGMA1)
        trial.amplitude = amplitude
        assert integrated_energy(trial) > base


# --- limits --------------------------------------------------------------------------------------

def test_isolated_crack_limit():
    """Crack spacing -> infinity: Y -> chi(inf), G_m -> the isolated crack's, which is the energy
    of the two faces a crack opens in an uncracked laminate."""
    c = nairn.coefficients(PLIES, 1.0)
    iso = nairn.isolated_crack_err(SIGMA1, T1, c)
    assert float(nairn.microcrack_err(SIGMA1, T1, c, 60.0)) == pytest.approx(iso, rel=1e-10)
    assert float(nairn.cell_energy(SIGMA1, T1, c, 60.0)) / (2 * T1) == pytest.approx(iso, rel=1e-10)
    r1, r2 = nairn.roots(c.p, c.q)
    a, b = r1.real, abs(r1.imag)                       # Nairn's alpha +- i beta
    assert nairn.chi_isolated(c.p, c.q) == pytest.approx(2 * a * (a * a + b * b))
    # Nairn's printed chi for complex roots
    rho = 1.7
    printed = (2 * a * b * (a * a + b * b) * (math.cosh(2 * a * rho) - math.cos(2 * b * rho))
               / (b * math.sinh(2 * a * rho) + a * math.sin(2 * b * rho)))
    assert float(nairn.chi(rho, c.p, c.q)) == pytest.approx(printed, rel=1e-12)
    # long segments: the steady-state delamination releases the 90° ply's own energy
    assert float(nairn.delamination_err(SIGMA1, T1, c, 60.0)) == pytest.approx(
        0.5 * SIGMA1 ** 2 * T1 * c.C00, rel=1e-10)


def test_thick_outer_plies():
    """lam -> infinity: the 90° ply is held (sigma1 -> E_T misfit, like the rigid bars); G_m of
    the isolated crack grows like lam^(3/4), sqrt(2) sigma1^2 t1 C00^(3/4) C22^(1/4) (the roots
    tend to q^(1/4) exp(+-i pi/4), docs/mmd.md)."""
    misfit = 1e-3
    s1 = [nairn.uncracked_stresses(PLIES, lam, misfit)[0] for lam in (1e2, 1e4, 1e6)]
    assert s1[-1] == pytest.approx(PLIES.E1 * misfit, rel=1e-6)
    assert abs(s1[0] / (PLIES.E1 * misfit) - 1) == pytest.approx(PLIES.E1 / (1e2 * PLIES.E2),
                                                                 rel=2e-2)
    g = {}
    for lam in (1e4, 1e6):
        c = nairn.coefficients(PLIES, lam)
        g[lam] = nairn.isolated_crack_err(SIGMA1, T1, c)
        asymptote = math.sqrt(2) * SIGMA1 ** 2 * T1 * c.C00 ** 0.75 * c.C22 ** 0.25
        assert g[lam] == pytest.approx(asymptote, rel=2e-2 if lam == 1e4 else 2e-3)
    assert math.log(g[1e6] / g[1e4]) / math.log(100) == pytest.approx(0.75, abs=2e-3)
    # lam -> 0: nothing holds the ply
    assert nairn.uncracked_stresses(PLIES, 1e-9, misfit)[0] < 1e-6 * PLIES.E1 * misfit


def test_saturated_stiffness_is_hashins_lower_bound():
    """rho -> 0: E_x/E_x0 tends to Hashin's bound 1/E_x = 1/E_x0 + k1^2 C00 / (1 + lam); no
    cracks: E_x0."""
    for lam in (0.33, 1.0, 3.0):
        assert nairn.modulus_ratio(PLIES, lam, 1e-5) == pytest.approx(
            nairn.saturated_modulus_ratio(PLIES, lam), rel=1e-5)
        assert nairn.modulus_ratio(PLIES, lam, 500.0) == pytest.approx(1.0, abs=1e-3)


def test_hashin_glass_epoxy_against_a_third_party_implementation():
    """Hashin's glass/epoxy [0/90_3]s (E_A 41.7, E_T 13.0, G_A 3.4 GPa, nu_A 0.30, nu_T 0.42,
    G_T = E_T / (2 (1 + nu_T)), plies 0.203 mm: t1 = 0.609, t2 = 0.203 mm) against the closed
    form of K. M. Jespersen's notebook "Hashin's Model - Variational Approach" (its Hashin 1985
    Eqs. 2.46 and 2.51, retyped here from the notebook's formulas: chi from alpha, beta and theta
    = atan(sqrt(4q/p^2 - 1))). Not a published number: an independent implementation."""
    E_A, E_T, G_A, nu_A, nu_T = 41.7, 13.0, 3.4, 0.30, 0.42
    G_T = E_T / (2 * (1 + nu_T))
    t1, t2 = 0.609, 0.203
    lam = t2 / t1
    plies = nairn.unidirectional_plies(E_A, E_T, nu_A, nu_T, G_A, G_T)
    # the notebook's expressions
    E0 = t2 / (t1 + t2) * E_A + t1 / (t1 + t2) * E_T
    k1 = E_T / E0
    C00 = 1 / E_T + 1 / (lam * E_A)
    C02 = nu_T / E_T * (lam + 2 / 3) - nu_A * lam / (3 * E_A)
    C22 = (lam + 1) * (3 * lam ** 2 + 12 * lam + 8) / (60 * E_T)
    C11 = (1 / G_T + lam / G_A) / 3
    q, p = C00 / C22, (C02 - C11) / C22
    theta = math.atan(math.sqrt(4 * q / p ** 2 - 1))
    alpha, beta = q ** 0.25 * math.cos(theta / 2), q ** 0.25 * math.sin(theta / 2)
    eta = (3 * lam ** 2 + 12 * lam + 8) / 60
    for c in (0.05, 0.2, 0.5, 1.0):                     # cracks per mm
        rho = 1 / (2 * c * t1)
        chi = (2 * alpha * beta * (alpha ** 2 + beta ** 2)
               * (math.cosh(2 * alpha * rho) - math.cos(2 * beta * rho))
               / (alpha * math.sin(2 * beta * rho) + beta * math.sinh(2 * alpha * rho)))
        notebook = 1 / (1 / E0 + k1 ** 2 * eta * chi / (E_T * rho)) / E0
        assert nairn.modulus_ratio(plies, lam, rho) == pytest.approx(notebook, rel=1e-12)
    bound = 1 / (1 / E0 + k1 ** 2 / (lam + 1) * C00) / E0
    assert nairn.saturated_modulus_ratio(plies, lam) == pytest.approx(bound, rel=1e-12)


# --- hashin.py's rigid bars ---------------------------------------------------------------------

E_L, NU_L, G_L = hashin.lattice_constants(100.0)
LATTICE = nairn.Plies(E_L, E_L, NU_L, G_L, E_L, E_L, NU_L, G_L)


@pytest.mark.parametrize("rho", [0.8, 2.0, 5.0])
def test_rigid_bars_err_is_hashin_py_energy_change(rho):
    """The ply between rigid bars (hashin.py): the cell energy is 2 t1^2 sigma^2 chi_r / (45 E)
    and G_m = [2 Pi(rho/2) - Pi(rho)] / (2 t1) with Pi from hashin.Bar.energy (quadrature)."""
    t1, sigma = 3.0, 0.01
    energies = {r: hashin.cell(r * t1, t1, E_L, NU_L, G_L, sigma).energy(samples=60001)
                for r in (rho, rho / 2)}
    assert energies[rho] == pytest.approx(
        2 * t1 ** 2 * sigma ** 2 * nairn.rigid_bar_chi(rho, E_L, NU_L, G_L) / (45 * E_L), rel=1e-6)
    err = (2 * energies[rho / 2] - energies[rho]) / (2 * t1)
    assert nairn.rigid_bar_microcrack_err(sigma, t1, E_L, NU_L, G_L, rho) == pytest.approx(
        err, rel=1e-6)


def test_stiff_outer_plies_are_not_the_rigid_bars():
    """E_0° -> infinity in Hashin's laminate is a definite limit (the 0° plies' energy drops out),
    but not hashin.py's rigid bars: the elastic plies' equilibrium fixes sigma_zz at the
    interface, (1 + lam) t1^2 psi''/2, where a rigid bar takes any self-equilibrated traction. The
    laminate's field is admissible for the bars, so the bars' energy is lower, for every lam."""
    stiff = stiffer_outer_plies(LATTICE, 1e9)
    stiffer = stiffer_outer_plies(LATTICE, 1e12)
    for lam in (0.2, 1.0, 4.0):
        limit = nairn.coefficients(stiffer, lam)
        assert nairn.coefficients(stiff, lam).C22 == pytest.approx(limit.C22, rel=1e-6)
        for rho in (0.5, 1.0, 3.0, 8.0):
            laminate = float(nairn.chi(rho, limit.p, limit.q)) * limit.C22
            bars = nairn.rigid_bar_chi(rho, E_L, NU_L, G_L) / (45 * E_L)
            assert bars < laminate
    # how far apart, for a cell of half length 2 t1 (docs/mmd.md's table): 1.41 at lam = 1
    limit = nairn.coefficients(stiffer, 1.0)
    ratio = float(nairn.chi(2.0, limit.p, limit.q)) * limit.C22 * 45 * E_L / nairn.rigid_bar_chi(
        2.0, E_L, NU_L, G_L)
    assert ratio == pytest.approx(1.412, abs=2e-3)


def stiffer_outer_plies(plies, factor):
    """The plies with the 0° plies `factor` times stiffer in every modulus."""
    return dataclasses.replace(plies, E2=plies.E2 * factor, Ez2=plies.Ez2 * factor,
                               G2=plies.G2 * factor)


# --- the MMD process -----------------------------------------------------------------------------

def constant_temperature_curve(t_mm, lam, eps_max=3.0, steps=600, T=800.0):
    eps_c = mmd.critical_strain(PARAMS)
    temperature, misfit = mmd.strain_history(eps_c, eps_max, steps, T)
    return mmd.damage_curve(PARAMS, t_mm, mmd.OuterPlies(lam=lam), temperature, misfit)


@pytest.mark.parametrize("t_mm, lam", [(0.2, 1.0), (0.5, 2.0)])
def test_process_matches_the_closed_form_onsets(t_mm, lam):
    """At constant properties the first crack forms where the isolated crack's G_m reaches G_mc,
    delamination starts at the rho where G_m/G_mc = G_d/G_dc, and no state reached leaves an
    energy release rate above its toughness."""
    curve = constant_temperature_curve(t_mm, lam)
    t1, g = 0.5 * t_mm * mmd.MM, PARAMS["G_mc_J_per_m2"]
    step = curve.misfit[1] - curve.misfit[0]
    onset = mmd.initiation_misfit(PLIES, lam, t1, g)
    assert curve.misfit[curve.first_crack] - step < onset <= curve.misfit[curve.first_crack]
    rho_sat = mmd.saturation_bonded_length(nairn.coefficients(PLIES, lam), g, g)
    assert curve.saturation == pytest.approx(1 / rho_sat, rel=5e-4)
    sat = mmd.saturation_misfit(PLIES, lam, t1, g, g)
    assert curve.misfit[curve.first_delamination] - step < sat <= (
        curve.misfit[curve.first_delamination] * (1 + 1e-3))
    assert np.all(curve.gm <= 1.0) and np.all(curve.gd <= 1.0)
    cracking = (curve.nseg_t_over_l > 0) & (np.arange(len(curve.misfit)) < curve.first_delamination)
    assert np.all(curve.gm[cracking] > 0.999)           # cracking holds G_m at G_mc
    assert np.all(curve.gd[curve.first_delamination:] > 0.999)   # delaminating holds G_d at G_dc
    assert np.all(np.diff(curve.nseg_t_over_l) >= 0) and np.all(np.diff(curve.delaminated) >= 0)
    # the crack density stops rising once delamination starts
    assert np.ptp(curve.nseg_t_over_l[curve.first_delamination:]) < 1e-3 * curve.saturation


def test_no_delamination_without_a_crack():
    """A delamination grows from a crack's tips: with an interface far weaker than the ply
    (G_dc = G_mc / 50), it starts with the first crack, not before, and holds the crack density
    near zero (Nairn and Hu's competition: the saturation of rho_sat = infinity)."""
    eps_c = mmd.critical_strain(PARAMS)
    temperature, misfit = mmd.strain_history(eps_c, 3.0, 300, 800.0)
    curve = mmd.damage_curve(PARAMS, 0.2, mmd.OuterPlies(lam=1.0), temperature, misfit,
                             g_mc=55.7, g_dc=55.7 / 50)
    assert curve.first_delamination == curve.first_crack
    assert np.all(curve.delaminated[:curve.first_crack] == 0)
    assert curve.saturation < 1e-3
    c = nairn.coefficients(PLIES, 1.0)
    assert mmd.saturation_bonded_length(c, 55.7, 55.7 / 50) == math.inf


def test_thickness_scales_the_load_by_sqrt_t():
    """Every energy release rate is sigma1^2 t1 times a function of rho: at constant properties
    and lam the curves of two thicknesses coincide against misfit sqrt(t), and the saturation does
    not depend on the thickness."""
    thin, thick = constant_temperature_curve(0.1, 1.0), constant_temperature_curve(0.4, 1.0)
    assert thin.saturation == pytest.approx(thick.saturation, rel=1e-9)
    assert thin.misfit[thin.first_crack] == pytest.approx(2 * thick.misfit[thick.first_crack],
                                                          rel=2e-2)
    eps = np.linspace(1.0, 2.0, 5) * thin.misfit[thin.first_crack]
    assert np.allclose(np.interp(eps, thin.misfit, thin.nseg_t_over_l),
                       np.interp(eps / 2, thick.misfit, thick.nseg_t_over_l), atol=1e-2)


def test_thick_plies_saturate_higher_when_the_outer_plies_are_fixed():
    """With the 0° plies' thickness fixed, lam = t2/t1 falls with the 90° ply's thickness and the
    saturation ratio rises: the paper's trend (Fig. 3dplot a)."""
    outer = mmd.OuterPlies(t2_mm=0.2)
    coeffs = [nairn.coefficients(PLIES, outer.ratio(t)) for t in (0.1, 0.3, 0.5)]
    g = PARAMS["G_mc_J_per_m2"]
    saturation = [1 / mmd.saturation_bonded_length(c, g, g) for c in coeffs]
    assert saturation[0] < saturation[1] < saturation[2]


def test_temperature_onsets_along_a_curve(tmp_path):
    """Along a (made-up, test-only) linear misfit curve the first crack's temperature is the root
    of G_m(T) = G_mc with the temperature-dependent properties, to the resampling step."""
    path = tmp_path / "curve.csv"
    path.write_text("T_K,misfit\n780,0\n1280,0.02\n")
    temperature, misfit = mmd.curve_history(*mmd.read_strain_curve(path), 2000)
    curve = mmd.damage_curve(PARAMS, 0.3, mmd.OuterPlies(lam=1.0), temperature, misfit)
    t1, g = 0.15e-3, PARAMS["G_mc_J_per_m2"]

    def excess(T):
        plies = mmd.plies_at(PARAMS, T)
        s1, _ = nairn.uncracked_stresses(plies, 1.0, np.interp(T, temperature, misfit))
        return nairn.isolated_crack_err(s1, t1, nairn.coefficients(plies, 1.0)) - g

    root = brentq(excess, 781.0, 1279.0)
    assert curve.temperature[curve.first_crack] == pytest.approx(root, abs=0.26)
    assert curve.first_delamination is not None
    assert curve.temperature[curve.first_delamination] > curve.temperature[curve.first_crack]


# --- the parameter file and the command line ------------------------------------------------

def test_parameter_file_holds_the_papers_values_and_is_packaged():
    plies = mmd.plies_at(PARAMS, 800.0)
    assert plies.E2 == pytest.approx((0.0235 * 800 + 138.9) * 1e9)      # E_xUD
    assert plies.E1 == pytest.approx((0.00917 * 800 + 3.93) * 1e9)      # E_zUD
    assert plies.Ez2 == plies.E1 and plies.Ez1 == plies.E1
    assert plies.nu2 == pytest.approx(166.17 / 800 + 0.206)            # nu_xzUD
    assert (plies.G1, plies.G2, plies.nu1) == (3.36e9, 6.25e9, 0.38)   # G_yzUD, G_xzUD, nu_yzUD
    assert PARAMS["G_mc_J_per_m2"] == 55.7
    assert PARAMS["eps_c"]["value"] == 1.0176 and PARAMS["eps_c"]["unit_printed"] == "none"
    assert mmd.critical_strain(PARAMS) == pytest.approx(0.010176)
    assert "Analytical model" in PARAMS["source"]
    pyproject = tomllib.loads((pathlib.Path(__file__).parents[1] / "pyproject.toml").read_text())
    assert "data/*.json" in pyproject["tool"]["setuptools"]["package-data"]["pyrocrack"]
    with pytest.raises(mmd.InputError, match="400"):
        mmd.plies_at(PARAMS, 350.0)


def test_cli_writes_the_curves_and_the_figures(tmp_path, capsys):
    out = tmp_path / "mmd.csv"
    assert cli.main(["mmd", "--thickness", "0.1", "0.3", "--lambda", "1", "--outer-thickness",
                     "0.2", "--steps", "200", "--csv", str(out), "--png",
                     str(tmp_path / "a.png"), "--saturation-png", str(tmp_path / "b.png")]) == 0
    printed = capsys.readouterr().out
    assert "lambda=1" in printed and "t2=0.2mm" in printed
    rows = out.read_text().splitlines()
    assert rows[0].split(",") == ["outer_plies", "t_mm", "T_K", "misfit", "eps/eps_c",
                                  "Nseg_t/l", "segment_ratio", "delaminated", "G_m/G_mc",
                                  "G_d/G_dc"]
    assert len(rows) == 1 + 4 * 201
    last = rows[201].split(",")
    assert last[0] == "lambda=1" and float(last[4]) == pytest.approx(6.2)
    assert (tmp_path / "a.png").stat().st_size > 0 and (tmp_path / "b.png").stat().st_size > 0


def test_a_bar_on_a_terminal_shows_the_load_steps(tmp_path, capsys, monkeypatch):
    """issue 28, item 11: mmd (about a minute at --steps 100000) showed no progress. On a
    terminal a tqdm bar over every laminate's load steps shows which laminate runs; a pipe or a
    log gets none, and the curves are damage_curve's."""
    import io
    import sys

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    eps_c = mmd.critical_strain(PARAMS)
    temperature, misfit = mmd.strain_history(eps_c, 3.0, 200, 800.0)
    laminates = [(0.1, mmd.OuterPlies(lam=1.0)), (0.3, mmd.OuterPlies(t2_mm=0.2))]
    screen = Terminal()
    curves = mmd.damage_curves(PARAMS, laminates, temperature, misfit, progress_file=screen)
    shown = screen.getvalue()
    assert shown.startswith("\rmmd:") and "t = 0.1 mm, lambda=1" in shown
    assert "t = 0.3 mm, t2=0.2mm" in shown
    assert "/402 [" in shown    # every step of both laminates
    alone = mmd.damage_curve(PARAMS, 0.3, mmd.OuterPlies(t2_mm=0.2), temperature, misfit)
    assert np.array_equal(curves[1].nseg_t_over_l, alone.nseg_t_over_l) and curves[1].t_mm == 0.3
    pipe = io.StringIO()
    mmd.damage_curves(PARAMS, laminates, temperature, misfit, progress_file=pipe)
    assert pipe.getvalue() == ""
    monkeypatch.setattr(sys, "stderr", Terminal())    # the command's bar is on stderr
    assert cli.main(["mmd", "--thickness", "0.2", "--steps", "100"]) == 0
    assert "/101 [" in sys.stderr.getvalue()
    assert "lambda=1             0.2" in capsys.readouterr().out


@pytest.mark.parametrize("arguments, message", [
    (["--x", "temperature"], "need --curve"),
    (["--temperature", "390"], "T > 400 K"),
    (["--lambda", "0"], "must be positive"),
    (["--curve", "{missing}"], "no such file"),
    (["--curve", "{percent}"], "--strain-percent"),
    (["--curve", "{cooling}"], "must rise"),
    (["--curve", "{shrinkage}"], "no positive misfit"),
    (["--curve", "{binary}"], "b.bin: not a text file"),    # issue 20, item 13: a traceback
])
def test_cli_errors_are_one_line(tmp_path, capsys, arguments, message):
    files = {"missing": tmp_path / "none.csv", "percent": tmp_path / "p.csv",
             "cooling": tmp_path / "c.csv", "shrinkage": tmp_path / "s.csv",
             "binary": tmp_path / "b.bin"}
    files["binary"].write_bytes(bytes(range(128, 256)))
    files["percent"].write_text("T,strain\n800,0\n900,1.5\n")
    files["cooling"].write_text("900,0.001\n800,0.002\n")
    files["shrinkage"].write_text("800,0\n900,-0.01\n")
    arguments = [a.format(**files) for a in arguments]
    assert cli.main(["mmd", "--steps", "20"] + arguments) == 1
    error = capsys.readouterr().err
    assert message in error and error.count("\n") == 1


def test_percent_curve_is_read_as_percent(tmp_path):
    path = tmp_path / "p.csv"
    path.write_text("800,0\n900,1.5\n")
    assert mmd.read_strain_curve(path, percent=True)[1][-1] == pytest.approx(0.015)


def test_figures_show_a_curve_per_thickness_and_labelled_axes():
    """issue 20, item 18: the PNG test checked byte counts; this checks what the figures show."""
    eps_c = mmd.critical_strain(PARAMS, None)
    temperature, misfit = mmd.strain_history(eps_c, 6.2, 50, mmd.DEFAULT_TEMPERATURE_K)
    curves = [mmd.damage_curve(PARAMS, t, mmd.OuterPlies(lam=1.0), temperature, misfit, None)
              for t in (0.1, 0.3)]
    figure = mmd_figures.plot_crack_density(curves, "strain", eps_c, "title")
    left, right = figure.axes
    assert left.get_xlabel() == mmd_figures.X_LABELS["strain"]
    assert "N_{seg}" in left.get_ylabel() and "delaminated" in right.get_ylabel()
    density = [line for line in left.get_lines() if line.get_linestyle() == "-"]
    assert len(density) == 2
    np.testing.assert_allclose(density[1].get_ydata(), curves[1].nseg_t_over_l)
    np.testing.assert_allclose(density[1].get_xdata(), curves[1].misfit / eps_c)
    assert [t.get_text() for t in left.get_legend().get_texts()] == ["t = 0.1 mm", "t = 0.3 mm"]
    figure = mmd_figures.plot_saturation(curves, "strain", eps_c, "title")
    saturation = figure.axes[0].get_lines()[0]
    np.testing.assert_allclose(saturation.get_xdata(), [0.1, 0.3])
    np.testing.assert_allclose(saturation.get_ydata(), [c.saturation for c in curves])
