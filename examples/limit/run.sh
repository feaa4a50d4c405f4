#!/bin/sh
# The paper's scene in the quasi-static limit against the dynamics (issue 27): the flagship deck
# (800 x 20, m = 4) with -var integrator gear (the deck's dynamics) and quasistatic
# (run_style quasistatic), SEEDS (default 1-9) each; then analyse.py: the headline numbers of
# both with their standard errors (results.json) and the figure limit.png. Resumable. NX, SEEDS and
# JOBS as in ../study.sh (JOBS=2: two samples at a time, the dynamics' first; the limit takes
# about two minutes a sample at 800 x 20: about 10 minutes for nine seeds).
cd "$(dirname "$0")"
SEEDS=${SEEDS:-1-9}
. ../study.sh
run_ensembles integrator "gear quasistatic" "$@"
"$bin/pyrocrack" curves runs/integratorgear runs/integratorquasistatic \
  --label "dynamics (fix gear 4, damping 1)" --label "quasi-static limit" --x eps/eps_c \
  --y broken/bonds --y Nseg_t/l --y load --y porosity --png limit.png --csv limit.csv
/usr/bin/python3 analyse.py runs/integratorgear runs/integratorquasistatic
