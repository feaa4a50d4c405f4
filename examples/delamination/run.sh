#!/bin/sh
# The interface parameters against the paper's order of damage (docs/results.md, issue 18): the
# flagship deck at ny = 10, 20, 40 (m = 4, 800 fibres per row) over the interface strength F0i
# (0.1 to 0.6: half to three times the matrix springs' F0 = 0.2; the deck's default is 0.3), its
# Weibull modulus mi (4, 10) and its stiffness ki (25, 100, 400; the matrix springs' k = 100),
# SEEDS (default 1-3) each, into runs/F0i<F0i>-mi<mi>-ki<ki>-ny<ny>; then analyse.py: the
# delamination onset (the first delamination beside a segmentation crack, compute ply/load)
# against the segmentation saturation (the ply's load at most 10 %), the figure
# docs/figures/delamination-onset.png and results.json. The interfaces at F0i 0.15 and 0.2 are
# also rerun with the least delamination length at 0.25 t and 1 t (the definition's band; the
# dynamics do not depend on it). Resumable: rerun it after an interruption. NX, SEEDS, JOBS and
# PYROCRACK_BIN as in ../study.sh.
cd "$(dirname "$0")"
SEEDS=${SEEDS:-1-3}
. ../study.sh
for ny in 10 20 40; do
  for F0i in 0.1 0.125 0.15 0.175 0.2 0.3 0.6; do
    launch --out "runs/F0i$F0i-mi4-ki100-ny$ny" --var ny=$ny --var F0i=$F0i
  done
  for F0i in 0.1 0.15 0.2 0.3; do
    launch --out "runs/F0i$F0i-mi10-ki100-ny$ny" --var ny=$ny --var F0i=$F0i --var mi=10
    launch --out "runs/F0i$F0i-mi4-ki25-ny$ny" --var ny=$ny --var F0i=$F0i --var ki=25
    # the stiffer interface lowers fix gear's stability limit below the deck's dt: the same
    # loading time at dt = 0.02
    launch --out "runs/F0i$F0i-mi4-ki400-ny$ny" --var ny=$ny --var F0i=$F0i --var ki=400 \
      --var dt=0.02 --var steps=10000
  done
  for F0i in 0.15 0.2; do
    for d in 0.25 1.0; do
      launch --out "runs/F0i$F0i-mi4-ki100-ny$ny-d$d" --var ny=$ny --var F0i=$F0i --var delam_min=$d
    done
  done
done
# a least length of 4 lattice spacings at every thickness (delam_min = 4 / t): twice the one or
# two fibres a crack's foot debonds, the same length in every ply
for ny in 10 20 40; do
  d=$(awk "BEGIN { print 4 / (($ny - 1) * sqrt(3) / 2) }")
  for F0i in 0.1 0.15 0.175 0.2 0.3; do
    launch --out "runs/F0i$F0i-mi4-ki100-ny$ny-L4" --var ny=$ny --var F0i=$F0i --var delam_min=$d
  done
done
wait
/usr/bin/python3 analyse.py runs
