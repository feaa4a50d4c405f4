#!/bin/sh
# Disorder study (paper Figs. crackdist, porosity and snapshots2, left columns): Weibull modulus
# m = 2, 4, 10 at ny = 20, nine seeds each, on the flagship deck, into the store the thickness
# study shares (../runs/nx800-m<m>-ny20, RUNS in ../study.sh). Resumable: rerun it after an
# interruption. NX, SEEDS and JOBS as in ../study.sh, NY the rows (default 20; the tests use NX=30
# NY=8 SEEDS=1-2): a variable is given once, so --var ny=... would be refused as given twice.
cd "$(dirname "$0")"
. ../study.sh
ny=${NY:-20}
run_scenes m "2 4 10" ny="$ny" "$@"
figures m "2 4 10" "$(scene_folder "{m}" "$ny" "$@")"
