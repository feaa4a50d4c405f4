#!/bin/sh
# Thickness study (paper Figs. crackdist, porosity and thickness, right columns): ply thickness
# ny = 10, 20, 30, 40 rows at m = 4, nine seeds each, on the flagship deck. Resumable: rerun it
# after an interruption. NX, SEEDS and JOBS as in ../study.sh.
cd "$(dirname "$0")"
. ../study.sh
# the thickest first (run_ensembles in ../study.sh); the figures in order of thickness
run_ensembles ny "40 30 20 10" --var m=4 "$@"
figures ny "10 20 30 40"
