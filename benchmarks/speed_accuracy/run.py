"""Speed against accuracy on the paper's scene: every integrator, timestep, loading time and
damping against the quasi-static limit (pyrocrack quasistatic) and against the converged dynamics.

Scene: examples/pyrolysis/in.pyrolysis at --nx x --ny (default 200 x 10), its default seed and
laws, loaded to eps_max = 0.06 over a loading time T = steps * dt. One point = one run of the
deck. Its cost is LAMMPS's loop time; its errors, on the 80 rows of thermo output (every 1/80 of
the loading) against the reference at the same strains:
  broken   mean |matrix_fraction - reference| (broken fraction of all matrix springs)
  nseg     mean |N_seg t/l - reference| (the deck's crack/cluster rules, reach + rhombus)
  jaccard  1 - mean Jaccard index of the broken matrix springs over the bond dump's frames
References: "quasistatic" = the deck in its quasi-static limit on the same thresholds
(-var integrator quasistatic, run_style quasistatic: the T -> infinity, no-inertia limit; the
200 x 10 results of 15 Dec came from pyrocrack quasistatic, which finds the same breaks), "converged" = the same T and damping with fix gear order 4 at dt = 0.0025
(the dt -> 0 limit of the dynamics at that loading rate).

Usage: /usr/bin/python3 benchmarks/speed_accuracy/run.py [--lmp build/bin/lmp] [--nx 200 --ny 10]
       [--quick] [--plot-only] [--add 'gear 4:0.035:200:1' ...] [--json FILE] [--png FILE]     (results: benchmarks/speed_accuracy/results.json; figure:
       docs/figures/speed-accuracy.png)
"""
import argparse
import itertools
import json
import os
import pathlib
import random
import re
import subprocess
import sys
import tempfile
import time
from types import SimpleNamespace

import numpy as np

TOP = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(TOP / "tools"))
from pyrocrack.analysis import quasistatic  # noqa: E402
from pyrocrack.io import logfile  # noqa: E402

DECK = TOP / "examples" / "pyrolysis" / "in.pyrolysis"
RESULTS = pathlib.Path(__file__).resolve().parent / "results.json"
FIGURE = TOP / "docs" / "figures" / "speed-accuracy.png"
ROWS = 80
# (label, deck variables); fix gear's order 2 and 3 have one c0 set
INTEGRATORS = {
    "nve": {"integrator": "nve"},
    "gear 2": {"order": "2"},
    "gear 3": {"order": "3"},
    "gear 4": {"order": "4"},
    "gear 4 velocity": {"order": "4", "c0": "velocity"},
    "gear 5": {"order": "5"},
    "gear 5 velocity": {"order": "5", "c0": "velocity"},
}
# largest stable dt of each in this scene (benchmarks/stability, docs/fix_gear.rst), with 5 % margin
STABLE_DT = {"nve": 0.076, "gear 2": 0.074, "gear 3": 0.052, "gear 4": 0.040,
             "gear 4 velocity": 0.0375, "gear 5": 0.029, "gear 5 velocity": 0.028}
# the flagship deck's defaults (examples/pyrolysis/in.pyrolysis), and those it had before this chart
DEFAULT = {"method": "gear 4", "dt": 0.035, "T": 200.0, "damping": 1.0}
FORMER_DEFAULT = {"method": "gear 4", "dt": 0.01, "T": 200.0, "damping": 1.0}
CONVERGED_DT = 0.0025


def sweep(quick):
    """The points: every integrator over timesteps and loading times at the deck's damping,
    then the damping for gear 4 and nve at the deck's dt and T."""
    dts = [0.005, 0.01, 0.02, 0.03, 0.04, 0.06, 0.075]
    times = [50.0, 200.0] if quick else [25.0, 50.0, 100.0, 200.0, 400.0]
    methods = ["nve", "gear 4"] if quick else list(INTEGRATORS)
    points = [{"method": m, "dt": dt, "T": T, "damping": 1.0}
              for m, dt, T in itertools.product(methods, dts, times) if dt <= STABLE_DT[m]]
    for m, damping in itertools.product(["nve", "gear 4"], [0.25, 0.5, 2.0, 4.0]):
        points.append({"method": m, "dt": 0.01, "T": 200.0, "damping": damping})
    return points


