"""The flagship deck's scene built in Python, for the quasi-static solver's tests and timings
without LAMMPS (the tests' own builders; pyrocrack.analysis.quasistatic reads a run's scene
from its dumps)."""
import math

import numpy as np

from pyrocrack.analysis.quasistatic import (BOTTOM_BAR, INTERFACE, INTERFACE_BROKEN, LEFT_BAR,
                                            MATRIX, MATRIX_BROKEN, PLY, RIGHT_BAR, ROW, TOP_BAR,
                                            Contact, Scene, Spring, box_lines)


def deck_laws(k=100.0, F0=0.2, m=4.0, F0i=0.3, mi=4.0, vf=0.6):
    """The deck's bond coefficients (s = 1, 2 r_f from v_f as its Eq. Kantenlange)."""
    dcore = 2.0 * math.sqrt(vf * math.sqrt(3.0)) / math.sqrt(2.0 * math.pi)
    return {MATRIX: Spring(k, F0, m, 1.0, dcore, MATRIX_BROKEN), MATRIX_BROKEN: Contact(k, dcore),
            INTERFACE: Spring(k, F0i, mi, 1.0, dcore, INTERFACE_BROKEN),
            INTERFACE_BROKEN: Contact(k, dcore)}


def deck_scene(nx, ny, seed=1, **laws):
    """The scene of examples/pyrolysis/in.pyrolysis (orient x) built in Python: the same lattice
    sites, ply and bars, atom and bond types and laws (deck_laws' keywords), for tests and
    timings without LAMMPS. Thresholds are Weibull deviates of numpy's generator, not the bond
    style's hash, and IDs run row by row."""
    laws = deck_laws(**laws)
    length, thickness = nx - 1.0, (ny - 1) * ROW
    sites = [(i + 0.5 * (j % 2), j) for j in range(-1, ny + 1) for i in range(-2, nx + 2)
             if -1.01 <= i + 0.5 * (j % 2) <= length + 1.01]
    positions = np.array([(x, j * ROW) for x, j in sites])
    x, y = positions[:, 0], positions[:, 1]
    ply = (x > -0.01) & (x < length + 0.01) & (y > -0.01) & (y < thickness + 0.01)
    kinds = np.select([ply, y > thickness + 0.01, y < -0.01, x < -0.01],
                      [PLY, TOP_BAR, BOTTOM_BAR, LEFT_BAR], RIGHT_BAR)
    where = {(int(round(2 * x)), j): n for n, (x, j) in enumerate(sites)}
    pairs, types = [], []
    for (x2, j), n in where.items():
        for other in ((x2 + 2, j), (x2 + 1, j + 1), (x2 - 1, j + 1)):
            m = where.get(other)
            if m is not None and (ply[n] or ply[m]):    # the bars' atoms are not bonded
                pairs.append((n, m))
                types.append(MATRIX if ply[n] and ply[m] else INTERFACE)
    types = np.array(types)
    rng = np.random.default_rng(seed)
    strength = np.where(types == MATRIX, laws[MATRIX].F0, laws[INTERFACE].F0)
    modulus = np.where(types == MATRIX, laws[MATRIX].m, laws[INTERFACE].m)
    thresholds = strength * (-np.log1p(-rng.random(len(types)))) ** (1.0 / modulus)
    return Scene(np.arange(1, len(sites) + 1), kinds, positions, np.array(pairs), types,
                 thresholds, laws)



def write_spring_frame(scene, handle):
    """The deck's dump.pyrolysis.springs of a scene: its one step-0 frame of every bond with
    its threshold (0 for none, as compute bond/local b1 gives for contacts)."""
    threshold = np.where(np.isfinite(scene.thresholds), scene.thresholds, 0.0)
    handle.write(f"ITEM: TIMESTEP\n0\nITEM: NUMBER OF ENTRIES\n{len(scene.types)}\n")
    handle.write("\n".join(box_lines(scene)) + "\nITEM: ENTRIES batom1 batom2 btype threshold\n")
    for (a, b), t, f in zip(scene.pairs, scene.types, threshold):
        handle.write(f"{scene.ids[a]} {scene.ids[b]} {t} {f:.17g}\n")
