"""The through-bands of the bond topology (pyrocrack.analysis.through_bands) on hand-made
lattices whose bands are known: none in the undamaged ply, a clean crack holds nothing, a bridge
one spring, an inclined crack, two cracks apart, the arms of a V, a crack through part of the
thickness; and the audit against a count's cracks."""
import numpy as np

from pyrocrack.analysis import through_bands
from test_snapshot import ROW, scene

NX, NY = 40, 12          # interior rows 1..10: an undamaged path crosses 2 * 10 - 1 springs
MIDDLE = 5.5 * ROW       # the interior's mid-height


def lattice(*cracks):
    """Positions (by ID), pairs and kinds of a NX x NY scene with the matrix springs crossed by
    each crack broken (btype 2). A crack (x at mid-height, x per unit height, lowest and highest
    y) breaks the springs that cross the line x = x0 + slope (y - MIDDLE) with their midpoint's
    y in [lowest, highest]."""
    _, xy, bonds = scene(NX, NY)
    positions = np.full((max(xy) + 1, 2), np.nan)
    for i, p in xy.items():
        positions[i] = p
    pairs = np.array([(a, b) for _, a, b in bonds])
    kind = np.array([t for t, _, _ in bonds])
    pa, pb = positions[pairs[:, 0]], positions[pairs[:, 1]]
    mid_y = 0.5 * (pa[:, 1] + pb[:, 1])
    for x0, slope, lowest, highest in cracks:
        def side(p):
            return p[:, 0] - (x0 + slope * (p[:, 1] - MIDDLE))
        crossing = (kind == 1) & (side(pa) * side(pb) < 0)
        crossing &= (mid_y >= lowest) & (mid_y <= highest)
        kind = np.where(crossing, 2, kind)
    return positions, pairs, kind


def through(*cracks, bridge=None, **thresholds):
    positions, pairs, kind = lattice(*cracks)
    if bridge is not None:    # one broken spring of the crack made intact again
        broken = np.flatnonzero(kind == 2)
        y = positions[pairs[broken], 1].mean(axis=1)
        kind[broken[np.argmin(np.abs(y - bridge))]] = 1
    return through_bands.find(positions, pairs, kind, **thresholds)


def holding_at(bands, x):
    return bands.holding[np.searchsorted(bands.edges, x) - 1]


def test_the_undamaged_ply_holds_everywhere_and_has_no_band():
    bands = through()
    inside = np.isfinite(bands.holding)
    assert np.all(bands.holding[inside] == bands.reference[inside])
    assert np.all(bands.reference[inside][2:-2] == 2 * 10 - 1)
    assert len(bands.x) == 0


def test_a_clean_crack_holds_nothing_and_a_bridge_holds_one_spring():
    clean = through((20.25, 0.0, -1.0, 20.0))
    assert holding_at(clean, 20.25) == 0
    assert list(np.round(clean.x)) == [20] and len(clean.groups) == 1
    bridged = through((20.25, 0.0, -1.0, 20.0), bridge=5 * ROW)
    assert holding_at(bridged, 20.25) == 1
    assert len(bridged.x) == 1


def test_an_inclined_crack_is_one_band_at_its_mid_height_crossing():
    bands = through((20.0, 0.8, -1.0, 20.0))    # 39 degrees from the vertical
    assert len(bands.x) == 1 and abs(bands.x[0] - 20.0) <= 1.0
    assert holding_at(bands, bands.x[0]) == 0
    path = bands.paths[0]
    assert np.ptp(path[:, 0]) > 0.8 * 8 * ROW    # it follows the crack across the rows


def test_two_cracks_apart_are_two_bands_and_the_arms_of_a_v_are_one():
    two = through((14.25, 0.0, -1.0, 20.0), (20.25, 0.0, -1.0, 20.0))
    assert len(two.x) == 2 and len(two.groups) == 2
    # two arms from one point at the top interior row, 12 apart at the bottom one
    v = through((17.0, 0.75, -1.0, 20.0), (23.0, -0.75, -1.0, 20.0))
    assert len(v.x) == 2 and len(v.groups) == 1


def test_a_crack_through_part_of_the_thickness_is_a_band_only_past_the_half():
    # interior rows 1..10 at y = ROW .. 10 ROW; the lower 3 of them cut: 7 of 10 rows hold
    third = through((20.25, 0.0, -1.0, 3.5 * ROW))
    assert holding_at(third, 20.25) > 0.5 * holding_at(third, 10.25)
    assert len(third.x) == 0
    most = through((20.25, 0.0, -1.0, 7.5 * ROW))    # 7 of 10 cut
    assert len(most.x) == 1
    assert through((20.25, 0.0, -1.0, 7.5 * ROW), fraction=0.2).x.size == 0


def test_the_ends_of_the_ply_are_not_bands():
    bands = through((0.25, 0.0, -1.0, 20.0), (38.75, 0.0, -1.0, 20.0))
    assert len(bands.x) == 0


