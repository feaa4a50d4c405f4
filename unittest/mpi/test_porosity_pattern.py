"""The porosity of compute crack/cluster against the geometry of hand-made cracks with known
openings (issue 18): a 30 x 10 ply built at the stress-free length l0 of the matrix strain (so
A = A0 before any crack), one crack cut, the ply on one side of it moved rigidly by delta. The
areas are computed here from the geometry alone: the rectangle of the boundary rows grows by the
opening times the height it opens over, and each broken spring opens (r^2 - l0^2) / (2 sqrt 3)
(the paper's equation), which is, to first order in delta, the opening times the crack's length:
the crack areas add up to the opened area, and what the broken springs do not take up is the
stretch of the intact ones (the balance's open part), up to the third of a row beyond the
rectangle through the boundary rows' centres that the boundary rows' springs carry."""
import math
import pathlib
import random

import harness
from crack_lattice import BROKEN, MATRIX, Lattice

NX, NY = 30, 10
R0, RCORE, EPS = 1.0, 0.3, 0.05
L0 = RCORE + (R0 - RCORE) * (1.0 - EPS)
ROW = math.sqrt(3.0) / 2.0 * L0
WIDTH, THICKNESS = (NX - 1) * L0, (NY - 1) * ROW
DELTA = 0.1 * L0
SQRT3 = math.sqrt(3.0)

DECK = """
units lj
dimension 2
boundary f f p
atom_style bond
processors {grid}
read_data lattice.data
bond_style spring/weibull seed 7
bond_coeff 1 spring 100 1e9 4 {r0} {rcore} broken 4 eps {eps}
bond_coeff 2 spring 100 1e9 4 {r0} {rcore} broken 5 eps {eps}
bond_coeff 3 spring 100 1e9 4 {r0} {rcore} broken 6 eps {eps}
bond_coeff 4*6 contact 100 0.6
comm_modify cutoff 3.0
{groups}
compute cc ply crack/cluster interface 2 3 top gtop bottom gbottom left gleft right gright
compute area all reduce sum c_cc[6] inputs local
thermo_style custom step c_cc[4] c_cc[5] c_cc[6] c_cc[9] c_cc[10] c_cc[11] c_cc[12] &
  c_cc[13] c_cc[14] c_cc[15] c_area
thermo_modify format float %.17g norm no
run 0 post no
"""
COLUMNS = ["ncracks", "nopen", "nseg_cluster", "area", "area0", "area_closed", "area_open", "porosity",
           "porosity_closed", "porosity_open", "crack_area"]


def run(name, lat, nprocs=1, grid="* * 1"):
    workdir = pathlib.Path(name)
    workdir.mkdir(exist_ok=True)
    lat.write_data(workdir / "lattice.data", random.Random(name))
    deck = DECK.format(grid=grid, r0=R0, rcore=RCORE, eps=EPS, groups=lat.group_commands())
    lines = harness.run_lmp(deck, nprocs, workdir).splitlines()
    header = next(n for n, line in enumerate(lines) if line.split()[:1] == ["Step"])
    return dict(zip(COLUMNS, map(float, lines[header + 1].split()[1:])))


def is_horizontal(lat, key):
    a, b = key
    return abs(lat.pos[a][1] - lat.pos[b][1]) < 1e-9


def move(lat, where, dx, dy):
    for p in lat.pos.values():
        if where(p):
            p[0] += dx
            p[1] += dy


def spring_area(lat, key):
    """The paper's crack area of one spring from the moved positions."""
    a, b = key
    r2 = (lat.pos[a][0] - lat.pos[b][0]) ** 2 + (lat.pos[a][1] - lat.pos[b][1]) ** 2
    return (r2 - L0 * L0) / (2.0 * SQRT3)


def broken(lat):
    return [k for k, t in lat.bond_type.items() if t == BROKEN[MATRIX]]


def near(a, b, tol=1e-10):
    return abs(a - b) <= tol * max(1.0, abs(a), abs(b))


def test_the_undamaged_ply_at_its_stress_free_length_has_no_porosity():
    got = run("undamaged", Lattice(NX, NY, spacing=L0))
    assert near(got["area"], WIDTH * THICKNESS) and near(got["area0"], got["area"])
    assert abs(got["porosity"]) < 1e-12 and got["ncracks"] == 0


