"""Wall time of the paper's two studies at their defaults, as a user runs them: `JOBS=2
examples/disorder/run.sh` then `JOBS=2 examples/thickness/run.sh` (27 + 36 samples at 800
fibres per row, 54 of them distinct, and their figures), issue 30's "two minutes and twenty
seconds".

Each round copies examples/ and tools/ of this checkout into a fresh temporary folder (no
samples: an empty store, nothing to skip but what the studies share) and runs both scripts on the
build's bin/ (`--bin`, default build/bin). It reports each round's wall time of the whole, of the
runs (the ensemble runner's last "samples done" line of each study) and of the figures (the rest),
the samples that ran and were skipped, and the median over the rounds; `--json` writes them.
Quote the machine and what else ran on it: the studies use both cores.

Usage: /usr/bin/python3 benchmarks/studies/run.py [--bin build/bin] [--repeats 3] [--jobs 2]
       [--json FILE]
"""
import argparse
import json
import os
import pathlib
import re
import shutil
import statistics
import subprocess
import tempfile
import time

TOP = pathlib.Path(__file__).resolve().parents[2]
STUDIES = ("disorder", "thickness")
DONE = re.compile(r"pyrocrack ensemble: (\d+)/(\d+) samples done \(elapsed (\d+):(\d+)\)")


def fresh_copy(folder):
    """examples/ and tools/ without samples, dumps, logs of runs or figures; bin/ wrappers point
    into the checkout's build, which the copy's PYROCRACK_BIN names."""
    ignore = shutil.ignore_patterns("runs", "*.png", "*.csv", "log.lammps", "dump.*",
                                    "__pycache__", "*.restart")
    shutil.copytree(TOP / "examples", folder / "examples", ignore=ignore)
    shutil.copytree(TOP / "tools", folder / "tools", ignore=ignore)


def run_study(folder, study, bin_dir, jobs):
    """Wall seconds of one study script and of its runs; the samples that ran and were
    skipped."""
    env = dict(os.environ, JOBS=str(jobs), PYROCRACK_BIN=str(bin_dir),
               PYTHONDONTWRITEBYTECODE="1")
    start = time.monotonic()
    done = subprocess.run(["sh", str(folder / "examples" / study / "run.sh")], env=env,
                          capture_output=True, text=True)
    wall = time.monotonic() - start
    if done.returncode != 0:
        raise RuntimeError(f"{study}: exit code {done.returncode}: "
                           f"{(done.stderr.strip().splitlines() or ['no output'])[-1]}")
    finished = [m for m in DONE.finditer(done.stderr)]
    runs = 60 * int(finished[-1].group(3)) + int(finished[-1].group(4)) if finished else 0.0
    return {"wall_s": wall, "runs_s": runs, "figures_s": wall - runs,
            "ran": done.stdout.count(": ran\n"), "skipped": done.stdout.count(": skipped\n")}


def one_round(bin_dir, jobs):
    with tempfile.TemporaryDirectory(prefix="pyrocrack-studies-") as tmp:
        folder = pathlib.Path(tmp)
        fresh_copy(folder)
        result = {study: run_study(folder, study, bin_dir, jobs) for study in STUDIES}
    result["wall_s"] = sum(result[s]["wall_s"] for s in STUDIES)
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bin", default=str(TOP / "build" / "bin"))
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--json")
    args = parser.parse_args()
    bin_dir = pathlib.Path(args.bin).resolve()
    rounds = []
    for r in range(args.repeats):
        rounds.append(one_round(bin_dir, args.jobs))
        parts = "; ".join(f"{s} {rounds[-1][s]['wall_s']:.1f} s (runs {rounds[-1][s]['runs_s']:.0f}"
                          f" s, {rounds[-1][s]['ran']} ran, {rounds[-1][s]['skipped']} skipped)"
                          for s in STUDIES)
        print(f"round {r + 1}: {rounds[-1]['wall_s']:.1f} s: {parts}", flush=True)
    median = statistics.median(r["wall_s"] for r in rounds)
    print(f"median of {len(rounds)}: {median:.1f} s (both studies, JOBS={args.jobs})")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(
            {"jobs": args.jobs, "rounds": rounds, "median_s": median}, indent=1) + "\n")


if __name__ == "__main__":
    main()
