#!/usr/bin/env bash
# Times hvisim and an installed LAMMPS round by round on the benchmark scene. Each round
# runs, one after the other: LAMMPS's unbreakable-bond deck on 1 rank, hvisim on 1
# thread (breaking bonds, then --unbreakable), on 2 threads (the same), and the deck on
# 2 MPI ranks, so that the figures of one round share the machine's state. Prints a
# Markdown table of M particle-steps/s, with the core-to-core round trip (ns, before /
# after the steps) that hvisim noted in its 2-thread run with breaking bonds, its peak
# memory per particle, and whether 1 and 2 threads ended in the same state (checksums).
#   bench/lammps/rounds.sh [ROUNDS] [STEPS]        (defaults 3 and 1000)
# LAMMPS's rate is atoms x steps over the "Loop time" of its log; hvisim's is its
# particle_steps_per_second. LMP=/path/to/lmp and HVISIM_BUILD_DIR pick the programs.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
rounds="${1:-3}"
steps="${2:-1000}"
command -v "$lmp" > /dev/null || { echo "rounds.sh: no LAMMPS (set LMP or put lmp on PATH)" >&2; exit 2; }
[ -x "$hvisim" ] || { echo "rounds.sh: no hvisim at $hvisim (build it, or set HVISIM_BUILD_DIR)" >&2; exit 2; }
lammps() {  # lammps LOG [mpirun args...]: runs the unbreakable deck, prints M particle-steps/s
  local log="$work/$1"
  shift
  "$@" "$lmp" -in "$here/in.harmonic.lmp" -var steps "$steps" -var break no -log "$log" -screen none
  rate_of_log "$log"
}

hvisim_json() {  # hvisim_json FILE ARGS: one bench run's JSON into FILE
  local out="$1"
  shift
  "$hvisim" bench --scene lammps --steps "$steps" --no-output --json "$@" > "$out"
}

echo "| round (UTC) | round trip (ns) | LAMMPS unbreakable, 1 rank | hvisim, 1 thread | hvisim --unbreakable, 1 thread | hvisim, 2 threads | hvisim --unbreakable, 2 threads | LAMMPS unbreakable, 2 MPI ranks | hvisim / LAMMPS, 1 thread | hvisim 1 -> 2 threads | bytes/particle, peak (2 threads) | same state on 1 and 2 threads |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for _ in $(seq "$rounds"); do
  at="$(date -u +%H:%M:%S)"
  l1="$(lammps l1)"
  hvisim_json "$work/h1.json" -j 1
  hvisim_json "$work/h1u.json" -j 1 --unbreakable
  hvisim_json "$work/h2.json" -j 2
  hvisim_json "$work/h2u.json" -j 2 --unbreakable
  l2="$(lammps l2 mpirun -np 2)"
  python3 - "$work" "$at" "$l1" "$l2" << 'PY'
import json, sys
work, at, l1, l2 = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
run = {k: json.load(open(f"{work}/{k}.json")) for k in ("h1", "h1u", "h2", "h2u")}
rate = {k: v["particle_steps_per_second"] / 1e6 for k, v in run.items()}
trip = run["h2"].get("core_round_trip_ns")
trip_text = f"{trip['before_steps']:.0f} / {trip['after_steps']:.0f}" if trip else "-"
same = all(run[a]["state_checksum"] == run[b]["state_checksum"] for a, b in (("h1", "h2"), ("h1u", "h2u")))
print(f"| {at} | {trip_text} | {l1:.2f} | {rate['h1']:.2f} | {rate['h1u']:.2f} | {rate['h2']:.2f} "
      f"| {rate['h2u']:.2f} | {l2:.2f} | {rate['h1'] / l1:.2f} | {rate['h2'] / rate['h1']:.2f} "
      f"| {run['h2']['bytes_per_particle']:.1f} "
      f"| {'yes' if same else 'NO'} |")
PY
done