def test_the_audit_names_missed_bands_lone_cracks_and_double_counts():
    bands = through((10.25, 0.0, -1.0, 20.0), (20.25, 0.0, -1.0, 20.0),
                    (27.0, 0.75, -1.0, 20.0), (33.0, -0.75, -1.0, 20.0))
    assert len(bands.groups) == 3
    # counted: the first band, a crack where there is none, and each arm of the V
    counted = [(9.5, 11.0), (4.0, 5.0), (26.0, 28.0), (32.0, 34.0)]
    missed, alone, twice = through_bands.audit(bands.x, bands.groups, counted, 1.0)
    assert [round(float(bands.x[g[0]])) for g in missed] == [20]
    assert alone == [(4.0, 5.0)]
    assert len(twice) == 1 and len(twice[0]) == 2


def test_a_path_does_not_pass_through_the_other_interface():
    """A crack through the lower three of the ten rows is not a band, also beside a crack through
    the ply: the path from the top edge to a mid-height triangle went down the through-crack,
    along the bottom edge (one node, a free passage) and up the short crack, and so held as
    little from above as from below (found on disorder m10 seed 8: 64 bands against 47 by
    relief)."""
    half = (26.25, 0.0, -1.0, 3.5 * ROW)
    alone = through(half)
    beside = through((12.25, 0.0, -1.0, 20.0), half)
    assert len(alone.x) == 0
    assert holding_at(beside, 26.25) == holding_at(alone, 26.25) > 0
    assert list(np.round(beside.x)) == [12]
    # the least-holding path through the band crosses the ply from top to bottom near its x
    path = beside.paths[0]
    assert np.ptp(path[:, 1]) > 8 * ROW and np.ptp(path[:, 0]) < 3.0


def set_triangles(pairs):
    """The triangles as they were first found: each spring's two atoms' common neighbours
    (issue 30, item 4: the oracle of the vectorised triangles)."""
    pairs = np.unique(np.sort(pairs, axis=1), axis=0)
    neighbours = {}
    for a, b in pairs:
        neighbours.setdefault(a, set()).add(b)
        neighbours.setdefault(b, set()).add(a)
    found = [(a, b, c) for a, b in pairs for c in neighbours[a] & neighbours[b] if c > b]
    return np.array(found, dtype=int).reshape(-1, 3)


def pairwise_joined(paths, spacing):
    """joined as it was first written: every pair of paths looked at in turn."""
    row = 0.5 * spacing * np.sqrt(3.0) / 2.0
    group = list(range(len(paths)))

    def root(i):
        while group[i] != i:
            i = group[i]
        return i

    for i in range(len(paths)):
        for j in range(i + 1, len(paths)):
            a, b = paths[i], paths[j]
            if not len(a) or not len(b):
                continue
            if abs(np.median(a[:, 0]) - np.median(b[:, 0])) > (np.ptp(a[:, 0]) + np.ptp(b[:, 0])
                                                               + 2 * spacing):
                continue
            near_y = np.abs(a[:, None, 1] - b[None, :, 1]) < row
            near_x = np.abs(a[:, None, 0] - b[None, :, 0]) <= spacing
            if np.any(near_y & near_x):
                group[root(j)] = root(i)
    out = {}
    for i in range(len(paths)):
        out.setdefault(root(i), []).append(i)
    return list(out.values())


def test_the_dual_graph_s_parts_are_the_loops_they_replaced():
    """issue 30, item 4: the triangles (in their order), the costs of crossing springs and the
    groups of paths, vectorised, as the loops found them, on a ply with broken springs (some
    listed twice, the last one counting)."""
    rng = np.random.default_rng(5)
    positions, pairs, kind = lattice((12.25, 0.0, -1.0, 20.0), (27.0, 0.6, -1.0, 20.0))
    springs = np.concatenate([pairs, pairs[rng.choice(len(pairs), 30)][:, ::-1]])
    holds = rng.random(len(springs)) < 0.7
    faces = through_bands.triangles(springs)
    assert faces.tolist() == set_triangles(springs).tolist() and len(faces) > 700
    (shared, _, _), (single, _) = through_bands.dual_edges(faces)
    last = {tuple(p): h for p, h in zip(np.sort(springs, axis=1).tolist(), holds)}
    for sides in (shared, single):
        want = [1.0 if last[tuple(p)] else through_bands.BROKEN_COST for p in sides.tolist()]
        assert through_bands.spring_cost(springs, holds, sides).tolist() == want
    paths = [rng.normal(size=(int(rng.integers(0, 12)), 2)) * [3.0, 4.0] + [x, 0.0]
             for x in rng.uniform(0, 40, 60)]
    groups = through_bands.joined(paths, 1.0)
    assert groups == pairwise_joined(paths, 1.0) and 5 < len(groups) < 55
