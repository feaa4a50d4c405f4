"""Which damage softens the ply (docs/results.md, row 29): the ply's modulus for the crack
topology of a run's dump, and for that topology with parts of it healed, each probed on the
undeformed lattice (the same fibres at their step-0 positions, the bonds of the dump's step with
their types: intact or broken), so that only the topology differs:

- all: every broken spring of the dump stays broken (the run's own damage);
- cracks: only the broken matrix springs on the counted segmentation cracks (compute
  ply/load by relief: the bins of each crack in the run's profile file, along the cut it was
  counted on, one bin of margin) stay broken, every other spring is intact;
- cracks + rows: the counted cracks and every broken spring with a fibre in a boundary row;
- none: nothing broken (the check: E/E0 = 1 but for the side bars' few per mille).

The probe: the bars' x positions scaled by 1 + 1e-4 (the ply given the same affine guess),
thresholds out of reach, relaxed by minimize cg; E/E0 is compute ply/load's mean axial
stress (element 12) over E times the probe (E = 2k/sqrt(3)).

Usage: /usr/bin/python3 examples/tension/heal.py [runs] (writes heal.json beside this file)
"""
import argparse
import json
import math
import pathlib
import subprocess
import sys
import tempfile

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "tools"))
from pyrocrack.analysis import ply_load  # noqa: E402
from pyrocrack.io import dump  # noqa: E402

K, RCORE, PROBE = 100.0, 2.0 * math.sqrt(0.6 * math.sqrt(3.0)) / math.sqrt(2.0 * math.pi), 1e-4
CASES = [("tension-m4-ny20", 1713), ("tension-m4-ny20", 5710), ("tension-m2-ny20", 5710),
         ("tension-m10-ny20", 5710)]

DECK = """
units lj
dimension 2
boundary f f p
atom_style bond
atom_modify map array
read_data topology.data
bond_style spring/weibull seed 1
bond_coeff 1 spring {k} 1e9 4 1.0 {rcore} broken 2
bond_coeff 2 contact {k} {rcore}
bond_coeff 3 spring {k} 1e9 4 1.0 {rcore} broken 4
bond_coeff 4 contact {k} {rcore}
comm_modify cutoff 2.0
group ply type 1
group beam type 2 3 4 5
group bottom_beam type 2
group top_beam type 3
group left_beam type 4
group right_beam type 5
variable ytop equal bound(ply,ymax)
variable ybottom equal bound(ply,ymin)
variable xfirst equal bound(ply,xmin)
variable xlast equal bound(ply,xmax)
region top_row block INF INF $(v_ytop-0.01) INF -0.5 0.5 units box
region bottom_row block INF INF INF $(v_ybottom+0.01) -0.5 0.5 units box
region left_column block INF $(v_xfirst+0.51) INF INF -0.5 0.5 units box
region right_column block $(v_xlast-0.51) INF INF INF -0.5 0.5 units box
group top_all region top_row
group top intersect ply top_all
group bottom_all region bottom_row
group bottom intersect ply bottom_all
group left_all region left_column
group left intersect ply left_all
group right_all region right_column
group right intersect ply right_all
compute load ply ply/load matrix 1 interface 3 top top bottom bottom left left right right
compute cracks ply crack/cluster matrix 1 top top bottom bottom left left right right
fix hold_x beam setforce 0.0 NULL 0.0
fix hold_bottom bottom_beam setforce NULL 0.0 NULL
fix top_bar top_beam aveforce NULL 0.0 NULL
fix left_bar left_beam aveforce NULL 0.0 NULL
fix right_bar right_beam aveforce NULL 0.0 NULL
fix 2d all enforce2d
variable affine atom {probe}*x
displace_atoms all move v_affine 0.0 0.0 units box
thermo_style custom step pe fnorm c_load[12]
thermo_modify norm no format float %.15g
thermo 1000
min_style cg
minimize 0.0 1.0e-9 100000 1000000
print "heal: stress $(c_load[12]:%.12g) broken $(c_cracks[2])"
"""


def counted_springs(folder, step, atoms, bonds):
    """The broken matrix springs (pairs) on the counted cracks of the profile at `step`."""
    profile = ply_load.read_profile(folder / "profile.pyrolysis")[step]
    width = profile[1, 0] - profile[0, 0]
    ply_y = [a[2] for a in atoms.values() if a[0] == 1]
    y_mid = 0.5 * (min(ply_y) + max(ply_y))
    cracks = []
    for number in np.unique(profile[:, 4]):
        if number == 0:
            continue
        rows = profile[profile[:, 4] == number]
        cracks.append((rows[:, 0].min() - width, rows[:, 0].max() + width, rows[0, 5]))
    on = set()
    for kind, a, b in bonds:
        if kind != 2:
            continue
        xm = 0.5 * (atoms[a][1] + atoms[b][1])
        ym = 0.5 * (atoms[a][2] + atoms[b][2])
        for first, last, slope in cracks:
            x = xm - slope * (ym - y_mid)
            if first - 0.5 * width <= x <= last + 0.5 * width:
                on.add((a, b))
                break
    return on, len(cracks)


