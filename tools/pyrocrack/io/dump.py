"""Read LAMMPS text dumps (custom/atom and local styles) into numpy arrays."""
import numpy as np

from .. import InputError
from .text import read_lines


def split(path, truncated_ok=False):
    """The snapshots of a text dump as (timestep, lines, header): its lines (from "ITEM:
    TIMESTEP" or the UNITS and TIME items before it), and the index among them of the "ITEM:
    ATOMS ..." (or ENTRIES ...) line.
    InputError when the file is no text dump or ends inside a snapshot; with truncated_ok,
    that last snapshot (being written when its run was killed) is left out instead."""
    lines = read_lines(path)

    def number(k):
        try:
            return int(lines[k])
        except ValueError:
            raise InputError(f"{path}:{k + 1}: garbled dump: {lines[k][:40]!r} is no "
                             "count") from None

    snapshots, i = [], 0
    try:
        while i < len(lines):
            start = i
            while lines[i] in ("ITEM: UNITS", "ITEM: TIME"):    # dump_modify units, time
                i += 2
            if lines[i] != "ITEM: TIMESTEP":
                raise InputError(f"{path}:{i + 1}: not a LAMMPS text dump (expected ITEM: "
                                 f"TIMESTEP, found {lines[i][:40]!r})")
            step = number(i + 1)
            i += 2
            while not lines[i].startswith("ITEM: NUMBER OF "):
                i += 1
            label = lines[i][len("ITEM: NUMBER OF "):].strip()    # ATOMS, ENTRIES, BONDS ...
            count = number(i + 1)
            while lines[i].split()[:2] != ["ITEM:", label]:       # past the box bounds
                i += 1
            if i + 1 + count > len(lines):
                raise IndexError
            snapshots.append((step, lines[start:i + 1 + count], i - start))
            i += 1 + count
    except IndexError:
        if not truncated_ok:
            raise InputError(f"{path}: ends inside the snapshot that starts at line "
                             f"{start + 1} (truncated: a killed run?)") from None
    return snapshots


def parse(path, snapshot):
    """(timestep, columns, data) of one snapshot of split(): `columns` are the names after
    "ITEM: ATOMS" or "ITEM: ENTRIES", `data` a float array of shape (rows, len(columns))."""
    step, lines, header = snapshot
    columns = lines[header].split()[2:]
    rows = lines[header + 1:]
    if not rows:
        return step, columns, np.empty((0, len(columns)))
    try:
        data = np.loadtxt(rows, dtype=float, comments=None, ndmin=2)    # numpy's C parser
        return step, columns, data.reshape(len(rows), len(columns))
    except ValueError:
        raise InputError(f"{path}: the snapshot of step {step} has rows that are not "
                         f"{len(columns)} numbers") from None


def read_dump(path):
    """Every snapshot of a text dump as (timestep, columns, data), see parse()."""
    return [parse(path, snapshot) for snapshot in split(path)]


def box_of(snapshot):
    """The box bounds (xlo ylo zlo xhi yhi zhi, as a log prints them) of a snapshot of split(),
    or None if it has no BOX BOUNDS item."""
    _, lines, header = snapshot
    for k, line in enumerate(lines[:header]):
        if line.startswith("ITEM: BOX BOUNDS"):
            try:
                rows = [[float(w) for w in row.split()[:2]] for row in lines[k + 1:k + 4]]
            except ValueError:
                return None
            return [r[0] for r in rows] + [r[1] for r in rows] if len(rows) == 3 else None
    return None


def snapshot_at(path, step=None, box=False):
    """The snapshot at `step` (default: the last one); InputError if the dump lacks it. With
    box, also its box bounds (box_of)."""
    chosen = _chosen(path, split(path), step)
    return (parse(path, chosen), box_of(chosen)) if box else parse(path, chosen)


def _chosen(path, snapshots, step):
    chosen = [s for s in snapshots if step is None or s[0] == step]
    if not chosen:
        steps = [s[0] for s in snapshots]
        have = (f" (it has {len(steps)}: " + ", ".join(map(str, steps[:12])) +
                (", ..." if len(steps) > 12 else "") + ")") if steps else ""
        raise InputError(f"{path}: no snapshot" + ("" if step is None else f" at step {step}") +
                         have)
    return chosen[-1]


