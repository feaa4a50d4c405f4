"""The crack/cluster reference on hand-made patterns whose answers are known."""
import math

import pytest

from pyrocrack import InputError
from oracles import crack_reference as ref

MATRIX, BROKEN, IFACE, IFACE_BROKEN = 1, 2, 3, 4
ROW = math.sqrt(3.0) / 2.0


def lattice(nx, ny, broken=(), beams=False):
    """Triangular lattice, odd rows shifted right; (column, row) -> ID, plus a beam row above
    bonded by interface springs. broken: (column, row) pairs of matrix springs to break."""
    ids, atoms = {}, {}
    for r in range(ny + (1 if beams else 0)):
        for c in range(nx):
            ids[(c, r)] = len(ids) + 1
            atoms[ids[(c, r)]] = (1 if r < ny else 2, c + 0.5 * (r % 2), r * ROW)
    broken = {frozenset((ids[a], ids[b])) for a, b in broken}
    bonds = []
    for (c, r), a in ids.items():
        for nb in [(c + 1, r), (c, r + 1), (c - 1 if r % 2 == 0 else c + 1, r + 1)]:
            if nb not in ids or r == ny:    # beam atoms are not bonded to each other
                continue
            b = ids[nb]
            t = IFACE if nb[1] == ny else MATRIX
            if frozenset((a, b)) in broken:
                t += 1
            bonds.append((t, a, b))
    ply = {a for a, (k, _, _) in atoms.items() if k == 1}
    sides = {"top": {ids[(c, ny - 1)] for c in range(nx)}, "bottom": {ids[(c, 0)] for c in range(nx)},
             "left": {ids[(0, r)] for r in range(ny)}, "right": {ids[(nx - 1, r)] for r in range(ny)}}
    return ids, atoms, bonds, ply, sides


def analyse(atoms, bonds, ply, sides, l0=1.0, **kwargs):
    return ref.analyse(atoms, bonds, ply=ply, sides=sides, matrix={MATRIX}, interface={IFACE},
                       broken_of={MATRIX: BROKEN, IFACE: IFACE_BROKEN},
                       rest_length={MATRIX: l0, IFACE: l0}, **kwargs)


def vertical(ids, nx, ny, c):
    """Springs cut by x = c + 0.75: a straight crack through every row."""
    cut = []
    for r in range(ny):
        cut.append(((c, r), (c + 1, r)))
        if r + 1 < ny:
            cut.append(((c + 1, r), (c, r + 1)) if r % 2 == 0 else ((c, r), (c + 1, r + 1)))
    return cut


def test_undamaged_stress_free_lattice_has_no_porosity():
    ids, atoms, bonds, ply, sides = lattice(8, 5)
    v = analyse(atoms, bonds, ply, sides)["vector"]
    assert v["nbonds"] == 7 * 5 + 15 * 4
    assert v["ncracks"] == 0
    assert v["area"] == pytest.approx(7 * 4 * ROW)
    assert v["area0"] == pytest.approx(v["area"])
    assert v["porosity"] == pytest.approx(0.0, abs=1e-12)


def test_straight_crack_spans_and_is_open():
    nx, ny = 8, 5
    ids = lattice(nx, ny)[0]
    _, atoms, bonds, ply, sides = lattice(nx, ny, vertical(ids, nx, ny, 3))
    out = analyse(atoms, bonds, ply, sides)
    v = out["vector"]
    assert (v["nbroken"], v["ncracks"], v["nseg_cluster"], v["nopen"], v["largest"]) == (9, 1, 1, 1, 9)
    maxtag = max(atoms)
    smallest = min((min(a, b) - 1) * maxtag + max(a, b) for a, b, *_ in out["local"])
    assert {row[2] for row in out["local"]} == {smallest}
    assert all(row[3] == 1.0 and row[4] == 1.0 for row in out["local"])
    assert v["seg_density_cluster"] == pytest.approx(4 * ROW / 7)
    # undeformed broken springs open no area; the balance puts nothing anywhere
    assert v["area_closed"] == 0.0 and v["area_open"] == pytest.approx(0.0, abs=1e-12)


def test_parallel_cracks_one_spacing_apart_stay_two():
    nx, ny = 10, 5
    ids = lattice(nx, ny)[0]
    _, atoms, bonds, ply, sides = lattice(nx, ny, vertical(ids, nx, ny, 3) + vertical(ids, nx, ny, 4))
    v = analyse(atoms, bonds, ply, sides)["vector"]
    assert (v["ncracks"], v["nseg_cluster"]) == (2, 2)
    assert v["spacing_cluster"] == pytest.approx(1.0 / (4 * ROW))


