"""Quasi-static reference for the dynamics of examples/pyrolysis/in.pyrolysis (docs/quasistatic.md).

The same lattice, springs, thresholds and bars as a run of the deck, held in mechanical
equilibrium at every matrix strain eps: central-force springs with geometrically exact lengths
(Newton iterations on scipy.sparse matrices), the most overloaded spring (largest tension over
threshold, above 1) broken alone and the lattice re-equilibrated at the same strain while any
spring is overloaded (an avalanche), then eps raised exactly to where the next spring reaches its
threshold (predicted from du/deps of the factorised matrix, then confirmed; no break is skipped).
It is the limit a slow, damped dynamic run approaches.

Degrees of freedom: x and y of every ply fibre (atom type 1); one y translation per moving bar
(types 3 top, 4 left, 5 right, as the deck's fix aveforce + setforce: x held, net y force zero);
the bottom bar (type 2) is fixed.
"""
import csv
import math
import pathlib
import sys
import time
from dataclasses import dataclass, field

import numpy as np
from scipy.sparse import coo_matrix, identity
from scipy.sparse.linalg import splu

from .. import InputError
from ..io import datafile, dump, logfile
from ..io.dump import columns
from ..io.lattice import (BOTTOM_BAR, FLAGSHIP, FLAGSHIP_ATOMS, INTERFACE, INTERFACE_BROKEN,
                          LEFT_BAR, MATRIX, MATRIX_BROKEN, PLY, RIGHT_BAR, TOP_BAR)
from ..io.text import read_lines
from ..runs import sample

MOVING_BARS = FLAGSHIP_ATOMS.moving
ROW = math.sqrt(3.0) / 2.0

ATOM_DUMP, BOND_DUMP = "dump.pyrolysis.atoms", "dump.pyrolysis.bonds"
SPRING_DUMP, DATA_FILE = "dump.pyrolysis.springs", "pyrolysis.final.data"
TABLE, BREAKS = "quasistatic.log", "quasistatic.breaks.csv"
QS_ATOM_DUMP, QS_BOND_DUMP = "dump.quasistatic.atoms", "dump.quasistatic.bonds"

# a spring within this fraction of its threshold breaks: the strain search lands on the threshold
# to this accuracy (Newton's forces are ~1e-13 k r0, far below)
LOAD_TOL = 1e-9
# Newton on the positions: the residual force, in units of the stiffest spring's k r0
FORCE_TOL = 1e-13
# keeps the matrix regular for fibres no spring holds any more (a fragment cut free, a fibre on
# one slack spring): 1e-10 of the stiffest spring, far below any mode of a held lattice
REGULARISATION = 1e-10
# a kept factorisation (modified Newton) must shrink the residual at least this much per solve
CONTRACTION = 0.25
# springs broken since the last factorisation that the Woodbury identity takes out of it before
# the matrix is factorised anew (a solve then costs one sparse solve and a dense n x rank product)
MAX_RANK = 64
MAX_NEWTON = 60
MAX_SEARCH = 200


def rest_length(r0, rcore, eps):
    """The paper's rest-length law l0 = 2 r_f + (s - 2 r_f)(1 - eps^m) (Eq. Kantenlange2; rcore =
    2 r_f), for numbers and arrays alike."""
    return rcore + (r0 - rcore) * (1.0 - eps)


@dataclass(frozen=True)
class Spring:
    """bond_coeff T spring k F0 m r0 rcore broken Tb (docs/bond_spring_weibull.rst)."""
    k: float
    F0: float
    m: float
    r0: float
    rcore: float
    broken: int

    def rest_length(self, eps):
        return rest_length(self.r0, self.rcore, eps)


@dataclass(frozen=True)
class Contact:
    """bond_coeff T contact kc d: F = kc (d - r) for r < d, repulsive only."""
    kc: float
    d: float


@dataclass
class Scene:
    """What the solver needs of a run: atoms (IDs, types, positions at zero strain), bonds (pairs
    of atom indices, types, thresholds F_d; inf = never breaks) and the laws of the bond types."""
    ids: np.ndarray
    kinds: np.ndarray
    positions: np.ndarray
    pairs: np.ndarray
    types: np.ndarray
    thresholds: np.ndarray
    laws: dict
    box: list = field(default_factory=list)     # the atom dump's BOX BOUNDS lines, for our dumps
    atom_types: object = FLAGSHIP_ATOMS          # lattice.AtomTypes: which kind is ply and bars
    bond_types: object = FLAGSHIP                # lattice.BondTypes: matrix and interface springs


# ---------------------------------------------------------------------------------------------
# reading a run of the deck

def parse_bond_coeffs(path):
    """{type: Spring or Contact} from the Bond Coeffs section of a data file (write_data)."""
    laws = {int(words[0]): parse_law(path, number, words)
            for number, words in datafile.DataFile(path).section("Bond Coeffs")}
    if not laws:
        raise InputError(f"{path}: the Bond Coeffs section is empty")
    return laws


def parse_law(path, number, words):
    try:
        if words[1] == "spring" and words[7] == "broken":
            return Spring(*map(float, words[2:7]), broken=int(words[8]))
        if words[1] == "contact":
            return Contact(float(words[2]), float(words[3]))
    except (IndexError, ValueError):
        pass
    raise InputError(f"{path}:{number}: not a spring/weibull coefficient line: {' '.join(words)}")


