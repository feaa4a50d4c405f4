"""Hashin's variational stress analysis of a cracked [0/90]s laminate with elastic outer plies and
Nairn's energy release rates for a new microcrack and for microcrack-induced delamination
(docs/mmd.md has the derivation, the equation numbers and the sources).

Geometry (Hashin 1985, Nairn 1989): the 90° ply (ply 1) of half thickness t1 between two 0°
plies (ply 2) of thickness t2 = lambda t1 with free outer surfaces; cracks span the 90° ply and
are 2a apart; rho = a / t1; xi = x / t1. The x stress is uniform over each ply's thickness,

    sigma_xx^(1) = sigma1 - psi(xi),    sigma_xx^(2) = sigma2 + psi(xi) / lambda,

sigma1, sigma2 the uncracked (laminate theory) stresses; equilibrium and the free surfaces give
tau and sigma_zz, and psi makes the complementary energy stationary:

    psi'''' + p psi'' + q psi = 0,   p = (C01 - C11) / C22,  q = C00 / C22,
    psi = sigma1, psi' = 0 at the crack faces.

The perturbation's complementary energy per unit width of a cell is 2 t1^2 sigma1^2 C22 chi(rho)
(thermal loads enter only through sigma1), and chi(rho) = -phi'''(rho) for phi = psi / sigma1.
Units: any consistent set (the CLI uses Pa, m, J/m^2).
"""
import dataclasses

import numpy as np

from .. import InputError
from . import hashin


@dataclasses.dataclass(frozen=True)
class Plies:
    """Elastic constants in the x-z plane (plane stress in y) of the 90° ply (1) and the 0°
    plies (2): E_x, E_z, nu_xz (contraction along z under a stress along x), G_xz."""
    E1: float
    Ez1: float
    nu1: float
    G1: float
    E2: float
    Ez2: float
    nu2: float
    G2: float


def unidirectional_plies(E_A, E_T, nu_A, nu_T, G_A, G_T):
    """A [0/90]s of one unidirectional material: in the 90° ply the fibres run along y, so its x-z
    plane is the transverse plane (E_T, nu_T, G_T); in the 0° plies they run along x."""
    return Plies(E1=E_T, Ez1=E_T, nu1=nu_T, G1=G_T, E2=E_A, Ez2=E_T, nu2=nu_A, G2=G_A)


@dataclasses.dataclass(frozen=True)
class Coefficients:
    """The complementary energy of the perturbation per unit width of a cell is
    t1^2 int [C00 psi^2 + C01 psi psi'' + C11 psi'^2 + C22 psi''^2] d xi."""
    C00: float
    C01: float
    C11: float
    C22: float

    @property
    def p(self):
        return (self.C01 - self.C11) / self.C22

    @property
    def q(self):
        return self.C00 / self.C22


def coefficients(plies, lam):
    """Hashin's and Nairn's C00, C01 (Nairn's C02), C11, C22 for the outer-ply ratio
    lam = t2 / t1 (docs/mmd.md, Eq. 7)."""
    if not lam > 0:
        raise InputError(f"lambda = t2/t1 must be positive, not {lam}")
    P = plies
    return Coefficients(
        C00=1.0 / P.E1 + 1.0 / (lam * P.E2),
        C01=P.nu1 / P.E1 * (lam + 2.0 / 3.0) - lam * P.nu2 / (3.0 * P.E2),
        C11=(1.0 / P.G1 + lam / P.G2) / 3.0,
        C22=(15.0 * lam ** 2 + 20.0 * lam + 8.0) / (60.0 * P.Ez1) + lam ** 3 / (20.0 * P.Ez2))


def uncracked_stresses(plies, lam, misfit, sigma0=0.0):
    """sigma1, sigma2 of the uncracked laminate (one-dimensional laminate theory: a common axial
    strain, no transverse stress). misfit = free x strain of the 0° plies minus that of the 90°
    ply (positive when the 90° ply would shrink more); sigma0 the mean applied stress."""
    E1, E2 = plies.E1, lam * plies.E2      # lam E2: the 0° plies' stiffness per t1 of thickness
    strain_1 = ((1.0 + lam) * sigma0 + E2 * misfit) / (E1 + E2)   # 90° ply's elastic strain
    sigma1 = E1 * strain_1
    sigma2 = ((1.0 + lam) * sigma0 - sigma1) / lam
    return sigma1, sigma2


def roots(p, q):
    """r1, r2 with Re r > 0, r^4 + p r^2 + q = 0; refuses a field that does not decay."""
    r1, r2 = hashin.roots(p, q)
    if min(r1.real, r2.real) <= 1e-12:
        raise InputError(f"p = {p:.6g}, q = {q:.6g}: the Euler equation has no decaying "
                         "solution (these elastic constants are not admissible)")
    return r1, r2


