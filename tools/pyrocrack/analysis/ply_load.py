"""The ply's load along x and the segmentation cracks that relieve it, from dumps: the
independent reference of compute ply/load's `load` output and its count by relief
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

A crack that crosses the ply at an angle spreads its opening over the bins it crosses, where
the other rows have relaxed: each row's strain is kept (row_sums), and the rule is applied along
inclined cuts too (cut_strain: row j read row_shift bins aside) up to an angle from the vertical;
a crack found along several cuts is one crack (distinct_cracks, inclined_relief_cracks), and one
counts only where it opens in both halves of the rows along its cut (opens_through).

The dips of the load (relief_dips) are the cross-check of the issue that asked for this count:
a dip whose load recovers on both sides to at least 1/relief times its bottom (scipy's peak
prominence of -n).
"""
import dataclasses
import math

import numpy as np
from scipy.signal import find_peaks, peak_prominences


def spans(positions, pairs, period=None):
    """Each bond's separation from its smaller-ID atom (the nearest image on a line periodic
    in x with period (xlo, length)) and its x extent (lo, hi)."""
    pairs = np.sort(pairs, axis=1)
    delta = positions[pairs[:, 1]] - positions[pairs[:, 0]]
    if period is not None:
        delta[:, 0] -= period[1] * np.round(delta[:, 0] / period[1])
    start = positions[pairs[:, 0], 0]
    return delta, np.minimum(start, start + delta[:, 0]), np.maximum(start, start + delta[:, 0])


def axial_forces(positions, pairs, laws, types, eps, period=None):
    """x-force each bond carries (tension positive), its x extent (lo, hi) and separation, for
    springs with the rest length at matrix strain eps and repulsive contacts."""
    delta, lo, hi = spans(positions, pairs, period)
    r = np.linalg.norm(delta, axis=1)
    tension = np.zeros(len(pairs))
    for t, law in laws.items():
        on = types == t
        if hasattr(law, "rcore"):
            tension[on] = law.k * (r[on] - law.rest_length(eps))
        else:
            tension[on] = -law.kc * np.clip(law.d - r[on], 0.0, None)
    fx = tension * np.abs(delta[:, 0]) / np.where(r > 0, r, 1.0)
    return fx, lo, hi, delta


def bin_means(edges, lo, hi, value, period=None):
    """Per bin [edges[b], edges[b+1]): the sum of value * overlap / width (on a periodic line
    an interval past an end also covers the bins at the other end)."""
    edges = np.asarray(edges, dtype=float)
    width = np.diff(edges)
    out = np.zeros(len(width))
    value = np.broadcast_to(np.asarray(value, dtype=float), np.shape(lo))
    shifts = (0.0,) if period is None else (-period[1], 0.0, period[1])
    # A bin's sum runs over every interval in its place, as numpy's pairwise sum of
    # value * overlap over all of them (the same bits whatever the bins); only the intervals
    # that can reach the bin (by their starts, a bin's width to spare) are weighed, the others
    # add the zeros they always added.
    order = np.argsort(lo, kind="stable")
    reach = np.max(np.asarray(hi) - np.asarray(lo), initial=0.0) + np.max(width, initial=0.0)
    terms = np.zeros(len(value))
    for shift in shifts:
        a, b = lo + shift, hi + shift
        starts = a[order]
        first = np.searchsorted(starts, edges[:-1] - reach)
        last = np.searchsorted(starts, edges[1:] + reach, side="right")
        # the intervals near each bin, bin after bin, and their overlaps with it
        near = np.concatenate([order[f:l] for f, l in zip(first, last)])
        of = np.repeat(np.arange(len(width)), last - first)
        overlap = np.maximum(np.minimum(b[near], edges[of + 1]) - np.maximum(a[near], edges[of]),
                             0.0)
        weighed = value[near] * overlap
        bounds = np.concatenate([[0], np.cumsum(last - first)])
        for k in range(len(width)):
            mine = near[bounds[k]:bounds[k + 1]]
            terms[mine] = weighed[bounds[k]:bounds[k + 1]]
            out[k] += np.sum(terms) / width[k]
            terms[mine] = 0.0
    return out