def snap_to_lattice(positions):
    """The ideal lattice sites behind printed positions: the deck's step-0 frame is the lattice
    as create_atoms made it, and the dump keeps 10 digits (6 with %g, an error of up to 5e-5 at
    y = 16, a prestress of k times that, as large as the weakest thresholds). Rows along x (x
    in halves, y in rows of sqrt(3)/2) or along y; positions that fit neither are returned as
    they are. Returns (positions, largest correction)."""
    for grid in ((0.5, ROW), (ROW, 0.5)):
        snapped = np.round(positions / grid) * grid
        correction = np.abs(snapped - positions)
        if np.all(correction <= 1e-5 * np.maximum(1.0, np.abs(positions))):
            return snapped, float(correction.max(initial=0.0))
    return positions, 0.0


def read_scene(atom_dump, spring_dump, data, atom_types=FLAGSHIP_ATOMS, bond_types=FLAGSHIP):
    """The scene of a run from the step-0 frames of its atom dump (id type x y) and spring dump
    (batom1 batom2 btype threshold: every bond and its F_d) and the Bond Coeffs of its data
    file; atom_types and bond_types (lattice.AtomTypes, BondTypes) say which types are what.
    Returns (scene, the largest correction that put positions on the lattice's sites)."""
    atom_frame = frame_at(atom_dump, 0)
    atoms = dump.parse(atom_dump, atom_frame)
    bonds = dump.parse(spring_dump, frame_at(spring_dump, 0))
    atom = columns(atom_dump, atoms, ["id", "type", "x", "y"])
    bond = columns(spring_dump, bonds, ["batom1", "batom2", "btype", "threshold"])
    laws = parse_bond_coeffs(data)
    ids = atom["id"].astype(int)
    kinds = atom["type"].astype(int)
    unknown = sorted(set(kinds) - set(atom_types.all))
    if unknown:
        raise InputError(f"{atom_dump}: atom type {unknown[0]}: the types are "
                         f"{atom_types.describe()} (another deck's: --atom-types)")
    if atom_types.bottom not in kinds:
        raise InputError(f"{atom_dump}: no atom of type {atom_types.bottom} (the fixed bottom "
                         "bar): a dump of a deck from before the bar types? (another deck's "
                         "types: --atom-types)")
    positions, snapped = snap_to_lattice(np.column_stack([atom["x"], atom["y"]]))
    index = np.full(ids.max() + 1, -1)
    index[ids] = np.arange(len(ids))
    tags = np.column_stack([bond["batom1"], bond["batom2"]]).astype(int)
    if len(tags) == 0:
        raise InputError(f"{spring_dump}: no bonds at step 0")
    if tags.max() >= len(index) or np.any(index[tags] < 0):
        raise InputError(f"{spring_dump}: bonds of atoms that are not in {atom_dump}")
    types = bond["btype"].astype(int)
    missing = sorted(set(types) - set(laws))
    if missing:
        raise InputError(f"{data}: no Bond Coeffs line for bond type {missing[0]} of {spring_dump}")
    for option, pairs in (("--matrix", bond_types.matrix), ("--interface", bond_types.interface)):
        for intact, broken in pairs:
            law = laws.get(intact)
            if not (isinstance(law, Spring) and law.broken == broken):
                raise InputError(f"{data}: bond type {intact} is no spring that breaks into "
                                 f"{broken} ({option} {intact}:{broken}; the types: "
                                 f"{bond_types.describe()})")
    if "l0" in bonds[1]:
        check_rest_lengths(spring_dump, types, bonds[2][:, bonds[1].index("l0")], laws)
    # compute bond/local gives 0 for a contact's threshold: it has none
    thresholds = np.where(bond["threshold"] > 0, bond["threshold"], np.inf)
    _, lines, header = atom_frame
    box = [line for line in lines[:header] if line.startswith("ITEM: BOX BOUNDS")]
    box = lines[lines.index(box[0]):header] if box else []
    scene = Scene(ids, kinds, positions, index[tags], types, thresholds, laws, box, atom_types,
                  bond_types)
    return scene, snapped


def frame_at(path, step):
    """The snapshot of dump.split() at `step`; InputError if the dump lacks it."""
    for frame in dump.split(path, truncated_ok=True):
        if frame[0] == step:
            return frame
    raise InputError(f"{path}: no snapshot at step {step}")


def check_rest_lengths(bond_dump, types, l0, laws):
    """The dump's step-0 rest lengths are the data file's r0 (d for contacts): the files are of
    one run."""
    for t in set(types):
        law = laws[t]
        expected = law.r0 if isinstance(law, Spring) else law.d
        got = l0[types == t]
        if np.any(np.abs(got - expected) > 1e-5 * expected):
            raise InputError(f"{bond_dump}: step-0 rest length {got[0]:g} of bond type {t} is not "
                             f"the data file's {expected:g}: files of different runs?")


@dataclass
class Schedule:
    """The deck's loading, eps = eps_max step / steps."""
    eps_max: float
    steps: int

    def eps(self, step):
        return self.eps_max * step / self.steps

    def step(self, eps):
        return int(round(eps * self.steps / self.eps_max))


