"""Largest stable timestep of each integrator in the paper's scene: predicted and measured.

Predicted: dt* = u*(N, c0, zeta) / omega_max, with omega_max = sqrt(6 k / m), the M-point mode of
the triangular spring lattice (docs/fix_gear.rst), zeta = gamma / (2 m omega_max) the damping ratio
of `fix viscous gamma` at that frequency, and u* the smallest omega dt at which the one-step
amplification matrix of the scheme on x'' = -omega^2 x - 2 zeta omega x' gets an eigenvalue
outside the unit circle. u* is computed here from the matrix with numpy (an independent check of
pyrocrack::gear::stability_limit, which fix gear uses); fix nve is velocity Verlet (order 2).

Measured: examples/pyrolysis/in.pyrolysis with thresholds out of reach (no spring breaks, the
lattice stays linear), loaded by eps up to 0.001; a timestep is stable when the potential energy
at the end is within 5 % of that of a run with dt = 0.005 (an unstable mode grows without bound
and takes PE with it) and fix gear did not stop the run. Bisection between a stable and an
unstable dt to 0.5 %.

Usage: /usr/bin/python3 benchmarks/stability/run.py [--lmp build/bin/lmp] [--out DIR]
Writes DIR/stability.json and DIR/stability.png (default: docs/figures/).
"""
import argparse
import json
import math
import os
import pathlib
import subprocess
import sys
import tempfile

import numpy as np

TOP = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(TOP / "tools"))
from pyrocrack.io import logfile  # noqa: E402

DECK = TOP / "examples" / "pyrolysis" / "in.pyrolysis"
# Gear's corrector coefficients c_0 .. c_N (Allen & Tildesley 1987, Table E.2)
CORRECTOR = {
    (2, "position"): [0, 1, 1],
    (3, "position"): [1 / 6, 5 / 6, 1, 1 / 3],
    (4, "position"): [19 / 120, 3 / 4, 1, 1 / 2, 1 / 12],
    (4, "velocity"): [19 / 90, 3 / 4, 1, 1 / 2, 1 / 12],
    (5, "position"): [3 / 20, 251 / 360, 1, 11 / 18, 1 / 6, 1 / 60],
    (5, "velocity"): [3 / 16, 251 / 360, 1, 11 / 18, 1 / 6, 1 / 60],
}
INTEGRATORS = [("nve", None, None)] + [("gear", n, law) for n, law in CORRECTOR]


def label(integrator, order, law):
    return "fix nve" if integrator == "nve" else f"gear {order} {law}"


def amplification(c, zeta, u):
    """One predict + correct step of the scaled Nordsieck vector on the damped oscillator."""
    n = len(c)
    pascal = np.array([[math.comb(j, i) for j in range(n)] for i in range(n)], float)
    w = np.zeros(n)
    w[0], w[1], w[2] = -u * u / 2, -zeta * u, -1.0
    return (np.eye(n) + np.outer(c, w)) @ pascal


def stability_limit(c, zeta, tolerance=1e-7):
    """Smallest u with spectral radius above 1 (scan, then bisection)."""
    radius = lambda u: max(abs(np.linalg.eigvals(amplification(np.array(c, float), zeta, u))))
    grid = np.arange(0.01, 3.0, 0.01)
    first = next(u for u in grid if radius(u) > 1 + 1e-9)
    lo, hi = first - 0.01, first
    while hi - lo > tolerance:
        mid = (lo + hi) / 2
        lo, hi = (lo, mid) if radius(mid) > 1 + 1e-9 else (mid, hi)
    return (lo + hi) / 2


