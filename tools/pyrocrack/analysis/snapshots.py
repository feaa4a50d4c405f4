"""What `pyrocrack snapshot` draws, read from a run's dumps: the atoms of one snapshot, or the
broken springs of one timestep by kind with the segmentation cracks by relief (the deck's
profile file) and the through-bands of the bond topology; and the snapshot's time for its title
from the run's log. The figures are pyrocrack.plot.snapshot's, which take these."""
import dataclasses
import pathlib

import numpy as np

from .. import InputError
from ..io import dump, logfile
from ..io.dump import columns
from ..io.lattice import FLAGSHIP
from ..runs import sample
from . import through_bands
from .ply import boundary_rows, intact_matrix, ply_atoms


@dataclasses.dataclass
class Atoms:
    """One snapshot of an atom dump: its name, step, x and y, the colouring column's values
    (`color`, or None) and the atom types (None without a type column, or with `color`), and
    the time for the title (`when`)."""
    name: str
    step: int
    x: np.ndarray
    y: np.ndarray
    color: str
    values: np.ndarray
    types: np.ndarray
    time: str


@dataclasses.dataclass
class Cracks:
    """The broken springs of one timestep: the step, the positions by atom ID, the atoms'
    IDs, x and y, which IDs are the ply's fibres, the mean intact matrix spring length, the
    broken springs of each kind {kind: (atom-ID pairs, crack count)}, the relief bands
    [(x from, x to, slope, crack number)] of the profile (None without one), the through-bands
    (through_bands.find, None without them) and the time for the title."""
    step: int
    positions: np.ndarray
    ids: np.ndarray
    x: np.ndarray
    y: np.ndarray
    ply: np.ndarray
    spacing: float
    found: dict
    bands: list
    through: object
    time: str


def broken_springs(positions, cracks, bonds, types=FLAGSHIP):
    """Atom-ID pairs of the broken springs of each kind with their crack counts, the mean intact
    matrix spring length s, and which atoms are the ply's (by atom ID).
    cracks, bonds: columns of the crack and bond dumps; types: lattice.BondTypes."""
    pairs = np.column_stack([bonds["batom1"], bonds["batom2"]]).astype(int)
    kind = bonds["btype"]
    ply = ply_atoms(len(positions), pairs, kind, types)
    intact = intact_matrix(pairs, kind, types)
    spacing = np.linalg.norm(positions[intact[:, 1]] - positions[intact[:, 0]], axis=1).mean()

    top_or_bottom, interface, interface_kind = boundary_rows(positions, pairs, kind, ply, spacing,
                                                             types)
    broken_interface = interface[np.isin(kind[interface_kind], types.interface_broken)]
    delaminated = top_or_bottom[broken_interface[:, 0]]

    crack_pairs = np.column_stack([cracks["atom1"], cracks["atom2"]]).astype(int)
    spanning = cracks["segmentation"] == 1
    found = {
        "ends": (broken_interface[~delaminated], 0),
        "delamination": (broken_interface[delaminated], 0),
        "other": (crack_pairs[~spanning], len(np.unique(cracks["crack"][~spanning]))),
        "segmentation": (crack_pairs[spanning], len(np.unique(cracks["crack"][spanning]))),
    }
    return found, spacing, ply


def check_cracks_are_the_bonds(crack_dump, bond_dump, step, crack_pairs, pairs, kind, types):
    """Each broken spring of the crack dump (the compute's cracks: broken matrix springs) is a
    broken matrix spring of the bond dump at the step: InputError naming how many are not
    otherwise (another seed's crack dump, whose broken springs are elsewhere)."""
    broken = {frozenset(p) for p in pairs[np.isin(kind, types.matrix_broken)].tolist()}
    got = {frozenset(p) for p in crack_pairs.tolist()}
    elsewhere = got - broken
    if elsewhere:
        raise InputError(f"{crack_dump}: {len(elsewhere)} of its {len(got)} broken springs at "
                         f"step {step} are not broken in {bond_dump} (it has {len(broken)} "
                         "broken matrix springs): another run's dump?")


def relief_bands(profile_path, step, x_range, spacing):
    """The runs of bins of the segmentation cracks by relief at `step` in the deck's profile
    file (analysis.ply_load.crack_runs); InputError when its bins do not span the ply's x_range
    (another ply size's profile)."""
    from . import ply_load
    profiles = ply_load.read_profile(profile_path)
    if step not in profiles:
        raise InputError(f"{profile_path}: no profile at step {step} (has "
                         f"{', '.join(map(str, list(profiles)[:12]))})")
    rows = profiles[step]
    low, high = float(rows[:, 0].min()), float(rows[:, 0].max())
    if abs(low - x_range[0]) > 1.5 * spacing or abs(high - x_range[1]) > 1.5 * spacing:
        raise InputError(f"{profile_path}: its bins at step {step} span x = {low:.4g} to "
                         f"{high:.4g}, the ply of the dumps x = {x_range[0]:.4g} to "
                         f"{x_range[1]:.4g}: another run's profile?")
    return ply_load.crack_runs(rows)


