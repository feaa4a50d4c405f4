"""Hashin's variational stress analysis of a cracked cross-ply ply (Z. Hashin, "Analysis of cracked
laminates: a variational approach", Mech. Mater. 4 (1985) 121-136), in the case this package
models: the 90° ply (half thickness t1, isotropic in the plane, 2D constants E, nu, G) between
rigid outer plies that hold its x positions, loaded by a stress-free (shrinkage) strain of the ply
only. The derivation is on docs/stress.md.

In the ply, with xi = x / t1 and zeta = z / t1 (z = 0 the mid-plane, zeta = +-1 the interfaces),

    sigma_xx = sigma_inf - psi,      tau_xz = psi' zeta,
    sigma_zz = psi'' (1/6 - zeta^2/2) - nu (psi - Psi)

(primes: d/dxi), sigma_inf the uncracked stress (E beta eps for the matrix strain eps), and psi the
stationary point of the complementary energy, the solution of

    psi'''' + p psi'' + q psi = -kappa Psi,    p = -15 E/G,  q = 45 (1 - nu^2),  kappa = 45 nu^2

with psi = sigma_inf and psi' = 0 at each traction-free face (crack or free end), Psi the mean of
psi over the whole bar (the bars take no net force across the ply). `cell` is Hashin's unit cell
(a periodic array of cracks, Psi = the cell's own mean); `bar` is a row of segments on one pair of
bars (examples/stress: free end, crack, crack, free end). The symmetric solution of each segment
(half length rho = a / t1) is closed form, for real roots of r^4 + p r^2 + q = 0 (the lattice's
constants), complex ones, and a double root:

    psi(xi) = K/q + Re[A1 f1(xi) + A2 f2(xi)],     f_i = cosh(r_i xi)/cosh(r_i rho)
    (double root r: f2 = xi sinh(r xi)/cosh(r rho)).
"""
import cmath
import math

import numpy as np


def lattice_constants(k):
    """E, nu, G of the triangular spring lattice of stiffness k (docs/elastic.md)."""
    return 2.0 * k / math.sqrt(3.0), 1.0 / 3.0, math.sqrt(3.0) * k / 4.0


def misfit_stress(E, beta, eps):
    """Uncracked stress of the ply held in x by the bars and free across: E beta eps, beta = 1 -
    2 r_f / s (the lattice's free strain is -beta eps)."""
    return E * beta * eps


def coefficients(E, nu, G):
    """p, q, kappa of psi'''' + p psi'' + q psi = -kappa Psi (xi = x / t1), rigid outer plies."""
    return -15.0 * E / G, 45.0 * (1.0 - nu * nu), 45.0 * nu * nu


def roots(p, q):
    """The roots r1, r2 (Re >= 0) of r^4 + p r^2 + q = 0, complex in general; r1 == r2 for a
    double root."""
    disc = cmath.sqrt(complex(p * p - 4.0 * q))
    return tuple(cmath.sqrt((-p + sign * disc) / 2.0) for sign in (1.0, -1.0))


def _ratio(r, xi, rho, odd):
    """cosh(r xi)/cosh(r rho) (odd: sinh(r xi)/cosh(r rho)), without overflow for Re r >= 0."""
    xi = np.asarray(xi, dtype=float)
    ax = np.abs(xi)
    a = np.exp(r * (ax - rho))
    b = np.exp(-r * (ax + rho))
    den = 1.0 + np.exp(-2.0 * r * rho)
    if odd:
        return np.sign(xi) * (a - b) / den
    return (a + b) / den