def read_schedule(log, eps_max=None, steps=None):
    """The loading of a run from its log: steps from the deck's echoed `run N upto`, eps_max
    from the thermo column eps (eps / Step of the rows); the options override. Also the log's
    thermo steps (empty without a log)."""
    table = {}
    if log is not None:
        is_file = pathlib.Path(log).is_file()
        table = logfile.read_record([log]) if is_file else sample.read_record(log)
    if steps is None and log is not None:
        steps = run_length(log, table)
    if eps_max is None and table:
        if "eps" not in table:
            raise InputError(f"{log}: no thermo column eps (give --eps-max)")
        rows = [(s, e) for s, e in zip(table["Step"], table["eps"]) if s > 0]
        if rows and steps:
            eps_max = rows[-1][1] * steps / rows[-1][0]
    if eps_max is None or not steps:
        raise InputError("the loading is unknown: give the run's log, or --eps-max and --steps")
    if eps_max <= 0:
        raise InputError(f"--eps-max must be above 0, not {eps_max:g}")
    return Schedule(eps_max, int(steps)), [int(s) for s in table.get("Step", [])]


def run_length(log, table):
    """N of the deck's `run N upto` as LAMMPS echoes it (the first log of a sample folder), else
    the last thermo step."""
    path = pathlib.Path(log)
    first = path if path.is_file() else path / sample.FIRST_LOG
    if first.is_file():
        for line in reversed(read_lines(first)):
            words = line.split()
            if len(words) >= 2 and words[0] == "run" and words[1].isdigit():
                return int(words[1])
    return int(table["Step"][-1]) if table.get("Step") else None


# ---------------------------------------------------------------------------------------------
# the mechanics


def dof_map(kinds, atom_types=FLAGSHIP_ATOMS):
    """(n, 2) index of the unknown each atom coordinate follows, -1 where it is held: x and y of
    every ply fibre, one y per moving bar (its atoms translate together), nothing for the
    bottom bar and the bars' x."""
    dofs = np.full((len(kinds), 2), -1)
    ply = np.flatnonzero(kinds == atom_types.ply)
    dofs[ply] = np.arange(2 * len(ply)).reshape(-1, 2)
    count = 2 * len(ply)
    for bar in atom_types.moving:
        members = kinds == bar
        if members.any():
            dofs[members, 1] = count
            count += 1
    return dofs, count


@dataclass
class BondState:
    vector: np.ndarray      # (nb, 2) from atom a to atom b
    length: np.ndarray
    normal: np.ndarray
    tension: np.ndarray     # > 0 pulls the atoms together; a contact's is kc (r - d) <= 0
    axial: np.ndarray       # d tension / d length
    active: np.ndarray      # contacts that push


