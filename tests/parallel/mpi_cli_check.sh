#!/usr/bin/env bash
# `hvisim bench` on 2 MPI ranks ends in the same state as on one process, and reports
# its decomposition; a command that does not run distributed refuses to start on 2 ranks;
# an error on one rank ends them all.
# Usage: mpi_cli_check.sh HVISIM MPIEXEC PYTHON
set -euo pipefail
hvisim="$1" mpiexec="$2" python="$3"
args=(bench --particles 4000 --steps 40 -j 1 --json)
field() { "$python" -c "import json, sys; d = json.load(sys.stdin); print(d$1)"; }

serial="$("$hvisim" "${args[@]}" 2>/dev/null)"
distributed="$("$mpiexec" -np 2 --oversubscribe "$hvisim" "${args[@]}" 2>/dev/null)"
want="$(field "['state_checksum']" <<<"$serial")"
got="$(field "['state_checksum']" <<<"$distributed")"
ranks="$(field "['ranks']" <<<"$distributed")"
ghosts="$(field "['distributed']['ghosts_per_owned']" <<<"$distributed")"
echo "one process: $want; 2 ranks: $got (ranks $ranks, $ghosts ghosts per particle)"
[ "$want" = "$got" ] || { echo "FAIL: the states differ"; exit 1; }
[ "$ranks" = 2 ] || { echo "FAIL: ranks = $ranks"; exit 1; }
"$python" -c "import sys; sys.exit(0 if float('$ghosts') > 0 else 1)" || { echo "FAIL: no ghosts"; exit 1; }

set +e
message="$("$mpiexec" -np 2 --oversubscribe "$hvisim" check /nonexistent.toml 2>&1 >/dev/null)"
status=$?
set -e
echo "$message"
[ "$status" -ne 0 ] || { echo "FAIL: hvisim check on 2 ranks did not refuse"; exit 1; }
grep -q "only \`hvisim run\` and \`hvisim bench\` run distributed" <<<"$message" || { echo "FAIL: no explanation"; exit 1; }
# An error on one rank ends every rank (MPI_Abort) instead of leaving the others
# waiting in a collective: the run fails, within the test's time limit.
set +e
message="$(HVISIM_FAULT_INJECT=rank-error@5 timeout 120 "$mpiexec" -np 2 --oversubscribe "$hvisim" "${args[@]}" 2>&1 >/dev/null)"
status=$?
set -e
grep "injected fault" <<<"$message" || true
[ "$status" -ne 0 ] && [ "$status" -ne 124 ] || { echo "FAIL: exit $status after a fault on one rank"; exit 1; }
grep -q "rank 1 of 2: injected fault at step 5" <<<"$message" || { echo "FAIL: the fault was not reported"; exit 1; }
echo "ok"
