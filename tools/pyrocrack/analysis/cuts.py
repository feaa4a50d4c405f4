"""How many intact springs still hold the ply together across each position along it: the
strict, rule-free view of segmentation next to compute crack/cluster's crack rules.

For a position x0 the fibres of the ply's interior (the top and bottom rows left out, as the
paper leaves out the interfaces) left of x0 - w and right of x0 + w are joined to a source and a
sink, every intact matrix spring is an edge of capacity one, and the maximum flow is the least
number of intact springs whose breaking would cut the interior into a left and a right part
within the band |x - x0| < w (Menger's theorem). It is zero across a crack that a reader sees
cutting the interior, one or two across such a crack with one or two bridges, and about three
springs per row elsewhere. Divided by the same number for the lattice with every spring intact, it is a fraction that
does not depend on the ply's thickness; a crack band is a run of positions where it is at most
`fraction`.
"""
import sys

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import maximum_flow

from .. import InputError
from ..io import dump
from ..io.lattice import FLAGSHIP
from ..runs import sample
from .ply import boundary_rows, intact_matrix, ply_atoms


# the finest --pitch, in spring lengths
MIN_PITCH = 0.05


def holding_profile(positions, pairs, kind, xs, half_width, types=FLAGSHIP, progress=None):
    """Least number of intact matrix springs holding the interior together across each x in xs.
    types: the deck's lattice.BondTypes."""
    ply = ply_atoms(len(positions), pairs, kind, types)
    intact = intact_matrix(pairs, kind, types)
    spacing = np.linalg.norm(positions[intact[:, 1]] - positions[intact[:, 0]], axis=1).mean()
    rows, _, _ = boundary_rows(positions, pairs, kind, ply, spacing, types)
    interior = ply & ~rows
    springs = intact[interior[intact[:, 0]] & interior[intact[:, 1]]]
    nodes = np.flatnonzero(interior)
    index = np.full(len(positions), -1)
    index[nodes] = np.arange(len(nodes))
    a, b = index[springs[:, 0]], index[springs[:, 1]]
    x = positions[nodes, 0]
    source, sink = len(nodes), len(nodes) + 1
    big = len(springs) + 1
    profile = []
    for x0 in (progress(xs) if progress else xs):
        left, right = np.flatnonzero(x < x0 - half_width), np.flatnonzero(x > x0 + half_width)
        if not len(left) or not len(right):
            profile.append(np.nan)
            continue
        tail = np.concatenate([a, b, np.full(len(left), source), right])
        head = np.concatenate([b, a, left, np.full(len(right), sink)])
        capacity = np.concatenate([np.ones(2 * len(a), dtype=np.int32),
                                   np.full(len(left) + len(right), big, dtype=np.int32)])
        graph = csr_matrix((capacity, (tail, head)), shape=(len(nodes) + 2,) * 2)
        graph.sum_duplicates()
        profile.append(maximum_flow(graph, source, sink).flow_value)
    return np.asarray(profile, dtype=float), spacing


def crack_bands(xs, profile, fraction):
    """(start, end) of the runs of positions where at most `fraction` of the springs hold."""
    weak = np.nan_to_num(profile, nan=np.inf) <= fraction
    bands, start = [], None
    for x, is_weak in zip(xs, weak):
        if is_weak and start is None:
            start = x
        if not is_weak and start is not None:
            bands.append((start, previous))
            start = None
        previous = x
    if start is not None:
        bands.append((start, previous))
    return bands


def analyse(atom_dump, bond_dump, step=None, half_width=None, pitch=None, types=FLAGSHIP,
            progress_file=None):
    """The timestep, the positions, the holding springs as a fraction of those of the same
    lattice with no spring broken, and the ply's thickness and length, for one snapshot.
    types: the deck's lattice.BondTypes. A progress bar over the cuts goes to progress_file
    (default stderr) when that is a terminal."""
    sample.check_same_run([("", atom_dump), ("", bond_dump)])
    timestep, positions, pairs, kind = dump.lattice_at(atom_dump, bond_dump, step)
    ply = ply_atoms(len(positions), pairs, kind, types)
    if not ply.any():
        raise InputError(f"{bond_dump}: no matrix springs (btype "
                         f"{' '.join(map(str, types.matrix_all))}; other types: --matrix)")
    px, py = positions[ply, 0], positions[ply, 1]
    thickness = py.max() - py.min()
    half_width = 0.35 * thickness if half_width is None else half_width
    pitch = 1.0 if pitch is None else pitch
    intact = intact_matrix(pairs, kind, types)
    spacing = (np.linalg.norm(positions[intact[:, 1]] - positions[intact[:, 0]], axis=1).mean()
               if len(intact) else 1.0)
    # a cut changes only where it passes a fibre (every half spacing along a row): a finer
    # pitch repeats the same cuts, and 0.0001 took hours
    if not pitch > 0:
        raise InputError(f"--pitch must be above 0, not {pitch:g}")
    if not pitch >= MIN_PITCH * spacing:
        raise InputError(f"--pitch {pitch:g}: at least {MIN_PITCH:g} of the spring length "
                         f"s = {spacing:.4g} ({MIN_PITCH * spacing:.4g}): a finer pitch repeats "
                         "the same cuts")
    if not half_width > 0:
        raise InputError(f"--half-width must be above 0, not {half_width:g}")
    # from half a pitch inside the ends, so that each cut has fibres on both sides
    xs = np.arange(px.min() + half_width + 0.5 * pitch, px.max() - half_width, pitch)
    if not len(xs):
        raise InputError(f"no cut fits the ply (length {px.max() - px.min():.4g}) with "
                         f"--half-width {half_width:g} and --pitch {pitch:g}")
    from tqdm import tqdm

    def bar(what):
        return lambda cuts: tqdm(cuts, desc=what, unit="cut", leave=False, disable=None,
                                 file=progress_file or sys.stderr, dynamic_ncols=True)

    profile, _ = holding_profile(positions, pairs, kind, xs, half_width, types,
                                 progress=bar("cuts: damaged"))
    reference, _ = holding_profile(positions, pairs, types.intact_of(kind), xs,
                                   half_width, types, progress=bar("cuts: undamaged"))
    return timestep, xs, profile / reference, thickness, px.max() - px.min()