def strain_at(log, step):
    """eps/eps_c at `step` from a deck's log, or from a sample folder's record (its logs joined),
    between two thermo rows in proportion (the deck loads linearly); None if no thermo table
    with eps/eps_c spans that step."""
    runs = [sample.read_record(log)] if pathlib.Path(log).is_dir() else logfile.read_thermo(log)
    for run in runs:
        steps = run.get("Step", [])
        if "eps/eps_c" in run and len(steps) and steps[0] <= step <= steps[-1]:
            return float(np.interp(step, steps, run["eps/eps_c"]))
    return None


def when(step, log, atom_dump):
    """The time of a snapshot for its title: eps/eps_c and the step, from `log` (a log or a
    sample folder) or, when None, from the logs in the dump's folder (a sample folder or a run
    by hand); the step alone when neither has eps/eps_c at that step."""
    strain = None
    if log is not None:
        strain = strain_at(log, step)
    elif sample.logs(pathlib.Path(atom_dump).parent):
        try:
            strain = strain_at(pathlib.Path(atom_dump).parent, step)
        except InputError:    # a log of something else next to the dump: the step will do
            strain = None
    if strain is None:
        return f"step {step}"
    return rf"$\varepsilon^m/\varepsilon_c$ = {strain:.2f} (step {step})"


def read_atoms(atom_dump, color="", step=None, log=None):
    """One snapshot (default the last) of an atom dump (columns x y; type if it has it), with
    the per-atom column `color`; the time from `log` (or the dump's folder)."""
    if log is not None:
        sample.check_same_run([("", atom_dump), ("--log", log)])
        sample.check_log_fits_dump("--log", log, atom_dump)
    snapshot = dump.snapshot_at(atom_dump, step)
    timestep = snapshot[0]
    by_type = not color and "type" in snapshot[1]
    atom = columns(atom_dump, snapshot, ["x", "y"] + ([color] if color else [])
                   + (["type"] if by_type else []))
    return Atoms(pathlib.Path(atom_dump).name, timestep, atom["x"], atom["y"], color,
                 atom[color] if color else None, atom["type"] if by_type else None,
                 when(timestep, log, atom_dump))


def read_cracks(atom_dump, crack_dump, bond_dump, step=None, profile=None, log=None,
                types=FLAGSHIP, through=False):
    """The broken springs of one timestep (default the atom dump's last) from the deck's atom,
    crack and bond dumps, with the profile's relief bands and (through) the through-bands.
    The files must be of one run: their folders' logs (or records), the dumps' boxes at the
    step, the atoms the dumps name, the broken springs of the crack and the bond dump, and the
    profile's extent are compared, and a file of another run is an InputError saying what
    differs. types: the deck's lattice.BondTypes."""
    files = [("", atom_dump), ("--cracks", crack_dump), ("--bonds", bond_dump)]
    files += [("--profile", profile)] if profile else []
    files += [("--log", log)] if log is not None else []
    sample.check_same_run(files)
    if log is not None:
        sample.check_log_fits_dump("--log", log, atom_dump)
    atoms, atom_box = dump.snapshot_at(atom_dump, step, box=True)
    timestep = atoms[0]
    crack_snapshot, crack_box = dump.snapshot_at(crack_dump, timestep, box=True)
    bond_snapshot, bond_box = dump.snapshot_at(bond_dump, timestep, box=True)
    dump.check_boxes(timestep, [(atom_dump, atom_box), (crack_dump, crack_box),
                                (bond_dump, bond_box)])
    atom = columns(atom_dump, atoms, ["id", "x", "y"])
    positions = dump.positions_by_id(atom)
    bond = columns(bond_dump, bond_snapshot, ["batom1", "batom2", "btype"])
    crack = columns(crack_dump, crack_snapshot, ["atom1", "atom2", "crack", "segmentation"])
    pairs = np.column_stack([bond["batom1"], bond["batom2"]]).astype(int)
    crack_pairs = np.column_stack([crack["atom1"], crack["atom2"]]).astype(int)
    dump.check_atoms(positions, pairs, atom_dump, bond_dump, timestep)
    dump.check_atoms(positions, crack_pairs, atom_dump, crack_dump, timestep)
    found, spacing, ply = broken_springs(positions, crack, bond, types)    # checks the types
    check_cracks_are_the_bonds(crack_dump, bond_dump, timestep, crack_pairs, pairs,
                               bond["btype"].astype(int), types)
    ids = atom["id"].astype(int)
    fibres = ply[ids]
    bands = None
    if profile:
        extent = (float(atom["x"][fibres].min()), float(atom["x"][fibres].max()))
        bands = relief_bands(profile, timestep, extent, spacing)
    found_bands = (through_bands.find(positions, pairs, bond["btype"].astype(int), types)
                   if through else None)
    return Cracks(timestep, positions, ids, atom["x"], atom["y"], ply, spacing, found, bands,
                  found_bands, when(timestep, log, atom_dump))
