"""pyrocrack quasistatic: the quasi-static reference of the pyrolysis deck, on scenes whose answers
are derived by hand (a chain and a one-row ply between bars, a fibre bundle with load sharing),
against the energy's derivatives, an independent minimiser and a brute-force strain grid, and with
the real LAMMPS against the damped dynamics of the deck (docs/quasistatic.md)."""
import io
import math
import pathlib
import re
import subprocess

import numpy as np
import pytest
from scipy.optimize import minimize

from pyrocrack import cli
from pyrocrack.analysis import cuts
from pyrocrack.analysis import quasistatic as qs

from oracles import crack_reference, scenes
from pyrocrack.io import dump, logfile

TOP = pathlib.Path(__file__).resolve().parents[2]
DECK = TOP / "examples" / "pyrolysis" / "in.pyrolysis"
K, R0, RCORE = 100.0, 1.0, 0.8


def scene(atoms, bonds, laws=None):
    """A Scene from [(atom type, x, y)] and [(bond type, index, index, threshold)]."""
    laws = laws or {1: qs.Spring(K, 0.2, 4, R0, RCORE, 2), 2: qs.Contact(K, RCORE),
                    3: qs.Spring(K, 0.3, 4, R0, RCORE, 4), 4: qs.Contact(K, RCORE)}
    return qs.Scene(np.arange(1, len(atoms) + 1), np.array([a[0] for a in atoms]),
                    np.array([a[1:] for a in atoms], dtype=float),
                    np.array([b[1:3] for b in bonds]), np.array([b[0] for b in bonds]),
                    np.array([b[3] for b in bonds], dtype=float), laws)


def unbreakable(scene):
    scene.thresholds = np.full(len(scene.types), np.inf)
    return scene


def residual(solver):
    return np.abs(solver.lattice.forces(solver.state)).max()


# --- (1) intact lattices at a strain: equilibrium and closed forms -----------------------------

def test_chain_between_side_bars_carries_k_times_the_shrinkage():
    """A straight chain of springs whose ends the side bars hold in x: every spring keeps its
    length r0 and carries k (r0 - rcore) eps. A crooked start is pulled straight and level (the
    bars' y balance wants horizontal end springs; only the tension holds the chain in y, the
    geometric stiffness). Chain and bars may shift together in y: nothing holds that, and the
    solver's regularisation keeps the matrix regular there."""
    n, eps = 5, 0.04
    atoms = [(qs.LEFT_BAR, 0.0, 0.0)] + [(qs.PLY, i, 0.0) for i in range(1, n + 1)] \
        + [(qs.RIGHT_BAR, n + 1.0, 0.0)]
    bonds = [(1 if 0 < i < n else 3, i, i + 1, np.inf) for i in range(n + 1)]
    solver = qs.QuasiStatic(qs.Lattice(scene(atoms, bonds)))
    solver.q[1:2 * n:2] = np.random.default_rng(1).uniform(-0.05, 0.05, n)   # crooked y
    solver.relax(eps)
    assert residual(solver) < 1e-10
    tension = K * (R0 - RCORE) * eps
    np.testing.assert_allclose(solver.state.tension, tension, rtol=1e-10)
    xy = solver.lattice.positions(solver.q)
    np.testing.assert_allclose(xy[:, 0], [a[1] for a in atoms], atol=1e-12)
    assert np.ptp(xy[:, 1]) < 1e-12
    reaction = solver.lattice.atom_forces(solver.state)
    assert reaction[0, 0] == pytest.approx(tension, rel=1e-10)      # the left bar is pulled +x
    assert reaction[-1, 0] == pytest.approx(-tension, rel=1e-10)


