# Shared by the study scripts (sourced from their folder): one `pyrocrack ensemble` of the flagship
# deck per value of a deck variable, JOBS ensembles at a time, then the paper's figures.
# NX (fibres per row, default 800), SEEDS (default 1-9), JOBS (default 1), PYROCRACK_BIN.
set -e
bin=$(cd "${PYROCRACK_BIN:-../../build/bin}" && pwd)
nx=${NX:-800}
seeds=${SEEDS:-1-9}
jobs=${JOBS:-1}

# launch [ensemble options...]: one `pyrocrack ensemble` of the flagship deck in the background,
# waiting for the running ones after every JOBS of them (`wait` for the last ones)
launched=0
launch() {
  "$bin/pyrocrack" ensemble ../pyrolysis/in.pyrolysis --lmp "$bin/lmp" --seeds "$seeds" \
    --var nx="$nx" "$@" &
  launched=$((launched + 1))
  [ $((launched % jobs)) -eq 0 ] && wait
  return 0
}

# run_ensembles NAME "VALUES" [ensemble options...]: runs/NAME<value> with -var NAME <value>
run_ensembles() {
  name=$1 values=$2
  shift 2
  for value in $values; do
    launch --out "runs/$name$value" --var "$name=$value" "$@"
  done
  wait
}

# figures NAME "VALUES": crackdist.png, porosity.png (with CSVs) and a snapshot per value of the
# first seed
figures() {
  name=$1 values=$2
  folders="" labels=""
  for value in $values; do
    folders="$folders runs/$name$value"
    labels="$labels --label $name=$value"
  done
  "$bin/pyrocrack" curves $folders $labels --x eps/eps_c --y broken/bonds --y Nseg_t/l \
    --png crackdist.png --csv crackdist.csv
  "$bin/pyrocrack" curves $folders $labels --x eps/eps_c --y closed --y open --y porosity \
    --png porosity.png --csv porosity.csv
  first=$(echo "$seeds" | sed 's/[-,].*//')
  for value in $values; do
    run=runs/$name$value/seed-$first
    "$bin/pyrocrack" snapshot "$run/dump.pyrolysis.atoms" "snapshot-$name$value.png" \
      --cracks "$run/dump.pyrolysis.cracks" --bonds "$run/dump.pyrolysis.bonds"
  done
}