class Lattice:
    """The scene as arrays: unknowns, and for every bond its spring law (the law it broke from,
    for a broken one) and its contact law (the one it becomes)."""

    def __init__(self, scene):
        self.scene = scene
        self.dofs, self.ndof = dof_map(scene.kinds, scene.atom_types)
        a, b = scene.pairs[:, 0], scene.pairs[:, 1]
        self.a, self.b = a, b
        self.base = scene.positions[b] - scene.positions[a]
        self.bond_dofs = np.column_stack([self.dofs[a], self.dofs[b]])
        spring_of = {law.broken: t for t, law in scene.laws.items() if isinstance(law, Spring)}
        self.spring_type = np.array([t if isinstance(scene.laws[t], Spring) else spring_of.get(t, 0)
                                     for t in scene.types])
        if np.any(self.spring_type == 0):
            raise InputError(f"bond type {scene.types[self.spring_type == 0][0]} is a contact "
                             "that no spring type breaks into")
        springs = [scene.laws[t] for t in self.spring_type]
        contacts = [scene.laws[law.broken] for law in springs]
        if not all(isinstance(c, Contact) for c in contacts):
            raise InputError("a spring type's broken type is not a contact type")
        self.k = np.array([s.k for s in springs])
        self.r0 = np.array([s.r0 for s in springs])
        self.rcore = np.array([s.rcore for s in springs])
        self.kc = np.array([c.kc for c in contacts])
        self.d = np.array([c.d for c in contacts])
        self.broken_type = np.array([s.broken for s in springs])
        self.thresholds = scene.thresholds
        self.intact0 = np.array([isinstance(scene.laws[t], Spring) for t in scene.types])
        self.stiffest = max(self.k.max(), self.kc.max()) * max(self.r0.max(), self.d.max())
        self.matrix = np.isin(self.spring_type, scene.bond_types.matrix_intact)
        self.interface = np.isin(self.spring_type, scene.bond_types.interface_intact)

    def displacements(self, q):
        u = np.zeros(self.dofs.shape)
        held = self.dofs < 0
        u[~held] = q[self.dofs[~held]]
        return u

    def bonds_at(self, q, eps, intact):
        u = self.displacements(q)
        vector = self.base + u[self.b] - u[self.a]
        length = np.hypot(vector[:, 0], vector[:, 1])
        normal = vector / length[:, None]
        rest = rest_length(self.r0, self.rcore, eps)
        active = ~intact & (length < self.d)
        tension = np.where(intact, self.k * (length - rest),
                           np.where(active, self.kc * (length - self.d), 0.0))
        axial = np.where(intact, self.k, np.where(active, self.kc, 0.0))
        return BondState(vector, length, normal, tension, axial, active)

    def energy(self, q, eps, intact):
        """1/2 k (r - l0)^2 per intact spring, 1/2 kc (d - r)^2 per pushing contact: both are
        1/2 tension^2 / axial."""
        state = self.bonds_at(q, eps, intact)
        pushing = state.axial > 0
        return 0.5 * float(np.sum(state.tension[pushing] ** 2 / state.axial[pushing]))

    def gather(self, per_bond):
        """Sum of per-bond (force on a, force on b = minus it) onto the unknowns."""
        pair = np.concatenate([per_bond, -per_bond], axis=1)
        kept = self.bond_dofs >= 0
        return np.bincount(self.bond_dofs[kept], weights=pair[kept], minlength=self.ndof)

    def forces(self, state):
        """Forces on the unknowns (zero at equilibrium): a spring in tension pulls a toward b."""
        return self.gather(state.tension[:, None] * state.normal)

    def strain_forces(self, state, intact):
        """d forces / d eps at fixed positions: the rest length shrinks by (r0 - rcore) per
        unit strain, so an intact spring's tension grows by k (r0 - rcore)."""
        rate = np.where(intact, self.k * (self.r0 - self.rcore), 0.0)
        return self.gather(rate[:, None] * state.normal)

    def atom_forces(self, state):
        """(n, 2) force on every atom, bars and held coordinates included (the reactions)."""
        force = state.tension[:, None] * state.normal
        total = np.zeros(self.dofs.shape)
        np.add.at(total, self.a, force)
        np.add.at(total, self.b, -force)
        return total

    def stiffness(self, state):
        """The Hessian of the energy in the unknowns (csc), regularised: per bond the 2x2 block
        axial n n^T + (tension / r)(1 - n n^T) at [a a], [b b] and its negative at [a b]."""
        n = state.normal
        outer = n[:, :, None] * n[:, None, :]
        geometric = (state.tension / state.length)[:, None, None] * (np.eye(2) - outer)
        block = state.axial[:, None, None] * outer + geometric
        full = np.empty((len(block), 4, 4))
        full[:, :2, :2] = full[:, 2:, 2:] = block
        full[:, :2, 2:] = full[:, 2:, :2] = -block
        rows = np.broadcast_to(self.bond_dofs[:, :, None], full.shape)
        cols = np.broadcast_to(self.bond_dofs[:, None, :], full.shape)
        kept = (rows >= 0) & (cols >= 0)
        matrix = coo_matrix((full[kept], (rows[kept], cols[kept])), shape=(self.ndof, self.ndof))
        return (matrix + REGULARISATION * self.stiffest * identity(self.ndof)).tocsc()

    def axial_column(self, bond, normal):
        """(unknowns, values) of the vector v of a bond's axial stiffness k v v^T."""
        n = normal
        dofs = self.bond_dofs[bond]
        values = np.concatenate([n, -n])
        return dofs[dofs >= 0], values[dofs >= 0]

    def positions(self, q):
        return self.scene.positions + self.displacements(q)

    def bond_types(self, intact):
        return np.where(intact, self.spring_type, self.broken_type)


# ---------------------------------------------------------------------------------------------
# the quasi-static solver

@dataclass
class Break:
    order: int
    atom1: int
    atom2: int
    type: int           # the spring type that broke
    eps: float
    avalanche: int      # breaks of one avalanche share the number (and eps)
    load: float         # tension / threshold at the break (1 within LOAD_TOL: an avalanche's first)


class Factor:
    """The factorised Hessian of one state, less the axial stiffness of the springs broken since
    (A - sum k v v^T), solved by the Woodbury identity: x = y - W C (1 + V^T W C)^-1 V^T y with
    y = A^-1 b, W = A^-1 V, C = diag(-k). A break then costs one sparse solve, not a
    factorisation; what it leaves out (the broken springs' geometric stiffness, the lattice's
    deformation since) modified Newton absorbs."""

    def __init__(self, matrix):
        self.lu = splu(matrix, permc_spec="MMD_AT_PLUS_A")
        self.ndof = matrix.shape[0]
        self.columns, self.coefficients = [], []
        self.V, self.W, self.capacitance = None, np.zeros((self.ndof, 0)), None
        self.solves = 0

    @property
    def rank(self):
        return len(self.coefficients)

    def remove(self, dofs, values, stiffness):
        column = np.zeros(self.ndof)
        column[dofs] = values
        self.columns.append((dofs, values))
        self.coefficients.append(-stiffness)
        self.W = np.column_stack([self.W, self.lu.solve(column)])
        self.solves += 1
        rows = np.concatenate([d for d, _ in self.columns])
        cols = np.concatenate([np.full(len(d), i) for i, (d, _) in enumerate(self.columns)])
        vals = np.concatenate([v for _, v in self.columns])
        self.V = coo_matrix((vals, (rows, cols)), shape=(self.ndof, self.rank)).tocsr()
        coefficients = np.array(self.coefficients)
        self.capacitance = np.eye(self.rank) + (self.V.T @ self.W) * coefficients

    def solve(self, rhs):
        y = self.lu.solve(rhs)
        self.solves += 1
        if self.rank:
            z = np.linalg.solve(self.capacitance, self.V.T @ y)
            y = y - self.W @ (np.array(self.coefficients) * z)
        return y


