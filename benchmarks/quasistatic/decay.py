"""How far a break's field reaches: the decay length that decides whether a local window solve
could replace the global solves of run_style quasistatic (issue 27, docs/benchmarks.md).

The flagship's scene built in Python (the tests' builder, tools/tests/oracles/scenes.py: the
deck's lattice, bars and laws), undamaged and unstrained, so that the stiffness is the linear
one: one horizontal matrix spring at mid-length and mid-height is taken out and its tension,
k r0 eps_c (the scale of a break's released force), applied to its two fibres as the
released pair of forces. The displacement field u = K^-1 f of the lattice without the spring
(scipy's sparse LU) gives per column of fibres the largest |u|; its decay with the distance d
from the break, fitted as exp(-d / lambda) over the columns where it is between 1e-3 and 1e-12
of its peak, gives lambda, and the half-widths a window needs for the field outside it to stay
below 1e-9 (the load tolerance) and 1e-13 (the force tolerance) of the peak.

Usage: /usr/bin/python3 benchmarks/quasistatic/decay.py [--nx 400] [--ny 10 20 40]
"""
import argparse
import pathlib
import sys

import numpy as np
from scipy.sparse.linalg import splu

TOP = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(TOP / "tools"))
sys.path.insert(0, str(TOP / "tools" / "tests"))

from oracles import scenes  # noqa: E402
from pyrocrack.analysis import quasistatic as qs  # noqa: E402


def break_field(nx, ny):
    """(distance of each column from the break, largest |u| per column) for one break."""
    lattice = qs.Lattice(scenes.deck_scene(nx, ny, seed=1))
    intact = lattice.intact0.copy()
    positions = lattice.scene.positions
    mid = 0.5 * (positions[lattice.a] + positions[lattice.b])
    length = (nx - 1.0)
    height = (ny - 1) * qs.ROW
    horizontal = np.abs(lattice.base[:, 1]) < 1e-6
    candidates = np.flatnonzero(lattice.matrix & horizontal)
    target = np.array([0.5 * length, 0.5 * height])
    bond = candidates[np.argmin(np.hypot(*(mid[candidates] - target).T))]
    intact[bond] = False
    state = lattice.bonds_at(np.zeros(lattice.ndof), 0.0, intact)
    stiffness = lattice.stiffness(state)
    force = lattice.k[bond] * lattice.r0[bond] * 0.01
    rhs = np.zeros(lattice.ndof)
    normal = lattice.base[bond] / np.hypot(*lattice.base[bond])
    for atom, sign in ((lattice.a[bond], 1.0), (lattice.b[bond], -1.0)):
        dofs = lattice.dofs[atom]
        for c in range(2):
            if dofs[c] >= 0:
                rhs[dofs[c]] += sign * force * normal[c]
    u = lattice.displacements(splu(stiffness).solve(rhs))
    size = np.hypot(u[:, 0], u[:, 1])
    column = np.round(positions[:, 0] - mid[bond, 0]).astype(int)
    ply = lattice.scene.kinds == lattice.scene.atom_types.ply
    distances = np.unique(np.abs(column[ply]))
    peak = np.array([size[ply & (np.abs(column) == d)].max() for d in distances])
    return distances, peak / peak.max(), height


def decay_length(distance, field):
    fit = (field < 1e-3) & (field > 1e-12)
    slope, _ = np.polyfit(distance[fit], np.log(field[fit]), 1)
    return -1.0 / slope


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--nx", type=int, default=400)
    parser.add_argument("--ny", type=int, nargs="+", default=[10, 20, 40])
    args = parser.parse_args()
    print("| ny | t | lambda (spacings) | lambda / t | window half-width for 1e-9 (t) | for 1e-13 (t) |")
    print("|---|---|---|---|---|---|")
    for ny in args.ny:
        distance, field, t = break_field(args.nx, ny)
        lam = decay_length(distance, field)
        reach = {tol: distance[np.flatnonzero(field > tol)].max() for tol in (1e-9, 1e-13)}
        print(f"| {ny} | {t:.2f} | {lam:.2f} | {lam / t:.3f} | {reach[1e-9] / t:.1f} | "
              f"{reach[1e-13] / t:.1f} |")


if __name__ == "__main__":
    main()
