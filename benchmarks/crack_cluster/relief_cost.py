"""What the ply's profile and the segmentation count by relief cost in the flagship deck.

Runs examples/pyrolysis/in.pyrolysis at its defaults (800 x 20, thermo every 100 steps, two
crack/cluster computes, the profile file at the dump steps) under valgrind's callgrind, which
counts instructions (repeatable whatever else the machine does), and reports the instructions
inclusive in the compute's profile functions (deposit_profile, reduce_profile, the count and the
array rows), in the whole compute (compute_vector/array/local/peratom), and in the run, as
fractions of the run. Usage:
  /usr/bin/python3 benchmarks/crack_cluster/relief_cost.py [--lmp build/bin/lmp] [--steps 5714]
"""
import argparse
import os
import pathlib
import re
import subprocess
import tempfile

TOP = pathlib.Path(__file__).resolve().parents[2]
DECK = TOP / "examples" / "pyrolysis" / "in.pyrolysis"
PROFILE = ("ComputeCrackCluster::deposit_profile", "ComputeCrackCluster::reduce_profile",
           "ComputeCrackCluster::fill_profile_rows")
COMPUTE = ("ComputeCrackCluster::compute_vector", "ComputeCrackCluster::compute_array",
           "ComputeCrackCluster::compute_local", "ComputeCrackCluster::compute_peratom")


def inclusive(annotated, names):
    """Inclusive instruction counts of the functions named, from callgrind_annotate --inclusive."""
    total = {}
    for line in annotated.splitlines():
        match = re.match(r"\s*([\d,]+)\s+\(.*?\)\s+(\S.*)$", line) or \
            re.match(r"\s*([\d,]+)\s+(\S.*)$", line)
        if not match:
            continue
        count, where = int(match.group(1).replace(",", "")), match.group(2)
        for name in names:
            if name + "(" in where or where.endswith(name):
                total[name] = max(total.get(name, 0), count)
    return total


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lmp", default=str(TOP / "build" / "bin" / "lmp"))
    parser.add_argument("--steps", type=int, default=5714)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        # build/bin/lmp is a shell wrapper: follow it into LAMMPS, one output file per process
        subprocess.run(["valgrind", "--tool=callgrind", "--trace-children=yes",
                        f"--callgrind-out-file={tmp}/callgrind.out.%p", args.lmp, "-in",
                        str(DECK), "-var", "steps", str(args.steps), "-log", "none", "-screen",
                        "none"], cwd=tmp, check=True, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL)
        out = max(pathlib.Path(tmp).glob("callgrind.out.*"), key=lambda p: p.stat().st_size)
        annotated = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100",
                                    str(out)], capture_output=True, text=True, check=True).stdout
    total = int(re.search(r"([\d,]+)\s+\(100\.0%\)\s+PROGRAM TOTALS", annotated)
                .group(1).replace(",", ""))
    profile = inclusive(annotated, PROFILE)
    compute = inclusive(annotated, COMPUTE)
    relief = sum(profile.values())
    whole = sum(compute.values())
    print(f"instructions of the run: {total:.4g}")
    for name, count in {**profile, **compute}.items():
        print(f"  {name}: {count:.4g} ({100 * count / total:.2f} %)")
    print(f"the profile and the count by relief: {100 * relief / total:.2f} % of the run; the "
          f"whole compute (two of them, every 100 steps): {100 * whole / total:.2f} %")


if __name__ == "__main__":
    main()