def run_scene(lmp, work, integrator, order, law, dt, args):
    log = work / "log.stability"
    command = [lmp, "-in", str(DECK), "-log", str(log), "-screen", "none", "-nocite",
               "-var", "nx", str(args.nx), "-var", "ny", str(args.ny),
               "-var", "F0", "1e6", "-var", "F0i", "1e6", "-var", "eps_max", "0.001",
               "-var", "steps", str(args.steps), "-var", "out", str(args.steps // 10),
               "-var", "dt", repr(dt), "-var", "integrator", integrator, "-var", "stability", "warn"]
    if integrator == "gear":
        command += ["-var", "order", str(order), "-var", "c0", law]
    finished = subprocess.run(command, cwd=work, capture_output=True, text=True)
    if finished.returncode != 0:
        return math.inf
    runs = logfile.read_thermo(log)
    pe = runs[-1]["PotEng"][-1] if runs else math.inf
    return pe if math.isfinite(pe) else math.inf


def measure_limit(lmp, work, integrator, order, law, predicted, args):
    reference = run_scene(lmp, work, integrator, order, law, 0.005, args)
    stable = lambda dt: abs(run_scene(lmp, work, integrator, order, law, dt, args) /
                            reference - 1) < 0.05
    lo, hi = 0.5 * predicted, 1.5 * predicted
    if not stable(lo) or stable(hi):
        raise RuntimeError(f"{label(integrator, order, law)}: limit not between {lo} and {hi}")
    while hi - lo > 0.005 * lo:
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if stable(mid) else (lo, mid)
    return lo, hi


def plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figure, axes = plt.subplots(figsize=(7, 4.2))
    names = [r["integrator"] for r in results]
    x = np.arange(len(results))
    axes.bar(x - 0.2, [r["predicted_dt"] for r in results], 0.4, label="predicted: u*(ζ) / ω_max")
    axes.bar(x + 0.2, [r["measured_dt"][0] for r in results], 0.4,
             label="measured: largest stable dt (bisection)")
    for i, r in enumerate(results):
        axes.text(i + 0.2, r["measured_dt"][0], f"{r['measured_dt'][0]:.4f}", ha="center",
                  va="bottom", fontsize=7)
        axes.text(i - 0.2, r["predicted_dt"], f"{r['predicted_dt']:.4f}", ha="center",
                  va="bottom", fontsize=7)
    axes.set_xticks(x, names, rotation=20)
    axes.set_ylabel("largest stable timestep dt (LJ time)")
    meta = results[0]
    axes.set_title(f"Stability limit in the paper's scene ({meta['nx']} × {meta['ny']}, "
                   f"k = 100, m = 1, γ = 1: ω_max = {meta['omega_max']:.2f}, ζ = {meta['zeta']:.4f})",
                   fontsize=9)
    axes.legend(fontsize=8, loc="upper right")
    figure.tight_layout()
    figure.savefig(path, dpi=150)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lmp", default=os.environ.get("PYROCRACK_LMP", str(TOP / "build/bin/lmp")))
    parser.add_argument("--out", default=str(TOP / "docs" / "figures"))
    parser.add_argument("--nx", type=int, default=100)
    parser.add_argument("--ny", type=int, default=10)
    parser.add_argument("--steps", type=int, default=4000)
    args = parser.parse_args()
    k, mass, gamma = 100.0, 1.0, 1.0
    omega_max = math.sqrt(6 * k / mass)
    zeta = gamma / (2 * mass * omega_max)
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for integrator, order, law in INTEGRATORS:
            c = CORRECTOR[(2, "position") if integrator == "nve" else (order, law)]
            u_star = stability_limit(c, zeta)
            predicted = u_star / omega_max
            lo, hi = measure_limit(args.lmp, pathlib.Path(tmp), integrator, order, law,
                                   predicted, args)
            results.append({"integrator": label(integrator, order, law), "u_star": u_star,
                            "predicted_dt": predicted, "measured_dt": [lo, hi],
                            "omega_max": omega_max, "zeta": zeta, "nx": args.nx, "ny": args.ny,
                            "steps": args.steps})
            print(f"{label(integrator, order, law):20s} u* = {u_star:.4f}  predicted dt < "
                  f"{predicted:.5f}  measured stable {lo:.5f}, unstable {hi:.5f}  "
                  f"({100 * (lo / predicted - 1):+.1f} %)", flush=True)
    out = pathlib.Path(args.out)
    (out / "stability.json").write_text(json.dumps(results, indent=1) + "\n")
    plot(results, out / "stability.png")


if __name__ == "__main__":
    main()