def binned(lo_edge, width, count, lo, hi, value, index=None, nindex=1, period=None):
    """Per (index, bin) of `count` equal bins from lo_edge: the sum of value * overlap / width of
    the intervals [lo, hi] (shorter than the line), as bin_means, vectorised."""
    out = np.zeros(nindex * count)
    index = np.zeros(len(lo), dtype=int) if index is None else np.asarray(index)
    value = np.broadcast_to(np.asarray(value, dtype=float), lo.shape)
    shifts = (0.0,) if period is None else (-period[1], 0.0, period[1])
    for shift in shifts:
        a, b = lo + shift - lo_edge, hi + shift - lo_edge
        first = np.floor(a / width).astype(int)
        spread = int(np.max(np.floor(b / width).astype(int) - first, initial=0))
        for k in range(spread + 1):
            bin_ = first + k
            overlap = np.clip(np.minimum(b, (bin_ + 1) * width) - np.maximum(a, bin_ * width),
                              0.0, None)
            on = (bin_ >= 0) & (bin_ < count) & (overlap > 0)
            np.add.at(out, index[on] * count + bin_[on], value[on] * overlap[on] / width)
    return out.reshape(nindex, count)


def rows_between(bottom, top, count):
    """(y0, height, count) of `count` rows from the bottom row's mean height to the top row's,
    as the ply is now (pyrocrack_ply_load.h, Rows::between)."""
    return (float(bottom), (top - bottom) / (count - 1) if count > 1 and top > bottom else 1.0,
            int(count))


def row_of(y, y0, height, count):
    """The row of height `height` about the lattice rows from y0 (the ply's lowest atom)."""
    return np.clip(np.floor((np.asarray(y) - y0) / height + 0.5).astype(int), 0, count - 1)


def row_sums(positions, pairs, types, laws, eps, matrix, broken, lo_edge, width, count, rows,
             period=None, stretch=0.0):
    """Per row and bin (rows = (y0, height, count)): the span strain, the free shrinkage and the
    cover of the horizontal matrix springs (intact and broken), as the compute sums them."""
    springs = np.isin(types, list(matrix) + list(broken))
    pairs, types = pairs[springs], types[springs]
    delta, lo, hi = spans(positions, pairs, period)
    horizontal = np.abs(delta[:, 1]) < np.abs(delta[:, 0])
    lo, hi, types = lo[horizontal], hi[horizontal], types[horizontal]
    y = positions[np.sort(pairs, axis=1)[horizontal, 0], 1] + 0.5 * delta[horizontal, 1]
    row = row_of(y, *rows)
    r0, _, free = _per_spring(laws, types, matrix, broken, eps, stretch)
    dx = hi - lo
    sums = [binned(lo_edge, width, count, lo, hi, v, row, rows[2], period)
            for v in ((dx - r0) / dx, free, np.ones(len(dx)))]
    return tuple(sums)


def max_shift(angle, first, last, row_height, width):
    """The largest shift (bins over the ply's rows) of a cut at `angle` radians from vertical."""
    if last <= first or not angle > 0:
        return 0
    return int(math.floor(math.tan(angle) * (last - first) * row_height / width + 1e-9))


def row_shift(shift, row, first, last):
    """Bins aside that row `row` is read for the cut family `shift` (rounded half up)."""
    if last <= first:
        return np.zeros_like(np.asarray(row), dtype=int)
    return np.floor(shift * (np.asarray(row) - 0.5 * (first + last)) / (last - first)
                    + 0.5).astype(int)


