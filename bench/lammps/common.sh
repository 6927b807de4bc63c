# Sourced by compare.sh and rounds.sh (bash, set -euo pipefail): where the decks and
# programs are, a scratch folder removed on exit, and LAMMPS's rate from its log.
# Sets here (this folder), hvisim (HVISIM_BUILD_DIR or build/, then src/app/hvisim),
# lmp (LMP or lmp on PATH) and work.
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
hvisim="${HVISIM_BUILD_DIR:-$root/build}/src/app/hvisim"
lmp="${LMP:-lmp}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

rate_of_log() {  # M particle-steps/s from LAMMPS's "Loop time of T on P procs for N steps with A atoms"
  awk '/^Loop time of/ {printf "%.2f", $9 * $12 / $4 / 1e6}' "$1"
}
