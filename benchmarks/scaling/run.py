"""Cost per atom-step and memory per atom of the paper's scene from 10^3 to 10^6 atoms, the crack
compute from 10^4 to 10^6 atoms, and 1 against 2 MPI ranks.

Sizes: examples/pyrolysis/in.pyrolysis without its outputs (the `flagship-quiet` deck of
benchmarks/scene: no dumps, restarts or crack analysis, whose cost is measured apart) with ny = 20 rows (the paper's ply) and nx from 45 to
45 000 fibres per row (1.1e3 to 1.0e6 atoms). Every size runs `steps` = 2e8 / atoms steps (at least
200) with the thresholds out of reach and a small strain (eps_max = 0.001): the lattice stays
intact, so that every size does the same work per atom-step; thermo and dumps once at the end. Cost = loop
time / (atoms * steps); memory = LAMMPS's per-rank allocation and the process's peak resident set
size, both per atom.

Crack compute at nx = 450, 4500 and 45 000 (1e4 to 1e6 atoms): the deck without dumps and
restarts, loaded to eps = 0.06 within 400 steps (a fast ramp that breaks a quarter of the springs
at every size), then 20 steps with the deck's analysis computes (crack/cluster twice and
ply/load since 24 Dec 2026; two crack/cluster computes before) analysing every step: their cost
per call is the "Output" row over the calls.

MPI: 1 and 2 ranks on the 800 x 20 flagship as it is (the full loading): the thermo must be identical to the last digit, and the parallel efficiency is
T1 / (2 T2).

Usage: /usr/bin/python3 benchmarks/scaling/run.py [--lmp build/bin/lmp] [--max-atoms 1e6]
Writes benchmarks/scaling/results.json and docs/figures/scaling.png.
"""
import argparse
import json
import math
import os
import pathlib
import re
import subprocess
import sys
import tempfile

TOP = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(TOP / "tools"))
from pyrocrack.io import logfile  # noqa: E402

