"""The interface parameters against the paper's order of damage: the measures of
examples/delamination/run.sh's samples (runs/F0i<F0i>-mi<mi>-ki<ki>-ny<ny>[-d<d>]/seed-<n>),
their ensemble means, the figures of docs/results.md and results.json.

Per sample, from its thermo (every 100 steps):
- onset of segmentation: the first crack counted by relief (Nseg >= 1);
- saturation: the strain at which the ply carries at most 10 % of the undamaged ply's load;
- onset of delamination: the first delamination (compute ply/load: a debond of the
  interface at least `delamination` ply thicknesses long beside a segmentation crack's foot);
- the crack density there, against the one at saturation: the paper's "micro-delaminations
  usually start to occur when the crack density has already reached high values";
- the delaminated fraction of the interfaces at the end.
The paper's order, stated before the scan was run: segmentation first (its onset before the
delamination's), delamination near saturation (the crack density at the delamination onset at
least 0.8 of its value at saturation), and later or never for thin plies (at ny = 10 the
delamination onset, relative to saturation, later than at ny = 40, or no delamination by the end).
An interface that delaminates at no thickness shows no order: the thick ply (ny = 40) must
delaminate within the run. Variants: -d<d> a least length of d ply thicknesses (the deck's
delam_min; default 0.5), -L<n> of n lattice spacings at every thickness.

Usage: /usr/bin/python3 examples/delamination/analyse.py [runs] [--figures docs/figures]
"""
import argparse
import importlib.util
import json
import math
import pathlib
import re
import sys

import numpy as np

TOP = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(TOP / "tools"))
from pyrocrack.runs import sample  # noqa: E402


