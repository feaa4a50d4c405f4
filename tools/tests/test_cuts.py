"""pyrocrack cuts: the least number of intact springs holding the ply's interior together, on
hand-made lattices where it is known: a cut straight through, one bridge, no damage."""
import math

import numpy as np

from pyrocrack.analysis import cuts
from test_snapshot import ROW, scene


def lattice(nx, ny, broken_line=None, bridge_row=None):
    """A scene of nx x ny with the springs cut by x = broken_line broken (btype 2), except
    those of `bridge_row`'s band; positions indexed by ID, pairs and kinds."""
    ids, xy, bonds = scene(nx, ny)
    positions = np.full((max(xy) + 1, 2), np.nan)
    for i, p in xy.items():
        positions[i] = p
    pairs = np.array([(a, b) for _, a, b in bonds])
    kind = np.array([t for t, _, _ in bonds])
    if broken_line is not None:
        xa, xb = positions[pairs[:, 0], 0], positions[pairs[:, 1], 0]
        lower_row = np.minimum(positions[pairs[:, 0], 1], positions[pairs[:, 1], 1]) / ROW
        crossing = (kind == 1) & ((xa - broken_line) * (xb - broken_line) < 0)
        if bridge_row is not None:
            diagonal = positions[pairs[:, 0], 1] != positions[pairs[:, 1], 1]
            crossing &= ~(diagonal & (np.round(lower_row) == bridge_row))
        kind = np.where(crossing, 2, kind)
    return positions, pairs, kind


def test_undamaged_lattice_holds_everywhere():
    positions, pairs, kind = lattice(20, 8)
    profile, spacing = cuts.holding_profile(positions, pairs, kind, [6.0, 10.0], 2.0)
    assert math.isclose(spacing, 1.0)
    # the interior is rows 1..6: a vertical cut crosses one horizontal spring per row and one
    # diagonal per band between them
    assert list(profile) == [6 + 5, 6 + 5]


def test_a_crack_through_the_interior_holds_nothing_and_a_bridge_holds_one():
    positions, pairs, kind = lattice(20, 8, broken_line=9.75)
    profile, _ = cuts.holding_profile(positions, pairs, kind, [4.0, 9.75, 15.0], 2.0)
    assert list(profile) == [11, 0, 11]
    positions, pairs, kind = lattice(20, 8, broken_line=9.75, bridge_row=3)
    profile, _ = cuts.holding_profile(positions, pairs, kind, [9.75], 2.0)
    assert list(profile) == [1]


def test_bands_are_runs_of_weak_positions():
    xs = np.arange(10.0)
    profile = np.array([1, 1, 0.2, 0.1, 1, 1, 0.3, 1, np.nan, 0.0])
    assert cuts.crack_bands(xs, profile, 0.25) == [(2.0, 3.0), (9.0, 9.0)]
    assert cuts.crack_bands(xs, profile, 0.5) == [(2.0, 3.0), (6.0, 6.0), (9.0, 9.0)]