class QuasiStatic:
    """Equilibrium of a lattice at a strain, breaking and the strain search; counts its work."""

    def __init__(self, lattice):
        self.lattice = lattice
        self.q = np.zeros(lattice.ndof)
        self.eps = 0.0
        self.intact = lattice.intact0.copy()
        self.factor = None
        self.breaks = []
        self.avalanches = 0
        self.factorizations = 0
        self.retired_solves = 0
        self.force_tol = FORCE_TOL * lattice.stiffest
        self.state = lattice.bonds_at(self.q, self.eps, self.intact)
        self.tangent = None     # (eps, q, dq/deps) of the last strain-rate solve

    # equilibrium ---------------------------------------------------------------------------

    @property
    def solves(self):
        """Sparse triangular solves so far (factorisations are counted apart)."""
        return self.retired_solves + (self.factor.solves if self.factor else 0)

    def refactor(self):
        self.drop_factor()
        self.factor = Factor(self.lattice.stiffness(self.state))
        self.factorizations += 1

    def drop_factor(self):
        if self.factor is not None:
            self.retired_solves += self.factor.solves
        self.factor = None

    def solve(self, rhs):
        if self.factor is None:
            self.refactor()
        return self.factor.solve(rhs)

    def residual(self):
        return self.lattice.forces(self.state)

    def relax(self, eps):
        """Newton iterations to equilibrium at eps, keeping a factorisation while it contracts
        the residual (modified Newton), refactorising when it does not."""
        self.eps = eps
        self.state = self.lattice.bonds_at(self.q, eps, self.intact)
        residual = self.residual()
        size = np.abs(residual).max(initial=0.0)
        for _ in range(MAX_NEWTON):
            if size <= self.force_tol:
                return
            self.q += self.solve(residual)
            self.state = self.lattice.bonds_at(self.q, eps, self.intact)
            residual = self.residual()
            size, previous = np.abs(residual).max(initial=0.0), size
            if size > CONTRACTION * previous:
                self.drop_factor()
        raise InputError(f"no equilibrium at eps = {eps:.10g} after {MAX_NEWTON} Newton "
                         f"iterations (residual force {size:.3g})")

    def strain_rate(self):
        """dq/deps at the current state (K dq = df/deps), from the factorised matrix."""
        return self.solve(self.lattice.strain_forces(self.state, self.intact))

    # breaking -------------------------------------------------------------------------------

    def loads(self):
        """tension / threshold of every bond (0 for broken ones and compressed springs)."""
        load = np.where(self.intact, self.state.tension / self.lattice.thresholds, 0.0)
        return np.maximum(load, 0.0)

    def avalanche(self):
        """Break the most overloaded spring, re-equilibrate at the same strain, while any spring
        is at or above its threshold. Returns how many broke."""
        count = 0
        while True:
            load = self.loads()
            worst = int(np.argmax(load)) if len(load) else 0
            if not len(load) or load[worst] < 1.0 - LOAD_TOL:
                break
            if count == 0:
                self.avalanches += 1
            self.record_break(worst, load[worst])
            self.take_out(worst)
            self.relax(self.eps)
            count += 1
        return count

    def take_out(self, bond):
        """Break a spring: out of the factorised matrix by a rank-one update while few are."""
        self.intact[bond] = False
        if self.factor is None or self.factor.rank >= MAX_RANK:
            self.drop_factor()
            return
        dofs, values = self.lattice.axial_column(bond, self.state.normal[bond])
        if len(dofs):
            self.factor.remove(dofs, values, self.lattice.k[bond])

    def record_break(self, bond, load):
        ids = self.lattice.scene.ids
        a, b = sorted((int(ids[self.lattice.a[bond]]), int(ids[self.lattice.b[bond]])))
        self.breaks.append(Break(len(self.breaks) + 1, a, b, int(self.lattice.spring_type[bond]),
                                 self.eps, self.avalanches, float(load)))

    # the strain search ----------------------------------------------------------------------

    def first_crossing(self, limit):
        """The strain where the first intact spring reaches its threshold, extrapolating the
        tensions linearly in eps from the current state (dT/deps = k (n . d(u_b - u_a)/deps +
        r0 - rcore)); it lies below the current strain when a spring is already overloaded.
        `limit` when no spring's tension grows toward its threshold before it."""
        lattice, state = self.lattice, self.state
        self.tangent = (self.eps, self.q.copy(), self.strain_rate())
        rate = lattice.displacements(self.tangent[2])
        stretch_rate = np.einsum("ij,ij->i", state.normal, rate[lattice.b] - rate[lattice.a])
        slope = lattice.k * (stretch_rate + lattice.r0 - lattice.rcore)
        rising = self.intact & np.isfinite(lattice.thresholds) & (slope > 0)
        crossings = self.eps + (lattice.thresholds[rising] - state.tension[rising]) / slope[rising]
        return min(float(crossings.min(initial=np.inf)), limit)

    def raise_strain(self, stop):
        """From an equilibrium with every spring below its threshold, raise eps to the first
        strain where one reaches it (within LOAD_TOL), or to `stop`. Each try is confirmed by a
        full equilibrium; an overshoot brackets the crossing from above and the next try comes
        from the tensions there. A contact that starts or stops pushing within the step changes
        the tensions' slopes, so such a step is halved until the switch is bracketed to
        round-off: no spring passes its threshold unseen between two solved strains (up to the
        curvature of the geometric nonlinearity within one step, docs/quasistatic.md). A bracket
        closed to round-off (a switch, or an equilibrium that jumps) ends at its upper end."""
        low, high, bracketed = self.eps, stop, False
        low_active = self.state.active.copy()
        high_active = None      # the active set at high when a contact switch set it
        closed = 1e-12 * max(abs(stop), 1e-3)
        target = self.first_crossing(stop)
        for _ in range(MAX_SEARCH):
            if bracketed and high - low <= closed:
                target = high
            elif not (low < target <= high) or (bracketed and target == high):
                target = 0.5 * (low + high)
            self.predict(target)
            self.relax(target)
            if target == high and bracketed:
                return target
            peak = self.loads().max(initial=0.0)
            switched = self.contacts_switched(low_active)
            if peak > 1.0 + LOAD_TOL or switched:
                high, bracketed = target, True
                by_switch = switched and peak <= 1.0 + LOAD_TOL
                high_active = self.state.active.copy() if by_switch else None
                target = 0.5 * (low + high) if switched else self.first_crossing(high)
            elif peak >= 1.0 - LOAD_TOL or target == stop:
                return target
            else:
                low, low_active = target, self.state.active.copy()
                if high_active is not None and np.array_equal(low_active, high_active):
                    # the switch that bracketed the step happened below: the bracket is gone
                    high, bracketed, high_active = stop, False, None
                target = self.first_crossing(high)
        raise InputError(f"the strain search from eps = {low:.10g} did not converge")

    def contacts_switched(self, before):
        """Whether a contact started or stopped pushing since the active set `before`, leaving
        out those at the switch (|r - d| within 1e-9 d), where both give no force: a contact
        resting there would otherwise split every step."""
        state, d = self.state, self.lattice.d
        at_switch = np.abs(state.length - d) <= 1e-9 * d
        return bool(np.any((state.active != before) & ~at_switch))

    def predict(self, eps):
        """Start Newton at eps from the tangent of the last strain-rate solve: it then has only
        the nonlinearity to remove."""
        if self.tangent is not None:
            start, q, rate = self.tangent
            self.q = q + rate * (eps - start)

    def run(self, stops, on_stop=None):
        """Load through the ascending strains `stops`; on_stop(self) at each, after its
        avalanches."""
        self.relax(self.eps)
        for stop in stops:
            while True:
                self.avalanche()
                if self.eps >= stop:
                    break
                self.raise_strain(stop)
            if on_stop:
                on_stop(self)
        return self.breaks

    # what a stop reports --------------------------------------------------------------------

    def counts(self):
        lattice = self.lattice
        broken = int(np.sum(lattice.matrix & ~self.intact))
        return {"broken": broken, "broken/bonds": broken / max(1, int(lattice.matrix.sum())),
                "delaminated": int(np.sum(lattice.interface & ~self.intact))}