def _segmentation_study():
    """examples/segmentation/analyse.py (the same file name as this one, so loaded by path): its
    ensemble statistics, the MMD's initiation strains and the rows-to-mm scale."""
    path = TOP / "examples" / "segmentation" / "analyse.py"
    spec = importlib.util.spec_from_file_location("segmentation_analyse", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


SEGMENTATION = _segmentation_study()
mean_and_error = SEGMENTATION.mean_and_error

SATURATION_LOAD = 0.1
HIGH_DENSITY = 0.8
NAME = re.compile(r"F0i(?P<F0i>[\d.]+)-mi(?P<mi>[\d.]+)-ki(?P<ki>[\d.]+)-ny(?P<ny>\d+)"
                  r"(?:-d(?P<d>[\d.]+)|-L(?P<L>[\d.]+))?$")


def first_strain(strain, values, threshold):
    hit = np.flatnonzero(np.asarray(values) >= threshold)
    return float(strain[hit[0]]) if len(hit) else math.nan


def sample_measures(folder):
    record = sample.read_record(folder)
    strain = np.asarray(record["eps/eps_c"], dtype=float)
    density = np.asarray(record["Nseg_t/l"], dtype=float)
    load = np.asarray(record["load"], dtype=float)
    below = np.flatnonzero(load <= SATURATION_LOAD)
    saturation = float(strain[below[0]]) if len(below) else math.nan
    onset = first_strain(strain, record["delaminations"], 1)
    at = lambda x: float(np.interp(x, strain, density)) if not math.isnan(x) else math.nan  # noqa: E731
    return {
        "onset_segmentation": first_strain(strain, record["Nseg"], 1),
        "saturation": saturation,
        "onset_delamination": onset,
        "density_at_onset": at(onset),
        "density_at_saturation": at(saturation),
        "delaminated_end": float(record["delaminated"][-1]),
        "delaminations_end": float(record["delaminations"][-1]),
        "density_end": float(density[-1]),
        "end_strain": float(strain[-1]),
        "curve": {"strain": strain.tolist(), "delaminated": list(map(float, record["delaminated"])),
                  "density": density.tolist()},
    }


def ensemble(folder):
    samples = [sample_measures(seed) for seed in sorted(folder.glob("seed-*"))
               if (seed / "pyrolysis.final.data").is_file()]
    if not samples:
        return None
    out = {"seeds": len(samples)}
    for key in samples[0]:
        if key != "curve":
            out[key] = mean_and_error([s[key] for s in samples])
    # a sample without a delamination by the end counts as never: the mean is over those that
    # have one, and how many do is given
    out["delaminated_samples"] = sum(not math.isnan(s["onset_delamination"]) for s in samples)
    ratios = [s["density_at_onset"] / s["density_at_saturation"] for s in samples
              if not math.isnan(s["onset_delamination"]) and s["density_at_saturation"] > 0]
    out["density_ratio"] = mean_and_error(ratios) if ratios else (math.nan, math.nan)
    out["curve"] = samples[0]["curve"]
    return out


def paper_order(results, key):
    """The three statements for one interface (key without -ny): each True, False or None (not
    run)."""
    base, _, variant = key.partition("/")
    cells = {ny: results.get(f"{base}-ny{ny}{variant}") for ny in (10, 20, 40)}
    if any(c is None for c in cells.values()):
        return None
    if math.isnan(cells[40]["onset_delamination"][0]):
        return {"delaminates at ny 40": False}
    first = all(c["onset_delamination"][0] > c["onset_segmentation"][0]
                or math.isnan(c["onset_delamination"][0]) for c in cells.values())
    near = all(math.isnan(c["onset_delamination"][0]) or c["density_ratio"][0] >= HIGH_DENSITY
               for c in cells.values())
    thin, thick = cells[10], cells[40]

    def relative(c):
        onset = c["onset_delamination"][0]
        return math.inf if math.isnan(onset) else onset / c["saturation"][0]

    later = relative(thin) > relative(thick)
    return {"delaminates at ny 40": True, "segmentation first": first, "near saturation": near,
            "later or never for thin plies": later,
            "onset / saturation, ny 10 20 40": [round(relative(cells[ny]), 2)
                                                for ny in (10, 20, 40)]}


def plot_onsets(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker
    figure, panels = plt.subplots(1, 3, figsize=(15, 5.2), sharey=True)
    series = [(("4", "100", None), "o", "-", "C3", "m_i = 4, k_i = 100, least length t/2"),
              (("10", "100", None), "s", "--", "C4", "m_i = 10"),
              (("4", "25", None), "^", ":", "C5", "k_i = 25"),
              (("4", "400", None), "v", ":", "C6", "k_i = 400"),
              (("4", "100", "4"), "D", "-.", "C1", "least length 4 spacings")]
    for axes, ny in zip(panels, (10, 20, 40)):
        end = None
        for (mi, ki, length), marker, line, color, label in series:
            cells = []
            for k, v in results.items():
                match = NAME.match(k)
                if (match["mi"], match["ki"], match["L"]) == (mi, ki, length) \
                        and int(match["ny"]) == ny and match["d"] is None:
                    cells.append((float(match["F0i"]), v))
            cells.sort(key=lambda c: c[0])
            if not cells:
                continue
            f0 = [c[0] for c in cells]
            onset = [c[1]["onset_delamination"][0] for c in cells]
            end = cells[0][1]["end_strain"][0]
            axes.plot(f0, [o if not math.isnan(o) else np.nan for o in onset], marker=marker,
                      linestyle=line, color=color, label=f"delamination onset, {label}")
            never = [x for x, o in zip(f0, onset) if math.isnan(o)]
            axes.plot(never, [end] * len(never), marker=marker, linestyle="none", color=color,
                      markerfacecolor="none", markersize=10)
            if (mi, ki, length) == ("4", "100", None):
                sat = [c[1]["saturation"] for c in cells]
                seg = [c[1]["onset_segmentation"] for c in cells]
                axes.errorbar(f0, [s[0] for s in sat], yerr=[s[1] for s in sat], marker="v",
                              color="C0", label="segmentation saturation (load ≤ 10 %)")
                axes.errorbar(f0, [s[0] for s in seg], yerr=[s[1] for s in seg], marker="^",
                              color="C2", label="segmentation onset (first crack)")
        for d, marker in (("0.25", "<"), ("1.0", ">")):
            for f0 in ("0.15", "0.2"):
                cell = results.get(f"F0i{f0}-mi4-ki100-ny{ny}-d{d}")
                if cell and not math.isnan(cell["onset_delamination"][0]):
                    axes.plot([float(f0)], [cell["onset_delamination"][0]], marker=marker,
                              color="C3", linestyle="none", markersize=7,
                              label=f"delamination onset, least length {d} t"
                              if f0 == "0.15" else None)
        if end is not None:
            axes.axhline(end, color="0.6", linewidth=0.8)
            axes.text(0.58, end * 0.96, "end of the run; open markers: no delamination by then",
                      fontsize=8, va="top", ha="right", color="0.4")
        axes.set_xscale("log")
        axes.set_xticks([0.1, 0.15, 0.2, 0.3, 0.6])
        axes.set_xticks([], minor=True)
        axes.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        axes.set_xlabel("interface strength F0_i (matrix F0 = 0.2)")
        axes.set_title(f"ny = {ny}, m = 4")
        axes.grid(alpha=0.3)
    panels[0].set_ylabel("ε^m / ε_c")
    handles, labels = panels[-1].get_legend_handles_labels()
    figure.legend(handles, labels, loc="lower center", ncol=3, fontsize=8, frameon=False)
    figure.suptitle("Delamination onset against segmentation, over the interface parameters "
                    "(means over the seeds)")
    figure.tight_layout(rect=(0, 0.12, 1, 0.95))
    figure.savefig(path, dpi=110)
    plt.close(figure)


def plot_thickness(results, path):
    """The paper's Fig. 3dplot (b) from the simulation: onsets of segmentation and delamination
    against ply thickness, for interfaces that delaminate, next to the MMD's initiation."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    mmd_onsets, rows_to_mm = SEGMENTATION.mmd_onsets, SEGMENTATION.rows_to_mm
    nys = (10, 20, 40)
    figure, axes = plt.subplots(figsize=(12, 5.2))
    for k, f0 in enumerate(("0.15", "0.175", "0.2")):
        cells = [results.get(f"F0i{f0}-mi4-ki100-ny{ny}") for ny in nys]
        if any(c is None for c in cells):
            continue
        if k == 0:
            seg = [c["onset_segmentation"] for c in cells]
            sat = [c["saturation"] for c in cells]
            axes.errorbar(rows_to_mm(nys), [s[0] for s in seg], yerr=[s[1] for s in seg],
                          marker="^", color="C2", capsize=3,
                          label="simulation: segmentation onset (first crack)")
            axes.errorbar(rows_to_mm(nys), [s[0] for s in sat], yerr=[s[1] for s in sat],
                          marker="v", color="C0", capsize=3,
                          label="simulation: saturation (load ≤ 10 %)")
        onset = [c["onset_delamination"] for c in cells]
        axes.errorbar(rows_to_mm(nys), [o[0] for o in onset], yerr=[o[1] for o in onset],
                      marker="o", color=f"C{3 + k}", capsize=3,
                      label=f"simulation: delamination onset, F0_i = {f0}, least length t/2")
        for x, o, c in zip(rows_to_mm(nys), onset, cells):
            if c["delaminated_samples"] < c["seeds"]:
                axes.annotate(f"{c['delaminated_samples']} of {c['seeds']} seeds",
                              (x, o[0]), textcoords="offset points", xytext=(6, -10),
                              fontsize=7, color=f"C{3 + k}")
        absolute = [results.get(f"F0i{f0}-mi4-ki100-ny{ny}-L4") for ny in nys]
        if f0 != "0.175" and all(absolute):
            onset = [c["onset_delamination"] for c in absolute]
            axes.errorbar(rows_to_mm(nys), [o[0] for o in onset], yerr=[o[1] for o in onset],
                          marker="D", linestyle="-.", color=f"C{3 + k}", capsize=3,
                          label=f"simulation: delamination onset, F0_i = {f0}, least length "
                                "4 spacings")
    onsets = mmd_onsets(nys)
    axes.plot([o[0] for o in onsets], [o[1] for o in onsets], "k--",
              label="MMD: initiation of segmentation (misfit / ε_c)")
    axes.plot([o[0] for o in onsets], [o[2] for o in onsets], "k:",
              label="MMD: initiation of delamination")
    axes.set_xlabel("90° ply thickness (mm; rows × √3/2 × 8.6 µm)")
    axes.set_ylabel("ε^m / ε_c (simulation), misfit / ε_c (MMD)")
    axes.set_xlim(0.05, 0.33)
    axes.set_title("Initiation against ply thickness (the paper's Fig. 3dplot (b)); "
                   "m = 4, 3 seeds", fontsize=10)
    axes.grid(alpha=0.3)
    axes.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="?", default="runs")
    parser.add_argument("--figures", default=str(TOP / "docs" / "figures"))
    args = parser.parse_args(argv)
    runs = pathlib.Path(args.runs)
    results = {}
    for folder in sorted(runs.iterdir()):
        if folder.is_dir() and NAME.match(folder.name):
            cell = ensemble(folder)
            if cell:
                results[folder.name] = cell
    for name, cell in results.items():
        print(f"{name}: {cell['seeds']} seeds; segmentation {cell['onset_segmentation'][0]:.2f}, "
              f"saturation {cell['saturation'][0]:.2f}, delamination "
              f"{cell['onset_delamination'][0]:.2f} ({cell['delaminated_samples']} of "
              f"{cell['seeds']}), N t/l there / at saturation {cell['density_ratio'][0]:.2f}, "
              f"delaminated at the end {cell['delaminated_end'][0]:.3f}", flush=True)
    def key_of(name):
        match = NAME.match(name)
        suffix = f"-d{match['d']}" if match["d"] else f"-L{match['L']}" if match["L"] else ""
        return name.split("-ny")[0] + ("/" + suffix if suffix else "")
    keys = sorted({key_of(name) for name in results})
    order = {key: paper_order(results, key) for key in keys}
    for key, verdict in order.items():
        print(f"{key}: {verdict}")
    plot_onsets(results, pathlib.Path(args.figures) / "delamination-onset.png")
    plot_thickness(results, pathlib.Path(args.figures) / "delamination-thickness.png")
    out = {"results": {k: {kk: vv for kk, vv in v.items() if kk != "curve"}
                       for k, v in results.items()},
           "paper_order": order}
    (pathlib.Path(__file__).parent / "results.json").write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()
