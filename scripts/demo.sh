#!/usr/bin/env bash
# Installs what is missing, builds the gcparam example, and runs it on the
# bundled genus-2 mesh data/eight.off.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/install_dependencies.sh

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build --target gcparam -j"$(nproc)"

build/examples/gcparam data/eight.off --report build/eight.json
echo "Report written to $(pwd)/build/eight.json"
