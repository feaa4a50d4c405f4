#!/bin/sh
# The quasi-static limit against the dynamics beyond the flagship's defaults (issue 27): the
# disorder (m 2, 10), the delamination onset (F0i 0.15) and a thinner ply (ny 10), each an
# ensemble of the flagship deck (800 x 20 otherwise) with -var integrator gear and quasistatic,
# SEEDS (default 1-3); then analyse.py per case (results-<case>.json). Resumable; NX, SEEDS, JOBS
# and PYROCRACK_BIN as in ../study.sh. The limit takes 1 to 3 minutes a sample at 800 x 20.
cd "$(dirname "$0")"
SEEDS=${SEEDS:-1-3}
. ../study.sh
cases="m=2 m=10 F0i=0.15 ny=10"
for case in $cases; do
  for integrator in gear quasistatic; do
    launch --out "runs/$(echo "$case" | tr -d =)-$integrator" --var "$case" "integrator=$integrator"
  done
done
wait
for case in $cases; do
  name=$(echo "$case" | tr -d =)
  /usr/bin/python3 analyse.py "runs/$name-gear" "runs/$name-quasistatic" --json "results-$name.json"
done
