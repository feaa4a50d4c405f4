"""examples/residual/in.residual, the probe deck of `pyrocrack residual` (issue 19, item 3), on
restart files of the flagship deck (examples/pyrolysis/in.pyrolysis) at 120 x 12:
- the undamaged ply (eps 0): G/G0 = 1 (the affine shear is the equilibrium of the ply between
  held bars), E_x/E0 within 1 % of 1, above it by the rigid side bars' end effect, which halves
  when the ply doubles in length and is absent from the periodic ply of examples/residual/in.precut;
- the probes break nothing on a damaged restart: the counts after them are state A's (read from
  the thermo tables, beside the deck's own check); probes large enough to break springs stop
  with an ERROR and exit status 1, and `pyrocrack residual` turns that into one line naming the
  restart and the ERROR, no traceback;
- 1 and 2 ranks give the same state A counts and E_x/E0 and G/G0 to 2e-5 relative: FIRE's path
  differs at round-off with the rank count and each stops within the minimiser's tolerance of the
  minimum; at the deck's tolerance (1e-6 k |probe| sqrt(atoms)) that leaves G within 1e-5 and
  E_x within 1e-7 of the minimum (measured against a tolerance ten times tighter,
  docs/residual.md), so two such results agree to 2e-5.
"""
import os
import pathlib
import re
import subprocess
import sys

import harness
import pytest
from harness import check
from pyrocrack.io import logfile

TOP = pathlib.Path(__file__).resolve().parents[2]
FLAGSHIP = TOP / "examples" / "pyrolysis" / "in.pyrolysis"
DECK = TOP / "examples" / "residual" / "in.residual"
PRECUT = TOP / "examples" / "residual" / "in.precut"


def residual_lines(log):
    """{name: value} of the deck's residual lines (not the echoes of its print commands)."""
    values = {}
    for line in log.splitlines():
        match = re.match(r"residual: (state A|stretch|shear): (.*)$", line)
        if match:
            words = match.group(2).split()
            values.update((n, float(v)) for n, v in zip(words[::2], words[1::2]))
    return values


def probe(restart, workdir, nprocs=1, **variables):
    """The deck's values, and its log's path."""
    log = harness.run_lmp(DECK, nprocs, workdir, {"restart": pathlib.Path(restart).resolve(),
                                                  **variables})
    return residual_lines(log), pathlib.Path(workdir) / "log.lammps"


def flagship(workdir, **variables):
    harness.run_lmp(FLAGSHIP, 1, workdir, variables)
    return pathlib.Path(workdir)


@pytest.fixture(scope="module")
def damaged():
    """A cracked ply: the flagship at 120 x 12, its restart at eps/eps_c = 1.54 (515 broken
    springs, N_seg t/l = 0.72)."""
    return flagship(pathlib.Path.cwd() / "damaged", nx=120, ny=12) / "pyrolysis.1428.restart"


def test_undamaged_ply():
    root = pathlib.Path.cwd()
    excess = {}
    for nx in (120, 240):
        run = flagship(root / f"undamaged-{nx}", nx=nx, ny=12, steps=4, eps_max=0)
        values, _ = probe(run / "pyrolysis.4.restart", root / f"undamaged-{nx}-probe")
        check(values["broken"] == 0 and values["settling_broke"] == 0 and values["load"] == 1,
              f"{nx} x 12, eps 0: nothing broken, the load is the undamaged ply's")
        check(abs(values["G/G0"] - 1.0) < 1e-6,
              f"{nx} x 12: G/G0 = {values['G/G0']:.10f} = 1 to 1e-6 (the affine shear)")
        check(abs(values["E_x/E0"] - 1.0) < 0.01,
              f"{nx} x 12: E_x/E0 = {values['E_x/E0']:.6f} within 1 % of 1")
        excess[nx] = values["E_x/E0"] - 1.0
    check(excess[120] > 0 and 0.4 < excess[240] / excess[120] < 0.6,
          f"the excess {excess[120]:.2e} (120) and {excess[240]:.2e} (240) is an end effect: "
          "the rigid side bars hold the end columns' height, and it halves with twice the length")
    harness.run_lmp(PRECUT, 1, root / "periodic", {"ny": 12, "gap": 0, "out": "periodic.restart"})
    values, _ = probe(root / "periodic" / "periodic.restart", root / "periodic-probe")
    check(abs(values["E_x/E0"] - 1.0) < 1e-5 and abs(values["G/G0"] - 1.0) < 1e-6,
          f"periodic ply (no side bars): E_x/E0 = {values['E_x/E0']:.8f}, "
          f"G/G0 = {values['G/G0']:.10f}, both 1")