@pytest.mark.parametrize("eps", [0.01, 0.06, 0.2])
def test_one_row_ply_between_the_deck_bars_has_its_closed_form(eps):
    """The deck's scene with ny = 1: one row of fibres between the fixed bottom bar, the top
    bar (free in y, net force zero) and the side bars (x held). By symmetry the fibres keep
    their x; the top bar's balance leaves its diagonal springs without tension, and then each
    fibre's balance in y leaves the bottom diagonals without tension too. So the diagonals have
    their rest length l0, the row stands sqrt(l0^2 - 1/4) above the bottom bar and the top bar
    as much above the row (geometrically exact), and the springs along the row, held at their
    length 1, carry k (r0 - rcore) eps, which is the side bars' reaction."""
    lattice = qs.Lattice(unbreakable(scenes.deck_scene(7, 1)))
    law = lattice.scene.laws[qs.MATRIX]
    solver = qs.QuasiStatic(lattice)
    solver.relax(eps)
    assert residual(solver) < 1e-10
    l0 = law.rest_length(eps)
    height = math.sqrt(l0 ** 2 - 0.25)
    kinds, start = lattice.scene.kinds, lattice.scene.positions
    xy = lattice.positions(solver.q)
    np.testing.assert_allclose(xy[:, 0], start[:, 0], atol=1e-13)
    row_y = {qs.BOTTOM_BAR: -qs.ROW, qs.PLY: -qs.ROW + height, qs.TOP_BAR: -qs.ROW + 2 * height,
             qs.LEFT_BAR: -qs.ROW + height, qs.RIGHT_BAR: -qs.ROW + height}
    np.testing.assert_allclose(xy[:, 1], [row_y[k] for k in kinds], atol=1e-12)
    along = np.abs(lattice.base[:, 1]) < 1e-9
    np.testing.assert_allclose(solver.state.tension[along], law.k * (law.r0 - law.rcore) * eps,
                               rtol=1e-10)
    np.testing.assert_allclose(solver.state.tension[~along], 0.0, atol=1e-10)
    reaction = lattice.atom_forces(solver.state)
    assert reaction[kinds == qs.LEFT_BAR, 0].sum() == pytest.approx(
        law.k * (law.r0 - law.rcore) * eps, rel=1e-10)
    for bar in qs.MOVING_BARS:
        assert abs(reaction[kinds == bar, 1].sum()) < 1e-10


def test_lattice_equilibrium_is_the_energy_minimum_an_independent_minimiser_finds():
    """A small deck scene with several rows, where the side bars make the state non-affine: the
    Newton equilibrium is where BFGS on the energy alone (numerical gradients) ends."""
    lattice = qs.Lattice(unbreakable(scenes.deck_scene(5, 3)))
    eps = 0.05
    solver = qs.QuasiStatic(lattice)
    solver.relax(eps)
    assert residual(solver) < 1e-10
    found = minimize(lambda q: lattice.energy(q, eps, solver.intact), np.zeros(lattice.ndof),
                     method="BFGS", options={"gtol": 1e-9})
    np.testing.assert_allclose(found.x, solver.q, atol=2e-5)
    assert np.abs(solver.q).max() > 1e-3        # the lattice did move
    assert lattice.energy(solver.q, eps, solver.intact) <= found.fun + 1e-12


# --- (2) a fibre bundle with load sharing: break order and strains by hand ---------------------

def test_bundle_breaks_in_the_order_and_at_the_strains_of_equal_load_sharing():
    """N vertical springs between the fixed bottom bar and the top bar, which a stiff spring
    (stiffness KL) holds to a fixed atom above. All shrink by delta = (r0 - rcore) eps. With n
    intact the top bar's balance n k (w + delta) = KL (delta - w) gives each spring the tension
    T_n = 2 k KL delta / (KL + n k): the weakest intact spring breaks first, and the others at
    once while T_{n-1} exceeds the next threshold (an avalanche). After the first break two
    springs are overloaded: the more overloaded (the weaker, listed later) breaks first."""
    thresholds = [1.3, 0.5, 2.0, 0.56, 1.32, 0.52]         # not in order of strength
    n, kl, rcore = len(thresholds), 300.0, 0.5
    laws = {1: qs.Spring(K, 1.0, 4, 1.0, rcore, 2), 2: qs.Contact(K, rcore),
            3: qs.Spring(kl, 1.0, 4, 1.0, rcore, 4), 4: qs.Contact(kl, rcore)}
    atoms = [(qs.BOTTOM_BAR, i, 0.0) for i in range(n)] + [(qs.TOP_BAR, i, 1.0) for i in range(n)] \
        + [(qs.BOTTOM_BAR, 0.0, 2.0)]
    bonds = [(1, i, n + i, f) for i, f in enumerate(thresholds)] + [(3, n, 2 * n, np.inf)]
    solver = qs.QuasiStatic(qs.Lattice(scene(atoms, bonds, laws)))
    breaks = solver.run([0.05])

    expected, eps, avalanche = [], 0.0, 0
    for j, strength in enumerate(sorted(thresholds)):
        intact = n - j
        needed = strength * (kl + intact * K) / (2 * K * kl) / (1.0 - rcore)
        if needed > eps:
            eps, avalanche = needed, avalanche + 1
        expected.append((thresholds.index(strength) + 1, eps, avalanche))
    assert [b.atom1 for b in breaks] == [atom for atom, _, _ in expected]
    np.testing.assert_allclose([b.eps for b in breaks], [e for _, e, _ in expected], rtol=1e-8)
    assert [b.avalanche for b in breaks] == [a for _, _, a in expected] == [1, 1, 1, 2, 2, 3]


