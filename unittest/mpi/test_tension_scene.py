"""The flagship deck's mechanical scene (`-var loading tension`, docs/tension.md), reduced (60 x 8,
2000 steps to the deck's eps/eps_c 6.2):
- the bars follow the affine stretch: every bar atom's x is x0 (1 + stretch) at every dump, x0
  its position at step 0 and stretch the thermo column (the integrator keeps the velocity the
  deck gives, since the bars' x-forces are zero), and the bottom bar keeps its y;
- the undamaged ply carries the undamaged load: at the first thermo rows, before any spring
  breaks, the stress is E stretch times the load fraction, and the load fraction is 1 within the
  Poisson contraction's lag and the side bars' end effect (5 %);
- the scene cracks (hundreds of broken springs, segmentation cracks counted) and its load falls;
- run 2N = run N + restart + run N, bitwise on 1 rank (the velocities travel in the restart
  file), and 2 ranks give the same thermo to round-off.
"""
import math
import pathlib

import harness
from harness import check
from pyrocrack.io import dump
from test_scene_continuity import rows_from, same_to_roundoff, thermo

TOP = pathlib.Path(__file__).resolve().parents[2]
DECK = TOP / "examples" / "pyrolysis" / "in.pyrolysis"
SCENE = {"nx": 60, "ny": 8, "steps": 2000, "out": 20, "loading": "tension"}
E = 2.0 * 100.0 / math.sqrt(3.0)


def test_tension_scene():
    root = pathlib.Path.cwd()
    whole = root / "whole-np1"
    harness.run_lmp(DECK, 1, whole, SCENE)
    table = thermo(whole)
    stretch = dict(zip(table["Step"], table["stretch"]))

    atoms = whole / "dump.pyrolysis.atoms"
    steps = [snapshot[0] for snapshot in dump.split(atoms)]
    x0 = {int(r[0]): (int(r[1]), float(r[2]), float(r[3])) for r in dump.snapshot_at(atoms, 0)[2]}
    worst_x = worst_y = 0.0
    for step in steps[1:]:
        if step not in stretch:
            continue
        rows = dump.snapshot_at(atoms, step)[2]
        for r in rows:
            kind, x, y = int(r[1]), float(r[2]), float(r[3])
            if kind == 1:
                continue
            want = x0[int(r[0])][1] * (1.0 + stretch[step])
            worst_x = max(worst_x, abs(x - want))
            if kind == 2:
                worst_y = max(worst_y, abs(y - x0[int(r[0])][2]))
    # the dump's positions have 10 significant digits (x up to 62: 1e-8), the thermo's 8
    check(worst_x < 1e-7 and worst_y == 0.0, f"the bars follow the affine stretch "
          f"(largest |x - x0 (1 + stretch)| {worst_x:.2g}; the bottom bar's y moved by {worst_y:.2g})")

    intact = [i for i, b in enumerate(table["broken"]) if b == 0 and table["stretch"][i] > 0]
    check(len(intact) >= 2, f"{len(intact)} thermo rows before the first break")
    ratios = [table["stress"][i] / (E * table["stretch"][i] * table["load"][i]) for i in intact]
    loads = [table["load"][i] for i in intact]
    check(all(abs(r - 1.0) < 0.02 for r in ratios) and all(abs(n - 1.0) < 0.05 for n in loads),
          f"before the first break: stress / (E stretch load) {min(ratios):.4f}-{max(ratios):.4f},"
          f" load {min(loads):.4f}-{max(loads):.4f}")
    check(table["matrix_broken"][-1] > 100 and table["Nseg"][-1] >= 1 and table["load"][-1] < 0.2,
          f"the ply cracks: {table['matrix_broken'][-1]:.0f} broken matrix springs, "
          f"{table['Nseg'][-1]:.0f} segmentation cracks, load {table['load'][-1]:.3f} at the end")

    resumed = root / "resumed-np1"
    resumed.mkdir(parents=True, exist_ok=True)
    (resumed / "pyrolysis.1000.restart").write_bytes((whole / "pyrolysis.1000.restart").read_bytes())
    # the scene's variables go with the restart file (the deck reads them on a resume)
    (resumed / "pyrolysis.scene").write_bytes((whole / "pyrolysis.scene").read_bytes())
    harness.run_lmp(DECK, 1, resumed, {**SCENE, "resume": "pyrolysis.1000.restart"})
    check(rows_from(table, 1001) == rows_from(thermo(resumed), 1001),
          "1 rank: run 2N == run N + restart + run N, bitwise")

    two = root / "whole-np2"
    harness.run_lmp(DECK, 2, two, SCENE)
    problem = same_to_roundoff(table, thermo(two))
    check(problem is None, f"2 ranks: the same thermo to round-off ({problem})")


if __name__ == "__main__":
    test_tension_scene()
