#!/usr/bin/env bash
# Installs what is missing, builds everything and the documentation (Doxygen
# warnings are errors), and runs the whole test suite; then the sanitizer
# stage: the unit tests and gcparam built again with AddressSanitizer and
# UndefinedBehaviorSanitizer (build-sanitize/, GCP_SANITIZE), and the unit
# tests, gcparam's cases and the fuzz corpus run there (any sanitizer report
# fails). GCP_SKIP_SANITIZER_STAGE=1 leaves the stage out.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/install_dependencies.sh

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
cmake --build build --target doc
ctest --test-dir build --output-on-failure

if [[ "${GCP_SKIP_SANITIZER_STAGE:-0}" != 1 ]]; then
  start=$(date +%s)
  cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGCP_SANITIZE=ON \
    -DGCP_BUILD_BENCHMARKS=OFF -DGCP_BUILD_DOC=OFF
  cmake --build build-sanitize --target gcp_tests gcparam -j"$(nproc)"
  ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)"
  echo "test.sh: the sanitizer stage took $(( $(date +%s) - start )) s"
fi