def cut_strain(strain, shrinkage, first, last, shift, periodic=False):
    """e along the cuts of family `shift` (position at mid-height): rows first..last read
    row_shift bins aside; 0 where no row has shrinkage."""
    nbins = strain.shape[1]
    rows = np.arange(first, last + 1)
    at = np.arange(nbins) + row_shift(shift, rows, first, last)[:, None]    # (row, bin)
    if periodic:
        at %= nbins
    on = (at >= 0) & (at < nbins)
    at = np.clip(at, 0, nbins - 1)
    e, free = np.zeros(nbins), np.zeros(nbins)
    for row_e, row_free in zip(np.where(on, strain[rows[:, None], at], 0.0),
                               np.where(on, shrinkage[rows[:, None], at], 0.0)):
        e += row_e    # the rows added one after the other, in their order
        free += row_free
    return np.divide(e, free, out=np.zeros(nbins), where=free > 0)


def distinct_cracks(candidates, width, nbins, first, last, period_length=None):
    """The candidates (first bin, last bin, x, shift), in their order, that are not one crack
    with a candidate taken before them: two are one when their cuts come within one bin plus
    half their widths of each other in some row."""
    if not candidates:
        return []
    a, b, x, shift = (np.array(v) for v in zip(*candidates))
    rows = np.arange(first, last + 1)
    lowest = int(shift.min())
    aside = np.array([row_shift(s, rows, first, last)
                      for s in range(lowest, int(shift.max()) + 1)])[shift - lowest]
    wide = (b - a) % nbins + 1
    left = np.ones(len(candidates), dtype=bool)    # not yet one crack with a taken one
    taken = []
    for i, c in enumerate(candidates):
        if not left[i]:
            continue
        taken.append(c)
        later = i + 1 + np.flatnonzero(left[i + 1:])
        d = x[i] - x[later, None] + width * (aside[i] - aside[later])
        if period_length:
            d = d - period_length * np.round(d / period_length)
        reach = width * (1.0 + 0.5 * (wide[i] + wide[later]))
        left[later[np.any(np.abs(d) <= reach[:, None], axis=1)]] = False
    return taken


def opens_through(cracks, strain, first, last, periodic=False):
    """Which cracks (first bin, last bin, x, shift) are open in both halves of the ply's rows
    along their cuts: the span strain summed over each half's rows and the opening's bins is
    positive (pyrocrack_ply_load.h, opens_through). One row has no halves: true."""
    if last <= first or not len(cracks):
        return np.ones(len(cracks), dtype=bool)
    nbins = strain.shape[1]
    a, b, _, shift = (np.array(v) for v in zip(*cracks))
    rows = np.arange(first, last + 1)
    # each crack's bins in each row, read row_shift bins aside: a run of the row (on a
    # periodic line of the row twice over), cut to the row's bins on a line with ends
    start = a[:, None] + row_shift(shift[:, None], rows, first, last)    # (crack, row)
    length = np.broadcast_to(((b - a) % nbins + 1)[:, None], start.shape)
    if periodic:
        start = start % nbins
        line = np.concatenate([strain, strain], axis=1)
    else:
        end = np.minimum(start + length, nbins)
        start = np.maximum(start, 0)
        length = np.maximum(end - start, 0)
        line = strain
    per_row = run_reduce(np.add, line.ravel(), (rows * line.shape[1] + start).ravel(),
                         length.ravel()).reshape(start.shape)
    lower = (first + last) // 2 - first + 1    # the rows first..middle
    # each half's rows added one after the other (cumsum), as the sum was always taken
    return ((np.cumsum(per_row[:, :lower], axis=1)[:, -1] > 0.0) &
            (np.cumsum(per_row[:, lower:], axis=1)[:, -1] > 0.0))


@dataclasses.dataclass
class CutFamily:
    """The cuts of one shift: the Openings of e along them, each opening as a crack (first
    bin, last bin, x, shift), and whether it lies inside the ply (ply beside it along its cut
    in every row) and opens through it (opens_through)."""
    openings: "Openings"
    cracks: list
    inside: np.ndarray
    opens: np.ndarray