def columns(path, snapshot, names):
    """{name: column} of a snapshot; InputError naming the dump if one is missing."""
    _, have, data = snapshot
    missing = [n for n in names if n not in have]
    if missing:
        # a dump local in place of the atom dump is the likely mistake: say what is needed
        atoms = " (an atom dump: dump custom ... id x y)" if "x" in missing else ""
        raise InputError(f"{path}: no column {', '.join(missing)}{atoms} (have: "
                         f"{' '.join(have) or 'none'})")
    return {n: data[:, have.index(n)] for n in names}


def lattice_at(atom_dump, bond_dump, step=None):
    """One timestep of an atom dump (id x y; default its last) and the bond dump (batom1 batom2
    btype) at the same step: the timestep, the positions indexed by atom ID (NaN for IDs not in
    the dump), the bonds' atom pairs and their types."""
    return Lattices(atom_dump, bond_dump).at(step)


class Lattices:
    """lattice_at of an atom dump and a bond dump at any of their steps, each dump read once."""

    def __init__(self, atom_dump, bond_dump):
        self.atom_dump, self.bond_dump = atom_dump, bond_dump
        self.atom_snapshots, self.bond_snapshots = split(atom_dump), None

    def at(self, step=None):
        """lattice_at(atom_dump, bond_dump, step)."""
        atom_snapshot = _chosen(self.atom_dump, self.atom_snapshots, step)
        atoms = parse(self.atom_dump, atom_snapshot)
        if self.bond_snapshots is None:    # read once the atom dump has the step
            self.bond_snapshots = split(self.bond_dump)
        bond_snapshot = _chosen(self.bond_dump, self.bond_snapshots, atoms[0])
        bonds = parse(self.bond_dump, bond_snapshot)
        check_boxes(atoms[0], [(self.atom_dump, box_of(atom_snapshot)),
                               (self.bond_dump, box_of(bond_snapshot))])
        atom = columns(self.atom_dump, atoms, ["id", "x", "y"])
        bond = columns(self.bond_dump, bonds, ["batom1", "batom2", "btype"])
        positions = positions_by_id(atom)
        pairs = np.column_stack([bond["batom1"], bond["batom2"]]).astype(int)
        check_atoms(positions, pairs, self.atom_dump, self.bond_dump, atoms[0])
        return atoms[0], positions, pairs, bond["btype"].astype(int)


def positions_by_id(atom):
    """The positions (x, y) of an atom dump's columns, indexed by atom ID (NaN for IDs not in
    it)."""
    ids = atom["id"].astype(int)
    if not len(ids) or ids.min() < 1:
        raise InputError("an atom dump without atoms, or with IDs below 1")
    positions = np.full((ids.max() + 1, 2), np.nan)
    positions[ids] = np.column_stack([atom["x"], atom["y"]])
    return positions


def check_atoms(positions, pairs, atom_dump, other_dump, step):
    """InputError when a dump local's pairs name atoms that the atom dump lacks at `step`."""
    if not pairs.size:
        return
    ids = np.unique(pairs)
    lacking = (ids < 1) | (ids >= len(positions))
    lacking[~lacking] = np.isnan(positions[ids[~lacking], 0])
    lacking = ids[lacking]
    if len(lacking):
        raise InputError(f"{other_dump}: step {step} has atoms that {atom_dump} lacks ("
                         f"{len(lacking)} IDs, e.g. {int(lacking[0])}; it has "
                         f"{int(np.isfinite(positions[:, 0]).sum())} atoms): another run's dump?")


def check_boxes(step, dumps):
    """InputError when dumps [(path, box_of)] of one step have different boxes: dumps of one
    run at one step share its box (another ply size, another loading)."""
    (first, box), *others = dumps
    for path, other in others:
        if box and other and not all(abs(a - b) <= 1e-9 * max(1.0, abs(a), abs(b))
                                     for a, b in zip(box, other)):
            half = len(box) // 2
            raise InputError(
                f"{path}: its box at step {step} is not that of {first} (x {other[0]:.6g} to "
                f"{other[half]:.6g}, y {other[1]:.6g} to {other[half + 1]:.6g}; there x "
                f"{box[0]:.6g} to {box[half]:.6g}, y {box[1]:.6g} to {box[half + 1]:.6g}): "
                "another run's dump?")
