"""Segmentation cracks counted by what they do, across the model's range: the measures of
examples/segmentation/run.sh's samples (runs/m<m>-ny<ny>/seed-<n>), their ensemble means, the
figures of docs/results.md and results.json.

Per sample and dump step (ten per run):
- relief: the deck's Nseg (compute ply/load, cuts up to 60 degrees
  from the vertical; the crack numbers of its profile file), recounted from the dumps with the
  Python reference (disagreements are listed in results.json), with each threshold (relaxed,
  share, cut) at 0.25 and 0.75 for the band, along cuts up to 30 degrees and along vertical cuts
  alone (incline 0, the count before the inclined cuts), and with bins of two lattice spacings;
- rule: the paper's cluster rule (Nseg_rule, span reach join rhombus);
- dips: the dips of the ply's load profile whose load recovers on both sides to at least twice
  their bottom (ply_load.relief_dips; the issue's load-profile cross-check);
- cuts: `pyrocrack cuts`, crack bands holding at most 25 % of their springs (at four strains;
  the band half-width 0.35 t and the pitch 0.1 t);
- topology: the through-bands of the bond topology (pyrocrack.analysis.through_bands: least-
  holding paths across the ply at most 1/2 of the undamaged lattice's, ridges of 4 springs; its
  band: 1/3 and 2/3, ridges of 2 and 8), and the audit of the count against them: bands no
  counted crack lies on, counted cracks on no band, bands counted twice;
- load: the ply's load fraction, and the strain where it falls below 10 % (saturation).
Onsets (thermo every 100 steps): segmentation, the first crack counted by relief; delamination,
the first ply thickness of broken springs along one interface (a count of interface springs, not
yet a delamination beside a crack: docs/results.md). The MMD's initiation of both from
`pyrocrack mmd` (the paper's laminate, equal plies, rows mapped to mm with s = 8.6 um).

Usage: /usr/bin/python3 examples/segmentation/analyse.py [runs] [--figures docs/figures]
       [--plot-only]
"""
import argparse
import json
import math
import multiprocessing
import pathlib
import sys

import numpy as np

TOP = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(TOP / "tools"))
from pyrocrack.analysis import cuts, ply_load, through_bands  # noqa: E402
from pyrocrack.analysis.ply import boundary_rows  # noqa: E402
from pyrocrack.analysis.quasistatic import parse_bond_coeffs  # noqa: E402
from pyrocrack.io import dump  # noqa: E402
from pyrocrack.runs import sample  # noqa: E402
from pyrocrack.theory import mmd  # noqa: E402

MS = (2, 4, 10)
NYS = (10, 20, 30, 40, 60)
CUT_DUMPS = (2, 3, 5, 10)    # of the ten dumps of a run: eps/eps_c = 1.2, 1.9, 3.1, 6.2
VARIANTS = [(k, v) for k in ("relaxed", "share", "cut") for v in (0.25, 0.75)]
TOPOLOGY_VARIANTS = [(1 / 3, 4.0), (2 / 3, 4.0), (0.5, 2.0), (0.5, 8.0)]
SATURATION_LOAD = 0.1
SPACING_MM = 8.6e-3
ROW = math.sqrt(3.0) / 2.0


def compute_count(rows):
    """The compute's count in a block of its profile: the distinct crack numbers (column 5), or
    in a file written before the inclined cuts (5 columns, a flag) its runs of flagged bins."""
    if rows.shape[1] == 5:
        flagged = np.concatenate([[0], rows[:, 4] > 0, [0]]).astype(int)
        return int(np.sum(np.diff(flagged) == 1))
    return len(set(rows[rows[:, 4] > 0, 4].tolist()))


