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
# the most fibres of the cuts whose flows are found together (max_flows): a few thousand
# (Dinic's phases run over all of them; on the flagship's plies larger batches were slower)
MAX_FLOW_NODES = 5000


def holding_profile(positions, pairs, kind, xs, half_width, types=FLAGSHIP, progress=None):
    """Least number of intact matrix springs holding the interior together across each x in xs.
    types: the deck's lattice.BondTypes."""
    ply = ply_atoms(len(positions), pairs, kind, types)
    intact = intact_matrix(pairs, kind, types)
    spacing = np.linalg.norm(positions[intact[:, 1]] - positions[intact[:, 0]], axis=1).mean()
    rows, _, _ = boundary_rows(positions, pairs, kind, ply, spacing, types)
    interior = ply & ~rows
    springs = intact[interior[intact[:, 0]] & interior[intact[:, 1]]]
    x = positions[:, 0]
    x_interior = x[interior]
    # The fibres left of the band are one node, the source, and those right of it the sink: as
    # the same flow problem with each joined to its side by an edge no cut can afford (more
    # than all springs), the least cut is the same, on a graph of the springs that reach into
    # the band, found by their left ends (a spring's length to the left of the band, twice
    # over for the rounding).
    start = np.minimum(x[springs[:, 0]], x[springs[:, 1]])
    order = np.argsort(start, kind="stable")
    start = start[order]
    longest = np.max(np.abs(x[springs[:, 0]] - x[springs[:, 1]]), initial=0.0)
    profile = np.full(len(xs), np.nan)
    graphs = {}    # per cut with fibres on both sides: its springs (node pairs), its node count
    for k, x0 in enumerate(progress(xs) if progress else xs):
        lo, hi = x0 - half_width, x0 + half_width
        if not np.any(x_interior < lo) or not np.any(x_interior > hi):
            continue
        near = springs[order[np.searchsorted(start, lo - 2.0 * longest):
                             np.searchsorted(start, hi, side="right")]]
        ends = x[near]
        in_band = (ends >= lo) & (ends <= hi)
        fibres = np.unique(near[in_band])
        node = np.where(ends < lo, len(fibres), len(fibres) + 1)    # the source, the sink
        node[in_band] = np.searchsorted(fibres, near[in_band])
        across = node[:, 0] != node[:, 1]    # a spring within the source or the sink holds nothing
        graphs[k] = node[across], len(fibres) + 2
    if graphs:
        profile[list(graphs)] = max_flows(list(graphs.values()))
    return profile, spacing


def max_flows(graphs):
    """The maximum flow of each graph (its springs: node pairs of capacity one both ways; its
    node count, the last two nodes its source and its sink), MAX_FLOW_NODES nodes at a time
    in one maximum_flow call (side_by_side)."""
    flows, batch, size = [], [], 0
    for k, graph in enumerate(graphs):
        batch.append(graph)
        size += graph[1]
        if size > MAX_FLOW_NODES or k == len(graphs) - 1:
            flows.append(side_by_side(batch))
            batch, size = [], 0
    return np.concatenate(flows)


def side_by_side(graphs):
    """max_flows of a few graphs in one maximum_flow call: the graphs side by side, their
    sources fed from one more source and their sinks drained into one more sink by edges no
    cut can afford. A maximum flow through them all is one through each (else one of them
    would have a path to augment it), so the flow into each graph's source is its own."""
    counts = np.array([n for _, n in graphs])
    offset = np.cumsum(counts) - counts
    sources, sinks = offset + counts - 2, offset + counts - 1
    springs = np.concatenate([e + o for (e, _), o in zip(graphs, offset)])
    source, sink = counts.sum(), counts.sum() + 1
    unaffordable = 2 * len(springs) + 1
    tail = np.concatenate([springs[:, 0], springs[:, 1], np.full(len(graphs), source), sinks])
    head = np.concatenate([springs[:, 1], springs[:, 0], sources, np.full(len(graphs), sink)])
    capacity = np.concatenate([np.ones(2 * len(springs), dtype=int),
                               np.full(2 * len(graphs), unaffordable)])
    flow = maximum_flow(flow_graph(tail, head, capacity, source + 2), source, sink).flow
    return flow.getrow(source).toarray().ravel()[sources]


def flow_graph(tail, head, capacity, count):
    """The csr_matrix of `count` nodes with these edges, each once (the capacities of repeated
    ones added), as maximum_flow takes it."""
    graph = csr_matrix((capacity.astype(np.int32), (tail, head)), shape=(count, count))
    graph.sum_duplicates()
    return graph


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
    return (timestep,) + analyse_lattice(positions, pairs, kind, half_width, pitch, types,
                                         progress_file, bond_dump)


def analyse_lattice(positions, pairs, kind, half_width=None, pitch=None, types=FLAGSHIP,
                    progress_file=None, bond_dump="the bonds"):
    """analyse for a snapshot already read (dump.lattice_at's positions, pairs and kinds): the
    cuts' positions, the holding springs as a fraction, the ply's thickness and length.
    bond_dump names the bonds in the messages."""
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
    return xs, profile / reference, thickness, px.max() - px.min()
