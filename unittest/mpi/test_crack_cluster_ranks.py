"""compute crack/cluster and compute ply/load against the Python reference
(tools/tests/oracles/crack_reference.py) at 1, 2 and 4 ranks: every global, local and
per-atom output, on lattices with spanning straight and zig-zag cracks, parallel cracks one
spacing apart, micro-cracks, cracks touching one side,
delaminations, a crack across the periodic boundary and a random pattern; the profile along x
(global array) and the segmentation by relief to the last bit at every rank count."""
import math
import pathlib
import random

import harness
from crack_lattice import BROKEN, INTERFACE, MATRIX, SIDE_INTERFACE, Lattice
from oracles import crack_reference as ref
from pyrocrack.analysis import ply_load
from pyrocrack.analysis.quasistatic import Contact, Spring

EPS = {MATRIX: 0.08, INTERFACE: 0.05, SIDE_INTERFACE: 0.0}
R0, RCORE = 1.0, 0.3

DECK = """
units lj
dimension 2
boundary {xboundary} f p
atom_style bond
newton on {newton_bond}
processors {grid}
read_data {data}
bond_style spring/weibull seed 7
bond_coeff 1 spring 100 1e9 4 {r0} {rcore} broken 4 eps {eps_matrix}
bond_coeff 2 spring 100 1e9 4 {r0} {rcore} broken 5 eps {eps_interface}
bond_coeff 3 spring 100 1e9 4 {r0} {rcore} broken 6
bond_coeff 4*6 contact 100 0.6
comm_modify cutoff 3.0
{groups}
compute cc ply crack/cluster {options} {crack_options}
compute pl ply ply/load {options}
thermo_style custom step c_cc[*] c_pl[*]
thermo_modify format float %.17g
# c_cc[*] in a dump local would expand to the global array's 6 columns (LAMMPS prefers it)
dump dl all local 1 local.dump c_cc[1] c_cc[2] c_cc[3] c_cc[4] c_cc[5] c_cc[6] c_cc[7] c_cc[8]
dump_modify dl format float %.17g
dump da all custom 1 atoms.dump id c_cc
dump_modify da format float %.17g
fix profile all ave/time 1 1 1 c_pl[1] c_pl[2] c_pl[3] c_pl[4] c_pl[5] c_pl[6] mode vector &
  file profile.txt format " %.17g"
run 0
"""


def close(a, b, tol=1e-9):
    """Equal within tol, or both undefined (NaN: the spacing without two cracks)."""
    return (math.isnan(a) and math.isnan(b)) or abs(a - b) <= tol * max(1.0, abs(a), abs(b))


def scene_open(rng):
    """40 x 10 ply in a frame of beams, one feature of each kind."""
    lat = Lattice(40, 10)
    lat.break_line(5.75)                                  # straight segmentation crack
    lat.break_line(12.3, slope=0.6)                       # zig-zag segmentation crack
    lat.break_line(20.75)                                 # two parallel segmentation cracks
    lat.break_line(21.75)                                 # one spacing apart
    lat.break_row(4.1, 8.2, 11.9)                         # closed crack across x = 10 (2 and 4 ranks)
    lat.break_bond((28, 4), (29, 4))                      # micro-crack: one spring
    for pair in [((31, 5), (32, 5)), ((31, 5), (32, 6)), ((32, 5), (32, 6))]:
        lat.break_bond(*pair)                             # micro-crack: a whole triangle
    lat.break_bond((26, 6), (25, 6))                      # two springs of one node, no common
    lat.break_bond((26, 6), (27, 6))                      # triangle: two cracks
    lat.break_line(34.75, ymin=4.0)                       # touches the top row only
    lat.break_row(2.2, -1.0, 3.0)                         # touches the left column only
    lat.delaminate("top", 8.0, 14.0)
    lat.delaminate("bottom", 25.0, 27.5)
    lat.jitter(0.05, rng)
    return lat


def scene_bridged(rng):
    """40 x 10 ply: spanning cracks with one intact spring, interface-row damage, random damage."""
    lat = Lattice(40, 10)
    lat.break_line(6.75, ymax=3.5)                        # a spanning crack but for one
    lat.break_line(6.75, ymin=4.0)                        # intact diagonal
    lat.break_line(14.3, slope=0.6)
    lat.break_row(0.43, 3.0, 20.0)                        # damage along the bottom row
    lat.break_row(8.5 * 0.8660254037844386, 3.0, 20.0)    # and along the top row
    lat.break_line(27.75)
    lat.break_line(32.75, ymin=2.0)
    lat.jitter(0.05, rng)
    return lat