def test_command_counts_the_band_of_a_cut_lattice(tmp_path, capsys):
    from pyrocrack import cli
    from test_snapshot import write_dump
    positions, pairs, kind = lattice(30, 8, broken_line=14.75)
    ids = [i for i in range(len(positions)) if not np.isnan(positions[i, 0])]
    write_dump(tmp_path / "atoms", (5,), ["id", "x", "y"],
               lambda step: [(i, positions[i, 0], positions[i, 1]) for i in ids])
    write_dump(tmp_path / "bonds", (5,), ["batom1", "batom2", "btype"],
               lambda step: [(a, b, t) for (a, b), t in zip(pairs, kind)], "ENTRIES")
    assert cli.main(["cuts", str(tmp_path / "atoms"), str(tmp_path / "bonds"),
                     "--csv", str(tmp_path / "profile.csv")]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("step 5: 1 crack bands")
    assert out[1] == "band_start band_end"
    start, end = map(float, out[2].split())
    assert start <= 14.75 <= end
    assert (tmp_path / "profile.csv").read_text().splitlines()[0] == "x,holding_fraction"
    profile = np.loadtxt(tmp_path / "profile.csv", skiprows=1, delimiter=",")
    assert profile[:, 1].min() == 0.0 and profile[:, 1].max() == 1.0
    assert cli.main(["cuts", str(tmp_path / "atoms"), str(tmp_path / "bonds"),
                     "--fraction", "0"]) == 1
    # a pitch or half width of zero or below is an error, not 0 bands or a pitch of 1
    for option, value in (("--pitch", "-1"), ("--pitch", "0"), ("--half-width", "0")):
        assert cli.main(["cuts", str(tmp_path / "atoms"), str(tmp_path / "bonds"), option,
                         value]) == 1
        assert "must be above 0" in capsys.readouterr().err


def renumbered(kind):
    """Bond types 1-4 as another deck's 5-8."""
    return np.asarray(kind) + 4


def test_other_bond_types_are_given_as_options(tmp_path, capsys):
    """issue 20, item 16: cuts and snapshot knew only the flagship's bond types 1-4."""
    from pyrocrack import cli
    from pyrocrack.io.lattice import bond_types
    from test_snapshot import write_dump
    positions, pairs, kind = lattice(30, 8, broken_line=14.75)
    types = bond_types(["5:6"], ["7:8"])
    want, _ = cuts.holding_profile(positions, pairs, kind, [4.0, 14.75], 2.0)
    got, _ = cuts.holding_profile(positions, pairs, renumbered(kind), [4.0, 14.75], 2.0, types)
    assert list(got) == list(want) == [11, 0]
    ids = [i for i in range(len(positions)) if not np.isnan(positions[i, 0])]
    write_dump(tmp_path / "atoms", (5,), ["id", "x", "y"],
               lambda step: [(i, positions[i, 0], positions[i, 1]) for i in ids])
    write_dump(tmp_path / "bonds", (5,), ["batom1", "batom2", "btype"],
               lambda step: [(a, b, t) for (a, b), t in zip(pairs, renumbered(kind))], "ENTRIES")
    command = ["cuts", str(tmp_path / "atoms"), str(tmp_path / "bonds")]
    assert cli.main(command) == 1
    assert capsys.readouterr().err == (f"pyrocrack cuts: {tmp_path / 'bonds'}: no matrix "
                                       "springs (btype 1 2; other types: --matrix)\n")
    assert cli.main(command + ["--matrix", "5:6", "--interface", "7:8"]) == 0
    assert capsys.readouterr().out.startswith("step 5: 1 crack bands")
    for wrong, message in ((["--matrix", "5"], "--matrix takes TYPE:BROKEN_TYPE pairs"),
                           (["--matrix", "5:5"], "--matrix takes TYPE:BROKEN_TYPE pairs"),
                           (["--matrix", "5:6", "--interface", "6:8"],
                            "bond type 6 is given twice")):
        assert cli.main(command + wrong) == 1
        error = capsys.readouterr().err
        assert message in error and error.count("\n") == 1


def test_analysis_modules_import_no_plotting():
    """issue 20, item 16: cuts and quasistatic took their types from snapshot, a plotting
    module (item 20: every import's direction, test_layout.py)."""
    import subprocess
    import sys
    code = ("import sys; import pyrocrack.analysis.cuts, pyrocrack.analysis.quasistatic, "
            "pyrocrack.analysis.curves; "
            "print(sorted(m for m in sys.modules if m.startswith('matplotlib') "
            "or m.startswith('pyrocrack.plot')))")
    tools = str(__import__("pathlib").Path(__file__).resolve().parents[1])
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env={"PYTHONPATH": tools, "PYTHONDONTWRITEBYTECODE": "1"}, check=True)
    assert out.stdout.strip() == "[]"


def joined_flows(positions, pairs, kind, xs, half_width):
    """The holding profile as it was first found: one maximum flow per cut through the whole
    interior, the fibres beyond the band joined to a source and a sink by edges of more than
    all springs' capacity (the oracle of the band-only graphs cuts solves side by side)."""
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import maximum_flow
    from pyrocrack.analysis.ply import boundary_rows, intact_matrix, ply_atoms
    ply = ply_atoms(len(positions), pairs, kind)
    intact = intact_matrix(pairs, kind)
    spacing = np.linalg.norm(positions[intact[:, 1]] - positions[intact[:, 0]], axis=1).mean()
    rows, _, _ = boundary_rows(positions, pairs, kind, ply, spacing)
    interior = ply & ~rows
    springs = intact[interior[intact[:, 0]] & interior[intact[:, 1]]]
    nodes = np.flatnonzero(interior)
    index = np.full(len(positions), -1)
    index[nodes] = np.arange(len(nodes))
    a, b = index[springs[:, 0]], index[springs[:, 1]]
    x = positions[nodes, 0]
    source, sink, big = len(nodes), len(nodes) + 1, len(springs) + 1
    profile = []
    for x0 in xs:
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
    return np.asarray(profile, dtype=float)


def test_band_graphs_side_by_side_hold_as_the_whole_interior():
    """issue 30, item 4: each cut's flow on the graph of its band alone, many cuts in one
    maximum_flow call, equals one flow through the whole interior per cut."""
    rng = np.random.default_rng(4)
    positions, pairs, kind = lattice(40, 10)
    matrix = np.flatnonzero(kind == 1)
    for share in (0.0, 0.15, 0.4):
        damaged = kind.copy()
        damaged[rng.choice(matrix, int(share * len(matrix)), replace=False)] = 2
        xs = np.arange(-1.0, 41.0, 0.35)    # some without fibres on one side
        for half_width in (0.4, 1.5, 4.0):
            want = joined_flows(positions, pairs, damaged, xs, half_width)
            got, _ = cuts.holding_profile(positions, pairs, damaged, xs, half_width)
            np.testing.assert_array_equal(got, want)
            assert np.isnan(want).any() and np.nanmax(want) >= (15 if share == 0 else 1)
    # the batches: cuts solved a few at a time as all at once
    graphs = [(np.array([[0, 2], [2, 3], [3, 1], [0, 1]]), 4), (np.zeros((0, 2), int), 2),
              (np.array([[0, 2], [2, 1], [0, 2], [3, 1]]), 4)]
    assert cuts.side_by_side(graphs).tolist() == [2, 0, 1]
