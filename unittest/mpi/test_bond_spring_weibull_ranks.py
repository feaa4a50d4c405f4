"""bond_style spring/weibull at 1, 2 and 4 ranks: identical thresholds and broken sets in a
damped quasi-static shrinkage run, with newton_bond on and off, and after a restart."""
import pathlib

import harness
from harness import check
from pyrocrack.io import dump

DECK = pathlib.Path(__file__).with_name("in.spring_shrinkage").resolve()


def read_bonds(path):
    """{(min tag, max tag): (type, threshold)} from the dump's first and last snapshots."""
    def bonds(snapshot):
        _, _, data = dump.parse(path, snapshot)
        return {(min(int(a), int(b)), max(int(a), int(b))): (int(btype), float(threshold))
                for a, b, btype, threshold in data}
    snapshots = dump.split(path)
    return bonds(snapshots[0]), bonds(snapshots[-1])


def run(name, nprocs, **variables):
    workdir = pathlib.Path(name)
    harness.run_lmp(DECK, nprocs, workdir, variables)
    return workdir


def test_thresholds_and_broken_sets_agree_at_1_2_4_ranks():
    results = {}
    for nprocs in (1, 2, 4):
        work = run(f"np{nprocs}", nprocs)
        results[nprocs] = read_bonds(work / "bonds.full.txt")
    first, last = results[1]
    nbonds = len(first)
    broken = {k for k, (t, _) in last.items() if t == 2}
    check(nbonds == 800 + 19 * 80, f"{nbonds} bonds in the 40 x 20 lattice, periodic in x")
    check(0.03 * nbonds < len(broken) < 0.6 * nbonds, f"{len(broken)} springs broke")
    for nprocs in (2, 4):
        f, l = results[nprocs]
        check({k: v[1] for k, v in f.items()} == {k: v[1] for k, v in first.items()},
              f"thresholds at step 0 identical on 1 and {nprocs} ranks")
        check({k for k, (t, _) in l.items() if t == 2} == broken,
              f"broken set identical on 1 and {nprocs} ranks")

    work = run("newton_off", 2, newton="off")
    _, l = read_bonds(work / "bonds.full.txt")
    check({k for k, (t, _) in l.items() if t == 2} == broken,
          "broken set with newton_bond off on 2 ranks identical to newton_bond on")

    work = run("restart", 2, stage="first")
    harness.run_lmp(DECK, 2, work, {"stage": "second"})
    f, l = read_bonds(work / "bonds.second.txt")
    intact_before = {k: v[1] for k, v in f.items() if v[0] == 1}
    check(all(first[k][1] == thr for k, thr in intact_before.items()),
          "thresholds after read_restart equal those of the continuous run")
    check({k for k, (t, _) in l.items() if t == 2} == broken,
          "run N + restart + run N breaks the same springs as run 2N")


if __name__ == "__main__":
    test_thresholds_and_broken_sets_agree_at_1_2_4_ranks()
