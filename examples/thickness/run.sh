#!/bin/sh
# Thickness study (paper Figs. crackdist, porosity and thickness, right columns): ply thickness
# ny = 10, 20, 30, 40 rows at m = 4, nine seeds each, on the flagship deck, into the store the
# disorder study shares (../runs/nx800-m4-ny<ny>: its ny = 20 is the disorder study's m = 4, run
# once). Resumable: rerun it after an interruption. NX, SEEDS and JOBS as in ../study.sh.
cd "$(dirname "$0")"
. ../study.sh
# the thickest first (run_scenes in ../study.sh); the figures in order of thickness
run_scenes ny "40 30 20 10" m=4 "$@"
figures ny "10 20 30 40" "$(scene_folder 4 "{ny}" "$@")"