class DumpProfile:
    """The ply's rows' strain and its load per bin at one dump step, from the dumps (the Python
    reference, tools/pyrocrack/analysis/ply_load.py), to count the cracks by relief with any
    thresholds, inclination and bin width. lattice: dump.lattice_at's positions, pairs and
    types; box: the atom dump's x bounds."""

    def __init__(self, lattice, box, eps, laws, width=1.0):
        positions, pairs, types = lattice
        lo, hi = box
        count = max(1, math.floor((hi - lo) / width + 0.5))
        self.lo, self.width = lo, (hi - lo) / count
        edges = lo + self.width * np.arange(count + 1)
        carried, undamaged = ply_load.profile(positions, pairs, types, laws, eps, [1], [2], edges)
        load = np.divide(carried, undamaged, out=np.ones_like(carried), where=undamaged > 0)
        ply = np.unique(pairs[np.isin(types, [1, 2])])
        spacing = max(law.r0 for law in laws.values() if hasattr(law, "rcore"))
        is_ply = np.zeros(len(positions), dtype=bool)
        is_ply[ply] = True
        boundary, _, _ = boundary_rows(positions, pairs, types, is_ply, spacing)
        y = positions[boundary, 1]
        top, bottom = y > np.median(positions[ply, 1]), y <= np.median(positions[ply, 1])
        # the compute's rows (pyrocrack_ply_load.h, Rows::between): rows as the ply is now
        self.rows = ply_load.rows_between(y[bottom].mean(), y[top].mean(),
                                          round(len(ply) / (0.5 * len(y))))
        self.strain, self.shrinkage, cover = ply_load.row_sums(
            positions, pairs, types, laws, eps, [1], [2], lo, self.width, count, self.rows)
        present = np.flatnonzero(cover.sum(axis=1) > 0)
        self.first, self.last = int(present[0]), int(present[-1])
        self.load = np.where(cover.sum(axis=0) > 0, load, 0.0)
        # the cuts' openings, read once for all the counts below
        self.cuts = ply_load.InclinedCuts(self.strain, self.shrinkage, self.load, self.lo,
                                          self.width, self.first, self.last)

    def count(self, relaxed=0.5, share=0.5, cut=0.5, incline=60.0):
        """The count with these thresholds; with incline 0, as the compute's incline 0, the
        rows are not kept and the halves not looked at (keyword through)."""
        shifts = ply_load.max_shift(math.radians(incline), self.first, self.last, self.rows[1],
                                    self.width)
        return len(self.cuts.cracks(shifts, relaxed, share, cut, through=incline > 0))


def atoms_box(path):
    with open(path) as handle:
        for line in handle:
            if line.startswith("ITEM: BOX BOUNDS"):
                return [float(v) for v in next(handle).split()[:2]]
    raise ValueError(f"{path}: no BOX BOUNDS")


def topology_measures(lattice, rows):
    """The through-bands of the bond topology at a dump step (their number at the default
    thresholds and the least and most over TOPOLOGY_VARIANTS) and the audit of the compute's
    counted cracks (the profile block `rows`) against them."""
    profile = through_bands.holding(*lattice)
    bands = through_bands.bands_in(profile)
    variants = [len(through_bands.bands_in(profile, f, p).groups) for f, p in TOPOLOGY_VARIANTS]
    counted = [(lo, hi) for lo, hi, _, _ in ply_load.crack_runs(rows)]
    missed, alone, twice = through_bands.audit(bands.x, bands.groups, counted,
                                               profile.edges[1] - profile.edges[0])
    return {"bands": len(bands.groups), "low": min(variants), "high": max(variants),
            "missed": len(missed), "alone": len(alone), "twice": len(twice)}


def first_strain(strain, values, threshold):
    hit = np.flatnonzero(np.asarray(values) >= threshold)
    return float(strain[hit[0]]) if len(hit) else math.nan