def deck_args(point, args):
    steps = int(round(point["T"] / point["dt"]))
    variables = {"nx": args.nx, "ny": args.ny, "dt": repr(point["dt"]), "steps": steps,
                 "out": max(steps // ROWS, 1), "damping": point["damping"],
                 "stability": "warn", **INTEGRATORS[point["method"]]}
    return [w for k, v in variables.items() for w in ("-var", k, str(v))]


def run_point(lmp, point, work, args):
    work.mkdir(parents=True, exist_ok=True)
    log = work / "log.lammps"
    finished = subprocess.run([lmp, "-in", str(DECK), "-log", str(log), "-screen", "none",
                               "-nocite"] + deck_args(point, args), cwd=work,
                              capture_output=True, text=True)
    if finished.returncode != 0:
        return {"failed": (finished.stdout + finished.stderr).strip().splitlines()[-1:]}
    text = log.read_text()
    loop = float(re.findall(r"^Loop time of (\S+)", text, re.M)[-1])
    table = logfile.read_thermo(log)[-1]
    return {"loop_time": loop, "eps": table["eps"], "broken/bonds": table["matrix_fraction"],
            "Nseg_t/l": table["Nseg_t/l"], "work": str(work)}


def quasistatic_reference(lmp, work, args):
    """The deck's scene in its quasi-static limit (-var integrator quasistatic: run_style
    quasistatic), a step per thermo row: the breaks between two rows are found at their exact
    strains all the same. Its cost is the run's wall time."""
    folder = work / "quasistatic"
    folder.mkdir(parents=True)
    variables = {"nx": args.nx, "ny": args.ny, "steps": ROWS, "out": 1, "integrator": "quasistatic"}
    start = time.perf_counter()
    subprocess.run([lmp, "-in", str(DECK), "-log", "log.lammps", "-screen", "none", "-nocite"]
                   + [w for k, v in variables.items() for w in ("-var", k, str(v))],
                   cwd=folder, check=True, capture_output=True, text=True)
    wall = time.perf_counter() - start
    table = logfile.read_thermo(folder / "log.lammps")[-1]
    lines = (folder / "breaks.pyrolysis").read_text().splitlines()
    names = lines[0].lstrip("# ").split()
    breaks = [SimpleNamespace(**{name: float(value) for name, value in zip(names, line.split())})
              for line in lines[1:]]
    for event in breaks:
        event.atom1, event.atom2, event.type = int(event.atom1), int(event.atom2), int(event.type)
    return {"wall": wall, "eps": table["eps"], "broken/bonds": table["matrix_fraction"],
            "Nseg_t/l": table["Nseg_t/l"], "breaks": breaks}


def broken_sets_of_run(run):
    bonds = pathlib.Path(run["work"]) / quasistatic.BOND_DUMP
    return {frame[0]: quasistatic.broken_in_frame(bonds, frame)
            for frame in quasistatic.dump.split(bonds, truncated_ok=True)}


def nearest(sets_by_eps, eps):
    """The broken set of the frame at this strain, None if the reference has no frame there
    (dump frames fall every floor(steps / 10) steps, so runs of other lengths share only some)."""
    key = min(sets_by_eps, key=lambda e: abs(e - eps))
    return sets_by_eps[key] if abs(key - eps) < 1e-9 else None


def errors(run, reference, reference_sets, steps_per_eps):
    """Mean absolute differences on the common strains and 1 - mean Jaccard over the dump frames
    at strains the reference has (the last, eps_max, always)."""
    eps = np.asarray(run["eps"])
    out = {}
    for name, key in (("broken", "broken/bonds"), ("nseg", "Nseg_t/l")):
        ref = np.interp(eps, reference["eps"], reference[key])
        out[name] = float(np.mean(np.abs(np.asarray(run[key]) - ref)))
    sets = broken_sets_of_run(run)
    pairs = [(broken, reference_sets(step / steps_per_eps)) for step, broken in sets.items()
             if step > 0]
    indices = [quasistatic.jaccard(broken, ref) for broken, ref in pairs if ref is not None]
    out["jaccard"] = 1.0 - float(np.mean(indices)) if indices else float("nan")
    return out


def parse_point(text):
    """METHOD:DT:T:DAMPING, e.g. 'gear 4:0.035:200:1'."""
    method, dt, T, damping = text.split(":")
    if method not in INTEGRATORS:
        raise SystemExit(f"--add: unknown method {method!r} (have: {', '.join(INTEGRATORS)})")
    return {"method": method, "dt": float(dt), "T": float(T), "damping": float(damping)}


def measure(args):
    lmp = args.lmp
    if args.add:
        points = [parse_point(text) for text in args.add]
        results = json.loads(args.json.read_text())
    else:
        points = sweep(args.quick)
        random.Random(1).shuffle(points)    # machine load spread over all methods alike
        results = {"args": {k: v for k, v in vars(args).items() if k not in ("lmp", "add", "json", "png")},
                   "points": []}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        reference = quasistatic_reference(lmp, tmp, args)
        breaks = reference.pop("breaks")
        eps_max = 0.06
        static_sets = lambda eps: quasistatic.broken_at(breaks, eps * (1 + 1e-12))
        if not args.add:
            results["quasistatic"] = {k: reference[k] for k in ("wall", "eps", "broken/bonds",
                                                                "Nseg_t/l")}
        converged = {}
        for key in sorted({(p["T"], p["damping"]) for p in points}):
            T, damping = key
            point = {"method": "gear 4", "dt": CONVERGED_DT, "T": T, "damping": damping}
            run = run_point(lmp, point, tmp / f"converged-{T}-{damping}", args)
            sets = broken_sets_of_run(run)
            converged[key] = (run, sets)
            print(f"converged T {T} damping {damping}: {run['loop_time']:.2f} s", flush=True)
        for n, point in enumerate(points):
            run = run_point(lmp, point, tmp / f"run-{n}", args)
            entry = dict(point)
            if "failed" in run:
                entry["failed"] = run["failed"]
            else:
                steps = int(round(point["T"] / point["dt"]))
                entry["loop_time"] = run["loop_time"]
                entry["quasistatic"] = errors(run, reference, static_sets, steps / eps_max)
                ref_run, ref_sets = converged[(point["T"], point["damping"])]
                ref_steps = int(round(point["T"] / CONVERGED_DT))
                by_eps = {s / ref_steps * eps_max: b for s, b in ref_sets.items()}
                entry["converged"] = errors(run, ref_run, lambda eps: nearest(by_eps, eps),
                                            steps / eps_max)
            results["points"].append(entry)
            print(json.dumps(entry), flush=True)
    args.json.write_text(json.dumps(results, indent=1) + "\n")
    return results


def pareto(costs, errs):
    """Indices of the points no other point beats in both cost and error."""
    order = np.lexsort((errs, costs))
    front, best = [], np.inf
    for i in order:
        if errs[i] < best:
            front.append(i)
            best = errs[i]
    return front


def plot_front(ax, points, reference, metric, title):
    """Error against cost, one colour per integrator, the Pareto front and the flagship."""
    costs = np.array([p["loop_time"] for p in points])
    errs = np.array([max(p[reference][metric], 1e-6) for p in points])
    colours = dict(zip(INTEGRATORS, __import__("matplotlib").pyplot.cm.tab10.colors))
    for method in INTEGRATORS:
        mine = [i for i, p in enumerate(points) if p["method"] == method]
        if mine:
            ax.scatter(costs[mine], errs[mine], s=[8 + 4 * points[i]["T"] ** 0.5 for i in mine],
                       color=colours[method], label=method, alpha=0.8)
    front = pareto(costs, errs)
    ax.plot(costs[front], errs[front], "k--", lw=1, label="Pareto front")
    for marked, colour, name in ((DEFAULT, "red", "flagship defaults"),
                                 (FORMER_DEFAULT, "grey", "former defaults")):
        for i, p in enumerate(points):
            if all(p[k] == v for k, v in marked.items()):
                ax.scatter(costs[i], errs[i], s=160, facecolors="none", edgecolors=colour, lw=2,
                           label=f"{name} (gear 4, dt {marked['dt']}, T {marked['T']:g})")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("cost: LAMMPS loop time (s, one core)")
    ax.set_ylabel(metric)
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3, which="both")


def plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    points = [p for p in results["points"] if "failed" not in p]
    base = [p for p in points if p["damping"] == 1.0]
    figure, axes = plt.subplots(2, 3, figsize=(17, 9.5))
    panels = [("quasistatic", "broken", "(a) broken fraction: error against the quasi-static limit"),
              ("quasistatic", "jaccard", "(b) 1 − Jaccard index of the broken springs, vs quasi-static"),
              ("converged", "broken", "(c) broken fraction: error against dt → 0 (same T, damping)"),
              ("converged", "nseg", "(d) N_seg t/l: error against dt → 0 (same T, damping)")]
    for ax, (reference, metric, title) in zip([axes[0, 0], axes[0, 1], axes[1, 0], axes[1, 1]],
                                              panels):
        plot_front(ax, base, reference, metric, title)
    # (e) what does bring the dynamics to the quasi-static limit: slower loading
    times = sorted({p["T"] for p in base})
    for reference, style in (("quasistatic", "o-"), ("converged", "s--")):
        means = [np.mean([p[reference]["broken"] for p in base if p["T"] == T]) for T in times]
        sds = [np.std([p[reference]["broken"] for p in base if p["T"] == T]) for T in times]
        axes[0, 2].errorbar(times, means, yerr=sds, fmt=style, capsize=3,
                            label=f"against {'the quasi-static limit' if reference == 'quasistatic' else 'dt → 0'}")
    axes[0, 2].set_xscale("log")
    axes[0, 2].set_xlabel("loading time T = steps · dt (LJ time)")
    axes[0, 2].set_ylabel("broken fraction error (mean ± sd over all integrators and dt)")
    axes[0, 2].set_title("(e) the loading rate sets the accuracy, not the integrator", fontsize=9)
    axes[0, 2].grid(alpha=0.3, which="both")
    axes[0, 2].legend(fontsize=8)
    # (f) and stronger damping
    for method, style in (("gear 4", "o-"), ("nve", "s-")):
        sweep = sorted((p for p in points if p["method"] == method and p["dt"] == 0.01
                        and p["T"] == 200.0), key=lambda p: p["damping"])
        axes[1, 2].plot([p["damping"] for p in sweep],
                        [p["quasistatic"]["broken"] for p in sweep], style, label=method)
    axes[1, 2].set_xscale("log")
    axes[1, 2].set_xlabel("fix viscous γ (dt 0.01, T 200)")
    axes[1, 2].set_ylabel("broken fraction error against the quasi-static limit")
    axes[1, 2].set_title("(f) … and the damping", fontsize=9)
    axes[1, 2].grid(alpha=0.3, which="both")
    axes[1, 2].legend(fontsize=8)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    figure.legend(handles, labels, loc="lower center", ncol=5, fontsize=8)
    meta = results["args"]
    times = sorted({p["T"] for p in results["points"]})
    figure.suptitle(f"Speed against accuracy: {meta['nx']} × {meta['ny']} scene, one seed; (a)-(d) "
                    f"damping 1, marker size grows with the loading time T ({times[0]:g} … {times[-1]:g}); "
                    f"quasi-static reference {results['quasistatic']['wall']:.0f} s", fontsize=10)
    figure.tight_layout(rect=(0, 0.05, 1, 0.96))
    figure.savefig(path, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lmp", default=os.environ.get("PYROCRACK_LMP", str(TOP / "build/bin/lmp")))
    parser.add_argument("--nx", type=int, default=200)
    parser.add_argument("--ny", type=int, default=10)
    parser.add_argument("--quick", action="store_true", help="nve and gear 4 only, two T")
    parser.add_argument("--plot-only", action="store_true", help="redraw from results.json")
    parser.add_argument("--add", action="append", metavar="METHOD:DT:T:DAMPING",
                        help="measure these points too and add them to results.json")
    parser.add_argument("--json", type=pathlib.Path, default=RESULTS, help="results file")
    parser.add_argument("--png", type=pathlib.Path, default=FIGURE, help="figure file")
    args = parser.parse_args()
    results = json.loads(args.json.read_text()) if args.plot_only else measure(args)
    plot(results, args.png)


if __name__ == "__main__":
    main()
