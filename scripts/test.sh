#!/usr/bin/env bash
# Installs what is missing, builds, and runs the default test suite (ctest label "unit").
# Longer validation runs: scripts/test.sh -L validation
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_dependencies.sh"
"$root/scripts/build.sh"
labels=("$@")
[ ${#labels[@]} -eq 0 ] && labels=(-L unit)
ctest --test-dir "${HVISIM_BUILD_DIR:-$root/build}" --output-on-failure --parallel "$(nproc)" "${labels[@]}"