def broken_after_each_run(log):
    """Broken springs (bond types 2 and 4) at the end of each run of the deck (the restart's
    run 0, the settling, the stretch and the shear probe), from its thermo tables."""
    return [run["c_count[2]"][-1] + run["c_count[4]"][-1] for run in logfile.read_thermo(log)]


def test_probes_break_nothing(damaged):
    root = pathlib.Path.cwd()
    values, log = probe(damaged, root / "small-probe")
    counts = broken_after_each_run(log)
    check(values["broken"] > 300 and values["Nseg_t/l"] > 0.5,
          f"a cracked ply: {values['broken']:.0f} broken springs, N_seg t/l "
          f"{values['Nseg_t/l']:.3f}")
    check(len(counts) == 4 and counts[1] == counts[2] == counts[3]
          and counts[1] - counts[0] == values["settling_broke"],
          f"broken springs at the restart, after the settling and after both probes: {counts}; "
          f"state A's {values['broken']:.0f} (the settling broke {values['settling_broke']:.0f})")
    check(0.0 < values["E_x/E0"] < values["G/G0"] < 1.0,
          f"E_x/E0 = {values['E_x/E0']:.5f}, G/G0 = {values['G/G0']:.5f}")
    for strain, which in (("-5e-3", "stretch"), ("-1e-3", "shear")):
        workdir = root / f"probe{strain}"
        workdir.mkdir(exist_ok=True)
        done = subprocess.run([harness.LMP, "-in", str(DECK), "-var", "restart", str(damaged),
                               "-var", "probe", strain, "-log", "log.lammps", "-screen", "none"],
                              cwd=workdir, env=harness.mpi_env(), capture_output=True, text=True)
        error = [line for line in (workdir / "log.lammps").read_text().splitlines()
                 if line.startswith("ERROR")]
        check(done.returncode == 1 and error and re.match(
            rf"ERROR: in.residual: the {which} probe broke \d+ springs: use a smaller -var "
            "probe", error[0]), f"probe {strain}: exit 1, {error[:1]}")
    # a probe so large that FIRE carries springs past their thresholds by more than the bond
    # style's overshoot limit stops with the bond style's ERROR; `pyrocrack residual` names the
    # restart and that line
    done = subprocess.run([sys.executable, "-m", "pyrocrack", "residual", str(damaged),
                           "--probe=-0.05", "--out", str(root / "cli-large")],
                          cwd=root, env=harness.mpi_env(), capture_output=True, text=True)
    check(done.returncode == 1 and "Traceback" not in done.stderr and
          f"pyrocrack residual: {damaged}: exit code 1: ERROR" in done.stderr,
          f"pyrocrack residual --probe=-0.05: exit 1, {done.stderr.splitlines()[:1]}")