def scene_periodic(rng):
    """30 x 8 ply periodic in x: a crack across the periodic boundary and random damage."""
    lat = Lattice(30, 8, periodic=True)
    lat.break_line(29.6)
    lat.break_random(0.12, rng)
    lat.break_random(0.2, rng, kinds=(INTERFACE,))
    lat.jitter(0.05, rng)
    return lat


def run_case(name, lat, nprocs, grid, options, newton_bond="on", crack_options=""):
    """Both computes with the shared `options`, compute crack/cluster with its own as well."""
    workdir = pathlib.Path(name)
    workdir.mkdir(exist_ok=True)
    lat.write_data(workdir / "lattice.data", random.Random(name))
    deck = DECK.format(xboundary="p" if lat.periodic else "f", newton_bond=newton_bond, grid=grid,
                       data="lattice.data", r0=R0, rcore=RCORE, eps_matrix=EPS[MATRIX],
                       eps_interface=EPS[INTERFACE], groups=lat.group_commands(), options=options,
                       crack_options=crack_options)
    log = harness.run_lmp(deck, nprocs, workdir)
    lines = log.splitlines()
    header = next(n for n, line in enumerate(lines) if line.split()[:1] == ["Step"])
    vector = [float(v) for v in lines[header + 1].split()[1:]]
    return (vector, ref.read_dump_local(workdir / "local.dump"),
            ref.read_dump_atoms(workdir / "atoms.dump"), read_profile(workdir / "profile.txt"))


def read_profile(path):
    """Rows of the last block of the compute's profile (fix ave/time mode vector)."""
    return list(ply_load.read_profile(path).values())[-1].tolist()


def reference(lat, data_path, matrix, interface, **kwargs):
    atoms, bonds, xbounds = ref.read_data(data_path)
    rest = {t: RCORE + (R0 - RCORE) * (1.0 - EPS[t]) for t in EPS}
    laws = {t: Spring(100.0, 1e9, 4.0, R0, RCORE, BROKEN[t]) for t in EPS}
    laws.update({BROKEN[t]: Contact(100.0, 0.6) for t in EPS})
    return ref.analyse(atoms, bonds, ply=lat.ply, sides=lat.sides, matrix=matrix,
                       interface=interface, broken_of=BROKEN, rest_length=rest,
                       laws=laws, eps=EPS[MATRIX], box=xbounds,
                       periodic=xbounds if lat.periodic else None, **kwargs)


def compare(check, name, got, want):
    vector, local, peratom, profile = got
    names = ref.CRACKS + ref.LOAD
    check(len(vector) == len(names), f"{name}: the global vectors have {len(names)} entries")
    bad = [f"{k}={v!r} (reference {want['vector'][k]!r})" for k, v in zip(names, vector)
           if not close(v, want["vector"][k])]
    check(not bad, f"{name}: global vectors equal the reference " + " ".join(bad))
    check(len(local) == len(want["local"]), f"{name}: {len(local)} local rows, reference "
          f"{len(want['local'])}")
    exact = all(g[:5] == w[:5] for g, w in zip(local, want["local"]))
    approx = all(all(close(a, b) for a, b in zip(g[5:], w[5:])) for g, w in zip(local, want["local"]))
    check(exact and approx, f"{name}: local rows (atoms, crack IDs, flags, areas, midpoints) equal")
    check(peratom == {k: float(v) for k, v in want["peratom"].items()},
          f"{name}: per-atom crack IDs equal")
    same = len(profile) == len(want["array"]) and all(
        all(close(a, b) or (math.isnan(a) and math.isnan(b)) for a, b in zip(g, w))
        for g, w in zip(profile, want["array"]))
    check(same, f"{name}: the profile along x ({len(profile)} bins) equals the reference")


def identical(check, name, got, first):
    """The profile, the relief count and the load of another rank count, to the last bit."""
    check(got[3] == first[3] or all(
        all(a == b or (math.isnan(a) and math.isnan(b)) for a, b in zip(g, w))
        for g, w in zip(got[3], first[3])), f"{name}: the profile has the same bits as on 1 rank")
    for entry in ("load", "nseg_relief", "relieved"):
        k = len(ref.CRACKS) + ref.LOAD.index(entry)
        check(got[0][k] == first[0][k], f"{name}: {entry} has the same bits as on 1 rank")


