#!/usr/bin/env bash
# Cost per step against particle count: runs `hvisim bench` on the LAMMPS scene from
# 10^4 to 10^7 particles on 1 and 2 threads, writes one JSON object per line, then the
# plot and a markdown table (docs/performance.md).
#   scripts/bench/scaling.sh [OUT_DIR]      (default: runs/scaling)
# Each size runs about 2e8 particle-steps (at least 100 steps, at most 2000), so that
# every point takes a similar time. Needs a Release build in build/ (scripts/build.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="${1:-$root/runs/scaling}"
hvisim="${HVISIM_BUILD_DIR:-$root/build}/src/app/hvisim"
mkdir -p "$out"
results="$out/scaling.jsonl"
: > "$results"
for threads in 1 2; do
  for n in 10000 30000 100000 300000 1000000 3000000 10000000; do
    steps=$(( 200000000 / n ))
    (( steps < 100 )) && steps=100
    (( steps > 2000 )) && steps=2000
    echo "particles $n, $steps steps, $threads threads" >&2
    "$hvisim" bench --scene lammps --particles "$n" --steps "$steps" -j "$threads" --no-output --json |
      python3 -c 'import json,sys; print(json.dumps(json.load(sys.stdin)))' >> "$results"
  done
done
/usr/bin/python3 "$root/scripts/bench/plot_scaling.py" "$results" -o "$out/scaling.png"
