#!/usr/bin/env bash
# Install veridem's build and test dependencies from Debian's archive.
# Idempotent: installs only what is missing, so it is cheap to call before every build.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libboost-dev
  libsuitesparse-dev libopenblas0-pthread  # CHOLMOD, the Hessian route's supernodal Cholesky, and a fast BLAS for it (the reference BLAS is ~10x slower)
  libgtest-dev librapidcheck-dev libbenchmark-dev
  libhdf5-dev hdf5-tools
  libtomlplusplus-dev libcli11-dev libssl-dev
  python3-numpy python3-h5py python3-matplotlib python3-scipy  # scipy: the periodic k-d tree of scripts/plot-reproduction
  lammps openmpi-bin  # the first code judged against the golden set (docs/lammps.md)
  liggghts  # the second (docs/liggghts.md)
  clang libclang-rt-14-dev  # libFuzzer and its sanitizers, for scripts/fuzz (docs/hard-cases.md)
  ccache  # scripts/mutation-check rebuilds only what a planted bug touches (docs/verification.md)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}" >&2
  sudo=""
  [[ $(id -u) -eq 0 ]] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