def _tanh(z):
    """tanh for Re z >= 0 without overflow (complex z of large real part)."""
    e = np.exp(-2.0 * z)
    return (1.0 - e) / (1.0 + e)


def _is_double(r1, r2):
    return abs(r1 - r2) <= 1e-7 * abs(r1)


def chi(rho, p, q):
    """chi(rho) = -phi'''(rho): the cell energy 2 t1^2 sigma1^2 C22 chi(rho) in closed form,
    r1 r2 (r1^2 - r2^2) T1 T2 / (r1 T1 - r2 T2), T_i = tanh(r_i rho) (Nairn's
    2 a b (a^2+b^2) (cosh 2a rho - cos 2b rho) / (b sinh 2a rho + a sin 2b rho) for complex
    roots a +- ib), and its double-root limit 2 r^3 T^2 / (T + r rho (1 - T^2))."""
    rho = np.asarray(rho, dtype=float)
    r1, r2 = roots(p, q)
    if _is_double(r1, r2):
        r = 0.5 * (r1 + r2)
        T = _tanh(r * rho)
        return np.real(2.0 * r ** 3 * T ** 2 / (T + r * rho * (1.0 - T ** 2)))
    T1, T2 = _tanh(r1 * rho), _tanh(r2 * rho)
    return np.real(r1 * r2 * (r1 ** 2 - r2 ** 2) * T1 * T2 / (r1 * T1 - r2 * T2))


def chi_slope(rho, p, q):
    """d chi / d rho, in closed form (the quotient rule on the expressions of `chi`)."""
    rho = np.asarray(rho, dtype=float)
    r1, r2 = roots(p, q)
    if _is_double(r1, r2):
        r = 0.5 * (r1 + r2)
        T = _tanh(r * rho)
        dT = r * (1.0 - T ** 2)
        num, dnum = 2.0 * r ** 3 * T ** 2, 4.0 * r ** 3 * T * dT
        den = T + r * rho * (1.0 - T ** 2)
        dden = dT + r * (1.0 - T ** 2) - 2.0 * r * rho * T * dT
        return np.real((dnum * den - num * dden) / den ** 2)
    T1, T2 = _tanh(r1 * rho), _tanh(r2 * rho)
    dT1, dT2 = r1 * (1.0 - T1 ** 2), r2 * (1.0 - T2 ** 2)
    c = r1 * r2 * (r1 ** 2 - r2 ** 2)
    num, dnum = T1 * T2, dT1 * T2 + T1 * dT2
    den, dden = r1 * T1 - r2 * T2, r1 * dT1 - r2 * dT2
    return np.real(c * (dnum * den - num * dden) / den ** 2)


def chi_isolated(p, q):
    """chi(infinity) = r1 r2 (r1 + r2) (= 2 a (a^2 + b^2) for complex roots a +- ib)."""
    r1, r2 = roots(p, q)
    return float(np.real(r1 * r2 * (r1 + r2)))


def new_crack_factor(rho, p, q):
    """Nairn's Y = 2 chi(rho/2) - chi(rho): a new crack midway in a segment of half length rho."""
    rho = np.asarray(rho, dtype=float)
    return 2.0 * chi(rho / 2.0, p, q) - chi(rho, p, q)


def cell_energy(sigma1, t1, coeffs, rho, delta=0.0):
    """Complementary energy of the perturbation per unit width of one cell (crack spacing 2 rho
    t1) with delaminations of length delta t1 at both ends: the bonded part (half length
    rho - delta) and the delaminated ends, where the 90° ply carries nothing."""
    bonded = rho - delta
    return t1 ** 2 * sigma1 ** 2 * (2.0 * coeffs.C22 * chi(bonded, coeffs.p, coeffs.q)
                                    + 2.0 * delta * coeffs.C00)


def microcrack_err(sigma1, t1, coeffs, bonded):
    """Nairn's G_m for a new crack midway between two cracks whose bonded segment between their
    delamination tips has half length `bonded` (in t1; = rho without delaminations):
    sigma1^2 C22 t1 Y(bonded). Zero when the 90° ply is not in tension (the crack would not
    open)."""
    s = np.maximum(sigma1, 0.0)
    return s ** 2 * coeffs.C22 * t1 * new_crack_factor(bonded, coeffs.p, coeffs.q)


def delamination_err(sigma1, t1, coeffs, bonded):
    """Nairn and Hu's G_d of the delaminations at a crack's tips (symmetric about the crack
    plane, top and bottom alike): (sigma1^2 t1 / 2) (C00 - C22 chi'(bonded)); its long-segment
    value sigma1^2 t1 C00 / 2 is the steady-state debonding of the ply."""
    s = np.maximum(sigma1, 0.0)
    return 0.5 * s ** 2 * t1 * (coeffs.C00 - coeffs.C22 * chi_slope(bonded, coeffs.p, coeffs.q))