def topologies(folder, step):
    _, _, rows = dump.snapshot_at(folder / "dump.pyrolysis.atoms", 0)
    start = {int(r[0]): (int(r[1]), float(r[2]), float(r[3])) for r in rows}
    _, _, rows = dump.snapshot_at(folder / "dump.pyrolysis.atoms", step)
    now = {int(r[0]): (int(r[1]), float(r[2]), float(r[3])) for r in rows}
    _, _, rows = dump.snapshot_at(folder / "dump.pyrolysis.bonds", step)
    bonds = [(int(t), int(a), int(b)) for a, b, t in rows]
    counted, ncracks = counted_springs(folder, step, now, bonds)
    ply_y = [a[2] for a in start.values() if a[0] == 1]
    boundary = {i for i, a in start.items() if a[0] == 1 and
                (abs(a[2] - min(ply_y)) < 0.01 or abs(a[2] - max(ply_y)) < 0.01)}

    def healed(keep):
        return [(t if t in (1, 3) or keep(t, a, b) else t - 1, a, b) for t, a, b in bonds]

    return start, ncracks, {
        "all": bonds,
        "cracks": healed(lambda t, a, b: t == 2 and (a, b) in counted),
        "cracks + rows": healed(lambda t, a, b: t == 2 and ((a, b) in counted or
                                                             a in boundary or b in boundary)),
        "none": healed(lambda t, a, b: False)}


def write_data(path, atoms, bonds):
    xs = [a[1] for a in atoms.values()]
    ys = [a[2] for a in atoms.values()]
    lines = ["PYROCRACK heal.py topology", "", f"{len(atoms)} atoms", f"{len(bonds)} bonds",
             "5 atom types", "4 bond types", "",
             f"{min(xs) - 1.5} {max(xs) + 1.5} xlo xhi", f"{min(ys) - 1.5} {max(ys) + 1.5} ylo yhi",
             "-0.5 0.5 zlo zhi", "", "Masses", ""] + [f"{t} 1.0" for t in range(1, 6)]
    lines += ["", "Atoms # bond", ""]
    lines += [f"{i} 1 {t} {x!r} {y!r} 0.0" for i, (t, x, y) in sorted(atoms.items())]
    lines += ["", "Bonds", ""]
    lines += [f"{n} {t} {a} {b}" for n, (t, a, b) in enumerate(bonds, start=1)]
    path.write_text("\n".join(lines) + "\n")


def probe(atoms, bonds, lmp):
    with tempfile.TemporaryDirectory() as work:
        work = pathlib.Path(work)
        write_data(work / "topology.data", atoms, bonds)
        (work / "in.heal").write_text(DECK.format(k=K, rcore=RCORE, probe=PROBE))
        out = subprocess.run([lmp, "-in", "in.heal", "-log", "log.heal", "-screen", "none"],
                             cwd=work, capture_output=True, text=True)
        log = (work / "log.heal").read_text()
    line = next((l for l in log.splitlines() if l.startswith("heal: stress")), None)
    if out.returncode != 0 or line is None:
        raise SystemExit(f"heal.py: LAMMPS failed: {out.stdout[-500:]} {out.stderr[-500:]}")
    stress = float(line.split()[2])
    return stress / (2.0 * K / math.sqrt(3.0) * PROBE)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="?", default=str(HERE / "runs"))
    parser.add_argument("--lmp", default=str(HERE.parents[1] / "build" / "bin" / "lmp"))
    args = parser.parse_args()
    results = []
    for name, step in CASES:
        folder = pathlib.Path(args.runs) / name / "seed-1"
        atoms, ncracks, cases = topologies(folder, step)
        row = {"run": name, "seed": 1, "step": step, "counted_cracks": ncracks,
               "broken_matrix": {c: sum(1 for t, _, _ in b if t == 2) for c, b in cases.items()}}
        row["E/E0"] = {c: probe(atoms, b, args.lmp) for c, b in cases.items()}
        results.append(row)
        print(json.dumps(row))
    (HERE / "heal.json").write_text(json.dumps(results, indent=1) + "\n")


if __name__ == "__main__":
    main()