class InclinedCuts:
    """The openings along the vertical and inclined cuts of one profile, to count its cracks
    with any thresholds (inclined_relief_cracks, cracks): the cuts' strain, their openings and
    what the openings are weighed by do not depend on the thresholds, so each cut family is
    read once, when a count first needs it."""

    def __init__(self, strain, shrinkage, load, lo_edge, width, first, last, periodic=False):
        self.strain, self.shrinkage, self.load = strain, shrinkage, load
        self.lo_edge, self.width, self.first, self.last = lo_edge, width, first, last
        self.periodic = periodic
        self.nbins = strain.shape[1]
        self.centres = lo_edge + (np.arange(self.nbins) + 0.5) * width
        self._families = {}

    def family(self, shift):
        """The CutFamily of `shift` (with the load's cut criterion along the vertical cuts
        alone)."""
        if shift not in self._families:
            e = cut_strain(self.strain, self.shrinkage, self.first, self.last, shift,
                           self.periodic)
            openings = Openings(e, self.width, self.periodic, self.load if shift == 0 else None)
            cracks = self._as_cracks(e, openings, shift)
            self._families[shift] = CutFamily(
                openings, cracks, self._inside_the_ply(cracks),
                opens_through(cracks, self.strain, self.first, self.last, self.periodic))
        return self._families[shift]

    def cracks(self, shifts, relaxed=0.5, share=0.5, cut=0.5, through=True):
        """The counted cracks (first bin, last bin, x, shift) along the cut families -shifts to
        shifts, as inclined_relief_cracks."""
        candidates = []
        for shift in range(-shifts, shifts + 1):
            family = self.family(shift)
            taken = family.openings.counted(relaxed, share, cut)
            if shift != 0:
                taken &= family.inside
            if through:
                taken &= family.opens
            candidates += [family.cracks[k] for k in np.flatnonzero(taken)]
        candidates.sort(key=lambda c: (abs(c[3]), c[3], c[2]))
        length = self.nbins * self.width if self.periodic else None
        cracks = distinct_cracks(candidates, self.width, self.nbins, self.first, self.last,
                                 length)
        return sorted(cracks, key=lambda c: c[2])

    def _as_cracks(self, e, openings, shift):
        """The openings as cracks (first bin, last bin, x, shift): x the opening's centre
        weighted by e (its bins past the end of a periodic line read as the line twice over)."""
        if not len(openings.ranges):
            return []
        a, b = (np.array(v) for v in zip(*openings.ranges))
        wide = (b - a) % self.nbins + 1
        e_twice = np.concatenate([e, e])
        x_twice = np.concatenate([self.centres, self.centres + self.nbins * self.width])
        centre = (run_reduce(np.add, e_twice * x_twice, a, wide) /
                  run_reduce(np.add, e_twice, a, wide))
        if self.periodic:
            past = centre >= self.lo_edge + self.nbins * self.width
            centre[past] -= self.nbins * self.width
        return list(zip(a.tolist(), b.tolist(), centre.tolist(), [shift] * len(a)))

    def _inside_the_ply(self, cracks):
        """Whether ply lies beside each opening along its cut in every row (else the cut reads
        the ply's end coming loose); a periodic ply has no ends."""
        if self.periodic or not cracks:
            return np.ones(len(cracks), dtype=bool)
        a, b, _, shift = (np.array(v) for v in zip(*cracks))
        rows = np.arange(self.first, self.last + 1)
        aside = row_shift(shift[:, None], rows, self.first, self.last)
        before, after = a[:, None] + aside - 1, b[:, None] + aside + 1    # (crack, row)
        on_line = (before.min(axis=1) >= 0) & (after.max(axis=1) < self.nbins)
        beside = ((self.shrinkage[rows, np.clip(before, 0, self.nbins - 1)] > 0) &
                  (self.shrinkage[rows, np.clip(after, 0, self.nbins - 1)] > 0))
        return on_line & beside.all(axis=1)