def test_crack_cluster_equals_the_reference_at_1_2_4_ranks(check):
    rng = random.Random(2024)
    lat = scene_open(rng)
    options = "interface 2 3 top gtop bottom gbottom left gleft right gright"
    results = {}
    for nprocs, grid in [(1, "* * 1"), (2, "2 1 1"), (4, "2 2 1"), (4, "4 1 1")]:
        name = f"open_np{nprocs}_{grid.replace(' ', '').replace('*', 'x')}"
        results[name] = run_case(name, lat, nprocs, grid, options)
    want = reference(lat, "open_np1_xx1/lattice.data", matrix={MATRIX}, interface={INTERFACE, SIDE_INTERFACE})
    v = want["vector"]
    check(v["nseg_cluster"] == 4 and v["largest"] > 10, f"reference: 4 segmentation cracks by the cluster rule ({v['nseg_cluster']})")
    check(v["ncracks"] == 11, f"reference: 11 cracks ({v['ncracks']})")
    check(v["nopen"] == 6, f"reference: 6 open cracks ({v['nopen']})")
    for name, got in results.items():
        compare(check, name, got, want)
        identical(check, name, got, results["open_np1_xx1"])

    got = run_case("open_newton_off", lat, 2, "1 2 1", options, newton_bond="off")
    compare(check, "open_newton_off", got, want)

    options = ("matrix 1 interface 2 top gtop bottom gbottom left gleft right gright "
               "thickness 9 length 40")
    got = run_case("open_options", lat, 2, "2 1 1", options, crack_options="outside top bottom")
    compare(check, "open_options", got, reference(lat, "open_options/lattice.data", matrix={MATRIX},
                                           interface={INTERFACE}, outside={"top", "bottom"},
                                           thickness=9.0, length=40.0))

    lat = scene_periodic(random.Random(99))
    options = "interface 2 top gtop bottom gbottom"
    for nprocs, grid in [(1, "* * 1"), (2, "2 1 1"), (4, "4 1 1")]:
        name = f"periodic_np{nprocs}"
        got = run_case(name, lat, nprocs, grid, options)
        want = reference(lat, f"{name}/lattice.data", matrix={MATRIX}, interface={INTERFACE})
        compare(check, name, got, want)
        first = got if nprocs == 1 else first
        identical(check, name, got, first)
    check(want["vector"]["nseg_cluster"] >= 1, "reference: the crack across the periodic boundary spans")

    # the paper's rules on a pattern with bridged cracks, ladders and damage along the interfaces
    lat = scene_bridged(random.Random(7))
    options = "interface 2 3 top gtop bottom gbottom left gleft right gright"
    for nprocs, grid in [(1, "* * 1"), (2, "2 1 1"), (4, "2 2 1"), (4, "4 1 1")]:
        name = f"paper_rules_np{nprocs}_{grid.replace(' ', '').replace('*', 'x')}"
        got = run_case(name, lat, nprocs, grid, options, crack_options="span reach join rhombus")
        want = reference(lat, f"{name}/lattice.data", matrix={MATRIX},
                         interface={INTERFACE, SIDE_INTERFACE}, join="rhombus", span="reach")
        compare(check, name, got, want)
        first = got if nprocs == 1 else first
        identical(check, name, got, first)
    strict = reference(lat, f"{name}/lattice.data", matrix={MATRIX},
                       interface={INTERFACE, SIDE_INTERFACE})

    def spans_at(result, x):
        column = {name: n for n, name in enumerate(ref.LOCAL)}
        return any(abs(row[column["xmid"]] - x) < 0.6 and row[column["segmentation"]] == 1
                   for row in result["local"])

    reach_only = reference(lat, f"{name}/lattice.data", matrix={MATRIX},
                           interface={INTERFACE, SIDE_INTERFACE}, span="reach")
    check(spans_at(want, 6.75) and not spans_at(reach_only, 6.75),
          "reference: the crack with one intact diagonal spans with join rhombus only")
    check(strict["vector"]["nseg_cluster"] < want["vector"]["nseg_cluster"],
          "reference: damage along the interface rows merges two segmentation cracks into one "
          f"by the strict rules ({strict['vector']['nseg_cluster']} < {want['vector']['nseg_cluster']})")

    assert not check.failures, "\n".join(check.failures)


if __name__ == "__main__":
    test_crack_cluster_equals_the_reference_at_1_2_4_ranks()