class Segment:
    """psi of one segment between two traction-free faces at xi = +-rho (centred at 0), for
    psi'''' + p psi'' + q psi = K, psi(+-rho) = sigma, psi'(+-rho) = 0."""

    def __init__(self, rho, p, q, K, sigma, double_tol=1e-9):
        self.rho, self.p, self.q, self.K, self.sigma = float(rho), p, q, K, sigma
        r1, r2 = roots(p, q)
        self.double = abs(r1 - r2) <= double_tol * max(abs(r1), 1.0)
        if self.double:
            r2 = r1
        self.r = (r1, r2)
        m = np.array([[self.basis(i, rho, 0) for i in (0, 1)],
                      [self.basis(i, rho, 1) for i in (0, 1)]], dtype=complex)
        self.A = np.linalg.solve(m, np.array([sigma - K / q, 0.0], dtype=complex))

    def basis(self, i, xi, n):
        """n-th derivative of basis function i at xi."""
        r = self.r[i]
        if i == 0 or not self.double:
            return r ** n * _ratio(r, xi, self.rho, odd=(n % 2 == 1))
        # xi sinh(r xi): d^n = r^n xi S_n + n r^(n-1) S_(n-1), S_even = sinh, S_odd = cosh
        xi = np.asarray(xi, dtype=float)
        return (r ** n * xi * _ratio(r, xi, self.rho, odd=(n % 2 == 0))
                + (n * r ** (n - 1) * _ratio(r, xi, self.rho, odd=(n % 2 == 1)) if n else 0.0))

    def __call__(self, xi, n=0):
        """psi (n = 0) or its n-th derivative (n <= 4) with respect to xi."""
        value = self.A[0] * self.basis(0, xi, n) + self.A[1] * self.basis(1, xi, n)
        return np.real(value) + (self.K / self.q if n == 0 else 0.0)

    def integral(self):
        """Integral of psi over the segment, d xi (closed form)."""
        total = 2.0 * self.rho * self.K / self.q
        for i in (0, 1):
            r = self.r[i]
            if i == 1 and self.double:
                f = 2.0 * (self.rho / r - cmath.tanh(r * self.rho) / r ** 2)
            else:
                f = 2.0 * cmath.tanh(r * self.rho) / r
            total += self.A[i] * f
        return float(np.real(total))


class Bar:
    """Segments between traction-free faces on one pair of rigid bars (lengths in x units), the
    solution of the Euler equation with the common constant -kappa Psi. x runs from 0 at the first
    face; `psi(x)`, `sigma_xx(x)`, `stress(x, z)` evaluate it, z from the ply's mid-plane."""

    def __init__(self, lengths, t1, E, nu, G, sigma_inf):
        self.lengths = np.asarray(lengths, dtype=float)
        self.t1, self.E, self.nu, self.G, self.sigma = t1, E, nu, G, sigma_inf
        self.p, self.q, self.kappa = coefficients(E, nu, G)
        self.faces = np.concatenate([[0.0], np.cumsum(self.lengths)])
        rhos = self.lengths / (2.0 * t1)
        # psi_j = sigma u_j + K v_j; Psi = (sigma U + K V) / total, K = -kappa Psi
        U = sum(Segment(r, self.p, self.q, 0.0, 1.0).integral() for r in rhos)
        V = sum(Segment(r, self.p, self.q, 1.0, 0.0).integral() for r in rhos)
        total = 2.0 * rhos.sum()
        self.Psi = sigma_inf * U / (total + self.kappa * V)
        self.K = -self.kappa * self.Psi
        self.segments = [Segment(r, self.p, self.q, self.K, sigma_inf) for r in rhos]

    def _local(self, x):
        x = np.atleast_1d(np.asarray(x, dtype=float))
        j = np.clip(np.searchsorted(self.faces, x, side="right") - 1, 0, len(self.lengths) - 1)
        centre = 0.5 * (self.faces[j] + self.faces[j + 1])
        return x, j, (x - centre) / self.t1

    def psi(self, x, n=0):
        """psi (n = 0) or d^n psi / d xi^n at x."""
        x, j, xi = self._local(x)
        out = np.empty_like(x)
        for s in np.unique(j):
            out[j == s] = self.segments[s](xi[j == s], n)
        return out

    def sigma_xx(self, x):
        """Hashin's sigma_xx in the ply, uniform over its thickness."""
        return self.sigma - self.psi(x)

    def stress(self, x, z):
        """sigma_xx, sigma_zz, tau_xz at (x, z), z from the mid-plane (|z| <= t1)."""
        zeta = np.asarray(z, dtype=float) / self.t1
        psi, d1, d2 = (self.psi(x, n) for n in (0, 1, 2))
        sxx = self.sigma - psi
        szz = d2 * (1.0 / 6.0 - zeta ** 2 / 2.0) - self.nu * (psi - self.Psi)
        return sxx, szz, d1 * zeta

    def energy(self, psi_of_xi=None, samples=4001):
        """The complementary energy of the perturbation per unit width (the functional whose
        Euler equation psi solves): t1^2 sum over segments of integral [(1 - nu^2)/E psi^2 +
        psi'^2/(3G) + psi''^2/(45E)] d xi + t1^2 nu^2 (integral psi d xi)^2 / (E total), with
        total the bar's length in xi. psi_of_xi: optional list of callables (xi, n) -> values
        per segment, to evaluate the functional at other admissible fields."""
        funcs = psi_of_xi or self.segments
        local, mean = 0.0, 0.0
        for f, L in zip(funcs, self.lengths):
            rho = L / (2.0 * self.t1)
            xi = np.linspace(-rho, rho, samples)
            y0, y1, y2 = f(xi, 0), f(xi, 1), f(xi, 2)
            dens = (1 - self.nu ** 2) / self.E * y0 ** 2 + y1 ** 2 / (3 * self.G) + y2 ** 2 / (45 * self.E)
            local += np.trapz(dens, xi)
            mean += np.trapz(y0, xi)
        total = self.lengths.sum() / self.t1
        return self.t1 ** 2 * (local + self.nu ** 2 * mean ** 2 / (self.E * total))