def test_a_contact_that_closes_changes_the_break_strains():
    """Three bundle springs (k = 100, thresholds 0.5, 0.55, 1.0) pull the top bar down against a
    load spring (KL = 100); delta = (r0 - rcore) eps = eps / 2. Without contact the bar sinks
    w = -delta (3k - KL) / (3k + KL) = -delta / 2 and each spring carries 50 delta. A broken
    spring between the bars, a contact (kc = 200, d = 0.999), starts pushing at w = -0.001,
    eps = 0.004; then w = (-200 delta - 0.2) / 600 and T = (400 delta - 0.2) / 6, so the weakest
    breaks at eps = 0.016, not at the 0.02 the contact-free slope predicts. With two left T =
    0.6 > 0.55 at once (an avalanche); with one left the bar rises off the contact (w = 0) and it
    carries 100 delta: it breaks at eps = 0.02."""
    rcore = 0.5
    laws = {1: qs.Spring(K, 1.0, 4, 1.0, rcore, 2), 2: qs.Contact(200.0, 0.999),
            3: qs.Spring(100.0, 1.0, 4, 1.0, rcore, 4), 4: qs.Contact(100.0, rcore)}
    atoms = [(qs.BOTTOM_BAR, i, 0.0) for i in range(4)] + [(qs.TOP_BAR, i, 1.0) for i in range(4)] \
        + [(qs.BOTTOM_BAR, 0.0, 2.0)]
    bonds = [(1, i, 4 + i, f) for i, f in enumerate([1.0, 0.5, 0.55])] + [(2, 3, 7, np.inf),
                                                                           (3, 4, 8, np.inf)]
    solver = qs.QuasiStatic(qs.Lattice(scene(atoms, bonds, laws)))
    active = []
    breaks = solver.run([0.003, 0.005, 0.03], lambda s: active.append(bool(s.state.active[3])))
    assert active == [False, True, False]
    assert [(b.atom1, b.avalanche) for b in breaks] == [(2, 1), (3, 1), (1, 2)]
    np.testing.assert_allclose([b.eps for b in breaks], [0.016, 0.016, 0.02], rtol=1e-8)
    # one strain search across the switch gives the same
    again = qs.QuasiStatic(qs.Lattice(scene(atoms, bonds, laws))).run([0.03])
    assert [b.atom1 for b in again] == [b.atom1 for b in breaks]
    np.testing.assert_allclose([b.eps for b in again], [b.eps for b in breaks], rtol=1e-10)


# --- (3) forces and stiffness are the energy's derivatives --------------------------------------

