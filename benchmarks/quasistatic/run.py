"""The quasi-static limit (run_style quasistatic) against the dynamics it judges, and its scaling.

  paired   the flagship deck as shipped (fix gear 4, its analysis and dumps) and the same deck with
           -var integrator quasistatic, alternately and in both orders, at 100 x 10 ... 800 x 20:
           wall time, the limit's work (breaks, avalanches, factorisations, downdates, solves,
           Newton iterations, strain tries) and its cost per break, the factor's fill, peak
           memory per atom
  scaling  the limit alone at ny 20 and nx 50 ... 51200 (1e3 to 1e6 atoms), loaded only to the
           onset (eps_max chosen for about 50 breaks, 100 steps, 11 stops, -var dumps no): the
           cost of a factorisation, a solve and a downdate against the unknowns, the fill per
           unknown, peak memory per atom
  ftol     the force tolerance of the limit at 200 x 20: cost against how far the breaks move

Times are wall seconds of LAMMPS's loop (the solver's own parts from its end-of-run line); the
machine is named in docs/benchmarks.md. Peak memory: the child's ru_maxrss (os.wait4).

Usage: /usr/bin/python3 benchmarks/quasistatic/run.py [--lmp build/bin/lmp] [--parts paired,scaling,ftol]
       [--repeats 3] [--sizes 100x10,200x20,400x20,800x20] [--json FILE] [--plot-only]
"""
import argparse
import json
import math
import os
import pathlib
import re
import statistics
import subprocess
import tempfile

TOP = pathlib.Path(__file__).resolve().parents[2]
DECK = TOP / "examples" / "pyrolysis" / "in.pyrolysis"
RESULTS = pathlib.Path(__file__).resolve().parent / "results.json"
FIGURE = TOP / "docs" / "figures" / "quasistatic-scaling.png"

LINE = re.compile(r"Quasi-static: (\d+) breaks in (\d+) avalanches; (\d+) factorisations \(([\d.e+-]+) s\), "
                  r"(\d+) downdates \(([\d.e+-]+) s\), (\d+) solves \(([\d.e+-]+) s\), (\d+) Newton "
                  r"iterations, (\d+) strain tries; (\d+) unknowns, (\d+) factor entries, ([\d.e+-]+) MB; "
                  r"([\d.e+-]+) s in the solver")
FIELDS = ("breaks", "avalanches", "factorisations", "factorise_s", "downdates", "downdate_s", "solves",
          "solve_s", "newton", "tries", "unknowns", "factor_entries", "factor_MB", "solver_s")


def run(lmp, folder, deck_text=None, **variables):
    """One run; returns loop time, atoms, peak RSS (bytes) and the limit's counters if any."""
    folder.mkdir(parents=True, exist_ok=True)
    deck = DECK
    if deck_text is not None:
        deck = folder / "in.deck"
        deck.write_text(deck_text)
    cmd = [lmp, "-in", str(deck), "-log", "log.lammps", "-screen", "none", "-nocite"]
    for name, value in variables.items():
        cmd += ["-var", name, str(value)]
    proc = subprocess.Popen(cmd, cwd=folder)
    _, status, usage = os.wait4(proc.pid, 0)
    log = (folder / "log.lammps").read_text()
    if status != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{log[-2000:]}")
    loop = re.search(r"Loop time of ([\d.e+-]+) on \d+ procs for \d+ steps with (\d+) atoms", log)
    out = {"loop_s": float(loop.group(1)), "atoms": int(loop.group(2)), "peak_bytes": usage.ru_maxrss * 1024}
    found = LINE.search(log)
    if found:
        out.update({name: float(value) for name, value in zip(FIELDS, found.groups())})
    return out


def paired(lmp, sizes, repeats, scratch):
    rows = {}
    for repeat in range(repeats):
        for nx, ny in sizes:
            order = ("gear", "quasistatic") if repeat % 2 == 0 else ("quasistatic", "gear")
            for integrator in order:
                result = run(lmp, scratch / f"{integrator}-{nx}x{ny}-{repeat}", nx=nx, ny=ny,
                             integrator=integrator)
                rows.setdefault(f"{nx}x{ny}", {}).setdefault(integrator, []).append(result)
                print(f"{integrator} {nx}x{ny} repeat {repeat}: {result['loop_s']:.3g} s", flush=True)
    return rows


