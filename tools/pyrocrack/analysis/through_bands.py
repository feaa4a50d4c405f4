"""Bands of broken springs that cross the ply, found from the bond topology alone: the rule-free
check of "every visible through-band counted" next to compute ply/load's count by relief.

The ply's interior (its top and bottom rows left out, as `pyrocrack cuts` and the paper leave
out the interfaces) is a triangulated strip. A path from its top edge to its bottom edge through
the triangles crosses springs; the least number of *intact* springs such a path must cross is,
by planar duality, the least number of intact springs whose breaking would cut the interior into
a left and a right part along that path (what `pyrocrack cuts` computes as a maximum flow inside
a window). Here the path is pinned to one triangle at the ply's mid-height instead of a window:
for each x along the middle, `holding` is the least number of intact springs a top-to-bottom
path through the middle at x crosses (Dijkstra from the top edge and from the bottom edge; the
sum at each middle triangle). It is 0 at a band of broken springs that crosses the ply, one or
two per bridge, and about two per row in the undamaged lattice. The path may lean and zig-zag as
the band does, so inclined and zig-zag bands are seen as well as straight ones.

Near a band the value rises by about two per lattice spacing on each side (the path runs along
the band and detours to the pinned triangle), so two bands a few spacings apart are two minima
with a ridge between them. A through-band is a local minimum holding at most `fraction` of the
undamaged lattice's value whose ridge to any lower minimum (scipy's peak prominence) is at
least `prominence` springs: a smaller ridge is the same band. The defaults: `fraction` 1/2, a
band that more springs cross broken than intact; `prominence` 4, the rise one lattice spacing
beside a clean cut (two springs to the pinned triangle and two back), so bands at least a
spacing apart are two. Two minima whose least-holding paths come within one spacing of each
other in some row are one band that branches (a V, an X, a Y), as compute ply/load joins
the cuts of one crack (`joined`).

`audit` sets these bands against the cracks a count found (their mid-height x ranges, as
pyrocrack.analysis.snapshots.relief_bands reads them from the deck's profile file).
"""
import dataclasses

import numpy as np
from scipy.signal import find_peaks
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from ..io.lattice import FLAGSHIP
from .ply import boundary_rows, ply_atoms

# Dijkstra needs positive weights: a broken spring costs this much instead of nothing
BROKEN_COST = 1e-6