def sample_measures(seed, nx, ny, with_cuts=True):
    record = sample.read_record(seed)
    profile = ply_load.read_profile(seed / "profile.pyrolysis")
    laws = parse_bond_coeffs(seed / "pyrolysis.final.data")
    t, length = (ny - 1) * ROW, nx - 1.0
    per = t / length
    steps = np.asarray(record["Step"], dtype=float)

    def at(column, step):
        """A thermo column at a dump step (thermo every 100 steps, dumps every 571)."""
        return float(np.interp(step, steps, record[column]))

    out = {k: [] for k in ("step", "strain", "relief", "rule", "dips", "load", "relieved",
                           "wide", "low", "high", "vertical", "incline30", "cuts", "topology",
                           "topology_low", "topology_high", "missed", "alone", "twice")}
    out["disagree"] = []
    out["name"] = seed.name
    every = list(profile)[1] if len(profile) > 1 else 1
    cut_steps = {k * every for k in CUT_DUMPS}
    lattices = dump.Lattices(seed / "dump.pyrolysis.atoms", seed / "dump.pyrolysis.bonds")
    box = atoms_box(seed / "dump.pyrolysis.atoms")
    for step, rows in profile.items():
        if step == 0 or step > steps[-1]:
            continue
        counted = compute_count(rows)
        lattice = lattices.at(step)[1:]
        reference = DumpProfile(lattice, box, at("eps", step), laws)
        recount = reference.count()
        if recount != counted:
            out["disagree"].append((step, counted, recount))
        variants = [reference.count(**{k: v}) for k, v in VARIANTS]
        out["step"].append(step)
        out["strain"].append(at("eps/eps_c", step))
        out["relief"].append(counted * per)
        out["rule"].append(at("Nseg_rule_t/l", step))
        out["load"].append(at("load", step))
        out["relieved"].append(at("relieved", step))
        out["low"].append(min(variants) * per)
        out["high"].append(max(variants) * per)
        out["vertical"].append(reference.count(incline=0.0) * per)
        out["incline30"].append(reference.count(incline=30.0) * per)
        out["dips"].append(int(np.sum(ply_load.relief_dips(np.nan_to_num(rows[:, 1]))[2])) * per)
        out["wide"].append(DumpProfile(lattice, box, at("eps", step), laws, 2.0).count() * per)
        cut = math.nan
        if with_cuts and step in cut_steps:
            xs, holding, _, _ = cuts.analyse_lattice(*lattice, pitch=max(1.0, round(0.1 * t)))
            cut = len(cuts.crack_bands(xs, holding, 0.25)) * per
        out["cuts"].append(cut)
        topology = topology_measures(lattice, rows)
        out["topology"].append(topology["bands"] * per)
        out["topology_low"].append(topology["low"] * per)
        out["topology_high"].append(topology["high"] * per)
        for key in ("missed", "alone", "twice"):
            out[key].append(topology[key])
    strain = np.asarray(record["eps/eps_c"])
    load = np.asarray(record["load"])
    below = np.flatnonzero(load <= SATURATION_LOAD)
    saturation = float(strain[below[0]]) if len(below) else math.nan
    at_saturation = (float(np.interp(saturation, strain, record["Nseg_t/l"]))
                     if len(below) else math.nan)
    delaminated = np.maximum(record["delam_top"], record["delam_bottom"]) / 2.0
    out["saturation_strain"] = saturation
    out["at_saturation"] = at_saturation
    out["onset_segmentation"] = first_strain(strain, record["Nseg"], 1)
    out["onset_delamination"] = first_strain(strain, delaminated, t)
    out["final"] = {k: record[k][-1] for k in ("Nseg_t/l", "Nseg_rule_t/l", "load", "spacing",
                                                "porosity", "closed", "open")}
    return out


def mean_and_error(values):
    values = np.asarray(values, dtype=float)
    good = ~np.isnan(values)
    if not good.any():
        return math.nan, math.nan
    mean = float(values[good].mean())
    error = float(values[good].std(ddof=1) / math.sqrt(good.sum())) if good.sum() > 1 else 0.0
    return mean, error


def finished_samples(folder):
    """The samples of an ensemble that finished (a failed or interrupted one has no final data
    file)."""
    return [seed for seed in sorted(folder.glob("seed-*"))
            if (seed / "pyrolysis.final.data").is_file()]


def ensemble(samples):
    """The means and standard errors over an ensemble's sample_measures."""
    if not samples:
        return None
    size = min(len(s["step"]) for s in samples)
    result = {"seeds": len(samples), "strain": samples[0]["strain"][:size]}
    result["disagree"] = {s["name"]: s["disagree"] for s in samples if s["disagree"]}
    for key in ("relief", "rule", "dips", "load", "relieved", "wide", "low", "high", "vertical",
                "incline30", "cuts", "topology", "topology_low", "topology_high", "missed",
                "alone", "twice"):
        stats = [mean_and_error([s[key][k] for s in samples]) for k in range(size)]
        result[key] = [m for m, _ in stats]
        result[key + "_error"] = [e for _, e in stats]
    for key in ("saturation_strain", "at_saturation", "onset_segmentation", "onset_delamination"):
        result[key] = mean_and_error([s[key] for s in samples])
    result["final"] = {k: mean_and_error([s["final"][k] for s in samples])
                       for k in samples[0]["final"]}
    return result


def rows_to_mm(ny):
    return (np.asarray(ny, float) - 1) * ROW * SPACING_MM


def mmd_onsets(nys, eps_max=6.2, steps=1500):
    """MMD initiation of segmentation and delamination (misfit / eps_c) per ply thickness."""
    params = mmd.load_parameters()
    eps_c = mmd.critical_strain(params)
    temperature, misfit = mmd.strain_history(eps_c, eps_max, steps, mmd.DEFAULT_TEMPERATURE_K)
    out = []
    for t in rows_to_mm(nys):
        curve = mmd.damage_curve(params, float(t), mmd.OuterPlies(lam=1.0), temperature, misfit)
        at = lambda k: float(misfit[k] / eps_c) if k is not None else math.nan  # noqa: E731
        out.append((float(t), at(curve.first_crack), at(curve.first_delamination)))
    return out


