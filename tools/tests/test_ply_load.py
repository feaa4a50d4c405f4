"""The ply/load reference's vectorised counting (pyrocrack.analysis.ply_load) against the
straightforward loops it replaced, kept here as the oracle: on random profiles with vertical
and inclined cracks, on a line with ends and a periodic one, the same cracks to the bit; and its
building blocks (bin_means, run_reduce, cut_strain) against the sums they stand for."""
import numpy as np
import pytest

from pyrocrack.analysis import ply_load
from pyrocrack.analysis.ply_load import row_shift


# --- the loops the vectorised code replaced (ply_load.py before issue 30, item 4) ---

def loop_relief_cracks(e, width, relaxed=0.5, share=0.5, periodic=False, load=None, cut=0.5):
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
    ends = np.flatnonzero(np.diff(is_open) == -1)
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


def loop_cut_strain(strain, shrinkage, first, last, shift, periodic=False):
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


def loop_same_crack(a, b, width, nbins, first, last, period_length=None):
    wide = [(c[1] - c[0]) % nbins + 1 for c in (a, b)]
    reach = width * (1.0 + 0.5 * (wide[0] + wide[1]))
    rows = np.arange(first, last + 1)
    d = a[2] - b[2] + width * (row_shift(a[3], rows, first, last)
                               - row_shift(b[3], rows, first, last))
    if period_length:
        d = d - period_length * np.round(d / period_length)
    return bool(np.any(np.abs(d) <= reach))


def loop_opens_through(c, strain, first, last, periodic=False):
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


def loop_inclined_relief_cracks(strain, shrinkage, load, lo_edge, width, first, last, shifts,
                                relaxed=0.5, share=0.5, cut=0.5, periodic=False, through=True):
    nbins = strain.shape[1]
    centres = lo_edge + (np.arange(nbins) + 0.5) * width
    length = nbins * width if periodic else None

    def found(e, n, shift):
        ranges, _, counted = loop_relief_cracks(e, width, relaxed, share, periodic, n, cut)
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
        e = loop_cut_strain(strain, shrinkage, first, last, shift, periodic)
        candidates += [c for c in found(e, load if shift == 0 else np.zeros(nbins), shift)
                       if (shift == 0 or inside_the_ply(c))
                       and (not through or loop_opens_through(c, strain, first, last, periodic))]
    candidates.sort(key=lambda c: (abs(c[3]), c[3], c[2]))
    cracks = []
    for c in candidates:
        if not any(loop_same_crack(o, c, width, nbins, first, last, length) for o in cracks):
            cracks.append(c)
    return sorted(cracks, key=lambda c: c[2])


def loop_bin_means(edges, lo, hi, value, period=None):
    width = np.diff(edges)
    out = np.zeros(len(width))
    shifts = (0.0,) if period is None else (-period[1], 0.0, period[1])
    for shift in shifts:
        a, b = lo + shift, hi + shift
        for k in range(len(width)):
            overlap = np.clip(np.minimum(b, edges[k + 1]) - np.maximum(a, edges[k]), 0.0, None)
            out[k] += np.sum(value * overlap) / width[k]
    return out


# --- random profiles with cracks ---

def profile(rng, periodic):
    """Per-row span strain and free shrinkage of a relieved ply with vertical and inclined
    cracks (a few bins wide, opening in some rows only), bins without ply at the ends of a
    line with ends, and a load fraction with dips; (strain, shrinkage, load, first, last)."""
    nrows, nbins = int(rng.integers(1, 9)), int(rng.integers(40, 120))
    shrinkage = np.full((nrows, nbins), 1.0) * rng.uniform(0.8, 1.2, (nrows, 1))
    strain = -shrinkage * rng.uniform(0.3, 1.2, (nrows, nbins))
    for _ in range(int(rng.integers(1, 7))):
        x, wide = rng.uniform(0, nbins), 1 + int(rng.integers(0, 3))
        slope = rng.uniform(-3, 3) if rng.random() < 0.6 else 0.0    # else vertical
        for row in range(nrows):
            if rng.random() < 0.85:
                at = (int(x + slope * (row - 0.5 * (nrows - 1))) + np.arange(wide)) % nbins
                strain[row, at] = shrinkage[row, at] * rng.uniform(5, 40, wide)
    if not periodic:
        ends = int(rng.integers(0, 4))
        shrinkage[:, :ends] = shrinkage[:, nbins - ends:] = 0.0
        strain[:, :ends] = strain[:, nbins - ends:] = 0.0
    load = np.clip(rng.uniform(0.5, 1.0, nbins) - (strain.max(axis=0) > 0), 0.0, None)
    first = int(rng.integers(0, 2)) if nrows > 2 else 0
    return strain, shrinkage, load, first, nrows - 1