def test_the_probes_counts_are_the_runs():
    """Same name, same quantity (issue 28, item 10): state A's Nseg_rule_t/l and broken are the
    run's at the restart's step where the settling broke nothing (the probe's compute lacked the
    flagship's span reach join rhombus: its Nseg_rule_t/l was 0 where the run's was 0.708, and its
    broken counted the interface springs too)."""
    # thermo at every restart step (1428, 2856, ...), so that the run's values are in its log
    folder = flagship(pathlib.Path.cwd() / "counted", nx=120, ny=12, out=1428)
    runs = logfile.read_thermo(folder / "log.lammps")
    compared = []
    for restart in sorted(folder.glob("pyrolysis.*[0-9].restart"),
                          key=lambda path: int(path.name.split(".")[1])):
        step = int(restart.name.split(".")[1])
        values, _ = probe(restart, pathlib.Path.cwd() / f"counts-probe-{step}")
        if values["settling_broke"] != 0:
            continue    # state A is then another state than the run's
        run = next(r for r in runs if step in r["Step"])
        at = run["Step"].index(step)
        # the same count; t is measured from the rows' heights, which the settling's relaxation
        # moves by 1e-6 of them
        check(values["Nseg_rule_t/l"] == pytest.approx(run["Nseg_rule_t/l"][at], rel=1e-4),
              f"step {step}: Nseg_rule_t/l {values['Nseg_rule_t/l']:.6g}, the run's "
              f"{run['Nseg_rule_t/l'][at]:.6g}")
        check(values["broken"] == run["broken"][at],
              f"step {step}: broken {values['broken']:.0f}, the run's {run['broken'][at]:.0f}")
        compared.append(run["Nseg_rule_t/l"][at])
    check(any(value > 0 for value in compared),
          f"compared at {len(compared)} restart states, the rule counting cracks in some: {compared}")


def test_command_on_the_run(damaged):
    """pyrocrack residual on the run's folder: the deck's numbers, eps/eps_c from the log."""
    root = pathlib.Path.cwd()
    done = subprocess.run([sys.executable, "-m", "pyrocrack", "residual", str(damaged.parent),
                           "--steps", "1428", "--out", str(root / "cli"), "--png",
                           str(root / "cli.png")], cwd=root, env=harness.mpi_env(),
                          capture_output=True, text=True)
    check(done.returncode == 0, f"pyrocrack residual ran: {done.stdout[-300:]}{done.stderr}")
    lines = (root / "cli" / "residual.csv").read_text().splitlines()
    row = dict(zip(lines[0].split(","), lines[1].split(",")))
    values, _ = probe(damaged, root / "small-probe-again")
    check(float(row["E_x/E0"]) == pytest.approx(values["E_x/E0"], rel=1e-9)
          and float(row["G/G0"]) == pytest.approx(values["G/G0"], rel=1e-9),
          f"the table's E_x/E0 {row['E_x/E0']} and G/G0 {row['G/G0']} are the deck's")
    table = logfile.read_thermo(damaged.parent / "log.lammps")[-1]
    below = max(i for i, step in enumerate(table["Step"]) if step <= 1428)
    share = (1428 - table["Step"][below]) / (table["Step"][below + 1] - table["Step"][below])
    strain = (1 - share) * table["eps/eps_c"][below] + share * table["eps/eps_c"][below + 1]
    check(float(row["eps/eps_c"]) == pytest.approx(strain, rel=1e-9),
          f"eps/eps_c {row['eps/eps_c']} at step 1428, between the log's rows")
    check((root / "cli.png").stat().st_size > 10000, "the figure is written")


def test_one_and_two_ranks(damaged):
    root = pathlib.Path.cwd()
    one, _ = probe(damaged, root / "np1")
    two, _ = probe(damaged, root / "np2", nprocs=2)
    check(one["broken"] == two["broken"] and one["settling_broke"] == two["settling_broke"],
          f"state A: {one['broken']:.0f} and {two['broken']:.0f} broken springs, "
          f"{one['settling_broke']:.0f} and {two['settling_broke']:.0f} of them in the settling")
    for name in ("E_x/E0", "G/G0"):
        difference = abs(one[name] - two[name]) / one[name]
        check(difference < 2e-5, f"{name}: {one[name]:.10f} (1 rank) and {two[name]:.10f} "
              f"(2 ranks) differ by {difference:.1e} relative, below 2e-5")


if __name__ == "__main__":
    os.chdir(os.environ.get("PYROCRACK_WORKDIR", "."))
    sys.exit(pytest.main([__file__, "-q", "-s"]))
