#!/bin/sh
# The porosity at the paper's level (docs/results.md, issue 18): the paper computes 6-7 % open
# porosity; the deck gives 1.2-1.3 % at its end. The porosity follows the matrix's free
# shrinkage delta = (1 - 2 r_f / s) eps^m = (eps^m / eps_c) F0 Gamma(1 + 1/m) / (k s), so at
# the paper's axis eps^m / eps_c its level is set by the springs' failure strain F0 / k, which
# the paper does not give. Two ways to reach 6-7 %, for the disorder (m = 2, 4, 10 at ny 20) and
# the thickness (ny = 10, 20, 40 at m = 4) of the paper's studies, SEEDS (default 1-3) each:
#   runs/long-m<m>-ny<ny>:   the deck's springs, the shrinkage carried on to eps^m = 0.3
#                            (31 eps_c) at the deck's loading rate;
#   runs/strong-m<m>-ny<ny>: springs five times as strong (F0 = 1, F0i five times the deck's),
#                            eps^m = 0.3 at the deck's 6.2 eps_c.
# then analyse.py: docs/figures/porosity-level.png and results.json. Resumable. NX, SEEDS, JOBS
# and PYROCRACK_BIN as in ../study.sh.
cd "$(dirname "$0")"
SEEDS=${SEEDS:-1-3}
. ../study.sh
F0i=$(sed -n 's/^variable F0i *index *\([0-9.]*\).*/\1/p' ../pyrolysis/in.pyrolysis)
strong_F0i=$(awk "BEGIN { print 5 * $F0i }")
for cell in "2 20" "4 20" "10 20" "4 10" "4 40"; do
  set -- $cell
  launch --out "runs/long-m$1-ny$2" --var m=$1 --var ny=$2 --var eps_max=0.3 --var steps=28570
  launch --out "runs/strong-m$1-ny$2" --var m=$1 --var ny=$2 --var F0=1.0 --var F0i="$strong_F0i" \
    --var eps_max=0.3
done
wait
/usr/bin/python3 analyse.py runs
