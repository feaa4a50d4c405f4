#!/bin/sh
# Segmentation cracks counted by what they do, across the model's range (docs/results.md): the
# flagship deck at m = 2, 4, 10 and ny = 10, 20, 30, 40, 60, SEEDS (default 1-3) each, into
# runs/m<m>-ny<ny>, then analyse.py: per sample and dump the count by relief (its thresholds and
# bin width varied), the paper's cluster rule, the rule-free cross-checks (pyrocrack cuts, the
# dips of the ply's load), the figures and results.json. Resumable: rerun it after an
# interruption. NX, SEEDS, JOBS and PYROCRACK_BIN as in ../study.sh.
cd "$(dirname "$0")"
SEEDS=${SEEDS:-1-3}
. ../study.sh
for m in 2 4 10; do
  for ny in 10 20 30 40 60; do
    # at ny = 60 the corner springs of the side bars break faster than dt = 0.035 resolves
    # (the bond style's overshoot check stops the run): the former default dt, same loading time
    timestep=""
    [ $ny = 60 ] && timestep="--var dt=0.01 --var steps=20000"
    launch --out "runs/m$m-ny$ny" --var m=$m --var ny=$ny $timestep "$@"
  done
done
wait
/usr/bin/python3 analyse.py runs
