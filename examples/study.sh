# Shared by the study scripts (sourced from their folder): the ensembles of the flagship deck, one
# per value of a deck variable (run_ensembles: JOBS samples at a time; launch: JOBS ensembles at a
# time), then the paper's figures (JOBS at a time).
# NX (fibres per row, default 800), SEEDS (default 1-9), JOBS (default 1), PYROCRACK_BIN, RUNS
# (the store of the disorder and thickness studies' samples, default examples/runs).
set -e
bin=$(cd "${PYROCRACK_BIN:-../../build/bin}" && pwd)
nx=${NX:-800}
seeds=${SEEDS:-1-9}
jobs=${JOBS:-1}
runs=${RUNS:-../runs}

# scene_folder M NY [deck options...]: the store's ensemble of the flagship scene at nx, m and ny,
# shared by the studies (the disorder study's m = 4 is the thickness study's ny = 20: run once);
# deck options a study was given make a folder of their own, named by their hash
scene_folder() {
  m=$1 ny=$2
  shift 2
  tag=""
  [ $# -eq 0 ] || tag=-$(printf '%s\n' "$@" | sha256sum | cut -c1-8)
  echo "$runs/nx$nx-m$m-ny$ny$tag"
}

# sweep OUT NAME "VALUES" [ensemble options...]: one `pyrocrack ensemble --sweep` of the flagship
# deck over the VALUES of NAME into OUT, JOBS samples at a time drawn from all its ensembles in
# the order of VALUES (the costliest first keeps both cores busy to the end: one ensemble after
# the other left a core idle while the last ran alone)
sweep() {
  out=$1 name=$2 values=$3
  shift 3
  "$bin/pyrocrack" ensemble ../pyrolysis/in.pyrolysis --lmp "$bin/lmp" --seeds "$seeds" \
    --var nx="$nx" --sweep "$name=$(echo $values | tr ' ' ,)" --jobs "$jobs" --out "$out" "$@"
}

# run_scenes NAME "VALUES" OTHER=VALUE [deck options...]: the store's ensembles over m or ny (NAME,
# its VALUES), the other one fixed
run_scenes() {
  name=$1 values=$2 other=$3
  shift 3
  case "$name" in
    m) out=$(scene_folder "{m}" "${other#ny=}" "$@") ;;
    ny) out=$(scene_folder "${other#m=}" "{ny}" "$@") ;;
    *) echo "study.sh: run_scenes sweeps m or ny, not $name" >&2; exit 1 ;;
  esac
  sweep "$out" "$name" "$values" --var "$other" "$@"
}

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
  sweep runs "$name" "$values" "$@"
}

# in_turn COMMAND...: runs it in the background, JOBS commands at a time; finish_turns waits
# for them and fails when one failed
pids=""
in_turn() {
  "$@" &
  pids="$pids $!"
  [ "$(echo $pids | wc -w)" -lt "$jobs" ] || finish_turns
}
finish_turns() {
  for pid in $pids; do wait "$pid"; done
  pids=""
}

# figures NAME "VALUES" FOLDERS: crackdist.png, porosity.png (with CSVs) and a snapshot per value
# of the first seed, from the ensembles FOLDERS with {NAME} replaced by each value
figures() {
  name=$1 values=$2 template=$3
  folders="" labels=""
  for value in $values; do
    folders="$folders $(echo "$template" | sed "s/{$name}/$value/")"
    labels="$labels --label $name=$value"
  done
  in_turn "$bin/pyrocrack" curves $folders $labels --x eps/eps_c --y broken/bonds --y Nseg_t/l \
    --png crackdist.png --csv crackdist.csv
  in_turn "$bin/pyrocrack" curves $folders $labels --x eps/eps_c --y closed --y open --y porosity \
    --png porosity.png --csv porosity.csv
  first=$(echo "$seeds" | sed 's/[-,].*//')
  for value in $values; do
    run=$(echo "$template" | sed "s/{$name}/$value/")/seed-$first
    in_turn "$bin/pyrocrack" snapshot "$run/dump.pyrolysis.atoms" "snapshot-$name$value.png" \
      --cracks "$run/dump.pyrolysis.cracks" --bonds "$run/dump.pyrolysis.bonds"
  done
  finish_turns
}
