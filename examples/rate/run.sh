#!/bin/sh
# Loading-rate study: the flagship scene (800 x 20, m = 4) ramped to the same strain in 5000,
# 10000, 20000 and 40000 steps, three seeds each, to find the fastest rate whose damage curves
# agree with the slower ones (docs/results.md). Resumable. NX, SEEDS and JOBS as in ../study.sh.
cd "$(dirname "$0")"
SEEDS=${SEEDS:-1-3}
. ../study.sh
# at the timestep of the study (dt = 0.01; the deck's default is now 0.035)
# the longest ramp first (run_ensembles in ../study.sh)
run_ensembles steps "40000 20000 10000 5000" --var dt=0.01 "$@"
"$bin/pyrocrack" curves runs/steps5000 runs/steps10000 runs/steps20000 runs/steps40000 \
  --label "5000 steps" --label "10000 steps" --label "20000 steps" --label "40000 steps" \
  --x eps/eps_c --y broken/bonds --y Nseg_t/l --png rate.png --csv rate.csv