# ---------------------------------------------------------------------------------------------
# breaks, broken sets and comparisons

BREAK_COLUMNS = ["order", "atom1", "atom2", "type", "eps", "avalanche", "load"]


def write_breaks(path, breaks):
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(BREAK_COLUMNS)
        for b in breaks:
            writer.writerow([b.order, b.atom1, b.atom2, b.type, repr(b.eps), b.avalanche,
                             f"{b.load:.12g}"])


def read_breaks(path):
    """[Break] of a file of write_breaks()."""
    lines = read_lines(path)
    if not lines or lines[0].split(",") != BREAK_COLUMNS:
        raise InputError(f"{path}: not a breaks file of pyrocrack quasistatic "
                         f"(header {','.join(BREAK_COLUMNS)})")
    try:
        return [Break(int(o), int(a), int(b), int(t), float(e), int(v), float(s))
                for o, a, b, t, e, v, s in (line.split(",") for line in lines[1:] if line)]
    except ValueError:
        raise InputError(f"{path}: garbled row") from None


def broken_at(breaks, eps, types=FLAGSHIP.matrix_intact):
    """The springs (smaller ID, larger ID) of `types` broken at strain eps: all that broke at
    or below it (an avalanche at eps is complete, as in a dump at that strain)."""
    return {(b.atom1, b.atom2) for b in breaks if b.eps <= eps and b.type in types}


def broken_in_dump(bond_dump, step, broken_type=FLAGSHIP.matrix_broken):
    """The bonds (smaller ID, larger ID) of a bond dump's snapshot at `step` that are broken
    into `broken_type` (a type or several)."""
    return broken_in_frame(bond_dump, frame_at(bond_dump, step), broken_type)