def triangles(pairs):
    """The lattice's triangles (atom triples, sorted) of the springs `pairs`, in the order of
    their sorted first two atoms."""
    pairs = np.sort(pairs, axis=1)
    n = int(pairs.max(initial=0)) + 1
    keys = np.unique(pairs[:, 0] * n + pairs[:, 1])
    pairs = np.column_stack([keys // n, keys % n])       # (a, b), a < b, sorted
    # each spring (a, b) with each spring (b, c) from its second atom (c > b): a triangle if
    # (a, c) is a spring too
    after = np.searchsorted(pairs[:, 0], np.arange(n + 1))    # where the springs (b, .) begin
    count = after[pairs[:, 1] + 1] - after[pairs[:, 1]]       # how many from each second atom
    spring = np.repeat(np.arange(len(pairs)), count)
    offset = np.arange(len(spring)) - np.repeat(np.cumsum(count) - count, count)
    a, b = pairs[spring, 0], pairs[spring, 1]
    c = pairs[after[b] + offset, 1]
    want = a * n + c
    found = np.searchsorted(keys, want)
    closed = found < len(keys)
    closed[closed] = keys[found[closed]] == want[closed]
    return np.column_stack([a, b, c])[closed].reshape(-1, 3)


def dual_edges(faces):
    """Each spring shared by two triangles as (spring atoms, triangle, triangle), and the springs
    on one triangle only (the interior's edges) as (spring atoms, triangle)."""
    sides = np.concatenate([faces[:, [0, 1]], faces[:, [0, 2]], faces[:, [1, 2]]])
    owner = np.tile(np.arange(len(faces)), 3)
    order = np.lexsort((sides[:, 1], sides[:, 0]))
    sides, owner = sides[order], owner[order]
    same = np.all(sides[1:] == sides[:-1], axis=1)
    shared = np.flatnonzero(same)
    single = np.ones(len(sides), dtype=bool)
    single[shared] = single[shared + 1] = False
    return (sides[shared], owner[shared], owner[shared + 1]), (sides[single], owner[single])


def mean_spacing(positions, pairs, kind, types=FLAGSHIP):
    """The mean length of the intact matrix springs."""
    intact = np.isin(kind, types.matrix_intact)
    return float(np.linalg.norm(positions[pairs[intact, 1]] - positions[pairs[intact, 0]],
                                axis=1).mean())


def interior_springs(positions, pairs, kind, types=FLAGSHIP):
    """The matrix springs (intact and broken) between atoms of the ply's interior (its top and
    bottom rows left out), whether each is intact, the interior's atoms and the mean spacing."""
    ply = ply_atoms(len(positions), pairs, kind, types)
    spacing = mean_spacing(positions, pairs, kind, types)
    rows, _, _ = boundary_rows(positions, pairs, kind, ply, spacing, types)
    interior = ply & ~rows
    inside = (np.isin(kind, types.matrix_all) & interior[pairs[:, 0]] &
              interior[pairs[:, 1]])
    return pairs[inside], np.isin(kind, types.matrix_intact)[inside], interior, spacing


def dual_graph(positions, springs, holds, spacing):
    """The directed graph of the interior's triangles, two more nodes for its top and bottom edges
    (the springs of one triangle that lie along a row, with the triangle below them or above),
    with edges out of them only, and an edge across each spring costing 1 if it is intact:
    (graph, triangles, top, bottom)."""
    faces = triangles(springs)
    (shared, t1, t2), (single, t0) = dual_edges(faces)
    cost = spring_cost(springs, holds, shared)
    edge_cost = spring_cost(springs, holds, single)
    ends = positions[single]
    along_row = np.abs(ends[:, 1, 1] - ends[:, 0, 1]) < 0.25 * spacing    # the ends: diagonal
    below = positions[faces[t0]].mean(axis=1)[:, 1] < ends[:, :, 1].mean(axis=1)
    at_top, at_bottom = along_row & below, along_row & ~below
    n = len(faces)
    top, bottom = n, n + 1
    # the edges' nodes are sources only: a path from one edge never passes through the other
    # (one node for a whole edge is a free passage along it: down one crack through the ply
    # and up another one that reaches only partway)
    tail = np.concatenate([t1, t2, np.full(at_top.sum(), top), np.full(at_bottom.sum(), bottom)])
    head = np.concatenate([t2, t1, t0[at_top], t0[at_bottom]])
    weight = np.concatenate([cost, cost, edge_cost[at_top], edge_cost[at_bottom]])
    return csr_matrix((weight, (tail, head)), shape=(n + 2, n + 2)), faces, top, bottom


def spring_cost(springs, holds, sides):
    """What crossing each of `sides` (atom pairs, sorted, each one of `springs`) costs: 1 if
    the spring holds (the last of `springs` with its atoms), else BROKEN_COST."""
    ordered = np.sort(springs, axis=1)
    n = int(ordered.max(initial=0)) + 1
    keys = ordered[:, 0] * n + ordered[:, 1]
    order = np.argsort(keys, kind="stable")
    at = order[np.searchsorted(keys[order], sides[:, 0] * n + sides[:, 1], side="right") - 1]
    return np.where(np.asarray(holds)[at], 1.0, BROKEN_COST)


def holding_profile(positions, pairs, kind, edges, types=FLAGSHIP):
    """The least number of intact matrix springs a path from the interior's top edge to its
    bottom edge crosses through the mid-height triangles in each bin of `edges` (x; inf in a bin
    with none), and the state path_of draws the least-holding paths from."""
    springs, holds, interior, spacing = interior_springs(positions, pairs, kind, types)
    graph, faces, top, bottom = dual_graph(positions, springs, holds, spacing)
    dist, previous = dijkstra(graph, indices=[top, bottom], return_predecessors=True)
    centre = positions[faces].mean(axis=1)
    y_interior = positions[interior, 1]
    middle = 0.5 * (y_interior.max() + y_interior.min())
    row_height = spacing * np.sqrt(3.0) / 2.0
    at_middle = np.flatnonzero(np.abs(centre[:, 1] - middle) < 0.5 * row_height)
    through = dist[0, at_middle] + dist[1, at_middle]
    which = np.digitize(centre[at_middle, 0], edges) - 1
    holding = np.full(len(edges) - 1, np.inf)
    best = np.full(len(edges) - 1, -1)
    for face, b, value in zip(at_middle, which, through):
        if 0 <= b < len(holding) and value < holding[b]:
            holding[b], best[b] = value, face
    holding = np.round(holding, 3)    # the broken springs' small costs are not springs
    state = dict(previous=previous, best=best, centre=centre, top=top, bottom=bottom)
    return holding, state


def path_of(state, b):
    """The centres (x, y) of the triangles of the least-holding path through bin b, top first
    (kept in the state: bands_in draws the same paths at each threshold)."""
    drawn = state.setdefault("paths", {})
    if b not in drawn:
        drawn[b] = _walked(state, b)
    return drawn[b]


def _walked(state, b):
    def walk(source):
        face, out = state["best"][b], []
        while face >= 0 and face not in (state["top"], state["bottom"]):
            out.append(state["centre"][face])
            face = state["previous"][source, face]
        return out
    upper, lower = walk(0), walk(1)
    return np.array(upper[::-1] + lower[1:]).reshape(-1, 2)


def through_bands(holding, reference, fraction=0.5, prominence=4.0, ends=1):
    """The bins of the through-bands: local minima of `holding` at most `fraction` of
    `reference` (the undamaged lattice's holding) with a ridge of at least `prominence` springs
    to any lower minimum, `ends` bins or more inside the first and last bins the ply covers (a
    path along the ply's end column is its end, not a band)."""
    covered = np.flatnonzero(np.isfinite(holding))
    finite = np.where(np.isfinite(holding), holding, np.max(holding[covered]))
    # a minimum on a flat bottom of several bins is one band: scipy takes its middle
    found, _ = find_peaks(-finite, prominence=prominence)
    inside = (found >= covered[0] + ends) & (found <= covered[-1] - ends)
    found = found[inside]
    return found[finite[found] <= fraction * reference[found]]


@dataclasses.dataclass
class Holding:
    """One snapshot's holding per bin (bins of `edges`), the undamaged lattice's, the mean
    spacing and the state path_of draws the least-holding paths from."""
    edges: np.ndarray
    holding: np.ndarray
    reference: np.ndarray
    spacing: float
    state: dict


@dataclasses.dataclass
class Bands:
    """The through-bands of one snapshot: their bins, their x at mid-height, their
    least-holding paths and joined's groups of them, with the Holding they were found in."""
    bins: np.ndarray
    x: np.ndarray
    paths: list
    groups: list
    profile: Holding

    @property
    def edges(self):
        return self.profile.edges

    @property
    def holding(self):
        return self.profile.holding

    @property
    def reference(self):
        return self.profile.reference

    @property
    def lowest(self):
        """The indices of each group's least-holding minimum (the others are its branches)."""
        return {min(g, key=lambda k: self.holding[self.bins[k]]) for g in self.groups}


def holding(positions, pairs, kind, types=FLAGSHIP, width=1.0):
    """The Holding of the ply in bins of `width` over its x range."""
    ply = ply_atoms(len(positions), pairs, kind, types)
    x = positions[ply, 0]
    edges = np.arange(np.floor(x.min()), x.max() + width, width)
    values, state = holding_profile(positions, pairs, kind, edges, types)
    reference, _ = holding_profile(positions, pairs, types.intact_of(kind), edges, types)
    return Holding(edges, values, reference, mean_spacing(positions, pairs, kind, types), state)


def bands_in(profile, fraction=0.5, prominence=4.0):
    """The Bands of a Holding at these thresholds (through_bands)."""
    bins = through_bands(profile.holding, profile.reference, fraction, prominence)
    paths = [path_of(profile.state, b) for b in bins]
    x = 0.5 * (profile.edges[bins] + profile.edges[bins + 1])
    return Bands(bins, x, paths, joined(paths, profile.spacing), profile)


def find(positions, pairs, kind, types=FLAGSHIP, fraction=0.5, prominence=4.0, width=1.0):
    """The through-bands of the ply in bins of `width` over its x range."""
    return bands_in(holding(positions, pairs, kind, types, width), fraction, prominence)


def joined(paths, spacing):
    """Groups (lists of indices into `paths`) of the least-holding paths that come within one
    spacing of each other at the same height (within half a row): the branches of one band."""
    row = 0.5 * spacing * np.sqrt(3.0) / 2.0
    group = list(range(len(paths)))

    def root(i):
        while group[i] != i:
            i = group[i]
        return i

    # two paths whose x ranges are far apart (their medians further than their extents and two
    # spacings) are not looked at point by point
    drawn = np.array([len(p) > 0 for p in paths], dtype=bool)
    median = np.array([np.median(p[:, 0]) if len(p) else np.nan for p in paths])
    extent = np.array([np.ptp(p[:, 0]) if len(p) else np.nan for p in paths])
    reach = extent[:, None] + extent[None, :] + 2 * spacing
    apart = np.abs(median[:, None] - median[None, :]) > reach
    near = drawn[:, None] & drawn[None, :] & ~apart
    for i, j in zip(*np.nonzero(np.triu(near, 1))):
        a, b = paths[i], paths[j]
        near_y = np.abs(a[:, None, 1] - b[None, :, 1]) < row
        near_x = np.abs(a[:, None, 0] - b[None, :, 0]) <= spacing
        if np.any(near_y & near_x):
            group[root(j)] = root(i)
    out = {}
    for i in range(len(paths)):
        out.setdefault(root(i), []).append(i)
    return list(out.values())


def audit(band_x, groups, counted, tolerance):
    """Which through-bands a count found and which counted cracks sit on none. band_x: the
    mid-height x of each band minimum; groups: joined's groups of them; counted: (x from, x to)
    at mid-height of each counted crack. A band and a crack match when the band's x lies in the
    crack's range widened by `tolerance`. Returns (the groups no crack matches, the counted
    cracks no band matches, the groups that two or more cracks match)."""
    def matches(x, crack):
        return crack[0] - tolerance <= x <= crack[1] + tolerance

    missed = [g for g in groups if not any(matches(band_x[i], c) for i in g for c in counted)]
    alone = [c for c in counted if not any(matches(x, c) for x in band_x)]
    twice = [g for g in groups
             if sum(any(matches(band_x[i], c) for i in g) for c in counted) > 1]
    return missed, alone, twice