def onset_strain(nx, ny, breaks=50.0, f0=0.2, m=4.0, k=100.0, vf=0.6):
    """eps_max at which about `breaks` of the 3 nx ny matrix springs have reached their threshold
    if each carried the held ply's tension k (r0 - rcore) eps (Weibull quantile)."""
    rcore = 2.0 * math.sqrt(vf * math.sqrt(3.0)) / math.sqrt(2.0 * math.pi)
    springs = 3.0 * nx * ny
    return f0 * (breaks / springs) ** (1.0 / m) / (k * (1.0 - rcore))


def scaling(lmp, nxs, scratch, ny=20):
    rows = []
    for nx in nxs:
        eps = onset_strain(nx, ny)
        result = run(lmp, scratch / f"scaling-{nx}", nx=nx, ny=ny, integrator="quasistatic",
                     eps_max=f"{eps:.6g}", steps=100, out=10, dumps="no")
        result.update(nx=nx, ny=ny, eps_max=eps)
        rows.append(result)
        print(f"scaling {nx}x{ny}: {result['atoms']} atoms, {result['breaks']:.0f} breaks, "
              f"{result['loop_s']:.3g} s", flush=True)
    return rows


def ftol(lmp, scratch, values=(1e-13, 1e-12, 1e-11, 1e-10), nx=200, ny=20):
    deck = DECK.read_text()
    rows = []
    records = {}
    for value in values:
        text, n = re.subn(r"breaks breaks\.pyrolysis$", f"breaks breaks.pyrolysis ftol {value:g}", deck,
                          flags=re.M)
        if n != 1:
            raise RuntimeError("deck edit: no run_style quasistatic line ending in the breaks keyword")
        folder = scratch / f"ftol-{value:g}"
        result = run(lmp, folder, text, nx=nx, ny=ny, integrator="quasistatic")
        lines = [l.split() for l in (folder / "breaks.pyrolysis").read_text().splitlines()[1:]]
        records[value] = [(int(w[5]), int(w[6]), float(w[2])) for w in lines]
        result["ftol"] = value
        rows.append(result)
    reference = records[values[0]]
    for row in rows:
        ours = records[row["ftol"]]
        same = [a[:2] == b[:2] for a, b in zip(ours, reference)]
        row["same_order_breaks"] = same.index(False) if False in same else len(same)
        row["breaks_total"] = len(ours)
        row["largest_strain_difference"] = max(
            (abs(a[2] - b[2]) for a, b in zip(ours, reference) if a[:2] == b[:2]), default=0.0)
        print(f"ftol {row['ftol']:g}: {row['loop_s']:.3g} s, {row['solves']:.0f} solves, "
              f"{row['same_order_breaks']} of {len(ours)} breaks as at 1e-13", flush=True)
    return rows


def median(rows, key):
    return statistics.median(r[key] for r in rows)


