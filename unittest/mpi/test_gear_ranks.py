"""fix gear at 1, 2 and 4 ranks: an LJ liquid whose atoms migrate between subdomains, damped by
fix viscous, with atom sorting and a restart in the middle. The per-atom derivatives travel
with the atoms, so the trajectories agree with the serial one to rounding (force sums are
ordered differently on different rank counts); derivatives left behind or dropped at a
migration would show as O(1) differences."""
import pathlib

import harness
from pyrocrack.io import dump
from harness import check

DECK = """units lj
atom_style atomic
lattice fcc 0.8442
region box block 0 5 0 5 0 5
create_box 1 box
create_atoms 1 box
mass 1 1.0
reset_atoms id sort yes
pair_style lj/cut 2.5
pair_coeff 1 1 1.0 1.0 2.5
velocity all create 3.0 87287 loop geom
atom_modify sort 20 1.0
fix damp all viscous 0.05
fix int all gear order ${order} c0 velocity
timestep 0.004
thermo 100
run 150
write_restart half.restart
clear
read_restart half.restart
pair_style lj/cut 2.5
pair_coeff 1 1 1.0 1.0 2.5
fix damp all viscous 0.05
fix int all gear order ${order} c0 velocity
timestep 0.004
run 150
write_dump all custom final.txt id xu yu zu vx vy vz modify sort id format float %.17g
"""


def read_state(path):
    """{id: [xu, yu, zu, vx, vy, vz]} of the final dump."""
    _, columns, data = dump.snapshot_at(path)
    ids = data[:, columns.index("id")].astype(int)
    values = data[:, [columns.index(c) for c in ("xu", "yu", "zu", "vx", "vy", "vz")]]
    return {int(i): list(v) for i, v in zip(ids, values)}


def test_gear_trajectories_agree_at_1_2_4_ranks():
    for order in (2, 5):
        results = {}
        for nprocs in (1, 2, 4):
            work = pathlib.Path(f"order{order}_np{nprocs}")
            harness.run_lmp(DECK, nprocs, work, {"order": order})
            results[nprocs] = read_state(work / "final.txt")
        serial = results[1]
        check(len(serial) == 500, f"order {order}: 500 atoms")
        for nprocs in (2, 4):
            other = results[nprocs]
            diff = max(abs(a - b) for t in serial for a, b in zip(serial[t], other[t]))
            check(diff < 1e-6, f"order {order}: {nprocs} ranks agree with 1 rank "
                               f"(max difference {diff:.1e})")


GHOSTS = """units lj
atom_style bond
lattice fcc 0.8442
region box block 0 4 0 4 0 4
create_box 1 box bond/types 1 extra/bond/per/atom 12 extra/special/per/atom 40
create_atoms 1 box
mass 1 1.0
pair_style zero 1.5
pair_coeff * *
bond_style harmonic
bond_coeff 1 100.0 1.1
create_bonds many all all 1 1.0 1.2
velocity all create 1.0 87287 loop geom
fix int all ${integrator}
timestep 0.004
compute dist all bond/local dist
compute atoms all property/local batom1 batom2
thermo 50
dump bonds all local 25 bonds.txt c_atoms[1] c_atoms[2] c_dist
dump_modify bonds format float %.17g
dump atoms all custom 25 atoms.txt id x y z
dump_modify atoms format float %.17g sort id
run 100
"""


def bond_lengths_against_positions(work):
    """The largest difference between compute bond/local's distances and those of the dumped
    (owned, end-of-step) positions, over the dumps of a run."""
    atoms = dump.read_dump(work / "atoms.txt")
    bonds = dump.read_dump(work / "bonds.txt")
    worst = 0.0
    for (_, columns, positions), (_, _, rows) in zip(atoms, bonds):
        where = {int(r[0]): r[1:4] for r in positions}
        side = 4 * (4.0 / 0.8442) ** (1.0 / 3.0)
        for a, b, dist in rows:
            d = [where[int(b)][k] - where[int(a)][k] for k in range(3)]
            d = [x - side * round(x / side) for x in d]
            worst = max(worst, abs(sum(x * x for x in d) ** 0.5 - dist))
    return worst


def test_ghosts_are_current_at_the_end_of_a_step():
    """fix gear corrects positions in final_integrate, after the step's communication: the
    ghosts must follow, or a compute that reads them at the end of the step (bond/local here)
    disagrees with the positions dumped at the same step."""
    for integrator in ("gear", "nve"):
        work = pathlib.Path(f"ghosts_{integrator}")
        harness.run_lmp(GHOSTS, 2, work, {"integrator": integrator})
        worst = bond_lengths_against_positions(work)
        check(worst < 1e-12, f"fix {integrator}, 2 ranks: bond/local's distances equal the "
                             f"dumped positions' (largest difference {worst:.1e})")


if __name__ == "__main__":
    test_gear_trajectories_agree_at_1_2_4_ranks()
    test_ghosts_are_current_at_the_end_of_a_step()
