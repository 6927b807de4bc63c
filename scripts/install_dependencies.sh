#!/usr/bin/env bash
# Installs the Debian 12 packages hvisim needs to build, test and check its outputs.
# Does nothing when they are all present; otherwise runs apt-get (as root, or through sudo).
#   --fuzz  also clang-14 with libFuzzer and its OpenMP runtime, for the fuzz build (scripts/test.sh --long)
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libtomlplusplus-dev libcli11-dev libfmt-dev libhdf5-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin libhdf5-openmpi-dev
  python3 python3-numpy python3-h5py python3-matplotlib
)
# The sanitizer build needs nothing more: g++ brings libasan and libubsan.
if [ "${1:-}" = "--fuzz" ]; then
  packages+=(clang-14 libclang-rt-14-dev libomp-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "hvisim: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