def test_a_through_crack_opened_by_delta_is_open_porosity_of_delta_times_t():
    lat = Lattice(NX, NY, spacing=L0)
    x0 = 14.75 * L0
    lat.break_line(x0)
    cut = broken(lat)
    assert sum(is_horizontal(lat, k) for k in cut) == NY and len(cut) == 2 * NY - 1
    move(lat, lambda p: p[0] > x0, DELTA, 0.0)
    got = run("through", lat)
    area = (WIDTH + DELTA) * THICKNESS
    assert got["nseg_cluster"] == 1 and got["nopen"] == 1 and got["ncracks"] == 1
    assert near(got["area"], area) and near(got["area"] - got["area0"], DELTA * THICKNESS)
    assert got["area_closed"] == 0.0
    assert near(got["porosity_open"], DELTA * THICKNESS / area)
    # the crack's springs: NY horizontal ones of (2 l0 delta + delta^2) and NY - 1 diagonal ones
    # of (l0 delta + delta^2), over 2 sqrt 3: delta (t + 2 h / 3) to first order (h the row
    # height): the boundary rows' springs carry area a third of a row beyond the rectangle
    # through the boundary rows' centres, on each side
    assert near(got["crack_area"], sum(spring_area(lat, k) for k in cut))
    assert near(got["crack_area"], DELTA * (THICKNESS + 2 * ROW / 3)
                + (2 * NY - 1) * DELTA ** 2 / (2 * SQRT3))


def test_a_closed_crack_across_the_interior_rows_is_closed_porosity():
    """The same cut with the boundary rows' two horizontal springs intact: no side touched, a
    closed crack; the rectangle still opens delta t, the broken springs all of it but the two
    intact springs' share (2 h delta / 3 to first order, h the row height), which the balance
    calls open."""
    lat = Lattice(NX, NY, spacing=L0)
    x0 = 14.75 * L0
    lat.break_line(x0)
    for key in broken(lat):
        if is_horizontal(lat, key) and lat.row[key[0]] in (0, NY - 1):
            lat.bond_type[key] = MATRIX
    cut = broken(lat)
    move(lat, lambda p: p[0] > x0, DELTA, 0.0)
    got = run("closed_vertical", lat)
    area = (WIDTH + DELTA) * THICKNESS
    assert got["nseg_cluster"] == 0 and got["nopen"] == 0 and got["ncracks"] == 1
    closed = (NY - 2) * (2 * L0 * DELTA + DELTA ** 2) / (2 * SQRT3) \
        + (NY - 1) * (L0 * DELTA + DELTA ** 2) / (2 * SQRT3)
    assert near(got["area_closed"], closed) and near(got["area_closed"], got["crack_area"])
    assert near(got["area"] - got["area0"], DELTA * THICKNESS)
    assert near(got["area_open"], DELTA * THICKNESS - closed)
    first_order = 2 * ROW * DELTA / 3
    assert abs(got["area_open"] - first_order) < (2 * NY) * DELTA ** 2
    assert near(got["porosity_closed"], closed / area)


def test_a_closed_horizontal_crack_opened_by_delta_has_the_area_delta_times_its_length():
    """A crack along the rows, between rows 4 and 5 for 8 < x/l0 < 20, its upper side lifted by
    delta: each cut diagonal opens (sqrt 3 l0 delta + delta^2) / (2 sqrt 3), two per spacing, so
    the crack's area is delta times its length (cut diagonals times l0 / 2) plus a delta^2
    term. At 2 ranks, split across the crack, the same."""
    y0 = 4.5 * ROW
    for nprocs, grid in ((1, "1 1 1"), (2, "2 1 1")):
        lat = Lattice(NX, NY, spacing=L0)
        lat.break_row(y0, 8.0 * L0, 20.0 * L0)
        cut = broken(lat)
        move(lat, lambda p: p[1] > y0, 0.0, DELTA)
        got = run(f"closed_horizontal_{nprocs}", lat, nprocs, grid)
        length = len(cut) * L0 / 2.0
        assert got["ncracks"] == 1 and got["nopen"] == 0
        assert near(got["area_closed"], DELTA * length + len(cut) * DELTA ** 2 / (2 * SQRT3))
        assert near(got["area"] - got["area0"], WIDTH * DELTA)
        assert near(got["porosity_closed"], got["area_closed"] / (WIDTH * (THICKNESS + DELTA)))
