"""Segmentation by relief (compute ply/load) on hand-made crack patterns, each
with a count that can be argued: a ply of 96 x 12 fibres on rigid bars (the flagship's
constraints: bottom bar fixed, the others rigid in y only, every bar held in x), the matrix
shrunk by eps, the springs unbreakable, the lattice relaxed by minimize. The profile and the
count against the Python reference (tools/tests/oracles/crack_reference.py, tools/pyrocrack/analysis/ply_load.py) from the
relaxed positions, and the same bits at 1, 2 and 4 ranks from the relaxed state's data file."""
import math
import pathlib
import random

import harness
from crack_lattice import BROKEN, INTERFACE, MATRIX, SIDE_INTERFACE, Lattice
from oracles import crack_reference as ref
from pyrocrack.analysis import ply_load
from pyrocrack.analysis.quasistatic import Contact, Spring

# the thermo row: compute crack/cluster's vector, then compute ply/load's (the reference's names)
VECTOR = ref.CRACKS + ref.LOAD

NX, NY = 120, 20
EPS = 0.02
R0, RCORE = 1.0, 0.8134    # the flagship's lattice spacing and fibre diameter (v_f = 0.6)
ROW = math.sqrt(3.0) / 2.0
THICKNESS = (NY - 1) * ROW
XC = 60.25                 # a quarter spacing past a fibre of the even rows: no fibre on it

RELAX = """
units lj
dimension 2
boundary f f p
atom_style bond
processors {grid}
read_data {data}
bond_style spring/weibull seed 7
bond_coeff 1 spring 100 1e9 4 {r0} {rcore} broken 4 eps {eps}
bond_coeff 2 spring 100 1e9 4 {r0} {rcore} broken 5 eps {eps}
bond_coeff 3 spring 100 1e9 4 {r0} {rcore} broken 6 eps {eps}
bond_coeff 4*6 contact 100 {rcore}
comm_modify cutoff 3.0
{groups}
{relax}
compute cc ply crack/cluster interface 2 3 top gtop bottom gbottom left gleft right gright
compute pl ply ply/load interface 2 3 top gtop bottom gbottom left gleft right gright {load}
compute vertical ply ply/load interface 2 3 top gtop bottom gbottom left gleft right gright &
  incline 0 {load}
thermo_style custom step c_cc[*] c_pl[*] c_cc[6] c_vertical[2]
thermo_modify format float %.17g
fix profile all ave/time 1 1 1 c_pl[1] c_pl[2] c_pl[3] c_pl[4] c_pl[5] c_pl[6] mode vector &
  file profile.txt format " %.17g"
fix profile_vertical all ave/time 1 1 1 c_vertical[1] c_vertical[2] c_vertical[3] c_vertical[4] &
  c_vertical[5] c_vertical[6] mode vector file profile_vertical.txt format " %.17g"
dump da all custom 1 atoms.dump id type x y
dump_modify da format float %.17g
compute bonds all property/local batom1 batom2 btype
dump db all local 1 bonds.dump c_bonds[1] c_bonds[2] c_bonds[3]
dump_modify db colname 1 batom1 colname 2 batom2 colname 3 btype
run 0
write_data relaxed.data nocoeff
"""

MINIMIZE = """
fix hold_x beam setforce 0.0 NULL 0.0
fix hold_bottom bottom_beam setforce NULL 0.0 NULL
fix top_bar top_beam aveforce NULL 0.0 NULL
fix left_bar left_beam aveforce NULL 0.0 NULL
fix right_bar right_beam aveforce NULL 0.0 NULL
min_style cg
minimize 0.0 1e-12 50000 500000
"""


def bar_groups(lat):
    """The ply's side groups and the four bars (beam atoms by row and column)."""
    bars = {"bottom_beam": [], "top_beam": [], "left_beam": [], "right_beam": []}
    for (c, r), atom in lat.ids.items():
        if lat.kind[atom] != 2:
            continue
        name = ("bottom_beam" if r < 0 else "top_beam" if r >= NY else
                "left_beam" if c < 0 else "right_beam")
        bars[name].append(atom)
    lines = [lat.group_commands(), "group beam type 2"]
    for name, ids in bars.items():
        for start in range(0, len(ids), 50):
            lines.append(f"group {name} id " + " ".join(map(str, ids[start:start + 50])))
    return "\n".join(lines)