def inclined_relief_cracks(strain, shrinkage, load, lo_edge, width, first, last, shifts,
                           relaxed=0.5, share=0.5, cut=0.5, periodic=False, through=True):
    """The counted cracks (first bin, last bin, x, shift) along vertical cuts (with the load's
    cut criterion) and inclined ones (the strain alone), taken vertical first, then by growing
    inclination (the lower shift first, along x within a family), a crack already taken along
    another cut left out; sorted by x. To count one profile with several thresholds, keep its
    InclinedCuts."""
    return InclinedCuts(strain, shrinkage, load, lo_edge, width, first, last,
                        periodic).cracks(shifts, relaxed, share, cut, through)


def debonds(intact, broken, width, periodic=False):
    """Runs (first bin, last bin, length) of bins with broken interface springs and no intact
    one; a bin without springs neither starts nor ends a run; on a periodic line a run through
    the ends is one (first > last). The reference of pyrocrack_delamination.h."""
    intact, broken = np.asarray(intact), np.asarray(broken)
    n = len(intact)
    runs, first, last = [], None, None
    for b in range(n):
        if intact[b] > 0:
            if first is not None:
                runs.append([first, last])
            first = None
        elif broken[b] > 0:
            first = b if first is None else first
            last = b
    if first is not None:
        runs.append([first, last])
    if (periodic and len(runs) > 1 and not np.any(intact[:runs[0][0]] > 0)
            and not np.any(intact[runs[-1][1] + 1:] > 0)):
        runs[0][0] = runs.pop()[0]
    return [(a, b, ((b - a) % n + 1) * width) for a, b in runs]


def delaminations(runs, cracks, row, first, last, min_length, lo_edge, width, nbins,
                  periodic=False):
    """The debonds at least min_length long whose nearest bin centre lies within one bin plus
    half a crack's opening width of where that crack (first bin, last bin, x, shift) meets the
    interface row `row`."""
    found = []
    for a, b, length in runs:
        if length < min_length:
            continue
        bins = np.arange(a, a + (b - a) % nbins + 1) % nbins
        centres = lo_edge + (bins + 0.5) * width
        for c in cracks:
            foot = c[2] + width * int(row_shift(c[3], row, first, last))
            apart = centres - foot
            if periodic:
                apart = apart - nbins * width * np.round(apart / (nbins * width))
            if np.min(np.abs(apart)) <= width * (1.0 + 0.5 * ((c[1] - c[0]) % nbins + 1)):
                found.append((a, b, length))
                break
    return found


def _per_spring(laws, types, matrix, broken, eps, stretch=0.0):
    """Per bond: the held length r0 (the lattice length, times 1 + stretch when the bars stretch
    the ply), the undamaged tension k (r0 - l0) and the free shrinkage (r0 - l0) / r0 of its
    spring type (a contact: of the spring it broke from)."""
    r0, force0, free = (np.zeros(len(types)) for _ in range(3))
    for t in set(types.tolist()):
        spring = t if t in matrix else next(s for s in matrix if laws[s].broken == t)
        law = laws[spring]
        l0 = law.rest_length(eps)
        on = types == t
        held = law.r0 * (1.0 + stretch)
        r0[on], force0[on], free[on] = held, law.k * (held - l0), (held - l0) / held
    return r0, force0, free


def profile(positions, pairs, types, laws, eps, matrix, broken, edges, period=None, stretch=0.0):
    """(N, N0) per bin for the matrix spring types `matrix` and their contact types `broken`."""
    springs = np.isin(types, list(matrix) + list(broken))
    pairs, types = pairs[springs], types[springs]
    fx, lo, hi, delta = axial_forces(positions, pairs, laws, types, eps, period)
    carried = bin_means(edges, lo, hi, fx, period)
    horizontal = np.abs(delta[:, 1]) < np.abs(delta[:, 0])
    r0, force0, _ = _per_spring(laws, types, matrix, broken, eps, stretch)
    mid = 0.5 * (lo + hi)
    undamaged = bin_means(edges, (mid - 0.5 * r0)[horizontal], (mid + 0.5 * r0)[horizontal],
                          force0[horizontal], period)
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