def isolated_crack_err(sigma1, t1, coeffs):
    """G_m of the first crack in an uncracked laminate: sigma1^2 C22 t1 chi(infinity)."""
    return max(sigma1, 0.0) ** 2 * coeffs.C22 * t1 * chi_isolated(coeffs.p, coeffs.q)


def modulus_ratio(plies, lam, rho):
    """E_x / E_x0 of the cracked laminate under an axial load (Hashin 1985; Nairn 1989):
    1 / E_x = 1 / E_x0 + k1^2 C22 chi(rho) / ((1 + lam) rho), k1 = E1 / E_x0."""
    c = coefficients(plies, lam)
    E_x0 = (plies.E1 + lam * plies.E2) / (1.0 + lam)
    k1 = plies.E1 / E_x0
    compliance = 1.0 / E_x0 + k1 ** 2 * c.C22 * chi(rho, c.p, c.q) / ((1.0 + lam) * rho)
    return 1.0 / (E_x0 * compliance)


def saturated_modulus_ratio(plies, lam):
    """Hashin's limit of E_x / E_x0 for rho -> 0 (the 90° ply carries no axial stress):
    1 / E_x = 1 / E_x0 + k1^2 C00 / (1 + lam)."""
    c = coefficients(plies, lam)
    E_x0 = (plies.E1 + lam * plies.E2) / (1.0 + lam)
    k1 = plies.E1 / E_x0
    return 1.0 / (E_x0 * (1.0 / E_x0 + k1 ** 2 * c.C00 / (1.0 + lam)))


class Cell:
    """Hashin's stress field in a cell between two cracks at x = 0 and x = 2a (z from the 90° ply's
    mid-plane, |z| <= h = t1 (1 + lam)); psi from hashin.Segment (closed form)."""

    def __init__(self, plies, lam, t1, a, sigma1, sigma2):
        self.plies, self.lam, self.t1, self.a = plies, lam, t1, a
        self.sigma1, self.sigma2 = sigma1, sigma2
        self.coeffs = coefficients(plies, lam)
        self.rho = a / t1
        self.segment = hashin.Segment(self.rho, self.coeffs.p, self.coeffs.q, 0.0, sigma1)

    def psi(self, x, n=0):
        """d^n psi / d xi^n at x."""
        return self.segment((np.asarray(x, dtype=float) - self.a) / self.t1, n)

    def ply1_stress(self, x, z):
        """sigma_xx, sigma_zz, tau_xz in the 90° ply (|z| <= t1)."""
        x, z = np.broadcast_arrays(np.asarray(x, float), np.asarray(z, float))
        psi, d1, d2 = (self.psi(x, n) for n in (0, 1, 2))
        zeta = z / self.t1
        return self.sigma1 - psi, 0.5 * d2 * (self.lam + 1.0 - zeta ** 2), d1 * zeta

    def ply2_stress(self, x, z):
        """sigma_xx, sigma_zz, tau_xz in the 0° plies (t1 <= |z| <= h): tau and sigma_zz vanish
        on the free surface and meet the 90° ply's at the interface."""
        x, z = np.broadcast_arrays(np.asarray(x, float), np.asarray(z, float))
        psi, d1, d2 = (self.psi(x, n) for n in (0, 1, 2))
        s = self.lam + 1.0 - np.abs(z) / self.t1      # distance from the free surface, in t1
        return (self.sigma2 + psi / self.lam, 0.5 * d2 * s ** 2 / self.lam,
                np.sign(z) * d1 * s / self.lam)

    def stress(self, x, z):
        """sigma_xx, sigma_zz, tau_xz at (x, z), the 90° ply's where |z| <= t1."""
        inner = np.abs(np.asarray(z, float)) <= self.t1
        return tuple(np.where(inner, a, b)
                     for a, b in zip(self.ply1_stress(x, z), self.ply2_stress(x, z)))


def rigid_bar_chi(rho, E, nu, G):
    """chi(rho) = -phi'''(rho) of hashin.py's ply between rigid bars (periodic cells,
    docs/stress.md), whose cell energy is likewise 2 t1^2 sigma^2 C22 chi, C22 = 1 / (45 E)."""
    cell = hashin.cell(rho, 1.0, E, nu, G, 1.0)
    return -float(cell.psi(2.0 * rho, 3)[0])


def rigid_bar_microcrack_err(sigma, t1, E, nu, G, rho):
    """G_m of a new crack midway in hashin.py's rigid-bar cell: sigma^2 t1 [2 chi(rho/2) -
    chi(rho)] / (45 E)."""
    return sigma ** 2 * t1 * (2.0 * rigid_bar_chi(rho / 2.0, E, nu, G)
                              - rigid_bar_chi(rho, E, nu, G)) / (45.0 * E)