def broken_in_frame(bond_dump, frame, broken_type=FLAGSHIP.matrix_broken):
    bond = columns(bond_dump, dump.parse(bond_dump, frame), ["batom1", "batom2", "btype"])
    pairs = np.sort(np.column_stack([bond["batom1"], bond["batom2"]]).astype(int), axis=1)
    return {tuple(p) for p in pairs[np.isin(bond["btype"].astype(int), broken_type)].tolist()}


def jaccard(first, second):
    """|A and B| / |A or B|; 1 for two empty sets."""
    union = len(first | second)
    return len(first & second) / union if union else 1.0


def compare_with_dynamics(bond_dump, breaks, schedule, types=FLAGSHIP):
    """Per snapshot of a dynamic run's bond dump up to eps_max: (step, eps, broken matrix
    springs of the run, of the quasi-static solution at that eps, Jaccard index of the sets).
    types: the run's lattice.BondTypes."""
    rows = []
    for frame in dump.split(bond_dump, truncated_ok=True):
        eps = schedule.eps(frame[0])
        if eps > schedule.eps_max * (1 + 1e-12):
            continue
        dynamic = broken_in_frame(bond_dump, frame, types.matrix_broken)
        static = broken_at(breaks, eps * (1 + 1e-12), types.matrix_intact)
        rows.append((frame[0], eps, len(dynamic), len(static), jaccard(dynamic, static)))
    return rows


# ---------------------------------------------------------------------------------------------
# dumps in the deck's format

def box_lines(scene):
    """The atom dump's BOX BOUNDS item, or one around the scene (a scene built in Python)."""
    if scene.box:
        return scene.box
    lo, hi = scene.positions.min(axis=0) - 1.5, scene.positions.max(axis=0) + 1.5
    return ["ITEM: BOX BOUNDS ff ff pp", f"{lo[0]:.17g} {hi[0]:.17g}", f"{lo[1]:.17g} {hi[1]:.17g}",
            "-0.5 0.5"]


def write_dump_frames(solver, step, atom_handle, bond_handle, cracks=None):
    """One snapshot of the atoms (id type x y [crack]) and of every bond (batom1 batom2 btype)
    at the solver's state, as the deck's dumps (positions at full precision)."""
    lattice, scene = solver.lattice, solver.lattice.scene
    box = box_lines(scene)
    xy = lattice.positions(solver.q)
    names = "id type x y" + (" crack" if cracks is not None else "")
    atom_handle.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(scene.ids)}\n")
    atom_handle.write("\n".join(box) + f"\nITEM: ATOMS {names}\n")
    for i, t, (x, y) in zip(scene.ids, scene.kinds, xy):
        extra = f" {cracks.get(int(i), 0):.17g}" if cracks is not None else ""
        atom_handle.write(f"{i} {t} {x:.17g} {y:.17g}{extra}\n")
    types = lattice.bond_types(solver.intact)
    bond_handle.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ENTRIES\n{len(types)}\n")
    bond_handle.write("\n".join(box) + "\nITEM: ENTRIES batom1 batom2 btype\n")
    for (a, b), t in zip(scene.pairs, types):
        bond_handle.write(f"{scene.ids[a]} {scene.ids[b]} {t}\n")


def eps_c(scene):
    """The deck's strain scale F0 Gamma(1 + 1/m) / (k (r0 - rcore)) of the matrix springs."""
    law = scene.laws.get(scene.bond_types.matrix_intact[0])
    if not isinstance(law, Spring):
        return float("nan")
    return law.F0 * math.gamma(1.0 + 1.0 / law.m) / (law.k * (law.r0 - law.rcore))


# ---------------------------------------------------------------------------------------------
# the command

TABLE_COLUMNS = ["Step", "eps", "eps/eps_c", "broken", "broken/bonds", "delaminated", "breaks",
                 "avalanches", "factorizations", "solves", "wall"]
# with a crack analysis (run_command's crack_analysis): Nseg by relief, as the deck's Nseg;
# Nseg_rule by the paper's cluster rule; load as the deck's
CRACK_COLUMNS = ["broken_reach", "cracks", "Nseg", "Nseg_t/l", "Nseg_rule", "load"]


def table_steps(schedule, log_steps, rows):
    """The steps of the table's rows: the log's thermo steps, or `rows` + 1 evenly spaced ones."""
    if rows is None and log_steps:
        steps = [s for s in log_steps if s <= schedule.steps]
    else:
        rows = rows or 100
        steps = [int(round(schedule.steps * i / rows)) for i in range(rows + 1)]
    return sorted(set(steps) | {0, schedule.steps})