def cell(a, t1, E, nu, G, sigma_inf):
    """Hashin's unit cell: a periodic array of cracks 2a apart (the bars' net force vanishes in each
    cell). Returns the Bar of one segment, x from 0 (a crack) to 2a (the next)."""
    return Bar([2.0 * a], t1, E, nu, G, sigma_inf)


def read_profile(path):
    """The profile of examples/stress/in.stress: a dict with the deck's variables (ny, gap, outer,
    eps, k, vf) and arrays x (bin centres), count, sxx, syy, sxy, plus the geometry Hashin needs:
    faces (the free ends and crack lines), lengths (the three segments), t (= (ny - 1) s sqrt(3)/2,
    the ply's thickness between its boundary rows' centres), t_bars (= t + 2 h, the distance of
    the rigid bars' rows), sigma_inf (E beta eps)."""
    with open(path) as f:
        title = [line for line in f if line.startswith("# in.stress")][-1].split()
    words = dict(zip(title[2::2], title[3::2]))
    info = {key: float(value) for key, value in words.items()}
    data = np.loadtxt(path, skiprows=4, ndmin=2)
    info.update(x=data[:, 1], count=data[:, 2], sxx=data[:, 3], syy=data[:, 4], sxy=data[:, 5])
    h = math.sqrt(3.0) / 2.0
    outer, gap, ny = info["outer"], info["gap"], info["ny"]
    xc1 = outer + 0.25
    info["faces"] = np.array([-0.25, xc1, xc1 + gap, 2.0 * outer + gap + 0.25])
    info["lengths"] = np.diff(info["faces"])
    info["t"] = (ny - 1.0) * h
    info["t_bars"] = (ny + 1.0) * h
    E, _, _ = lattice_constants(info["k"])
    rf = math.sqrt(info["vf"] * math.sqrt(3.0)) / math.sqrt(2.0 * math.pi)
    info["beta"] = 1.0 - 2.0 * rf
    info["sigma_inf"] = misfit_stress(E, info["beta"], info["eps"])
    return info


def profile_bar(info, thickness):
    """The Bar of a read_profile for a ply of the given thickness (2 t1), x measured as in the
    deck (evaluate with bar.sigma_xx(x - info['faces'][0]))."""
    E, nu, G = lattice_constants(info["k"])
    return Bar(info["lengths"], thickness / 2.0, E, nu, G, info["sigma_inf"])
