"""The ply's load along x and the segmentation cracks that relieve it, from dumps: the
independent reference of compute crack/cluster's `load` output and `segmentation load` count
(docs/compute_crack_cluster.rst).

N(x) is the x-force that the ply's matrix springs (intact springs and the contacts of broken
ones) carry across the vertical line at x: a spring from xa to xb carrying tension T adds
T |dx| / r to N(x) for xa < x < xb. A bin holds the mean of N over its width. The undamaged
ply at the same matrix strain carries k (r0 - l0) in each horizontal spring and nothing in the
diagonals (the ply is free to shrink in y), so its N0 bins are those of the horizontal springs
with that force over their reference length r0 about their midpoints. n = N / N0.

The ply's x-strain e relative to its held length, in units of the matrix's free shrinkage
(r0 - l0) / r0, is 0 where the ply is held, -1 where it has shrunk freely and positive only where
a crack has opened: a horizontal spring spanning dx adds (dx - r0) / dx over its span. A
segmentation crack is an opening (a run of e > 0) between two stretches of ply that it has
relieved: each shrank somewhere by more than `relaxed` of its free shrinkage, and the opening
takes up at least `share` of half of their two contractions.

The dips of the load (relief_dips) are the cross-check of the issue that asked for this count:
a dip whose load recovers on both sides to at least 1/relief times its bottom (scipy's peak
prominence of -n).
"""
import numpy as np
from scipy.signal import find_peaks, peak_prominences


def axial_forces(positions, pairs, laws, types, eps):
    """x-force each bond carries (tension positive), its x extent (lo, hi) and r, for springs
    with the rest length at matrix strain eps and repulsive contacts."""
    delta = positions[pairs[:, 1]] - positions[pairs[:, 0]]
    r = np.linalg.norm(delta, axis=1)
    tension = np.zeros(len(pairs))
    for t, law in laws.items():
        on = types == t
        if hasattr(law, "rcore"):
            tension[on] = law.k * (r[on] - law.rest_length(eps))
        else:
            tension[on] = -law.kc * np.clip(law.d - r[on], 0.0, None)
    fx = tension * np.abs(delta[:, 0]) / np.where(r > 0, r, 1.0)
    x = positions[pairs, 0]
    return fx, x.min(axis=1), x.max(axis=1), delta


def bin_means(edges, lo, hi, value):
    """Per bin [edges[b], edges[b+1]): the sum of value * overlap / width."""
    width = np.diff(edges)
    out = np.zeros(len(width))
    for b in range(len(width)):
        overlap = np.clip(np.minimum(hi, edges[b + 1]) - np.maximum(lo, edges[b]), 0.0, None)
        out[b] = np.sum(value * overlap) / width[b]
    return out


def profile(positions, pairs, types, laws, eps, matrix, broken, edges):
    """(N, N0) per bin for the matrix spring types `matrix` and their contact types `broken`."""
    springs = np.isin(types, list(matrix) + list(broken))
    pairs, types = pairs[springs], types[springs]
    fx, lo, hi, delta = axial_forces(positions, pairs, laws, types, eps)
    carried = bin_means(edges, lo, hi, fx)
    horizontal = np.abs(delta[:, 1]) < np.abs(delta[:, 0])
    force0 = np.zeros(len(pairs))
    r0 = np.zeros(len(pairs))
    for t in matrix:
        law = laws[t]
        on = types == t
        force0[on], r0[on] = law.k * (law.r0 - law.rest_length(eps)), law.r0
    for t in broken:
        spring = next(s for s in matrix if laws[s].broken == t)
        law = laws[spring]
        on = types == t
        force0[on], r0[on] = law.k * (law.r0 - law.rest_length(eps)), law.r0
    mid = 0.5 * (lo + hi)
    undamaged = bin_means(edges, (mid - 0.5 * r0)[horizontal], (mid + 0.5 * r0)[horizontal],
                          force0[horizontal])
    return carried, undamaged


def relief_dips(n, relief=0.5, floor=0.0):
    """(index, ratio, counted) of the dips of n: the bottom's load over the lower of the two
    recovered loads beside it, and whether it counts as a segmentation crack."""
    n = np.asarray(n, dtype=float)
    dips, _ = find_peaks(-n)
    if not len(dips):
        return np.array([], dtype=int), np.array([]), np.array([], dtype=bool)
    prominence = peak_prominences(-n, dips)[0]
    bottom = n[dips]
    recovered = bottom + prominence
    ratio = np.where(recovered > 0, bottom / np.where(recovered > 0, recovered, 1.0), 1.0)
    counted = (recovered > 0) & (bottom <= relief * recovered) & (prominence >= floor)
    return dips, ratio, counted


def strain_profile(positions, pairs, types, laws, eps, matrix, broken, edges):
    """e per bin: the mean x-strain of the ply's rows against the held lattice, over the free
    shrinkage (horizontal matrix springs, intact and broken)."""
    springs = np.isin(types, list(matrix) + list(broken))
    pairs, types = pairs[springs], types[springs]
    delta = positions[pairs[:, 1]] - positions[pairs[:, 0]]
    horizontal = np.abs(delta[:, 1]) < np.abs(delta[:, 0])
    pairs, types = pairs[horizontal], types[horizontal]
    x = positions[pairs, 0]
    lo, hi = x.min(axis=1), x.max(axis=1)
    r0 = np.zeros(len(pairs))
    free = np.zeros(len(pairs))
    for t in set(types.tolist()):
        spring = t if t in matrix else next(s for s in matrix if laws[s].broken == t)
        law = laws[spring]
        r0[types == t] = law.r0
        free[types == t] = (law.r0 - law.rest_length(eps)) / law.r0
    dx = hi - lo
    strain = bin_means(edges, lo, hi, (dx - r0) / dx)
    shrink = bin_means(edges, lo, hi, free)
    return np.divide(strain, shrink, out=np.zeros_like(strain), where=shrink > 0)


def relief_cracks(e, width, relaxed=0.5, share=0.5, periodic=False):
    """Bin ranges (first, last) of the openings of e that are segmentation cracks, and the
    openings' sizes (in lengths of ply), for all openings: (ranges, opening, counted)."""
    e = np.asarray(e, dtype=float)
    shift = 0
    if periodic:
        closed = np.flatnonzero(~(e > 0))
        if not len(closed):
            return [], np.array([]), np.array([], dtype=bool)
        shift = closed[0]
        e = np.roll(e, -shift)
    is_open = np.concatenate([[False], e > 0, [False]]).astype(int)
    starts = np.flatnonzero(np.diff(is_open) == 1)
    ends = np.flatnonzero(np.diff(is_open) == -1)          # one past the last open bin
    opening = np.array([e[a:b].sum() * width for a, b in zip(starts, ends)])
    cuts = np.concatenate([[0], np.column_stack([starts, ends]).ravel(), [len(e)]])
    pieces = [e[cuts[2 * k]:cuts[2 * k + 1]] for k in range(len(starts) + 1)]
    if periodic and len(starts):
        pieces[0] = pieces[-1] = np.concatenate([pieces[-1], pieces[0]])
    contraction = np.array([-p.sum() * width for p in pieces])
    least = np.array([p.min() if len(p) else np.inf for p in pieces])
    counted = ((least[:-1] <= -relaxed) & (least[1:] <= -relaxed)
               & (opening >= share * 0.5 * (contraction[:-1] + contraction[1:])))
    ranges = [((a + shift) % len(e), (b - 1 + shift) % len(e)) for a, b in zip(starts, ends)]
    return ranges, opening, counted
