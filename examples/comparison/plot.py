"""The paper's comparison figure: simulation, analytic micro-mechanics of damage (MMD) and
experiment, for the segmentation crack density N_seg t/l.

(a) against strain: the ensemble mean (and standard error) of N_seg t/l of the disorder study
    (examples/disorder, nine seeds per m at 800 x 20) against eps^m/eps_c; the MMD of
    `pyrocrack mmd` (Hashin + Nairn, the paper's laminate at 773 K, G_mc = G_dc, equal 0° and 90°
    plies) for 90° plies of 0.1-0.5 mm against its misfit / eps_c; the experiment's
    saturation 0.68 (the paper: a lower bound).
(b) saturation against ply thickness: the simulation's N_seg t/l at the end of the loading
    (examples/thickness, ny = 10 ... 40 rows) by the deck's Nseg_t/l (the count by relief in logs
    from 16 Dec 2026 on, the paper's cluster rule in older ones) and the rule-free count of
    `pyrocrack cuts` where the study wrote one, the MMD with equal plies (lambda = 1) and with
    0° plies of a fixed 0.2 mm, and the experiment.

The simulation is dimensionless: its thickness is in rows of fibres. The top axis of (b) maps it to
millimetres with a fibre spacing s = 8.6 um (Tenax HTA's 7 um diameter at v_f = 0.6, r_f = 0.407 s:
a datasheet value, not the paper's); the two abscissae of (a) are different strains (the
simulation's matrix shrinkage over the springs' critical strain, the MMD's ply misfit over the
resin's strain at break), put on one axis as the paper does.

Usage: /usr/bin/python3 examples/comparison/plot.py [--runs examples/runs]
       [--png docs/figures/comparison.png]
(--runs: the store of the disorder and thickness studies, examples/study.sh: the ensembles
nx800-m<m>-ny20 and nx800-m4-ny<ny>)
"""
import argparse
import pathlib
import re
import sys

import numpy as np

TOP = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(TOP / "tools"))
from pyrocrack.analysis import curves, cuts  # noqa: E402
from pyrocrack.theory import mmd  # noqa: E402

EXPERIMENT = 0.68
SPACING_MM = 8.6e-3
THICKNESSES_MM = (0.1, 0.2, 0.3, 0.4, 0.5)


def rows_to_mm(ny):
    return (np.asarray(ny, float) - 1) * np.sqrt(3) / 2 * SPACING_MM


def mm_to_rows(t):
    return np.asarray(t, float) / (np.sqrt(3) / 2 * SPACING_MM) + 1


def simulation_curve(folder):
    tables = curves.load_ensemble(folder, ["eps/eps_c", "Nseg_t/l"])
    grid, mean, error = curves.ensemble_average(tables, "eps/eps_c", "Nseg_t/l")
    return grid, mean, error, len(tables)


def saturation(folder):
    """Mean and standard error over the seeds of N_seg t/l at the end of the loading."""
    tables = curves.load_ensemble(folder, ["Nseg_t/l"])
    finals = np.array([t["Nseg_t/l"][-1] for t in tables])
    return finals.mean(), finals.std(ddof=1) / np.sqrt(len(finals)) if len(finals) > 1 else 0.0


def rule_free_saturation(folder, fraction=0.25):
    """Mean and standard error over the seeds of the crack bands holding at most `fraction` of
    their springs (pyrocrack cuts, at the last dump frame), as N t/l."""
    values = []
    for seed in sorted(pathlib.Path(folder).glob("seed-*")):
        atoms, bonds = seed / "dump.pyrolysis.atoms", seed / "dump.pyrolysis.bonds"
        if not (atoms.is_file() and bonds.is_file()):
            continue
        _, xs, profile, thickness, length = cuts.analyse(atoms, bonds)
        values.append(len(cuts.crack_bands(xs, profile, fraction)) * thickness / length)
    values = np.array(values)
    return values.mean(), values.std(ddof=1) / np.sqrt(len(values))