def strain_profile(positions, pairs, types, laws, eps, matrix, broken, edges, period=None,
                   stretch=0.0):
    """e per bin: the mean x-strain of the ply's rows against the held lattice, over the free
    shrinkage (horizontal matrix springs, intact and broken); NaN where no spring lies."""
    springs = np.isin(types, list(matrix) + list(broken))
    pairs, types = pairs[springs], types[springs]
    delta, lo, hi = spans(positions, pairs, period)
    horizontal = np.abs(delta[:, 1]) < np.abs(delta[:, 0])
    lo, hi, types = lo[horizontal], hi[horizontal], types[horizontal]
    r0, _, free = _per_spring(laws, types, matrix, broken, eps, stretch)
    dx = hi - lo
    strain = bin_means(edges, lo, hi, (dx - r0) / dx, period)
    shrink = bin_means(edges, lo, hi, free, period)
    covered = bin_means(edges, lo, hi, np.ones(len(dx)), period)
    e = np.divide(strain, shrink, out=np.zeros_like(strain), where=shrink > 0)
    return np.where(covered > 0, e, np.nan)


def run_reduce(function, values, first, length, empty=0.0):
    """function.reduce(values[a:a + n]) of each run (first a, length n; `empty` where n is 0),
    to the bit as over the slices one by one: the runs of one length are reduced as the rows
    of one array, each row as numpy reduces a slice (a sum pairwise in the same order)."""
    first, length = np.asarray(first, dtype=int), np.asarray(length, dtype=int)
    out = np.full(len(first), empty, dtype=float)
    # the runs by length, cut where the length changes
    by_length = np.argsort(length, kind="stable")
    sorted_length = length[by_length]
    cuts = np.flatnonzero(np.diff(sorted_length)) + 1
    for lo, hi in zip(np.r_[0, cuts], np.r_[cuts, len(length)]):
        if hi > lo and sorted_length[lo] > 0:
            these = by_length[lo:hi]
            runs = first[these, None] + np.arange(sorted_length[lo])
            out[these] = function.reduce(values[runs], axis=1)
    return out


def relief_cracks(e, width, relaxed=0.5, share=0.5, periodic=False, load=None, cut=0.5):
    """Bin ranges (first, last) of the openings of e, their sizes (in lengths of ply), and which
    are segmentation cracks: (ranges, opening, counted). With the load fraction per bin, an
    opening whose least load is at most `cut` of the most load of both stretches beside it is
    relieving too."""
    openings = Openings(e, width, periodic, load)
    return openings.ranges, openings.opening, openings.counted(relaxed, share, cut)


