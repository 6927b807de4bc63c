#!/usr/bin/env bash
# Strong scaling on this machine: the bench scene (default: the reference aluminium
# scene, 220,948 particles) on 1 thread, 2 threads and 2 MPI ranks x 1 thread, each the
# best of REPEATS runs, taken one after the other. Prints a markdown table.
#   scripts/bench/strong_scaling.sh [STEPS] [REPEATS] [extra hvisim bench arguments]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
hvisim="${HVISIM:-$root/build/src/app/hvisim}"
steps="${1:-500}"
repeats="${2:-3}"
shift $(( $# > 2 ? 2 : $# ))
# Open MPI refuses root unless told (containers); its single-copy transport needs ptrace rights.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none

best() {  # best particle-steps/s (M) over the repeats of one configuration, and its checksum
  local top=0 sum=""
  for _ in $(seq "$repeats"); do
    read -r speed sum < <("$@" 2>/dev/null | python3 -c \
      "import json,sys; d=json.load(sys.stdin); print(d['particle_steps_per_second']/1e6, d['state_checksum'])")
    top="$(python3 -c "print(max($top, $speed))")"
  done
  printf '%.2f %s\n' "$top" "$sum"
}

echo "| parallelism | M particle-steps/s (best of $repeats) | state checksum |"
echo "|---|---|---|"
read -r s c < <(best env OMP_NUM_THREADS=1 "$hvisim" bench --steps "$steps" -j 1 --no-output --json "$@")
echo "| 1 thread | $s | $c |"
read -r s c < <(best env OMP_NUM_THREADS=2 "$hvisim" bench --steps "$steps" -j 2 --no-output --json "$@")
echo "| 2 threads | $s | $c |"
read -r s c < <(best env OMP_NUM_THREADS=1 mpirun -np 2 "$hvisim" bench --steps "$steps" -j 1 --json "$@")
echo "| 2 MPI ranks x 1 thread | $s | $c |"
