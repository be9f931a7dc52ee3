#!/usr/bin/env bash
# Installs, with apt-get, the Debian packages this project needs that are not
# installed yet. Does nothing (and never calls apt-get) when all are present.
# Runs as root, or through sudo when not root. With --fuzz, also clang (its
# libFuzzer), which only scripts/fuzz.sh needs.
set -euo pipefail

packages=(
  build-essential
  cmake
  libcgal-dev
  libeigen3-dev
  libboost-graph-dev
  libgmp-dev
  libmpfr-dev
  catch2
  nlohmann-json3-dev
  libcli11-dev
  libsuitesparse-dev
  libopenblas-dev
  libhypre-dev
  doxygen
  libpng-dev
  pybind11-dev
  python3-pybind11
  python3-numpy
  python3-pytest
  python3-matplotlib
)
if [[ "${1:-}" == "--fuzz" ]]; then
  packages+=(clang)
fi

missing=()
for pkg in "${packages[@]}"; do
  status="$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)"
  if [[ "$status" != "install ok installed" ]]; then
    missing+=("$pkg")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install_dependencies: all ${#packages[@]} packages are installed"
  exit 0
fi

echo "install_dependencies: installing ${missing[*]}"

if [[ "$(id -u)" -eq 0 ]]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "install_dependencies: not root and no sudo; install these packages: ${missing[*]}" >&2
  exit 1
fi

"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive \
  apt-get install -y -q --no-install-recommends "${missing[@]}"