@pytest.mark.parametrize("periodic", [False, True])
def test_inclined_cuts_count_as_the_loops_did(periodic):
    rng = np.random.default_rng(30 + periodic)
    found = inclined = 0
    for _ in range(40):
        strain, shrinkage, load, first, last = profile(rng, periodic)
        lo_edge, width = rng.uniform(-5, 5), rng.uniform(0.5, 2.0)
        cuts = ply_load.InclinedCuts(strain, shrinkage, load, lo_edge, width, first, last,
                                     periodic)
        for shifts in sorted({0, 1, 4, int(rng.integers(0, 12))}):
            for thresholds in ({}, {"relaxed": 0.25}, {"share": 0.75}, {"cut": 0.25},
                               {"relaxed": 0.75, "share": 0.25}):
                for through in (True, False):
                    want = loop_inclined_relief_cracks(strain, shrinkage, load, lo_edge, width,
                                                       first, last, shifts, **thresholds,
                                                       periodic=periodic, through=through)
                    assert cuts.cracks(shifts, **thresholds, through=through) == want
                    assert ply_load.inclined_relief_cracks(
                        strain, shrinkage, load, lo_edge, width, first, last, shifts,
                        **thresholds, periodic=periodic, through=through) == want
                    found += len(want)
                    inclined += sum(c[3] != 0 for c in want)
    assert found > 500 and inclined > 50    # the cases have cracks, inclined ones among them


@pytest.mark.parametrize("periodic", [False, True])
def test_relief_cracks_and_cut_strain_as_the_loops(periodic):
    rng = np.random.default_rng(7 + periodic)
    for _ in range(40):
        strain, shrinkage, load, first, last = profile(rng, periodic)
        for shift in range(-6, 7):
            e = ply_load.cut_strain(strain, shrinkage, first, last, shift, periodic)
            want = loop_cut_strain(strain, shrinkage, first, last, shift, periodic)
            assert e.tobytes() == want.tobytes()
            for n in (None, load):
                got = ply_load.relief_cracks(e, 0.7, 0.4, 0.6, periodic, n, 0.3)
                ranges, opening, counted = loop_relief_cracks(e, 0.7, 0.4, 0.6, periodic, n,
                                                              0.3)
                assert got[0] == ranges and got[1].tobytes() == opening.tobytes()
                assert got[2].tolist() == counted.tolist()
    # a periodic line open everywhere has no openings to count, a line shrunk everywhere none
    assert ply_load.relief_cracks(np.ones(5), 1.0, periodic=True)[0] == []
    assert [len(v) for v in ply_load.relief_cracks(-np.ones(5), 1.0)] == [0, 0, 0]


def test_run_reduce_reduces_each_run_as_its_own_slice():
    rng = np.random.default_rng(3)
    values = rng.normal(size=2000) * 10.0 ** rng.integers(-6, 6, 2000)
    first = rng.integers(0, 1000, 500)
    length = rng.integers(0, 300, 500)
    for function, empty in ((np.add, 0.0), (np.minimum, np.inf), (np.maximum, -np.inf)):
        got = ply_load.run_reduce(function, values, first, length, empty)
        want = [function.reduce(values[a:a + n]) if n else empty for a, n in zip(first, length)]
        assert got.tobytes() == np.array(want).tobytes()
    assert ply_load.run_reduce(np.add, values, [], []).shape == (0,)


@pytest.mark.parametrize("periodic", [False, True])
def test_bin_means_are_the_sums_over_every_interval(periodic):
    """bin_means weighs only the intervals near each bin, with the same bits as the sum over
    all of them (the zeros of the others included)."""
    rng = np.random.default_rng(11 + periodic)
    for _ in range(30):
        n = int(rng.integers(0, 2000))
        lo = rng.uniform(-1, 40, n)
        hi = lo + rng.uniform(0, 1.3, n)
        value = rng.normal(size=n) * 10.0 ** rng.integers(-3, 3, n)
        count, x0, width = int(rng.integers(1, 60)), rng.uniform(-2, 1), rng.uniform(0.3, 2)
        edges = x0 + width * np.arange(count + 1)
        period = (x0, width * count) if periodic else None
        got = ply_load.bin_means(edges, lo, hi, value, period)
        assert got.tobytes() == loop_bin_means(edges, lo, hi, value, period).tobytes()
