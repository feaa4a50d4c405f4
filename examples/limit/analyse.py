"""The headline numbers of two ensembles of the flagship deck, the dynamics and the quasi-static
limit (examples/limit/run.sh): per ensemble the mean and standard error over its seeds of the
matrix springs broken, N_seg t/l at saturation (its mean over eps/eps_c >= 4), the load's
saturation strain (the first eps/eps_c where the ply's load is at most 10 % of the undamaged
ply's), the load at 2 eps_c, the closed, open and total porosity at the end, and the delamination
onset (the first eps/eps_c with a delamination, column delaminations; nan where none forms); and
per seed the difference limit - dynamics. Writes results.json next to this script, or FILE.

Usage: /usr/bin/python3 analyse.py DYNAMICS_ENSEMBLE LIMIT_ENSEMBLE [--json FILE]
"""
import argparse
import json
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "tools"))
from pyrocrack.runs import sample    # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent


def headline(table):
    x = np.asarray(table["eps/eps_c"])
    load = np.asarray(table["load"])
    saturated = x >= 4.0
    below = np.flatnonzero(load <= 0.1)
    near2 = int(np.argmin(np.abs(x - 2.0)))
    delaminated = np.flatnonzero(np.asarray(table["delaminations"]) >= 1)
    return {"matrix_broken": table["matrix_broken"][-1],
            "Nseg_t/l at saturation": float(np.mean(np.asarray(table["Nseg_t/l"])[saturated])),
            "saturation strain (load <= 0.1)": float(x[below[0]]) if len(below) else float("nan"),
            "load at 2 eps_c": float(load[near2]),
            "closed porosity (%)": 100 * table["closed"][-1], "open porosity (%)": 100 * table["open"][-1],
            "total porosity (%)": 100 * table["porosity"][-1],
            "delamination onset (eps/eps_c)": float(x[delaminated[0]]) if len(delaminated) else float("nan")}


def ensemble(folder):
    """{seed: headline} of the samples that reached the loading's end (the others are named)."""
    records = {int(seed.name.split("-")[1]): sample.read_record(seed)
               for seed in pathlib.Path(folder).glob("seed-*")}
    end = max((record["Step"][-1] for record in records.values() if record.get("Step")), default=None)
    out = {}
    for seed, record in sorted(records.items()):
        # a sample whose run failed is no finished one, even where every sample failed
        if (pathlib.Path(folder) / f"seed-{seed}" / "failed").exists():
            print(f"{folder}: seed {seed} left out (its run failed)", file=sys.stderr)
        elif record.get("Step") and record["Step"][-1] == end:
            out[seed] = headline(record)
        else:
            print(f"{folder}: seed {seed} left out (unfinished)", file=sys.stderr)
    return out


def stats(values):
    values = np.asarray(values, dtype=float)
    return float(values.mean()), float(values.std(ddof=1) / np.sqrt(len(values))) if len(values) > 1 else 0.0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("dynamics")
    parser.add_argument("limit")
    parser.add_argument("--json", type=pathlib.Path, default=HERE / "results.json")
    args = parser.parse_args()
    dynamics, limit = ensemble(args.dynamics), ensemble(args.limit)
    seeds = sorted(set(dynamics) & set(limit))
    if not seeds:
        sys.exit("analyse.py: no seed finished in both ensembles")
    keys = list(dynamics[seeds[0]])
    result = {"seeds": seeds, "rows": {}}
    print(f"{len(seeds)} seeds: {seeds}\n")
    print("| quantity | dynamics | quasi-static limit | limit - dynamics (paired) |\n|---|---|---|---|")
    for key in keys:
        d = stats([dynamics[s][key] for s in seeds])
        q = stats([limit[s][key] for s in seeds])
        diff = stats([limit[s][key] - dynamics[s][key] for s in seeds])
        result["rows"][key] = {"dynamics": d, "limit": q, "difference": diff}
        print(f"| {key} | {d[0]:.4g} ± {d[1]:.2g} | {q[0]:.4g} ± {q[1]:.2g} | {diff[0]:+.3g} ± {diff[1]:.2g} |")
    args.json.write_text(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
