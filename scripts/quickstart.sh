#!/usr/bin/env bash
# From a fresh Debian 12 machine to a finished impact: installs what is missing,
# builds in Release and runs the default scenario (examples/sphere_on_plate.toml).
# Outputs: runs/sphere_on_plate/ (summary.json, energy.csv, snapshots/snapshots.xdmf).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_dependencies.sh"
"$root/scripts/build.sh"
"${HVISIM_BUILD_DIR:-$root/build}/src/app/hvisim" run "$root/examples/sphere_on_plate.toml" "$@"