class Openings:
    """The openings (runs of e > 0) of a profile and the stretches beside them, measured for
    relief_cracks' thresholds (counted), which do not change them."""

    def __init__(self, e, width, periodic=False, load=None):
        e = np.asarray(e, dtype=float)
        n = None if load is None else np.asarray(load, dtype=float)
        shift = 0
        if periodic:
            closed = np.flatnonzero(~(e > 0))
            if not len(closed):
                self.ranges, self.opening = [], np.array([])
                return
            shift = closed[0]
            e = np.roll(e, -shift)
            n = None if n is None else np.roll(n, -shift)
        is_open = np.concatenate([[False], e > 0, [False]]).astype(int)
        starts = np.flatnonzero(np.diff(is_open) == 1)
        ends = np.flatnonzero(np.diff(is_open) == -1)          # one past the last open bin
        self.opening = run_reduce(np.add, e, starts, ends - starts) * width
        # the stretches before, between and after the openings; on a periodic line the one
        # across the ends is the first and the last (read from the profile twice over)
        first = np.concatenate([[0], ends])
        past = np.concatenate([starts, [len(e)]])
        if periodic and len(starts):
            first[0], past[0] = first[-1], len(e) + starts[0]
            past[-1] = past[0]
        length = past - first
        twice = (lambda v: np.concatenate([v, v])) if periodic else (lambda v: v)
        self.contraction = -run_reduce(np.add, twice(e), first, length) * width
        self.least = run_reduce(np.minimum, twice(e), first, length, empty=np.inf)
        self.present = length > 0
        # the load's cut criterion (load given): the least load of each opening, the most of
        # each stretch
        self.with_load = n is not None
        if self.with_load:
            self.through = run_reduce(np.minimum, n, starts, ends - starts)
            self.most = run_reduce(np.maximum, twice(n), first, length, empty=-np.inf)
        self.ranges = [((a + shift) % len(e), (b - 1 + shift) % len(e))
                       for a, b in zip(starts, ends)]

    def counted(self, relaxed=0.5, share=0.5, cut=0.5):
        """Which openings are segmentation cracks with these thresholds (relief_cracks)."""
        if not len(self.ranges):
            return np.array([], dtype=bool)
        beside = self.present[:-1] & self.present[1:]
        takes_share = self.opening >= share * 0.5 * (self.contraction[:-1] +
                                                     self.contraction[1:])
        relieving = (self.least[:-1] <= -relaxed) & (self.least[1:] <= -relaxed)
        if self.with_load:    # or cut through: its least load at most `cut` of the flanks'
            flank = np.minimum(self.most[:-1], self.most[1:])
            relieving |= (flank > 0) & (self.through <= cut * flank)
        return beside & takes_share & relieving


def crack_runs(rows):
    """(x from, x to, x per unit height, crack number) of each run of bins of one counted crack
    in a block of the compute's profile (column 5: its number, or a flag in a file of 5
    columns; column 6: the incline of the cut it was counted along), widened to whole bins; x
    from and to are at the ply's mid-height. A crack across the ends of a periodic ply is two
    runs of one number."""
    width = rows[1, 0] - rows[0, 0] if len(rows) > 1 else 1.0
    number = rows[:, 4]
    if rows.shape[1] == 5:    # flags: each run is a crack
        number = np.cumsum(np.diff(np.concatenate([[0.0], number > 0]).astype(int)) == 1) * (
            number > 0)
    slope = rows[:, 5] if rows.shape[1] > 5 else np.zeros(len(rows))
    runs, start = [], None
    for b in range(len(rows) + 1):
        here = number[b] if b < len(rows) else 0.0
        if start is not None and here != number[start]:
            runs.append((rows[start, 0] - 0.5 * width, rows[b - 1, 0] + 0.5 * width,
                         float(slope[start]), int(number[start])))
            start = None
        if start is None and here > 0:
            start = b
    return runs


def read_profile(path):
    """{step: array of rows (x, load fraction, load, strain, crack number, incline)} of the
    deck's profile file (fix ave/time mode vector of compute ply/load's array; files
    written before the inclined cuts have 5 columns). A resumed run appends to it and repeats
    the steps after its restart file: the last block of a step is kept."""
    from .. import InputError
    from ..io.text import read_lines
    blocks, lines, k = {}, [line.split() for line in read_lines(path)
                            if line.strip() and not line.startswith("#")], 0
    while k < len(lines):
        try:
            step, rows = int(lines[k][0]), int(lines[k][1])
            block = np.array([[float(v) for v in row[1:]] for row in lines[k + 1:k + 1 + rows]])
        except (IndexError, ValueError):
            raise InputError(f"{path}: not a fix ave/time vector file at its block {len(blocks) + 1}"
                             ) from None
        if block.shape not in ((rows, 5), (rows, 6)):
            break    # the last block of a killed run, cut short
        blocks[step] = block
        k += 1 + rows
    return dict(sorted(blocks.items()))
