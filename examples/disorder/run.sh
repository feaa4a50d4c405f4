#!/bin/sh
# Disorder study (paper Figs. crackdist, porosity and snapshots2, left columns): Weibull modulus
# m = 2, 4, 10 at ny = 20, nine seeds each, on the flagship deck. Resumable: rerun it after an
# interruption. NX, SEEDS and JOBS as in ../study.sh, NY the rows (default 20; the tests use NX=30
# NY=8 SEEDS=1-2): a variable is given once, so --var ny=... would be refused as given twice.
cd "$(dirname "$0")"
. ../study.sh
run_ensembles m "2 4 10" --var ny="${NY:-20}" "$@"
figures m "2 4 10"
