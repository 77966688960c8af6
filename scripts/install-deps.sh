#!/usr/bin/env bash
# Installs, from Debian's archive only, every package the build, the tests and
# the plotting need. Idempotent: does nothing when all are present.
#   scripts/install-deps.sh          the build, the tests, the plots
#   scripts/install-deps.sh --fuzz   also clang, its sanitizer runtimes and OpenMP (fuzz preset)
#   scripts/install-deps.sh slurm    the one-node Slurm of scripts/slurm/local-cluster.sh
set -euo pipefail

if [ "${1:-}" = slurm ]; then
  packages=(slurm-wlm munge)
else
  packages=(
    build-essential cmake
    libeigen3-dev libsuitesparse-dev liblapack-dev libhdf5-dev
    gfortran  # libgfortran.a: LAPACK's runtime in the statically linked isac
    libcli11-dev catch2 libtomlplusplus-dev nlohmann-json3-dev
    coinor-csdp
    python3-matplotlib python3-h5py python3-numpy
    pybind11-dev python3-dev python3-pytest python3-pandas python3-xarray
    python3-nbclient python3-nbformat python3-ipykernel
  )
  if [ "${1:-}" = "--fuzz" ]; then packages+=(clang libclang-rt-dev libomp-dev); fi
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