def test_forces_stiffness_and_strain_forces_are_derivatives_of_the_energy():
    """Finite differences on a deformed deck scene with broken springs, some of whose contacts
    push (a contact distance above the lattice spacing)."""
    laws = scenes.deck_laws()
    laws[qs.MATRIX_BROKEN] = qs.Contact(80.0, 1.03)
    base = scenes.deck_scene(5, 3)
    base.laws = laws
    lattice = qs.Lattice(base)
    rng = np.random.default_rng(4)
    intact = rng.random(len(base.types)) > 0.3
    q, eps, h = rng.uniform(-0.04, 0.04, lattice.ndof), 0.03, 1e-6
    state = lattice.bonds_at(q, eps, intact)
    assert state.active.sum() >= 5 and (~intact & ~state.active).sum() >= 5
    assert (intact & (state.tension < 0)).any() and (intact & (state.tension > 0)).any()
    unit = np.eye(lattice.ndof)
    gradient = np.array([(lattice.energy(q + h * e, eps, intact) -
                          lattice.energy(q - h * e, eps, intact)) / (2 * h) for e in unit])
    np.testing.assert_allclose(lattice.forces(state), -gradient, atol=1e-7)
    hessian = np.array([(lattice.forces(lattice.bonds_at(q - h * e, eps, intact)) -
                         lattice.forces(lattice.bonds_at(q + h * e, eps, intact))) / (2 * h)
                        for e in unit])
    stiffness = lattice.stiffness(state).toarray() - qs.REGULARISATION * lattice.stiffest * unit
    np.testing.assert_allclose(stiffness, hessian, atol=1e-5)
    rate = (lattice.forces(lattice.bonds_at(q, eps + h, intact)) -
            lattice.forces(lattice.bonds_at(q, eps - h, intact))) / (2 * h)
    np.testing.assert_allclose(lattice.strain_forces(state, intact), rate, atol=1e-6)


def test_woodbury_solves_equal_a_fresh_factorisation_less_the_broken_springs():
    """Springs taken out of a kept factorisation by rank-one updates: its solves are those of
    the matrix assembled without their axial stiffness."""
    lattice = qs.Lattice(scenes.deck_scene(6, 3))
    solver = qs.QuasiStatic(lattice)
    solver.relax(0.02)
    solver.refactor()
    rng = np.random.default_rng(2)
    broken = rng.choice(np.flatnonzero(lattice.matrix), 7, replace=False)
    matrix = lattice.stiffness(solver.state).toarray()
    for bond in broken:
        solver.take_out(bond)
        dofs, values = lattice.axial_column(bond, solver.state.normal[bond])
        v = np.zeros(lattice.ndof)
        v[dofs] = values
        matrix -= lattice.k[bond] * np.outer(v, v)
    rhs = rng.random(lattice.ndof)
    assert solver.factor.rank == 7
    np.testing.assert_allclose(solver.solve(rhs), np.linalg.solve(matrix, rhs), rtol=1e-8)


# --- the strain search skips no break -----------------------------------------------------------

def test_breaks_are_those_of_a_brute_force_strain_grid():
    """The same lattice loaded by small strain steps, an avalanche after each, with no
    extrapolation: every spring breaks in the same step of the grid as the event solver puts
    it (the event solver's strain lies in (previous grid strain, grid strain])."""
    lattice = qs.Lattice(scenes.deck_scene(12, 4, seed=3))
    events = qs.QuasiStatic(lattice)
    events.run([0.04])
    grid = np.linspace(0.0, 0.04, 801)
    brute = qs.QuasiStatic(lattice)
    for eps in grid:
        brute.relax(eps)
        brute.avalanche()
    assert len(events.breaks) > 30
    step = grid[1]
    cell_of_event = {(b.atom1, b.atom2): math.ceil(b.eps / step - 1e-6) for b in events.breaks}
    cell_of_grid = {(b.atom1, b.atom2): round(b.eps / step) for b in brute.breaks}
    assert cell_of_event == cell_of_grid
    # and the strains are where the tension meets the threshold: none jumped ahead
    assert min(b.load for b in events.breaks) >= 1.0 - 1e-8


def test_snapping_restores_the_lattice_behind_rounded_positions():
    exact = scenes.deck_scene(9, 5).positions
    rounded = np.array([[float(f"{v:.6g}") for v in row] for row in exact])
    snapped, correction = qs.snap_to_lattice(rounded)
    assert 1e-6 < correction < 1e-4 and np.abs(snapped - exact).max() < 1e-14
    odd = exact + [0.01, 0.0]
    assert np.array_equal(qs.snap_to_lattice(odd)[0], odd)