def mmd_curves(outer, thicknesses=THICKNESSES_MM, eps_max=6.2, steps=1500):
    params = mmd.load_parameters()
    eps_c = mmd.critical_strain(params)
    temperature, misfit = mmd.strain_history(eps_c, eps_max, steps, mmd.DEFAULT_TEMPERATURE_K)
    return [(t, misfit / eps_c, mmd.damage_curve(params, t, outer, temperature, misfit))
            for t in thicknesses]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", default=str(TOP / "examples" / "runs"),
                        help="the studies' store of samples (examples/study.sh)")
    parser.add_argument("--png", default=str(TOP / "docs" / "figures" / "comparison.png"))
    args = parser.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, (strain, thick) = plt.subplots(1, 2, figsize=(13, 6.2))
    highest = EXPERIMENT
    equal = mmd_curves(mmd.OuterPlies(lam=1.0))
    for t, x, curve in equal:
        strain.plot(x, curve.nseg_t_over_l, color="tab:gray", lw=1,
                    alpha=0.4 + 0.12 * THICKNESSES_MM.index(t))
    strain.plot([], [], color="tab:gray", label="MMD, 90° ply 0.1 … 0.5 mm (darker: thicker), "
                "equal 0° plies; x = misfit / ε_c")
    colours = {"2": "tab:orange", "4": "tab:blue", "10": "tab:green"}
    for m, colour in colours.items():
        folder = pathlib.Path(args.runs) / f"nx800-m{m}-ny20"
        if not folder.is_dir():
            continue
        grid, mean, error, n = simulation_curve(folder)
        strain.plot(grid, mean, color=colour, lw=2,
                    label=f"simulation m = {m}, 800 × 20, mean of {n} (band: ± s.e.)")
        strain.fill_between(grid, mean - error, mean + error, color=colour, alpha=0.3)
        highest = max(highest, float(np.max(mean + error)))
    strain.axhline(EXPERIMENT, color="k", ls="--", label="experiment: saturation ≥ 0.68")
    strain.set_xlabel("ε^m / ε_c (simulation)  ·  misfit / ε_c (MMD)")
    strain.set_ylabel("segmentation crack density N_seg · t / l")
    strain.set_xlim(0, 6.2)
    strain.set_title("(a) crack density against strain", fontsize=10)
    strain.legend(fontsize=7.5, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=1)
    strain.grid(alpha=0.3)

    thickness = re.compile(r"nx800-m4-ny(\d+)")
    found = {int(match.group(1)): folder for folder in pathlib.Path(args.runs).iterdir()
             if (match := thickness.fullmatch(folder.name))}
    rows, means, errors, free, free_errors = [], [], [], [], []
    for ny, folder in sorted(found.items()):
        mean, error = saturation(folder)
        rows.append(ny)
        means.append(mean)
        errors.append(error)
        mean, error = rule_free_saturation(folder)
        free.append(mean)
        free_errors.append(error)
        print(f"ny = {rows[-1]}: Nseg_t/l {means[-1]:.3f} ± {errors[-1]:.3f}, "
              f"cuts ≤ 25 % {mean:.3f} ± {error:.3f}")
    if rows:
        highest = max(highest, max(m + e for m, e in zip(means, errors)),
                      max(m + e for m, e in zip(free, free_errors)))
        thick.errorbar(rows_to_mm(rows), means, yerr=errors, fmt="o-", color="tab:blue",
                       capsize=3, label="simulation m = 4, N_seg t/l at the end (ε^m/ε_c = 6.2), "
                       "the deck's Nseg_t/l (the count by relief)")
        thick.errorbar(rows_to_mm(rows), free, yerr=free_errors, fmt="D-", color="tab:cyan",
                       capsize=3, label="simulation m = 4, rule-free: crack bands holding "
                       "≤ 25 % of their springs (pyrocrack cuts)")
    fixed = mmd_curves(mmd.OuterPlies(t2_mm=0.2))
    for label, family, style in (("MMD, equal 0° plies (λ = 1)", equal, "s-"),
                                 ("MMD, 0° plies of 0.2 mm", fixed, "^-")):
        thick.plot([t for t, _, _ in family], [c.nseg_t_over_l[-1] for _, _, c in family],
                   style, color="tab:gray" if "equal" in label else "tab:purple", label=label)
    thick.axhline(EXPERIMENT, color="k", ls="--", label="experiment: ≥ 0.68")
    thick.set_xlabel("90° ply thickness t (mm; simulation: rows mapped with s = 8.6 µm)")
    thick.set_ylabel("saturation of N_seg · t / l")
    thick.set_title("(b) saturation against ply thickness", fontsize=10)
    top = thick.secondary_xaxis("top", functions=(mm_to_rows, rows_to_mm))
    top.set_xlabel("simulation rows ny")
    thick.legend(fontsize=7.5, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=1)
    for axes in (strain, thick):
        axes.set_ylim(0, 1.08 * highest)
    thick.grid(alpha=0.3)
    figure.suptitle("Simulation, analytic model (MMD: Hashin's stresses, Nairn's energy release "
                    "rates) and experiment, as the paper's comparison figure", fontsize=10)
    figure.tight_layout()
    figure.savefig(args.png, dpi=140)
    print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