def plot_measures(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figure, grid = plt.subplots(len(MS), len(NYS), figsize=(20, 10.5), sharex=True, sharey=True)
    for r, m in enumerate(MS):
        for c, ny in enumerate(NYS):
            axes = grid[r, c]
            res = results.get(f"m{m}-ny{ny}")
            axes.set_title(f"m = {m}, ny = {ny}" + (f" ({res['seeds']} seeds)" if res else
                                                    " (not run)"), fontsize=9)
            axes.grid(alpha=0.3)
            if not res:
                continue
            x = np.asarray(res["strain"])
            relief, error = np.asarray(res["relief"]), np.asarray(res["relief_error"])
            axes.fill_between(x, res["low"], res["high"], color="tab:red", alpha=0.15, lw=0)
            axes.errorbar(x, relief, yerr=error, color="tab:red", lw=2, capsize=2,
                          label="relief (the count), ± s.e.; band: each threshold 0.25-0.75")
            axes.plot(x, res["wide"], color="tab:red", ls=":", lw=1.2,
                      label="relief with bins of 2 lattice spacings")
            axes.plot(x, res["incline30"], color="tab:purple", ls="-.", lw=1.0,
                      label="relief along cuts up to 30° from the vertical (the count: 60°)")
            axes.plot(x, res["vertical"], color="tab:orange", lw=1.0,
                      label="relief along vertical cuts alone (incline 0)")
            axes.plot(x, res["dips"], color="tab:green", ls="--", lw=1.2,
                      label="dips of the ply's load (recovers to 2x its bottom)")
            cutx = [xi for xi, v in zip(x, res["cuts"]) if not math.isnan(v)]
            cuty = [v for v in res["cuts"] if not math.isnan(v)]
            cute = [e for v, e in zip(res["cuts"], res["cuts_error"]) if not math.isnan(v)]
            axes.errorbar(cutx, cuty, yerr=cute, fmt="D", color="tab:blue", ms=4, capsize=2,
                          label="pyrocrack cuts: bands holding ≤ 25 % of their springs")
            axes.plot(x, res["rule"], color="0.45", lw=1.2,
                      label="the paper's cluster rule (span reach join rhombus)")
            if "topology" in res:
                axes.fill_between(x, res["topology_low"], res["topology_high"], color="k",
                                  alpha=0.08, lw=0)
                axes.plot(x, res["topology"], color="k", lw=1.2, marker=".",
                          label="through-bands of the bond topology (rule-free); band: "
                                "1/3-2/3 of the undamaged, ridges 2-8 springs")
            axes.axhline(0.68, color="k", ls="--", lw=0.8)
            if r == len(MS) - 1:
                axes.set_xlabel("ε^m / ε_c")
            if c == 0:
                axes.set_ylabel("N_seg · t / l")
    grid[0, 0].set_ylim(0, 2.6)
    handles, labels = grid[1, 1].get_legend_handles_labels()
    figure.legend(handles + [plt.Line2D([], [], color="k", ls="--", lw=0.8)],
                  labels + ["experiment: 0.68 (a lower bound)"], loc="lower center", ncol=3,
                  fontsize=9)
    figure.suptitle("Segmentation crack density by relief against the rule-free cross-checks, "
                    "800 fibres per row (means over the seeds)", fontsize=12)
    figure.tight_layout(rect=(0, 0.07, 1, 0.97))
    figure.savefig(path, dpi=90)
    plt.close(figure)


def plot_load(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figure, panels = plt.subplots(1, len(MS), figsize=(16, 4.6), sharey=True)
    for axes, m in zip(panels, MS):
        for ny in NYS:
            res = results.get(f"m{m}-ny{ny}")
            if not res:
                continue
            line, = axes.semilogy(res["strain"], res["load"], "o-", ms=3, label=f"ny = {ny}")
            s, e = res["saturation_strain"]
            if not math.isnan(s):
                axes.errorbar([s], [SATURATION_LOAD], xerr=[e], fmt="v", color=line.get_color(),
                              ms=7, capsize=3)
        axes.axhline(SATURATION_LOAD, color="k", ls=":", lw=0.8)
        axes.set_title(f"m = {m}: the ply's load (▼ saturation: load ≤ 10 %, ± s.e.)",
                       fontsize=10)
        axes.set_xlabel("ε^m / ε_c")
        axes.grid(alpha=0.3, which="both")
        axes.legend(fontsize=8)
    panels[0].set_ylabel("load fraction: ΣN / ΣN0 (undamaged ply, same strain)")
    figure.tight_layout()
    figure.savefig(path, dpi=90)
    plt.close(figure)


def plot_onsets(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figure, axes = plt.subplots(figsize=(8, 5))
    for m, marker in zip(MS, "os^"):
        nys = [ny for ny in NYS if results.get(f"m{m}-ny{ny}")]
        seg = [results[f"m{m}-ny{ny}"]["onset_segmentation"] for ny in nys]
        delam = [results[f"m{m}-ny{ny}"]["onset_delamination"] for ny in nys]
        axes.errorbar(rows_to_mm(nys), [s for s, _ in seg], yerr=[e for _, e in seg],
                      fmt=marker + "-", color="tab:red", capsize=3, alpha=0.5 + 0.2 * MS.index(m),
                      label=f"simulation m = {m}: first segmentation crack (relief)")
        axes.errorbar(rows_to_mm(nys), [s for s, _ in delam], yerr=[e for _, e in delam],
                      fmt=marker + "--", color="tab:green", capsize=3,
                      alpha=0.5 + 0.2 * MS.index(m),
                      label=f"simulation m = {m}: one ply thickness of broken interface springs")
    onsets = mmd_onsets(NYS)
    axes.plot([t for t, _, _ in onsets], [c for _, c, _ in onsets], "k-", lw=2,
              label="MMD: initiation of segmentation (misfit / ε_c)")
    axes.plot([t for t, _, _ in onsets], [d for _, _, d in onsets], "k--", lw=2,
              label="MMD: initiation of delamination")
    axes.set_xlabel("90° ply thickness (mm; rows × √3/2 × 8.6 µm)")
    axes.set_ylabel("initiation strain: ε^m / ε_c (simulation), misfit / ε_c (MMD)")
    axes.set_title("The paper's Fig. 3dplot (b): initiation against ply thickness", fontsize=10)
    axes.grid(alpha=0.3)
    axes.legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    plt.close(figure)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="?", default=str(pathlib.Path(__file__).parent / "runs"))
    parser.add_argument("--figures", default=str(TOP / "docs" / "figures"))
    parser.add_argument("--nx", type=int, default=800)
    parser.add_argument("--no-cuts", action="store_true", help="skip pyrocrack cuts (slow)")
    parser.add_argument("--jobs", type=int, default=2, help="samples analysed at once")
    parser.add_argument("--plot-only", action="store_true",
                        help="redraw the figures from results.json, analyse nothing")
    args = parser.parse_args()
    figures = pathlib.Path(args.figures)
    saved = pathlib.Path(__file__).parent / "results.json"
    if args.plot_only:
        plot(json.loads(saved.read_text()), figures)
        return
    runs = pathlib.Path(args.runs)
    ensembles = {(m, ny): finished_samples(runs / f"m{m}-ny{ny}") for m in MS for ny in NYS}
    # the thickest plies first: they take longest, and the last samples done are short ones
    jobs = sorted(((seed, args.nx, ny, not args.no_cuts)
                   for (_, ny), seeds in ensembles.items() for seed in seeds),
                  key=lambda job: -job[2])
    with multiprocessing.Pool(args.jobs) as pool:
        done = dict(zip((job[0] for job in jobs),
                        pool.starmap(sample_measures, jobs, chunksize=1)))
    results = {}
    for (m, ny), seeds in ensembles.items():
        res = ensemble([done[seed] for seed in seeds])
        if not res:
            continue
        results[f"m{m}-ny{ny}"] = res
        s, e = res["saturation_strain"]
        f = res["final"]
        print(f"m {m:2d} ny {ny:2d} ({res['seeds']} seeds): relief at the end "
              f"{f['Nseg_t/l'][0]:.3f} ± {f['Nseg_t/l'][1]:.3f}, rule "
              f"{f['Nseg_rule_t/l'][0]:.3f}, saturation (load ≤ 10 %) at "
              f"{s:.2f} ± {e:.2f} with {res['at_saturation'][0]:.3f}; onsets "
              f"segmentation {res['onset_segmentation'][0]:.2f}, delamination "
              f"{res['onset_delamination'][0]:.2f}", flush=True)
    saved.write_text(json.dumps(results, indent=1))
    plot(results, figures)


def plot(results, figures):
    plot_measures(results, figures / "segmentation-measures.png")
    plot_load(results, figures / "segmentation-load.png")
    plot_onsets(results, figures / "segmentation-onset.png")


if __name__ == "__main__":
    main()