# --- the command on files in the deck's format, without LAMMPS ----------------------------------

def write_run(folder, nx=12, ny=4, steps=1000, seed=5):
    """A run's step-0 atom and spring dumps, bond dump (three identical frames), data file and
    log, written as the deck writes them, from a scene built in Python."""
    base = scenes.deck_scene(nx, ny, seed=seed)
    solver = qs.QuasiStatic(qs.Lattice(base))
    with open(folder / qs.ATOM_DUMP, "w") as atoms, open(folder / "bonds0", "w") as bonds:
        qs.write_dump_frames(solver, 0, atoms, bonds)
    with open(folder / qs.SPRING_DUMP, "w") as springs:
        scenes.write_spring_frame(base, springs)
    frame = (folder / "bonds0").read_text()
    (folder / qs.BOND_DUMP).write_text("".join(frame.replace("TIMESTEP\n0\n", f"TIMESTEP\n{s}\n")
                                               for s in (0, steps // 2, steps)))
    coeffs = []
    for t, law in sorted(base.laws.items()):
        if isinstance(law, qs.Spring):
            coeffs.append(f"{t} spring {law.k!r} {law.F0!r} {law.m!r} {law.r0!r} {law.rcore!r} "
                          f"broken {law.broken} eps 0.06")
        else:
            coeffs.append(f"{t} contact {law.kc!r} {law.d!r}")
    (folder / qs.DATA_FILE).write_text("LAMMPS data file\n\n4 bond types\n\nBond Coeffs # "
                                       "spring/weibull\n\n" + "\n".join(coeffs)
                                       + "\n\nAtoms # bond\n\n")
    rows = "\n".join(f"{s} {0.06 * s / steps:.8g} 0" for s in range(0, steps + 1, steps // 4))
    (folder / "log.lammps").write_text(f"run ${{steps}} upto\nrun {steps} upto\n"
                                       f"   Step   eps   broken\n{rows}\n"
                                       "Loop time of 1 on 1 procs\n")
    return base


def test_command_writes_the_table_breaks_and_dumps_other_tools_read(tmp_path, capsys):
    write_run(tmp_path)
    assert cli.main(["quasistatic", str(tmp_path), "--dumps"]) == 0
    printed = capsys.readouterr().out
    table = logfile.read_thermo(tmp_path / qs.TABLE)[-1]
    assert table["Step"] == [0, 250, 500, 750, 1000]
    np.testing.assert_allclose(table["eps"], [0, 0.015, 0.03, 0.045, 0.06])
    breaks = qs.read_breaks(tmp_path / qs.BREAKS)
    assert table["broken"][-1] == len(qs.broken_at(breaks, 0.06)) > 10
    assert [b.order for b in breaks] == list(range(1, len(breaks) + 1))
    assert all(b.eps <= c.eps for b, c in zip(breaks, breaks[1:]))
    frames = dump.read_dump(tmp_path / qs.QS_BOND_DUMP)
    assert [f[0] for f in frames] == [0, 500, 1000]
    _, names, data = frames[-1]
    assert names == ["batom1", "batom2", "btype"]
    assert int(np.sum(data[:, 2] == qs.MATRIX_BROKEN)) == table["broken"][-1]
    assert qs.broken_in_dump(tmp_path / qs.QS_BOND_DUMP, 1000) == qs.broken_at(breaks, 0.06)
    step, _, profile, _, _ = cuts.analyse(tmp_path / qs.QS_ATOM_DUMP, tmp_path / qs.QS_BOND_DUMP)
    assert step == 1000 and np.nanmin(profile) < 1.0
    assert "Nseg" not in table    # the crack columns are the oracle's (below) or the deck's
    # the comparison with the run's (intact) bond dump: nothing there, everything here
    assert "1000 0.06 0 " in printed


def test_a_crack_analysis_adds_its_columns_and_the_crack_ids(tmp_path, capsys):
    """The shipped solver counts no cracks (issue 28: the crack analysis is the tests' oracle,
    tools/tests/oracles); given one, its table has the deck's crack columns and its dumps the
    crack IDs."""
    write_run(tmp_path)
    qs.run_command(tmp_path, dumps=True, crack_analysis=crack_reference.analyse_state)
    capsys.readouterr()
    table = logfile.read_thermo(tmp_path / qs.TABLE)[-1]
    assert all(name in table for name in qs.CRACK_COLUMNS)
    assert table["Nseg"][0] == 0 and table["cracks"][-1] >= 1
    _, names, data = dump.read_dump(tmp_path / qs.QS_ATOM_DUMP)[-1]
    assert names == ["id", "type", "x", "y", "crack"] and np.any(data[:, 4] > 0)


@pytest.mark.parametrize("damage, message", [
    (lambda f: (f / qs.DATA_FILE).unlink(), "pyrolysis.final.data: no such file"),
    # issue 20, item 15: on another deck's outputs it named only the file it missed
    (lambda f: (f / qs.ATOM_DUMP).rename(f / "dump.other.atoms"),
     "dump.pyrolysis.atoms: no such file (the flagship deck's name for it; give the run's own "
     "with --atoms)"),
    (lambda f: (f / qs.DATA_FILE).write_text("Atoms\n"), "no Bond Coeffs section"),
    (lambda f: (f / qs.ATOM_DUMP).write_text((f / qs.ATOM_DUMP).read_text()
                                             .replace("id type x y", "id kind x y")),
     "no column type"),
    (lambda f: (f / qs.ATOM_DUMP).write_text("\n".join(
        line if len(line.split()) != 4 or line.startswith("ITEM") else
        " ".join([line.split()[0], "1"] + line.split()[2:])
        for line in (f / qs.ATOM_DUMP).read_text().split("\n"))), "no atom of type 2"),
    (lambda f: (f / "log.lammps").unlink(), "give the run's log, or --eps-max and --steps"),
    (lambda f: (f / qs.SPRING_DUMP).write_text(
        (f / qs.SPRING_DUMP).read_text().replace(" threshold", " b1")), "no column threshold"),
])
def test_mistakes_are_one_line(tmp_path, capsys, damage, message):
    write_run(tmp_path, nx=5, ny=2)
    damage(tmp_path)
    assert cli.main(["quasistatic", str(tmp_path)]) == 1
    error = capsys.readouterr().err
    assert message in error and error.count("\n") == 1
    assert error.startswith("pyrocrack quasistatic: ")


# --- (4) with the real LAMMPS: the deck's output, and its dynamics against the limit -----------

def run_deck(lmp, folder, **variables):
    folder.mkdir()
    command = [lmp, "-in", str(DECK), "-screen", "none"]
    # dt = 0.01: the tests' loading rates and their viscous lag are made for it (the deck's
    # default is larger, and damping 10 would make it unstable)
    for name, value in {"nx": 30, "ny": 6, "steps": 4000, "out": 100, "dt": 0.01,
                        **variables}.items():
        command += ["-var", name, str(value)]
    subprocess.run(command, cwd=folder, check=True)
    return folder


def dynamic_positions(folder, scene, step):
    atom = dump.snapshot_at(folder / qs.ATOM_DUMP, step)
    _, names, data = atom
    xy = np.zeros_like(scene.positions)
    order = np.argsort(scene.ids)
    xy[order[np.searchsorted(scene.ids[order], data[:, names.index("id")].astype(int))]] = \
        data[:, [names.index("x"), names.index("y")]]
    return xy


def test_unbreakable_run_is_the_equilibrium_less_its_viscous_lag(lmp, tmp_path):
    """With thresholds out of reach the run never breaks. A linear system M x'' + C x' + K x =
    f(t), f linear in t, follows x_qs(t) - K^-1 C dx_qs/dt once the start's transients have
    died out (C = the fix viscous gamma on the ply's fibres): the solver's equilibrium less this
    lag, computed with its factorised matrix and du/deps, is the dynamic state to within a few
    per cent of the lag, and the lag itself is most of the difference."""
    folder = run_deck(lmp, tmp_path / "run", F0="1e9", F0i="1e9")
    scene, _ = qs.read_scene(folder / qs.ATOM_DUMP, folder / qs.SPRING_DUMP, folder / qs.DATA_FILE)
    schedule, steps = qs.read_schedule(folder)
    assert (schedule.eps_max, schedule.steps) == (pytest.approx(0.06), 4000)
    assert steps == list(range(0, 4001, 100))
    lattice = qs.Lattice(scene)
    solver = qs.QuasiStatic(lattice)
    fibres = 2 * int(np.sum(scene.kinds == qs.PLY))            # the ply's unknowns come first
    damping = np.where(np.arange(lattice.ndof) < fibres, 1.0, 0.0)
    strain_per_time = schedule.eps_max / schedule.steps / 0.01
    for step in (2000, 4000):
        solver.relax(schedule.eps(step))
        assert residual(solver) < 1e-10
        solver.refactor()                                    # the matrix of this very state
        lag = solver.solve(damping * solver.strain_rate() * strain_per_time)
        dynamic = dynamic_positions(folder, scene, step)
        static = lattice.positions(solver.q)
        lagging = lattice.positions(solver.q - lag)
        size = np.abs(lag).max()
        assert 1e-5 < size < 1e-3
        assert np.abs(dynamic - lagging).max() < 0.05 * size
        assert np.abs(dynamic - static).max() > 0.5 * size
        def tensions(xy):
            vector = xy[lattice.b] - xy[lattice.a]
            rest = lattice.rcore + (lattice.r0 - lattice.rcore) * (1 - solver.eps)
            return lattice.k * (np.hypot(vector[:, 0], vector[:, 1]) - rest)
        np.testing.assert_allclose(tensions(static), solver.state.tension, atol=1e-12)
        assert np.abs(tensions(dynamic) - tensions(lagging)).max() < \
            0.1 * np.abs(tensions(dynamic) - tensions(static)).max()


def compare(lmp, folder, **variables):
    run_deck(lmp, folder, **variables)
    assert cli.main(["quasistatic", str(folder), "--dumps"]) == 0
    breaks = qs.read_breaks(folder / qs.BREAKS)
    schedule, _ = qs.read_schedule(folder)
    return qs.compare_with_dynamics(folder / qs.BOND_DUMP, breaks, schedule), breaks


def test_damped_slow_dynamics_approaches_the_quasi_static_breaks(lmp, tmp_path, capsys):
    """Heavily damped (gamma 10: the slow modes overdamped) and slow (32000 steps) the run
    breaks nearly the springs of the quasi-static limit (measured: counts within 2, Jaccard
    index 0.9 or more, docs/quasistatic.md). At the deck's damping (gamma 1, every mode
    underdamped, damping ratio about 0.02 at the highest frequency) the lattice rings after each
    break and overloads neighbours: the run breaks more (measured: +1 to +21, final count 131),
    at any loading rate; bounds: never fewer than the limit less 2, at most a quarter of the
    final count more."""
    rows, breaks = compare(lmp, tmp_path / "slow", damping=10, steps=32000, out=800)
    final = rows[-1][3]
    assert rows[-1][1] == pytest.approx(0.06) and final > 80
    for step, eps, dynamic, static, index in rows:
        assert abs(dynamic - static) <= 0.1 * final + 2
        if static >= 10:
            assert index >= 0.8
    # the quasi-static dumps are the solver's states: their broken sets are the breaks file's
    for step, _, _, static, _ in rows:
        assert len(qs.broken_in_dump(tmp_path / "slow" / qs.QS_BOND_DUMP, step)) == static
    rows, _ = compare(lmp, tmp_path / "deck")
    final = rows[-1][3]
    assert all(static - 2 <= dynamic <= static + 0.25 * final for _, _, dynamic, static, _ in rows)
    assert min(index for *_, static, index in rows if static >= 10) >= 0.5
    capsys.readouterr()


def renumber(path, column, offset, words):
    """Add offset to the column of the dump rows of `words` words (the types)."""
    lines = []
    for line in path.read_text().split("\n"):
        parts = line.split()
        if len(parts) == words and not line.startswith("ITEM"):
            parts[column] = str(int(parts[column]) + offset)
            line = " ".join(parts)
        lines.append(line)
    path.write_text("\n".join(lines))


def test_another_decks_type_numbers_are_options(tmp_path, capsys):
    """issue 20, item 16: atom types 1-5 and bond types 1-4 were hard-coded; --atom-types,
    --matrix and --interface give another deck's (here atom types 11-15, bond types 5-8)."""
    flagship, other = tmp_path / "flagship", tmp_path / "other"
    for folder in (flagship, other):
        folder.mkdir()
        write_run(folder, nx=8, ny=3)
    renumber(other / qs.ATOM_DUMP, 1, 10, 4)
    renumber(other / qs.SPRING_DUMP, 2, 4, 4)
    renumber(other / qs.BOND_DUMP, 2, 4, 3)
    data = other / qs.DATA_FILE

    def coefficient(line):    # "T spring ... broken B eps E" or "T contact kc d": T+4, B+4
        words = line.split()
        if len(words) == 11 and words[1] == "spring" or len(words) == 4 and words[1] == "contact":
            words[0] = str(int(words[0]) + 4)
            if words[1] == "spring":
                words[8] = str(int(words[8]) + 4)
            return " ".join(words)
        return line
    data.write_text("\n".join(coefficient(line) for line in data.read_text().split("\n")))
    assert cli.main(["quasistatic", str(flagship)]) == 0
    assert cli.main(["quasistatic", str(other)]) == 1
    error = capsys.readouterr().err
    assert error == (f"pyrocrack quasistatic: {other / qs.ATOM_DUMP}: atom type 11: the types "
                     "are 1 ply, 2 bottom, 3 top, 4 left, 5 right bar (another deck's: "
                     "--atom-types)\n")
    command = ["quasistatic", str(other), "--atom-types", "11", "12", "13", "14", "15"]
    assert cli.main(command) == 1
    assert "bond type 1 is no spring that breaks into 2 (--matrix 1:2" in capsys.readouterr().err
    assert cli.main(command + ["--matrix", "5:6", "--interface", "7:8"]) == 0
    want = qs.read_breaks(flagship / qs.BREAKS)
    got = qs.read_breaks(other / qs.BREAKS)
    assert len(got) == len(want) > 5
    assert [(b.atom1, b.atom2, b.eps, b.type + 4) for b in want] == [
        (b.atom1, b.atom2, b.eps, b.type) for b in got]
    table = logfile.read_thermo(other / qs.TABLE)[-1]
    assert table["broken"][-1] == len(qs.broken_at(got, 0.06, (5,))) > 0
    with pytest.raises(SystemExit):    # argparse: expected 5 arguments
        cli.main(["quasistatic", str(other), "--atom-types", "11", "12", "13", "14"])
    capsys.readouterr()
    assert cli.main(["quasistatic", str(other), "--atom-types", "1", "1", "2", "3", "4"]) == 1
    assert "five different atom types" in capsys.readouterr().err


class Terminal(io.StringIO):
    """A stream that says it is a terminal, as tqdm asks before it draws (issue 28, item 11)."""

    def isatty(self):
        return True


def test_long_work_shows_its_progress_on_a_terminal(tmp_path):
    write_run(tmp_path)
    shown = Terminal()
    qs.run_command(tmp_path, dumps=True, report=lambda line: None, progress_file=shown)
    assert "quasistatic" in shown.getvalue() and "stop" in shown.getvalue()
    assert re.search(r"step 1000, \d+ breaks", shown.getvalue()), shown.getvalue()[-300:]
    cut = Terminal()
    cuts.analyse(tmp_path / qs.QS_ATOM_DUMP, tmp_path / qs.QS_BOND_DUMP, progress_file=cut)
    assert "cuts: damaged" in cut.getvalue() and "cuts: undamaged" in cut.getvalue()
    quiet = io.StringIO()    # not a terminal: a log or a pipe gets no bar
    cuts.analyse(tmp_path / qs.QS_ATOM_DUMP, tmp_path / qs.QS_BOND_DUMP, progress_file=quiet)
    assert quiet.getvalue() == ""
