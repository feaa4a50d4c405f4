"""The paper's scene with all three styles (spring/weibull with broken springs, fix gear, compute
crack/cluster), split and restored:
- run 2N = run N, write_restart, read_restart, run N (the deck's own resume path, which reads the
  restart file the continuous run wrote at step N): bitwise the same thermo on 1 rank, on 2 and 4
  ranks the same to round-off (the crack counts equal, the floats to 1e-9 relative), from the
  first thermo row after the split;
- write_data / read_data keeps the whole damage state: energy, broken matrix and interface
  springs, the sums of all thresholds and bond lengths of a `run 0` after read_data equal those
  before write_data to the last digit;
- `atom_modify sort` (with the neighbour lists rebuilt, so that it sorts) and `balance` (a
  boundary moved off the even split) change no result beyond round-off.
The loading is fast (2000 steps to eps = 0.06), so that hundreds of springs break before the split.
"""
import math
import pathlib

import harness
from harness import check
from pyrocrack.io import dump, logfile

TOP = pathlib.Path(__file__).resolve().parents[2]
DECK = TOP / "examples" / "pyrolysis" / "in.pyrolysis"
SCENE = {"nx": 60, "ny": 8, "steps": 2000, "out": 100}
COUNTS = ("broken", "cracks", "Nseg", "Nseg_strict", "pieces", "segments", "matrix_broken",
          "interface_broken")


def thermo(workdir):
    """The last run's thermo table of the log in workdir, without the CPU time left."""
    runs = logfile.read_thermo(pathlib.Path(workdir) / "log.lammps")
    table = dict(runs[-1])
    table.pop("CPULeft", None)
    return table


def rows_from(table, first_step):
    keep = [i for i, s in enumerate(table["Step"]) if s >= first_step]
    return {c: [v[i] for i in keep] for c, v in table.items()}


def same_to_roundoff(a, b, tolerance=1e-9):
    for column in a:
        for x, y in zip(a[column], b[column]):
            if math.isnan(x) and math.isnan(y):    # undefined in both (the spacing before two cracks)
                continue
            if column in COUNTS and x != y:
                return f"{column}: {x} != {y}"
            if not math.isclose(x, y, rel_tol=tolerance, abs_tol=1e-12):
                return f"{column}: {x!r} != {y!r}"
    return None


def continuous_and_resumed(nprocs, root):
    whole = root / f"whole-np{nprocs}"
    harness.run_lmp(DECK, nprocs, whole, SCENE)
    resumed = root / f"resumed-np{nprocs}"
    resumed.mkdir(parents=True, exist_ok=True)
    (resumed / "pyrolysis.1000.restart").write_bytes((whole / "pyrolysis.1000.restart").read_bytes())
    # the scene's variables go with the restart file (the deck reads them on a resume)
    (resumed / "pyrolysis.scene").write_bytes((whole / "pyrolysis.scene").read_bytes())
    harness.run_lmp(DECK, nprocs, resumed, {**SCENE, "resume": "pyrolysis.1000.restart"})
    # from the first step after the split: the row of step N itself is the resumed run's setup,
    # whose energy is evaluated anew (fix gear's is that of the predicted positions mid-step)
    return thermo(whole), rows_from(thermo(resumed), 1001)


def test_scene_continuity():
    root = pathlib.Path.cwd()
    serial_whole, serial_resumed = continuous_and_resumed(1, root)
    tail = rows_from(serial_whole, 1001)
    check(serial_whole["matrix_broken"][-1] > 50,
          f"the scene breaks springs before and after the split "
          f"({serial_whole['matrix_broken'][10]:.0f} at step 1000, "
          f"{serial_whole['matrix_broken'][-1]:.0f} at the end)")
    check(tail == serial_resumed, "1 rank: run 2N == run N + restart + run N, bitwise")
    for nprocs in (2, 4):
        whole, resumed = continuous_and_resumed(nprocs, root)
        problem = same_to_roundoff(rows_from(whole, 1001), resumed)
        check(problem is None, f"{nprocs} ranks: resumed == continuous to round-off ({problem})")

    # write_data / read_data: the damage state survives (bond types, thresholds, positions)
    probe = """compute probe_local all bond/local b1 dist
compute probe all reduce sum c_probe_local[1] c_probe_local[2] inputs local
thermo_style custom step pe c_count[2] c_count[4] c_probe[1] c_probe[2]
run 0
print "STATE $(pe:%.17g) $(c_count[2]) $(c_count[4]) $(c_probe[1]:%.17g) $(c_probe[2]:%.17g)"
"""
    work = root / "data"
    harness.run_lmp(DECK.read_text() + probe, 1, work, SCENE)
    reread = f"""units lj
dimension 2
atom_style bond
boundary f f p
atom_modify map array sort 0 0.0
bond_style spring/weibull seed 20011
read_data {work / 'pyrolysis.final.data'}
pair_style none
comm_modify cutoff 2.0
compute count all count/type bond
""" + probe
    harness.run_lmp(reread, 1, root / "data-read")
    state = lambda folder: [line for line in (folder / "log.lammps").read_text().splitlines()
                            if line.startswith("STATE")][-1:]
    before, after = state(work), state(root / "data-read")
    check(before and before == after,
          f"write_data/read_data keeps energy, broken springs, thresholds, bond lengths "
          f"({before} vs {after})")

    # atom sorting and load balancing. LAMMPS sorts only when it rebuilds the neighbour lists,
    # which the deck never does by itself: the sorted run rebuilds them every 50 steps
    sorted_deck = DECK.read_text()
    for old, new in (("atom_modify map array sort 0 0.0", "atom_modify map array sort 50 2.0"),
                     ("neigh_modify every 10 delay 0 check yes",
                      "neigh_modify every 50 delay 0 check no")):
        check(old in sorted_deck, f"the deck has the line {old!r}")
        sorted_deck = sorted_deck.replace(old, new)
    work3 = root / "sorted"
    harness.run_lmp(sorted_deck, 1, work3, SCENE)
    order = lambda folder: dump.snapshot_at(folder / "dump.pyrolysis.atoms")[2][:, 0].tolist()
    check(order(work3) != order(root / "whole-np1"), "the sorted run did reorder the atoms")
    problem = same_to_roundoff(serial_whole, thermo(work3))
    check(problem is None, f"atom_modify sort: the same results to round-off ({problem})")
    # the deck's lattice is already balanced over two ranks: put the cut at 30 % of the box
    # instead, so that other atoms and bonds land on each rank than in the plain run
    balanced_deck = DECK.read_text().replace("run ${steps} upto",
                                             "balance 1.0 x 0.3\nrun ${steps} upto")
    work4 = root / "balanced"
    log = harness.run_lmp(balanced_deck, 2, work4, SCENE)
    factors = [line.split()[-2:] for line in log.splitlines()
               if "initial/final imbalance factor" in line]
    check(factors and factors[0][0] != factors[0][1],
          f"balance moved the subdomain boundary (imbalance {factors[:1]})")
    whole2 = thermo(root / "whole-np2")
    problem = same_to_roundoff(whole2, thermo(work4))
    check(problem is None, f"balance on 2 ranks: the same results to round-off ({problem})")

if __name__ == "__main__":
    test_scene_continuity()