def report(results):
    if "paired" in results:
        print("\n| scene | atoms | fix gear 4 (s) | quasistatic (s) | ratio | breaks | avalanches | "
              "solves/break | Newton/break | factorisations | ms/break | fill/unknown | peak KB/atom gear, qs |")
        print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        for scene, runs in results["paired"].items():
            g, q = runs["gear"], runs["quasistatic"]
            breaks = q[0]["breaks"]
            print(f"| {scene} | {q[0]['atoms']} | {median(g, 'loop_s'):.3g} | {median(q, 'loop_s'):.3g} | "
                  f"{median(q, 'loop_s') / median(g, 'loop_s'):.1f} | {breaks:.0f} | {q[0]['avalanches']:.0f} | "
                  f"{q[0]['solves'] / breaks:.1f} | {q[0]['newton'] / breaks:.1f} | {q[0]['factorisations']:.0f} | "
                  f"{1e3 * median(q, 'loop_s') / breaks:.2f} | {q[0]['factor_entries'] / q[0]['unknowns']:.1f} | "
                  f"{median(g, 'peak_bytes') / g[0]['atoms'] / 1024:.2f}, "
                  f"{median(q, 'peak_bytes') / q[0]['atoms'] / 1024:.2f} |")
    if "scaling" in results:
        print("\n| atoms | unknowns | breaks | loop (s) | factorisation (ms) | solve (ms) | downdate (ms) | "
              "solves/break | fill/unknown | factor MB | peak KB/atom |")
        print("|---|---|---|---|---|---|---|---|---|---|---|")
        for r in results["scaling"]:
            print(f"| {r['atoms']} | {r['unknowns']:.0f} | {r['breaks']:.0f} | {r['loop_s']:.3g} | "
                  f"{1e3 * r['factorise_s'] / max(r['factorisations'], 1):.3g} | "
                  f"{1e3 * r['solve_s'] / max(r['solves'], 1):.3g} | "
                  f"{1e3 * r['downdate_s'] / max(r['downdates'], 1):.3g} | "
                  f"{r['solves'] / max(r['breaks'], 1):.1f} | {r['factor_entries'] / r['unknowns']:.1f} | "
                  f"{r['factor_MB']:.3g} | {r['peak_bytes'] / r['atoms'] / 1024:.2f} |")
    if "ftol" in results:
        print("\n| ftol | loop (s) | solves | Newton | breaks | same breaks in order as 1e-13 | largest strain difference |")
        print("|---|---|---|---|---|---|---|")
        for r in results["ftol"]:
            print(f"| {r['ftol']:g} | {r['loop_s']:.3g} | {r['solves']:.0f} | {r['newton']:.0f} | "
                  f"{r['breaks_total']} | {r['same_order_breaks']} | {r['largest_strain_difference']:.2g} |")


def plot(results):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = results["scaling"]
    n = [r["unknowns"] for r in rows]
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
    left.loglog(n, [1e3 * r["factorise_s"] / max(r["factorisations"], 1) for r in rows], "o-", label="factorisation")
    left.loglog(n, [1e3 * r["solve_s"] / max(r["solves"], 1) for r in rows], "s-", label="solve")
    left.loglog(n, [1e3 * r["downdate_s"] / max(r["downdates"], 1) for r in rows], "^-", label="downdate (2 rank-one)")
    ref = n[0]
    left.loglog(n, [1e3 * rows[0]["solve_s"] / max(rows[0]["solves"], 1) * x / ref for x in n], "k:",
                label="∝ unknowns")
    left.set_xlabel("unknowns (2 per fibre, ny = 20)")
    left.set_ylabel("ms per operation")
    left.set_title("run_style quasistatic: cost of its parts")
    left.legend(fontsize=8)
    right.semilogx(n, [r["factor_entries"] / r["unknowns"] for r in rows], "o-", label="factor entries per unknown")
    right.semilogx(n, [r["peak_bytes"] / r["atoms"] / 1024 for r in rows], "s-", label="peak memory, KB per atom")
    right.set_xlabel("unknowns")
    right.set_title("fill and memory")
    right.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(FIGURE, dpi=110)
    print(f"wrote {FIGURE}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--lmp", default=str(TOP / "build" / "bin" / "lmp"))
    parser.add_argument("--parts", default="paired,scaling,ftol")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--sizes", default="100x10,200x20,400x20,800x20")
    parser.add_argument("--nx-scaling", default="50,200,800,3200,12800,51200")
    parser.add_argument("--json", default=str(RESULTS))
    parser.add_argument("--plot-only", action="store_true")
    args = parser.parse_args()
    if args.plot_only:
        results = json.loads(pathlib.Path(args.json).read_text())
        report(results)
        plot(results)
        return
    parts = args.parts.split(",")
    path = pathlib.Path(args.json)
    results = json.loads(path.read_text()) if path.exists() else {}
    sizes = [tuple(map(int, s.split("x"))) for s in args.sizes.split(",")]
    work = {"paired": lambda scratch: paired(args.lmp, sizes, args.repeats, scratch),
            "scaling": lambda scratch: scaling(args.lmp, [int(x) for x in args.nx_scaling.split(",")], scratch),
            "ftol": lambda scratch: ftol(args.lmp, scratch)}
    for part in parts:
        with tempfile.TemporaryDirectory() as scratch:
            results[part] = work[part](pathlib.Path(scratch))
        path.write_text(json.dumps(results, indent=1))    # each part kept as soon as it is done
    report(results)
    if "scaling" in results:
        plot(results)


if __name__ == "__main__":
    main()
