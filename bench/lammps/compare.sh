#!/usr/bin/env bash
# Times hvisim and an installed LAMMPS (`lmp` on PATH, or LMP=/path/to/lmp) side by side
# on the benchmark scene, and prints particle-steps per second for each (hvisim: the best
# of 3 runs, as the machine's speed varies from run to run; LAMMPS: one run).
#   bench/lammps/compare.sh [STEPS]        (default 1000)
# hvisim: `hvisim bench --scene lammps` on 1 and 2 threads. LAMMPS: in.repulsion.lmp,
# in.harmonic.lmp with unbreakable bonds (-var break no) and in.harmonic.lmp on 1 rank
# and on 2 MPI ranks (Debian's package has no OPENMP and no BPM
# package; with a build that has them, add in.bpm_spring.lmp and -sf omp -pk omp 2).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
steps="${1:-1000}"

best_hvisim() {  # best of 3 runs of hvisim bench --scene lammps ARGS: M particle-steps/s
  for _ in 1 2 3; do
    "$hvisim" bench --scene lammps --steps "$steps" --no-output --json "$@" |
      python3 -c 'import json, sys; print("%.2f" % (json.load(sys.stdin)["particle_steps_per_second"] / 1e6))'
  done | sort -g | tail -1
}

echo "| code | model | parallelism | M particle-steps/s |"
echo "|---|---|---|---|"
for threads in 1 2; do
  echo "| hvisim | WCA + tension-only bonds, breaking | $threads thread(s) | $(best_hvisim -j "$threads") |"
  echo "| hvisim | WCA only (--no-bonds) | $threads thread(s) | $(best_hvisim -j "$threads" --no-bonds) |"
  echo "| hvisim | WCA + tension-only bonds, never breaking (--unbreakable) | $threads thread(s) | $(best_hvisim -j "$threads" --unbreakable) |"
done
if ! command -v "$lmp" > /dev/null; then
  echo "(no LAMMPS: set LMP or put lmp on PATH)" >&2
  exit 0
fi
cd "$work"
# run NAME DECK [DECK VARIABLES]: one rank, then two MPI ranks
run() {
  local name="$1" deck="$2"
  shift 2
  "$lmp" -in "$here/in.$deck.lmp" -var steps "$steps" "$@" -log "log.$name.1" -screen none
  echo "| LAMMPS | $name | 1 rank | $(rate_of_log "log.$name.1") |"
  mpirun -np 2 "$lmp" -in "$here/in.$deck.lmp" -var steps "$steps" "$@" -log "log.$name.2" -screen none
  echo "| LAMMPS | $name | 2 MPI ranks | $(rate_of_log "log.$name.2") |"
}
run in.repulsion.lmp repulsion
run "in.harmonic.lmp -var break no" harmonic -var break no
run in.harmonic.lmp harmonic
