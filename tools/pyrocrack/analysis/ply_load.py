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
a crack found along several cuts is one crack (same_crack, inclined_relief_cracks), and one
counts only where it opens in both halves of the rows along its cut (opens_through).

The dips of the load (relief_dips) are the cross-check of the issue that asked for this count:
a dip whose load recovers on both sides to at least 1/relief times its bottom (scipy's peak
prominence of -n).
"""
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
    width = np.diff(edges)
    out = np.zeros(len(width))
    shifts = (0.0,) if period is None else (-period[1], 0.0, period[1])
    for shift in shifts:
        a, b = lo + shift, hi + shift
        for k in range(len(width)):
            overlap = np.clip(np.minimum(b, edges[k + 1]) - np.maximum(a, edges[k]), 0.0, None)
            out[k] += np.sum(value * overlap) / width[k]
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
    e, free = np.zeros(nbins), np.zeros(nbins)
    for row in range(first, last + 1):
        at = np.arange(nbins) + int(row_shift(shift, row, first, last))
        if periodic:
            at %= nbins
        on = (at >= 0) & (at < nbins)
        e[on] += strain[row, at[on]]
        free[on] += shrinkage[row, at[on]]
    return np.divide(e, free, out=np.zeros(nbins), where=free > 0)


def same_crack(a, b, width, nbins, first, last, period_length=None):
    """Whether cracks a, b = (first bin, last bin, x, shift) are one: their cuts come within one
    bin plus half their widths of each other in some row."""
    wide = [(c[1] - c[0]) % nbins + 1 for c in (a, b)]
    reach = width * (1.0 + 0.5 * (wide[0] + wide[1]))
    rows = np.arange(first, last + 1)
    d = a[2] - b[2] + width * (row_shift(a[3], rows, first, last)
                               - row_shift(b[3], rows, first, last))
    if period_length:
        d = d - period_length * np.round(d / period_length)
    return bool(np.any(np.abs(d) <= reach))


def opens_through(c, strain, first, last, periodic=False):
    """Whether crack c = (first bin, last bin, x, shift) is open in both halves of the ply's
    rows along its cut: the span strain summed over each half's rows and the opening's bins is
    positive (pyrocrack_ply_load.h, opens_through). One row has no halves: true."""
    if last <= first:
        return True
    nbins = strain.shape[1]
    bins = np.arange(c[0], c[1] + 1) if c[0] <= c[1] else np.r_[c[0]:nbins, 0:c[1] + 1]
    middle = (first + last) // 2
    halves = []
    for rows in (range(first, middle + 1), range(middle + 1, last + 1)):
        total = 0.0
        for row in rows:
            at = bins + int(row_shift(c[3], row, first, last))
            if periodic:
                at %= nbins
            at = at[(at >= 0) & (at < nbins)]
            total += strain[row, at].sum()
        halves.append(total > 0.0)
    return all(halves)


def inclined_relief_cracks(strain, shrinkage, load, lo_edge, width, first, last, shifts,
                           relaxed=0.5, share=0.5, cut=0.5, periodic=False, through=True):
    """The counted cracks (first bin, last bin, x, shift) along vertical cuts (with the load's
    cut criterion) and inclined ones (the strain alone), taken vertical first, then by growing
    inclination (the lower shift first, along x within a family), a crack already taken along
    another cut left out; sorted by x."""
    nbins = strain.shape[1]
    centres = lo_edge + (np.arange(nbins) + 0.5) * width
    length = nbins * width if periodic else None

    def found(e, n, shift):
        ranges, _, counted = relief_cracks(e, width, relaxed, share, periodic=periodic, load=n,
                                           cut=cut)
        out = []
        for (a, b), is_crack in zip(ranges, counted):
            if not is_crack:
                continue
            bins = np.arange(a, b + 1) if a <= b else np.r_[a:nbins, 0:b + 1]
            x = np.where(bins < a, centres[bins] + nbins * width, centres[bins])
            centre = float(np.sum(e[bins] * x) / np.sum(e[bins]))
            if periodic and centre >= lo_edge + nbins * width:
                centre -= nbins * width
            out.append((int(a), int(b), centre, shift))
        return out

    def inside_the_ply(c):
        """Ply beside the opening along its cut in every row (else the cut reads the ply's
        end coming loose); a periodic ply has no ends."""
        if periodic:
            return True
        rows = np.arange(first, last + 1)
        aside = row_shift(c[3], rows, first, last)
        before, after = c[0] + aside - 1, c[1] + aside + 1
        if before.min() < 0 or after.max() >= nbins:
            return False
        return bool(np.all(shrinkage[rows, before] > 0) and np.all(shrinkage[rows, after] > 0))

    candidates = []
    for shift in range(-shifts, shifts + 1):
        e = cut_strain(strain, shrinkage, first, last, shift, periodic)
        candidates += [c for c in found(e, load if shift == 0 else np.zeros(nbins), shift)
                       if (shift == 0 or inside_the_ply(c))
                       and (not through or opens_through(c, strain, first, last, periodic))]
    candidates.sort(key=lambda c: (abs(c[3]), c[3], c[2]))
    cracks = []
    for c in candidates:
        if not any(same_crack(o, c, width, nbins, first, last, length) for o in cracks):
            cracks.append(c)
    return sorted(cracks, key=lambda c: c[2])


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


def relief_cracks(e, width, relaxed=0.5, share=0.5, periodic=False, load=None, cut=0.5):
    """Bin ranges (first, last) of the openings of e, their sizes (in lengths of ply), and which
    are segmentation cracks: (ranges, opening, counted). With the load fraction per bin, an
    opening whose least load is at most `cut` of the most load of both stretches beside it is
    relieving too."""
    e = np.asarray(e, dtype=float)
    n = np.zeros_like(e) if load is None else np.asarray(load, dtype=float)
    shift = 0
    if periodic:
        closed = np.flatnonzero(~(e > 0))
        if not len(closed):
            return [], np.array([]), np.array([], dtype=bool)
        shift = closed[0]
        e, n = np.roll(e, -shift), np.roll(n, -shift)
    is_open = np.concatenate([[False], e > 0, [False]]).astype(int)
    starts = np.flatnonzero(np.diff(is_open) == 1)
    ends = np.flatnonzero(np.diff(is_open) == -1)          # one past the last open bin
    opening = np.array([e[a:b].sum() * width for a, b in zip(starts, ends)])
    through = np.array([n[a:b].min() for a, b in zip(starts, ends)])
    cuts = np.concatenate([[0], np.column_stack([starts, ends]).ravel(), [len(e)]])
    pieces = [slice(cuts[2 * k], cuts[2 * k + 1]) for k in range(len(starts) + 1)]
    strain = [e[p] for p in pieces]
    carried = [n[p] for p in pieces]
    if periodic and len(starts):
        strain[0] = strain[-1] = np.concatenate([strain[-1], strain[0]])
        carried[0] = carried[-1] = np.concatenate([carried[-1], carried[0]])
    contraction = np.array([-p.sum() * width for p in strain])
    least = np.array([p.min() if len(p) else np.inf for p in strain])
    most = np.array([p.max() if len(p) else -np.inf for p in carried])
    present = np.array([len(p) > 0 for p in strain])
    beside = present[:-1] & present[1:]
    takes_share = opening >= share * 0.5 * (contraction[:-1] + contraction[1:])
    relieved = (least[:-1] <= -relaxed) & (least[1:] <= -relaxed)
    flank = np.minimum(most[:-1], most[1:])
    cut_through = (flank > 0) & (through <= cut * flank) if load is not None else False
    counted = beside & takes_share & (relieved | cut_through)
    ranges = [((a + shift) % len(e), (b - 1 + shift) % len(e)) for a, b in zip(starts, ends)]
    return ranges, opening, counted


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