def run_command(folder, out=None, atoms=None, springs=None, bonds=None, data=None, log=None,
                eps_max=None, steps=None, rows=None, dumps=False, crack_analysis=None,
                report=print, atom_types=FLAGSHIP_ATOMS, bond_types=FLAGSHIP, progress_file=None):
    """pyrocrack quasistatic: solve a run's scene, write the table, the breaks and (with dumps)
    the deck's dumps of the quasi-static states; report a summary and the comparison with the
    run's bond dump. atom_types, bond_types: the run's (lattice.AtomTypes, BondTypes). A progress
    bar over the stops (the breaks so far) goes to progress_file (default stderr) when that is a
    terminal. crack_analysis(solver) -> {"vector": ..., "peratom": ...}, when given (the tests'
    oracle, oracles.crack_reference.analyse_state), adds CRACK_COLUMNS to the table and the crack
    IDs to the dumps (the deck in the limit, -var integrator quasistatic, has them from its
    computes). Returns the solver."""
    folder = pathlib.Path(folder)
    out = pathlib.Path(out) if out else folder
    given = {"--atoms": (atoms, ATOM_DUMP), "--springs": (springs, SPRING_DUMP),
             "--bonds": (bonds, BOND_DUMP), "--data": (data, DATA_FILE)}
    for option, (path, name) in given.items():
        if path is None and not (folder / name).is_file():
            # a deck other than the flagship names its outputs otherwise
            raise InputError(f"{folder / name}: no such file (the flagship deck's name for it; "
                             f"give the run's own with {option})")
        if path is not None and not pathlib.Path(path).is_file():
            raise InputError(f"{path}: no such file")
    atoms, springs, bonds, data = (pathlib.Path(p) if p else folder / name
                                   for p, name in given.values())
    if log is None and ((folder / sample.FIRST_LOG).is_file()):
        log = folder
    elif log is not None:
        # another run's log gave another loading and table steps without a word (issue 28)
        if not pathlib.Path(log).exists():
            raise InputError(f"--log {log}: no such file or folder")
        sample.check_same_run([("", folder), ("--log", log)])
        sample.check_log_fits_dump("--log", log, atoms)
    schedule, log_steps = read_schedule(log, eps_max, steps)
    scene, snapped = read_scene(atoms, springs, data, atom_types, bond_types)
    if snapped > 1e-7:
        report(f"{atoms}: positions up to {snapped:.2g} off the lattice's sites (printed with few "
               "digits?): put on them")
    lattice = Lattice(scene)
    solver = QuasiStatic(lattice)
    row_steps = table_steps(schedule, log_steps, rows)
    dynamic_steps = [frame[0] for frame in dump.split(bonds, truncated_ok=True)]
    dump_steps = set(s for s in dynamic_steps if s <= schedule.steps) if dumps else set()
    stops = sorted(set(row_steps) | dump_steps)
    out.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    table = open(out / TABLE, "w")
    atom_handle = open(out / QS_ATOM_DUMP, "w") if dumps else None
    bond_handle = open(out / QS_BOND_DUMP, "w") if dumps else None
    scale = eps_c(scene)
    table.write(f"# pyrocrack quasistatic {folder}: eps_max {schedule.eps_max:.10g} over "
                f"{schedule.steps} steps, eps_c {scale:.10g}\n")
    header = TABLE_COLUMNS + (CRACK_COLUMNS if crack_analysis else [])
    table.write(" ".join(header) + "\n")
    row_set = set(row_steps)
    from tqdm import tqdm

    bar = tqdm(total=len(stops), desc="quasistatic", unit="stop", leave=False, disable=None,
               file=progress_file or sys.stderr, dynamic_ncols=True)

    def on_stop(solver):
        step = schedule.step(solver.eps)
        bar.update(1)
        bar.set_postfix_str(f"step {step}, {len(solver.breaks)} breaks")
        analysis = (crack_analysis(solver) if crack_analysis and (step in row_set or dumps)
                    else None)
        if step in row_set:
            counts = solver.counts()
            values = [step, solver.eps, solver.eps / scale, counts["broken"],
                      counts["broken/bonds"], counts["delaminated"], len(solver.breaks),
                      solver.avalanches,
                      solver.factorizations, solver.solves, time.perf_counter() - start]
            if analysis:
                v = analysis["vector"]
                values += [v["nbroken"], v["ncracks"], v["nseg_relief"], v["seg_density_relief"],
                           v["nseg_cluster"], v["load"]]
            table.write(" ".join(f"{x:.10g}" for x in values) + "\n")
            table.flush()
        if step in dump_steps:
            write_dump_frames(solver, step, atom_handle, bond_handle,
                              analysis["peratom"] if analysis else None)

    try:
        solver.run([schedule.eps(s) for s in stops], on_stop)
    finally:
        bar.close()
        for handle in (table, atom_handle, bond_handle):
            if handle:
                handle.close()
    wall = time.perf_counter() - start
    write_breaks(out / BREAKS, solver.breaks)
    counts = solver.counts()
    report(f"eps {schedule.eps_max:.6g}: {counts['broken']} matrix springs broken "
           f"({counts['broken/bonds']:.4g} of them), {counts['delaminated']} interface springs, "
           f"in {solver.avalanches} avalanches; {solver.factorizations} factorisations, "
           f"{solver.solves} solves, {wall:.3g} s (unknowns {lattice.ndof}, "
           f"bonds {len(scene.types)})")
    report(f"wrote {out / TABLE}, {out / BREAKS}" +
           (f", {out / QS_ATOM_DUMP}, {out / QS_BOND_DUMP}" if dumps else ""))
    rows = compare_with_dynamics(bonds, solver.breaks, schedule, bond_types)
    if len(rows) > 1:
        report("step eps broken_dynamic broken_quasistatic jaccard")
        for step, eps, dynamic, static, index in rows:
            report(f"{step} {eps:.6g} {dynamic} {static} {index:.4f}")
    return solver
