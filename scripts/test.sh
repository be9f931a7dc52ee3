#!/usr/bin/env bash
# Installs what is missing, builds everything and the documentation (Doxygen
# warnings are errors), and runs the whole test suite.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/install_dependencies.sh

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
cmake --build build --target doc
ctest --test-dir build --output-on-failure