def break_interface_rows(lat):
    """Every matrix spring with a fibre of the top or bottom row."""
    rows = lat.sides["top"] | lat.sides["bottom"]
    for key, t in lat.bond_type.items():
        if t == MATRIX and (key[0] in rows or key[1] in rows):
            lat.bond_type[key] = BROKEN[MATRIX]


def restore(lat, row, x):
    """Make the horizontal spring of `row` across x intact again (a bridge)."""
    c = math.floor(x - 0.5 * (row % 2))
    a, b = lat.ids[(c, row)], lat.ids[(c + 1, row)]
    lat.bond_type[(min(a, b), max(a, b))] = MATRIX


def patterns():
    """name -> (lattice, count by relief and why)."""
    out = {}
    lat = Lattice(NX, NY)
    out["undamaged"] = (lat, 0)
    lat = Lattice(NX, NY)
    lat.break_line(XC)
    out["through"] = (lat, 1)
    lat = Lattice(NX, NY)
    lat.break_line(XC)
    restore(lat, NY // 2, XC)
    out["bridged by one spring"] = (lat, 1)
    lat = Lattice(NX, NY)
    lat.break_line(XC)
    restore(lat, NY // 3, XC)
    restore(lat, 2 * NY // 3, XC)
    out["bridged by two springs"] = (lat, 1)
    lat = Lattice(NX, NY)
    fork = 0.6 * THICKNESS    # the trunk from the bottom interface to 60 % of the thickness
    lat.break_line(XC, ymax=fork + 0.5 * ROW)
    lat.break_line(XC - 0.6 * fork, slope=0.6, ymin=fork - 0.5 * ROW)
    lat.break_line(XC + 0.6 * fork, slope=-0.6, ymin=fork - 0.5 * ROW)
    out["branching near the top interface"] = (lat, 1)
    lat = Lattice(NX, NY)
    lat.break_line(XC - 0.25 * THICKNESS)
    lat.break_line(XC + 0.25 * THICKNESS)
    out["two through-cracks half a thickness apart"] = (lat, 2)
    # inclined cracks, counted (by the default, cuts up to 60 degrees; by vertical cuts alone,
    # incline 0): along inclined cuts each is one crack however many cut families see it
    # (same_crack). A single one, or a V, is smeared over the vertical cuts' bins, where the
    # other rows have relaxed: no vertical cut sees it.
    incline = math.tan(math.radians(40.0))
    lat = Lattice(NX, NY)
    lat.break_line(XC - 0.5 * incline * THICKNESS, slope=incline)
    out["a through-crack 40 degrees from the vertical"] = (lat, (1, 0))
    lat = Lattice(NX, NY)
    lat.break_line(XC - 0.5 * incline * THICKNESS - 0.25 * THICKNESS, slope=incline)
    lat.break_line(XC - 0.5 * incline * THICKNESS + 0.25 * THICKNESS, slope=incline)
    # they overlap along x inside the ply (each spans 0.84 t): one opening to the vertical cuts,
    # which are taken first, and so one crack; the sliver between them carries nothing
    out["two parallel inclined cracks half a thickness apart"] = (lat, 1)
    lat = Lattice(NX, NY)
    lat.break_line(XC, slope=0.5)
    lat.break_line(XC, slope=-0.5)
    out["a V of two inclined cracks from the bottom interface"] = (lat, (1, 0))
    lat = Lattice(NX, NY)
    lat.break_line(XC - 0.25 * THICKNESS, slope=0.5)
    lat.break_line(XC + 0.25 * THICKNESS, slope=-0.5)
    out["an X of two inclined cracks crossing at mid-thickness"] = (lat, 1)
    lat = Lattice(NX, NY)
    lat.break_line(XC, ymax=0.5 * THICKNESS)
    out["a crack through half the thickness"] = (lat, 0)
    lat = Lattice(NX, NY)
    lat.break_random(0.15, random.Random(11))
    out["diffuse damage, 15 % of the springs"] = (lat, 0)
    lat = Lattice(NX, NY)
    break_interface_rows(lat)
    out["damage along the interface rows"] = (lat, 0)
    return out


def run(workdir, lat, nprocs=1, grid="* * 1", data=None, stretch=0.0):
    """The compute's vector and profiles for the pattern, relaxed under the matrix shrinkage EPS,
    or (stretch > 0) with no shrinkage and every atom's x scaled by 1 + stretch before the
    relaxation, the bars holding them there: the mechanical load (compute keyword stretch)."""
    workdir = pathlib.Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    if data is None:
        lat.write_data(workdir / "lattice.data", random.Random(1))
        data, relax = "lattice.data", MINIMIZE
    else:
        relax = ""
    if stretch:
        relax = (f"variable held equal {stretch!r}\nvariable affine atom v_held*x\n"
                 "displace_atoms all move v_affine 0.0 0.0 units box\n" + relax)
    deck = RELAX.format(grid=grid, data=data, r0=R0, rcore=RCORE, eps=0.0 if stretch else EPS,
                        groups=bar_groups(lat), relax=relax,
                        load="stretch v_held" if stretch else "")
    values = last_thermo(harness.run_lmp(deck, nprocs, workdir))
    return values, read_profile(workdir / "profile.txt"), read_profile(workdir /
                                                                        "profile_vertical.txt")


def read_profile(path):
    """Rows of the last block of the compute's profile (fix ave/time mode vector)."""
    return list(ply_load.read_profile(path).values())[-1].tolist()


def reference(workdir, lat, incline=60.0, stretch=0.0):
    """The reference's analysis of the relaxed positions (atom dump) and bond types."""
    workdir = pathlib.Path(workdir)
    _, _, data = ref.dump.snapshot_at(workdir / "atoms.dump")
    atoms = {int(i): (int(t), x, y) for i, t, x, y in data}
    _, _, data = ref.dump.snapshot_at(workdir / "bonds.dump")
    bonds = [(int(t), int(a), int(b)) for a, b, t in data]
    laws = {t: Spring(100.0, 1e9, 4.0, R0, RCORE, BROKEN[t]) for t in BROKEN}
    laws.update({b: Contact(100.0, RCORE) for b in BROKEN.values()})
    eps = 0.0 if stretch else EPS
    rest = {t: RCORE + (R0 - RCORE) * (1.0 - eps) for t in BROKEN}
    return ref.analyse(atoms, bonds, ply=lat.ply, sides=lat.sides, matrix={MATRIX},
                       interface={INTERFACE, SIDE_INTERFACE}, broken_of=BROKEN, rest_length=rest,
                       laws=laws, eps=eps, box=lat.box()[0], incline=incline, stretch=stretch)


def close(a, b, tol=1e-9):
    return (math.isnan(a) and math.isnan(b)) or abs(a - b) <= tol * max(1.0, abs(a), abs(b))


def test_hand_made_patterns_have_their_counts(check):
    nseg, load = VECTOR.index("nseg_relief"), VECTOR.index("load")
    for name, (lat, want) in patterns().items():
        want_inclined, want_vertical = want if isinstance(want, tuple) else (want, want)
        folder = name.replace(" ", "_").replace(",", "").replace("%", "pc")
        values, profile, vertical = run(folder, lat)
        check(values[nseg] == want_inclined, f"{name}: {values[nseg]:g} segmentation cracks by "
              f"relief (want {want_inclined}); cluster rule (span inside) {values[-2]:g}, load "
              f"{values[load]:.4f}")
        check(values[-1] == want_vertical, f"{name}: {values[-1]:g} along vertical cuts alone "
              f"(incline 0; want {want_vertical})")
        for what, got, incline in (("", profile, 60.0), (" (incline 0)", vertical, 0.0)):
            expected = reference(folder, lat, incline)
            v = expected["vector"]
            count = values[nseg] if incline else values[-1]
            check(close(values[load], v["load"], 1e-7) and count == v["nseg_relief"],
                  f"{name}{what}: load {values[load]:.9f} and count equal the reference "
                  f"({v['load']:.9f}, {v['nseg_relief']})")
            same = all(all(close(a, b, 1e-6) for a, b in zip(g, w))
                       for g, w in zip(got, expected["array"]))
            check(same and len(got) == len(expected["array"]),
                  f"{name}{what}: the profile ({len(got)} bins) equals the reference")
        if name == "undamaged":
            # the side bars hold the height of the ply's end columns (their atoms keep the
            # lattice's row distance), and through the rigid top bar the whole ply stays a little
            # taller than free: its diagonals carry some x-force, n is 3-6 % above 1 here (96 of
            # them per end column at the flagship's 800 x 20); without side bars it is exactly 1
            # (test_undamaged_ply_carries_the_undamaged_load)
            inside = [row for row in profile if THICKNESS < row[0] < NX - 1 - THICKNESS]
            check(all(1.0 <= row[1] < 1.07 and abs(row[3]) < 0.02 for row in inside),
                  "undamaged: the ply away from its ends is held (|e| < 0.02) and carries the "
                  "undamaged load plus what the side bars' height adds (1 <= n < 1.07)")
        if name == "through":
            bottom = min(row[1] for row in profile if not math.isnan(row[1]))
            check(bottom < 0.05, f"through: the load falls to {bottom:.3g} of the undamaged at "
                  "the crack")
    assert not check.failures, "\n".join(check.failures)


def periodic_ply(folder):
    """A periodic ply (no side bars) written to folder/lattice.data, the folder, and its groups:
    the side rows' and the top and bottom bars'."""
    lat = Lattice(NX, NY, periodic=True)
    workdir = pathlib.Path(folder)
    workdir.mkdir(exist_ok=True)
    lat.write_data(workdir / "lattice.data", random.Random(1))
    groups = "\n".join([lat.group_commands(), "group beam type 2"] +
                       [f"group bottom_beam id {' '.join(str(lat.ids[(c, -1)]) for c in range(NX))}",
                        f"group top_beam id {' '.join(str(lat.ids[(c, NY)]) for c in range(NX))}"])
    return lat, workdir, groups


def last_thermo(log):
    """The values of the last thermo row of a log's text (its Step column left out)."""
    lines = log.splitlines()
    header = max(n for n, line in enumerate(lines) if line.split()[:1] == ["Step"])
    return [float(v) for v in lines[header + 1].split()[1:]]


def test_undamaged_ply_carries_the_undamaged_load(check):
    """Periodic in x, no side bars: the ply shrinks freely in y, its diagonals rest, and each
    horizontal spring carries k (r0 - l0): n = 1 and e = 0 in every bin."""
    lat, workdir, groups = periodic_ply("undamaged_periodic")
    deck = RELAX.format(grid="* * 1", data="lattice.data", r0=R0, rcore=RCORE, eps=EPS,
                        groups=groups, relax=MINIMIZE.replace("fix left_bar", "#").replace(
                            "fix right_bar", "#"), load="")
    deck = deck.replace("boundary f f p", "boundary p f p").replace(
        "left gleft right gright", "")
    harness.run_lmp(deck, 1, workdir)
    profile = read_profile(workdir / "profile.txt")
    worst = max(abs(row[1] - 1.0) for row in profile)
    check(worst < 1e-6 and all(abs(row[3]) < 1e-6 for row in profile) and len(profile) == NX,
          f"periodic, undamaged: n = 1 in every bin (worst {worst:.2g}) and e = 0")
    assert not check.failures, "\n".join(check.failures)


# the x-strain the shrinkage EPS imposes on the held ply: the same load as a stretch of the bars
STRETCH = (1.0 - RCORE / R0) * EPS


def test_patterns_under_tension_have_the_counts_of_the_shrinkage(check):
    """The bars stretched by STRETCH with no shrinkage load the ply as the shrinkage EPS does (in
    linear elasticity the two differ by the free shrinkage, a stress-free field; only the side
    bars, which the shrinkage would shorten in y, see a difference): the same counts, and the
    compute equals the reference with its stretch."""
    nseg, load = VECTOR.index("nseg_relief"), VECTOR.index("load")
    stress = VECTOR.index("stress")
    chosen = ["undamaged", "through", "bridged by one spring",
              "two through-cracks half a thickness apart", "a crack through half the thickness",
              "diffuse damage, 15 % of the springs", "damage along the interface rows"]
    everything = patterns()
    for name in chosen:
        lat, want = everything[name]
        folder = "tension_" + name.replace(" ", "_").replace(",", "").replace("%", "pc")
        values, profile, _ = run(folder, lat, stretch=STRETCH)
        check(values[nseg] == want, f"tension, {name}: {values[nseg]:g} segmentation cracks by "
              f"relief (want {want}, as under shrinkage); load {values[load]:.4f}")
        v = reference(folder, lat, stretch=STRETCH)["vector"]
        check(close(values[load], v["load"], 1e-7) and values[nseg] == v["nseg_relief"] and
              close(values[stress], v["stress"], 1e-7),
              f"tension, {name}: load {values[load]:.9f}, stress {values[stress]:.9g} and count "
              f"equal the reference ({v['load']:.9f}, {v['stress']:.9g}, {v['nseg_relief']})")
    assert not check.failures, "\n".join(check.failures)


def test_stretched_periodic_ply_carries_E_times_its_strain(check):
    """Periodic in x, no side bars, no shrinkage, the box and every atom stretched by STRETCH
    along x: uniaxial stress. Each horizontal spring carries k r0 STRETCH and the diagonals rest
    (nu = 1/3): n = 1, e = 0, and the mean axial stress (compute ply/load's element 12) is E STRETCH with E =
    2k/sqrt(3) (docs/elastic.md)."""
    lat, workdir, groups = periodic_ply("stretched_periodic")
    relax = (f"variable held equal {STRETCH!r}\n"
             f"change_box all x scale {1.0 + STRETCH!r} remap units box\n" +
             MINIMIZE.replace("fix left_bar", "#").replace("fix right_bar", "#"))
    deck = RELAX.format(grid="* * 1", data="lattice.data", r0=R0, rcore=RCORE, eps=0.0,
                        groups=groups, relax=relax, load="stretch v_held")
    deck = deck.replace("boundary f f p", "boundary p f p").replace(
        "left gleft right gright", "")
    values = last_thermo(harness.run_lmp(deck, 1, workdir))
    profile = read_profile(workdir / "profile.txt")
    worst = max(abs(row[1] - 1.0) for row in profile)
    check(worst < 1e-6 and all(abs(row[3]) < 1e-6 for row in profile) and len(profile) == NX,
          f"periodic, stretched: n = 1 in every bin (worst {worst:.2g}) and e = 0")
    # the rows' load over their current height (the ply contracted by about nu STRETCH): NY
    # horizontal springs of k r0 STRETCH per bin, over NY times the measured row spacing
    got = values[VECTOR.index("stress")]
    row_height = values[VECTOR.index("thickness")] / (NY - 1)
    exact = NY * 100.0 * R0 * STRETCH / (NY * row_height)
    check(abs(got / exact - 1.0) < 1e-9, f"periodic, stretched: stress {got:.12g} is the rows' "
          f"load over their height {exact:.12g}")
    # that is E STRETCH over the contracted height, to first order in the strain
    want = 2.0 * 100.0 / math.sqrt(3.0) * STRETCH / (1.0 - STRETCH / 3.0)
    check(abs(got / want - 1.0) < 10.0 * STRETCH ** 2,
          f"periodic, stretched: stress {got:.9g} = E stretch / (1 - nu stretch) {want:.9g}")
    assert not check.failures, "\n".join(check.failures)


def test_same_bits_at_1_2_4_ranks(check):
    lat = patterns()["two through-cracks half a thickness apart"][0]
    lat.break_random(0.05, random.Random(5))
    run("ranks_relax", lat)
    data = str((pathlib.Path("ranks_relax") / "relaxed.data").resolve())
    first = run("ranks_np1", lat, 1, "* * 1", data)
    for nprocs, grid in [(2, "2 1 1"), (4, "4 1 1"), (4, "2 2 1")]:
        got = run(f"ranks_np{nprocs}_{grid.replace(' ', '')}", lat, nprocs, grid, data)
        exact = ["nbonds", "nbroken", "ncracks", "nseg_relief", "nseg_cluster", "load",
                 "relieved", "pieces", "segments"]
        differ = [k for k in exact if got[0][VECTOR.index(k)] != first[0][VECTOR.index(k)]]
        if got[0][-1] != first[0][-1]:
            differ.append("the count along vertical cuts")
        check(not differ, f"{nprocs} ranks ({grid}): counts, load and relieved fraction have the "
              f"same bits ({', '.join(differ) or 'all equal'})")
        for k, what in ((1, "the profile"), (2, "the profile along vertical cuts")):
            same = len(got[k]) == len(first[k]) and all(
                all(a == b or (math.isnan(a) and math.isnan(b)) for a, b in zip(g, w))
                for g, w in zip(got[k], first[k]))
            check(same, f"{nprocs} ranks ({grid}): {what} has the same bits")
    assert not check.failures, "\n".join(check.failures)


def delamination_patterns():
    """name -> (lattice, delaminations, side): a through-crack at XC and debonds of the interface
    springs (every spring of a top-row or bottom-row fibre in the x range broken)."""
    out = {}
    lat = Lattice(NX, NY)
    lat.break_line(XC)
    lat.delaminate("top", XC, XC + 0.75 * THICKNESS)
    out["a debond of 0.75 t along the top interface from the crack's foot"] = (lat, 1, "top")
    lat = Lattice(NX, NY)
    lat.break_line(XC)
    lat.delaminate("bottom", XC - 0.4 * THICKNESS, XC + 0.4 * THICKNESS)
    out["a debond of 0.8 t about the crack's foot on the bottom interface"] = (lat, 1, "bottom")
    lat = Lattice(NX, NY)
    lat.break_line(XC)
    lat.delaminate("top", XC - 1.0, XC + 1.0)
    out["the crack's foot: two fibres debonded"] = (lat, 0, "top")
    lat = Lattice(NX, NY)
    lat.break_line(XC)
    lat.delaminate("top", XC + 3.0, XC + 3.0 + THICKNESS)
    out["a debond of t that starts three spacings from the crack"] = (lat, 0, "top")
    lat = Lattice(NX, NY)
    lat.break_line(XC)
    lat.delaminate("top", 20.0, 20.0 + THICKNESS)
    out["a debond of t far from any crack"] = (lat, 0, "top")
    return out


def test_delaminations_are_long_debonds_beside_a_crack(check):
    ndelam = VECTOR.index("ndelam")
    for name, (lat, want, side) in delamination_patterns().items():
        folder = "delamination_" + name.replace(" ", "_").replace(",", "").replace("'", "")
        values, _, _ = run(folder, lat)
        v = reference(folder, lat)["vector"]
        length = values[VECTOR.index(f"delam_{side}_length")]
        check(values[ndelam] == want, f"{name}: {values[ndelam]:g} delaminations (want {want}); "
              f"{side} length {length:.3g} = {length / THICKNESS:.2f} t")
        fraction = values[VECTOR.index("delaminated")]
        check(values[ndelam] == v["ndelam"] and close(length, v[f"delam_{side}_length"])
              and close(fraction, v["delaminated"]),
              f"{name}: number, length and fraction equal the reference ({v['ndelam']}, "
              f"{v[f'delam_{side}_length']:.6g}, {v['delaminated']:.6g})")
        if want:
            # the debond's fibres, one bin each, within a bin of the debond's length
            debonded = sum(1 for a in lat.sides[side]
                           if any(lat.bond_type[k] == BROKEN[INTERFACE] for k in lat.bond_type
                                  if a in k))
            check(abs(length - debonded) <= 1.0 and close(fraction, length / (2 * (NX - 1)), 1e-3),
                  f"{name}: length {length:.3g} against {debonded} debonded fibres")
    assert not check.failures, "\n".join(check.failures)