def test_a_shared_node_is_not_a_shared_triangle():
    ids = lattice(6, 5)[0]
    opposite = [((2, 2), (1, 2)), ((2, 2), (3, 2))]
    adjacent = [((2, 2), (1, 2)), ((2, 2), (1, 3))]
    for pattern, ncracks in ((opposite, 2), (adjacent, 1)):
        _, atoms, bonds, ply, sides = lattice(6, 5, pattern)
        out = analyse(atoms, bonds, ply, sides)
        assert out["vector"]["ncracks"] == ncracks
        assert out["vector"]["nopen"] == 0
        centre = ids[(2, 2)]
        assert out["peratom"][centre] == min(row[2] for row in out["local"])


def test_closed_crack_area_and_balance():
    ids, atoms, bonds, ply, sides = lattice(6, 5, [((2, 2), (3, 2))])
    atoms = dict(atoms)
    moved = ids[(3, 2)]
    kind, x, y = atoms[moved]
    atoms[moved] = (kind, x + 0.5, y)    # 1.5 long, rest length 1
    v = analyse(atoms, bonds, ply, sides)["vector"]
    assert v["area_closed"] == pytest.approx((1.5 ** 2 - 1.0) / (2 * math.sqrt(3)))
    assert v["area_open"] == pytest.approx(v["area"] - v["area0"] - v["area_closed"])
    assert v["porosity_closed"] == pytest.approx(v["area_closed"] / v["area"])
    # with only the left side outside, cracks elsewhere stay closed
    v2 = analyse(atoms, bonds, ply, sides, outside={"left"})["vector"]
    assert v2["nopen"] == 0


def test_delamination_counts_and_length():
    ids, atoms, bonds, ply, sides = lattice(6, 4, beams=True)
    bonds = [(IFACE_BROKEN, a, b) if t == IFACE and atoms[a][1] < 2.2 else (t, a, b)
             for t, a, b in bonds]
    v = analyse(atoms, bonds, ply, sides)["vector"]
    broken = sum(1 for t, _, _ in bonds if t == IFACE_BROKEN)
    assert v["delam_top"] == broken > 0 and v["delam_bottom"] == 0
    # broken interface springs with no segmentation crack beside them are no delamination
    # (the delaminations beside cracks: unittest/mpi/test_segmentation_patterns.py)
    assert v["delam_top_length"] == 0.0 and v["ndelam"] == 0 and v["delaminated"] == 0.0
    assert v["ncracks"] == 0


def test_one_data_file_reader_for_atoms_bonds_and_coefficients(tmp_path):
    """issue 20, item 12: crack_reference.read_data and quasistatic.parse_bond_coeffs read a
    data file through one reader (pyrocrack.io.datafile), section keywords with comments
    included."""
    from pyrocrack.analysis import quasistatic
    from pyrocrack.io import datafile
    path = tmp_path / "two.data"
    path.write_text("\n".join([
        "LAMMPS data file via write_data", "", "2 atoms", "1 bonds", "1 atom types",
        "2 bond types", "", "-1.5 2.5 xlo xhi", "-1 1 ylo yhi", "-0.5 0.5 zlo zhi", "",
        "Masses", "", "1 1", "", "Bond Coeffs # spring/weibull", "",
        "1 spring 100 0.2 4 1 0.8134 broken 2", "2 contact 100 0.8134", "",
        "Atoms # bond", "", "1 1 1 0 0 0 0 0 0", "2 1 1 1.1 0 0 0 0 0", "", "Bonds", "",
        "1 1 1 2", ""]))
    atoms, bonds, bounds = ref.read_data(path)
    assert atoms == {1: (1, 0.0, 0.0), 2: (1, 1.1, 0.0)} and bonds == [(1, 1, 2)]
    assert bounds == (-1.5, 2.5)
    laws = quasistatic.parse_bond_coeffs(path)
    assert sorted(laws) == [1, 2] and laws[1].broken == 2
    data = datafile.DataFile(path)
    assert [n for n, _ in data.section("Bond Coeffs")] == [18, 19]    # line numbers for errors
    with pytest.raises(InputError, match="no Angles section"):
        data.section("Angles")