def _scene_benchmark():
    """The scene benchmark's deck edits (benchmarks/scene/run.py), loaded by path: both scripts
    are called run.py."""
    import importlib.util
    spec = importlib.util.spec_from_file_location("scene_run", TOP / "benchmarks/scene/run.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


_scene = _scene_benchmark()
drop, quiet = _scene.drop, _scene.quiet

DECK = TOP / "examples" / "pyrolysis" / "in.pyrolysis"
RESULTS = pathlib.Path(__file__).resolve().parent / "results.json"
FIGURE = TOP / "docs" / "figures" / "scaling.png"
MPI_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1"}


def lammps(lmp, variables, work, ranks=1, deck=DECK):
    log = work / "log.lammps"
    command = [lmp, "-in", str(deck), "-log", str(log), "-screen", "none", "-nocite"]
    command += [w for k, v in variables.items() for w in ("-var", k, str(v))]
    if ranks > 1:
        command = ["mpirun", "-np", str(ranks), "--oversubscribe"] + command
    process = subprocess.Popen(command, cwd=work, env={**os.environ, **MPI_ENV})
    _, status, usage = os.wait4(process.pid, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        raise RuntimeError(f"{' '.join(command)} failed; see {log}")
    text = log.read_text()
    loop = re.findall(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms",
                      text, re.M)
    seconds, _, steps, atoms = (float(loop[-1][0]), int(loop[-1][1]), int(loop[-1][2]),
                                int(loop[-1][3]))
    memory = float(re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = \S+ \| (\S+)",
                              text)[-1])
    section = text[text.rindex("MPI task timing breakdown"):]
    output = float(re.search(r"^Output\s+\|.*$", section, re.M).group(0).split("|")[2])
    return {"seconds": seconds, "steps": steps, "atoms": atoms, "log": log,
            "rank_memory_bytes_per_atom": memory * 1024 * 1024 * ranks / atoms,
            "peak_rss_bytes_per_atom": usage.ru_maxrss * 1024 / atoms, "output": output}


def outputs_removed(work):
    deck = work / "in.quiet"
    deck.write_text(quiet(DECK.read_text()))
    return deck


def size_series(lmp, work, max_atoms):
    rows = []
    deck = outputs_removed(work)
    for nx in (45, 450, 4500, 45000):
        atoms_estimate = (nx + 3) * 22
        if atoms_estimate > 1.2 * max_atoms:
            break
        steps = max(200, int(2e8 / atoms_estimate))
        run = lammps(lmp, {"nx": nx, "ny": 20, "steps": steps, "out": steps,
                           "eps_max": 0.001, "F0": "1e6", "F0i": "1e6"}, work, deck=deck)
        ns = run["seconds"] / (run["atoms"] * run["steps"]) * 1e9
        rows.append({"nx": nx, "atoms": run["atoms"], "steps": steps, "ns_per_atom_step": ns,
                     "rank_memory_bytes_per_atom": run["rank_memory_bytes_per_atom"],
                     "peak_rss_bytes_per_atom": run["peak_rss_bytes_per_atom"]})
        print(json.dumps(rows[-1]), flush=True)
    return rows


def crack_compute_series(lmp, work, max_atoms):
    """Per call of the deck's analysis computes on a damaged ply, nx = 450 ... 45 000."""
    deck = work / "in.cracks"
    text = DECK.read_text()
    for pattern in (r"dump ", r"dump_modify ", r"restart ", r"write_restart ", r"write_data "):
        text = drop(text, pattern)
    text = re.sub(r'^if "!\$\{resuming\}" then &\n(  ".*" &\n)*  ".*"\n', "", text, flags=re.M)
    # the continuation lines of the dropped dump_modify commands
    text = re.sub(r"^  colname \d+ .*$", "", text, flags=re.M)
    text = re.sub(r"^run \$\{steps\} upto$", "run ${steps} upto\nthermo 1\nrun 20",
                  text, count=1, flags=re.M)
    deck.write_text(text)
    rows = []
    for nx in (450, 4500, 45000):
        if (nx + 3) * 22 > 1.2 * max_atoms:
            break
        run = lammps(lmp, {"nx": nx, "ny": 20, "steps": 400, "out": 400}, work, deck=deck)
        last = {k: v[-1] for k, v in logfile.read_thermo(run["log"])[-1].items()}
        # thermo every step in the second run: 21 rows, each with both computes analysing
        seconds = run["output"] / 21 / 2
        rows.append({"nx": nx, "atoms": run["atoms"], "seconds_per_call": seconds,
                     "ns_per_atom_call": seconds / run["atoms"] * 1e9,
                     "matrix_fraction_broken": last.get("matrix_fraction")})
        print(json.dumps(rows[-1]), flush=True)
    return rows


def mpi_series(lmp, work):
    out = {}
    for ranks in (1, 2):
        sub = work / f"np{ranks}"
        sub.mkdir()
        run = lammps(lmp, {"nx": 800, "ny": 20}, sub, ranks=ranks)
        table = logfile.read_thermo(run["log"])[-1]
        table.pop("CPULeft", None)
        out[ranks] = {"seconds": run["seconds"], "table": table}
    one, two = out[1]["table"], out[2]["table"]
    values = [(c, i, x, y) for c in one for i, (x, y) in enumerate(zip(one[c], two[c]))]
    differing = [(c, one["Step"][i], x, y) for c, i, x, y in values if x != y]
    # round-off: a sum of terms taken in another order (e.g. the porosity of the undamaged ply,
    # a difference of two areas that is zero to 1e-14)
    # or the last of the 8 printed digits of such a difference (the open porosity, A - A0 - A_cc)
    beyond_roundoff = [d for d in differing if abs(d[2] - d[3]) > 1e-12 + 1e-7 * abs(d[2])]
    efficiency = out[1]["seconds"] / (2 * out[2]["seconds"])
    result = {"seconds_1": out[1]["seconds"], "seconds_2": out[2]["seconds"],
              "efficiency": efficiency, "thermo_values": len(values),
              "differing_values": differing, "beyond_roundoff": beyond_roundoff}
    print(json.dumps(result), flush=True)
    return result


def plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = results["sizes"]
    atoms = [r["atoms"] for r in rows]
    figure, (cost, memory) = plt.subplots(1, 2, figsize=(11, 4.2))
    ns = [r["ns_per_atom_step"] for r in rows]
    cost.loglog(atoms, ns, "o-", label="flagship physics without outputs, intact lattice, 1 rank")
    slope = math.log(ns[-1] / ns[0]) / math.log(atoms[-1] / atoms[0])
    cracks = results.get("crack_compute", [])
    if isinstance(cracks, list) and cracks:
        per_call = [r["ns_per_atom_call"] for r in cracks]
        cost.loglog([r["atoms"] for r in cracks], per_call, "s--",
                    label="one analysis (the deck's computes) per atom, ply 26 % broken")
        ns_all = ns + per_call
    else:
        ns_all = ns
    cost.set_title(f"cost per atom (scene per step: log-log slope {slope:+.3f}; 0 = linear)",
                   fontsize=9)
    cost.set_xlabel("atoms")
    cost.set_ylabel("ns per atom-step, or per atom and analysis")
    cost.set_ylim(min(ns_all) / 2, max(ns_all) * 3)
    cost.grid(alpha=0.3, which="both")
    cost.legend(fontsize=8)
    memory.semilogx(atoms, [r["rank_memory_bytes_per_atom"] for r in rows], "o-",
                    label="LAMMPS's per-rank allocation / atoms")
    memory.semilogx(atoms, [r["peak_rss_bytes_per_atom"] for r in rows], "s-",
                    label="peak resident memory of the process / atoms")
    memory.set_xlabel("atoms")
    memory.set_ylabel("bytes per atom")
    memory.set_title("memory per atom (the process's fixed size dominates small runs)",
                     fontsize=9)
    memory.set_yscale("log")
    memory.grid(alpha=0.3, which="both")
    memory.legend(fontsize=8)
    figure.suptitle("Scaling of the paper's scene (ny = 20 rows, nx = 45 … 45 000), one core of "
                    "the 2-core VM", fontsize=10)
    figure.tight_layout()
    figure.savefig(path, dpi=140)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lmp", default=os.environ.get("PYROCRACK_LMP", str(TOP / "build/bin/lmp")))
    parser.add_argument("--max-atoms", type=float, default=1.05e6)
    parser.add_argument("--plot-only", action="store_true")
    parser.add_argument("--only", choices=("sizes", "cracks", "mpi"),
                        help="measure only this part, keep the others from results.json")
    args = parser.parse_args()
    if args.plot_only:
        results = json.loads(RESULTS.read_text())
    else:
        results = json.loads(RESULTS.read_text()) if args.only else {}
        with tempfile.TemporaryDirectory() as tmp:
            work = pathlib.Path(tmp)
            if args.only in (None, "sizes"):
                results["sizes"] = size_series(args.lmp, work, args.max_atoms)
            if args.only in (None, "cracks"):
                results["crack_compute"] = crack_compute_series(args.lmp, work, args.max_atoms)
            if args.only in (None, "mpi"):
                results["mpi"] = mpi_series(args.lmp, work)
        RESULTS.write_text(json.dumps(results, indent=1) + "\n")
    plot(results, FIGURE)


if __name__ == "__main__":
    main()
