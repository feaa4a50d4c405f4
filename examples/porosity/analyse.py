"""The porosity at the paper's level: the measures of examples/porosity/run.sh's samples
(runs/<route>-m<m>-ny<ny>/seed-<n>), their ensemble means, the figure of docs/results.md and
results.json.

Per sample (thermo every 100 steps): the total, closed and open porosity and the count by relief
(N_seg t/l) against eps^m / eps_c; the matrix's free shrinkage delta = (1 - 2 r_f / s) eps^m and
the two bounds of the total porosity with the bars holding the ply's length: delta (the ply's
height shrunk freely) and 2 delta - delta^2 (its height held). At the end of each route, the
paper's statements on the porosity: open porosity rising as plies get thinner (its conclusion;
its text also says it "does not show a strong dependence on the system thickness"), closed
porosity smaller for low disorder and growing with thickness, total porosity nearly independent
of disorder.

Usage: /usr/bin/python3 examples/porosity/analyse.py [runs] [--figures docs/figures]
"""
import argparse
import json
import math
import pathlib
import re
import sys

import numpy as np

TOP = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(TOP / "tools"))
from pyrocrack.runs import sample  # noqa: E402

NAME = re.compile(r"(?P<route>long|strong)-m(?P<m>\d+)-ny(?P<ny>\d+)$")
QUANTITIES = ("porosity", "closed", "open", "Nseg_t/l")
VF, S = 0.6, 1.0
FIBRE_RADIUS = S * math.sqrt(VF * math.sqrt(3.0)) / math.sqrt(2.0 * math.pi)    # paper's Eq. 2
MATRIX_SHARE = 1.0 - 2.0 * FIBRE_RADIUS / S    # the part of the spacing that shrinks
ROUTES = {"long": "the deck's springs, ε^m to 0.3 (31 ε_c)",
          "strong": "springs 5 × as strong, ε^m to 0.3 (6.2 ε_c)"}


def ensemble(folder):
    records = [sample.read_record(seed) for seed in sorted(folder.glob("seed-*"))
               if (seed / "pyrolysis.final.data").is_file()]
    if not records:
        return None
    size = min(len(r["Step"]) for r in records)
    out = {"seeds": len(records),
           "strain": list(map(float, records[0]["eps/eps_c"][:size])),
           "eps": list(map(float, records[0]["eps"][:size]))}
    for q in QUANTITIES:
        values = np.array([r[q][:size] for r in records], dtype=float)
        out[q] = values.mean(axis=0).tolist()
        out[q + "_error"] = (values.std(axis=0, ddof=1) / math.sqrt(len(records))).tolist() \
            if len(records) > 1 else [0.0] * size
    return out


def at_end(cell, q):
    return cell[q][-1], cell[q + "_error"][-1]


def statements(results, route):
    def cell(m, ny):
        return results.get(f"{route}-m{m}-ny{ny}")
    cells = [cell(2, 20), cell(4, 20), cell(10, 20), cell(4, 10), cell(4, 40)]
    if any(c is None for c in cells):
        return None
    disorder, thickness = cells[:3], [cells[3], cells[1], cells[4]]
    total = [at_end(c, "porosity")[0] for c in disorder]
    return {
        "open porosity, ny 10 / 20 / 40 (%)": [100 * at_end(c, "open")[0] for c in thickness],
        "closed porosity, m 2 / 4 / 10 (%)": [100 * at_end(c, "closed")[0] for c in disorder],
        "closed porosity, ny 10 / 20 / 40 (%)": [100 * at_end(c, "closed")[0] for c in thickness],
        "total porosity, m 2 / 4 / 10 (%)": [100 * t for t in total],
        "total porosity's spread over m (max / min - 1)": max(total) / min(total) - 1.0,
        "N_seg t/l, m 2 / 4 / 10": [at_end(c, "Nseg_t/l")[0] for c in disorder],
        "N_seg t/l, ny 10 / 20 / 40": [at_end(c, "Nseg_t/l")[0] for c in thickness],
    }


def plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figure, grid = plt.subplots(4, 4, figsize=(17, 13), sharex="col")
    labels = {"porosity": "total porosity (%)", "closed": "closed porosity (%)",
              "open": "open porosity (%)", "Nseg_t/l": "N_seg t/l (by relief)"}
    columns = [(route, study) for route in ROUTES for study in ("disorder", "thickness")]
    for c, (route, study) in enumerate(columns):
        cells = ([(f"m = {m}", f"{route}-m{m}-ny20") for m in (2, 4, 10)] if study == "disorder"
                 else [(f"ny = {ny}", f"{route}-m4-ny{ny}") for ny in (10, 20, 40)])
        for r, q in enumerate(QUANTITIES):
            axes = grid[r, c]
            scale = 1.0 if q == "Nseg_t/l" else 100.0
            for k, (label, key) in enumerate(cells):
                cell = results.get(key)
                if not cell:
                    continue
                x = np.array(cell["strain"])
                y = scale * np.array(cell[q])
                e = scale * np.array(cell[q + "_error"])
                axes.plot(x, y, color=f"C{k}", label=f"{label} ({cell['seeds']} seeds)")
                axes.fill_between(x, y - e, y + e, color=f"C{k}", alpha=0.25, linewidth=0)
            if q == "porosity" and cells and results.get(cells[0][1]):
                cell = results[cells[0][1]]
                delta = MATRIX_SHARE * np.array(cell["eps"])
                x = np.array(cell["strain"])
                axes.plot(x, 100 * delta, "k:", label="δ: height shrunk freely")
                axes.plot(x, 100 * (2 * delta - delta ** 2), "k--", label="2δ − δ²: height held")
            if q == "open":
                axes.axhspan(6.0, 7.0, color="0.85", label="the paper's 6–7 %")
            axes.set_ylabel(labels[q])
            axes.grid(alpha=0.3)
            if r == 0:
                axes.set_title(f"{ROUTES[route]}\n{study}: "
                               + ("ny = 20" if study == "disorder" else "m = 4"), fontsize=10)
            if r == 3:
                axes.set_xlabel("ε^m / ε_c")
            axes.legend(fontsize=7, loc="upper left")
    figure.suptitle("Porosity at the paper's level: bands are ± one standard error over the "
                    "seeds", fontsize=12)
    figure.tight_layout(rect=(0, 0, 1, 0.97))
    figure.savefig(path, dpi=90)
    plt.close(figure)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="?", default="runs")
    parser.add_argument("--figures", default=str(TOP / "docs" / "figures"))
    args = parser.parse_args(argv)
    results = {}
    for folder in sorted(pathlib.Path(args.runs).iterdir()):
        if folder.is_dir() and NAME.match(folder.name):
            cell = ensemble(folder)
            if cell:
                results[folder.name] = cell
    for name, cell in results.items():
        end = {q: at_end(cell, q) for q in QUANTITIES}
        print(f"{name}: {cell['seeds']} seeds, end at {cell['strain'][-1]:.2f} eps_c, eps "
              f"{cell['eps'][-1]:.3f}: total {100 * end['porosity'][0]:.2f} ± "
              f"{100 * end['porosity'][1]:.2f} %, closed {100 * end['closed'][0]:.2f} ± "
              f"{100 * end['closed'][1]:.2f}, open {100 * end['open'][0]:.2f} ± "
              f"{100 * end['open'][1]:.2f}; N t/l {end['Nseg_t/l'][0]:.2f}; delta "
              f"{100 * MATRIX_SHARE * cell['eps'][-1]:.2f} %", flush=True)
    verdicts = {route: statements(results, route) for route in ROUTES}
    for route, verdict in verdicts.items():
        print(route, json.dumps(verdict))
    plot(results, pathlib.Path(args.figures) / "porosity-level.png")
    out = {"results": {k: {q: [v[q][-1], v[q + "_error"][-1]] for q in QUANTITIES}
                       | {"seeds": v["seeds"], "strain": v["strain"][-1], "eps": v["eps"][-1]}
                       for k, v in results.items()},
           "statements": verdicts}
    (pathlib.Path(__file__).parent / "results.json").write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()
